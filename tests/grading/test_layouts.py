"""fbdcheck grade on real LMS layouts (issue 14, items 3 and 4): a submission holding several
files is one submission graded on one file (--file, the key's name, else the newest),
one results.json per submission folder, Gradescope's submission_metadata.yml names the
students (and is never graded, nor trusted when hostile), Canvas's file names give the
Canvas user id, and --format canvas writes what Canvas's gradebook import reads."""

import csv
import io
import json
import os
from pathlib import Path

import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.grading import find_submissions
from fbdcheck.grading.layouts import (
    FileChoice,
    MetadataUntrusted,
    Submitter,
    canvas_name,
    gradescope_submitters,
)
from tests.support import PROBLEMS

KEY = PROBLEMS / "block-rough-incline.yaml"
RIGHT = KEY.read_text()
WRONG = RIGHT.replace("m*g*sin(beta) - mu*N", "m*g*sin(beta) + mu*N")  # a sign error
assert WRONG != RIGHT
FULL, SIGN_ERROR = 10, 9  # the default rubric's points for RIGHT and WRONG

# Gradescope's "Export Submissions": a submission_NNN folder per submission and, at the top,
# submission_metadata.yml (Ruby's YAML: symbol keys with a leading colon), as otter-grader's
# test fixtures and graders reading real exports show it; a group has several submitters
METADATA = """\
---
submission_100017085:
  :submitters:
  - :name: Alice Smith
    :sid: '3031234567'
    :email: alice@example.edu
    section_name: phys-101-001
  :created_at: 2024-09-04 21:03:57.297916000 Z
  :score: 10.0
  :original_filename: hw3.yaml
  :status: processed
  :results:
    score: 10.0
    output: |
      Compiling
      ...
      Done
    tests:
    - name: force weight
      score: 1.0
      max_score: 1.0
  :history: []
submission_100017086:
  :submitters:
  - :name: Bob Jones
    :sid: '3037654321'
    :email: bob@example.edu
  - :name: Carol Diaz
    :sid: '3031112222'
    :email: carol@example.edu
  :created_at: 2024-09-05 08:14:02.120000000 Z
  :score: 9.0
  :history:
  - :created_at: 2024-09-05 07:59:40.000000000 Z
    :score: 4.0
"""
HOSTILE_METADATA = {
    "python-object": METADATA.replace(
        "  :score: 9.0\n", "  :score: !!python/object/apply:os.system ['touch PWNED']\n"
    ),
    "ruby-object": METADATA.replace("  :score: 9.0\n", "  :score: !ruby/object:BigDecimal 9\n"),
    "alias-bomb": "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a]\n"
    "c: &c [*b, *b, *b, *b, *b, *b, *b]\n" + METADATA.replace("---\n", ""),
    "self-reference": "submission_100017085: &loop\n  :submitters: [*loop]\n",
    "invalid-yaml": METADATA + "submission_9: [unclosed\n",
    "not-a-mapping": "- submission_100017085\n- submission_100017086\n",
    "twice": METADATA + "submission_100017085:\n  :submitters:\n  - :name: Mallory\n",
}


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def rows(text: str) -> list[dict]:
    return list(csv.DictReader(io.StringIO(text)))


def write(path: Path, text: str, mtime: float | None = None) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    if mtime is not None:
        os.utime(path, (mtime, mtime))
    return path


def two_files(folder: Path, older: str = "hw3.yaml", newer: str = "hw3-draft.yaml") -> Path:
    """A student's folder with the right answer in ``older`` and a sign error in ``newer``."""
    write(folder / older, RIGHT, mtime=1_700_000_000)
    write(folder / newer, WRONG, mtime=1_700_000_100)
    return folder


# 3. a submission holding several files


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
def test_a_two_file_submission_gives_one_results_json_file(tmp_path, fmt):
    alice = two_files(tmp_path / "submission")  # /autograder/submission, /grade/student
    out = tmp_path / "results" / "results.json"
    assert run("grade", KEY, alice, "--format", fmt, "-o", out, "-j", "1").exit_code == 0
    assert out.is_file()
    assert [p.name for p in out.parent.iterdir() if p.suffix == ".json"] == ["results.json"]
    doc = json.loads(out.read_text())
    graded = doc["score"] if fmt == "gradescope" else doc["score"] * FULL
    assert graded == SIGN_ERROR  # the newest, hw3-draft.yaml
    assert "graded hw3-draft.yaml (the newest); ignored hw3.yaml" in doc["output"]


def test_one_results_json_per_submission_folder_of_a_class(tmp_path):
    subs = tmp_path / "subs"
    two_files(subs / "alice")
    write(subs / "bob" / "hw3.yaml", RIGHT)
    out = tmp_path / "results"
    assert run("grade", KEY, subs, "--format", "gradescope", "-o", out, "-j", "1").exit_code == 0
    docs = {p.name: json.loads(p.read_text()) for p in out.glob("*.json")}
    assert sorted(docs) == ["alice.json", "bob.json"]  # not alice-hw3-….json and alice-hw3-draft
    assert docs["alice.json"]["score"] == SIGN_ERROR and docs["bob.json"]["score"] == FULL
    key = write(subs / "key.yaml", RIGHT)  # the key among them: still a class, not one folder
    found = find_submissions([str(subs)], {key.resolve()}, whole=True)
    assert [s.student for s in found] == ["alice", "bob"]


