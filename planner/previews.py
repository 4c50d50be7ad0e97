"""Small PNG previews of a plan, rendered from its layers document (``hollowprint.layers/1``).

Three images are written by :func:`render_previews`:

``preview_layers.png``
    The layer stack seen from the side: two orthographic views (X–Z and Y–Z, plate frame)
    of every layer's outer region contours, coloured by the tilt of the layer's build
    direction from +Z (degrees).
``preview_thickness.png``
    One layer's local build thickness map k (mm), drawn in that layer's 2-D plane frame.
``preview_hollow.png``
    A vertical cross-section of the stack showing printed material (dark) and hollow
    (light) as one band per layer.

Frames and units
----------------
All coordinates are millimetres in the plate frame (z = 0 is the plate, +Z up). A layer is
a plane (p, n) with origin p and unit build direction n; its 2-D plane frame is
:func:`planner.frames.plane_frame` (u, v), a point x mapping to ((x − p)·u, (x − p)·v).
The local build thickness at a point x of layer j is
k(x) = ((x − p₀)·n₀) / (n·n₀), where (p₀, n₀) is the previous layer's plane (the plate,
p₀ = 0, n₀ = +Z, for the first layer): the distance along n from the plane below to x.

Rendering uses :class:`matplotlib.figure.Figure` with :class:`FigureCanvasAgg` directly,
never pyplot or :func:`matplotlib.use`, so it is safe in threads and worker processes.
Output is deterministic for a given document (no timestamps in the PNG metadata).
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.cm import ScalarMappable
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from .constants import SCHEMA_LAYERS, SCHEMAS_LAYERS
from .frames import plane_frame

__all__ = [
    "FILES",
    "HOLLOW_COLOUR",
    "MATERIAL_COLOUR",
    "TOOLPATH_COLOUR",
    "render_hollow_section",
    "render_layer_stack",
    "render_previews",
    "render_thickness",
    "section_plane",
]

#: File names written by :func:`render_previews`, by key of its returned dict.
FILES = {"layers": "preview_layers.png", "thickness": "preview_thickness.png", "hollow": "preview_hollow.png"}
#: Colour of printed material in the hollow section (dark slate).
MATERIAL_COLOUR = "#2b3a55"
#: Colour of the hollow (region minus material) in the hollow section (light amber).
HOLLOW_COLOUR = "#f6c97f"
#: Colour of the toolpath's PRINT moves over the thickness map (cyan, contrasts with "plasma").
TOOLPATH_COLOUR = "#00d5ff"

_TILT_CMAP = "viridis"
_THICK_CMAP = "plasma"
_MAX_STACK_LAYERS = 240        # layers drawn in the side views
_MAX_LOOP_POINTS = 160         # points per contour in the side views
_MAX_SECTION_LAYERS = 700      # layers (bands) drawn in the hollow section
_GRID = 420                    # thickness-map samples along the longer side
_EPS = 1e-12
_MIN_AREA = 1e-9               # mm²: smaller polygon parts are rounding noise
_MIN_PIECE = 1e-4              # mm: shorter section pieces are rounding noise


# --------------------------------------------------------------------------- parsing
@dataclass
class _Layer:
    """One parsed layer (plate frame, mm); contours are parsed on first use.

    pos      : position in the document's ``layers`` list
    index    : the layer's ``index`` field (``pos`` if absent)
    origin   : (3,) plane origin p
    normal   : (3,) unit build direction n
    raw      : the document's layer entry
    region   : list of (outer (m, 3), [hole (h, 3), ...]) loops of R(S)  (property)
    material : same for M(S)  (property)
    """

    pos: int
    index: int
    origin: np.ndarray
    normal: np.ndarray
    raw: Mapping = field(default_factory=dict, repr=False)
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def region(self) -> list:
        if "region" not in self._cache:
            self._cache["region"] = _loops(self.raw.get("region"))
        return self._cache["region"]

    @property
    def material(self) -> list:
        if "material" not in self._cache:
            self._cache["material"] = _loops(self.raw.get("material"))
        return self._cache["material"]

    def has(self, which: str) -> bool:
        """Whether the document lists any polygon under ``which`` (cheap, no parsing)."""
        e = self.raw.get(which)
        return isinstance(e, (list, tuple)) and len(e) > 0

    def doc_thickness(self) -> tuple[float, float] | None:
        """(k_min, k_max) from the document's ``thickness`` field, if well-formed."""
        th = self.raw.get("thickness")
        try:
            lo, hi = float(th["min"]), float(th["max"])
        except (TypeError, KeyError, ValueError):
            return None
        return (lo, hi) if math.isfinite(lo) and math.isfinite(hi) and hi >= lo else None

    @property
    def tilt_deg(self) -> float:
        return math.degrees(math.acos(float(np.clip(self.normal[2], -1.0, 1.0))))

    @property
    def frame(self) -> tuple[np.ndarray, np.ndarray]:
        if "frame" not in self._cache:
            self._cache["frame"] = plane_frame(self.normal)
        return self._cache["frame"]

    def to_2d(self, pts: np.ndarray) -> np.ndarray:
        u, v = self.frame
        d = pts - self.origin
        return np.column_stack([d @ u, d @ v])

    def to_3d(self, pts2: np.ndarray) -> np.ndarray:
        u, v = self.frame
        p = np.asarray(pts2, dtype=np.float64).reshape(-1, 2)
        return self.origin + p[:, :1] * u + p[:, 1:2] * v

    def polygon_2d(self, which: str):
        """Shapely (multi)polygon of ``region`` or ``material`` in the plane frame (valid, maybe empty)."""
        polys = []
        for outer, holes in getattr(self, which):
            try:
                g = shapely.Polygon(self.to_2d(outer), [self.to_2d(h) for h in holes])
            except (ValueError, TypeError):   # pragma: no cover - defensive against odd loops
                continue
            if not g.is_valid:
                g = shapely.make_valid(g)
            # zero-area slivers (rounding noise) upset GEOS overlays: drop them
            polys.extend(p for p in shapely.get_parts(g) if isinstance(p, shapely.Polygon) and p.area > _MIN_AREA)
        if not polys:
            return shapely.MultiPolygon()
        if len(polys) == 1:
            return polys[0]
        u = shapely.union_all(polys)
        return u if u.is_valid else shapely.make_valid(u)


