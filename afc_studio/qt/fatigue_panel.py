"""Stage 3's fatigue figures: damage per hour along the loop and the critical volume's rainflow
histogram, with the life in hours and where it is decided.

Nothing is counted here: the worker's EvaluatedRun holds the summary's fatigue figures and the
critical volume's spectrum (rainflow over every volume takes seconds on a long run).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QRectF, Qt
from PySide6.QtWidgets import QGroupBox, QHBoxLayout, QLabel, QVBoxLayout, QWidget

from afc_studio.qt.plots import add_curve, adopted_menus, make_plot

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun

# Empty bins white, any counted bin at least light blue (one bin often holds most cycles, and
# a linear map would leave the rare large ranges, which do the damage, all but white).
COUNT_COLOURS = pg.ColorMap(
    [0.0, 0.001, 0.3, 1.0], ["#ffffff", "#b3dcf5", "#3a8fd0", "#0b3c7d"]
)


class FatiguePanel(QGroupBox):
    """Life, critical element, damage per hour per volume (log axis) and the rainflow
    histogram (range over mean, kN; colour = cycles counted) of the critical volume."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Chain fatigue (rainflow counting, Miner's rule)"), parent)
        self.setObjectName("fatiguePanel")
        self.life_label = QLabel(self.tr("No run evaluated yet."))
        self.life_label.setObjectName("fatigueLife")
        self.life_label.setWordWrap(True)

        self.damage_plot = make_plot(
            self.tr("Damage per hour along the loop"),
            self.tr("Damage per hour"),
            "1/h",
            self.tr("Control volume (1 = head sprocket)"),
            "",
            legend_columns=1,
            # Damage spans decades between the drives and the free runs: only a log axis shows both.
            log_y=True,
        )
        self.damage_curve = add_curve(self.damage_plot, self.tr("each volume (rainflow)"), 0)
        self.damage_curve.setSymbol("o")
        self.damage_curve.setSymbolSize(4)
        self.circulation_curve = add_curve(
            self.damage_plot, self.tr("circulation (all links)"), 1, dashed=True
        )
        self.critical_line = pg.InfiniteLine(
            angle=90,
            pen=pg.mkPen("#c62828", width=1.2, style=Qt.PenStyle.DashLine),
            label="",
            labelOpts={"position": 0.12, "color": "#c62828", "anchors": [(0, 0.5), (0, 0.5)]},
        )
        self.damage_plot.addItem(self.critical_line)

        self.histogram_plot = make_plot(
            self.tr("Rainflow histogram of the critical volume"),
            self.tr("Tension range"),
            "kN",
            self.tr("Mean tension"),
            "kN",
        )
        self.histogram = pg.ImageItem(axisOrder="col-major")
        self.histogram_plot.addItem(self.histogram)
        with adopted_menus(self.histogram_plot):  # a colour bar is a plot item, with its menus
            self.colour_bar = pg.ColorBarItem(
                values=(0.0, 1.0),
                width=14,
                colorMap=COUNT_COLOURS,
                label=self.tr("cycles counted"),
                interactive=False,
                colorMapMenu=False,
            )
        self.colour_bar.setImageItem(self.histogram, insert_in=self.histogram_plot.getPlotItem())

        plots = QHBoxLayout()
        plots.addWidget(self.damage_plot, 1)
        plots.addWidget(self.histogram_plot, 1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.life_label)
        layout.addLayout(plots, 1)

    @property
    def plots(self) -> list[pg.PlotWidget]:
        return [self.damage_plot, self.histogram_plot]

    def show_result(self, run: EvaluatedRun | None, objective_h: float) -> None:
        """Show the fatigue figures of ``run`` (None: clear), the life against ``objective_h``."""
        if run is None or run.summary is None or run.spectrum is None:
            self._clear(
                self.tr("No run evaluated yet.")
                if run is None
                else self.tr("This run has no fatigue figures: {0}").format(
                    run.error or self.tr("it computed no samples")
                )
            )
            return
        fatigue, spectrum = run.summary.fatigue, run.spectrum
        damage = np.asarray(fatigue.damage_per_hour_by_element, dtype=float)
        volumes = np.arange(1, damage.shape[0] + 1)
        # A volume with no damaging cycle has no place on a log axis: a gap, not −∞.
        self.damage_curve.setData(volumes, np.where(damage > 0, damage, np.nan), connect="finite")
        circulation = fatigue.circulation_damage_per_hour
        if circulation > 0:
            self.circulation_curve.setData([1, damage.shape[0]], [circulation, circulation])
        else:
            self.circulation_curve.setData([], [])
        critical = fatigue.life_critical_element
        self.critical_line.setPos(critical)
        self.critical_line.label.setFormat(self.tr("critical volume {0}").format(critical))
        self.critical_line.show()

        counts = np.asarray(spectrum.counts, dtype=float)
        self.histogram.setImage(counts.T, autoLevels=False)  # x = mean, y = range
        m_edges, r_edges = spectrum.mean_edges_kN, spectrum.range_edges_kN
        self.histogram.setRect(
            QRectF(m_edges[0], r_edges[0], m_edges[-1] - m_edges[0], r_edges[-1] - r_edges[0])
        )
        self.colour_bar.setLevels((0.0, max(float(counts.max()), 1.0)))
        self.histogram_plot.getPlotItem().setTitle(
            self.tr("Rainflow histogram, volume {0}").format(critical), size="10pt"
        )

        life = fatigue.life_hours_min
        life_text = self.tr("unlimited") if math.isinf(life) else f"{life:,.0f} h"
        check = next((c for c in run.checks if c.name == "Chain fatigue life"), None)
        if check is not None and not check.applicable:
            # A transient (a jam) repeats no duty: its damage is shown, no life is judged.
            self.life_label.setText(self.tr(
                "The fatigue life does not apply to this run: a jam is a transient, not a duty that "
                "repeats. Damage at control volume {0} of {1}; {2:,.0f} cycles counted there.").format(
                critical, damage.shape[0], counts.sum()))
            self.life_label.setStyleSheet("color: #444444;")
            return
        verdict = self.tr("meets") if life >= objective_h else self.tr("is below")
        self.life_label.setText(
            self.tr(
                "Life of the worst loaded link: {0} of this duty, at control volume {1} of {2}; "
                "{3} the objective of {4:g} h. {5:,.0f} cycles counted there."
            ).format(life_text, critical, damage.shape[0], verdict, objective_h, counts.sum())
        )
        self.life_label.setStyleSheet("color: #1b5e20;" if life >= objective_h else "color: #c62828;")

    def _clear(self, text: str) -> None:
        self.life_label.setText(text)
        self.life_label.setStyleSheet("")
        self.damage_curve.setData([], [])
        self.circulation_curve.setData([], [])
        self.critical_line.hide()
        self.histogram.clear()
