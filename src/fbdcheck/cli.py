"""The cli stage: the command line (docs/design.md §5, a contract). Thin: flags, call, render.

Exit codes: 0 everything checked and correct; 1 mistakes found; 2 the input
could not be checked; 3 an internal error (a bug; ``--debug`` shows it).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager
from typing import TYPE_CHECKING, TextIO, TypedDict

import click

from . import __version__, collection, deferred
from .deadline import OutOfTime
from .starters import KINDS

deferred.install()  # sympy's tensor algebra only if something asks for it (a tenth of start-up)

if TYPE_CHECKING:
    from .config import Settings

EXIT_INTERNAL = 3


class CheckOptions(TypedDict):
    """The settings ``check`` passes on to deriving the key and checking each file."""

    time_limit: float
    seed: str
    mode: str


class DefaultToCheck(click.Group):
    """``fbdcheck FILE...`` means ``fbdcheck check FILE...``."""

    GROUP_FLAGS = ("--debug", "--version", "-h", "--help")

    def invoke(self, ctx: click.Context):
        """The one error boundary: click's own errors and exits pass (usage errors exit
        2); a file that cannot be written exits 2; anything else is a bug and exits 3."""
        try:
            return super().invoke(ctx)
        except (click.exceptions.Exit, click.ClickException, click.Abort, SystemExit):
            raise
        except BrokenPipeError:  # the reader went away (| head): nothing more to say
            sys.stderr.close()
            ctx.exit(1)
        except (Exception, OutOfTime) as exc:  # an internal failure is a bug: exit 3
            if ctx.params.get("debug"):
                raise
            if isinstance(exc, OSError) and exc.filename is not None:  # a file of the user's
                where, why = exc.filename, exc.strerror or exc
                click.echo(f"fbdcheck: cannot write {where}: {why}", err=True)
                ctx.exit(2)
            click.echo(
                f"fbdcheck: internal error: {type(exc).__name__}: {exc} "
                "(run with --debug for a traceback; please report it)",
                err=True,
            )
            ctx.exit(EXIT_INTERNAL)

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


def run() -> None:
    """The console command, ``fbdcheck``: :func:`main` in a process that ends with it (so
    the garbage collector can leave what it loaded alone: :mod:`fbdcheck.collection`).
    A program that goes on after a command calls :func:`main`, not this: everything alive
    here stays out of the collector's sight for the rest of the process."""
    collection.short_lived()
    try:
        main()
    finally:
        collection.ending()


class Seconds(click.ParamType):
    """A finite number of seconds within the limits the configuration allows too."""

    name = "seconds"

    def convert(self, value, param, ctx):
        import math

        from .config import MAX_TIME_LIMIT, MIN_TIME_LIMIT

        try:
            seconds = float(value)
        except (TypeError, ValueError):
            self.fail(f"{value!r} is not a number of seconds", param, ctx)
        if not (math.isfinite(seconds) and MIN_TIME_LIMIT <= seconds <= MAX_TIME_LIMIT):
            self.fail(f"{value} is not from {MIN_TIME_LIMIT:g} to {MAX_TIME_LIMIT:g} s", param, ctx)
        return seconds


class Registered(click.Choice):
    """A choice among a registry's names (in its order), read only when needed (the
    registries live in stages that import sympy; ``fbdcheck --version`` need not wait)."""

    def __init__(self, names: Callable[[], Iterable[str]]):
        self._names = names
        super().__init__(())

    @property
    def choices(self) -> tuple[str, ...]:
        return tuple(self._names())

    @choices.setter
    def choices(self, value: object) -> None:  # click's __init__ sets it; the registry wins
        pass


class Described(click.Option):
    """An option whose help is written from a registry when help is shown."""

    def __init__(self, *args, describe: Callable[[], str], **kwargs):
        self._describe = describe
        super().__init__(*args, **kwargs)

    def get_help_record(self, ctx: click.Context) -> tuple[str, str] | None:
        self.help = self._describe()
        return super().get_help_record(ctx)


