"""A result store in SQLite: re-grading skips what has not changed.

A record is keyed by the submission (its path and student as well as its bytes, so
two identical files never share a record), the key's bytes, the rubric, the check
options and a fingerprint of the code itself (:func:`code_fingerprint`: any change
to fbdcheck regrades). Only complete, deterministic answers are stored: never a
crash, a time or memory limit, or a result with a step cut short. ``--fresh``
ignores the store. The default store is beside ``-o``, else in the user's cache
folder (:func:`default_store`), never the working directory.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
import sqlite3
import sys
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .batch import KeySummary

STORE_SUFFIX = ".fbdcheck.sqlite"


def digest(*parts: bytes | str) -> str:
    h = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        h.update(len(data).to_bytes(8, "big"))
        h.update(data)
    return h.hexdigest()


@functools.cache
def code_fingerprint() -> str:
    """The SHA-256 of every file of the installed fbdcheck package (computed once per run):
    results made by other code are never served."""
    package = Path(__file__).resolve().parents[1]
    files = sorted(p for p in package.rglob("*") if p.is_file() and p.suffix != ".pyc")
    return digest(*(part for p in files for part in (str(p.relative_to(package)), p.read_bytes())))


def cache_folder() -> Path:
    """The user's cache folder for fbdcheck (``$XDG_CACHE_HOME/fbdcheck``, ``~/.cache``;
    ``%LOCALAPPDATA%`` on Windows)."""
    if sys.platform == "win32" and os.environ.get("LOCALAPPDATA"):
        return Path(os.environ["LOCALAPPDATA"]) / "fbdcheck" / "cache"
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "fbdcheck"


def default_store(output: str | None, folder_output: bool) -> Path:
    """Where results are stored without ``--store``: beside the gradebook
    (``grades.csv`` → ``grades.fbdcheck.sqlite``), inside a folder of results, else in the
    user's cache folder."""
    if output is None:
        return cache_folder() / f"store{STORE_SUFFIX}"
    out = Path(output)
    if folder_output:
        return out / f"store{STORE_SUFFIX}"
    return out.with_name(out.stem + STORE_SUFFIX)


def storable(answer: dict) -> bool:
    """Whether an answer is complete and deterministic: graded with every step done, or
    ungradable for what the file says (its located errors); not a crash or a limit."""
    if "ungradable" in answer:
        return "format_errors" in answer
    return bool(answer.get("complete"))


class ResultStore:
    """``store.get(key)`` / ``store.put(key, record)``; a ``:memory:`` path keeps nothing."""

    def __init__(self, path: str | Path):
        if str(path) != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self.db = sqlite3.connect(str(path))
        self.db.execute("CREATE TABLE IF NOT EXISTS results (key TEXT PRIMARY KEY, record TEXT)")
        self.db.execute("CREATE TABLE IF NOT EXISTS summaries (key TEXT PRIMARY KEY, summary TEXT)")

    def get(self, key: str) -> dict | None:
        row = self.db.execute("SELECT record FROM results WHERE key = ?", (key,)).fetchone()
        return json.loads(row[0]) if row else None

    def put(self, key: str, record: dict) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO results (key, record) VALUES (?, ?)",
            (key, json.dumps(record, sort_keys=True)),
        )
        self.db.commit()

    def summary(self, key: str) -> KeySummary | None:
        """The summary of a derived key (``batch.KeySummary``), if stored under ``key``."""
        from .batch import KeySummary

        row = self.db.execute("SELECT summary FROM summaries WHERE key = ?", (key,)).fetchone()
        if row is None:
            return None
        found = json.loads(row[0])
        return KeySummary(found["columns"], found["max"], found.get("warnings", []))

    def put_summary(self, key: str, summary: KeySummary) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO summaries (key, summary) VALUES (?, ?)",
            (
                key,
                json.dumps(
                    {"columns": summary.columns, "max": summary.max, "warnings": summary.warnings}
                ),
            ),
        )
        self.db.commit()

    def keys(self) -> set[str]:
        """The keys of every stored record."""
        return {k for (k,) in self.db.execute("SELECT key FROM results")}

    def close(self) -> None:
        self.db.close()

    def __enter__(self) -> ResultStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
