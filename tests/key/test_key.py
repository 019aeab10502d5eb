"""Grading against an instructor's key (issue 5, part 3): the diagram compared, unknowns
renamed, equations judged by the key's physics."""

import json

import pytest
from click.testing import CliRunner

from fbdcheck.check import check_file
from fbdcheck.cli import main
from fbdcheck.derivation import KeyInvalid, load_key
from tests.support import PROBLEMS, checked_against_key, problem_text

KEY = PROBLEMS / "rolling-disk-icr.yaml"


@pytest.fixture
def graded(tmp_path):
    """Check a submission (the key's text with replacements) against a shipped key."""

    def run(replacements: list[tuple[str, str]], key=KEY):
        return checked_against_key(tmp_path, key, replacements)

    return run


def kinds(result):
    return [d.kind for d in result.key.diagram]


@pytest.mark.parametrize("path", sorted(PROBLEMS.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_shipped_problem_matches_itself_as_a_key(path):
    result = check_file(path, key=load_key(path))
    assert result.status == "pass", (result.key.diagram, result.problems)
    assert result.key.diagram == []
    assert all(v == k for k, v in result.key.unknowns.items())


def test_renamed_unknowns_and_a_reversed_reaction_sense_are_free(graded):
    result = graded(
        [
            ("[0, N]", "[0, N_A]"),
            ("[-F, 0]", "[Ff, 0]"),
            ("unknowns: [N, F]", "unknowns: [N_A, Ff]"),
            ("m*g*sin(beta) - F", "m*g*sin(beta) + Ff"),
            ("  - N = m*g", "  - N_A = m*g"),
            ("  F: m*g*sin(beta)/3", "  Ff: -m*g*sin(beta)/3"),
        ]
    )
    assert result.status == "pass"
    assert result.key.unknowns == {"N_A": "N", "Ff": "-F"}
    assert [e.verdict for e in result.equations] == ["matches"] * 3


def test_a_correct_diagram_with_different_names_everywhere_passes(graded):
    result = graded(
        [
            ("disk", "wheel"),
            ("  C: [x, R]", "  G: [x, R]"),
            ("center: C", "center: G"),
            ("at: C", "at: G"),
            ("  P: [x, 0]", "  Q: [x, 0]"),
            ("at: P", "at: Q"),
            ("weight:", "W:"),
            ("[0, N]", "[0, R_n]"),
            ("unknowns: [N, F]", "unknowns: [R_n, F]"),
            ("  - N = m*g", "  - R_n = m*g"),
        ]
    )
    assert result.status == "pass", (result.key.diagram, [e.message for e in result.equations])
    assert result.key.unknowns["R_n"] == "N"


def test_a_missing_friction_force_is_named_and_the_equations_told_so(graded):
    result = graded(
        [
            ("  friction: {body: disk, at: P, vector: [-F, 0]}\n", ""),
            ("unknowns: [N, F]", "unknowns: [N]"),
            ("m*x'' = m*g*sin(beta) - F", "m*x'' = m*g*sin(beta)"),
            ("  F: m*g*sin(beta)/3\n", ""),
        ]
    )
    assert result.status == "fail"
    assert kinds(result) == ["missing_force"]
    assert "friction" in result.key.diagram[0].message
    first = result.equations[0]
    assert first.own_verdict == "matches"  # right for the student's own diagram ...
    assert first.verdict == "wrong"  # ... but not for the problem
    assert first.message.startswith("right for your diagram, but your diagram differs")
    assert "diagram" in [d.kind for d in first.diagnosis]
    assert "missing_force" in [d.kind for d in first.diagnosis]


def test_a_reversed_known_force_is_named_and_correct_equations_still_pass(graded):
    result = graded(
        [("vector: [m*g*sin(beta), -m*g*cos(beta)]", "vector: [-m*g*sin(beta), m*g*cos(beta)]")]
    )
    assert kinds(result) == ["wrong_direction"]
    assert result.status == "fail"
    first = result.equations[0]
    assert first.verdict == "matches" and first.own_verdict == "wrong"
    assert "does not follow from your own diagram" in first.message
    assert first.diagnosis == []  # a correct equation gets no diagnosis


def test_a_force_at_the_wrong_point_is_named(graded):
    result = graded([("normal:   {body: disk, at: P", "normal:   {body: disk, at: C")])
    assert kinds(result) == ["wrong_point_of_application"]
    assert "at P in the key, at C in your diagram" in result.key.diagram[0].message


def test_an_extra_force_is_named(graded):
    result = graded(
        [
            ("unknowns: [N, F]", "unknowns: [N, F, D]"),
            ("forces:\n", "forces:\n  drag: {body: disk, at: C, vector: [-D, 0]}\n"),
        ]
    )
    assert "extra_force" in kinds(result)


def test_a_missing_couple_is_named(graded):
    result = graded(
        [
            (
                "  motor: {body: wheel, moment: -tau}",
                "  # (the student forgot the motor)",
            )
        ],
        key=PROBLEMS / "driven-wheel.yaml",
    )
    assert kinds(result) == ["missing_couple"]


def test_pin_components_drawn_as_one_force_match_the_keys_two(graded, tmp_path):
    text = problem_text("rod-pinned").replace(
        "  pin: {body: rod, at: O, vector: [Ox, Oy]}",
        "  px: {body: rod, at: O, vector: [H, 0]}\n  py: {body: rod, at: O, vector: [0, V]}",
    )
    text = text.replace("unknowns: [Ox, Oy]", "unknowns: [H, V]").replace("Ox =", "H =")
    text = text.replace("Oy - m*g", "V - m*g")
    path = tmp_path / "split.yaml"
    path.write_text(text)
    result = check_file(path, key=load_key(PROBLEMS / "rod-pinned.yaml"))
    assert result.status == "pass", result.key.diagram
    assert result.key.unknowns == {"H": "Ox", "V": "Oy"}


def test_an_invalid_key_is_an_input_error(tmp_path):
    bad = tmp_path / "key.yaml"
    bad.write_text("title: broken\nbodies: [\n")
    with pytest.raises(KeyInvalid):
        load_key(bad)
    result = CliRunner().invoke(main, ["check", str(KEY), "--key", str(bad)])
    assert result.exit_code == 2
    assert "key.yaml:" in result.output


@pytest.mark.parametrize(
    ("old", "new", "line"),
    [
        ("  - N = m*g*cos(beta)", "  - N = m g cos(beta)", 21),  # a key equation
        ("  F: m*g*sin(beta)/3", "  F: m*g*sin(beta/3", 25),  # a key answer
    ],
)
def test_a_key_whose_own_equation_or_answer_does_not_read_is_refused(tmp_path, old, new, line):
    """Found by trying grade as an instructor: the key graded silently (exit 0), every
    student losing that part."""
    bad = tmp_path / "key.yaml"
    bad.write_text(KEY.read_text().replace(old, new))
    with pytest.raises(KeyInvalid) as caught:
        load_key(bad)
    assert [e.line for e in caught.value.result.errors] == [line]
    result = CliRunner().invoke(main, ["grade", str(bad), str(KEY)])
    assert result.exit_code == 2 and f"key.yaml:{line}:" in result.output


def test_json_report_carries_the_comparison(tmp_path):
    text = KEY.read_text().replace("vector: [-F, 0]", "vector: [F, 0]")
    path = tmp_path / "s.yaml"
    path.write_text(text)
    result = CliRunner().invoke(main, ["check", str(path), "--key", str(KEY), "--format", "json"])
    doc = json.loads(result.output)["files"][0]
    assert doc["key"]["unknowns"] == {"F": "-F", "N": "N"}
    assert doc["key"]["diagram"] == []
    first = doc["equations"][0]
    assert first["own_verdict"] == "wrong" and first["verdict"] == "wrong"  # - F with F reversed
    assert result.exit_code == 1


def test_equations_with_symbols_the_key_lacks_are_not_judged_by_it(graded):
    result = graded(
        [
            (
                "given: {m: kg, R: m, g: m/s^2, beta: rad}",
                "given: {m: kg, R: m, g: m/s^2, beta: rad, k: 1}",
            ),
            ("  - N = m*g*cos(beta)", "  - k*N = k*m*g*cos(beta)"),
        ]
    )
    second = result.equations[1]
    assert second.verdict == "matches"  # its own verdict stands, with the reason it was kept
    assert "not judged against the key: it uses k" in second.message


def test_renamed_bodies_in_a_system_match_by_mass_and_centre(tmp_path):
    key = PROBLEMS / "cart-pendulum.yaml"
    text = key.read_text().replace("cart", "trolley").replace("rod", "bar")
    path = tmp_path / "renamed.yaml"
    path.write_text(text)
    result = check_file(path, key=load_key(key))
    assert result.key.diagram == [], result.key.diagram
    assert result.status == "pass"


def passed_deadline(*args: object, **kwargs: object):
    from fbdcheck.deadline import Deadline, OutOfTime

    raise OutOfTime(Deadline(0.0, 1.0, "checking the file"))


def test_the_budget_running_out_while_judging_by_the_key_keeps_the_diagram(monkeypatch):
    """Found in review: the key's report used to be lost when the budget ran out after the
    diagrams were compared, and grading then failed with an internal error."""
    import fbdcheck.key  # check imports it when there is a key
    from fbdcheck.grading import Grader, Options
    from fbdcheck.grading.rubric import score

    key = load_key(KEY)
    monkeypatch.setattr(fbdcheck.key, "judge_against_key", passed_deadline)
    result = check_file(KEY, key=key)
    assert result.key is not None and result.key.diagram == []  # compared: the same diagram
    assert result.status == "fail" and any("not checked" in p for p in result.problems)
    grader = Grader.load(KEY, Options())
    assert score(result, key, grader.rubric).total > 0  # the diagram's points, no crash


def test_the_budget_running_out_before_the_diagrams_are_compared_is_ungradable(
    monkeypatch, tmp_path
):
    import fbdcheck.key  # check imports it when there is a key
    from fbdcheck.grading import Grader, Options, Submission

    monkeypatch.setattr(fbdcheck.key, "compare_diagrams", passed_deadline)
    grader = Grader.load(KEY, Options())
    path = tmp_path / "alice.yaml"
    path.write_text(problem_text("rolling-disk-icr"))
    answer = grader.grade_one(Submission("alice", str(path)))
    assert "not checked" in answer["ungradable"]


def test_an_undecided_verdict_by_the_key_keeps_the_verdict_of_the_own_diagram(monkeypatch):
    """When the key cannot decide, the equation keeps its own verdict, says so, and names
    the target the key's explanation gives (as before the key stage returned values)."""
    import dataclasses

    from fbdcheck.feedback import explain

    key = load_key(KEY)
    real = key.judge.equation

    def undecided(index, parsed):
        return dataclasses.replace(real(index, parsed), verdict="undecided", reason="too slow")

    monkeypatch.setattr(key.judge, "equation", undecided)
    result = check_file(KEY, key=key)
    assert result.equations and all(
        e.verdict in ("matches", "combination") for e in result.equations
    )
    for e in result.equations:
        assert "(against the key: " in e.message
        kv = undecided(e.index, key.judge.mech.model.equations[e.index - 1])
        assert e.target == explain(kv, key.judge).target


CART = PROBLEMS / "cart-pendulum.yaml"
PIN = "  pin:   {between: [rod, cart], at: P, vector: [Px, Py]}"
ON_ROD = "  pinrod:  {body: rod, at: P, vector: [Px, Py]}\n"


@pytest.mark.parametrize("on_cart", ["[Px, Py]", "[-Px, Py]", "[Px, -Py]"])
def test_a_pin_drawn_twice_with_one_sense_breaks_the_third_law_and_costs_that_force(
    graded, on_cart
):
    """Found by trying grade as an instructor: each body's forces matched the key on their
    own (senses are free), so a third-law violation scored full marks."""
    drawn = ON_ROD + f"  pincart: {{body: cart, at: P, vector: {on_cart}}}"
    result = graded([(PIN, drawn)], key=CART)
    third = [d for d in result.key.diagram if d.kind == "third_law"]
    assert len(third) == 1 and third[0].subject == "pin (on cart)"
    assert result.key.unknowns == {"Px": "Px", "Py": "Py", "Nc": "Nc"}  # the rod's pin: the key's
    assert all(e.verdict in ("matches", "combination") for e in result.equations)


def test_a_pin_drawn_twice_equal_and_opposite_is_the_keys(graded):
    drawn = ON_ROD + "  pincart: {body: cart, at: P, vector: [-Px, -Py]}"
    result = graded([(PIN, drawn)], key=CART)
    assert result.key.diagram == [] and result.status == "pass"


INCLINE = PROBLEMS / "block-rough-incline.yaml"


def test_a_force_with_the_wrong_components_is_one_finding_not_missing_and_extra(graded):
    """Found by trying grade as an instructor: sin and cos swapped in the weight cost the
    weight and an extra force, more than leaving the weight out."""
    result = graded(
        [("[m*g*sin(beta), -m*g*cos(beta)]", "[m*g*cos(beta), -m*g*sin(beta)]")], key=INCLINE
    )
    assert kinds(result) == ["wrong_components"]
    assert result.key.diagram[0].subject == "weight"


def test_reactions_at_one_point_must_pair_with_one_sense_per_unknown(graded):
    """[0, -N] and [-mu*N, 0] at one point are not the key's [0, N] and [-mu*N, 0] under
    any renaming (N would be -N for one and N for the other); each pair on its own was."""
    result = graded([("vector: [0, N]", "vector: [0, -N]")], key=INCLINE)
    assert kinds(result) == ["different_forces"]
    assert result.status == "fail"


def test_a_finding_about_several_forces_costs_each_of_them(tmp_path):
    from fbdcheck.grading import Grader, Options

    path = tmp_path / "rev.yaml"
    path.write_text(INCLINE.read_text().replace("vector: [0, N]", "vector: [0, -N]"))
    grader = Grader.load(INCLINE, Options())
    from fbdcheck.grading.submissions import Submission

    answer = grader.grade_one(Submission("rev", str(path)))
    assert answer["parts"]["force normal"] == answer["parts"]["force friction"] == 0
    assert answer["parts"]["force weight"] == 1


def test_an_answer_judged_by_the_key_says_the_keys_reason_not_the_students(tmp_path):
    """A trial: friction left off the diagram, and a decimal answer right for the student's
    own physics — "wrong (within the tolerance)": the key's verdict with the student's
    physics' reason. The key's verdict comes with the key's reason."""
    from tests.support import PROBLEMS, checked_against_key

    key = tmp_path / "key.yaml"
    numbers = "given: {m: kg, g: {unit: m/s^2, value: 9.81}, beta: {unit: rad, value: pi/6}, "
    numbers += "mu: {unit: 1, value: 1/5}}"
    text = (PROBLEMS / "block-rough-incline.yaml").read_text()
    text = text.replace("given: {m: kg, g: m/s^2, beta: rad, mu: 1}", numbers)
    key.write_text(text + "  N: m*g*cos(beta)\n")  # a second answer, right either way
    replacements = [
        ("  friction: {body: block, vector: [-mu*N, 0]}\n", ""),
        ("m*x'' = m*g*sin(beta) - mu*N", "m*x'' = m*g*sin(beta)"),
        ("x'': g*(sin(beta) - mu*cos(beta))", "x'': 4.904"),  # g·sin β = 4.905: 2e-4 off
    ]
    result = checked_against_key(tmp_path, key, replacements)
    x = next(a for a in result.answers if a.quantity == "x''")
    assert x.verdict == "wrong" and "tolerance" not in x.message
    assert next(a for a in result.answers if a.quantity == "N").verdict == "correct"


TABLE_AND_HANGING_BLOCK = """\
title: Block on a rough table pulled by a hanging block over a small pulley
given: {m1: kg, m2: kg, g: m/s^2, mu: 1}
coordinates: {x: m, y: m}
points:
  A: [0, 0]
  C1: [x, 0]
  C2: [0, -y]
bodies:
  block1: {mass: m1, center: C1}
  block2: {mass: m2, center: C2}
gravity: [0, -g]
forces:
  rope1: {body: block1, vector: [T, 0]}
  table: {body: block1, vector: [0, N]}
  rub:   {body: block1, friction: {mu: mu, normal: N, slip: [1, 0]}}
  rope2: {body: block2, vector: [0, T]}
unknowns: [T, N]
contacts:
  rope: {kind: string, between: [block1, block2], at: [C1, C2], over: [A, A], lengths: [-x, y]}
constraints:
  - x' = y'
equations:
  - m1*x'' = T - mu*N
  - N = m1*g
  - m2*y'' = m2*g - T
answers:
  y'': (m2 - mu*m1)*g/(m1 + m2)
"""


def test_a_force_left_off_one_body_is_missing_not_absorbed_into_a_shared_unknown(tmp_path):
    """A trial: friction left off block 1 of two, the one tension T on both. The sums on
    block 1 made the student's T the key's T − μ·N, on block 2 the key's T: reported as
    Newton's third law on the rope, and her correct equation for block 2 marked wrong for
    the problem. The missing friction is the finding, and block 2's equation is right."""
    from tests.support import checked_against_key

    key = tmp_path / "key.yaml"
    key.write_text(TABLE_AND_HANGING_BLOCK)
    result = checked_against_key(
        tmp_path,
        key,
        [
            ("  rub:   {body: block1, friction: {mu: mu, normal: N, slip: [1, 0]}}\n", ""),
            ("m1*x'' = T - mu*N", "m1*x'' = T"),
        ],
    )
    kinds = [d.kind for d in result.key.diagram]
    assert kinds == ["missing_force"] and "rub on block1" in result.key.diagram[0].message
    verdicts = [e.verdict for e in result.equations]
    assert verdicts == ["wrong", "matches", "matches"], [e.message for e in result.equations]
    # the same with the tension named S: fixed as the value a block gave it, the key's T
    renamed = checked_against_key(
        tmp_path,
        key,
        [
            ("  rub:   {body: block1, friction: {mu: mu, normal: N, slip: [1, 0]}}\n", ""),
            ("m1*x'' = T - mu*N", "m1*x'' = S"),
            ("vector: [T, 0]", "vector: [S, 0]"),
            ("vector: [0, T]", "vector: [0, S]"),
            ("unknowns: [T, N]", "unknowns: [S, N]"),
            ("m2*y'' = m2*g - T", "m2*y'' = m2*g - S"),
        ],
    )
    assert [d.kind for d in renamed.key.diagram] == ["missing_force"]
    assert [e.verdict for e in renamed.equations] == ["wrong", "matches", "matches"]
    # a tension drawn with one sense on both blocks is still Newton's third law
    reversed_rope = [("vector: [0, T]}", "vector: [0, -T]}")]
    both = checked_against_key(tmp_path, key, reversed_rope)
    assert [d.kind for d in both.key.diagram] == ["third_law"]


ROPE_AND_GRIP = """\
title: A block resting on a rough table, held by a rope to a hanging block
given: {m1: kg, m2: kg, g: m/s^2}
points: {A: [0, 0], C1: [0, -1], C2: [-2, 0]}
bodies:
  hang: {mass: m1, center: C1}
  rest: {mass: m2, center: C2}
gravity: [0, -g]
forces:
  rope1: {body: hang, vector: [0, T]}
  rope2: {body: rest, vector: [T, 0]}
  grip: {body: rest, vector: [-F, 0]}
  table: {body: rest, vector: [0, N]}
unknowns: [T, F, N]
equations:
  - T = m1*g
  - T - F = 0
  - N = m2*g
answers:
  F: m1*g
"""


def test_a_rope_reversed_beside_friction_is_still_the_third_law(tmp_path):
    """A review of the second comparison: with the rope and static friction collinear at one
    point, setting the reversed rope aside as extra fitted the fixed T vacuously, and the
    friction became F − T, so the right answer F = m1·g was marked wrong."""
    from tests.support import checked_against_key

    key = tmp_path / "key.yaml"
    key.write_text(ROPE_AND_GRIP)
    reversed_rope = [
        ("rope2: {body: rest, vector: [T, 0]}", "rope2: {body: rest, vector: [-T, 0]}"),
        ("  - T - F = 0", "  - -T - F = 0"),
    ]
    result = checked_against_key(tmp_path, key, reversed_rope)
    assert [d.kind for d in result.key.diagram] == ["third_law"]
    assert [a.verdict for a in result.answers] == ["correct"]
