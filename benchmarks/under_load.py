"""The same verdicts and feedback alone and on a busy machine.

    python benchmarks/under_load.py [--scenes 40] [--burners 3] [--json]

Every shipped problem with each equation's right side negated (wrong equations, whose
feedback runs the repair, the mistake search and the simplifications), and ``--scenes``
generated scenes (tests.support.scene_generator), are checked once alone and once with
``--burners`` processes busy on this process's CPU — each step then takes several times
as long by the wall clock. Lists every file whose verdicts, messages, diagnoses or
expected equations differ between the two runs: a step limited by the wall clock gives
up under load where it finished alone, and its file's feedback changes; a step limited
by its own CPU time (fbdcheck.deadline.step_limit) does not. Linux only (CPU affinity).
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

from fbdcheck.check import check_file  # noqa: E402

EQUATION = re.compile(r"^(\s+- )(.+?) = (.+)$")


def negated(text: str) -> str:
    """The file with the right side of each equation under ``equations:`` negated."""
    out, inside = [], False
    for line in text.splitlines():
        if re.match(r"^\S", line):
            inside = line.startswith("equations:")
        m = EQUATION.match(line) if inside else None
        out.append(f"{m[1]}{m[2]} = -({m[3]})" if m else line)
    return "\n".join(out) + "\n"


def files(folder: Path, scenes: int) -> list[Path]:
    out = []
    for problem in sorted((ROOT / "problems").glob("*.yaml")):
        path = folder / f"wrong-{problem.name}"
        path.write_text(negated(problem.read_text()))
        out.append(path)
    for i, case in enumerate(generate(31, scenes)):
        path = folder / f"scene-{i}.yaml"
        path.write_text(case.text)
        out.append(path)
    return out


def outcome(path: Path) -> list[str]:
    """What a student sees of each equation: verdict, message, diagnoses, expected."""
    r = check_file(path)
    lines = [r.status]
    for e in r.equations:
        expected = e.aim.expected if e.aim else None
        kinds = [(d.kind, d.message) for d in e.diagnosis]
        lines.append(repr((e.verdict, e.message, kinds, expected)))
    lines += [str(p) for p in r.problems]
    return lines


def burning(cpu: int, n: int) -> list[subprocess.Popen]:
    code = f"import os\nos.sched_setaffinity(0, {{{cpu}}})\nwhile True: pass"
    return [subprocess.Popen([sys.executable, "-c", code]) for _ in range(n)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=40)
    parser.add_argument("--burners", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    if not hasattr(os, "sched_setaffinity"):
        sys.exit("needs CPU affinity (Linux)")
    with tempfile.TemporaryDirectory() as d:
        paths = files(Path(d), args.scenes)
        started = time.perf_counter()
        alone = {p.name: outcome(p) for p in paths}
        alone_s = time.perf_counter() - started
        cpu, mask = min(os.sched_getaffinity(0)), os.sched_getaffinity(0)
        burners = burning(cpu, args.burners)
        try:
            os.sched_setaffinity(0, {cpu})
            time.sleep(0.2)
            started = time.perf_counter()
            loaded = {p.name: outcome(p) for p in paths}
            loaded_s = time.perf_counter() - started
        finally:
            os.sched_setaffinity(0, mask)
            for b in burners:
                b.kill()
                b.wait()
    changed = sorted(name for name in alone if alone[name] != loaded[name])
    report = {
        "files": len(paths),
        "equations": sum(len(v) - 1 for v in alone.values()),
        "alone_s": round(alone_s, 1),
        "loaded_s": round(loaded_s, 1),
        "changed": changed,
    }
    if args.json:
        print(json.dumps(report, indent=2))
        return
    print(
        f"{report['files']} files, alone {alone_s:.0f} s, with {args.burners} busy processes on "
        f"the same CPU {loaded_s:.0f} s: {len(changed)} changed"
    )
    for name in changed:
        first = next((a, b) for a, b in zip(alone[name], loaded[name], strict=False) if a != b)
        print(f"  {name}\n    alone:  {first[0][:300]}\n    loaded: {first[1][:300]}")


if __name__ == "__main__":
    main()
