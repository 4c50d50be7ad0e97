"""Reading mesh files safely: STL (ASCII/binary), OBJ, PLY, OFF, 3MF.

Only bytes are parsed; the file name serves to pick the format. Nothing here touches
the filesystem beyond reading the given path, and every failure of the parsers becomes an
:class:`~planner.errors.UnreadableMesh` or :class:`~planner.errors.EmptyMesh`.

3MF files are ZIP archives, so they are checked before trimesh sees them (a zip bomb must
not cost memory or time): see :func:`verified_3mf` for the limits. trimesh then parses an
uncompressed copy holding only the verified model parts.
"""
from __future__ import annotations

import io
import logging
import re
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

from .errors import ArchiveRejected, EmptyMesh, TooManyFaces, UnreadableMesh

FORMATS = ("stl", "obj", "ply", "off", "3mf")

MiB = 1024 * 1024

# --- 3MF (ZIP) limits -----------------------------------------------------------------
#: most entries (files) a 3MF archive may hold
MAX_3MF_ENTRIES = 1000
#: largest total uncompressed size the archive's members may declare
MAX_3MF_UNCOMPRESSED = 512 * MiB
#: the declared total may also not exceed this multiple of the archive's own size ...
MAX_3MF_RATIO = 100
#: ... unless it is below this (small archives cost little whatever their ratio; a tiny
#: 3MF of a regular mesh legitimately compresses well beyond 100:1)
MAX_3MF_RATIO_EXEMPT = 16 * MiB
#: a single member compressed more than this ratio ...
MAX_3MF_MEMBER_RATIO = 200
#: ... is rejected when it declares more than this (deflate's limit is ~1032:1; XML of
#: coordinates compresses 3-20:1, so > 200:1 on > 10 MiB is a bomb, not a mesh)
MAX_3MF_MEMBER_RATIO_SIZE = 10 * MiB
#: largest central directory parsed (zipfile builds one object per entry before we can
#: count them; 1000 entries with long names need < 1 MiB)
MAX_3MF_CENTRAL_DIRECTORY = 1 * MiB
#: ZIP compression methods allowed: stored and deflate, the only ones the 3MF (OPC) spec
#: permits. bzip2/LZMA are refused because zipfile decompresses them without an output
#: bound per read, so a lying size header could still expand a small chunk into gigabytes.
_3MF_METHODS = {zipfile.ZIP_STORED: "stored", zipfile.ZIP_DEFLATED: "deflate"}
_READ_CHUNK = 1 * MiB
_ROOT_MODEL = "3d/3dmodel.model"        # what trimesh's loader looks for (case-insensitive)
_DRIVE = re.compile(r"^[A-Za-z]:")
_XML_DECL = re.compile(rb"\s*<\?xml\s")
_XML_ENCODING = re.compile(rb"""\bencoding\s*=\s*["']([^"']*)["']""")

# trimesh logs parser chatter at WARNING; our own report says what matters.
logging.getLogger("trimesh").setLevel(logging.ERROR)


@dataclass(frozen=True)
class RawMesh:
    """Vertices (n, 3) float64 and faces (m, 3) int64 exactly as read (no merging)."""

    vertices: np.ndarray
    faces: np.ndarray
    file_format: str


def detect_format(name: str, data: bytes) -> str:
    ext = Path(name).suffix.lower().lstrip(".")
    if ext in FORMATS:
        return ext
    head = data[:512].lstrip().lower()
    if head.startswith(b"solid") or len(data) >= 84 and _plausible_binary_stl(data):
        return "stl"
    if head.startswith(b"ply"):
        return "ply"
    if head.startswith(b"off"):
        return "off"
    if data[:2] == b"PK":
        return "3mf"
    raise UnreadableMesh(
        f"cannot tell the format of {Path(name).name!r}: use one of {', '.join(FORMATS)}",
        filename=Path(name).name)


def _plausible_binary_stl(data: bytes) -> bool:
    n = int.from_bytes(data[80:84], "little")
    return 84 + 50 * n == len(data)


#: most build items and objects a 3MF may declare (trimesh's loader is quadratic in items:
#: 20,000 of them cost a minute of CPU)
MAX_3MF_ITEMS = 1000
MAX_3MF_OBJECTS = 1000


