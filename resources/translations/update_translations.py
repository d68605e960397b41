"""Regenerate the translation sources from the code and the project model, and compile them.

    python resources/translations/update_translations.py

1. ``pyside6-lupdate`` collects the strings of ``afc_studio/qt`` (``self.tr``,
   ``QCoreApplication.translate``, ``QT_TRANSLATE_NOOP``) into ``afc_studio_<lang>.ts``,
   keeping the translations already made.
2. The strings lupdate cannot see are added: the form labels, which are the descriptions of
   the project model's and the catalog records' fields (context ``fields``), the column titles
   of the list tables, and
   the help pages' texts (context ``Help``, recorded by building the pages).
3. The texts of pyqtgraph's context menus (a plot's and its view box's: its own contexts
   ``PlotItem``, ``ViewBox``, ``Form``, ``GraphicsScene``), read from pyqtgraph's sources, so
   that a right click on a plot reads in the interface's language too.
4. ``pyside6-lrelease`` compiles each ``.ts`` to the ``.qm`` the application loads.

Translate with Qt Linguist (``pyside6-linguist afc_studio_zh_CN.ts``) or any XML editor, then
run this script again.
"""

from __future__ import annotations

import ast
import importlib
import os
import subprocess
import sys
import typing
import xml.etree.ElementTree as ET
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
LANGUAGES = ("zh_CN",)
# Contexts this script owns; lupdate would drop them as obsolete.
GENERATED = ("fields", "Help", "design")
# pyqtgraph's files that build a plot's context menus (relative to its package), whose
# translate("Context", "text") calls lupdate does not all see (the templates' _translate).
PYQTGRAPH_MENUS = ("graphicsItems/PlotItem/PlotItem.py",
                   "graphicsItems/PlotItem/plotConfigTemplate_generic.py",
                   "graphicsItems/ViewBox/ViewBoxMenu.py",
                   "graphicsItems/ViewBox/axisCtrlTemplate_generic.py",
                   "GraphicsScene/GraphicsScene.py")


def model_strings() -> list[str]:
    """Every field description of the project model's documents (the project, its drive types,
    calibrations and studies) and every list-table column title."""
    from pydantic import BaseModel

    from afc_studio.project import calibration, drive_types, model, study
    from afc_studio.qt.forms import _model_of

    texts: list[str] = []
    modules = (model, drive_types, calibration, study)
    for cls in [getattr(m, name) for m in modules for name in dir(m)]:
        if not (isinstance(cls, type) and issubclass(cls, BaseModel)
                and cls.__module__ in {m.__name__ for m in modules}):
            continue
        hints = typing.get_type_hints(cls)
        for field, info in cls.model_fields.items():
            if info.description:
                texts.append(info.description)
            shape, sub = _model_of(hints[field])
            if shape == "table" and sub is not None:
                texts.extend(_column_texts(sub))
    return sorted(set(texts))


def catalog_strings() -> list[str]:
    """The field descriptions of the catalog's records (the catalog window's labels and tips)."""
    from afc_studio.catalog.records import KINDS, record_fields, record_type
    from afc_studio.qt.catalog_window import _meta

    texts = set()
    for kind in KINDS:
        cls = record_type(kind)
        texts.update(_meta(cls, name)[0] for name in record_fields(cls))
    return sorted(texts)


def _column_texts(cls: typing.Any) -> list[str]:
    """The header words :func:`afc_studio.qt.forms.column_title` translates for a list table."""
    from afc_studio.qt.forms import field_unit

    texts = []
    for name, info in cls.model_fields.items():
        words = name.split("_")
        if field_unit(info) and len(words) > 1:
            words = words[:-1]
        texts.append(" ".join(words).capitalize())
    return texts


def help_strings() -> list[str]:
    """The texts the help pages pass through their translation function, in page order."""
    from afc_studio.qt import help as help_pages

    recorded: list[str] = []
    original = help_pages._tr

    def record(text: str) -> str:
        recorded.append(text)
        return text

    help_pages._tr = record
    try:
        help_pages.model_reference_html()
        help_pages.getting_started_html()
    finally:
        help_pages._tr = original
    return list(dict.fromkeys(recorded))


def design_strings() -> list[str]:
    """The texts of afc_studio.design that stage 1 shows (context ``design``): the figure
    labels and word sources of the example's design, the check names (and the templates of
    any layout's per-drive checks), the friction note and the templates of the selection's
    reasons (afc_studio.design.wording)."""
    from afc_studio.design.checks import CHECK_NAMES, DRIVE_CHECKS
    from afc_studio.design.figures import FRICTION_NOTE, design_figures
    from afc_studio.design.preliminary import preliminary_design
    from afc_studio.design.wording import TEMPLATES
    from afc_studio.project import load_project

    design = preliminary_design(load_project(ROOT / "resources" / "examples" / "sgz1000-2000.afc"))
    figures = design_figures(design)
    sources = {f.source for f in figures if any(c.isalpha() for c in f.source) and "≥" not in f.source}
    sources |= {"from the material", "from the geometry"}
    importlib.import_module("afc_studio.design.selection")  # declares its templates on import
    # (checks, imported above, declares those of its details)
    return [*(f.label for f in figures), *sorted(sources), *CHECK_NAMES, *DRIVE_CHECKS, FRICTION_NOTE,
            *TEMPLATES]


