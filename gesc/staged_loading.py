"""The staged load cycle: the half-sine applied as force levels, each held until the ground is at rest.

A continuous cycle of N steps never lets the ground come to rest: the sand fabric between the
columns keeps relaxing for about half a second of model time after the load stops changing
(README, "Where the column ground settles under a held load"), so the answer depends on N. The
staged cycle takes that dependence out of the loading: the force goes to each level of the
half-sine in ``ramp_steps`` and stays there until the plate is at rest, as PFC users load with
``solve`` to an equilibrium ratio at each increment. What remains is the dependence on the
levels and on the rest tolerance, which the study measures (README, "The staged cycle").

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


def at_rest(settlement_change_mm, unbalanced_force, rest_settlement_mm, max_unbalanced_force):
    """True when the plate moved at most ``rest_settlement_mm`` over the last check window (either
    way: settling under a rising load, rebounding under a falling one) and YADE's unbalanced force
    ratio is at most ``max_unbalanced_force``."""
    return abs(settlement_change_mm) <= rest_settlement_mm and unbalanced_force <= max_unbalanced_force
