"""Laying out a :class:`~afc_studio.report.content.Report` as an A4 PDF with reportlab.

Figures are embedded as PNG at :data:`FIGURE_DPI`: reportlab cannot place a vector PDF or SVG
page without further libraries (pdfrw, svglib), and redrawing the plots with
reportlab.graphics would fork every figure's code from the HTML report's. 250 dpi is above
what a laser printer resolves in a line plot, and keeps a five-scenario report to a few MB.
Text uses DejaVu Sans, the font matplotlib ships, so the PDF shows μ, ≥, ± and · everywhere
and the figures' lettering matches the body text; Chinese is set in the shipped subset of Noto
Sans CJK SC (:mod:`afc_studio.report.fonts`), embedded like DejaVu Sans.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

from reportlab.lib import colors
from reportlab.lib.enums import TA_CENTER, TA_LEFT, TA_RIGHT
from reportlab.lib.pagesizes import A4
from reportlab.lib.styles import ParagraphStyle
from reportlab.lib.units import mm
from reportlab.pdfbase import pdfmetrics
from reportlab.pdfbase.ttfonts import TTFont
from reportlab.pdfgen import canvas as pdf_canvas
from reportlab.platypus import (
    BaseDocTemplate,
    CondPageBreak,
    Flowable,
    Frame,
    Image,
    KeepTogether,
    PageBreak,
    PageTemplate,
    Paragraph,
    Spacer,
    Table,
    TableStyle,
)
from reportlab.platypus.tableofcontents import TableOfContents

from afc_studio.atomic import atomic_output
from afc_studio.report import content
from afc_studio.report.escaping import markup
from afc_studio.report.figures import save_figure_to
from afc_studio.report.fonts import register_reportlab
from afc_studio.report.i18n import page_of, translator

FIGURE_DPI = 250
MARGIN = 18 * mm
TEXT_WIDTH = A4[0] - 2 * MARGIN
FONT, BOLD, ITALIC = "DejaVuSans", "DejaVuSans-Bold", "DejaVuSans-Oblique"
# Han, kana, CJK punctuation and full-width forms: the characters DejaVu Sans lacks.
CJK_RUN = re.compile("[\u2e80-\u9fff\u3000-\u303f\uf900-\ufaff\uff00-\uffef]+")
INK = colors.HexColor("#1a1a1a")
ACCENT = colors.HexColor("#1f4e9c")
RULE = colors.HexColor("#9aa7b8")
STRIPE = colors.HexColor("#f3f5f8")
GROUP = colors.HexColor("#e3e9f2")
PASS = colors.HexColor("#1e7b34")
FAIL = colors.HexColor("#b00020")
ProgressCallback = Callable[[float, str], None]


def _register_fonts() -> None:
    import matplotlib

    if FONT in pdfmetrics.getRegisteredFontNames():
        return
    folder = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
    for name in (FONT, BOLD, ITALIC, "DejaVuSans-BoldOblique"):
        pdfmetrics.registerFont(TTFont(name, str(folder / f"{name}.ttf")))
    pdfmetrics.registerFontFamily(FONT, normal=FONT, bold=BOLD, italic=ITALIC,
                                  boldItalic="DejaVuSans-BoldOblique")


def _cjk_font() -> str:
    """The shipped Chinese font (embedded as the subset of the glyphs the PDF uses)."""
    return register_reportlab()


def _styles(language: str = "en") -> dict[str, ParagraphStyle]:
    """The paragraph styles. Chinese text is set in the CJK font run by run (see :func:`_markup`),
    so Latin letters, μ, ≥ and · keep DejaVu Sans; a Chinese report also wraps between any two
    characters and sets its contents in the CJK font (the contents take plain text)."""
    styles = _latin_styles()
    if language.startswith("zh"):
        for style in styles.values():
            style.wordWrap = "CJK"
        for name in ("toc1", "toc-title"):
            styles[name].fontName = _cjk_font()
    return styles


def _markup(text: str) -> str:
    """``text`` escaped for a Paragraph, each run of CJK characters in the CJK font."""
    escaped = markup(text)
    if not CJK_RUN.search(escaped):
        return escaped
    font = _cjk_font()
    return CJK_RUN.sub(lambda m: f'<font name="{font}">{m[0]}</font>', escaped)


def _latin_styles() -> dict[str, ParagraphStyle]:
    base = ParagraphStyle("body", fontName=FONT, fontSize=9, leading=12.5, textColor=INK, spaceAfter=5)
    return {
        "title": ParagraphStyle("title", base, fontName=BOLD, fontSize=20, leading=25, spaceAfter=6,
                                textColor=ACCENT),
        "subtitle": ParagraphStyle("subtitle", base, fontSize=11.5, leading=15, spaceAfter=14),
        "h1": ParagraphStyle("h1", base, fontName=BOLD, fontSize=13, leading=17, spaceBefore=10,
                             spaceAfter=6, textColor=ACCENT, keepWithNext=1),
        "body": base,
        # Boxed paragraphs are indented by their padding so the box lines up with the tables.
        "note": ParagraphStyle("note", base, textColor=colors.HexColor("#333333"), backColor=STRIPE,
                               borderPadding=(4, 5, 4, 5), leftIndent=5, rightIndent=5, spaceBefore=6,
                               spaceAfter=10),
        "warning": ParagraphStyle("warning", base, fontName=BOLD, textColor=FAIL,
                                  backColor=colors.HexColor("#fdecee"), borderColor=FAIL, borderWidth=0.6,
                                  borderPadding=(4, 5, 4, 5), leftIndent=5, rightIndent=5, spaceBefore=6,
                                  spaceAfter=10),
        "subheading": ParagraphStyle("subheading", base, fontName=BOLD, spaceBefore=8, spaceAfter=3,
                                     keepWithNext=1),
        "small": ParagraphStyle("small", base, fontSize=8, leading=10.5, spaceAfter=3),
        "bullet": ParagraphStyle("bullet", base, fontSize=8, leading=10.5, spaceAfter=2, leftIndent=10,
                                 bulletIndent=2, bulletFontName=FONT),
        "caption": ParagraphStyle("caption", base, fontName=ITALIC, fontSize=8, leading=10.5,
                                  spaceBefore=2, spaceAfter=4),
        "table-caption": ParagraphStyle("table-caption", base, fontName=ITALIC, fontSize=8, leading=10.5,
                                        spaceBefore=6, spaceAfter=3),
        "cell": ParagraphStyle("cell", base, fontSize=7.8, leading=9.4, spaceAfter=0),
        "head": ParagraphStyle("head", base, fontName=BOLD, fontSize=7.8, leading=9.6, spaceAfter=0,
                               textColor=colors.white),
        "group": ParagraphStyle("group", base, fontName=BOLD, fontSize=7.8, leading=9.6, spaceAfter=0),
        "toc-title": ParagraphStyle("toc-title", base, fontName=BOLD, fontSize=11, spaceBefore=14,
                                    spaceAfter=4, textColor=ACCENT),
        "toc1": ParagraphStyle("toc1", base, fontSize=9.5, leading=14, leftIndent=0),
    }


class _ReportDocument(BaseDocTemplate):
    """Records every level-1 heading in the contents and the PDF outline (bookmarks).

    The outline takes plain text; the contents lays its entries out as paragraphs, so the
    heading's text is escaped again (a scenario named ``<b>bold`` is shown, not obeyed)."""

    def afterFlowable(self, flowable: Flowable) -> None:
        key = getattr(flowable, "outline_key", None)
        if key is None:
            return
        text = flowable.getPlainText()
        self.canv.bookmarkPage(key)
        self.canv.addOutlineEntry(text, key, level=0, closed=False)
        self.notify("TOCEntry", (0, markup(text), self.page, key))


