"""The same verdicts and feedback alone and on a busy machine, or with every step's limit cut.

    python benchmarks/under_load.py [--scenes 40] [--burners 3] [--json]
    python benchmarks/under_load.py --margin 0.5 [--scenes 40] [--json]

Every shipped problem with each equation's right side negated (wrong equations, whose
feedback runs the repair, the mistake search and the simplifications), the same graded
against the problem as its key (``fbdcheck check --key``, as ``fbdcheck grade`` checks a
submission), and ``--scenes`` generated scenes (tests.support.scene_generator), are
checked once alone and once with ``--burners`` processes busy on this process's CPU —
each step then takes several times as long by the wall clock. Lists every file whose
verdicts, messages, diagnoses or expected equations differ between the two runs: a step
limited by the wall clock gives up under load where it finished alone, and its file's
feedback changes; a step limited by its own CPU time (fbdcheck.deadline.step_limit)
does not. Linux only (CPU affinity).

With ``--margin F`` the two runs are two fresh processes, one with every CPU step limit
multiplied by F: a file that differs has a step within 1/F of its limit, whose feedback
a slower machine (or a virtual one under load, where CPU time varies too) could change
— found whatever the machine's load is now. A new instructor's incline graded against
its key took 2 s of its 2 s limit to explain one sign slip, and scored 5 or 6 by the run.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.support.scene_generator import generate  # noqa: E402

from fbdcheck import deadline  # noqa: E402
from fbdcheck.check import check_file  # noqa: E402
from fbdcheck.derivation import load_key  # noqa: E402

EQUATION = re.compile(r"^(\s+- )(.+?) = (.+)$")
LIMIT = re.compile(r"took longer than [\d.]+ s")


def negated(text: str) -> str:
    """The file with the right side of each equation under ``equations:`` negated."""
    out, inside = [], False
    for line in text.splitlines():
        if re.match(r"^\S", line):
            inside = line.startswith("equations:")
        m = EQUATION.match(line) if inside else None
        out.append(f"{m[1]}{m[2]} = -({m[3]})" if m else line)
    return "\n".join(out) + "\n"


Case = tuple[Path, Path | None]  # a file, and the key it is graded against (or none)


def files(folder: Path, scenes: int) -> list[Case]:
    out: list[Case] = []
    for problem in sorted((ROOT / "problems").glob("*.yaml")):
        path = folder / f"wrong-{problem.name}"
        path.write_text(negated(problem.read_text()))
        out += [(path, None), (path, problem)]
    for i, case in enumerate(generate(31, scenes)):
        path = folder / f"scene-{i}.yaml"
        path.write_text(case.text)
        out.append((path, None))
    return out


def name_of(case: Case) -> str:
    path, key = case
    return path.name if key is None else f"{path.name} --key {key.name}"


_KEYS: dict[Path, object] = {}


def outcome(case: Case) -> list[str]:
    """What a student sees of each equation: verdict, message, diagnoses, expected."""
    path, key = case
    if key is not None and key not in _KEYS:
        _KEYS[key] = load_key(key)
    r = check_file(path, key=_KEYS[key] if key is not None else None)  # type: ignore[arg-type]
    lines = [r.status]
    for e in r.equations:
        expected = e.aim.expected if e.aim else None
        kinds = [(d.kind, d.message) for d in e.diagnosis]
        lines.append(repr((e.verdict, e.message, kinds, expected)))
    lines += [str(p) for p in r.problems]
    return [LIMIT.sub("took longer than … s", line) for line in lines]  # a limit's own figure


def burning(cpu: int, n: int) -> list[subprocess.Popen]:
    code = f"import os\nos.sched_setaffinity(0, {{{cpu}}})\nwhile True: pass"
    return [subprocess.Popen([sys.executable, "-c", code]) for _ in range(n)]


def scaled_limits(factor: float) -> None:
    """Every CPU step limit multiplied by ``factor`` from now on, in this process."""
    limit = deadline.limit

    def scaled(seconds, what="the check", cpu=False):
        return limit(seconds * factor if cpu and seconds is not None else seconds, what, cpu)

    deadline.limit = scaled  # step_limit and within look it up in their module


def counting_expiries() -> list[int]:
    """From now on, one more in the list's only entry each time a CPU step limit expires."""
    count = [0]
    expired = deadline.OutOfTime.__init__

    def init(self, passed, *args, **kwargs):
        count[0] += passed.cpu
        expired(self, passed, *args, **kwargs)

    deadline.OutOfTime.__init__ = init  # type: ignore[method-assign]
    return count