def count_faces(fmt: str, data: bytes) -> int:
    """The triangles a file declares, read from its bytes without building any array (a bound
    checked before parsing, so a file over ``max_faces`` costs no memory): the binary STL header,
    ASCII STL facets, OBJ face lines, the PLY and OFF headers' face counts, 3MF ``<triangle``
    elements. Polygons with more corners become more triangles; this counts polygons, so it
    never exceeds the triangulated count."""
    if fmt == "stl":
        if data.lstrip()[:5].lower() == b"solid" and b"facet" in data[:4096]:
            return data.count(b"facet normal")
        return struct.unpack_from("<I", data, 80)[0] if len(data) >= 84 else 0
    if fmt == "obj":
        return data.count(b"\nf ") + data.startswith(b"f ")
    if fmt == "ply":
        m = re.search(rb"element\s+face\s+(\d+)", data[:4096])
        return int(m.group(1)) if m else 0
    if fmt == "off":
        head = [ln for ln in data[:4096].splitlines() if ln.strip() and not ln.lstrip().startswith(b"#")]
        for ln in head[:2]:
            nums = ln.replace(b"OFF", b"").split()
            if len(nums) >= 2 and all(x.isdigit() for x in nums[:2]):
                return int(nums[1])
        return 0
    if fmt == "3mf":
        return data.count(b"<triangle ") + data.count(b"<triangle\t") + data.count(b"<triangle\n")
    return 0


def read_mesh_bytes(data: bytes, name: str, max_faces: int | None = None) -> RawMesh:
    """Parse ``data`` (the file's bytes) as the format ``name`` suggests. With ``max_faces``, a file
    declaring more triangles is refused (:class:`TooManyFaces`) before it is parsed."""
    if not data or not data.strip():
        raise EmptyMesh("the file is empty", filename=Path(name).name)
    fmt = detect_format(name, data)
    if fmt == "stl" and not data.lstrip().lower().startswith(b"solid") and not _plausible_binary_stl(data):
        raise UnreadableMesh("not a valid STL file: the binary header's triangle count does not match "
                             "the file size and it is not ASCII STL", filename=Path(name).name)
    if fmt == "3mf":
        data = verified_3mf(data, Path(name).name)
    if max_faces is not None:
        n = count_faces(fmt, data)
        if n > max_faces:
            raise TooManyFaces(f"the file declares {n} faces, more than the limit of {max_faces} (parameter "
                               "max_faces); it was not parsed", faces=int(n), limit=int(max_faces),
                               filename=Path(name).name)
    try:
        loaded = trimesh.load(io.BytesIO(data), file_type=fmt, force="mesh", process=False,
                              validate=False)
    except Exception as exc:  # parsers raise anything from ValueError to struct.error
        raise UnreadableMesh(f"cannot parse the file as {fmt.upper()}: {type(exc).__name__}: {exc}"[:400],
                             filename=Path(name).name, format=fmt) from None
    try:    # a parser may hand back ragged arrays (an OBJ line "v 1 2" has two coordinates)
        vertices = np.asarray(getattr(loaded, "vertices", np.zeros((0, 3))), dtype=np.float64).reshape(-1, 3)
        faces = np.asarray(getattr(loaded, "faces", np.zeros((0, 3))), dtype=np.int64)
        if faces.size == 0 or vertices.size == 0:
            raise EmptyMesh(f"the {fmt.upper()} file holds no triangles", filename=Path(name).name, format=fmt)
        faces = faces.reshape(-1, 3)
    except (ValueError, TypeError) as exc:
        raise UnreadableMesh(f"cannot parse the file as {fmt.upper()}: malformed vertices or faces ({exc})"[:400],
                             filename=Path(name).name, format=fmt) from None
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise UnreadableMesh("the file's faces refer to vertices that do not exist", format=fmt)
    return RawMesh(vertices=vertices, faces=faces, file_format=fmt)


