"""The loading run of one case: the half-sine cyclic plate load, cycle by cycle (paper §2.1).

    yade -n -x -j1 yade_scripts/load_case.py --case D --scale quick --from-built FILE --out DIR \
        [--steps-per-cycle N | --steps-file FILE] [--cycles N] [--resume] [--bare] [--set KEY=VALUE ...]
    yade-batch yade_scripts/cases.table yade_scripts/load_case.py      (one job per table row)

The paper's 1 Hz is not simulated in physical time: each cycle is applied quasi-statically in
``steps_per_cycle`` steps (the search's count, or the config's, as ``dem.steps_per_cycle_source``
says), continuous or staged (``dem.loading_protocol``), in C++
(``InterpolatingDirectedForceEngine``). Records at the load peak and at the end of each cycle
(``history.csv``, ``fine.csv``, ``encasement.csv``, ``stages.csv``), a checkpoint every
``dem.checkpoint_every_cycles`` (``--resume`` continues from it), ``run.json`` at the end.
Without ``--from-built`` the model is built first (``--packing``), as build_case.py builds it.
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
    case_cli.main('load', sys.argv[1:], __doc__.split("\n")[0])