def _loops(entry: Any) -> list:
    """Parse a ``region``/``material`` list into [(outer (m, 3), [holes]), ...], dropping degenerate loops."""
    out = []
    if not isinstance(entry, (list, tuple)):
        return out
    for poly in entry:
        if not isinstance(poly, Mapping):
            continue
        outer = _loop(poly.get("outer"))
        if outer is None:
            continue
        holes = [h for h in (_loop(h) for h in (poly.get("holes") or [])) if h is not None]
        out.append((outer, holes))
    return out


def _loop(pts: Any) -> np.ndarray | None:
    try:
        a = np.asarray(pts, dtype=np.float64)
    except (ValueError, TypeError):
        return None
    if a.ndim != 2 or a.shape[1] != 3 or len(a) < 3 or not np.isfinite(a).all():
        return None
    return a


def _parse(doc: Any) -> list[_Layer]:
    """Check the schema and parse the layers; layers without a usable plane are dropped.

    Raises
    ------
    ValueError
        If ``doc`` is not a ``hollowprint.layers/1`` document.
    """
    if not isinstance(doc, Mapping):
        raise ValueError(f"a layers document must be a dict, got {type(doc).__name__}")  # noqa: TRY004 (schema error)
    schema = doc.get("schema")
    if schema not in SCHEMAS_LAYERS:
        raise ValueError(f"not a layers document: schema is {schema!r}, expected one of {SCHEMAS_LAYERS!r}")
    raw = doc.get("layers")
    if not isinstance(raw, (list, tuple)):
        raise ValueError(f"malformed {SCHEMA_LAYERS} document: 'layers' must be a list, got {type(raw).__name__}")  # noqa: TRY004
    layers = []
    for pos, L in enumerate(raw):
        if not isinstance(L, Mapping):
            raise ValueError(f"malformed {SCHEMA_LAYERS} document: layer {pos} is not an object")  # noqa: TRY004
        try:
            o = np.asarray(L.get("origin"), dtype=np.float64).reshape(3)
            n = np.asarray(L.get("normal"), dtype=np.float64).reshape(3)
        except (ValueError, TypeError):
            continue
        nn = float(np.linalg.norm(n))
        if not (np.isfinite(o).all() and np.isfinite(nn) and nn > 0):
            continue
        idx = L.get("index", pos)
        layers.append(_Layer(pos=pos, index=int(idx) if isinstance(idx, (int, float)) else pos,
                             origin=o, normal=n / nn,
                             raw=L))
    return layers


