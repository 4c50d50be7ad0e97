"""hollowprint planner: pure geometry, no web or queue imports.

Stages (one module each): :mod:`~planner.intake` → :mod:`~planner.skeleton` →
:mod:`~planner.sequence` (with :mod:`~planner.section`, :mod:`~planner.cone`,
:mod:`~planner.neighbourhood`, :mod:`~planner.volume`) → :mod:`~planner.verify` →
:mod:`~planner.artefacts`. :func:`plan_file` runs them all.
"""
from .errors import PlanError
from .params import PlanParams
from .pipeline import PlanResult, plan_file

__all__ = ["PlanError", "PlanParams", "PlanResult", "plan_file"]
