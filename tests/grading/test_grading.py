"""fbdcheck grade (issue 6): layouts, rubric, outputs, isolation, determinism, the store."""

import csv
import io
import json
import os
import re
import signal
import time
from pathlib import Path

import jsonschema
import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.grading import Grader, Limits, Options, ResultStore, find_submissions, grade, outputs
from fbdcheck.grading.batch import Grader as GraderClass
from tests.support import PROBLEMS

KEY = PROBLEMS / "rolling-disk-icr.yaml"
KEY_TEXT = KEY.read_text()

SUBMISSIONS = {
    "alice": KEY_TEXT,  # the key itself: full marks
    "bob": KEY_TEXT.replace("m*g*sin(beta) - F", "m*g*sin(beta) + F"),  # a sign error
    "carol": KEY_TEXT.replace("  friction: {body: disk, at: P, vector: [-F, 0]}\n", "")
    .replace("unknowns: [N, F]", "unknowns: [N]")
    .replace("m*g*sin(beta) - F", "m*g*sin(beta)")
    .replace("  F: m*g*sin(beta)/3\n", ""),  # no friction
    "dave": "title: broken\nbodies: [\n",  # malformed
}


def make_class(root: Path, layout: str = "folders", names=SUBMISSIONS) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    for student, text in names.items():
        if layout == "folders":  # Gradescope / Canvas export: one folder per student
            (root / student).mkdir(exist_ok=True)
            (root / student / "hw3.yaml").write_text(text)
        else:
            (root / f"{student}.yaml").write_text(text)
    return root


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def read_csv(path: Path) -> list[dict]:
    return list(csv.DictReader(io.StringIO(path.read_text())))


def test_a_class_is_graded_with_one_row_per_student(tmp_path):
    subs = make_class(tmp_path / "subs")
    out = tmp_path / "grades.csv"
    result = run("grade", KEY, subs, "-o", out, "-j", "2")
    assert result.exit_code == 0, result.output
    rows = {r["student"]: r for r in read_csv(out)}
    assert list(rows) == ["alice", "bob", "carol", "dave"]
    assert rows["alice"]["score"] == rows["alice"]["max"] == "14"
    assert rows["alice"]["status"] == "graded"
    assert float(rows["bob"]["score"]) < 14 and rows["bob"]["equation disk: forces along x"] == "1"
    assert rows["carol"]["force friction"] == "0"
    assert rows["dave"]["status"] == "ungradable" and "line 3, column 1" in rows["dave"]["reason"]


def test_partial_credit_follows_the_rubric_in_the_key(tmp_path):
    key = tmp_path / "key.yaml"
    key.write_text(KEY_TEXT + "rubric:\n  equation: 4\n  partial: {sign: 0.75}\n")
    subs = make_class(tmp_path / "subs", names={"bob": SUBMISSIONS["bob"]})
    out = tmp_path / "grades.csv"
    assert run("grade", key, subs, "-o", out).exit_code == 0
    (row,) = read_csv(out)
    assert row["equation disk: forces along x"] == "3"  # 0.75 of 4 for the sign error
    assert row["max"] == str(3 * 1 + 1 + 3 * 4 + 2 * 2)


def test_a_rubric_file_overrides_and_a_bad_one_is_located(tmp_path):
    subs = make_class(tmp_path / "subs", names={"bob": SUBMISSIONS["bob"]})
    rubric = tmp_path / "rubric.yaml"
    rubric.write_text("equation: 2\npartial:\n  sign: 0\n")
    out = tmp_path / "grades.csv"
    assert run("grade", KEY, subs, "-o", out, "--rubric", rubric).exit_code == 0
    assert read_csv(out)[0]["equation disk: forces along x"] == "0"
    rubric.write_text("equation: 2\npartial:\n  sine: 0.5\n")
    result = CliRunner().invoke(main, ["grade", str(KEY), str(subs), "--rubric", str(rubric)])
    assert result.exit_code == 2
    assert "rubric.yaml:3:3: unknown diagnosis kind 'sine'" in result.output


