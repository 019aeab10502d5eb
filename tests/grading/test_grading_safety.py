"""fbdcheck grade's outputs are safe by construction (issue 12, the grade findings):
links and special files, the size limit, CSV formulas, HTML in Markdown, file names,
identities."""

import csv
import io
import json
import os
import re
import time
import tracemalloc
from pathlib import Path

import pytest
from click.testing import CliRunner
from markdown_it import MarkdownIt

from fbdcheck.cli import main
from fbdcheck.grading import Grader, Options, Submission, find_submissions, grade, outputs
from fbdcheck.grading.batch import assign_identities
from fbdcheck.grading.submissions import SubmissionRefused, read_submission
from fbdcheck.load import MAX_FILE_BYTES
from fbdcheck.report.markdown import code_span, escape_text, markdown_document
from tests.support import PROBLEMS

KEY = PROBLEMS / "rolling-disk-icr.yaml"
KEY_TEXT = KEY.read_text()
OTHER_KEY = PROBLEMS / "unbalanced-wheel.yaml"  # another assignment's key
SIGN_ERROR = KEY_TEXT.replace("m*g*sin(beta) - F", "m*g*sin(beta) + F")
EXTRA_FORCE = KEY_TEXT.replace(
    "  friction: {body: disk, at: P, vector: [-F, 0]}\n",
    "  friction: {body: disk, at: P, vector: [-F, 0]}\n"
    "  push: {body: disk, at: C, vector: [0, -m*g]}\n",
)


@pytest.fixture(autouse=True)
def in_tmp_path(tmp_path, monkeypatch):
    """Run in tmp_path: a run without -o keeps its store in the working directory."""
    monkeypatch.chdir(tmp_path)


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)


def folders(root: Path, texts: dict[str, str]) -> Path:
    """A Gradescope-style export: one folder per student, each with hw3.yaml."""
    for student, text in texts.items():
        (root / student).mkdir(parents=True, exist_ok=True)
        (root / student / "hw3.yaml").write_text(text)
    return root


def rows(path: Path) -> dict[str, dict]:
    return {r["student"]: r for r in csv.DictReader(io.StringIO(path.read_text()))}


@pytest.fixture(scope="module")
def grader():
    return Grader.load(KEY, Options(jobs=1))


def rendered(markdown: str) -> str:
    """What a CommonMark renderer that passes raw HTML through makes of it."""
    return MarkdownIt("commonmark").render(markdown)


# 1. links and special files


def test_a_link_to_another_assignments_key_is_ungradable_and_never_read(tmp_path):
    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT, "mallory": ""})
    (subs / "mallory" / "hw3.yaml").unlink()
    (subs / "mallory" / "hw3.yaml").symlink_to(OTHER_KEY)
    out, fb = tmp_path / "grades.csv", tmp_path / "fb"
    assert run("grade", KEY, subs, "-o", out, "--feedback", fb).exit_code == 0
    grades = rows(out)
    assert grades["alice"]["status"] == "graded" and grades["alice"]["score"] == "14"
    assert grades["mallory"]["status"] == "ungradable"
    assert "symbolic link leading outside" in grades["mallory"]["reason"]
    feedback = (fb / "mallory.md").read_text()
    assert "not followed" in feedback
    assert "Unbalanced wheel" not in feedback and "wheel" not in feedback


def test_a_link_to_proc_is_refused_and_nothing_of_it_reaches_the_outputs(tmp_path):
    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT})
    (subs / "eve").mkdir()
    (subs / "eve" / "hw3.yaml").symlink_to("/proc/self/status")
    out, fb = tmp_path / "grades.jsonl", tmp_path / "fb"
    assert run("grade", KEY, subs, "-o", out, "--format", "jsonl", "--feedback", fb).exit_code == 0
    eve = next(json.loads(line) for line in out.read_text().splitlines() if "eve" in line)
    assert eve["status"] == "ungradable" and eve["result"] is None
    everything = out.read_text() + (fb / "eve.md").read_text()
    assert "VmSize" not in everything and "Pid" not in everything


