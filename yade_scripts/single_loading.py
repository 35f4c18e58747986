"""Diagnostic: one slow loading of a built model to the peak load and back, no cycles.

    yade -n -x -j1 yade_scripts/single_loading.py --case D --scale quick --from-built FILE --ramp-steps N \
        --out DIR [--rest-steps M]

The force rises linearly to ``load.peak_load_N`` in N steps, falls back to zero in as many and
stays at zero for M (default N/5). ``single_loading.csv``: settlement, head stresses, n, the
encasement's share and the inertial number at rest before the ramp and at every tenth of the
load; ``single_loading.json``: the summary (peak, recovered on unloading, at a tenth of the load,
n of the load alone); ``at_peak/``: the state of
the model at the peak (as build_state.py writes it).
"""
import os
import sys

# `from yade import *` (in the modules) rebinds __name__: whether this file runs as the script is read first
AS_SCRIPT = __name__ == "__main__"
REPO = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0])))
for p in (REPO, os.path.join(REPO, "yade_scripts")):
    if p not in sys.path:
        sys.path.insert(0, p)

import case_cli  # noqa: E402

if AS_SCRIPT:
    case_cli.main('single_loading', sys.argv[1:], __doc__.split("\n")[0])
