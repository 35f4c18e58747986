"""Diagnostic: the peak plate load held on a built model; does the ground stop settling?

    yade -n -x -j1 yade_scripts/creep_test.py --case D --scale quick --from-built FILE --hold-steps N --out DIR

The force rises to its peak in half a cycle's steps, then is held for N steps. ``creep.csv``
(``hold_steps, hold_time_s, plate_force_N, settlement_mm, unbalanced_force``) and
``creep_field.csv`` (each disc's displacement during the rise and during the hold);
``python -m validation.creep`` fits them.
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
    case_cli.main('creep_test', sys.argv[1:], __doc__.split("\n")[0])
