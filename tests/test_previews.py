"""PNG previews of a plan (planner.previews): files, sizes, content, robustness."""
from __future__ import annotations

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import shapely
from matplotlib.colors import to_rgb
from matplotlib.image import imread
from shapely.geometry.polygon import orient

import planner
from planner.frames import to_2d, to_3d
from planner.previews import (
    FILES,
    HOLLOW_COLOUR,
    MATERIAL_COLOUR,
    render_previews,
    section_plane,
)
from planner.toolpath_model import Move, Toolpath

EXAMPLE = Path(planner.__file__).parent / "data" / "example_column.stl"
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


# --------------------------------------------------------------------------- fixtures / helpers
def fabricate_hollow(doc: dict, wall: float = 1.5, solid: int = 4) -> dict:
    """A copy of ``doc`` whose material is region minus an inward offset (``wall`` mm) of each outer
    contour, in each layer's own 2-D plane frame; the first and last ``solid`` layers stay solid."""
    doc = copy.deepcopy(doc)
    n = len(doc["layers"])
    for j, L in enumerate(doc["layers"]):
        if j < solid or j >= n - solid:
            L["material"] = copy.deepcopy(L["region"])
            continue
        o, nn = np.asarray(L["origin"], float), np.asarray(L["normal"], float)
        material = []
        for P in L["region"]:
            poly = shapely.Polygon(to_2d(np.asarray(P["outer"]), o, nn),
                                   [to_2d(np.asarray(h), o, nn) for h in P["holes"]])
            core = shapely.Polygon(poly.exterior).buffer(-wall)
            m = poly.difference(core) if not core.is_empty else poly
            for g in shapely.get_parts(m):
                if not isinstance(g, shapely.Polygon) or g.area <= 0:
                    continue
                g = orient(g, 1.0)          # outer CCW, holes CW seen from +n
                material.append({"outer": to_3d(np.asarray(g.exterior.coords)[:-1], o, nn).tolist(),
                                 "holes": [to_3d(np.asarray(r.coords)[:-1], o, nn).tolist() for r in g.interiors]})
        L["material"] = material
    return doc


def contour_toolpath(doc: dict, pos: int, spacing: float = 0.4) -> Toolpath:
    """PRINT moves along concentric insets (``spacing`` mm) of layer ``pos``'s material, with a
    TRAVEL to each loop's start: a stand-in for the real toolpath generator."""
    L = doc["layers"][pos]
    o, nn = np.asarray(L["origin"], float), np.asarray(L["normal"], float)
    mat = shapely.union_all([shapely.Polygon(to_2d(np.asarray(P["outer"]), o, nn),
                                             [to_2d(np.asarray(h), o, nn) for h in P["holes"]])
                             for P in L["material"]])
    pts, kinds = [], []
    for i in range(1, 200):
        inset = mat.buffer(-spacing * (i - 0.5))
        if inset.is_empty:
            break
        for g in shapely.get_parts(inset):
            for ring in [g.exterior, *g.interiors]:
                loop = to_3d(np.asarray(ring.coords), o, nn)
                pts.extend(loop)
                kinds.extend([Move.TRAVEL] + [Move.PRINT] * (len(loop) - 1))
    m = len(pts)
    return Toolpath(pos=np.asarray(pts), axis=np.tile(nn, (m, 1)), layer=np.full(m, L["index"]),
                    kind=np.asarray(kinds), thickness=np.zeros(m), feed=np.full(m, 20.0),
                    e=np.where(np.asarray(kinds) == Move.PRINT, 0.01, 0.0))


def widest_layer(doc: dict) -> int:
    r = [L["thickness"]["max"] - L["thickness"]["min"] if L["material"] else -1.0 for L in doc["layers"]]
    return int(np.argmax(r))


def rgb(path: Path) -> np.ndarray:
    img = imread(str(path))
    if img.dtype == np.uint8:
        img = img / 255.0
    return np.asarray(img[..., :3], dtype=np.float64)


