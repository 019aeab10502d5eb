"""A file's verdicts are the file's alone: the same in any order of a class, in a fresh
process and under another PYTHONHASHSEED.

Grading promises the same grade for the same file. A cache keyed by something that is not
the file (an object's ``id``, reused once the object is freed; the iteration order of a set
of symbols) breaks it in some processes and not others; it showed once as a generated
pendulum whose correct equations were ``matches`` or ``undecided`` by PYTHONHASHSEED
(tests/verdicts/test_sample_points.py). Here generated scenes of every family are checked
forwards and backwards in one process, and in a child with another hash seed.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

from fbdcheck.check import check_file
from tests.support import sampled
from tests.support.scene_generator import generate_case

SEEDS = [
    21_000_073,  # the pendulum in x and y whose verdicts changed by process (kept in)
    *sampled(  # 14 families, two mutated; seeds whose check takes under a second
        [300, 301, 304, 307, 309, 310, 312, 317, 318, 320, 321, 325, 327, 329, 330, 332, 333, 334],
        2,
    ),
]
PROBE = """
import json, sys
from fbdcheck.check import check_file
print(json.dumps([[e.verdict for e in check_file(p).equations] for p in sys.argv[1:]]))
"""


def verdicts(paths) -> list[list[str]]:
    return [[e.verdict for e in check_file(p).equations] for p in paths]


def test_verdicts_do_not_depend_on_the_order_or_the_process(tmp_path):
    paths = []
    for seed in SEEDS:
        path = tmp_path / f"case-{seed}.yaml"
        path.write_text(generate_case(seed).text, encoding="utf-8", errors="surrogatepass")
        paths.append(str(path))
    forwards = verdicts(paths)
    backwards = verdicts(paths[::-1])[::-1]
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    run = subprocess.run(
        [sys.executable, "-c", PROBE, *paths], capture_output=True, text=True, env=env, check=True
    )
    elsewhere = json.loads(run.stdout)
    assert sum(map(len, forwards)) >= 20  # equations enough to say something
    for path, a, b, c in zip(paths, forwards, backwards, elsewhere, strict=True):
        assert a == b == c, (path, a, b, c)
