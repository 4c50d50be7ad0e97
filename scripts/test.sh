#!/usr/bin/env bash
# Install the project with its test extras into .venv and run the whole suite.
# Fails on any failing test and on "no tests collected" (pytest exit code 5).
source "$(dirname "$0")/_venv.sh"
.venv/bin/python -m pip install --quiet -e '.[test]'
set +e
.venv/bin/python -m pytest -n 2 "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "no tests were collected: failing" >&2
  exit 1
fi
exit "$rc"
