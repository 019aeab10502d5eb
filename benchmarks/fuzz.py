"""Grammar-based fuzzing for crash classes (issue 12): generated scenes through the API.

    python benchmarks/fuzz.py --n 20000 --seed 0 [--budget 10] [--out DIR]

N problem files come from ``tests/support/scene_generator.py`` (mostly valid scenes of every
family in docs/format.md, a fraction mutated) and are written into a temporary
folder. Each is checked in a forked child — ``check_file`` (now and then against the
unmutated scene as a ``--key``, or in ``fast`` or ``proof`` mode), then the JSON,
text, Markdown and HTML reporters (the HTML draws the picture) — under a wall-clock
budget and an ``RLIMIT_AS`` memory cap, so a hang or a crash costs one file, not the
run. The containment rule: every file is ``pass``, ``fail`` or ``invalid`` (each error
located in the file), and every output is well formed (JSON that parses without NaN,
SVG and MathML that parse as XML, finite SVG coordinates, no script in the HTML, no raw
HTML in the Markdown). Anything else is a finding, grouped into classes
by outcome, exception and top frame in ``src/fbdcheck``; the smallest example of each
class is reduced (keys and items deleted while the class still reproduces) and
written to ``--out`` with ``findings.json`` and ``summary.md``.
"""

from __future__ import annotations

import argparse
import copy
import faulthandler
import html.entities
import inspect
import io
import json
import os
import random
import re
import resource
import select
import shutil
import signal
import sys
import tempfile
import time
import traceback
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.support.scene_generator import Case, all_paths, delete_at, generate_case, render  # noqa: E402

import fbdcheck  # noqa: E402
from fbdcheck.check import check_file  # noqa: E402
from fbdcheck.derivation import KeyInvalid, load_key  # noqa: E402
from fbdcheck.report import REPORTERS  # noqa: E402

PACKAGE = Path(fbdcheck.__file__).resolve().parent
OUTCOMES = (
    "pass",
    "fail",
    "invalid",
    "internal error",
    "budget overrun",
    "out of memory",
    "crashed",
)
CONTAINED = ("pass", "fail", "invalid")


class MalformedOutput(Exception):
    """A result or a report that breaks the output contract."""


# ---------------------------------------------------------------------------
# The oracle: one file through the API and every reporter
# ---------------------------------------------------------------------------


@dataclass
class Job:
    """How one file is checked."""

    path: str
    key: str | None = None
    mode: str = "exact"
    time_limit: float = 1.0
    budget: float | None = None  # check_file's own per-file budget, where it has one


def budget_options(function: Callable[..., Any], job: Job) -> dict[str, float]:
    """``budget=`` for ``check_file`` and ``load_key`` where this version takes one."""
    if job.budget is not None and "budget" in inspect.signature(function).parameters:
        return {"budget": job.budget}
    return {}


def strict_json(text: str) -> Any:
    """Parse JSON, refusing NaN and Infinity (``json.dump`` writes them; JSON has none)."""

    def refuse(name: str) -> None:
        raise MalformedOutput(f"NaN or Infinity in the JSON report ({name})")

    return json.loads(text, parse_constant=refuse)


def parse_xml(fragment: str, what: str) -> None:
    """Parse an SVG or MathML fragment as XML (HTML's named entities spelt out first)."""
    xml_entities = {"amp", "lt", "gt", "quot", "apos"}

    def spell(m: re.Match[str]) -> str:
        name = m.group(1)
        if name in xml_entities:
            return m.group(0)
        char = html.entities.html5.get(f"{name};")
        return f"&#{ord(char[0])};" if char else m.group(0)

    try:
        ET.fromstring(re.sub(r"&([A-Za-z][A-Za-z0-9]*);", spell, fragment))
    except ET.ParseError as exc:
        raise MalformedOutput(f"{what} does not parse as XML ({exc})") from None


NUMERIC_ATTRIBUTES = {"x", "y", "x1", "y1", "x2", "y2", "cx", "cy", "r", "rx", "ry", "width"}
NUMERIC_ATTRIBUTES |= {"height", "points", "d", "viewBox", "transform", "stroke-width"}


def finite_svg(svg: str) -> None:
    """Coordinates in an SVG are numbers: ``cx="nan"`` parses as XML but draws nothing."""
    for name, value in re.findall(r'([A-Za-z][\w-]*)="([^"]*)"', svg):
        if name in NUMERIC_ATTRIBUTES and re.search(r"nan|inf", value, re.I):
            raise MalformedOutput(f"non-finite SVG coordinates ({name}={value[:40]!r})")


