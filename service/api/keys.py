"""/v1/keys: an operator assigns a machine key the one machine id it may register, and its pools
(issue 17: a machine key no longer chooses its own id and pool). Keys themselves are created and
revoked on the server host (``hollowprint keys``), never over the API."""
from __future__ import annotations

from fastapi import APIRouter

from ..auth import assign, require
from ..db import session_scope
from ..models import Role
from ..schemas import ErrorBody, KeyAssignment, KeyPublic
from .deps import Caller, Ctx

router = APIRouter(prefix="/keys", tags=["keys"])
E = {401: {"model": ErrorBody, "description": "missing or invalid API key"},
     403: {"model": ErrorBody, "description": "only operators and admins assign machine keys"},
     404: {"model": ErrorBody, "description": "no such key"},
     422: {"model": ErrorBody, "description": "not a machine key, or an invalid machine id or pool"}}


@router.put("/{key_id}/assignment", response_model=KeyPublic, responses=E,
            summary="Assign a machine key its machine id and pools (operators)")
def assign_machine_key(ctx: Ctx, caller: Caller, key_id: str, body: KeyAssignment) -> KeyPublic:
    """The key can then register only ``machine_id``, in ``pools`` (or in no pool). A machine
    already registered under the key keeps its record; its next registration must match."""
    require(caller, Role.operator)
    with session_scope(ctx.db) as s:
        return KeyPublic.of(assign(s, key_id, body.machine_id, body.pools))
