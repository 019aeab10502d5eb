"""Batch grading throughput: submissions per second with -j 1, -j 2 and a Dask cluster.

    python benchmarks/grading.py                 # 200 submissions of cart-pendulum
    python benchmarks/grading.py --n 400 --key problems/disk-on-moving-plank.yaml

N submissions are made from a shipped key with random mistakes (seeded): a
wrong equation from the key's candidate mistakes, a force left out of the
diagram, or none. They are graded side by side in one process — -j 1 (the
baseline), -j 2, and a 2-worker Dask LocalCluster — with the result store off,
and the records are checked to be identical across the three.
"""

from __future__ import annotations

import argparse
import json
import random
import re
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from diagnoses import judge_for, student_text  # noqa: E402

from fbdcheck.grading import Grader, Options, find_submissions, grade  # noqa: E402
from fbdcheck.mechanics.mistakes import candidate_mistakes  # noqa: E402


def make_submissions(key: Path, n: int, folder: Path, seed: int = 1) -> None:
    """N student folders, each with one problem file: the key with a random mistake."""
    text = key.read_text()
    judge = judge_for(key)
    mech = judge.mech
    wrong = [
        student_text(m.residual)
        for i in range(len(mech.reference))
        for m in candidate_mistakes(
            mech.model, mech.reduction, mech.reference, i, judge.is_identity
        )
    ]
    equations = re.findall(r"^  - (.*)$", text.split("equations:", 1)[1], re.M)
    forces = re.findall(r"^  \w+: \{(?:body|between).*$", text, re.M)
    rng = random.Random(seed)
    for k in range(n):
        body = text
        choice = rng.random()
        if choice < 0.6 and wrong and equations:
            old = rng.choice(equations)
            body = body.replace(f"  - {old}", f"  - {rng.choice(wrong)}", 1)
        elif choice < 0.8 and forces:
            body = body.replace(rng.choice(forces) + "\n", "", 1)
        student = folder / f"student{k:04d}"
        student.mkdir(parents=True)
        (student / "hw.yaml").write_text(body)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=200, help="submissions to make")
    ap.add_argument("--key", type=Path, default=ROOT / "problems" / "cart-pendulum.yaml")
    ap.add_argument("--no-dask", action="store_true", help="skip the Dask LocalCluster run")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "submissions"
        make_submissions(args.key, args.n, folder)
        submissions = find_submissions([str(folder)])
        rows = []
        records = {}
        for jobs in (1, 2):
            grader = Grader.load(args.key, Options(jobs=jobs))
            started = time.perf_counter()
            records[f"-j {jobs}"] = grade(grader, submissions)
            rows.append((f"-j {jobs}", time.perf_counter() - started))
        if not args.no_dask:
            from dask.distributed import LocalCluster

            from fbdcheck.grading.cluster import grade_on_cluster

            with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as c:
                grade_on_cluster(c.scheduler_address, grader, submissions[:4])  # workers warm
                started = time.perf_counter()
                records["dask"] = grade_on_cluster(c.scheduler_address, grader, submissions)
                rows.append(("Dask LocalCluster, 2 workers", time.perf_counter() - started))
    same = len({json.dumps(r, sort_keys=True) for r in records.values()}) == 1
    graded = sum(r["status"] == "graded" for r in records["-j 1"])
    base = rows[0][1]
    print(f"{args.n} submissions of {args.key.stem} ({graded} graded); records identical: {same}")
    print(f"{'run':<32}{'seconds':>9}{'subs/s':>9}{'speed-up':>10}")
    for name, seconds in rows:
        print(f"{name:<32}{seconds:>9.2f}{args.n / seconds:>9.1f}{base / seconds:>9.2f}×")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
