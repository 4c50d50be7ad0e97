"""Who may see a job: the one access rule, used by every route that reads a job (the ORM detail
routes through :func:`service.jobs.get_visible`, the cheap polling route ``/status`` on its raw
row), so the two can never disagree.

A job is visible to its owner, to operators and admins, and to a machine key whose machines it
was released to (by id or by pool) or is printing on. Everyone else gets the same 404 as for a
job that does not exist.
"""
from __future__ import annotations

from collections.abc import Iterable

from .models import Role


def released_to_machine(released_to: str | None, machine_id: str | None, m_id: str, m_pool: str | None) -> bool:
    """Whether a job (its ``released_to`` target and the machine printing it) concerns machine
    ``m_id`` of pool ``m_pool``."""
    t = released_to or ""
    return machine_id == m_id or t == f"machine:{m_id}" or (m_pool is not None and t == f"pool:{m_pool}")


def job_visible(principal, owner: str, released_to: str | None, machine_id: str | None,
                machines: Iterable[tuple[str, str | None]] = ()) -> bool:
    """The rule of the module docstring; ``machines``: (id, pool) of the caller's machines (only
    read for a machine key)."""
    if principal.sees_all_jobs or owner == principal.key_id:
        return True
    if principal.role != Role.machine:
        return False
    return any(released_to_machine(released_to, machine_id, mid, pool) for mid, pool in machines)
