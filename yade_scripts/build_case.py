"""Build one case and save the equilibrated model before any load (paper §2.1).

    yade -n -x -j1 yade_scripts/build_case.py --case D --scale quick --out results/quick/dem/D/seed1 \
        [--config FILE] [--seed 1] [--packing FILE] [--calibration DIR] [--set KEY=VALUE ...]

The cached sand packing is loaded, the columns are put in (``columns.build``: the encased build,
sand cleared, bonded chain, aggregate grown in; or the material-swap reference column), the ground
is equilibrated under gravity, the rigid plate placed, its drift under zero load checked, and the
time step frozen. Writes ``built.yade.gz`` (the model) and ``built.json`` (its report). Every
other job on the case starts from that file (``--from-built``), so that they load the same model.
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
    case_cli.main('build', sys.argv[1:], __doc__.split("\n")[0])
