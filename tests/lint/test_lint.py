"""fbdcheck lint, the schema, configuration, pre-commit and fbdcheck new (issue 7)."""

import json
from pathlib import Path
from xml.etree import ElementTree as ET

import jsonschema
import pytest
import yaml
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.lint import REGISTRY, lint_file
from fbdcheck.lint.docs import checks_markdown
from fbdcheck.schema import build_schema, packaged_schema
from fbdcheck.starters import KINDS
from tests.support import PROBLEMS, ROOT, problem_text

SCHEMA = json.loads(packaged_schema())
VALIDATOR = jsonschema.Draft7Validator(SCHEMA)
CLEAN = problem_text("rolling-disk-icr")


def run(*args, env=None):
    return CliRunner().invoke(main, [str(a) for a in args], env=env, catch_exceptions=False)


def test_the_packaged_schema_is_made_from_docs_format_md():
    jsonschema.Draft7Validator.check_schema(SCHEMA)
    assert SCHEMA == build_schema((ROOT / "docs" / "format.md").read_text())
    mass = SCHEMA["properties"]["bodies"]["additionalProperties"]["properties"]["mass"]
    assert mass["description"] and mass["examples"]
    assert run("schema").output == packaged_schema()


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_problem_validates_and_starts_with_the_modeline(path):
    text = path.read_text()
    assert text.startswith("# yaml-language-server: $schema=")
    assert not list(VALIDATOR.iter_errors(yaml.safe_load(text)))


MALFORMED = [
    ("an unknown key", "moments: {disk: ICR}", "moment: {disk: ICR}"),
    ("a body without a mass", "disk: {mass: m, center: C,", "disk: {center: C,"),
    ("an unknown force key", "{body: disk, at: P, vector: [0, N]}", "{on: disk, vector: [0, N]}"),
    ("unknowns not a list", "unknowns: [N, F]", "unknowns: N"),
    ("a bad dimension", "title:", "dimension: 4\ntitle:"),
    ("a bad contact kind", "moments:", "contacts: {c: {body: disk, at: P, kind: glue}}\nmoments:"),
    ("a partial credit above 1", "moments:", "rubric: {partial: {sign: 2}}\nmoments:"),
    ("a vector of four", "[0, N]", "[0, N, 0, 0]"),
]


@pytest.mark.parametrize("what,old,new", MALFORMED, ids=[m[0] for m in MALFORMED])
def test_the_schema_rejects_malformed_files(what, old, new):
    assert not list(VALIDATOR.iter_errors(yaml.safe_load(CLEAN)))
    assert old in CLEAN
    assert list(VALIDATOR.iter_errors(yaml.safe_load(CLEAN.replace(old, new, 1)))), what


def test_docs_checks_md_is_generated_from_the_registry():
    assert (ROOT / "docs" / "checks.md").read_text() == checks_markdown()
    assert all(c.doc for c in REGISTRY.values())


