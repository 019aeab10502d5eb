"""The labelled corpus: exact and proof never contradict a label; fast's misses are known kinds."""

import json
from collections import defaultdict

import pytest

from tests.support import sampled
from tests.support.benchmarks import CASES, load_judge, parsed, scene_sources
from tests.support.benchmarks import pendulum as pendulum_module

pendulum = pendulum_module.pendulum
PROOF_SAMPLE = 16  # the quick run judges every 16th case in proof mode (the full run: all)

CORRECT = {"matches", "combination"}


def corpus_by_scene():
    groups = defaultdict(list)
    for case in json.loads(CASES.read_text()):
        groups[case["scene"]].append(case)
    return groups


def test_corpus_is_large_and_balanced():
    cases = json.loads(CASES.read_text())
    assert len(cases) >= 200
    kinds = {c["kind"] for c in cases}
    assert {"combination", "state_combination", "scaled_by_function", "trig_identity"} <= kinds
    assert {"tiny_wrong_term", "cancellation", "rounding", "small_angle", "sign"} <= kinds
    scenes = {c["scene"] for c in cases}
    assert {"coin-rolling-3d", "spinning-top", "atwood-massive-pulley", "cart-pendulum"} <= scenes
    assert 0.3 < sum(c["truth"] == "wrong" for c in cases) / len(cases) < 0.7


@pytest.mark.parametrize("mode", ["exact", "proof"])
def test_exact_modes_never_contradict_a_label(mode):
    sources = scene_sources()
    contradictions = []
    for scene, cases in corpus_by_scene().items():
        judge = load_judge(sources[scene], mode)
        judge.time_limit = 1.0 if mode == "proof" else judge.time_limit  # undecided is allowed
        for case in cases if mode == "exact" else sampled(cases, PROOF_SAMPLE):
            verdict = judge.equation(1, parsed(judge, case["equation"])).verdict
            said = "correct" if verdict in CORRECT else verdict
            if said in ("correct", "wrong") and said != case["truth"]:
                contradictions.append((case["id"], case["equation"], verdict))
            if mode == "exact":
                assert said != "undecided", case
    assert contradictions == []


def test_fast_mode_misses_only_float_blind_spots():
    sources = scene_sources()
    misses = set()
    for scene, cases in corpus_by_scene().items():
        judge = load_judge(sources[scene], "fast")
        for case in cases:
            verdict = judge.equation(1, parsed(judge, case["equation"])).verdict
            said = "correct" if verdict in CORRECT else verdict
            if said in ("correct", "wrong") and said != case["truth"]:
                misses.add((case["scene"], case["kind"]))
    assert misses  # the benchmark's point: float64 is fooled somewhere
    extreme_scenes = {"wide-range", "cancellation", "small-angle", "near-right-angle"}
    float_blind_spots = {"tiny_wrong_term", "rounding", "cancellation", "small_angle"}
    assert all(scene in extreme_scenes or kind in float_blind_spots for scene, kind in misses)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8, 16])
def test_n_link_pendulum_family(check_yaml, n):
    result = check_yaml(pendulum(n))
    assert result.status == "pass" and len(result.equations) == 3 * n
    assert result.dof.dof == n and len(result.dof.unknowns) == 3 * n


def test_n_link_pendulum_mistake_is_named(check_yaml):
    text = pendulum(5).replace("- Y4 - m*g = ", "- Y4 + m*g = ")
    result = check_yaml(text)
    wrong = [e for e in result.equations if e.verdict == "wrong"]
    assert [e.target for e in wrong] == ["link3: forces along y"]