def test_file_picks_the_file_and_a_missing_one_is_ungradable_saying_what_is_there(tmp_path):
    subs = tmp_path / "subs"
    two_files(subs / "alice")
    write(subs / "bob" / "answer.yaml", RIGHT)
    result = run("grade", KEY, subs, "--file", "hw3.yaml", "-j", "1")
    assert result.exit_code == 0, result.output
    table = {r["student"]: r for r in rows(result.stdout)}
    assert table["alice"]["score"] == str(FULL)  # the older hw3.yaml, as --file says
    assert table["alice"]["note"] == "graded hw3.yaml (--file); ignored hw3-draft.yaml"
    assert table["bob"]["status"] == "ungradable"
    assert table["bob"]["reason"] == (
        "no file named 'hw3.yaml' in the submission (it holds answer.yaml)"
    )


def test_the_rubric_names_the_file_and_file_wins_over_it(tmp_path):
    key = write(tmp_path / "key.yaml", KEY.read_text() + "rubric: {file: hw3.yaml}\n")
    subs = tmp_path / "subs"
    two_files(subs / "alice")  # hw3.yaml right, the newer hw3-draft.yaml wrong
    table = {r["student"]: r for r in rows(run("grade", key, subs, "-j", "1").stdout)}
    assert table["alice"]["score"] == str(FULL)
    assert table["alice"]["note"] == "graded hw3.yaml (the rubric's file:); ignored hw3-draft.yaml"
    result = run("grade", key, subs, "-j", "1", "--file", "hw3-draft.yaml")
    assert {r["student"]: r["score"] for r in rows(result.stdout)} == {"alice": str(SIGN_ERROR)}


@pytest.mark.parametrize("bad", ["/etc/passwd", "../other/hw3.yaml", "''", "[a]"])
def test_a_rubric_file_outside_the_folder_is_refused_with_its_location(tmp_path, bad):
    key = write(tmp_path / "key.yaml", KEY.read_text() + f"rubric: {{file: {bad}}}\n")
    write(tmp_path / "subs" / "alice" / "hw3.yaml", RIGHT)
    result = CliRunner().invoke(main, ["grade", str(key), str(tmp_path / "subs")])
    assert result.exit_code == 2 and "key.yaml:" in result.output and "file:" in result.output


def test_the_file_named_as_the_key_is_graded_before_a_newer_one(tmp_path):
    key = write(tmp_path / "key" / "hw3.yaml", RIGHT)
    subs = tmp_path / "subs"
    two_files(subs / "alice")  # hw3.yaml right but older; hw3-draft.yaml newer
    write(subs / "bob" / "hw3.yml", RIGHT, mtime=1_700_000_000)  # .yml is the same name
    write(subs / "bob" / "scratch.yaml", WRONG, mtime=1_700_000_500)
    result = run("grade", key, subs, "-j", "1")
    assert result.exit_code == 0, result.output
    table = {r["student"]: r for r in rows(result.stdout)}
    assert table["alice"]["score"] == table["bob"]["score"] == str(FULL)
    assert table["alice"]["note"] == "graded hw3.yaml (named as the key); ignored hw3-draft.yaml"
    assert table["bob"]["note"] == "graded hw3.yml (named as the key); ignored scratch.yaml"


def test_otherwise_the_newest_is_graded_and_a_tie_goes_to_the_name(tmp_path):
    subs = tmp_path / "subs"
    two_files(subs / "alice", older="b.yaml", newer="a.yaml")
    write(subs / "bob" / "b.yaml", WRONG, mtime=1_700_000_000)
    write(subs / "bob" / "a.yaml", RIGHT, mtime=1_700_000_000)  # the same time: a.yaml
    found = {s.student: s for s in find_submissions([str(subs)], choice=FileChoice())}
    assert sorted(found) == ["alice", "bob"]
    assert Path(found["alice"].path).name == "a.yaml"
    assert found["alice"].note == "graded a.yaml (the newest); ignored b.yaml"
    assert Path(found["bob"].path).name == "a.yaml"


def test_a_flat_folder_is_a_class_for_a_csv_and_one_submission_for_gradescope(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "alice.yaml", RIGHT, mtime=1_700_000_000)
    write(subs / "bob.yaml", WRONG, mtime=1_700_000_100)
    result = run("grade", KEY, subs, "-j", "1")  # a Canvas flat layout: a row per file
    assert sorted(r["student"] for r in rows(result.stdout)) == ["alice", "bob"]
    out = tmp_path / "results.json"  # one folder with a per-submission format: one student's
    assert run("grade", KEY, subs, "--format", "gradescope", "-o", out, "-j", "1").exit_code == 0
    assert out.is_file()
    output = json.loads(out.read_text())["output"]
    assert "graded bob.yaml (the newest); ignored alice.yaml" in output


