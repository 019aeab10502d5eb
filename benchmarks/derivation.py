"""fbdcheck's reference derivation plus check, against sympy.physics.mechanics.KanesMethod.

    python benchmarks/derivation.py [--max-n 16] [--kane-max-n 8] [--json]

For the n-link pendulum (benchmarks/pendulum.py): fbdcheck loads the problem,
derives the Newton–Euler reference and judges all 3n student equations;
KanesMethod derives the n equations of motion of the same system. Both run in
this process, one after the other, with sympy's cache cleared before each.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import sympy
from sympy.core.cache import clear_cache

sys.path.insert(0, str(Path(__file__).resolve().parent))
from pendulum import pendulum

from fbdcheck.check import check_file


def time_fbdcheck(n: int, folder: Path) -> float:
    path = folder / f"pendulum-{n}.yaml"
    path.write_text(pendulum(n))
    clear_cache()
    started = time.perf_counter()
    result = check_file(path, time_limit=600)
    elapsed = time.perf_counter() - started
    assert result.status == "pass", result.equations
    return elapsed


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-n", type=int, default=16)
    parser.add_argument("--kane-max-n", type=int, default=8)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for n in range(1, args.max_n + 1):
            ours = time_fbdcheck(n, Path(d))
            kane = time_kane(n) if n <= args.kane_max_n else None
            rows.append(
                {
                    "n": n,
                    "equations": 3 * n,
                    "fbdcheck_s": round(ours, 4),
                    "kane_s": None if kane is None else round(kane, 4),
                    "ratio": None if kane is None else round(ours / kane, 3),
                }
            )
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print(f"{'n':>3} {'equations':>9} {'fbdcheck s':>11} {'KanesMethod s':>14} {'ratio':>7}")
    for r in rows:
        kane = "—" if r["kane_s"] is None else f"{r['kane_s']:.3f}"
        ratio = "—" if r["ratio"] is None else f"{r['ratio']:.2f}"
        print(f"{r['n']:>3} {r['equations']:>9} {r['fbdcheck_s']:>11.3f} {kane:>14} {ratio:>7}")


if __name__ == "__main__":
    main()
