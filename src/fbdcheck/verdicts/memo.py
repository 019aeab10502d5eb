"""A per-scene memo that later stages keep on the :class:`~fbdcheck.verdicts.Judge`.

Some results of later stages depend only on the scene's reference and are
slow to make — feedback tidies a reference equation into text with trigsimp —
so they are made once per scene. The judge lives exactly as long as the
scene's reference, so it carries this memo; the verdicts stage never reads it.

Keys are tuples whose first item names what is kept, e.g.
``("reference text", row)`` -> the tidied text of reference row ``row``.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any


class StageMemo(dict):
    """A dict of ``(what, ...) -> value`` for later stages; :meth:`remember` fills it lazily."""

    def remember(self, key: tuple[Hashable, ...], make: Callable[[], Any]) -> Any:
        """The value kept under ``key``, made by ``make()`` the first time."""
        if key not in self:
            self[key] = make()
        return self[key]
