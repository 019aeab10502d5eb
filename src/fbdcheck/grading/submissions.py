"""Find the submissions: files, folders and globs, in the layouts LMS exports use.

- a file: the student is the file's name (``alice.yaml`` → ``alice``);
- a folder of files: one submission per file (Canvas names files per student), except
  that Canvas's export names (``smithjohn_12345_67890_hw3.yaml``) are one submission per
  Canvas user, the student ``smithjohn`` with the id ``12345``;
- a folder of folders (Gradescope and Canvas exports): one submission per folder, the
  student the folder's name, or the submitters ``submission_metadata.yml`` names;
- a glob (``subs/*/hw3.yaml``): each match, as a file;
- with a per-submission format (``whole``), one folder given alone that holds a YAML
  file itself (Gradescope's ``/autograder/submission``, PrairieLearn's
  ``/grade/student``): that folder is one submission.

A submission holding several YAML files is graded on one (``layouts.choose``), and its
note says which was graded and which were ignored. Metadata files are never graded.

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
import re
import stat
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, replace
from pathlib import Path

from ..load import MAX_FILE_BYTES
from .layouts import (
    ANY_FILE,
    MAX_METADATA_BYTES,
    METADATA_NAMES,
    SUFFIXES,
    Candidate,
    FileChoice,
    MetadataUntrusted,
    Submitter,
    canvas_name,
    choose,
    folded,
    gradescope_submitters,
    group_name,
    moodle_name,
)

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
    note: str = ""  # how its file or its name was chosen, for the record's note
    canvas_id: str = ""  # the Canvas user id its Canvas file name gives
    submitters: tuple[Submitter, ...] = ()  # who Gradescope's metadata says submitted it
    participant: str = ""  # the Moodle participant number its folder name gives

    @property
    def named_by_lms(self) -> bool:
        """Whether an LMS names its student (a Canvas file name, Gradescope's metadata, a
        Moodle folder): then a ``student:`` field in the file renames nothing."""
        return bool(self.canvas_id or self.submitters or self.participant)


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
            elif is_yaml(entry.name):
                found.append((path, refusal(path, root)))
    return found


def is_yaml(name: str) -> bool:
    """Whether a file of this name is a problem file: ``.yaml`` or ``.yml`` in any case
    (``HW3.YAML`` too), never a metadata file."""
    return name.lower().endswith(SUFFIXES) and name not in METADATA_NAMES


def held_names(names: list[str]) -> str:
    """Up to ten file names, then how many more: what a submission without YAML holds."""
    return ", ".join(names[:10]) + (f" and {len(names) - 10} more" if len(names) > 10 else "")


def no_yaml(folder: Path) -> str:
    """Why a submission folder holding no problem file is not graded, naming what it holds."""
    try:
        names = sorted(e.name for e in os.scandir(folder))
    except OSError:
        names = []
    held = held_names(names)
    return "the submission holds no .yaml or .yml file" + (f" (it holds {held})" if names else "")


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
    arguments: list[str],
    exclude: AbstractSet[Path] = frozenset(),
    choice: FileChoice = ANY_FILE,
    whole: bool = False,
    single: bool = False,
) -> list[Submission]:
    """The submissions named by files, folders and globs, sorted by student.

    ``exclude`` leaves out files such as the key itself, if it sits among them (a link
    to the key is refused, not left out). A file given twice is one submission.
    ``choice`` picks the file of a submission holding several. ``whole`` (a gradebook of
    one document per submission): a single folder argument holding a YAML file itself
    is one submission, as on Gradescope and PrairieLearn; ``single`` (``-o results.json``):
    a single folder argument is one submission whatever it holds (a student's zip of
    folders too). A folder with no problem file is a submission refused, saying what it
    holds: no student is left out silently.
    """
    found: list[Submission] = []
    loose: list[tuple[Path, str]] = []  # files given or matched: by file, or Canvas user
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            one = len(arguments) == 1 and (
                single or (whole and _holds_yaml(path, exclude) and not _canvas_class(path))
            )
            found += _folder(path, exclude, choice, one)
        elif os.path.lexists(path) and not glob.has_magic(argument):
            refused = refusal(path, Path(os.path.realpath(path.parent)))
            loose.append((path, _link_to_key(path, refused, exclude)))
        elif glob.has_magic(argument):
            root = Path(os.path.realpath(_glob_root(argument)))
            for m in sorted(Path(m) for m in glob.glob(argument, recursive=True)):
                if m.is_dir() and not m.is_symlink():
                    continue
                refused = refusal(m, root)
                if not refused and not Path(os.path.realpath(m)).is_relative_to(root):
                    refused = "the file is behind a symbolic link leading outside the folder"
                loose.append((m, _link_to_key(m, refused, exclude)))
        else:
            raise NoSubmissions(f"{argument}: no such file or folder")
    found += _matches(list(dict.fromkeys(loose)), choice)
    found = [s for s in found if Path(s.path).name not in METADATA_NAMES]  # never graded
    unique = {os.path.normpath(os.path.abspath(s.path)): s for s in reversed(found)}
    return sorted(unique.values(), key=lambda s: (s.student, s.path))


def layout_warnings(
    arguments: list[str], exclude: AbstractSet[Path] = frozenset(), whole: bool = False
) -> list[str]:
    """What an instructor should hear about how the arguments were read: a single folder
    holding a problem file itself *and* subfolders of them, graded as one student's folder
    by a per-submission gradebook (``whole``) — a key's copy left at the top of a class
    made a new instructor's 15 students one submission, silently."""
    if len(arguments) != 1 or not whole or not Path(arguments[0]).is_dir():
        return []
    folder = Path(arguments[0])
    if not _holds_yaml(folder, exclude) or _canvas_class(folder):
        return []
    subfolders = [d for d in sorted(_folders(folder)) if _holds_yaml(folder / d, exclude)]
    if len(subfolders) < 2:
        return []
    own = sorted(e.name for e in os.scandir(folder) if is_yaml(e.name))
    return [
        f"{folder} holds {', '.join(own)} itself and {len(subfolders)} subfolders with "
        "problem files: it is graded as one student's folder (as Gradescope and PrairieLearn "
        f"give one), its subfolders are not; for a class, move {', '.join(own)} out of it"
    ]


