"""Laying out a :class:`~afc_studio.report.content.Report` as one self-contained HTML file.

Figures are inline SVG from matplotlib with the glyphs as outlines, so the file needs no
fonts, images or scripts beside it and prints sharp; the print style sheet gives A4 pages,
page numbers (in browsers that support CSS page margin boxes), repeated table headers and
each scenario on a new page.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Callable
from html import escape

from afc_studio.atomic import atomic_write_text
from afc_studio.report import content
from afc_studio.report.escaping import css_string
from afc_studio.report.figures import save_figure_to
from afc_studio.report.i18n import PAGE_OF_KEY, translator

HTML_LANG = {"en": "en", "zh_CN": "zh-CN"}  # BCP 47 tags of the report languages

CSS = """
:root { --ink: #1a1a1a; --accent: #1f4e9c; --rule: #9aa7b8; --stripe: #f3f5f8; --group: #e3e9f2;
        --pass: #1e7b34; --fail: #b00020; }
body { font-family: "DejaVu Sans", "Segoe UI", Helvetica, Arial, sans-serif; color: var(--ink);
       font-size: 10pt; line-height: 1.4; max-width: 180mm; margin: 12mm auto; padding: 0 6mm; }
h1.title { color: var(--accent); font-size: 22pt; margin: 0 0 4pt; }
p.subtitle { font-size: 12pt; margin: 0 0 14pt; }
h2 { color: var(--accent); font-size: 14pt; margin: 18pt 0 6pt; break-after: avoid; }
table { border-collapse: collapse; width: 100%; margin: 2pt 0 10pt; font-size: 8.5pt; }
caption { caption-side: top; text-align: left; font-style: italic; font-size: 8.5pt; padding: 4pt 0; }
th { background: var(--accent); color: white; font-weight: bold; padding: 3pt 4pt; vertical-align: bottom; }
td { padding: 2.5pt 4pt; vertical-align: top; }
tbody tr:nth-child(even) td { background: var(--stripe); }
tr.group td { background: var(--group) !important; font-weight: bold; }
tbody tr:last-child td { border-bottom: 0.6pt solid var(--rule); }
.l { text-align: left; } .r { text-align: right; } .c { text-align: center; }
td.pass { color: var(--pass); font-weight: bold; } td.fail { color: var(--fail); font-weight: bold; }
table.title-block th { background: none; color: var(--ink); text-align: left; width: 22%; }
table.title-block { border-top: 0.8pt solid var(--accent); border-bottom: 0.8pt solid var(--accent); }
table.sign-off td, table.sign-off th { border: 0.5pt solid var(--rule); height: 9mm; }
p.subheading { font-weight: bold; margin: 10pt 0 3pt; break-after: avoid; }
p.small { font-size: 8.5pt; margin: 0 0 3pt; }
p.bullet { font-size: 8.5pt; margin: 0 0 2pt; padding-left: 12pt; text-indent: -8pt; }
p.bullet::before { content: "• "; }
p.note { background: var(--stripe); padding: 4pt 6pt; }
p.warning { color: var(--fail); font-weight: bold; background: #fdecee; border: 0.6pt solid var(--fail);
            padding: 4pt 6pt; }
figure { margin: 6pt 0 12pt; break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; }
figcaption { font-style: italic; font-size: 8.5pt; }
nav.contents ol { list-style: none; padding-left: 0; }
nav.contents a { color: var(--ink); text-decoration: none; }
footer { margin-top: 24pt; border-top: 0.5pt solid var(--rule); font-size: 8pt; color: #444; }
@page { size: A4; margin: 18mm;
        @bottom-left { content: "@FOOTER@"; font-size: 8pt; }
        @bottom-right { content: @PAGE_OF@; font-size: 8pt; } }
@media print {
  body { max-width: none; margin: 0; padding: 0; font-size: 9pt; }
  section.new-page { break-before: page; }
  thead { display: table-header-group; }
  tr { break-inside: avoid; }
  footer { display: none; }
}
"""


def _table(table: content.Table) -> str:
    head = "".join(f'<th class="{a}">{escape(c)}</th>'
                   for c, a in zip(table.columns, table.align, strict=True))
    body = []
    for r, row in enumerate(table.rows):
        if r in table.group_rows:
            body.append(f'<tr class="group"><td colspan="{len(row)}">{escape(row[0])}</td></tr>')
            continue
        cells = []
        merged = len(row) - 2  # the cells from the second to the one before the last
        for k, (cell, a) in enumerate(zip(row, table.align, strict=True)):
            if r in table.merged_rows and 1 < k <= merged:
                continue  # merged into the second cell
            span = f' colspan="{merged}"' if r in table.merged_rows and k == 1 and merged > 1 else ""
            verdict = table.verdicts[r] if table.verdicts and k == table.verdict_column else None
            mark = "" if verdict is None else (" pass" if verdict else " fail")
            cells.append(f'<td class="{a}{mark}"{span}>{escape(cell)}</td>')
        body.append(f"<tr>{''.join(cells)}</tr>")
    caption = f"<caption>{escape(table.caption)}</caption>" if table.caption else ""
    return f"<table>{caption}<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


def _figure(block: content.FigureBlock) -> str:
    buffer = io.StringIO()
    save_figure_to(block.make(), buffer, "svg")
    svg = buffer.getvalue()
    svg = svg[svg.index("<svg"):]  # drop the XML declaration and DOCTYPE: invalid inside HTML
    return f"<figure>{svg}<figcaption>{escape(block.caption)}</figcaption></figure>"


def _title(report: content.Report) -> str:
    rows = "".join(f"<tr><th>{escape(k)}</th><td>{escape(v)}</td></tr>" for k, v in report.title_block)
    tr = translator(report.language)
    sign = "".join(f"<tr><th class='l'>{escape(tr(role))}</th><td>{escape(name)}</td><td></td><td></td></tr>"
                   for role, name in zip(("Prepared", "Checked", "Approved"), report.sign_off, strict=True))
    parts = [
        f'<h1 class="title">{escape(report.title)}</h1>',
        f'<p class="subtitle">{escape(report.subtitle)}</p>',
        f'<table class="title-block"><tbody>{rows}</tbody></table>',
        '<table class="sign-off"><thead><tr><th></th>'
        + "".join(f"<th>{escape(tr(h))}</th>" for h in ("Name", "Signature", "Date")) + "</tr>"
        f"</thead><tbody>{sign}</tbody></table>",
    ]
    if report.with_contents:
        items = "".join(f'<li><a href="#{escape(s.anchor)}">{escape(s.heading)}</a></li>'
                        for s in report.sections)
        parts.append(f'<nav class="contents"><h2>{escape(tr("Contents"))}</h2><ol>{items}</ol></nav>')
    return f"<header>{''.join(parts)}</header>"


def _page_counter(language: str) -> str:
    """The CSS content of the printed footer's page number, "Page 3 of 12" in ``language``."""
    text = translator(language)(PAGE_OF_KEY)
    parts = re.split(r"(\{page\}|\{total\})", text)
    counters = {"{page}": "counter(page)", "{total}": "counter(pages)"}
    return " ".join(counters.get(part) or f'"{css_string(part)}"' for part in parts if part)


def write_html(report: content.Report, path: str | os.PathLike[str],
               progress: Callable[[float, str], None] | None = None) -> None:
    """Write ``report`` as a self-contained HTML file at ``path`` (atomically).
    ``progress(fraction, text)`` is called as the figures are drawn."""
    total = max(report.figure_count, 1)
    drawn = 0
    body = [_title(report)]
    for section in report.sections:
        parts = [f"<h2>{escape(section.heading)}</h2>"]
        for block in section.blocks:
            if isinstance(block, content.Paragraph):
                # The user's own text is marked: a translating reader leaves it alone.
                keep = ' translate="no"' if block.verbatim else ""
                parts.append(f'<p class="{block.kind}"{keep}>{escape(block.text)}</p>')
            elif isinstance(block, content.Table):
                parts.append(_table(block))
            else:
                if progress is not None:
                    progress(drawn / total, f"drawing {block.caption.split(' — ')[0].lower()}")
                parts.append(_figure(block))
                drawn += 1
        css_class = ' class="new-page"' if section.new_page else ""
        body.append(f'<section id="{escape(section.anchor)}"{css_class}>{"".join(parts)}</section>')
    body.append(f"<footer>{escape(report.footer_left)}</footer>")
    # The footer text goes into a CSS string inside <style>: nothing in it may end either.
    css = CSS.replace("@FOOTER@", css_string(report.footer_left)).replace(
        "@PAGE_OF@", _page_counter(report.language))
    lang = HTML_LANG.get(report.language, "en")
    document = (f'<!DOCTYPE html>\n<html lang="{lang}">\n<head>\n<meta charset="utf-8">\n'
                f"<title>{escape(report.title)} — {escape(report.header_right)}</title>\n"
                f'<meta name="generator" content="{escape(report.footer_left)}">\n'
                f"<style>{css}</style>\n</head>\n<body>\n" + "\n".join(body) + "\n</body>\n</html>\n")
    atomic_write_text(path, document)
    if progress is not None:
        progress(1.0, "report written")
