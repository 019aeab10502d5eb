"""Long equations are bounded by their cost, not their characters: the Lagrange form of a
16-link chain (each equation over 2,000 characters) is judged like any other."""

from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

import pytest

from fbdcheck.check import check_file

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from pendulum import pendulum


def coefficient(value: Fraction) -> str:
    return f"{value.numerator}/{value.denominator}" if value.denominator != 1 else str(value)


def lagrange_equation(i: int, n: int, slip: bool = False) -> str:
    """Link i's equation of motion from Lagrange's equations, closed form, as written by
    someone who kept cos(θi − θj) as cos θi cos θj + sin θi sin θj:

        Σ_j M_ij [cos(θi − θj) θj'' + sin(θi − θj) θj'²] + G_i sin θi = 0,
        M_ii = m L² (n − i + 1/3),  M_ij = m L² (n − max(i, j) + 1/2),  G_i = m g L (n − i + 1/2)

    (uniform rods pinned end to end, absolute angles from the downward vertical; derived
    from T = Σ ½ m v_k² + ½ (m L²/12) θk'² and V = Σ m g y_k). ``slip``: the self term's
    1/3 written as 1/2 (the moment of inertia about the centre forgotten).
    """
    terms = []
    for j in range(1, n + 1):
        a, b = f"theta{i}", f"theta{j}"
        if j == i:
            k = Fraction(n - i) + (Fraction(1, 2) if slip else Fraction(1, 3))
            terms.append(f"{coefficient(k)}*m*L^2*{b}''")
            continue
        k = Fraction(n - max(i, j)) + Fraction(1, 2)
        cos = f"(cos({a})*cos({b}) + sin({a})*sin({b}))"
        sin = f"(sin({a})*cos({b}) - cos({a})*sin({b}))"
        terms.append(f"{coefficient(k)}*m*L^2*({cos}*{b}'' + {sin}*{b}'^2)")
    gravity = Fraction(n - i) + Fraction(1, 2)
    terms.append(f"{coefficient(gravity)}*m*g*L*sin({a})")
    return " + ".join(terms) + " = 0"


def chain(tmp_path: Path, n: int, slip_in: int | None = None) -> Path:
    """The n-link pendulum of benchmarks/pendulum.py with its Lagrange equations."""
    scene = pendulum(n).split("equations:\n")[0]
    lines = [f"  - {lagrange_equation(i, n, i == slip_in)}" for i in range(1, n + 1)]
    path = tmp_path / f"lagrange-{n}.yaml"
    path.write_text(scene + "equations:\n" + "\n".join(lines) + "\n")
    return path


@pytest.mark.parametrize("n", [1, 2, 3])
def test_the_closed_form_is_right_for_short_chains(tmp_path, n):
    """The formula itself, where it is small enough to check by eye (n = 1: I_O θ'' + ...)."""
    if n == 1:
        assert lagrange_equation(1, 1) == "1/3*m*L^2*theta1'' + 1/2*m*g*L*sin(theta1) = 0"
    verdicts = [e.verdict for e in check_file(chain(tmp_path, n)).equations]
    assert verdicts == ["combination"] * n  # moments about each centre: ΣM_O is combined


def test_a_16_link_chains_lagrange_equations_over_2000_characters_are_correct(tmp_path):
    path = chain(tmp_path, 16)
    assert min(len(lagrange_equation(i, 16)) for i in range(1, 17)) > 2000
    result = check_file(path, time_limit=60)
    assert [e.verdict for e in result.equations] == ["combination"] * 16


def test_a_slip_in_one_long_equation_is_found_and_only_there(tmp_path):
    result = check_file(chain(tmp_path, 16, slip_in=5), time_limit=60)
    verdicts = [e.verdict for e in result.equations]
    assert verdicts[4] == "wrong"
    assert verdicts[:4] + verdicts[5:] == ["combination"] * 15
