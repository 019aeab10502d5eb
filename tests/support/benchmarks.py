"""The benchmark scripts' code the tests reuse (the corpus, the mistake generator, the
n-link pendulum, the scene fuzzer), loaded from ``benchmarks/`` by file name — one place,
instead of each test changing ``sys.path``."""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType

from . import ROOT

BENCHMARKS = ROOT / "benchmarks"


def benchmark(name: str) -> ModuleType:
    """``benchmarks/NAME.py`` as the module ``fbdcheck_benchmarks.NAME`` (loaded once)."""
    qualified = f"fbdcheck_benchmarks.{name}"
    if qualified in sys.modules:
        return sys.modules[qualified]
    spec = importlib.util.spec_from_file_location(qualified, BENCHMARKS / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[qualified] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


corpus = benchmark("corpus")
diagnoses = benchmark("diagnoses")
pendulum = benchmark("pendulum")

# the corpus's cases and the helpers that judge them, as the tests use them
CASES, load_judge, parsed, scene_sources = (
    corpus.CASES,
    corpus.load_judge,
    corpus.parsed,
    corpus.scene_sources,
)
