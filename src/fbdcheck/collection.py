"""Garbage collection for one short command, not for a long-lived process.

A check imports sympy and fbdcheck — tens of thousands of objects that live until the
process ends — and then builds one file's scene and expressions. Python's collector
walks the imported objects again and again: in each full collection while they are
imported, and in the collections at shutdown — together about a sixth of a check's wall
time, spent finding nothing. So on the command line, and only there (:func:`short_lived`),
``check`` and ``lint`` import with the collector off and then move what they loaded out
of the collector's sight (:func:`gc.freeze`), and every command, once done, moves
everything there before the interpreter shuts down, so that its last collections have
nothing to walk. After loading, the collector runs on what is made, but its youngest
generation every :data:`YOUNG_COLLECTION_EVERY` allocations rather than Python's 700:
what a check leaves in cycles is its scene's model (about 8,000 objects for a 16-link
chain), and each collection walks everything made since the freeze, sympy's cache
included (4% of that chain's check, 10% at 32 links; docs/benchmarks.md). Memory is
returned by the operating system when the process ends; exit handlers and open files are
closed as always. A program that uses fbdcheck as a library keeps Python's defaults.

>>> before = gc.get_threshold()
>>> with loading():  # not a short-lived process: nothing changes
...     import fractions
>>> gc.isenabled(), gc.get_threshold() == before
(True, True)
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

_short_lived = False
YOUNG_COLLECTION_EVERY = 20_000  # allocations between collections of the youngest generation


def short_lived() -> None:
    """Mark this process as one command's: the console script and ``python -m fbdcheck``."""
    global _short_lived
    _short_lived = True


@contextmanager
def loading() -> Iterator[None]:
    """Imports made inside run with the collector off, and what they loaded (with
    everything before) is frozen at the end, the youngest generation then collected less
    often — in a short-lived process only."""
    if not _short_lived:
        yield
        return
    gc.disable()
    try:
        yield
    finally:
        gc.freeze()
        young, *older = gc.get_threshold()
        gc.set_threshold(max(young, YOUNG_COLLECTION_EVERY), *older)
        gc.enable()


def ending() -> None:
    """The command is done and the process ends: its final collections skip everything."""
    if _short_lived:
        gc.freeze()
