"""What ``fbdcheck grade`` shows students (issue 15, part 7): hints by default, the key's
``feedback:`` per part, ``--feedback`` over both; every output obeys, the scores and the
class summary do not depend on it, and the store never shows one level's feedback
under another."""

from __future__ import annotations

import html
import json
import re

import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.feedback.levels import FULL, HINT, Levels
from fbdcheck.grading import Grader, Options, ResultStore, find_submissions, grade, outputs
from fbdcheck.grading.gradebooks import gradescope_results, prairielearn_results
from fbdcheck.load import InputInvalid, parse_yaml
from fbdcheck.results import KeyInvalid
from fbdcheck.scene import build_scene

from .test_grading import KEY, KEY_TEXT, make_class

WRONG = (
    KEY_TEXT.replace("m*g*sin(beta) - F", "m*g*sin(beta) + F")  # sign
    .replace("3/2*m*R^2*theta''", "1/2*m*R^2*theta''")  # parallel axis
    .replace("x'': 2/3*g*sin(beta)", "x'': g*sin(beta)")  # a wrong answer
)
NO_FRICTION = (
    KEY_TEXT.replace("  friction: {body: disk, at: P, vector: [-F, 0]}\n", "")
    .replace("unknowns: [N, F]", "unknowns: [N]")
    .replace("m*g*sin(beta) - F", "m*g*sin(beta)")
    .replace("  F: m*g*sin(beta)/3\n", "")
)
# what a full report shows and a hint must not: the expected equations, a term to add,
# the expected answer, the key's vector for the force left out
SECRETS = [
    "m*x'' = -F + g*m*sin(beta)",
    "3*R^2*m*theta''/2 = R*g*m*sin(beta)",
    "R^2*m*theta''",
    "2*g*sin(beta)/3",
    "[-F, 0]",
]
SCENE = "\ncoordinates: {x: m}\npoints: {C: [x, 0]}\nbodies: {b: {mass: m, center: C}}\n"
SCENE += "given: {m: kg}\n"  # a scene to read a feedback: section in
KIND_NAMES = ["parallel_axis", "missing_force", "sign", "reference"]


def plain(text: str) -> str:
    return re.sub(r"\s+", "", text.replace("\\", "").replace("&#x27;", "'"))


def shown(record: dict) -> dict[str, str]:
    """Everything a student of ``record`` may be shown."""
    return {
        "markdown": outputs.feedback_markdown(record),
        "gradescope": json.dumps(gradescope_results(record), ensure_ascii=False),
        "prairielearn": json.dumps(prairielearn_results(record), ensure_ascii=False),
        "html": record["html"],
        "jsonl": json.dumps(record["result"], ensure_ascii=False),
    }


def graded(tmp_path, options: Options, key_text: str = KEY_TEXT) -> dict[str, dict]:
    tmp_path.mkdir(parents=True, exist_ok=True)
    key = tmp_path / "key.yaml"
    key.write_text(key_text)
    subs = make_class(tmp_path / "subs", names={"bob": WRONG, "carol": NO_FRICTION})
    grader = Grader.load(key, options)
    return {r["student"]: r for r in grade(grader, find_submissions([str(subs)], {key}))}


@pytest.fixture(scope="module")
def by_level(tmp_path_factory) -> dict[str, dict[str, dict]]:
    """The same class graded at each level (``None``: grade's default)."""
    out = {}
    for level in ("full", "hint", "verdict", None):
        options = Options(html=True, feedback=Levels.every(level) if level else None)
        out[str(level)] = graded(tmp_path_factory.mktemp(str(level)), options)
    return out


def test_full_shows_what_a_hint_withholds(by_level):
    """The checks below can fail: at full, the students' outputs hold every secret."""
    text = plain("".join(t for r in by_level["full"].values() for t in shown(r).values()))
    assert all(plain(s) in text for s in SECRETS)


@pytest.mark.parametrize("level", ["hint", "None"])
@pytest.mark.parametrize("output", ["markdown", "gradescope", "prairielearn", "html", "jsonl"])
def test_grade_shows_hints_by_default_and_no_term_of_the_answer(by_level, level, output):
    for student, record in by_level[level].items():
        text = plain(shown(record)[output])
        assert not [s for s in SECRETS if plain(s) in text], (student, output)
        assert record["result"]["feedback"] == HINT.shown()
    bob = shown(by_level[level]["bob"])[output]
    assert "parallel-axis theorem" in bob  # the concept is named


