"""Issue 19: what a student reads never leans on one course's notes. "EQ 7", "notes §1.0",
"TABLE 1" and "squares away" meant nothing to a student of another course (the notes are
not shipped): each formula is named and written out in the message, or explained in
docs/physics.md, which the user-facing docs link to."""

from __future__ import annotations

import ast
import re

import pytest

from tests.support import ROOT

NOTES_WORDS = re.compile(
    r"\bEQ ?\d|\bnotes,? (EQ|§|TABLE)|TABLE 1|squares? away|squared away"
    r"|(?<!design\.md )(?<!design\.md\) )§ ?\d"  # docs/design.md §6 is this project's
)
SOURCE = ROOT / "src" / "fbdcheck"
USER_DOCS = [
    "README.md",
    *(
        f"docs/{n}"
        for n in ("format.md", "feedback.md", "grading.md", "ci.md", "checks.md", "pictures.md")
    ),
]


def docstring_nodes(tree: ast.AST) -> set[int]:
    """The ids of the string constants that are docstrings."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                out.add(id(body[0].value))
    return out


def user_strings(path):
    """The string constants of ``path`` a user may read: every one but the docstrings —
    and the docstrings too in feedback/ and of lint's checks, which are published
    (docs/feedback.md, docs/checks.md)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    published = path.parent.name == "feedback" or path.name == "checks.py"  # docs/*.md
    skip = set() if published else docstring_nodes(tree)
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in skip:
            yield node.lineno, node.value


@pytest.mark.parametrize("path", sorted(SOURCE.rglob("*.py")), ids=lambda p: p.name)
def test_messages_do_not_cite_the_course_notes(path):
    cited = [(line, s) for line, s in user_strings(path) if NOTES_WORDS.search(s)]
    assert not cited, f"{path.relative_to(ROOT)}: {cited}"


@pytest.mark.parametrize("name", USER_DOCS)
def test_user_docs_explain_or_link_instead_of_citing_the_notes(name):
    text = (ROOT / name).read_text(encoding="utf-8")
    cited = [text[max(m.start() - 40, 0) : m.end() + 20] for m in NOTES_WORDS.finditer(text)]
    assert not cited, name


def test_the_physics_page_explains_each_formula_a_message_names():
    page = (ROOT / "docs" / "physics.md").read_text(encoding="utf-8")
    sections = {m.lower() for m in re.findall(r"^## (.+)$", page, re.M)}
    named = set()
    for path in (SOURCE / "feedback").glob("*.py"):
        for _, s in user_strings(path):
            named |= {m.lower() for m in re.findall(r"docs/physics\.md, ([a-z ]+)\)", s)}
    assert named and named <= sections, named - sections
