#!/usr/bin/env bash
# Install the project with its test extras into .venv and run the whole suite.
# Fails on any failing test and on "no tests collected" (pytest exit code 5).
source "$(dirname "$0")/_venv.sh"
.venv/bin/python -m pip install --quiet -e '.[test]'
# the web UI tests drive Debian's chromium through playwright (no browser download): from the
# Debian registry when missing
missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then SUDO=(); else SUDO=(sudo -n); fi
  echo "installing ${missing[*]} (apt-get)" >&2
  { "${SUDO[@]}" apt-get update -qq && DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq \
      --no-install-recommends "${missing[@]}"; } >/dev/null \
    || echo "could not install ${missing[*]}: the tests that need them skip (or fail under CI=true)" >&2
fi
set +e
# three xdist workers on two cores: with two, the cores were idle ~18 % of the run (tests waiting
# on servers, agents and the fake controller); bench/RESULTS.md: 13 min 53 s with -n 2, 12 min 31 s
# with -n 3 on the same clone and host
.venv/bin/python -m pytest -n 3 --dist loadgroup "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "no tests were collected: failing" >&2
  exit 1
fi
exit "$rc"
