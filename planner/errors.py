"""Typed planner errors. Each carries a stable ``code`` and a human message.

The service maps ``code`` to an HTTP status in one place; the CLI prints ``message`` and
exits non-zero. ``details`` holds machine-readable facts (genus, branch count, layer, ...).
"""
from __future__ import annotations

from typing import Any


class PlanError(Exception):
    """Base class of every error the planner raises on purpose."""

    code: str = "plan_error"
    #: True when the input (mesh or parameters) is at fault; False for internal failures
    user_error: bool = True

    def __init__(self, message: str, **details: Any) -> None:
        super().__init__(message)
        self.message = message
        self.details = details

    def to_dict(self) -> dict[str, Any]:
        return {"code": self.code, "message": self.message, "details": self.details}


class MeshError(PlanError):
    code = "mesh_invalid"


class UnreadableMesh(MeshError):
    code = "mesh_unreadable"


class ArchiveRejected(UnreadableMesh):
    """A 3MF (ZIP) archive refused before decompression: too many entries, sizes or
    compression ratios beyond the limits, encrypted members, unsafe member names, or XML
    with a DTD. A subclass of :class:`UnreadableMesh` so callers catching that still do."""

    code = "mesh_archive_rejected"


class EmptyMesh(MeshError):
    code = "mesh_empty"


class NonFiniteMesh(MeshError):
    code = "mesh_non_finite"


class ZeroVolumeMesh(MeshError):
    code = "mesh_zero_volume"


class SeveralBodies(MeshError):
    code = "mesh_several_bodies"


class NotManifold(MeshError):
    code = "mesh_not_manifold"


class InwardNormals(MeshError):
    """The face normals point into the part. Flipping them would plan the part the file means,
    but the spec's checker reads the file's normals as given and would see every wall as an
    overhang: the plan and its independent check would disagree, so the file is refused."""

    code = "mesh_normals_inward"


class TooLarge(MeshError):
    code = "mesh_too_large"


class TooManyFaces(MeshError):
    code = "mesh_too_many_faces"


class ParameterError(PlanError):
    code = "params_invalid"


class SkeletonError(PlanError):
    code = "skeleton_failed"


class MultiBranch(SkeletonError):
    code = "skeleton_multi_branch"


class InfeasibleSequence(PlanError):
    code = "sequence_infeasible"


class SupportImpossible(InfeasibleSequence):
    """An overhang no direction prints support-free cannot be held by support either (spec §2c):
    it is deposited by the first layer, or the support under it would have to be printed where
    the layer planes cross. The details name the patch."""

    code = "support_impossible"


class VerificationFailed(PlanError):
    """The planner's own check of a finished plan found a violation (a bug, not bad input)."""

    code = "plan_verification_failed"
    user_error = False