def _below(layers: list[_Layer], j: int) -> tuple[np.ndarray, np.ndarray]:
    """(p₀, n₀): the plane under layer ``j`` of ``layers`` (the plate for the first)."""
    if j <= 0:
        return np.zeros(3), np.array([0.0, 0.0, 1.0])
    return layers[j - 1].origin, layers[j - 1].normal


def _thickness(x: np.ndarray, n: np.ndarray, p0: np.ndarray, n0: np.ndarray) -> np.ndarray:
    """Local build thickness k (mm) at plate-frame points ``x`` (…, 3) of a layer with direction ``n``."""
    den = float(n @ n0)
    if abs(den) < _EPS:
        return np.full(x.shape[:-1], np.nan)
    return ((x - p0) @ n0) / den


# --------------------------------------------------------------------------- figures
def _figure(size_px: Sequence[int], dpi: int) -> Figure:
    w, h = int(size_px[0]), int(size_px[1])
    if w < 16 or h < 16:
        raise ValueError(f"size_px must be at least 16×16 pixels, got {size_px!r}")
    fig = Figure(figsize=(w / dpi, h / dpi), dpi=dpi, layout="constrained", facecolor="white")
    FigureCanvasAgg(fig)
    return fig


def _save(fig: Figure, path: Path, dpi: int) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, format="png", dpi=dpi, facecolor="white", metadata={"Software": None})
    return path


def _placeholder(ax, text: str) -> None:
    ax.text(0.5, 0.5, text, ha="center", va="center", transform=ax.transAxes, fontsize=12, color="0.35")
    ax.set_xticks([])
    ax.set_yticks([])


def _subsample(n: int, limit: int) -> np.ndarray:
    """Indices 0..n-1 thinned to at most ``limit``, always keeping the first and the last."""
    if n <= limit:
        return np.arange(n)
    return np.unique(np.round(np.linspace(0, n - 1, limit)).astype(int))


# --------------------------------------------------------------------------- 1. layer stack
def render_layer_stack(layers_doc: dict, path: Path, size_px=(900, 700), dpi: int = 100,
                       *, _layers: list | None = None) -> Path:
    """Side views (X–Z and Y–Z, plate frame, mm) of the layers' outer region contours.

    Each contour is drawn as a line coloured by its layer's tilt from +Z (degrees); the
    layer origins are drawn as a thin black path and the plate as a grey line at z = 0.
    At most 240 layers and 160 points per contour are drawn (evenly subsampled).

    Parameters
    ----------
    layers_doc : dict
        A ``hollowprint.layers/1`` document.
    path : Path
        PNG file to write.
    size_px : (int, int)
        Image width and height in pixels.
    dpi : int
        Dots per inch (sets font and line scale relative to the pixel size).

    Returns
    -------
    Path
        ``path``.
    """
    layers = _parse(layers_doc) if _layers is None else _layers
    fig = _figure(size_px, dpi)
    axes = fig.subplots(1, 2, sharey=True)
    drawn = [layers[i] for i in _subsample(len(layers), _MAX_STACK_LAYERS)]
    segs: list[np.ndarray] = []
    tilts: list[float] = []
    for L in drawn:
        for outer, _holes in L.region:
            step = max(1, math.ceil(len(outer) / _MAX_LOOP_POINTS))
            loop = outer[::step]
            segs.append(np.vstack([loop, loop[:1]]))
            tilts.append(L.tilt_deg)
    all_tilt = [L.tilt_deg for L in layers]
    tmax = max(all_tilt, default=0.0)
    norm = Normalize(vmin=0.0, vmax=max(tmax, 1.0))
    cmap = colormaps[_TILT_CMAP]
    if not segs:
        for ax in axes:
            _placeholder(ax, "no layers" if not layers else "no contours")
    else:
        origins = np.array([L.origin for L in layers])
        lims = _stack_limits(segs, origins)
        for ax, (c, name) in zip(axes, ((0, "x"), (1, "y"))):
            lc = LineCollection([s[:, [c, 2]] for s in segs], array=np.asarray(tilts), cmap=cmap, norm=norm,
                                linewidths=0.6)
            ax.add_collection(lc)
            ax.plot(origins[:, c], origins[:, 2], color="k", lw=0.8, alpha=0.7, label="layer origins")
            ax.axhline(0.0, color="0.5", lw=1.0)
            ax.set_xlim(*lims[c])
            ax.set_ylim(*lims[2])
            ax.set_aspect("equal", adjustable="box")       # the panels' widths follow the data, no limit is cut
            ax.set_xlabel(f"{name} (mm)")
            ax.set_title(f"{name.upper()}–Z view")
            ax.grid(True, lw=0.3, alpha=0.5)
        axes[0].set_ylabel("z (mm)")
        axes[0].legend(loc="upper left", fontsize=8, frameon=False)
    sm = fig.colorbar(_mappable(cmap, norm), ax=list(axes), shrink=0.85)
    sm.set_label("tilt from +Z (°)")
    sub = "" if len(drawn) == len(layers) else f", {len(drawn)} drawn"
    fig.suptitle(f"layer stack: {len(layers)} layers{sub}, max tilt {tmax:.1f}°")
    return _save(fig, path, dpi)


