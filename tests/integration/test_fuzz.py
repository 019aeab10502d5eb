"""Fuzzing (issue 6): 10,000 generated and mutated files through loading and checking.

No input may raise: every file is checked (pass or fail) or rejected as invalid
with each error at a line and column inside the file.
"""

import string
import tempfile
from pathlib import Path

from hypothesis import example, given, settings
from hypothesis import strategies as st

from fbdcheck.check import check_file
from fbdcheck.scene import BODY_KEYS, FORCE_KEYS, TOP_LEVEL_KEYS
from tests.support import PROBLEMS

SOURCES = [p.read_text() for p in sorted(PROBLEMS.glob("*.yaml"))]
TOKENS = [
    ":",
    "-",
    "[",
    "]",
    "{",
    "}",
    "'",
    '"',
    "&a",
    "*a",
    "!!str",
    "!x",
    "\n",
    "  ",
    "\t",
    "=",
    "^",
    "**",
    "''",
    "'",
    "(",
    ")",
    "sin(",
    "9^9",
    "1e308",
    "1e-9",
    "0",
    "0.1",
    "-1",
    "θ",
    "#",
    "ICR",
    "C",
    "P",
    "N",
    "x",
    "theta''",
    "/0",
    "yes",
    "on",
    "null",
    "~",
    "\\",
    "é",
    "\x00",
    "..",
    "between: [disk, disk]",
    "at: Q",
    "body: nobody",
]
FOLDER = Path(tempfile.mkdtemp(prefix="fbdcheck-fuzz-"))


def check_text(text: str) -> None:
    path = FOLDER / "fuzz.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    result = check_file(path, time_limit=1)
    assert result.status in ("pass", "fail", "invalid")
    if result.status == "invalid":
        lines = text.count("\n") + 2
        assert result.errors
        for e in result.errors:
            assert 1 <= e.line <= lines and e.column >= 1 and e.message, e


@st.composite
def mutated(draw) -> str:
    """A shipped problem with a few edits: tokens inserted, spans deleted, lines moved."""
    text = draw(st.sampled_from(SOURCES))
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["insert", "delete", "duplicate", "drop", "swap", "replace"]))
        lines = text.split("\n")
        if op == "insert":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(st.sampled_from(TOKENS)) + text[at:]
        elif op == "delete":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + text[at + draw(st.integers(1, 12)) :]
        elif op == "replace":
            at = draw(st.integers(0, len(text)))
            text = text[:at] + draw(st.text(string.printable, max_size=6)) + text[at + 1 :]
        else:
            i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
            if op == "duplicate":
                lines.insert(i, lines[j])
            elif op == "drop":
                del lines[i]
            else:
                lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
    return text


SCALARS = st.one_of(
    st.sampled_from(["m", "x", "0", "1.5", "m*g", "theta''", "C", "P", "disk", "[0, N]", "yes"]),
    st.text(string.ascii_letters + string.digits + "*+-/^()'_ ", max_size=12),
    st.integers(-5, 5).map(str),
)
KEYS = st.sampled_from([*TOP_LEVEL_KEYS, *BODY_KEYS, *FORCE_KEYS, "disk", "C", "weight", "x"])


def yaml_of(value, indent: int = 0) -> str:
    pad = "  " * indent
    if isinstance(value, dict):
        return "".join(
            f"{pad}{k}:\n{yaml_of(v, indent + 1)}"
            if isinstance(v, dict | list) and v
            else f"{pad}{k}: {yaml_of(v).strip() or '{}'}\n"
            for k, v in value.items()
        )
    if isinstance(value, list):
        return "".join(f"{pad}- {yaml_of(v, indent + 1).strip() or '[]'}\n" for v in value)
    return f"{pad}{value}\n"


GENERATED = st.recursive(
    SCALARS,
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(KEYS, inner, max_size=5)),
    max_leaves=20,
).map(lambda v: yaml_of(v if isinstance(v, dict) else {"title": "t", "bodies": v}))

FUZZ = settings()  # the profile's (tests/conftest.py): 150 examples by default, 5000 in CI


TOP = (PROBLEMS / "spinning-top.yaml").read_text()


@FUZZ
@given(mutated())
@example(TOP.replace("components: [0, 0, l]", "components: [(0, 0, l]"))  # found by the fuzzer
def test_mutated_problems_never_raise(text):
    check_text(text)


@FUZZ
@given(GENERATED)
@example("draw:\n  title: 0\n")  # found by the fuzzer
def test_generated_documents_never_raise(text):
    check_text(text)
