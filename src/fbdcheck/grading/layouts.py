"""What LMS exports say about their submissions (docs/grading.md, Submissions): which file
of a submission folder holding several is graded, the Canvas user id in a Canvas file
name, the submitters Gradescope's ``submission_metadata.yml`` names.

All of it is untrusted. A Canvas name is only split; ``submission_metadata.yml`` is read
as a stream of YAML events, never built into objects: a tag other than YAML's standard
ones, an alias of a mapping or a sequence (an alias bomb), a cycle, text that is not
UTF-8 or not YAML make the whole file untrusted (:class:`MetadataUntrusted`), and only
the submitters' names, SIDs and emails are kept, each cut to :data:`MAX_FIELD`
characters. Its size is bounded by the caller (``submissions.read_submission``).

>>> canvas_name("smithjohn_LATE_12345_67890_hw3-1.yaml")
CanvasName(login='smithjohn', user_id='12345', file='hw3-1.yaml')
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import yaml

SUFFIXES = (".yaml", ".yml")
METADATA_NAMES = ("submission_metadata.yml", "submission_metadata.yaml")
"""Gradescope's export index: never graded, wherever it is; read at a folder's top."""
MAX_METADATA_BYTES = 16_000_000
MAX_FIELD = 200  # characters of a submitter's name, SID or email
MAX_SUBMITTERS = 100  # per submission (a group)
MAX_LISTED = 10  # files named in a note; the rest are counted

_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_STANDARD_TAGS = {"!", *(f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool"))}
_STANDARD_TAGS |= {f"tag:yaml.org,2002:{t}" for t in ("null", "map", "seq", "timestamp")}
_NULLS = {"", "~", "null", "Null", "NULL"}
# "..." ends a document; PyYAML then refuses a bare one where Ruby's Psych wrote it
_DOCUMENT_END = re.compile(r"^\.\.\.[ \t]*$", re.M)
_CANVAS = re.compile(r"(?P<login>[^_]+)_(?:(?i:late)_)?(?P<user>\d+)_\d+_(?P<file>.+)")
_RESUBMITTED = re.compile(r"-\d+(?=\.ya?ml$)")  # Canvas's hw3-1.yaml for a second hw3.yaml


@dataclass(frozen=True)
class CanvasName:
    """A Canvas export's file name, ``login_[LATE_]userid_attachmentid_file``."""

    login: str  # the sortable name, squashed: smithjohn
    user_id: str  # the Canvas user id
    file: str  # the name the student uploaded


def canvas_name(name: str) -> CanvasName | None:
    """The parts of a Canvas export's file name, or ``None`` for another name."""
    found = _CANVAS.fullmatch(name)
    if found is None:
        return None
    return CanvasName(found["login"], found["user"], found["file"])


_MOODLE = re.compile(r"(?P<name>.+?)_(?P<participant>\d+)_assignsubmission_[a-z]+_?")


def moodle_name(folder: str) -> tuple[str, str] | None:
    """A Moodle download's folder name, ``Full Name_participant_assignsubmission_file_``, as
    the student's name and participant number; ``None`` for another name.

    >>> moodle_name("Anna Schmidt_101_assignsubmission_file_"), moodle_name("alice")
    (('Anna Schmidt', '101'), None)
    """
    found = _MOODLE.fullmatch(folder)
    return (found["name"], found["participant"]) if found else None


def uploaded_name(name: str) -> str:
    """The name a student gave a file: a Canvas name's last part, without the ``-1`` Canvas
    adds to a resubmitted file of the same name."""
    canvas = canvas_name(name)
    return _RESUBMITTED.sub("", canvas.file) if canvas else name


def yaml_stem(name: str) -> str:
    """A file name without its YAML suffix (``hw3.yml`` and ``hw3.yaml`` are both ``hw3``)."""
    for suffix in SUFFIXES:
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


@dataclass(frozen=True)
class FileChoice:
    """How the file of a submission folder holding several YAML files is chosen."""

    file: str = ""  # --file NAME: the file of that name (or path in the folder), or none
    key_name: str = ""  # the key's file name, preferred when there is no --file
    named_by: str = "--file"  # who named ``file``, for the note (or "the rubric's file:")


ANY_FILE = FileChoice()  # the newest (for a Canvas user's files, which have no --file)


@dataclass(frozen=True)
class Candidate:
    """A YAML file of a submission folder."""

    path: Path
    refused: str  # why it is not read ("" if it may be)
    name: str  # its path inside the submission folder, as notes show it
    mtime: int  # ns, of the file itself (a link is not followed)


