"""Settlement of the plate against cycles (Fig 7), the final value and the reduction against case A."""
import numpy as np

from gesc.biaxial import inertial_number
from gesc.convergence import accumulated_settlement


def final_settlement(history):
    """Plate settlement at the peak of the last cycle (mm): the settlement under the load."""
    return float(history["settlement_peak_mm"].iloc[-1])


def first_peak_settlement(history):
    """Settlement at the first load peak (mm): the static response to the peak load."""
    return float(history["settlement_peak_mm"].iloc[0])


def accumulated_over_cycles(history):
    """Settlement the cycles add after the first load peak (mm): gesc.convergence's accumulation
    from cycle 1 to the last; NaN for a run of one cycle."""
    peaks = [float(w) for w in history["settlement_peak_mm"]]
    return accumulated_settlement(peaks, 1) if len(peaks) > 1 else float("nan")


def reduction_vs_control(w_case, w_control):
    """Settlement reduction against the pure-sand control, in % (positive = less settlement)."""
    return 100.0 * (w_control - w_case) / w_control


def power_law_fit(history, first_cycle=2):
    """Fit w(N) = w1 * N^b to the peak settlements from ``first_cycle`` on (least squares in log).

    A power law in N is the usual form of permanent settlement under many load cycles.
    Returns (w1 in mm, b, covariance of (ln w1, b)).
    """
    h = history[history["cycle"] >= first_cycle]
    w = h["settlement_peak_mm"].to_numpy(float)
    n = h["cycle"].to_numpy(float)
    ok = w > 0
    if ok.sum() < 3:
        raise ValueError("need at least 3 cycles with positive settlement to fit a power law")
    X = np.column_stack([np.ones(ok.sum()), np.log(n[ok])])
    coef, res, _, _ = np.linalg.lstsq(X, np.log(w[ok]), rcond=None)
    dof = max(1, ok.sum() - 2)
    resid = np.log(w[ok]) - X @ coef
    cov = np.linalg.inv(X.T @ X) * float(resid @ resid) / dof
    return float(np.exp(coef[0])), float(coef[1]), cov


def logarithmic_fit(history, first_cycle=2):
    """Fit w(N) = a + c ln N to the peak settlements from ``first_cycle`` on (least squares).

    The other common form of accumulated settlement under cycles (its increments fall as 1/N);
    shown beside the power law so that the choice of law is tested too (make
    validate-extrapolation). Returns (a mm, c mm).
    """
    h = history[history["cycle"] >= first_cycle]
    n = h["cycle"].to_numpy(float)
    w = h["settlement_peak_mm"].to_numpy(float)
    if len(n) < 3:
        raise ValueError("need at least 3 cycles to fit the logarithmic law")
    X = np.column_stack([np.ones(len(n)), np.log(n)])
    (a, c), *_ = np.linalg.lstsq(X, w, rcond=None)
    return float(a), float(c)


def extrapolate(w1, b, cov, cycles):
    """Settlement (mm) at ``cycles`` from the power law and its 1-sigma range (mm)."""
    g = np.array([1.0, np.log(cycles)])
    ln_w = np.log(w1) + b * np.log(cycles)
    sd = float(np.sqrt(g @ cov @ g))
    return float(np.exp(ln_w)), float(np.exp(ln_w - sd)), float(np.exp(ln_w + sd))


def loading_inertial_number(amplitude_m, half_period_s, depth_m, grain_diameter_m, grain_density, pressure):
    """Inertial number (gesc.biaxial.inertial_number) of the ground under the plate in one load hump.

    Not an equation of the paper: it compares the cyclic loading with the rate below which the
    calibrated sand is rate-independent. The strain rate is estimated as
    eps_dot = amplitude / (depth * half_period): the plate's settlement amplitude in a cycle
    spread over a depth of influence (the plate width) during the rising half of the hump.
    SI units; p is the plate pressure.
    """
    if half_period_s <= 0 or depth_m <= 0 or pressure <= 0:
        raise ValueError("half period, depth and pressure must be positive")
    rate = abs(amplitude_m) / (depth_m * half_period_s)
    return inertial_number(rate, grain_diameter_m, grain_density, pressure)
