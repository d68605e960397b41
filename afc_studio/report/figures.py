"""The report's figures, drawn with matplotlib from result objects (no physics recomputed).

Figures are built on :class:`matplotlib.figure.Figure` directly, never through pyplot: no
global figure registry and no GUI backend, so a GUI worker thread can render them while the
main window runs. Sizes are in inches for an A4 page's 17.4 cm text width.

Every word a figure writes goes through :func:`_t`, the translation of the figure being drawn
(:func:`in_language`; English by default), and Chinese is lettered in the shipped CJK font,
matplotlib's fallback after DejaVu Sans. Mathtext is off (user names are text), so log axes
write their ticks themselves, as 10⁻³ (:class:`DecadeFormatter`).
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path
from typing import IO, Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import Formatter, LogLocator

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import tension_envelope
from afc_studio.evaluate.summary import drive_names, steady_samples, steady_window
from afc_studio.evaluate.surface import surface
from afc_studio.project.model import Project, drive_label
from afc_studio.report.fonts import CJK_FAMILY, register_matplotlib

TEXT_WIDTH_IN = 6.85  # A4 less 2 × 18 mm margins
# Head drives in blues, tail drives in oranges (the first of each as in a two-drive report).
DRIVE_COLOURS = {"head": ("#1f4e9c", "#4f8fd6", "#0b2a5e"), "tail": ("#d2691e", "#e8a35a", "#8b4513")}
SERIES_COLOURS = ("#1f4e9c", "#d2691e", "#2e8b57", "#8b1a1a", "#6a3d9a", "#b8860b", "#008b8b", "#555555")
STYLE = {
    "font.family": ["DejaVu Sans", CJK_FAMILY],
    "font.size": 8.0,
    "axes.titlesize": 8.5,
    "axes.labelsize": 8.0,
    "legend.fontsize": 7.0,
    "xtick.labelsize": 7.5,
    "ytick.labelsize": 7.5,
    "axes.grid": True,
    "grid.color": "#d9d9d9",
    "grid.linewidth": 0.5,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.linewidth": 0.6,
    "lines.linewidth": 0.9,
    "legend.frameon": False,
    "svg.fonttype": "path",  # glyphs as outlines: the HTML report needs no fonts installed
    "savefig.bbox": "tight",
    "savefig.pad_inches": 0.04,
    # Names come from the user's files: "$x^2$" is text, never mathtext or TeX.
    "text.parse_math": False,
    "text.usetex": False,
}
COMPARISON_HEIGHT_IN = 6.4
STARTUP_WINDOW_S = 30.0
PLOT_POINTS = 1500  # min/max pairs per curve: finer than the printed line resolves
SURFACE_FIGURE_ROWS = 200  # time bins of the printed tension surface (under 1 mm each)


_TRANSLATE: ContextVar[Callable[[str], str]] = ContextVar("figure_translation", default=str)
SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
MAX_DECADE_LABELS = 6  # labelled powers of ten on a log axis: more would pile up in 3 inches


def in_language(translate: Callable[[str], str], make: Callable[[], Figure]) -> Figure:
    """The figure ``make()`` draws with its words passed through ``translate``."""
    token = _TRANSLATE.set(translate)
    try:
        return make()
    finally:
        _TRANSLATE.reset(token)


def _t(text: str, **values: Any) -> str:
    """``text`` (a template with named fields when ``values`` are given) in the figure's
    language, filled with ``values``."""
    translated = _TRANSLATE.get()(text)
    return translated.format(**values) if values else translated


def _drive(name: str) -> str:
    """A drive's name in a legend: "head", "tail2" in English, its label translated otherwise."""
    label = drive_label(name)
    translated = _TRANSLATE.get()(label)
    return name if translated == label else translated


def decade_label(value: float) -> str:
    """A log tick as text: ``10⁻³`` at a power of ten, ``2×10⁻³`` between them."""
    if not (value > 0 and math.isfinite(value)):
        return ""
    exponent = math.floor(math.log10(value) + 1e-9)
    mantissa = value / 10.0**exponent
    power = "10" + str(exponent).translate(SUPERSCRIPT)
    return power if abs(mantissa - 1.0) < 1e-6 else f"{mantissa:.0f}×{power}"


