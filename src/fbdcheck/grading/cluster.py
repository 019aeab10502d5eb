"""``--scheduler ADDRESS``: the same grading on a Dask distributed cluster (fbdcheck[dask]).

:func:`on_cluster` is a runner for ``batch.graded``: the store, the screening and the
records are a local run's. Each task carries the key's bytes and the submissions' paths
with their SHA-256: a worker that shares the file system reads them itself; for the
files it cannot (another machine's disk), the task is sent again with their bytes. A
worker derives a key once and keeps it; inside it each submission is still checked in
a forked child, with the same limits.
"""

from __future__ import annotations

import functools
import hashlib
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .batch import Grader, Options, Runner, Task, grade
from .isolation import run_isolated
from .store import ResultStore
from .submissions import Submission, SubmissionRefused, read_submission

_GRADERS: dict[str, Grader] = {}  # per worker process: key digest -> derived grader


def _grader(
    key_name: str, key_bytes: bytes, rubric_bytes: bytes | None, options: Options
) -> Grader:
    from .store import digest

    ident = digest(key_bytes, rubric_bytes or b"", options.digest())
    if ident not in _GRADERS:
        folder = Path(tempfile.mkdtemp(prefix="fbdcheck-key-"))
        key_path = folder / Path(key_name).name
        key_path.write_bytes(key_bytes)
        rubric_path = None
        if rubric_bytes is not None:
            rubric_path = folder / "rubric.yaml"
            rubric_path.write_bytes(rubric_bytes)
        grader = Grader.load(key_path, options, rubric_path)
        grader.key.path = key_name  # reports name the key as the instructor gave it
        _GRADERS[ident] = grader
    return _GRADERS[ident]


CHUNK = 16  # submissions per cluster task: one forked worker checks them in turn
UNREACHED = "unreached"  # a worker's answer for a file it cannot read as the parent did


def grade_remote(chunk: tuple) -> list[dict]:
    """On a worker: the answers for a chunk of submissions, checked in a forked child.

    Each item carries the file's bytes, or (``data`` None) its SHA-256: a worker that
    shares the parent's file system reads the file itself, and answers :data:`UNREACHED`
    for one it cannot read or that differs from the parent's (the parent sends its bytes).
    """
    key_name, key_bytes, rubric_bytes, options, items = chunk
    grader = _grader(key_name, key_bytes, rubric_bytes, options)
    with tempfile.TemporaryDirectory(prefix="fbdcheck-sub-") as folder:
        tasks, unreached = [], set()
        for i, (student, original, data, sha) in enumerate(items):
            source = None
            if data is None and _sha256(original) != sha:
                unreached.add(i)
                continue
            if data is not None:
                copy = Path(folder) / str(i) / Path(original).name
                copy.parent.mkdir()
                copy.write_bytes(data)
                source = str(copy)
            tasks.append((i, Submission(student, original), source))
        work = functools.partial(_grade_copy, grader)  # picklable, for spawned workers
        answers = {t[0]: a for t, a in run_isolated(tasks, work, 1, options.limits)}
    return [{UNREACHED: True} if i in unreached else answers[i] for i in range(len(items))]


def _sha256(path: str) -> str | None:
    """The SHA-256 of a file no larger than the limit, or None (unreadable, too large)."""
    try:
        return hashlib.sha256(read_submission(path)).hexdigest()
    except SubmissionRefused:
        return None


def _grade_copy(grader: Grader, task: tuple) -> dict:
    _, submission, source = task
    return grader.grade_one(submission, source)


def on_cluster(address: str) -> Runner:
    """A runner (``batch.graded``) that grades on the Dask cluster at ``address``: the same
    store, the same screening and the same records as a local run."""
    return functools.partial(_remote_answers, address)


def _remote_answers(address: str, grader: Grader, todo: list[Task]) -> Iterator[tuple[Task, dict]]:
    """Each task's answer, as its chunk finishes: first sent by path and SHA-256 (a worker
    on the same file system reads the file), then, for the files a worker could not
    reach, with their bytes."""
    if not todo:
        return
    from dask.distributed import Client, as_completed

    with Client(address) as client:
        again: list[Task] = []
        for task, answer in _rounds(client, as_completed, grader, todo, with_bytes=False):
            if UNREACHED in answer:
                again.append(task)
            else:
                yield task, answer
        yield from _rounds(client, as_completed, grader, again, with_bytes=True)


def _rounds(client, as_completed, grader: Grader, todo: list[Task], with_bytes: bool):
    """One round of chunks on the cluster: each task with its bytes, or its SHA-256."""
    g = grader
    chunks, members = [], []
    for start in range(0, len(todo), CHUNK):
        part = todo[start : start + CHUNK]
        items = []
        for _, s, _ in part:
            data = read_submission(s.path)
            sha = hashlib.sha256(data).hexdigest()
            items.append((s.student, s.path, data if with_bytes else None, sha))
        chunks.append((g.key_path, g.key_bytes, g.rubric_bytes, g.options, items))
        members.append(part)
    futures = client.map(grade_remote, chunks, pure=False)
    index = {f.key: k for k, f in enumerate(futures)}
    for future in as_completed(futures):
        yield from zip(members[index[future.key]], future.result(), strict=True)


def grade_on_cluster(
    address: str, grader: Grader, submissions: list[Submission], store: ResultStore | None = None
) -> list[dict]:
    """Every submission's record, graded on the cluster at ``address``, sorted by student
    (``batch.grade`` with :func:`on_cluster`)."""
    return grade(grader, submissions, store, runner=on_cluster(address))
