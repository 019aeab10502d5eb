"""One deadline for the whole file: it interrupts sympy anywhere, cannot be swallowed, and
holds on platforms without SIGALRM or fork (the portable paths, run here with
FBDCHECK_PORTABLE=1)."""

from __future__ import annotations

import gc
import os
import signal
import subprocess
import sys
import time

import pytest
import sympy

from fbdcheck.check import check_file
from fbdcheck.deadline import OutOfTime, checkpoint, has_alarm, limit, step_limit, within
from fbdcheck.watchdog import Overrun, Watchdog
from tests.support import PROBLEMS

SLOW = """\
title: built to be slow
given: {m: kg, a: N, b: N, c: N, d: N}
coordinates: {x: m}
points: {C: [x, 0]}
bodies: {b: {mass: m, center: C}}
forces:
  push: {body: b, at: C, vector: [(a+b+c+d)^60/(a+b+c+d)^59, 0]}
  other: {body: b, at: C, vector: [0, N]}
unknowns: [N]
equations:
  - m*x'' = (a+b+c+d)^60
  - x'^2 = (a+b+c+d+x)^40
  - N = 0
"""


def busy() -> None:
    a, b, c, d = sympy.symbols("a b c d")
    sympy.expand((a + b + c + d) ** 60)


def spin(seconds: float) -> None:
    """Pure-Python work for ``seconds`` (where an alarm can arrive)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_a_limit_interrupts_sympy():
    with pytest.raises(OutOfTime, match="the expansion took longer than 0.2 s"):
        with limit(0.2, "the expansion"):
            busy()


def test_the_outer_deadline_wins_over_an_inner_one():
    with pytest.raises(OutOfTime) as caught:
        with limit(0.2, "the file"):
            with limit(30, "one step"):
                busy()
    assert caught.value.deadline.what == "the file"


def test_swallowing_one_alarm_does_not_stop_the_deadline():
    swallowed = 0
    with pytest.raises(OutOfTime):
        with limit(0.2, "the file"):
            while True:
                try:
                    busy()
                except OutOfTime:  # code that eats the first alarm, as a __del__ can
                    swallowed += 1
                    if swallowed > 1:
                        raise
    assert swallowed == 2


def test_library_except_exception_does_not_swallow_it():
    def library() -> None:
        try:
            busy()
        except Exception:
            pass

    with pytest.raises(OutOfTime):
        with limit(0.2, "the file"):
            library()


def test_within_gives_the_default_only_for_its_own_limit():
    assert within(0.1, "a step", "default", busy) == "default"
    with pytest.raises(OutOfTime):
        with limit(0.1, "the file"):
            time.sleep(0.15)
            within(30, "a step", "default", busy)


def test_within_interrupts_a_function_that_blocks_in_c_right_below_it():
    """Found by issue 14's PrairieLearn pictures: the frame of within itself was taken for
    the deadlines' bookkeeping, so an alarm over a C function called directly waited
    forever (time.sleep returns early only if the alarm's handler raises)."""
    started = time.monotonic()
    assert within(0.2, "sleeping", "late", time.sleep, 5, cpu=False) == "late"
    assert time.monotonic() - started < 2


def test_checkpoint_keeps_deadlines_without_alarms(monkeypatch):
    monkeypatch.setattr("fbdcheck.deadline.has_alarm", lambda: False)
    with pytest.raises(OutOfTime):
        with limit(0.05, "a loop"):
            while True:
                checkpoint()


def test_a_slow_file_still_gets_its_report_within_the_budget(tmp_path):
    path = tmp_path / "slow.yaml"
    path.write_text(SLOW)
    started = time.monotonic()
    result = check_file(path, time_limit=1, budget=2)
    elapsed = time.monotonic() - started
    assert elapsed < 2 + 2, elapsed  # the promise: the budget plus 2 s
    assert result.status == "fail"
    assert len(result.equations) == 3
    assert result.equations[2].verdict in ("matches", "undecided")
    assert any("took longer than" in text for text in [*result.problems, *messages(result)])


def messages(result) -> list[str]:
    return [e.message for e in result.equations]


def test_watchdog_kills_an_overrun_and_recovers():
    with Watchdog() as dog:
        with pytest.raises(Overrun):
            dog.call(time.sleep, (30,), seconds=0.5)
        assert dog.call(abs, (-2,), seconds=30) == 2


def portable(*args: str, cwd=None) -> subprocess.CompletedProcess:
    env = {**os.environ, "FBDCHECK_PORTABLE": "1"}
    return subprocess.run(
        [sys.executable, "-m", "fbdcheck", *args],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
        cwd=cwd,
    )


def test_portable_check_passes_a_correct_file_and_stops_a_slow_one(tmp_path):
    good = portable("check", str(PROBLEMS / "rolling-disk-icr.yaml"))
    assert good.returncode == 0, good.stderr
    slow = tmp_path / "slow.yaml"
    slow.write_text(SLOW)
    started = time.monotonic()
    done = portable("check", str(slow), "--budget", "2", "--time-limit", "1")
    assert time.monotonic() - started < 30  # a spawned worker starts in seconds
    assert done.returncode in (1, 2), done.stderr
    assert "took longer than" in done.stdout


def test_portable_lint_and_draw(tmp_path):
    lint = portable("lint", str(PROBLEMS / "rolling-disk-icr.yaml"))
    assert lint.returncode == 0, lint.stdout + lint.stderr
    svg = tmp_path / "fbd.svg"
    drawn = portable("draw", str(PROBLEMS / "rolling-disk-icr.yaml"), "-o", str(svg))
    assert drawn.returncode == 0, drawn.stderr
    assert svg.read_text().lstrip().startswith("<")


def test_output_into_a_missing_folder_is_a_clear_error(tmp_path):
    out = tmp_path / "no" / "such" / "report.json"
    done = subprocess.run(
        [sys.executable, "-m", "fbdcheck", "check", str(PROBLEMS / "yo-yo.yaml"), "-o", str(out)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert "cannot write" in done.stderr and "internal error" not in done.stderr


def test_portable_grade_spawns_workers_and_grades(tmp_path):
    key = PROBLEMS / "rolling-disk-icr.yaml"
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "alice.yaml").write_text(key.read_text())
    (subs / "bob.yaml").write_text(SLOW)
    out = tmp_path / "grades.csv"
    done = portable(
        "grade",
        str(key),
        str(subs),
        "-o",
        str(out),
        "--submission-time-limit",
        "8",  # bob's check gets 6 s of it, then his report
        "-j",
        "2",
        "--store",
        str(tmp_path / "store.sqlite"),
    )
    assert done.returncode == 0, done.stderr
    rows = out.read_text().splitlines()
    assert len(rows) == 3 and any(r.startswith("alice") for r in rows), rows


THIRD_LAW = """\
title: two blocks pressing on each other, one force drawn with a huge polynomial
given: {m: kg, a: N, b: N, c: N, d: N}
coordinates: {x: m}
points: {C: [x, 0]}
bodies:
  one: {mass: m, center: C}
  two: {mass: m, center: C}
forces:
  on_one: {body: one, at: C, vector: [P*(a+b+c+d)^60/(a+b+c+d)^60, 0]}
  on_two: {body: two, at: C, vector: [P*((a+b+c+d)^60 + 1)/(a+b+c+d)^60, 0]}
unknowns: [P]
equations:
  - m*x'' = P
"""


@pytest.mark.parametrize("text", [SLOW, THIRD_LAW], ids=["energy-and-tidier", "third-law"])
def test_every_slow_stage_is_within_the_budget(tmp_path, text):
    path = tmp_path / "slow.yaml"
    path.write_text(text)
    started = time.monotonic()
    result = check_file(path, time_limit=1, budget=3)
    assert time.monotonic() - started < 3 + 2
    assert result.status in ("fail", "invalid")
    said = [*result.problems, *(e.message for e in result.equations)]
    assert any("took longer than" in s for s in said), said


def test_another_threads_deadline_does_not_reach_this_one():
    import threading

    started, release = threading.Event(), threading.Event()

    def other() -> None:
        with limit(0.01, "the other thread's step"):
            started.set()
            release.wait(5)  # its deadline passes while it waits

    thread = threading.Thread(target=other)
    thread.start()
    started.wait(5)
    time.sleep(0.05)
    try:
        result = check_file(PROBLEMS / "rolling-disk-icr.yaml")  # found in review: it was invalid
    finally:
        release.set()
        thread.join()
    assert result.status == "pass"


def test_a_deadline_escaping_to_the_cli_is_an_internal_error(monkeypatch):
    from click.testing import CliRunner

    from fbdcheck.cli import main
    from fbdcheck.deadline import Deadline

    def escaping(*args, **kwargs):
        raise OutOfTime(Deadline(0.0, 1.0, "something"))

    monkeypatch.setattr("fbdcheck.check.check_files", escaping)
    done = CliRunner().invoke(main, ["check", str(PROBLEMS / "yo-yo.yaml")])
    assert done.exit_code == 3 and "internal error: OutOfTime" in done.output


@pytest.mark.skipif(not has_alarm(), reason="the alarm is what could be dropped")
def test_a_deadline_passing_in_a_gc_callback_is_raised_after_it(monkeypatch):
    """Python prints and drops an exception raised in a gc callback ("Exception ignored in
    gc_callback"): the alarm waits until the collection is over, then counts."""
    dropped = []
    monkeypatch.setattr(sys, "unraisablehook", dropped.append)

    slowed = []

    def slow_callback(phase: str, info: dict) -> None:
        if phase == "start" and not slowed:  # one slow collection, past the deadline
            slowed.append(True)
            spin(0.3)

    gc.callbacks.append(slow_callback)
    try:
        with pytest.raises(OutOfTime):
            with limit(0.1, "the file"):
                gc.collect(0)
                busy()
    finally:
        gc.callbacks.remove(slow_callback)
    assert dropped == []


@pytest.mark.skipif(not has_alarm(), reason="the alarm is what could be dropped")
def test_a_deadline_passing_in_a_finalizer_is_raised_after_it(monkeypatch):
    dropped = []
    monkeypatch.setattr(sys, "unraisablehook", dropped.append)

    class Slow:
        def __del__(self) -> None:
            spin(0.3)

    with pytest.raises(OutOfTime):
        with limit(0.1, "the file"):
            Slow()  # finalized at once, in __del__, past the deadline
            busy()
    assert dropped == []


def test_time_limits_nest_and_keep_the_outer_deadline():
    with pytest.raises(OutOfTime):
        with limit(0.3):
            with limit(30):
                pass
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline:  # only the outer limit can stop this
                pass
    with pytest.raises(OutOfTime):
        with limit(30):
            with limit(0.2):
                while True:
                    pass


@pytest.mark.skipif(not has_alarm(), reason="the repeating alarm is what could leak")
def test_a_deadline_never_outlives_its_limit():
    """The repeating alarm once arrived inside ``limit``'s ``finally``, before the deadline
    was popped: the passed deadline stayed and fired every 50 ms ever after (found by a
    contributor: a doctest failing at random, then pytest killed by "Alarm clock")."""
    from fbdcheck import deadline

    for _ in range(300):
        with pytest.raises(OutOfTime):
            with limit(0.02, "the example"):
                while True:
                    checkpoint()
        assert deadline._local.stack == []


@pytest.mark.skipif(not has_alarm(), reason="the alarm is POSIX's, main thread")
def test_the_outer_deadline_is_on_time_right_after_an_inner_one_passed():
    """An inner deadline passing switches the alarm to repeating every 50 ms; the outer
    deadline 10 ms later still arrives on time (a lazier alarm, tried once, let it wait for
    the next repeat: 40 ms late)."""
    started = time.monotonic()
    with pytest.raises(OutOfTime) as info:
        with limit(0.11, "the outer"):
            within(0.1, "the inner", None, spin, 5.0)
            spin(5.0)
    late = time.monotonic() - started - 0.11
    assert info.value.deadline.what == "the outer" and late < 0.025, late


@pytest.mark.skipif(not has_alarm(), reason="the alarm is POSIX's, main thread")
def test_a_library_alarm_inside_a_limit_does_not_lose_the_deadline():
    """Code inside a limit that uses SIGALRM for itself (and stops the timer) loses
    nothing: the next limit entered sets the deadlines' alarm again."""
    import signal

    started = time.monotonic()
    with pytest.raises(OutOfTime):
        with limit(0.3, "the outer"):
            theirs = signal.signal(signal.SIGALRM, lambda *a: None)
            signal.setitimer(signal.ITIMER_REAL, 0.01)
            spin(0.02)
            signal.signal(signal.SIGALRM, theirs)
            with limit(5, "a step"):
                spin(0.01)
            spin(2.0)
    assert time.monotonic() - started < 0.5


def work(cpu_seconds: float) -> str:
    """Work until this thread has used ``cpu_seconds`` of CPU time (checking its deadlines,
    as a loop of ours does on the portable paths)."""
    end = time.thread_time() + cpu_seconds
    while time.thread_time() < end:
        checkpoint()
    return "done"


def test_a_step_limit_counts_cpu_time_not_waiting():
    """A step's limit is the process's own CPU time: waiting uses none of it, work does."""
    with step_limit(0.1, "a step"):
        time.sleep(0.3)  # no CPU used: the step is not out of time
    with pytest.raises(OutOfTime, match="a step"):
        with step_limit(0.1, "a step"):
            work(5)
    with pytest.raises(OutOfTime, match="the file"):  # the wall clock's limit still ends it
        with limit(0.2, "the file"):
            with step_limit(30, "a step"):
                time.sleep(2)


@pytest.mark.skipif(not hasattr(os, "sched_setaffinity"), reason="needs CPU affinity")
def test_a_steps_result_does_not_depend_on_the_machines_load():
    """Three processes busy on this process's CPU: a step's work takes four times as long by
    the wall clock, and a wall-clock limit would give it up (a repair or a verdict lost
    when a class is graded beside other work); the step's own CPU time is what it was."""
    cpu = min(os.sched_getaffinity(0))
    burners = [
        subprocess.Popen(
            [sys.executable, "-c", f"import os; os.sched_setaffinity(0, {{{cpu}}})\nwhile 1: pass"]
        )
        for _ in range(3)
    ]
    mask = os.sched_getaffinity(0)
    try:
        os.sched_setaffinity(0, {cpu})
        time.sleep(0.2)  # the burners running
        started = time.monotonic()
        assert within(0.6, "a step", "given up", work, 0.3) == "done"
        assert time.monotonic() - started > 0.6  # it did take longer than its limit by the wall
    finally:
        os.sched_setaffinity(0, mask)
        for b in burners:
            b.kill()
            b.wait()


def test_a_step_in_a_thread_is_charged_only_its_own_cpu_time():
    """Checks run in threads (off the main thread, by checkpoints): a step is not charged
    for the work of the thread beside it, which the process's CPU time would count."""
    import threading

    results: dict[str, str] = {}

    def step(name: str, seconds: float) -> None:
        results[name] = within(0.5, "a step", "given up", work, seconds)

    threads = [threading.Thread(target=step, args=(f"t{i}", 0.3)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == {"t0": "done", "t1": "done", "t2": "done"}


@pytest.mark.skipif(not has_alarm(), reason="needs SIGALRM")
def test_a_wall_clock_limit_leaves_the_cpu_timer_alone():
    """Only a timer a deadline set is stopped: a check without step limits does not switch
    off ``ITIMER_PROF``, which a sampling profiler may be running."""
    handler = signal.signal(signal.SIGPROF, lambda *args: None)
    signal.setitimer(signal.ITIMER_PROF, 100.0)
    try:
        with limit(5, "the file"):
            pass
        assert signal.getitimer(signal.ITIMER_PROF)[0] > 0
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
        signal.signal(signal.SIGPROF, handler)
