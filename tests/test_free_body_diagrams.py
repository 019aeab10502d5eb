"""Issue 18: `fbdcheck draw` draws free-body diagrams a teacher would put on the board.

Everything is read back from the SVG's ``data-`` attributes: one panel per body, every
force on a body in its panel, an internal force on both bodies, equal and opposite and
with the same label; the drawn state satisfies the constraints; labels are symbols;
shapes follow the inertia; a 3D legend matches the projection; only .svg and .png are
written.
"""

from __future__ import annotations

import math
import re
from xml.etree import ElementTree as ET

import pytest
import sympy
from click.testing import CliRunner

from fbdcheck.cli import main
from fbdcheck.derivation import derive_file
from fbdcheck.drawing import draw_svg
from fbdcheck.drawing.configuration import PLACE
from fbdcheck.drawing.geometry import project
from fbdcheck.expressions import coordinate_symbol
from fbdcheck.mechanics.symbols import TIME_SYMBOL
from tests.support import PROBLEMS, problem_text

NS = {"s": "http://www.w3.org/2000/svg"}
SHIPPED = sorted(PROBLEMS.glob("*.yaml"))


def model_of(path):
    result, judge = derive_file(path, 5.0, "0", "exact")
    assert judge is not None, result.errors
    return judge.mech.model


def drawn(path, **options):
    model = model_of(path)
    return model, ET.fromstring(draw_svg(model, **options))


def panels(root):
    return {g.get("data-body"): g for g in root.iterfind("s:g[@class='panel']", NS)}


def arrows(panel):
    return list(panel.iterfind(".//s:line[@class='force']", NS))


def base_name(force: str, model) -> str:
    """The force an arrow draws (``pin (Ox)`` is a component of ``pin``)."""
    names = {f.name for f in model.forces}
    return force if force in names else force.rsplit(" (", 1)[0]


def direction(line) -> tuple[float, float]:
    x, y = line.get("data-direction").split(",")
    return float(x), float(y)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_each_body_has_its_own_panel_with_every_force_on_it(path):
    model, root = drawn(path)
    shown = panels(root)
    if len(model.bodies) == 1:
        assert len(shown) == 1
        return
    assert set(shown) == set(model.bodies)
    for body, panel in shown.items():
        on_it = {f.name for f in model.forces if f.body == body}
        drawn_here = {base_name(a.get("data-force"), model) for a in arrows(panel)}
        assert drawn_here <= on_it  # nothing of another body's
        assert {a.get("data-body") for a in arrows(panel)} <= {body}
        # every force on the body is drawn (one too small to draw at this state aside)
        assert on_it - drawn_here <= {f.name for f in model.forces if _zero_here(f, root, model)}


def _zero_here(force, root, model) -> bool:
    state = _state(root, model)
    values = {**state, **{u: 1 for u in model.unknowns}}
    return all(abs(float(sympy.sympify(c).subs(values).evalf())) < 1e-12 for c in force.vector)


def _state(root, model) -> dict:
    """The coordinates the picture was drawn at, and the defaults of the givens."""
    values = {}
    for item in filter(None, root.get("data-state").split(";")):
        name, value = item.split("=")
        values[coordinate_symbol(name)] = float(value)
    values[TIME_SYMBOL] = 0.0
    placing = {s for p in model.points.values() for c in p for s in sympy.sympify(c).free_symbols}
    values.update({u: (PLACE if u in placing else 0.0) for u in model.unknowns})
    for name, symbol in model.given.items():
        if symbol in model.given_values:
            values[symbol] = float(model.given_values[symbol])
        else:
            unit = model.scene.given[name].unit
            values[symbol] = 0.5 if unit is not None and unit.text == "rad" else 1.0
    for symbol, value in model.instant.items():
        values[symbol] = float(sympy.sympify(value).subs(values).evalf())
    for name, value in model.scene.draw.items():  # draw: {e: 0.4}
        if name in model.given:
            values[model.given[name]] = float(value.text)
    return values


