"""Credit by rank: the reference rows a set of correct equations earns (docs/grading.md),
those it covers and as many more as it has independent directions beyond them."""

from __future__ import annotations

from typing import Any

from .engine import SLOTS, RankTester, Row, Sample


def credited(
    tester: RankTester, rows: list[Row], covered: list[bool], order: list[int]
) -> list[bool]:
    """Per reference row of ``order`` (the Newton–Euler rows), whether ``rows`` (correct
    equations, in the span, with the constraints) earn it: those ``covered``, and as many
    more as the rows have independent directions beyond them (:func:`_taken`). A ΣF
    along an incline for a key's ΣF_x and ΣF_y, the other equation wrong, covers
    neither but earns one of the two. Taken at both sample points, kept where they
    agree."""
    earned = list(covered)
    if all(covered[i] for i in order):
        return earned
    found = []
    for slot in range(len(SLOTS)):
        at = tester._rows_at(slot, rows)
        if at is None:
            return earned
        found.append(set(_taken(tester, *at, covered, order)))
    return [c or all(i in taken for taken in found) for i, c in enumerate(earned)]


def _taken(
    tester: RankTester, s: Sample, a: list[Any], covered: list[bool], order: list[int]
) -> list[int]:
    """The rows of ``order`` that ``a`` earns at one sample point. Of a basis B of the
    rows (with the constraints C), picked in ``order`` with the covered rows first, a set
    T is earned when, given the others (O = B − T, with C), ``a`` accounts for all of T:
    rank(a ∪ O) − rank(O) = |T| — T's columns of a's coordinates in B are independent,
    so the greedy pick is a largest such set. A row dependent on those before it (a
    moment about a second point, 0 = 0) is earned only where it is covered."""
    r, width = tester.backend.rank, tester.width
    rest = [v for i, v in enumerate(s.reference) if i not in order]  # the constraints
    floor = r(rest, width)
    ranked = [i for i in order if covered[i]] + [i for i in order if not covered[i]]
    basis: list[int] = []
    for i in ranked:  # a basis of the rows, covered ones first
        rows = [*(s.reference[j] for j in basis), s.reference[i], *rest]
        if r(rows, width) > len(basis) + floor:
            basis.append(i)
    room = r([*a, *rest], width) - floor  # a's directions beyond the constraints
    taken: list[int] = []
    for j in basis:
        if len(taken) == room:
            break
        others = [s.reference[i] for i in basis if i not in taken and i != j] + rest
        if r([*a, *others], width) - r(others, width) == len(taken) + 1:
            taken.append(j)
    return taken
