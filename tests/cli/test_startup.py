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


LATE = [  # what only a wrong equation, an impact or proof mode needs
    "fbdcheck.mechanics.mistakes",
    "fbdcheck.mechanics.misreadings",
    "fbdcheck.verdicts.search",
    "fbdcheck.verdicts.projection",
    "fbdcheck.feedback.repair",
    "fbdcheck.verdicts.proof",
    "fbdcheck.verdicts.laurent",
    "fbdcheck.mechanics.impulse",
]

MODULES = """
import runpy, sys
sys.argv = ["fbdcheck", *{args!r}]
status = 0
try:
    runpy.run_module("fbdcheck", run_name="__main__")
except SystemExit as exc:
    status = exc.code
print("loaded:", status, *(m in sys.modules for m in {late!r}), file=sys.stderr)
"""


def late_loaded(*args, status: int = 0) -> dict[str, bool]:
    """Which of :data:`LATE` a check with ``args`` loaded (it must end with ``status``)."""
    code = MODULES.format(args=[str(a) for a in args], late=LATE)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    words = run.stderr.split("loaded:")[-1].split()
    assert len(words) == 1 + len(LATE) and words[0] == str(status), run.stderr
    return dict(zip(LATE, [w == "True" for w in words[1:]], strict=True))


def test_a_correct_check_loads_no_mistake_catalogue_certificates_or_impact_model():
    for name in ("rolling-disk-icr", "spinning-top", "falling-chimney"):  # answers too
        assert not any(late_loaded(PROBLEMS / f"{name}.yaml").values()), name


def test_what_is_loaded_late_is_loaded_when_needed(tmp_path):
    wrong = tmp_path / "wrong.yaml"
    text = (PROBLEMS / "rod-pinned.yaml").read_text()
    wrong.write_text(text.replace("m*L^2/3*theta", "m*L^2/12*theta", 1))
    assert wrong.read_text() != text
    loaded = late_loaded(wrong, status=1)
    assert loaded["fbdcheck.mechanics.mistakes"] and loaded["fbdcheck.feedback.repair"]
    assert not loaded["fbdcheck.verdicts.proof"]
    assert late_loaded(PROBLEMS / "rod-pinned.yaml", "--check", "proof")["fbdcheck.verdicts.proof"]
    assert late_loaded(PROBLEMS / "ball-hits-step.yaml")["fbdcheck.mechanics.impulse"]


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


COLLECTOR = """
import gc, sys
from fbdcheck import cli
sys.argv = ["fbdcheck", {path!r}]
{how}
print(gc.isenabled(), gc.get_freeze_count() > 0, file=sys.stderr)
"""


def collector_after(path, how: str) -> list[str]:
    code = COLLECTOR.format(path=str(path), how=how)
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    return run.stderr.split()[-2:]


def test_a_short_lived_process_loads_with_the_collector_off_and_then_freezes():
    code = """
import gc
from fbdcheck import collection
default = gc.get_threshold()
with collection.loading():
    print(gc.isenabled(), gc.get_freeze_count() > 0)  # not short-lived: untouched
print(gc.get_threshold() == default)
collection.short_lived()
with collection.loading():
    print(gc.isenabled(), gc.get_freeze_count() > 0)  # off while loading
    import fractions
print(gc.isenabled(), gc.get_freeze_count() > 0)  # on again, what was loaded frozen
young, *older = gc.get_threshold()  # the youngest generation collected less often
print(young == max(default[0], collection.YOUNG_COLLECTION_EVERY), older == list(default[1:]))
"""
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    untouched, loading, after = ["True", "False", "True"], ["False", "False"], ["True", "True"]
    assert run.stdout.split() == [*untouched, *loading, *after, "True", "True"], run.stderr


def test_the_command_line_leaves_what_it_loaded_to_the_end_of_the_process():
    path = PROBLEMS / "rod-pinned.yaml"
    # the console command: loaded objects frozen, the collector on for what comes after
    assert collector_after(path, "try:\n    cli.run()\nexcept SystemExit:\n    pass") == [
        "True",
        "True",
    ]
    # fbdcheck as a library (or click's test runner): Python's defaults, untouched
    library = "from fbdcheck.check import check_file\ncheck_file(sys.argv[1])"
    assert collector_after(path, library) == ["True", "False"]
    runner = "from click.testing import CliRunner\nCliRunner().invoke(cli.main, sys.argv[1:])"
    assert collector_after(path, runner) == ["True", "False"]
