#!/usr/bin/env bash
# Install the project into .venv and plan the bundled example column (no external services).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
.venv/bin/python -m pip install --quiet -e .
.venv/bin/hollowprint plan planner/data/example_column.stl --out out/example_column "$@"
.venv/bin/hollowprint inspect out/example_column