def _stack_limits(segs: list[np.ndarray], origins: np.ndarray, pad: float = 0.04) -> list[tuple[float, float]]:
    """x, y and z limits holding every contour point, every layer origin and the plate (z = 0),
    padded by ``pad`` of the largest span (equal margins in the equal-aspect views)."""
    pts = np.vstack(segs + [origins[:, :3]])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    lo[2], hi[2] = min(lo[2], 0.0), max(hi[2], 0.0)
    m = pad * max(float((hi - lo).max()), 1.0)
    return [(float(lo[i] - m), float(hi[i] + m)) for i in range(3)]


def _mappable(cmap, norm) -> ScalarMappable:
    sm = ScalarMappable(norm=norm, cmap=cmap)
    sm.set_array([])
    return sm


# --------------------------------------------------------------------------- 2. thickness map
def _k_range(layers: list[_Layer], j: int) -> tuple[float, float] | None:
    """(k_min, k_max) in mm over layer ``j``'s material vertices, or None without material."""
    L = layers[j]
    if not L.material:
        return None
    pts = np.vstack([np.vstack([o, *h]) for o, h in L.material])
    k = _thickness(pts, L.normal, *_below(layers, j))
    k = k[np.isfinite(k)]
    if not len(k):
        return None
    return float(k.min()), float(k.max())


