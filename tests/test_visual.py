"""Issue 18: the pictures look as reviewed. Chromium renders the HTML report, the picture
of what differs from the key and a system's panels; each screenshot is compared with its
reviewed reference in tests/visual/ within a tolerance (fonts and anti-aliasing may move a
pixel, a drawing that changes does not pass). After an intended change:
``python -m tests.support.browser --update``, then look at the new images."""

from __future__ import annotations

import pytest
from PIL import Image, ImageDraw

from tests.support.browser import PAGES, REFERENCES, difference, render

MEAN, SHARE = 0.1, 0.0001  # a pixel's mean difference (of 255); the share that differs a lot
"""Renders on one machine are identical (0, 0); the slack is for another machine's fonts
(adding the ICR's mark and label to the difference picture, about 150 pixels, failed it)."""


@pytest.mark.parametrize("name", sorted(PAGES))
def test_the_page_looks_as_reviewed(tmp_path, name):
    reference = Image.open(REFERENCES / f"{name}.png").convert("L")
    image = render(name, tmp_path)
    mean, share = difference(image, reference)
    if mean > MEAN or share > SHARE:
        image.save(tmp_path / f"{name}.now.png")
    assert mean <= MEAN and share <= SHARE, (name, mean, share, str(tmp_path))


def test_the_comparison_catches_a_changed_drawing():
    """The tolerance is no blindfold: one arrow and its label more (about 600 pixels of a
    1000 × 1400 page) fails it."""
    reference = Image.open(REFERENCES / "difference.png").convert("L")
    changed = reference.copy()
    draw = ImageDraw.Draw(changed)
    draw.line((300, 300, 400, 300), fill=0, width=3)
    draw.rectangle((405, 292, 435, 304), fill=0)
    mean, share = difference(changed, reference)
    assert mean > MEAN or share > SHARE
    assert difference(reference, reference) == (0.0, 0.0)
