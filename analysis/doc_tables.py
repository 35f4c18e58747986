"""The user pages' tables, made from the committed summaries under docs/data/ (one source).

    python -m analysis.doc_tables            rewrite every table block of README.md and docs/*.md
    python -m analysis.doc_tables --check    exit 1 (and show the difference) where a block is stale

A page holds a table between ``<!-- data:NAME -->`` and ``<!-- /data:NAME -->``; :data:`TABLES`
says which function makes table NAME from which data. ``make docs`` runs this; the test suite
runs the check, so that a page never disagrees with its data.
"""
import argparse
import difflib
import glob
import json
import os
import re
import sys

from analysis.formatting import significant

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BLOCK = re.compile(r"(<!-- data:(?P<name>[\w.-]+) -->\n)(?P<body>.*?)(<!-- /data:(?P=name) -->)", re.S)


def screen_records(scale):
    """The committed rows of the screen at ``scale`` (docs/data/regime_screen/<scale>/)."""
    rows = []
    for path in sorted(glob.glob(os.path.join(REPO, "docs", "data", "regime_screen", scale, "*", "*.json"))):
        with open(path) as fh:
            rows.append(json.load(fh))
    return rows


def provenance_line(rows):
    """'Made by commit(s) ..., on date(s) ..., machine ...' of a set of records."""
    if not rows:
        return "No records yet.\n"
    commits = sorted({r.get("commit", "?") for r in rows})
    dates = sorted({r.get("date", "?") for r in rows})
    machines = sorted({r.get("machine", "?") for r in rows})
    return "%d runs; commit %s; %s; %s.\n" % (len(rows), ", ".join(commits), " to ".join([dates[0], dates[-1]])
                                              if len(dates) > 1 else dates[0], "; ".join(machines))


def regime_screen_table(scale="quick", part="single"):
    """The screen's table (analysis.regime_screen.screen_table) from its committed records: ``part``
    single (the slow loading) or cycles."""
    from analysis.regime_screen import CYCLE_COLUMNS, SINGLE_COLUMNS, screen_table
    from gesc.config import load_config
    from gesc.screen import load_screen
    cfg = load_config(None, scale)
    control = next(n for n, c in cfg["cases"].items() if c["column_radius_mm"] is None)
    screen = load_screen(os.path.join(REPO, "configs", "regime_screen.yaml"), cfg["cases"])
    rows = screen_records(scale)
    _, md = screen_table(screen, rows, control, SINGLE_COLUMNS if part == "single" else CYCLE_COLUMNS)
    return md + "\n" + provenance_line(rows)


def study_table(variant, scale):
    """The headline table of a study (case, geometry, the DEM's settlement after the last cycle and
    against the control, n, the theory, the paper's values) from docs/data/study/<variant>/<scale>/."""
    import pandas as pd
    folder = os.path.join(REPO, "docs", "data", "study", variant, scale)
    t2 = pd.read_csv(os.path.join(folder, "table2.csv")).set_index("case")
    t3 = pd.read_csv(os.path.join(folder, "table3.csv")).set_index("case")
    from analysis.deposit_course import model_time_text
    with open(os.path.join(folder, "provenance.json")) as fh:
        meta = json.load(fh)
    lines = ["| case | r, mm | l, mm | w DEM, mm | less than A, % | w at 2T, mm | n DEM | n over A's reading |"
             " w theory, mm | w theory as printed, mm | paper: w DEM, mm | paper: n |", "|" + "---|" * 12]
    for case, r in t3.iterrows():
        n = t2.loc[case] if case in t2.index else {}
        lines.append("| %s |" % " | ".join([
            case, significant(r.get("r_mm")), significant(r.get("l_mm")), significant(r.get("w_dem_mm"), 4),
            significant(r.get("reduction_vs_A_pct")), significant(r.get("w_dem_2T_mm"), 4), significant(n.get("n_dem")),
            significant(n.get("n_dem_over_control")), significant(r.get("w_theory_mm"), 4),
            significant(r.get("w_theory_as_printed_mm"), 4), significant(r.get("w_dem_paper_mm")),
            significant(n.get("n_paper"))]))
    return "\n".join(lines) + "\n\n`%s`, %d cycles at %s s of model time per cycle, seed%s %s; commit %s; %s; %s.\n" % (
        meta["command"], meta["cycles"], model_time_text(meta.get("cycle_model_time_s")),
        "s" if len(meta["seeds"]) > 1 else "", ", ".join(map(str, meta["seeds"])),
        meta["commit"], meta["date"], meta["machine"])