def worker(folder: Path, scenes: int, factor: float) -> None:
    """One fresh process's run over the cases (``--worker``): their outcomes as JSON, each
    with how many of its steps ran out of their CPU time last."""
    if factor != 1:
        scaled_limits(factor)
    count, out = counting_expiries(), {}
    for case in files(folder, scenes):
        before = count[0]
        out[name_of(case)] = [*outcome(case), f"expired: {count[0] - before}"]
    print(json.dumps(out))


def in_a_fresh_process(folder: Path, scenes: int, factor: float) -> dict[str, list[str]]:
    command = [sys.executable, __file__, "--worker", str(folder), "--scenes", str(scenes)]
    run = subprocess.run([*command, "--margin", str(factor)], capture_output=True, text=True)
    if run.returncode:
        sys.exit(run.stderr)
    return json.loads(run.stdout)


def _seen(lines: list[str]) -> list[str]:
    """What a student sees of a file's outcome (not how many of its steps gave up)."""
    return [line for line in lines if not line.startswith("expired: ")]


def _expired(lines: list[str]) -> int:
    return sum(int(line.split(": ")[1]) for line in lines if line.startswith("expired: "))


def loaded_runs(paths: list[Case], burners: int) -> tuple[dict, dict, float, float]:
    started = time.perf_counter()
    alone = {name_of(p): outcome(p) for p in paths}
    alone_s = time.perf_counter() - started
    cpu, mask = min(os.sched_getaffinity(0)), os.sched_getaffinity(0)
    busy = burning(cpu, burners)
    try:
        os.sched_setaffinity(0, {cpu})
        time.sleep(0.2)
        started = time.perf_counter()
        loaded = {name_of(p): outcome(p) for p in paths}
        loaded_s = time.perf_counter() - started
    finally:
        os.sched_setaffinity(0, mask)
        for b in busy:
            b.kill()
            b.wait()
    return alone, loaded, alone_s, loaded_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=40)
    parser.add_argument("--burners", type=int, default=3)
    parser.add_argument("--margin", type=float, default=None)
    parser.add_argument("--worker", type=Path, default=None, help=argparse.SUPPRESS)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if args.worker is not None:
        worker(args.worker, args.scenes, args.margin or 1.0)
        return
    if args.margin is None and not hasattr(os, "sched_setaffinity"):
        sys.exit("needs CPU affinity (Linux)")
    with tempfile.TemporaryDirectory() as d:
        cases = files(Path(d), args.scenes)
        if args.margin is None:
            alone, other, alone_s, other_s = loaded_runs(cases, args.burners)
            label = f"with {args.burners} busy processes on the same CPU"
        else:
            started = time.perf_counter()
            alone = in_a_fresh_process(Path(d), args.scenes, 1.0)
            alone_s = time.perf_counter() - started
            started = time.perf_counter()
            other = in_a_fresh_process(Path(d), args.scenes, args.margin)
            other_s = time.perf_counter() - started
            label = f"with every step limit ×{args.margin:g}"
    expired = {name: _expired(lines) for name, lines in alone.items()}
    changed = sorted(name for name in alone if _seen(alone[name]) != _seen(other[name]))
    report = {
        "files": len(cases),
        "equations": sum(len(v) - 1 for v in alone.values()),
        "alone_s": round(alone_s, 1),
        "other_s": round(other_s, 1),
        "changed": changed,
        "expired_steps": sum(expired.values()),  # as they are: steps that gave up
        "files_with_expired_steps": sorted(n for n, k in expired.items() if k),
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(
        f"{report['files']} files, as they are {alone_s:.0f} s, {label} {other_s:.0f} s: "
        f"{len(changed)} changed"
    )
    if args.margin is not None:
        given_up = report["files_with_expired_steps"]
        print(
            f"as they are, {report['expired_steps']} steps ran out of their CPU time, in "
            f"{len(given_up)} files: {', '.join(given_up) or 'none'}"
        )
    for name in changed:
        pairs = zip(_seen(alone[name]), _seen(other[name]), strict=False)
        first = next((a, b) for a, b in pairs if a != b)
        print(f"  {name}\n    as they are: {first[0][:300]}\n    other:       {first[1][:300]}")


if __name__ == "__main__":
    main()
