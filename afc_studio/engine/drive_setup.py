"""The converter's and the CST's settings as the kernel's control rows, in SI
(columns K_* of :mod:`afc_studio.engine.modern_drives`)."""

from __future__ import annotations

import math

import numpy as np

from afc_studio.engine import modern_drives as md
from afc_studio.project.model import Drive


def control_row(drive: Drive, names: tuple[str, ...], synchronous_speed: float,
                rated_torque: float, ratio: float, radius: float) -> np.ndarray:
    """Drive ``drive``'s control row; ``names`` are the project's drive names (a follower's
    master is its index), the motor's synchronous speed rad/s and rated torque N·m, the
    gearbox ratio and the sprocket's pitch radius m."""
    row = np.zeros(md.CONTROL_PARAMS)
    row[md.K_KIND] = md.DRIVE_KINDS[drive.drive_type]
    master = drive.follows
    row[md.K_MASTER] = -1 if master is None else names.index(master)
    row[md.K_RATED_TORQUE] = rated_torque
    if drive.drive_type == "vfd":
        vfd = drive.vfd_settings
        rated_speed = drive.motor.rated_speed_rpm * math.pi / 30.0
        row[md.K_MODE] = md.MODE_DROOP if vfd.follower_mode == "droop" else md.MODE_TORQUE
        row[md.K_SHARE] = vfd.torque_share
        row[md.K_LIMIT] = vfd.torque_limit_pct / 100.0 * rated_torque
        row[md.K_SPEED_SET] = vfd.speed_setpoint_pct / 100.0 * rated_speed
        row[md.K_RAMP] = vfd.ramp_time_s
        row[md.K_S_CURVE] = float(vfd.s_curve)
        row[md.K_LAG] = vfd.current_time_constant_ms / 1e3
        row[md.K_GAIN] = vfd.speed_gain_pu * rated_torque / rated_speed
        row[md.K_INTEGRAL_TIME] = vfd.speed_integral_time_s
        row[md.K_DROOP] = vfd.droop_pct / 100.0
    elif drive.drive_type == "cst":
        cst = drive.cst_settings
        row[md.K_MODE] = md.MODE_SPEED if cst.control == "speed" else md.MODE_RAMP
        row[md.K_SHARE] = cst.torque_share
        row[md.K_LAG] = cst.pressure_time_constant_s
        row[md.K_GAIN] = cst.speed_gain_pu
        row[md.K_INTEGRAL_TIME] = cst.integral_time_s
        row[md.K_CAPACITY] = cst.capacity_Nm / ratio  # referred to the motor shaft
        row[md.K_RAMP] = cst.ramp_time_s
        row[md.K_ENGAGE] = cst.engage_delay_s
        row[md.K_RATED_CHAIN_SPEED] = drive.motor.rated_speed_rpm * math.pi / 30.0 * radius / ratio
        row[md.K_BAND] = md.CLUTCH_BAND * synchronous_speed
    return row
