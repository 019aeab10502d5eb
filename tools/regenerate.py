"""Every generated file of the repository, made afresh by one command.

    python tools/regenerate.py          # rewrite the files that are stale
    python tools/regenerate.py --check  # CI: list the stale ones, exit 1 if any

The generated files and what makes each:

- ``docs/checks.md``: the lint checks' docstrings (``fbdcheck.lint.docs``);
- ``docs/feedback.md``: its marked regions, from the diagnosis kinds' docstrings
  (``fbdcheck.feedback.docs``);
- ``src/fbdcheck/fbd.schema.json``: the JSON Schema, from the scene's section table and
  the key descriptions in ``docs/format.md`` (``fbdcheck.schema``);
- ``benchmarks/corpus/cases.json``: the labelled equivalence corpus
  (``benchmarks/corpus.py``; slow: a minute or so);
- ``docs/img/*.svg``: the pictures docs/pictures.md shows (``fbdcheck.drawing``), and
  the picture of what a student's diagram lacks against the key (``difference.svg``).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def checks_md() -> str:
    from fbdcheck.lint.docs import checks_markdown

    return checks_markdown()


def feedback_md() -> str:
    from fbdcheck.feedback.docs import feedback_markdown

    return feedback_markdown((ROOT / "docs" / "feedback.md").read_text(encoding="utf-8"))


def schema_json() -> str:
    from fbdcheck.schema import build_schema, schema_text

    return schema_text(build_schema((ROOT / "docs" / "format.md").read_text(encoding="utf-8")))


def corpus_json() -> str:
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from corpus import generate

    cases, _ = generate()
    return json.dumps(cases, indent=1) + "\n"


PICTURES = {  # docs/img/NAME.svg: the problem drawn, and how
    "rolling-disk-icr": ("rolling-disk-icr", False),
    "driven-wheel": ("driven-wheel", False),
    "cart-pendulum": ("cart-pendulum", False),
    "cart-pendulum-system": ("cart-pendulum", True),
    "atwood-massive-pulley": ("atwood-massive-pulley", False),
    "coin-rolling-3d": ("coin-rolling-3d", False),
}


def picture(problem: str, system: bool) -> Callable[[], str]:
    def make() -> str:
        from fbdcheck.derivation import derive_file
        from fbdcheck.drawing import draw_svg

        _, judge = derive_file(ROOT / "problems" / f"{problem}.yaml", 5.0, "0", "exact")
        assert judge is not None
        return draw_svg(judge.mech.model, system=system, seconds=None)

    return make


DIFFERENCE = (  # docs/img/difference.svg: a student's rolling disk against the key
    ("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""),
    ("[0, N]", "[0, -N]"),
    ("weight:   {body: disk, at: C", "weight:   {body: disk, at: P"),
)


def difference_picture() -> str:
    import tempfile

    from fbdcheck.check import check_file
    from fbdcheck.derivation import load_key
    from fbdcheck.drawing import draw_svg

    key = ROOT / "problems" / "rolling-disk-icr.yaml"
    text = key.read_text(encoding="utf-8")
    for old, new in DIFFERENCE:
        text = text.replace(old, new)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "student.yaml"
        path.write_text(text, encoding="utf-8")
        result = check_file(path, key=load_key(key))
    assert result.model is not None and result.key is not None
    return draw_svg(result.model, differences=result.key.marks, seconds=None)


GENERATED: dict[str, Callable[[], str]] = {
    "docs/checks.md": checks_md,
    "docs/feedback.md": feedback_md,
    "src/fbdcheck/fbd.schema.json": schema_json,
    "benchmarks/corpus/cases.json": corpus_json,
    **{f"docs/img/{name}.svg": picture(*how) for name, how in PICTURES.items()},
    "docs/img/difference.svg": difference_picture,
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only say which files are stale")
    parser.add_argument("--skip", action="append", default=[], help="a file to leave alone")
    args = parser.parse_args(argv)
    stale = []
    for name, make in GENERATED.items():
        if name in args.skip:
            continue
        path = ROOT / name
        text = make()
        if path.exists() and path.read_text(encoding="utf-8") == text:
            continue
        stale.append(name)
        if not args.check:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {name}")
    if args.check and stale:
        print("stale (run python tools/regenerate.py):", ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