def choose(candidates: list[Candidate], choice: FileChoice) -> tuple[Candidate | None, str]:
    """The file to grade of a submission's ``candidates`` and the note saying which was
    graded and which ignored ("" for a single file); ``None`` and the reason when
    ``choice.file`` names none of them.

    ``--file`` first (the file at that path in the folder if there is one: ``hw3.yaml``
    beside an ``old/hw3.yaml``), else the file named as the key (``hw3.yaml``,
    ``hw3.yml``), else all;
    of those, the newest (modification time; a tie goes to the name), a file that cannot
    be read only when none can.
    """
    listed = sorted(candidates, key=lambda c: c.name)
    if choice.file:
        exact = [c for c in listed if c.name == choice.file]  # its path in the folder
        pool = exact or [c for c in listed if choice.file in _names(c)]
        for copies in (False, True):  # else in any case and either suffix (BEAM.YML), then
            wanted = _stem_folded(choice.file, copies)  # with a download's copy number
            pool = pool or [
                c for c in listed if wanted in (_stem_folded(n, copies) for n in _names(c))
            ]
        if not pool:
            holds = _list(listed)
            return None, f"no file named {choice.file!r} in the submission (it holds {holds})"
        why = choice.named_by
    else:
        pool = []
        for copies in (False, True):  # the key's name exactly folded first: "lab (2).yaml"
            stem = _stem_folded(choice.key_name, copies)  # beside a newer "lab (1).yaml"
            pool = pool or [
                c
                for c in listed
                if stem and _stem_folded(uploaded_name(c.path.name), copies) == stem
            ]
        why = "named as the key"
        if not pool:
            pool, why = listed, "the newest"
    chosen = min(pool, key=lambda c: (bool(c.refused), -c.mtime, c.name))
    if len(listed) == 1:
        return chosen, ""
    if len(pool) > 1 and why != "the newest":
        why += ", the newest of them"
    ignored = [c for c in listed if c is not chosen]
    return chosen, f"graded {chosen.name} ({why}); ignored {_list(ignored)}"


_COPY = re.compile(r"\s*\(\d+\)$")  # a browser's second download: "hw3 (1).yaml"


def _stem_folded(name: str, copies: bool = False) -> str:
    """A file name as matched with another: its last part, without a YAML suffix of any
    case, case-folded (``HW5/BEAM.YML`` and ``beam.yaml`` are both ``beam``); with
    ``copies``, without a download's copy number too (``beam (1).yaml``)."""
    stem = yaml_stem(name.replace("\\", "/").rsplit("/", 1)[-1].casefold())
    return _COPY.sub("", stem) if copies else stem


def _names(candidate: Candidate) -> tuple[str, ...]:
    """The names ``--file`` may give a candidate: its path in the folder, its file name, the
    name its student uploaded (a Canvas name's last part)."""
    name = candidate.path.name
    return candidate.name, name, uploaded_name(name)


def _list(candidates: list[Candidate]) -> str:
    names = [c.name for c in candidates[:MAX_LISTED]]
    more = len(candidates) - len(names)
    return ", ".join(names) + (f" and {more} more" if more else "")


@dataclass(frozen=True)
class Submitter:
    """One submitter Gradescope's metadata names."""

    name: str
    sid: str = ""
    email: str = ""


class MetadataUntrusted(ValueError):
    """A ``submission_metadata.yml`` that is not used; the message says why."""


def gradescope_submitters(data: bytes) -> dict[str, tuple[Submitter, ...]]:
    """The submitters of each entry (a ``submission_NNN`` folder) of the bytes of a
    ``submission_metadata.yml``; :class:`MetadataUntrusted` when it is not one to trust."""
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise MetadataUntrusted("it is not UTF-8 text") from None
    events = _Events(yaml.parse(_DOCUMENT_END.sub("---", text), Loader=_LOADER))
    try:
        return _entries(events)
    except RecursionError:
        raise MetadataUntrusted("it is nested too deeply") from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f" at line {mark.line + 1}" if mark else ""
        raise MetadataUntrusted(f"it is not valid YAML{where}: {exc.problem}") from None
    except yaml.YAMLError as exc:
        raise MetadataUntrusted(f"it is not valid YAML: {exc}") from None


class _Events:
    """The parser's events, each checked: standard tags only, no alias of a collection."""

    def __init__(self, events: Iterator[yaml.Event]):
        self.events = events
        self.scalars: dict[str, str] = {}  # anchor -> text (an alias of a scalar is fine)

    def next(self) -> yaml.Event:
        event = next(self.events)
        tag = getattr(event, "tag", None)
        if tag is not None and tag not in _STANDARD_TAGS:
            raise MetadataUntrusted(f"it has a YAML tag {tag[:60]!r} that is not allowed")
        if isinstance(event, yaml.AliasEvent):
            if event.anchor not in self.scalars:
                raise MetadataUntrusted("it has an alias of a mapping or a list (alias bomb?)")
            return yaml.ScalarEvent(None, None, (True, False), self.scalars[event.anchor])
        if isinstance(event, yaml.ScalarEvent) and event.anchor is not None:
            self.scalars[event.anchor] = event.value
        elif isinstance(event, yaml.CollectionStartEvent) and event.anchor is not None:
            self.scalars.pop(event.anchor, None)  # an anchor given again, to a collection
        return event

    def skip(self, first: yaml.Event) -> None:
        """Pass over the node that starts with ``first`` (without building it)."""
        depth = int(isinstance(first, (yaml.MappingStartEvent, yaml.SequenceStartEvent)))
        while depth:
            event = self.next()
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                depth += 1
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                depth -= 1


