"""Gradescope's feedback beside the student's picture is HTML: the report's Markdown
rendered, not shown raw in a <pre> with its entities escaped a second time (an
instructor's trial: ``**…**``, pipe tables and ``# Cart and pendulum (Bob &amp;amp; Carol)``
as text)."""

from __future__ import annotations

import json
import random
from xml.etree import ElementTree

from fbdcheck.check import check_file
from fbdcheck.grading.gradebooks import pictured_html
from fbdcheck.grading.markdown_html import markdown_html
from fbdcheck.report.jsondoc import file_document
from fbdcheck.report.markdown import code_span, escape_text, markdown_document
from tests.support import PROBLEMS


def parsed(markup: str) -> ElementTree.Element:
    return ElementTree.fromstring(f"<div>{markup}</div>")  # well formed, or it raises


def text_of(markup: str) -> str:
    return "".join(parsed(markup).itertext())


def test_a_report_renders_with_its_headings_table_lists_and_code(tmp_path):
    text = (PROBLEMS / "rolling-disk-icr.yaml").read_text()
    title = "title: Uniform disk rolling"
    assert title in text
    text = text.replace(title, "title: Bob & Carol's <img src=x> **disk** rolling")
    text = text.replace("N = m*g*cos(beta)", "N = m*g")  # one wrong equation, with diagnoses
    path = tmp_path / "p.yaml"
    path.write_text(text)
    markdown = markdown_document(file_document(check_file(path)))
    rendered = markdown_html(markdown)
    root = parsed(rendered)
    assert [h.tag for h in root if h.tag.startswith("h")][:2] == ["h1", "h2"]
    assert root.find("table") is not None and root.find("ol") is not None
    assert root.find("ol/li/ul/li") is not None  # a diagnosis under its equation
    heading = "".join(root.find("h1").itertext())
    assert "Bob & Carol's <img src=x> **disk** rolling" in heading  # as written, once
    assert "&amp;amp;" not in rendered and "<img" not in rendered
    assert "<strong>disk</strong>" not in rendered and "\\*" not in rendered
    codes = ["".join(c.itertext()) for c in root.iter("code")]
    assert "N = m*g" in codes and "m*x'' = m*g*sin(beta) - F" in codes


def test_student_text_renders_as_exactly_that_text():
    """Whatever a student writes — Markdown, HTML, backticks, backslashes — reads back as
    written, in text and in code, and the HTML stays well formed."""
    rng = random.Random(5)
    alphabet = list("ab*_`\\<>&'\"#|-[]()!~ ") + ["**", "``", "</code>", "\ue000", "é"]
    for _ in range(2000):
        written = "".join(rng.choice(alphabet) for _ in range(rng.randint(1, 14)))
        if written != written.strip() or not written.strip():
            continue  # a line's edges are Markdown's, not the text's
        shown = markdown_html(f"- {escape_text(written)}: {code_span(written)}")
        item = parsed(shown).find("ul/li")
        assert item is not None, shown
        plain = written.replace("\ue000", "")
        code = item.find("code")
        assert code is not None and "".join(code.itertext()) == written.strip(" ")
        assert "".join(item.itertext()).startswith(plain + ": "), (written, shown)


def test_gradescope_html_output_is_the_rendered_feedback_under_the_picture():
    feedback = "**alice**: 9 / 10\n\n## Equations\n\n1. ✗ `N = m*g` (line 3) — wrong"
    out = pictured_html(feedback, "<svg xmlns='http://www.w3.org/2000/svg'/>")
    assert out.startswith('<p><img alt="') and "<pre" not in out
    assert "<h2>Equations</h2>" in out and "<strong>alice</strong>" in out
    assert json.loads(json.dumps(out)) == out
    assert text_of(out.split("</p>", 1)[1]).startswith("alice: 9 / 10")