@pytest.mark.parametrize("output", ["markdown", "gradescope", "prairielearn", "html", "jsonl"])
def test_grade_at_verdict_names_no_kind(by_level, output):
    for record in by_level["verdict"].values():
        text = shown(record)[output]
        assert not [k for k in KIND_NAMES if f'"{k}"' in text or f"{k}:" in text]
        assert "parallel-axis" not in text and "wrong sign" not in text
        assert not [s for s in SECRETS if plain(s) in plain(text)]
    doc = by_level["verdict"]["bob"]["result"]
    assert [e["message"] for e in doc["equations"]] == ["wrong", "correct", "wrong"]
    assert [e["line"] for e in doc["equations"]] == [20, 21, 22]


def test_scores_and_the_summary_do_not_depend_on_the_level(by_level):
    def scores(records):
        return {s: (r["score"], r["parts"]) for s, r in records.items()}

    assert scores(by_level["full"]) == scores(by_level["hint"]) == scores(by_level["verdict"])
    summaries = [outputs.summary(by_level[level].values()) for level in ("full", "verdict")]
    assert summaries[0] == summaries[1]
    assert {"sign", "parallel_axis", "missing_force"} <= set(summaries[1]["kinds"])


def test_the_key_sets_the_level_per_part_and_the_command_line_wins(tmp_path):
    key = KEY_TEXT + "feedback: {equations: full, answers: verdict}\n"
    records = graded(tmp_path / "key", Options(), key)
    doc = records["bob"]["result"]
    assert doc["feedback"] == {"equations": "full", "answers": "verdict", "diagram": "hint"}
    assert "reference" in [d["kind"] for e in doc["equations"] for d in e["diagnosis"]]
    assert all(a["expected"] is None and a["diagnosis"] == [] for a in doc["answers"])
    carol = records["carol"]["result"]["key"]["diagram"]
    assert carol and all("the key has" not in d["message"] for d in carol)  # diagram: hint
    wins = graded(tmp_path / "cli", Options(feedback=Levels.every("verdict")), key)
    assert wins["bob"]["result"]["feedback"] == Levels.every("verdict").shown()
    everything = graded(tmp_path / "full", Options(), KEY_TEXT + "feedback: full\n")
    assert everything["bob"]["result"]["feedback"] == FULL.shown()


@pytest.mark.parametrize(
    ("section", "where", "message"),
    [
        ("feedback: loud", (1, 11), "feedback must be one of verdict, hint, full, not 'loud'"),
        ("feedback: Hint", (1, 11), "not 'Hint'; did you mean 'hint'?"),
        ("feedback: {equation: hint}", (1, 12), "unknown key 'equation' in feedback; did you"),
        ("feedback: {answers: loud}", (1, 21), "feedback answers must be one of verdict, hint"),
        ("feedback: {answers: [hint]}", (1, 21), "feedback answers must be a single value"),
        ("feedback: [hint]", (1, 11), "feedback (a level, or a level per part) must be a map"),
    ],
)
def test_a_bad_feedback_value_is_a_located_error(tmp_path, section, where, message):
    with pytest.raises(InputInvalid) as caught:
        build_scene(parse_yaml(section + SCENE))
    (error,) = caught.value.errors
    assert (error.line, error.column) == where and message in error.message
    key = tmp_path / "key.yaml"
    key.write_text(KEY_TEXT + section + "\n")
    with pytest.raises(KeyInvalid):
        Grader.load(key, Options())
    result = CliRunner().invoke(main, ["grade", str(key), str(tmp_path)])
    assert result.exit_code == 2
    assert f"key.yaml:{KEY_TEXT.count(chr(10)) + 1}:{where[1]}: " in result.output


def test_a_good_feedback_section_is_read():
    def read(section: str):
        return build_scene(parse_yaml(section + SCENE)).feedback

    assert read("feedback: verdict") == "verdict"
    assert read("feedback: {answers: full, diagram: verdict}") == {
        "answers": "full",
        "diagram": "verdict",
    }
    assert read("title: no feedback") is None


def test_the_store_keeps_each_level_apart(tmp_path):
    subs = make_class(tmp_path / "subs", names={"bob": WRONG})
    store = tmp_path / "store.sqlite"
    out = tmp_path / "bob.json"
    args = ["grade", str(KEY), str(subs / "bob"), "--format", "gradescope", "-o", str(out)]
    args += ["--store", str(store)]
    runner = CliRunner()

    def feedback(*more: str) -> str:
        assert runner.invoke(main, [*args, *more]).exit_code == 0
        doc = json.loads(out.read_text())
        # with the student's picture the feedback is HTML (its Markdown rendered): as text
        if doc["output_format"] == "html":
            return html.unescape(re.sub("<[^>]+>", "", doc["output"]))
        return doc["output"].replace("\\*", "*")

    hint = feedback()
    assert "parallel-axis" in hint and "R^2*m*theta''" not in hint
    full = feedback("--feedback", "full")
    assert "expected" in full and "R^2*m*theta''" in full  # not the stored hint
    assert feedback() == hint  # nor the hint the stored full record
    with ResultStore(store) as s:
        assert len(s.keys()) == 2
