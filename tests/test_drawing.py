"""Pictures (issue 8): the SVG diagram, PNG, the HTML report, in a real headless browser."""

import math
import re
from html.parser import HTMLParser
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest
from click.testing import CliRunner
from PIL import Image

from fbdcheck.cli import main
from fbdcheck.derivation import derive_file
from fbdcheck.drawing import FONT, HEIGHT, crosses, draw_svg
from tests.support import PROBLEMS, problem_text
from tests.support.browser import screenshot as browser_screenshot

NS = {"s": "http://www.w3.org/2000/svg"}


def model_of(path: Path):
    result, judge = derive_file(path, 5.0, "0", "exact")
    assert judge is not None, result.errors
    return judge.mech.model


def svg_of(name: str, at=None) -> ET.Element:
    return ET.fromstring(draw_svg(model_of(PROBLEMS / f"{name}.yaml"), at))


def forces(root):
    return {e.get("data-force"): e for e in root.iterfind(".//s:line[@class='force']", NS)}


def labels(root):
    return {e.get("data-of"): e for e in root.iterfind(".//s:text[@class='label']", NS)}


def points(root):
    return {
        e.get("data-point"): (float(e.get("cx")), float(e.get("cy")))
        for e in root.iterfind(".//s:circle[@class='point']", NS)
    }


def segment(line) -> tuple[float, float, float, float]:
    return tuple(float(line.get(k)) for k in ("x1", "y1", "x2", "y2"))


def label_box(text) -> tuple[float, float, float, float]:
    """The box a label takes: subscripts (its tspans) count 0.8 of a character."""
    x, y = float(text.get("x")), float(text.get("y"))
    width = len(text.text or "") + sum(0.8 * len(s.text or "") + len(s.tail or "") for s in text)
    return (x - 1, y - FONT, x + 0.6 * FONT * width + 1, y + 3)


