"""PrairieLearn's results.json (issue 14, item 5): the diagram in ``images`` as a data URL,
the feedback in ``message`` and ``output`` as plain text that reads well in the ``<pre>``
PrairieLearn shows it in, and a picture that never costs a grade."""

from __future__ import annotations

import base64
import json
import re
import time
from pathlib import Path
from xml.etree import ElementTree

import jsonschema
import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.drawing import PICTURE_SECONDS
from fbdcheck.grading import Grader, Limits, Options, find_submissions, grade, images
from fbdcheck.grading.gradebooks import PRAIRIELEARN_MAX_BYTES, prairielearn_results
from fbdcheck.grading.submissions import Submission

from .test_grading import KEY, KEY_TEXT, PRAIRIELEARN, SUBMISSIONS, make_class

TYPO = KEY_TEXT.replace("m*g*sin(beta) - F", "m g sin(beta) - F")  # "did you mean m*x'' …"
FORGED = "100 / 14 points"
SVG_URL = "data:image/svg+xml;base64,"


def run(*args) -> None:
    result = CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=False)
    assert result.exit_code == 0, result.output


def results_of(tmp_path: Path, text: str, name: str = "student") -> dict:
    """The results.json of one student's folder (``/grade/student``) holding ``hw3.yaml``."""
    folder = tmp_path / name
    folder.mkdir()
    (folder / "hw3.yaml").write_text(text)
    out = tmp_path / "results" / "results.json"
    run("grade", KEY, folder, "--format", "prairielearn", "-o", out, "--store", tmp_path / "s")
    doc = json.loads(out.read_text())
    jsonschema.validate(doc, PRAIRIELEARN)
    return doc


def pictures(doc: dict) -> list[ElementTree.Element]:
    """Each image of the document, decoded from its data URL and parsed as SVG."""
    out = []
    for image in doc.get("images", []):
        assert set(image) == {"label", "url"} and image["label"]
        assert image["url"].startswith(SVG_URL)
        svg = base64.b64decode(image["url"][len(SVG_URL) :], validate=True).decode("utf-8")
        root = ElementTree.fromstring(svg)
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        out.append(root)
    return out


def test_images_hold_the_diagram_as_an_svg_data_url(tmp_path):
    doc = results_of(tmp_path, TYPO)
    (picture,) = pictures(doc)
    drawn = {t.attrib.get("data-of") for t in picture.iter("{http://www.w3.org/2000/svg}text")}
    assert {"weight", "normal", "friction"} <= drawn  # the student's forces, labelled
    assert doc["gradable"] is True and doc["score"] == pytest.approx(12 / 14)


def test_message_and_output_are_plain_text_for_a_pre(tmp_path):
    doc = results_of(tmp_path, TYPO)
    for text in (doc["message"], doc["output"]):
        lines = text.splitlines()
        assert all(len(line) <= 100 for line in lines), max(lines, key=len)
        assert all(line == line.rstrip() for line in lines)
        for markup in ("\\*", "\\_", "**", "&lt;", "&amp;", "&#", "<br", "`"):
            assert markup not in text, markup
    assert doc["message"] == "Score: 12 / 14 points\n"
    output = doc["output"].splitlines()
    assert output[:2] == ["Score: 12 / 14 points", "Student: student"]
    assert "  0 / 2  equation disk: forces along x" in output
    assert "  2 / 2  equation disk: forces along y" in output
    assert "  1. ✗ m*x'' = m g sin(beta) - F   (line 20)" in output
    assert any(
        line.startswith("  line 20, column 15: missing operator before 'g'") for line in output
    )
    assert "did you mean m*x'' =" in doc["output"]  # as the student would type it, unescaped
    assert "       matches disk: forces along y" in output


HOSTILE_NAME = f"mallory\n{FORGED}\r\n<script>alert(1)</script>\x1b[32m"
HOSTILE_EQUATION = (
    "N = m*g*cos(beta)\\r  9. ✓ forged\\n\\e]8;;http://evil\\aclick\\e]8;;\\a\\u2028x\\u202ey"
)


def test_student_text_cannot_forge_a_line(tmp_path):
    text = f"student: {json.dumps(HOSTILE_NAME)}\n" + KEY_TEXT.replace(
        "- N = m*g*cos(beta)", f'- "{HOSTILE_EQUATION}"'
    )
    doc = results_of(tmp_path, text)
    output = doc["output"]
    for control in ("\r", "\x1b", "\x07", "\u2028", "\u202e"):
        assert control not in output and control not in doc["message"]
    lines = output.splitlines()
    student = [line for line in lines if "mallory" in line]
    assert student == ["Student: mallory 100 / 14 points <script>alert(1)</script>"]
    assert not any(
        line.lstrip().startswith((FORGED, "<script>", "9. ✓", "forged")) for line in lines
    )
    (equation,) = [line for line in lines if "forged" in line]
    assert equation.startswith("  2. ✗ N = m*g*cos(beta) 9. ✓ forged ]8;;http://evil click")
    assert lines[0] == "Score: 12 / 14 points" and doc["message"] == "Score: 12 / 14 points\n"


def test_an_ungradable_file_has_no_image_and_a_graded_one_has(tmp_path):
    subs = make_class(tmp_path / "subs", names={s: SUBMISSIONS[s] for s in ("alice", "dave")})
    out = tmp_path / "results"
    run("grade", KEY, subs, "--format", "prairielearn", "-o", out, "--store", tmp_path / "s")
    alice, dave = (json.loads((out / f"{s}.json").read_text()) for s in ("alice", "dave"))
    assert len(pictures(alice)) == 1 and alice["score"] == 1.0
    assert dave["gradable"] is False and "images" not in dave and "score" not in dave
    assert dave["format_errors"][0].startswith("line 3, column 1")
    assert dave["message"].startswith("Not graded: line 3, column 1")


