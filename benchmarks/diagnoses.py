"""Every applicable mistake kind, made from each shipped problem's reference, diagnosed.

For each problem and each reference equation, every candidate mistake
(mechanics.mistakes) is written out as a student equation — scaled by −2 and
with one side moved, so it is not the generator's own form — checked, and its
diagnosis compared with the kind that made it.

    python benchmarks/diagnoses.py            # the kinds × problems table, recall per kind
    python benchmarks/diagnoses.py --pairs 0  # single slips only
    python benchmarks/diagnoses.py --json     # one record per case

Two-slip equations combine two candidates of one reference equation (two different
forces or terms), up to ``--pairs`` per problem; one counts as recovered when both
kinds are named. Each diagnosis's target is also checked against the equation's
dimension (a moment equation aimed at a moment equation).

A case counts as recovered when the made kind is among the diagnoses; "other"
means a different, equally valid explanation came first (two edits that give
the same equation, e.g. dropping a transport term that equals m·d²·α).
"""

from __future__ import annotations

import argparse
import itertools
import json
import re
import sys
import time
from collections import defaultdict
from pathlib import Path

import sympy

from fbdcheck.expressions import parse_equation
from fbdcheck.feedback import explain, show
from fbdcheck.feedback.explanations import dimension_of, edits_what_was_written
from fbdcheck.load import Scalar, read_problem_file
from fbdcheck.mechanics import build_model, derive
from fbdcheck.mechanics.mistakes import candidate_mistakes
from fbdcheck.mechanics.model import Parsed
from fbdcheck.scene import build_scene
from fbdcheck.verdicts import Judge

ROOT = Path(__file__).resolve().parent.parent
PROBLEMS = sorted((ROOT / "problems").glob("*.yaml"))


def judge_for(path: Path) -> Judge:
    return Judge(derive(build_model(build_scene(read_problem_file(path)))))


def student_text(residual: sympy.Expr) -> str:
    """A mistaken reference equation as a student might write it: −2·(lhs) = −2·(rhs)."""
    terms = sympy.Add.make_args(sympy.expand(residual))
    left = sum(terms[:1], sympy.Integer(0))
    right = -sum(terms[1:], sympy.Integer(0))
    return f"{show(-2 * left)} = {show(-2 * right)}"


def parsed(judge: Judge, text: str) -> Parsed:
    lhs, rhs = parse_equation(text, judge.mech.model.namespace)
    return Parsed(Scalar(1, 1, text=text), lhs, rhs, decimal=bool(re.search(r"\d\.\d", text)))


def single_slips(judge: Judge):
    """(kinds, residual, mistake) for every candidate mistake of every reference equation."""
    mech = judge.mech
    for row in range(len(mech.reference)):
        for mistake in candidate_mistakes(
            mech.model, mech.reduction, mech.reference, row, judge.is_identity
        ):
            yield (mistake.kind,), mistake.residual, mistake


def two_slips(judge: Judge, per_problem: int):
    """(kinds, residual) for pairs of slips in one reference equation — two different
    forces or terms — spread over the equations, at most ``per_problem`` of them."""
    mech = judge.mech
    pairs = []
    for row, eq in enumerate(mech.reference):
        single = [
            m
            for m in candidate_mistakes(
                mech.model, mech.reduction, mech.reference, row, judge.is_identity
            )
            if not m.also
        ]
        pairs.append(
            [
                ((a.kind, b.kind), a.residual + b.residual - eq.residual, None)
                for a, b in itertools.combinations(single, 2)
                if a.subject != b.subject
            ]
        )
    taken = 0
    for layer in itertools.zip_longest(*pairs):  # one pair of each equation in turn
        for case in layer:
            if case is not None and taken < per_problem:
                taken += 1
                yield case