def test_special_files_are_ungradable_rows_and_do_not_block(tmp_path):
    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT, "pipe": ""})
    (subs / "pipe" / "hw3.yaml").unlink()
    os.mkfifo(subs / "pipe" / "hw3.yaml")  # no writer: reading it would block for ever
    started = time.monotonic()
    out = tmp_path / "grades.csv"
    assert run("grade", KEY, subs, "-o", out).exit_code == 0
    assert time.monotonic() - started < 30
    grades = rows(out)
    assert grades["pipe"]["status"] == "ungradable" and "named pipe" in grades["pipe"]["reason"]
    assert grades["alice"]["status"] == "graded"
    given = find_submissions([str(subs / "pipe" / "hw3.yaml")])  # named on the command line
    assert [s.refused for s in given] == ["the file is a named pipe (FIFO), not a regular file"]
    system = find_submissions(["/proc/self/status"])
    assert system[0].refused.startswith("the file is a system file (/proc)")


def test_a_link_within_a_students_own_folder_is_followed_and_one_to_another_is_not(tmp_path):
    """A new instructor's trial: mallory/hw3.yaml -> ../alice/hw3.yaml was graded as
    mallory's, 13 of 13 for alice's work; so was bob.yaml -> alice.yaml in a flat class."""
    subs = tmp_path / "subs"
    (subs / "alice" / "drafts").mkdir(parents=True)
    (subs / "alice" / "drafts" / "final.yaml").write_text(KEY_TEXT)
    (subs / "alice" / "hw3.yaml").symlink_to("drafts/final.yaml")  # her own: followed
    (subs / "mallory").mkdir()
    (subs / "mallory" / "hw3.yaml").symlink_to("../alice/drafts/final.yaml")
    found = {s.student: s.refused for s in find_submissions([str(subs)])}
    assert found["alice"] == ""
    assert found["mallory"] == "the file is a symbolic link to another submission's file; " + (
        "it is not followed"
    )
    flat = tmp_path / "flat"
    flat.mkdir()
    (flat / "alice.yaml").write_text(KEY_TEXT)
    (flat / "bob.yaml").symlink_to("alice.yaml")
    found = {s.student: s.refused for s in find_submissions([str(flat)])}
    assert found["alice"] == "" and "another submission's file" in found["bob"]


def test_links_inside_the_folder_are_followed_and_outside_ones_are_not(tmp_path):
    subs = tmp_path / "subs"
    subs.mkdir()
    (subs / ".alice-final").write_text(KEY_TEXT)  # no problem file: no one's submission
    (subs / "alice.yaml").symlink_to(".alice-final")  # inside, and no one else's: followed
    outside = tmp_path / "elsewhere"
    (outside / "carol").mkdir(parents=True)
    (outside / "carol" / "hw3.yaml").write_text(KEY_TEXT)
    (subs / "carol").symlink_to(outside / "carol")  # a folder leading outside
    (subs / "dave.yaml").symlink_to(outside / "missing.yaml")  # leads nowhere
    found = {s.student: s.refused for s in find_submissions([str(subs)])}
    assert found["alice"] == ""
    assert "folder is a symbolic link leading outside" in found["carol"]
    assert found["dave"]  # not silently dropped
    grader = Grader.load(KEY, Options(jobs=1))
    records = {r["student"]: r for r in grade(grader, find_submissions([str(subs)]))}
    assert records["alice"]["status"] == "graded"
    assert records["alice"]["score"] == records["alice"]["max"]
    assert records["carol"]["status"] == records["dave"]["status"] == "ungradable"


def test_files_and_globs_keep_links_inside_the_folder_they_name(tmp_path):
    subs, outside = tmp_path / "subs", tmp_path / "outside"
    (subs / "alice").mkdir(parents=True)
    (subs / "alice" / "hw3.yaml").write_text(KEY_TEXT)
    (outside / "eve").mkdir(parents=True)
    (outside / "eve" / "hw3.yaml").write_text(OTHER_KEY.read_text())
    (subs / "eve").symlink_to(outside / "eve")
    globbed = find_submissions([str(subs / "*" / "hw3.yaml")])
    assert [bool(s.refused) for s in globbed] == [False, True]  # alice's; eve's behind a link
    (subs / "mallory.yaml").symlink_to(OTHER_KEY)
    (given,) = find_submissions([str(subs / "mallory.yaml")])
    assert "leading outside" in given.refused


