"""A corpus of hostile inputs (issue 6): each rejected quickly, located, with nothing run."""

import time
from pathlib import Path

import pytest

from fbdcheck.check import check_file
from fbdcheck.grading import Grader, Options, find_submissions, grade
from tests.support import PROBLEMS, problem_text

KEY = problem_text("rolling-disk-icr")
EQUATION = "N = m*g*cos(beta)"


def alias_bomb() -> str:
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(8):
        prev, name = chr(97 + i), chr(98 + i)
        lines.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def hostile(marker: Path) -> dict[str, str | bytes]:
    return {
        "alias-bomb": alias_bomb(),
        "python-object": f'title: !!python/object/apply:os.system ["touch {marker}"]\n',
        "python-name": "title: !!python/name:os.system\n",
        "custom-tag": "title: !secret x\n",
        "import": KEY.replace(EQUATION, f"__import__('os').system('touch {marker}')"),
        "dunder-attribute": KEY.replace(EQUATION, "N = m.__class__"),
        "lambda": KEY.replace(EQUATION, "N = (lambda: 1)()"),
        "huge-exponent": KEY.replace(EQUATION, "N = 9^9^9^9"),
        "huge-power": KEY.replace(EQUATION, "N = 2**99999999*m"),
        "huge-number": KEY.replace(EQUATION, "N = " + "9" * 5000),
        "long-expression": KEY.replace(EQUATION, "N = " + "+".join(["m*g"] * 5000)),
        "deep-brackets": "a: " + "[" * 100000 + "]" * 100000 + "\n",
        "deep-mappings": "a: " + "{a: " * 5000 + "1" + "}" * 5000 + "\n",
        "deep-parentheses": KEY.replace(EQUATION, "N = " + "(" * 500 + "m" + ")" * 500),
        "ten-megabytes": "title: x\n" + "# padding\n" * 1_100_000,
        "binary": bytes(range(256)) * 10,
        "empty": "",
        "not-a-mapping": "- just\n- a list\n",
    }


@pytest.fixture
def corpus(tmp_path):
    marker = tmp_path / "PWNED"
    folder = tmp_path / "hostile"
    folder.mkdir()
    for name, content in hostile(marker).items():
        path = folder / f"{name}.yaml"
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
    return folder, marker


def test_each_hostile_file_is_rejected_quickly_with_a_location(corpus):
    folder, marker = corpus
    for path in sorted(folder.iterdir()):
        started = time.monotonic()
        result = check_file(path, time_limit=2)
        elapsed = time.monotonic() - started
        assert result.status == "invalid", path.name
        assert result.errors and all(e.line >= 1 and e.column >= 1 for e in result.errors)
        assert elapsed < 2, (path.name, elapsed)
    assert not marker.exists()


def test_a_batch_of_hostile_files_is_refused_part_by_part_and_runs_nothing(corpus):
    folder, marker = corpus
    grader = Grader.load(PROBLEMS / "rolling-disk-icr.yaml", Options(jobs=2))
    started = time.monotonic()
    records = {r["student"]: r for r in grade(grader, find_submissions([str(folder)]))}
    assert time.monotonic() - started < 20
    assert len(records) == len(list(folder.iterdir()))
    # a hostile equation in a readable scene is one part that earns nothing; the rest counts
    in_an_equation = {
        n for n, text in hostile(marker).items() if isinstance(text, str) and KEY[:200] in text
    }
    assert in_an_equation >= {"import", "huge-power", "long-expression", "deep-parentheses"}
    for name, r in records.items():
        assert r["reason"], name
        if name in in_an_equation:
            assert r["status"] == "graded" and 0 < r["score"] < r["max"], name
        else:
            assert r["status"] == "ungradable", name
    assert not marker.exists()
