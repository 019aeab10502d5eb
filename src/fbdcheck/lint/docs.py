"""docs/checks.md, made from the checks' own docstrings: ``python -m fbdcheck.lint.docs``."""

from __future__ import annotations

import sys
import textwrap

from .checks import REGISTRY

HEAD = """# The checks of `fbdcheck lint`

Generated from the checks' docstrings by `python -m fbdcheck.lint.docs > docs/checks.md`
(a test keeps this file in step). Each check has an id and a default level; `--strict`
makes every warning an error. A file silences checks for itself with

```yaml
lint: {disable: [unused-symbol]}
```

and `.fbdcheck.yaml` (or `[tool.fbdcheck]` in `pyproject.toml`) can switch one off for a
whole problem set with `disable: [modeline]` (docs/ci.md).

| id | level |
|---|---|
"""


def checks_markdown() -> str:
    rows = "".join(f"| [`{c.id}`](#{c.id}) | {c.level} |\n" for c in REGISTRY.values())
    sections = "".join(
        f"\n## `{c.id}`\n\n*{c.level}*\n\n{textwrap.fill(' '.join(c.doc.split()), 88)}\n"
        for c in REGISTRY.values()
    )
    return HEAD + rows + sections


if __name__ == "__main__":
    sys.stdout.write(checks_markdown())
