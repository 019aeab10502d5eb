"""Every equivalence mode, and two sympy-based peers, on the labelled corpus, side by side.

    python benchmarks/equivalence.py [--json] [--every K] [--time-limit S]

Modes: fbdcheck's ``fast``, ``exact`` and ``proof``. Peers, as other graders
check an equation (Andes-style, by substituting the solution of the reference
system): ``simplify`` — ``sympy.simplify(e.subs(solution)) == 0`` — and
``equals`` — ``e.subs(solution).equals(0)``. The reference and its solution are
derived once per scene, outside the timings; each check is timed alone, under
the same time limit, in this one process.

"wrong" counts decisive verdicts that contradict the label (a correct equation
rejected or a wrong one accepted); "undecided" counts honest non-answers.

Then every shipped problem's file checked whole in ``exact`` and in ``proof`` mode,
side by side (``proof`` certifies each correct equation symbolically).

Then large pairs: a correct equation of ``rod-pinned`` padded with terms that vanish
identically (m^a·L^b·θ'^c·(sin²θ + cos²θ − 1)), from 100 to 10,000 operations, and the
same with one stray term: the ``exact`` check of each against one evaluation of it in
the field at a fresh point (``× field``), in this process.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import sympy

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from corpus import CASES, load_judge, parsed, scene_sources  # noqa: E402

from fbdcheck.deadline import OutOfTime, limit  # noqa: E402

MODES = ("fast", "exact", "proof")
PEERS = ("simplify", "equals")
CORRECT = {"matches", "combination"}


def peer_verdict(peer: str, expr: sympy.Expr) -> str:
    if peer == "simplify":
        return "correct" if sympy.simplify(expr) == 0 else "wrong"
    same = expr.equals(0)
    return "undecided" if same is None else ("correct" if same else "wrong")


def solve_reference(judge, seconds: float) -> dict | None:
    """The peers' first step: the reference system solved symbolically (None if too slow)."""
    try:
        with limit(seconds):
            (solution,) = sympy.linsolve(judge.reference, judge.unknowns)
    except OutOfTime:
        return None
    return dict(zip(judge.unknowns, solution, strict=True))


def run(cases: list[dict], seconds: float) -> dict[str, list[tuple[dict, str, float]]]:
    sources = scene_sources()
    by_scene: dict[str, list[dict]] = defaultdict(list)
    for case in cases:
        by_scene[case["scene"]].append(case)
    results: dict[str, list[tuple[dict, str, float]]] = defaultdict(list)
    for scene, group in by_scene.items():
        judges = {mode: load_judge(sources[scene], mode) for mode in MODES}
        exact = judges["exact"]
        for judge in judges.values():  # warm each engine on the scene's own first equation
            judge.equation(1, parsed(judge, group[0]["equation"]))
        solved = solve_reference(exact, 10 * seconds)
        for case in group:
            for mode, judge in judges.items():
                p = parsed(judge, case["equation"])
                judge.time_limit = seconds
                started = time.perf_counter()
                verdict = judge.equation(1, p).verdict
                elapsed = time.perf_counter() - started
                label = (
                    "correct"
                    if verdict in CORRECT
                    else "wrong"
                    if verdict == "wrong"
                    else "undecided"
                )
                results[mode].append((case, label, elapsed))
            p = parsed(exact, case["equation"])
            for peer in PEERS:
                if solved is None:  # the peer never got a solution to substitute
                    results[peer].append((case, "undecided", seconds))
                    continue
                substituted = exact.prepare(p.lhs - p.rhs)[0].xreplace(solved)
                started = time.perf_counter()
                try:
                    with limit(seconds):
                        label = peer_verdict(peer, substituted)
                except OutOfTime:
                    label = "undecided"
                results[peer].append((case, label, time.perf_counter() - started))
    return results


def summary(results: dict[str, list[tuple[dict, str, float]]]) -> dict[str, dict]:
    table = {}
    for name, rows in results.items():
        ms = sorted(1000 * t for _, _, t in rows)
        table[name] = {
            "cases": len(rows),
            "wrong": sum(label not in (case["truth"], "undecided") for case, label, _ in rows),
            "undecided": sum(label == "undecided" for _, label, _ in rows),
            "median_ms": round(statistics.median(ms), 3),
            "p95_ms": round(ms[min(len(ms) - 1, int(0.95 * len(ms)))], 3),
        }
    base = table["exact"]["median_ms"]
    for row in table.values():
        row["ratio_to_exact"] = round(row["median_ms"] / base, 2)
    return table


