"""A worker process with a hard kill: the deadline where alarms cannot interrupt.

On a platform without ``SIGALRM`` (Windows), or off the main thread, a deadline
cannot interrupt sympy in the middle of an ``expand``. There each file is checked
in a worker process instead, and the worker is killed when the file's budget
(plus a grace period for the report) has passed; the caller gets
:class:`Overrun` and reports the file, and the next file gets a fresh worker.
The worker is started with ``spawn`` unless ``fork`` is available, and is
reused from file to file while it behaves.

>>> with Watchdog() as dog:
...     dog.call(abs, (-3,), seconds=30)
3
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any

from .deadline import has_alarm, has_fork

if TYPE_CHECKING:  # ForkContext does not exist on Windows; multiprocessing is loaded only
    # where a worker is needed (no alarm), not on every start-up
    from multiprocessing.connection import Connection
    from multiprocessing.context import ForkContext, SpawnContext
    from multiprocessing.process import BaseProcess

GRACE = 2.0
"""Seconds a worker may run past the budget (to finish its report) before it is killed."""


class Overrun(Exception):
    """The worker ran past its hard limit and was killed."""

    def __init__(self, seconds: float):
        super().__init__(f"the check took longer than {seconds:g} s and was stopped")
        self.seconds = seconds


class WorkerDied(Exception):
    """The worker ended without an answer (a crash, or the memory limit)."""


def _serve(connection: Connection) -> None:  # pragma: no cover - runs in the worker
    while True:
        try:
            fn, args, kwargs = connection.recv()
        except EOFError:
            return
        try:
            connection.send((True, fn(*args, **kwargs)))
        except Exception as exc:
            connection.send((False, exc))


class Watchdog:
    """Runs picklable calls in one worker process, killing it at a call's hard limit."""

    def __init__(self) -> None:
        import multiprocessing

        get_context = multiprocessing.get_context
        self.context: ForkContext | SpawnContext = (
            get_context("fork") if has_fork() else get_context("spawn")
        )
        self.process: BaseProcess | None = None
        self.connection: Connection | None = None

    def __enter__(self) -> Watchdog:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _start(self) -> Connection:
        if self.process is None or not self.process.is_alive():
            ours, theirs = self.context.Pipe()
            self.process = self.context.Process(target=_serve, args=(theirs,), daemon=True)
            self.process.start()
            theirs.close()
            self.connection = ours
        assert self.connection is not None
        return self.connection

    def call(self, fn: Callable[..., Any], args: tuple, seconds: float, **kwargs: Any) -> Any:
        """``fn(*args, **kwargs)`` in the worker; :class:`Overrun` if it takes over ``seconds``."""
        connection = self._start()
        connection.send((fn, args, kwargs))
        try:
            ready = connection.poll(seconds)
        except (EOFError, OSError):
            ready = True
        if not ready:
            self.close()
            raise Overrun(seconds)
        try:
            ok, value = connection.recv()
        except (EOFError, OSError):
            self.close()
            raise WorkerDied("the check stopped without an answer (it crashed)") from None
        if not ok:
            raise value
        return value

    def close(self) -> None:
        if self.process is not None:
            if self.process.is_alive():
                self.process.kill()
            self.process.join()
            self.process = None
        if self.connection is not None:
            self.connection.close()
            self.connection = None


def each_within(
    fn: Callable[..., Any],
    paths: Iterable[Any],
    budget: float,
    stopped: Callable[[Any, Exception], Any],
    **options: Any,
) -> Iterator[Any]:
    """``fn(path, budget=budget, **options)`` for each path, each within its budget.

    Where an alarm interrupts running code (POSIX, the main thread) ``fn`` keeps the
    budget itself, in this process; elsewhere (Windows) each call runs in a
    :class:`Watchdog` worker killed at ``budget + GRACE``, and ``stopped(path, reason)``
    stands for its result.
    """
    if has_alarm():
        for path in paths:
            yield fn(path, budget=budget, **options)
        return
    with Watchdog() as dog:
        for path in paths:
            try:
                yield dog.call(fn, (path,), budget + GRACE, budget=budget, **options)
            except (Overrun, WorkerDied) as exc:
                yield stopped(path, exc)
