"""Bounded everything (issue 12): error output, aliases, scene sizes, settings, numbers.

Each test is structural (which error, where, how many), never a timing: a file
over a limit gets the located limit error instead of being built.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import fbdcheck
from fbdcheck import expressions, load
from fbdcheck.config import ConfigError, find_config
from fbdcheck.expressions import (
    ExpressionError,
    Namespace,
    parse_expression,
    parse_number,
)
from fbdcheck.load import (
    MAX_ERRORS,
    MAX_MESSAGE,
    MAX_NODES,
    MAX_NUMBER_DIGITS,
    MAX_TEXT,
    InputInvalid,
    SourceError,
    bounded,
    literal_error,
    parse_yaml,
    read_problem_file,
)
from fbdcheck.scene import LIMITS, build_scene
from tests.support import PROBLEMS, ROOT, problem_text

SMALL = problem_text("rolling-disk-icr")


def errors_of(text: str) -> list[SourceError]:
    """The errors of parsing and building ``text`` (which must be invalid)."""
    with pytest.raises(InputInvalid) as info:
        build_scene(parse_yaml(text))
    return info.value.errors


def many_points(n: int) -> str:
    """A pendulum rod with ``n`` points on it, a force at each of the first few."""
    lines = ["given: {m: kg, g: m/s^2, L: m}", "coordinates: {theta: rad}", "points:"]
    lines += [f"  P{i}: [{i}*L*sin(theta), -{i}*L*cos(theta)]" for i in range(n)]
    lines += ["bodies:", "  rod: {mass: m, center: P1, inertia: m*L^2/12, angle: theta}"]
    lines += ["forces:", "  pin: {body: rod, at: P0, vector: [X, Y]}", "unknowns: [X, Y]"]
    return "\n".join(lines) + "\n"


# 1. Error output is bounded -------------------------------------------------------


def test_an_aliased_long_key_repeated_as_a_duplicate_is_one_short_error():
    key = "k" * 5000
    text = f"a: &a {key}\nm:\n  first: 1\n" + "  *a : 1\n" * 150
    errs = errors_of(text)
    duplicates = [e for e in errs if "duplicate key" in e.message]
    assert len(duplicates) == 1  # the same error at the same place, reported once
    assert len(duplicates[0].message) < 200 and "…" in duplicates[0].message


def test_aliases_are_bounded_by_the_text_they_expand_to():
    # ten references to 200 KB of text: few nodes, but 2 MB of text once expanded
    text = f"title: &t {'x' * 200_000}\nequations: [{', '.join(['*t'] * 10)}]\n"
    assert len(text) < load.MAX_FILE_BYTES
    (err,) = errors_of(text)
    assert str(MAX_TEXT) in err.message and "alias" in err.message
    assert (err.line, err.column) == (1, 8)


def test_the_860_kb_duplicate_key_file_is_stopped_small(tmp_path):
    """The finding itself: 14,000 duplicate keys, each an alias of 860 KB of text."""
    path = tmp_path / "dup.yaml"
    path.write_text(f'a: &a "{"x" * 860_000}"\nm:\n' + "  *a : 1\n" * 14_000)
    with pytest.raises(InputInvalid) as info:
        read_problem_file(path)
    errs = info.value.errors
    assert len(errs) <= MAX_ERRORS + 1
    assert sum(len(e.message) for e in errs) < 10_000


def test_distinct_errors_are_capped_with_a_count_of_the_rest():
    text = SMALL + "".join(f"extra{i}: 1\n" for i in range(300))
    errs = errors_of(text)
    assert len(errs) == MAX_ERRORS + 1
    assert errs[-1].message == f"... and {300 - MAX_ERRORS} more errors (the first 50 are shown)"
    assert errs[-1].line == errs[-2].line + 1  # at the first error left out


def test_bounded_keeps_order_and_counts_earlier_caps():
    errs = [SourceError(i, 1, f"e{i}") for i in range(1, 61)]
    once = bounded(errs)
    assert [e.message for e in once[:3]] == ["e1", "e2", "e3"]
    twice = bounded([*once, SourceError(99, 1, "late")])
    assert twice[-1].message.startswith("... and 11 more errors")
    few = [SourceError(1, 1, "a"), SourceError(1, 1, "a"), SourceError(2, 1, "b")]
    assert bounded(few) == [SourceError(1, 1, "a"), SourceError(2, 1, "b")]


def test_every_message_is_cut_to_a_bounded_length():
    assert len(SourceError(1, 1, "x" * 10_000).message) == MAX_MESSAGE
    long_name = "P" * 3000
    errs = errors_of(SMALL.replace("at: P,", f"at: {long_name},", 1))
    (err,) = [e for e in errs if "is not a declared point" in e.message]
    assert len(err.message) < 300


# 2. Scene sizes are bounded -------------------------------------------------------


def test_two_thousand_points_on_one_body_is_a_located_limit_error():
    errs = errors_of(many_points(2000))
    (err,) = errs
    assert (err.line, err.column) == (3, 1)  # the points: key
    assert err.message == "points: has 2000 entries; the limit is 200 (docs/format.md, Limits)"


def test_points_at_the_limit_are_accepted():
    scene = build_scene(parse_yaml(many_points(LIMITS["points"])))
    assert len(scene.points) == LIMITS["points"]


def test_an_anchor_referenced_many_times_is_a_limit_error():
    equation = "  - &e N = m*g*cos(beta)\n"
    text = SMALL.replace("  - N = m*g*cos(beta)\n", equation + "  - *e\n" * 5000)
    (err,) = errors_of(text)
    assert err.message.startswith("equations: has 5003 entries; the limit is 200")
    assert err.line == SMALL.split("\n").index("equations:") + 1


def section(key: str, n: int) -> str:
    """A top-level section ``key`` with ``n`` entries (a mapping, or a list)."""
    if key in ("unknowns", "constraints", "equations"):
        return f"{key}:\n" + "".join(f"  - a{i}\n" for i in range(n))
    return f"{key}:\n" + "".join(f"  a{i}: 1\n" for i in range(n))


@pytest.mark.parametrize("key", [k for k in LIMITS if k != "rotations"])
def test_each_section_over_its_limit_is_reported_at_its_key(key):
    limit = LIMITS[key]
    bodies = "" if key == "bodies" else "bodies: {}\n"
    (err,) = errors_of("title: sizes\n" + section(key, limit + 1) + bodies)
    assert (err.line, err.column) == (2, 1)
    assert f"{key}: has {limit + 1} entries; the limit is {limit}" in err.message
    # at the limit, the section is built (its own errors, if any, but no limit error)
    try:
        build_scene(parse_yaml("title: sizes\n" + section(key, limit) + bodies))
    except InputInvalid as exc:
        assert not any("the limit is" in e.message for e in exc.errors)


def test_a_frame_with_too_many_rotations_is_reported():
    limit = LIMITS["rotations"]
    rotations = ", ".join(["[z, psi]"] * (limit + 1))
    text = SMALL.replace("bodies:", f"frames: {{B: {{rotations: [{rotations}]}}}}\nbodies:", 1)
    errs = errors_of(text)
    assert any(f"has {limit + 1} rotations; the limit is {limit}" in e.message for e in errs)


def test_many_misspelt_points_at_the_limits_give_capped_hinted_errors():
    n = LIMITS["points"]
    lines = ["given: {m: kg, g: m/s^2, L: m}", "coordinates: {theta: rad}", "points:"]
    lines += [f"  Point{i}: [{i}*L, 0]" for i in range(n)]
    lines += ["bodies:", "  rod: {mass: m, center: Point1}", "forces:"]
    lines += [f"  f{i}: {{body: rod, at: Pont{i}, vector: [0, g]}}" for i in range(n)]
    errs = errors_of("\n".join(lines) + "\n")
    assert len(errs) == MAX_ERRORS + 1
    assert "did you mean 'Point0'?" in errs[0].message
    assert errs[-1].message.startswith(f"... and {n - MAX_ERRORS} more errors")


def test_the_alias_node_count_still_holds():
    lines = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 6):
        refs = ", ".join([f"*{chr(96 + i)}"] * 10)
        lines.append(f"{chr(97 + i)}: &{chr(97 + i)} [{refs}]")
    with pytest.raises(InputInvalid) as info:
        parse_yaml("\n".join(lines) + "\n")
    assert str(MAX_NODES) in info.value.errors[0].message


def test_every_shipped_problem_is_within_every_limit():
    for path in sorted(PROBLEMS.glob("*.yaml")):
        build_scene(read_problem_file(path))  # raises on a limit error


def limits_table() -> dict[str, int]:
    """The Limits table of docs/format.md: its first column -> its value."""
    text = (ROOT / "docs" / "format.md").read_text()
    part = text.split("\n## Limits\n", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| (.+?) \| ([\d,]+) \|", part, re.M)
    return {name.strip("`"): int(value.replace(",", "")) for name, value in rows}


def test_the_docs_limits_table_has_the_numbers_the_code_uses():
    table = limits_table()
    code = {
        **LIMITS,
        "file size": load.MAX_FILE_BYTES,
        "YAML nodes": load.MAX_NODES,
        "text": load.MAX_TEXT,
        "errors shown": load.MAX_ERRORS,
        "quoted value": load.MAX_QUOTE,
        "expression length": expressions.MAX_LENGTH,
        "operations": expressions.MAX_OPERATIONS,
        "nesting": expressions.MAX_DEPTH,
        "exponent": expressions.MAX_EXPONENT,
        "number digits": load.MAX_NUMBER_DIGITS,
        "power digits": expressions.MAX_RESULT_DIGITS,
        "value digits": expressions.MAX_VALUE_DIGITS,
        "exponential": expressions.MAX_EXP_ARGUMENT,
        "number conversion": fbdcheck.MAX_DIGITS,
    }
    assert table == code


# 3. Settings are checked ----------------------------------------------------------


@pytest.mark.parametrize(
    "value",
    [".nan", "-1", "0", ".inf", "-.inf", "true", "false", "'5'", "0.01", "1.0e+12", "[5]", "null"],
)
def test_a_time_limit_that_is_not_a_positive_finite_number_is_a_located_error(tmp_path, value):
    (tmp_path / ".fbdcheck.yaml").write_text(f"check: exact\ntime_limit: {value}\n")
    with pytest.raises(ConfigError) as info:
        find_config(tmp_path)
    message = str(info.value)
    assert message.startswith(f"{tmp_path / '.fbdcheck.yaml'}:2:13: time_limit must be")
    assert "from 0.1 to 86400" in message


@pytest.mark.parametrize("value", ["5", "0.5", "86400", "2.5e+1"])
def test_a_good_time_limit_is_kept(tmp_path, value):
    (tmp_path / ".fbdcheck.yaml").write_text(f"time_limit: {value}\n")
    assert find_config(tmp_path).get("time_limit", None) == float(value)


@pytest.mark.parametrize("value", ["nan", "inf", "true", "0", "-3"])
def test_pyproject_time_limits_are_checked_too(tmp_path, value):
    (tmp_path / "pyproject.toml").write_text(
        f"[project]\nname = 'x'\n\n[tool.fbdcheck]\nstrict = true\ntime-limit = {value}\n"
    )
    with pytest.raises(ConfigError, match=r"pyproject.toml:6:1: time_limit must be"):
        find_config(tmp_path)


@pytest.mark.parametrize(
    ("setting", "expected"),
    [
        ("seed: " + "1" * 5000, ":1:7: seed"),  # too large to read, or too long
        ("seed: " + "1" * 100_001, ":1:7: seed: the number is too large to read"),
        ("seed: " + "1" * 200, ":1:7: seed must have at most 100 characters"),
        ("seed: true", ":1:7: seed must be a string or a whole number"),
        ("seed: .nan", ":1:7: seed must be a string or a whole number"),
        ("strict: maybe", ":1:9: strict must be true or false"),
        ("format: xml", ":1:9: format must be one of text, parsable"),
        ("check: 3", ":1:8: check must be one of fast, exact, proof"),
        ("stric: true", ":1:8: unknown setting 'stric'"),
    ],
)
def test_every_other_setting_is_checked_where_it_is_written(tmp_path, setting, expected):
    (tmp_path / ".fbdcheck.yaml").write_text(setting + "\n")
    with pytest.raises(ConfigError, match=re.escape(expected)):
        find_config(tmp_path)


def test_good_settings_are_kept(tmp_path):
    (tmp_path / ".fbdcheck.yaml").write_text(
        "check: fast\ntime_limit: 2\nseed: 7\nstrict: yes\nformat: json\npatterns: ['*.yml']\n"
    )
    config = find_config(tmp_path)
    assert config.values == {
        "check": "fast",
        "time_limit": 2,
        "seed": "7",
        "strict": True,
        "format": "json",
        "patterns": ["*.yml"],
    }


@pytest.mark.parametrize("name", ["text", "parsable", "github", "junit", "json", "pdf", "yaml"])
def test_the_settings_accept_exactly_the_registered_lint_formats(tmp_path, name):
    from fbdcheck.lint.formats import FORMATS

    (tmp_path / ".fbdcheck.yaml").write_text(f"format: {name}\n")
    if name in FORMATS:
        assert find_config(tmp_path).get("format", None) == name
    else:
        with pytest.raises(ConfigError, match=":1:9: format must be one of"):
            find_config(tmp_path)


# 4. Numbers are bounded by digits -------------------------------------------------


@pytest.mark.parametrize(
    "text",
    ["1e401", "1e-401", "1e" + "9" * 5000, "9" * 401, "0." + "1" * 401, "1/" + "9" * 401],
)
def test_an_oversized_literal_is_an_error_not_a_crash(text):
    assert literal_error(text) is not None
    if "/" not in text:
        with pytest.raises(ExpressionError, match="number too large"):
            parse_number(text, 7)


@pytest.mark.parametrize("text", ["1e400", "9" * 400, "0.5", "1/3", "2.5e-3", "x", "free", ""])
def test_numbers_within_the_bound_and_words_are_fine(text):
    assert literal_error(text) is None


def test_a_literal_error_in_an_expression_is_located():
    ns = Namespace(given={"m"})
    with pytest.raises(ExpressionError) as info:
        parse_expression("m + 2e999", ns)
    assert info.value.offset == 4 and str(MAX_NUMBER_DIGITS) in info.value.message
    assert parse_expression("2e3*m", ns) == 2000 * ns.symbol("m")


def test_a_huge_rubric_number_is_a_located_scene_error():
    errs = errors_of(SMALL + "rubric: {force: 1e5000, partial: {sign: 0.5}}\n")
    (err,) = errs
    assert err.line == SMALL.count("\n") + 1 and "exponent of 1e5000" in err.message
    assert build_scene(parse_yaml(SMALL + "rubric: {force: 2, partial: {sign: 0.5}}\n"))


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e999", "1" * 500])
def test_a_draw_value_must_be_a_finite_number(value):
    (err,) = errors_of(SMALL + f"draw: {{x: {value}}}\n")
    assert "must be a finite number" in err.message


def test_a_plain_draw_value_is_kept():
    scene = build_scene(parse_yaml(SMALL + "draw: {x: 1.5, theta: -2e-1}\n"))
    assert {k: v.text for k, v in scene.draw.items()} == {"x": "1.5", "theta": "-2e-1"}


def test_a_shipped_problem_checks_as_before(check_yaml):
    assert check_yaml(SMALL).status == "pass"
    assert Path(PROBLEMS / "rolling-disk-icr.yaml").read_text() == SMALL
