"""What a batch writes besides its gradebook (grading.gradebooks): feedback files, a class
summary, the HTML page of an ungradable submission — and the helpers the gradebooks share:
atomic writes, CSV cells, file names.

Every writer is a function of the sorted records alone, so the same inputs give
byte-identical files.

Student names, paths, reasons and messages are untrusted: a CSV cell that a
spreadsheet would read as a formula gets a leading ``'`` (OWASP's CSV injection
advice), Markdown gets them escaped (``report.markdown.escape_text``), and file
names come from :func:`file_names`, which never gives two students one file.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tempfile
import unicodedata
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path

from ..report.markdown import code_span, escape_text, markdown_document, shown_points

HISTOGRAM_BINS = 10
# a spreadsheet reads a cell starting so as a formula (OWASP: CSV injection)
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r", "\n", "\0", "＝", "＋", "－", "＠")
HASH_DIGITS = 8  # of the SHA-256 of a student's name, in a file name
SLUG_LENGTH = 40
# names a slug alone may not take: the class page, Windows devices, what a hash looks like
RESERVED = {"index", "con", "prn", "aux", "nul"} | {
    f"{d}{i}" for d in ("com", "lpt") for i in range(10)
}
_HASHED = re.compile(rf"-[0-9a-f]{{{HASH_DIGITS},}}$")


def write_atomic(path: str | Path, text: str | Iterable[str]) -> None:
    """Write a file so that a reader sees the old one or the new one, never half of either
    (``text`` may come in pieces: a class's gradebook is written as it is made)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(tmp, 0o666 & ~current_umask())  # as open() would: mkstemp's 0600 hides it
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.writelines([text] if isinstance(text, str) else text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def current_umask() -> int:
    """The process's umask (read by setting it, then putting it back)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def number(x: float) -> str:
    return f"{x:g}"


def cell(text: str) -> str:
    """A CSV text cell no spreadsheet reads as a formula: ``'`` before one that starts
    (after any blanks) with ``=``, ``+``, ``-``, ``@``, a tab or a line break. Numbers
    are written by :func:`number`, never through here, so they stay numbers."""
    return "'" + text if text.lstrip(" ").startswith(FORMULA_STARTS) else text


def slug(student: str) -> str:
    """The readable part of a file name: ASCII letters, digits, ``_`` and ``-``
    (``José Díaz`` -> ``jose-diaz``); ``student`` if nothing is left (``张三``)."""
    ascii_text = unicodedata.normalize("NFKD", student).encode("ascii", "ignore").decode()
    words = re.sub(r"[^a-z0-9_]+", "-", ascii_text.lower()).strip("-_")
    return words[:SLUG_LENGTH].rstrip("-_") or "student"


def safe_name(student: str, digits: int = HASH_DIGITS) -> str:
    """A file name (without extension) for a student id: the slug alone when it *is* the
    id (``alice``), else the slug and the start of the SHA-256 of the exact id
    (``José`` -> ``jose-`` and 8 hex digits), so that ids differing in accents, case or
    script never share a file. A slug alone never ends like a hash, nor is ``index``."""
    plain = slug(student)
    if plain == student and plain not in RESERVED and not _HASHED.search(plain):
        return plain
    return f"{plain}-{name_hash(student)[:digits]}"


def name_hash(student: str) -> str:
    """The SHA-256 of a student id's exact text (UTF-8), in hex."""
    return hashlib.sha256(student.encode("utf-8")).hexdigest()


def file_names(students: list[str]) -> dict[str, str]:
    """Each student id's file name (without extension), no two alike: the ids whose
    names would still clash get more of the hash (up to all of it)."""
    names = {s: safe_name(s) for s in students}
    for digits in (16, 32, 64):
        taken: dict[str, list[str]] = defaultdict(list)
        for s, n in names.items():
            taken[n].append(s)
        clashes = [s for group in taken.values() if len(group) > 1 for s in group]
        if not clashes:
            break
        names.update({s: safe_name(s, digits) for s in clashes})
    return names


def feedback_markdown(record: dict) -> str:
    """The student's feedback: their score, then what ``fbdcheck check`` would say."""
    score = f"{number(record['score'])} / {number(record['max'])}"
    head = f"**{escape_text(record['student'])}**: {score}"
    if record["status"] == "ungradable":
        head += f" — not graded: {escape_text(record['reason'])}"
    if record.get("note"):
        head += f"\n\n*{escape_text(record['note'])}*"
    body = markdown_document(record["result"]) if record.get("result") else ""
    return f"{head}\n\n{body}" if body else head + "\n"


def diagnosis_kinds(record: dict) -> set[str]:
    """The diagnosis kinds in one record (equations, answers, the diagram against the key):
    its ``kinds``, found in the whole result whatever the feedback level shows; else those
    its document shows."""
    if "kinds" in record:
        return set(record["kinds"]) - {"reference"}
    doc = record.get("result") or {}
    kinds = {d["kind"] for e in doc.get("equations", []) for d in e["diagnosis"]}
    kinds |= {d["kind"] for a in doc.get("answers", []) for d in a.get("diagnosis", [])}
    kinds |= {d["kind"] for d in (doc.get("key") or {}).get("diagram", [])}
    return kinds - {"reference"}


def summary(records: Iterable[dict]) -> dict:
    """Score distribution and how often each diagnosis kind occurred, with where (one pass
    over the records: one in memory at a time)."""
    bins = [0] * HISTOGRAM_BINS
    where: dict[str, list[str]] = defaultdict(list)
    scores, ungradable, count, most = [], [], 0, None
    for r in records:
        count += 1
        most = r["max"] if most is None else most
        for kind in sorted(diagnosis_kinds(r)):
            where[kind].append(r["student"])
        if r["status"] != "graded":
            ungradable.append({"student": r["student"], "reason": r["reason"]})
            continue
        scores.append(r["score"])
        fraction = r["score"] / r["max"] if r["max"] else 0.0
        bins[min(HISTOGRAM_BINS - 1, int(fraction * HISTOGRAM_BINS))] += 1
    scores.sort()
    return {
        "submissions": count,
        "graded": len(scores),
        "ungradable": ungradable,
        "mean": round(sum(scores) / len(scores), 6) if scores else None,
        "median": scores[len(scores) // 2] if scores else None,
        "max": most,
        "histogram": [
            {"from": i / HISTOGRAM_BINS, "to": (i + 1) / HISTOGRAM_BINS, "count": n}
            for i, n in enumerate(bins)
        ],
        "kinds": {
            k: {"count": len(v), "submissions": v}
            for k, v in sorted(where.items(), key=lambda kv: (-len(kv[1]), kv[0]))
        },
    }


def summary_markdown(s: dict) -> str:
    lines = [
        "# Class summary",
        "",
        f"{s['graded']} of {s['submissions']} submissions graded; "
        f"mean {shown_points(s['mean'])}, median {shown_points(s['median'])} of "
        f"{shown_points(s['max'])}.",
        "",
        "## Scores",
        "",
        "| fraction of the points | submissions |",
        "|---|---:|",
    ]
    lines += [
        f"| {b['from']:.1f}–{b['to']:.1f} | {b['count']} {'█' * b['count']} |"
        for b in s["histogram"]
    ]
    lines += ["", "## Mistakes", "", "| kind | submissions | who |", "|---|---:|---|"]
    lines += [
        f"| {code_span(k)} | {v['count']} | {', '.join(map(escape_text, v['submissions']))} |"
        for k, v in s["kinds"].items()
    ]
    if s["ungradable"]:
        lines += ["", "## Not graded", ""]
        lines += [
            f"- {escape_text(u['student'])}: {escape_text(u['reason'])}" for u in s["ungradable"]
        ]
    return "\n".join(lines) + "\n"


def part_max(record: dict, name: str) -> float:
    return record.get("part_max", {}).get(name, 0.0)


def dump(document: dict) -> str:
    return json.dumps(document, indent=2, sort_keys=True, ensure_ascii=False) + "\n"


def ungradable_page(record: dict) -> str:
    """The HTML page of a submission without a report: why it was not graded."""
    from ..markup import escape  # drops the control characters html.escape keeps
    from ..report.html import page

    body = [
        f"<h1>{escape(record['student'])}</h1>",
        f"<p>Not graded: {escape(record['reason'])}</p>",
    ]
    return page(record["student"], body)