@pytest.mark.parametrize(
    "name", ["cart-pendulum", "double-pendulum-rods", "two-disks-colliding", "a-frame"]
)
def test_an_internal_force_is_on_both_bodies_equal_and_opposite_with_one_label(name):
    model, root = drawn(PROBLEMS / f"{name}.yaml")
    shown = panels(root)
    pairs = [f for f in model.forces if f.kind == "reaction"]
    assert pairs
    for reaction in pairs:
        (action,) = [f for f in model.forces if f.source is reaction.source and f is not reaction]
        mine = [
            a for a in arrows(shown[reaction.body]) if a.get("data-force").startswith(reaction.name)
        ]
        theirs = [
            a for a in arrows(shown[action.body]) if a.get("data-force").startswith(action.name)
        ]
        assert mine and len(mine) == len(theirs)
        by_label = {a.get("data-label"): direction(a) for a in theirs}
        for a in mine:
            other = by_label[a.get("data-label")]  # the same label on the other body
            d = direction(a)
            assert d[0] == pytest.approx(-other[0], abs=1e-9)
            assert d[1] == pytest.approx(-other[1], abs=1e-9)


def test_system_draws_one_panel_without_the_internal_forces():
    model, root = drawn(PROBLEMS / "cart-pendulum.yaml", system=True)
    (panel,) = panels(root).values()
    names = {base_name(a.get("data-force"), model) for a in arrows(panel)}
    assert not names & {"pin", "pin (on cart)"}
    assert {"track", "weight of cart", "weight of rod"} <= names
    assert len(panel.findall(".//*[@class='body']", NS)) == 2


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_the_drawn_state_satisfies_the_constraints_and_the_points_are_there(path):
    model, root = drawn(path)
    state = _state(root, model)
    for source, expr in model.constraints:
        if any(str(s).endswith("'") for s in expr.free_symbols):
            continue
        assert abs(float(expr.subs(state).evalf())) < 1e-9, source.text
    for point in root.iterfind(".//s:circle[@class='point']", NS):
        at = [float(point.get(f"data-{a}")) for a in "xyz"[: model.dimension]]
        expected = [
            float(sympy.sympify(c).subs(state).evalf())
            for c in model.points[point.get("data-point")]
        ]
        assert at == pytest.approx(expected, abs=1e-9)


def test_an_atwood_machine_is_drawn_with_one_block_up_and_one_down():
    """The issue: both blocks at one height although y2 = -y1."""
    model, root = drawn(PROBLEMS / "atwood-massive-pulley.yaml")
    state = _state(root, model)
    y1, y2 = (state[coordinate_symbol(q)] for q in ("y1", "y2"))
    assert y2 == pytest.approx(-y1) and y1 != 0


def test_two_rods_of_a_double_pendulum_are_not_drawn_in_line():
    model, root = drawn(PROBLEMS / "double-pendulum-rods.yaml")
    state = _state(root, model)
    theta1, theta2 = (state[coordinate_symbol(q)] for q in ("theta1", "theta2"))
    assert abs(theta1 - theta2) > 0.3 and theta1 and theta2


@pytest.mark.parametrize(
    ("name", "body", "expected"),
    [
        ("rolling-disk-icr", "disk", {"m·g", "N", "F"}),
        ("atwood-massive-pulley", "block1", {"T_1", "m_1·g"}),
        ("atwood-massive-pulley", "pulley", {"T_1", "T_2", "O_x", "O_y", "M·g"}),
        ("block-rough-incline", "block", {"m·g", "N", "μ·N"}),
        ("cart-pendulum", "rod", {"P_x", "P_y", "m·g"}),
    ],
)
def test_labels_are_the_symbols_a_teacher_writes(name, body, expected):
    _, root = drawn(PROBLEMS / f"{name}.yaml")
    panel = panels(root)[body]
    assert {a.get("data-label") for a in arrows(panel)} == expected
    texts = {t.get("data-label") for t in panel.iterfind(".//s:text[@class='label']", NS)}
    assert expected <= texts
    sub = panel.find(".//s:text/s:tspan[@baseline-shift='sub']", NS)
    assert sub is not None or not any("_" in e for e in expected)


@pytest.mark.parametrize("name", ["coin-rolling-3d", "spinning-top", "boom-3d"])
def test_a_3d_legend_matches_the_oblique_projection(name):
    _, root = drawn(PROBLEMS / f"{name}.yaml")
    axes = {a.get("data-axis"): a for a in root.iterfind(".//s:g[@class='axes']/s:line", NS)}
    assert set(axes) == {"x", "y", "z"}
    for axis, unit in (("x", (1, 0, 0)), ("y", (0, 1, 0)), ("z", (0, 0, 1))):
        line = axes[axis]
        dx = float(line.get("x2")) - float(line.get("x1"))
        dy = -(float(line.get("y2")) - float(line.get("y1")))  # screen y is down
        px, py = (float(v) for v in project(unit))
        assert math.atan2(dy, dx) == pytest.approx(math.atan2(py, px), abs=1e-6), axis


