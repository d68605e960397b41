"""Drive layouts and the range from single small drives to 3 × 1600 kW.

- ``reference_conveyors``: ``drive_count`` becomes ``head_drives`` and ``tail_drives`` (1 → 1+0,
  2 → 1+1, 3 → 2+1, 4 → 2+2: the tail takes the smaller half) and the conveyor names its
  power train (``motor``, ``coupler``, ``gearbox``, ``sprocket``; empty in rows from before).
- ``chains`` and ``sprockets``: ``arrangement`` (single-centre, twin, double-centre); a row from
  before is single-centre with one strand and twin with two, the only two-strand kind stored.
- ``motors``: a two-speed motor's low-speed winding (``low_speed_pole_pairs``,
  ``low_speed_rpm``, ``low_speed_power_kW``), empty for every row from before.

Every row is kept. Batch mode rebuilds each SQLite table with its rows.

Revision ID: 0004
Revises: 0003
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0004"
down_revision = "0003"
branch_labels = None
depends_on = None

COMPONENTS = ("motor", "coupler", "gearbox", "sprocket")
# An old row's strand count and the arrangement it had then.
ARRANGEMENT = "CASE strands WHEN 1 THEN 'single-centre' WHEN 2 THEN 'twin' END"


def upgrade() -> None:
    with op.batch_alter_table("reference_conveyors") as batch:
        batch.add_column(sa.Column("head_drives", sa.Integer(), nullable=True))
        batch.add_column(sa.Column("tail_drives", sa.Integer(), nullable=True))
        for name in COMPONENTS:
            batch.add_column(sa.Column(name, sa.String(80), nullable=True))
    op.execute("UPDATE reference_conveyors SET tail_drives = drive_count / 2, "
               "head_drives = drive_count - drive_count / 2, "
               + ", ".join(f"{name} = ''" for name in COMPONENTS))
    with op.batch_alter_table("reference_conveyors") as batch:
        batch.drop_column("drive_count")
        for name in ("head_drives", "tail_drives"):
            batch.alter_column(name, existing_type=sa.Integer(), nullable=False)
        for name in COMPONENTS:
            batch.alter_column(name, existing_type=sa.String(80), nullable=False)
    for table in ("chains", "sprockets"):
        with op.batch_alter_table(table) as batch:
            batch.add_column(sa.Column("arrangement", sa.String(16), nullable=True))
        op.execute(f"UPDATE {table} SET arrangement = {ARRANGEMENT}")
    with op.batch_alter_table("motors") as batch:
        batch.add_column(sa.Column("low_speed_pole_pairs", sa.Integer(), nullable=True))
        batch.add_column(sa.Column("low_speed_rpm", sa.Float(), nullable=True))
        batch.add_column(sa.Column("low_speed_power_kW", sa.Float(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("motors") as batch:
        for name in ("low_speed_pole_pairs", "low_speed_rpm", "low_speed_power_kW"):
            batch.drop_column(name)
    for table in ("chains", "sprockets"):
        with op.batch_alter_table(table) as batch:
            batch.drop_column("arrangement")
    with op.batch_alter_table("reference_conveyors") as batch:
        batch.add_column(sa.Column("drive_count", sa.Integer(), nullable=True))
    op.execute("UPDATE reference_conveyors SET drive_count = head_drives + tail_drives")
    with op.batch_alter_table("reference_conveyors") as batch:
        batch.alter_column("drive_count", existing_type=sa.Integer(), nullable=False)
        for name in ("head_drives", "tail_drives", *COMPONENTS):
            batch.drop_column(name)