def _holds_yaml(folder: Path, exclude: AbstractSet[Path]) -> bool:
    """Whether a YAML file (not a metadata file, not an excluded one such as the key) sits
    in ``folder`` itself."""
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return False
    return any(
        is_yaml(e.name) and (e.is_symlink() or Path(e.path).resolve() not in exclude)
        for e in entries
    )


def _canvas_class(folder: Path) -> bool:
    """Whether the YAML files in ``folder`` itself carry Canvas names of two users or more:
    a class's "Download Submissions", not one student's folder."""
    try:
        names = [e.name for e in os.scandir(folder) if is_yaml(e.name)]
    except OSError:
        return False
    users = {c.user_id for c in map(canvas_name, names) if c is not None}
    return len(users) > 1


def _file(path: Path, refused: str) -> Submission:
    """A file given on its own: the student is its name, or the Canvas user it names."""
    canvas = canvas_name(path.name)
    if canvas is not None:
        return Submission(canvas.login, str(path), refused, canvas_id=canvas.user_id)
    return Submission(path.stem, str(path), refused)


ANOTHERS = "the file is a symbolic link to another submission's file; it is not followed"


def _own_files(
    files: list[tuple[Path, str]], own: Path | None, everyone: list[Path]
) -> list[tuple[Path, str]]:
    """A class's files with each link refused that leads out of its student's own folder
    (``own``), or, for a file of a flat class (``own`` None), to another of the class's
    files (``everyone``): a student's ``hw3.yaml`` linking to ``../alice/hw3.yaml`` was
    graded as alice's work."""
    others = {Path(os.path.realpath(g)): g for g in everyone if not g.is_symlink()}
    out = []
    for f, refused in files:
        if not refused and f.is_symlink():
            real = Path(os.path.realpath(f))
            if own is not None:
                mine = real.is_relative_to(own)
            else:  # a flat class: each file is a student's
                mine = others.get(real, f) == f
            if not mine:
                refused = ANOTHERS
        out.append((f, refused))
    return out