def _described(what: str, module: str, function: str) -> str:
    """``what`` followed by each registered name's one line (``module.function()``)."""
    from importlib import import_module

    return f"{what}: {getattr(import_module(f'fbdcheck.{module}'), function)()}."


def _modes() -> dict[str, str]:
    from .verdicts.modes import MODES

    return MODES


def _modes_help() -> str:
    ways = "; ".join(f"{name} = {what}" for name, what in _modes().items())
    return f"Equivalence test: {ways}.  [default: exact]"


def check_options(command):
    """--check, --time-limit, --seed and --budget: how equations are compared, and for how
    long (check, grade, lint).

    Their defaults come from .fbdcheck.yaml or [tool.fbdcheck] when those set them
    (fbdcheck.config); a flag on the command line wins.
    """
    options = [
        click.option(
            "--check",
            "mode",
            cls=Described,
            describe=_modes_help,
            type=Registered(_modes),
            default=None,
        ),
        click.option(
            "--time-limit",
            type=Seconds(),
            default=None,
            help="CPU seconds allowed per equation before it is reported undecided (the "
            "machine's load does not change a verdict).  [default: 5]",
        ),
        click.option(
            "--seed", default=None, help="Seed of the random sample points.  [default: 0]"
        ),
        click.option(
            "--budget",
            type=Seconds(),
            default=None,
            help="Seconds (wall clock) for everything done with one file (reading, deriving, "
            "judging, feedback, the picture); what is left when it runs out is reported "
            "undecided. "
            " [default: 60]",
        ),
    ]
    for option in reversed(options):
        command = option(command)
    return command


def resolved(**flags) -> Settings:
    """The command's settings, resolved once: each flag as given on the command line, else
    from the configuration, else its default (a bad configuration is a usage error)."""
    from .config import ConfigError, resolve

    try:
        return resolve(flags)
    except ConfigError as exc:
        raise click.UsageError(str(exc)) from None


@contextmanager
def output(path: str | None) -> Iterator[TextIO]:
    """Where a command writes its report: the file ``-o`` names, else standard output."""
    if path is None:
        yield sys.stdout
        return
    with open(path, "w", encoding="utf-8") as stream:
        yield stream


def _feedback_levels() -> tuple[str, ...]:
    from .feedback.levels import LEVELS

    return LEVELS


def _reporters() -> Mapping:
    from .report import REPORTERS

    return REPORTERS


@main.command()
@click.argument("files", nargs=-1, required=True, type=click.Path())
@click.option(
    "--format",
    "fmt",
    type=Registered(_reporters),
    default="text",
    show_default=True,
    cls=Described,
    describe=lambda: _described("Report format", "report", "reporters_help"),
)
@click.option(
    "-o", "--output", "output_path", type=click.Path(dir_okay=False), help="Write the report here."
)
@check_options
@click.option(
    "--feedback",
    "feedback",
    type=Registered(_feedback_levels),
    default="full",
    show_default=True,
    help="What the report reveals: verdict (right or wrong, and the line), hint (the kind of "
    "each mistake and its concept, no term of the answer) or full (the expected equation and "
    "answer too); docs/feedback.md.",
)
@click.option(
    "--key",
    "key_path",
    type=click.Path(dir_okay=False),
    help="An instructor's key: compare each diagram with it and judge the equations by its "
    "physics as well.",
)
@click.option(
    "--width",
    type=click.IntRange(min=20),
    help="Line length of the text report [the terminal's; 80 in a pipe].",
)
@click.pass_context
def check(
    ctx: click.Context,
    files: tuple[str, ...],
    fmt: str,
    width: int | None,
    mode: str,
    time_limit: float,
    seed: str,
    budget: float,
    feedback: str,
    key_path: str | None,
    output_path: str | None,
) -> None:
    """Check each FILE: DOF count, every equation, every answer. A folder is searched for
    *.yaml and *.yml (or the configured patterns), as lint does.

    Exit status: 0 all correct, 1 mistakes found, 2 input not checkable, 3 internal error.
    """
    with collection.loading():  # what is loaded lives as long as the process
        from .check import check_files
        from .derivation import KeyInvalid, load_key
        from .report import render
        from .report.levels import at_level

    s = resolved(mode=mode, time_limit=time_limit, seed=seed, budget=budget)
    files = problem_files(files, s.patterns)
    options: CheckOptions = {"time_limit": s.time_limit, "seed": s.seed, "mode": s.mode}
    try:
        key = None
        if key_path is not None:
            key = load_key(key_path, budget=s.budget, **options)
        results = list(check_files(files, budget=s.budget, key=key, **options))
    except KeyInvalid as exc:  # the key cannot be checked: nothing can be graded against it
        exc.result.title = f"(the key) {exc.result.title}".strip()
        results = [exc.result]
    with output(output_path) as stream:
        render(fmt, [at_level(r, feedback) for r in results], stream, width)
    ctx.exit(max(r.exit_code for r in results))