def test_a_link_to_the_key_is_refused_not_silently_left_out(tmp_path):
    subs = tmp_path / "subs"
    subs.mkdir()
    key = subs / "key.yaml"
    key.write_text(KEY_TEXT)
    (subs / "mallory.yaml").symlink_to("key.yaml")
    found = find_submissions([str(subs)], exclude={key.resolve()})
    assert [(s.student, s.refused) for s in found] == [
        ("mallory", "the file is a symbolic link to the key")
    ]


def test_a_cluster_run_refuses_the_same_files(tmp_path):
    from dask.distributed import LocalCluster

    from fbdcheck.grading.cluster import grade_on_cluster

    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT, "mallory": ""})
    (subs / "mallory" / "hw3.yaml").unlink()
    (subs / "mallory" / "hw3.yaml").symlink_to(OTHER_KEY)
    grader = Grader.load(KEY, Options(jobs=1))
    submissions = find_submissions([str(subs)])
    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=":0") as cluster:
        remote = grade_on_cluster(cluster.scheduler_address, grader, submissions)
    assert json.dumps(remote, sort_keys=True) == json.dumps(
        grade(grader, submissions), sort_keys=True
    )
    assert [r["status"] for r in remote] == ["graded", "ungradable"]


# 2. the size limit


def test_a_huge_file_is_refused_without_being_read(tmp_path, grader):
    subs = tmp_path / "subs"
    subs.mkdir()
    with open(subs / "huge.yaml", "wb") as f:
        f.truncate(64 * 1024 * 1024)  # sparse: no disk, but 64 MB if read whole
    tracemalloc.start()
    try:
        (record,) = grade(grader, find_submissions([str(subs)]))
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 4 * MAX_FILE_BYTES
    assert record["status"] == "ungradable"
    assert record["reason"] == f"the file is {64 * 1024 * 1024} bytes; the limit is 1000000 bytes"


def test_read_submission_reads_up_to_the_limit(tmp_path):
    small = tmp_path / "small.yaml"
    small.write_bytes(b"x" * 5)
    assert read_submission(small, limit=5) == b"xxxxx"  # at the limit: read
    small.write_bytes(b"x" * 6)
    with pytest.raises(SubmissionRefused, match="6 bytes; the limit is 5 bytes"):
        read_submission(small, limit=5)
    with pytest.raises(SubmissionRefused, match="cannot read the file"):
        read_submission(tmp_path / "none.yaml")


# 3. CSV formulas


def test_csv_cells_never_start_a_formula_and_numbers_stay_numbers(tmp_path):
    names = ['=HYPERLINK("http:evil")', "+1", "-5", "@SUM(A1)", "\tcmd", "o'brien"]
    subs = folders(tmp_path / "subs", {n: KEY_TEXT for n in names[:-1]})
    folders(subs, {"o'brien": EXTRA_FORCE})
    out = tmp_path / "grades.csv"
    assert run("grade", KEY, subs, "-o", out).exit_code == 0
    grades = rows(out)
    assert sorted(grades) == sorted(["'" + n for n in names[:-1]] + ["o'brien"])
    for row in grades.values():
        assert not row["student"].startswith(("=", "+", "-", "@", "\t", "\r"))
        assert float(row["score"]) >= 0 and row["max"] == "14"
    assert grades["o'brien"]["extra forces"] == "-1"  # a negative number, not neutralised
    assert grades["'-5"]["score"] == "14"


def test_the_cell_rule():
    assert outputs.cell("=1+1") == "'=1+1"
    assert outputs.cell(" =1+1") == "' =1+1"
    assert outputs.cell("\r=1") == "'\r=1"
    assert outputs.cell("o'brien") == "o'brien"
    assert outputs.cell("") == ""
    assert outputs.cell("line 3, column 1: -F") == "line 3, column 1: -F"


# 4. HTML and Markdown


HOSTILE_TITLE = "<script>alert(1)</script> [click](javascript:alert(2)) ![x](http://t/x.png)"


def test_student_text_in_markdown_renders_as_text(tmp_path):
    subs = folders(
        tmp_path / "subs",
        {
            "<img src=x onerror=alert(1)>": KEY_TEXT.replace(
                "title: Uniform", f"title: '{HOSTILE_TITLE}' # Uniform", 1
            ),
            "a|b": "bodies: [\n",  # a name with a table separator, ungradable
        },
    )
    fb, summary = tmp_path / "fb", tmp_path / "summary.md"
    assert run("grade", KEY, subs, "--feedback", fb, "--summary", summary).exit_code == 0
    files = [*fb.iterdir(), summary]
    assert len(files) == 3
    for path in files:
        html = rendered(path.read_text())
        assert not re.search(r"<(script|img|a)\b", html), (path.name, html)
    feedback = next(p for p in fb.iterdir() if p.name.startswith("img")).read_text()
    assert rendered(feedback).startswith("<p><strong>&lt;img src=x onerror=alert(1)&gt;</strong>")
    assert "&lt;script&gt;" in rendered(feedback)