def test_layouts_files_folders_globs_and_the_student_field(tmp_path):
    flat = make_class(tmp_path / "flat", layout="files")
    folders = make_class(tmp_path / "folders")
    (folders / "erin").mkdir()
    (folders / "erin" / "answer.yml").write_text("student: erin.s\n" + KEY_TEXT)
    assert [s.student for s in find_submissions([str(flat)])] == list(SUBMISSIONS)
    assert [s.student for s in find_submissions([str(folders)])] == [*SUBMISSIONS, "erin"]
    globbed = find_submissions([str(tmp_path / "folders" / "*" / "hw3.yaml")])
    assert [s.student for s in globbed] == ["hw3"] * 4  # a glob names files, not folders
    out = tmp_path / "g.jsonl"
    assert run("grade", KEY, folders / "erin", "-o", out, "--format", "jsonl").exit_code == 0
    assert json.loads(out.read_text())["student"] == "erin.s"


def test_outputs_are_identical_across_runs_and_jobs(tmp_path):
    subs = make_class(tmp_path / "subs")
    texts = []
    for jobs in ("1", "2", "2"):
        out = tmp_path / f"out{len(texts)}"
        args = ["grade", KEY, subs, "-o", out / "g.csv", "-j", jobs, "--fresh"]
        args += ["--jsonl", out / "g.jsonl", "--feedback", out / "fb", "--summary", out / "s.md"]
        assert run(*args).exit_code == 0
        files = sorted(p for p in out.rglob("*") if p.is_file() and "sqlite" not in p.name)
        texts.append({p.relative_to(out): p.read_bytes() for p in files})
    assert texts[0] == texts[1] == texts[2]
    assert len(texts[0]) == 3 + len(SUBMISSIONS)


def test_feedback_is_what_check_would_say_and_the_summary_counts_kinds(tmp_path):
    subs = make_class(tmp_path / "subs")
    fb, summary = tmp_path / "fb", tmp_path / "summary.json"
    assert run("grade", KEY, subs, "--feedback", fb, "--summary", summary).exit_code == 0
    bob = (fb / "bob.md").read_text()
    assert bob.startswith("**bob**: ")
    assert "friction has the wrong sign in ΣF_x on disk" in bob
    s = json.loads(summary.read_text())
    assert s["submissions"] == 4 and s["graded"] == 3
    assert s["kinds"]["sign"]["submissions"] == ["bob"]
    assert s["kinds"]["missing_force"]["submissions"] == ["carol"]
    assert sum(b["count"] for b in s["histogram"]) == 3
    assert s["ungradable"][0]["student"] == "dave"


# The documented fields (Gradescope autograder specification; PrairieLearn externalGrading.md)
GRADESCOPE = {
    "type": "object",
    "required": ["score", "tests"],
    "properties": {
        "score": {"type": "number"},
        "output": {"type": "string"},
        "output_format": {"enum": ["text", "html", "simple_format", "md", "ansi"]},
        "visibility": {"enum": ["hidden", "after_due_date", "after_published", "visible"]},
        "tests": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["name", "score", "max_score", "status"],
                "properties": {
                    "name": {"type": "string"},
                    "score": {"type": "number"},
                    "max_score": {"type": "number"},
                    "status": {"enum": ["passed", "failed"]},
                    "output": {"type": "string"},
                    "visibility": {
                        "enum": ["hidden", "after_due_date", "after_published", "visible"]
                    },
                },
            },
        },
    },
}
PRAIRIELEARN = {
    "type": "object",
    "properties": {
        "gradable": {"type": "boolean"},
        "score": {"type": "number", "minimum": 0, "maximum": 1},
        "format_errors": {
            "anyOf": [{"type": "string"}, {"type": "array", "items": {"type": "string"}}]
        },
        "message": {"type": "string"},
        "output": {"type": "string"},
        "tests": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["name", "points", "max_points"],
                "properties": {"points": {"type": "number"}, "max_points": {"type": "number"}},
            },
        },
    },
    "if": {"properties": {"gradable": {"const": False}}, "required": ["gradable"]},
    "then": {"required": ["format_errors"]},
    "else": {"required": ["score"]},
}


