"""The result store is correct by construction (issue 14, item 2): records are keyed by
who and where a submission is as well as its bytes and the code that graded it; only
complete answers are kept; the store never lands in the working directory."""

from __future__ import annotations

import json

from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.grading import store as store_module
from fbdcheck.grading.store import ResultStore, default_store, storable
from tests.support import PROBLEMS

KEY = PROBLEMS / "rolling-disk-icr.yaml"


def grade(*args: object):
    return CliRunner().invoke(main, ["grade", *map(str, args)])


def class_of_two_identical(tmp_path):
    subs = tmp_path / "subs"
    for student in ("alice", "bob"):
        (subs / student).mkdir(parents=True)
        (subs / student / "hw.yaml").write_text(KEY.read_text())
    return subs


def test_identical_submissions_keep_their_own_identities_after_a_stored_regrade(tmp_path):
    subs = class_of_two_identical(tmp_path)
    out = tmp_path / "grades.jsonl"
    for _ in range(2):  # the second run is served from the store
        result = grade(KEY, subs, "--format", "jsonl", "-o", out, "-j", "1")
        assert result.exit_code == 0, result.output
        records = [json.loads(line) for line in out.read_text().splitlines()]
        assert {r["student"]: r["path"] for r in records} == {
            "alice": str(subs / "alice" / "hw.yaml"),
            "bob": str(subs / "bob" / "hw.yaml"),
        }
        assert "alice" not in json.dumps(records[1]) and "bob" not in json.dumps(records[0])
    with ResultStore(tmp_path / "grades.fbdcheck.sqlite") as store:  # beside -o
        assert len(store.keys()) == 2  # one each


def test_a_change_to_the_code_regrades(tmp_path, monkeypatch):
    subs = class_of_two_identical(tmp_path)
    out = tmp_path / "grades.csv"
    assert grade(KEY, subs, "-o", out, "-j", "1").exit_code == 0
    db = tmp_path / "grades.fbdcheck.sqlite"
    with ResultStore(db) as store:
        keys = store.keys()
    monkeypatch.setattr(store_module, "code_fingerprint", lambda: "other code")
    monkeypatch.setattr("fbdcheck.grading.batch.code_fingerprint", lambda: "other code")
    assert grade(KEY, subs, "-o", out, "-j", "1").exit_code == 0
    with ResultStore(db) as store:
        after = store.keys()
    assert keys < after and len(after) == 4  # graded again under new keys


def test_only_complete_answers_are_stored():
    assert storable({"complete": True, "score": 1})
    assert not storable({"complete": False, "score": 1})  # a step cut short by its limit
    assert not storable({"ungradable": "the time limit of 60 s passed"})
    assert not storable({"ungradable": "the check crashed (signal 11)"})
    assert storable({"ungradable": "line 1, column 1: ...", "format_errors": ["..."]})


def test_the_store_never_lands_in_the_working_directory(tmp_path, monkeypatch):
    subs = class_of_two_identical(tmp_path)
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    result = grade(KEY, subs, "-j", "1")  # the gradebook to stdout
    assert result.exit_code == 0, result.output
    assert list(work.iterdir()) == []
    assert default_store(None, False).is_file()  # in the (test's own) cache folder
    assert default_store("out/grades.csv", False).name == "grades.fbdcheck.sqlite"
    assert default_store("results", True) == tmp_path.__class__("results/store.fbdcheck.sqlite")


def test_written_files_respect_the_umask(tmp_path):
    """Issue 14, item 7: a TA or a web server can read what grade writes (mkstemp made
    every file 0600)."""
    import os
    import stat

    from fbdcheck.grading.outputs import write_atomic

    old = os.umask(0o022)
    try:
        write_atomic(tmp_path / "grades.csv", "a,b\n")
        assert stat.S_IMODE((tmp_path / "grades.csv").stat().st_mode) == 0o644
        os.umask(0o077)
        write_atomic(tmp_path / "private.csv", "a,b\n")
        assert stat.S_IMODE((tmp_path / "private.csv").stat().st_mode) == 0o600
    finally:
        os.umask(old)


def test_pyproject_settings_are_read_with_tomli_before_python_3_11(tmp_path, monkeypatch):
    """Issue 14, item 9: on Python 3.10 [tool.fbdcheck] was silently ignored. On 3.11 and
    later, 3.10 is imitated (tomli is tomllib under another name); on 3.10 (.ci/pythons)
    it is the real thing."""
    import sys
    import types

    from fbdcheck import config

    (tmp_path / "pyproject.toml").write_text('[tool.fbdcheck]\ncheck = "fast"\n')
    if sys.version_info >= (3, 11):
        import tomllib

        monkeypatch.setattr(config.sys, "version_info", (3, 10, 12))
        monkeypatch.setitem(sys.modules, "tomli", types.SimpleNamespace(**vars(tomllib)))
        monkeypatch.setitem(sys.modules, "tomllib", None)  # as on 3.10: nothing to import
    assert config.find_config(tmp_path).values == {"check": "fast"}
