"""hollowprint planner: pure geometry, no web or queue imports.

Stages (one module each): :mod:`~planner.intake` → :mod:`~planner.skeleton` →
:mod:`~planner.sequence` (with :mod:`~planner.section`, :mod:`~planner.cone`,
:mod:`~planner.neighbourhood`, :mod:`~planner.volume`) → :mod:`~planner.verify` →
:mod:`~planner.artefacts`. :func:`plan_file` runs them all.

Importing the package imports nothing heavy: the machine agent uses its kinematics and program
format (``planner.ur5``, ``planner.ur5_program``) on a robot PC without matplotlib, so
:func:`plan_file` and :class:`PlanResult` are loaded on first use.
"""
from .errors import PlanError
from .params import PlanParams

__all__ = ["PlanError", "PlanParams", "PlanResult", "plan_file"]


def __getattr__(name: str):
    if name in ("PlanResult", "plan_file"):
        from . import pipeline
        return getattr(pipeline, name)
    raise AttributeError(f"module 'planner' has no attribute {name!r}")
