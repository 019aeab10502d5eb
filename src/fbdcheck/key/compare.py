"""A student's equations and answers judged by the key's physics, after their diagram has
been compared with the key's (the renaming of their unknowns into the key's).

:func:`judge_against_key` returns a :class:`KeyJudgement`: new equation and answer
results for the caller to keep, never changes to the ones it was given.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import sympy

from ..deadline import within
from ..derivation import Key
from ..feedback import Feedback, explain, explain_answer, show
from ..feedback.explanations import dimension_of
from ..feedback.kinds import Diagnosis, finding
from ..feedback.written import written_name
from ..field import Resample
from ..mechanics.model import Parsed
from ..mechanics.symbols import TIME_SYMBOL, coordinate_symbol
from ..results import (
    UNDEFINED,
    AnswerResult,
    EquationResult,
    FileResult,
    KeyReport,
    Problem,
    ProblemKind,
)
from ..verdicts import Judge
from ..verdicts.judge import AnswerVerdict, EquationVerdict
from .diagram import Comparison

OWN_WRONG = Feedback(None, "wrong: it does not follow from your own diagram")
"""The message of a wrong equation against a key before the key's physics explains it."""


@dataclass
class KeyJudgement:
    """What the comparison with a key found: the report and the results to use instead."""

    report: KeyReport
    equations: list[EquationResult]
    answers: list[AnswerResult]
    undetermined: list[str] | None = None  # unknowns the equations leave free, by the key
    problems: list[Problem] = field(default_factory=list)


def translated(parsed: Parsed, renaming: dict, key: Judge) -> Parsed | str:
    """A student's equation or answer in the key's unknowns, or why it cannot be."""
    if parsed.lhs is None:
        return "it did not parse"
    exprs = [parsed.lhs] + ([parsed.rhs] if parsed.rhs is not None else [])
    out = [e.xreplace(renaming) for e in exprs]
    model = key.mech.model
    known = set(model.given.values()) | set(model.unknowns) | set(key.accelerations)
    known |= {coordinate_symbol(q, k) for q in model.coordinates for k in range(2)}
    known |= set(model.speeds) | {TIME_SYMBOL}
    foreign = sorted({str(s) for e in out for s in e.free_symbols} - {str(s) for s in known})
    if foreign:
        return f"it uses {', '.join(foreign)}, which the key's scene does not have"
    return Parsed(parsed.source, out[0], out[1] if len(out) > 1 else None, decimal=parsed.decimal)


def key_report(key: Key, comparison: Comparison) -> KeyReport:
    """The report of a diagram compared with the key's, before any equation is judged."""
    # in the key's own terms, whatever names the feedback is shown in (feedback.written)
    renaming = {  # a renamed coordinate once, not with each of its rates; theirs as written
        written_name(str(k)): sympy.sstr(v).replace("**", "^")
        for k, v in comparison.renaming.items()
        if not str(k).endswith("'")
    }
    return KeyReport(key.path, comparison.findings, renaming, marks=comparison.marks)


def judge_against_key(
    result: FileResult,
    judge: Judge,
    verdicts: list[EquationVerdict],
    answers: list[AnswerVerdict],
    key: Key,
    comparison: Comparison,
) -> KeyJudgement:
    """Judge every equation and answer by the key's physics, the diagrams compared."""
    report = key_report(key, comparison)
    equations, key_rows, judged, by_key = [], [], [], []
    for v, e in zip(verdicts, result.equations, strict=True):
        new, kv = _equation(v, e, judge, key.judge, comparison)
        equations.append(new)
        if kv is not None:
            judged.append(new)
            by_key.append(kv)
            if kv.correct and kv.row is not None:
                key_rows.append(kv)
    report.aimed = _aimed(judged, key.judge)
    found = _answers(answers, result, comparison, key, report, by_key)
    out = KeyJudgement(report, equations, found)
    along = [kv for kv in by_key if kv.correct and kv.on_trajectory]  # on the motion only
    _coverage(out, key.judge, key_rows + along, bool(verdicts))
    own, theirs = judge.mech.dof, key.judge.mech.dof
    # squares away by rank too: an unknown the scene's equations leave free (a force left
    # out) is no diagram that squares away, whatever the counts say
    free = any(p.kind is ProblemKind.SQUARES_AWAY for p in result.problems)
    report.same_dof = own.dof == theirs.dof and own.squares_away and not free
    return out