def padded(base: sympy.Expr, operations: int) -> sympy.Expr:
    """``base`` plus distinct terms that vanish identically, to about ``operations`` ops."""
    m, length = sympy.Symbol("m", positive=True), sympy.Symbol("L", positive=True)
    theta, rate = sympy.Symbol("theta", real=True), sympy.Symbol("theta'", real=True)
    zero = sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2 - 1
    terms, k = [base], 0
    while sympy.count_ops(sympy.Add(*terms)) < operations:  # about 11 ops a term
        batch = max(1, (operations - sympy.count_ops(sympy.Add(*terms))) // 11)
        for _ in range(batch):
            a, b, c = k % 9 + 1, k // 9 % 9 + 1, k // 81 + 1
            terms.append(m**a * length**b * rate**c * zero)
            k += 1
    return sympy.Add(*terms)


def large_pairs(sizes: tuple[int, ...] = (100, 1000, 10_000)) -> list[dict]:
    """The exact check of long equations against one field evaluation of them."""
    from fbdcheck.derivation import derive_file
    from fbdcheck.field import FieldPoint

    _, judge = derive_file(HERE.parent / "problems" / "rod-pinned.yaml", 60, "0", "exact")
    assert judge is not None
    equation = judge.mech.model.equations[0]
    base = equation.lhs - equation.rhs
    stray = sympy.Symbol("g", positive=True) * sympy.Symbol("m", positive=True) / 1000
    rows = []
    for size in sizes:
        for truth, extra in (("correct", 0), ("wrong", stray)):
            e = padded(base, size) + extra
            started = time.perf_counter()
            found = judge.prepared.membership(e)
            exact = time.perf_counter() - started
            started = time.perf_counter()
            FieldPoint(f"large/{size}/{truth}").value(e)
            field = time.perf_counter() - started
            said = "correct" if found.status == "in_span" else "wrong"
            rows.append(
                {
                    "operations": int(sympy.count_ops(e)),
                    "truth": truth,
                    "said": said,
                    "exact_ms": round(1000 * exact, 2),
                    "field_ms": round(1000 * field, 2),
                    "ratio": round(exact / field, 2),
                }
            )
    return rows


def shipped_proofs(repeat: int = 3) -> list[dict]:
    """Each shipped file in exact and in proof mode: seconds (the median of ``repeat``
    runs, the modes interleaved), undecided, the ratio."""
    from sympy.core.cache import clear_cache

    from fbdcheck.check import check_file

    rows = []
    for path in sorted((HERE.parent / "problems").glob("*.yaml")):
        row: dict = {"problem": path.stem}
        times: dict[str, list[float]] = {"exact": [], "proof": []}
        results = {}
        for _ in range(repeat):
            for mode in times:
                clear_cache()
                started = time.perf_counter()
                results[mode] = check_file(path, mode=mode, time_limit=30)
                times[mode].append(time.perf_counter() - started)
        for mode, result in results.items():
            row[f"{mode}_s"] = round(statistics.median(times[mode]), 4)
            row[f"{mode}_status"] = result.status
            row[f"{mode}_undecided"] = sum(e.verdict == "undecided" for e in result.equations)
        row["ratio"] = round(row["proof_s"] / row["exact_s"], 2)
        rows.append(row)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--every", type=int, default=1, help="use every K-th case (a quick run)")
    parser.add_argument("--time-limit", type=float, default=10.0, help="seconds per check")
    args = parser.parse_args()
    cases = json.loads(CASES.read_text())[:: args.every]
    results = run(cases, args.time_limit)
    table = summary(results)
    large = large_pairs((100, 1000) if args.every > 10 else (100, 1000, 10_000))
    shipped = shipped_proofs()
    if args.json:
        print(json.dumps({"modes": table, "shipped": shipped, "large": large}, indent=2))
        return
    print(f"{len(cases)} cases ({sum(c['truth'] == 'correct' for c in cases)} correct equations)")
    print(
        f"{'method':<10} {'wrong':>6} {'undecided':>10} {'median ms':>10} {'p95 ms':>9} "
        f"{'× exact':>8}"
    )
    for name, row in table.items():
        print(
            f"{name:<10} {row['wrong']:>6} {row['undecided']:>10} {row['median_ms']:>10.2f} "
            f"{row['p95_ms']:>9.2f} {row['ratio_to_exact']:>8.1f}"
        )
    for name, rows in results.items():
        misses = [(c, label) for c, label, _ in rows if label not in (c["truth"], "undecided")]
        if misses:
            print(f"\n{name} gets these wrong:")
            for case, label in misses:
                print(
                    f"  #{case['id']} {case['scene']} [{case['kind']}] {case['equation']} "
                    f"(truth {case['truth']}, said {label})"
                )
    print(f"\n{'problem':<32} {'exact s':>8} {'proof s':>8} {'undecided':>9} {'× exact':>8}")
    for r in shipped:
        print(
            f"{r['problem']:<32} {r['exact_s']:>8.3f} {r['proof_s']:>8.3f}"
            f" {r['proof_undecided']:>9} {r['ratio']:>8.2f}"
        )
    total = sum(r["proof_s"] for r in shipped) / sum(r["exact_s"] for r in shipped)
    print(f"{'all':<32} {'':>8} {'':>8} {'':>9} {total:>8.2f}")
    print(
        f"\n{'operations':>10} {'truth':>8} {'said':>8} {'exact ms':>9} {'field ms':>9}"
        f" {'× field':>8}"
    )
    for r in large:
        print(
            f"{r['operations']:>10} {r['truth']:>8} {r['said']:>8} {r['exact_ms']:>9.2f}"
            f" {r['field_ms']:>9.2f} {r['ratio']:>8.2f}"
        )


if __name__ == "__main__":
    main()
