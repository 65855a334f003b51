"""A report as data (headings, text, tables, figures), rendered to Markdown and to one
self-contained HTML page (figures embedded as base64 PNG)."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class Heading:
    text: str
    level: int = 2


@dataclass(frozen=True)
class Text:
    text: str


@dataclass(frozen=True)
class Table:
    caption: str
    columns: list[str]
    rows: list[list[object]]


@dataclass(frozen=True)
class Figure:
    caption: str
    path: Path  # a PNG file inside the run directory


@dataclass
class Document:
    title: str
    blocks: list[Heading | Text | Table | Figure] = field(default_factory=list)

    def add(self, *blocks: Heading | Text | Table | Figure) -> None:
        self.blocks.extend(blocks)

    @property
    def tables(self) -> list[Table]:
        return [b for b in self.blocks if isinstance(b, Table)]


def cell(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.4g}"
    return "" if value is None else str(value)


def to_markdown(doc: Document, base: Path) -> str:
    lines = [f"# {doc.title}", ""]
    for block in doc.blocks:
        if isinstance(block, Heading):
            lines += ["#" * block.level + " " + block.text, ""]
        elif isinstance(block, Text):
            lines += [block.text, ""]
        elif isinstance(block, Table):
            lines += [f"**{block.caption}**", "", "| " + " | ".join(block.columns) + " |",
                      "|" + "---|" * len(block.columns)]
            lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in block.rows]
            lines.append("")
        else:
            rel = block.path.relative_to(base).as_posix()
            lines += [f"![{block.caption}]({rel})", "", f"*{block.caption}*", ""]
    return "\n".join(lines)


_STYLE = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
.table{overflow-x:auto;margin:0.5em 0 1.5em}table{border-collapse:collapse;font-size:0.9em}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}
caption{font-weight:bold;text-align:left;padding:4px 0}
td:first-child,th:first-child{text-align:left}figure{margin:1em 0}img{max-width:100%}
figcaption{font-style:italic;color:#555}"""


def to_html(doc: Document) -> str:
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(doc.title)}"
             f"</title><style>{_STYLE}</style></head><body><h1>{html.escape(doc.title)}</h1>"]
    for block in doc.blocks:
        if isinstance(block, Heading):
            parts.append(f"<h{block.level}>{html.escape(block.text)}</h{block.level}>")
        elif isinstance(block, Text):
            parts.append(f"<p>{html.escape(block.text)}</p>")
        elif isinstance(block, Table):
            head = "".join(f"<th>{html.escape(c)}</th>" for c in block.columns)
            body = "".join("<tr>" + "".join(f"<td>{html.escape(cell(v))}</td>" for v in row)
                           + "</tr>" for row in block.rows)
            # The wrapper scrolls sideways, so a wide table never runs off the page.
            parts.append(f"<div class='table'><table><caption>{html.escape(block.caption)}"
                         f"</caption><thead><tr>{head}</tr></thead><tbody>{body}</tbody>"
                         "</table></div>")
        else:
            data = base64.b64encode(block.path.read_bytes()).decode()
            parts.append(f"<figure><img alt='{html.escape(block.caption)}' "
                         f"src='data:image/png;base64,{data}'><figcaption>"
                         f"{html.escape(block.caption)}</figcaption></figure>")
    parts.append("</body></html>")
    return "\n".join(parts)
