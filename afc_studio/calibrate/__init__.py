"""Fitting a project's unknown parameters to published or measured figures (no Qt).

- :func:`calibrate` fits a calibration of a project and returns a :class:`Fit` (the result
  record and the fitted project); progress per iteration through a callback, cancellable.
- :func:`calibrate_file` is the command line's work: load, fit, write the calibrated
  project (notes updated) and a JSON report.
- The calibrations themselves are data: :mod:`afc_studio.project.calibration`.
"""

from afc_studio.calibrate.command import calibrate_file, progress_line
from afc_studio.calibrate.fit import Fit, Iteration, calibrate
from afc_studio.calibrate.parameters import CalibrationInputError, apply_values

__all__ = [
    "CalibrationInputError",
    "Fit",
    "Iteration",
    "apply_values",
    "calibrate",
    "calibrate_file",
    "progress_line",
]