# each check, and an edit of a clean key that makes it fire
FIRES = {
    "invalid": ("moments: {disk: ICR}", "moments: {disk: Q}"),
    "modeline": ("# yaml-language-server: $schema=../src/fbdcheck/fbd.schema.json\n", ""),
    "title": (
        "title: Uniform disk rolling without slipping down an incline (moments about the ICR)\n",
        "",
    ),
    "unused-symbol": ("beta: rad}", "beta: rad, mu: 1}"),
    "units": ("R: m,", "R: kg,"),
    "squares-away": ("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""),
    "wrong-equation": ("N = m*g*cos(beta)", "N = m*g"),
    "vacuous-equation": ("  - N = m*g*cos(beta)\n", "  - N = m*g*cos(beta)\n  - 0 = 0\n"),
    "underdetermined": ("  - N = m*g*cos(beta)\n", ""),
    "no-equations": (
        "equations:\n  - m*x'' = m*g*sin(beta) - F\n  - N = m*g*cos(beta)\n"
        "  - 3/2*m*R^2*theta'' = m*g*R*sin(beta)\n",
        "",
    ),
    "wrong-answer": ("x'': 2/3*g*sin(beta)", "x'': g*sin(beta)"),
    "no-answers": ("answers:\n  x'': 2/3*g*sin(beta)\n  F: m*g*sin(beta)/3\n", ""),
    "unknown-check": ("title:", "lint: {disable: [no-such-check]}\ntitle:"),
    "draw-hint": ("angle: -theta}", "angle: -theta, draw: {shape: wheel}}"),
    "undecided-equation": ("  - N = m*g*cos(beta)\n", "  - N = m*g*cos(beta)\n  - abs(N) = N\n"),
    "undecided-answer": ("F: m*g*sin(beta)/3", "F: abs(F)"),
}


def key_with(tmp_path: Path, old: str, new: str, text: str = CLEAN) -> Path:
    assert old in text, old
    path = tmp_path / "key.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("check_id", sorted(REGISTRY))
def test_each_check_fires_on_its_mistake_and_not_on_a_clean_key(tmp_path, check_id):
    clean = tmp_path / "clean.yaml"
    clean.write_text(CLEAN)
    assert lint_file(clean).findings == []
    if check_id == "physics":  # a constraint that breaks the yo-yo's declared contact
        text = problem_text("yo-yo")
        path = key_with(tmp_path, "  - y' = r*theta'", "  - y = -r*theta", text)
    else:
        path = key_with(tmp_path, *FIRES[check_id])
    found = {f.check for f in lint_file(path).findings}
    assert check_id in found, found


def test_a_constraint_that_contradicts_a_contact_is_located_at_the_constraint(tmp_path):
    """A trial: the finding sat at 1:1, the constraint was on line 17."""
    text = problem_text("yo-yo")
    path = key_with(tmp_path, "  - y' = r*theta'", "  - y = -r*theta", text)
    (finding,) = [f for f in lint_file(path).findings if f.check == "physics"]
    lines = path.read_text().splitlines()
    assert lines[finding.line - 1][finding.column - 1 :].startswith("y = -r*theta"), finding


def test_a_file_can_silence_a_check_for_itself(tmp_path):
    path = key_with(tmp_path, "beta: rad}", "beta: rad, mu: 1}")
    assert [f.check for f in lint_file(path).findings] == ["unused-symbol"]
    text = path.read_text() + "lint: {disable: [unused-symbol]}\n"
    path.write_text(text)
    assert lint_file(path).findings == []


@pytest.fixture
def problem_set(tmp_path):
    """A folder with a clean key, a key with a wrong equation and an unused symbol, a
    broken file, and a file the default patterns skip."""
    folder = tmp_path / "keys"
    (folder / "week1").mkdir(parents=True)
    (folder / "clean.yaml").write_text(CLEAN)
    (folder / "week1" / "wrong.yml").write_text(
        CLEAN.replace("N = m*g*cos(beta)", "N = m*g").replace("beta: rad}", "beta: rad, mu: 1}")
    )
    (folder / "week1" / "broken.yaml").write_text(CLEAN.replace("[0, N]", "[0, N"))
    (folder / "notes.txt").write_text("not a problem")
    return folder


def wrong_line() -> int:
    return next(i for i, line in enumerate(CLEAN.split("\n"), 1) if "N = m*g*cos(beta)" in line)


def test_github_annotations_carry_file_line_and_column(problem_set):
    result = run("lint", problem_set, "--format", "github")
    lines = result.output.strip().split("\n")
    wrong = problem_set / "week1" / "wrong.yml"
    assert f"::error file={wrong},line={wrong_line()},col=1,title=wrong-equation::" in (
        result.output
    )
    assert any(
        line.startswith(f"::warning file={wrong},line=4,col=") and "title=unused-symbol" in line
        for line in lines
    )
    broken = problem_set / "week1" / "broken.yaml"
    assert any(line.startswith(f"::error file={broken},line=") for line in lines)
    assert result.exit_code == 2  # a file that cannot be checked


def test_github_is_the_default_inside_github_actions(problem_set):
    result = run(
        "lint", problem_set / "clean.yaml", "--disable", "modeline", env={"GITHUB_ACTIONS": "true"}
    )
    assert result.output == "" and result.exit_code == 0
    result = run("lint", problem_set / "week1" / "wrong.yml", env={"GITHUB_ACTIONS": "true"})
    assert result.output.startswith("::") and result.exit_code == 1


def test_junit_xml_parses_and_counts_the_failures(problem_set):
    result = run("lint", problem_set, "--format", "junit")
    root = ET.fromstring(result.output)
    suites = {s.get("name"): s for s in root.iter("testsuite")}
    assert len(suites) == 3  # notes.txt is not a problem file
    wrong = suites[str(problem_set / "week1" / "wrong.yml")]
    assert wrong.get("tests") == str(len(REGISTRY))
    failed = [c.get("name") for c in wrong.iter("testcase") if c.find("failure") is not None]
    assert failed == ["wrong-equation", "underdetermined"]  # the wrong one leaves N free
    assert wrong.get("failures") == "2"
    assert suites[str(problem_set / "clean.yaml")].get("failures") == "0"
    assert int(root.get("failures")) == sum(int(s.get("failures")) for s in suites.values())


def test_strict_makes_warnings_errors(tmp_path):
    path = key_with(tmp_path, "beta: rad}", "beta: rad, mu: 1}")
    assert run("lint", path).exit_code == 0
    strict = run("lint", path, "--strict", "--format", "parsable")
    assert strict.exit_code == 1
    assert strict.output.startswith(f"{path}:4:") and "[error]" in strict.output
    assert strict.output.rstrip().endswith("(unused-symbol)")


def test_json_and_text_formats(problem_set):
    doc = json.loads(run("lint", problem_set, "--format", "json").output)
    by_path = {Path(f["path"]).name: f["findings"] for f in doc["files"]}
    assert by_path["clean.yaml"] == []
    found = {f["check"] for f in by_path["wrong.yml"]}
    assert found == {"wrong-equation", "underdetermined", "unused-symbol"}
    text = run("lint", problem_set).output
    assert "3 files: " in text and "1 file clean" in text


def test_configuration_from_a_parent_folder_and_flags_win(problem_set, monkeypatch):
    (problem_set / ".fbdcheck.yaml").write_text("strict: true\nformat: parsable\n")
    monkeypatch.chdir(problem_set / "week1")
    result = run("lint", "wrong.yml")
    assert (
        result.exit_code == 1 and "[error]" in result.output and "(unused-symbol)" in result.output
    )
    assert run("lint", "wrong.yml", "--format", "json").output.startswith("{")
    off = "disable: [unused-symbol, wrong-equation, underdetermined]\n"
    (problem_set / ".fbdcheck.yaml").write_text(off)
    assert run("lint", "wrong.yml").exit_code == 0
    (problem_set / ".fbdcheck.yaml").write_text("stric: true\n")
    result = CliRunner().invoke(main, ["lint", "wrong.yml"])
    assert result.exit_code == 2 and "unknown setting 'stric'" in result.output


def test_configuration_from_pyproject(tmp_path, monkeypatch):
    (tmp_path / "pyproject.toml").write_text(
        '[tool.fbdcheck]\nstrict = true\npatterns = ["*.yml"]\n'
    )
    (tmp_path / "a.yaml").write_text(CLEAN.replace("beta: rad}", "beta: rad, mu: 1}"))
    (tmp_path / "b.yml").write_text(CLEAN.replace("beta: rad}", "beta: rad, mu: 1}"))
    monkeypatch.chdir(tmp_path)
    result = run("lint", ".", "--format", "parsable")
    assert "b.yml" in result.output and "a.yaml" not in result.output
    assert result.exit_code == 1


def test_another_projects_pyproject_is_passed_over_even_if_it_is_not_toml(tmp_path):
    from fbdcheck.config import ConfigError, find_config

    (tmp_path / ".fbdcheck.yaml").write_text("strict: true\n")
    inner = tmp_path / "project"
    inner.mkdir()
    (inner / "pyproject.toml").write_text('[project]\nname = "x\n')  # broken, not ours
    assert find_config(inner).source == str(tmp_path / ".fbdcheck.yaml")  # the folder above's
    (inner / "pyproject.toml").write_text('[tool.fbdcheck]\nstrict = "yes\n')
    with pytest.raises(ConfigError, match="pyproject.toml"):
        find_config(inner)


def test_check_reads_its_defaults_from_the_configuration(tmp_path, monkeypatch):
    (tmp_path / ".fbdcheck.yaml").write_text("check: fast\n")
    path = tmp_path / "p.yaml"
    path.write_text(CLEAN.replace("N = m*g*cos(beta)", "N = m*g*cos(beta) + 1e-12*m*g"))
    monkeypatch.chdir(tmp_path)
    assert run("check", path).exit_code == 0  # fast mode is fooled by the tiny wrong term
    assert run("check", path, "--check", "exact").exit_code == 1


@pytest.mark.parametrize("kind", KINDS)
def test_new_solved_writes_a_key_that_checks_and_lints_clean(tmp_path, kind):
    path = tmp_path / f"{kind}.yaml"
    assert run("new", kind, path, "--solved").exit_code == 0
    text = path.read_text()
    # relative, so the file works on another machine: the schema is written beside it
    assert text.startswith("# yaml-language-server: $schema=fbd.schema.json\n")
    assert json.loads((tmp_path / "fbd.schema.json").read_text()) == json.loads(packaged_schema())
    assert run("check", path).exit_code == 0
    assert lint_file(path).findings == []
    assert not list(VALIDATOR.iter_errors(yaml.safe_load(text)))
    again = CliRunner().invoke(main, ["new", kind, str(path)])
    assert again.exit_code == 2 and "exists" in again.output


@pytest.mark.parametrize("kind", KINDS)
def test_new_writes_a_skeleton_with_the_equations_left_to_the_student(tmp_path, kind):
    key, path = tmp_path / "key.yaml", tmp_path / f"{kind}.yaml"
    assert run("new", kind, key, "--solved").exit_code == 0
    assert run("new", kind, path).exit_code == 0
    text, solved = path.read_text(), key.read_text()
    data, answer = yaml.safe_load(text), yaml.safe_load(solved)
    assert data["equations"] is None and "answers" not in data  # nothing solved for them
    assert {k: v for k, v in data.items() if k not in ("equations",)} == {
        k: v for k, v in answer.items() if k not in ("equations", "answers")
    }  # the same scene as the key
    assert "# Your " in text and "one per line" in text
    assert not list(VALIDATOR.iter_errors(data))
    checked = run("check", path)
    needed = len(answer["equations"])
    assert checked.exit_code == 1  # not a pass: nothing is written yet
    assert f"no equations yet: write your {needed} independent" in checked.output
    assert {f.check for f in lint_file(path).findings} == {"no-equations", "no-answers"}
    # the student writes the key's equations under the comments: the file passes
    path.write_text(text + "".join(f"  - {e}\n" for e in answer["equations"]))
    assert run("check", path).exit_code == 0


def test_pre_commit_hooks_name_the_two_commands():
    hooks = {h["id"]: h for h in yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())}
    assert set(hooks) == {"fbdcheck-lint", "fbdcheck-check"}
    assert hooks["fbdcheck-lint"]["entry"].startswith("fbdcheck lint")
    assert hooks["fbdcheck-check"]["entry"].startswith("fbdcheck check")
    assert all(h["language"] == "python" and "yaml" in h["types"] for h in hooks.values())


