"""The equivalence tests ``--check`` chooses from (one registry; docs/design.md §4).

Read by the command line, the configuration (``check:``), the JSON output and
the docs; :class:`~fbdcheck.verdicts.judge.Judge` accepts exactly these names.
"""

from __future__ import annotations

MODES: dict[str, str] = {
    "fast": "float64 at random points",
    "exact": "rank tests modulo a 63-bit prime",
    "proof": "exact, then a symbolic certificate for each correct equation",
}
"""Each mode's name and what it does, in the order of cost."""

DEFAULT_MODE = "exact"
