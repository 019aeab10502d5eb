import json
import os
import subprocess
import sys

import pytest
from click.testing import CliRunner

from fbdcheck import cli
from tests.support import PROBLEMS, ROOT


def run(*args):
    return CliRunner().invoke(cli.main, list(args), catch_exceptions=False)


def test_all_shipped_problems_exit_zero():
    result = run(*map(str, sorted(PROBLEMS.glob("*.yaml"))))
    assert result.exit_code == 0, result.output
    assert result.output.count("PASS") == len(list(PROBLEMS.glob("*.yaml")))


def test_default_command_is_check():
    path = str(PROBLEMS / "yo-yo.yaml")
    assert run(path).output == run("check", path).output
    assert run("--format", "json", path).output == run("check", "--format", "json", path).output


def test_text_report_shows_dof_table_and_names_the_wrong_equation(tmp_path):
    text = (PROBLEMS / "yo-yo.yaml").read_text().replace("m*g - T", "m*g + T")
    path = tmp_path / "yoyo.yaml"
    path.write_text(text)
    result = run(str(path))
    assert result.exit_code == 1
    assert "degrees of freedom" in result.output and "enough equations" in result.output
    assert "m*y'' = m*g + T" in result.output and "wrong" in result.output
    assert "string has the wrong sign in ΣF_y on yoyo" in " ".join(result.output.split())


def test_json_document_follows_the_contract():
    result = run("check", "--format", "json", str(PROBLEMS / "rolling-disk-icr.yaml"))
    doc = json.loads(result.output)
    (f,) = doc["files"]
    assert {"path", "status", "errors", "dof", "equations", "answers"} <= set(f)
    assert set(f["dof"]) >= {"coordinates", "constraints", "dof", "unknowns", "equations_needed"}
    assert (
        f["dof"]["unknowns"] == ["x''", "theta''", "N", "F"] and f["dof"]["equations_needed"] == 3
    )
    e = f["equations"][0]
    assert {"index", "line", "text", "verdict", "target", "message", "diagnosis"} <= set(e)
    assert (e["index"], e["line"], e["verdict"]) == (1, 20, "matches")
    assert set(f["answers"][0]) >= {"quantity", "verdict", "expected", "given"}


def test_malformed_file_exits_two_with_located_messages(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("bodies:\n  b: {mass: m, centre: C}\nforces:\n  w: {body: bb, vector: [0]}\n")
    result = run(str(path))
    assert result.exit_code == 2
    assert f"{path}:2:16: unknown key 'centre'" in result.output
    assert f"{path}:4:" in result.output


def test_injection_attempt_exits_two_and_runs_nothing(tmp_path):
    marker = tmp_path / "pwned"
    text = (
        (PROBLEMS / "yo-yo.yaml")
        .read_text()
        .replace("m*y'' = m*g - T", f"__import__('os').system('touch {marker}')")
    )
    path = tmp_path / "evil.yaml"
    path.write_text(text)
    result = run("--format", "json", str(path))
    assert result.exit_code == 2 and not marker.exists()
    doc = json.loads(result.output)["files"][0]
    assert doc["status"] == "invalid" and doc["equations"][0]["verdict"] == "unparsed"


def test_yaml_tag_attack_exits_two(tmp_path):
    marker = tmp_path / "pwned"
    path = tmp_path / "evil.yaml"
    path.write_text(f"title: !!python/object/apply:os.system ['touch {marker}']\n")
    assert run(str(path)).exit_code == 2 and not marker.exists()


def test_missing_file_exits_two(tmp_path):
    result = run(str(tmp_path / "nope.yaml"))
    assert result.exit_code == 2 and "cannot read file" in result.output


def test_internal_error_exits_three_without_traceback(monkeypatch):
    def boom(*args, **kwargs):
        raise RuntimeError("kaboom")

    monkeypatch.setattr("fbdcheck.check.check_file", boom)
    result = CliRunner().invoke(cli.main, [str(PROBLEMS / "yo-yo.yaml")])
    assert result.exit_code == 3
    assert "internal error" in result.output and "Traceback" not in result.output


def test_help_lists_commands_and_exit_codes():
    assert "check" in run("--help").output
    assert "Exit status" in run("check", "--help").output


@pytest.mark.skipif(sys.platform == "win32", reason="POSIX shell")
def test_console_script_runs_as_a_module():
    env = {**os.environ, "NO_COLOR": "1"}
    proc = subprocess.run(
        [sys.executable, "-m", "fbdcheck", str(PROBLEMS / "dumbbell.yaml")],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        check=False,
    )
    assert proc.returncode == 0 and "PASS" in proc.stdout and "\x1b[" not in proc.stdout


def test_check_a_folder_checks_every_problem_file_below_it_like_lint(tmp_path):
    """Issue 19: `check DIR` was refused while `lint DIR` worked."""
    (tmp_path / "week1").mkdir()
    (tmp_path / "week1" / "a.yaml").write_text((PROBLEMS / "yo-yo.yaml").read_text())
    (tmp_path / "b.yml").write_text((PROBLEMS / "rod-pinned.yaml").read_text())
    (tmp_path / "notes.txt").write_text("not a problem")
    result = run(str(tmp_path))
    assert result.exit_code == 0 and result.output.count("PASS") == 2
    empty = tmp_path / "empty"
    empty.mkdir()
    refused = CliRunner().invoke(cli.main, ["check", str(empty)])
    assert refused.exit_code == 2 and "no problem files" in refused.output
    missing = CliRunner().invoke(cli.main, ["check", str(tmp_path / "none.yaml")])
    assert missing.exit_code == 2  # a file that cannot be read is still reported, located
