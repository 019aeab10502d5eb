"""The check stage: one file through the whole pipeline, within its budget.

``check_file("problems/rolling-disk-icr.yaml").status`` is ``"pass"``; the
reporters in :mod:`fbdcheck.report` turn the :class:`~fbdcheck.results.FileResult`
into text or JSON. The steps: :func:`~fbdcheck.derivation.derive_file` (read, build,
derive), then every equation and answer judged and worded, the scene's own findings,
and, with a key, :func:`~fbdcheck.key.judge_against_key`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Iterator
from pathlib import Path

from .deadline import OutOfTime, limit, within
from .derivation import DEFAULT_BUDGET, Key, derive_file, too_large
from .expressions import coordinate_symbol
from .feedback import Feedback, explain, explain_answer, show
from .feedback.kinds import Diagnosis
from .feedback.written import (
    as_declared,
    decimals_of,
    named_as,
    names_of,
    written_as,
    written_name,
)
from .field import Resample
from .load import Scalar
from .mechanics import Mechanics
from .mechanics.interactions import third_law_mismatches, weights_drawn_twice
from .results import (
    UNDEFINED,
    AnswerResult,
    EquationResult,
    FileResult,
    Problem,
    ProblemKind,
    status_of,
)
from .scene import FrictionSpec
from .verdicts import Judge
from .verdicts.judge import DEFAULT_TIME_LIMIT, AnswerVerdict, EquationVerdict
from .watchdog import each_within

__all__ = ["check_file", "check_files"]


def check_file(
    path: str | Path,
    time_limit: float = DEFAULT_TIME_LIMIT,
    seed: str = "0",
    mode: str = "exact",
    key: Key | None = None,
    budget: float | None = DEFAULT_BUDGET,
) -> FileResult:
    """Load, derive and judge one problem file (against a key's scene too, if given).

    Everything runs within ``budget`` seconds (each equation within ``time_limit``): when the
    budget runs out, what is not done yet is reported undecided and the file still gets its
    result.
    """
    result = FileResult(str(path))
    deadline = None
    try:
        with limit(budget, "checking the file") as deadline:
            partial = key is not None  # one bad force costs that force (a grade's parts)
            result, judge = derive_file(path, time_limit, seed, mode, partial)
            if judge is not None:
                _check(result, judge, key)
    except OutOfTime as exc:
        _out_of_time(result, exc)
    else:
        unfinished = result.model is not None and (
            len(result.equations) < len(result.model.equations)
            or len(result.answers) < len(result.model.answers)
        )
        if deadline is not None and deadline.passed and unfinished:
            _out_of_time(result, OutOfTime(deadline))
    if result.errors:
        result.status = "invalid"
    elif result.model is not None:
        result.status = status_of(result)
    return result


def check_files(
    paths: Iterable[str | Path], budget: float = DEFAULT_BUDGET, **options
) -> Iterator[FileResult]:
    """:func:`check_file` for each path, each within its budget by construction (in a
    worker process killed at the budget where alarms cannot interrupt: Windows)."""
    return each_within(check_file, paths, budget, _stopped, **options)


def _stopped(path: str | Path, reason: Exception) -> FileResult:
    return FileResult(str(path), status="invalid", errors=too_large(reason))


def _out_of_time(result: FileResult, reason: OutOfTime) -> None:
    """The budget ran out: what was not judged yet is undecided, and the file says why."""
    if result.model is None:  # still reading or deriving: the file could not be checked
        result.errors = too_large(reason)
        return
    for parsed in result.model.equations[len(result.equations) :]:
        verdict, message = "undecided", f"undecided: {reason} before this equation was judged"
        if parsed.error is not None:  # unparsed stays unparsed (exit 2), whatever the time
            result.errors.append(parsed.error)
            verdict, message = "unparsed", parsed.error.message
        index = len(result.equations) + 1
        result.equations.append(
            EquationResult(index, parsed.source.line, parsed.text, verdict, None, message)
        )
    for quantity, value in result.model.answers[len(result.answers) :]:
        result.answers.append(
            AnswerResult(
                quantity.text, "undecided", None, value.text, value.source.line, str(reason)
            )
        )
    result.problems.append(
        Problem(f"{reason}; the rest of the file was not checked", ProblemKind.INCOMPLETE)
    )


def _check(result: FileResult, judge: Judge, key: Key | None) -> None:
    """Judge every equation and answer of a derived file, and word the feedback (its
    numbers as written: ``9.81``, not ``981/100``)."""
    scene = judge.mech.model.scene
    with written_as(lambda: decimals_of(scene), lambda: names_of(scene)):
        try:
            _check_scene(result, judge, key)
        finally:  # out of time too: what was found is in the student's names throughout
            _as_written(result, judge)


def _as_written(result: FileResult, judge: Judge) -> None:
    """The names in the result as the student declared them (``θ''``, not ``theta''``;
    ``ΣF_y on ρ``, not ``on rho``): every sentence, and the names listed. The scene's own
    counts are left alone (a key's are shared by every submission), and so is what a rubric
    matches (a diagnosis's subject)."""
    result.undetermined = [written_name(u) for u in result.undetermined]
    result.equations = [_equation_as_declared(e) for e in result.equations]
    for a in result.answers:
        a.message, a.diagnosis = as_declared(a.message), _diagnoses_as_declared(a.diagnosis)
    result.problems = [Problem(as_declared(p), p.kind, p.line, p.column) for p in result.problems]
    if result.key is not None:
        result.key.diagram = _diagnoses_as_declared(result.key.diagram)
    dof = result.dof
    if dof is None:
        return
    unknowns = [written_name(u) for u in dof.unknowns]
    indeterminate = [written_name(u) for u in dof.indeterminate]
    asked = None if dof.asked is None else [written_name(u) for u in dof.asked]
    lists = (unknowns, indeterminate, asked, as_declared(dof.linearized_about))
    if lists != (dof.unknowns, dof.indeterminate, dof.asked, dof.linearized_about):
        result.dof = dataclasses.replace(
            dof,
            unknowns=unknowns,
            indeterminate=indeterminate,
            asked=asked,
            linearized_about=lists[-1],
        )


def _equation_as_declared(e: EquationResult) -> EquationResult:
    aim = e.aim
    if aim is not None:
        aim = dataclasses.replace(
            aim,
            body=as_declared(aim.body),
            point=as_declared(aim.point),
            along=as_declared(aim.along),
            expected=as_declared(aim.expected),
        )
    own = None if e.own_message is None else as_declared(e.own_message)
    return dataclasses.replace(
        e,
        target=None if e.target is None else as_declared(e.target),
        message=as_declared(e.message),
        hint=as_declared(e.hint),
        diagnosis=_diagnoses_as_declared(e.diagnosis),
        aim=aim,
        own_message=own,
        own_hint=as_declared(e.own_hint),
    )


def _diagnoses_as_declared(found: list[Diagnosis]) -> list[Diagnosis]:
    return [
        dataclasses.replace(
            d, message=as_declared(d.message), hint=as_declared(d.hint), term=as_declared(d.term)
        )
        for d in found
    ]


def _check_scene(result: FileResult, judge: Judge, key: Key | None) -> None:
    result.model = judge.mech.model
    result.dof = judge.mech.dof
    comparison = None
    if key is not None:  # the errors so far are parts' (an equation, a force): the rest counts
        from .key import compare_diagrams, key_report  # with a key only

        comparison = compare_diagrams(judge, key.judge)
        # kept at once: if the budget runs out judging the equations, the diagram still counts
        result.key = key_report(key, comparison)
    verdicts = _judge_equations(result, judge, key)
    result.problems += _scene_findings(judge)
    if judge.mech.model.equations:
        _equations_determine(result, judge, verdicts)
    elif not judge.mech.model.answers and judge.mech.dof.asked != []:  # a skeleton
        d = judge.mech.dof
        what = f"your {d.needed}" if d.asked is None else f"the {d.needed}"
        result.problems.append(
            Problem(
                f"no equations yet: write {what} under equations:, one per line",
                ProblemKind.NO_EQUATIONS,
            )
        )
    answers = _judge_answers(result, judge, verdicts)
    if key is not None and comparison is not None:
        from .key import judge_against_key  # with a key only

        with named_as(comparison.renaming):  # the key's feedback in the student's unknowns
            found = judge_against_key(result, judge, verdicts, answers, key, comparison)
        result.key, result.equations, result.answers = found.report, found.equations, found.answers
        if found.undetermined is not None:
            result.undetermined = found.undetermined
        result.problems += found.problems


def _judge_equations(result: FileResult, judge: Judge, key: Key | None) -> list[EquationVerdict]:
    """Each equation's verdict, kept in ``result`` with its feedback."""
    # every verdict first (quick, in the field), then the words: a wrong equation's
    # diagnosis must agree with the student's correct equations, later ones included
    verdicts = [judge.equation(i, p) for i, p in enumerate(judge.mech.model.equations, start=1)]
    judge.with_their_integrals(verdicts)  # a wrong one right on the motion by their integrals
    for v in verdicts:
        # against a key, a wrong equation is explained by the key's physics; its own
        # diagnosis is made only if the key cannot judge it (key.compare)
        own = key is None or v.verdict != "wrong"
        fb = _feedback_for(v, judge, verdicts) if own else _own_wrong()
        sides = (v.parsed.lhs, v.parsed.rhs) if v.parsed.lhs is not None else None
        line, text = v.parsed.source.line, v.parsed.text
        result.equations.append(
            EquationResult(
                v.index,
                line,
                text,
                v.verdict,
                fb.target,
                fb.message,
                fb.diagnosis,
                fb.hint,
                fb.aim,
                sides=sides,
            )  # fmt: skip
        )
        if v.parsed.error is not None:
            result.errors.append(v.parsed.error)
    return verdicts


def _own_wrong() -> Feedback:
    from .key import OWN_WRONG  # with a key only

    return OWN_WRONG


def _at(message: str, kind: ProblemKind, node: Scalar) -> Problem:
    """A finding located where ``node`` is written (a constraint)."""
    return Problem(message, kind, node.line, node.column)


def _scene_findings(judge: Judge) -> list[Problem]:
    """What is wrong with the scene itself: units, the third law, contradictions, and
    unknowns its Newton–Euler equations leave free."""
    mech, step = judge.mech, judge.time_limit
    found = _findings(step, "checking the units", ProblemKind.UNITS, _unit_problems, mech)
    found += _findings(
        step, "checking Newton's third law", ProblemKind.PHYSICS, third_law_mismatches, mech.model
    )
    found += _findings(
        step, "checking the weights", ProblemKind.PHYSICS, weights_drawn_twice, mech.model
    )
    found += [_at(c.message, ProblemKind.PHYSICS, c.constraint) for c in mech.contradictions]
    found += [
        Problem(
            f"{f.name} is a force, not an impulse: over the instant of the impact it gives "
            "none, so it is left out (draw only the impulses)",
            ProblemKind.PHYSICS,
        )
        for f in mech.model.finite_forces
    ]
    if within(step, "checking the scene's equations", False, lambda: judge.contradictory):
        found.append(Problem(_contradiction(mech), ProblemKind.SQUARES_AWAY))
        return found
    try:
        not_fixed = within(step, "solving the reference", [], judge.reference_undetermined)
        singular = False
        if not_fixed and mech.model.instant:  # free at the instant only: a singular state
            general = within(
                step, "solving the reference", not_fixed, judge.reference_undetermined, False
            )
            singular = not general
    except Resample:
        return [*found, UNDEFINED]
    names = ", ".join(written_name(str(u)) for u in not_fixed)
    if mech.model.scene.members:
        mech.dof.zero_force = within(step, "finding zero-force members", [], _zero_force, judge)
    if not_fixed and mech.dof.statics and not singular:  # statically indeterminate: no mistake
        mech.dof.indeterminate = [str(u) for u in not_fixed]
        mech.dof.equations_needed = within(
            step, "solving the reference", mech.dof.equations_needed, judge.reference_rank
        )
    elif singular:
        found.append(
            Problem(
                f"at the given instant the equations lose rank: {names} cannot be determined "
                "there (a singular configuration), although they can in general",
                ProblemKind.SQUARES_AWAY,
            )
        )
    elif not_fixed:
        found.append(
            Problem(
                "the diagram does not have enough independent equations: its Newton–Euler "
                f"equations ({mech.dof.newton_euler}) and its constraints leave {names} "
                "undetermined",
                ProblemKind.SQUARES_AWAY,
            )
        )
    return found


def _contradiction(mech: Mechanics) -> str:
    """Why a scene's equations contradict each other, in the words of its kind."""
    what = "cannot be in equilibrium" if mech.dof.statics else "contradicts itself"
    frictions = [f.name.text for f in mech.model.scene.forces if isinstance(f.vector, FrictionSpec)]
    hint = (
        f"; is {_listing(frictions)} really at its maximum (slip impending)?" if frictions else ""
    )
    return (
        f"the diagram {what}: its {mech.dof.kind} equations contradict "
        "each other for every value of the unknowns (a support or a reaction missing, a "
        f"given force nothing balances){hint}"
    )


def _zero_force(judge: Judge) -> list[str]:
    """The members whose force equilibrium makes zero (each force a declared unknown)."""
    unknowns = {str(u): u for u in judge.mech.unknowns}
    return [
        m.name.text
        for m in judge.mech.model.scene.members
        if m.force.text in unknowns and judge.implied_zero(unknowns[m.force.text])
    ]


def _equations_determine(result: FileResult, judge: Judge, verdicts: list[EquationVerdict]) -> None:
    """Which unknowns the student's equations leave undetermined."""
    step = judge.time_limit
    try:
        free = within(step, "solving your equations", None, judge.undetermined, verdicts)
    except Resample:
        free = []
        if UNDEFINED not in result.problems:
            result.problems.append(UNDEFINED)
    if free is None:
        late = f"which unknowns your equations determine took over {step:g} s"
        result.problems.append(Problem(late, ProblemKind.INCOMPLETE))
    result.undetermined = [str(u) for u in free or []]
    along = [v.index for v in verdicts if v.on_trajectory]
    if result.undetermined and along and not judge.told_on_the_motion(verdicts):
        which = ", ".join(map(str, along))
        result.problems.append(
            Problem(
                f"equation {which} {'holds' if len(along) == 1 else 'hold'} only on the "
                "trajectory from the initial state, so for every state it determines nothing:"
                " to count, write it for every state (the rates as rates, not put in from the "
                "energy)",
                ProblemKind.MISSING,
            )
        )
    asked = judge.mech.model.scene.find
    if asked is not None:  # find: only these must be determined (a method of sections)
        wanted = _wanted(judge, [u.text for u in asked])
        result.undetermined = [u for u in result.undetermined if u in wanted]
    elif result.dof is not None and result.dof.indeterminate:
        _indeterminate(result, judge, verdicts)


def _wanted(judge: Judge, asked: list[str]) -> set[str]:
    """The unknowns ``find:`` asks for, an acceleration as the free accelerations it is made
    of (``x''`` eliminated by ``x = R*theta`` is ``theta''``)."""
    wanted = set()
    for name in asked:
        if not name.endswith("''"):
            wanted.add(name)
            continue
        made_of = judge.mech.reduction.reduce(coordinate_symbol(name[:-2], 2)).free_symbols
        wanted |= {str(s) for s in made_of if str(s).endswith("''")}
    return wanted


def _indeterminate(result: FileResult, judge: Judge, verdicts: list[EquationVerdict]) -> None:
    """A statically indeterminate scene: what equilibrium leaves free is no mistake, but
    every independent equilibrium equation must be among the student's."""
    assert result.dof is not None
    free = set(result.dof.indeterminate)
    result.undetermined = [u for u in result.undetermined if u not in free]
    left_out = within(judge.time_limit, "solving your equations", [], judge.left_out, verdicts)
    if left_out and not result.undetermined:
        labels = [judge.mech.reference[i].label for i in left_out]
        result.problems.append(
            Problem(
                "an equilibrium equation is missing: your correct equations do not include "
                f"what {_listing(labels)} says",
                ProblemKind.MISSING,
            )
        )


def _listing(labels: list[str]) -> str:
    return labels[0] if len(labels) == 1 else ", ".join(labels[:-1]) + " or " + labels[-1]


def _judge_answers(
    result: FileResult, judge: Judge, verdicts: list[EquationVerdict]
) -> list[AnswerVerdict]:
    """Each answer's verdict, kept in ``result`` with its expected value and diagnosis (by
    the student's equations: their first integrals, and their mistakes only)."""
    answers, step = [], judge.time_limit
    for quantity, value in judge.mech.model.answers:
        a = judge.answer(quantity, value, verdicts)
        answers.append(a)
        expected = None
        if a.expected is not None:
            expected = within(step, "showing the answer", None, show, a.expected)
        diagnosis = within(step, "explaining the answer", [], explain_answer, a, judge)
        result.answers.append(
            AnswerResult(
                quantity.text,
                a.verdict,
                expected,
                value.text,
                value.source.line,
                a.reason,
                diagnosis,
            )
        )
        if a.verdict == "unparsed":
            result.errors.append(quantity.error or value.error)  # type: ignore[arg-type]
    return answers


def _findings(step: float, what: str, kind: ProblemKind, fn, *args) -> list[Problem]:
    """``fn(*args)``'s findings (of ``kind``) within ``step`` seconds; if it takes longer, a
    finding that says it was not done (never a silent pass)."""
    found = within(step, what, None, fn, *args)
    if found is None:
        return [Problem(f"{what} took longer than {step:g} s; not done", ProblemKind.INCOMPLETE)]
    return [Problem(message, kind) for message in found]


def _feedback_for(
    verdict: EquationVerdict, judge: Judge, others: list[EquationVerdict]
) -> Feedback:
    """What to tell the student about one equation; the bare verdict if wording it takes
    longer than an equation's time limit (or the file's budget has run out)."""
    reason = f": {verdict.reason}" if verdict.reason else ""
    late = f"(explaining it took longer than {judge.time_limit:g} s)"
    plain = Feedback(None, f"{verdict.verdict}{reason} {late}")
    try:
        found = within(
            judge.time_limit, "wording the feedback", None, explain, verdict, judge, others
        )
    except OutOfTime:  # the file's budget: check_file reports it
        return plain
    return found if found is not None else plain


def _unit_problems(mech: Mechanics) -> list[str]:
    """Reference equations (and constraints) whose terms disagree in dimension: the units in
    given: or coordinates: are inconsistent with the scene."""
    out = []
    checks = [(r.label, r.lhs, r.rhs) for r in mech.reference]
    checks += [(f"the constraint {node.text!r}", e, 0) for node, e in mech.model.constraints]
    for label, lhs, rhs in checks:
        mismatch = mech.dimensions.equation(lhs, rhs)
        if mismatch is not None:
            out.append(f"units: in {label}, {mismatch}; check the units in given: and coordinates:")
    return out
