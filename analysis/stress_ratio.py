"""Stress concentration ratio n = sigma_column / sigma_soil at the column head, per cycle (Table 2)."""
import numpy as np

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
    """n of each cycle's unloading: (sigma_c,peak - sigma_c,unloaded) / (sigma_s,peak - sigma_s,unloaded).

    The head stresses' decrements from the load peak to the end of the cycle (zero load), per
    cycle (a numpy array). What a cycle gives back is its elastic part: in the unit cell this n
    is free of the plate's seating (the plain sand reads 0.98-1.00 there, its peak reading 0.97-1.22
    by the load), so its course over the cycles is the column's, not the plate's contacts'.
    """
    dc = history["pile_stress_kPa"].to_numpy(float) - history["pile_stress_unloaded_kPa"].to_numpy(float)
    ds = history["soil_stress_kPa"].to_numpy(float) - history["soil_stress_unloaded_kPa"].to_numpy(float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(ds > 0, dc / ds, np.nan)
