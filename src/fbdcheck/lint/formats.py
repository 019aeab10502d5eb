"""How lint findings are written: for people, for tools, for CI (one registry).

- ``text``: grouped by file, wrapped to the width (colour only on a terminal);
- ``parsable``: ``file:line:col: [level] message (check-id)``, one per line;
- ``github``: workflow commands (``::error file=…,line=…,col=…,title=…::…``), which
  GitHub Actions shows as annotations on the lines;
- ``junit``: JUnit XML, one testsuite per file, one testcase per check;
- ``json``: ``{"files": [{"path", "findings": [{"check", "level", "line", "column",
  "message"}]}]}``.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import TextIO
from xml.etree import ElementTree as ET

from .checks import FileFindings


def parsable(files: list[FileFindings], out: TextIO) -> None:
    """file:line:col: [level] message (id), one per line"""
    for ff in files:
        for f in ff.findings:
            out.write(f"{ff.path}:{f.line}:{f.column}: [{f.level}] {f.message} ({f.check})\n")


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def github(files: list[FileFindings], out: TextIO) -> None:
    """GitHub Actions annotations (the default when GITHUB_ACTIONS is set)"""
    for ff in files:
        for f in ff.findings:
            command = "error" if f.level == "error" else "warning"
            props = ",".join(
                [
                    f"file={_escape_property(ff.path)}",
                    f"line={f.line}",
                    f"col={f.column}",
                    f"title={_escape_property(f.check)}",
                ]
            )
            out.write(f"::{command} {props}::{_escape_data(f.message)}\n")


def junit(files: list[FileFindings], out: TextIO) -> None:
    """JUnit XML: a testsuite per file, a testcase per check"""
    suites = ET.Element("testsuites", name="fbdcheck lint")
    total_tests = total_failures = 0
    for ff in files:
        failures = 0
        suite = ET.SubElement(suites, "testsuite", name=ff.path)
        for check in ff.checks:
            case = ET.SubElement(suite, "testcase", name=check, classname=ff.path)
            found = [f for f in ff.findings if f.check == check]
            errors = [f for f in found if f.level == "error"]
            if errors:
                failures += 1
                text = "\n".join(f"{ff.path}:{f.line}:{f.column}: {f.message}" for f in errors)
                failure = ET.SubElement(case, "failure", message=errors[0].message, type=check)
                failure.text = text
            warnings = [f for f in found if f.level != "error"]
            if warnings:
                system_out = ET.SubElement(case, "system-out")
                system_out.text = "\n".join(
                    f"{ff.path}:{f.line}:{f.column}: warning: {f.message}" for f in warnings
                )
        for check in ff.skipped:  # not run on an invalid file: skipped, never passed
            case = ET.SubElement(suite, "testcase", name=check, classname=ff.path)
            ET.SubElement(case, "skipped", message="the file is invalid: only its errors")
        suite.set("tests", str(len(ff.checks) + len(ff.skipped)))
        suite.set("failures", str(failures))
        suite.set("errors", "0")
        suite.set("skipped", str(len(ff.skipped)))
        total_tests += len(ff.checks) + len(ff.skipped)
        total_failures += failures
    suites.set("tests", str(total_tests))
    suites.set("failures", str(total_failures))
    ET.indent(suites)
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n')
    out.write(ET.tostring(suites, encoding="unicode"))
    out.write("\n")


def as_json(files: list[FileFindings], out: TextIO) -> None:
    """one JSON document of every finding"""
    doc = {
        "files": [
            {
                "path": ff.path,
                "findings": [
                    {
                        "check": f.check,
                        "level": f.level,
                        "line": f.line,
                        "column": f.column,
                        "message": f.message,
                    }
                    for f in ff.findings
                ],
            }
            for ff in files
        ]
    }
    json.dump(doc, out, indent=2, ensure_ascii=False)
    out.write("\n")


def text(files: list[FileFindings], out: TextIO) -> None:
    """grouped by file, for people"""
    from ..report.terminal import Terminal

    terminal = Terminal(out)
    errors = warnings = 0
    for ff in files:
        if not ff.findings:
            continue
        terminal.line((ff.path, "bold"))
        for f in ff.findings:
            where = f"{f.line}:{f.column}"
            level = (f.level, "red" if f.level == "error" else "yellow")
            terminal.line(
                where, "  ", level, f"  {f.message}  ({f.check})", indent=2, hang=len(where) + 2
            )
            errors += f.level == "error"
            warnings += f.level != "error"
    clean = sum(not ff.findings for ff in files)
    terminal.line(
        f"{counted(len(files), 'file')}: {counted(errors, 'error')}, "
        f"{counted(warnings, 'warning')}; {counted(clean, 'file')} clean"
    )


def counted(n: int, noun: str) -> str:
    """``1 file``, ``3 files``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


FORMATS: dict[str, Callable[[list[FileFindings], TextIO], None]] = {
    "text": text,
    "parsable": parsable,
    "github": github,
    "junit": junit,
    "json": as_json,
}


def formats_help() -> str:
    """Each format with its one line, for ``--format``'s help text."""
    return "; ".join(f"{name}: {fn.__doc__}" for name, fn in FORMATS.items())
