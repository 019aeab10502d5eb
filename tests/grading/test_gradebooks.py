"""The gradebook registry (issue 13): every format renders graded and ungradable records
into its documented shape, and the formats' usage errors come before any grading."""

import csv
import io
import json
import time

import click
import jsonschema
import pytest
from click.testing import CliRunner

from fbdcheck import cli_grade
from fbdcheck.cli import main
from fbdcheck.cli_grade import run_grade
from fbdcheck.grading import GRADEBOOKS, Grader, Options, find_submissions, grade, outputs
from fbdcheck.grading.gradebooks import Gradebook, UnknownGradebook, formats_help, gradebook

from .test_grading import GRADESCOPE, KEY, PRAIRIELEARN, SUBMISSIONS, make_class


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """The grader and the records of a graded (alice) and an ungradable (dave) submission."""
    subs = make_class(
        tmp_path_factory.mktemp("class") / "subs",
        names={"alice": SUBMISSIONS["alice"], "dave": SUBMISSIONS["dave"]},
    )
    grader = Grader.load(KEY, Options(jobs=1))
    records = {r["student"]: r for r in grade(grader, find_submissions([str(subs)]))}
    assert records["alice"]["status"] == "graded"
    assert records["dave"]["status"] == "ungradable"
    return grader, records


def check_csv(text, grader, records):
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["student", "score", "max", *grader.columns, "status", "reason", "note"]
    table = {row[0]: dict(zip(rows[0], row, strict=True)) for row in rows[1:]}
    assert sorted(table) == ["alice", "dave"]
    assert table["alice"]["score"] == table["alice"]["max"] == "14"
    assert table["alice"]["status"] == "graded"
    assert table["dave"]["status"] == "ungradable" and "line 3, column 1" in table["dave"]["reason"]
    assert table["dave"]["dof"] == ""  # no part for an ungradable submission


def check_jsonl(text, grader, records):
    lines = text.splitlines()
    assert len(lines) == 2 and text.endswith("\n")
    parsed = {r["student"]: r for r in map(json.loads, lines)}
    assert parsed["alice"]["score"] == 14 and parsed["alice"]["parts"]
    assert parsed["alice"]["result"]["status"] == "pass"
    assert parsed["dave"]["status"] == "ungradable" and parsed["dave"]["format_errors"]


def check_gradescope(text, grader, record):
    doc = json.loads(text)
    jsonschema.validate(doc, GRADESCOPE)
    if record["status"] == "graded":
        assert [t["name"] for t in doc["tests"]] == grader.columns
        assert doc["score"] == 14 == sum(t["max_score"] for t in doc["tests"])
        assert all(t["status"] == "passed" for t in doc["tests"])
    else:
        assert doc["score"] == 0 and doc["tests"] == []
        assert "could not be graded" in doc["output"]


def check_prairielearn(text, grader, record):
    doc = json.loads(text)
    jsonschema.validate(doc, PRAIRIELEARN)
    if record["status"] == "graded":
        assert doc["gradable"] is True and 0 <= doc["score"] <= 1 and doc["score"] == 1.0
        assert [t["name"] for t in doc["tests"]] == grader.columns
    else:
        assert doc["gradable"] is False and "score" not in doc
        assert doc["format_errors"] and "line 3, column 1" in doc["format_errors"][0]


def check_canvas(text, grader, records):
    rows = list(csv.reader(io.StringIO(text)))
    assert rows[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "fbdcheck"]
    assert rows[1] == ["Points Possible", "", "", "", "", "14"]
    assert rows[2:] == [["alice", "", "", "", "", "14"], ["dave", "", "", "", "", ""]]


SHAPES = {  # every registered format has its documented shape checked here
    "canvas": check_canvas,
    "csv": check_csv,
    "jsonl": check_jsonl,
    "gradescope": check_gradescope,
    "prairielearn": check_prairielearn,
}


def test_every_registered_format_has_a_shape_test():
    assert set(GRADEBOOKS) == set(SHAPES)
    for name, book in GRADEBOOKS.items():
        assert isinstance(book, Gradebook) and book.name == name
        assert book.help and "\n" not in book.help
        assert f"{name}: {book.help}" in formats_help()


@pytest.mark.parametrize("name", sorted(n for n, b in GRADEBOOKS.items() if not b.per_submission))
def test_a_class_gradebook_renders_every_record(graded, name):
    grader, records = graded
    text = GRADEBOOKS[name].text(
        sorted(records.values(), key=lambda r: r["student"]), grader.columns
    )
    SHAPES[name](text, grader, records)


@pytest.mark.parametrize("name", sorted(n for n, b in GRADEBOOKS.items() if b.per_submission))
@pytest.mark.parametrize("student", ["alice", "dave"])
def test_a_per_submission_gradebook_renders_each_record(graded, name, student):
    grader, records = graded
    book = GRADEBOOKS[name]
    SHAPES[name](book.text([records[student]], grader.columns), grader, records[student])
    names = outputs.file_names(sorted(records))
    documents = dict(book.documents(list(records.values()), grader.columns, names))
    assert sorted(documents) == ["alice.json", "dave.json"]
    assert documents[f"{student}.json"] == book.text([records[student]], grader.columns)


def test_the_lms_formats_write_one_document_per_submission():
    assert {n for n, b in GRADEBOOKS.items() if b.per_submission} == {"gradescope", "prairielearn"}


def test_an_unknown_format_is_refused_by_the_registry():
    with pytest.raises(UnknownGradebook, match="'xml'.*csv, gradescope, jsonl, prairielearn"):
        gradebook("xml")
    assert gradebook("csv") is GRADEBOOKS["csv"]


def grade_options(**given):
    o = dict(
        mode="exact", seed="0", time_limit=5.0, budget=60.0, submission_time_limit=60.0,
        memory_limit=2048, jobs=1, html=None, rubric_path=None, scheduler=None, store=None,
        output=None, fmt="csv", fresh=False, jsonl=None, feedback=None, summary=None,
    )  # fmt: skip
    return {**o, **given}


def test_run_grade_refuses_an_unknown_format_before_reading_the_key(tmp_path):
    with pytest.raises(click.UsageError, match="unknown gradebook format 'xml'"):
        run_grade(str(tmp_path / "no-key.yaml"), [str(tmp_path)], grade_options(fmt="xml"))


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
def test_several_submissions_without_a_folder_exit_2_before_any_grading(tmp_path, monkeypatch, fmt):
    subs = make_class(tmp_path / "subs", names={s: SUBMISSIONS[s] for s in ("alice", "bob")})
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)  # where the store would go without -o

    def no_grading(*args, **kwargs):
        raise AssertionError("graded before the usage error")

    monkeypatch.setattr(cli_grade, "graded", no_grading)
    start = time.monotonic()
    result = CliRunner().invoke(main, ["grade", str(KEY), str(subs), "--format", fmt])
    assert result.exit_code == 2, result.output
    assert f"--format {fmt} with several submissions needs -o FOLDER" in result.output
    assert list(work.iterdir()) == []  # no store, no output: nothing was graded
    assert time.monotonic() - start < 30


def test_one_submission_without_o_goes_to_stdout(tmp_path):
    subs = make_class(tmp_path / "subs", names={"bob": SUBMISSIONS["bob"]})
    store = tmp_path / "store.sqlite"
    args = ["grade", KEY, subs / "bob", "--format", "prairielearn", "--store", store]
    result = CliRunner().invoke(main, [str(a) for a in args])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    jsonschema.validate(doc, PRAIRIELEARN)
    assert doc["gradable"] is True and 0 < doc["score"] < 1