def test_planar_axes_are_x_and_y():
    _, root = drawn(PROBLEMS / "rod-pinned.yaml")
    axes = {a.get("data-axis") for a in root.iterfind(".//s:g[@class='axes']/s:line", NS)}
    assert axes == {"x", "y"}


SPHERE = """\
title: A solid sphere rolling down an incline
given: {m: kg, r: m, g: m/s^2, beta: rad}
coordinates: {x: m, theta: rad}
points: {C: [x, r], P: [x, 0]}
bodies:
  ball: {mass: m, center: C, inertia: 2/5*m*r^2, angle: -theta}
forces:
  weight: {body: ball, at: C, vector: [m*g*sin(beta), -m*g*cos(beta)]}
  normal: {body: ball, at: P, vector: [0, N]}
  friction: {body: ball, at: P, vector: [-F, 0]}
unknowns: [N, F]
constraints: [x = r*theta]
equations:
  - m*x'' = m*g*sin(beta) - F
  - N = m*g*cos(beta)
  - 2/5*m*r^2*theta'' = F*r
"""


@pytest.mark.parametrize(
    ("inertia", "shape"),
    [("2/5*m*r^2", "sphere"), ("1/2*m*r^2", "disk"), ("m*r^2", "ring"), ("2/3*m*r^2", "shell")],
)
def test_a_round_body_is_drawn_as_its_inertia_says(tmp_path, inertia, shape):
    path = tmp_path / "ball.yaml"
    text = SPHERE.replace("2/5*m*r^2", inertia)
    path.write_text(text)
    _, root = drawn(path)
    body = root.find(".//*[@class='body']", NS)
    assert body.get("data-shape") == shape
    circle = body.find("s:circle", NS)
    assert float(circle.get("r")) == pytest.approx(gap(root, "C", "P"), abs=0.05)  # r: it touches P
    if shape == "sphere":
        assert body.find("s:ellipse[@class='equator']", NS) is not None


def test_a_coin_is_drawn_as_its_rim_through_the_contact_point():
    _, root = drawn(PROBLEMS / "coin-rolling-3d.yaml")
    rim = root.find(".//s:polygon[@class='body']", NS)
    assert rim.get("data-shape") == "disk"
    corners = [tuple(map(float, c.split(","))) for c in rim.get("points").split()]
    contact = root.find(".//s:circle[@data-point='P']", NS)
    p = (float(contact.get("cx")), float(contact.get("cy")))
    edges = zip(corners, corners[1:] + corners[:1], strict=True)
    assert min(_to_segment(p, a, b) for a, b in edges) < 1.0


def _to_segment(p, a, b) -> float:
    ab = (b[0] - a[0], b[1] - a[1])
    t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / (ab[0] ** 2 + ab[1] ** 2)
    t = min(1.0, max(0.0, t))
    return math.dist(p, (a[0] + t * ab[0], a[1] + t * ab[1]))


def test_a_block_is_a_block_and_a_bead_a_dot(tmp_path):
    _, root = drawn(PROBLEMS / "block-rough-incline.yaml")
    assert root.find(".//*[@class='body']", NS).get("data-shape") == "block"
    path = tmp_path / "bead.yaml"
    path.write_text(problem_text("block-rough-incline").replace("block", "bead"))
    _, root = drawn(path)
    assert root.find(".//*[@class='body']", NS).get("data-shape") == "dot"


@pytest.mark.parametrize("name", ["fbd.pdf", "fbd.jpg", "fbd", "fbd.svg.txt"])
def test_draw_refuses_a_format_it_does_not_write(tmp_path, name):
    out = tmp_path / name
    result = CliRunner().invoke(main, ["draw", str(PROBLEMS / "rod-pinned.yaml"), "-o", str(out)])
    assert result.exit_code == 2
    assert "use .svg or .png" in result.output
    assert not out.exists()  # never a mislabelled file


def test_draw_writes_the_system_picture_on_request(tmp_path):
    out = tmp_path / "fbd.svg"
    path = str(PROBLEMS / "cart-pendulum.yaml")
    assert CliRunner().invoke(main, ["draw", path, "-o", str(out), "--system"]).exit_code == 0
    assert len(panels(ET.parse(out).getroot())) == 1
    assert CliRunner().invoke(main, ["draw", path, "-o", str(out)]).exit_code == 0
    assert set(panels(ET.parse(out).getroot())) == {"cart", "rod"}


