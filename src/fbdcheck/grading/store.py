"""A result store in SQLite: re-grading skips what has not changed.

A record is keyed by the SHA-256 of the submission's bytes, the key's bytes,
the rubric, the tool version and the check options; a fix to one submission
(or a new one) changes only its own key. ``--fresh`` ignores the store.
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
from pathlib import Path


def digest(*parts: bytes | str) -> str:
    h = hashlib.sha256()
    for part in parts:
        data = part.encode() if isinstance(part, str) else part
        h.update(len(data).to_bytes(8, "big"))
        h.update(data)
    return h.hexdigest()


class ResultStore:
    """``store.get(key)`` / ``store.put(key, record)``; a ``:memory:`` path keeps nothing."""

    def __init__(self, path: str | Path):
        if str(path) != ":memory:":
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        self.db = sqlite3.connect(str(path))
        self.db.execute("CREATE TABLE IF NOT EXISTS results (key TEXT PRIMARY KEY, record TEXT)")

    def get(self, key: str) -> dict | None:
        row = self.db.execute("SELECT record FROM results WHERE key = ?", (key,)).fetchone()
        return json.loads(row[0]) if row else None

    def put(self, key: str, record: dict) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO results (key, record) VALUES (?, ?)",
            (key, json.dumps(record, sort_keys=True)),
        )
        self.db.commit()

    def close(self) -> None:
        self.db.close()
