"""Regenerate the bad-input corpus of tests/test_uploads.py: ``python tests/data/bad/make_corpus.py``.

Every file is deterministic (fixed seeds, fixed ZIP timestamps) and smaller than 200 kB;
``expected.json`` maps each file name to the error code :func:`service.uploads.check_mesh_upload`
must answer with (all under the default parameters). Running the script rewrites both.
"""
from __future__ import annotations

import io
import json
import struct
import sys
import zipfile
import zlib
from collections.abc import Callable
from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent
MiB = 1024 * 1024
_DATE = (2024, 1, 1, 0, 0, 0)                  # fixed ZIP timestamps: byte-identical output

_CONTENT_TYPES = (b'<?xml version="1.0" encoding="UTF-8"?>\n<Types xmlns="http://schemas.openxmlformats.org/'
                  b'package/2006/content-types"><Default Extension="model" ContentType="application/'
                  b'vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>')


def _box() -> trimesh.Trimesh:
    return trimesh.creation.box((10.0, 10.0, 10.0))


def _model_xml(mesh: trimesh.Trimesh) -> bytes:
    """A minimal 3MF model part of one mesh (what 3D/3dmodel.model holds)."""
    verts = "".join(f'<vertex x="{x:.6g}" y="{y:.6g}" z="{z:.6g}"/>' for x, y, z in mesh.vertices)
    tris = "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>' for a, b, c in mesh.faces)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<model unit="millimeter" '
            'xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources>'
            f'<object id="1" type="model"><mesh><vertices>{verts}</vertices><triangles>{tris}</triangles>'
            '</mesh></object></resources><build><item objectid="1"/></build></model>').encode()


def _zip(members: list[tuple[str, bytes]], method: int = zipfile.ZIP_DEFLATED) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", method) as zf:
        for name, payload in members:
            zf.writestr(zipfile.ZipInfo(name, _DATE), payload, compress_type=method)
    return out.getvalue()


def _valid_3mf_members() -> list[tuple[str, bytes]]:
    return [("[Content_Types].xml", _CONTENT_TYPES), ("3D/3dmodel.model", _model_xml(_box()))]


def _patch_headers(data: bytes, member: str, **fields: int) -> bytes:
    """Overwrite fields of ``member``'s local and central headers (to forge flags or sizes)."""
    buf = bytearray(data)
    raw = member.encode()
    offsets = {"flags": (6, 8, "<H"), "crc": (14, 16, "<I"), "compress_size": (18, 20, "<I"),
               "file_size": (22, 24, "<I")}
    for sig, name_at, which in ((b"PK\x03\x04", 30, 0), (b"PK\x01\x02", 46, 1)):
        pos = buf.find(sig)
        while pos >= 0:
            if bytes(buf[pos + name_at:pos + name_at + len(raw)]) == raw:
                for key, value in fields.items():
                    struct.pack_into(offsets[key][2], buf, pos + offsets[key][which], value)
            pos = buf.find(sig, pos + 4)
    return bytes(buf)


# --- the corpus ------------------------------------------------------------------------

def junk_stl() -> bytes:
    """Random bytes named .stl: neither ASCII nor a consistent binary STL."""
    return np.random.default_rng(1).bytes(4000)


def random_bin() -> bytes:
    """Random bytes with an unknown extension: nothing to sniff."""
    return np.random.default_rng(2).bytes(3000)


def empty_stl() -> bytes:
    return b""


def nan_ascii_stl() -> bytes:
    """ASCII STL of a cube with one corner at NaN."""
    text = trimesh.exchange.stl.export_stl_ascii(_box())
    first = text.index("vertex ")
    end = text.index("\n", first)
    return (text[:first] + "vertex nan 5 5" + text[end:]).encode()


def inf_binary_stl() -> bytes:
    """Binary STL of a cube with one corner at +inf."""
    m = _box()
    v = m.vertices.copy()
    v[0, 0] = np.inf
    with np.errstate(invalid="ignore"):                  # the exporter's face normals are NaN
        return trimesh.Trimesh(v, m.faces, process=False).export(file_type="stl")