def no_raw_html(markdown: str) -> None:
    """The Markdown report writes no HTML of its own, so a tag outside a code span is the
    student's text let through (a ``<script>`` in a title, rendered by an LMS)."""
    prose = re.sub(r"(`+).+?\1", "", markdown)
    if m := re.search(r"<[A-Za-z!/?][^>\n]{0,40}", prose):
        raise MalformedOutput(f"raw HTML in the Markdown report ({m.group()!r})")


def check_result(result: Any, text: str) -> None:
    """The result's own contract: a known status, errors only when invalid, each located."""
    if result.status not in CONTAINED:
        raise MalformedOutput(f"status {result.status!r}")
    if result.status == "invalid" and not result.errors:
        raise MalformedOutput("an invalid result without an error")
    lines = text.count("\n") + 2
    for e in result.errors:
        if not (1 <= e.line <= lines and e.column >= 1 and e.message):
            raise MalformedOutput(f"an error located outside the file ({e})")


def check_reports(result: Any, progress: dict[str, str]) -> None:
    """Every reporter runs, and its output is well formed."""
    for name, reporter in REPORTERS.items():
        progress["stage"] = name
        stream = io.StringIO()
        reporter([result], stream)
        output = stream.getvalue()
        if name == "json":
            document = strict_json(output)
            if document["files"][0]["status"] != result.status:
                raise MalformedOutput("the JSON report's status differs from the result's")
        elif name == "markdown":
            no_raw_html(output)
        elif name == "html":
            progress["stage"] = "html-xml"
            if re.search(r"<script", output, re.I):
                raise MalformedOutput("a script in the HTML report")
            for svg in re.findall(r"<svg\b.*?</svg>", output, re.S):
                parse_xml(svg, "the SVG picture")
                finite_svg(svg)
            for math in re.findall(r"<math\b.*?</math>", output, re.S):
                parse_xml(math, "a MathML equation")


def exercise(job: Job, progress: dict[str, str] | None = None) -> str:
    """Check one file and render it every way: its status, or an exception (a finding)."""
    progress = progress if progress is not None else {}
    key = None
    if job.key is not None:
        progress["stage"] = "key"
        try:
            key = load_key(
                job.key, time_limit=job.time_limit, mode=job.mode, **budget_options(load_key, job)
            )
        except KeyInvalid:
            key = None
    progress["stage"] = "check"
    result = check_file(
        job.path,
        time_limit=job.time_limit,
        mode=job.mode,
        key=key,
        **budget_options(check_file, job),
    )
    progress["stage"] = "result"
    check_result(result, Path(job.path).read_text(encoding="utf-8", errors="replace"))
    check_reports(result, progress)
    return result.status


# ---------------------------------------------------------------------------
# Running one job in a forked child, under a budget and a memory cap
# ---------------------------------------------------------------------------


@dataclass
class Outcome:
    outcome: str
    exception: str = ""
    message: str = ""
    top: str = ""  # innermost frame in src/fbdcheck: file:line (function)
    deepest: str = ""  # innermost frame anywhere
    stage: str = ""
    trace: str = ""
    seconds: float = 0.0
    max_rss_kb: int = 0

    @property
    def contained(self) -> bool:
        return self.outcome in CONTAINED

    @property
    def signature(self) -> tuple[str, str, str]:
        """What makes two findings the same class."""
        where = self.top
        if self.outcome == "budget overrun":  # a hang is stopped anywhere in a function
            where = re.sub(r":\d+ ", " ", where)
        if self.exception == "MalformedOutput":
            where = f"{self.stage}: {self.message.split(' (')[0]}"
        return (self.outcome, self.exception, where)


def frame_text(filename: str, line: int | None, name: str) -> str:
    """``src/fbdcheck/scene/nodes.py:180 (literals)``; other files by their last two parts."""
    path = Path(filename).resolve()
    if path.is_relative_to(PACKAGE):
        shown = f"src/fbdcheck/{path.relative_to(PACKAGE)}"
    else:
        shown = f"{path.parent.name}/{path.name}"
    return f"{shown}:{line} ({name})"


def ours(filename: str) -> bool:
    return Path(filename).resolve().is_relative_to(PACKAGE)