def pyqtgraph_strings() -> dict[str, list[str]]:
    """Context → texts of pyqtgraph's context menus: every translate/_translate call with two
    string literals in :data:`PYQTGRAPH_MENUS`, in the order they come."""
    import pyqtgraph

    package = Path(pyqtgraph.__file__).parent
    found: dict[str, list[str]] = {}
    for name in PYQTGRAPH_MENUS:
        for node in ast.walk(ast.parse((package / name).read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Call) or len(node.args) < 2:
                continue
            called = getattr(node.func, "id", getattr(node.func, "attr", ""))
            context, text = node.args[0], node.args[1]
            if (called in ("translate", "_translate") and isinstance(context, ast.Constant)
                    and isinstance(text, ast.Constant) and isinstance(text.value, str)):
                found.setdefault(str(context.value), []).append(text.value)
    return {context: list(dict.fromkeys(texts)) for context, texts in found.items()}


def _translations(ts: Path) -> dict[tuple[str, str], str]:
    """(context, source) → translation of an existing .ts file."""
    if not ts.is_file():
        return {}
    done = {}
    for context in ET.parse(ts).getroot().iter("context"):
        name = context.findtext("name", "")
        for message in context.iter("message"):
            translation = message.find("translation")
            if translation is not None and translation.text:
                done[(name, message.findtext("source", ""))] = translation.text
    return done


def _add_context(root: ET.Element, name: str, sources: list[str], done: dict[tuple[str, str], str],
                 fallback: str = "") -> None:
    """A context of ``sources`` with their translations in ``done`` (or, failing that, those of
    the same text in context ``fallback``, where it was translated before it moved)."""
    context = ET.SubElement(root, "context")
    ET.SubElement(context, "name").text = name
    for source in sources:
        message = ET.SubElement(context, "message")
        ET.SubElement(message, "source").text = source
        translation = ET.SubElement(message, "translation")
        text = done.get((name, source)) or done.get((fallback, source))
        if text:
            translation.text = text
        else:
            translation.set("type", "unfinished")


def update(language: str) -> Path:
    ts = HERE / f"afc_studio_{language}.ts"
    done = _translations(ts)
    # Collected before lupdate rewrites the file without these contexts: a failure here must
    # not leave a .ts whose generated contexts (and their translations) are gone.
    from afc_studio.project.choices import CHOICE_LABELS

    fields = set(model_strings()) | set(catalog_strings()) | set(CHOICE_LABELS.values())
    help_texts, design_texts, menus = help_strings(), design_strings(), pyqtgraph_strings()
    sources = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "afc_studio" / "qt").glob("*.py"))
    subprocess.run(
        ["pyside6-lupdate", *sources, "-no-obsolete", "-locations", "none", "-ts", str(ts)],
        cwd=ROOT,
        check=True,
    )
    tree = ET.parse(ts)
    root = tree.getroot()
    root.set("language", language)
    # Merge with what lupdate found in these contexts (labels marked with QT_TRANSLATE_NOOP).
    found: dict[str, list[str]] = {name: [] for name in GENERATED}
    for context in list(root.iter("context")):
        name = context.findtext("name", "")
        if name in menus:  # pyqtgraph's, added below whole
            root.remove(context)
        elif name in GENERATED:
            found[name] = [m.findtext("source", "") for m in context.iter("message")]
            root.remove(context)
    _add_context(root, "fields", sorted(fields | set(found["fields"])), done)
    _add_context(root, "Help", list(dict.fromkeys([*found["Help"], *help_texts])), done)
    _add_context(root, "design", list(dict.fromkeys([*found["design"], *design_texts])), done,
                 fallback="Stage1Page")
    for name, texts in menus.items():
        _add_context(root, name, texts, done)
    ET.indent(tree)
    ts.write_text(
        '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n'
        + ET.tostring(root, encoding="unicode")
        + "\n",
        encoding="utf-8",
    )
    qm = ts.with_suffix(".qm")
    subprocess.run(["pyside6-lrelease", str(ts), "-qm", str(qm)], check=True)
    return qm


def main() -> int:
    sys.path.insert(0, str(ROOT))
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    for language in LANGUAGES:
        print(f"wrote {update(language)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
