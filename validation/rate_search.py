"""The search of the model time per cycle, as a Markdown table (docs/validation/rate.md, "Step count and rate").

    python -m validation.rate_search results/quick/steps_per_cycle.json

One row per candidate T that ran: its count at the searched case's time step, the first-peak
settlement and stress ratio n, what the cycle left behind, the plate's peak inertial number, the
changes against 2T and each criterion's margin (its limit over the value: gesc/rate_choice.py),
and whether T passes; then the T the criterion chooses. A search made under another criterion
(its file holds no margins) is judged again, from its measured candidates, by the config's.
"""
import copy
import json
import sys

from gesc.config import load_config
from gesc.rate_choice import choose, criterion_text


def _pct(change):
    return "" if change is None else "%+.1f %%" % (100 * change)


def _margin(m, min_margin):
    if m is None:
        return ""
    text = "%.2g" % m if m < 100 else "> 100"
    return text if m >= min_margin else "**%s**" % text


def criterion_of(found, config_step_calibration=None):
    """(tolerance, inertial number limit, min margin) of a search: its own where its file holds them,
    else the config's (``dem.step_calibration`` of config.yaml by default)."""
    sc = config_step_calibration or load_config()["dem"]["step_calibration"]
    if "min_margin" in found:
        return found["tolerance"], found["inertial_number_limit"], found["min_margin"]
    return sc["tolerance"], sc["inertial_number_limit"], sc["min_margin"]


def judged(found, config_step_calibration=None):
    """The search with every candidate judged by its criterion (:func:`criterion_of`): a copy with
    ``margins`` and ``passes`` per candidate, ``chosen_by_criterion_s`` (None: no candidate passes)
    and ``criterion``."""
    out = copy.deepcopy(found)
    tol, limit, min_margin = criterion_of(found, config_step_calibration)
    out["chosen_by_criterion_s"] = choose(out["results"], tol, limit, min_margin)
    out["criterion"] = criterion_text(tol, limit, min_margin)
    out["min_margin"] = min_margin
    return out


def search_table(found, config_step_calibration=None):
    """The Markdown lines of one steps_per_cycle.json (a dict). A margin below the minimum is bold."""
    j = judged(found, config_step_calibration)
    mm = j["min_margin"]
    lines = ["| T, s per cycle | steps (%s) | first peak, mm | n | left after the cycle, mm | I (peak) |"
             " peak against 2T | margin | n against 2T | margin | I's margin | left against 2T | passes |" % found["case"],
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(j["results"], key=float):
        r = j["results"][key]
        ch = r.get("change_against_double") or {}
        m = r.get("margins") or {}
        passes = r.get("passes") if "margins" in r else None
        lines.append("| %s | %d | %.4f | %.3f | %.4f | %.3g | %s | %s | %s | %s | %s | %s | %s |" % (
            "**%s**" % key if float(key) == found["cycle_model_time_s"] else key, r["steps"], r["peak_mm"],
            r["stress_ratio"], r["residual_mm"], r["inertial_number"], _pct(ch.get("peak")), _margin(m.get("peak"), mm),
            _pct(ch.get("stress_ratio")), _margin(m.get("stress_ratio"), mm), _margin(m.get("inertial_number"), mm),
            _pct(ch.get("residual")), "" if passes is None else ("yes" if passes else "no")))
    lines.append("")
    chosen = j["chosen_by_criterion_s"]
    lines.append("The criterion: %s. It chooses %s. The search's file: T = %g s per cycle (%d steps for %s at dt %.3g s),"
                 " converged: %s." % (
                     j["criterion"], "T = %g s" % chosen if chosen is not None else "none of the candidates",
                     found["cycle_model_time_s"], found["steps_per_cycle"], found["case"], found["dt_s"],
                     found["converged"]))
    return lines


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[0]) as fh:
        print("\n".join(search_table(json.load(fh))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
