"""The expected value of an answer (issue 15, finding 8): solved with pivots the field knows
are non-zero, so never ``nan``, ``zoo`` or ``oo``; and cheap in 3D, so a wrong answer is
``wrong``, not ``undecided`` after the time limit.
"""

from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest
import sympy

import fbdcheck.verdicts.answers as answers
from fbdcheck.check import check_file
from fbdcheck.report import render
from fbdcheck.verdicts.engine import RankTester
from fbdcheck.verdicts.expected import Expected, expected_value, tidy
from tests.support import PROBLEMS

HERE = Path(__file__).parent / "problems"
NOT_A_NUMBER = re.compile(r"\b(nan|zoo|oo)\b")


def answer(result, quantity: str):
    return next(a for a in result.answers if a.quantity == quantity)


def written(tmp_path: Path, text: str, name: str = "problem.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_pivot_sympy_cannot_tell_from_zero_is_never_chosen():
    x, a, b = sympy.symbols("x A B")
    zero = sympy.sin(x) ** 2 + sympy.cos(x) ** 2 - 1  # zero, but not structurally
    # sympy 1.14's linsolve pivots on zero·A here and finds no solution at all
    rows = [zero * a + zero * b, a + b - 3, a - b - 1]
    tester = RankTester(rows, [a, b])
    assert expected_value(tester, tester.row(b)).value == 1
    assert expected_value(tester, tester.row(a + 3 * b)).value == 5
    alone = RankTester([zero * a + b - 1], [a, b])  # A is then free: no value for it
    free = expected_value(alone, alone.row(a))
    assert free.value is None and free.determined is False
    assert expected_value(alone, alone.row(b)).value == 1


def test_tidy_writes_the_value_modulo_sin2_plus_cos2():
    t, w, theta = sympy.symbols("t Omega theta")
    messy = (
        (sympy.sin(w * t) ** 2 + sympy.cos(w * t) ** 2)
        * sympy.sin(theta)
        / (sympy.sin(theta) ** 2 + sympy.cos(theta) ** 2)
    )
    assert tidy(messy) == sympy.sin(theta)
    assert tidy(sympy.Integer(3)) == 3


def test_the_governor_arms_wrong_angular_acceleration_has_a_value(tmp_path):
    text = (HERE / "governor-arm.yaml").read_text()
    right = "  theta'': Omega^2*sin(theta)*cos(theta) - 3*g/(2*L)*sin(theta)"
    assert right in text
    result = check_file(written(tmp_path, text.replace(right, "  theta'': -3*g/(2*L)*sin(theta)")))
    wrong = answer(result, "theta''")
    assert wrong.verdict == "wrong" and wrong.expected is not None
    assert not NOT_A_NUMBER.search(wrong.expected)
    out = io.StringIO()
    render("json", [result], out)
    assert not NOT_A_NUMBER.search(json.loads(out.getvalue())["files"][0]["answers"][0]["expected"])
    # the value shown is the right answer: given back, it is correct
    again = check_file(written(tmp_path, text.replace(right, "  theta'': " + wrong.expected)))
    assert answer(again, "theta''").verdict == "correct"


@pytest.mark.parametrize("name", ["skewed-disk", "skewed-disk-driven"])
def test_the_skewed_disks_bearing_load_is_wrong_not_undecided(tmp_path, name):
    text = (HERE / f"{name}.yaml").read_text()
    result = check_file(written(tmp_path, text), time_limit=3.0)
    by = answer(result, "By")
    assert by.verdict == "wrong" and by.expected is not None  # it was undecided after 5 s
    assert not NOT_A_NUMBER.search(by.expected)
    again = check_file(written(tmp_path, text.replace("  By: 0", "  By: " + by.expected)))
    assert answer(again, "By").verdict == "correct"


def test_a_decimal_answer_without_a_value_is_undecided(tmp_path, monkeypatch):
    monkeypatch.setattr(answers, "expected_value", lambda tester, row: Expected(None, "too long"))
    text = (
        (PROBLEMS / "yo-yo.yaml").read_text().replace("g: m/s^2", "g: {unit: m/s^2, value: 9.81}")
    )
    # 6.54 is exactly 2/3 of 9.81 (correct for the given values, no value needed); 6.5 is not
    decimal = answer(check_file(written(tmp_path, text.replace("y'': 2/3*g", "y'': 6.5"))), "y''")
    assert decimal.verdict == "undecided" and "too long" in decimal.message
    exact = answer(check_file(written(tmp_path, text.replace("y'': 2/3*g", "y'': g"))), "y''")
    assert exact.verdict == "wrong" and exact.expected is None and "too long" in exact.message


def wrong_answers(text: str) -> tuple[str, int]:
    """Every entry of ``answers:`` made wrong: its value plus 1 (the text, and how many)."""
    out, inside, count = [], False, 0
    for line in text.splitlines():
        if re.match(r"^\S", line):
            inside = line.startswith("answers:")
        entry = re.match(r"^(\s+)(\"[^\"]+\"|'[^']+'|[^:#\s][^:#]*):\s*([^#]+?)\s*(#.*)?$", line)
        if inside and entry:
            indent, key, value, _ = entry.groups()
            line, count = f"{indent}{key}: ({value}) + 1", count + 1
        out.append(line)
    return "\n".join(out) + "\n", count


FILES = [
    path
    for path in sorted(PROBLEMS.glob("*.yaml")) + sorted(HERE.glob("*.yaml"))
    if wrong_answers(path.read_text())[1]
]


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_no_answer_ever_expects_nan_zoo_or_oo(tmp_path, path):
    text, count = wrong_answers(path.read_text())
    result = check_file(written(tmp_path, text, path.name))
    assert len(result.answers) == count
    out, shown = io.StringIO(), io.StringIO()
    render("json", [result], out)
    render("text", [result], shown)
    for a in json.loads(out.getvalue())["files"][0]["answers"]:
        assert a["verdict"] in ("wrong", "undecided"), a
        assert a["expected"] is None or not NOT_A_NUMBER.search(a["expected"]), a
        assert a["expected"] is not None or a["message"], a  # no value: the message says why
    assert not NOT_A_NUMBER.search(shown.getvalue().split("Answers", 1)[-1])
