"""A batch's records on disk, not in memory: grading 100,000 submissions keeps the
parent's memory flat.

Each record is written to a temporary SQLite file as it is made; only what naming the
students needs (:data:`IDENTITY`) stays in memory. Once every record is in,
:meth:`RecordSpool.records` gives them in the gradebook's order, as a
:class:`Records` sequence that reads one record at a time.

>>> spool = RecordSpool()
>>> spool.put(0, {"student": "bob", "path": "b.yaml", "score": 1})
>>> spool.put(1, {"student": "alice", "path": "a.yaml", "score": 2})
>>> names = [spool.identity(0), spool.identity(1)]
>>> [r["score"] for r in spool.records(sorted(names, key=lambda r: r["student"]))]
[2, 1]
>>> spool.close()
"""

from __future__ import annotations

import json
import sqlite3
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

IDENTITY = ("student", "path", "note", "id", "status")
"""The fields of a record kept in memory: what naming the students reads
(``batch.assign_identities``), and the status."""
INDEX = "spool index"  # an identity's record, in the spool
Merge = Callable[[dict, dict], dict]
"""``(record as spooled, its identity's fields) -> the record``."""


def merged(record: dict, fields: dict) -> dict:
    return record | fields


class RecordSpool:
    """Records by index in a temporary SQLite file; ``identity(i)`` the fields of record
    ``i`` that naming the students needs, with its index."""

    def __init__(self) -> None:
        self._folder = tempfile.TemporaryDirectory(prefix="fbdcheck-records-")
        self.db = sqlite3.connect(Path(self._folder.name) / "records.sqlite")
        self.db.execute("CREATE TABLE records (i INTEGER PRIMARY KEY, record TEXT)")
        self._identities: dict[int, dict] = {}

    def put(self, i: int, record: dict) -> None:
        self.db.execute("INSERT OR REPLACE INTO records VALUES (?, ?)", (i, json.dumps(record)))
        self._identities[i] = {k: record[k] for k in IDENTITY if k in record} | {INDEX: i}

    def get(self, i: int) -> dict:
        (text,) = self.db.execute("SELECT record FROM records WHERE i = ?", (i,)).fetchone()
        return json.loads(text)

    def identity(self, i: int) -> dict:
        return dict(self._identities[i])

    def __len__(self) -> int:
        return len(self._identities)

    def records(self, identities: list[dict], merge: Merge = merged) -> Records:
        """The records in the order of ``identities`` (each as :meth:`identity` gave it,
        perhaps renamed), each with its identity's fields (put in by ``merge``)."""
        self.db.commit()
        return Records(self, identities, merge)

    def close(self) -> None:
        self.db.close()
        self._folder.cleanup()


class Records:
    """A batch's records in order, read from its spool one at a time: ``len(records)``,
    ``for r in records``, ``records[i]``, ``records.students``. Valid until the spool is
    closed."""

    def __init__(self, spool: RecordSpool, identities: list[dict], merge: Merge = merged):
        self.spool, self.identities, self.merge = spool, identities, merge

    @property
    def students(self) -> list[str]:
        return [r["student"] for r in self.identities]

    def __len__(self) -> int:
        return len(self.identities)

    def __getitem__(self, k: int) -> dict:
        identity = self.identities[k]
        fields = {name: v for name, v in identity.items() if name != INDEX}
        return self.merge(self.spool.get(identity[INDEX]), fields)

    def __iter__(self) -> Iterator[dict]:
        return (self[k] for k in range(len(self)))

    def close(self) -> None:
        self.spool.close()

    def __enter__(self) -> Records:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
