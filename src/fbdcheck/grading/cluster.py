"""``--scheduler ADDRESS``: the same grading on a Dask distributed cluster (fbdcheck[dask]).

Each task carries the key's and the submission's bytes (workers need not share a
file system); a worker derives a key once and keeps it. Inside a worker each
submission is still checked in a forked child, with the same limits, so the
records are the ones a local run gives.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

from .batch import Grader, Options
from .isolation import run_isolated
from .submissions import Submission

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


def grade_remote(chunk: tuple) -> list[dict]:
    """On a worker: the answers for a chunk of submissions, checked in a forked child."""
    key_name, key_bytes, rubric_bytes, options, items = chunk
    grader = _grader(key_name, key_bytes, rubric_bytes, options)
    with tempfile.TemporaryDirectory(prefix="fbdcheck-sub-") as folder:
        tasks = []
        for i, (student, original, data) in enumerate(items):
            copy = Path(folder) / str(i) / Path(original).name
            copy.parent.mkdir()
            copy.write_bytes(data)
            tasks.append((Submission(student, original), str(copy)))
        work = lambda t: grader.grade_one(*t)  # noqa: E731
        answers = dict(run_isolated(tasks, work, 1, options.limits))
    return [answers[t] for t in tasks]


def grade_on_cluster(address: str, grader: Grader, submissions: list[Submission]) -> list[dict]:
    """Every submission's record, graded on the cluster at ``address``, sorted by student."""
    from dask.distributed import Client

    g = grader
    items = [(s.student, s.path, read(s.path)) for s in submissions]
    chunks = [
        (g.key.path, g.key_bytes, g.rubric_bytes, g.options, items[i : i + CHUNK])
        for i in range(0, len(items), CHUNK)
    ]
    with Client(address) as client:
        parts = client.gather(client.map(grade_remote, chunks, pure=False))
    answers = [a for part in parts for a in part]
    records = [grader.record(s, a) for s, a in zip(submissions, answers, strict=True)]
    return sorted(records, key=lambda r: (r["student"], r["path"]))


def read(path: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError:
        return b""
