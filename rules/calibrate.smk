# §2.2: numerical biaxial tests calibrate the micro-parameters of sand and aggregate so that
# their macro E, nu (and phi of the aggregate) are the paper's. Each material is calibrated once
# per scale; its job reruns only when what it depends on changes (results/<scale>/config/
# material_<name>.json, rewritten only when its content changes), and the foundation runs read
# the micro-parameters it writes.

GRANULAR_MATERIALS = ("sand", "aggregate")


def material_fingerprint(material):
    """Everything the calibration of one material depends on."""
    p = STUDY["packing"]
    return {
        "material": material,
        "properties": STUDY["materials"][material],
        "radius_min_mm": p[f"{material}_radius_min_mm"],
        "radius_max_mm": p[f"{material}_radius_max_mm"],
        "calibration": STUDY["calibration"],
        "out_of_plane_thickness_mm": STUDY["model"]["out_of_plane_thickness_mm"],
        "local_damping": STUDY["dem"]["local_damping"],
        "seed": STUDY["seeds"][0],
        # a sand sample made as the ground is depends on how the ground is deposited
        **({"ground": {k: p.get(k) for k in ("deposit", "expansion_area_fraction")}}
           if material == "sand" and STUDY["calibration"].get("sample_preparation") == "as_the_ground" else {}),
    }


MATERIAL_CONFIG = {m: write_if_changed(f"{RESULTS}/config/material_{m}.json", material_fingerprint(m))
                   for m in GRANULAR_MATERIALS}


def calibration_inputs(case=None, materials=None):
    """The calibration files a foundation run reads (none when the config's micro values are used):
    those of ``materials`` if given (the packing: the sand's), else the sand's and, for a column
    case or any case (None), the aggregate's."""
    if STUDY["calibration"]["micro_parameters"] != "calibrated":
        return []
    mats = list(materials) if materials else ["sand"]
    if not materials and (case is None or STUDY["cases"][case]["column_radius_mm"] is not None):
        mats.append("aggregate")
    return [f"{RESULTS}/materials/{m}.json" for m in mats]


rule calibrate_material:
    input:
        fingerprint=f"{RESULTS}/config/material_{{material}}.json",
    output:
        calibration=f"{RESULTS}/materials/{{material}}.json",
        tests=f"{RESULTS}/materials/{{material}}_tests.csv",
    params:
        # the full DEM config is read, but only what the fingerprint holds matters
        config=DEM_CONFIG,
    wildcard_constraints:
        material="sand|aggregate",
    log:
        f"{RESULTS}/logs/calibrate_{{material}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/calibrate_{{material}}.tsv"
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("calibrate_material"),
    shell:
        "{YADE} -j1 yade_scripts/biaxial.py --config {params.config} --material {wildcards.material}"
        " --out {output.calibration} > {log} 2>&1"


rule calibration_figure:
    input:
        calibration=f"{RESULTS}/materials/{{material}}.json",
        tests=f"{RESULTS}/materials/{{material}}_tests.csv",
    output:
        figure=report(f"{RESULTS}/figures/calibration_{{material}}.png", caption="../report/calibration.rst",
                      category="Calibration"),
    wildcard_constraints:
        material="sand|aggregate",
    log:
        f"{RESULTS}/logs/calibration_figure_{{material}}.log",
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    shell:
        "{PYTHON} -m analysis.calibration_figure --calibration {input.calibration} --tests {input.tests}"
        " --out {output.figure} > {log} 2>&1"
