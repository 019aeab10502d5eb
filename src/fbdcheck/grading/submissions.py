"""Find the submissions: files, folders and globs, in the layouts LMS exports use.

- a file: the student is the file's name (``alice.yaml`` → ``alice``);
- a folder of files: one submission per file (Canvas names files per student);
- a folder of folders, each holding one problem file (Gradescope and Canvas
  exports): the student is the folder's name;
- a glob (``subs/*/hw3.yaml``): each match, as a file.

A ``student:`` field in the file, if present, names the student instead (unless
the layout gives that name to another submission: ``batch.assign_identities``).

Submissions are untrusted, and so is what they link to. A symbolic link is
followed only when it resolves inside the submission's own folder (the folder
argument; for a file or a glob, the folder it names); a symlinked folder is never
descended into. Named pipes, devices, sockets and the files of ``/proc``, ``/sys``
and ``/dev`` are never opened. Each refused file is still a submission, with
``refused`` saying why, so it becomes an ``ungradable`` row instead of vanishing.
"""

from __future__ import annotations

import glob
import os
import stat
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from pathlib import Path

from ..load import MAX_FILE_BYTES

SUFFIXES = (".yaml", ".yml")
SYSTEM_ROOTS = ("/proc", "/sys", "/dev")  # pseudo-file systems: never read as submissions
OUTSIDE = "the file is a symbolic link leading outside the submission's folder; it is not followed"
OUTSIDE_FOLDER = (
    "the folder is a symbolic link leading outside the submission's folder; it is not followed"
)


@dataclass(frozen=True)
class Submission:
    student: str
    path: str
    refused: str = ""  # why the file is not read (a link leading outside, a FIFO, ...)


class NoSubmissions(ValueError):
    pass


class SubmissionRefused(ValueError):
    """A submission file that is not read; the message is the row's reason."""


def _system_roots() -> list[tuple[str, int | None]]:
    """Each pseudo-file system root with its device, where it is a mount of its own."""
    roots = []
    try:
        top = os.stat("/").st_dev
    except OSError:
        top = None
    for root in SYSTEM_ROOTS:
        try:
            dev = os.stat(root).st_dev
        except OSError:
            continue
        roots.append((root, dev if dev != top else None))
    return roots


def special_file(real: Path, st: os.stat_result) -> str:
    """Why a file (its resolved path and its stat) is not one to read; "" if it is."""
    mode = st.st_mode
    if stat.S_ISFIFO(mode):
        return "the file is a named pipe (FIFO), not a regular file"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "the file is a device, not a regular file"
    if stat.S_ISSOCK(mode):
        return "the file is a socket, not a regular file"
    if not stat.S_ISREG(mode):
        return "the file is not a regular file"
    for root, dev in _system_roots():
        if real.is_relative_to(root) or (dev is not None and st.st_dev == dev):
            return f"the file is a system file ({root}), not a submission"
    return ""


def refusal(path: Path, root: Path) -> str:
    """Why the submission file at ``path`` is refused ("" if it may be read); ``root`` is
    the resolved folder that links must stay inside."""
    link = path.is_symlink()
    try:
        real = Path(os.path.realpath(path))
        if link and not real.is_relative_to(root):
            return OUTSIDE
        st = os.stat(path)
    except OSError as exc:
        if link:
            return "the file is a symbolic link that leads nowhere"
        return f"cannot read the file: {exc.strerror}"
    if link and stat.S_ISDIR(st.st_mode):
        return "the folder is a symbolic link; it is not followed"
    return special_file(real, st)


def read_submission(path: str | Path, limit: int = MAX_FILE_BYTES) -> bytes:
    """A submission's bytes, read only if it is a regular file of at most ``limit`` bytes
    (so a huge file is never read whole, a FIFO never blocks); else
    :class:`SubmissionRefused` with the reason."""
    try:
        st = os.stat(path)
        reason = special_file(Path(os.path.realpath(path)), st)
        if reason:
            raise SubmissionRefused(reason)
        if st.st_size > limit:
            raise SubmissionRefused(_too_big(st.st_size, limit))
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise SubmissionRefused(f"cannot read the file: {exc.strerror}") from None
    with os.fdopen(fd, "rb") as f:
        reason = special_file(Path(os.path.realpath(path)), os.fstat(f.fileno()))
        if reason:  # replaced since the stat above
            raise SubmissionRefused(reason)
        data = f.read(limit + 1)
    if len(data) > limit:  # it grew since the stat
        raise SubmissionRefused(_too_big(len(data), limit, at_least=True))
    return data


