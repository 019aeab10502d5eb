"""Run submissions in forked worker processes, each under a time and a memory limit.

A forked worker inherits the parent's imports and the key's derived reference
(copy-on-write) and checks one submission after another, answering each with
one JSON document on a pipe. A worker that runs past a submission's
wall-clock limit is killed and replaced; one that dies (a crash, the memory
limit) is replaced too, and its submission becomes an ``ungradable`` record
with the reason. The batch goes on.

Without ``fork`` (Windows) the same contract holds with spawned
:class:`~fbdcheck.watchdog.Watchdog` workers, one per job, each killed at the
submission's limit; ``work`` must then be picklable, and there is no memory
limit (``resource`` is POSIX).
"""

from __future__ import annotations

import json
import os
import selectors
import signal
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from ..deadline import has_fork
from ..watchdog import Overrun, Watchdog, WorkerDied

T = TypeVar("T")  # a task: whatever ``work`` takes
Work = Callable[[Any], dict]


@dataclass
class Limits:
    seconds: float = 60.0  # wall clock per submission
    memory_mb: int | None = 2048  # address space a submission may add


def _virtual_size() -> int:
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("VmSize:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return 0


def _limit_memory(limits: Limits) -> None:
    import resource

    if limits.memory_mb:
        cap = _virtual_size() + limits.memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def _answer(work: Work, task: object, limits: Limits) -> bytes:
    try:
        answer = work(task)
    except MemoryError:
        answer = {"ungradable": f"the memory limit ({limits.memory_mb} MB) was exceeded"}
    except Exception as exc:
        answer = {"ungradable": f"internal error: {type(exc).__name__}: {exc}"}
    return json.dumps(answer).encode()


def _read_exactly(fd: int, n: int) -> bytes | None:
    data = b""
    while len(data) < n:
        chunk = os.read(fd, n - len(data))
        if not chunk:
            return None
        data += chunk
    return data


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view) :]


def _worker(
    work: Work, tasks: list, limits: Limits, inbox: int, outbox: int
) -> None:  # pragma: no cover
    """A forked worker: take task numbers from ``inbox``, answer each on ``outbox``."""
    code = 0
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        _limit_memory(limits)
        while (head := _read_exactly(inbox, 4)) is not None:
            data = _answer(work, tasks[int.from_bytes(head, "big")], limits)
            _write_all(outbox, len(data).to_bytes(4, "big") + data)
    except BaseException:
        code = 70
    finally:
        os._exit(code)


@dataclass
class _Worker:
    pid: int
    inbox: int  # the parent writes task numbers here
    outbox: int  # and reads answers here
    buffer: bytes = b""
    task: int | None = None
    deadline: float = 0.0


def run_isolated(
    tasks: Iterable[T], work: Callable[[T], dict], jobs: int, limits: Limits
) -> Iterator[tuple[T, dict]]:
    """Yield ``(task, answer)`` as tasks finish, on at most ``jobs`` forked workers.

    ``answer`` is what ``work`` returned, or ``{"ungradable": reason}``. A worker
    past its deadline is killed and replaced; so is one that dies.
    """
    listed = list(tasks)
    if not has_fork():
        yield from _run_spawned(listed, work, jobs, limits)
        return
    yield from _Pool(listed, work, limits).run(jobs)


