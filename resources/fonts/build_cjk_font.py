"""Rebuild the report's CJK font, NotoSansSC-AFC.ttf, from Noto Sans CJK SC Regular.

    python resources/fonts/build_cjk_font.py [path/to/NotoSansCJK-Regular.ttc]

(default: Debian's fonts-noto-cjk, /usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc).

The PDF report embeds this font (reportlab) and the figures letter Chinese with it
(matplotlib); both need TrueType outlines, while Noto ships CFF, so the outlines are
converted to quadratic curves (fontTools' cu2qu, within 1/1000 em). The subset keeps the
3755 characters of GB 2312 level 1 (the common Chinese characters), CJK punctuation and
full-width forms, ASCII and Latin-1, and every character of the translations (the report's catalog and the
Qt translation source), so that any text the application writes in Chinese has its glyphs.
Run it again after adding translations that use a rarer character; the test suite fails when
a translation needs a glyph the font lacks.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

from fontTools import subset
from fontTools.pens.cu2quPen import Cu2QuPen
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTCollection, TTFont, newTable

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SOURCE = Path("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc")
TARGET = HERE / "NotoSansSC-AFC.ttf"
FAMILY = "Noto Sans CJK SC"
# Han, CJK punctuation, full-width forms: what the report's Latin font (DejaVu Sans) lacks.
CJK = re.compile("[\u2e80-\u9fff\u3000-\u303f\uf900-\ufaff\uff00-\uffef]")


def characters() -> set[str]:
    """GB 2312 level 1, CJK punctuation, full-width forms and the translations' characters."""
    chars = {bytes([high, low]).decode("gb2312") for high in range(0xB0, 0xD8) for low in range(0xA1, 0xFF)
             if not (high == 0xD7 and low > 0xF9)}
    chars |= {chr(c) for c in range(0x3000, 0x3040)} | {chr(c) for c in range(0xFF01, 0xFF5F)}
    # Latin letters, digits and the usual punctuation: the contents set whole lines in this font.
    chars |= {chr(c) for c in range(0x20, 0x7F)} | {chr(c) for c in range(0xA0, 0x100)} | set("–—‘’“”…·×•")
    sys.path.insert(0, str(ROOT))
    from afc_studio.report.i18n import ZH_CN

    texts = [*ZH_CN.values(), (ROOT / "resources/translations/afc_studio_zh_CN.ts").read_text("utf-8")]
    for text in texts:
        chars |= set(CJK.findall(text))
    return chars


def _to_truetype(font: TTFont) -> None:
    """Replace the CFF outlines of ``font`` by quadratic glyf outlines."""
    order = font.getGlyphOrder()
    glyphs = font.getGlyphSet()
    glyf = newTable("glyf")
    glyf.glyphOrder = order
    glyf.glyphs = {}
    for name in order:
        pen = TTGlyphPen(glyphs)
        glyphs[name].draw(Cu2QuPen(pen, max_err=1.0, reverse_direction=True))
        glyf.glyphs[name] = pen.glyph()
    font["glyf"] = glyf
    font["loca"] = newTable("loca")
    for tag in ("CFF ", "VORG"):
        if tag in font:
            del font[tag]
    maxp = font["maxp"]
    maxp.tableVersion = 0x00010000
    for field in ("maxZones", "maxTwilightPoints", "maxStorage", "maxFunctionDefs", "maxInstructionDefs",
                  "maxStackElements", "maxSizeOfInstructions", "maxComponentElements"):
        setattr(maxp, field, 0)
    maxp.maxZones = 1
    font["head"].glyphDataFormat = 0
    font["post"].formatType = 3.0
    font.sfntVersion = "\x00\x01\x00\x00"


def build(source: Path = SOURCE) -> Path:
    """Write :data:`TARGET` from the collection at ``source``; returns its path."""
    font = next(f for f in TTCollection(str(source)).fonts if f["name"].getDebugName(1) == FAMILY)
    options = subset.Options()
    options.layout_features = ["*"]
    options.name_IDs = ["*"]
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=[ord(c) for c in characters()])
    subsetter.subset(font)
    _to_truetype(font)
    font.save(str(TARGET))
    return TARGET


if __name__ == "__main__":
    path = build(Path(sys.argv[1]) if len(sys.argv) > 1 else SOURCE)
    print(f"{path}: {path.stat().st_size / 1e6:.2f} MB")
