"""Batch grading at scale: throughput with -j 1, -j 2 and a Dask cluster, a regrade served
wholly from the store, and the parent's memory over a large class.

    python benchmarks/grading.py                 # 200 submissions of cart-pendulum
    python benchmarks/grading.py --n 400 --key problems/disk-on-moving-plank.yaml
    python benchmarks/grading.py --n 20 --scale 0 --no-dask   # a quick pass (CI)

N submissions are made from a shipped key with random mistakes (seeded): a
wrong equation from the key's candidate mistakes, a force left out of the
diagram, or none. Side by side in one run:

- throughput: -j 1 (the baseline), -j 2 and a 2-worker Dask LocalCluster, with the
  result store off; the records are checked to be identical across the three;
- a regrade of the N submissions with every record already stored, as
  ``fbdcheck grade`` in a fresh process, against ``python -c "import sympy"`` (the
  median of three runs of each);
- memory: ``fbdcheck grade -j 2`` of SCALE submissions and of SCALE/10, each in a
  fresh process that samples its own resident set; the peak of each and the
  growth per 1,000 submissions between them (flat: about 0).
"""

from __future__ import annotations

import argparse
import json
import random
import re
import statistics
import subprocess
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


# run in a fresh process: fbdcheck grade, with a thread sampling this process's resident set
MEASURED = """
import json, sys, threading, time
from fbdcheck.cli import main

def rss():
    with open("/proc/self/status") as f:
        fields = dict(line.split(":", 1) for line in f)
    return {k: int(fields[k].split()[0]) for k in ("VmRSS", "VmHWM")}

samples, done = [], threading.Event()
def sample():
    while not done.wait(0.2):
        samples.append(rss()["VmRSS"])
threading.Thread(target=sample, daemon=True).start()
try:
    main(sys.argv[1:], standalone_mode=False)
finally:
    done.set()
    print(json.dumps({"peak_kb": rss()["VmHWM"], "samples_kb": samples}), file=sys.stderr)
"""


def fbdcheck_grade(*args: object) -> tuple[float, dict]:
    """``fbdcheck grade ARGS`` in a fresh process: its wall time and its memory."""
    started = time.perf_counter()
    run = subprocess.run(
        [sys.executable, "-c", MEASURED, "grade", *map(str, args)],
        capture_output=True,
        text=True,
        check=True,
    )
    return time.perf_counter() - started, json.loads(run.stderr.strip().splitlines()[-1])


def import_sympy() -> float:
    started = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import sympy"], check=True)
    return time.perf_counter() - started


def cached_regrade(key: Path, folder: Path, tmp: Path) -> tuple[float, float]:
    """Median seconds of a regrade served wholly from the store, and of importing sympy."""
    store, out = tmp / "regrade.sqlite", tmp / "regrade.csv"
    fbdcheck_grade(key, folder, "-o", out, "--store", store, "-j", "2")  # fills the store
    regrade = [fbdcheck_grade(key, folder, "-o", out, "--store", store)[0] for _ in range(3)]
    sympy = [import_sympy() for _ in range(3)]
    return statistics.median(regrade), statistics.median(sympy)


def memory(key: Path, n: int, tmp: Path) -> list[tuple[int, float, float]]:
    """(submissions, seconds, peak MB) of ``fbdcheck grade -j 2`` of n/10 and of n."""
    out = []
    for count in (n // 10, n):
        folder = tmp / f"class{count}"
        make_submissions(key, count, folder)
        seconds, rss = fbdcheck_grade(
            key,
            folder,
            "-o",
            tmp / f"class{count}.csv",
            "--store",
            tmp / f"s{count}.sqlite",
            "-j",
            "2",
            "--feedback-dir",
            tmp / f"feedback{count}",
        )
        out.append((count, seconds, rss["peak_kb"] / 1024))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=200, help="submissions to make")
    ap.add_argument("--key", type=Path, default=ROOT / "problems" / "cart-pendulum.yaml")
    ap.add_argument("--no-dask", action="store_true", help="skip the Dask LocalCluster run")
    ap.add_argument(
        "--scale", type=int, default=10_000, help="submissions for the memory run (0: none)"
    )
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

            with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0") as c:
                grade_on_cluster(c.scheduler_address, grader, submissions[:4])  # workers warm
                started = time.perf_counter()
                records["dask"] = grade_on_cluster(c.scheduler_address, grader, submissions)
                rows.append(("Dask LocalCluster, 2 workers", time.perf_counter() - started))
        regrade, sympy = cached_regrade(args.key, folder, Path(tmp))
        scale = memory(args.key, args.scale, Path(tmp)) if args.scale else []
    same = len({json.dumps(r, sort_keys=True) for r in records.values()}) == 1
    graded = sum(r["status"] == "graded" for r in records["-j 1"])
    base = rows[0][1]
    print(f"{args.n} submissions of {args.key.stem} ({graded} graded); records identical: {same}")
    print(f"{'run':<32}{'seconds':>9}{'subs/s':>9}{'speed-up':>10}")
    for name, seconds in rows:
        print(f"{name:<32}{seconds:>9.2f}{args.n / seconds:>9.1f}{base / seconds:>9.2f}×")
    print(
        f"regrade of {args.n}, every record stored: {regrade:.2f} s = "
        f"{regrade / sympy:.2f}× python -c 'import sympy' ({sympy:.2f} s)"
    )
    for count, seconds, peak in scale:
        print(f"fbdcheck grade -j 2 of {count}: {seconds:.1f} s, parent peak RSS {peak:.0f} MB")
    if len(scale) == 2:
        (n1, _, m1), (n2, _, m2) = scale
        print(f"parent memory growth: {(m2 - m1) / (n2 - n1) * 1000:.1f} MB per 1,000 submissions")
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