@pytest.mark.parametrize("fmt,schema", [("gradescope", GRADESCOPE), ("prairielearn", PRAIRIELEARN)])
def test_lms_results_follow_their_documented_fields(tmp_path, fmt, schema):
    subs = make_class(tmp_path / "subs")
    out = tmp_path / "results"
    assert run("grade", KEY, subs, "--format", fmt, "-o", out).exit_code == 0
    docs = {p.stem: json.loads(p.read_text()) for p in out.glob("*.json")}
    assert sorted(docs) == sorted(SUBMISSIONS)
    for doc in docs.values():
        jsonschema.validate(doc, schema)
    if fmt == "prairielearn":
        assert docs["alice"]["score"] == 1.0 and docs["alice"]["gradable"] is True
        assert docs["dave"]["gradable"] is False and docs["dave"]["format_errors"]
    else:
        assert docs["alice"]["score"] == sum(t["max_score"] for t in docs["alice"]["tests"])
        assert docs["dave"]["score"] == 0 and "could not be graded" in docs["dave"]["output"]
    single = tmp_path / "results.json"  # one submission: -o is the file itself
    assert run("grade", KEY, subs / "bob", "--format", fmt, "-o", single).exit_code == 0
    jsonschema.validate(json.loads(single.read_text()), schema)


@pytest.fixture
def misbehaving(monkeypatch):
    """Make grading hang, crash or exhaust memory for submissions named so (in the child)."""
    original = GraderClass.grade_one

    def grade_one(self, submission, source=None):
        name = Path(submission.path).stem
        if name == "hang":
            time.sleep(600)
        if name == "crash":
            os.kill(os.getpid(), signal.SIGSEGV)
        if name == "hog":
            _ = bytearray(64 * 1024**3)
        return original(self, submission, source)

    monkeypatch.setattr(GraderClass, "grade_one", grade_one)


def test_hanging_crashing_and_malformed_submissions_do_not_stop_the_batch(tmp_path, misbehaving):
    subs = make_class(tmp_path / "subs", layout="files", names={"alice": KEY_TEXT, "bob": KEY_TEXT})
    (subs / "hang.yaml").write_text(KEY_TEXT)
    (subs / "crash.yaml").write_text(KEY_TEXT)
    (subs / "hog.yaml").write_text(KEY_TEXT)
    (subs / "bad.yaml").write_text("forces: {a: [1, 2}\n")
    grader = Grader.load(KEY, Options(jobs=2, limits=Limits(seconds=3, memory_mb=512)))
    started = time.monotonic()
    records = {r["student"]: r for r in grade(grader, find_submissions([str(subs)]))}
    elapsed = time.monotonic() - started
    assert elapsed < 3 + 3  # the hanging one is stopped at its limit; the rest go on meanwhile
    assert records["alice"]["status"] == records["bob"]["status"] == "graded"
    assert records["alice"]["score"] == records["alice"]["max"]
    reasons = {s: records[s]["reason"] for s in ("hang", "crash", "hog", "bad")}
    assert all(records[s]["status"] == "ungradable" for s in reasons)
    assert "time limit (3 s)" in reasons["hang"]
    assert "crashed (killed by SIGSEGV)" in reasons["crash"]
    assert "memory limit (512 MB)" in reasons["hog"]
    assert reasons["bad"].startswith("line 1, column")


def test_the_store_regrades_only_what_changed(tmp_path, monkeypatch):
    subs = make_class(tmp_path / "subs")
    log = tmp_path / "graded.log"
    original = GraderClass.grade_one

    def logged(self, submission, source=None):
        with open(log, "a") as f:
            f.write(Path(submission.path).parent.name + "\n")
        return original(self, submission, source)

    monkeypatch.setattr(GraderClass, "grade_one", logged)
    grader = Grader.load(KEY, Options(jobs=2))
    store = ResultStore(tmp_path / "store.sqlite")
    first = grade(grader, find_submissions([str(subs)]), store)
    assert sorted(log.read_text().split()) == sorted(SUBMISSIONS)
    log.write_text("")
    (subs / "bob" / "hw3.yaml").write_text(KEY_TEXT + "# fixed\n")  # bob fixes his sign
    second = grade(grader, find_submissions([str(subs)]), store)
    assert log.read_text().split() == ["bob"]
    assert [r["student"] for r in second] == [r["student"] for r in first]
    bob = next(r for r in second if r["student"] == "bob")
    assert bob["score"] == bob["max"]
    (subs / "erin").mkdir()
    (subs / "erin" / "hw3.yaml").write_text(KEY_TEXT)  # alice's bytes: still erin's own
    grade(grader, find_submissions([str(subs)]), store)
    assert log.read_text().split() == ["bob", "erin"]
    other = Grader.load(KEY, Options(jobs=2, seed="1"))  # other options: a different key
    grade(other, find_submissions([str(subs / "alice")]), store)
    assert log.read_text().split() == ["bob", "erin", "alice"]
    store.close()


