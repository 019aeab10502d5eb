"""Wall time of `fbdcheck FILE` on shipped problems, against `import sympy` in the same run.

    python benchmarks/startup.py [--repeat N] [--json]

Runs are interleaved (baseline, then each problem, repeated) so that a noisy
machine slows them alike; the figures that matter are the ratios.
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
PROBLEMS = ["rolling-disk-icr", "ladder-icr", "unbalanced-wheel"]


def wall(cmd: list[str]) -> float:
    started = time.perf_counter()
    subprocess.run(cmd, check=False, capture_output=True, cwd=ROOT)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    commands = {"import sympy (baseline)": [sys.executable, "-c", "import sympy"]}
    for name in PROBLEMS:
        commands[f"fbdcheck {name}"] = [
            sys.executable,
            "-m",
            "fbdcheck",
            str(ROOT / "problems" / f"{name}.yaml"),
        ]
    times: dict[str, list[float]] = {name: [] for name in commands}
    for _ in range(args.repeat):
        for name, cmd in commands.items():
            times[name].append(wall(cmd))
    medians = {name: statistics.median(t) for name, t in times.items()}
    base = medians["import sympy (baseline)"]
    if args.json:
        print(
            json.dumps(
                {
                    n: {"median_s": round(m, 4), "ratio": round(m / base, 2)}
                    for n, m in medians.items()
                },
                indent=2,
            )
        )
        return
    print(f"{'command':<34} {'median s':>9} {'ratio':>7}")
    for name, m in medians.items():
        print(f"{name:<34} {m:>9.3f} {m / base:>7.2f}")


if __name__ == "__main__":
    main()