def colour_fraction(img: np.ndarray, colour: str, tol: float = 0.03) -> float:
    return float((np.abs(img - np.asarray(to_rgb(colour))).max(axis=-1) < tol).mean())


def non_background(img: np.ndarray) -> float:
    return float((np.abs(img - 1.0).max(axis=-1) > 0.02).mean())


@pytest.fixture(scope="module")
def plan_doc(plan_cache) -> dict:
    # the example's default plan, shared with the other modules that use it (plan_cache)
    return json.loads((plan_cache(EXAMPLE) / "layers.json").read_text())


@pytest.fixture(scope="module")
def solid_doc(plan_doc) -> dict:
    """The plan made fully solid (M(S) = R(S)), whatever the planner's hollowing does."""
    doc = copy.deepcopy(plan_doc)
    for L in doc["layers"]:
        L["material"] = copy.deepcopy(L["region"])
    return doc


@pytest.fixture(scope="module")
def hollow_doc(plan_doc) -> dict:
    return fabricate_hollow(plan_doc)


@pytest.fixture(scope="module")
def rendered(hollow_doc, tmp_path_factory):
    out = tmp_path_factory.mktemp("previews")
    paths = render_previews(hollow_doc, out, toolpath=contour_toolpath(hollow_doc, widest_layer(hollow_doc)))
    return paths, None


# --------------------------------------------------------------------------- the hollowed example
def test_fabricated_hollow_is_hollow(solid_doc, hollow_doc):
    mid = len(hollow_doc["layers"]) // 2
    L = hollow_doc["layers"][mid]
    assert L["material"] and all(P["holes"] for P in L["material"])
    assert hollow_doc["layers"][0]["material"] == solid_doc["layers"][0]["material"]


def test_the_planners_own_document_renders(plan_doc, tmp_path):
    paths = render_previews(plan_doc, tmp_path)
    assert all(rgb(p).shape[:2] == (700, 900) for p in paths.values())
    assert colour_fraction(rgb(paths["hollow"]), MATERIAL_COLOUR) > 0.005


def test_three_valid_pngs_of_the_requested_size(rendered):
    paths, _ = rendered
    assert set(paths) == set(FILES)
    for key, p in paths.items():
        assert p.name == FILES[key] and p.exists()
        assert p.read_bytes()[:8] == PNG_MAGIC
        assert p.stat().st_size < 300_000, (p, p.stat().st_size)
        img = rgb(p)
        assert img.shape[:2] == (700, 900), (p, img.shape)      # rows = height, columns = width
        assert non_background(img) > 0.04, p


def test_layer_stack_is_coloured_by_tilt(rendered):
    img = rgb(rendered[0]["layers"])
    saturation = img.max(axis=-1) - img.min(axis=-1)
    assert (saturation > 0.3).mean() > 0.02            # coloured contours and colour bar, not just axes


def test_hollow_section_shows_material_and_hollow(rendered):
    img = rgb(rendered[0]["hollow"])
    assert colour_fraction(img, MATERIAL_COLOUR) > 0.01
    assert colour_fraction(img, HOLLOW_COLOUR) > 0.03


def test_thickness_map_has_a_field_and_the_toolpath_overlay(rendered, hollow_doc, tmp_path):
    img = rgb(rendered[0]["thickness"])
    saturation = img.max(axis=-1) - img.min(axis=-1)
    assert (saturation > 0.3).mean() > 0.03
    plain = render_previews(hollow_doc, tmp_path)["thickness"]
    # the default layer is the widest thickness range, the same one the toolpath was made for
    same = render_previews(hollow_doc, tmp_path / "explicit", thickness_layer=widest_layer(hollow_doc))["thickness"]
    assert same.read_bytes() == plain.read_bytes()
    assert plain.read_bytes() != rendered[0]["thickness"].read_bytes()
    # the overlaid PRINT moves: cyan-ish pixels (blue well above red) inside the map
    changed = np.abs(img - rgb(plain)).max(axis=-1) > 0.1
    cyanish = img[..., 2] - img[..., 0] > 0.3
    assert (changed & cyanish).mean() > 0.002


