"""The scene fuzzer's quick profile (issue 12): generated files never escape containment.

150 files (every third in the quick run) from ``tests/support/scene_generator.py``
(fixed seeds, a quarter mutated, every tenth checked against its unmutated scene as a
key) each go through ``check_file`` and every reporter in a forked child
(``benchmarks/fuzz.py``). Each must come out ``pass``, ``fail`` or ``invalid`` with
located errors, with well-formed JSON, SVG and MathML — no exception, hang or crash. A
failure lists each class once, with the seeds that hit it: ``python benchmarks/fuzz.py``
finds and reduces more.
"""

from __future__ import annotations

from collections import defaultdict

import pytest

from tests.support import sampled
from tests.support.benchmarks import benchmark
from tests.support.scene_generator import FAMILIES, generate_case, render

SEEDS = sampled(range(150), 3)  # the quick run: every third seed
BUDGET = 20.0  # seconds per file, far above the check's own limits
MEMORY_MB = 1024


fuzz = benchmark("fuzz")


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> dict[int, object]:
    """Each seed's outcome (the profile runs once for the module)."""
    folder = tmp_path_factory.mktemp("fuzz-scenes")
    out = {}
    for seed in SEEDS:
        case = generate_case(seed)
        path = folder / f"case-{seed}.yaml"
        path.write_text(case.text, encoding="utf-8", errors="surrogatepass")
        job = fuzz.Job(str(path), time_limit=1.0, budget=BUDGET * 0.4)
        if seed % 10 == 0:
            key = folder / f"case-{seed}.key.yaml"
            key.write_text(render(case.clean), encoding="utf-8", errors="surrogatepass")
            job.key = str(key)
        out[seed] = fuzz.run_job(job, BUDGET, MEMORY_MB)
    return out


def test_generation_is_deterministic_and_covers_every_family():
    assert [generate_case(s).text for s in range(20)] == [generate_case(s).text for s in range(20)]
    assert {generate_case(s).family for s in range(400)} == set(FAMILIES)


def test_most_generated_files_are_checkable(outcomes):
    unmutated = [o for s, o in outcomes.items() if not generate_case(s).mutations]
    checked = [o for o in unmutated if o.outcome != "invalid"]
    assert len(checked) >= 0.6 * len(unmutated), (len(checked), len(unmutated))


def test_no_generated_file_escapes_containment(outcomes):
    classes: dict[tuple, list[int]] = defaultdict(list)
    first = {}
    for seed, o in outcomes.items():
        if not o.contained:
            classes[o.signature].append(seed)
            first.setdefault(o.signature, o)
    report = [
        f"{first[sig].outcome}: {first[sig].exception} at {first[sig].top} "
        f"(stage {first[sig].stage}): {first[sig].message[:120]} — seeds {seeds}"
        for sig, seeds in sorted(classes.items(), key=lambda kv: -len(kv[1]))
    ]
    assert not classes, "\n".join(report)