def describe(exc: BaseException, stage: str) -> Outcome:
    """An exception that escaped: its class, message and frames."""
    frames = traceback.extract_tb(exc.__traceback__)
    inner = [f for f in frames if ours(f.filename)]
    top = frame_text(inner[-1].filename, inner[-1].lineno, inner[-1].name) if inner else ""
    deepest = frame_text(frames[-1].filename, frames[-1].lineno, frames[-1].name) if frames else ""
    if isinstance(exc, MalformedOutput):
        top = f"(output contract, stage {stage})"
    return Outcome(
        "internal error",
        type(exc).__name__,
        str(exc)[:300],
        top,
        deepest,
        stage,
        "".join(traceback.format_exception(exc))[-4000:],
    )


def hang_frames(dump: str) -> tuple[str, str]:
    """The innermost frames of the main thread in a faulthandler dump (ours, anywhere)."""
    block = dump.split("\n\n")[-1] if "Current thread" in dump else dump
    for part in dump.split("\n\n"):
        if "Current thread" in part or "most recent call first" in part:
            block = part
    found = re.findall(r'File "([^"]+)", line (\d+) in (\S+)', block)
    deepest = frame_text(found[0][0], int(found[0][1]), found[0][2]) if found else ""
    top = next((frame_text(f, int(n), fn) for f, n, fn in found if ours(f)), "")
    return top, deepest


def limit_memory(memory_mb: int) -> None:
    """Cap the address space at what the child has now plus ``memory_mb``."""
    with open("/proc/self/status") as status:
        size = next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmSize:"))
    cap = size + memory_mb * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (cap, cap))


def child(
    job: Callable[[dict[str, str]], str], out: int, budget: float, memory_mb: int, dump: Path
) -> None:
    """In the forked child: run the job, answer one JSON document, exit without cleanup."""
    progress = {"stage": "start"}
    try:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        log = open(dump, "w")
        faulthandler.dump_traceback_later(max(budget - 0.5, 0.1), file=log)
        limit_memory(memory_mb)
        started = time.monotonic()
        status = job(progress)
        answer = Outcome(status, stage=progress["stage"], seconds=time.monotonic() - started)
    except MemoryError:
        answer = Outcome("out of memory", "MemoryError", stage=progress["stage"])
        answer.trace = "".join(traceback.format_exc())[-4000:]
    except BaseException as exc:
        answer = describe(exc, progress["stage"])
    try:
        data = json.dumps(asdict(answer)).encode()
        view = memoryview(data)
        while view:
            view = view[os.write(out, view) :]
    finally:
        os._exit(0)


def run_forked(
    job: Callable[[dict[str, str]], str], budget: float, memory_mb: int, scratch: Path
) -> Outcome:
    """Run ``job`` in a forked child; its outcome, or why it did not give one. The child's
    stacks, should it hang, are dumped to a file in ``scratch``."""
    handle, name = tempfile.mkstemp(prefix="hang-", dir=scratch)
    os.close(handle)
    dump = Path(name)
    read, write = os.pipe()
    started = time.monotonic()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(read)
        child(job, write, budget, memory_mb, dump)
    os.close(write)
    data, overrun = b"", False
    while True:
        left = started + budget - time.monotonic()
        if left <= 0:
            overrun = True
            os.kill(pid, signal.SIGKILL)
            break
        ready, _, _ = select.select([read], [], [], left)
        if ready:
            chunk = os.read(read, 1 << 16)
            if not chunk:
                break
            data += chunk
    os.close(read)
    _, status, usage = os.wait4(pid, 0)
    elapsed = time.monotonic() - started
    if overrun:
        top, deepest = hang_frames(dump.read_text(errors="replace"))
        outcome = Outcome("budget overrun", "Hang", f"over {budget:g} s", top, deepest)
        outcome.trace = dump.read_text(errors="replace")[-4000:]
    elif data:
        outcome = Outcome(**json.loads(data))
    else:
        sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else 0
        name = signal.Signals(sig).name if sig else f"exit {os.WEXITSTATUS(status)}"
        outcome = Outcome("crashed", name, f"the child died ({name})")
    dump.unlink(missing_ok=True)
    outcome.seconds = elapsed
    outcome.max_rss_kb = usage.ru_maxrss
    return outcome


def run_job(job: Job, budget: float, memory_mb: int) -> Outcome:
    """``exercise(job)`` in a forked child (scratch files beside the job's file)."""
    scratch = Path(job.path).parent
    return run_forked(lambda progress: exercise(job, progress), budget, memory_mb, scratch)


# ---------------------------------------------------------------------------
# Classes of findings, their smallest examples, and reduction
# ---------------------------------------------------------------------------


@dataclass
class Finding:
    outcome: Outcome
    count: int = 0
    seeds: list[int] = field(default_factory=list)
    smallest: tuple[int, int, Job] | None = None  # (size, seed, job)
    example: str = ""  # where the reduced example was written


