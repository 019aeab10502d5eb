"""Wall time of `fbdcheck FILE` on every shipped problem, against `import sympy` in the same run.

    python benchmarks/startup.py [--repeat N] [--only NAME ...] [--json]

Runs are interleaved (baseline, then each problem, repeated) so that a noisy
machine slows them alike; the figures that matter are the ratios, each against its
target: a planar problem within 1.3× `import sympy`, a 3D one within 1.5×.

The command line imports with the garbage collector off and freezes what it loaded
(fbdcheck.collection); a second baseline, `import sympy` under the same policy, is in
the last column (``same gc``): the ratio to it is what fbdcheck adds to sympy alone.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SAME_GC = "import sympy, collector as fbdcheck's"
TARGETS = {2: 1.3, 3: 1.5}  # the ratio to `import sympy` a planar (2) or 3D (3) check keeps to


def dimension(path: Path) -> int:
    """2 for a planar problem, 3 for a spatial one (as fbdcheck reads it)."""
    from fbdcheck.derivation import derive_file

    _, judge = derive_file(path, 60, "0", "exact")
    assert judge is not None, path
    return judge.mech.model.dimension


def wall(cmd: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(cmd, check=False, capture_output=True, cwd=ROOT)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--only", nargs="*", metavar="NAME", help="these shipped problems")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    paths = sorted((ROOT / "problems").glob("*.yaml"))
    if args.only:
        paths = [p for p in paths if p.stem in args.only]
    dimensions = {f"fbdcheck {p.stem}": dimension(p) for p in paths}
    commands = {
        "import sympy (baseline)": [sys.executable, "-c", "import sympy"],
        SAME_GC: [sys.executable, "-c", "import gc; gc.disable(); import sympy; gc.freeze()"],
    }
    for path in paths:
        commands[f"fbdcheck {path.stem}"] = [sys.executable, "-m", "fbdcheck", str(path)]
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(args.repeat):
        for name, cmd in commands.items():
            times[name].append(wall(cmd))
    medians = {name: statistics.median(t) for name, t in times.items()}
    base, same = medians["import sympy (baseline)"], medians[SAME_GC]
    report = {
        name: {
            "median_s": round(m, 4),
            "ratio": round(m / base, 2),
            "ratio_same_gc": round(m / same, 2),
            "dimension": dimensions.get(name),
            "target": TARGETS.get(dimensions.get(name, 0)),
        }
        for name, m in medians.items()
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(f"{'command':<40} {'':>3} {'median s':>9} {'ratio':>7} {'target':>7} {'same gc':>8}")
    for name, r in report.items():
        kind = {2: "2D", 3: "3D"}.get(r["dimension"], "")
        target = "" if r["target"] is None else f"{r['target']:.1f}"
        over = "over" if r["target"] is not None and r["ratio"] > r["target"] else ""
        print(
            f"{name:<40} {kind:>3} {r['median_s']:>9.3f} {r['ratio']:>7.2f} {target:>7} "
            f"{r['ratio_same_gc']:>8.2f} {over}"
        )


if __name__ == "__main__":
    main()
