"""Feedback levels (issue 15, part 7): ``hint`` shows no term of the answer, ``verdict`` no
kind either, ``full`` is the report as it was — in every report format, for several
shipped problems with wrong equations and wrong answers, and against a key."""

from __future__ import annotations

import html
import io
import json
import re

import pytest

from fbdcheck.check import check_file
from fbdcheck.derivation import load_key
from fbdcheck.feedback.docs import hint_text
from fbdcheck.feedback.levels import DIAGRAM_DIFFERS, FULL, HINT, Levels
from fbdcheck.feedback.wording import REGISTRY
from fbdcheck.report import REPORTERS, render
from fbdcheck.report.jsondoc import file_document
from fbdcheck.report.levels import at_level
from fbdcheck.results import FileResult
from tests.support import PROBLEMS, ROOT, problem_text

# a shipped problem with wrong equations and a wrong answer: (text in the file, the mistake)
WRONG = {
    "rolling-disk-icr": [
        ("m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta) + F"),  # sign
        ("3/2*m*R^2*theta'' = m*g*R*sin(beta)", "1/2*m*R^2*theta'' = m*g*R*sin(beta)"),
        ("x'': 2/3*g*sin(beta)", "x'': g*sin(beta)"),
    ],
    "unbalanced-wheel": [
        (
            "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta'' - m*R*e*sin(theta)*theta'^2",
            "(J + m*(R^2 + e^2 + 2*R*e*cos(theta)))*theta''",
        ),  # icr_misuse
        (
            "F = m*(R*theta'' + e*cos(theta)*theta'' - e*sin(theta)*theta'^2)",
            "F = m*(R*theta'' + e*cos(theta)*theta'')",
        ),  # missing_centripetal
    ],
    "rod-pinned": [
        ("-m*g*L/2*sin(theta) = m*L^2/3*theta''", "-m*g*L/2*cos(theta) = m*L^2/3*theta''"),
        ("theta'': -3*g*sin(theta)/(2*L)", "theta'': -3*g*sin(theta)/L"),
    ],
    "atwood-massive-pulley": [
        ("m1*y1'' = m1*g - T1", "m1*y1'' = m1*g - T1 + T2"),  # extra_force
        ("y1'': (m1 - m2)*g/(m1 + m2 + M/2)", "y1'': (m1 - m2)*g/(m1 + m2)"),
    ],
}
KEY = PROBLEMS / "rolling-disk-icr.yaml"
NO_FRICTION = [  # against the key: friction left out of the diagram and of ΣF_x
    ("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""),
    ("unknowns: [N, F]", "unknowns: [N]"),
    ("m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta)"),
    ("  F: m*g*sin(beta)/3\n", ""),
    ("x'': 2/3*g*sin(beta)", "x'': g*sin(beta)"),
]
REVERSED_WEIGHT = [  # against the key: the weight drawn the wrong way
    ("vector: [m*g*sin(beta), -m*g*cos(beta)]", "vector: [-m*g*sin(beta), m*g*cos(beta)]"),
]


def written(name: str, edits: list[tuple[str, str]]) -> str:
    text = problem_text(name)
    for old, new in edits:
        assert old in text, f"{old!r} not in {name}"
        text = text.replace(old, new, 1)
    return text


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict[str, FileResult]:
    """Each wrong submission checked once, at full (against the key for the key's cases)."""
    folder = tmp_path_factory.mktemp("levels")
    out = {}
    for name, edits in WRONG.items():
        path = folder / f"{name}.yaml"
        path.write_text(written(name, edits))
        out[name] = check_file(path)
    key = load_key(KEY)
    for name, edits in (("no-friction", NO_FRICTION), ("reversed-weight", REVERSED_WEIGHT)):
        path = folder / f"{name}.yaml"
        path.write_text(written("rolling-disk-icr", edits))
        out[name] = check_file(path, key=key)
    return out


def reports(result: FileResult) -> dict[str, str]:
    """The result in every report format."""
    out = {}
    for fmt in REPORTERS:
        stream = io.StringIO()
        render(fmt, [result], stream)
        out[fmt] = stream.getvalue()
    return out


def plain(text: str) -> str:
    """Text as it reads, whatever the format: entities and Markdown escapes undone, no
    blanks (so a term wrapped across lines, or spaced otherwise, is still found)."""
    return re.sub(r"\s+", "", html.unescape(text).replace("\\", ""))


def secrets(result: FileResult) -> set[str]:
    """The terms of the answer a full report shows: each diagnosis's term, the expected
    equation of each wrong equation, the expected value of each wrong answer."""
    out = set()
    for e in result.equations:
        out |= {d.term for d in e.diagnosis if d.term}
        out |= {d.message for d in e.diagnosis if d.kind == "reference"}
        if e.aim is not None and e.aim.expected:
            out.add(e.aim.expected)
    for a in result.answers:
        out |= {d.term for d in a.diagnosis if d.term}
        if a.verdict != "correct" and a.expected:
            out.add(a.expected)
    return out


def revealing(result: FileResult) -> set[str]:
    """The secrets a report at ``verdict`` does not already show (as the student's own
    text: an equation they wrote, an unknown's name)."""
    said = plain("".join(reports(at_level(result, "verdict")).values()))
    return {s for s in secrets(result) if plain(s) not in said}


ALL = [*WRONG, "no-friction"]


@pytest.mark.parametrize("name", ALL)
def test_a_full_report_shows_the_terms_a_hint_withholds(results, name):
    """The check below can fail: at full, the JSON carries every term and expected value."""
    found = revealing(results[name])
    assert len(found) >= 2, found
    full = plain(reports(at_level(results[name], "full"))["json"])
    assert all(plain(s) in full for s in found)


@pytest.mark.parametrize("fmt", list(REPORTERS))
@pytest.mark.parametrize("name", ALL)
def test_hint_output_contains_no_term_of_the_reference(results, name, fmt):
    shown = at_level(results[name], "hint")
    text = plain(reports(shown)[fmt])
    leaked = [s for s in revealing(results[name]) if plain(s) in text]
    assert not leaked, f"{fmt} at hint shows {leaked}"
    assert "expected:" not in reports(shown)["text"]


@pytest.mark.parametrize("name", ALL)
def test_hint_keeps_each_kind_with_its_concept(results, name):
    full, shown = results[name], at_level(results[name], "hint")
    for e, h in zip(full.equations, shown.equations, strict=True):
        kinds = [d.kind for d in e.diagnosis if d.kind != "reference"]
        assert [d.kind for d in h.diagnosis] == kinds
        assert all(d.message == d.hint and d.message and not d.term for d in h.diagnosis)
        assert h.aim is None and h.message == (e.hint or e.message)
        if e.verdict == "wrong" and kinds:
            assert h.message != e.message  # the full message names the term: not shown
    for a, h in zip(full.answers, shown.answers, strict=True):
        assert h.expected is None
        assert [d.kind for d in h.diagnosis] == [d.kind for d in a.diagnosis]
        assert all(d.message == d.hint for d in h.diagnosis)
    assert any(d.kind != "reference" for e in full.equations for d in e.diagnosis)


def kind_names() -> list[str]:
    return [k for k in REGISTRY if "_" in k]  # the names that are no English word


@pytest.mark.parametrize("name", [*ALL, "reversed-weight"])
def test_verdict_output_says_right_or_wrong_and_the_line_and_names_no_kind(results, name):
    full, shown = results[name], at_level(results[name], "verdict")
    texts = reports(shown)
    doc = json.loads(texts["json"])["files"][0]
    for e, f in zip(doc["equations"], full.equations, strict=True):
        assert e["diagnosis"] == [] and e["target"] is None and "expected" not in e
        assert e["line"] == f.line
        if f.verdict in ("matches", "combination", "wrong"):
            assert e["message"] == ("wrong" if f.verdict == "wrong" else "correct")
    for a in doc["answers"]:
        assert a["diagnosis"] == [] and a["expected"] is None
    everything = plain("".join(texts.values()))
    hints = {d.hint for e in full.equations for d in e.diagnosis if d.hint}
    hints |= {d.hint for a in full.answers for d in a.diagnosis if d.hint}
    hints |= {d.hint for d in full.key.diagram if d.hint} if full.key is not None else set()
    assert hints, "nothing that could have leaked"
    assert not [h for h in hints if plain(h) in everything]
    assert not [k for k in kind_names() if k in everything]
    assert not [s for s in revealing(full) if plain(s) in everything]


@pytest.mark.parametrize("name", [*ALL, "reversed-weight"])
def test_full_is_the_report_as_it_was(results, name):
    result = results[name]
    before = file_document(result)
    shown = at_level(result, "full")
    assert shown == result and shown is not result
    for fmt in ("text", "json", "markdown"):
        assert reports(shown)[fmt] == reports(result)[fmt]
    at_level(result, "hint"), at_level(result, "verdict")
    assert file_document(result) == before  # a copy: the result itself is unchanged


def test_the_json_adds_the_aim_hint_and_term_at_full_only(results):
    full = json.loads(reports(at_level(results["rolling-disk-icr"], FULL))["json"])["files"][0]
    wrong = [e for e in full["equations"] if e["verdict"] == "wrong"]
    assert wrong and all(e["expected"] for e in wrong)
    assert {"quantity", "body"} <= set(wrong[-1])
    assert all({"kind", "message", "hint", "term"} == set(d) for e in wrong for d in e["diagnosis"])
    assert any(d["term"] for e in wrong for d in e["diagnosis"])
    assert full["feedback"] == {"equations": "full", "answers": "full", "diagram": "full"}
    hint = json.loads(reports(at_level(results["rolling-disk-icr"], HINT))["json"])["files"][0]
    for e in hint["equations"]:
        assert not {"expected", "quantity", "body", "along", "point"} & set(e)
        assert all(set(d) == {"kind", "message"} for d in e["diagnosis"])
        assert "reference" not in [d["kind"] for d in e["diagnosis"]]
    assert all("expected" in a and a["expected"] is None for a in hint["answers"])
    assert hint["feedback"] == {"equations": "hint", "answers": "hint", "diagram": "hint"}


def test_the_diagram_against_the_key_obeys_its_level(results):
    result = results["no-friction"]
    assert result.key is not None and result.key.diagram
    full_messages = [d.message for d in result.key.diagram]
    assert any("the key has" in m for m in full_messages)
    hint = at_level(result, "hint")
    assert hint.key is not None
    assert [d.kind for d in hint.key.diagram] == [d.kind for d in result.key.diagram]
    assert all(d.message == d.hint and "the key has" not in d.message for d in hint.key.diagram)
    verdict = at_level(result, "verdict")
    assert verdict.key is not None
    assert [(d.kind, d.message) for d in verdict.key.diagram] == [("diagram", DIAGRAM_DIFFERS)]
    for level in ("hint", "verdict"):
        text = "".join(reports(at_level(result, level)).values())
        assert "the key has" not in text and "[-F, 0]" not in text
    # an equation right for the student's diagram but not the problem's: its message and
    # its diagram finding have hints of their own, made in key.compare
    differs = [e for e in result.equations if any(d.kind == "diagram" for d in e.diagnosis)]
    assert differs and differs[0].hint.startswith("right for your diagram")
    assert "add its term" in differs[0].message and "add its term" not in differs[0].hint


def test_a_diagram_finding_of_another_kind_is_hinted_too(results):
    result = results["reversed-weight"]
    assert result.key is not None
    assert [d.kind for d in result.key.diagram] == ["wrong_direction"]
    (hint,) = at_level(result, "hint").key.diagram  # type: ignore[union-attr]
    assert hint.message == "weight points the wrong way in your diagram"
    assert "cos(beta)" in result.key.diagram[0].message and "cos" not in hint.message


def test_levels_per_part(results):
    result = results["no-friction"]
    mixed = at_level(result, Levels(equations="full", answers="verdict", diagram="hint"))
    doc = file_document(mixed)
    assert doc["feedback"] == {"equations": "full", "answers": "verdict", "diagram": "hint"}
    kinds = [d["kind"] for e in doc["equations"] for d in e["diagnosis"]]
    assert "reference" in kinds and "diagram" in kinds  # the equations in full
    differs = next(d for e in doc["equations"] for d in e["diagnosis"] if d["kind"] == "diagram")
    assert result.key is not None  # the diagram at hint: each finding's hint
    assert differs["message"] == "; ".join(d.hint for d in result.key.diagram)
    assert "the key has" not in differs["message"]
    assert all(a["diagnosis"] == [] and a["expected"] is None for a in doc["answers"])
    assert all("the key has" not in d["message"] for d in doc["key"]["diagram"])
    quiet = file_document(at_level(result, Levels(diagram="verdict")))
    differs = next(d for e in quiet["equations"] for d in e["diagnosis"] if d["kind"] == "diagram")
    assert differs["message"] == DIAGRAM_DIFFERS


def test_a_level_names_one_of_three():
    assert Levels.read("verdict") == Levels("verdict", "verdict", "verdict")
    assert Levels.read({"answers": "full"}, default="hint") == Levels("hint", "full", "hint")
    assert Levels.every("full") == FULL and HINT.digest() != FULL.digest()
    with pytest.raises(ValueError, match="'loud' is not one of verdict, hint, full"):
        Levels(answers="loud")
    with pytest.raises(ValueError):
        at_level(FileResult("p.yaml"), "everything")


DOC = (ROOT / "docs" / "feedback.md").read_text()


@pytest.mark.parametrize("kind", [k for k, v in REGISTRY.items() if v.equation])
def test_docs_feedback_md_shows_every_kind_at_each_level(kind):
    section = DOC.split(f"\n### `{kind}`\n", 1)[1].split("\n### ", 1)[0]
    for level in ("full", "hint", "verdict"):
        assert f"- **{level}**:" in section, level
    if REGISTRY[kind].hint:
        assert hint_text(REGISTRY[kind]) in section


@pytest.mark.parametrize("kind", [k for k, v in REGISTRY.items() if v.diagram])
def test_docs_feedback_md_shows_every_diagram_kind_at_each_level(kind):
    assert "| kind | full (an example) | hint | verdict |" in DOC
    row = next(line for line in DOC.splitlines() if line.startswith(f"| `{kind}` |"))
    assert row.endswith(f"| {DIAGRAM_DIFFERS} |") and REGISTRY[kind].diagram in row
