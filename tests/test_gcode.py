"""G-code writer and A/C kinematics: round trips through an independent reader."""
from __future__ import annotations

import io
import math

import numpy as np
import pytest

from planner.errors import PlanError
from planner.gcode import GcodeError, gcode_stats, gcode_string, write_gcode
from planner.machine_ac import (
    AcMachine,
    AxisLimitError,
    MachineConfigError,
    forward,
    inverse,
)
from planner.params import PlanParams
from planner.toolpath_model import Move, Toolpath
from tests.gcode_reader import forward_kinematics, parse_gcode

CLEARANCE = 5.0
E_PER_MM = 0.0332
MACHINE = AcMachine(name="test-ac", a_center=(0.0, 12.0, 85.0), c_center=(4.0, -3.0, 60.0),
                    plate_origin=(-21.0, 16.5, 62.25))


# --- synthetic toolpaths --------------------------------------------------------------------

def tilted(angle_deg: float, about: tuple[float, float, float]) -> np.ndarray:
    """+Z rotated by ``angle_deg`` about the horizontal direction ``about`` (Rodrigues)."""
    k = np.asarray(about, float) / np.linalg.norm(about)
    ez = np.array([0.0, 0.0, 1.0])
    t = math.radians(angle_deg)
    return ez * math.cos(t) + np.cross(k, ez) * math.sin(t) + k * (k @ ez) * (1 - math.cos(t))


def plane_basis(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    t = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, t)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


#: (normal, centre of the loops) per layer: +Z, 30° and 60° tilts about different horizontal
#: directions, one needing C near 180° (n_y < 0), back to +Z (singular C), and a 60° tilt about −Y
LAYERS = [
    (np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, 0.2])),
    (tilted(30, (1, 0, 0)), np.array([0.5, 0.3, 0.6])),
    (tilted(60, (1, 1, 0)), np.array([1.0, -0.5, 1.0])),
    (tilted(45, (-1, 0.3, 0)), np.array([-0.8, 0.4, 1.5])),
    (np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, 2.0])),
    (tilted(60, (0, -1, 0)), np.array([0.2, 0.1, 2.4])),
]


def synthetic_toolpath(layers=LAYERS, radii=(6.0, 4.5, 3.0), segments=40, clearance=CLEARANCE) -> Toolpath:
    """Concentric circle loops per layer; RETRACT along +n to ``clearance``, ROTATE at clearance
    to above the next layer's start, APPROACH along −n; E on PRINT moves."""
    rows: list[tuple] = []  # (pos, axis, layer, kind, thickness, feed)

    def add(p, n, k, kind, thick=0.0, feed=60.0):
        rows.append((np.asarray(p, float), n, k, kind, thick, feed))

    for k, (n, centre) in enumerate(layers):
        u, v = plane_basis(n)
        start = centre + radii[0] * u
        add(start + clearance * n, n, k, Move.TRAVEL if k == 0 else Move.ROTATE)
        add(start, n, k, Move.APPROACH, feed=30.0)
        for j, r in enumerate(radii):
            phi = 2 * np.pi * np.arange(1, segments + 1) / segments + 0.3 * j
            if j:
                add(centre + r * (math.cos(0.3 * j) * u + math.sin(0.3 * j) * v), n, k, Move.TRAVEL, 0.2)
            for p in centre + r * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v):
                add(p, n, k, Move.PRINT, 0.2, 20.0)
        add(rows[-1][0] + clearance * n, n, k, Move.RETRACT, feed=30.0)
    pos = np.array([r[0] for r in rows])
    kind = np.array([r[3] for r in rows], dtype=np.int8)
    seg = np.zeros(len(pos))
    seg[1:] = np.linalg.norm(np.diff(pos, axis=0), axis=1)
    e = np.where(kind == Move.PRINT, seg * E_PER_MM, 0.0)
    return Toolpath(pos=pos, axis=np.array([r[1] for r in rows]), layer=[r[2] for r in rows], kind=kind,
                    thickness=[r[4] for r in rows], feed=[r[5] for r in rows], e=e)


@pytest.fixture(scope="module")
def toolpath() -> Toolpath:
    return synthetic_toolpath()


