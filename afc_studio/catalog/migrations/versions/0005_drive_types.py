"""Drive types: frequency converters and CST gearboxes.

Only adds the ``converters`` and ``cst_gearboxes`` tables; no other table is altered, so every
user row stays as it was. Their rows arrive with the next reseed (the seed fingerprint covers
the new files).

Revision ID: 0005
Revises: 0004
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def _keyed(table: str, *columns: sa.Column) -> None:
    op.create_table(
        table,
        sa.Column("id", sa.Integer(), nullable=False),
        sa.Column("name", sa.String(80), nullable=False),
        sa.Column("provenance", sa.Text(), nullable=False),
        sa.Column("source", sa.String(8), nullable=False),
        *columns,
        sa.PrimaryKeyConstraint("id", name=f"pk_{table}"),
        sa.UniqueConstraint("name", name=f"uq_{table}_name"),
    )


def _float(*names: str) -> list[sa.Column]:
    return [sa.Column(name, sa.Float(), nullable=False) for name in names]


def upgrade() -> None:
    _keyed("converters", *_float("rated_power_kW", "line_voltage_V", "rated_current_A",
                                 "torque_limit_pct", "current_time_constant_ms", "efficiency"))
    _keyed("cst_gearboxes",
           sa.Column("stage_ratios", sa.JSON(), nullable=False),
           sa.Column("shaft_inertias_kgm2", sa.JSON(), nullable=False),
           *_float("efficiency", "rated_output_torque_kNm", "friction_coefficient"),
           sa.Column("friction_faces", sa.Integer(), nullable=False),
           *_float("mean_radius_m", "face_area_m2", "max_pressure_bar"))


def downgrade() -> None:
    op.drop_table("cst_gearboxes")
    op.drop_table("converters")
