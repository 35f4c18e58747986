"""Stress concentration ratio n = sigma_column / sigma_soil at the column head, per cycle (Table 2)."""
import numpy as np

from gesc.stress_ratio import increment_stress_ratio

PLATEAU_FRACTION = 0.2


def _plateau(series, fraction):
    """The finite values of the last ``fraction`` of the cycles (at least one), and that count."""
    values = series.to_numpy(dtype=float)
    k = max(1, int(round(fraction * len(values))))
    tail = values[-k:]
    return tail[np.isfinite(tail)], k


def limit_stress_ratio(history, fraction=PLATEAU_FRACTION):
    """The limit value the paper describes (n rises quickly, then tends to a limit).

    Taken as the mean of n over the last ``fraction`` of the cycles (at least one cycle), with
    the standard deviation over those cycles as its scatter. Returns (n, sd, cycles used).
    """
    tail, k = _plateau(history["stress_ratio"], fraction)
    if tail.size == 0:
        return float("nan"), float("nan"), k
    return float(np.mean(tail)), float(np.std(tail, ddof=1)) if tail.size > 1 else 0.0, k


def encasement_load_share(history, fraction=PLATEAU_FRACTION):
    """Fraction of the columns' vertical load carried by contacts of the encasement discs.

    The same cycles as ``limit_stress_ratio``: the mean of ``encasement_load_share`` over the last
    ``fraction`` of the cycles. A geotextile carries hoop tension, not vertical compression; in
    the 2D model the bonded chain is also a strut, and this is how much it carries that way.
    """
    tail, _ = _plateau(history["encasement_load_share"], fraction)
    return float(np.mean(tail)) if tail.size else float("nan")


def unloading_stress_ratio(history):
    """n of each cycle's unloading, (sigma_c,peak - sigma_c,unloaded) / (sigma_s,peak - sigma_s,unloaded):
    the head stresses' decrements from the load peak to the end of the cycle (zero load), per cycle
    (a numpy array). What a cycle gives back is its elastic part, which the plate's seating does not
    enter (docs/validation.md, n over the cycles)."""
    return increment_stress_ratio(history["pile_stress_kPa"], history["soil_stress_kPa"],
                                  history["pile_stress_unloaded_kPa"], history["soil_stress_unloaded_kPa"])
