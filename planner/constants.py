"""Named tolerances, in one place (millimetres unless stated)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Tolerances:
    #: lengths below this are zero (mm)
    zero: float = 1e-9
    #: vertices closer than this are merged at intake (mm)
    merge: float = 1e-6
    #: slack kept inside the thickness band by the optimiser (mm)
    thickness: float = 2e-5
    #: slack kept inside the support-free cone by the optimiser (dot product)
    cone: float = 2e-5
    #: the plate section is taken this far above z = 0 (mm), to avoid the base facets
    plate: float = 1e-4
    #: the last plane lies this far below the top of the part (mm)
    top: float = 1e-3


tol = Tolerances()

SCHEMA_LAYERS = "hollowprint.layers/1"
#: spec §3b: a plan with support (§2c) or segments (§2b); readers accept both
SCHEMA_LAYERS_2 = "hollowprint.layers/2"
SCHEMAS_LAYERS = (SCHEMA_LAYERS, SCHEMA_LAYERS_2)
SCHEMA_INTAKE = "hollowprint.intake/1"
SCHEMA_SKELETON = "hollowprint.skeleton/1"
SCHEMA_REPORT = "hollowprint.report/1"