def _numbered_canvas(report: content.Report) -> type[pdf_canvas.Canvas]:
    """A canvas that holds its pages back until the end, so each footer can say "of N"."""

    class NumberedCanvas(pdf_canvas.Canvas):
        def __init__(self, *args: Any, **kwargs: Any) -> None:
            super().__init__(*args, **kwargs)
            self._pages: list[dict[str, Any]] = []

        def showPage(self) -> None:
            self._pages.append(dict(self.__dict__))
            self._startPage()

        def save(self) -> None:
            total = len(self._pages)
            for state in self._pages:
                self.__dict__.update(state)
                self._decorate(total)
                super().showPage()
            super().save()

        def _decorate(self, total: int) -> None:
            page = self.getPageNumber()
            width, height = A4
            self.saveState()
            self.setStrokeColor(RULE)
            self.setLineWidth(0.5)
            self.setFont(FONT, 7.5)
            self.setFillColor(colors.HexColor("#444444"))
            if page > 1:
                self._text(MARGIN, height - MARGIN + 6 * mm, report.header_left)
                self._text(width - MARGIN, height - MARGIN + 6 * mm, report.header_right, right=True)
                self.line(MARGIN, height - MARGIN + 4.5 * mm, width - MARGIN, height - MARGIN + 4.5 * mm)
            self.line(MARGIN, MARGIN - 5 * mm, width - MARGIN, MARGIN - 5 * mm)
            self._text(MARGIN, MARGIN - 9 * mm, report.footer_left)
            self._text(width - MARGIN, MARGIN - 9 * mm, page_of(report.language, page, total), right=True)
            self.restoreState()

        def _text(self, x: float, y: float, text: str, right: bool = False) -> None:
            """One line of a running head or foot, in the CJK font if it holds CJK text."""
            self.setFont(_cjk_font() if CJK_RUN.search(text) else FONT, 7.5)
            (self.drawRightString if right else self.drawString)(x, y, text)

    return NumberedCanvas