def _folder(
    path: Path, exclude: AbstractSet[Path], choice: FileChoice, one: bool
) -> list[Submission]:
    """The submissions of a folder argument: one per file in it (per Canvas user for
    Canvas names), one per folder in it; or, ``one``, the folder itself."""
    root = path.resolve()
    files = [
        (p, _link_to_key(p, r, exclude))
        for p, r in _walk(path, root)
        if r or p.is_symlink() or p.resolve() not in exclude
    ]
    if one:
        name = Path(os.path.abspath(path)).name or str(path)
        if not files:
            return [Submission(name, str(path), no_yaml(path))]
        return [_grouped(name, path, files, choice)]
    per_folder: dict[str, list[tuple[Path, str]]] = {}
    for f, refused in files:
        parts = f.relative_to(path).parts
        per_folder.setdefault(parts[0] if len(parts) > 1 else "", []).append((f, refused))
    metadata, untrusted = _metadata(path, root)
    flat = _own_files(per_folder.pop("", []), None, [f for f, _ in files])
    per_folder = {f: _own_files(group, (path / f).resolve(), []) for f, group in per_folder.items()}
    found = _flat(flat, metadata, choice)
    found += _canvas_without_yaml(path, [f.name for f, _ in flat] + list(_folders(path)))
    found += _misnamed(path, {s.student for s in found})
    for folder, group in per_folder.items():
        sub = _grouped(folder, path / folder, group, choice)
        found.append(_moodle(_named(sub, folder, metadata, untrusted), folder))
    for folder in _folders(path) - set(per_folder):  # a student who uploaded hw3.txt
        sub = Submission(folder, str(path / folder), no_yaml(path / folder))
        found.append(_moodle(_named(sub, folder, metadata, untrusted), folder))
    return found


def _matches(files: list[tuple[Path, str]], choice: FileChoice) -> list[Submission]:
    """The submissions of the files given or matched by a glob: one per file, except that a
    Canvas user's files in one folder are one submission (``subs/*.yaml`` over a late
    upload and the first: one row for the user id, as for the folder), the file
    :func:`layouts.choose` picks."""
    found: list[Submission] = []
    canvas: dict[tuple[Path, str], list[tuple[Path, str]]] = {}
    for f, refused in files:
        name = canvas_name(f.name)
        if name is None:
            found.append(_file(f, refused))
        else:
            canvas.setdefault((f.parent, name.user_id), []).append((f, refused))
    for (folder, _), files in canvas.items():
        group = [f for f in files if is_yaml(f[0].name)] or files  # a .txt beside: not it
        first = min(group)[0]
        if len(group) == 1:
            found.append(_file(first, group[0][1]))
            continue
        login = canvas_name(first.name)
        assert login is not None
        found.append(_grouped(login.login, folder, group, choice, home=first))
    return found


MISNAMED = re.compile(r"^(?P<stem>.+?)\.(?:yaml|yml)\.[^.]+$", re.IGNORECASE)


def _misnamed(path: Path, students: set[str]) -> list[Submission]:
    """A row for each file directly in a class folder that is a problem file saved under a
    wrong name (``hw3.yaml.txt``, ``alice.YML.docx``): in a flat class it was dropped
    without a word, while a student's folder holding one has its row."""
    try:
        entries = sorted(os.scandir(path), key=lambda e: e.name)
    except OSError:
        return []
    found, taken = [], {folded(s) for s in students}
    for entry in entries:
        m = MISNAMED.match(entry.name)
        if m is None or folded(m["stem"]) in taken or canvas_name(entry.name) is not None:
            continue  # a Canvas user's upload has its row from _canvas_without_yaml
        if entry.is_symlink() or entry.is_file(follow_symlinks=False):  # never read
            refused = f"the file is named {entry.name!r}: a problem file ends in .yaml or .yml"
            found.append(Submission(m["stem"], str(path / entry.name), refused))
    return found


def _canvas_without_yaml(path: Path, submitted: list[str]) -> list[Submission]:
    """A row for each Canvas user whose uploads directly in ``path`` hold no problem file
    (``patelraj_66666_67895_hw3.txt``) in a Canvas export (a folder where some YAML file has
    a Canvas name): a student is never left out of the grades. ``submitted``: the names of
    the YAML files and folders directly in ``path``, whose Canvas users have their rows."""
    users = [canvas_name(n) for n in submitted]
    graded = {u.user_id for u in users if u is not None}
    if not any(is_yaml(n) and canvas_name(n) is not None for n in submitted):
        return []  # not a Canvas export: a file named like one is no student's
    uploads: dict[str, list[str]] = {}
    try:
        entries = sorted(os.scandir(path), key=lambda e: e.name)
    except OSError:
        entries = []
    for entry in entries:
        name = canvas_name(entry.name)
        if name is not None and name.user_id not in graded and not is_yaml(entry.name):
            if entry.is_symlink() or entry.is_file(follow_symlinks=False):  # never read
                uploads.setdefault(name.user_id, []).append(entry.name)
    found = []
    for user_id, names in uploads.items():
        login = canvas_name(names[0])
        assert login is not None
        held = held_names(names)
        refused = f"the submission holds no .yaml or .yml file (it holds {held})"
        found.append(Submission(login.login, str(path / names[0]), refused, canvas_id=user_id))
    return found