@pytest.fixture(scope="module")
def program(toolpath):
    buf = io.StringIO()
    stats = write_gcode(toolpath, MACHINE, PlanParams(), buf)
    text = buf.getvalue()
    return text, stats, parse_gcode(text)


# --- G-code round trip -------------------------------------------------------------------

def test_header_and_modes(program, toolpath):
    text, stats, parsed = program
    assert parsed.header["schema"] == "hollowprint.gcode/1"
    assert "Rx(A)*(Rz(C)*(q + plate_origin - c_center) + c_center - a_center) + a_center" in parsed.header["model"]
    assert AcMachine.from_dict(parsed.machine) == MACHINE
    assert parsed.commands[:4] == ["G21", "G90", "M83", "G94"]
    first_g1 = text.splitlines().index(next(ln for ln in text.splitlines() if ln.startswith("G1")))
    assert all(c in text.splitlines()[:first_g1] for c in ("G21 ; millimetres", "M83 ; relative E"))
    assert text.isascii()
    assert stats.moves == len(toolpath) == len(parsed.e)
    assert stats.lines == parsed.n_lines and stats.bytes == parsed.n_bytes == len(text)
    assert stats.layers == len(LAYERS) and stats.rotations == len(LAYERS) - 1
    assert gcode_stats(io.StringIO(text)) == {"lines": stats.lines, "bytes": stats.bytes,
                                              "moves": stats.moves, "layers": len(LAYERS)}


def test_tip_axis_and_e_round_trip(program, toolpath):
    _, stats, parsed = program
    assert np.all(np.isfinite(parsed.xyz)) and np.all(np.isfinite(parsed.a)) and np.all(np.isfinite(parsed.c))
    tip, axis = forward_kinematics(parsed.machine, parsed.xyz, parsed.a, parsed.c)
    assert np.abs(tip - toolpath.pos).max() < 1e-3
    assert np.linalg.norm(axis - toolpath.axis, axis=1).max() < 1e-6
    assert np.abs(parsed.e - toolpath.e).max() <= 1e-5 + 1e-12
    assert abs(parsed.e.sum() - toolpath.e.sum()) <= 1e-5
    assert abs(stats.total_e - toolpath.e.sum()) <= 1e-5
    np.testing.assert_array_equal(parsed.layer, toolpath.layer)
    np.testing.assert_allclose(parsed.f, toolpath.feed * 60.0, atol=0.05)


def test_words_only_where_they_belong(program, toolpath):
    _, _, parsed = program
    kind = toolpath.kind
    has_e = parsed.has("E")
    np.testing.assert_array_equal(has_e, kind == Move.PRINT)
    rotary = parsed.has("A") | parsed.has("C")
    assert rotary[0]  # the first move establishes A and C
    assert np.all(kind[1:][rotary[1:]] == Move.ROTATE)
    f_written = parsed.has("F")
    changed = np.r_[True, toolpath.feed[1:] != toolpath.feed[:-1]]
    np.testing.assert_array_equal(f_written, changed)


def test_rotations_happen_at_clearance(program, toolpath):
    _, _, parsed = program
    tip, _ = forward_kinematics(parsed.machine, parsed.xyz, parsed.a, parsed.c)
    changes = np.flatnonzero((np.abs(np.diff(parsed.a)) > 0) | (np.abs(np.diff(parsed.c)) > 0)) + 1
    # every layer change of this toolpath turns A (the +Z layer after a tilted one included)
    np.testing.assert_array_equal(changes, np.flatnonzero(toolpath.kind == Move.ROTATE))
    planes = [(n, n @ c) for n, c in LAYERS]
    for i in changes:
        assert toolpath.kind[i] == Move.ROTATE
        (n0, h0), (n1, h1) = planes[toolpath.layer[i - 1]], planes[toolpath.layer[i]]
        # exact toolpath positions: the start is above the plane left, the end above the plane entered
        assert n0 @ toolpath.pos[i - 1] - h0 >= CLEARANCE * (1 - 1e-6)
        assert n1 @ toolpath.pos[i] - h1 >= CLEARANCE * (1 - 1e-6)
        # the tip rebuilt from the written numbers (start = previous line's axes): within rounding
        assert n0 @ tip[i - 1] - h0 >= CLEARANCE * (1 - 1e-6) - 1e-3
        assert n1 @ tip[i] - h1 >= CLEARANCE * (1 - 1e-6) - 1e-3


