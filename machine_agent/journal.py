"""The agent's local, append-only journal of what the robot executed (SQLite).

Before a layer's first motion the agent appends ``layer_started``; before its last motion a
second ``layer_started`` with ``last_motion`` in its detail (from then on the robot may finish
the layer by itself, since it completes a path it was sent, so a crash leaves the layer
*uncertain*: :attr:`JobState.last_motion_sent`, and an operator decides whether it is printed
again); after its last motion (extrusion stopped, at clearance) ``layer_done``. Rows can only be added: triggers refuse
UPDATE and DELETE, and every append is committed with ``synchronous=FULL`` before the agent
moves on, so after a crash or a power cut the journal says exactly which layers were
executed and which one was cut short.

On restart the agent asks :meth:`Journal.state`: a layer started and never done is where the
job was *interrupted*; it is reported to the service and never continued silently. Once the
service has acknowledged how a run ended the agent appends ``reported``; an end journalled but
never acknowledged (a crash between the two) is reported again on restart
(:meth:`Journal.unreported`). A new run
of the job (an operator's resume) may start only at or after the last layer done
(:meth:`Journal.check_start`): an executed layer is never printed twice.
"""
from __future__ import annotations

import json
import sqlite3
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

SCHEMA = """
CREATE TABLE IF NOT EXISTS entries (
    seq     INTEGER PRIMARY KEY AUTOINCREMENT,
    at      REAL    NOT NULL,
    job_id  TEXT    NOT NULL,
    token   TEXT,
    kind    TEXT    NOT NULL CHECK (kind IN ('claimed', 'layer_started', 'layer_done', 'finished',
                                             'aborted', 'interrupted', 'reported')),
    layer   INTEGER,
    detail  TEXT
);
CREATE INDEX IF NOT EXISTS entries_job ON entries (job_id, seq);
CREATE TRIGGER IF NOT EXISTS entries_no_update BEFORE UPDATE ON entries
    BEGIN SELECT RAISE(ABORT, 'the journal is append-only'); END;
CREATE TRIGGER IF NOT EXISTS entries_no_delete BEFORE DELETE ON entries
    BEGIN SELECT RAISE(ABORT, 'the journal is append-only'); END;
"""


class JournalConflict(Exception):
    """Starting where the journal says the robot has already been (or is mid-layer)."""


@dataclass(frozen=True)
class JobState:
    job_id: str
    layers_done: int                 # one past the highest completed layer
    open_layer: int | None           # a layer started and never completed (the robot stopped in it)
    finished: bool                   # the job's last run ended (done / aborted / interrupted recorded)
    last_kind: str | None
    token: str | None                # the claim of the latest run
    reported: bool = True            # the service acknowledged the latest run's end ('reported' after it)
    end: dict | None = None          # the latest run's end entry: kind, layer, detail
    #: the open layer's last motion was sent to the robot: the layer may be complete (the robot
    #: finishes a sent path on its own) or not; only someone looking at the part can tell
    last_motion_sent: bool = False
    #: the segment (spec §2b) of the open layer, as journalled; None for a one-segment plan
    open_segment: int | None = None


class Journal:
    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._lock = threading.Lock()
        self._db = sqlite3.connect(self.path, isolation_level=None, check_same_thread=False, timeout=30)
        self._db.execute("PRAGMA journal_mode=WAL")
        self._db.execute("PRAGMA synchronous=FULL")
        self._db.executescript(SCHEMA)

    def close(self) -> None:
        self._db.close()

    def append(self, job_id: str, kind: str, layer: int | None = None, token: str | None = None,
               **detail: Any) -> int:
        """Append one entry, durably (committed before this returns). Returns its sequence number."""
        with self._lock:
            cur = self._db.execute(
                "INSERT INTO entries (at, job_id, token, kind, layer, detail) VALUES (?, ?, ?, ?, ?, ?)",
                (time.time(), job_id, token, kind, layer, json.dumps(detail, default=str) if detail else None))
            return int(cur.lastrowid)

    def entries(self, job_id: str | None = None) -> list[dict[str, Any]]:
        q = "SELECT seq, at, job_id, token, kind, layer, detail FROM entries"
        rows = self._db.execute(q + (" WHERE job_id = ? ORDER BY seq" if job_id else " ORDER BY seq"),
                                (job_id,) if job_id else ()).fetchall()
        return [{"seq": r[0], "at": r[1], "job_id": r[2], "token": r[3], "kind": r[4], "layer": r[5],
                 "detail": json.loads(r[6]) if r[6] else {}} for r in rows]

    def state(self, job_id: str) -> JobState:
        done = set()
        open_layer = open_segment = None
        last_kind = token = end = None
        finished, reported, last_sent = False, True, False
        for e in self.entries(job_id):
            last_kind = e["kind"]
            if e["kind"] == "claimed":
                token, finished, open_layer, reported, end, last_sent = e["token"], False, None, True, None, False
            elif e["kind"] == "reported":
                reported = True
            elif e["kind"] == "layer_started" and "last_motion" in e["detail"]:
                last_sent = open_layer == e["layer"]          # the layer's last motion is being sent
            elif e["kind"] == "layer_started":
                open_layer, last_sent = e["layer"], False
                open_segment = e["detail"].get("segment")
            elif e["kind"] == "layer_done":
                done.add(e["layer"])
                if open_layer == e["layer"]:
                    open_layer, last_sent = None, False
            elif e["kind"] in ("finished", "aborted", "interrupted"):
                finished, reported = True, False
                if e["kind"] == "finished" and e["layer"] is not None:
                    # a finished run counts every layer of the plan (the last ones may print nothing)
                    done.update(range(e["layer"]))
                end = {"kind": e["kind"], "layer": e["layer"], "detail": e["detail"]}
        # a resumed run starts after the last completed layer, so "one past the highest" is the end
        return JobState(job_id, max(done) + 1 if done else 0, open_layer, finished, last_kind, token,
                        reported, end, last_sent and open_layer is not None,
                        open_segment if open_layer is not None else None)

    def times_done(self, job_id: str) -> dict[int, int]:
        """How often each layer was completed (the tests' "exactly once" evidence)."""
        out: dict[int, int] = {}
        for (layer,) in self._db.execute("SELECT layer FROM entries WHERE job_id = ? AND kind = 'layer_done'",
                                         (job_id,)):
            out[layer] = out.get(layer, 0) + 1
        return out

    def _states(self) -> list[JobState]:
        return [self.state(r[0]) for r in self._db.execute("SELECT DISTINCT job_id FROM entries").fetchall()]

    def unfinished(self) -> list[JobState]:
        """Jobs whose latest run never recorded an end: the robot stopped in them (crash)."""
        return [st for st in self._states() if not st.finished]

    def unreported(self) -> list[JobState]:
        """Jobs whose latest run ended here but whose end the service never acknowledged (the
        agent stopped between journalling the end and reporting it)."""
        return [st for st in self._states() if st.finished and not st.reported]

    def check_start(self, job_id: str, from_layer: int) -> None:
        """Refuse a run that would execute a layer this robot has already completed."""
        st = self.state(job_id)
        if from_layer < st.layers_done:
            raise JournalConflict(f"job {job_id}: layers up to {st.layers_done - 1} were already executed here; "
                                  f"starting at layer {from_layer} would print them twice")