def render_thickness(layers_doc: dict, path: Path, layer: int | None = None, toolpath=None,
                     size_px=(900, 700), dpi: int = 100, *, _layers: list | None = None) -> Path:
    """Local build thickness map k (mm) of one layer, in its 2-D plane frame (u, v), mm.

    k(x) = ((x − p₀)·n₀)/(n·n₀) with (p₀, n₀) the previous layer's plane (the plate for the
    first layer) is linear over the plane; it is sampled on a regular grid clipped to the
    layer's material polygon (holes excluded) and drawn with the material outline.

    Parameters
    ----------
    layers_doc : dict
        A ``hollowprint.layers/1`` document.
    path : Path
        PNG file to write.
    layer : int, optional
        Position of the layer in ``layers_doc['layers']`` (negative counts from the end).
        Default: the layer with material whose thickness range k_max − k_min is largest
        (the first such layer on ties).
    toolpath : planner.toolpath_model.Toolpath, optional
        If given, the chosen layer's ``PRINT`` moves (matched on the layer's ``index``) are
        overlaid as thin lines.
    size_px, dpi
        Image size in pixels and dots per inch.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    ValueError
        If ``layer`` is out of range, or the document has the wrong schema.
    """
    layers = _parse(layers_doc) if _layers is None else _layers
    fig = _figure(size_px, dpi)
    ax = fig.subplots()
    n_doc = len(layers_doc.get("layers", []))
    j = None
    if layer is not None:
        lp = int(layer)
        if not -n_doc <= lp < n_doc:
            raise ValueError(f"thickness layer {layer} is out of range: the plan has {n_doc} layers")
        lp %= n_doc
        j = next((i for i, L in enumerate(layers) if L.pos == lp), None)
        if j is None:
            _placeholder(ax, f"layer {lp} has no usable plane")
            fig.suptitle(f"local build thickness, layer {lp}")
            return _save(fig, path, dpi)
        rng = _k_range(layers, j)
    else:
        # the document's thickness field is the range over the material (SPEC §3b); compute
        # it from the vertices only where it is missing
        best = -1.0
        for i, Li in enumerate(layers):
            if not Li.has("material"):
                continue
            r = Li.doc_thickness() or _k_range(layers, i)
            if r is not None and r[1] - r[0] > best + 1e-12:
                best, j = r[1] - r[0], i
        rng = _k_range(layers, j) if j is not None else None
    if j is None:
        _placeholder(ax, "no layers" if not layers else "no layer has material")
        fig.suptitle("local build thickness")
        return _save(fig, path, dpi)
    L = layers[j]
    mat = L.polygon_2d("material")
    if mat.is_empty or rng is None:
        _placeholder(ax, f"layer {L.index} has no material")
        fig.suptitle(f"local build thickness, layer {L.index}")
        return _save(fig, path, dpi)

    p0, n0 = _below(layers, j)
    u, v = L.frame
    # k(a, b) = ((p − p0)·n0 + a u·n0 + b v·n0) / (n·n0): linear in the plane frame
    den = float(L.normal @ n0)
    c0, ca, cb = float((L.origin - p0) @ n0) / den, float(u @ n0) / den, float(v @ n0) / den
    x0, y0, x1, y1 = mat.bounds
    span = max(x1 - x0, y1 - y0, 1e-9)
    h = span / _GRID
    xs = np.arange(x0 - h, x1 + 2 * h, h)
    ys = np.arange(y0 - h, y1 + 2 * h, h)
    gx, gy = np.meshgrid(xs, ys)
    shapely.prepare(mat)
    inside = shapely.contains_xy(mat, gx, gy)
    k = np.ma.masked_array(c0 + ca * gx + cb * gy, mask=~inside)
    kmin, kmax = rng
    pad = max(1e-3, 1e-3 * abs(kmax)) if kmax - kmin < 1e-6 else 0.0
    norm = Normalize(vmin=kmin - pad, vmax=kmax + pad)
    im = ax.imshow(k, origin="lower", extent=(xs[0] - h / 2, xs[-1] + h / 2, ys[0] - h / 2, ys[-1] + h / 2),
                   cmap=_THICK_CMAP, norm=norm, interpolation="nearest")
    outline = []
    for p in shapely.get_parts(mat):
        outline.append(np.asarray(p.exterior.coords))
        outline.extend(np.asarray(r.coords) for r in p.interiors)
    ax.add_collection(LineCollection(outline, colors="k", linewidths=0.8))
    if toolpath is not None:
        segs = _print_moves_2d(toolpath, L)
        if len(segs):
            ax.add_collection(LineCollection(segs, colors=TOOLPATH_COLOUR, linewidths=0.5,
                                             label=f"PRINT moves ({len(segs)})"))
    ax.plot([0.0], [0.0], "+", color="k", ms=8, label="layer origin p")
    ax.set_aspect("equal")
    ax.set_xlim(x0 - 0.05 * span, x1 + 0.05 * span)
    ax.set_ylim(y0 - 0.05 * span, y1 + 0.05 * span)
    ax.set_xlabel("u (mm, layer plane frame)")
    ax.set_ylabel("v (mm, layer plane frame)")
    ax.legend(loc="upper right", fontsize=8, frameon=False)
    cb = fig.colorbar(im, ax=ax, shrink=0.9)
    cb.set_label("local build thickness k (mm)")
    fig.suptitle(f"layer {L.index} of {n_doc} (tilt {L.tilt_deg:.1f}°): k = {kmin:.3f} – {kmax:.3f} mm "
                 f"(range {kmax - kmin:.3f} mm)")
    return _save(fig, path, dpi)