def test_deterministic(hollow_doc, rendered, tmp_path):
    again = render_previews(hollow_doc, tmp_path, toolpath=contour_toolpath(hollow_doc, widest_layer(hollow_doc)))
    for key, p in rendered[0].items():
        assert again[key].read_bytes() == p.read_bytes(), key


def test_section_plane_follows_the_lean(hollow_doc):
    c, d = section_plane(hollow_doc)
    origins = np.array([L["origin"] for L in hollow_doc["layers"]])
    assert np.allclose(c, origins.mean(axis=0))
    assert d[2] == 0 and abs(np.linalg.norm(d) - 1) < 1e-12
    lean = origins[-1, :2] - origins[0, :2]
    assert d[:2] @ lean / np.linalg.norm(lean) > 0.99     # the example column leans along +X


# --------------------------------------------------------------------------- other documents
def test_solid_plan_has_no_hollow_colour(solid_doc, tmp_path):
    paths = render_previews(solid_doc, tmp_path, size_px=(640, 480))
    img = rgb(paths["hollow"])
    assert img.shape[:2] == (480, 640)
    assert colour_fraction(img, MATERIAL_COLOUR) > 0.01
    assert colour_fraction(img, HOLLOW_COLOUR, tol=0.08) == 0.0


@pytest.mark.parametrize("bad", [
    {"schema": "hollowprint.report/1", "layers": []},
    {"layers": []},
    {"schema": "hollowprint.layers/1", "layers": {"0": {}}},
    {"schema": "hollowprint.layers/1", "layers": [42]},
    [],
    "layers.json",
])
def test_wrong_schema_raises(bad, tmp_path):
    with pytest.raises(ValueError, match="layers"):
        render_previews(bad, tmp_path)


def test_single_layer(hollow_doc, tmp_path):
    doc = dict(hollow_doc, layers=hollow_doc["layers"][:1])
    paths = render_previews(doc, tmp_path)
    for p in paths.values():
        img = rgb(p)
        assert img.shape[:2] == (700, 900) and non_background(img) > 0.02
    assert colour_fraction(rgb(paths["hollow"]), MATERIAL_COLOUR) > 0.001


def test_tilted_single_layer_in_the_middle(hollow_doc, tmp_path):
    mid = len(hollow_doc["layers"]) - 10
    doc = dict(hollow_doc, layers=[hollow_doc["layers"][mid]])
    paths = render_previews(doc, tmp_path, thickness_layer=0)
    assert all(rgb(p).shape[:2] == (700, 900) for p in paths.values())


@pytest.mark.parametrize("edit", ["no_layers", "no_material", "empty_layers", "degenerate"])
def test_degenerate_documents_render(hollow_doc, tmp_path, edit):
    doc = copy.deepcopy(hollow_doc)
    if edit == "no_layers":
        doc["layers"] = []
    elif edit == "no_material":
        for L in doc["layers"]:
            L["material"] = []
    elif edit == "empty_layers":
        for L in doc["layers"][::2]:
            L["region"], L["material"] = [], []
    else:
        doc["layers"] = doc["layers"][:3]
        doc["layers"][0]["region"] = [{"outer": [[0, 0, 0], [1, 0, 0]], "holes": []}]
        doc["layers"][1]["normal"] = [0, 0, 0]
        doc["layers"][2]["material"] = "nothing"
    paths = render_previews(doc, tmp_path)
    for p in paths.values():
        assert rgb(p).shape[:2] == (700, 900)
    if edit == "no_material":
        assert colour_fraction(rgb(paths["hollow"]), MATERIAL_COLOUR) == 0.0