def _p(text: str, style: ParagraphStyle) -> Paragraph:
    return Paragraph(_markup(text), style)


def _table(table: content.Table, styles: dict[str, ParagraphStyle]) -> list[Flowable]:
    align = {"l": TA_LEFT, "r": TA_RIGHT, "c": TA_CENTER}
    column_styles = [ParagraphStyle(f"cell-{a}", styles["cell"], alignment=align[a]) for a in table.align]
    head_styles = [ParagraphStyle(f"head-{a}", styles["head"], alignment=align[a]) for a in table.align]
    data: list[list[Any]] = [[_p(c, s) for c, s in zip(table.columns, head_styles, strict=True)]]
    commands: list[tuple[Any, ...]] = [
        ("FONTNAME", (0, 0), (-1, -1), FONT),  # empty cells too: not the unembedded Helvetica
        ("BACKGROUND", (0, 0), (-1, 0), ACCENT),
        ("VALIGN", (0, 0), (-1, -1), "TOP"),
        ("LINEBELOW", (0, -1), (-1, -1), 0.6, RULE),
        ("TOPPADDING", (0, 0), (-1, -1), 1.9),
        ("BOTTOMPADDING", (0, 0), (-1, -1), 2.1),
        ("LEFTPADDING", (0, 0), (-1, -1), 3.5),
        ("RIGHTPADDING", (0, 0), (-1, -1), 3.5),
    ]
    stripe = 0
    for r, row in enumerate(table.rows, start=1):
        if r - 1 in table.group_rows:
            data.append([_p(row[0], styles["group"])] + [""] * (len(row) - 1))
            commands += [("SPAN", (0, r), (-1, r)), ("BACKGROUND", (0, r), (-1, r), GROUP)]
            stripe = 0
            continue
        cells: list[Any] = [_p(c, s) for c, s in zip(row, column_styles, strict=True)]
        verdict = table.verdicts[r - 1] if table.verdicts else None
        if verdict is not None:
            colour = PASS if verdict else FAIL
            style = ParagraphStyle("verdict", column_styles[table.verdict_column],
                                   fontName=styles["head"].fontName,
                                   textColor=colour)
            cells[table.verdict_column] = _p(row[table.verdict_column], style)
        data.append(cells)
        if r - 1 in table.merged_rows and len(row) > 3:
            commands.append(("SPAN", (1, r), (len(row) - 2, r)))
        if stripe % 2:
            commands.append(("BACKGROUND", (0, r), (-1, r), STRIPE))
        stripe += 1
    total = sum(table.widths)
    widths = [TEXT_WIDTH * w / total for w in table.widths]
    flowable = Table(data, colWidths=widths, repeatRows=1, hAlign="LEFT")
    flowable.setStyle(TableStyle(commands))
    # Room for the caption, the header and a few rows, else the table starts on the next page;
    # a longer table then splits, repeating its header (no half-empty page before it).
    out: list[Flowable] = [CondPageBreak(min(flowable.wrap(TEXT_WIDTH, A4[1])[1], 90.0) + 20.0)]
    if table.caption:
        out.append(_p(table.caption, styles["table-caption"]))
    out.append(flowable)
    out.append(Spacer(1, 4))
    return out


def _figure(block: content.FigureBlock, styles: dict[str, ParagraphStyle]) -> Flowable:
    buffer = io.BytesIO()
    save_figure_to(block.make(), buffer, "png", FIGURE_DPI)
    buffer.seek(0)
    image = Image(buffer)
    scale = TEXT_WIDTH / image.imageWidth
    image.drawWidth, image.drawHeight = TEXT_WIDTH, image.imageHeight * scale
    return KeepTogether([image, _p(block.caption, styles["caption"]), Spacer(1, 6)])


