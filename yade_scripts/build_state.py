"""Diagnostic: the state of a built model as two tables, discs and contacts.

    yade -n -x -j1 yade_scripts/build_state.py --case D --scale quick --from-built FILE --out DIR

Writes ``state_discs.csv``, ``state_contacts.csv`` and ``state.json`` (yade_scripts/state_dump.py);
``python -m analysis.ground_state DIR`` turns them into the table of the ground by region
(in-place area fraction, coordination, stresses, K, the mass of every disc checked).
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
    case_cli.main('build_state', sys.argv[1:], __doc__.split("\n")[0])