def supports_of(root):
    return [
        (g.get("data-kind"), tuple(float(v) for v in g.get("data-normal").split(",")))
        for g in root.iterfind(".//s:g[@class='support']", NS)
    ]


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("rolling-disk-icr", [("surface", (0, 1))]),  # the incline under P (x along it)
        ("rod-pinned", [("pin", None)]),  # the pin at O: the reaction in components
        ("ladder-icr", [("surface", (1, 0)), ("surface", (0, 1))]),  # the wall and the floor
        ("block-rough-incline", [("surface", (0, 1))]),
    ],
)
def test_supports_are_drawn_under_the_reactions_from_outside(name, expected):
    _, root = drawn(PROBLEMS / f"{name}.yaml")
    found = supports_of(root)
    assert sorted(k for k, _ in found) == sorted(k for k, _ in expected)
    for kind, normal in expected:
        if normal is not None:
            assert any(k == kind and n == pytest.approx(normal, abs=1e-6) for k, n in found), found


def test_a_string_s_pull_is_no_support():
    _, root = drawn(PROBLEMS / "atwood-massive-pulley.yaml")
    shown = panels(root)
    assert supports_of(shown["block1"]) == [] and supports_of(shown["block2"]) == []
    assert [k for k, _ in supports_of(shown["pulley"])] == ["pin"]  # the axle


def test_a_pin_between_two_bodies_is_no_support():
    _, root = drawn(PROBLEMS / "cart-pendulum.yaml")
    shown = panels(root)
    assert supports_of(shown["rod"]) == []  # the pin at P is the cart's, drawn on both
    assert [k for k, _ in supports_of(shown["cart"])] == ["surface"]  # the track


def test_the_coordinates_positive_senses_are_shown():
    _, root = drawn(PROBLEMS / "rolling-disk-icr.yaml")
    marks = {
        m.get("data-coordinate"): m
        for m in root.iterfind(".//*[@class='coordinate']", NS)
        if m.get("data-coordinate")
    }
    assert set(marks) == {"x", "theta"}
    assert marks["x"].get("data-direction") == "1,0"  # C moves along +x as x grows
    assert marks["theta"].get("data-sense") == "clockwise"  # angle: -theta
    _, rod = drawn(PROBLEMS / "rod-pinned.yaml")
    (theta,) = rod.iterfind(".//*[@data-coordinate]", NS)
    assert theta.get("data-sense") == "counter-clockwise"


def test_the_incline_angle_is_marked_between_the_weight_and_the_normal():
    _, root = drawn(PROBLEMS / "block-rough-incline.yaml")
    (angle,) = root.iterfind(".//s:g[@class='angle']", NS)
    assert angle.get("data-angle") == "beta"
    assert "β" in {t.get("data-label") for t in root.iterfind(".//s:text", NS)}
    _, level = drawn(PROBLEMS / "rod-pinned.yaml")  # the weight along the vertical
    assert level.find(".//s:g[@class='angle']", NS) is None


@pytest.mark.parametrize(
    ("look", "shape"),
    [
        ("{shape: sphere, size: r}", "sphere"),
        ("{shape: ring}", "ring"),  # the size from the inertia (r)
        ("{shape: block}", "block"),
        ("{shape: rod}", "rod"),
    ],
)
def test_a_body_s_draw_key_states_its_shape(tmp_path, look, shape):
    """Issue 18: `draw: {shape, size}` per body; the inertia says a disk (½·m·r²)."""
    path = tmp_path / "ball.yaml"
    text = SPHERE.replace("2/5*m*r^2", "1/2*m*r^2")
    path.write_text(text.replace("angle: -theta}", f"angle: -theta, draw: {look}}}"))
    _, root = drawn(path)
    assert root.find(".//*[@class='body']", NS).get("data-shape") == shape
    assert check_ok(path)  # drawing hints change nothing in the physics


def test_a_stated_size_is_the_radius_drawn(tmp_path):
    path = tmp_path / "ball.yaml"
    path.write_text(SPHERE.replace("angle: -theta}", "angle: -theta, draw: {size: 2*r}}"))
    _, root = drawn(path)
    circle = root.find(".//*[@class='body']/s:circle", NS)
    assert float(circle.get("r")) == pytest.approx(2 * gap(root, "C", "P"), abs=0.05)


