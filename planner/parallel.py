"""Both cores for a plan run outside the service: per-layer work in local processes.

The service fans the toolpath stage's loops out over its workers (:mod:`worker.fanout`); a plan
run by ``hollowprint plan`` (or a benchmark) had only its own process. :func:`local_pool` gives
:func:`planner.pipeline.plan_file` a ``loops_mapper`` that sends layer ranges to a small
process pool through the same exact encoding (:mod:`planner.fanout`: WKB with the precision
grid, loops bit for bit), so the plan is byte-identical to a sequential one.

The hollowing's slab bands (:func:`planner.hollow.slab_bands`) go through the same pool. The
pool is started when work is first sent to it (a refused plan never starts it) and shut down
with the context. It is not used where processes cannot have children
(a daemonic Celery pool process): there ``jobs`` must stay 1.

Work whose inputs are large and whose inner loops are NumPy's (which releases the GIL), such as
the arm's clearance over a million configurations, runs on :func:`thread_map` instead: chunks in
threads of this process, no copies, results in order. :func:`threads` sets how many for a block
(``hollowprint plan -j N`` sets N); outside it, one (the service's workers, the machine agent).
"""
from __future__ import annotations

import contextvars
import math
import multiprocessing as mp
import os
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor, ThreadPoolExecutor
from contextlib import contextmanager
from itertools import islice

from .fanout import chunked_mapper

#: fewer layers than this are computed here: the pool's start-up and the encoding cost more
MIN_LAYERS = 24
#: chunks per worker: enough for a balanced load (layers differ a lot in work), few enough that
#: each chunk's encoding overhead stays small
CHUNKS_PER_JOB = 6


def default_jobs() -> int:
    """``HOLLOWPRINT_PLAN_JOBS`` if set, else the cores this process may use (at most 4)."""
    env = os.environ.get("HOLLOWPRINT_PLAN_JOBS", "").strip()
    if env:
        try:
            return max(1, int(env))
        except ValueError:
            raise ValueError(f"HOLLOWPRINT_PLAN_JOBS must be a whole number, got {env!r}") from None
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        n = os.cpu_count() or 1
    return max(1, min(4, n))


class LocalPool:
    """A process pool started on first use: ``map`` for per-layer work that ships its own inputs
    (the hollowing's slab bands), ``loops_mapper`` for the toolpath's loops."""

    def __init__(self, jobs: int) -> None:
        self.jobs = int(jobs)
        self._pool: ProcessPoolExecutor | None = None

    def map(self, fn, *iterables):
        if self._pool is None:
            method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
            self._pool = ProcessPoolExecutor(max_workers=self.jobs, mp_context=mp.get_context(method))
        return self._pool.map(fn, *iterables)

    def loops_mapper(self, materials, w1, progress=None):
        """A ``loops_mapper`` for :func:`planner.pipeline.plan_file`."""
        n = len(materials)
        if n < MIN_LAYERS:
            return chunked_mapper(max(1, n))(materials, w1, progress)
        chunk = max(1, math.ceil(n / (self.jobs * CHUNKS_PER_JOB)))
        return chunked_mapper(chunk, self.map)(materials, w1, progress)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


@contextmanager
def local_pool(jobs: int) -> Iterator[LocalPool | None]:
    """A :class:`LocalPool` of ``jobs`` processes, or None for ``jobs <= 1`` (everything then runs
    in the planning process), shut down on leaving the context."""
    if jobs <= 1:
        yield None
        return
    pool = LocalPool(jobs)
    try:
        yield pool
    finally:
        pool.close()


_THREADS: contextvars.ContextVar[int] = contextvars.ContextVar("hollowprint_plan_threads", default=1)


@contextmanager
def threads(n: int) -> Iterator[None]:
    """Let :func:`thread_map` use ``n`` threads inside the block."""
    token = _THREADS.set(max(1, int(n)))
    try:
        yield
    finally:
        _THREADS.reset(token)


def thread_count() -> int:
    """The threads :func:`threads` allows here (1 outside it)."""
    return _THREADS.get()


def thread_map(fn: Callable, items: Iterable) -> Iterator:
    """``map(fn, items)`` in order, on the threads :func:`threads` allows (lazily: a consumer that
    stops early cancels what has not started)."""
    n = _THREADS.get()
    items = list(items)
    if n <= 1 or len(items) <= 1:
        yield from map(fn, items)
        return
    window = 2 * n                          # in flight at once: bounds the results held and the waste on a stop
    with ThreadPoolExecutor(max_workers=min(n, len(items))) as ex:
        rest = iter(items)
        pending = deque(ex.submit(fn, x) for x in islice(rest, window))
        try:
            while pending:
                r = pending.popleft().result()
                pending.extend(ex.submit(fn, x) for x in islice(rest, 1))
                yield r
        finally:
            for f in pending:
                f.cancel()


def background(fn: Callable, *args) -> Future:
    """``fn(*args)`` on a thread of its own when :func:`threads` allows more than one (an artefact
    written while the next is computed), else at once (its exception raised here)."""
    if _THREADS.get() <= 1:
        f: Future = Future()
        f.set_result(fn(*args))
        return f
    ex = ThreadPoolExecutor(max_workers=1)
    try:
        return ex.submit(fn, *args)
    finally:
        ex.shutdown(wait=False)