def problem_files(paths: tuple[str, ...], patterns: tuple[str, ...]) -> tuple[str, ...]:
    """Each path, a folder replaced by the problem files below it (a file that cannot be
    read stays: the check reports it, located)."""
    from pathlib import Path

    from .load import find_files

    out: list[str] = []
    for path in paths:
        if not Path(path).is_dir():
            out.append(path)
            continue
        found = [str(f) for f in find_files([path], patterns)]
        if not found:
            raise click.UsageError(f"{path}: no problem files ({', '.join(patterns)}) in it")
        out += found
    return tuple(out)


def _gradebooks() -> dict:
    from .grading.gradebooks import GRADEBOOKS

    return GRADEBOOKS


@main.command()
@click.argument("key", type=click.Path(dir_okay=False))
@click.argument("submissions", nargs=-1, required=True)
@click.option("-o", "--output", type=click.Path(), help="Gradebook file (default: stdout).")
@click.option(
    "--format",
    "fmt",
    type=Registered(_gradebooks),
    default="csv",
    show_default=True,
    cls=Described,
    describe=lambda: _described("Format of -o", "grading.gradebooks", "formats_help"),
)
@click.option("-j", "--jobs", type=click.IntRange(min=1), help="Parallel checks [all cores].")
@click.option("--rubric", "rubric_path", type=click.Path(dir_okay=False), help="Rubric file.")
@click.option(
    "--file",
    metavar="NAME",
    help="The file to grade in each submission folder [the key's rubric file:, else the one "
    "named as the key, else the newest].",
)
@click.option(
    "--assignment", metavar="NAME", help="The assignment column of --format canvas [key title]."
)
@click.option(
    "--feedback",
    metavar="[verdict|hint|full]",
    help="What the students' feedback reveals (every output: Markdown, HTML, JSON, the LMS "
    "results): verdict (right or wrong, and the line), hint (the kind of each mistake and its "
    "concept, no term of the answer) or full.  [default: the key's feedback:, else hint]",
)
@click.option(
    "--feedback-dir",
    type=click.Path(file_okay=False),
    help="Write each student's feedback here, STUDENT.md (or --feedback DIR, DIR a path, as "
    "before levels).",
)
@click.option("--summary", type=click.Path(dir_okay=False), help="Class summary (.md or .json).")
@click.option("--jsonl", type=click.Path(dir_okay=False), help="Also write JSON lines here.")
@click.option(
    "--html", type=click.Path(file_okay=False), help="Write STUDENT.html and index.html here."
)
@click.option("--store", type=click.Path(dir_okay=False), help="Result store [next to -o].")
@click.option("--fresh", is_flag=True, help="Ignore stored results; grade everything again.")
@check_options
@click.option(
    "--submission-time-limit",
    type=Seconds(),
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
def grade(ctx: click.Context, key: str, submissions: tuple[str, ...], **o) -> None:
    """Grade SUBMISSIONS (files, folders, globs) against KEY.

    \b
    fbdcheck grade key.yaml submissions/ -o grades.csv --feedback-dir feedback/ \\
        --summary summary.md --feedback hint
    fbdcheck grade key.yaml /autograder/submission --format gradescope \\
        -o /autograder/results/results.json

    Exit status: 0 every submission has a row (graded or ungradable), 2 the key,
    rubric or arguments cannot be used, 3 internal error.
    """
    from .cli_grade import feedback_options, run_grade

    feedback_options(o)
    s = resolved(mode=o["mode"], time_limit=o["time_limit"], seed=o["seed"], budget=o["budget"])
    o.update(mode=s.mode, time_limit=s.time_limit, seed=s.seed, budget=s.budget)
    ctx.exit(run_grade(key, list(submissions), o))


@main.command()
@click.option(
    "-o", "--output", "output_path", type=click.Path(dir_okay=False), help="Write it here."
)
def schema(output_path: str | None) -> None:
    """Print the JSON Schema (draft-07) of the problem format, for editors.

    \b
    Point the YAML language server at it with a first line such as
      # yaml-language-server: $schema=fbd.schema.json
    (fbdcheck schema -o fbd.schema.json writes it beside your files).
    """
    from .schema import packaged_schema

    with output(output_path) as stream:
        stream.write(packaged_schema())


def _lint_formats() -> dict:
    from .lint.formats import FORMATS

    return FORMATS


def _lint_checks() -> list[str]:
    from .config import lint_checks

    return list(lint_checks())


@main.command()
@click.argument("paths", nargs=-1, required=True)
@click.option(
    "--format",
    "fmt",
    type=Registered(_lint_formats),
    default=None,
    cls=Described,
    describe=lambda: _described("Output", "lint.formats", "formats_help") + "  [default: text]",
)
@click.option("--strict", is_flag=True, default=None, help="Warnings count as errors.")
@click.option(
    "--disable",
    multiple=True,
    metavar="ID",
    type=Registered(_lint_checks),
    help="Skip a check (by id, docs/checks.md); may be repeated. 'invalid' cannot be skipped.",
)
@click.option(
    "-o", "--output", "output_path", type=click.Path(dir_okay=False), help="Write the report here."
)
@check_options
@click.pass_context
def lint(
    ctx: click.Context,
    paths: tuple[str, ...],
    fmt: str | None,
    strict: bool | None,
    disable: tuple[str, ...],
    output_path: str | None,
    mode: str | None,
    time_limit: float | None,
    seed: str | None,
    budget: float | None,
) -> None:
    """Check problem keys: valid, every symbol used, units consistent, the scene squares
    away, every equation and answer verifies, the equations determine every unknown.

    Folders are searched for *.yaml and *.yml (or the configured patterns). The checks
    and their ids are in docs/checks.md; a file silences one with lint: {disable: [id]}.

    Exit status: 0 no errors (warnings too, with --strict), 1 errors found, 2 a file
    cannot be checked (or a usage error), 3 internal error.
    """
    import os

    with collection.loading():  # what is loaded lives as long as the process
        from .lint import NoFiles, exit_code, find_files, lint_files
        from .lint.formats import FORMATS

    s = resolved(mode=mode, time_limit=time_limit, seed=seed, budget=budget, strict=strict)
    # the flag, else annotations inside GitHub Actions, else the configured format
    actions = os.environ.get("GITHUB_ACTIONS") == "true"
    fmt = fmt or ("github" if actions else s.format or "text")
    try:
        files = find_files(list(paths), s.patterns)
    except NoFiles as exc:
        raise click.UsageError(str(exc)) from None
    off = frozenset(disable) | frozenset(s.disable)
    results = list(lint_files(files, off, s.mode, s.time_limit, s.seed, s.budget))
    if s.strict:
        for ff in results:
            for finding in ff.findings:
                finding.level = "error"
    with output(output_path) as stream:
        FORMATS[fmt](results, stream)
    ctx.exit(exit_code(results))


@main.command()
@click.argument("kind", type=click.Choice(KINDS), metavar="KIND")
@click.argument("file", type=click.Path(dir_okay=False))
@click.option(
    "--solved", is_flag=True, help="Write the instructor's key: the equations and answers too."
)
@click.option("--force", is_flag=True, help="Overwrite FILE if it exists.")
def new(kind: str, file: str, solved: bool, force: bool) -> None:
    """Write a starter problem of KIND to FILE: the scene (bodies, points, forces) with
    comments saying what to write under equations:, or with --solved a complete,
    checked key to edit.

    KIND is one of: particle, rolling-body, pendulum, two-bodies, beam, truss, impact.

    Its first line points the editor's YAML language server at fbd.schema.json, written
    beside FILE (when not there yet), so mistakes are underlined as you type.
    """
    from pathlib import Path

    from .schema import SCHEMA_FILE, packaged_schema
    from .starters import starter

    target = Path(file)
    if target.exists() and not force:
        raise click.UsageError(f"{file} exists; use --force to overwrite it")
    target.write_text(starter(kind, solved), encoding="utf-8")
    schema = target.parent / SCHEMA_FILE  # the modeline is relative: it works on any machine
    also = ""
    if not schema.exists():
        schema.write_text(packaged_schema(), encoding="utf-8")
        also = f" and {schema}"
    then = "checks it" if solved else "says how many equations to write, then checks them"
    click.echo(f"wrote {file}{also}: fbdcheck {file} {then}", err=True)


@main.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option(
    "-o", "--output", required=True, type=click.Path(dir_okay=False), help="fbd.svg or fbd.png."
)
@click.option("--at", "at", multiple=True, help="A coordinate's value: --at theta=0.3 (repeat).")
@click.option(
    "--system", is_flag=True, help="The whole system in one picture (internal forces hidden)."
)
@click.option(
    "--budget", type=Seconds(), default=None, help="Seconds for reading and drawing.  [default: 60]"
)
@click.pass_context
def draw(
    ctx: click.Context,
    file: str,
    output: str,
    at: tuple[str, ...],
    system: bool,
    budget: float | None,
) -> None:
    """Draw FILE's free-body diagrams: one per body, side by side, each with every force on
    it (an unknown reaction dashed, in its assumed sense), labelled with its symbol; couples,
    the moment point and the axes. The state drawn satisfies the constraints.

    The format is OUTPUT's extension: .svg (needs nothing) or .png (needs the draw extra:
    pip install 'fbdcheck[draw]').
    """
    from pathlib import Path

    from .drawing import FORMATS, DrawError, parse_value
    from .watchdog import each_within

    suffix = Path(output).suffix.lower()
    if suffix not in FORMATS:
        shown = f"'{suffix}'" if suffix else "no extension"
        raise click.UsageError(
            f"-o {output}: {shown} is not a picture format fbdcheck writes; use .svg or .png"
        )

    values: dict[str, str] = {}
    for item in at:
        name, equals, number = item.partition("=")
        try:
            if not equals or not name.strip():
                raise DrawError(f"--at {item}: expected NAME=NUMBER")
            parse_value(number, f"--at {item}")  # refused here, quoting what was typed
        except DrawError as exc:
            raise click.UsageError(str(exc)) from None
        values[name.strip()] = number.strip()  # read exactly by the drawing (1e400 is finite)
    png = suffix == ".png"
    s = resolved(budget=budget)
    (done,) = each_within(
        picture, [file], s.budget, _not_drawn, values=values, png=png, system=system
    )
    if isinstance(done, str):
        click.echo(f"fbdcheck: {done}", err=True)
        ctx.exit(2)
    Path(output).write_bytes(done)


def picture(
    file: str, values: dict[str, str], png: bool, budget: float, system: bool = False
) -> bytes | str:
    """FILE's diagram as SVG (or PNG) bytes within ``budget`` seconds, or why it cannot be."""
    from .deadline import limit
    from .derivation import derive_file
    from .drawing import DrawError, draw_png, draw_svg

    try:
        with limit(budget, "drawing the file"):
            result, judge = derive_file(file, 5.0, "0", "exact")
            if judge is None:
                return "\n".join(e.format(file) for e in result.errors)
            svg = draw_svg(judge.mech.model, values, system=system)
            return draw_png(svg) if png else svg.encode("utf-8")
    except (DrawError, OutOfTime) as exc:
        return str(exc)


def _not_drawn(file: str, reason: Exception) -> str:
    return f"{file}: {reason}"
