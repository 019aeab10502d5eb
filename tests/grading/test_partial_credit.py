"""Credit is per part (issue 14, item 1): a part that cannot be read — an equation, an
answer, a force — earns nothing, with its located message; everything else is graded as
usual. Only a file that cannot be read as a scene at all is ungradable."""

from __future__ import annotations

import json
import re

import pytest
from click.testing import CliRunner

from fbdcheck.check import check_file
from fbdcheck.cli import main
from fbdcheck.derivation import too_large
from fbdcheck.grading import Grader, Options
from fbdcheck.grading.store import storable
from fbdcheck.grading.submissions import Submission
from fbdcheck.load import OutOfTimeError
from fbdcheck.results import FileResult
from tests.support import PROBLEMS, problem_text, sampled

INCLINE = PROBLEMS / "block-rough-incline.yaml"
TYPO = ("m*x'' = m*g*sin(beta) - mu*N", "m*x'' = m g sin(beta) - mu*N")


@pytest.fixture(scope="module")
def incline() -> Grader:
    return Grader.load(INCLINE, Options())


def graded(grader: Grader, tmp_path, text: str, name: str = "alice") -> dict:
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    submission = Submission(name, str(path))
    return grader.record(submission, grader.grade_one(submission))


def test_a_typo_in_one_equation_costs_that_equation_only(incline, tmp_path):
    record = graded(incline, tmp_path, INCLINE.read_text().replace(*TYPO))
    assert record["status"] == "graded"
    assert record["max"] - record["score"] == 2  # the x equation's points, nothing else
    assert record["parts"]["equation block: forces along x"] == 0
    assert record["parts"]["equation block: forces along y"] == 2
    assert record["parts"]["answer x''"] == 2 and record["parts"]["dof"] == 1
    assert record["reason"].startswith("line 16, column 15: missing operator before 'g'")
    assert not record["format_errors"]  # gradable: it costs no attempt either way


def test_a_typo_in_a_force_costs_that_force(incline, tmp_path):
    text = INCLINE.read_text().replace("[-mu*N, 0]", "[-mu N, 0]")
    record = graded(incline, tmp_path, text)
    assert record["status"] == "graded"
    assert record["parts"]["force friction"] == 0
    assert record["parts"]["force weight"] == record["parts"]["force normal"] == 1
    assert record["parts"]["equation block: forces along x"] == 2  # judged by the key
    assert record["reason"].startswith("line 13, column ")


def test_a_diagram_that_does_not_square_away_loses_the_dof_point(incline, tmp_path):
    """Found by trying grade as an instructor: the counts said "squares away" while the
    rank check said N is left free, and the DOF point was given."""
    text = INCLINE.read_text().replace("  normal:   {body: block, vector: [0, N]}\n", "")
    record = graded(incline, tmp_path, text)
    assert record["parts"]["force normal"] == 0 and record["parts"]["dof"] == 0
    assert graded(incline, tmp_path, INCLINE.read_text(), "bob")["parts"]["dof"] == 1


def test_a_force_on_an_undeclared_body_costs_that_force(incline, tmp_path):
    text = INCLINE.read_text().replace("normal:   {body: block", "normal:   {body: blok")
    record = graded(incline, tmp_path, text)
    assert record["status"] == "graded" and record["parts"]["force normal"] == 0
    assert "'blok' is not a declared body" in record["reason"]


def test_an_equation_yaml_reads_as_a_mapping_costs_that_equation(incline, tmp_path):
    text = INCLINE.read_text().replace("- N = m*g*cos(beta)", "- N: m*g*cos(beta)")
    record = graded(incline, tmp_path, text)
    assert record["status"] == "graded"
    assert record["parts"]["equation block: forces along y"] == 0
    assert record["parts"]["equation block: forces along x"] == 2
    assert "must be a single value, not a mapping" in record["reason"]


def test_an_unparsable_answer_costs_that_answer(incline, tmp_path):
    text = INCLINE.read_text().replace("x'': g*(sin(beta)", "x'': g (sin(beta)")
    record = graded(incline, tmp_path, text)
    assert record["status"] == "graded" and record["parts"]["answer x''"] == 0
    assert record["max"] - record["score"] == 2


def test_a_unit_that_cannot_be_read_costs_nothing_but_its_dimension_check(incline, tmp_path):
    record = graded(incline, tmp_path, INCLINE.read_text().replace("g: m/s^2", "g: m/s2"))
    assert record["status"] == "graded" and record["score"] == record["max"]
    assert record["reason"] == (
        "line 4, column 19: unexpected '2' in the unit 'm/s2' (a power is written with ^: s^2)"
    )


