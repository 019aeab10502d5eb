"""fbdcheck's reference derivation plus check, against sympy.physics.mechanics.KanesMethod.

    python benchmarks/derivation.py [--max-n 32] [--kane-max-n 16] [--repeat 3] [--json]

For the n-link pendulum (benchmarks/pendulum.py), n = 1, 2, 4, 8, ... : fbdcheck loads
the problem, derives the Newton–Euler reference and judges all 3n student equations;
KanesMethod derives the n equations of motion of the same system. Both run in this
process, one after the other, with sympy's cache cleared before each, and with the
garbage collector as `fbdcheck FILE` has it (fbdcheck.collection: what was imported
frozen out of its sight, the youngest generation collected less often).

Beside the wall time, the *essential work* of the same check, measured in the same run:
the reference rows and the student rows evaluated at the two sample points in F_p (the
coefficient matrices) and two ranks at each — what any rank test must do. ``growth`` is the
exponent k of t ∝ n^k from the row before; ``chars`` the size of the file, whose
equations grow with n² (link i's acceleration has i terms). Each time is the least of
``--repeat`` runs (the machine's noise only ever adds; fbdcheck's own few per-process
caches, its symbols and chain rules, are warm after the first run, as in a grader); the
runs of the three alternate, so that a slow spell of the machine falls on each alike.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path

import sympy
from sympy.core.cache import clear_cache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pendulum import pendulum

from fbdcheck import collection
from fbdcheck.check import check_file
from fbdcheck.derivation import derive_file
from fbdcheck.field import FieldPoint, affine_values
from fbdcheck.verdicts.engine import SLOTS, rank


def time_fbdcheck(path: Path) -> float:
    clear_cache()
    started = time.perf_counter()
    result = check_file(path, time_limit=600)
    elapsed = time.perf_counter() - started
    assert result.status == "pass", result.equations
    return elapsed


def time_essential(path: Path) -> float:
    """The rows of the reference and of the student's equations at the two sample points,
    and two ranks at each (the reference's, and with every equation stacked under it: all
    correct exactly when they are equal), from the derived scene (its derivation not timed)."""
    _, judge = derive_file(path, 600, "0", "exact")
    assert judge is not None
    prepared = judge.prepared
    reference = prepared.reference
    equations = [prepared.prepare(e.lhs - e.rhs)[0] for e in prepared.mech.model.equations]
    index = {u: j for j, u in enumerate(prepared.unknowns)}
    width = len(index) + 1
    started = time.perf_counter()
    for slot in SLOTS:
        point = FieldPoint(f"essential/{slot}")
        rows = [affine_values(point, e, index) for e in reference]
        mine = [affine_values(point, e, index) for e in equations]
        assert rank([*rows, *mine], width) == rank(rows, width)
    return time.perf_counter() - started


def time_kane(n: int) -> float:
    """KanesMethod on the same n uniform rods with absolute angles."""
    from sympy.physics import mechanics as me

    clear_cache()
    started = time.perf_counter()
    m, length, g = sympy.symbols("m L g", positive=True)
    q = me.dynamicsymbols(f"theta1:{n + 1}")
    u = me.dynamicsymbols(f"omega1:{n + 1}")
    frame_n = me.ReferenceFrame("N")
    origin = me.Point("O")
    origin.set_vel(frame_n, 0)
    joint, bodies, loads = origin, [], []
    for i in range(n):
        frame = frame_n.orientnew(f"B{i + 1}", "Axis", [q[i], frame_n.z])
        frame.set_ang_vel(frame_n, u[i] * frame_n.z)
        down = -frame.y  # along the link: (sin θ, −cos θ), θ from the downward vertical
        center = joint.locatenew(f"C{i + 1}", length / 2 * down)
        center.v2pt_theory(joint, frame_n, frame)
        inertia = me.inertia(frame, 0, 0, m * length**2 / 12)
        bodies.append(me.RigidBody(f"link{i + 1}", center, frame, m, (inertia, center)))
        loads.append((center, -m * g * frame_n.y))
        joint = joint.locatenew(f"J{i + 2}", length * down)
        joint.v2pt_theory(bodies[-1].masscenter, frame_n, frame)
    kinematic = [qi.diff() - ui for qi, ui in zip(q, u, strict=True)]
    kane = me.KanesMethod(frame_n, q_ind=q, u_ind=u, kd_eqs=kinematic)
    fr, frstar = kane.kanes_equations(bodies, loads)
    assert fr.shape == (n, 1)
    return time.perf_counter() - started


def sizes(largest: int) -> list[int]:
    """1, 2, 4, 8, ... up to ``largest`` (and ``largest`` itself)."""
    out = [1]
    while out[-1] * 2 <= largest:
        out.append(out[-1] * 2)
    return out if out[-1] == largest else [*out, largest]


def growth(rows: list[dict], key: str, i: int) -> float | None:
    if i == 0:
        return None
    a, b = rows[i - 1], rows[i]
    return round(math.log(b[key] / a[key]) / math.log(b["n"] / a["n"]), 2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=32)
    parser.add_argument("--kane-max-n", type=int, default=16)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    collection.short_lived()  # the collector as the command line has it: what is loaded
    with collection.loading():  # out of its sight, the youngest generation collected less often
        import sympy.physics.mechanics  # noqa: F401  loaded before the freeze, as fbdcheck is
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for n in sizes(args.max_n):
            path = Path(d) / f"pendulum-{n}.yaml"
            path.write_text(pendulum(n))
            times: dict[str, list[float]] = {"ours": [], "essential": [], "kane": []}
            for _ in range(args.repeat):  # alternated: a slow spell of the machine hits all
                times["ours"].append(time_fbdcheck(path))
                times["essential"].append(time_essential(path))
                if n <= args.kane_max_n:
                    times["kane"].append(time_kane(n))
            ours, essential = min(times["ours"]), min(times["essential"])
            kane = min(times["kane"]) if times["kane"] else None
            rows.append(
                {
                    "n": n,
                    "equations": 3 * n,
                    "chars": path.stat().st_size,
                    "fbdcheck_s": round(ours, 4),
                    "essential_s": round(essential, 4),
                    "wall_over_essential": round(ours / essential, 2),
                    "kane_s": None if kane is None else round(kane, 4),
                    "ratio": None if kane is None else round(ours / kane, 3),
                }
            )
    for i, r in enumerate(rows):
        r["growth"] = growth(rows, "fbdcheck_s", i)
        r["chars_growth"] = growth(rows, "chars", i)
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(
        f"{'n':>3} {'equations':>9} {'chars':>7} {'fbdcheck s':>11} {'growth':>7}"
        f" {'essential s':>12} {'wall/ess.':>9} {'KanesMethod s':>14} {'ratio':>7}"
    )
    for r in rows:
        kane = "—" if r["kane_s"] is None else f"{r['kane_s']:.3f}"
        ratio = "—" if r["ratio"] is None else f"{r['ratio']:.2f}"
        grow = "—" if r["growth"] is None else f"{r['growth']:.2f}"
        print(
            f"{r['n']:>3} {r['equations']:>9} {r['chars']:>7} {r['fbdcheck_s']:>11.3f} {grow:>7}"
            f" {r['essential_s']:>12.4f} {r['wall_over_essential']:>9.1f} {kane:>14} {ratio:>7}"
        )


if __name__ == "__main__":
    main()
