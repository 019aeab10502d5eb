"""Pictures and HTML reports are safe and bounded by construction (issue 12).

1. Every text reaching SVG or HTML goes through one escaping function: hostile titles,
   names and labels give well-formed XML.
2. Every coordinate written is finite: NaN, infinities and extreme values in ``--at``
   and ``draw:`` are either normalised (units never matter) or a clear error naming them.
3. Numeric evaluation is bounded: ``exp(exp(exp(100 + theta)))`` is "too large to draw" at
   once, never an endless ``evalf``; the picture has a time limit of its own.
4. The HTML report escapes every student text and its MathML is well-formed.
"""

from __future__ import annotations

import dataclasses
import math
import re
import time
from html.parser import HTMLParser
from pathlib import Path
from xml.etree import ElementTree as ET

import mpmath
import pytest
from click.testing import CliRunner

from fbdcheck import drawing
from fbdcheck.check import FileResult, check_file
from fbdcheck.cli import main
from fbdcheck.deadline import OutOfTime, limit
from fbdcheck.drawing import DrawError, draw_svg
from fbdcheck.load import Scalar, read_problem_file
from fbdcheck.markup import clean, escape
from fbdcheck.mechanics import build_model
from fbdcheck.report.html import class_page, file_page
from fbdcheck.scene import build_scene
from tests.support import PROBLEMS, problem_text

NS = {"s": "http://www.w3.org/2000/svg"}
HOSTILE = "<script>alert(1)</script></svg></math>&amp;&\"' \x01\x1b[31m\x0b\x7f\x85\ufffe\uffff"
NUMERIC = ("x", "y", "cx", "cy", "r", "x1", "y1", "x2", "y2")


def model_from(text: str, tmp_path: Path, name: str = "problem.yaml"):
    """The scene's model (built, not derived: the picture needs nothing more)."""
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return build_model(build_scene(read_problem_file(path)))


def shipped(name: str, tmp_path: Path, old: str = "", new: str = ""):
    text = problem_text(name)
    assert old in text, old
    return model_from(text.replace(old, new, 1), tmp_path)


def parsed(svg: str) -> ET.Element:
    """The SVG parsed as XML, with every number in it checked finite."""
    root = ET.fromstring(svg)
    for e in root.iter():
        for key in NUMERIC:
            if e.get(key) is not None:
                assert math.isfinite(float(e.get(key))), (e.tag, key, e.get(key))
        for key in ("points", "d"):
            for token in re.findall(r"[A-Za-z]+|[^A-Za-z\s,]+", e.get(key) or ""):
                assert token in "MALz" if token.isalpha() else math.isfinite(float(token)), token
    return root


def points(root: ET.Element) -> dict[str, float]:
    """Every point's pixel position, flat: ``{"Cx": 320.0, "Cy": 240.0, ...}``."""
    return {
        e.get("data-point") + axis: float(e.get(key))
        for e in root.iterfind(".//s:circle[@class='point']", NS)
        for axis, key in (("x", "cx"), ("y", "cy"))
    }


def forbidden(text: str) -> list[str]:
    """Characters XML 1.0 forbids (and HTML calls parse errors) found in ``text``."""
    return [
        c
        for c in text
        if (ord(c) < 32 and c not in "\t\n\r")
        or 0x7F <= ord(c) <= 0x9F
        or 0xD800 <= ord(c) <= 0xDFFF
        or (ord(c) & 0xFFFE) == 0xFFFE
        or 0xFDD0 <= ord(c) <= 0xFDEF
    ]


# 1. one escaping function; well-formed SVG whatever the text


def test_escape_gives_well_formed_xml_for_every_character():
    every = "".join(chr(i) for i in range(0x3000)) + "\ud800\udfff\ufdd0\ufffe\uffff\U0010ffff"
    every += "".join(chr(i) for i in range(0xE000, 0xE100)) + "\U0001f600\U0010fffd"
    element = ET.fromstring(f"<a b=\"{escape(every)}\" c='{escape(every)}'>{escape(every)}</a>")
    kept = clean(every)
    assert element.text == kept.replace("\r", "\n")  # XML reads a lone CR as a newline
    assert element.get("b") == element.get("c") == re.sub("[\t\n\r]", " ", kept)
    assert not forbidden(kept)
    assert "\t\n" in kept and "é" in kept and "\U0001f600" in kept and "\U0010fffd" in kept
    assert escape("a < b & \"c\" 'd'") == "a &lt; b &amp; &quot;c&quot; &#x27;d&#x27;"
    assert escape("Ladder on a wall, θ'' and ω") == "Ladder on a wall, θ&#x27;&#x27; and ω"


