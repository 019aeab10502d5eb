"""The worker pool of ``fbdcheck grade``: a worker that dies while it has no task costs
nothing (found by the type checker: its death used to look up the task ``None`` and abort
the whole batch)."""

from __future__ import annotations

import os
import signal
import time

import pytest

from fbdcheck.deadline import has_fork
from fbdcheck.grading.isolation import Limits, _Pool


def work(task: str) -> dict:
    if task != "fast":
        time.sleep(1.5)
    return {"ok": task}


@pytest.mark.skipif(not has_fork(), reason="the pool forks its workers here")
def test_an_idle_worker_that_dies_loses_no_submission():
    pool = _Pool(["slow", "fast"], work, Limits(seconds=10, memory_mb=None))
    answers = pool.run(2)
    first = next(answers)
    idle = [w for w in pool.workers.values() if w.task is None]
    assert len(idle) == 1  # the fast task's worker, waiting for more
    os.kill(idle[0].pid, signal.SIGKILL)
    rest = list(answers)
    done = {task: answer for task, answer in [first, *rest]}
    assert done == {"fast": {"ok": "fast"}, "slow": {"ok": "slow"}}