def _entries(events: _Events) -> dict[str, tuple[Submitter, ...]]:
    """Every document's top-level mapping: entry name -> its submitters."""
    entries: dict[str, tuple[Submitter, ...]] = {}
    for event in iter(events.next, None):
        if isinstance(event, yaml.StreamEndEvent):
            return entries
        if isinstance(event, (yaml.StreamStartEvent, yaml.DocumentStartEvent)):
            continue
        if isinstance(event, yaml.DocumentEndEvent):
            continue
        if isinstance(event, yaml.ScalarEvent) and event.value in _NULLS and event.implicit[0]:
            continue  # an empty document
        if not isinstance(event, yaml.MappingStartEvent):
            raise MetadataUntrusted("it is not a mapping of submissions")
        for key, first in _pairs(events):
            if not isinstance(key, yaml.ScalarEvent):
                raise MetadataUntrusted("a submission's name is not text")
            if key.value in entries:
                raise MetadataUntrusted(f"it names {key.value[:60]!r} twice")
            entries[key.value] = _submission(events, first)
    return entries  # the parser ends with StreamEndEvent; this is not reached


def _pairs(events: _Events) -> Iterator[tuple[yaml.Event, yaml.Event]]:
    """The (key, first event of the value) of the mapping just started; the caller reads
    or skips each value before asking for the next pair. A key that is a mapping or a list
    is passed over (only its first event is given)."""
    while not isinstance(key := events.next(), yaml.MappingEndEvent):
        events.skip(key)
        yield key, events.next()


def _submission(events: _Events, first: yaml.Event) -> tuple[Submitter, ...]:
    """The submitters of one entry (``:submitters:``); the rest of it is skipped."""
    if not isinstance(first, yaml.MappingStartEvent):
        events.skip(first)
        return ()
    found: tuple[Submitter, ...] = ()
    for key, value in _pairs(events):
        name = key.value if isinstance(key, yaml.ScalarEvent) else ""
        if name in (":submitters", "submitters") and isinstance(value, yaml.SequenceStartEvent):
            found = _submitters(events)
        else:
            events.skip(value)
    return found


def _submitters(events: _Events) -> tuple[Submitter, ...]:
    """The submitters of the sequence just started: each mapping's name, SID and email."""
    found: list[Submitter] = []
    while not isinstance(item := events.next(), yaml.SequenceEndEvent):
        fields: dict[str, str] = {}
        if isinstance(item, yaml.MappingStartEvent):
            for key, value in _pairs(events):
                name = key.value.lstrip(":") if isinstance(key, yaml.ScalarEvent) else ""
                if name in ("name", "sid", "email") and isinstance(value, yaml.ScalarEvent):
                    fields[name] = _field(value)
                else:
                    events.skip(value)
        else:
            events.skip(item)
        person = Submitter(fields.get("name", ""), fields.get("sid", ""), fields.get("email", ""))
        if (person.name or person.email or person.sid) and len(found) < MAX_SUBMITTERS:
            found.append(person)
    return tuple(found)


def _field(event: yaml.ScalarEvent) -> str:
    """A submitter's field: its text on one line, cut to :data:`MAX_FIELD` characters."""
    if event.implicit[0] and event.value in _NULLS:
        return ""
    return " ".join(event.value.split())[:MAX_FIELD]


def group_name(submitters: tuple[Submitter, ...]) -> str:
    """The student a submission's submitters are: their names (else emails, else SIDs)
    joined by ``, `` (a group: ``Alice Smith, Bob Jones``)."""
    return ", ".join(p.name or p.email or p.sid for p in submitters)


_ESCAPES = re.compile(
    r"\x1b\[[0-?]*[ -/]*[@-~]"  # a terminal's control sequence: ESC [ … final byte
    r"|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?"  # an operating system command (a link)
    r"|\x1b."  # any other escape
)
_FILLERS = frozenset("\u034f\u115f\u1160\u17b4\u17b5\u180e\u3164\uffa0")  # blank


def _visible(ch: str) -> bool:
    """Whether a character shows: not a control or format character (zero-width,
    bidirectional overrides, the soft hyphen, tags), a variation selector or a filler."""
    if unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Co", "Cn") or ch in _FILLERS:
        return False
    return not ("\ufe00" <= ch <= "\ufe0f" or "\U000e0100" <= ch <= "\U000e01ef")


def claimed_name(text: str) -> str:
    """A ``student:`` claim as a name: without a terminal's escape sequences or characters
    that do not show, its blanks one space (``"smith\x1b[31mjohn \n"`` -> ``smithjohn``).
    """
    words = ("".join(ch for ch in _ESCAPES.sub("", word) if _visible(ch)) for word in text.split())
    return " ".join(word for word in words if word)


def folded(name: str) -> str:
    """A name as compared with another: compatibility-normalized, case-folded, without
    blanks (``SmithJohn``, ``Smith John``, ``smithjohn `` and ``ｓｍｉｔｈjohn`` are
    ``smithjohn``)."""
    return "".join(claimed_name(unicodedata.normalize("NFKC", name)).split()).casefold()
