"""Engine, sessions and migrations.

SQLite (the embedded default) runs in WAL mode with a busy timeout so that the API and the
worker processes can share one file; PostgreSQL is used as is. The schema is owned by
Alembic (``service/migrations``); :func:`migrate` brings a database to the head revision
and is called by ``serve``, ``worker`` and ``keys`` at start.
"""
from __future__ import annotations

import os
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import create_engine, event, text
from sqlalchemy.engine import Engine
from sqlalchemy.orm import Session, sessionmaker

_engines: dict[str, Engine] = {}
_lock = threading.Lock()
MIGRATIONS = Path(__file__).with_name("migrations")


def _private_sqlite_file(path: Path) -> None:
    """The SQLite file holds the key hashes and every job: readable by its owner only (0600, and
    its folder 0700 when we create it), as are its -wal and -shm companions SQLite makes beside it."""
    import os
    if not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    for p in (path, path.with_name(path.name + "-wal"), path.with_name(path.name + "-shm")):
        if p == path and not p.exists():
            fd = os.open(p, os.O_CREAT | os.O_WRONLY, 0o600)
            os.close(fd)
        if p.exists():
            os.chmod(p, 0o600)


def engine_for(url: str) -> Engine:
    """One engine per URL and process."""
    with _lock:
        eng = _engines.get(url)
        if eng is None:
            if url.startswith("sqlite"):
                path = url.split("///", 1)[-1]
                if path and path != ":memory:":
                    _private_sqlite_file(Path(path))
                eng = create_engine(url, connect_args={"timeout": 30, "check_same_thread": False})
                event.listen(eng, "connect", _sqlite_pragmas)
                event.listen(eng, "begin", _sqlite_begin)
            else:
                eng = create_engine(url, pool_size=10, max_overflow=20, pool_pre_ping=True)
            _engines[url] = eng
        return eng


def _sqlite_pragmas(dbapi_conn, _record) -> None:
    dbapi_conn.isolation_level = None          # let SQLAlchemy's "begin" event issue BEGIN
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=NORMAL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.execute("PRAGMA busy_timeout=30000")
    cur.close()


def _sqlite_begin(conn) -> None:
    # a writing transaction takes the write lock at BEGIN (IMMEDIATE): a read that later
    # upgrades to a write can then never fail with SQLITE_BUSY half-way; reads stay concurrent
    conn.exec_driver_sql("BEGIN IMMEDIATE" if conn.get_execution_options().get("sqlite_write") else "BEGIN")


_readers: dict[str, Engine] = {}


def reader_for(url: str) -> Engine:
    """An engine for single-statement reads on hot paths: on PostgreSQL in autocommit mode
    (one round trip per read instead of BEGIN/SELECT/ROLLBACK) without a pre-ping; on SQLite
    the ordinary engine."""
    if url.startswith("sqlite"):
        return engine_for(url)
    with _lock:
        eng = _readers.get(url)
        if eng is None:
            eng = _readers[url] = create_engine(url, pool_size=10, max_overflow=20, pool_pre_ping=False,
                                                isolation_level="AUTOCOMMIT")
        return eng


def fetch_one(url: str, sql: str, params: tuple) -> tuple | None:
    """Run one parameterised read (``sql`` uses ``{p}`` for each placeholder) and return the
    first row. A connection found dead (server restarted) is dropped and the read retried once."""
    eng = reader_for(url)
    sql = sql.format(p="?" if eng.dialect.paramstyle == "qmark" else "%s")
    for attempt in (0, 1):
        conn = eng.raw_connection()
        try:
            cur = conn.cursor()
            cur.execute(sql, params)
            row = cur.fetchone()
            cur.close()
            if url.startswith("sqlite"):
                conn.rollback()
            return row
        except eng.dialect.loaded_dbapi.OperationalError:
            conn.invalidate()
            if attempt:
                raise
        finally:
            conn.close()
    return None


def _after_fork_in_child() -> None:
    """A forked process (Celery's prefork pool) must not use the parent's pooled connections:
    two processes on one socket corrupt each other's protocol state. Drop them from the pools
    without closing them (they stay the parent's)."""
    for eng in list(_engines.values()) + list(_readers.values()):
        eng.dispose(close=False)


os.register_at_fork(after_in_child=_after_fork_in_child)


def dispose_all() -> None:
    with _lock:
        for eng in list(_engines.values()) + list(_readers.values()):
            eng.dispose()
        _engines.clear()
        _readers.clear()


_makers: dict[str, sessionmaker] = {}


def session_factory(url: str) -> sessionmaker:
    mk = _makers.get(url)
    if mk is None:
        mk = _makers[url] = sessionmaker(engine_for(url), expire_on_commit=False)
    return mk


@contextmanager
def session_scope(url: str, write: bool = True) -> Iterator[Session]:
    """A session that commits on success and rolls back on error.

    ``write=False`` marks a read-only unit of work (on SQLite it does not take the write lock).
    """
    s = session_factory(url)()
    if write:
        s.connection(execution_options={"sqlite_write": True})
    try:
        yield s
        s.commit()
    except BaseException:
        s.rollback()
        raise
    finally:
        s.close()


def alembic_config(url: str):
    from alembic.config import Config

    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    cfg.set_main_option("sqlalchemy.url", url.replace("%", "%%"))
    return cfg


def migrate(url: str) -> None:
    """Upgrade the database at ``url`` to the newest schema (safe to call from many processes)."""
    from alembic import command

    eng = engine_for(url)
    cfg = alembic_config(url)
    with eng.begin() as conn:
        if eng.dialect.name == "postgresql":
            conn.execute(text("SELECT pg_advisory_xact_lock(74201)"))      # one migrator at a time
        cfg.attributes["connection"] = conn
        command.upgrade(cfg, "head")


def ping(url: str) -> None:
    with engine_for(url).connect() as conn:
        conn.execute(text("SELECT 1"))
