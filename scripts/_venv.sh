# Sourced by example.sh and test.sh: cd to the checkout and make sure .venv exists with a
# current pip. Python 3.11 is preferred; $PYTHON overrides.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
[ -x .venv/bin/python ] || "$PY" -m venv .venv
.venv/bin/python -m pip install --quiet --upgrade pip