def verified_3mf(data: bytes, filename: str = "") -> bytes:
    """Check a 3MF (ZIP) archive and return an uncompressed ZIP of its verified model parts.

    Refused with :class:`~planner.errors.ArchiveRejected` (code ``mesh_archive_rejected``),
    all from the central directory, before anything is decompressed:

    * a central directory larger than ``MAX_3MF_CENTRAL_DIRECTORY``, more than
      ``MAX_3MF_ENTRIES`` entries, or two entries with the same (case-folded) name;
    * a declared total uncompressed size above ``MAX_3MF_UNCOMPRESSED``, or above
      ``MAX_3MF_RATIO`` × the archive's size when it exceeds ``MAX_3MF_RATIO_EXEMPT``;
    * any member compressed more than ``MAX_3MF_MEMBER_RATIO``:1 that declares more than
      ``MAX_3MF_MEMBER_RATIO_SIZE``;
    * encrypted members, compression methods other than stored/deflate;
    * absolute member names (``/x``, ``\\x``, ``C:x``) or names with a ``..`` part.

    Then only the model parts (``*.model``) are decompressed, in chunks, with a byte counter
    against their declared sizes and the total cap (a lying header cannot make a read grow
    past them); a model part with a DTD (``<!DOCTYPE``/``<!ENTITY``: entity expansion,
    external entities) or not in UTF-8 is refused too. A file that is not a ZIP, a corrupt
    one, or one without ``3D/3dmodel.model`` is an :class:`~planner.errors.UnreadableMesh`.
    """
    if not data.startswith(b"PK"):
        raise UnreadableMesh("not a 3MF file: a 3MF is a ZIP archive and this file is not one",
                             filename=filename, format="3mf")
    cd_size, cd_entries = _central_directory(data, filename)
    if cd_size > MAX_3MF_CENTRAL_DIRECTORY:
        raise ArchiveRejected(f"the 3MF archive's directory is {cd_size} bytes, more than the limit of "
                              f"{MAX_3MF_CENTRAL_DIRECTORY} bytes", filename=filename, format="3mf")
    if cd_entries > MAX_3MF_ENTRIES:
        raise ArchiveRejected(f"the 3MF archive has {cd_entries} entries, more than the limit of {MAX_3MF_ENTRIES}",
                              filename=filename, format="3mf", entries=cd_entries)
    try:
        zf = zipfile.ZipFile(io.BytesIO(data))
        infos = zf.infolist()
    except (zipfile.BadZipFile, zipfile.LargeZipFile, ValueError, struct.error, EOFError, OSError,
            NotImplementedError, UnicodeDecodeError) as exc:
        raise UnreadableMesh(f"not a 3MF file: not a readable ZIP archive ({exc})"[:400],
                             filename=filename, format="3mf") from None
    with zf:
        _check_entries(infos, len(data), filename)
        allowed_total = _allowed_total(len(data))
        models = [i for i in infos if not i.is_dir() and i.filename.lower().endswith(".model")]
        if not any(_ROOT_MODEL in i.filename.lower() for i in models):
            raise UnreadableMesh("the 3MF archive holds no 3D model (no 3D/3dmodel.model part)",
                                 filename=filename, format="3mf")
        out = io.BytesIO()
        total = 0
        with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as plain:
            for info in models:
                buf = _read_member(zf, info, allowed_total - total, filename)
                total += len(buf)
                _check_xml(buf, info.filename, filename)
                plain.writestr(info.filename, buf)
                del buf
    return out.getvalue()


def _central_directory(data: bytes, filename: str) -> tuple[int, int]:
    """(size, entry count) of the central directory, from the end records (ZIP64 too).

    Found the way :mod:`zipfile` finds it (a comment-less end record first, else the last
    signature in the final 64 KiB); where a ZIP64 record could apply, the larger values win,
    so the limits hold whichever record zipfile then trusts.
    """
    if data[-22:-18] == b"PK\x05\x06" and data[-2:] == b"\x00\x00":
        pos = len(data) - 22
    else:
        pos = data.rfind(b"PK\x05\x06", max(0, len(data) - 65536 - 22))
    if pos < 0 or len(data) - pos < 22:
        raise UnreadableMesh("not a 3MF file: a 3MF is a ZIP archive and this file is not one "
                             "(no end of central directory)", filename=filename, format="3mf")
    entries, size = struct.unpack_from("<HI", data, pos + 10)
    if pos >= 20 and data[pos - 20:pos - 16] == b"PK\x06\x07":
        (z64_at,) = struct.unpack_from("<Q", data, pos - 12)
        for z64 in (pos - 20 - 56, z64_at):
            if 0 <= z64 and z64 + 56 <= len(data) and data[z64:z64 + 4] == b"PK\x06\x06":
                e64, s64 = struct.unpack_from("<QQ", data, z64 + 32)
                entries, size = max(entries, e64), max(size, s64)
    return int(size), int(entries)


def _check_entries(infos: list[zipfile.ZipInfo], archive_size: int, filename: str) -> None:
    def rejected(msg: str, **kw) -> ArchiveRejected:
        return ArchiveRejected(f"the 3MF archive is refused: {msg}", filename=filename, format="3mf", **kw)

    if len(infos) > MAX_3MF_ENTRIES:
        raise rejected(f"{len(infos)} entries, more than the limit of {MAX_3MF_ENTRIES}", entries=len(infos))
    seen: set[str] = set()
    total = 0
    for info in infos:
        name = info.filename
        shown = name[:80]
        parts = re.split(r"[/\\]", name)
        if name.startswith(("/", "\\")) or _DRIVE.match(name):
            raise rejected(f"member {shown!r} has an absolute path", member=shown)
        if ".." in parts:
            raise rejected(f"member {shown!r} has a '..' path component", member=shown)
        key = name.casefold()
        if key in seen:
            raise rejected(f"member {shown!r} appears twice", member=shown)
        seen.add(key)
        if info.flag_bits & 0x41:                  # bit 0: encrypted, bit 6: strong encryption
            raise rejected(f"member {shown!r} is encrypted", member=shown)
        if info.compress_type not in _3MF_METHODS:
            raise rejected(f"member {shown!r} uses compression method {info.compress_type} "
                           "(3MF allows only stored and deflate)", member=shown)
        ratio = info.file_size / max(info.compress_size, 1)
        if ratio > MAX_3MF_MEMBER_RATIO and info.file_size > MAX_3MF_MEMBER_RATIO_SIZE:
            raise rejected(f"member {shown!r} declares {info.file_size / MiB:.0f} MiB compressed {ratio:.0f}:1 "
                           f"(limit {MAX_3MF_MEMBER_RATIO}:1 above {MAX_3MF_MEMBER_RATIO_SIZE // MiB} MiB): "
                           "a zip bomb", member=shown, declared=info.file_size)
        total += info.file_size
    if total > MAX_3MF_UNCOMPRESSED:
        raise rejected(f"its members declare {total / MiB:.0f} MiB uncompressed, more than the limit of "
                       f"{MAX_3MF_UNCOMPRESSED // MiB} MiB", declared=total)
    if total > _allowed_total(archive_size):
        raise rejected(f"its members declare {total / MiB:.0f} MiB uncompressed, {total / max(archive_size, 1):.0f} "
                       f"times the archive's size (limit {MAX_3MF_RATIO}×)", declared=total)