class _Pool(Generic[T]):
    """The forked workers of one :func:`run_isolated` and the tasks not yet given out."""

    def __init__(self, tasks: list[T], work: Callable[[T], dict], limits: Limits):
        self.tasks, self.work, self.limits = tasks, work, limits
        self.pending = list(range(len(tasks)))[::-1]
        self.selector = selectors.DefaultSelector()
        self.workers: dict[int, _Worker] = {}  # by outbox fd

    def run(self, jobs: int) -> Iterator[tuple[T, dict]]:
        """Start the workers, then yield each answer (or reason) until no task is left."""
        try:
            for _ in range(min(max(1, jobs), len(self.tasks))):
                self.spawn()
            for w in list(self.workers.values()):
                if self.pending:
                    self.assign(w)
            while busy := [w for w in self.workers.values() if w.task is not None]:
                timeout = max(0.0, min(w.deadline for w in busy) - time.monotonic())
                for key, _ in self.selector.select(timeout):
                    yield from self.receive(self.workers[key.fd])
                yield from self.expire()
        finally:
            for w in list(self.workers.values()):
                self.retire(w)
            self.selector.close()

    def spawn(self) -> _Worker:
        """Fork a worker; it has the pipes of no other worker."""
        to_child, inbox = os.pipe()
        outbox, from_child = os.pipe()
        pid = os.fork()
        if pid == 0:  # pragma: no cover - the child
            os.close(inbox)
            os.close(outbox)
            for w in self.workers.values():
                os.close(w.inbox)
                os.close(w.outbox)
            _worker(self.work, self.tasks, self.limits, to_child, from_child)
        os.close(to_child)
        os.close(from_child)
        worker = self.workers[outbox] = _Worker(pid, inbox, outbox)
        self.selector.register(outbox, selectors.EVENT_READ)
        return worker

    def retire(self, w: _Worker) -> str:
        """Stop a worker; why it stopped, if it died."""
        self.selector.unregister(w.outbox)
        os.close(w.outbox)
        os.close(w.inbox)
        del self.workers[w.outbox]
        try:
            os.kill(w.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        _, status = os.waitpid(w.pid, 0)
        if os.WIFSIGNALED(status) and os.WTERMSIG(status) != signal.SIGKILL:
            return f"the check crashed (killed by {signal.Signals(os.WTERMSIG(status)).name})"
        if os.WIFEXITED(status) and os.WEXITSTATUS(status) != 0:
            return f"the check crashed (exit status {os.WEXITSTATUS(status)})"
        return "the check crashed (killed)"

    def assign(self, w: _Worker) -> None:
        """Give a worker the next pending task, with its deadline."""
        w.task = self.pending.pop()
        w.deadline = time.monotonic() + self.limits.seconds
        _write_all(w.inbox, w.task.to_bytes(4, "big"))

    def replace(self) -> None:
        """A new worker for the next pending task, if any (in place of a retired one)."""
        if self.pending:
            self.assign(self.spawn())

    def receive(self, w: _Worker) -> Iterator[tuple[T, dict]]:
        """Read what a worker wrote: each whole answer, or its death with its task."""
        chunk = os.read(w.outbox, 1 << 16)
        if not chunk:  # the worker died (with a task, unless it was idle)
            task, reason = w.task, self.retire(w)
            if task is None:  # idle: no submission lost, and no task is pending to restart
                return
            yield self.tasks[task], {"ungradable": reason}
            self.replace()
            return
        w.buffer += chunk
        while len(w.buffer) >= 4:
            size = int.from_bytes(w.buffer[:4], "big")
            if len(w.buffer) < 4 + size:
                break
            data, w.buffer = w.buffer[4 : 4 + size], w.buffer[4 + size :]
            task, w.task = w.task, None
            assert task is not None  # a worker answers only the task it was given
            yield self.tasks[task], json.loads(data)
            if self.pending:
                self.assign(w)

    def expire(self) -> Iterator[tuple[T, dict]]:
        """Kill and replace the workers past their deadline; their tasks are ungradable."""
        now = time.monotonic()
        workers = self.workers.values()
        for w, task in [(w, t) for w in workers if (t := w.task) is not None and w.deadline <= now]:
            self.retire(w)
            yield (
                self.tasks[task],
                {"ungradable": f"the time limit ({self.limits.seconds:g} s) was exceeded"},
            )
            self.replace()


def _run_spawned(
    tasks: list[T], work: Callable[[T], dict], jobs: int, limits: Limits
) -> Iterator[tuple[T, dict]]:
    """:func:`run_isolated` without ``fork``: one watchdog worker per job (a thread each)."""
    import threading

    local = threading.local()
    dogs: list[Watchdog] = []

    def one(task: T) -> dict:
        if not hasattr(local, "dog"):
            local.dog = Watchdog()
            dogs.append(local.dog)
        try:
            return json.loads(local.dog.call(_answer, (work, task, limits), limits.seconds))
        except Overrun:
            return {"ungradable": f"the time limit ({limits.seconds:g} s) was exceeded"}
        except WorkerDied:
            return {"ungradable": "the check crashed (its worker ended without an answer)"}

    with ThreadPoolExecutor(max_workers=max(1, min(jobs, len(tasks) or 1))) as pool:
        try:
            futures = {pool.submit(one, t): t for t in tasks}
            for future in as_completed(futures):
                yield futures[future], future.result()
        finally:
            for dog in dogs:
                dog.close()
