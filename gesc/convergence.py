"""How a DEM answer changes with a numerical setting: one definition for the step calibration
(yade_scripts/steps_search.py) and the loading comparison (validation/loading_comparison.py)."""


def accumulated_settlement(peaks, from_cycle):
    """Settlement accumulated from the peak of cycle ``from_cycle`` to the last peak (mm).

    ``peaks``: the peak settlement of cycles 1, 2, ... (mm). What the cycles add after the first
    loading: the quantity 1500 cycles are made of (README, "the step criterion").
    """
    if not 1 <= from_cycle < len(peaks):
        raise ValueError("from_cycle %d: must be at least 1 and less than the %d cycles run" % (from_cycle, len(peaks)))
    return peaks[-1] - peaks[from_cycle - 1]


def relative_change(value, reference):
    """(value - reference) / reference, or None where the reference is not positive."""
    return (value - reference) / reference if reference > 0 else None
