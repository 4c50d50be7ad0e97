#!/usr/bin/env bash
# Install the project into .venv and plan the bundled example column through the embedded
# service (SQLite, local artefact folder, filesystem broker, embedded worker: no external
# server). Prints the progress and where the artefacts are, then summarises the plan.
source "$(dirname "$0")/_venv.sh"
.venv/bin/python -m pip install --quiet -e '.[all]'
.venv/bin/python scripts/example_service.py planner/data/example_column.stl --out out/example_column "$@"
.venv/bin/hollowprint inspect out/example_column
