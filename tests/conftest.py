from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

from fbdcheck.check import check_file
from fbdcheck.results import FileResult
from tests.support import problem_text

# Property tests: a quick default for development, the full search in CI
# (.ci/run sets HYPOTHESIS_PROFILE=ci; 2,500 examples keep the whole run under 20 minutes
# as the suite grows). Deterministic either way: no example database.
for name, examples in (("dev", 150), ("ci", 2500)):  # ci: about 3 minutes of fuzzing
    settings.register_profile(
        name,
        max_examples=examples,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=list(HealthCheck),
    )
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


@pytest.fixture(autouse=True)
def private_cache(tmp_path_factory, monkeypatch):
    """Every test's default result store (the user's cache folder) is a temporary one, so
    no test is served another run's results or writes outside its temporary folders."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("cache")))


@pytest.fixture
def check_yaml(tmp_path):
    """Check YAML text written to a temporary file; returns the FileResult."""

    def run(text: str, name: str = "problem.yaml", mode: str = "exact") -> FileResult:
        path = tmp_path / name
        path.write_text(text)
        return check_file(path, mode=mode)

    return run


@pytest.fixture
def variant(check_yaml):
    """Check a shipped problem with one piece of text replaced (a student's mistake)."""

    def run(problem: str, old: str, new: str) -> FileResult:
        text = problem_text(problem)
        assert old in text, f"{old!r} not in {problem}"
        return check_yaml(text.replace(old, new, 1))

    return run
