"""Starter problems for ``fbdcheck new``: a student's skeleton, or the instructor's key.

Each kind is one solved, checked file in ``templates/``; the skeleton is that file with
its ``equations:`` and ``answers:`` taken out and comments saying what goes there, so
the two cannot drift apart.

>>> text = starter("particle")
>>> "equations:" in text and "- mu*N" not in text  # the scene, not the solution
True
>>> "m*x'' = m*g*sin(beta) - mu*N" in starter("particle", solved=True)
True
"""

from __future__ import annotations

KINDS = ("particle", "rolling-body", "pendulum", "two-bodies", "beam", "truss", "impact")
"""What ``fbdcheck new`` writes: the common problems of a first course."""

_DYNAMICS = """\
# Your equations of motion, one per line below (each a "- left = right" item):
#   forces along each axis for every body, sum F = m*a_C, and moments about the
#   point named in moments:, sum M = I*alpha (+ m * r x a_C away from the centre).
#   Write x'' for a second derivative, theta' for a first, * for every product.
# `fbdcheck FILE` says how many independent equations you need, and checks each.
equations:
#  - ... = ...
"""

_STATICS = """\
# Your equilibrium equations, one per line below (each a "- left = right" item):
#   sum F = 0 along each axis for every body (every joint of a truss), and
#   sum M = 0 about the point named in moments:. Write * for every product.
# `fbdcheck FILE` says how many independent equations you need, and checks each.
equations:
#  - ... = 0
"""

_IMPACT = """\
# Your impulse-momentum equations, one per line below (each a "- left = right" item):
#   over the instant of the impact, momentum (and angular momentum about a point)
#   before plus impulses = after; only impulses act (no weights).
# `fbdcheck FILE` says how many independent equations you need, and checks each.
equations:
#  - ... = ...
"""

_ANSWERS = """\
# Optional: the quantities asked for, as your equations give them; each is checked.
# answers:
#   {quantity}: ...
"""


def starter(kind: str, solved: bool = False) -> str:
    """The text of a starter problem of ``kind`` (one of :data:`KINDS`)."""
    if kind not in KINDS:
        raise ValueError(f"no starter {kind!r}: the kinds are {', '.join(KINDS)}")
    from importlib import resources

    from .schema import SCHEMA_FILE  # the command line lists KINDS without the scene

    template = resources.files("fbdcheck").joinpath("templates").joinpath(f"{kind}.yaml")
    text = template.read_text(encoding="utf-8").replace("{schema}", SCHEMA_FILE)
    return text if solved else skeleton(text)


def skeleton(solved: str) -> str:
    """``solved`` with its equations and answers replaced by comments saying what goes
    there (the scene — bodies, points, forces, unknowns — is kept)."""
    lines = solved.splitlines(keepends=True)
    start = next(i for i, line in enumerate(lines) if line.startswith("equations:"))
    after = [i for i, line in enumerate(lines) if line.startswith("answers:")]
    quantity = "x''"
    if after:
        first = lines[after[0] + 1].strip()
        quantity = first.split(":", 1)[0] if ":" in first else quantity
    scene = "".join(lines[:start])
    if "\nimpact:" in scene:
        guide = _IMPACT
    elif "\ncoordinates:" in scene:
        guide = _DYNAMICS
    else:
        guide = _STATICS
    return scene + guide + _ANSWERS.replace("{quantity}", quantity)