def _folders(path: Path) -> set[str]:
    """The names of the real folders (not links) directly in ``path``."""
    try:
        return {e.name for e in os.scandir(path) if e.is_dir(follow_symlinks=False)}
    except OSError:
        return set()


def _flat(
    files: list[tuple[Path, str]], metadata: dict[str, tuple[Submitter, ...]], choice: FileChoice
) -> list[Submission]:
    """The submissions of the files directly in a folder argument: one each, except that
    a Canvas user's files are one submission (the Canvas login, with its user id)."""
    found: list[Submission] = []
    canvas: dict[str, list[tuple[Path, str]]] = {}
    for f, refused in files:
        name = canvas_name(f.name)
        if name is not None:
            canvas.setdefault(name.user_id, []).append((f, refused))
        else:
            sub = Submission(f.stem if f.suffix.lower() in SUFFIXES else f.name, str(f), refused)
            found.append(_named(sub, f.name, metadata, ""))
    for group in canvas.values():
        first = min(group)[0]
        login = canvas_name(first.name)
        assert login is not None
        found.append(_grouped(login.login, first.parent, group, choice, home=first))
    return found


def _grouped(
    student: str,
    folder: Path,
    files: list[tuple[Path, str]],
    choice: FileChoice,
    home: Path | None = None,
) -> Submission:
    """One submission of ``files``, the YAML files of one submission in ``folder``: the one
    :func:`layouts.choose` picks, with the note naming the others. Where ``--file`` names
    none of them, it is refused, its path ``home`` (the folder unless it holds others)."""
    candidates = [Candidate(f, r, str(f.relative_to(folder)), _mtime(f)) for f, r in files]
    chosen, note = choose(candidates, choice)
    if chosen is None:
        return Submission(student, str(home or folder), refused=note)
    canvas = canvas_name(chosen.path.name)
    canvas_id = canvas.user_id if canvas is not None else ""
    return Submission(student, str(chosen.path), chosen.refused, note, canvas_id)


def _mtime(path: Path) -> int:
    """A file's modification time in ns, of the link itself for a link (0 if unknown)."""
    try:
        return os.lstat(path).st_mtime_ns
    except OSError:
        return 0


def _metadata(folder: Path, root: Path) -> tuple[dict[str, tuple[Submitter, ...]], str]:
    """The submitters Gradescope's ``submission_metadata.yml`` at the top of ``folder``
    names per entry, and why it is not used ("" if it is, or if there is none)."""
    for name in METADATA_NAMES:
        path = folder / name
        if not os.path.lexists(path):
            continue
        try:
            if refused := refusal(path, root):
                raise SubmissionRefused(refused)
            return gradescope_submitters(read_submission(path, MAX_METADATA_BYTES)), ""
        except (SubmissionRefused, MetadataUntrusted) as exc:
            return {}, f"{name} is not used: {exc}"
    return {}, ""


def _named(
    sub: Submission, entry: str, metadata: dict[str, tuple[Submitter, ...]], untrusted: str
) -> Submission:
    """``sub`` named by the submitters the metadata gives its entry (a folder or a file
    at the top of the export), or noting why it keeps its layout name."""
    submitters = metadata.get(entry) or metadata.get(Path(entry).stem if entry else "", ())
    if submitters:
        return replace(sub, student=group_name(submitters), submitters=submitters)
    if untrusted:
        return replace(sub, note=_and(sub.note, f"named by its folder: {untrusted}"))
    if metadata:
        why = f"named by its folder: {METADATA_NAMES[0]} names no submitter for {entry!r}"
        return replace(sub, note=_and(sub.note, why))
    return sub


def _moodle(sub: Submission, folder: str) -> Submission:
    """A submission in a Moodle download's folder named by the student it names (``Anna
    Schmidt``, its participant number in the note), unless metadata named it."""
    moodle = moodle_name(folder)
    if moodle is None or sub.student != folder:
        return sub
    name, participant = moodle
    note = _and(sub.note, f"Moodle participant {participant}")
    return replace(sub, student=name, note=note, participant=participant)


def _and(note: str, more: str) -> str:
    return "; ".join(filter(None, [note, more]))


def _link_to_key(path: Path, refused: str, exclude: AbstractSet[Path]) -> str:
    """``refused``, or why a link that leads to an excluded file (the key) is refused."""
    if not refused and path.is_symlink() and path.resolve() in exclude:
        return "the file is a symbolic link to the key"
    return refused