def test_a_single_file_folder_has_no_note_and_keeps_its_name(tmp_path):
    write(tmp_path / "subs" / "alice" / "hw3.yaml", RIGHT)
    (found,) = find_submissions([str(tmp_path / "subs")])
    assert (found.student, found.note) == ("alice", "")


# 4. Gradescope's export


def gradescope_export(root: Path, metadata: str = METADATA) -> Path:
    write(root / "submission_metadata.yml", metadata)
    write(root / "submission_100017085" / "hw3.yaml", RIGHT)
    write(root / "submission_100017086" / "hw3.yaml", WRONG)
    write(root / "submission_100017087" / "hw3.yaml", RIGHT)  # not in the metadata
    return root


def test_a_gradescope_export_names_the_submitters_and_metadata_is_not_graded(tmp_path):
    export = gradescope_export(tmp_path / "assignment_1234_export")
    out = tmp_path / "grades.jsonl"
    assert run("grade", KEY, export, "--format", "jsonl", "-o", out, "-j", "1").exit_code == 0
    records = {r["student"]: r for r in map(json.loads, out.read_text().splitlines())}
    assert sorted(records) == ["Alice Smith", "Bob Jones, Carol Diaz", "submission_100017087"]
    alice, group = records["Alice Smith"], records["Bob Jones, Carol Diaz"]
    assert (alice["score"], group["score"]) == (FULL, SIGN_ERROR)
    assert (alice["id"], alice["id_kind"]) == ("3031234567", "gradescope")
    assert group["id"] == "3037654321, 3031112222"
    assert [p["email"] for p in group["submitters"]] == ["bob@example.edu", "carol@example.edu"]
    unnamed = records["submission_100017087"]["note"]
    assert "names no submitter for 'submission_100017087'" in unnamed
    assert all("metadata" not in r["path"] for r in records.values())


def test_metadata_files_are_never_graded_wherever_they_are(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "alice" / "hw3.yaml", RIGHT)
    write(subs / "alice" / "submission_metadata.yml", METADATA)  # not a second file of alice's
    write(subs / "submission_metadata.yaml", METADATA)
    (found,) = find_submissions([str(subs)])  # the top one is read, and names no one here
    assert (found.student, Path(found.path).name) == ("alice", "hw3.yaml")
    assert found.note.endswith("submission_metadata.yml names no submitter for 'alice'")
    nested = subs / "alice" / "submission_metadata.yml"
    assert find_submissions([str(subs / "*.yaml"), str(nested)]) == []


@pytest.mark.parametrize("name", sorted(HOSTILE_METADATA))
def test_hostile_metadata_is_not_trusted_and_falls_back_to_folder_names(tmp_path, name):
    export = gradescope_export(tmp_path / "export", HOSTILE_METADATA[name])
    found = find_submissions([str(export)])
    assert [s.student for s in found] == [f"submission_1000170{n}" for n in (85, 86, 87)]
    untrusted = "named by its folder: submission_metadata.yml is not used: "
    assert all(untrusted in s.note for s in found)
    assert not any(s.submitters for s in found)
    assert not (tmp_path / "export" / "PWNED").exists() and not Path("PWNED").exists()


def test_unreadable_metadata_is_not_trusted_either(tmp_path):
    export = gradescope_export(tmp_path / "export")
    (export / "submission_metadata.yml").write_bytes(b"\xff\xfe" + bytes(range(256)))
    (binary,) = {s.note for s in find_submissions([str(export)])}
    assert binary.endswith("submission_metadata.yml is not used: it is not UTF-8 text")
    (export / "submission_metadata.yml").unlink()
    (tmp_path / "elsewhere.yml").write_text(METADATA)
    (export / "submission_metadata.yml").symlink_to(tmp_path / "elsewhere.yml")
    (outside,) = {s.note for s in find_submissions([str(export)])}
    assert "symbolic link leading outside" in outside
    (export / "submission_metadata.yml").unlink()
    with open(export / "submission_metadata.yml", "wb") as f:
        f.truncate(64 * 1024 * 1024)  # sparse: refused from its size, unread
    (huge,) = {s.note for s in find_submissions([str(export)])}
    assert "the file is 67108864 bytes; the limit is 16000000 bytes" in huge


def test_the_metadata_reader_keeps_only_the_submitters(tmp_path):
    parsed = gradescope_submitters(METADATA.encode())
    assert parsed["submission_100017085"] == (
        Submitter("Alice Smith", "3031234567", "alice@example.edu"),
    )
    assert [p.name for p in parsed["submission_100017086"]] == ["Bob Jones", "Carol Diaz"]
    # Psych may end a document with "..." and go on without "---"; a scalar alias is fine
    odd = "a: &n Dee\n...\nsubmission_1:\n  :submitters:\n  - :name: *n\n    :sid: ~\n"
    assert gradescope_submitters(odd.encode())["submission_1"] == (Submitter("Dee"),)
    long = "s:\n  :submitters:\n  - :name: " + "x" * 5000 + "\n"
    assert len(gradescope_submitters(long.encode())["s"][0].name) == 200
    with pytest.raises(MetadataUntrusted, match="alias of a mapping or a list"):
        gradescope_submitters(HOSTILE_METADATA["alias-bomb"].encode())