def test_a_title_with_control_characters_draws_well_formed_svg(tmp_path):
    title = 'title: "Rod \\x01\\e[31m\\v</title><script>x</script> & \\" \\uFFFE done"'
    old = "title: Uniform rod pinned at one end, swinging in a vertical plane"
    model = shipped("rod-pinned", tmp_path, old, title)
    root = parsed(draw_svg(model))
    assert root.find("s:title", NS).text == 'Rod [31m</title><script>x</script> & "  done'
    assert root.find(".//s:script", NS) is None
    # and through the command line, into the file
    path, out = tmp_path / "rod.yaml", tmp_path / "rod.svg"
    path.write_text(problem_text("rod-pinned").replace(old, title), encoding="utf-8")
    result = CliRunner().invoke(main, ["draw", str(path), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert ET.parse(out).getroot().find("s:title", NS).text.startswith("Rod [31m</title>")


def test_hostile_names_and_labels_give_well_formed_svg(tmp_path):
    """Names are plain in the format today; the picture does not rely on it."""
    model = build_model(build_scene(read_problem_file(PROBLEMS / "driven-wheel.yaml")))
    rename = {name: f"{name}{HOSTILE}" for name in [*model.points, *model.bodies]}
    model.points = {rename[k]: v for k, v in model.points.items()}
    model.bodies = {
        rename[k]: dataclasses.replace(b, name=rename[k], center=rename[b.center])
        for k, b in model.bodies.items()
    }
    model.forces = [
        dataclasses.replace(f, name=f.name + HOSTILE, body=rename[f.body], at=rename[f.at])
        for f in model.forces
    ]
    model.couples = [
        dataclasses.replace(c, name=c.name + HOSTILE, body=rename[c.body]) for c in model.couples
    ]
    model.moment_points = {
        rename[b]: dataclasses.replace(n, text=rename[n.text])
        for b, n in model.moment_points.items()
    }
    svg = draw_svg(model)
    assert not forbidden(svg)
    root = parsed(svg)
    forces = {e.get("data-force") for e in root.iterfind(".//s:line[@class='force']", NS)}
    assert forces and all(f.endswith(clean(HOSTILE)) for f in forces)
    labels = [e.text for e in root.iterfind(".//s:text[@class='label']", NS)]
    # the points keep their names; the arrows and the couple are labelled by symbol (τ, N)
    assert sum(text.endswith(clean(HOSTILE)) for text in labels) >= len(model.points)
    assert root.find(".//s:path[@class='couple']", NS).get("data-couple").startswith("motor<")
    assert root.find(".//s:script", NS) is None


def test_ordinary_titles_and_names_read_the_same():
    model = build_model(build_scene(read_problem_file(PROBLEMS / "spinning-top.yaml")))
    root = ET.fromstring(draw_svg(model))
    assert root.find("s:title", NS).text == model.scene.title  # "... (Euler's equations ...)"
    names = {e.get("data-force") for e in root.iterfind(".//s:line[@class='force']", NS)}
    assert names == {"tip (Rx)", "tip (Ry)", "tip (Rz)", "weight of top"}


# 2. every coordinate finite; bad values named


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e400", "-1e999"])
def test_a_non_finite_flag_is_an_error_naming_it_and_writes_nothing(tmp_path, value):
    out = tmp_path / "fbd.svg"
    path = str(PROBLEMS / "rod-pinned.yaml")
    result = CliRunner().invoke(main, ["draw", path, "-o", str(out), "--at", f"theta={value}"])
    if result.exit_code == 0:  # a flag read exactly (1e400 is finite): a finite picture
        parsed(out.read_text())
        return
    assert result.exit_code == 2, result.output
    assert "theta=" in result.output and "finite" in result.output
    assert "Traceback" not in result.output and not out.exists()


def test_values_are_read_exactly_and_checked_finite(tmp_path):
    model = build_model(build_scene(read_problem_file(PROBLEMS / "rod-pinned.yaml")))
    parsed(draw_svg(model, {"theta": "1e400"}))  # text: read exactly, a finite angle
    parsed(draw_svg(model, {"theta": 1e300, "L": 5e-324}))
    for bad in (math.nan, math.inf, "nan", "-Infinity", "1e99999", "1e-99999", "x"):
        with pytest.raises(DrawError, match="theta"):
            draw_svg(model, {"theta": bad})
    model.scene.draw["theta"] = Scalar(3, 7, "nan")  # a draw: value the scene let through
    with pytest.raises(DrawError, match=r"draw: theta=nan \(line 3\) is not a finite number"):
        draw_svg(model)


@pytest.mark.parametrize("length", ["1e-300", "1e300", "5e-324", "1e-200", "1e30"])
def test_extreme_lengths_in_draw_give_the_same_picture(tmp_path, length):
    """Units never matter, down to the last representable length (was ZeroDivisionError)."""
    base = points(parsed(draw_svg(shipped("rolling-disk-icr", tmp_path))))
    old = "given: {m: kg, R: m, g: m/s^2, beta: rad}"
    model = shipped("rolling-disk-icr", tmp_path, old, old + f"\ndraw: {{R: {length}}}")
    root = parsed(draw_svg(model))
    assert points(root) == pytest.approx(base, abs=0.02)
    disk = root.find(".//s:g[@data-shape='disk']/s:circle", NS)
    assert disk.get("r") == "125.93"  # still a disk, of the same size


def test_huge_given_values_are_normalised_not_infinite(tmp_path):
    old = "given: {m: kg, L: m, g: m/s^2}"
    base = points(parsed(draw_svg(shipped("rod-pinned", tmp_path))))
    model = shipped(
        "rod-pinned", tmp_path, old, "given: {m: kg, L: {unit: m, value: 1e400}, g: m/s^2}"
    )
    assert points(parsed(draw_svg(model))) == pytest.approx(base, abs=0.02)


def test_a_zero_length_is_a_degenerate_but_finite_picture(tmp_path):
    old = "given: {m: kg, L: m, g: m/s^2}"
    model = shipped("rod-pinned", tmp_path, old, old + "\ndraw: {L: 0}")
    where = points(parsed(draw_svg(model)))
    assert (where["Ox"], where["Oy"]) == pytest.approx(
        (where["Cx"], where["Cy"])
    )  # both at the one place there is


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_any_extreme_value_draws_finite_or_fails_cleanly(path):
    model = build_model(build_scene(read_problem_file(path)))
    names = [*list(model.scene.coordinates)[:1], *list(model.given)[:1]]
    for name in names:
        for value in (0.0, -0.0, 1e-300, 5e-324, 1e300, -1.7e308, 1e16, "1e4000", "-1e-4000"):
            try:
                svg = draw_svg(model, {name: value})
            except DrawError as exc:
                assert str(exc) and "Traceback" not in str(exc)
                continue
            parsed(svg)


# 3. bounded evaluation and a time limit of the picture's own


def test_a_tower_of_exponentials_is_too_large_to_draw_at_once(tmp_path):
    model = shipped("rod-pinned", tmp_path, "O: [0, 0]", "O: [0, exp(exp(exp(100 + theta)))*L]")
    start = time.monotonic()
    with limit(20, "the test"), pytest.raises(DrawError, match=r"point O .*too large to draw"):
        draw_svg(model)
    assert time.monotonic() - start < 2
    assert mpmath.mp.prec == 53  # mpmath's global precision is left alone


def test_a_force_that_cannot_be_evaluated_is_left_out_with_a_note(tmp_path):
    old = "pin: {body: rod, at: O, vector: [Ox, Oy]}"
    new = old + "\n  push: {body: rod, at: C, vector: [m*g*exp(exp(exp(100 + theta))), 0]}"
    model = shipped("rod-pinned", tmp_path, old, new)
    with limit(20, "the test"):
        root = parsed(draw_svg(model))
    forces = {e.get("data-force") for e in root.iterfind(".//s:line[@class='force']", NS)}
    assert forces == {"pin (Ox)", "pin (Oy)", "weight of rod"}
    (note,) = root.iterfind(".//s:text[@class='note']", NS)
    assert note.text.startswith("push not drawn: ") and "too large" in note.text


@pytest.mark.parametrize(
    "position, why",
    [
        ("[sqrt(cos(theta) - 2), 0]", "complex"),
        ("[log(cos(theta) - 2), 0]", "log"),
        ("[1/(cos(theta) - cos(1/2)), 0]", "divides by zero"),
        ("[asin(2 + theta), 0]", "complex"),
        ("[(-L)^(1/3), 0]", "complex"),
        ("[exp(100000*L), 0]", "too large"),
    ],
)
def test_complex_infinite_or_huge_positions_are_named(tmp_path, position, why):
    model = shipped("rod-pinned", tmp_path, "O: [0, 0]", f"O: {position}")
    with pytest.raises(DrawError, match=f"point O cannot be drawn: .*{why}"):
        draw_svg(model)


def test_ordinary_functions_still_draw(tmp_path):
    position = '["sqrt(cos(theta) + 2) + atan2(L, 1) + abs(-L) + exp(-1e6*L)", log(2*L)]'
    model = shipped("rod-pinned", tmp_path, "O: [0, 0]", f"O: {position}")
    parsed(draw_svg(model))


def test_the_picture_has_a_time_limit_of_its_own(monkeypatch):
    model = build_model(build_scene(read_problem_file(PROBLEMS / "rod-pinned.yaml")))

    def forever(*args, **kwargs):
        while True:
            pass

    monkeypatch.setattr(drawing, "arrows", forever)
    start = time.monotonic()
    with pytest.raises(DrawError, match="too expensive"):
        draw_svg(model, seconds=0.2)
    assert time.monotonic() - start < 2
    # the file's deadline passing is not turned into a picture error: it reaches its owner
    with pytest.raises(OutOfTime) as caught, limit(0.2, "the file"):
        draw_svg(model, seconds=30)
    assert caught.value.deadline.what == "the file"


# 4. the HTML report: every student text escaped, MathML well-formed


class Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.tags: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)

    def handle_data(self, data):
        self.text.append(data)


def check_page(html: str) -> Page:
    """The page parses, holds no forbidden character and no student tag; its SVG and
    MathML parse as XML."""
    assert not forbidden(html)
    page = Page()
    page.feed(html)
    page.close()
    assert "script" not in page.tags
    for fragment in re.findall(r"<svg\b.*?</svg>|<math\b.*?</math>", html, re.S):
        ET.fromstring(fragment)
    return page


def test_the_html_report_escapes_every_student_text(tmp_path):
    hostile = HOSTILE
    text = problem_text("rod-pinned").replace(
        "title: Uniform rod pinned at one end, swinging in a vertical plane",
        'title: "Rod <script>x</script></svg>&\\" \\x01\\e[1m\\v"',
    )
    text = text.replace("equations:\n", 'equations:\n  - "Ox = </math><script>y</script>"\n')
    path = tmp_path / "a<b>&'\x01.yaml"
    path.write_text(text, encoding="utf-8")
    result = check_file(path)
    html = file_page(result)
    page = check_page(html)
    assert 'Rod <script>x</script></svg>&" [1m' in "".join(page.text)
    assert "</math><script>y</script>" in "".join(page.text)  # the unparsed text, as text
    # the picture drawn here, and a result carrying every field a student controls
    model = build_model(build_scene(read_problem_file(PROBLEMS / "rod-pinned.yaml")))
    model.scene.title = hostile
    hostile_result = FileResult(
        str(tmp_path / f"{hostile}.yaml"),
        title=hostile,
        status="fail",
        problems=[hostile],
        undetermined=[hostile],
        model=model,
    )
    html = file_page(hostile_result, heading=hostile)
    page = check_page(html)
    assert "svg" in page.tags and page.text.count(clean(hostile)) >= 3


def test_the_report_of_a_correct_file_keeps_its_mathml_and_picture(tmp_path):
    html = file_page(check_file(PROBLEMS / "unbalanced-wheel.yaml"))
    page = check_page(html)
    assert "svg" in page.tags and "math" in page.tags and "mover" in page.tags
    assert "&InvisibleTimes;" not in html  # numeric references: XML reads them too


def test_a_picture_that_cannot_be_drawn_is_said_so_in_the_report(tmp_path):
    model = shipped("rod-pinned", tmp_path, "O: [0, 0]", "O: [0, exp(exp(exp(100 + theta)))*L]")
    with limit(20, "the test"):
        html = file_page(FileResult("rod.yaml", title="rod", model=model))
    page = check_page(html)
    assert "svg" not in page.tags
    assert "No picture: point O cannot be drawn" in "".join(page.text)


def test_the_class_page_escapes_student_names():
    summary = {
        "graded": 1,
        "submissions": 2,
        "mean": 0.5,
        "median": 0.5,
        "max": 1,
        "histogram": [{"from": 0.0, "to": 1.0, "count": 1}],
        "kinds": {HOSTILE: {"count": 1}},
    }
    records = [
        {"student": HOSTILE, "score": 1, "max": 2, "status": "fail", "reason": HOSTILE},
        {"student": "ann", "score": 2, "max": 2, "status": "pass", "reason": ""},
    ]
    page = check_page(class_page(summary, records, {HOSTILE: "x.html", "ann": "ann.html"}))
    assert page.text.count(clean(HOSTILE)) >= 2


@pytest.mark.parametrize(
    "look",
    [
        "{shape: block, size: 1e400}",
        "{shape: disk, size: -1}",
        "{shape: block, size: -2}",
        "{size: 1e-400}",
        "{size: 0}",
    ],
)
def test_a_draw_hint_of_any_size_draws_finite_and_positive(tmp_path, look):
    """A review of the change: size: 1e400 wrote width="inf", size: -1 a negative radius."""
    old = "angle: -theta}"
    model = shipped("rolling-disk-icr", tmp_path, old, f"angle: -theta, draw: {look}}}")
    root = parsed(draw_svg(model))
    for e in root.iter():
        for key in ("r", "width", "height"):
            value = e.get(key)
            if value is not None and not value.endswith("%") and e.tag.endswith(("circle", "rect")):
                assert float(value) > 0, (e.tag, key, value)