def _print_moves_2d(toolpath, L: _Layer) -> np.ndarray:
    """(s, 2, 2) PRINT-move segments of layer ``L`` in its plane frame (mm)."""
    from .toolpath_model import Move
    pos = np.asarray(toolpath.pos, dtype=np.float64).reshape(-1, 3)
    if len(pos) < 2:
        return np.zeros((0, 2, 2))
    sel = np.flatnonzero((np.asarray(toolpath.kind) == int(Move.PRINT)) & (np.asarray(toolpath.layer) == L.index))
    sel = sel[sel > 0]
    if not len(sel):
        return np.zeros((0, 2, 2))
    a, b = L.to_2d(pos[sel - 1]), L.to_2d(pos[sel])
    return np.stack([a, b], axis=1)


# --------------------------------------------------------------------------- 3. hollow section
def section_plane(layers_doc: dict, direction=None) -> tuple[np.ndarray, np.ndarray]:
    """The vertical cut plane of the hollow section.

    Parameters
    ----------
    layers_doc : dict
        A ``hollowprint.layers/1`` document.
    direction : (float, float), optional
        Horizontal direction (x, y) the plane contains. Default: the main horizontal
        direction of the layer origins' path (its principal axis in x–y, pointing from the
        first origin towards the last), or +X if the origins barely move horizontally.

    Returns
    -------
    centre : (3,) ndarray
        Centroid of the layer origins (plate frame, mm; zeros without layers).
    d : (3,) ndarray
        Unit horizontal direction (d_z = 0) in the plane; the plane contains +Z and d.
    """
    return _section_plane(_parse(layers_doc), direction)


def _section_plane(layers: list[_Layer], direction=None) -> tuple[np.ndarray, np.ndarray]:
    origins = np.array([L.origin for L in layers]).reshape(-1, 3)
    centre = origins.mean(axis=0) if len(origins) else np.zeros(3)
    if direction is not None:
        d = np.array([float(direction[0]), float(direction[1]), 0.0])
        nd = np.linalg.norm(d)
        if not np.isfinite(nd) or nd < _EPS:
            raise ValueError(f"section direction must be a non-zero horizontal vector, got {direction!r}")
        return centre, d / nd
    d = np.array([1.0, 0.0, 0.0])
    if len(origins) >= 2:
        xy = origins[:, :2] - centre[:2]
        _, s, vt = np.linalg.svd(xy, full_matrices=False)
        if s[0] > 1e-3 * math.sqrt(len(xy)):          # rms spread of at least ~1 µm
            d = np.array([vt[0, 0], vt[0, 1], 0.0])
            trend = (origins[-1, :2] - origins[0, :2]) @ d[:2]
            if trend < 0 or (abs(trend) < 1e-9 and (d[0] < 0 or (d[0] == 0 and d[1] < 0))):
                d = -d
    return centre, d / np.linalg.norm(d)


def _intervals(geom, q: np.ndarray, t: np.ndarray) -> list[tuple[float, float]]:
    """Parameter intervals [s0, s1] (mm along ``t`` from ``q``) of the line pieces of ``geom``."""
    out = []
    for g in shapely.get_parts(geom):
        if isinstance(g, shapely.LineString) and not g.is_empty:
            s = (np.asarray(g.coords) - q) @ t
            lo, hi = float(s.min()), float(s.max())
            if hi - lo > _MIN_PIECE:
                out.append((lo, hi))
    return out