def job_for(case: Case, folder: Path, rng: random.Random, options: argparse.Namespace) -> Job:
    """Write the case (and, now and then, its unmutated scene as a key); how to check it."""
    path = folder / f"case-{case.seed}.yaml"
    path.write_text(case.text, encoding="utf-8", errors="surrogatepass")
    job = Job(str(path), time_limit=options.time_limit, budget=options.budget * 0.4)
    draw = rng.random()
    if draw < options.key_rate:  # its own scene unmutated, or another of its family
        scene = case.clean
        if rng.random() < 0.5:
            scene = generate_case(case.seed + 7919, 0.0, family=case.family).clean
        key = folder / f"case-{case.seed}.key.yaml"
        key.write_text(render(scene), encoding="utf-8", errors="surrogatepass")
        job.key = str(key)
    mode = rng.random()
    job.mode = (
        "fast"
        if mode < options.fast_rate
        else "proof"
        if mode < options.fast_rate + options.proof_rate
        else "exact"
    )
    return job


def reduce_case(
    case: Case, job: Job, signature: tuple, options: argparse.Namespace, folder: Path
) -> str:
    """Delete keys and list items while the finding keeps its class; the reduced text."""
    doc = copy.deepcopy(case.doc)
    path = folder / f"reduce-{case.seed}.yaml"
    stop = time.monotonic() + options.minimise_seconds
    budget = options.budget

    def same(candidate: dict) -> bool:
        path.write_text(render(candidate), encoding="utf-8", errors="surrogatepass")
        trial = Job(str(path), job.key, job.mode, job.time_limit, job.budget)
        return run_job(trial, budget, options.memory_mb).signature == signature

    if not same(doc):  # rendered afresh it no longer reproduces: keep the text as it was
        path.unlink(missing_ok=True)
        return case.text
    changed = True
    while changed and time.monotonic() < stop:
        changed = False
        for p in sorted(all_paths(doc), key=len):
            if time.monotonic() > stop:
                break
            candidate = copy.deepcopy(doc)
            try:
                delete_at(candidate, p)
            except (KeyError, IndexError, TypeError):
                continue
            if same(candidate):
                doc, changed = candidate, True
    path.unlink(missing_ok=True)
    return render(doc)


def slug(outcome: Outcome) -> str:
    where = re.sub(r"\W+", "-", outcome.top.split(" ")[0].replace("src/fbdcheck/", ""))
    return re.sub(r"-+", "-", f"{outcome.exception}-{where}".strip("-"))[:80]


# ---------------------------------------------------------------------------
# The run
# ---------------------------------------------------------------------------


def arguments(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=1000, help="how many files")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--first", type=int, default=0, help="index of the first file (bursts)")
    parser.add_argument("--budget", type=float, default=10.0, help="wall-clock s per file")
    parser.add_argument("--memory-mb", type=int, default=1024, help="address space per file")
    parser.add_argument("--time-limit", type=float, default=1.0, help="check_file's limit")
    parser.add_argument("--mutation-rate", type=float, default=0.25)
    parser.add_argument("--key-rate", type=float, default=0.15, help="checked with --key")
    parser.add_argument("--fast-rate", type=float, default=0.1, help="--check fast")
    parser.add_argument("--proof-rate", type=float, default=0.05, help="--check proof")
    parser.add_argument("--out", type=Path, default=None, help="where findings go")
    parser.add_argument("--minimise-seconds", type=float, default=60.0, help="per class")
    parser.add_argument("--no-minimise", dest="minimise", action="store_false")
    parser.add_argument("--keep", action="store_true", help="keep the generated files")
    return parser.parse_args(argv)


def warm_up(folder: Path) -> None:
    """Import in the parent what the check and the reporters import lazily, so that each
    forked child inherits it instead of importing it again."""
    shipped = ROOT / "problems" / "rolling-disk-icr.yaml"
    for mode in ("exact", "fast", "proof"):
        exercise(Job(str(shipped), key=str(shipped), mode=mode))
    broken = folder / "warm-up.yaml"
    broken.write_text("bodies: {b: {mass: m}}\n")
    exercise(Job(str(broken)))


