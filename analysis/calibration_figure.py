"""The biaxial calibration of one material as a figure: stress-strain, volumetric strain, envelope.

    python -m analysis.calibration_figure --calibration results/quick/materials/sand.json \
        --tests results/quick/materials/sand_tests.csv --out results/quick/figures/calibration_sand.png

(a) deviator q against axial strain per confining stress, the secant E50 drawn at the reference
confinement; (b) volumetric strain against axial strain (contraction positive); (c) Mohr circles at
the peak of each test with the fitted Mohr-Coulomb envelope. The measured and target values are
written on the figure.
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402


def calibration_figure(cal, tests, path):
    macro, goal = cal["macro"], cal["targets"]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.4))
    ax_q, ax_v, ax_m = axes
    per = {round(t["confining_set_kPa"], 6): t for t in macro["per_test"]}
    for sigma, df in tests.groupby("confining_kPa"):
        eps = 100 * df["axial_strain"].to_numpy()
        line, = ax_q.plot(eps, df["deviator_kPa"], label="sigma3 = %g kPa" % sigma)
        ax_v.plot(eps, 100 * df["volumetric_strain"].to_numpy(), color=line.get_color())
        t = per.get(round(float(sigma), 6))
        if t is not None and abs(sigma - macro["reference_confining_kPa"]) < 1e-9:
            # the secant E50 at the reference confinement, in an inset of the first strains
            e50 = t["strain_at_half_peak"]
            q0 = float(df["deviator_kPa"].iloc[0])
            E_kpa = 1000 * t["youngs_modulus_MPa"]
            inset = ax_q.inset_axes([0.55, 0.12, 0.42, 0.4])
            sel = df["axial_strain"].to_numpy() <= 1.5 * t["strain_at_peak"]
            inset.plot(eps[sel], df["deviator_kPa"].to_numpy()[sel], color=line.get_color())
            xs = np.array([0.0, 2 * e50])
            inset.plot(100 * xs, q0 + E_kpa * xs, "k--", lw=1)
            inset.plot([100 * e50], [q0 + E_kpa * e50], "ko", ms=3)
            inset.set_title("E50 = %.2f MPa at %g kPa" % (t["youngs_modulus_MPa"], sigma), fontsize=7)
            inset.tick_params(labelsize=6)
    ax_q.set_xlabel("axial strain (%)")
    ax_q.set_ylabel("deviator stress q = sigma1 - sigma3 (kPa)")
    ax_q.legend(fontsize=8)
    ax_v.set_xlabel("axial strain (%)")
    ax_v.set_ylabel("volumetric strain (%, contraction +)")
    ax_v.axhline(0, color="0.7", lw=0.8)
    ax_v.set_title("psi = %.1f deg at %g kPa" % (macro["dilatancy_angle_deg"], macro["reference_confining_kPa"]),
                   fontsize=9)
    smax = 0.0
    for t in macro["per_test"]:
        s1, s3 = t["peak_axial_stress_kPa"], t["peak_lateral_stress_kPa"]
        c, r = 0.5 * (s1 + s3), 0.5 * (s1 - s3)
        a = np.linspace(0, math.pi, 100)
        ax_m.plot(c + r * np.cos(a), r * np.sin(a), color="0.4", lw=1)
        smax = max(smax, s1)
    phi, coh = math.radians(macro["friction_angle_deg"]), macro["cohesion_kPa"]
    x = np.linspace(0, 1.1 * smax, 50)
    ax_m.plot(x, coh + x * math.tan(phi), "r-", label="envelope: phi = %.1f deg, c = %.2f kPa"
              % (macro["friction_angle_deg"], coh))
    if "friction_angle_deg" in goal:
        ax_m.plot(x, x * math.tan(math.radians(goal["friction_angle_deg"])), "r:",
                  label="target phi = %g deg" % goal["friction_angle_deg"])
    ax_m.set_xlim(0, 1.1 * smax)
    ax_m.set_ylim(0, 0.6 * smax)
    ax_m.set_aspect("equal")
    ax_m.set_xlabel("normal stress (kPa)")
    ax_m.set_ylabel("shear stress (kPa)")
    ax_m.legend(fontsize=8, loc="upper left")
    lines = ["%s = %.3g (target %.3g, %+.1f %%)" % (k, macro[k], v, 100 * cal["relative_errors"][k])
             for k, v in goal.items()]
    fig.suptitle("Biaxial calibration of the %s (%s scale, %s): %s" % (
        cal["material"], cal["scale"], "within tolerance" if cal["converged"] else "NOT within tolerance",
        "; ".join(lines)), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.calibration_figure")
    ap.add_argument("--calibration", required=True)
    ap.add_argument("--tests", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    with open(a.calibration) as fh:
        cal = json.load(fh)
    calibration_figure(cal, pd.read_csv(a.tests), a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