def cases(path: Path, pairs: int = 0):
    """(problem, kinds made, text, diagnosed kinds, quantity agrees, seconds) for every
    distinct mistaken equation: single slips, then up to ``pairs`` two-slip equations."""
    judge = judge_for(path)
    seen: set[str] = set()
    made = itertools.chain(single_slips(judge), two_slips(judge, pairs) if pairs else ())
    for kinds_made, residual, mistake in made:
        text = student_text(residual)
        if text in seen:
            continue
        seen.add(text)
        started = time.perf_counter()
        verdict = judge.equation(1, parsed(judge, text))
        if verdict.verdict != "wrong":  # the edit changed nothing (e.g. a zero term)
            continue
        if mistake is not None and not edits_what_was_written(mistake, verdict, judge):
            continue  # written out, it no longer shows the slip: the −2 of student_text
            # gives back the diagram's I_C where the slip halved it (the other side doubled)
        feedback = explain(verdict, judge)
        kinds = [d.kind for d in feedback.diagnosis]
        elapsed = time.perf_counter() - started
        yield path.stem, kinds_made, text, kinds, quantity_agrees(verdict, judge, feedback), elapsed


def quantity_agrees(verdict, judge: Judge, feedback) -> bool | None:
    """Whether the diagnosis is aimed at a reference equation of the student's equation's
    dimension (N at a force equation, N·m at a moment one); None where either is unknown."""
    if feedback.aim is None or verdict.parsed.lhs is None:
        return None
    mine = dimension_of(judge, verdict.parsed.lhs, verdict.parsed.rhs)
    aimed = [r for r in judge.mech.reference if r.label == feedback.target]
    if mine is None or not aimed:
        return None
    return mine == dimension_of(judge, aimed[0].lhs, aimed[0].rhs)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="one JSON record per case")
    ap.add_argument(
        "--pairs",
        type=int,
        default=12,
        metavar="N",
        help="two-slip equations per problem (0: none)",
    )
    ap.add_argument("problems", nargs="*", type=Path, default=PROBLEMS)
    args = ap.parse_args()
    table: dict[tuple[str, str], list[bool]] = defaultdict(list)
    slips: dict[int, list[bool]] = defaultdict(list)
    agree: list[bool] = []
    times = []
    for path in args.problems:
        for problem, made, text, kinds, agrees, seconds in cases(path, args.pairs):
            times.append(seconds)
            found = all(k in kinds for k in made)
            table[problem, " + ".join(made) if len(made) > 1 else made[0]].append(found)
            slips[len(made)].append(found)
            if agrees is not None:
                agree.append(agrees)
            if args.json:
                record = {
                    "problem": problem,
                    "kinds": list(made),
                    "text": text,
                    "diagnosis": kinds,
                    "aimed_at_its_dimension": agrees,
                }
                print(json.dumps(record))
    if args.json:
        return 0
    print_table({k: v for k, v in table.items() if " + " not in k[1]})
    print_recall(table)
    times.sort()
    for n, hits in sorted(slips.items()):
        print(
            f"\n{'single' if n == 1 else 'two'}-slip recall: {sum(hits)}/{len(hits)}",
            file=sys.stderr,
        )
    print(
        f"target quantity matches the equation's dimension: {sum(agree)}/{len(agree)}; "
        f"median {1000 * times[len(times) // 2]:.1f} ms, "
        f"p95 {1000 * times[int(len(times) * 0.95)]:.1f} ms per equation (check + diagnosis)",
        file=sys.stderr,
    )
    return 0


def print_table(table: dict[tuple[str, str], list[bool]]) -> None:
    """The kinds × problems table of single slips (Markdown)."""
    problems = sorted({p for p, _ in table})
    kinds = sorted({k for _, k in table})
    print("| problem | " + " | ".join(kinds) + " |")
    print("|---|" + "---:|" * len(kinds))
    for p in problems:
        cells = []
        for k in kinds:
            hits = table.get((p, k))
            cells.append(f"{sum(hits)}/{len(hits)}" if hits else "")
        print(f"| {p} | " + " | ".join(cells) + " |")


def print_recall(table: dict[tuple[str, str], list[bool]]) -> None:
    """Per kind, single- and two-slip recall (a two-slip equation counts for both its kinds:
    recovered when both are named)."""
    single: dict[str, list[bool]] = defaultdict(list)
    double: dict[str, list[bool]] = defaultdict(list)
    for (_, made), hits in table.items():
        for kind in made.split(" + "):
            (double if " + " in made else single)[kind] += hits
    print("\n| kind | single slip | two slips |\n|---|---:|---:|")
    for kind in sorted(single.keys() | double.keys()):
        cells = [f"{sum(h)}/{len(h)}" if (h := d.get(kind)) else "" for d in (single, double)]
        print(f"| {kind} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    raise SystemExit(main())