def _too_big(size: int, limit: int, at_least: bool = False) -> str:
    more = "more than " if at_least else ""
    return f"the file is {more}{size} bytes; the limit is {limit} bytes"


def _walk(folder: Path, root: Path) -> list[tuple[Path, str]]:
    """Problem files under ``folder`` with why each is refused (""), symlinked folders
    that lead outside ``root`` included as refused entries; nothing behind a link is read."""
    found: list[tuple[Path, str]] = []
    stack = [folder]
    while stack:
        try:
            entries = list(os.scandir(stack.pop()))
        except OSError:
            continue
        for entry in entries:
            path = Path(entry.path)
            if entry.is_dir(follow_symlinks=False):
                stack.append(path)
            elif entry.is_symlink() and os.path.isdir(path):
                # not descended into: inside the folder its files are found where they
                # are; outside it, it may hold anything (another assignment's key)
                if not Path(os.path.realpath(path)).is_relative_to(root):
                    found.append((path, OUTSIDE_FOLDER))
            elif entry.name.endswith(SUFFIXES):
                found.append((path, refusal(path, root)))
    return found


def _glob_root(argument: str) -> Path:
    """The folder a glob names: its longest leading part without wildcards."""
    parts = Path(argument).parts
    fixed = []
    for part in parts:
        if glob.has_magic(part):
            break
        fixed.append(part)
    return Path(*fixed) if fixed else Path(".")


def find_submissions(
    arguments: list[str], exclude: AbstractSet[Path] = frozenset()
) -> list[Submission]:
    """The submissions named by files, folders and globs, sorted by student.

    ``exclude`` leaves out files such as the key itself, if it sits among them (a link
    to the key is refused, not left out). A file given twice is one submission.
    """
    found: list[Submission] = []
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            root = path.resolve()
            files = [
                (p, r)
                for p, r in _walk(path, root)
                if r or p.is_symlink() or p.resolve() not in exclude
            ]
            per_folder: dict[str, list[tuple[Path, str]]] = {}
            for f, refused in files:
                parts = f.relative_to(path).parts
                per_folder.setdefault(parts[0] if len(parts) > 1 else "", []).append((f, refused))
            for folder, group in per_folder.items():
                for f, refused in group:
                    rel = f.relative_to(path)
                    if folder and len(group) == 1:
                        student = folder
                    else:
                        student = str(rel.with_suffix("") if rel.suffix in SUFFIXES else rel)
                    found.append(Submission(student, str(f), _link_to_key(f, refused, exclude)))
        elif os.path.lexists(path) and not glob.has_magic(argument):
            refused = refusal(path, Path(os.path.realpath(path.parent)))
            found.append(Submission(path.stem, str(path), _link_to_key(path, refused, exclude)))
        elif glob.has_magic(argument):
            root = Path(os.path.realpath(_glob_root(argument)))
            for m in sorted(Path(m) for m in glob.glob(argument, recursive=True)):
                if m.is_dir() and not m.is_symlink():
                    continue
                refused = refusal(m, root)
                if not refused and not Path(os.path.realpath(m)).is_relative_to(root):
                    refused = "the file is behind a symbolic link leading outside the folder"
                found.append(Submission(m.stem, str(m), _link_to_key(m, refused, exclude)))
        else:
            raise NoSubmissions(f"{argument}: no such file or folder")
    unique = {os.path.normpath(os.path.abspath(s.path)): s for s in reversed(found)}
    return sorted(unique.values(), key=lambda s: (s.student, s.path))


def _link_to_key(path: Path, refused: str, exclude: AbstractSet[Path]) -> str:
    """``refused``, or why a link that leads to an excluded file (the key) is refused."""
    if not refused and path.is_symlink() and path.resolve() in exclude:
        return "the file is a symbolic link to the key"
    return refused