def test_chunking_paths_and_binary_streams(toolpath, tmp_path):
    reference = gcode_string(toolpath, MACHINE, {"clearance": CLEARANCE})
    small = io.StringIO()
    write_gcode(toolpath, MACHINE, {"clearance": CLEARANCE}, small, chunk_moves=7)
    assert small.getvalue() == reference
    raw = io.BytesIO()
    write_gcode(toolpath, MACHINE, {"clearance": CLEARANCE}, raw, chunk_moves=100)
    assert raw.getvalue().decode("ascii") == reference
    path = tmp_path / "p.gcode"
    stats = write_gcode(toolpath, MACHINE, {"clearance": CLEARANCE}, path)
    assert path.read_text() == reference and stats.bytes == path.stat().st_size


def test_empty_toolpath():
    text = gcode_string(Toolpath.empty(), MACHINE)
    parsed = parse_gcode(text)
    assert len(parsed.e) == 0 and parsed.header["schema"] == "hollowprint.gcode/1"


def test_axis_change_without_rotate_is_rejected(toolpath):
    bad = Toolpath(**toolpath.arrays())
    i = int(np.flatnonzero(bad.kind == Move.ROTATE)[0])
    bad.kind[i] = Move.TRAVEL
    with pytest.raises(GcodeError, match=f"move {i}"):
        gcode_string(bad, MACHINE)


def test_axis_beyond_a_limit_raises_clear_error(tmp_path):
    layers = LAYERS[:2] + [(tilted(130, (0.3, 1, 0)), np.array([0.0, 0.0, 1.0]))]
    tp = synthetic_toolpath(layers, segments=8)
    path = tmp_path / "never.gcode"
    with pytest.raises(AxisLimitError) as info:
        write_gcode(tp, MACHINE, None, path)
    err = info.value
    assert isinstance(err, PlanError) and err.user_error and err.code == "machine_axis_limit"
    first = int(np.flatnonzero(tp.layer == 2)[0])
    assert f"move {first} (layer 2)" in err.message
    assert "130.000 deg" in err.message and "+130.000" in err.message and "[-120, 120]" in err.message
    assert err.details["layer"] == 2 and err.details["move"] == first
    assert not path.exists()


# --- kinematics ---------------------------------------------------------------------------------

def random_machine(rng, **kw) -> AcMachine:
    return AcMachine(name="rnd", a_center=rng.uniform(-200, 200, 3), c_center=rng.uniform(-200, 200, 3),
                     plate_origin=rng.uniform(-200, 200, 3), **kw)


def random_axes(rng, n, max_tilt=119.0) -> np.ndarray:
    tilt = np.radians(rng.uniform(0, max_tilt, n))
    az = rng.uniform(-np.pi, np.pi, n)
    return np.column_stack((np.sin(tilt) * np.cos(az), np.sin(tilt) * np.sin(az), np.cos(tilt)))


def alternative(a: float, c: float, c_ref: float) -> tuple[float, float]:
    """The other solution (−A, C + 180°), with C unwrapped nearest ``c_ref``."""
    alt_c = c + 180.0
    return -a, alt_c + 360.0 * round((c_ref - alt_c) / 360.0)


@pytest.mark.parametrize("seed", range(8))
def test_inverse_forward_round_trip(seed):
    rng = np.random.default_rng(seed)
    machine = random_machine(rng)
    n = 300
    axis = random_axes(rng, n)
    pos = rng.uniform(-100, 100, (n, 3))
    a_prev, c_prev = float(rng.uniform(-30, 30)), float(rng.uniform(-400, 400))
    xyz, a, c = inverse(machine, pos, axis, a_prev, c_prev)
    tip, back = forward(machine, xyz, a, c)
    assert np.abs(tip - pos).max() < 1e-9
    assert np.abs(back - axis).max() < 1e-12
    # the independent FK agrees
    tip2, back2 = forward_kinematics(machine.to_dict(), xyz, a, c)
    assert np.abs(tip2 - pos).max() < 1e-9 and np.abs(back2 - axis).max() < 1e-12
    assert np.all(np.abs(a) <= 120.0)
    # C continuity and the nearest of the two solutions
    prev_a, prev_c = np.r_[a_prev, a[:-1]], np.r_[c_prev, c[:-1]]
    assert np.all(np.abs(c - prev_c) <= 180.0 + 1e-9)
    for i in range(n):
        alt_a, alt_c = alternative(a[i], c[i], prev_c[i])
        chosen = math.hypot(a[i] - prev_a[i], c[i] - prev_c[i])
        assert chosen <= math.hypot(alt_a - prev_a[i], alt_c - prev_c[i]) + 1e-9


