"""Run each submission in its own forked process, under a time and a memory limit.

A forked child inherits the parent's imports and the key's derived reference
(copy-on-write), so it starts in milliseconds; it returns one JSON document on
a pipe. A child that runs past its wall-clock limit is killed; one that dies
(a crash, the memory limit) or prints nothing becomes an ``ungradable``
record with the reason, and the batch goes on.
"""

from __future__ import annotations

import json
import os
import resource
import selectors
import signal
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

Task = object
Work = Callable[[object], dict]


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


def _child(work: Work, task: object, limits: Limits, out: int) -> None:  # pragma: no cover
    """In the forked child: limit memory, do the work, write the answer, exit at once."""
    code = 0
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        if limits.memory_mb:
            cap = _virtual_size() + limits.memory_mb * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        try:
            answer = work(task)
        except MemoryError:
            answer = {"ungradable": f"the memory limit ({limits.memory_mb} MB) was exceeded"}
        except BaseException as exc:  # noqa: BLE001 - anything in a child is a reason, not a crash
            answer = {"ungradable": f"internal error: {type(exc).__name__}: {exc}"}
        data = json.dumps(answer).encode()
        view = memoryview(data)
        while view:
            view = view[os.write(out, view) :]
    except BaseException:  # noqa: BLE001
        code = 70
    finally:
        os._exit(code)


@dataclass
class _Running:
    task: object
    pid: int
    fd: int
    deadline: float
    chunks: list[bytes]


def run_isolated(
    tasks: Iterable[object], work: Work, jobs: int, limits: Limits
) -> Iterator[tuple[object, dict]]:
    """Yield ``(task, answer)`` as children finish; at most ``jobs`` at a time.

    ``answer`` is what ``work`` returned, or ``{"ungradable": reason}``.
    """
    pending = list(tasks)
    pending.reverse()
    running: dict[int, _Running] = {}
    selector = selectors.DefaultSelector()
    try:
        while pending or running:
            while pending and len(running) < max(1, jobs):
                task = pending.pop()
                read, write = os.pipe()
                pid = os.fork()
                if pid == 0:  # pragma: no cover - the child
                    os.close(read)
                    _child(work, task, limits, write)
                os.close(write)
                running[read] = _Running(task, pid, read, time.monotonic() + limits.seconds, [])
                selector.register(read, selectors.EVENT_READ)
            timeout = max(0.0, min(r.deadline for r in running.values()) - time.monotonic())
            for key, _ in selector.select(timeout):
                r = running[key.fd]
                chunk = os.read(key.fd, 1 << 16)
                if chunk:
                    r.chunks.append(chunk)
                    continue
                yield r.task, _finish(selector, running, r, limits)
            now = time.monotonic()
            for r in [r for r in running.values() if r.deadline <= now]:
                os.kill(r.pid, signal.SIGKILL)
                _finish(selector, running, r, limits)
                yield r.task, {"ungradable": f"the time limit ({limits.seconds:g} s) was exceeded"}
    finally:
        for r in list(running.values()):
            os.kill(r.pid, signal.SIGKILL)
            _finish(selector, running, r, limits)
        selector.close()


def _finish(selector, running: dict[int, _Running], r: _Running, limits: Limits) -> dict:  # noqa: ANN001
    """Reap a child; its answer, or why there is none."""
    selector.unregister(r.fd)
    os.close(r.fd)
    del running[r.fd]
    _, status = os.waitpid(r.pid, 0)
    data = b"".join(r.chunks)
    if os.WIFSIGNALED(status):
        name = signal.Signals(os.WTERMSIG(status)).name
        return {"ungradable": f"the check crashed (killed by {name})"}
    if os.WEXITSTATUS(status) != 0 or not data:
        return {"ungradable": f"the check crashed (exit status {os.WEXITSTATUS(status)})"}
    try:
        return json.loads(data)
    except ValueError:
        return {"ungradable": "the check crashed (its answer was cut short)"}