def test_a_gravity_that_cannot_be_read_costs_the_weights(tmp_path):
    grader = Grader.load(PROBLEMS / "rod-pinned.yaml", Options())
    text = problem_text("rod-pinned")
    assert "gravity: [0, -g]" in text
    record = graded(grader, tmp_path, text.replace("gravity: [0, -g]", "gravity: [0, -gg]"))
    omitted = graded(grader, tmp_path, text.replace("gravity: [0, -g]\n", ""), "omitted")
    assert record["status"] == "graded" and record["parts"] == omitted["parts"]
    assert "'gg'" in record["reason"]


def test_a_misspelt_section_costs_what_leaving_it_out_costs(incline, tmp_path):
    record = graded(incline, tmp_path, INCLINE.read_text().replace("answers:", "answer:"))
    assert record["status"] == "graded" and record["parts"]["answer x''"] == 0
    assert record["max"] - record["score"] == 2
    assert "unknown key 'answer'" in record["reason"]


DISK = PROBLEMS / "rolling-disk-icr.yaml"


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        ("moments: {disk: ICR}", "moments: {disc: ICR}", "'disc' is not a declared body"),
        ("moments: {disk: ICR}", "moments: {disk: Q}", "moment point 'Q' is not a declared"),
        ("unknowns: [N, F]", "unknowns: [N, F, F]", "'F' is listed twice under unknowns (line"),
    ],
)
def test_a_moments_typo_or_an_unknown_listed_twice_costs_no_more_than_itself(
    tmp_path, old, new, message
):
    """An instructor's trial: each of these scored 0, the whole file ungradable. The
    moment point is no part of the rubric (moments about C are as right), and an unknown
    listed twice is one unknown: full marks, the error in the reason."""
    text = DISK.read_text()
    assert old in text
    record = graded(Grader.load(DISK, Options()), tmp_path, text.replace(old, new))
    assert record["status"] == "graded"
    assert record["score"] == record["max"]
    assert message in record["reason"]
    alone = tmp_path / "alone.yaml"  # checked on its own, the file is still invalid
    alone.write_text(text.replace(old, new))
    result = check_file(alone)
    assert result.status == "invalid" and message in result.errors[0].message


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("title: x\nbodies: [\n", "invalid YAML"),
        ("title: only a title\n", "bodies"),
        (INCLINE.read_text().replace("bodies:\n", "bodys:\n"), "unknown"),
    ],
)
def test_a_file_that_is_not_a_scene_is_ungradable_with_its_located_errors(
    incline, tmp_path, text, message
):
    record = graded(incline, tmp_path, text)
    assert record["status"] == "ungradable" and record["score"] == 0
    assert record["format_errors"] and message in record["reason"]
    assert re.match(r"line \d+, column \d+: ", record["format_errors"][0])