def test_nearest_solution_respects_a_limits():
    machine = AcMachine(a_limits=(-30.0, 110.0))
    axis = np.array([tilted(60, (1, 0, 0)), tilted(60, (-1, 0, 0)), tilted(20, (-1, 0, 0))])
    xyz, a, c = inverse(machine, np.zeros((3, 3)), axis)
    # n0 = (0, -sin60, cos60): only (+60, 180) is within the limits ((-60, 0) is not);
    # n1 = (0, +sin60, cos60): only (+60, 0 mod 360); n2: (+20, 0) is nearer than (-20, 180)
    np.testing.assert_allclose(a, [60.0, 60.0, 20.0], atol=1e-9)
    np.testing.assert_allclose(np.mod(c, 360.0), [180.0, 0.0, 0.0], atol=1e-9)
    assert c[2] == c[1]
    _, back = forward(machine, xyz, a, c)
    np.testing.assert_allclose(back, axis, atol=1e-12)


def test_singular_axis_keeps_c_and_c_unwraps():
    axis = np.array([[0, 0, 1.0], tilted(30, (1, 0, 0)), [0, 0, 1.0], tilted(30, (1, 0, 0))])
    _, a, c = inverse(MACHINE, np.zeros((4, 3)), axis, a_prev=0.0, c_prev=725.0)
    assert a[0] == pytest.approx(0.0, abs=1e-12) and c[0] == 725.0
    # n = (0, -1/2, √3/2): C = 180 (+30) or 0 (-30): from (0, 725) the nearest is (-30, 720)
    assert a[1] == pytest.approx(-30.0) and c[1] == pytest.approx(720.0)
    assert c[2] == c[1] and a[2] == pytest.approx(0.0, abs=1e-12)
    # many turns of an axis circling the zenith: C follows without 360° jumps
    az = np.linspace(0, 6 * np.pi, 400)
    ring = np.column_stack((0.5 * np.sin(az), 0.5 * np.cos(az), np.full_like(az, math.sqrt(0.75))))
    _, a, c = inverse(MACHINE, np.zeros((400, 3)), ring)
    assert np.abs(np.diff(c)).max() < 5.0 and c[-1] == pytest.approx(1080.0)
    np.testing.assert_allclose(a, 30.0)


def test_bounded_c_limits():
    machine = AcMachine(c_limits=(-90.0, 270.0))
    axis = random_axes(np.random.default_rng(3), 200)
    xyz, a, c = inverse(machine, np.zeros((200, 3)), axis)
    assert np.all((c >= -90 - 1e-9) & (c <= 270 + 1e-9))
    _, back = forward(machine, xyz, a, c)
    np.testing.assert_allclose(back, axis, atol=1e-12)
    with pytest.raises(AxisLimitError):
        inverse(AcMachine(a_limits=(0.0, 120.0), c_limits=(0.0, 90.0)), np.zeros((1, 3)),
                [tilted(45, (1, 0, 0))])  # needs C = 180 with +A or A = -45


def test_machine_config_validation():
    with pytest.raises(MachineConfigError):
        AcMachine(a_center=(0, 0))
    with pytest.raises(MachineConfigError):
        AcMachine(a_limits=(10, -10))
    with pytest.raises(MachineConfigError):
        AcMachine(a_limits=(-200, 10))
    m = AcMachine(a_center=[1, 2, 3])
    assert m.a_center == (1.0, 2.0, 3.0) and hash(m)