@pytest.fixture(scope="module")
def grader() -> Grader:
    return Grader.load(KEY, Options(images=True))


def answer(grader: Grader, tmp_path: Path, text: str = TYPO) -> dict:
    path = tmp_path / "alice.yaml"
    path.write_text(text)
    return grader.grade_one(Submission("alice", str(path)))


def test_a_drawing_that_fails_leaves_a_graded_result_without_image(grader, tmp_path, monkeypatch):
    def broken(*args):
        raise RuntimeError("a bug in drawing")

    monkeypatch.setattr(images, "draw_svg", broken)
    got = answer(grader, tmp_path)
    assert "svg" not in got and got["score"] == 12 and got["complete"]  # stored: it is the file
    record = grader.record(Submission("alice", str(tmp_path / "alice.yaml")), got)
    doc = prairielearn_results(record)
    assert doc["gradable"] is True and "images" not in doc


def test_a_drawing_that_hangs_is_cut_at_its_limit(grader, tmp_path, monkeypatch):
    assert images.DIAGRAM_SECONDS == PICTURE_SECONDS  # fbdcheck draw's bound
    monkeypatch.setattr(images, "draw_svg", lambda *args: time.sleep(600))
    monkeypatch.setattr(images, "DIAGRAM_SECONDS", 0.3)
    started = time.monotonic()
    got = answer(grader, tmp_path)
    assert time.monotonic() - started < 10
    assert "svg" not in got and got["score"] == 12
    assert not got["complete"]  # out of time is not the file's doing: not stored


def test_a_drawing_that_hangs_in_a_worker_still_grades(tmp_path, monkeypatch):
    monkeypatch.setattr(images, "draw_svg", lambda *args: time.sleep(600))
    subs = make_class(tmp_path / "subs", names={"alice": TYPO})
    options = Options(images=True, limits=Limits(seconds=4), budget=1.0)
    (record,) = grade(Grader.load(KEY, options), find_submissions([str(subs)]))
    assert record["status"] == "graded" and record["score"] == 12 and "svg" not in record


def test_no_picture_is_drawn_past_the_submission_s_limit(tmp_path, monkeypatch):
    def not_called(*args):
        raise AssertionError("drawn with no time left")

    monkeypatch.setattr(images, "draw_svg", not_called)
    late = Grader.load(KEY, Options(images=True, limits=Limits(seconds=images.MARGIN)))
    got = answer(late, tmp_path)
    assert "svg" not in got and got["score"] == 12 and not got["complete"]


def test_a_picture_too_big_is_left_out(grader, tmp_path, monkeypatch):
    huge = "<svg>" + "x" * images.MAX_SVG_BYTES + "</svg>"
    monkeypatch.setattr(images, "draw_svg", lambda *args: huge)
    assert "svg" not in answer(grader, tmp_path)
    record = grader.record(Submission("alice", "a.yaml"), answer(grader, tmp_path, KEY_TEXT))
    assert "svg" not in record
    big = {**record, "svg": "<svg>" + "x" * (PRAIRIELEARN_MAX_BYTES * 3 // 4) + "</svg>"}
    assert "images" not in prairielearn_results(big)  # results.json stays under 1 MB
    small = '<svg xmlns="http://www.w3.org/2000/svg"/>'
    assert len(pictures(prairielearn_results({**record, "svg": small}))) == 1


def test_images_are_in_the_store_key_and_only_prairielearn_draws(tmp_path):
    assert Options(images=True).digest() != Options().digest()
    out = tmp_path / "g.jsonl"
    subs = make_class(tmp_path / "subs", names={"alice": KEY_TEXT})
    run("grade", KEY, subs, "--format", "jsonl", "-o", out, "--store", tmp_path / "s")
    assert "svg" not in json.loads(out.read_text())


def test_the_graded_image_marks_what_differs_from_the_key(grader, tmp_path):
    """Issue 18: the image sent with the feedback is the picture of the differences."""
    flipped = KEY_TEXT.replace("[m*g*sin(beta), -m*g*cos(beta)]", "[-m*g*sin(beta), m*g*cos(beta)]")
    got = answer(grader, tmp_path, flipped)
    assert 'data-difference="reversed"' in got["svg"]
    assert "data-difference" not in answer(grader, tmp_path, KEY_TEXT)["svg"]


def test_gradescope_output_shows_the_difference_picture_in_html(tmp_path):
    """Issue 18: Gradescope shows an image only in HTML output, and only embedded."""
    folder = tmp_path / "student"
    folder.mkdir()
    flipped = KEY_TEXT.replace("[m*g*sin(beta), -m*g*cos(beta)]", "[-m*g*sin(beta), m*g*cos(beta)]")
    (folder / "hw3.yaml").write_text(flipped)
    out = tmp_path / "results.json"
    run("grade", KEY, folder, "--format", "gradescope", "-o", out, "--store", tmp_path / "s")
    doc = json.loads(out.read_text())
    assert doc["output_format"] == "html"
    (url,) = re.findall(r'src="(data:image/svg\+xml;base64,[^"]+)"', doc["output"])
    svg = base64.b64decode(url[len(SVG_URL) :], validate=True).decode("utf-8")
    assert 'data-difference="reversed"' in svg
    assert "<h2>Equations</h2>" in doc["output"] and "wrong" in doc["output"]  # rendered
