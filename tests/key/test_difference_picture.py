"""Issue 18: the picture of what differs from the key — the student's diagram with a force
missing from it ghosted at the key's point, an extra one struck through, a reversed one and
one with the wrong components tagged, a misplaced one with an arrow to where it belongs;
drawn in `check --key --format html`, `grade --html` and the graded answer's image, at the
student's feedback level (nothing of the key's is drawn below `full`)."""

from __future__ import annotations

from xml.etree import ElementTree as ET

import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.drawing import draw_svg
from fbdcheck.report.levels import at_level
from tests.support import PROBLEMS, checked_against_key

NS = {"s": "http://www.w3.org/2000/svg"}
KEY = PROBLEMS / "rolling-disk-icr.yaml"
LADDER = PROBLEMS / "ladder-icr.yaml"


def picture(tmp_path, key, replacements, level="full"):
    result = checked_against_key(tmp_path, key, replacements)
    shown = at_level(result, level)
    svg = draw_svg(result.model, differences=shown.key.marks)
    return result, ET.fromstring(svg)


def differences(root) -> dict[str, str]:
    return {
        line.get("data-force"): line.get("data-difference")
        for line in root.iterfind(".//s:line[@class='force']", NS)
        if line.get("data-difference")
    }


def tags(root) -> list[str]:
    return [t.get("data-label") for t in root.iterfind(".//s:text[@class='difference']", NS)]


def test_the_key_itself_has_no_marks(tmp_path):
    _, root = picture(tmp_path, KEY, [])
    assert differences(root) == {} and tags(root) == []
    assert root.find(".//s:path[@class='struck']", NS) is None


def test_a_missing_force_is_ghosted_at_the_keys_point(tmp_path):
    result, root = picture(
        tmp_path, KEY, [("  friction: {body: disk, at: P, vector: [-F, 0]}\n", "")]
    )
    assert "missing_force" in [d.kind for d in result.key.diagram]
    assert differences(root) == {"friction (missing)": "missing"}
    ghost = root.find(".//s:line[@data-difference='missing']", NS)
    contact = root.find(".//s:circle[@data-point='P']", NS)
    assert (float(ghost.get("x1")), float(ghost.get("y1"))) == pytest.approx(
        (float(contact.get("cx")), float(contact.get("cy"))), abs=0.01
    )
    assert ghost.get("data-label") == "F missing" and float(ghost.get("stroke-opacity")) < 1
    assert ghost.get("data-direction").startswith("-1,")  # the key's friction points back


def test_an_extra_force_is_struck_through(tmp_path):
    result, root = picture(
        tmp_path,
        KEY,
        [("  friction:", "  push: {body: disk, at: C, vector: [0, -m*g]}\n  friction:")],
    )
    assert "extra_force" in [d.kind for d in result.key.diagram]
    assert differences(root) == {"push": "extra"}
    assert root.find(".//s:path[@class='struck'][@data-force='push']", NS) is not None
    assert "not in the key" in tags(root)


def test_a_reversed_weight_is_tagged(tmp_path):
    _, root = picture(
        tmp_path, KEY, [("[m*g*sin(beta), -m*g*cos(beta)]", "[-m*g*sin(beta), m*g*cos(beta)]")]
    )
    assert differences(root) == {"weight": "reversed"}
    assert tags(root) == ["reversed"]


def test_a_misplaced_force_has_an_arrow_to_where_it_belongs(tmp_path):
    _, root = picture(
        tmp_path, KEY, [("weight:   {body: disk, at: C", "weight:   {body: disk, at: P")]
    )
    assert differences(root) == {"weight": "misplaced"}
    moved = root.find(".//s:line[@class='moved']", NS)
    centre = root.find(".//s:circle[@data-point='C']", NS)
    assert (float(moved.get("x2")), float(moved.get("y2"))) == pytest.approx(
        (float(centre.get("cx")), float(centre.get("cy"))), abs=0.01
    )
    assert tags(root) == ["belongs at C"]


def test_below_full_feedback_nothing_of_the_keys_is_drawn(tmp_path):
    removed = [("  friction: {body: disk, at: P, vector: [-F, 0]}\n", "")]
    _, hinted = picture(tmp_path, KEY, removed, level="hint")
    assert differences(hinted) == {}  # a ghost would show the key's friction
    flipped = [("[m*g*sin(beta), -m*g*cos(beta)]", "[-m*g*sin(beta), m*g*cos(beta)]")]
    _, own = picture(tmp_path, KEY, flipped, level="hint")
    assert differences(own) == {"weight": "reversed"}  # the student's own arrow, marked
    _, verdict = picture(tmp_path, KEY, flipped, level="verdict")
    assert differences(verdict) == {}


def test_check_key_html_shows_the_difference_picture(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(
        KEY.read_text().replace("  friction: {body: disk, at: P, vector: [-F, 0]}\n", "")
    )
    out = tmp_path / "report.html"
    result = CliRunner().invoke(
        main, ["check", str(path), "--key", str(KEY), "--format", "html", "-o", str(out)]
    )
    assert result.exit_code == 1, result.output
    assert 'data-difference="missing"' in out.read_text()


def test_a_missing_force_at_a_point_the_student_named_otherwise_is_still_drawn(tmp_path):
    """The key's point P is the student's Q: the ghost goes where P is (was a KeyError)."""
    result, root = picture(
        tmp_path,
        KEY,
        [
            ("  P: [x, 0]", "  Q: [x, 0]"),
            ("at: P, vector: [0, N]", "at: Q, vector: [0, N]"),
            ("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""),
        ],
    )
    assert differences(root) == {"friction (missing)": "missing"}
    ghost = root.find(".//s:line[@data-difference='missing']", NS)
    contact = root.find(".//s:circle[@data-point='Q']", NS)
    assert float(ghost.get("x1")) == pytest.approx(float(contact.get("cx")), abs=0.01)


def test_at_hint_level_a_misplaced_force_is_tagged_without_where_it_belongs(tmp_path):
    moved = [("weight:   {body: disk, at: C", "weight:   {body: disk, at: P")]
    _, root = picture(tmp_path, KEY, moved, level="hint")
    assert differences(root) == {"weight": "misplaced"}
    assert tags(root) == ["misplaced"]  # not "belongs at C": the hint text withholds it
    assert root.find(".//s:line[@class='moved']", NS) is None
