"""The steps-per-cycle search on one built model: the smallest count within 5 % of twice as many.

    yade -n -x -j1 yade_scripts/steps_per_cycle.py --case D --scale quick --from-built FILE --out DIR [--resume]

Candidates (``dem.steps_per_cycle_candidates``) are run from the same built model, each against
twice as many steps, over ``dem.step_calibration.cycles`` cycles; the count passes when the peak
settlement after them and the settlement accumulated from ``accumulation_from_cycle`` agree within
5 %. Writes ``DIR/steps_per_cycle.json``; an interrupted search resumes from its progress file (``--resume``).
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
