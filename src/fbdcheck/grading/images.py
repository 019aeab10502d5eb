"""A graded submission's free-body diagram, as the image an LMS shows beside the feedback
(PrairieLearn's ``images``: ``{"label": …, "url": "data:image/svg+xml;base64,…"}``).

The picture is what ``fbdcheck draw`` makes of the student's file (an SVG: no dependency,
a few kilobytes). It is an extra: whatever it costs, it never costs the grade. A picture
that cannot be drawn (a :class:`~fbdcheck.drawing.DrawError`, or any other exception),
one over :data:`MAX_SVG_BYTES`, or one that would take longer than :data:`DIAGRAM_SECONDS`
or than the time left before the submission's hard limit (less :data:`MARGIN`) is simply
left out. Running out of time is not the file's fault, so an answer that lost its picture
so is not stored (``late``: graded again next time, like any step cut short).
"""

from __future__ import annotations

import base64
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..deadline import OutOfTime, limit

if TYPE_CHECKING:
    from collections.abc import Sequence

    from ..mechanics.model import Model
    from ..results import DiagramMark

DIAGRAM_SECONDS = 5.0
"""At most this long for one picture (``fbdcheck draw``'s own bound, ``PICTURE_SECONDS``)."""
MARGIN = 1.0
"""Seconds kept, after the picture, before the submission's hard limit: to send the answer."""
MAX_SVG_BYTES = 256_000
"""A bigger picture is left out (PrairieLearn takes a ``results.json`` of at most 1 MB, and
base64 makes 4 bytes of 3)."""
LABEL = "Your free-body diagram"


@dataclass(frozen=True)
class Diagram:
    """The picture of one submission, or none (``late``: for want of time)."""

    svg: str | None = None
    late: bool = False

    def fields(self) -> dict:
        """What a grading answer holds of it: ``{"svg": …}``, or nothing."""
        return {"svg": self.svg} if self.svg is not None else {}


def draw_svg(
    model: Model,
    at: None = None,
    seconds: float | None = None,
    differences: Sequence[DiagramMark] = (),
) -> str:
    """:func:`fbdcheck.drawing.draw_svg`, imported when a picture is drawn: a regrade served
    from the store imports no sympy."""
    from ..drawing import draw_svg as draw

    return draw(model, at, seconds, differences=differences)


def draw_diagram(
    model: Model | None, seconds_left: float, differences: Sequence[DiagramMark] = ()
) -> Diagram:
    """The picture of ``model`` within ``seconds_left`` (less :data:`MARGIN`, at most
    :data:`DIAGRAM_SECONDS`), or none; never an exception (an outer deadline passing is
    its owner's). ``differences`` (the comparison with the key, at the student's feedback
    level) are marked on it."""
    if model is None:
        return Diagram()
    seconds = min(DIAGRAM_SECONDS, seconds_left - MARGIN)
    if seconds <= 0:
        return Diagram(late=True)
    mine = None
    try:  # limit(), not within(): its alarm reaches a drawing blocked right below it too
        with limit(seconds, "the diagram") as mine:
            svg = draw_svg(model, None, None, differences)
    except OutOfTime as exc:
        if mine is None or exc.deadline is not mine:
            raise  # the file's own deadline: its owner's
        return Diagram(late=True)
    except Exception:  # a DrawError, or a bug in drawing: no picture, the grade stands
        return Diagram()
    if not isinstance(svg, str) or len(svg.encode("utf-8")) > MAX_SVG_BYTES:
        return Diagram()
    return Diagram(svg)


def data_url(svg: str) -> str:
    """The picture as a ``data:`` URL (what an ``<img src>`` takes).

    >>> data_url("<svg/>")
    'data:image/svg+xml;base64,PHN2Zy8+'
    """
    return "data:image/svg+xml;base64," + base64.b64encode(svg.encode("utf-8")).decode("ascii")


def image_entry(svg: str) -> dict:
    """One entry of PrairieLearn's ``images``."""
    return {"label": LABEL, "url": data_url(svg)}
