"""The checks between a config's keys that its schema cannot express (gesc.config.validate_config
runs them after the schema): the layers fit in the box, a column fits below the cushion and is
narrower than the plate and the spacing, the row of columns fits under the plate, the particle count
fills the box at its gradation, the cases, scales, settings and calibration starts named exist.
Every problem is reported as ``config key `KEY` = VALUE: what is allowed``.
"""
from gesc.config import (SWAPPED_BUILDS, area_fraction, column_cases,
                         column_depth_available_mm)


def cross_field_errors(config, eff):
    """Checks between keys that the schema cannot express; ``eff`` is the merged config."""
    problems = []
    m, pl, p, col = eff["model"], eff["plate"], eff["packing"], eff["columns"]

    if m["cushion_thickness_mm"] + m["underlying_layer_thickness_mm"] >= m["height_mm"]:
        problems.append("config keys `model.cushion_thickness_mm` + `model.underlying_layer_thickness_mm` = %g mm:"
                        " must be less than `model.height_mm` = %g mm" % (
                            m["cushion_thickness_mm"] + m["underlying_layer_thickness_mm"], m["height_mm"]))
    if pl["width_mm"] >= m["width_mm"]:
        problems.append("config key `plate.width_mm` = %g: must be less than `model.width_mm` = %g"
                        % (pl["width_mm"], m["width_mm"]))
    for mat in ("sand", "aggregate"):
        lo, hi = p["%s_radius_min_mm" % mat], p["%s_radius_max_mm" % mat]
        if lo > hi:
            problems.append("config key `packing.%s_radius_min_mm` = %g: must not exceed `packing.%s_radius_max_mm` = %g"
                            % (mat, lo, mat, hi))
    if p["min_area_fraction"] > p["max_area_fraction"]:
        problems.append("config key `packing.min_area_fraction` = %g: must not exceed `packing.max_area_fraction` = %g"
                        % (p["min_area_fraction"], p["max_area_fraction"]))
    if p["sand_radius_min_mm"] <= p["sand_radius_max_mm"]:
        phi = area_fraction(eff)
        if not p["min_area_fraction"] <= phi <= p["max_area_fraction"]:
            problems.append(
                "config key `packing.particle_count` = %d: with sand radii %g-%g mm the discs cover %.3f of the"
                " %g x %g mm box; allowed is %.3f to %.3f (`packing.min_area_fraction`, `packing.max_area_fraction`)"
                % (p["particle_count"], p["sand_radius_min_mm"], p["sand_radius_max_mm"], phi,
                   m["width_mm"], m["height_mm"], p["min_area_fraction"], p["max_area_fraction"]))
    if p["encasement_radius_mm"] > p["aggregate_radius_max_mm"]:
        problems.append("config key `packing.encasement_radius_mm` = %g: must not exceed `packing.aggregate_radius_max_mm` = %g"
                        % (p["encasement_radius_mm"], p["aggregate_radius_max_mm"]))

    expansion = col.get("installation_expansion", 0.0)
    if expansion > 0 and not (col.get("consolidation", "none") == "frictionless"
                              and col["build"] in SWAPPED_BUILDS):
        problems.append("config key `columns.installation_expansion` = %g: a column is compacted at installation only"
                        " when it is consolidated: it needs `columns.consolidation` = frictionless (now %s) and"
                        " `columns.build` material_swap or encased_membrane (now %s); set it to 0 otherwise"
                        % (expansion, col.get("consolidation", "none"), col["build"]))

    if col.get("hoop", "none") == "ties" and col["build"] != "encased_membrane":
        problems.append("config key `columns.hoop` = ties: hoop ties join the edges of a membrane, so they need"
                        " `columns.build` = encased_membrane (now %s); set `columns.hoop` to none otherwise"
                        % col["build"])

    depth = column_depth_available_mm(eff)
    for name, case in eff["cases"].items():
        r, l = case.get("column_radius_mm"), case.get("column_length_mm")
        if (r is None) != (l is None):
            problems.append("config keys `cases.%s.column_radius_mm` = %r and `cases.%s.column_length_mm` = %r:"
                            " both must be numbers (a column) or both null (the control)" % (name, r, name, l))
            continue
        if r is None:
            continue
        if l > depth:
            problems.append("config key `cases.%s.column_length_mm` = %g: must be at most %g mm, the depth below the"
                            " cushion (`model.height_mm` - `model.cushion_thickness_mm`)" % (name, l, depth))
        if 2 * r >= pl["width_mm"]:
            problems.append("config key `cases.%s.column_radius_mm` = %g: the column width 2r must be less than"
                            " `plate.width_mm` = %g" % (name, r, pl["width_mm"]))
        if col["count_under_plate"] > 1 and 2 * r >= col["spacing_mm"]:
            problems.append("config key `cases.%s.column_radius_mm` = %g: the column width 2r = %g mm must be less than"
                            " `columns.spacing_mm` = %g" % (name, r, 2 * r, col["spacing_mm"]))
        row = (col["count_under_plate"] - 1) * col["spacing_mm"] + 2 * r
        if row > pl["width_mm"]:
            problems.append("config key `columns.spacing_mm` = %g: %d columns of radius %g mm (case %s) span %g mm,"
                            " more than `plate.width_mm` = %g" % (col["spacing_mm"], col["count_under_plate"], r,
                                                                   name, row, pl["width_mm"]))
        if 2 * r <= 2 * p["aggregate_radius_max_mm"]:
            problems.append("config key `cases.%s.column_radius_mm` = %g: the column must be wider than one aggregate"
                            " particle (`packing.aggregate_radius_max_mm` = %g)" % (name, r, p["aggregate_radius_max_mm"]))

    lengths = [c["column_length_mm"] for c in eff["cases"].values() if c.get("column_length_mm") is not None]
    band = eff["dem"]["stress_band_mm"]
    if lengths and band > min(lengths):
        problems.append("config key `dem.stress_band_mm` = %g: the band the column-head stresses are averaged over"
                        " must lie within the shortest column (%g mm)" % (band, min(lengths)))
    cycles = eff["load"]["cycles"]
    for k in eff["dem"]["fine_record_cycles"]:
        if k > cycles:
            problems.append("config key `dem.fine_record_cycles` = %r: every entry must be at most `load.cycles` = %d"
                            % (eff["dem"]["fine_record_cycles"], cycles))
            break
    st = eff["dem"].get("staged_loading")     # a continuous run's stage config leaves it out
    if eff["dem"]["loading_protocol"] == "staged" and st is None:
        problems.append("config key `dem.loading_protocol` = 'staged': needs the `dem.staged_loading` block")
    if st and st["max_steps_per_level"] < st["window_steps"]:
        problems.append("config key `dem.staged_loading.max_steps_per_level` = %d: must be at least"
                        " `dem.staged_loading.window_steps` = %d" % (st["max_steps_per_level"], st["window_steps"]))
    cands = eff["dem"]["step_calibration"]["candidates_s"]
    if any(abs(b / a - 2.0) > 1e-6 for a, b in zip(cands[:-1], cands[1:], strict=True)):
        problems.append("config key `dem.step_calibration.candidates_s` = %r: each model time must be twice the one"
                        " before (each candidate is judged against its double)" % (cands,))
    cal = eff["calibration"]
    sig = cal["confining_stresses_kPa"]
    if not min(sig) <= cal["reference_confining_kPa"] <= max(sig):
        problems.append("config key `calibration.reference_confining_kPa` = %g: must lie within"
                        " `calibration.confining_stresses_kPa` = %r" % (cal["reference_confining_kPa"], sig))
    for name, (lo, hi) in sorted(cal["search_bounds"].items()):
        if lo >= hi:
            problems.append("config key `calibration.search_bounds.%s` = [%g, %g]: the lower bound must be less than"
                            " the upper" % (name, lo, hi))
    from gesc.calibration import MICRO_KEYS, calibration_start  # (gesc.calibration imports this module)
    for mat in ("sand", "aggregate"):
        start, given = calibration_start(eff, mat), eff["materials"][mat].get("calibration_start") or {}
        for name, key in sorted(MICRO_KEYS.items()):
            lo, hi = cal["search_bounds"][name]
            where = "calibration_start.%s" % name if name in given else key
            if not lo <= start[name] <= hi:
                problems.append("config key `materials.%s.%s` = %g: the start of the calibration must lie within"
                                " `calibration.search_bounds.%s` = [%g, %g]" % (mat, where, start[name], name, lo, hi))
    mode = eff.get("theory", {}).get("cyclic_ratio_m")
    if mode == "from_control" and not any(c.get("column_radius_mm") is None for c in eff["cases"].values()):
        problems.append("config key `theory.cyclic_ratio_m` = 'from_control': needs a control case"
                        " (column_radius_mm: null) among `cases`")
    if mode == "fit" and not column_cases(eff):
        problems.append("config key `theory.cyclic_ratio_m` = 'fit': needs at least one column case")
    band = eff["dem"].get("rate_band")
    if isinstance(band, list):
        for c in band:
            if c not in config.get("cases", {}):
                problems.append("config key `dem.rate_band` names case %r: must be one of %s"
                                % (c, sorted(config.get("cases", {}))))
    for name, over in (config.get("scales") or {}).items():
        for c in over.get("cases", []) or []:
            if c not in config.get("cases", {}):
                problems.append("config key `scales.%s.cases` names case %r: must be one of %s"
                                % (name, c, sorted(config.get("cases", {}))))
    return problems