def _allowed_total(archive_size: int) -> int:
    return min(MAX_3MF_UNCOMPRESSED, max(MAX_3MF_RATIO * archive_size, MAX_3MF_RATIO_EXEMPT))


def _read_member(zf: zipfile.ZipFile, info: zipfile.ZipInfo, budget: int, filename: str) -> bytes:
    """The member's bytes, read in chunks; refused beyond its declared size or ``budget``."""
    limit = min(info.file_size, budget)
    chunks: list[bytes] = []
    count = 0
    try:
        with zf.open(info) as fh:
            while True:
                chunk = fh.read(_READ_CHUNK)
                if not chunk:
                    break
                count += len(chunk)
                if count > limit:
                    raise ArchiveRejected(f"the 3MF archive is refused: member {info.filename[:80]!r} decompresses "
                                          "to more than its declared size or the archive's limit",
                                          filename=filename, format="3mf", member=info.filename[:80])
                chunks.append(chunk)
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError, NotImplementedError, struct.error) as exc:
        raise UnreadableMesh(f"the 3MF archive is corrupt: member {info.filename[:80]!r}: {exc}"[:400],
                             filename=filename, format="3mf") from None
    return b"".join(chunks)


_3MF_ITEM = re.compile(rb"<(?:[A-Za-z_][\w.-]*:)?item[\s/>]")
_3MF_OBJECT = re.compile(rb"<(?:[A-Za-z_][\w.-]*:)?object[\s/>]")


def _check_xml(buf: bytes, member: str, filename: str) -> None:
    # the byte search for a DTD below only holds for UTF-8: an XML declaration naming another
    # encoding (UTF-7 writes "<!" as "+ADwAIQ-") is refused as well
    encoding = b"utf-8"
    decl = _XML_DECL.match(buf, 3 if buf.startswith(b"\xef\xbb\xbf") else 0)
    if decl:
        end = buf.find(b"?>", decl.end())
        named = _XML_ENCODING.search(buf[decl.start():end if end >= 0 else decl.end()])
        encoding = named.group(1).lower() if named else encoding
    if buf[:2] in (b"\xff\xfe", b"\xfe\xff") or b"\x00" in buf[:4] or encoding not in (b"utf-8", b"utf8"):
        raise ArchiveRejected(f"the 3MF archive is refused: model part {member[:80]!r} is not UTF-8 XML",
                              filename=filename, format="3mf", member=member[:80])
    if b"<!DOCTYPE" in buf or b"<!ENTITY" in buf:
        raise ArchiveRejected(f"the 3MF archive is refused: model part {member[:80]!r} declares a DTD or "
                              "entities (not allowed in 3MF)", filename=filename, format="3mf", member=member[:80])
    for what, pattern, limit in (("build items", _3MF_ITEM, MAX_3MF_ITEMS), ("objects", _3MF_OBJECT, MAX_3MF_OBJECTS)):
        n = len(pattern.findall(buf))
        if n > limit:
            raise ArchiveRejected(f"the 3MF archive is refused: model part {member[:80]!r} declares {n} {what}, "
                                  f"more than the limit of {limit}", filename=filename, format="3mf",
                                  member=member[:80], count=n, limit=limit)


def read_mesh(path: str | Path, max_faces: int | None = None) -> tuple[RawMesh, bytes]:
    """Read a mesh file from disk. Returns the parsed mesh and the raw bytes (for sha256)."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as exc:
        raise UnreadableMesh(f"cannot read {p.name}: {exc.strerror or exc}", filename=p.name) from None
    return read_mesh_bytes(data, p.name, max_faces=max_faces), data
