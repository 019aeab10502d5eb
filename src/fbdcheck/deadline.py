"""One wall-clock deadline for everything done with a file, reaching every stage.

A file is checked inside ``limit(budget, "the file")``; each step inside it
(an equation, a diagnosis, a simplification) takes a shorter ``step_limit`` of its
own, never later than the file's. A step's limit counts the CPU time its thread uses,
not the wall clock: what a step finds in time (a verdict, a repair, a tidied
equation) must not depend on what else the machine is doing — two students'
identical files, graded beside other work or alone, get the same feedback. The
file's budget is the wall clock's: it bounds what the grader waits for. When a
deadline passes, :class:`OutOfTime` is raised in the running code — by a
*repeating* ``SIGALRM`` (``SIGPROF`` for a step's) where the platform has one, so
an ``except`` that swallows one alarm gets the next 50 ms later, and the deadline
cannot be eaten. An alarm is never raised where Python would only
print and drop it (inside a garbage-collector pass or a ``__del__``), nor inside the
deadlines' own bookkeeping (a ``limit`` being left): it waits for the next one.
``OutOfTime`` derives from ``BaseException`` so that library code's ``except
Exception`` lets it through.

Where there is no ``SIGALRM`` (Windows) or off the main thread, deadlines are
kept by :func:`checkpoint` calls in long loops of our own, and the hard
guarantee comes from running each file in a worker process that is killed at
its budget (:mod:`fbdcheck.watchdog`).

>>> import time
>>> try:
...     with limit(0.05, "the example"):
...         while True:
...             checkpoint()
... except OutOfTime as exc:
...     print(exc)
the example took longer than 0.05 s
"""

from __future__ import annotations

import contextlib
import gc
import math
import os
import signal
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

DEFAULT_TIME_LIMIT = 5.0  # seconds per equation, answer or sufficiency test
DEFAULT_BUDGET = 60.0
"""Seconds for everything done with one file: reading, deriving, judging, feedback."""
REPEAT = 0.05
"""Seconds between alarms once a deadline has passed (until the code gives up)."""

PORTABLE = bool(os.environ.get("FBDCHECK_PORTABLE"))
"""Behave as on a platform without ``SIGALRM`` and ``fork`` (Windows); for tests and
for debugging the portable paths on Linux."""


def has_alarm() -> bool:
    """Whether deadlines can interrupt running code here (POSIX, main thread)."""
    return (
        not PORTABLE
        and hasattr(signal, "SIGALRM")
        and threading.current_thread() is threading.main_thread()
    )


def has_fork() -> bool:
    """Whether worker processes can be forked (they inherit what the parent derived)."""
    return not PORTABLE and hasattr(os, "fork")


@dataclass(frozen=True)
class Deadline:
    at: float  # the clock's reading when it passes
    seconds: float  # as asked for
    what: str  # "the file", "the check", ...
    cpu: bool = False  # on the thread's CPU time (a step's), else the wall clock

    @property
    def passed(self) -> bool:
        return _clock(self.cpu) >= self.at


def _clock(cpu: bool) -> float:
    """The wall clock (monotonic), or the CPU time this thread has used (a grader running
    checks in threads charges each its own; ``SIGPROF`` counts the whole process's, so it
    comes on time or early, and an early alarm waits again)."""
    return time.thread_time() if cpu else time.monotonic()


class OutOfTime(BaseException):
    """A deadline passed; ``deadline`` says which (the file's or a step's)."""

    def __init__(self, deadline: Deadline):
        super().__init__(f"{deadline.what} took longer than {deadline.seconds:g} s")
        self.deadline = deadline


class _Deadlines(threading.local):
    """Each thread's deadlines, innermost last (only the main thread's arm the alarm)."""

    def __init__(self) -> None:
        self.stack: list[Deadline] = []


_local = _Deadlines()


def _forget_in_child() -> None:  # a forked worker starts with no deadline of its parent's
    _local.stack = []  # (nor its timers: a fork does not inherit them)
    _armed.update({False: False, True: False})


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_forget_in_child)


def _expired() -> Deadline | None:
    """The outermost deadline that has passed (the file's wins over a step's)."""
    stack = _local.stack
    if not stack:
        return None
    wall = time.monotonic()
    cpu = time.thread_time() if any(d.cpu for d in stack) else 0.0
    return next((d for d in stack if (cpu if d.cpu else wall) >= d.at), None)


class _Collecting:
    """Whether the garbage collector is running (its callbacks and the finalizers it
    calls print an exception and drop it)."""

    now = False

    @classmethod
    def callback(cls, phase: str, info: dict) -> None:
        cls.now = phase == "start"


gc.callbacks.append(_Collecting.callback)

FRAMES_LOOKED_AT = 64
BOOKKEEPING_FRAMES = 3
"""Innermost frames looked at for the deadlines' own bookkeeping (a ``limit`` entering or
leaving, through contextlib)."""
_BOOKKEEPING_FILES = frozenset({__file__, contextlib.__file__})
# frames of this file that run the caller's code, not bookkeeping: an alarm raised there
# is the caller's (within(5, "x", None, time.sleep, 60) blocks in C right below within)
_CALLERS = frozenset({"within"})