def test_a_student_field_cannot_take_a_name_the_metadata_gives_another(tmp_path):
    export = gradescope_export(tmp_path / "export")
    write(export / "submission_100017087" / "hw3.yaml", "student: Alice Smith\n" + RIGHT)
    out = tmp_path / "g.jsonl"
    assert run("grade", KEY, export, "--format", "jsonl", "-o", out, "-j", "1").exit_code == 0
    records = [json.loads(line) for line in out.read_text().splitlines()]
    named = {r["student"]: r["path"] for r in records}
    assert "submission_100017085" in named["Alice Smith"]  # the metadata's Alice keeps it
    assert "submission_100017087" in named["submission_100017087"]


# 4. Canvas's export


def canvas_export(root: Path) -> Path:
    write(root / "smithjohn_12345_67890_hw3.yaml", RIGHT, mtime=1_700_000_000)
    write(root / "smithjohn_LATE_12345_67999_hw3-draft.yaml", WRONG, mtime=1_700_000_100)
    write(root / "doejane_LATE_23456_78901_hw3.yaml", WRONG)
    write(root / "broken_34567_89012_hw3.yaml", "title: broken\nbodies: [\n")
    return root


def test_canvas_file_names_give_the_canvas_user_and_its_id(tmp_path):
    subs = canvas_export(tmp_path / "submissions")
    out = tmp_path / "g.jsonl"
    args = ("grade", KEY, subs, "--format", "jsonl", "-o", out, "-j", "1", "--file", "hw3.yaml")
    assert run(*args).exit_code == 0
    records = {r["student"]: r for r in map(json.loads, out.read_text().splitlines())}
    assert sorted(records) == ["broken", "doejane", "smithjohn"]  # one row per Canvas user
    assert {s: (r["id"], r["id_kind"]) for s, r in records.items()} == {
        "broken": ("34567", "canvas"),
        "doejane": ("23456", "canvas"),
        "smithjohn": ("12345", "canvas"),
    }
    assert records["smithjohn"]["score"] == FULL  # --file hw3.yaml: not the later draft
    assert "ignored smithjohn_LATE_12345_67999_hw3-draft.yaml" in records["smithjohn"]["note"]
    assert canvas_name("alice.yaml") is None and canvas_name("hw_3.yaml") is None
    result = run("grade", KEY, subs, "-j", "1")  # the CSV gradebook keeps its columns
    header, *lines = csv.reader(io.StringIO(result.stdout))
    assert header[:3] == ["student", "score", "max"] and header[-3:] == ["status", "reason", "note"]
    assert [line[0] for line in lines] == ["broken", "doejane", "smithjohn"]


def test_a_canvas_user_who_uploaded_no_yaml_gets_an_ungradable_row(tmp_path):
    subs = canvas_export(tmp_path / "submissions")
    write(subs / "patelraj_66666_67895_hw3.txt", RIGHT)  # the right text, the wrong suffix
    write(subs / "patelraj_66666_67896_notes.pdf", "not a problem")
    write(subs / "doejane_LATE_23456_78902_notes.txt", "she uploaded a YAML file too")
    write(subs / "README.txt", "an instructor's note, no Canvas name: not a submission")
    out = tmp_path / "g.jsonl"
    assert run("grade", KEY, subs, "--format", "jsonl", "-o", out, "-j", "1").exit_code == 0
    records = {r["student"]: r for r in map(json.loads, out.read_text().splitlines())}
    assert sorted(records) == ["broken", "doejane", "patelraj", "smithjohn"]
    patel = records["patelraj"]
    assert (patel["status"], patel["id"], patel["id_kind"]) == ("ungradable", "66666", "canvas")
    assert "holds no .yaml or .yml file" in patel["reason"]
    assert "patelraj_66666_67895_hw3.txt, patelraj_66666_67896_notes.pdf" in patel["reason"]
    assert records["doejane"]["status"] == "graded"  # her YAML file is graded, the rest aside


def test_two_canvas_users_of_one_login_are_told_apart_by_their_ids(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "smithjohn_12345_1_hw3.yaml", RIGHT)
    write(subs / "smithjohn_99999_2_hw3.yaml", RIGHT)
    result = run("grade", KEY, subs, "-j", "1")
    assert [r["student"] for r in rows(result.stdout)] == [
        "smithjohn (12345)",
        "smithjohn (99999)",
    ]


