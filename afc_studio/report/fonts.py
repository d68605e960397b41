"""The fonts the report ships with, registered for reportlab (PDF) and matplotlib (figures).

Latin text is set in DejaVu Sans, the font matplotlib ships; Chinese in
``resources/fonts/NotoSansSC-AFC.ttf``, a subset of Noto Sans CJK SC (SIL Open Font Licence,
``resources/fonts/OFL.txt``; rebuilt by ``resources/fonts/build_cjk_font.py``). Both are files of
the installation, so a PDF embeds them and reads the same on a machine without any Asian font.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from afc_studio import paths

CJK_FAMILY = "Noto Sans CJK SC"
"""The Chinese font's family name (matplotlib's fallback after DejaVu Sans)."""
CJK_PDF_FONT = "NotoSansSC-AFC"
"""The name reportlab registers the Chinese font under (and the PDF's font resource)."""


def cjk_font_path() -> Path:
    """The shipped Chinese font file (TrueType outlines, which reportlab needs)."""
    return paths.resources_dir() / "fonts" / "NotoSansSC-AFC.ttf"


@cache
def register_matplotlib() -> str:
    """Make the Chinese font known to matplotlib (once); returns its family name."""
    from matplotlib import font_manager

    font_manager.fontManager.addfont(str(cjk_font_path()))
    return CJK_FAMILY


def register_reportlab() -> str:
    """Register the Chinese font with reportlab (once; reportlab embeds the subset of the
    glyphs a PDF uses); returns its reportlab name."""
    from reportlab.pdfbase import pdfmetrics
    from reportlab.pdfbase.ttfonts import TTFont

    if CJK_PDF_FONT not in pdfmetrics.getRegisteredFontNames():
        pdfmetrics.registerFont(TTFont(CJK_PDF_FONT, str(cjk_font_path())))
    return CJK_PDF_FONT