def trends_table(folder):
    """A published study's check of the paper's trends (its trends.csv, analysis.trends)."""
    import pandas as pd
    from analysis.trends import markdown
    trends = pd.read_csv(os.path.join(folder, "trends.csv"))
    trends["holds"] = trends["holds"].astype(str).str.lower() == "true"
    return markdown(trends.to_dict("records"))


def theory_table(folder):
    """A published study's theory against its DEM (table3.csv): the consistent reading by the numerical
    route and by the closed form, and the reading as printed, each with its m from the control."""
    import pandas as pd
    t3 = pd.read_csv(os.path.join(folder, "table3.csv"))
    cols = t3[t3["r_mm"].notna()]
    first = cols.iloc[0]
    lines = ["| case | w DEM, mm | consistent, numerical (m %s): mm, error | consistent, closed form (m %s) |"
             " as printed, closed form (m %s) |" % (significant(first["m"]), significant(first["m_closed"]),
                                                     significant(first["m_as_printed"])), "|---|---|---|---|---|"]
    for _, r in cols.iterrows():
        lines.append("| %s | %s | %s, %+.1f %% | %s, %+.1f %% | %s, %+.1f %% |" % (
            r["case"], significant(r["w_dem_mm"], 4), significant(r["w_theory_mm"], 4), r["err_pct"],
            significant(r["w_theory_closed_mm"], 4), r["err_closed_pct"],
            significant(r["w_theory_as_printed_mm"], 4), r["err_as_printed_pct"]))
    return "\n".join(lines) + "\n"


def screen_materials_table(scale="quick"):
    """The screen's sand calibrations, iteration by iteration (analysis.regime_screen.publish_materials):
    how each sample was made, its state at the lowest confinement, the micro-parameters tried and
    the E_s, nu_s and phi_s they gave."""
    lines = ["| sand | samples | iteration | kn, N/m | ks/kn | friction, ° | E_s, MPa | ν_s | φ_s, ° |"
             " area fraction | coordination | within the targets' tolerance |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for path in sorted(glob.glob(os.path.join(REPO, "docs", "data", "regime_screen_materials", scale, "*.json"))):
        with open(path) as fh:
            m = json.load(fh)
        rows.append(m)
        name = os.path.basename(path)[:-5]
        sample = m.get("sample") or {}
        prep = "%s, grown to %s" % (sample.get("preparation", "frictionless"), significant(sample.get("grown_to_area_fraction")))
        for k, it in enumerate(m["iterations"], 1):
            micro, macro = it.get("micro") or {}, it.get("macro") or {}
            low = min(it["consolidated"], key=float) if it.get("consolidated") else None
            state = it["consolidated"][low] if low else {}
            lines.append("| %s | %s | %d%s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, prep, k, " (chosen)" if k == m.get("chosen_iteration") else "",
                significant(micro.get("kn_N_per_m")), significant(micro.get("ks_ratio")), significant(micro.get("friction_deg")),
                significant(macro.get("youngs_modulus_MPa")), significant(macro.get("poisson_ratio")),
                significant(macro.get("friction_angle_deg")), significant(state.get("area_fraction")), significant(state.get("coordination")),
                "yes" if it.get("within_tolerance") else "no"))
    return "\n".join(lines) + "\n\n" + provenance_line(rows)


def step_search_table(folder):
    """A published study's search of the model time per cycle (validation.rate_search), and the time
    its runs were loaded at."""
    from analysis.deposit_course import model_time_text
    from validation.rate_search import search_table
    with open(os.path.join(folder, "step_search.json")) as fh:
        record = json.load(fh)
    with open(os.path.join(folder, "provenance.json")) as fh:
        prov = json.load(fh)
    return "\n".join(search_table(record["search"])) + "\n\nThe search was made on %s; the study's runs %s: T = %s s per cycle.\n" % (
        record["date"], "took their time from it" if record["used_by_the_runs"] else "did not take their time from it",
        model_time_text(prov.get("cycle_model_time_s")))



