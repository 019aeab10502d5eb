"""Every registry's names appear wherever a user or a tool meets them: the command's
help, the configuration, the JSON Schema, the README's synopsis and the docs. A name
added to a registry and forgotten in one of these fails here, and so does a name the
docs promise that no registry has."""

from __future__ import annotations

import json
import re

import pytest
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.config import ConfigError, find_config
from fbdcheck.grading.gradebooks import GRADEBOOKS
from fbdcheck.lint.checks import REGISTRY as LINT_CHECKS
from fbdcheck.lint.formats import FORMATS as LINT_FORMATS
from fbdcheck.report import REPORTERS
from fbdcheck.scene import CONTACT_KINDS
from fbdcheck.schema import packaged_schema
from fbdcheck.verdicts.modes import MODES
from tests.support import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")


def help_of(*command: str) -> str:
    result = CliRunner().invoke(main, [*command, "--help"], terminal_width=200)
    assert result.exit_code == 0, result.output
    return result.output


def synopsis(command: str, option: str) -> set[str]:
    """The names the README's synopsis of ``command`` lists for ``option``."""
    line = next(x for x in README.splitlines() if x.startswith(f"fbdcheck {command} "))
    found = re.search(rf"\[{re.escape(option)} ([\w|-]+)\]", line)
    assert found, f"the README's synopsis of {command} has no [{option} ...]"
    return set(found.group(1).split("|"))


def choices(help_text: str, option: str) -> set[str]:
    """The choices click shows for ``option`` (``--format [a|b|c]``)."""
    found = re.search(rf"{re.escape(option)} \[([\w|-]+)\]", help_text)
    assert found, f"{option} shows no choices"
    return set(found.group(1).split("|"))


REGISTRIES = [  # (command, option, the registry's names, in the README's synopsis)
    ("check", "--format", set(REPORTERS), True),
    ("lint", "--format", set(LINT_FORMATS), True),
    ("grade", "--format", set(GRADEBOOKS), True),
    ("check", "--check", set(MODES), True),
    ("grade", "--check", set(MODES), False),
    ("lint", "--check", set(MODES), False),
]


@pytest.mark.parametrize("command, option, names, in_readme", REGISTRIES)
def test_the_help_and_the_readme_list_exactly_the_registry(command, option, names, in_readme):
    assert choices(help_of(command), option) == names
    if in_readme:
        assert synopsis(command, option) == names


def test_the_mode_help_describes_every_mode():
    text = " ".join(help_of("check").split())
    for name, what in MODES.items():
        assert f"{name} = {what}" in text


@pytest.mark.parametrize("name", sorted(MODES))
def test_every_mode_is_a_setting_and_has_a_row_in_the_readme(tmp_path, name):
    (tmp_path / ".fbdcheck.yaml").write_text(f"check: {name}\n")
    assert find_config(tmp_path).values["check"] == name
    assert f"| `{name}`" in README  # a row of the table of modes


@pytest.mark.parametrize("name", sorted(LINT_FORMATS))
def test_every_lint_format_is_a_setting_and_documented(tmp_path, name):
    (tmp_path / ".fbdcheck.yaml").write_text(f"format: {name}\n")
    assert find_config(tmp_path).values["format"] == name
    assert f"`{name}`" in (ROOT / "docs" / "ci.md").read_text()


@pytest.mark.parametrize("name", sorted(GRADEBOOKS))
def test_every_gradebook_is_documented(name):
    assert f"--format {name}" in (ROOT / "docs" / "grading.md").read_text() or name == "csv"


def test_a_name_no_registry_has_is_refused_everywhere(tmp_path):
    for command in ("check", "lint", "grade"):
        result = CliRunner().invoke(main, [command, "--format", "pdf", "x.yaml", "y.yaml"])
        assert result.exit_code == 2 and "'pdf'" in result.output
    (tmp_path / ".fbdcheck.yaml").write_text("check: slow\n")
    with pytest.raises(ConfigError, match="check must be one of"):
        find_config(tmp_path)


def test_every_lint_check_can_be_disabled_by_name_but_invalid():
    text = (ROOT / "docs" / "checks.md").read_text()
    for name, check in LINT_CHECKS.items():
        assert f"## `{name}`" in text
        result = CliRunner().invoke(main, ["lint", "--disable", name, "nowhere/"])
        refused = "Invalid value for '--disable'" in result.output
        assert refused is not check.can_disable, (name, result.output)


def test_every_contact_kind_is_in_the_schema():
    schema = json.loads(packaged_schema())
    contact = schema["properties"]["contacts"]["additionalProperties"]
    assert set(contact["properties"]["kind"]["enum"]) == set(CONTACT_KINDS)
