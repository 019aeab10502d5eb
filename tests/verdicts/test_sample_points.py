"""A rank test's values are kept per sample point: never served to another point.

The first point tried may be given up on (a square root with no value in F_p: Resample);
it is then freed, and CPython gives the next point made the same ``id``. Values kept by
``id`` were then the freed point's, so the two sample points disagreed and correct
equations were undecided, in some processes and not others (it showed as a verdict that
changed with PYTHONHASHSEED). Here every point's ``id`` is made to collide, as reuse can.
"""

from __future__ import annotations

import pytest

from fbdcheck.derivation import derive_file
from fbdcheck.verdicts import engine

PENDULUM_IN_X_AND_Y = """\
title: Pendulum in x and y
given: {m: kg, L: m, g: m/s^2}
coordinates: {x: m, y: m}
points:
  O: [0, 0]
  P: [x, y]
bodies:
  bob: {mass: m, center: P}
forces:
  string: {body: bob, vector: [-T*x/L, -T*y/L]}
gravity: [0, -g]
unknowns: [T]
constraints: [sqrt(x^2 + y^2) = L]
equations: [m*x'' = -T*x/L, m*y'' = -T*y/L - m*g]
"""


@pytest.mark.parametrize("collide", [False, True])
def test_values_at_a_point_given_up_on_are_not_another_points(check_yaml, monkeypatch, collide):
    if collide:  # every object has one id: as a freed point's id is the next point's
        monkeypatch.setattr(engine, "id", lambda obj: 0, raising=False)
    result = check_yaml(PENDULUM_IN_X_AND_Y)
    assert [e.verdict for e in result.equations] == ["matches", "matches"]
    wrong = PENDULUM_IN_X_AND_Y.replace("m*x'' = -T*x/L", "m*x'' = T*x/L")
    first, second = check_yaml(wrong).equations  # a root the exact test cannot decide:
    assert first.verdict == "undecided" and "finds it does not hold" in first.message
    assert second.verdict == "matches"


def test_the_first_point_of_that_scene_is_given_up_on(tmp_path, monkeypatch):
    """The case above exercises a Resample: at the first attempt of a slot no square root
    of x² + y² exists in F_p (else the test would show nothing)."""
    tried = []
    real = engine.RankTester.sample

    def sample(self, slot, attempt):
        tried.append((slot, attempt))
        return real(self, slot, attempt)

    monkeypatch.setattr(engine.RankTester, "sample", sample)
    path = tmp_path / "problem.yaml"
    path.write_text(PENDULUM_IN_X_AND_Y)
    _, judge = derive_file(path, 5, "0", "exact")
    assert judge is not None
    judge.equation(1, judge.mech.model.equations[0])
    assert (0, 0) in tried and (0, 1) in tried