def test_without_a_key_one_bad_force_still_invalidates_the_file(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(INCLINE.read_text().replace("[-mu*N, 0]", "[-mu N, 0]"))
    result = check_file(path)
    # own physics without the force would call the right equations wrong: not judged
    assert result.status == "invalid" and not result.equations
    assert [e.line for e in result.errors] == [13]


def answer_for(grader: Grader, tmp_path, text: str) -> dict:
    path = tmp_path / "bob.yaml"
    path.write_text(text)
    return grader.grade_one(Submission("bob", str(path)))


def test_what_a_file_says_is_stored_and_running_out_of_time_is_not(incline, tmp_path, monkeypatch):
    assert storable(answer_for(incline, tmp_path, "title: x\nbodies: [\n"))
    assert storable(answer_for(incline, tmp_path, INCLINE.read_text().replace(*TYPO)))

    def out_of_time(path, *args, **kwargs):  # what check_file gives when reading runs out
        return FileResult(str(path), status="invalid", errors=too_large(TimeoutError("slow")))

    monkeypatch.setattr("fbdcheck.check.check_file", out_of_time)
    late = answer_for(incline, tmp_path, INCLINE.read_text())
    assert all(isinstance(e, OutOfTimeError) for e in too_large(TimeoutError("slow")))
    assert "ungradable" in late and not storable(late)  # the machine was busy: grade again


@pytest.mark.parametrize("fmt", ["gradescope", "prairielearn"])
def test_the_lms_results_give_the_partial_score(tmp_path, fmt):
    sub = tmp_path / "alice.yaml"
    sub.write_text(INCLINE.read_text().replace(*TYPO))
    out = tmp_path / "results.json"
    result = CliRunner().invoke(
        main, ["grade", str(INCLINE), str(sub), "--format", fmt, "-o", str(out)]
    )
    assert result.exit_code == 0, result.output
    doc = json.loads(out.read_text())
    if fmt == "gradescope":
        assert doc["score"] == 8
    else:
        assert doc["gradable"] is True and doc["score"] == pytest.approx(0.8)
    assert "missing operator before" in json.dumps(doc)


def one_part_broken(text: str) -> list[tuple[int, str, str]]:
    """Each line of a force, equation or answer with ``*`` in it, as (line number, the file
    with that line's first ``*`` made a space — the commonest typo, ``m g`` — and the file
    without that line)."""
    lines, out, section = text.splitlines(keepends=True), [], ""
    for i, line in enumerate(lines):
        if not line.startswith((" ", "-", "#")):
            section = line.split(":")[0]
        code = line.split("#")[0]
        if section in ("forces", "equations", "answers") and re.search(r"\w\*\w", code):
            typo = re.sub(r"(\w)\*(\w)", r"\1 \2", line, count=1)
            before, after = "".join(lines[:i]), "".join(lines[i + 1 :])
            out.append((i + 1, before + typo + after, before + after))
    return out


PROBLEM_NAMES = sorted(p.stem for p in PROBLEMS.glob("*.yaml"))


@pytest.mark.parametrize("name", sampled(PROBLEM_NAMES, 5))
def test_a_part_that_cannot_be_read_costs_what_leaving_it_out_costs(tmp_path, name):
    """The generator that would have found the zeroed submission: every part of a shipped
    key broken alone by a typo is graded exactly as if the student had left it out."""
    grader = Grader.load(PROBLEMS / f"{name}.yaml", Options())
    cases = one_part_broken(problem_text(name))
    assert cases, name
    for line, typo, left_out in cases:
        broken = graded(grader, tmp_path, typo, "typo")
        omitted = graded(grader, tmp_path, left_out, "omitted")
        assert broken["status"] == omitted["status"] == "graded", (name, line)
        assert f"line {line}, column" in broken["reason"], (name, line)
        assert broken["parts"] == omitted["parts"], (name, line)


def test_equations_right_on_the_motion_only_earn_what_they_determine_there(tmp_path):
    """A new user's trial: the textbook's released rod (moments about O, the tangential
    equation, the radial one with θ'² from the energy) graded 5 of 9 against the key's
    general equations, both force equations at 0. On the motion from rest the three
    cover ΣF_x and ΣF_y: full marks. Without the tangential one the force equations are
    not covered; with the energy's factor slipped, the tangential equation (ΣF along the
    turned axis) earns one of the two by rank, the one the slipped equation is not aimed at."""
    from tests.verdicts.test_equations_on_the_trajectory import GENERAL_RADIAL, RADIAL, ROD

    tangential = "  - -Ox*sin(theta) - Oy*cos(theta) + m*g*cos(theta) = m*L/2*theta''\n"
    key = tmp_path / "key.yaml"
    key.write_text(ROD.replace(RADIAL + "\n", ""))
    grader = Grader.load(key, Options())
    textbook = ROD.replace(GENERAL_RADIAL, "")
    forces = ("equation rod: forces along x", "equation rod: forces along y")
    right = graded(grader, tmp_path, textbook)
    assert right["score"] == right["max"] and right["status"] == "graded"
    short = graded(grader, tmp_path, textbook.replace(tangential, ""), "bob")
    assert [short["parts"][f] for f in forces] == [0, 0]
    assert short["parts"]["equation rod: moments about O"] == 2
    slipped = textbook.replace("-3/2*m*g", "-2*m*g")
    assert [graded(grader, tmp_path, slipped, "carol")["parts"][f] for f in forces] == [2, 0]


def test_a_file_whose_budget_runs_out_on_its_equations_keeps_its_diagrams_credit(tmp_path):
    """A new instructor's 200 heavy equations: the budget ran out judging them, before the
    diagram was compared with the key, and the submission was ungradable ("checking the file
    took longer than 55 s") though its four forces were right. The diagram is compared
    first now: the forces earn their points, the equations not judged in time nothing."""
    heavy = "  - m*x'' = m*g*sin(beta) - mu*N + N*(sin(beta) + mu + {k})^64*(x + g/N)^63"
    heavy += "/(1 + x'^2)^64\n"
    text = INCLINE.read_text().split("equations:")[0] + "equations:\n"
    text += "".join(heavy.format(k=k) for k in range(100))
    grader = Grader.load(INCLINE, Options(budget=4))
    record = graded(grader, tmp_path, text)
    assert record["status"] == "graded", record["reason"]
    forces = {k: v for k, v in record["parts"].items() if k.startswith("force ")}
    assert forces and all(v == 1 for v in forces.values()), record["parts"]
    assert record["parts"]["equation block: forces along x"] == 0