def test_markdown_escaping_keeps_plain_text_and_code_spans_exact():
    assert escape_text("friction has the wrong sign in ΣF_x on disk") == (
        "friction has the wrong sign in ΣF_x on disk"
    )
    assert escape_text("o'brien") == "o'brien"
    assert escape_text("a\nb") == "a b"
    text = "m*g*sin(beta) _x_ [N](u) <b> | `c`"
    assert (
        rendered(escape_text(text)) == f"<p>{text.replace('<', '&lt;').replace('>', '&gt;')}</p>\n"
    )
    for equation in ["F = m*a", "a ` b", "`x`", "<script>", " x "]:
        html = rendered(code_span(equation))
        expected = equation.replace("<", "&lt;").replace(">", "&gt;")
        assert html == f"<p><code>{expected}</code></p>\n"


def test_a_report_with_student_markup_in_every_field_has_no_html():
    doc = {
        "title": HOSTILE_TITLE,
        "path": "subs/`<b>`.yaml",
        "status": "fail",
        "errors": [{"line": 1, "column": 1, "message": "unknown key '<i>x</i>'"}],
        "dof": None,
        "problems": ["<u>p</u>"],
        "key": {"diagram": [{"message": "weight <s>w</s> is missing"}]},
        "equations": [
            {
                "index": 1,
                "verdict": "wrong",
                "text": "F = `</code><script>`",
                "line": 3,
                "message": "[x](javascript:y)",
                "diagnosis": [{"kind": "reference", "message": "<em>e</em>"}],
            }
        ],
        "undetermined": ["<q>"],
        "answers": [{"verdict": "wrong", "quantity": "<a>", "given": "1\n<p>", "expected": "2"}],
    }
    html = rendered(markdown_document(doc))
    assert not re.search(r"<(script|img|a|b|i|u|s|em|q)\b", html), html
    assert "\n<p>&lt;p&gt;" not in html  # no line of its own from a line break


# 5. file names


def test_names_differing_in_accents_or_script_get_their_own_files(tmp_path):
    names = ["José", "Josè", "张三", "李四", "alice"]
    subs = folders(tmp_path / "subs", {n: KEY_TEXT for n in names})
    folders(subs, {"Josè": SIGN_ERROR})
    fb, pages, res = tmp_path / "fb", tmp_path / "html", tmp_path / "res"
    args = ["grade", KEY, subs, "--feedback", fb, "--html", pages]
    assert run(*args).exit_code == 0
    assert run("grade", KEY, subs, "--format", "gradescope", "-o", res).exit_code == 0
    md = sorted(p.name for p in fb.iterdir())
    assert len(md) == len(names) and "alice.md" in md
    assert all(re.fullmatch(r"(jose|student)-[0-9a-f]{8}\.md", n) for n in md if n != "alice.md")
    heads = {p.read_text().split("\n", 1)[0] for p in fb.iterdir()}
    assert heads == {f"**{n}**: {'13' if n == 'Josè' else '14'} / 14" for n in names}
    index = (pages / "index.html").read_text()
    links = re.findall(r'href="([^"]+)"', index)
    assert sorted(links) == sorted(p.name for p in pages.iterdir() if p.name != "index.html")
    assert len(links) == len(names) and len(list(res.glob("*.json"))) == len(names)
    for link in links:  # each page is the student the index links it from
        student = re.search(rf'href="{re.escape(link)}">([^<]+)</a>', index).group(1)
        assert f"<h1>{student}</h1>" in (pages / link).read_text()


