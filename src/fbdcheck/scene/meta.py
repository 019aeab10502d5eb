"""Section readers for what is about the file rather than the physics: its title, the
student, a key's rubric and feedback levels, the configuration drawn and the lint checks
silenced."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..load import Mapping, Scalar, cut, quote
from .nodes import did_you_mean, finite_number
from .objects import Scene
from .references import SceneReader

if TYPE_CHECKING:
    from .sections import Section

FEEDBACK_LEVELS = ("verdict", "hint", "full")
"""What a student is shown, least first (feedback.levels; docs/feedback.md)."""
FEEDBACK_PARTS = ("equations", "answers", "diagram")
"""The parts of a report a key's ``feedback:`` may set a level for."""


def read_title(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``title:``, any single value (anything else is ignored)."""
    title = root.get(section.name)
    if isinstance(title, Scalar):
        scene.title = title.text


def read_student(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``student:``, who submitted the file (batch grading)."""
    scene.student = r.scalar(root.get(section.name), section.name)


def read_rubric(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``rubric:``, a key's points per part; its numbers readable (grading checks the rest)."""
    scene.rubric = r.mapping(root.get(section.name), section.name)
    if scene.rubric is not None:
        r.keys(scene.rubric, section.keys, section.name)
        r.literals(scene.rubric)


def read_feedback(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``feedback:``, a key's feedback level for ``fbdcheck grade``: one level for every
    part (``feedback: hint``), or one per part (``feedback: {answers: verdict}``)."""
    node = root.get(section.name)
    if node is None:
        return
    if isinstance(node, Scalar):
        level = _level(r, node, section.name)
        if level is not None:
            scene.feedback = level
        return
    levels = r.mapping(node, f"{section.name} (a level, or a level per part)")
    if levels is None:
        return
    r.keys(levels, section.keys, section.name)
    chosen: dict[str, str] = {}
    for key, value in levels.entries:
        if key.text in section.keys:
            scalar = r.scalar(value, f"{section.name} {key.text}")
            level = _level(r, scalar, f"{section.name} {key.text}") if scalar else None
            if level is not None:
                chosen[key.text] = level
    scene.feedback = chosen


def _level(r: SceneReader, node: Scalar, what: str) -> str | None:
    """The feedback level ``node`` names, or None (an error saying which there are)."""
    if node.text in FEEDBACK_LEVELS and node.kind != "null":
        return node.text
    r.error(
        node,
        f"{what} must be one of {', '.join(FEEDBACK_LEVELS)}, not {quote(node.text)}"
        + did_you_mean(node.text.lower(), FEEDBACK_LEVELS),
    )
    return None


def read_draw(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``draw: {name: number}``, the configuration drawn; each value a finite number."""
    for key, value in r.entries(root.get(section.name), section.name):
        number = r.scalar(value, f"draw {cut(key.text)}")
        if number is None:
            continue
        if not finite_number(number.text):
            r.error(
                number,
                f"draw: {cut(key.text)} must be a finite number, not {quote(number.text)}",
            )
            continue
        scene.draw[key.text] = number


def read_lint(r: SceneReader, section: Section, root: Mapping, scene: Scene) -> None:
    """``lint: {disable: [ids]}``, the lint checks silenced in this file."""
    lint = r.keyed(root.get(section.name), section.keys, section.name)
    if lint is None:
        return
    for item in r.sequence(lint.get("disable"), "lint disable"):
        if (s := r.scalar(item, "a check id")) is not None:
            scene.lint_disable.append(s)
