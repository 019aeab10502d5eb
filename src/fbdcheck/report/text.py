"""The human report: a DOF table like TABLE 1 of the notes, then each equation and why."""

from __future__ import annotations

from typing import TextIO

from ..results import FileResult

STYLE = {
    "matches": "green",
    "combination": "green",
    "wrong": "bold red",
    "vacuous": "yellow",
    "undecided": "yellow",
    "unparsed": "bold red",
    "correct": "green",
}
MARK = {"matches": "✓", "combination": "✓", "correct": "✓", "vacuous": "·", "undecided": "?"}
STATUS = {
    "pass": ("PASS", "bold green"),
    "fail": ("FAIL", "bold red"),
    "invalid": ("INVALID", "bold red"),
}


def render_text(results: list[FileResult], stream: TextIO) -> None:
    """for people: the DOF table, each equation's verdict and why (colour on a terminal)"""
    from rich.console import Console

    console = Console(file=stream, highlight=False)
    for r in results:
        _render_file(console, r)


def _dof_table(r: FileResult):
    from rich.markup import escape
    from rich.table import Table

    d = r.dof
    assert d is not None
    table = Table(box=None, show_header=False, padding=(0, 2, 0, 4))
    table.add_column(style="bold")
    table.add_column(justify="right")
    table.add_column()
    plural = "s" if d.constraints != 1 else ""
    squares = "yes" if d.squares_away else "[red]no[/red]"
    table.add_row("coordinates", str(d.coordinates), "")
    table.add_row("constraints", str(d.constraints), "")
    table.add_row("degrees of freedom", str(d.dof), "")
    table.add_row("unknowns", str(len(d.unknowns)), escape(", ".join(d.unknowns)))
    table.add_row(
        "equations available",
        str(d.equations_available),
        f"{d.newton_euler} Newton–Euler + {d.constraints} constraint{plural}",
    )
    table.add_row("squares away", squares, "equations available = unknowns")
    table.add_row("you need", str(d.equations_needed), "independent equations of motion")
    return table


def _render_file(console, r: FileResult) -> None:
    from rich.markup import escape
    from rich.padding import Padding
    from rich.text import Text

    word, style = STATUS[r.status]
    title = f" — {escape(r.title)}" if r.title else ""
    console.print(f"[bold]{escape(r.path)}[/bold]{title}")
    for e in r.errors:
        console.print(f"  [red]{escape(e.format(r.path))}[/red]", soft_wrap=True)
    if r.dof is not None:
        console.print("  [bold underline]Degrees of freedom[/] (notes, TABLE 1)")
        console.print(_dof_table(r))
    for p in r.problems:
        console.print(f"  [red]{escape(p)}[/red]")
    if r.key is not None:
        console.print(f"  [bold underline]Diagram against the key[/] ({escape(r.key.path)})")
        for d in r.key.diagram:
            console.print(f"  [red]✗ {escape(d.message)}[/red]")
        if not r.key.diagram:
            console.print("  [green]✓ the same forces and couples as the key's[/green]")
        renamed = [f"{k} = {v}" for k, v in r.key.unknowns.items() if k != v]
        if renamed:
            console.print(f"  your unknowns in the key's terms: {escape(', '.join(renamed))}")
    if r.equations:
        console.print("  [bold underline]Equations[/]")
    for eq in r.equations:
        s = STYLE.get(eq.verdict, "")
        mark = MARK.get(eq.verdict, "✗")
        console.print(f"  [{s}]{mark}[/{s}] {eq.index:>2}  line {eq.line:<4} {escape(eq.text)}")
        console.print(Padding(Text(eq.message, style=s), (0, 0, 0, 11)))
        for d in eq.diagnosis[1:]:
            label = "expected" if d.kind == "reference" else "also"
            if d.message not in eq.message:
                console.print(Padding(Text(f"{label}: {d.message}"), (0, 0, 0, 11)))
    if r.undetermined:
        console.print(
            f"  [red]Your correct equations leave {escape(', '.join(r.undetermined))} "
            "undetermined: an equation is missing.[/red]"
        )
    elif r.dof is not None and any(e.verdict in ("matches", "combination") for e in r.equations):
        console.print("  Your correct equations determine every unknown.")
    if r.answers:
        console.print("  [bold underline]Answers[/]")
    for a in r.answers:
        s = STYLE.get(a.verdict, "bold red")
        mark = MARK.get(a.verdict, "✗")
        expected = (
            f"; expected {escape(a.expected)}" if a.verdict != "correct" and a.expected else ""
        )
        reason = f" ({escape(a.message)})" if a.message else ""
        console.print(
            f"  [{s}]{mark} {escape(a.quantity)} = {escape(a.given)}: "
            f"{a.verdict}{reason}{expected}[/{s}]"
        )
        for d in a.diagnosis:
            console.print(Padding(Text(d.message), (0, 0, 0, 4)))
    console.print(f"  [{style}]{word}[/{style}]\n")
