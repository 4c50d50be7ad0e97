#!/usr/bin/env bash
# Install the project into .venv and plan the bundled example column (no external services).
source "$(dirname "$0")/_venv.sh"
.venv/bin/python -m pip install --quiet -e .
.venv/bin/hollowprint plan planner/data/example_column.stl --out out/example_column "$@"
.venv/bin/hollowprint inspect out/example_column