def deposit_course_tables(folder):
    """A published study's regime checks, its cases over the deposits and the settlement each cycle
    adds (analysis.deposit_course)."""
    import pandas as pd
    from analysis import deposit_course as dc
    scale = os.path.basename(os.path.normpath(folder))
    deposits = sorted(set(pd.read_csv(os.path.join(folder, "ground.csv"))["deposit"].astype(str)))
    # the screen's test of the calibrated sand on samples made as this ground is, where it has one
    path = os.path.join(REPO, "docs", "data", "regime_screen_materials", scale, "in_place_%s.json" % deposits[0])
    in_place = None
    if os.path.exists(path):
        with open(path) as fh:
            in_place = json.load(fh)
    return ("The samples and the ground:\n\n" + dc.states_table(folder, in_place) + "\nChecks:\n\n" + dc.checks_table(folder) + "\nThe cases:\n\n" + dc.case_table(folder)
            + "\nThe settlement each cycle adds at its peak (the first: the first peak), mm, mean over the deposits:\n\n"
            + dc.increment_table(folder) + "\n" + dc.provenance_note(folder))


def _readme_status(scale):
    from analysis.readme_status import readme_status
    return readme_status(scale)


def _bench_threads():
    from validation.bench_threads import record_table
    return record_table()


TABLES = {
    # YADE's speed-up at 1 and 2 threads (validation.bench_threads, docs/data/bench/threads.json)
    "bench_threads": _bench_threads,
    # the README's status sentences, each number from a record (analysis/readme_status.py)
    "readme_status_quick": lambda: _readme_status("quick"),
    "regime_screen_materials_quick": lambda: screen_materials_table("quick"),
    "regime_screen_quick": lambda: regime_screen_table("quick"),
    "regime_screen_cycles_quick": lambda: regime_screen_table("quick", "cycles"),
}
# a study's table for every summary under docs/data/study/<variant>/<scale>/ (analysis.publish_study)
for _folder in sorted(glob.glob(os.path.join(REPO, "docs", "data", "study", "*", "*"))):
    _variant, _scale = _folder.split(os.sep)[-2:]
    TABLES["study_%s_%s" % (_variant, _scale)] = (lambda v=_variant, s=_scale: study_table(v, s))
    # its course over the deposits and the regime's checks (analysis.deposit_course), where the
    # summary carries the runs' summaries
    if os.path.exists(os.path.join(_folder, "trends.csv")):
        TABLES["trends_%s_%s" % (_variant, _scale)] = (lambda f=_folder: trends_table(f))
    TABLES["theory_%s_%s" % (_variant, _scale)] = (lambda f=_folder: theory_table(f))
    if os.path.exists(os.path.join(_folder, "step_search.json")):
        TABLES["step_search_%s_%s" % (_variant, _scale)] = (lambda f=_folder: step_search_table(f))
    if os.path.exists(os.path.join(_folder, "summaries.csv")):
        TABLES["study_course_%s_%s" % (_variant, _scale)] = (lambda f=_folder: deposit_course_tables(f))


def pages():
    return [os.path.join(REPO, "README.md")] + sorted(glob.glob(os.path.join(REPO, "docs", "**", "*.md"), recursive=True))


def render(text, tables=None):
    """``text`` with every data block's body made anew; a block of an unknown name is an error."""
    tables = tables or TABLES

    def body(m):
        name = m.group("name")
        if name not in tables:
            raise KeyError("no table named %r (known: %s)" % (name, ", ".join(sorted(tables))))
        return m.group(1) + tables[name]() + m.group(4)
    return BLOCK.sub(body, text)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m analysis.doc_tables", description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="exit 1 where a page's block differs from its data")
    ap.add_argument("paths", nargs="*", help="pages (default: README.md and docs/**/*.md)")
    a = ap.parse_args(argv)
    stale = 0
    for path in a.paths or pages():
        with open(path, encoding="utf-8") as fh:
            text = fh.read()
        if not BLOCK.search(text):
            continue
        new = render(text)
        if new == text:
            continue
        if a.check:
            stale += 1
            sys.stderr.write("%s: a table differs from its data: run `make docs`\n" % path)
            sys.stderr.writelines(difflib.unified_diff(text.splitlines(True), new.splitlines(True), path,
                                                       "from docs/data", n=1))
        else:
            with open(path, "w", encoding="utf-8") as fh:
                fh.write(new)
            print("wrote", os.path.relpath(path, REPO))
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
