"""Every applicable mistake kind, made from each shipped problem's reference, diagnosed.

For each problem and each reference equation, every candidate mistake
(mechanics.mistakes) is written out as a student equation — scaled by −2 and
with one side moved, so it is not the generator's own form — checked, and its
diagnosis compared with the kind that made it.

    python benchmarks/diagnoses.py            # the kinds × problems table (Markdown)
    python benchmarks/diagnoses.py --json     # one record per case

A case counts as recovered when the made kind is among the diagnoses; "other"
means a different, equally valid explanation came first (two edits that give
the same equation, e.g. dropping a transport term that equals m·d²·α).
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from collections import defaultdict
from pathlib import Path

import sympy

from fbdcheck.expressions import parse_equation
from fbdcheck.feedback import explain, show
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


def cases(path: Path):
    """(problem, kind, text, diagnosed kinds, seconds) for every distinct mistaken equation."""
    judge = judge_for(path)
    mech = judge.mech
    seen: set[str] = set()
    for row in range(len(mech.reference)):
        for mistake in candidate_mistakes(
            mech.model, mech.reduction, mech.reference, row, judge.is_identity
        ):
            text = student_text(mistake.residual)
            if text in seen:
                continue
            seen.add(text)
            started = time.perf_counter()
            verdict = judge.equation(1, parsed(judge, text))
            if verdict.verdict != "wrong":  # the edit changed nothing (e.g. a zero term)
                continue
            kinds = [d.kind for d in explain(verdict, judge).diagnosis]
            elapsed = time.perf_counter() - started
            yield path.stem, mistake.kind, text, kinds, elapsed


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="one JSON record per case")
    ap.add_argument("problems", nargs="*", type=Path, default=PROBLEMS)
    args = ap.parse_args()
    table: dict[tuple[str, str], list[bool]] = defaultdict(list)
    times = []
    for path in args.problems:
        for problem, kind, text, kinds, seconds in cases(path):
            times.append(seconds)
            table[problem, kind].append(kind in kinds)
            if args.json:
                record = {"problem": problem, "kind": kind, "text": text, "diagnosis": kinds}
                print(json.dumps(record))
    if args.json:
        return 0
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
    total = [h for v in table.values() for h in v]
    times.sort()
    print(
        f"\n{sum(total)}/{len(total)} mistaken equations diagnosed with the kind that made "
        f"them; median {1000 * times[len(times) // 2]:.1f} ms, "
        f"p95 {1000 * times[int(len(times) * 0.95)]:.1f} ms per equation (check + diagnosis)",
        file=sys.stderr,
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
