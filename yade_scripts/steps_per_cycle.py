"""The search of the model time per cycle on one built model: the shortest time its double confirms.

    yade -n -x -j1 yade_scripts/steps_per_cycle.py --case D --scale quick --from-built FILE --out DIR [--resume]

Candidates (``dem.step_calibration.candidates_s``, each twice the one before) run one cycle each
from the same built model; a time passes when its first-peak settlement and stress ratio are
within ``dem.step_calibration.tolerance`` of those at twice the time and its peak inertial number
is at most ``calibration.inertial_number`` (steps_search.search_steps_per_cycle). Writes
``DIR/steps_per_cycle.json`` (``cycle_model_time_s``, and its count at this case's time step);
an interrupted search resumes from its progress file (``--resume``).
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
    case_cli.main('steps_per_cycle', sys.argv[1:], __doc__.split("\n")[0])