def overlaps(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def test_one_arrow_and_one_label_per_force_at_the_right_places():
    root = svg_of("rolling-disk-icr")  # beta = 0.5 rad (no value given)
    arrows = forces(root)
    assert set(arrows) == {"weight", "normal", "friction"}
    assert set(labels(root)) >= set(arrows)
    where = points(root)
    for name, at in (("weight", "C"), ("normal", "P"), ("friction", "P")):
        x1, y1, *_ = segment(arrows[name])
        assert arrows[name].get("data-at") == at
        assert (x1, y1) == pytest.approx(where[at], abs=0.01)
    # directions on screen (y down): the weight along (sin β, -cos β), normal up, friction left
    x1, y1, x2, y2 = segment(arrows["weight"])
    assert math.atan2(-(y2 - y1), x2 - x1) == pytest.approx(
        math.atan2(-math.cos(0.5), math.sin(0.5)), abs=1e-3
    )
    x1, y1, x2, y2 = segment(arrows["normal"])
    assert x2 == pytest.approx(x1) and y2 < y1
    x1, y1, x2, y2 = segment(arrows["friction"])
    assert y2 == pytest.approx(y1) and x2 < x1
    # the unknown reactions are dashed, the known weight is not
    assert arrows["normal"].get("stroke-dasharray") and arrows["friction"].get("stroke-dasharray")
    assert arrows["weight"].get("stroke-dasharray") is None
    assert arrows["normal"].get("data-unknown") == "true"


def test_the_draw_section_sets_the_configuration_and_the_flag_wins(tmp_path):
    path = tmp_path / "rod.yaml"
    path.write_text(problem_text("rod-pinned") + "draw: {theta: 0}\n")
    o = points(ET.fromstring(draw_svg(model_of(path))))["O"]
    c = points(ET.fromstring(draw_svg(model_of(path))))["C"]
    assert c[0] == pytest.approx(o[0])  # theta = 0: hanging straight down
    swung = points(ET.fromstring(draw_svg(model_of(path), {"theta": 1.0})))
    assert swung["C"][0] != pytest.approx(swung["O"][0])


def test_a_given_configuration_moves_the_picture():
    down, swung = svg_of("rod-pinned", {"theta": 0.0}), svg_of("rod-pinned", {"theta": 1.0})
    o, c = points(down)["O"], points(down)["C"]
    assert c[0] == pytest.approx(o[0]) and c[1] > o[1]  # hanging straight down
    o, c = points(swung)["O"], points(swung)["C"]
    assert math.atan2(c[0] - o[0], c[1] - o[1]) == pytest.approx(1.0, abs=1e-3)
    assert {"pin (Ox)", "pin (Oy)", "weight of rod"} <= set(forces(swung))  # one per component


def test_bodies_couples_and_the_moment_point():
    wheel = svg_of("driven-wheel")
    (couple,) = wheel.iterfind(".//s:path[@class='couple']", NS)
    assert couple.get("data-couple") == "motor" and "motor" in labels(wheel)
    disk = wheel.find(".//*[@class='body']", NS)
    assert disk.get("data-body") == "wheel" and disk.get("data-shape") == "disk"
    rod = svg_of("rod-pinned")
    bar = rod.find(".//s:line[@class='body']", NS)
    assert bar.get("data-body") == "rod" and bar.get("data-shape") == "rod"
    (mark,) = rod.iterfind(".//s:g[@class='moment-point']", NS)
    assert mark.get("data-point") == "O"
    block = svg_of("block-rough-incline")
    assert block.find(".//*[@class='body']", NS).get("data-shape") == "block"
    assert block.find(".//s:g[@class='axes']", NS) is not None


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_problem_draws_inside_the_frame_with_labels_clear_of_arrows(path):
    root = ET.fromstring(draw_svg(model_of(path)))
    assert root.findall(".//s:line[@class='force']", NS) or not model_of(path).forces
    for panel in root.iterfind("s:g[@class='panel']", NS):
        width = float(root.get("width")) / max(1, min(3, len(root.findall("s:g", NS))))
        arrows = list(forces(panel).items())
        names = labels(panel)
        assert all(name in names for name, _ in arrows)
        for _, line in arrows:
            x1, y1, x2, y2 = segment(line)
            assert all(0 <= v <= width for v in (x1, x2)), (x1, x2)
            assert all(0 <= v <= HEIGHT for v in (y1, y2))
        boxes = {of: label_box(text) for of, text in names.items()}
        for of, box in boxes.items():
            for name, line in arrows:
                if name != of:
                    assert not crosses(box, segment(line)), (of, name)
                # nor over any arrow's head (its own included): the last 16 px of the line
                x1, y1, x2, y2 = segment(line)
                k = min(1.0, 16 / (math.hypot(x2 - x1, y2 - y1) or 1.0))
                head = (x2 - k * (x2 - x1), y2 - k * (y2 - y1), x2, y2)
                assert not crosses(box, head), (of, name)
            for other, other_box in boxes.items():
                assert other == of or not overlaps(box, other_box), (of, other)


def test_units_do_not_matter_to_the_layout(tmp_path):
    text = problem_text("rod-pinned").replace(
        "given: {m: kg, L: m, g: m/s^2}", "given: {m: kg, L: {unit: m, value: 5000}, g: m/s^2}"
    )
    big = tmp_path / "big.yaml"
    big.write_text(text)
    small = ET.fromstring(draw_svg(model_of(PROBLEMS / "rod-pinned.yaml")))
    large = ET.fromstring(draw_svg(model_of(big)))
    flat = {
        k: v
        for name, p in points(small).items()
        for k, v in ((name + "x", p[0]), (name + "y", p[1]))
    }
    big_flat = {
        k: v
        for name, p in points(large).items()
        for k, v in ((name + "x", p[0]), (name + "y", p[1]))
    }
    assert flat == pytest.approx(big_flat)


def test_draw_writes_svg_and_png_and_reports_bad_input(tmp_path):
    runner = CliRunner()
    svg, png = tmp_path / "fbd.svg", tmp_path / "fbd.png"
    path = str(PROBLEMS / "ladder-icr.yaml")
    assert runner.invoke(main, ["draw", path, "-o", str(svg), "--at", "theta=0.8"]).exit_code == 0
    assert ET.parse(svg).getroot().tag.endswith("svg")
    assert runner.invoke(main, ["draw", path, "-o", str(png)]).exit_code == 0
    image = Image.open(png).convert("L")
    assert image.size[0] > 100 and image.getextrema()[0] < 100  # something dark on white
    bad = runner.invoke(main, ["draw", path, "-o", str(svg), "--at", "phi=1"])
    assert bad.exit_code == 2 and "'phi' is not a coordinate" in bad.output
    bad = runner.invoke(main, ["draw", path, "-o", str(svg), "--at", "theta"])
    assert bad.exit_code == 2


class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags: list[str] = []
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        self.links += [v for k, v in attrs if k in ("src", "href") and v]


def html_report(tmp_path, name="unbalanced-wheel", old=None, new=None) -> Path:
    text = problem_text(name)
    if old:
        text = text.replace(old, new)
    path = tmp_path / f"{name}.yaml"
    path.write_text(text)
    out = tmp_path / "report.html"
    result = CliRunner().invoke(main, ["check", str(path), "--format", "html", "-o", str(out)])
    assert result.exit_code in (0, 1), result.output
    return out


def test_the_html_report_is_self_contained_with_picture_and_mathml(tmp_path):
    out = html_report(
        tmp_path, old="- m*R*e*sin(theta)*theta'^2\n", new="\n"
    )  # EQ 8 where it fails: a wrong equation with a diagnosis
    text = out.read_text()
    page = Page()
    page.feed(text)
    assert "svg" in page.tags and "math" in page.tags and "script" not in page.tags
    assert not [link for link in page.links if re.match(r"(https?:)?//", link)]
    assert "icr_misuse" in text and "Degrees of freedom" in text
    assert "<mover" in text  # theta'' typeset with dots


def screenshot(page: Path, tmp_path: Path) -> tuple[Image.Image, str]:
    shot = tmp_path / "shot.png"
    log = browser_screenshot(page, shot)
    return Image.open(shot).convert("L"), log


def console_errors(log: str) -> list[str]:
    return [line for line in log.splitlines() if "CONSOLE" in line or "Uncaught" in line]


def test_the_report_renders_in_a_headless_browser(tmp_path):
    out = html_report(tmp_path)
    image, log = screenshot(out, tmp_path)
    low, high = image.getextrema()
    assert high - low > 100  # not blank: dark text and lines on white
    histogram = image.histogram()
    assert sum(histogram[:128]) > 2000  # a fair number of dark pixels
    assert console_errors(log) == []
    # the console check can fail: a page that logs an error is caught
    noisy = tmp_path / "noisy.html"
    noisy.write_text("<!DOCTYPE html><p>x</p><script>console.error('boom')</script>")
    _, log = screenshot(noisy, tmp_path)
    assert any("boom" in line for line in console_errors(log))


def test_grade_writes_a_page_per_student_and_a_class_page(tmp_path):
    subs = tmp_path / "subs"
    subs.mkdir()
    key = PROBLEMS / "rolling-disk-icr.yaml"
    (subs / "ann.yaml").write_text(key.read_text())
    (subs / "ben.yaml").write_text(
        key.read_text().replace("m*g*sin(beta) - F", "m*g*sin(beta) + F")
    )
    html = tmp_path / "html"
    result = CliRunner().invoke(
        main, ["grade", str(key), str(subs), "--html", str(html), "--fresh"]
    )
    assert result.exit_code == 0, result.output
    index = (html / "index.html").read_text()
    assert 'aria-label="score histogram"' in index and 'aria-label="diagnosis kinds"' in index
    assert 'href="ann.html"' in index and 'href="ben.html"' in index
    ben = (html / "ben.html").read_text()
    assert "<svg" in ben and "<math" in ben and "friction has the wrong sign" in ben


def pictures_in_the_docs():
    from tests.integration.test_docs import load_regenerate

    return load_regenerate().PICTURES


@pytest.mark.parametrize(("name", "how"), sorted(pictures_in_the_docs().items()))
def test_the_pictures_in_the_docs_are_current(name, how):
    problem, system = how
    shown = (PROBLEMS.parent / "docs" / "img" / f"{name}.svg").read_text()
    assert shown == draw_svg(model_of(PROBLEMS / f"{problem}.yaml"), system=system)
    assert f"img/{name}.svg" in (PROBLEMS.parent / "docs" / "pictures.md").read_text()
