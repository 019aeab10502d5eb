"""The human report: the count of unknowns and equations, then each equation and why."""

from __future__ import annotations

from typing import TYPE_CHECKING, TextIO

from ..results import FileResult, further_diagnoses, undetermined_message
from .terminal import Terminal

if TYPE_CHECKING:
    from ..mechanics.dof import DegreesOfFreedom

STYLE = {
    "matches": "green",
    "combination": "green",
    "wrong": "bold red",
    "vacuous": "yellow",
    "undecided": "yellow",
    "unparsed": "bold red",
    "correct": "green",
}
MARK = {"matches": "✓", "combination": "✓", "correct": "✓", "vacuous": "·", "undecided": "?"}
STATUS = {
    "pass": ("PASS", "bold green"),
    "fail": ("FAIL", "bold red"),
    "invalid": ("INVALID", "bold red"),
}


def render_text(results: list[FileResult], stream: TextIO, width: int | None = None) -> None:
    """for people: the DOF table, each equation's verdict and why (colour on a terminal)"""
    out = Terminal(stream, width=width)
    for r in results:
        _render_file(out, r)


def _dof_rows(r: FileResult) -> list[tuple[str, str, str, str]]:
    """The DOF table's rows: label, number, note, the number's style."""
    d = r.dof
    assert d is not None
    plural = "s" if d.constraints != 1 else ""
    one_state = d.statics or d.impact  # no coordinates: no degrees of freedom to count
    rows = (
        []
        if one_state
        else [
            ("coordinates", str(d.coordinates), "", ""),
            ("constraints", str(d.constraints), "", ""),
            ("degrees of freedom", str(d.dof), "", ""),
        ]
    )
    rows.append(("unknowns", str(len(d.unknowns)), ", ".join(d.unknowns), ""))
    available = d.kind
    if d.constraints or not one_state:
        available += f" + {d.constraints} constraint{plural}"
    rows.append(("equations available", str(d.equations_available), available, ""))
    if d.indeterminate:
        free = ", ".join(d.indeterminate)
        note = f"statically indeterminate: equilibrium cannot determine {free}"
        rows.append(("determinate", "no", note, "yellow"))
    elif d.statics and d.squares_away:
        rows.append(("determinate", "yes", "equations = unknowns", ""))
    elif d.statics:
        rows.append(("determinate", "no", _unbalanced(d), "red"))
    elif d.squares_away:
        rows.append(("enough equations", "yes", "equations available = unknowns", ""))
    else:
        rows.append(("enough equations", "no", _unbalanced(d), "red"))
    if d.linearized_about:
        rows.append(("linearized about", "", d.linearized_about, ""))
    if d.zero_force:
        rows.append(("zero-force members", str(len(d.zero_force)), ", ".join(d.zero_force), ""))
    number = str(d.equations_needed) if d.asked is None else ""  # find: as few as determine it
    rows.append(("you need", number, d.needed.removeprefix(number).lstrip(), ""))
    return rows


def _unbalanced(d: DegreesOfFreedom) -> str:
    """What is wrong with a count that does not square away: "more equations than unknowns
    (5 against 4)"."""
    more = "more" if d.equations_available > len(d.unknowns) else "fewer"
    return f"{more} equations than unknowns ({d.equations_available} against {len(d.unknowns)})"


def _dof_table(out: Terminal, r: FileResult) -> None:
    rows = _dof_rows(r)
    label = max(len(row[0]) for row in rows)
    number = max(len(row[1]) for row in rows)
    for name, value, note, style in rows:
        out.line(
            (name.ljust(label), "bold"),
            "  ",
            (value.rjust(number), style),
            "  ",
            note,
            indent=4,
            hang=label + number + 4,
        )


def _render_file(out: Terminal, r: FileResult) -> None:
    word, style = STATUS[r.status]
    out.line((r.path, "bold"), f" — {r.title}" if r.title else "", hang=4)
    for e in r.errors:
        out.line((e.format(r.path), "red"), indent=2, wrap=False)
    if r.dof is not None:
        if r.dof.impact:
            heading = " (impulses over an instant: velocities before and after)"
            out.line(("Impact", "bold underline"), heading, indent=2)
        elif r.dof.statics:
            heading = " (no coordinates: every body at rest)"
            out.line(("Equilibrium", "bold underline"), heading, indent=2)
        else:
            out.line(
                ("Degrees of freedom", "bold underline"), " (unknowns against equations)", indent=2
            )
        _dof_table(out, r)
    for p in r.problems:
        out.line((p, "red"), indent=2, hang=2)
    if r.key is not None:
        _render_key(out, r)
    if r.equations:
        out.line(("Equations", "bold underline"), indent=2)
    for eq in r.equations:
        s = STYLE.get(eq.verdict, "")
        mark = MARK.get(eq.verdict, "✗")
        where = f" {eq.index:>2}  line {eq.line:<4} "  # a wrapped equation goes on under itself
        out.line((mark, s), where, eq.text, indent=2, hang=len(mark + where))
        out.line((eq.message, s), indent=11)
        found = [(d.kind, d.message) for d in eq.diagnosis]
        for label, _, message in further_diagnoses(eq.message, found):
            out.line(f"{label}: {message}", indent=11)
    if r.undetermined:
        numbered = [(e.index, e.verdict) for e in r.equations]
        out.line((undetermined_message(r.undetermined, numbered), "red"), indent=2)
    elif r.dof is not None and any(e.verdict in ("matches", "combination") for e in r.equations):
        asked = r.model is not None and r.model.scene.find is not None
        every = (
            "every unknown asked for (find:)"
            if asked
            else "every unknown equilibrium determines"
            if r.dof.indeterminate
            else "every unknown"
        )
        out.line(f"Your correct equations determine {every}.", indent=2)
    _render_answers(out, r)
    out.line((word, style), indent=2)
    out.blank()


def _render_key(out: Terminal, r: FileResult) -> None:
    assert r.key is not None
    out.line(("Diagram against the key", "bold underline"), f" ({r.key.path})", indent=2)
    for d in r.key.diagram:
        out.line((f"✗ {d.message}", "red"), indent=2, hang=2)
    if not r.key.diagram:
        out.line(("✓ the same forces and couples as the key's", "green"), indent=2)
    renamed = [f"{k} = {v}" for k, v in r.key.unknowns.items() if k != v]
    if renamed:
        out.line(f"your names in the key's terms: {', '.join(renamed)}", indent=2, hang=2)


def _render_answers(out: Terminal, r: FileResult) -> None:
    if r.answers:
        out.line(("Answers", "bold underline"), indent=2)
    for a in r.answers:
        s = STYLE.get(a.verdict, "bold red")
        mark = MARK.get(a.verdict, "✗")
        expected = f"; expected {a.expected}" if a.verdict != "correct" and a.expected else ""
        reason = f" ({a.message})" if a.message else ""
        out.line(
            (f"{mark} {a.quantity} = {a.given}: {a.verdict}{reason}{expected}", s), indent=2, hang=4
        )
        for d in a.diagnosis:
            out.line(d.message, indent=4)