def _title_page(report: content.Report, styles: dict[str, ParagraphStyle]) -> list[Flowable]:
    story: list[Flowable] = [Spacer(1, 6 * mm), _p(report.title, styles["title"]),
                             _p(report.subtitle, styles["subtitle"])]
    rows = [[_p(k, styles["group"]), _p(v, styles["cell"])] for k, v in report.title_block]
    block = Table(rows, colWidths=[0.22 * TEXT_WIDTH, 0.78 * TEXT_WIDTH], hAlign="LEFT")
    block.setStyle(TableStyle([("FONTNAME", (0, 0), (-1, -1), FONT),
                               ("LINEABOVE", (0, 0), (-1, 0), 0.8, ACCENT),
                               ("LINEBELOW", (0, -1), (-1, -1), 0.8, ACCENT),
                               ("ROWBACKGROUNDS", (0, 0), (-1, -1), [colors.white, STRIPE]),
                               ("VALIGN", (0, 0), (-1, -1), "TOP")]))
    story += [block, Spacer(1, 5 * mm)]
    tr = translator(report.language)
    sign = [[_p(tr(h), styles["head"]) for h in ("", "Name", "Signature", "Date")]]
    sign += [[_p(tr(role), styles["group"]), _p(name, styles["cell"]), "", ""]
             for role, name in zip(("Prepared", "Checked", "Approved"), report.sign_off, strict=True)]
    sign_off = Table(sign, colWidths=[0.16 * TEXT_WIDTH, 0.34 * TEXT_WIDTH, 0.32 * TEXT_WIDTH,
                                      0.18 * TEXT_WIDTH], rowHeights=[None, 9 * mm, 9 * mm, 9 * mm],
                     hAlign="LEFT")
    sign_off.setStyle(TableStyle([("FONTNAME", (0, 0), (-1, -1), FONT),
                                  ("BACKGROUND", (0, 0), (-1, 0), ACCENT),
                                  ("GRID", (0, 0), (-1, -1), 0.5, RULE),
                                  ("VALIGN", (0, 1), (-1, -1), "MIDDLE")]))
    story += [sign_off, Spacer(1, 2 * mm)]
    if report.with_contents:
        toc = TableOfContents(dotsMinLevel=0, tableStyle=TableStyle([
            ("FONTNAME", (0, 0), (-1, -1), FONT), ("VALIGN", (0, 0), (-1, -1), "TOP"),
            ("RIGHTPADDING", (0, 0), (-1, -1), 0), ("LEFTPADDING", (0, 0), (-1, -1), 0)]))
        toc.levelStyles = [styles["toc1"]]
        story += [_p(tr("Contents"), styles["toc-title"]), toc]
    return story


def write_pdf(report: content.Report, path: str | os.PathLike[str],
              progress: ProgressCallback | None = None) -> None:
    """Write ``report`` as an A4 PDF at ``path`` (atomically). ``progress(fraction, text)`` is
    called as the figures are drawn, which is most of the time taken."""
    _register_fonts()
    styles = _styles(report.language)
    story = _title_page(report, styles)
    total = max(report.figure_count, 1)
    drawn = 0
    for section in report.sections:
        if section.new_page or (section is report.sections[0] and report.with_contents):
            story.append(PageBreak())
        else:
            # A heading in the last fifth of a page would be left alone with its first lines.
            story.append(CondPageBreak(0.2 * A4[1]))
        heading = _p(section.heading, styles["h1"])
        heading.outline_key = section.anchor  # type: ignore[attr-defined]
        story.append(heading)
        for block in section.blocks:
            if isinstance(block, content.Paragraph):
                bullet = "•" if block.kind == "bullet" else None
                story.append(Paragraph(_markup(block.text), styles[block.kind], bulletText=bullet))
            elif isinstance(block, content.Table):
                story.extend(_table(block, styles))
            else:
                if progress is not None:
                    progress(drawn / total, f"drawing {block.caption.split(' — ')[0].lower()}")
                story.append(_figure(block, styles))
                drawn += 1
    if progress is not None:
        progress(drawn / total, "laying out the pages")
    with atomic_output(path) as tmp:
        doc = _ReportDocument(str(tmp), pagesize=A4, leftMargin=MARGIN, rightMargin=MARGIN,
                              topMargin=MARGIN, bottomMargin=MARGIN, title=report.title,
                              author=report.footer_left, subject=report.subtitle, creator="AFC Studio",
                              # not reportlab's Helvetica, which a PDF names without embedding it
                              initialFontName=FONT)
        frame = Frame(MARGIN, MARGIN, TEXT_WIDTH, A4[1] - 2 * MARGIN, id="text", leftPadding=0,
                      rightPadding=0, topPadding=0, bottomPadding=0)
        doc.addPageTemplates([PageTemplate("page", frames=[frame])])
        doc.multiBuild(story, canvasmaker=_numbered_canvas(report))
    if progress is not None:
        progress(1.0, "report written")
