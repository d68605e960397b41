"""User text (project, scenario and component names) made safe for each output format:
reportlab's paragraph markup and CSS strings. HTML uses :func:`html.escape`; matplotlib is
told not to parse mathtext (:data:`afc_studio.report.figures.STYLE`)."""

from __future__ import annotations

import re
from xml.sax.saxutils import escape

# Characters no PDF text line can show: C0 and C1 controls but tab and newline.
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def markup(text: str) -> str:
    """``text`` for a reportlab Paragraph: ``&``, ``<`` and ``>`` as entities (so ``<b>`` or
    ``<font size=40>`` is shown, never obeyed), control characters as U+FFFD."""
    return escape(_CONTROL.sub("\ufffd", text))


def css_string(text: str) -> str:
    """The inside of a double-quoted CSS string showing ``text``: every character that could
    end the string, the rule or the ``<style>`` element (quotes, backslash, ``<``, line
    breaks, controls) as a CSS hex escape."""
    return "".join(c if c.isalnum() or c in " .,:;·—-_/()" else f"\\{ord(c):x} " for c in text)
