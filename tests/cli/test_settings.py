"""The command line resolves its settings once, honours -o everywhere, and cannot be talked
into passing a file it could not read (issue 13)."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from fbdcheck import cli
from fbdcheck.config import Config, Settings, find_config, resolve
from tests.support import PROBLEMS

BROKEN = "title: broken\nbodies:\n  b: {mass: m, centre: C}\n"


def run(*args: object):
    return CliRunner().invoke(cli.main, [str(a) for a in args])


def test_a_flag_wins_over_the_configuration_which_wins_over_the_default():
    config = Config(values={"check": "fast", "time_limit": 9, "disable": ["title"]})
    s = resolve({"time_limit": 2.0, "seed": None}, config)
    assert (s.mode, s.time_limit, s.seed, s.disable) == ("fast", 2.0, "0", ("title",))
    assert resolve({}, Config()) == Settings()
    with pytest.raises(AttributeError):
        s.mode = "exact"  # frozen: resolved once


def test_every_setting_has_a_field_and_a_name_in_the_files():
    from fbdcheck.config import FIELD_OF, KEYS

    assert {FIELD_OF.get(k, k) for k in KEYS} | {"source"} == set(Settings.__dataclass_fields__)


def test_an_invalid_key_report_is_written_where_o_says(tmp_path):
    key = tmp_path / "key.yaml"
    key.write_text(BROKEN)
    out = tmp_path / "report.json"
    result = run("check", PROBLEMS / "yo-yo.yaml", "--key", key, "--format", "json", "-o", out)
    assert result.exit_code == 2
    (document,) = json.loads(out.read_text())["files"]
    assert document["title"].startswith("(the key)") and document["errors"]
    assert result.output == ""  # nothing went to the terminal instead


@pytest.mark.parametrize(
    "setting, where",
    [
        ("format: pdf", ".fbdcheck.yaml:1:9: format must be one of"),
        ("time_limit: 0", ".fbdcheck.yaml:1:13: time_limit must be a number of seconds"),
        ("time_limit: -5", ".fbdcheck.yaml:1:13: time_limit must be a number of seconds"),
        ('strict: "no"', ".fbdcheck.yaml:1:9: strict must be true or false"),
        ("disable: [invalid]", ".fbdcheck.yaml:1:10: disable: the invalid check cannot be"),
        ("disable: [unused-symbols]", "no lint check is called 'unused-symbols'"),
        ("check: slow", ".fbdcheck.yaml:1:8: check must be one of fast, exact, proof"),
    ],
)
def test_a_bad_setting_is_a_located_usage_error(tmp_path, monkeypatch, setting, where):
    (tmp_path / ".fbdcheck.yaml").write_text(setting + "\n")
    monkeypatch.chdir(tmp_path)
    for command in ("check", "lint"):
        result = run(command, PROBLEMS / "yo-yo.yaml")
        assert result.exit_code == 2, (command, result.output)
        assert where in result.output


def untitled(tmp_path) -> object:
    """yo-yo without its title: the title check warns about it, nothing else does."""
    lines = (PROBLEMS / "yo-yo.yaml").read_text().splitlines(keepends=True)
    path = tmp_path / "untitled.yaml"
    path.write_text("".join(line for line in lines if not line.startswith("title:")))
    return path


def test_a_good_configuration_is_used(tmp_path, monkeypatch):
    path = untitled(tmp_path)
    monkeypatch.chdir(tmp_path)
    (tmp_path / ".fbdcheck.yaml").write_text("format: json\nstrict: true\n")
    assert find_config().values["strict"] is True
    strict = run("lint", path)
    (f,) = json.loads(strict.output)["files"]  # format: json
    assert [(x["check"], x["level"]) for x in f["findings"]] == [("title", "error")]
    assert strict.exit_code == 1  # strict: the warning is an error
    (tmp_path / ".fbdcheck.yaml").write_text("format: json\ndisable: [title]\n")
    quiet = run("lint", path)
    assert json.loads(quiet.output)["files"][0]["findings"] == [] and quiet.exit_code == 0


def test_inside_github_actions_annotations_win_over_a_configured_format(tmp_path, monkeypatch):
    """docs/ci.md: github is the default in Actions, whatever format: says; a flag wins."""
    path = untitled(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("GITHUB_ACTIONS", "true")
    (tmp_path / ".fbdcheck.yaml").write_text("format: parsable\n")
    assert run("lint", path).output.startswith("::warning file=")
    assert "[warning]" in run("lint", path, "--format", "parsable").output
    monkeypatch.setenv("GITHUB_ACTIONS", "false")
    assert "[warning]" in run("lint", path).output  # outside Actions: the configured one


def test_disabling_invalid_cannot_make_an_unreadable_file_pass(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(BROKEN)
    refused = run("lint", path, "--disable", "invalid")
    assert refused.exit_code == 2 and "'invalid'" in refused.output
    path.write_text(BROKEN + "lint: {disable: [invalid]}\n")  # the file's own switch
    result = run("lint", path, "--format", "json")
    assert result.exit_code == 2
    (f,) = json.loads(result.output)["files"]
    assert any(x["check"] == "invalid" for x in f["findings"])
    assert run("lint", path, "--disable", "title", "--format", "json").exit_code == 2


def test_a_check_that_can_be_disabled_is(tmp_path):
    path = tmp_path / "untitled.yaml"
    lines = (PROBLEMS / "yo-yo.yaml").read_text().splitlines(keepends=True)
    path.write_text("".join(line for line in lines if not line.startswith("title:")))
    assert "title" in run("lint", path, "--format", "parsable").output
    assert "(title)" not in run("lint", path, "--format", "parsable", "--disable", "title").output


def test_new_writes_a_modeline_that_works_on_another_machine(tmp_path):
    path = tmp_path / "sub" / "p.yaml"
    path.parent.mkdir()
    assert run("new", "particle", path).exit_code == 0
    first = path.read_text().splitlines()[0]
    assert first == "# yaml-language-server: $schema=fbd.schema.json"
    assert "venv" not in first and "file://" not in first
    assert (path.parent / "fbd.schema.json").is_file()
    before = (path.parent / "fbd.schema.json").read_text()
    (path.parent / "fbd.schema.json").write_text(before + " ")  # the user's copy is kept
    assert run("new", "pendulum", path.parent / "q.yaml").exit_code == 0
    assert (path.parent / "fbd.schema.json").read_text() == before + " "