def test_file_names_are_stable_readable_and_never_shared():
    assert outputs.safe_name("alice") == "alice"
    assert outputs.safe_name("José") == outputs.safe_name("José")  # stable across runs
    assert re.fullmatch(r"jose-[0-9a-f]{8}", outputs.safe_name("José"))
    assert outputs.safe_name("José") != outputs.safe_name("Josè")
    assert outputs.safe_name("Bob") != outputs.safe_name("bob") == "bob"  # case-blind disks
    assert outputs.safe_name("index") != "index"  # the class page
    forged = outputs.safe_name("José")  # a student named like another's file
    assert outputs.safe_name(forged) != forged
    assert outputs.safe_name("../../etc/passwd").startswith("etc-passwd-")
    names = ["José", "Josè", forged, "jose", "JOSE", "index", "张三", "", "..", "a/b", "a_b"]
    files = outputs.file_names(names)
    assert len(set(files.values())) == len(names)
    assert all(re.fullmatch(r"[a-z0-9_-]+", f) for f in files.values())


def test_file_names_use_more_of_the_hash_when_the_start_clashes(monkeypatch):
    real = outputs.name_hash
    monkeypatch.setattr(outputs, "name_hash", lambda s: "0" * 16 + real(s)[16:])
    assert outputs.safe_name("José") == outputs.safe_name("Josè")  # the first digits clash
    files = outputs.file_names(["José", "Josè", "alice"])
    assert len(set(files.values())) == 3 and files["alice"] == "alice"
    assert re.fullmatch(r"jose-0{16}[0-9a-f]{16}", files["José"])


# 6. identities


def test_a_student_field_cannot_take_another_students_identity(tmp_path):
    subs = folders(tmp_path / "subs", {"bob": KEY_TEXT, "mallory": "student: bob\n" + SIGN_ERROR})
    out, jsonl, pages = tmp_path / "grades.csv", tmp_path / "g.jsonl", tmp_path / "html"
    assert run("grade", KEY, subs, "-o", out, "--jsonl", jsonl, "--html", pages).exit_code == 0
    grades = rows(out)
    assert sorted(grades) == ["bob", "mallory"]
    assert grades["bob"]["score"] == "14" and grades["bob"]["note"] == ""
    assert grades["mallory"]["score"] == "13"
    assert "student: 'bob' is not used" in grades["mallory"]["note"]
    ids = [json.loads(line)["student"] for line in jsonl.read_text().splitlines()]
    assert ids == ["bob", "mallory"]
    assert "<h1>mallory</h1>" in (pages / "mallory.html").read_text()
    assert "<h1>bob</h1>" in (pages / "bob.html").read_text()


def test_a_name_claimed_twice_is_given_to_neither(tmp_path, grader):
    subs = folders(tmp_path / "subs", {s: "student: carol\n" + KEY_TEXT for s in ("x", "y")})
    records = grade(grader, find_submissions([str(subs)]))
    assert [r["student"] for r in records] == ["x", "y"]
    assert all("student: 'carol' is not used" in r["note"] for r in records)


def test_a_claim_differing_in_case_spacing_or_invisible_characters_takes_no_ones_name(
    tmp_path, grader
):
    """An instructor's trial: ``SmithJohn``, ``"smithjohn "`` and a claim with a terminal's
    escape codes stood beside the real smithjohn as rows of their own; and the note told the
    claimant a classmate by that name had submitted ("the layout gives it to another
    submission")."""
    claims = {
        "eve": "student: SmithJohn\n",
        "mallory": 'student: "smithjohn "\n',
        "oscar": 'student: "smith\\u202ejohn\\u200b"\n',
        "zed": 'student: "\\x1b[31mred"\n',
        "ann": 'student: "Smith John"\n',
        "bea": 'student: "smith\\u00adjohn"\n',
        "trent": 'student: "Trent\\nLee\\u200b Jr"\n',
    }
    texts = {"smithjohn": KEY_TEXT, **{k: v + KEY_TEXT for k, v in claims.items()}}
    subs = folders(tmp_path / "subs", texts)
    records = grade(grader, find_submissions([str(subs)]))
    by_name = {r["student"]: r for r in records}
    assert sorted(by_name) == [
        "Trent Lee Jr",
        "ann",
        "bea",
        "eve",
        "mallory",
        "oscar",
        "red",
        "smithjohn",
    ]
    notes = [by_name[k]["note"] for k in ("eve", "mallory", "oscar", "ann", "bea")]
    assert all("is not used" in n and "layout or another file" in n for n in notes)
    assert all("\x1b" not in r["student"] and "\u202e" not in r["student"] for r in records)


