"""Explanations as structured wording: an English template with named fields and its values.

The selection's reasons are :class:`Phrase` objects rather than finished sentences, so that
the CLI can print them in English while the GUI translates each template (context ``design``)
and fills in the same values. Every template is declared once with :func:`template`, which
records it in :data:`TEMPLATES` (the translation sources); a value may itself be a phrase
(a clause, or a word such as ``head``), which is worded the same way.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

TEMPLATES: list[str] = []
"""Every template declared with :func:`template`, in declaration order."""


def template(text: str) -> str:
    """Declare ``text`` (a :meth:`str.format` template with named fields) as a template."""
    if text not in TEMPLATES:
        TEMPLATES.append(text)
    return text


def _same(text: str) -> str:
    return text


@dataclass(frozen=True)
class Phrase:
    """A template of :data:`TEMPLATES` and the values of its fields (numbers, names or phrases)."""

    template: str
    values: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.template not in TEMPLATES:
            raise ValueError(f"{self.template!r} is not a declared template")

    def text(self, translate: Callable[[str], str] = _same) -> str:
        """The sentence with its template (and those of its nested phrases) passed through
        ``translate``; English by default."""
        filled = {k: v.text(translate) if isinstance(v, Phrase) else v for k, v in self.values.items()}
        return translate(self.template).format(**filled)

    def __str__(self) -> str:
        return self.text()


def phrase(text: str, **values: Any) -> Phrase:
    """The phrase of declared template ``text`` with ``values`` for its fields."""
    return Phrase(text, values)


def wording(value: Phrase | str, translate: Callable[[str], str] = _same) -> str:
    """A phrase worded through ``translate``, or a plain text as it is."""
    return value.text(translate) if isinstance(value, Phrase) else value


__all__ = ["TEMPLATES", "Phrase", "phrase", "template", "wording"]
