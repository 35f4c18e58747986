"""The staged load cycle: the half-sine applied as force levels, each held until the ground is at rest.

A continuous cycle of N steps never lets the ground come to rest: the sand fabric between the
columns keeps relaxing for about half a second of model time after the load stops changing
(README, "Where the column ground settles under a held load"), so the answer depends on N. The
staged cycle takes that dependence out of the loading: the force goes to each level of the
half-sine in ``ramp_steps`` and stays there until the plate is at rest, as PFC users load with
``solve`` to an equilibrium ratio at each increment. What remains is the dependence on the
levels and on the rest tolerance, which the study measures (README, "The staged cycle").

The tolerance is absolute (``rest_settlement_mm`` per check window) or, with ``rest_fraction``
set, relative to each level's own settlement: an absolute tolerance lets a small level (many
levels per half-cycle, or the levels near the peak) stop while a larger share of its own
relaxation is still to come than a large level; the relative one holds every level equally
close to its own rest. (That is not what makes the first peak depend on the level count: the
load steps' size and speed do; README, "Eight levels or four".)

Pure Python (no YADE): the YADE script runs the levels, the tests check the schedule and the
criterion.
"""
import math


def cycle_levels(peak_force, levels_per_half_cycle):
    """The force levels (N) of one staged cycle, in order: rise to the peak, fall to zero.

    Level j of 2m is F_peak sin(pi j / 2m), j = 1 .. 2m, m = ``levels_per_half_cycle``: the
    half-sine of the continuous cycle sampled at equal phase steps, so the peak is level m and
    the last level is exactly zero (the cycle's residual state).
    """
    m = int(levels_per_half_cycle)
    if m < 1:
        raise ValueError("levels_per_half_cycle = %r: must be >= 1" % levels_per_half_cycle)
    levels = [peak_force * math.sin(math.pi * j / (2 * m)) for j in range(1, 2 * m + 1)]
    levels[m - 1] = peak_force
    levels[-1] = 0.0
    return levels


def peak_level_index(levels_per_half_cycle):
    """Index in :func:`cycle_levels` of the peak level (where history.csv reads the peak)."""
    return int(levels_per_half_cycle) - 1


def rest_tolerance_mm(level_settlement_mm, rest_settlement_mm, rest_fraction):
    """The plate movement (mm) allowed over one check window for a level to count as at rest.

    ``level_settlement_mm``: the plate's movement since the level began (its ramp included),
    either way. With ``rest_fraction`` = 0 the tolerance is the absolute ``rest_settlement_mm``;
    with ``rest_fraction`` > 0 it is ``rest_fraction`` times the level's own settlement so far,
    and ``rest_settlement_mm`` is its floor (a level that hardly moves the plate, such as the
    first step down from the peak, would otherwise wait for a movement below the noise).
    """
    return max(rest_settlement_mm, rest_fraction * abs(level_settlement_mm))


def at_rest(settlement_change_mm, unbalanced_force, tolerance_mm, max_unbalanced_force):
    """True when the plate moved at most ``tolerance_mm`` (:func:`rest_tolerance_mm`) over the last
    check window (either way: settling under a rising load, rebounding under a falling one) and
    YADE's unbalanced force ratio is at most ``max_unbalanced_force``."""
    return abs(settlement_change_mm) <= tolerance_mm and unbalanced_force <= max_unbalanced_force