def test_the_shipped_problem_set_lints_clean():
    result = run("lint", PROBLEMS, "--strict")
    assert result.exit_code == 0, result.output


def test_lint_text_is_wrapped_to_the_width_when_piped(tmp_path, monkeypatch):
    """Issue 19: piped lint text had lines of up to 555 characters."""
    monkeypatch.delenv("COLUMNS", raising=False)
    path = tmp_path / "p.yaml"
    path.write_text(CLEAN.replace("N = m*g*cos(beta)", "N = m*g*sin(beta)"))
    output = run("lint", path, "--format", "text").output
    lines = output.splitlines()
    assert "wrong" in output and len(lines) > 3
    assert all(len(line) <= 80 and line == line.rstrip() for line in lines), lines
    assert "\x1b[" not in output  # no colour into a pipe


@pytest.mark.parametrize(
    ("declared", "used"),
    [("β", "β"), ("β", "beta"), ("beta", "β")],
)
def test_a_greek_name_is_used_however_it_is_spelt(tmp_path, declared, used):
    """A new user's ladder with β, μ_A, μ_B: every one was "declared but never used"."""
    text = CLEAN.replace("beta: rad}", f"{declared}: rad}}").replace("sin(beta)", f"sin({used})")
    text = text.replace("cos(beta)", f"cos({used})")
    path = tmp_path / "key.yaml"
    path.write_text(text)
    assert "beta" not in text or declared == "beta" or used == "beta"
    assert [f.message for f in lint_file(path).findings] == []
    unused = tmp_path / "unused.yaml"
    unused.write_text(text.replace(f"{declared}: rad}}", f"{declared}: rad, μ_A: 1}}"))
    found = [f.message for f in lint_file(unused).findings if f.check == "unused-symbol"]
    assert found == ["'μ_A' is declared but never used"]


def test_an_invalid_files_checks_that_did_not_run_are_skipped_in_junit(tmp_path):
    """JUnit counted the sixteen checks an invalid file never ran as passed."""
    path = tmp_path / "bad.yaml"
    path.write_text("title: x\nbodies: [\n")
    result = run("lint", "--format", "junit", str(path))
    suite = ET.fromstring(result.output).find("testsuite")
    assert suite is not None
    cases = suite.findall("testcase")
    ran = [c for c in cases if c.find("skipped") is None]
    assert [c.get("name") for c in ran] == ["invalid"] and ran[0].find("failure") is not None
    assert len(cases) == len(REGISTRY) and suite.get("skipped") == str(len(REGISTRY) - 1)


def test_a_pipe_given_to_lint_is_refused_at_once(tmp_path):
    """``fbdcheck lint pipe.yaml`` said "no such file or folder", and read it again past
    the check until its time ran out: a pipe no one writes to is an empty file, at once."""
    import os

    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    (found,) = lint_file(fifo).findings
    assert found.check == "invalid" and "the file is empty" in found.message