def _equation(
    v: EquationVerdict, e: EquationResult, judge: Judge, key: Judge, comparison: Comparison
) -> tuple[EquationResult, EquationVerdict | None]:
    """One equation judged by the key (and the key's verdict, if it could judge it). Each
    message made here has its hint too, made of the hints of the messages it embeds."""
    e = replace(e, own_verdict=e.verdict, own_message=e.message, own_hint=e.hint)
    if v.verdict == "unparsed":  # its message says where and why; nothing to judge
        return e, None
    parsed = translated(v.parsed, comparison.renaming, key)
    kv = key.equation(v.index, parsed) if not isinstance(parsed, str) else None
    if e.message == OWN_WRONG.message and (kv is None or kv.verdict == "undecided"):
        fb = explain(v, judge)  # the key cannot judge it: say what is wrong by its own
        e = replace(
            e,
            target=fb.target,
            message=fb.message,
            diagnosis=fb.diagnosis,
            hint=fb.hint,
            aim=fb.aim,
        )
        e.own_message, e.own_hint = e.message, e.hint
    if kv is None:
        note = f" (not judged against the key: {parsed})"
        return replace(e, message=e.message + note, hint=_hint(e) + note), None
    fb = explain(kv, key)
    if kv.verdict == "undecided":
        message = f"{e.message} (against the key: {fb.message})"
        hint = f"{_hint(e)} (against the key: {_hint(fb)})"
        return replace(e, verdict=v.verdict, target=fb.target, message=message, hint=hint), kv
    e = replace(e, verdict=kv.verdict, target=fb.target)
    if kv.correct and not v.correct and v.verdict == "wrong":
        but = " — but it does not follow from your own diagram"
        return replace(e, message=fb.message + but, hint=_hint(fb) + but, diagnosis=[]), kv
    if not kv.correct and v.correct and comparison.findings:
        differs = (
            "right for your diagram, but your diagram differs from the key's; for the problem "
            "it is "
        )
        summary = _differences(comparison)
        return replace(
            e,
            message=differs + fb.message,
            hint=differs + _hint(fb),
            diagnosis=[*fb.diagnosis, summary],
            aim=fb.aim,
        ), kv
    return replace(e, message=fb.message, diagnosis=fb.diagnosis, hint=fb.hint, aim=fb.aim), kv


def _differences(comparison: Comparison) -> Diagnosis:
    """The ``diagram`` finding of an equation right for the student's diagram only: what
    differs, each finding's message (its hint, for ``feedback: hint``)."""
    found = comparison.findings
    summary = finding("diagram", "; ".join(d.message for d in found))
    if all(d.hint for d in found):
        summary.hint = "; ".join(dict.fromkeys(d.hint for d in found))
    return summary


def _hint(said: EquationResult | Feedback) -> str:
    """What a message says at ``feedback: hint``: its hint, or the message itself when it
    has none (it holds no term of the answer)."""
    return said.hint or said.message


def _aimed(judged: list[EquationResult], key: Judge) -> list[list[str]]:
    """For each of the key's reference equations, the diagnosis kinds of the wrong
    equations aimed at it (for partial credit)."""
    labels = [r.label for r in key.mech.reference]
    aimed: list[list[str]] = [[] for _ in labels]
    for e in judged:
        if e.verdict == "wrong" and e.target in labels:
            aimed[labels.index(e.target)] += [d.kind for d in e.diagnosis]
    return aimed


def _coverage(
    out: KeyJudgement, key: Judge, key_rows: list[EquationVerdict], any_equations: bool
) -> None:
    """Which of the key's reference equations the right equations cover, which they earn
    (covered, or by rank: the wrong equations' targets taken last), and which unknowns they
    leave free."""
    n = len(key.mech.reference)
    aimed = {i for i, kinds in enumerate(out.report.aimed) if kinds}
    alike = _alike(key, key_rows)
    try:
        covered = within(key.time_limit, "comparing with the key", None, key.covered, key_rows)
        out.report.covered = covered[:n] if covered is not None else [False] * n
        credited = within(
            key.time_limit, "crediting by rank", None, key.credited, key_rows, aimed, alike
        )
        out.report.credited = credited if credited is not None else out.report.covered
        if any_equations:
            out.undetermined = [show(u) for u in key.undetermined(key_rows)]
    except Resample:  # the key's scene is undefined at every sample point
        out.report.covered = out.report.credited = [False] * n
        out.problems.append(Problem(f"against the key: {UNDEFINED}", ProblemKind.UNDEFINED))


def _alike(key: Judge, right: list[EquationVerdict]) -> frozenset[int]:
    """The key's equations of a dimension (N, N·m) that one of the student's right
    combinations has: credit by rank goes to them first, so that ΣM about the centre for
    the key's ΣM about a corner shows in the key's moment column, not its ΣF_x."""
    found = {
        dimension_of(key, v.parsed.lhs, v.parsed.rhs)
        for v in right
        if v.verdict == "combination" and v.parsed.lhs is not None and v.parsed.rhs is not None
    }
    found.discard(None)
    zero = sympy.Integer(0)
    return frozenset(
        i for i, r in enumerate(key.mech.reference) if dimension_of(key, r.residual, zero) in found
    )


def _answers(
    answers: list[AnswerVerdict],
    result: FileResult,
    comparison: Comparison,
    key: Key,
    report: KeyReport,
    by_key: list[EquationVerdict],
) -> list[AnswerResult]:
    """Each answer judged by the key where it can be translated into the key's terms (its
    mistakes only where ``by_key``, the student's equations judged by the key, are not
    right); the report records the verdict of each of the key's quantities the answers
    give."""
    out = []
    for a, r in zip(answers, result.answers, strict=True):
        quantity = translated(a.quantity, comparison.renaming, key.judge)
        value = translated(a.value, comparison.renaming, key.judge)
        if isinstance(quantity, str) or isinstance(value, str):
            out.append(r)
            continue
        ka = key.judge.answer(quantity, value, by_key)
        for key_quantity, _ in key.judge.mech.model.answers:
            q = key_quantity.lhs
            if q is not None and any(key.judge.is_identity(quantity.lhs - s * q) for s in (1, -1)):
                report.answers[key_quantity.text] = ka.verdict
        out.append(r)
        if ka.verdict in ("correct", "wrong"):
            expected = show(ka.expected) if ka.expected is not None else None
            out[-1] = replace(  # the key's reason too: not the student's physics' words
                r,
                verdict=ka.verdict,
                expected=expected,
                message=ka.reason,
                diagnosis=explain_answer(ka, key.judge),
            )
    return out
