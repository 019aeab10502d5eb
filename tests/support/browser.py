"""A real headless browser for the tests: Debian's chromium, as `.ci/run` installs it.

:func:`require_browser` skips a browser test on a machine without chromium — except
where ``FBDCHECK_REQUIRE_BROWSER`` is set (`.ci/run` sets it), where a missing browser
fails the test instead: CI never passes by skipping the pictures.

The visual regression pages (:data:`PAGES`) are rendered by :func:`render` and compared
with the reviewed screenshots in ``tests/visual/`` by :func:`difference`;
``python -m tests.support.browser --update`` renders them afresh for review.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from PIL import Image, ImageChops

from tests.support import PROBLEMS, ROOT

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
REFERENCES = ROOT / "tests" / "visual"
WINDOW = (1000, 1400)


def require_browser() -> str:
    """The browser's path; without one, a skip (or, under `.ci/run`, a failure)."""
    if CHROMIUM is None:
        if os.environ.get("FBDCHECK_REQUIRE_BROWSER"):
            pytest.fail("chromium is not installed, and .ci/run requires it for these tests")
        pytest.skip("chromium is not installed (.ci/run installs it)")
    return CHROMIUM


def screenshot(page: Path, shot: Path, window: tuple[int, int] = WINDOW) -> str:
    """``page`` rendered to ``shot`` (PNG); the browser's log."""
    browser = require_browser()
    run = subprocess.run(
        [
            browser,
            "--headless=new",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            f"--window-size={window[0]},{window[1]}",
            "--enable-logging=stderr",
            "--log-level=0",
            f"--screenshot={shot}",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert shot.exists(), run.stderr[-2000:]
    return run.stderr


def report_page(folder: Path) -> Path:
    """The HTML report of the unbalanced wheel with the ICR shortcut used where it fails,
    checked from ``folder`` under a relative name (the page shows no temporary path)."""
    from fbdcheck.check import check_file
    from fbdcheck.report.html import file_page

    text = (PROBLEMS / "unbalanced-wheel.yaml").read_text()
    (folder / "wheel.yaml").write_text(text.replace("- m*R*e*sin(theta)*theta'^2\n", "\n"))
    here = Path.cwd()
    os.chdir(folder)
    try:
        page = file_page(check_file(Path("wheel.yaml")))
    finally:
        os.chdir(here)
    (folder / "report.html").write_text(page, encoding="utf-8")
    return folder / "report.html"


def picture_page(name: str):
    """A page of one of the pictures docs/pictures.md shows."""

    def make(folder: Path) -> Path:
        svg = (ROOT / "docs" / "img" / f"{name}.svg").read_text(encoding="utf-8")
        style = "body{margin:0;background:white} svg{width:100%;height:auto}"
        page = f"<!DOCTYPE html><html><head><style>{style}</style></head><body>{svg}</body></html>"
        (folder / f"{name}.html").write_text(page, encoding="utf-8")
        return folder / f"{name}.html"

    return make


PAGES = {
    "report": report_page,
    "difference": picture_page("difference"),
    "atwood-massive-pulley": picture_page("atwood-massive-pulley"),
}
"""The pages whose look is kept: the report, the key-difference picture, a system."""


def render(name: str, folder: Path) -> Image.Image:
    """The page ``name`` as the browser shows it, in grey."""
    shot = folder / f"{name}.png"
    screenshot(PAGES[name](folder), shot)
    return Image.open(shot).convert("L")


def difference(image: Image.Image, reference: Image.Image) -> tuple[float, float]:
    """How far two screenshots differ: the mean difference of a pixel (0–255) and the share
    of pixels that differ by more than a quarter of the range."""
    if image.size != reference.size:
        return 255.0, 1.0
    diff = ImageChops.difference(image, reference)
    histogram = diff.histogram()
    pixels = image.size[0] * image.size[1]
    mean = sum(level * count for level, count in enumerate(histogram)) / pixels
    return mean, sum(histogram[64:]) / pixels


def main(argv: list[str]) -> int:
    if argv != ["--update"]:
        print("usage: python -m tests.support.browser --update", file=sys.stderr)
        return 2
    REFERENCES.mkdir(exist_ok=True)
    with tempfile.TemporaryDirectory() as folder:
        for name in PAGES:
            render(name, Path(folder)).save(REFERENCES / f"{name}.png", optimize=True)
            print(f"wrote tests/visual/{name}.png: review it before committing")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