def _must_wait(frame) -> bool:
    """Whether an alarm must not raise in ``frame`` but wait for its repeat: where Python
    would drop the exception (a gc pass, a ``__del__``), or where the deadlines' own
    bookkeeping runs — an alarm inside ``limit``'s ``finally`` would skip popping its
    deadline, which would then fire forever after."""
    if _Collecting.now:
        return True
    for depth in range(FRAMES_LOOKED_AT):
        if frame is None:
            return False
        code = frame.f_code
        if code.co_name == "__del__":
            return True
        bookkeeping = code.co_filename in _BOOKKEEPING_FILES and code.co_name not in _CALLERS
        if depth < BOOKKEEPING_FRAMES and bookkeeping:
            return True
        frame = frame.f_back
    return False


def _on_alarm(signum, frame) -> None:
    passed = _expired()
    if passed is not None:
        if _must_wait(frame):
            return  # the repeating alarm raises it again 50 ms later, where it counts
        raise OutOfTime(passed)
    _arm()  # woken early (a deadline was popped meanwhile): wait for the next one


_TIMERS = ((False, "ITIMER_REAL", "SIGALRM"), (True, "ITIMER_PROF", "SIGPROF"))
# per clock: the interval timer that counts it and the signal it sends
_armed = {False: False, True: False}  # per clock: whether we set its timer


def _arm() -> None:
    """Each clock's timer set for its nearest deadline, or stopped if we set it and no
    deadline is left on that clock (a timer never set is left alone: a wall-clock-only
    run does not touch ``ITIMER_PROF``, which a sampling profiler may be using)."""
    if not has_alarm():
        return
    for cpu, timer, sig in _TIMERS:
        if not hasattr(signal, timer):
            continue
        ats = [d.at for d in _local.stack if d.cpu == cpu]
        if not ats:
            if _armed[cpu]:
                signal.setitimer(getattr(signal, timer), 0)
                _armed[cpu] = False
            continue
        signal.signal(getattr(signal, sig), _on_alarm)
        left = min(ats) - _clock(cpu)
        signal.setitimer(getattr(signal, timer), max(left, 1e-4), REPEAT)
        _armed[cpu] = True


@contextmanager
def _alarm_blocked() -> Iterator[None]:
    """No alarm while the stack changes (an alarm between push and arm, or pop and
    disarm, would leave a passed deadline behind)."""
    if not has_alarm() or not hasattr(signal, "pthread_sigmask"):
        yield
        return
    signals = {getattr(signal, sig) for _, _, sig in _TIMERS if hasattr(signal, sig)}
    signal.pthread_sigmask(signal.SIG_BLOCK, signals)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, signals)


def checkpoint() -> None:
    """Raise :class:`OutOfTime` if a deadline has passed (for loops of our own)."""
    passed = _expired()
    if passed is not None:
        raise OutOfTime(passed)


@contextmanager
def limit(
    seconds: float | None, what: str = "the check", cpu: bool = False
) -> Iterator[Deadline | None]:
    """Run the body under a deadline ``seconds`` from now (never later than an outer one),
    on the wall clock, or with ``cpu`` on this thread's CPU time (:func:`step_limit`).

    ``None``, 0 or ``inf`` adds no deadline of its own (the outer ones still hold).
    Raises :class:`OutOfTime` at once if an outer deadline has already passed.
    """
    checkpoint()
    if not seconds or not math.isfinite(seconds):
        yield None
        return
    deadline = Deadline(_clock(cpu) + seconds, seconds, what, cpu)
    try:
        with _alarm_blocked():
            _local.stack.append(deadline)
            _arm()
        yield deadline
    finally:
        with _alarm_blocked():
            _local.stack[:] = [d for d in _local.stack if d is not deadline]
            _arm()


def step_limit(seconds: float | None, what: str = "the check"):
    """:func:`limit` on the CPU time this thread uses: a step's, whose result must not
    depend on the machine's load (a step that waits would wait on: only the wall-clock
    limits around it end that, the file's budget among them).

    >>> try:
    ...     with step_limit(0.05, "the step"):
    ...         while True:
    ...             checkpoint()
    ... except OutOfTime as exc:
    ...     print(exc)
    the step took longer than 0.05 s
    """
    return limit(seconds, what, cpu=True)


def within(seconds: float | None, what: str, default, fn, *args, cpu: bool = True):
    """``fn(*args)`` under ``step_limit(seconds, what)`` (``limit`` on the wall clock
    without ``cpu``: a function that waits), or ``default`` if *that* limit passes.

    The file's deadline passing is not swallowed here: it propagates to the
    caller that owns it.
    """
    mine = None
    try:
        with limit(seconds, what, cpu) as mine:
            return fn(*args)
    except OutOfTime as exc:
        if mine is None or exc.deadline is not mine:
            raise
        return default
