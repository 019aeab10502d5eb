"""The three equivalence modes agree on the shipped problems and on typical mistakes."""

import pytest

from fbdcheck.check import check_file
from fbdcheck.verdicts import proof
from tests.support import PROBLEMS

from .test_verdicts import WRONG_VARIANTS

MODES = ["fast", "exact", "proof"]
SHIPPED = sorted(PROBLEMS.glob("*.yaml"))
RUNS = [(p, m) for m in MODES for p in SHIPPED]


@pytest.mark.parametrize("path, mode", RUNS, ids=lambda x: getattr(x, "stem", x))
def test_shipped_problems_pass_in_every_mode(path, mode):
    """In proof mode too: every correct equation of every shipped file is certified (the
    polynomial certificates of verdicts.laurent; a search of rewrites left two undecided)."""
    result = check_file(path, mode=mode, time_limit=30)
    assert result.status == "pass", [(e.text, e.message) for e in result.equations]
    # proof mode says so of each certificate; a first integral is checked through its rate,
    # by the exact test alone (README, the modes), and says nothing of a proof
    said = [e.message.endswith("(proved symbolically)") for e in result.equations]
    integral = [e.message.startswith("correct first integral") for e in result.equations]
    expected = [mode == "proof" and not i for i in integral]
    assert said == expected, [e.message for e in result.equations]


@pytest.mark.parametrize("mode", ["fast", "proof"])
@pytest.mark.parametrize(("problem", "old", "new", "target"), WRONG_VARIANTS[::3])
def test_wrong_variants_are_rejected_in_every_mode(check_yaml, mode, problem, old, new, target):
    text = (PROBLEMS / f"{problem}.yaml").read_text().replace(old, new, 1)
    result = check_yaml(text, mode=mode)
    assert [e.target for e in result.equations if e.verdict == "wrong"] == [target]


def test_proof_mode_says_undecided_when_sympy_cannot_prove(check_yaml, monkeypatch):
    monkeypatch.setattr(proof, "minors_vanish", lambda minors: False)
    monkeypatch.setattr(proof, "simplifies_to_zero", lambda expr: False)
    result = check_yaml((PROBLEMS / "yo-yo.yaml").read_text(), mode="proof")
    assert {e.verdict for e in result.equations} == {"undecided"}
    assert "could not prove" in result.equations[0].message


def test_proof_certificate_for_a_combination():
    import sympy

    from fbdcheck.load import read_problem_file
    from fbdcheck.mechanics import build_model, derive
    from fbdcheck.scene import build_scene
    from fbdcheck.verdicts import Judge

    mech = derive(build_model(build_scene(read_problem_file(PROBLEMS / "rolling-disk-icr.yaml"))))
    judge = Judge(mech, mode="proof")
    tester = judge.tester
    moment_about_c = tester.row(
        judge.prepare(
            sympy.Symbol("F", real=True) * 2
            - sympy.Symbol("m", positive=True)
            * sympy.Symbol("R", positive=True)
            * sympy.Symbol("theta''", real=True)
        )[0]
    )
    found = tester.membership(moment_about_c)
    assert found.status == "in_span" and found.involved
    assert proof.certify(tester, moment_about_c, found)


def test_unknown_mode_is_refused():
    from fbdcheck.load import read_problem_file
    from fbdcheck.mechanics import build_model, derive
    from fbdcheck.scene import build_scene
    from fbdcheck.verdicts import Judge

    mech = derive(build_model(build_scene(read_problem_file(PROBLEMS / "yo-yo.yaml"))))
    with pytest.raises(ValueError, match="unknown mode"):
        Judge(mech, mode="guess")


def test_cli_accepts_the_three_modes():
    from click.testing import CliRunner

    from fbdcheck import cli

    for mode in MODES:
        result = CliRunner().invoke(
            cli.main, ["check", "--check", mode, str(PROBLEMS / "yo-yo.yaml")]
        )
        assert result.exit_code == 0, result.output
    assert CliRunner().invoke(cli.main, ["check", "--check", "guess", "x.yaml"]).exit_code == 2


def test_outside_the_exact_test_the_float_opinion_is_labelled(variant):
    result = variant("rolling-disk-icr", "  - N = m*g*cos(beta)\n", "  - N = m*g*abs(cos(beta))\n")
    e = result.equations[1]
    assert e.verdict == "undecided"
    assert "floating-point check finds it correct" in e.message
    wrong = variant("rolling-disk-icr", "  - N = m*g*cos(beta)\n", "  - N = m*g*abs(sin(beta))\n")
    assert "finds it does not hold" in wrong.equations[1].message


def test_a_derivation_that_runs_too_long_is_stopped(monkeypatch, tmp_path):
    import fbdcheck.check as check
    import fbdcheck.derivation as derivation

    def forever(model, partial=False):
        while True:
            pass

    monkeypatch.setattr(derivation, "derive", forever)
    result = check.check_file(PROBLEMS / "yo-yo.yaml", time_limit=0.1)
    assert result.status == "invalid" and "took longer" in result.errors[0].message
