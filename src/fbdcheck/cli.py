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


def check_options(command):  # noqa: ANN001, ANN201
    """--check, --time-limit and --seed: how equations are compared (check and grade)."""
    options = [
        click.option(
            "--check",
            "mode",
            type=click.Choice(["fast", "exact", "proof"]),
            default="exact",
            show_default=True,
            help="Equivalence test: fast = float64 at random points; exact = rank tests modulo "
            "a 63-bit prime; proof = exact, then a symbolic certificate for each correct "
            "equation.",
        ),
        click.option(
            "--time-limit",
            type=click.FloatRange(min=0.1),
            default=5.0,
            show_default=True,
            help="Seconds allowed per equation before it is reported undecided.",
        ),
        click.option(
            "--seed", default="0", show_default=True, help="Seed of the random sample points."
        ),
    ]
    for option in reversed(options):
        command = option(command)
    return command


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["text", "json", "markdown"]),
    default="text",
    show_default=True,
    help="Report format.",
)
@check_options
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


GRADE_FORMATS = ("csv", "jsonl", "gradescope", "prairielearn")


@main.command()
@click.argument("key", type=click.Path(dir_okay=False))
@click.argument("submissions", nargs=-1, required=True)
@click.option("-o", "--output", type=click.Path(), help="Gradebook file (default: stdout).")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(GRADE_FORMATS),
    default="csv",
    show_default=True,
    help="Format of -o: a CSV gradebook, JSON lines, or an LMS results.json (Gradescope, "
    "PrairieLearn; with several submissions -o is a folder of STUDENT.json).",
)
@click.option("-j", "--jobs", type=click.IntRange(min=1), help="Parallel checks [all cores].")
@click.option("--rubric", "rubric_path", type=click.Path(dir_okay=False), help="Rubric file.")
@click.option("--feedback", type=click.Path(file_okay=False), help="Write STUDENT.md here.")
@click.option("--summary", type=click.Path(dir_okay=False), help="Class summary (.md or .json).")
@click.option("--jsonl", type=click.Path(dir_okay=False), help="Also write JSON lines here.")
@click.option("--store", type=click.Path(dir_okay=False), help="Result store [next to -o].")
@click.option("--fresh", is_flag=True, help="Ignore stored results; grade everything again.")
@check_options
@click.option(
    "--submission-time-limit",
    type=click.FloatRange(min=0.1),
    default=60.0,
    show_default=True,
    help="Seconds per submission, wall clock; past it the submission is ungradable.",
)
@click.option(
    "--memory-limit",
    type=click.IntRange(min=64),
    default=2048,
    show_default=True,
    help="Megabytes a submission's check may allocate.",
)
@click.option("--scheduler", help="Grade on a Dask cluster at this address (fbdcheck[dask]).")
@click.pass_context
def grade(ctx: click.Context, key: str, submissions: tuple[str, ...], **o) -> None:  # noqa: ANN003
    """Grade SUBMISSIONS (files, folders, globs) against KEY.

    \b
    fbdcheck grade key.yaml submissions/ -o grades.csv --feedback feedback/ --summary summary.md
    fbdcheck grade key.yaml /autograder/submission --format gradescope \\
        -o /autograder/results/results.json

    Exit status: 0 every submission has a row (graded or ungradable), 2 the key,
    rubric or arguments cannot be used, 3 internal error.
    """
    from .cli_grade import run_grade

    try:
        code = run_grade(key, list(submissions), o)
    except Exception as exc:  # an internal failure is a bug: say so briefly, exit 3
        if ctx.obj.get("debug"):
            raise
        click.echo(f"fbdcheck: internal error: {type(exc).__name__}: {exc}", err=True)
        code = EXIT_INTERNAL
    ctx.exit(code)


@main.command()
@click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write it here.")
def schema(output: str | None) -> None:
    """Print the JSON Schema (draft-07) of the problem format, for editors.

    \b
    Point the YAML language server at it with a first line such as
      # yaml-language-server: $schema=fbd.schema.json
    (fbdcheck schema -o fbd.schema.json writes it beside your files).
    """
    from .schema import packaged_schema

    text = packaged_schema()
    if output:
        from pathlib import Path

        Path(output).write_text(text, encoding="utf-8")
    else:
        click.echo(text, nl=False)
