"""The search of the model time per cycle, as a Markdown table (docs/validation/rate.md, "Step count and rate").

    python -m analysis.rate_search results/quick/steps_per_cycle.json

One row per candidate T that ran: its count at the searched case's time step, the first-peak
settlement and stress ratio n, their change against 2T, the peak inertial number of the loading,
what the cycle left behind and whether T passes; then the T chosen.
"""
import json
import sys


def _pct(change):
    return "" if change is None else "%+.1f %%" % (100 * change)


def search_table(found):
    """The Markdown lines of one steps_per_cycle.json (a dict)."""
    lines = ["| T, s per cycle | steps (%s) | first peak, mm | n | left after the cycle, mm | I (peak) |"
             " peak against 2T | n against 2T | passes |" % found["case"],
             "|---|---|---|---|---|---|---|---|---|"]
    for key in sorted(found["results"], key=float):
        r = found["results"][key]
        ch = r.get("change_against_double") or {}
        passes = r.get("passes")
        lines.append("| %s | %d | %.4f | %.3f | %.4f | %.3g | %s | %s | %s |" % (
            "**%s**" % key if float(key) == found["cycle_model_time_s"] else key, r["steps"], r["peak_mm"],
            r["stress_ratio"], r["residual_mm"], r["inertial_number"], _pct(ch.get("peak")),
            _pct(ch.get("stress_ratio")), "" if passes is None else ("yes" if passes else "no")))
    lines.append("")
    lines.append("Chosen: T = %g s per cycle (%d steps for %s at dt %.3g s); converged: %s; I limit %.2g." % (
        found["cycle_model_time_s"], found["steps_per_cycle"], found["case"], found["dt_s"], found["converged"],
        found["inertial_number_limit"]))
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
