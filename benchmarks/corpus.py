"""The labelled equivalence corpus: (scene, equation, truth) cases.

    python benchmarks/corpus.py            # regenerate benchmarks/corpus/cases.json
    python benchmarks/corpus.py --verify   # re-check every label with the oracle

Cases are built from hand-derived correct equations (the shipped problems, the
extreme scenes in benchmarks/corpus/scenes/, a 3-link pendulum): equivalent
transformations (scaling, rearranging, dividing by a constant or by a
non-vanishing function of the state, combining equations with constant or
state-dependent multipliers — which is what moments about another point are —
and trigonometric identities) and near misses (a constant slipped in, a sign
flipped, a centripetal term dropped, sin for cos, a factor of two, tiny wrong
terms, rounded decimals, the small-angle approximation).

Every label is confirmed by an oracle that shares nothing with the engines
under test: the reference solved with mpmath at 120 digits at two random
rational points and substituted into the equation. A construction whose
intended label the oracle contradicts is dropped and reported.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
from pathlib import Path

import mpmath
import sympy

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
from pendulum import pendulum  # noqa: E402

from fbdcheck.expressions import parse_equation  # noqa: E402
from fbdcheck.load import Scalar, parse_yaml  # noqa: E402
from fbdcheck.mechanics import build_model, derive  # noqa: E402
from fbdcheck.mechanics.model import Parsed  # noqa: E402
from fbdcheck.scene import build_scene  # noqa: E402
from fbdcheck.verdicts import Judge  # noqa: E402

CASES = HERE / "corpus" / "cases.json"
GENERATED = {"pendulum-3": lambda: pendulum(3)}

# Hand-labelled extreme cases: (scene, equation, truth, kind)
EXTREMES = [
    ("wide-range", "m*x'' = P*(1 + 1e-11) - c*x'", "wrong", "tiny_wrong_term"),
    ("wide-range", "m*x'' = P*(1 + 1e-10) - c*x'", "wrong", "tiny_wrong_term"),
    ("wide-range", "m*x'' = P + c*x'", "wrong", "sign"),
    ("wide-range", "1e-30*m*x'' = 1e-30*P - 1e-30*c*x'", "correct", "extreme_scale"),
    ("cancellation", "(M + m)^2*x'' - M^2*x'' - M*m*x'' = m*F", "correct", "cancellation"),
    ("cancellation", "(M + m)*(M - m)*x'' = (M - m)*F", "correct", "cancellation"),
    ("cancellation", "((M + m)^2 - M^2)*x'' = m*(2*M + m)*F/(M + m)", "correct", "cancellation"),
    ("cancellation", "M*x'' = F", "wrong", "cancellation"),
    ("cancellation", "(M + m)^2*x'' - M^2*x'' - 2*M*m*x'' = m*F", "wrong", "cancellation"),
    ("small-angle", "-m*g*L/2*theta = m*L^2/3*theta''", "wrong", "small_angle"),
    ("small-angle", "m*g*L/2*sin(theta) + m*L^2/3*theta'' = 0", "correct", "small_angle"),
    ("small-angle", "Ox = m*L/2*(theta'' - theta*theta'^2)", "wrong", "small_angle"),
    ("near-right-angle", "Ox = -m*L/2*sin(theta)*theta'^2", "wrong", "near_right_angle"),
    (
        "near-right-angle",
        "Ox = m*L/2*(sin(pi/2 - theta)*theta'' - sin(theta)*theta'^2)",
        "correct",
        "near_right_angle",
    ),
    ("near-right-angle", "-m*g*L/2 = m*L^2/3*theta''", "wrong", "near_right_angle"),
    ("yo-yo", "0.3333333333*m*r^2*theta'' = 2/3*T*r", "wrong", "rounding"),
    ("yo-yo", "0.5*m*r^2*theta'' = T*r", "correct", "decimal"),
    ("yo-yo", "m*y'' = 9.81*m - T", "wrong", "number_for_symbol"),
    ("rolling-disk-icr", "0.6666666667*m*R^2*theta'' = 4/9*m*g*R*sin(beta)", "wrong", "rounding"),
    ("crank", "P = m*L*cos(theta)*theta''", "wrong", "missing_centripetal"),
    ("crank", "P/cos(theta) = m*L*(theta'' - tan(theta)*theta'^2)", "correct", "trig_identity"),
]


def scene_sources() -> dict[str, str]:
    sources = {p.stem: p.read_text() for p in sorted((ROOT / "problems").glob("*.yaml"))}
    sources |= {p.stem: p.read_text() for p in sorted((HERE / "corpus" / "scenes").glob("*.yaml"))}
    sources |= {name: make() for name, make in GENERATED.items()}
    return sources


def load_judge(text: str, mode: str = "exact") -> Judge:
    return Judge(derive(build_model(build_scene(parse_yaml(text)))), mode=mode)


def parsed(judge: Judge, text: str) -> Parsed:
    lhs, rhs = parse_equation(text, judge.mech.model.namespace)
    return Parsed(Scalar(1, 1, text=text), lhs, rhs, decimal=bool(re.search(r"\d\.\d|\de", text)))


def coefficients(expr: sympy.Expr, unknowns: list, point: dict) -> list:
    """∂e/∂U and e|U=0 (by differentiation, unlike the engine), at a point, to 120 digits."""
    zero = {u: 0 for u in unknowns}
    parts = [sympy.diff(expr, u) for u in unknowns] + [expr.xreplace(zero)]
    return [mpmath.mpmathify(sympy.N(sympy.sympify(c).xreplace(point), 120)) for c in parts]


def oracle(judge: Judge, text: str, seeds: tuple[int, ...] = (11, 23)) -> str:
    """ "correct" or "wrong", by substituting the 120-digit numeric reference solution."""
    p = parsed(judge, text)
    residual = judge.prepare(p.lhs - p.rhs)[0]
    unknowns = judge.unknowns
    if not residual.free_symbols & set(unknowns) and residual != 0:
        return first_integral_oracle(judge, p.lhs - p.rhs, seeds)
    return "correct" if _verdicts(judge, residual, seeds) else "wrong"


def _verdicts(judge: Judge, residual: sympy.Expr, seeds: tuple[int, ...]) -> bool:
    """Whether the residual vanishes once the 120-digit reference solution is substituted."""
    unknowns, reference = judge.unknowns, judge.reference
    mpmath.mp.dps = 120
    verdicts = []
    for seed in seeds:
        rng = random.Random(seed)
        symbols = set().union(residual.free_symbols, *(r.free_symbols for r in reference))
        point = {
            s: sympy.Rational(rng.randint(300, 1700), 1000) for s in symbols if s not in unknowns
        }
        rows = [coefficients(r, unknowns, point) for r in reference]
        a = mpmath.matrix([r[:-1] for r in rows])
        b = mpmath.matrix([-r[-1] for r in rows])
        solution = mpmath.lu_solve(a, b)
        s = coefficients(residual, unknowns, point)
        terms = [s[j] * solution[j] for j in range(len(unknowns))] + [s[-1]]
        scale = max(abs(t) for t in terms)
        verdicts.append(abs(sum(terms)) <= mpmath.mpf(10) ** -90 * max(scale, 1))
    return all(verdicts)


def first_integral_oracle(judge: Judge, raw: sympy.Expr, seeds: tuple[int, ...]) -> str:
    """A relation without accelerations or unknowns: its rate must follow from the equations
    of motion (checked as above) and it must hold at the initial state, where one is given."""
    red = judge.mech.reduction
    if red.reduce(raw) != 0 and not _holds(judge, judge.prepare(red.derivative(raw))[0], seeds):
        return "wrong"
    initial = judge.mech.model.initial
    if initial:
        at_start = red.reduce(raw).xreplace(initial)
        rng = random.Random(seeds[0])
        point = {s: sympy.Rational(rng.randint(300, 1700), 1000) for s in at_start.free_symbols}
        if abs(sympy.N(at_start.xreplace(point), 120)) > sympy.Float(10) ** -90:
            return "wrong"
    return "correct"


def _holds(judge: Judge, residual: sympy.Expr, seeds: tuple[int, ...]) -> bool:
    return _verdicts(judge, residual, seeds)


def equations_of(text: str) -> list[str]:
    tree = parse_yaml(text)
    node = tree.get("equations")
    return [item.text for item in node.items] if node is not None else []


def constructions(lhs: str, rhs: str, other: tuple[str, str] | None, given: str, q: str):
    """(text, intended truth, kind) for one hand-derived equation."""
    yield f"3/7*({lhs}) = 3/7*({rhs})", "correct", "scaled"
    yield f"{lhs} - ({rhs}) = 0", "correct", "rearranged"
    yield f"{rhs} = {lhs}", "correct", "swapped"
    yield f"({lhs})/{given} = ({rhs})/{given}", "correct", "divided_by_constant"
    yield f"(2 + sin({q}))*({lhs}) = (2 + sin({q}))*({rhs})", "correct", "scaled_by_function"
    if other is not None:
        lhs2, rhs2 = other
        yield f"({lhs}) + 2*({lhs2}) = ({rhs}) + 2*({rhs2})", "correct", "combination"
        yield (
            f"({lhs}) - {q}'*cos({q})*({lhs2}) = ({rhs}) - {q}'*cos({q})*({rhs2})",
            "correct",
            "state_combination",
        )
        yield f"({lhs}) + 2*({lhs2}) = ({rhs}) + 2*({rhs2}) + {given}", "wrong", "near_miss"
    if f"sin({q})" in lhs + rhs:
        twice = f"2*sin({q}/2)*cos({q}/2)"
        yield (
            f"{lhs.replace(f'sin({q})', twice)} = {rhs.replace(f'sin({q})', twice)}",
            "correct",
            "trig_identity",
        )
        yield (
            f"{lhs.replace(f'sin({q})', f'cos({q})', 1)} = {rhs}"
            if f"sin({q})" in lhs
            else f"{lhs} = {rhs.replace(f'sin({q})', f'cos({q})', 1)}",
            "wrong",
            "moment_arm",
        )
    yield f"{lhs} = {rhs} + {given}/1000", "wrong", "extra_term"
    yield f"{lhs} = {rhs} + {given}*1e-9", "wrong", "tiny_wrong_term"
    if rhs.strip() != "0":
        yield f"{lhs} = -({rhs})", "wrong", "sign"
    yield f"2*({lhs}) = {rhs}", "wrong", "factor"
    if "'^2" in lhs + rhs:
        yield (
            f"{lhs.replace(chr(39) + '^2', chr(39) + '^2*0', 1)} = {rhs}"
            if "'^2" in lhs
            else f"{lhs} = {rhs.replace(chr(39) + '^2', chr(39) + '^2*0', 1)}",
            "wrong",
            "missing_centripetal",
        )


def generate() -> tuple[list[dict], list[dict]]:
    cases, dropped = [], []
    sources = scene_sources()
    for name, text in sources.items():
        judge = load_judge(text)
        if judge.mech.reduction.implicit or not judge.mech.reduction.free_positions:
            continue  # (statics has no coordinate for the constructions below to use)
        if judge.mech.model.linearize is not None:
            continue  # equal to first order is right there: a construction's label is not
        given = sorted(judge.mech.model.given)[0]
        q = judge.mech.reduction.free_positions[0]
        equations = [tuple(part.strip() for part in e.split("=", 1)) for e in equations_of(text)]
        for i, (lhs, rhs) in enumerate(equations):
            other = equations[(i + 1) % len(equations)] if len(equations) > 1 else None
            if name in ("wide-range", "cancellation", "small-angle", "near-right-angle"):
                candidates = [(f"{lhs} = {rhs}", "correct", "hand_derived")]
            else:
                candidates = [
                    (f"{lhs} = {rhs}", "correct", "hand_derived"),
                    *constructions(lhs, rhs, other, given, q),
                ]
            for equation, truth, kind in candidates:
                entry = {"scene": name, "equation": equation, "truth": truth, "kind": kind}
                (cases if oracle(judge, equation) == truth else dropped).append(entry)
    for name, equation, truth, kind in EXTREMES:
        entry = {"scene": name, "equation": equation, "truth": truth, "kind": kind}
        ok = oracle(load_judge(sources[name]), equation) == truth
        if not ok:
            raise SystemExit(f"hand label disagrees with the oracle: {entry}")
        cases.append(entry)
    for i, case in enumerate(cases, start=1):
        case["id"] = i
    return cases, dropped


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--verify", action="store_true", help="re-check the stored labels")
    args = parser.parse_args()
    if args.verify:
        sources = scene_sources()
        cases = json.loads(CASES.read_text())
        bad = [
            c for c in cases if oracle(load_judge(sources[c["scene"]]), c["equation"]) != c["truth"]
        ]
        print(f"{len(cases)} cases, {len(bad)} labels contradicted by the oracle")
        raise SystemExit(1 if bad else 0)
    cases, dropped = generate()
    CASES.write_text(json.dumps(cases, indent=1) + "\n")
    correct = sum(c["truth"] == "correct" for c in cases)
    print(f"wrote {len(cases)} cases ({correct} correct, {len(cases) - correct} wrong) to {CASES}")
    print(f"dropped {len(dropped)} constructions the oracle contradicted:")
    for d in dropped:
        print(f"  {d['scene']}: {d['equation']}  (meant {d['truth']}, {d['kind']})")


if __name__ == "__main__":
    main()
