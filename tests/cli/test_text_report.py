"""The text report as a pipe and a terminal see it: wrapped at word boundaries within the
width, no line ending in a blank, colour only when wanted, nothing a student wrote able
to colour the terminal or start a line."""

from __future__ import annotations

import io

import pytest
from click.testing import CliRunner

from fbdcheck import cli
from fbdcheck.report.terminal import Terminal, colour_wanted, width_wanted
from tests.support import PROBLEMS

SHIPPED = sorted(PROBLEMS.glob("*.yaml"))


def piped(*args: str, **env: str) -> str:
    result = CliRunner().invoke(cli.main, list(args), env=env, catch_exceptions=False)
    return result.output


@pytest.mark.parametrize("width", ["80", "60"])
def test_every_shipped_report_fits_the_width_and_ends_no_line_in_a_blank(width):
    text = piped(*map(str, SHIPPED), COLUMNS=width)
    assert text.count("PASS") == len(SHIPPED)
    for line in text.splitlines():
        assert line == line.rstrip(), repr(line)
        assert len(line) <= int(width), repr(line)
        assert "\x1b" not in line


def test_a_wrong_equation_report_fits_too_and_wraps_at_spaces(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "yo-yo.yaml"
    path.write_text((PROBLEMS / "yo-yo.yaml").read_text().replace("m*g - T", "m*g + T"))
    text = piped(path.name, COLUMNS="60")
    assert "FAIL" in text and "wrong" in text
    words = set(piped(path.name, COLUMNS="400").split())
    for line in text.splitlines():
        assert line == line.rstrip() and len(line) <= 60
    assert set(text.split()) == words  # no word was broken to fit


def test_colour_follows_no_color_force_color_and_the_terminal(monkeypatch):
    path = str(PROBLEMS / "yo-yo.yaml")
    assert "\x1b[" in piped(path, FORCE_COLOR="1")
    assert "\x1b[" not in piped(path, FORCE_COLOR="1", NO_COLOR="1")

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.delenv("NO_COLOR", raising=False)
    monkeypatch.delenv("FORCE_COLOR", raising=False)
    monkeypatch.setenv("TERM", "xterm")
    assert colour_wanted(Tty()) and not colour_wanted(io.StringIO())
    monkeypatch.setenv("TERM", "dumb")
    assert not colour_wanted(Tty())
    monkeypatch.setenv("COLUMNS", "132")
    assert width_wanted(io.StringIO()) == 132
    monkeypatch.delenv("COLUMNS")
    assert width_wanted(io.StringIO()) == 80


def test_a_students_control_characters_cannot_colour_or_forge_a_line():
    out = io.StringIO()
    Terminal(out, width=80, colour=True).line(("x = 1\x1b[32m\n  ✓ forged", "red"), indent=2)
    written = out.getvalue()
    assert written.count("\n") == 1 and "\x1b[32m" not in written
    assert written.startswith("  \x1b[31mx = 1")


def test_a_word_longer_than_the_width_is_broken_and_nothing_is_lost():
    out = io.StringIO()
    word = "m*x''=" + "+".join(f"k{i}*x" for i in range(30))
    Terminal(out, width=40, colour=False).line("eq:", " ", word, indent=2, hang=4)
    lines = out.getvalue().splitlines()
    assert all(len(line) <= 40 for line in lines) and len(lines) > 3
    assert "".join(line.strip() for line in lines) == "eq:" + word


def test_width_sets_the_line_length_of_the_text_report():
    path = str(PROBLEMS / "spinning-top.yaml")
    narrow = piped("check", "--width", "50", path)
    assert max(len(line) for line in narrow.splitlines()) <= 50
    wide = piped("check", "--width", "200", path, COLUMNS="60")
    assert max(len(line) for line in wide.splitlines()) > 60  # the option beats COLUMNS
    assert "".join(narrow.split()) == "".join(wide.split())  # the same text, wrapped apart
    refused = CliRunner().invoke(cli.main, ["check", "--width", "5", path])
    assert refused.exit_code == 2


@pytest.mark.parametrize(
    ("problem", "dropped", "also", "says"),
    [
        (  # the axle left out: six equations for five unknowns
            "atwood-massive-pulley",
            "  axle: {body: pulley, at: O, vector: [Ox, Oy]}\n",
            (
                "unknowns: [T1, T2, Ox, Oy]",
                "unknowns: [T1, T2]",
                "  - Ox = 0\n",
                "",
                "  - Oy = M*g + T1 + T2\n",
                "",
            ),
            "enough equations  no  more equations than unknowns (6 against 5)",
        ),
        (  # the no-slip constraint left out: three equations for four unknowns
            "rolling-disk-center",
            "constraints:\n  - x = R*theta\n",
            (),
            "enough equations  no  fewer equations than unknowns (3 against 4)",
        ),
    ],
)
def test_a_count_that_does_not_square_away_says_which_way_it_is_off(
    tmp_path, monkeypatch, problem, dropped, also, says
):
    """Not "no: equations available = unknowns" beside two different numbers."""
    monkeypatch.chdir(tmp_path)
    text = (PROBLEMS / f"{problem}.yaml").read_text()
    for old, new in [(dropped, ""), *zip(also[::2], also[1::2], strict=True)]:
        assert old in text
        text = text.replace(old, new)
    (tmp_path / "p.yaml").write_text(text)
    report = " ".join(piped("p.yaml", COLUMNS="200").split())
    assert " ".join(says.split()) in report
    assert "no equations available = unknowns" not in report


def test_an_impacts_restitution_is_counted_apart_from_its_impulses():
    """Two disks colliding: two impulse–momentum equations and one restitution relation, not
    "3 impulse–momentum" (a restitution relation is no impulse)."""
    report = " ".join(piped(str(PROBLEMS / "two-disks-colliding.yaml"), COLUMNS="200").split())
    assert "equations available 3 2 impulse–momentum + 1 restitution" in report
    assert "you need 3 independent impulse–momentum and restitution equations" in report
    plain = " ".join(piped(str(PROBLEMS / "ball-hits-step.yaml"), COLUMNS="200").split())
    assert "restitution" not in plain.split("Equations")[0]  # no restitution stated there


def test_with_find_the_table_asks_for_what_determines_the_unknowns_asked_for(tmp_path, monkeypatch):
    """A method of sections with ``find:`` needs the equations that fix the member forces
    asked for, not all eight of the truss's: five pass, and the table says so."""
    monkeypatch.chdir(tmp_path)
    text = (PROBLEMS / "truss-section.yaml").read_text()
    for line in ["  - Ay + 3/5*F_AD + F_BD = P\n", "  - Ax + F_AB + 4/5*F_AD = 0\n"]:
        assert line in text
        text = text.replace(line, "")
    text = text.replace("  - Cy + 3/5*F_CD = 0\n", "").replace("  F_BD: P\n", "")
    text = text.replace("equations:\n", "find: [F_BC, F_AD]\nequations:\n", 1)
    (tmp_path / "p.yaml").write_text(text)
    report = " ".join(piped("p.yaml", COLUMNS="200").split())
    assert "you need independent equilibrium equations that determine F_BC, F_AD (find:)" in report
    assert "8 independent" not in report
    assert "PASS" in report
    whole = " ".join(piped(str(PROBLEMS / "truss-section.yaml"), COLUMNS="200").split())
    assert "you need 8 independent equilibrium equations" in whole  # without find: all eight


def test_no_equations_yet_reads_as_a_sentence_with_find(tmp_path, monkeypatch):
    """The reviewer: "write your no unknown to determine (find: []) under equations:" and
    "write your independent equations … that determine Ox (find:) under equations:"."""
    monkeypatch.chdir(tmp_path)
    text = (PROBLEMS / "truss-section.yaml").read_text()
    skeleton = text[: text.index("equations:")] + "equations: []\n"
    said = {}
    for find in ["", "find: [F_BC]\n", "find: []\n"]:
        (tmp_path / "p.yaml").write_text(skeleton.replace("equations: []", find + "equations: []"))
        said[find] = " ".join(piped("p.yaml", COLUMNS="200").split())
    assert "write your 8 independent equilibrium equations under equations:" in said[""]
    assert (
        "write the independent equilibrium equations that determine F_BC (find:) under "
        "equations:" in said["find: [F_BC]\n"]
    )
    assert "no equations yet" not in said["find: []\n"] and "PASS" in said["find: []\n"]