def _merge(iv: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Union of intervals, sorted, touching pieces joined."""
    out: list[list[float]] = []
    for lo, hi in sorted(iv):
        if out and lo <= out[-1][1] + _MIN_PIECE:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append([lo, hi])
    return [(a, b) for a, b in out]


def _intersect(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Intersection of two sorted disjoint interval lists; slivers dropped."""
    out = []
    for lo, hi in a:
        for blo, bhi in b:
            x, y = max(lo, blo), min(hi, bhi)
            if y - x > _MIN_PIECE:
                out.append((x, y))
    return sorted(out)


def _subtract(a: list[tuple[float, float]], b: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Sorted disjoint intervals ``a`` minus sorted disjoint intervals ``b``; slivers dropped."""
    out = []
    for lo, hi in a:
        cur = lo
        for blo, bhi in b:
            if bhi <= cur or blo >= hi:
                continue
            if blo > cur:
                out.append((cur, blo))
            cur = max(cur, bhi)
            if cur >= hi:
                break
        if cur < hi:
            out.append((cur, hi))
    return [(x, y) for x, y in out if y - x > _MIN_PIECE]


def render_hollow_section(layers_doc: dict, path: Path, direction=None, size_px=(900, 700), dpi: int = 100,
                          *, _layers: list | None = None) -> Path:
    """Vertical cross-section of the layer stack: printed material dark, hollow light.

    The cut plane contains +Z and a horizontal direction d through the centroid c of the
    layer origins (see :func:`section_plane`). Each layer plane meets it in a line; the
    pieces of that line inside the layer's material polygon and inside region − material
    are drawn as bands reaching down (along −n) to the plane below, i.e. the layer's slab
    cut by the line. Axes: h = (x − c)·d (mm) and z (mm). At most 700 layers are drawn;
    with more, each drawn band reaches down to the previous drawn layer's plane.

    Parameters
    ----------
    layers_doc : dict
        A ``hollowprint.layers/1`` document.
    path : Path
        PNG file to write.
    direction : (float, float), optional
        Horizontal direction of the cut plane (default: see :func:`section_plane`).
    size_px, dpi
        Image size in pixels and dots per inch.

    Returns
    -------
    Path
        ``path``.
    """
    layers = _parse(layers_doc) if _layers is None else _layers
    fig = _figure(size_px, dpi)
    ax = fig.subplots()
    centre, d = _section_plane(layers, direction)
    m = np.array([-d[1], d[0], 0.0])               # normal of the cut plane
    drawn = [layers[i] for i in _subsample(len(layers), _MAX_SECTION_LAYERS)]

    lines, frames, regions, mats, keep = [], [], [], [], []
    for L in drawn:
        if not L.has("region") and not L.has("material"):
            continue
        u, v = L.frame
        al, be = float(m @ u), float(m @ v)        # cut plane in the layer frame: al·a + be·b = ga
        nrm = al * al + be * be
        if nrm < 1e-10:                            # layer plane parallel to the cut plane
            continue
        ga = float(m @ (centre - L.origin))
        reg = L.polygon_2d("region")
        mat = L.polygon_2d("material")
        env = reg if not reg.is_empty else mat
        if env.is_empty:
            continue
        q = np.array([al, be]) * (ga / nrm)       # foot of the line, layer frame (mm)
        t = np.array([-be, al]) / math.sqrt(nrm)   # unit direction of the line, layer frame
        b = env.bounds
        r = math.hypot(b[2] - b[0], b[3] - b[1]) + math.hypot(*(q - np.array(b[:2]))) + 1.0
        lines.append(shapely.LineString([q - r * t, q + r * t]))
        frames.append((q, t))
        regions.append(reg)
        mats.append(mat)
        keep.append(L)

    quads_m, quads_h = [], []
    if keep:
        lines_a = np.array(lines, dtype=object)
        sec_r = shapely.intersection(lines_a, np.array(regions, dtype=object))
        sec_m = shapely.intersection(lines_a, np.array(mats, dtype=object))
        idx = {id(L): i for i, L in enumerate(drawn)}
        for L, (q, t), gr, gm in zip(keep, frames, sec_r, sec_m):
            # 1-D along the line: hollow = region intervals minus material intervals (exact,
            # no polygon difference and so no boundary slivers)
            iv_r = _merge(_intervals(gr, q, t))
            iv_m = _merge(_intervals(gm, q, t))
            if iv_r:                               # material lies inside the region
                iv_m = _intersect(iv_r, iv_m)
            p0, n0 = _below(drawn, idx[id(L)])
            for ivs, acc in ((iv_m, quads_m), (_subtract(iv_r, iv_m), quads_h)):
                for s0, s1 in ivs:
                    top = L.to_3d(np.array([q + s0 * t, q + s1 * t]))
                    k = _thickness(top, L.normal, p0, n0)
                    if not np.isfinite(k).all():
                        continue
                    bot = top - k[:, None] * L.normal
                    quad = np.vstack([top, bot[::-1]])
                    acc.append(np.column_stack([(quad - centre) @ d, quad[:, 2]]))

    def area(qs):
        return float(sum(0.5 * abs(np.dot(q[:, 0], np.roll(q[:, 1], -1)) - np.dot(q[:, 1], np.roll(q[:, 0], -1)))
                         for q in qs))

    a_m, a_h = area(quads_m), area(quads_h)
    if not quads_m and not quads_h:
        _placeholder(ax, "no layers" if not layers else "the cut plane misses every layer")
    else:
        for qs, col in ((quads_h, HOLLOW_COLOUR), (quads_m, MATERIAL_COLOUR)):
            if qs:
                ax.add_collection(PolyCollection(qs, facecolors=col, edgecolors=col, linewidths=0.3))
        ax.axhline(0.0, color="0.5", lw=1.0)
        ax.autoscale_view()
        ax.set_aspect("equal", adjustable="datalim")
        handles = [Patch(color=MATERIAL_COLOUR, label="material M(S)")] if quads_m else []
        if quads_h:                                # a solid plan shows no hollow colour at all
            handles.append(Patch(color=HOLLOW_COLOUR, label="hollow R(S) − M(S)"))
        ax.legend(handles=handles, loc="upper left", fontsize=8, frameon=False)
        ax.grid(True, lw=0.3, alpha=0.5)
    dd, cc = np.round(d, 2) + 0.0, np.round(centre, 1) + 0.0     # + 0.0: no "-0.00" in labels
    ax.set_xlabel(f"h along d = ({dd[0]:.2f}, {dd[1]:.2f}, 0) from ({cc[0]:.1f}, {cc[1]:.1f}) (mm)")
    ax.set_ylabel("z (mm)")
    solid = a_m + a_h
    share = f" ({100.0 * a_m / solid:.0f} %)" if solid > 0 else ""
    fig.suptitle(f"vertical section: solid {_area_str(solid)} mm², material {_area_str(a_m)} mm²{share}")
    return _save(fig, path, dpi)


def _area_str(a: float) -> str:
    return f"{a:.0f}" if a >= 100 else f"{a:.3g}"


# --------------------------------------------------------------------------- all three
def render_previews(layers_doc: dict, out_dir: Path, toolpath=None, size_px=(900, 700), dpi: int = 100,
                    *, thickness_layer: int | None = None, section_direction=None) -> dict[str, Path]:
    """Write the three preview PNGs of a plan into ``out_dir``.

    Parameters
    ----------
    layers_doc : dict
        A ``hollowprint.layers/1`` document (SPEC §3b): plate frame, mm.
    out_dir : Path
        Directory to write into (created if missing).
    toolpath : planner.toolpath_model.Toolpath, optional
        Overlay the thickness layer's ``PRINT`` moves on the thickness map.
    size_px : (int, int)
        Width and height of each image in pixels.
    dpi : int
        Dots per inch (font and line scale).
    thickness_layer : int, optional
        Position in ``layers_doc['layers']`` of the layer whose thickness map is drawn
        (default: the largest thickness range, see :func:`render_thickness`).
    section_direction : (float, float), optional
        Horizontal direction of the hollow section's cut plane (see :func:`section_plane`).

    Returns
    -------
    dict[str, Path]
        ``{"layers": .../preview_layers.png, "thickness": .../preview_thickness.png,
        "hollow": .../preview_hollow.png}``.

    Raises
    ------
    ValueError
        If the document does not have schema ``hollowprint.layers/1`` (or its ``layers`` is
        not a list of objects), ``size_px`` is tiny or ``thickness_layer`` is out of range.
    """
    layers = _parse(layers_doc)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return {
        "layers": render_layer_stack(layers_doc, out / FILES["layers"], size_px, dpi, _layers=layers),
        "thickness": render_thickness(layers_doc, out / FILES["thickness"], thickness_layer, toolpath, size_px, dpi,
                                      _layers=layers),
        "hollow": render_hollow_section(layers_doc, out / FILES["hollow"], section_direction, size_px, dpi,
                                        _layers=layers),
    }
