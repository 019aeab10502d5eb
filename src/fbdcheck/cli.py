"""Stage 8: the command line (DESIGN.md §5, a contract). Thin: parse flags, call, render.

Exit codes: 0 everything checked and correct; 1 mistakes found; 2 the input
could not be checked; 3 an internal error (a bug; ``--debug`` shows it).
"""

from __future__ import annotations

import sys

import click

from . import __version__

EXIT_INTERNAL = 3


class DefaultToCheck(click.Group):
    """``fbdcheck FILE...`` means ``fbdcheck check FILE...``."""

    GROUP_FLAGS = ("--debug", "--version", "-h", "--help")

    def parse_args(self, ctx: click.Context, args: list[str]) -> list[str]:
        i = 0
        while i < len(args) and args[i] in self.GROUP_FLAGS:
            i += 1
        if i < len(args) and args[i] not in self.commands:
            args = [*args[:i], "check", *args[i:]]
        return super().parse_args(ctx, args)


@click.group(cls=DefaultToCheck, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="fbdcheck")
@click.option("--debug", is_flag=True, help="Show a traceback on an internal error.")
@click.pass_context
def main(ctx: click.Context, debug: bool) -> None:
    """Check free-body diagrams and equations of motion.

    \b
    fbdcheck problem.yaml            same as: fbdcheck check problem.yaml
    fbdcheck check a.yaml b.yaml --format json
    """
    ctx.obj = {"debug": debug}


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["text", "json"]),
    default="text",
    show_default=True,
    help="Report format.",
)
@click.option(
    "--check",
    "mode",
    type=click.Choice(["fast", "exact", "proof"]),
    default="exact",
    show_default=True,
    help="Equivalence test: fast = float64 at random points; exact = rank tests modulo a "
    "63-bit prime; proof = exact, then a symbolic certificate for each correct equation.",
)
@click.option(
    "--time-limit",
    type=click.FloatRange(min=0.1),
    default=5.0,
    show_default=True,
    help="Seconds allowed per equation before it is reported undecided.",
)
@click.option("--seed", default="0", show_default=True, help="Seed of the random sample points.")
@click.option(
    "--key",
    "key_path",
    type=click.Path(dir_okay=False),
    help="An instructor's key: compare each diagram with it and judge the equations by its "
    "physics as well.",
)
@click.pass_context
def check(
    ctx: click.Context,
    files: tuple[str, ...],
    fmt: str,
    mode: str,
    time_limit: float,
    seed: str,
    key_path: str | None,
) -> None:
    """Check each FILE: DOF count, every equation, every answer.

    Exit status: 0 all correct, 1 mistakes found, 2 input not checkable, 3 internal error.
    """
    from .check import KeyInvalid, check_file, load_key
    from .report import render

    try:
        key = None
        if key_path is not None:
            key = load_key(key_path, time_limit=time_limit, seed=seed, mode=mode)
        options = {"time_limit": time_limit, "seed": seed, "mode": mode, "key": key}
        results = [check_file(f, **options) for f in files]
        render(fmt, results, sys.stdout)
    except KeyInvalid as exc:  # the key cannot be checked: nothing can be graded against it
        exc.result.title = f"(the key) {exc.result.title}".strip()
        results = [exc.result]
        render(fmt, results, sys.stdout)
    except BrokenPipeError:  # the reader went away (| head): nothing more to say
        sys.stderr.close()
        ctx.exit(1)
    except Exception as exc:  # an internal failure is a bug: say so briefly, exit 3
        if ctx.obj.get("debug"):
            raise
        click.echo(
            f"fbdcheck: internal error: {type(exc).__name__}: {exc} "
            "(run with --debug for a traceback; please report it)",
            err=True,
        )
        ctx.exit(EXIT_INTERNAL)
    ctx.exit(max(r.exit_code for r in results))
