"""The exact backend's shortcuts (one row reduction per point, a look-up for multiples)
against the rank tests they stand for, on random matrices over F_p with dependencies."""

from __future__ import annotations

import random

import pytest

from fbdcheck.field import PRIME, FieldPoint
from fbdcheck.verdicts.engine import Echelon, ModularBackend, RankMembership, Sample, rank


class ByRanks(RankMembership):
    """The definitions: every question answered by ranks of stacked rows."""

    def rank(self, rows, width):
        return rank(rows, width)


def combine(rng: random.Random, rows: list[list[int]], width: int) -> list[int]:
    """A random combination of some of ``rows`` (zero if none is picked)."""
    out = [0] * width
    for row in rows:
        if rng.random() < 0.5:
            k = rng.randrange(1, PRIME)
            out = [(a + k * b) % PRIME for a, b in zip(out, row, strict=True)]
    return out


def matrix(rng: random.Random) -> tuple[list[list[int]], int]:
    """Rows of which some are random, some multiples of another, some combinations, some 0."""
    width = rng.randint(2, 7)
    rows: list[list[int]] = []
    for _ in range(rng.randint(1, 7)):
        kind = rng.choice(["random", "random", "multiple", "combination", "zero"])
        if kind == "random" or not rows:
            rows.append([rng.choice([0, rng.randrange(PRIME)]) for _ in range(width)])
        elif kind == "multiple":
            k = rng.randrange(1, PRIME)
            rows.append([k * x % PRIME for x in rng.choice(rows)])
        elif kind == "combination":
            rows.append(combine(rng, rows, width))
        else:
            rows.append([0] * width)
    return rows, width


def candidates(rng: random.Random, rows: list[list[int]], width: int) -> list[list[int]]:
    """Rows to test: in the span, outside it, zero, a multiple of one row."""
    k = rng.randrange(1, PRIME)
    return [
        combine(rng, rows, width),
        [rng.randrange(PRIME) for _ in range(width)],
        [0] * width,
        [k * x % PRIME for x in rng.choice(rows)],
    ]


def sample(rows: list[list[int]]) -> Sample:
    return Sample(FieldPoint("backend"), rows, False)


@pytest.mark.parametrize("seed", range(60))
def test_the_exact_backend_agrees_with_the_rank_tests(seed):
    rng = random.Random(seed)
    rows, width = matrix(rng)
    exact, ranks = ModularBackend(), ByRanks()
    for v in candidates(rng, rows, width):
        s, t = sample(rows), sample(rows)
        spans = ranks.spans(t, v, width)
        assert exact.spans(s, v, width) == spans
        assert exact.multiples(s, v) == ranks.multiples(t, v)
        if spans:
            assert exact.needed(s, v, width) == ranks.needed(t, v, width)


def test_multiples_are_found_in_order_and_zero_is_a_multiple_of_every_non_zero_row():
    a, b = [1, 2, 0], [0, 0, 5]
    rows = [a, [3, 6, 0], b, [0, 0, 0], [5, 10, 0]]
    exact = ModularBackend()
    assert exact.multiples(sample(rows), [7, 14, 0]) == [0, 1, 4]
    assert exact.multiples(sample(rows), [0, 0, 1]) == [2]
    assert exact.multiples(sample(rows), [1, 2, 1]) == []
    assert exact.multiples(sample(rows), [0, 0, 0]) == [0, 1, 2, 4]


def test_a_reduction_spans_without_recording_and_records_once_asked_which_rows_are_needed():
    rows = [[1, 0, 1], [0, 1, 1], [1, 1, 2], [0, 0, 1]]  # the third is the sum of the first two
    reduced = Echelon(rows, 3)
    assert reduced.rank == 3 and reduced.spans([4, 5, 6])
    assert not reduced._recorded  # membership alone needs only the reduced rows
    # [0, 0, 1] is row 4 alone: rows 1–3 are in a dependency, so none of them is needed
    assert reduced.needed([0, 0, 1]) == [3]
    assert reduced._recorded
    assert Echelon([[1, 0], [2, 0]], 2).needed([3, 0]) == []  # either row will do
    assert not Echelon([[1, 0]], 2).spans([0, 1])
    assert Echelon([], 2).combination([0, 0]) == [] and not Echelon([], 2).spans([1, 0])


def test_an_echelon_survives_pickling():
    """Found by CI: a key's scene with a reduced sample (its flint matrices) went to the
    spawned workers of a portable grade, and pickling failed; the matrices go as entries."""
    import pickle

    rng = random.Random(7)
    for _ in range(50):
        rows, width = matrix(rng)
        e = Echelon(rows, width)
        v = combine(rng, rows, width)
        e.combination(v)  # the recorded reduction too
        back = pickle.loads(pickle.dumps(e))
        probe = [rng.randrange(PRIME) for _ in range(width)]
        for w in (v, probe):
            assert back.spans(w) == e.spans(w)
            assert back.combination(w) == e.combination(w)


def wide(rng: random.Random) -> tuple[list[list[int]], int]:
    """A chain's shape as well as small ones: up to 50 columns, rows short of full rank
    by 0 to 3, some of them combinations of the others."""
    width = rng.choice([3, 8, 20, 50])
    independent = max(1, width - rng.randint(0, 3) - rng.choice([0, 0, width // 2]))
    rows = [[rng.randrange(PRIME) for _ in range(width)] for _ in range(independent)]
    for _ in range(rng.randint(0, 3)):
        rows.insert(rng.randrange(len(rows) + 1), combine(rng, rows, width))
    return rows, width


@pytest.mark.parametrize("seed", range(40))
def test_spanning_by_the_null_space_agrees_with_the_reduction_and_the_ranks(seed):
    """An echelon tests membership by products with its null space's basis where that is
    the cheaper way (a chain: one null vector): each way must give the ranks' answer."""
    rng = random.Random(seed)
    rows, width = wide(rng) if seed % 2 else matrix(rng)
    e, ranks = Echelon(rows, width), ByRanks()
    assert e.rank == rank(rows, width)
    for columns, values in e.null:  # each vector is a solution of rows·x = 0
        for row in rows:
            assert sum(row[c] * x for c, x in zip(columns, values, strict=True)) % PRIME == 0
    if e.null:
        assert len(e.null) == width - e.rank
    for v in candidates(rng, rows, width):
        truth = ranks.spans(sample(rows), v, width)
        assert e.spans(v) == truth
        assert (not any(e.residual(v))) == truth


@pytest.mark.parametrize("seed", range(40))
def test_the_undetermined_unknowns_and_the_reference_ranks_agree_with_the_definitions(seed):
    """The exact backend's undetermined unknowns (no entry read when the rows fix every
    one) and its ranks of a sample (from the sample's reduction) against ranks of stacks."""
    rng = random.Random(seed)
    rows, width = wide(rng) if seed % 2 else matrix(rng)
    n = width - 1
    left = [r[:n] for r in rows]
    exact, ranks = ModularBackend(), ByRanks()
    assert exact.undetermined(left, n) == ranks.undetermined(left, n)
    s, t = sample(rows), sample(rows)
    assert exact.reference_rank(s, width) == ranks.reference_rank(t, width)
    assert exact.coefficient_rank(s, width) == ranks.coefficient_rank(t, width)
