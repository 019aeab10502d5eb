"""Start-up: a check loads only what it needs (benchmarks/startup.py measures the time)."""

from __future__ import annotations

import subprocess
import sys

from tests.support import PROBLEMS

PROBE = """
import runpy, sys
sys.argv = ["fbdcheck", {path!r}]
try:
    runpy.run_module("fbdcheck", run_name="__main__")
except SystemExit:
    pass
from fbdcheck.deferred import _Stand
print(type(sys.modules.get("sympy.tensor.tensor")).__name__, "sympy.physics" in sys.modules,
      "rich" in sys.modules, file=sys.stderr)
"""


def loaded_after_check(path) -> list[str]:
    run = subprocess.run(
        [sys.executable, "-c", PROBE.format(path=str(path))], capture_output=True, text=True
    )
    return run.stderr.split()[-3:]


def test_a_check_never_loads_sympys_tensor_algebra_or_physics_or_rich():
    for name in ("rolling-disk-icr", "spinning-top"):  # planar and 3D
        assert loaded_after_check(PROBLEMS / f"{name}.yaml") == ["_Stand", "False", "False"]


def test_the_stand_in_gives_way_to_the_real_module_when_tensors_are_used():
    code = """
from fbdcheck import deferred
deferred.install()
import sympy
x = sympy.Symbol("x")
assert (x + 1).is_Add  # sympy's Add asked the stand-in
from sympy.tensor.tensor import TensorIndexType, TensorHead, tensor_indices
L = TensorIndexType("L")
i = tensor_indices("i", L)
A, B = TensorHead("A", [L]), TensorHead("B", [L])
print(type(A(i) + B(i)).__name__)
"""
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.stdout.split() == ["TensAdd"], run.stderr
