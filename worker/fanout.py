"""Fan-out of the per-layer toolpath work over the workers, coordinated in the database.

The job's worker (the *head*) splits the layers into chunks, writes each chunk's input to
the store's scratch space, records one ``fanout_chunks`` row per chunk and offers the chunks
to the other workers as a Celery group. Then it works through the chunks itself: any worker
(head or helper) claims a pending chunk with an atomic UPDATE, computes it, writes the result
and marks it done. The head collects the results once every chunk is done; a chunk whose
helper died (lease expired) goes back to pending and the head computes it. Adding workers
therefore shortens one big job, and a job never waits on a worker that is busy or gone.
"""
from __future__ import annotations

import io
import logging
import socket
import time
from collections.abc import Callable
from datetime import timedelta

import numpy as np
from sqlalchemy import and_, or_, select, update

from planner.fanout import chunk_ranges, compute_chunk, decode_chunk, encode_materials
from service.db import session_scope
from service.models import FanoutChunk, Job, utcnow
from service.store import ArtefactStore

log = logging.getLogger("hollowprint.fanout")
STAGE = "toolpath"
CHUNK_LEASE = 120.0


def _pack(wkbs: list[bytes], w1: float) -> bytes:
    offsets = np.cumsum([0] + [len(b) for b in wkbs]).astype(np.int64)
    buf = io.BytesIO()
    np.savez(buf, blob=np.frombuffer(b"".join(wkbs), np.uint8), offsets=offsets, w1=np.float64(w1))
    return buf.getvalue()


def _unpack(data: bytes) -> tuple[list[bytes], float]:
    with np.load(io.BytesIO(data), allow_pickle=False) as z:
        blob, off, w1 = z["blob"].tobytes(), z["offsets"], float(z["w1"])
    return [blob[off[i]:off[i + 1]] for i in range(len(off) - 1)], w1


def _key(job_id: str, token: str, kind: str, i: int) -> str:
    return f"fanout/{job_id}/{token}/{kind}-{i}"


def claim_chunk(db_url: str, job_id: str, token: str, stage: str, index: int | None, worker: str) -> int | None:
    """Take a pending (or lease-expired) chunk; ``index=None`` takes any. Returns its index."""
    now = utcnow()
    with session_scope(db_url) as s:
        cond = [FanoutChunk.job_id == job_id, FanoutChunk.run_token == token, FanoutChunk.stage == stage,
                or_(FanoutChunk.state == "pending",
                    and_(FanoutChunk.state == "running", FanoutChunk.lease_until < now))]
        if index is not None:
            cond.append(FanoutChunk.index == index)
        cands = list(s.scalars(select(FanoutChunk.index).where(*cond).order_by(FanoutChunk.index).limit(4)))
        for i in cands:
            res = s.execute(update(FanoutChunk).where(*cond, FanoutChunk.index == i)
                            .values(state="running", worker=worker, lease_until=now + timedelta(seconds=CHUNK_LEASE))
                            .execution_options(synchronize_session=False))
            if res.rowcount == 1:
                return i
    return None


def run_chunk(db_url: str, store: ArtefactStore, job_id: str, token: str, stage: str, index: int, worker: str) -> None:
    data, _w1 = _unpack(store.scratch_get(_key(job_id, token, "in", index)))
    out = compute_chunk(data, _w1)
    store.scratch_put(_key(job_id, token, "out", index), out)
    with session_scope(db_url) as s:
        s.execute(update(FanoutChunk).where(FanoutChunk.job_id == job_id, FanoutChunk.run_token == token,
                                            FanoutChunk.stage == stage, FanoutChunk.index == index)
                  .values(state="done", result_key=_key(job_id, token, "out", index), lease_until=None)
                  .execution_options(synchronize_session=False))


def helper_chunk(db_url: str, store: ArtefactStore, job_id: str, token: str, stage: str, index: int) -> str:
    """The Celery chunk task: compute the chunk if nobody has (the head may have done it)."""
    with session_scope(db_url, write=False) as s:
        live = s.scalar(select(Job.run_token).where(Job.id == job_id)) == token
    if not live:
        return "stale"
    worker = f"{socket.gethostname()}:helper"
    if claim_chunk(db_url, job_id, token, stage, index, worker) is None:
        return "taken"
    run_chunk(db_url, store, job_id, token, stage, index, worker)
    return "done"


def make_loops_mapper(db_url: str, store: ArtefactStore, job_id: str, token: str, worker: str,
                      chunk_layers: int, min_layers: int, offer: Callable[[int], bool],
                      check: Callable[[], None]) -> Callable:
    """A ``loops_mapper`` for :func:`planner.pipeline.plan_file` that fans out over workers.

    ``offer(n)`` sends the Celery group; ``check()`` raises to stop (cancel, lost lease).
    """
    def mapper(materials, w1, progress=None):
        from planner.toolpath import layer_loops

        n = len(materials)
        if n < min_layers:
            return layer_loops(materials, w1)
        ranges = chunk_ranges(n, chunk_layers)
        wkbs = encode_materials(materials)
        for i, (a, b) in enumerate(ranges):
            store.scratch_put(_key(job_id, token, "in", i), _pack(wkbs[a:b], w1))
        with session_scope(db_url) as s:
            existing = set(s.scalars(select(FanoutChunk.index).where(FanoutChunk.run_token == token,
                                                                     FanoutChunk.stage == STAGE)))
            for i in range(len(ranges)):
                if i not in existing:
                    s.add(FanoutChunk(job_id=job_id, run_token=token, stage=STAGE, index=i, state="pending"))
        offered = offer(len(ranges))
        log.info("job %s: %d layers in %d chunks (offered to other workers: %s)", job_id, n, len(ranges), offered)
        while True:
            check()
            i = claim_chunk(db_url, job_id, token, STAGE, None, worker)
            if i is not None:
                run_chunk(db_url, store, job_id, token, STAGE, i, worker)
            with session_scope(db_url, write=False) as s:
                states = dict(s.execute(select(FanoutChunk.index, FanoutChunk.state)
                                        .where(FanoutChunk.run_token == token, FanoutChunk.stage == STAGE)).all())
            done = sum(1 for v in states.values() if v == "done")
            if progress is not None:
                progress(done / len(ranges), f"{done}/{len(ranges)} chunks of {chunk_layers} layers")
            if done == len(ranges):
                break
            if i is None:
                time.sleep(0.2)       # the rest are being computed by other workers
        loops = []
        for i in range(len(ranges)):
            loops.extend(decode_chunk(store.scratch_get(_key(job_id, token, "out", i))))
        store.scratch_delete(f"fanout/{job_id}/{token}")
        return loops

    return mapper
