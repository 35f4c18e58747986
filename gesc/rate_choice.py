"""The choice of the model time per load cycle: one candidate time T judged against twice it.

The search (yade_scripts/steps_search.py) runs one cycle of each candidate T from the same built
model. A candidate is judged on what the study reports and on how quasi-static its loading was:

- the first-peak settlement w: |w(T) - w(2T)| / w(2T) at most ``tolerance`` (the settlement of
  Tables 2 and 3 and Fig 7);
- the first-peak stress ratio n: |n(T) - n(2T)| / n(2T) at most ``tolerance`` (Table 2's n);
- the plate's peak inertial number I(T) of the loading half at most ``inertial_number_limit``:
  dense granular flows are quasi-static below I of about 1e-3 (GDR MiDi 2004, "On dense granular
  flows", Eur. Phys. J. E 14; da Cruz et al. 2005, Phys. Rev. E 72, 021309), the bound used here.

Each criterion's *margin* is its limit over the candidate's value (above 1 it passes, and by how
much). A candidate is taken only where every margin is at least ``min_margin``, so that a value
within a hair of its limit does not decide the study's cost. The settlement the cycle leaves
behind is recorded with its change against 2T, not judged: it approaches its slow-loading limit
far more slowly than the response carried by the contacts (docs/validation/rate.md), and the
rate band (the cases again at 2T) measures it over the cycles.
"""
from gesc.convergence import relative_change

CRITERIA = ("peak", "stress_ratio", "inertial_number")
CRITERION_NAMES = {"peak": "first peak against 2T", "stress_ratio": "n against 2T",
                   "inertial_number": "the plate's peak inertial number"}
# the margin of a value of zero (it passes by any factor)
UNBOUNDED_MARGIN = 1e9


def time_key(T):
    """The key of a candidate model time (s) in the search's results."""
    return "%.6g" % T


def margin(value, limit):
    """``limit`` over the size of ``value`` (at least 1: it passes); None where there is no value."""
    if value is None:
        return None
    return limit / abs(value) if value != 0 else UNBOUNDED_MARGIN


def judge(candidate, double, tolerance, inertial_number_limit, min_margin):
    """A candidate's result (``peak_mm``, ``stress_ratio``, ``residual_mm``, ``inertial_number``)
    against the one at twice its time: {change_against_double, margins, passes}.

    change_against_double: the relative changes (T against 2T) of the first peak, of n and of the
    settlement left after the cycle (recorded, not judged); margins: each criterion's
    (:data:`CRITERIA`); passes: every margin at least ``min_margin``.
    """
    change = {"peak": relative_change(candidate["peak_mm"], double["peak_mm"]),
              "stress_ratio": relative_change(candidate["stress_ratio"], double["stress_ratio"]),
              "residual": relative_change(candidate["residual_mm"], double["residual_mm"])}
    margins = {"peak": margin(change["peak"], tolerance),
               "stress_ratio": margin(change["stress_ratio"], tolerance),
               "inertial_number": margin(candidate["inertial_number"], inertial_number_limit)}
    passes = all(m is not None and m >= min_margin for m in margins.values())
    return {"change_against_double": change, "margins": margins, "passes": passes}


def choose(results, tolerance, inertial_number_limit, min_margin):
    """Judge every candidate that has its double in ``results`` ({time key: result}), in place, and
    return the shortest time that passes (s), or None."""
    chosen = None
    for key in sorted(results, key=float):
        double = time_key(2 * float(key))
        if double not in results:
            continue
        results[key].update(judge(results[key], results[double], tolerance, inertial_number_limit, min_margin))
        if chosen is None and results[key]["passes"]:
            chosen = float(key)
    return chosen


def criterion_text(tolerance, inertial_number_limit, min_margin):
    """The criterion in one sentence (the search's result file and its table)."""
    return ("the first-peak settlement and the first-peak n within %g %% of twice the model time per cycle, and the"
            " plate's peak inertial number at most %g (the quasi-static bound), each by a margin of at least %g"
            % (100 * tolerance, inertial_number_limit, min_margin))
