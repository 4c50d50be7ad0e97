"""The agent's append-only journal: durable, append-only, tells where a crash stopped."""
from __future__ import annotations

import sqlite3
import subprocess
import sys

import pytest

from machine_agent.journal import Journal, JournalConflict


def test_layers_and_the_open_layer(tmp_path):
    j = Journal(tmp_path / "j.db")
    j.append("J1", "claimed", token="t1")
    for k in range(3):
        j.append("J1", "layer_started", k)
        j.append("J1", "layer_done", k)
    j.append("J1", "layer_started", 3, segment=17)
    st = j.state("J1")
    assert (st.layers_done, st.open_layer, st.finished, st.token) == (3, 3, False, "t1")
    assert [s.job_id for s in j.unfinished()] == ["J1"]
    with pytest.raises(JournalConflict):
        j.check_start("J1", 2)
    j.check_start("J1", 3)                    # an operator's resume at the cut layer is allowed
    j.append("J1", "interrupted", 3)
    assert j.unfinished() == []
    assert j.times_done("J1") == {0: 1, 1: 1, 2: 1}


def test_the_journal_is_append_only(tmp_path):
    j = Journal(tmp_path / "j.db")
    j.append("J1", "claimed", token="t")
    raw = sqlite3.connect(tmp_path / "j.db", isolation_level=None)
    with pytest.raises(sqlite3.DatabaseError, match="append-only"):
        raw.execute("UPDATE entries SET kind = 'finished'")
    with pytest.raises(sqlite3.DatabaseError, match="append-only"):
        raw.execute("DELETE FROM entries")
    with pytest.raises(sqlite3.IntegrityError):
        j.append("J1", "teleported")


def test_entries_survive_a_killed_process(tmp_path):
    code = ("import os, sys; sys.path.insert(0, {!r})\n"
            "from machine_agent.journal import Journal\n"
            "j = Journal({!r})\n"
            "j.append('J', 'claimed', token='x'); j.append('J', 'layer_started', 0); j.append('J', 'layer_done', 0)\n"
            "j.append('J', 'layer_started', 1)\n"
            "os.kill(os.getpid(), 9)\n").format(str(__import__('pathlib').Path(__file__).parents[1]), str(tmp_path / "j.db"))
    p = subprocess.run([sys.executable, "-c", code])
    assert p.returncode == -9
    st = Journal(tmp_path / "j.db").state("J")
    assert (st.layers_done, st.open_layer) == (1, 1)


def test_a_finished_run_counts_the_plan_s_trailing_empty_layers_and_the_open_segment(tmp_path):
    """A plan whose last layers print nothing (pointed tops, spec §2b branch pieces) is done with all
    of them; the open layer's segment is what its layer_started entry said."""
    j = Journal(tmp_path / "j.db")
    j.append("J2", "claimed", token="t")
    j.append("J2", "layer_started", 0, segment=0)
    j.append("J2", "layer_done", 0)
    j.append("J2", "layer_started", 1, segment=2)
    st = j.state("J2")
    assert (st.open_layer, st.open_segment) == (1, 2)
    j.append("J2", "layer_done", 1)
    j.append("J2", "finished", 4)                  # layers 2 and 3 had no waypoints
    st = j.state("J2")
    assert st.layers_done == 4 and st.open_layer is None and st.open_segment is None and st.finished
