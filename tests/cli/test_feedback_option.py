"""``--feedback verdict|hint|full`` on ``check`` (default full) and ``grade`` (default hint;
``--feedback DIR`` from before levels still names the folder of feedback files)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from fbdcheck import cli
from tests.support import PROBLEMS, problem_text

KEY = PROBLEMS / "rolling-disk-icr.yaml"
EXPECTED = "3*R^2*m*theta''/2 = R*g*m*sin(beta)"  # the equation the mistake was aimed at


def run(*args):
    return CliRunner().invoke(cli.main, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture
def wrong(tmp_path):
    path = tmp_path / "disk.yaml"
    path.write_text(
        problem_text("rolling-disk-icr").replace("3/2*m*R^2*theta''", "1/2*m*R^2*theta''")
    )
    return path


def squashed(text: str) -> str:
    return " ".join(text.split())


def test_check_shows_everything_by_default(wrong):
    default, full = run("check", wrong), run("check", wrong, "--feedback", "full")
    assert default.exit_code == full.exit_code == 1
    assert default.output == full.output
    assert "expected:" in default.output and EXPECTED in squashed(default.output)
    doc = json.loads(run("check", wrong, "--format", "json").output)["files"][0]
    assert doc["feedback"]["equations"] == "full" and doc["equations"][2]["expected"] == EXPECTED


def test_check_at_hint_names_the_concept_not_the_term(wrong):
    result = run("check", wrong, "--feedback", "hint")
    assert result.exit_code == 1  # the level changes what is said, not the verdict
    text = squashed(result.output)
    assert "parallel-axis theorem" in text
    assert "expected:" not in text and EXPECTED not in text and "R^2*m*theta''" not in text
    for fmt in ("json", "markdown", "html"):
        out = run("check", wrong, "--feedback", "hint", "--format", fmt).output
        assert "theta''/2 =" not in out.replace("\\", "") and "parallel-axis" in out, fmt


def test_check_at_verdict_says_right_or_wrong_and_the_line(wrong):
    result = run("check", wrong, "--feedback", "verdict")
    assert result.exit_code == 1
    assert "parallel" not in result.output and "expected" not in result.output
    assert "line 22" in result.output and "wrong" in result.output
    doc = json.loads(run("check", wrong, "--feedback", "verdict", "--format", "json").output)
    equations = doc["files"][0]["equations"]
    assert [e["message"] for e in equations] == ["correct", "correct", "wrong"]
    assert all(e["diagnosis"] == [] for e in equations)


def test_an_unknown_level_is_a_usage_error(wrong):
    result = CliRunner().invoke(cli.main, ["check", str(wrong), "--feedback", "some"])
    assert result.exit_code == 2 and "verdict" in result.output and "hint" in result.output


def test_the_help_names_the_levels_and_the_defaults():
    check = squashed(run("check", "--help").output)
    assert "--feedback" in check and "verdict|hint|full" in check and "default: full" in check
    grade = squashed(run("grade", "--help").output)
    assert "--feedback [verdict|hint|full]" in grade and "else hint" in grade
    assert "--feedback-dir" in grade


def test_grade_writes_hints_by_default_and_full_when_asked(tmp_path, wrong):
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "bob.yaml").write_text(wrong.read_text())
    out = tmp_path / "out"
    assert run("grade", KEY, subs, "-o", out / "g.csv", "--feedback-dir", out / "fb").exit_code == 0
    hint = squashed((out / "fb" / "bob.md").read_text())
    assert "parallel-axis theorem" in hint and "expected" not in hint
    args = ["-o", out / "g.csv", "--feedback-dir", out / "full", "--feedback", "full"]
    assert run("grade", KEY, subs, *args).exit_code == 0
    full = squashed((out / "full" / "bob.md").read_text().replace("\\", ""))
    assert "expected: " + EXPECTED in full


def test_grade_feedback_dir_as_it_was_and_a_word_that_is_neither(tmp_path, wrong):
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / "bob.yaml").write_text(wrong.read_text())
    folder = tmp_path / "fb"  # a path: the folder of feedback files, as before levels
    assert run("grade", KEY, subs, "-o", tmp_path / "g.csv", "--feedback", folder).exit_code == 0
    assert (folder / "bob.md").is_file()
    assert "parallel-axis theorem" in squashed((folder / "bob.md").read_text())  # at hint
    typo = CliRunner().invoke(cli.main, ["grade", str(KEY), str(subs), "--feedback", "hnt"])
    assert typo.exit_code == 2 and "did you mean 'hint'?" in typo.output
    word = CliRunner().invoke(cli.main, ["grade", str(KEY), str(subs), "--feedback", "notes"])
    assert word.exit_code == 2 and "--feedback-dir DIR" in word.output
    both = ["grade", str(KEY), str(subs), "--feedback", str(folder), "--feedback-dir", "x/"]
    assert CliRunner().invoke(cli.main, both).exit_code == 2