def main(argv: list[str] | None = None) -> int:
    options = arguments(argv)
    out = options.out or Path(tempfile.mkdtemp(prefix="fbdcheck-fuzz-out-"))
    out.mkdir(parents=True, exist_ok=True)
    folder = Path(tempfile.mkdtemp(prefix="fbdcheck-fuzz-"))
    warm_up(folder)
    counts: Counter[str] = Counter()
    findings: dict[tuple, Finding] = {}
    cases: dict[int, Case] = {}
    times: list[float] = []
    peak_rss = 0
    started = time.monotonic()
    for i in range(options.first, options.first + options.n):
        seed = options.seed * 1_000_003 + i
        case = generate_case(seed, options.mutation_rate)
        job = job_for(case, folder, random.Random(f"harness:{seed}"), options)
        outcome = run_job(job, options.budget, options.memory_mb)
        counts[outcome.outcome] += 1
        times.append(outcome.seconds)
        peak_rss = max(peak_rss, outcome.max_rss_kb)
        if not outcome.contained:
            finding = findings.setdefault(outcome.signature, Finding(outcome))
            finding.count += 1
            finding.seeds.append(seed)
            size = len(case.text)
            if finding.smallest is None or size < finding.smallest[0]:
                finding.smallest = (size, seed, job)
                finding.outcome = outcome
                cases[seed] = case
        if (done := i + 1 - options.first) % 250 == 0:
            rate = done / (time.monotonic() - started)
            print(
                f"  {done}/{options.n} files, {rate:.1f}/s, {len(findings)} classes",
                file=sys.stderr,
            )
    elapsed = time.monotonic() - started
    for n, finding in enumerate(sorted(findings.values(), key=lambda f: -f.count), start=1):
        assert finding.smallest is not None
        _, seed, job = finding.smallest
        text = cases[seed].text
        if options.minimise:
            text = reduce_case(cases[seed], job, finding.outcome.signature, options, folder)
        target = out / f"{n:02d}-{slug(finding.outcome)}.yaml"
        target.write_text(text, encoding="utf-8", errors="surrogatepass")
        if job.key is not None:
            shutil.copy(job.key, target.with_suffix(".key.yaml"))
        finding.example = str(target)
    report(options, counts, findings, times, peak_rss, elapsed, out)
    if not options.keep:
        shutil.rmtree(folder, ignore_errors=True)
    else:
        print(f"generated files kept in {folder}")
    return 1 if findings else 0  # a class escaped containment: CI fails


def report(
    options: argparse.Namespace,
    counts: Counter[str],
    findings: dict[tuple, Finding],
    times: list[float],
    peak_rss: int,
    elapsed: float,
    out: Path,
) -> None:
    """Print the figures and the classes; write findings.json and summary.md to ``out``."""
    parent_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    ordered = sorted(times)
    median = ordered[len(ordered) // 2] if ordered else 0.0
    p99 = ordered[int(len(ordered) * 0.99)] if ordered else 0.0
    lines = [
        f"fbdcheck fuzz: {options.n} files (from {options.first}), seed {options.seed}, "
        f"budget {options.budget:g} s, memory cap {options.memory_mb} MB, "
        f"check time limit {options.time_limit:g} s",
        "",
        "outcomes:",
        *(f"  {name:16} {counts.get(name, 0):6}" for name in OUTCOMES),
        "",
        f"throughput: {options.n / elapsed:.1f} files/s ({elapsed:.0f} s); per file median "
        f"{median * 1000:.0f} ms, p99 {p99 * 1000:.0f} ms, max {max(times, default=0):.1f} s",
        f"peak RSS: {peak_rss / 1024:.0f} MB in a child, {parent_rss / 1024:.0f} MB in the parent",
        "",
        f"classes of findings: {len(findings)}",
    ]
    records = []
    for finding in sorted(findings.values(), key=lambda f: -f.count):
        o = finding.outcome
        assert finding.smallest is not None
        job = finding.smallest[2]
        lines += [
            f"- {o.outcome}: {o.exception} at {o.top or '?'} (stage {o.stage or '?'}), "
            f"{finding.count} files",
            f"    {o.message[:160]}",
            f"    deepest frame: {o.deepest}",
            f"    example: {finding.example} (mode {job.mode}{', with a key' if job.key else ''})",
        ]
        records.append(
            {
                **asdict(o),
                "count": finding.count,
                "seeds": finding.seeds[:20],
                "example": finding.example,
                "mode": job.mode,
                "key": job.key is not None,
            }
        )
    text = "\n".join(lines)
    print(text)
    (out / "findings.json").write_text(json.dumps(records, indent=2, ensure_ascii=False))
    (out / "summary.md").write_text(text + "\n")
    print(f"\nfindings written to {out}")


if __name__ == "__main__":
    sys.exit(main())
