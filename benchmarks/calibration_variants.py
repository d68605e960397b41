"""Best fits of the example's calibration under earlier model laws (docs/validation.md).

    python benchmarks/calibration_variants.py

Each variant reruns the calibration ``paper-5.1`` with one part of the model put back as it
was before issue 11, to show which published figures conflict under which law:

- viscous gearbox: the whole rated loss (1 − η)·T_N as damping at rated speed, (38);
- friction on the sprockets: friction and gravity on all volumes by chain length (the
  sprocket volumes too), instead of on the pan line;
- and the lay-angle profile of the case (one wave of ±5°) against a flat face and two waves.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager

import numpy as np

from afc_studio import paths
from afc_studio.calibrate import calibrate
from afc_studio.engine import assembly, components
from afc_studio.project import Project, load_project


@contextmanager
def viscous_gearbox() -> Iterator[None]:
    original = components.GearboxModel.from_catalog

    def viscous(gearbox, motor):  # type: ignore[no-untyped-def]
        model = original(gearbox, motor)
        rated = motor.synchronous_speed * (1.0 - motor.rated_slip)
        damping = (1.0 - gearbox.efficiency) * motor.rated_torque / rated
        return components.GearboxModel(model.ratio, model.inertia, 0.0, damping, model.loss_band)

    components.GearboxModel.from_catalog = viscous  # type: ignore[method-assign]
    try:
        yield
    finally:
        components.GearboxModel.from_catalog = original  # type: ignore[method-assign]


@contextmanager
def friction_on_sprockets() -> Iterator[None]:
    original = assembly.pan_share
    assembly.pan_share = lambda n, loop, centres: np.ones(n)
    try:
        yield
    finally:
        assembly.pan_share = original


def lay(amplitude: float, waves: float) -> Callable[[Project], Project]:
    def change(project: Project) -> Project:
        copy = project.model_copy(deep=True)
        copy.conveyor.lay_angle_amplitude_deg, copy.conveyor.lay_angle_waves = amplitude, waves
        return copy

    return change


VARIANTS = [
    ("before issue 11: viscous gearbox, friction on the sprockets",
     [viscous_gearbox, friction_on_sprockets], None),
    ("torque-proportional gearbox loss, friction on the sprockets", [friction_on_sprockets], None),
    ("viscous gearbox, friction on the pan line", [viscous_gearbox], None),
    ("the model now (both changes)", [], None),
    ("the model now, flat face", [], lay(0.0, 1.0)),
    ("the model now, two waves of ±5°", [], lay(5.0, 2.0)),
]


def main() -> None:
    example = load_project(paths.example_project())
    cal = example.calibrations[0]
    print("| model | " + " | ".join(p.path.split(".")[-1] for p in cal.parameters)
          + " | " + " | ".join(t.name for t in cal.targets) + " |")
    print("|---" * (1 + len(cal.parameters) + len(cal.targets)) + "|")
    for name, patches, change in VARIANTS:
        project = change(example) if change else example
        with ExitStack() as stack:
            for patch in patches:
                stack.enter_context(patch())
            fit = calibrate(project, cal)
        values = " | ".join(f"{p.value:.4g}{' (bound)' if p.on_bound else ''}" for p in fit.result.parameters)
        targets = " | ".join(f"{t.model:.4g}{' ✗' if abs(t.normalized) > 1 else ''}"
                             for t in fit.result.targets)
        print(f"| {name} | {values} | {targets} |")


if __name__ == "__main__":
    main()