def test_thickness_layer_out_of_range(hollow_doc, tmp_path):
    with pytest.raises(ValueError, match="out of range"):
        render_previews(hollow_doc, tmp_path, thickness_layer=len(hollow_doc["layers"]))


def test_many_layers_stay_fast(tmp_path, monkeypatch):
    """3000 tilting layers of a 200-point tube: the images draw an evenly subsampled set of
    layers (what keeps them quick; the suite times nothing, machines are shared and noisy)."""
    import planner.previews as pv
    drawn = []
    real = pv._subsample
    monkeypatch.setattr(pv, "_subsample", lambda n, limit: drawn.append((n, limit, real(n, limit))) or drawn[-1][2])
    th = np.linspace(0, 2 * np.pi, 200, endpoint=False)
    circ = np.column_stack([10 * np.cos(th), 10 * np.sin(th)])
    layers = []
    for i in range(3000):
        a = np.radians(20.0 * i / 3000)
        n = np.array([np.sin(a), 0.0, np.cos(a)])
        o = np.array([0.02 * i * np.sin(a), 0.0, 0.2 * (i + 1)])
        outer = to_3d(circ, o, n).tolist()
        hole = to_3d(0.8 * circ[::-1], o, n).tolist()
        layers.append({"index": i, "t": i / 2999, "origin": o.tolist(), "normal": n.tolist(),
                       "thickness": {"min": 0.2, "max": 0.2}, "volume": 1.0,
                       "region": [{"outer": outer, "holes": []}],
                       "material": [{"outer": outer, "holes": [hole] if 3 <= i < 2997 else []}]})
    doc = {"schema": "hollowprint.layers/1", "units": "mm", "layers": layers}
    paths = render_previews(doc, tmp_path)
    assert drawn and all(n == 3000 and 0 < len(idx) <= limit and len(set(idx.tolist())) == len(idx)
                         for n, limit, idx in drawn)
    assert {limit for _, limit, _ in drawn} == {pv._MAX_STACK_LAYERS, pv._MAX_SECTION_LAYERS}
    assert colour_fraction(rgb(paths["hollow"]), HOLLOW_COLOUR) > 0.005


def test_the_layer_stack_holds_a_part_that_leans_far_past_its_base(hollow_doc, tmp_path, monkeypatch):
    """Issue 17 item 9: the X–Z view cut the held part off where it leaned past the plot's
    x-range (equal aspect adjusted the shared limits). Every contour point must lie inside."""
    from planner import previews
    doc = copy.deepcopy(hollow_doc)
    for L in doc["layers"]:
        shear = lambda p: [[x + 2.5 * z, y, z] for x, y, z in p]      # noqa: E731
        L["origin"] = shear([L["origin"]])[0]
        for P in L["region"]:
            P["outer"] = shear(P["outer"])
            P["holes"] = [shear(h) for h in P["holes"]]
    figs = []
    monkeypatch.setattr(previews, "_save", lambda fig, path, dpi: figs.append(fig) or path)
    previews.render_layer_stack(doc, tmp_path / "stack.png")
    pts = np.vstack([np.asarray(P["outer"]) for L in doc["layers"] for P in L["region"]])
    (fig,) = figs
    ax_x, ax_y = fig.axes[:2]
    for ax, c in ((ax_x, 0), (ax_y, 1)):
        lo, hi = ax.get_xlim()
        assert lo <= pts[:, c].min() and pts[:, c].max() <= hi, (c, lo, hi, pts[:, c].min(), pts[:, c].max())
        zlo, zhi = ax.get_ylim()
        assert zlo <= min(0.0, pts[:, 2].min()) and pts[:, 2].max() <= zhi
    fig.canvas.draw()                       # the limits survive drawing (aspect adjusts the boxes, not the limits)
    assert ax_x.get_xlim()[1] >= pts[:, 0].max() and ax_x.get_ylim()[1] >= pts[:, 2].max()