def test_canvas_format_matches_canvas_gradebook_import(tmp_path):
    subs = canvas_export(tmp_path / "canvas")
    out = tmp_path / "canvas.csv"
    assert run("grade", KEY, subs, "--format", "canvas", "-o", out, "-j", "1").exit_code == 0
    table = list(csv.reader(io.StringIO(out.read_text())))
    title = "Block sliding down a rough incline (kinetic friction)"  # the key's title
    assert table[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", title]
    assert table[1] == ["Points Possible", "", "", "", "", str(FULL)]
    assert table[2:] == [
        ["broken", "34567", "", "", "", ""],  # ungradable: no grade posted, not a 0
        ["doejane", "23456", "", "", "", str(SIGN_ERROR)],
        ["smithjohn", "12345", "", "", "", str(SIGN_ERROR)],  # the newest without --file
    ]


def test_canvas_format_gives_a_group_a_row_per_member_and_escapes_formulas(tmp_path):
    export = gradescope_export(
        tmp_path / "export", METADATA.replace("Carol Diaz", "=HYPERLINK(evil)")
    )
    result = run("grade", KEY, export, "--format", "canvas", "--assignment=-HW3", "-j", "1")
    assert result.exit_code == 0, result.output
    table = list(csv.reader(io.StringIO(result.stdout)))
    assert table[0][-1] == "'-HW3"  # --assignment, as a spreadsheet cannot run it
    assert table[2:] == [
        ["Alice Smith", "", "3031234567", "", "", str(FULL)],
        ["Bob Jones", "", "3037654321", "", "", str(SIGN_ERROR)],
        ["'=HYPERLINK(evil)", "", "3031112222", "", "", str(SIGN_ERROR)],
        ["submission_100017087", "", "", "", "", str(FULL)],
    ]


# found by trying the autograder recipes as an instructor would


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
def test_a_zip_of_folders_is_one_submission_for_one_results_json(tmp_path, fmt):
    submission = tmp_path / "submission"
    write(submission / "drafts" / "hw3.yaml", WRONG, mtime=1_700_000_000)
    write(submission / "myhw" / "hw3.yaml", RIGHT, mtime=1_700_000_100)
    out = tmp_path / "results" / "results.json"
    assert run("grade", KEY, submission, "--format", fmt, "-o", out, "-j", "1").exit_code == 0
    assert out.is_file()  # not a folder of drafts.json and myhw.json
    doc = json.loads(out.read_text())
    assert "graded myhw/hw3.yaml (the newest); ignored drafts/hw3.yaml" in doc["output"]


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
def test_a_submission_without_a_yaml_file_still_gets_its_results(tmp_path, fmt):
    submission = tmp_path / "submission"
    write(submission / "hw3.txt", RIGHT)
    out = tmp_path / "results" / "results.json"
    assert run("grade", KEY, submission, "--format", fmt, "-o", out, "-j", "1").exit_code == 0
    text = out.read_text()
    assert "the submission holds no .yaml or .yml file (it holds hw3.txt)" in text


def test_no_student_is_left_out_of_a_class_silently(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "amy" / "hw3.yaml", RIGHT)
    write(subs / "win" / "HW3.YAML", RIGHT)  # a problem file, whatever its case
    write(subs / "txt" / "hw3.yaml.txt", RIGHT)
    table = {r["student"]: r for r in rows(run("grade", KEY, subs, "-j", "1").stdout)}
    assert sorted(table) == ["amy", "txt", "win"]
    assert table["win"]["score"] == str(FULL)
    assert table["txt"]["status"] == "ungradable"
    assert table["txt"]["reason"] == (
        "the submission holds no .yaml or .yml file (it holds hw3.yaml.txt)"
    )


def test_results_json_for_several_submissions_is_a_usage_error_before_grading(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "amy" / "hw3.yaml", RIGHT)
    write(subs / "bob" / "hw3.yaml", RIGHT)
    out = tmp_path / "results.json"
    result = CliRunner().invoke(
        main,
        [
            "grade",
            str(KEY),
            str(subs / "amy"),
            str(subs / "bob"),
            "--format",
            "gradescope",
            "-o",
            str(out),
        ],
    )
    assert result.exit_code == 2 and "names a file" in result.output
    assert not out.exists() and not list(tmp_path.glob("*.sqlite"))


def test_file_prefers_the_file_at_that_path_over_a_copy_in_a_subfolder(tmp_path):
    subs = tmp_path / "subs"
    write(subs / "cat" / "hw3.yaml", WRONG, mtime=1_700_000_000)
    write(subs / "cat" / "old" / "hw3.yaml", RIGHT, mtime=1_700_000_100)  # newer
    table = {r["student"]: r for r in rows(run("grade", KEY, subs, "--file", "hw3.yaml").stdout)}
    assert table["cat"]["score"] == str(SIGN_ERROR)
    assert table["cat"]["note"] == "graded hw3.yaml (--file); ignored old/hw3.yaml"


def test_a_canvas_users_row_is_one_row_whatever_else_they_uploaded(tmp_path):
    """A review of the no-YAML row: a user refused by --file, one graded from a folder, one
    whose only upload is a link, and a folder that is no Canvas export."""
    subs = canvas_export(tmp_path / "submissions")
    write(subs / "smithjohn_12345_67991_notes.txt", "notes beside the YAML file")
    write(subs / "kimtom_77777_1_hw3" / "hw3.yaml", RIGHT)  # an unzipped upload, a folder
    write(subs / "kimtom_77777_2_readme.txt", "and a note at the top")
    (subs / "leeamy_88888_3_hw3.txt").symlink_to(tmp_path / "elsewhere.txt")
    out = tmp_path / "g.jsonl"
    args = ("grade", KEY, subs, "--format", "jsonl", "-o", out, "-j", "1", "--file", "x.yaml")
    run(*args)
    records = [json.loads(line) for line in out.read_text().splitlines()]
    names = [r["student"] for r in records]
    assert names.count("smithjohn") == 1 and names.count("kimtom_77777_1_hw3") == 1
    assert "kimtom" not in names and "leeamy" in names  # the link's owner is not left out
    smith = next(r for r in records if r["student"] == "smithjohn")
    assert "holds no .yaml" not in smith["reason"]  # refused by --file, not YAML-less
    plain = tmp_path / "plain"
    write(plain / "alice.yaml", RIGHT)
    write(plain / "rubric_2024_10_notes.txt", "an instructor's file, no student's")
    result = run("grade", KEY, plain, "-j", "1")
    assert [r["student"] for r in rows(result.stdout)] == ["alice"]


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
@pytest.mark.parametrize("trailing", ["", "/"])
def test_one_students_folder_with_o_its_results_folder_writes_results_json_there(
    tmp_path, fmt, trailing
):
    """Gradescope's ``-o /autograder/results`` (a folder that always exists): was "cannot
    write …: Is a directory", exit 2, no results at all."""
    submission = tmp_path / "autograder" / "submission"
    write(submission / "hw3.yaml", WRONG)
    results = tmp_path / "autograder" / "results"
    results.mkdir()
    out = str(results) + trailing
    assert run("grade", KEY, submission, "--format", fmt, "-o", out, "-j", "1").exit_code == 0
    doc = json.loads((results / "results.json").read_text())
    graded = doc["score"] if fmt == "gradescope" else doc["score"] * FULL
    assert graded == SIGN_ERROR
    assert [p.name for p in results.glob("*.json")] == ["results.json"]


def test_a_class_of_one_subfolder_is_written_as_results_json(tmp_path):
    """A folder holding only a student's subfolder (a class of one, or a student's zip of one
    folder on Gradescope) with ``-o`` a folder: its one document is results.json (documented),
    so an autograder finds it; a second student makes it STUDENT.json each."""
    subs = tmp_path / "subs"
    write(subs / "alice" / "hw3.yaml", WRONG)
    out = tmp_path / "results"
    out.mkdir()
    assert run("grade", KEY, subs, "--format", "gradescope", "-o", out, "-j", "1").exit_code == 0
    assert [p.name for p in out.glob("*.json")] == ["results.json"]
    assert json.loads((out / "results.json").read_text())["score"] == SIGN_ERROR
    write(subs / "bob" / "hw3.yaml", RIGHT)
    again = tmp_path / "again"
    again.mkdir()
    assert run("grade", KEY, subs, "--format", "gradescope", "-o", again, "-j", "1").exit_code == 0
    assert sorted(p.name for p in again.glob("*.json")) == ["alice.json", "bob.json"]


def test_a_class_with_a_file_at_its_top_is_one_folder_and_the_run_says_so(tmp_path):
    """A new instructor's class holding a copy of the key beside 15 student folders was
    graded as one submission (the documented rule), silently; now stderr says so. A
    student's folder with one subfolder, or a class without a top file, says nothing."""
    subs = tmp_path / "subs"
    for student in ("alice", "bob"):
        write(subs / student / "hw3.yaml", RIGHT)
    out = tmp_path / "results"
    out.mkdir()
    quiet = run("grade", KEY, subs, "--format", "gradescope", "-o", out, "-j", "1")
    assert "warning" not in quiet.stderr
    write(subs / "hw3.yaml", RIGHT)
    loud = run("grade", KEY, subs, "--format", "gradescope", "-o", out, "-j", "1")
    assert f"warning: {subs} holds hw3.yaml itself and 2 subfolders with problem files" in (
        loud.stderr
    )
    assert "move hw3.yaml out of it" in loud.stderr
    one = tmp_path / "one"  # a student's folder with a draft in a subfolder: as it should be
    write(one / "hw3.yaml", RIGHT)
    write(one / "old" / "hw3.yaml", WRONG)
    assert "warning" not in run("grade", KEY, one, "--format", "gradescope", "-o", out).stderr


def test_a_problem_file_saved_under_a_wrong_name_has_its_row_in_a_flat_class(tmp_path):
    """A new instructor's flat class: ``wrong_ext.yaml.txt`` was dropped without a row, while
    a student's folder holding one gets its row. Other files (notes, a README) are no one's;
    a student with the right file beside a misnamed copy is graded on the right one."""
    subs = tmp_path / "subs"
    write(subs / "alice.yaml", RIGHT)
    write(subs / "bob.yaml.txt", RIGHT)
    write(subs / "carol.yaml", RIGHT)
    write(subs / "carol.yml.bak", WRONG)
    write(subs / "notes.txt", "not a submission")
    result = run("grade", KEY, subs, "--format", "csv", "-j", "1")
    found = {r["student"]: r for r in rows(result.stdout)}
    assert sorted(found) == ["alice", "bob", "carol"]
    assert found["bob"]["status"] == "ungradable"
    assert found["bob"]["reason"] == (
        "the file is named 'bob.yaml.txt': a problem file ends in .yaml or .yml"
    )
    assert found["carol"]["status"] == "graded" and found["carol"]["score"] == str(FULL)


def test_a_canvas_download_folder_is_a_class_not_one_students_folder(tmp_path):
    """A Canvas "Download Submissions" folder holds every student's file directly: with a
    per-submission format it was graded as one submission ("1 of 1 submissions graded"),
    the others' files listed as ignored in that one student's results."""
    subs = tmp_path / "subs"
    write(subs / "smithjohn_12345_67890_hw3.yaml", RIGHT)
    write(subs / "doejane_12346_67891_hw3.yaml", WRONG)
    out = tmp_path / "gs" / ""
    result = run("grade", KEY, subs, "--format", "gradescope", "-o", f"{out}/", "-j", "1")
    assert result.exit_code == 0
    docs = {p.name: json.loads(p.read_text()) for p in (tmp_path / "gs").glob("*.json")}
    assert sorted(docs) == ["doejane.json", "smithjohn.json"]
    assert docs["smithjohn.json"]["score"] == FULL and docs["doejane.json"]["score"] == SIGN_ERROR
    assert all("ignored" not in d["output"] for d in docs.values())
    one = tmp_path / "one"  # one Canvas user's two uploads: still one student's folder
    write(one / "smithjohn_12345_67890_hw3.yaml", WRONG, mtime=1_700_000_000)
    write(one / "smithjohn_LATE_12345_67899_hw3.yaml", RIGHT, mtime=1_700_000_100)
    found = find_submissions([str(one)], whole=True)
    assert len(found) == 1


@pytest.mark.parametrize("quoted", [True, False])
def test_a_canvas_users_two_uploads_given_as_files_are_one_row(tmp_path, quoted):
    """``grade KEY subs/*.yaml`` (expanded by the shell or not) gave a Canvas user's first
    upload and late one two rows with one Canvas id: which score Canvas kept was chance."""
    subs = tmp_path / "subs"
    write(subs / "smithjohn_12345_67890_hw3.yaml", WRONG, mtime=1_700_000_000)
    write(subs / "smithjohn_LATE_12345_67899_hw3.yaml", RIGHT, mtime=1_700_000_100)
    write(subs / "doejane_12346_67891_hw3.yaml", WRONG)
    write(subs / "smithjohn_LATE_12345_67900_notes.txt", "later notes", mtime=1_700_000_200)
    files = [str(subs / "*")] if quoted else sorted(str(p) for p in subs.glob("*.yaml"))
    table = {r["student"]: r for r in rows(run("grade", KEY, *files, "-j", "1").stdout)}
    assert sorted(table) == ["doejane", "smithjohn"]
    assert table["smithjohn"]["score"] == str(FULL)  # the late upload, the newest
    assert "ignored smithjohn_12345_67890_hw3.yaml" in table["smithjohn"]["note"]
    canvas = run("grade", KEY, *files, "--format", "canvas", "-j", "1").stdout
    ids = [line.split(",")[1] for line in canvas.splitlines()[2:]]
    assert sorted(ids) == ["12345", "12346"]


def test_a_key_wrong_by_its_own_diagram_is_graded_with_a_warning(tmp_path):
    """An instructor's trial: a key with a wrong equation or answer graded silently (rc 0).
    The students are graded by the key's diagram all the same; the instructor is told,
    again when the key's summary comes from the store."""
    text = RIGHT.replace("m*g*sin(beta) - mu*N", "m*g*sin(beta) + mu*N")
    assert text != RIGHT
    key = write(tmp_path / "key.yaml", text)
    write(tmp_path / "subs" / "alice.yaml", RIGHT)
    store = tmp_path / "store.sqlite"
    for _ in range(2):  # derived, then from the store
        result = CliRunner().invoke(
            main, ["grade", str(key), str(tmp_path / "subs"), "--store", str(store), "-j", "1"]
        )
        assert result.exit_code == 0
        assert "warning: the key's equation 1 (line" in result.stderr
        assert "is wrong by its own diagram: m*x'' = m*g*sin(beta) + mu*N" in result.stderr
        assert {r["student"]: r["score"] for r in rows(result.stdout)} == {"alice": str(FULL)}
    clean = CliRunner().invoke(main, ["grade", str(KEY), str(tmp_path / "subs"), "-j", "1"])
    assert "warning" not in clean.stderr


def test_a_moodle_download_names_each_student_and_no_file_renames_them(tmp_path):
    """Moodle's "Download all submissions": a folder per student, ``Full
    Name_participant_assignsubmission_file_``. Its names kept the suffix; and a file's
    ``student: Anna Schmidt_101`` took Karl Weber's row away from his name."""
    subs = tmp_path / "subs"
    write(subs / "Anna Schmidt_101_assignsubmission_file_" / "hw3.yaml", RIGHT)
    claimed = "student: Anna Schmidt_101\n" + WRONG
    write(subs / "Karl Weber_111_assignsubmission_file_" / "hw3.yaml", claimed)
    table = {r["student"]: r for r in rows(run("grade", KEY, subs, "-j", "1").stdout)}
    assert sorted(table) == ["Anna Schmidt", "Karl Weber"]
    assert "Moodle participant 101" in table["Anna Schmidt"]["note"]
    karl = table["Karl Weber"]
    assert karl["score"] == str(SIGN_ERROR)
    assert "student: 'Anna Schmidt_101' is not used (the LMS names it 'Karl Weber')" in karl["note"]
    canvas = tmp_path / "canvas"  # a Canvas file name is the LMS's word too
    write(canvas / "smithjohn_12345_67890_hw3.yaml", "student: someone\n" + RIGHT)
    write(canvas / "doejane_12346_67891_hw3.yaml", RIGHT)
    table = {r["student"]: r for r in rows(run("grade", KEY, canvas, "-j", "1").stdout)}
    assert sorted(table) == ["doejane", "smithjohn"]


def test_file_and_the_keys_name_match_in_any_case_and_either_suffix(tmp_path):
    """``--file hw3.yaml`` missed ``HW3.YML`` (ungradable, "no file named"), and a file
    named as the key in capitals lost to a newer draft."""
    subs = tmp_path / "subs"
    write(subs / "amy" / "nested" / "HW3.YML", RIGHT, mtime=1_700_000_000)
    write(subs / "amy" / "notes.yaml", WRONG, mtime=1_700_000_100)
    table = {r["student"]: r for r in rows(run("grade", KEY, subs, "--file", "hw3.yaml").stdout)}
    assert table["amy"]["score"] == str(FULL)
    assert "graded nested/HW3.YML" in table["amy"]["note"]
    key_named = tmp_path / "k"
    write(key_named / "bo" / KEY.name.upper(), RIGHT, mtime=1_700_000_000)
    write(key_named / "bo" / "draft.yaml", WRONG, mtime=1_700_000_100)
    table = {r["student"]: r for r in rows(run("grade", KEY, key_named, "-j", "1").stdout)}
    assert table["bo"]["score"] == str(FULL)
    assert "(named as the key)" in table["bo"]["note"]


def test_a_downloads_copy_number_is_the_same_file_name(tmp_path):
    """A new instructor's Canvas export: ``kimbo_77777_70030_HW3 (1).yaml`` (a browser's
    second download of HW3.yaml) was ungradable, "no file named 'hw3.yaml'". A copy number
    is no other name; a different name still is (``hw3b.yaml`` stays ungradable)."""
    subs = tmp_path / "subs"
    write(subs / "kimbo_77777_70030_HW3 (1).yaml", RIGHT)
    write(subs / "smithjohn_12345_67890_hw3b.yaml", RIGHT)
    table = {r["student"]: r for r in rows(run("grade", KEY, subs, "--file", "hw3.yaml").stdout)}
    assert table["kimbo"]["status"] == "graded" and table["kimbo"]["score"] == str(FULL)
    assert table["smithjohn"]["status"] == "ungradable"
    assert "no file named 'hw3.yaml'" in table["smithjohn"]["reason"]


def test_an_exact_name_wins_over_a_copy_number(tmp_path):
    """Found by review: with the key named ``lab (2).yaml``, a student's newer wrong ``lab
    (1).yaml`` was graded in place of their right ``lab (2).yaml`` — a copy number folds only
    where no name matches without it."""
    key = write(tmp_path / "lab (2).yaml", RIGHT)
    subs = tmp_path / "subs"
    write(subs / "alice" / "lab (2).yaml", RIGHT, mtime=1_700_000_000)
    write(subs / "alice" / "lab (1).yaml", WRONG, mtime=1_700_000_100)
    table = {r["student"]: r for r in rows(run("grade", key, subs, "-j", "1").stdout)}
    assert table["alice"]["score"] == str(FULL)
    assert "graded lab (2).yaml (named as the key)" in table["alice"]["note"]
    given = run("grade", KEY, subs, "--file", "lab (2).yaml", "-j", "1").stdout
    assert {r["student"]: r["score"] for r in rows(given)} == {"alice": str(FULL)}


def test_a_misnamed_copy_beside_a_students_file_in_another_case_adds_no_row(tmp_path):
    """Found by review: ``Alice.yaml`` beside a stray ``alice.yaml.txt`` gave an extra
    ungradable ``alice`` row, and renamed the real one ``Alice (…)``."""
    subs = tmp_path / "subs"
    write(subs / "Alice.yaml", RIGHT)
    write(subs / "alice.yaml.txt", WRONG)
    found = [r["student"] for r in rows(run("grade", KEY, subs, "-j", "1").stdout)]
    assert found == ["Alice"]
