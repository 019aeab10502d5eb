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


def grade_remote(task: tuple) -> dict:
    """On a worker: one submission's record, graded in a forked child."""
    key_name, key_bytes, rubric_bytes, options, student, original, data = task
    grader = _grader(key_name, key_bytes, rubric_bytes, options)
    with tempfile.TemporaryDirectory(prefix="fbdcheck-sub-") as folder:
        copy = Path(folder) / Path(original).name
        copy.write_bytes(data)
        submission = Submission(student, original)
        work = lambda s: grader.grade_one(s, str(copy))  # noqa: E731
        ((_, answer),) = run_isolated([submission], work, 1, options.limits)
    return answer


def grade_on_cluster(address: str, grader: Grader, submissions: list[Submission]) -> list[dict]:
    """Every submission's record, graded on the cluster at ``address``, sorted by student."""
    from dask.distributed import Client

    g = grader
    tasks = [
        (g.key.path, g.key_bytes, g.rubric_bytes, g.options, s.student, s.path, read(s.path))
        for s in submissions
    ]
    with Client(address) as client:
        answers = client.gather(client.map(grade_remote, tasks, pure=False))
    records = [grader.record(s, a) for s, a in zip(submissions, answers, strict=True)]
    return sorted(records, key=lambda r: (r["student"], r["path"]))


def read(path: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError:
        return b""
