"""In-application help: Help ▸ Model reference (the equations) and Help ▸ Getting started.

Both are HTML pages in a QTextBrowser. Their prose and headings go through Qt's translation
(context "Help"); the equations are language-neutral and stay as written.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QCheckBox, QDialog, QDialogButtonBox, QTextBrowser, QVBoxLayout, QWidget

_STYLE = """<style>
body { font-size: 10.5pt; }
h2 { margin-bottom: 2px; }
h3 { margin-top: 14px; margin-bottom: 4px; color: #0d47a1; }
td { padding: 2px 10px 2px 0; vertical-align: top; }
.eq { font-family: 'DejaVu Serif', 'Times New Roman', serif; }
.no { color: #555555; white-space: nowrap; }
</style>"""


def _tr(text: str) -> str:
    return QCoreApplication.translate("Help", text)


def _equations(rows: tuple[tuple[str, str, str], ...]) -> str:
    """A table of (paper's number, equation, meaning) rows; meanings are translated."""
    body = "".join(
        f'<tr><td class="no">{number}</td><td class="eq">{equation}</td><td>{_tr(meaning)}</td></tr>'
        for number, equation, meaning in rows
    )
    return f"<table>{body}</table>"


STAGE1_EQUATIONS = (
    (
        "(1)",
        "Q = 3600·A·V·ρ·ψ = 3.6·m<sub>b</sub>·V",
        "capacity in t/h, from the chute or from the bulk mass",
    ),
    (
        "(2)",
        "C<sub>0</sub> = μ<sub>0</sub>(m<sub>L</sub>+m<sub>b</sub>)g cos β + "
        "(m<sub>L</sub>+m<sub>b</sub>)g sin β",
        "loaded-run resistance per metre, N/m",
    ),
    (
        "(3)",
        "C<sub>u</sub> = μ<sub>x</sub>m<sub>L</sub>g cos β − m<sub>L</sub>g sin β",
        "return-run resistance per metre, N/m (β > 0 climbs toward the head)",
    ),
    ("(4)", "α = (4/L)·arcsin√(a·sin(α′/2)/(2l))", "bend angle per metre of the snaked pan line, rad/m"),
    ("", "dT/ds = C + μαT", "in a bend the tension itself adds friction"),
    (
        "(5),(6)",
        "F<sub>u</sub> = a<sub>u</sub>(E − 1); F<sub>0</sub> = (F<sub>u</sub> + a<sub>0</sub>)(E − 1)",
        "one drive at the head; E = exp(μαL), a<sub>0</sub> = C<sub>0</sub>/(μα), "
        "a<sub>u</sub> = C<sub>u</sub>/(μα)",
    ),
    (
        "(7),(8)",
        "F<sub>u</sub> = a<sub>u</sub>(E − 1); F<sub>0</sub> = (E − "
        "1)(K·a<sub>u</sub>(E − 1) + (K + 1)a<sub>0</sub>)/(E + K)",
        "two drives, K > C<sub>0</sub>/C<sub>u</sub>: zero tension leaving the head",
    ),
    (
        "(9),(10)",
        "F<sub>0</sub> = a<sub>0</sub>(E − 1); F<sub>u</sub> = (E − 1)(a<sub>0</sub>(E "
        "− 1) + (K + 1)a<sub>u</sub>)/(1 + K·E)",
        "two drives, K &lt; C<sub>0</sub>/C<sub>u</sub>: zero tension leaving the tail",
    ),
    (
        "(13)",
        "P = (F<sub>0</sub> + F<sub>u</sub>)·V/η",
        "power demand, shared by the power ratio K = P<sub>head</sub>/P<sub>tail</sub>",
    ),
)
STAGE2_EQUATIONS = (
    (
        "(18)",
        "T = 2T<sub>m</sub>/(s<sub>m</sub>/s + s/s<sub>m</sub>)",
        "motor torque (Kloss) for s ≤ s<sub>m</sub>",
    ),
    (
        "(21)",
        "s<sub>m</sub> = s<sub>N</sub>(λ<sub>m</sub> + √(λ<sub>m</sub>² − 1))",
        "breakdown slip from the catalog",
    ),
    (
        "(22)–(26)",
        "T<sub>m1</sub> = ⅔·h·T<sub>m</sub>, s<sub>m1</sub> = ⅔·h²·s<sub>m</sub>",
        "start-up (skin effect): the critical point moves linearly toward s = 1; h from λ<sub>st</sub>",
    ),
    ("(27)", "J<sub>M</sub> dω/dt = T<sub>M</sub> − T<sub>load</sub>", "motion of the motor shaft"),
    (
        "(14)–(17)",
        "T = p·L<sub>m</sub>(i<sub>sq</sub>i<sub>rd</sub> − i<sub>sd</sub>i<sub>rq</sub>)",
        "dq motor model: stator and rotor fluxes on two axes, sinusoidal supply",
    ),
    (
        "(28)–(32)",
        "T<sub>F</sub> = λ(i)·ρ<sub>F</sub>·D⁵·ω<sub>in</sub>², i = ω<sub>out</sub>/ω<sub>in</sub>",
        "fluid coupler; the filling schedule scales λ",
    ),
    (
        "(33)",
        "J<sub>eq</sub> = J<sub>G1</sub> + Σ J<sub>Gk</sub>/(N<sub>12</sub>…N<sub>(k−1)k</sub>)²",
        "gearbox inertia referred to the input shaft",
    ),
    (
        "(38)",
        "T<sub>loss</sub> = 0.8(1 − η<sub>G</sub>)|T<sub>Gin</sub>| + 0.2(1 − η<sub>G</sub>)"
        "T<sub>N</sub>·ω/ω<sub>N</sub>",
        "gearbox loss, load-dependent plus no-load (in place of the paper's viscous damping)",
    ),
    (
        "(35)",
        "J<sub>eq</sub> dω<sub>G1</sub>/dt = T<sub>Gin</sub> − T<sub>loss</sub> − "
        "T<sub>Gload</sub>/N<sub>eq</sub>",
        "gearbox motion",
    ),
    (
        "(39)–(42)",
        "F<sub>j</sub> = k<sub>j</sub>δ<sub>j</sub> + c<sub>j</sub>(v<sub>j</sub> − "
        "v<sub>j+1</sub>) ≥ 0, k<sub>j</sub> = EA/ℓ",
        "chain spring–damper j between volumes j and j+1; a chain carries no compression",
    ),
    (
        "(40)",
        "|v| &lt; Δv: friction = clamp(F<sub>ext</sub>, ±μ<sub>s</sub>N); else "
        "sgn(v)μ<sub>c</sub>N + f<sub>v</sub>v",
        "Karnopp stick-slip friction per run",
    ),
    (
        "(43)–(50)",
        "M Ẍ + C Ẋ + K X = F",
        "the chain loop in matrix form (cyclic, rebuilt as springs go slack)",
    ),
)
ASSUMPTIONS = (
    "Volume 1 is the head sprocket and n/2+1 the tail sprocket; the loaded run is 2…n/2.",
    "F<sub>1</sub> enters the head sprocket (the highest tension), F<sub>n</sub> leaves it, "
    "F<sub>n/2+1</sub> enters the tail, F<sub>n/2</sub> leaves it.",
    "Everything inside one control volume (chain, scrapers, bulk) moves with one velocity.",
    "The coupler torque uses the impeller (motor-side) speed, so a stalled turbine still transmits torque.",
    "The gearbox output drives the sprocket rigidly; the motor model's "
    "pole-number factor is a units artefact.",
    "Pretension sets the initial stretch of every spring; the mean tension of a taut loop equals it.",
    "Steady figures are means over the 10 s before the first event (jam, trip), else over the last 10 s.",
)
UNITS = (
    ("r/min", "shaft speeds"),
    ("kN·m", "torques"),
    ("kW", "power"),
    ("kN", "chain tensions and forces"),
    ("m/s", "chain velocity"),
    ("t/h", "capacity"),
    ("°", "angles of the face and the pans"),
)


def _heading(text: str, level: int = 3) -> str:
    return f"<h{level}>{_tr(text)}</h{level}>"


def _paragraph(text: str) -> str:
    return f"<p>{_tr(text)}</p>"


def model_reference_html() -> str:
    """Help ▸ Model reference: equations of the design and of the dynamic model, units and
    assumptions, after Nie et al. (2015); headings and explanations in the current language."""
    assumptions = "".join(f"<li>{_tr(text)}</li>" for text in ASSUMPTIONS)
    units = "".join(f'<tr><td class="eq">{unit}</td><td>{_tr(what)}</td></tr>' for unit, what in UNITS)
    return "".join(
        (
            _STYLE,
            _heading("AFC Studio model reference", 2),
            _paragraph(
                "After Nie, He, Yuan, Zhang &amp; Li, <i>Novel approach to and implementation of design "
                "and analysis of armored face conveyor power train</i>, Sci China Tech Sci "
                "58(12):2153–2168, 2015. Equation numbers are the paper’s."
            ),
            _paragraph(
                "The full statement of the model, its assumptions and where it departs from the "
                "paper is docs/model.md in AFC Studio’s source."
            ),
            _heading("Stage 1 — preliminary design (steady state)"),
            _equations(STAGE1_EQUATIONS),
            _paragraph(
                "Components are drawn from the catalog with the power margin on the demand and the "
                "chain safety factor on the maximum static tension (entering the head, plus pretension)."
            ),
            _heading("Stage 2 — dynamic simulation"),
            _equations(STAGE2_EQUATIONS),
            _heading("Stage 3 — result evaluation"),
            _paragraph(
                "Checks: chain speed and capacity, motor utilisation and head/tail load share, maximum "
                "tension with its safety factor against the breaking force, minimum tension (≤ 0 is "
                "slack chain), time to steady state, chain fatigue life (rainflow counting, Miner’s rule)."
            ),
            _heading("Assumptions"),
            f"<ul>{assumptions}</ul>",
            _heading("Units"),
            f"<table>{units}</table>",
        )
    )


def getting_started_html() -> str:
    """The three stages in a few lines, for the first start."""
    return "".join(
        (
            _STYLE,
            _heading("Getting started with AFC Studio", 2),
            _paragraph(
                "AFC Studio designs the power train of an armored face conveyor in three stages. "
                "The SGZ1000/2000 example project is open: try the stages on it, then start your own "
                "with File ▸ New."
            ),
            _heading("1  Preliminary design"),
            _paragraph(
                "Enter the conveyor, the material and the design objectives on the left. The design "
                "table on the right (capacity, resistances, tensions, power) is recomputed as you type. "
                "Pick motors, fluid couplers, gearboxes, sprockets and the chain from the catalog, then "
                "press “Use these components in the project”."
            ),
            _heading("2  Dynamic simulation"),
            _paragraph(
                "Check the component parameters and choose a scenario (start-up with pretension, "
                "chain jam, motor trip…). Press Run (F5): speeds, torques and chain tensions are "
                "plotted while the simulation runs; Cancel (Esc) keeps what was computed."
            ),
            _heading("3  Result evaluation"),
            _paragraph(
                "Each run is checked against the objectives: chain speed, capacity, motor load share, "
                "maximum tension and safety factor, slack chain, fatigue life. Compare runs, keep the "
                "comparison in the project, and export the report from File ▸ Export."
            ),
            _paragraph(
                "The navigator on the left shows whether each stage is done or out of date after an "
                "edit. Help ▸ Model reference lists the equations and assumptions."
            ),
        )
    )


class GettingStartedDialog(QDialog):
    """Help ▸ Getting started; also shown at the first start until "Don't show again"."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("gettingStarted")
        self.setWindowTitle(self.tr("Getting started"))
        self.browser = QTextBrowser()
        self.browser.setHtml(getting_started_html())
        self.dont_show_again = QCheckBox(self.tr("Don't show this at start again"))
        self.dont_show_again.setObjectName("dontShowAgain")
        # Checked by default: the panel greets a new user once; unticking keeps it coming.
        self.dont_show_again.setChecked(True)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.browser, 1)
        layout.addWidget(self.dont_show_again)
        layout.addWidget(buttons)
        self.resize(660, 470)


class ModelReferenceDialog(QDialog):
    """Help ▸ Model reference as a readable, scrollable page."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("modelReference")
        self.setWindowTitle(self.tr("Model reference"))
        self.browser = QTextBrowser()
        self.browser.setHtml(model_reference_html())
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.browser, 1)
        layout.addWidget(buttons)
        self.resize(900, 720)
