"""The report as one self-contained HTML page: the picture, the DOF table, every equation
typeset (MathML from sympy: no JavaScript, no network) with its verdict and diagnoses.

``fbdcheck check FILE --format html -o report.html``; ``fbdcheck grade … --html DIR``
writes one per student and a class page (:func:`class_page`).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from html.entities import html5
from typing import TYPE_CHECKING, TextIO
from xml.etree import ElementTree

from ..markup import clean, escape
from ..results import DiagramMark, FileResult, undetermined_message
from .jsondoc import file_document
from .markdown import shown_points

if TYPE_CHECKING:
    import sympy

    from ..mechanics import Model

STYLE = """
body { font-family: "DejaVu Sans", system-ui, sans-serif; max-width: 60rem; margin: 2rem auto;
       padding: 0 1rem; color: #1b1b1b; background: #fff; line-height: 1.45; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.15rem; margin-top: 2rem; }
.status { font-weight: bold; padding: .1rem .5rem; border-radius: .3rem; color: #fff; }
.pass { background: #1e8449; } .fail, .invalid { background: #b03a2e; }
table { border-collapse: collapse; } td, th { padding: .2rem .8rem; border-bottom: 1px solid #ddd;
  text-align: left; }
li.equation { margin: .8rem 0; padding: .5rem .8rem; border-left: .3rem solid #ccc; }
li.ok { border-color: #1e8449; } li.bad { border-color: #b03a2e; }
li.unsure { border-color: #b7950b; }
.verdict { font-weight: bold; } .kind { font-family: monospace; color: #555; }
figure { margin: 1rem 0; } figure svg { max-width: 100%; height: auto; border: 1px solid #eee; }
math { font-size: 1.1rem; }
"""
OK = ("matches", "combination", "correct")
UNSURE = ("undecided", "vacuous")


def numeric_entities(markup: str) -> str:
    """Named character references (``&InvisibleTimes;``) as numeric ones, which XML knows."""

    def numeric(m: re.Match) -> str:
        name = m.group(1) + ";"
        if name in ("amp;", "lt;", "gt;", "quot;", "apos;") or name not in html5:
            return m.group()  # XML's own, or unknown (then not well-formed: refused below)
        return "".join(f"&#{ord(c)};" for c in html5[name])

    return re.sub(r"&([A-Za-z][A-Za-z0-9]*);", numeric, markup)


def well_formed(markup: str) -> bool:
    """Whether a fragment is one well-formed XML element."""
    try:
        ElementTree.fromstring(markup)
    except ElementTree.ParseError:
        return False
    return True


def mathml(expr: sympy.Expr) -> str:
    """Presentation MathML of an expression; x' and x'' as dotted letters."""
    import sympy  # only where there is an equation to typeset
    from sympy.printing.mathml import mathml as to_mathml

    text = to_mathml(expr, printer="presentation")

    def dots(m: re.Match) -> str:
        base = to_mathml(sympy.Symbol(m.group(1)), printer="presentation")
        accent = "&#729;" if m.group(2) == "'" else "&#168;"
        return f'<mover accent="true">{base}<mo>{accent}</mo></mover>'

    return numeric_entities(clean(re.sub(r"<mi>([A-Za-z][A-Za-z0-9_]*)('{1,2})</mi>", dots, text)))


def equation_math(sides: tuple | None, text: str) -> str:
    """The equation typeset in MathML, or its text if it has none that is well-formed."""
    if not sides or sides[0] is None:
        return f"<code>{escape(text)}</code>"
    lhs, rhs = sides
    right = mathml(rhs) if rhs is not None else "<mn>0</mn>"
    typeset = f'<math display="block"><mrow>{mathml(lhs)}<mo>=</mo>{right}</mrow></math>'
    return typeset if well_formed(typeset) else f"<code>{escape(text)}</code>"


def css_class(verdict: str) -> str:
    return "ok" if verdict in OK else "unsure" if verdict in UNSURE else "bad"


def page(title: str, body: list[str]) -> str:
    return "\n".join(
        [
            "<!DOCTYPE html>",
            '<html lang="en"><head><meta charset="utf-8">',
            '<meta name="viewport" content="width=device-width, initial-scale=1">',
            f"<title>{escape(title)}</title><style>{STYLE}</style></head><body>",
            *body,
            "</body></html>",
            "",
        ]
    )


def file_page(r: FileResult, picture: str | None = None, heading: str = "") -> str:
    """One file's report as a page; ``picture`` is its SVG (drawn here if not given)."""
    doc = file_document(r)
    no_picture = ""
    if picture is None and r.model is not None:
        picture, no_picture = _drawn(r.model, r.key.marks if r.key is not None else [])
    body = _heading_html(r, heading) + _picture_html(picture, no_picture)
    if r.dof is not None:
        body += _dof_html(doc["dof"])
    if r.problems:
        body.append("<ul>" + "".join(f"<li><b>{escape(p)}</b></li>" for p in r.problems) + "</ul>")
    if r.key is not None:
        body.append("<h2>Diagram against the key</h2><ul>")
        body += [f"<li>{escape(d.message)}</li>" for d in r.key.diagram]
        body += [] if r.key.diagram else ["<li>the same forces and couples as the key's</li>"]
        body.append("</ul>")
    body += _equations_html(r) + _answers_html(r)
    return page(r.title or r.path, body)


def _drawn(model: Model, marks: list[DiagramMark]) -> tuple[str | None, str]:
    """The file's picture drawn (with ``marks``, what differs from the key), or None and why
    it cannot be."""
    from ..deadline import OutOfTime
    from ..drawing import DrawError, draw_svg

    try:
        return draw_svg(model, differences=marks), ""
    except DrawError as exc:
        return None, str(exc)
    except OutOfTime:
        raise  # the file's own deadline: its owner's
    except Exception as exc:  # a bug in drawing: no picture; the report and grade stand
        return None, f"the picture could not be drawn ({type(exc).__name__})"


def _heading_html(r: FileResult, heading: str) -> list[str]:
    """The title (or ``heading``), the path and status, and the file's errors."""
    body = [f"<h1>{escape(heading or r.title or r.path)}</h1>"]
    body.append(
        f'<p><code>{escape(r.path)}</code> <span class="status {escape(r.status)}">'
        f"{escape(r.status.upper())}</span></p>"
    )
    if r.errors:
        body.append("<ul>")
        body += [
            f"<li>line {e.line}, column {e.column}: {escape(e.message)}</li>" for e in r.errors
        ]
        body.append("</ul>")
    return body


def _picture_html(picture: str | None, no_picture: str) -> list[str]:
    """The picture inline when it is well-formed, else why there is none."""
    if picture and well_formed(picture):
        return [f'<figure aria-label="free-body diagram">{picture}</figure>']
    if picture or no_picture:
        why = escape(no_picture or "the drawing is not well-formed")
        return [f'<p class="no-picture">No picture: {why}</p>']
    return []


def _dof_html(d: dict) -> list[str]:
    """The DOF table (unknowns against equations) of the document's ``dof``."""
    rows = [
        ("coordinates", d["coordinates"]),
        ("constraints", d["constraints"]),
        ("degrees of freedom", d["dof"]),
        ("unknowns", ", ".join(d["unknowns"])),
        ("equations available", d["equations_available"]),
        ("enough equations", "yes" if d["squares_away"] else "no"),
        ("you need", d.get("needed", d["equations_needed"])),
    ]
    if d.get("indeterminate"):  # statics: what equilibrium cannot determine
        rows.insert(-1, ("statically indeterminate", ", ".join(d["indeterminate"])))
    if d.get("zero_force"):
        rows.insert(-1, ("zero-force members", ", ".join(d["zero_force"])))
    body = ["<h2>Degrees of freedom (unknowns against equations)</h2><table>"]
    body += [f"<tr><th>{escape(k)}</th><td>{escape(v)}</td></tr>" for k, v in rows]
    body.append("</table>")
    return body


def _equations_html(r: FileResult) -> list[str]:
    """Each equation typeset with its verdict and diagnosis; what is left undetermined."""
    body = ["<h2>Equations</h2><ol>"] if r.equations else []
    for e in r.equations:
        items = "".join(
            f'<li><span class="kind">{escape(d.kind)}</span> {escape(d.message)}</li>'
            for d in e.diagnosis
        )
        said = escape(e.message) if not e.diagnosis else escape(e.target or "")
        body.append(
            f'<li class="equation {css_class(e.verdict)}" data-verdict="{escape(e.verdict)}">'
            f"{equation_math(e.sides, e.text)}"
            f'<p><span class="verdict">{escape(e.verdict)}</span> (line {e.line}): '
            f"{said}</p>" + (f"<ul>{items}</ul>" if items else "") + "</li>"
        )
    if r.equations:
        body.append("</ol>")
    if r.undetermined:
        numbered = [(e.index, e.verdict) for e in r.equations]
        body.append(f"<p>{escape(undetermined_message(r.undetermined, numbered))}</p>")
    return body


def _answers_html(r: FileResult) -> list[str]:
    """Each answer with its verdict, the expected value when wrong, and its diagnosis."""
    if not r.answers:
        return []
    body = ["<h2>Answers</h2><ul>"]
    for a in r.answers:
        expected = (
            f"; expected <code>{escape(a.expected)}</code>"
            if a.verdict != "correct" and a.expected
            else ""
        )
        notes = "".join(f"<br>{escape(d.message)}" for d in a.diagnosis)
        body.append(
            f'<li class="{css_class(a.verdict)}">'
            f"<code>{escape(a.quantity)} = {escape(a.given)}</code>: "
            f"{escape(a.verdict)}{expected}{notes}</li>"
        )
    body.append("</ul>")
    return body


def render_html(results: list[FileResult], stream: TextIO) -> None:
    """one self-contained page with the picture and typeset equations"""
    if len(results) == 1:
        stream.write(file_page(results[0]))
        return
    body = [file_page(r).split("<body>", 1)[1].rsplit("</body>", 1)[0] for r in results]
    stream.write(page("fbdcheck report", body))


def bar_chart(bars: list[tuple[str, int]], label: str) -> str:
    """A horizontal bar chart as SVG (no script)."""
    width, row = 560, 24
    most = max((n for _, n in bars), default=1) or 1
    height = row * len(bars) + 10
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" role="img" aria-label="{escape(label)}" '
        f'viewBox="0 0 {width} {height}" width="{width}" height="{height}" font-size="12" '
        'font-family="DejaVu Sans, sans-serif">'
    ]
    for i, (name, n) in enumerate(bars):
        y = 5 + i * row
        w = 0 if not n else max(2, round(330 * n / most))
        parts.append(f'<text x="0" y="{y + 15}">{escape(name)}</text>')
        parts.append(
            f'<rect class="bar" x="180" y="{y + 3}" width="{w}" height="16" fill="#2e86c1"/>'
        )
        parts.append(f'<text x="{186 + w}" y="{y + 15}">{escape(n)}</text>')
    parts.append("</svg>")
    return "".join(parts)


def class_page(summary: dict, records: Iterable[dict], links: dict[str, str]) -> str:
    """The class page: the score histogram, the diagnosis kinds, every student."""
    histogram = [(f"{b['from']:.1f}–{b['to']:.1f}", b["count"]) for b in summary["histogram"]]
    kinds = [(k, v["count"]) for k, v in summary["kinds"].items()]
    body = [
        "<h1>Class summary</h1>",
        f"<p>{escape(summary['graded'])} of {escape(summary['submissions'])} submissions "
        f"graded; mean {shown_points(summary['mean'])}, median "
        f"{shown_points(summary['median'])} of {shown_points(summary['max'])}.</p>",
        "<h2>Scores (fraction of the points)</h2>",
        f"<figure>{bar_chart(histogram, 'score histogram')}</figure>",
        "<h2>Mistakes (diagnosis kinds)</h2>",
        f"<figure>{bar_chart(kinds, 'diagnosis kinds')}</figure>" if kinds else "<p>None.</p>",
        "<h2>Students</h2><table><tr><th>student</th><th>score</th><th>status</th></tr>",
    ]
    for r in records:
        name = escape(r["student"])
        link = (
            f'<a href="{escape(links[r["student"]])}">{name}</a>' if r["student"] in links else name
        )
        body.append(
            f"<tr><td>{link}</td><td>{r['score']:g} / {r['max']:g}</td>"
            f"<td>{escape(r['status'])} {escape(r['reason'])}</td></tr>"
        )
    body.append("</table>")
    return page("Class summary", body)