def truncated_stl() -> bytes:
    """Binary STL cut off in the middle of a triangle (the header's count no longer fits)."""
    data = trimesh.creation.icosphere(subdivisions=2, radius=10).export(file_type="stl")
    return data[: len(data) // 2 + 7]


def missing_vertices_obj() -> bytes:
    """OBJ whose faces name vertices 9..12 of only 8."""
    m = _box()
    lines = [f"v {x:g} {y:g} {z:g}" for x, y, z in m.vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in m.faces[:10]]
    lines += ["f 9 10 11", "f 10 12 11"]
    return ("\n".join(lines) + "\n").encode()


def zip_bomb_3mf() -> bytes:
    """A 3MF whose model part is 160 MiB of zeros deflated (~1000:1) to ~160 kB: streamed into
    zipfile, never held in memory."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as zf:
        zf.writestr(zipfile.ZipInfo("[Content_Types].xml", _DATE), _CONTENT_TYPES, compress_type=zipfile.ZIP_DEFLATED)
        info = zipfile.ZipInfo("3D/3dmodel.model", _DATE)
        info.compress_type = zipfile.ZIP_DEFLATED
        info.file_size = 160 * MiB                 # announce the size: no ZIP64 needed
        zeros = bytes(MiB)
        with zf.open(info, "w") as fh:
            for _ in range(160):
                fh.write(zeros)
    return out.getvalue()


def zip_declares_1gib_3mf() -> bytes:
    """A small valid 3MF whose headers claim the model part is 1 GiB uncompressed."""
    data = _zip(_valid_3mf_members())
    return _patch_headers(data, "3D/3dmodel.model", file_size=1024 * MiB)


def zip_lying_size_3mf() -> bytes:
    """The model part is 8 MiB of zeros but its headers claim 2 kB (and the CRC of the
    whole): reading must stop at the declared size (a CRC error), never expand 8 MiB."""
    payload = bytes(8 * MiB)
    data = _zip([("[Content_Types].xml", _CONTENT_TYPES), ("3D/3dmodel.model", payload)])
    return _patch_headers(data, "3D/3dmodel.model", file_size=2048, crc=zlib.crc32(payload))


def dotdot_member_3mf() -> bytes:
    """A 3MF with a member named ../../evil.model (path traversal)."""
    return _zip(_valid_3mf_members() + [("../../evil.model", b"<x/>")])


def absolute_member_3mf() -> bytes:
    return _zip(_valid_3mf_members() + [("/etc/evil.model", b"<x/>")])


def encrypted_member_3mf() -> bytes:
    """The model part flagged as encrypted (ZIP general-purpose bit 0)."""
    return _patch_headers(_zip(_valid_3mf_members()), "3D/3dmodel.model", flags=0x1)


def bzip2_member_3mf() -> bytes:
    """The model part compressed with bzip2: not allowed in 3MF (and unbounded in zipfile)."""
    return _zip(_valid_3mf_members(), method=zipfile.ZIP_BZIP2)


def too_many_entries_3mf() -> bytes:
    members = _valid_3mf_members() + [(f"Metadata/m{i:04d}.txt", b"") for i in range(1000)]
    return _zip(members, method=zipfile.ZIP_STORED)


def xml_entities_3mf() -> bytes:
    """A model part with a DTD defining nested entities (billion laughs)."""
    dtd = ('<!DOCTYPE model [<!ENTITY a "aaaaaaaaaa">' + "".join(
        f'<!ENTITY {chr(98 + i)} "{("&" + chr(97 + i) + ";") * 10}">' for i in range(8)) + "]>\n")
    xml = _model_xml(_box()).decode().replace("\n", "\n" + dtd, 1).replace('unit="millimeter"', 'unit="&i;"')
    return _zip([("[Content_Types].xml", _CONTENT_TYPES), ("3D/3dmodel.model", xml.encode())])


def no_model_3mf() -> bytes:
    """A valid ZIP without 3D/3dmodel.model."""
    return _zip([("[Content_Types].xml", _CONTENT_TYPES), ("Metadata/thumbnail.txt", b"nothing here")])


def not_a_zip_3mf() -> bytes:
    return b"this is a plain text file pretending to be a 3MF\n" * 20


def bogus_header_ply() -> bytes:
    return (b"ply\nformat ascii 1.0\nelement vertex banana\nproperty float x\nproperty float y\n"
            b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")


def two_cubes_stl() -> bytes:
    a = trimesh.creation.box((10, 10, 10))
    b = trimesh.creation.box((10, 10, 10))
    b.apply_translation((30, 0, 0))
    return trimesh.util.concatenate([a, b]).export(file_type="stl")


def pinched_sphere_stl() -> bytes:
    """A closed sphere with two vertices two edges apart moved onto one point: the edges to
    their common neighbour coincide, each then shared by four faces (non-manifold)."""
    m = trimesh.creation.icosphere(subdivisions=1, radius=10)
    p = 0
    ring = set(m.vertex_neighbors[p])
    q = next(v for v in sorted(set().union(*(m.vertex_neighbors[r] for r in ring))) if v != p and v not in ring)
    v = m.vertices.copy()
    v[q] = v[p]
    return trimesh.Trimesh(v, m.faces, process=False).export(file_type="stl")


def flat_sheet_stl() -> bytes:
    """An open, flat square (two triangles): no volume once its rim is closed."""
    return trimesh.Trimesh([[0, 0, 0], [20, 0, 0], [20, 20, 0], [0, 20, 0]], [[0, 1, 2], [0, 2, 3]],
                           process=False).export(file_type="stl")


CORPUS: dict[str, tuple[Callable[[], bytes], str]] = {
    "junk.stl": (junk_stl, "mesh_unreadable"),
    "random.bin": (random_bin, "mesh_unknown_format"),
    "empty.stl": (empty_stl, "mesh_empty"),
    "nan_ascii.stl": (nan_ascii_stl, "mesh_non_finite"),
    "inf_binary.stl": (inf_binary_stl, "mesh_non_finite"),
    "truncated.stl": (truncated_stl, "mesh_unreadable"),
    "missing_vertices.obj": (missing_vertices_obj, "mesh_unreadable"),
    "zip_bomb.3mf": (zip_bomb_3mf, "mesh_archive_rejected"),
    "zip_declares_1gib.3mf": (zip_declares_1gib_3mf, "mesh_archive_rejected"),
    "zip_lying_size.3mf": (zip_lying_size_3mf, "mesh_unreadable"),
    "dotdot_member.3mf": (dotdot_member_3mf, "mesh_archive_rejected"),
    "absolute_member.3mf": (absolute_member_3mf, "mesh_archive_rejected"),
    "encrypted_member.3mf": (encrypted_member_3mf, "mesh_archive_rejected"),
    "bzip2_member.3mf": (bzip2_member_3mf, "mesh_archive_rejected"),
    "too_many_entries.3mf": (too_many_entries_3mf, "mesh_archive_rejected"),
    "xml_entities.3mf": (xml_entities_3mf, "mesh_archive_rejected"),
    "no_model.3mf": (no_model_3mf, "mesh_unreadable"),
    "not_a_zip.3mf": (not_a_zip_3mf, "mesh_unreadable"),
    "bogus_header.ply": (bogus_header_ply, "mesh_unreadable"),
    "two_cubes.stl": (two_cubes_stl, "mesh_several_bodies"),
    "pinched_sphere.stl": (pinched_sphere_stl, "mesh_not_manifold"),
    "flat_sheet.stl": (flat_sheet_stl, "mesh_zero_volume"),
}

MAX_FILE_BYTES = 200_000


def main(out: Path = HERE) -> int:
    expected = {}
    for name, (make, code) in CORPUS.items():
        data = make()
        if len(data) >= MAX_FILE_BYTES:
            print(f"{name}: {len(data)} bytes, over the corpus limit of {MAX_FILE_BYTES}", file=sys.stderr)
            return 1
        (out / name).write_bytes(data)
        expected[name] = code
        print(f"{name:28s} {len(data):8d} bytes  -> {code}")
    (out / "expected.json").write_text(json.dumps(expected, indent=2, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