def test_a_free_name_is_taken_and_says_so(tmp_path, grader):
    subs = folders(tmp_path / "subs", {"answer": "student: erin.s\n" + KEY_TEXT})
    (record,) = grade(grader, find_submissions([str(subs)]))
    assert record["student"] == "erin.s" and "the layout gives 'answer'" in record["note"]


def test_files_a_glob_names_alike_get_one_row_each(tmp_path, grader):
    subs = folders(tmp_path / "subs", {s: KEY_TEXT for s in ("a", "b", "c")})
    (subs / "a" / "hw3.yaml").write_text("student: hw3\n" + KEY_TEXT)  # the shared name: no help
    records = grade(grader, find_submissions([str(subs / "*" / "hw3.yaml")]))
    ids = [r["student"] for r in records]
    assert len(set(ids)) == 3 and all(i.startswith("hw3 (") for i in ids)
    assert all("3 submissions are named 'hw3' or alike" in r["note"] for r in records)


def test_folders_whose_names_read_alike_get_one_row_each_told_apart(tmp_path, grader):
    """A new instructor's class: José in two Unicode forms (NFC and NFD folder names) and
    "smith john" beside "smithjohn" were two rows each reading the same, no path to tell
    them apart; names are compared as people read them (docs/grading.md) here too."""
    nfc, nfd = "Jos\u00e9", "Jose\u0301"
    subs = folders(tmp_path / "subs", {n: KEY_TEXT for n in (nfc, nfd, "smith john", "smithjohn")})
    subs = folders(subs, {"ann": KEY_TEXT})
    records = grade(grader, find_submissions([str(subs)]))
    names = [r["student"] for r in records]
    assert len(set(names)) == 5 and "ann" in names
    alike = [r for r in records if r["student"] != "ann"]
    assert all(" (" in r["student"] and "or alike" in r["note"] for r in alike), names


def test_assign_identities_keeps_ids_unique_even_against_crafted_claims():
    subs = [Submission("hw3", "a/hw3.yaml"), Submission("hw3", "b/hw3.yaml")]
    subs += [Submission("z", "z.yaml"), Submission("hw3", "a/hw3.yaml")]  # a path given twice
    records = [{"student": s.student, "path": s.path, "note": ""} for s in subs]
    records[2]["student"] = "hw3 (a/hw3.yaml)"  # z claims the name a would get
    named = assign_identities(records, subs)
    assert len({r["student"] for r in named}) == 4
    assert "hw3 (a/hw3.yaml)" in {r["student"] for r in named if r["path"] == "z.yaml"}


def test_a_stored_page_gets_the_name_of_the_student_it_is_for(tmp_path):
    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT})
    pages, store = tmp_path / "html", tmp_path / "store.sqlite"
    assert run("grade", KEY, subs, "--html", pages, "--store", store).exit_code == 0
    folders(subs, {"zed": KEY_TEXT})  # the same bytes as alice's: taken from the store
    assert run("grade", KEY, subs, "--html", pages, "--store", store).exit_code == 0
    assert "<h1>zed</h1>" in (pages / "zed.html").read_text()
    assert "alice" not in (pages / "zed.html").read_text()


def test_a_stored_answer_names_the_submission_it_is_for(tmp_path):
    subs = folders(tmp_path / "subs", {"alice": KEY_TEXT})
    fb, out, store = tmp_path / "fb", tmp_path / "g.jsonl", tmp_path / "store.sqlite"
    args = ["--feedback", fb, "--format", "jsonl", "-o", out, "--store", store]
    assert run("grade", KEY, subs, *args).exit_code == 0
    folders(subs, {"zed": KEY_TEXT})
    assert run("grade", KEY, subs, *args).exit_code == 0
    assert "alice" not in (fb / "zed.md").read_text()
    zed = json.loads(out.read_text().splitlines()[1])
    assert zed["student"] == "zed" and zed["result"]["path"] == str(subs / "zed" / "hw3.yaml")


def test_a_layout_name_is_kept_as_it_is_without_a_claim(tmp_path, grader):
    """The reviewer's folder ``Smith  John`` (two spaces), no ``student:`` field: it was
    told "the file's student: 'Smith John' is not used"."""
    subs = folders(tmp_path / "subs", {"Smith  John": KEY_TEXT})
    (record,) = grade(grader, find_submissions([str(subs)]))
    assert record["student"] == "Smith  John" and "not used" not in record["note"]
