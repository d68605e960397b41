"""Tail tensioners: the hydraulic tensioner kind (issue 16).

Only adds the ``tensioners`` table; no other table is altered, so every user row stays as it
was. Its rows arrive with the next reseed (the seed fingerprint covers the new file).

Revision ID: 0006
Revises: 0005
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None

FLOATS = ("frame_mass_kg", "cylinder_area_cm2", "stroke_m", "stop_stiffness_MN_m",
          "friction_static_kN", "friction_sliding_kN", "gas_volume_l", "polytropic_exponent",
          "relief_pressure_bar", "oil_bulk_modulus_MPa", "dead_volume_l", "max_speed_mm_s")


def upgrade() -> None:
    op.create_table(
        "tensioners",
        sa.Column("id", sa.Integer(), nullable=False),
        sa.Column("name", sa.String(80), nullable=False),
        sa.Column("provenance", sa.Text(), nullable=False),
        sa.Column("source", sa.String(8), nullable=False),
        *(sa.Column(name, sa.Float(), nullable=False) for name in FLOATS),
        sa.PrimaryKeyConstraint("id", name="pk_tensioners"),
        sa.UniqueConstraint("name", name="uq_tensioners_name"),
    )


def downgrade() -> None:
    op.drop_table("tensioners")
