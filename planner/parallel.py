"""Both cores for a plan run outside the service: per-layer work in local processes.

The service fans the toolpath stage's loops out over its workers (:mod:`worker.fanout`); a plan
run by ``hollowprint plan`` (or a benchmark) had only its own process. :func:`local_pool` gives
:func:`planner.pipeline.plan_file` a ``loops_mapper`` that sends layer ranges to a small
process pool through the same exact encoding (:mod:`planner.fanout`: WKB with the precision
grid, loops bit for bit), so the plan is byte-identical to a sequential one.

The hollowing's slab bands (:func:`planner.hollow.slab_bands`) go through the same pool, and so
do the loops of layers the hollowing has finished (:class:`LoopsStream`): the hollowing runs top
down, one layer after the other, in this process; the loops of a range of layers it has finished
are computed on the pool meanwhile, on the core the hollowing leaves idle. The pool is started
when work is first sent to it (a refused plan never starts it) and shut down with the context.
It is not used where processes cannot have children (a daemonic Celery pool process): there
``jobs`` must stay 1.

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

from .fanout import chunk_ranges, chunked_mapper, compute_chunk, decode_chunk, encode_materials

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

    def _started(self) -> ProcessPoolExecutor:
        if self._pool is None:
            method = "fork" if "fork" in mp.get_all_start_methods() else "spawn"
            self._pool = ProcessPoolExecutor(max_workers=self.jobs, mp_context=mp.get_context(method))
        return self._pool

    def map(self, fn, *iterables):
        return self._started().map(fn, *iterables)

    def submit(self, fn, *args) -> Future:
        return self._started().submit(fn, *args)

    def _chunk(self, n: int) -> int:
        return max(1, math.ceil(n / (self.jobs * CHUNKS_PER_JOB)))

    def loops_mapper(self, materials, w1, progress=None):
        """A ``loops_mapper`` for :func:`planner.pipeline.plan_file`."""
        n = len(materials)
        if n < MIN_LAYERS:
            return chunked_mapper(max(1, n))(materials, w1, progress)
        return chunked_mapper(self._chunk(n), self.map)(materials, w1, progress)

    def loops_stream(self, n_layers: int, w1: float) -> LoopsStream | None:
        """A :class:`LoopsStream` for a plan of ``n_layers`` layers at bead width ``w1`` (mm), or
        None where the pool is not worth it (fewer than ``MIN_LAYERS`` layers)."""
        if n_layers < MIN_LAYERS:
            return None
        return LoopsStream(self, n_layers, w1, self._chunk(n_layers), in_flight=max(1, self.jobs - 1))

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


class LoopsStream:
    """The toolpath's loops (:func:`planner.toolpath.layer_loops`) of layers computed on a
    :class:`LocalPool` as soon as the hollowing has fixed their materials.

    The hollowing calls :meth:`add` with each layer's final material (top down); once every layer
    of a range (:func:`planner.fanout.chunk_ranges` of ``chunk`` layers) is in, the range goes to
    the pool — at most ``in_flight`` ranges at once while the hollowing still runs, so that it keeps
    its core. :meth:`loops` then returns every layer's loops, in order: a range sent ahead is used
    only if every material given to it is the very object it was sent (else it is recomputed),
    so the loops are those of :func:`~planner.toolpath.layer_loops` of the final materials, bit
    for bit (the same exact encoding as :func:`~planner.fanout.chunked_mapper`)."""

    def __init__(self, pool: LocalPool, n_layers: int, w1: float, chunk: int, in_flight: int = 1) -> None:
        self.pool, self.n, self.w1 = pool, int(n_layers), float(w1)
        self.ranges = chunk_ranges(self.n, chunk)
        self.in_flight = max(1, int(in_flight))
        self._materials: list = [None] * self.n
        self._missing = [b - a for a, b in self.ranges]
        self._range_of = [k for k, (a, b) in enumerate(self.ranges) for _ in range(a, b)]
        self._ready: deque[int] = deque()            # ranges complete, not sent yet
        self._sent: dict[int, tuple[list, Future]] = {}

    def add(self, i: int, material) -> None:
        """Layer ``i``'s material is final."""
        if not 0 <= i < self.n or self._materials[i] is not None:
            return
        self._materials[i] = material
        k = self._range_of[i]
        self._missing[k] -= 1
        if self._missing[k] == 0:
            self._ready.append(k)
        self._pump(self.in_flight)

    def _pump(self, limit: int) -> None:
        running = sum(1 for _, f in self._sent.values() if not f.done())
        while self._ready and running < limit:
            k = self._ready.popleft()
            a, b = self.ranges[k]
            mats = self._materials[a:b]
            self._sent[k] = (mats, self.pool.submit(compute_chunk, encode_materials(mats), self.w1))
            running += 1

    @property
    def sent(self) -> int:
        """Ranges sent to the pool so far."""
        return len(self._sent)

    def loops(self, materials: list, progress=None) -> list:
        """Every layer's :class:`~planner.toolpath.LayerLoops` of ``materials`` (the plan's final
        ones), in order; ``progress(fraction, message)`` as the ranges come in."""
        if len(materials) != self.n:
            raise ValueError(f"{len(materials)} materials for a stream of {self.n} layers")
        for k, (a, b) in enumerate(self.ranges):
            sent = self._sent.get(k)
            if sent is not None and not all(x is y for x, y in zip(sent[0], materials[a:b])):
                sent[1].cancel()
                del self._sent[k]                     # not the final materials: computed anew
        self._materials = list(materials)
        self._ready = deque(k for k in range(len(self.ranges)) if k not in self._sent)
        self._pump(len(self.ranges))
        out: list = []
        for k, (a, b) in enumerate(self.ranges):
            part = decode_chunk(self._sent[k][1].result())
            if len(part) != b - a:
                raise ValueError(f"chunk of layers {a}..{b - 1} came back with {len(part)} layers")
            out.extend(part)
            if progress is not None:
                progress(b / self.n, f"layers {a + 1}-{b}/{self.n}: loops")
        return out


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


def thread_map(fn: Callable, items: Iterable, ahead: int = 2) -> Iterator:
    """``map(fn, items)`` in order, on the threads :func:`threads` allows (lazily: a consumer that
    stops early cancels what has not started). At most ``ahead`` results per thread are computed
    or held before the consumer takes them (large results: 1)."""
    n = _THREADS.get()
    items = list(items)
    if n <= 1 or len(items) <= 1:
        yield from map(fn, items)
        return
    window = max(1, ahead) * n              # in flight at once: bounds the results held and the waste on a stop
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
