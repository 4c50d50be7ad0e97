#!/usr/bin/env bash
# A virtualenv with compas_slicer for bench/bench_scaling.py --compas-python.
#
# `pip install compas_slicer` fails on Python 3.11: 0.7.0 (the newest on PyPI) pins
# pyclipper<1.3, which has no cp311 wheel and does not compile (longintrepr.h is gone), and
# numpy<=1.23.2. So the package goes in without its pins and its dependencies at the newest
# versions that still import (pyclipper 1.4, numpy 1.26, compas 1.x); libigl is not needed by
# the planar slicer.
set -euo pipefail
VENV=${1:-/tmp/compasvenv}
python3.11 -m venv "$VENV"
"$VENV/bin/pip" install -q --no-deps compas_slicer==0.7.0
"$VENV/bin/pip" install -q "compas>=1.16,<2" "networkx<3.2" "numpy<2" "pyclipper>=1.3,<1.5" "rdp==0.8" \
    "progressbar2<4.4" attrs
"$VENV/bin/python" -c "from compas_slicer.slicers import PlanarSlicer; import compas_slicer; print('compas_slicer', compas_slicer.__version__, 'in', '$VENV')"
