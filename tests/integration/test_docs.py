"""The examples in the docstrings run, and the docs stay in step with the code."""

import doctest
import importlib
import pkgutil
import re

import pytest

import fbdcheck
from fbdcheck.scene import (
    BODY_KEYS,
    CONTACT_KEYS,
    COUPLE_KEYS,
    FEEDBACK_KEYS,
    FORCE_KEYS,
    FRAME_KEYS,
    FRICTION_KEYS,
    GIVEN_KEYS,
    LINT_KEYS,
    RUBRIC_KEYS,
    SPRING_KEYS,
    TOP_LEVEL_KEYS,
    VECTOR_KEYS,
)
from tests.support import ROOT

MODULES = [m.name for m in pkgutil.walk_packages(fbdcheck.__path__, "fbdcheck.")]


@pytest.mark.parametrize("name", [m for m in MODULES if not m.endswith("__main__")])
def test_docstring_examples(name):
    failures, _ = doctest.testmod(importlib.import_module(name))
    assert failures == 0


def test_format_reference_documents_every_key_with_an_example():
    text = (ROOT / "docs" / "format.md").read_text()
    for key in (
        *TOP_LEVEL_KEYS,
        *BODY_KEYS,
        *FORCE_KEYS,
        *COUPLE_KEYS,
        *GIVEN_KEYS,
        *SPRING_KEYS,
        *FRAME_KEYS,
        *CONTACT_KEYS,
        *FRICTION_KEYS,
        *VECTOR_KEYS,
        *RUBRIC_KEYS,
        *LINT_KEYS,
        *FEEDBACK_KEYS,
    ):
        assert re.search(rf"^#+ .*`{re.escape(key)}`", text, re.M), f"no section for {key}"
        assert re.search(rf"^\s*-?\s*{re.escape(key)}:", text, re.M), f"no example of {key}:"


def test_readme_opens_with_the_two_commands():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```(?:sh|bash|console)\n(.*?)```", readme, re.S)
    assert "fbdcheck problems/" in blocks[0]
    assert "pip install" in blocks[1] and ".[test]" in blocks[1] and "pytest" in blocks[1]


def test_feedback_doc_has_every_diagnosis_kind_with_an_example():
    from fbdcheck.feedback.wording import KINDS
    from fbdcheck.key.diagram import DIAGRAM_KINDS

    text = (ROOT / "docs" / "feedback.md").read_text()
    for kind in KINDS:
        assert f"### `{kind}`" in text, kind
        section = text.split(f"### `{kind}`", 1)[1].split("\n### ", 1)[0]
        assert ">" in section or '"' in section, f"{kind}: no example message"
    for kind in DIAGRAM_KINDS:
        assert f"| `{kind}` |" in text, kind


def load_regenerate():
    import importlib.util

    spec = importlib.util.spec_from_file_location("regenerate", ROOT / "tools" / "regenerate.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_regenerate_check_finds_a_stale_file_and_writes_nothing(monkeypatch, capsys):
    regenerate = load_regenerate()
    before = (ROOT / "docs" / "checks.md").read_text()
    monkeypatch.setattr(regenerate, "GENERATED", {"docs/checks.md": lambda: before + "stale\n"})
    assert regenerate.main(["--check"]) == 1
    assert "docs/checks.md" in capsys.readouterr().err
    assert (ROOT / "docs" / "checks.md").read_text() == before
    monkeypatch.setattr(regenerate, "GENERATED", {"docs/checks.md": regenerate.checks_md})
    assert regenerate.main(["--check"]) == 0  # the real generator: the file is current


def test_every_design_section_the_code_cites_exists():
    """The code and the docs cite docs/design.md §N; each N is a section there, and no
    citation points at the brief outside the repository."""
    import re

    design = (ROOT / "docs" / "design.md").read_text()
    sections = set(re.findall(r"^## (\d+)\. ", design, re.MULTILINE))
    sources = [*(ROOT / "src").rglob("*.py"), ROOT / "README.md", *(ROOT / "docs").glob("*.md")]
    cited = {}
    for path in sources:
        text = path.read_text()
        assert "DESIGN.md" not in text and "DESIGN §" not in text, path
        for n in re.findall(r"design\.md §(\d+)", text):
            cited.setdefault(n, path)
    assert cited, "nothing cites docs/design.md"
    missing = {n: str(p) for n, p in cited.items() if n not in sections}
    assert not missing