@pytest.mark.parametrize(
    ("look", "said"),
    [
        ("{shape: sphear}", "'sphear' is not a shape drawn"),
        ("{size: x''}", "is not an expression of the givens"),
        ("{size: N}", "is not an expression of the givens"),
        ("{at: Z}", "'Z' is not a declared point"),
        ("{colour: red}", "unknown key 'colour' in draw: of ball"),
    ],
)
def test_a_draw_hint_the_picture_cannot_use_is_a_lint_warning_not_an_error(tmp_path, look, said):
    """A cosmetic hint never invalidates a file (a student's grade must not hang on it):
    the file checks and draws as if it were not there, and lint says what is wrong."""
    from fbdcheck.lint import lint_file

    path = tmp_path / "ball.yaml"
    path.write_text(SPHERE.replace("angle: -theta}", f"angle: -theta, draw: {look}}}"))
    assert check_ok(path)
    _, root = drawn(path)
    assert root.find(".//*[@class='body']", NS).get("data-shape") == "sphere"  # its inertia
    (finding,) = [f for f in lint_file(path).findings if f.check == "draw-hint"]
    assert said in finding.message and finding.level == "warning"
    line = next(i for i, ln in enumerate(SPHERE.splitlines(), 1) if "ball:" in ln)
    assert finding.line == line


def gap(root, a: str, b: str) -> float:
    """The distance in pixels between two drawn points."""
    p, q = (root.find(f".//s:circle[@data-point='{n}']", NS) for n in (a, b))
    return math.dist(
        (float(p.get("cx")), float(p.get("cy"))), (float(q.get("cx")), float(q.get("cy")))
    )


def check_ok(path) -> bool:
    return CliRunner().invoke(main, ["check", str(path)]).exit_code == 0


def test_a_spring_and_damper_are_drawn_at_the_default_state_with_their_symbols():
    """A teacher's review: at the default state the spring was at its natural length (no
    force, not drawn) and the damper still (no rate): neither was on the block."""
    _, root = drawn(PROBLEMS / "spring-mass-damper.yaml")
    labels = {a.get("data-label") for a in arrows(root)}
    assert "k·Δℓ + c·ℓ'" in labels


def test_a_push_by_a_hand_has_no_support_behind_it():
    _, root = drawn(PROBLEMS / "crate-tipping.yaml")
    assert [k for k, _ in supports_of(root)] == ["surface"]  # the floor under K only
    (normal,) = [n for _, n in supports_of(root)]
    assert normal == pytest.approx((0, 1))


def test_friction_at_a_foot_is_not_taken_for_the_normal():
    """A teacher's review: a wall was drawn at the ladder's foot, across the friction."""
    _, root = drawn(PROBLEMS / "ladder-impending-slip.yaml")
    normals = sorted((round(x, 6), round(y, 6)) for _, (x, y) in supports_of(root))
    assert normals == [(0, 1), (1, 0)]  # the floor at A and the wall at B


def test_a_massless_beam_is_drawn_between_its_points_not_round_its_moment_point():
    _, root = drawn(PROBLEMS / "beam-linear-load.yaml")
    bar = root.find(".//s:line[@class='body']", NS)
    xs = sorted((float(bar.get("x1")), float(bar.get("x2"))))
    ends = [float(root.find(f".//s:circle[@data-point='{p}']", NS).get("cx")) for p in ("A", "B")]
    assert xs == pytest.approx(sorted(ends), abs=0.05)


def test_the_system_draws_each_body_by_its_own_points():
    model, root = drawn(PROBLEMS / "a-frame.yaml", system=True)
    for body in root.iterfind(".//*[@class='body']", NS):
        corners = (body.get("points") or "").split()
        assert len(corners) <= len(model.points) - 1, body.get("data-body")


def test_a_couple_is_labelled_by_its_moment():
    _, root = drawn(PROBLEMS / "driven-wheel.yaml")
    assert "τ" in {t.get("data-label") for t in root.iterfind(".//s:text", NS)}


