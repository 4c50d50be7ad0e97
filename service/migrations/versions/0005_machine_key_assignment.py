"""api_keys.machine_id, api_keys.pools: the machine id and pools an operator assigned a machine key

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-18 12:00:00
"""
import sqlalchemy as sa
from alembic import op

revision = '0005'
down_revision = '0004'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('api_keys', schema=None) as batch_op:
        batch_op.add_column(sa.Column('machine_id', sa.String(length=64), nullable=True))
        batch_op.add_column(sa.Column('pools', sa.JSON(), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table('api_keys', schema=None) as batch_op:
        batch_op.drop_column('pools')
        batch_op.drop_column('machine_id')