class DecadeFormatter(Formatter):
    """Log-axis tick labels without mathtext: the powers of ten; the ticks at 2 and 5 as well
    when the view spans less than a decade (else it would carry no label at all)."""

    def __call__(self, x: float, pos: int | None = None) -> str:
        low, high = sorted(self.axis.get_view_interval()) if self.axis is not None else (x, x)
        text = decade_label(x)
        if "×" not in text:
            return text
        narrow = low > 0 and math.log10(high / low) < 1.0
        return text if narrow and text[0] in "25" else ""


def log_axis(ax: Axes, axis: str = "y") -> None:
    """A logarithmic axis with ticks as 10⁻³, at most :data:`MAX_DECADE_LABELS` of them."""
    target = ax.yaxis if axis == "y" else ax.xaxis
    (ax.set_yscale if axis == "y" else ax.set_xscale)("log")
    target.set_major_locator(LogLocator(base=10.0, numticks=MAX_DECADE_LABELS))
    target.set_minor_locator(LogLocator(base=10.0, subs=(2.0, 5.0), numticks=3 * MAX_DECADE_LABELS))
    target.set_major_formatter(DecadeFormatter())
    target.set_minor_formatter(DecadeFormatter())


def decimate(time: np.ndarray, values: np.ndarray,
             buckets: int = PLOT_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """Thin a curve for drawing: each of ``buckets`` runs of samples keeps its minimum and
    maximum in time order, so peaks (tension spikes at a jam) survive exactly."""
    n = len(time)
    if n <= 2 * buckets:
        return time, values
    size = -(-n // buckets)
    padded = np.concatenate([values, np.full(size * buckets - n, values[-1])]).reshape(buckets, size)
    lo, hi = padded.argmin(axis=1), padded.argmax(axis=1)
    offsets = np.arange(buckets) * size
    index = np.stack([np.minimum(lo, hi), np.maximum(lo, hi)], axis=1) + offsets[:, None]
    index = np.unique(np.minimum(index.ravel(), n - 1))
    return time[index], values[index]


def _figure(height_in: float, rows: int = 1) -> tuple[Figure, list[Axes]]:
    figure = Figure(figsize=(TEXT_WIDTH_IN, height_in), layout="constrained")
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def _plot(ax: Axes, result: SimulationResult, values: np.ndarray, **style) -> None:
    ax.plot(*decimate(result.time, values), **style)


def _event_labels(result: SimulationResult, project: Project | None) -> list[tuple[float, str]]:
    """(time s, label) of the run's events; named from the scenario when the project is known."""
    named: list[tuple[float, str]] = []
    if project is not None:
        scenario = next((s for s in project.scenarios if s.name == result.meta.get("scenario")), None)
        if scenario is not None:
            if scenario.jam is not None:
                jam = scenario.jam
                named.append((jam.time_s, _t("jam at {position:g} m ({run} run)", position=jam.position_m,
                                              run=_t(jam.run))))
            named += [(trip.time_s, _t("{drive} motor trips", drive=_drive(trip.drive)))
                      for trip in scenario.trips]
    times = result.meta.get("event_times_s", [])
    return sorted(named) if named else [(t, _t("event")) for t in times]


def _events(ax: Axes, result: SimulationResult, project: Project | None) -> None:
    for t, label in _event_labels(result, project):
        if result.time[0] <= t <= result.time[-1]:
            ax.axvline(t, color="#8b1a1a", linestyle=(0, (4, 3)), linewidth=0.7, label=label)


def _finish_time_axis(axes: list[Axes], result: SimulationResult, project: Project | None) -> None:
    axes[-1].set_xlabel(_t("time [s]"))
    axes[-1].set_xlim(float(result.time[0]), float(result.time[-1]))
    for ax in axes:
        _events(ax, result, project)
        ax.legend(loc="best", ncols=2)


def drive_colours(names: tuple[str, ...]) -> dict[str, str]:
    """A colour per drive name: blues for the head drives, oranges for the tail drives."""
    colours, count = {}, dict.fromkeys(("head", "tail"), 0)
    for name in names:
        end = "tail" if name.startswith("tail") else "head"
        shades = DRIVE_COLOURS[end]
        colours[name] = shades[count[end] % len(shades)]
        count[end] += 1
    return colours


def motor_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """Motor speed [r/min], torque [kN·m] and power [kW] of every drive over time; with the
    project, the rated torque and rated power as reference lines."""
    with _style():
        figure, (speed, torque, power) = _figure(6.2, rows=3)
        colours = drive_colours(drive_names(result))
        for k, (d, colour) in enumerate(colours.items()):
            # Equal drives on one shaft run on one curve: the later ones dashed over the first.
            style = {"color": colour, "label": _t("{drive} motor", drive=_drive(d)),
                     "linestyle": "-" if d in ("head", "tail", "head1", "tail1") else (0, (4, 2))}
            _plot(speed, result, result[f"{d}_motor_speed"], **style)
            _plot(torque, result, result[f"{d}_motor_torque"] / 1e3, **style)
            _plot(power, result, result[f"{d}_motor_power"], **style)
            if k == 0:
                speed.axhline(result.meta["synchronous_speed_rpm"][0], color="#777777", linewidth=0.6,
                              linestyle=":", label=_t("synchronous"))
                speed.axhline(result.meta["breakdown_speed_rpm"][0], color="#777777", linewidth=0.6,
                              linestyle="--", label=_t("breakdown"))
                power.axhline(result.meta["rated_power_kW"][0], color="#777777", linewidth=0.6,
                              linestyle="--", label=_t("rated"))
                if project is not None:
                    torque.axhline(project.head.motor.rated_torque_Nm / 1e3, color="#777777",
                                   linewidth=0.6, linestyle="--", label=_t("rated"))
        speed.set_ylabel(_t("speed [r/min]"))
        torque.set_ylabel(_t("torque [kN·m]"))
        power.set_ylabel(_t("power [kW]"))
        speed.set_title(_t("Motor speed, torque and power"))
        _finish_time_axis([speed, torque, power], result, project)
    return figure


def coupler_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """Coupler impeller and turbine speeds [r/min] of every drive; without couplers, the
    motor and sprocket speeds (the rigid drive has nothing in between)."""
    with _style():
        figure, (ax,) = _figure(2.9)
        colours = drive_colours(drive_names(result))
        coupled = f"{next(iter(colours))}_turbine_speed" in result.signals
        # A CST's motor runs up unloaded behind its clutch: only dol and converter drives are rigid.
        types = dict(zip(drive_names(result), result.meta.get("drive_types", ["dol"] * len(colours)),
                         strict=True))
        for d, colour in colours.items():
            if coupled:
                _plot(ax, result, result[f"{d}_impeller_speed"], color=colour,
                      label=_t("{drive} impeller", drive=_drive(d)))
                _plot(ax, result, result[f"{d}_turbine_speed"], color=colour, linestyle="--",
                      label=_t("{drive} turbine", drive=_drive(d)))
            else:
                label = "{drive} motor (rigid)" if types[d] != "cst" else "{drive} motor"
                _plot(ax, result, result[f"{d}_motor_speed"], color=colour, label=_t(label, drive=_drive(d)))
        ax.set_ylabel(_t("speed [r/min]"))
        ax.set_title(_t("Fluid coupler speeds" if coupled else "Drive speeds (no fluid couplers)"))
        _finish_time_axis([ax], result, project)
    return figure


def typical_volumes(elements: int) -> list[tuple[int, str]]:
    """The four typical tensions of the loop (1-based spring numbers) with what they are."""
    half = elements // 2
    return [(1, "entering head"), (half + 1, "entering tail"), (elements, "leaving head"),
            (half, "leaving tail")]


def tension_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """Tensions [kN] of the typical volumes 1, n/2, n/2+1 and n over time."""
    with _style():
        figure, (ax,) = _figure(3.1)
        for colour, (j, where) in zip(SERIES_COLOURS, typical_volumes(result.elements), strict=False):
            _plot(ax, result, result.element("tension", j), color=colour, label=f"F{j} ({_t(where)})")
        ax.set_ylabel(_t("tension [kN]"))
        ax.set_title(_t("Chain tension of the typical volumes"))
        _finish_time_axis([ax], result, project)
    return figure


def _loop_axis(ax: Axes, elements: int) -> None:
    half = elements // 2
    # Springs 1 … n/2 join the volumes of the upper run, from the head sprocket to the tail's.
    ax.axvspan(0.5, half + 0.5, color="#eef3fb", zorder=0, linewidth=0)
    ax.set_xlim(0.5, elements + 0.5)
    ticks = sorted({1, half // 2 + 1, half, half + 1, half + half // 2 + 1, elements})
    ax.set_xticks(ticks)
    ax.set_xlabel(_t("spring j (1 enters the head sprocket, n/2+1 the tail; shaded: loaded upper run)"))


def envelope_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """Maximum, minimum and steady tension [kN] of every spring along the loop."""
    highest, lowest = tension_envelope(result)
    start, end = steady_window(result)
    steady = steady_samples(result)["tension"].mean(axis=0)
    j = np.arange(1, result.elements + 1)
    with _style():
        figure, (ax,) = _figure(2.9)
        ax.fill_between(j, lowest, highest, color="#1f4e9c", alpha=0.15, linewidth=0,
                        label=_t("range over the run"))
        ax.plot(j, highest, color="#1f4e9c", marker="^", markersize=3, label=_t("maximum"))
        ax.plot(j, lowest, color="#1f4e9c", marker="v", markersize=3, linestyle="--", label=_t("minimum"))
        ax.plot(j, steady, color="#2e8b57", marker="o", markersize=2.5,
                label=_t("steady mean {start:.0f}–{end:.0f} s", start=start, end=end))
        ax.axhline(0.0, color="#8b1a1a", linewidth=0.6)
        _loop_axis(ax, result.elements)
        ax.set_ylabel(_t("tension [kN]"))
        ax.set_title(_t("Tension envelope along the chain loop"))
        ax.legend(loc="best", ncols=2)
    return figure


def surface_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """The tension surface: peak tension [kN] over time and place along the loop (thinned in
    time), the jam and the tail sprocket marked; below, the tail tensioner's extension."""
    found = surface(result, rows=SURFACE_FIGURE_ROWS)
    tensioner = found.tail_extension_m is not None
    with _style():
        figure = Figure(figsize=(TEXT_WIDTH_IN, 3.9 if tensioner else 3.1), layout="constrained")
        grid = figure.add_gridspec(2 if tensioner else 1, 1, height_ratios=[3, 1] if tensioner else [1])
        ax = figure.add_subplot(grid[0])
        step = found.position[1] - found.position[0]
        edges_t = np.concatenate([found.time[:1], 0.5 * (found.time[1:] + found.time[:-1]), found.time[-1:]])
        edges_p = np.concatenate([found.position - step / 2, found.position[-1:] + step / 2])
        # Vector cells, not an embedded bitmap: the HTML report holds no linked or encoded image.
        mesh = ax.pcolormesh(edges_t, edges_p, found.values.T, cmap="viridis", shading="flat",
                             edgecolors="none", antialiased=False)
        bar = figure.colorbar(mesh, ax=ax, label=_t("tension [kN], peak per time bin"), pad=0.01)
        if bar.solids is not None:
            bar.solids.set_rasterized(False)
        ax.axhline(found.tail_position_m, color="white", linestyle="--", linewidth=0.7)
        ax.text(found.time[-1], found.tail_position_m, _t("tail sprocket") + " ", color="white", ha="right",
                va="bottom", fontsize=7)
        if found.jam is not None:
            ax.axhline(found.jam[1], color="#c62828", linestyle=":", linewidth=0.8)
            ax.plot([found.jam[0]], [found.jam[1]], marker="x", color="#c62828", markersize=7,
                    markeredgewidth=1.8, label=_t("jam caught"))
            ax.legend(loc="upper left", frameon=True, facecolor="white", framealpha=0.85)
        ax.set_ylabel(_t("place along the loop [m]"))
        ax.set_title(_t("Chain tension over time and place (0 = head sprocket, loaded run first)"))
        ax.grid(False)
        if tensioner:
            assert found.tail_extension_m is not None
            strip = figure.add_subplot(grid[1], sharex=ax)
            strip.plot(found.time, found.tail_extension_m * 1e3, color=DRIVE_COLOURS["tail"][0])
            strip.set_ylabel(_t("extension [mm]"))
            strip.set_title(_t("Tail tensioner: cylinder extension"), fontsize=7.5)
            strip.set_xlabel(_t("time [s]"))
        else:
            ax.set_xlabel(_t("time [s]"))
    return figure


def comparison_window(results: Mapping[str, SimulationResult]) -> float:
    """End [s] of the start-up all runs share: before any run's first event, at most 30 s."""
    ends = []
    for result in results.values():
        events = [t for t in result.meta.get("event_times_s", []) if t <= result.time[-1]]
        ends.append(min(events) if events else float(result.time[-1]))
    return min(min(ends), STARTUP_WINDOW_S)


def comparison_figure(results: Mapping[str, SimulationResult]) -> Figure:
    """Several finished runs side by side: chain speed [m/s] and head-entry tension F1 [kN]
    over the start-up they share (:func:`comparison_window`), and the maximum tension [kN]
    along the loop over each whole run."""
    end = comparison_window(results)
    with _style():
        figure = Figure(figsize=(TEXT_WIDTH_IN, COMPARISON_HEIGHT_IN), layout="constrained")
        speed, tension, envelope = figure.subplots(3, 1)
        for colour, (name, result) in zip(_cycle(len(results)), results.items(), strict=True):
            # Start-ups differ in the first seconds; a 140 s axis would squeeze them into a line.
            startup = result.between(0.0, end)
            _plot(speed, startup, startup["chain_speed"], color=colour, label=plain_label(name))
            _plot(tension, startup, startup.element("tension", 1), color=colour,
                  label=plain_label(name))
            highest, _ = tension_envelope(result)
            envelope.plot(np.arange(1, result.elements + 1), highest, color=colour, marker="o",
                          markersize=2.5, label=plain_label(name))
        speed.set_ylabel(_t("chain speed [m/s]"))
        speed.set_title(_t("Mean chain speed during start-up (first {end:g} s)", end=end))
        tension.set_ylabel("F1 [kN]")
        tension.set_title(_t("Tension entering the head sprocket F1 during start-up (first {end:g} s)",
                             end=end))
        for ax in (speed, tension):
            ax.set_xlabel(_t("time [s]"))
            ax.set_xlim(0.0, end)
        elements = {r.elements for r in results.values()}
        _loop_axis(envelope, max(elements))
        envelope.set_ylabel(_t("maximum tension [kN]"))
        envelope.set_title(_t("Maximum tension along the loop over the whole run"))
        for ax in (speed, tension, envelope):
            ax.legend(loc="best", ncols=2)
    return figure


def fatigue_figure(result: SimulationResult, project: Project | None = None) -> Figure:
    """Stage 3's fatigue figures: Miner's damage per hour of every volume along the loop (log
    axis) and the rainflow histogram (range over mean, kN) of the most damaged volume."""
    from afc_studio.evaluate.summary import summarize_with_spectrum

    summary, spectrum = summarize_with_spectrum(result)
    fatigue = summary.fatigue
    damage = np.asarray(fatigue.damage_per_hour_by_element, dtype=float)
    j = np.arange(1, damage.shape[0] + 1)
    critical = fatigue.life_critical_element
    with _style():
        figure = Figure(figsize=(TEXT_WIDTH_IN, 3.1), layout="constrained")
        left, right = figure.subplots(1, 2)
        # A volume without a damaging cycle has no place on a log axis: a gap, not −∞.
        left.plot(j, np.where(damage > 0, damage, np.nan), color="#1f4e9c", marker="o", markersize=2.5,
                  label=_t("each volume (rainflow)"))
        if fatigue.circulation_damage_per_hour > 0:
            left.axhline(fatigue.circulation_damage_per_hour, color="#d55e00", linestyle="--",
                         label=_t("circulation (all links)"))
        left.axvline(critical, color="#8b1a1a", linestyle=(0, (4, 3)), linewidth=0.8,
                     label=_t("critical volume {element}", element=critical))
        if np.any(damage > 0):
            log_axis(left)
        left.set_xlim(0.5, damage.shape[0] + 0.5)
        left.set_xlabel(_t("control volume (1 = head sprocket)"))
        left.set_ylabel(_t("damage per hour [1/h]"))
        left.set_title(_t("Damage per hour along the loop"))
        left.legend(loc="best")
        counts = np.asarray(spectrum.counts, dtype=float)
        m, r = spectrum.mean_edges_kN, spectrum.range_edges_kN
        image = right.pcolormesh(m, r, np.where(counts > 0, counts, np.nan), cmap="viridis")
        bar = figure.colorbar(image, ax=right, label=_t("cycles counted"))
        if bar.solids is not None:
            bar.solids.set_rasterized(False)  # vector, so the HTML report embeds no image file
        right.set_xlabel(_t("mean tension [kN]"))
        right.set_ylabel(_t("tension range [kN]"))
        right.set_title(_t("Rainflow histogram, volume {element}", element=critical))
    return figure


LABEL_MAX = 60  # characters of a name in a legend: a longer one would squeeze the axes away


def plain_label(name: str) -> str:
    """A user's name as a legend label: at most :data:`LABEL_MAX` characters, and not
    starting with "_" (matplotlib hides those labels)."""
    name = name if len(name) <= LABEL_MAX else name[: LABEL_MAX - 1] + "…"
    return f" {name}" if name.startswith("_") else name


def _cycle(count: int) -> list[str]:
    return [SERIES_COLOURS[k % len(SERIES_COLOURS)] for k in range(count)]


@contextmanager
def _style() -> Iterator[None]:
    import matplotlib

    register_matplotlib()  # the CJK fallback must be known before a text is laid out
    with matplotlib.rc_context(STYLE):
        yield


FigureMaker = Callable[[SimulationResult, "Project | None"], Figure]
RESULT_FIGURES: dict[str, tuple[str, FigureMaker]] = {
    "motors": ("Motor speed, torque and power", motor_figure),
    "couplers": ("Fluid coupler speeds", coupler_figure),
    "tensions": ("Tensions of the typical volumes", tension_figure),
    "envelope": ("Tension envelope along the loop", envelope_figure),
    "fatigue": ("Chain fatigue: damage along the loop and rainflow histogram", fatigue_figure),
    "surface": ("Tension surface over time and place", surface_figure),
}
IMAGE_FORMATS = (".png", ".svg")


def result_figure(result: SimulationResult, kind: str, project: Project | None = None) -> Figure:
    """One of the report's figures of a run by name (see :data:`RESULT_FIGURES`)."""
    if kind not in RESULT_FIGURES:
        raise ValueError(f"figure = {kind!r}: not one of {', '.join(RESULT_FIGURES)}")
    if len(result) == 0:
        raise ValueError(f"scenario {result.meta.get('scenario', '?')!r}: the run computed no samples")
    return RESULT_FIGURES[kind][1](result, project)


def save_figure_to(figure: Figure, target: str | os.PathLike[str] | IO[bytes], image_format: str,
                   dpi: int = 200) -> None:
    """Render ``figure`` into a file name or binary stream as "png" (``dpi`` dots per inch)
    or "svg" (vector, glyphs as outlines). A character DejaVu Sans lacks (an emoji in a
    name) is drawn as a box without a warning: the figure is still right."""
    with _style(), warnings.catch_warnings():
        warnings.filterwarnings("ignore", r"Glyph \d+ .* missing from font", UserWarning)
        figure.savefig(target, format=image_format, dpi=dpi)


def save_figure(figure: Figure, path: str | os.PathLike[str], dpi: int = 200) -> None:
    """Write ``figure`` to ``path`` as PNG (``dpi`` dots per inch) or SVG (vector), chosen by
    the extension; atomically."""
    from afc_studio.atomic import atomic_output
    from afc_studio.report.exports import ExportError

    suffix = Path(path).suffix.lower()
    if suffix not in IMAGE_FORMATS:
        raise ExportError(f"image file {os.fspath(path)!r}: unknown extension {suffix or '(none)'!r}; "
                          f"use {' or '.join(IMAGE_FORMATS)}")
    with atomic_output(path) as tmp:
        save_figure_to(figure, tmp, suffix[1:], dpi)