def test_an_icr_moment_point_is_marked_where_the_body_turns_about():
    """A teacher's review: moments about ICR were not marked (the ICR is no declared point).
    It is found at the drawn state: the contact of a rolling disk; for the ladder sliding
    between wall and floor, a point L/2 from its centre (its comment says so)."""
    _, root = drawn(PROBLEMS / "rolling-disk-icr.yaml")
    (mark,) = root.iterfind(".//s:g[@class='moment-point']", NS)
    assert mark.get("data-point") == "ICR"
    centre = mark.find("s:circle", NS)
    contact = root.find(".//s:circle[@data-point='P']", NS)
    assert (float(centre.get("cx")), float(centre.get("cy"))) == pytest.approx(
        (float(contact.get("cx")), float(contact.get("cy"))), abs=0.01
    )
    assert "ICR" in {t.get("data-label") for t in root.iterfind(".//s:text", NS)}
    model, ladder = drawn(PROBLEMS / "ladder-icr.yaml")
    (mark,) = ladder.iterfind(".//s:g[@class='moment-point']", NS)
    icr = mark.find("s:circle", NS)
    c = ladder.find(".//s:circle[@data-point='C']", NS)
    a = ladder.find(".//s:circle[@data-point='A']", NS)
    b = ladder.find(".//s:circle[@data-point='B']", NS)
    half = (
        math.dist(
            (float(a.get("cx")), float(a.get("cy"))), (float(b.get("cx")), float(b.get("cy")))
        )
        / 2
    )
    from_c = math.dist(
        (float(icr.get("cx")), float(icr.get("cy"))), (float(c.get("cx")), float(c.get("cy")))
    )
    assert from_c == pytest.approx(half, abs=0.05)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_no_arrow_is_drawn_over_another(path):
    """A teacher's review: a weight down from the centre lay on a normal force up from
    the contact below it (disk on a moving plank); such arrows are set side by side."""
    from fbdcheck.drawing import collinear_overlap

    _, root = drawn(path)
    for panel in panels(root).values():
        lines = [tuple(float(a.get(k)) for k in ("x1", "y1", "x2", "y2")) for a in arrows(panel)]
        for i, a in enumerate(lines):
            assert not any(collinear_overlap(a, b) for b in lines[i + 1 :]), (path.stem, a)


def test_collinear_overlap_tells_arrows_on_one_line_from_parallel_ones():
    from fbdcheck.drawing import collinear_overlap

    assert collinear_overlap((0, 0, 0, 100), (0, 50, 0, 150))  # one line, 50 px shared
    assert collinear_overlap((0, 0, 0, 100), (1, 100, 1, 10))  # opposite senses, 1 px apart
    assert not collinear_overlap((0, 0, 0, 100), (8, 0, 8, 100))  # side by side
    assert not collinear_overlap((0, 0, 0, 100), (0, 102, 0, 200))  # end to end
    assert not collinear_overlap((0, 0, 0, 100), (0, 0, 100, 0))  # at right angles


def test_system_leaves_out_a_string_s_tension_between_its_bodies():
    """A teacher's review: with --system the Atwood machine's T1 and T2 were drawn as if
    from outside; an unknown on two of the bodies is a force between them."""
    model, root = drawn(PROBLEMS / "atwood-massive-pulley.yaml", system=True)
    names = {base_name(a.get("data-force"), model) for a in arrows(root)}
    assert names == {"axle", "weight of block1", "weight of block2", "weight of pulley"}
    _, apart = drawn(PROBLEMS / "atwood-massive-pulley.yaml")
    assert "T_1" in {a.get("data-label") for a in arrows(panels(apart)["block1"])}


def test_the_system_draws_a_string_s_strands():
    _, root = drawn(PROBLEMS / "atwood-massive-pulley.yaml", system=True)
    (rope,) = root.iterfind(".//s:path[@class='string']", NS)
    assert rope.get("data-contact") == "rope"
    ends = [
        tuple(map(float, m.split(","))) for m in re.findall(r"[ML]([-\d.]+,[-\d.]+)", rope.get("d"))
    ]
    where = {
        p: (float(c.get("cx")), float(c.get("cy")))
        for p in ("C1", "A", "B", "C2")
        for c in [root.find(f".//s:circle[@data-point='{p}']", NS)]
    }
    expected = [where["C1"], where["A"], where["B"], where["C2"]]
    flat = [v for p in ends for v in p]
    assert flat == pytest.approx([v for p in expected for v in p], abs=0.01)
    _, apart = drawn(PROBLEMS / "atwood-massive-pulley.yaml")
    assert apart.find(".//s:path[@class='string']", NS) is None  # a body's own: cut