def test_a_broken_key_or_no_submissions_exit_2(tmp_path):
    bad = tmp_path / "key.yaml"
    bad.write_text("bodies: [\n")
    result = CliRunner().invoke(main, ["grade", str(bad), str(tmp_path)])
    assert result.exit_code == 2 and "the key:" in result.output
    empty = tmp_path / "empty"
    empty.mkdir()
    result = CliRunner().invoke(main, ["grade", str(KEY), str(empty)])
    assert result.exit_code == 2 and "no submissions" in result.output
    result = CliRunner().invoke(main, ["grade", str(KEY), str(tmp_path / "nope")])
    assert result.exit_code == 2 and "no such file" in result.output


def test_the_key_among_the_submissions_is_not_graded_as_one(tmp_path):
    subs = make_class(tmp_path / "subs", layout="files", names={"alice": KEY_TEXT})
    key = subs / "key.yaml"
    key.write_text(KEY_TEXT)
    assert [s.student for s in find_submissions([str(subs)], exclude={key.resolve()})] == ["alice"]


def test_atomic_writes_leave_no_partial_file(tmp_path, monkeypatch):
    target = tmp_path / "grades.csv"
    target.write_text("old\n")

    def fail(*args):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError):
        outputs.write_atomic(target, "new\n")
    assert target.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["grades.csv"]


def test_dask_local_cluster_gives_the_local_records(tmp_path):
    from dask.distributed import LocalCluster

    from fbdcheck.grading.cluster import grade_on_cluster

    subs = make_class(tmp_path / "subs")
    grader = Grader.load(KEY, Options(jobs=2))
    submissions = find_submissions([str(subs)])
    local = grade(grader, submissions)
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0") as cluster:
        remote = grade_on_cluster(cluster.scheduler_address, grader, submissions)
    assert json.dumps(remote, sort_keys=True) == json.dumps(local, sort_keys=True)


def test_the_cli_keeps_its_store_beside_the_gradebook(tmp_path):
    subs = make_class(tmp_path / "subs", names={"alice": KEY_TEXT})
    out = tmp_path / "out" / "grades.csv"
    assert run("grade", KEY, subs, "-o", out).exit_code == 0
    with ResultStore(tmp_path / "out" / "grades.fbdcheck.sqlite") as store:
        assert len(store.keys()) == 1
    first = out.read_bytes()
    assert run("grade", KEY, subs, "-o", out, "--fresh").exit_code == 0
    assert out.read_bytes() == first


def test_piped_stderr_gets_the_summary_line_and_no_blank_line(tmp_path):
    """Found by trying grade as an instructor: rich's transient bar left an empty first
    line in a log; without a terminal there is no bar."""
    subs = make_class(tmp_path / "subs", names={"alice": KEY_TEXT})
    result = CliRunner().invoke(main, ["grade", str(KEY), str(subs), "-o", str(tmp_path / "g.csv")])
    assert result.exit_code == 0
    assert result.output.splitlines() == ["fbdcheck: 1 of 1 submissions graded"]  # -o: no stdout


def test_the_class_summary_shows_the_mean_as_points_a_person_reads(tmp_path):
    from fbdcheck.grading.outputs import summary_markdown
    from fbdcheck.report.html import class_page

    summary = {"graded": 7, "submissions": 7, "mean": round(131.5 / 7, 6), "median": 18.0,
               "max": 21.0, "histogram": [], "kinds": {}, "ungradable": []}  # fmt: skip
    assert "mean 18.79, median 18 of 21." in summary_markdown(summary)  # not 18.785714
    assert "mean 18.79, median 18 of 21." in class_page(summary, [], {})
    nobody = {**summary, "graded": 0, "mean": None, "median": None}
    assert "mean —, median — of 21." in summary_markdown(nobody)  # not "mean None"
    subs = make_class(tmp_path / "subs")
    out = tmp_path / "summary.md"
    assert run("grade", KEY, subs, "--summary", out).exit_code == 0
    line = next(x for x in out.read_text().splitlines() if "submissions graded" in x)
    assert re.search(r"mean \d+(\.\d{1,2})?, median", line), line
