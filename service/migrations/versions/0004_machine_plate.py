"""machines.plate_job_id: the job whose part may still be on the machine's plate

Revision ID: 0004
Revises: 0003
Create Date: 2026-12-15 09:45:00
"""
import sqlalchemy as sa
from alembic import op

revision = '0004'
down_revision = '0003'
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table('machines', schema=None) as batch_op:
        batch_op.add_column(sa.Column('plate_job_id', sa.String(length=32), nullable=True))


def downgrade() -> None:
    with op.batch_alter_table('machines', schema=None) as batch_op:
        batch_op.drop_column('plate_job_id')
