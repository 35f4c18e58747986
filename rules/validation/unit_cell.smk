# The unit cell (docs/validation/unit_cell.md): one column in a cell of the spacing's width between
# smooth walls (gesc/unit_cell.py), the control A and a column case loaded once, slowly, and the
# cell filled with the aggregate (its micro-parameters given to the sand's deposit: M_a in place),
# against Balaam & Booker's plane cell (validation.unit_cell). Target `unit_cell` (`make unit-cell`),
# not part of `all`.
#
# Its settings (`--config cell_KEY=VALUE`, the Makefile's CELL_KEY):
#   cell_geometry   study (the study's section cut to one spacing) or balaam_booker (their cell: no
#                   cushion, the column on the base)
#   cell_case       the column case (D)
#   cell_materials  the micro-parameters (the scale's calibration, made if missing; the finer
#                   resolutions use the quick calibration's: docs/validation/resolution.md)
#   cell_ramp_s     the loading's ramp (1.08 s: the cell's plate is a third of the study's, and at
#                   this ramp its inertial number is under the calibration's 1e-4)
from gesc.unit_cell import GEOMETRIES

CELL_GEOMETRY = str(VALIDATION.get("cell_geometry", "study"))
CELL_CASE = str(VALIDATION.get("cell_case", "D"))
CELL_MATERIALS = str(VALIDATION.get("cell_materials", f"results/{SCALE}/materials"))
CELL_RAMP_S = float(VALIDATION.get("cell_ramp_s", 1.08))
CELL = f"results/{SCALE}/unit_cell" + ("_balaam_booker" if CELL_GEOMETRY == "balaam_booker" else "")
# the cell's loadings: the control, the column case, and the cell filled with the aggregate
CELL_RUNS = {"A": ("A", CELL_MATERIALS), CELL_CASE: (CELL_CASE, CELL_MATERIALS),
             "filled": ("A", f"{CELL}/aggregate_as_sand")}

wildcard_constraints:
    cell_run="[A-Za-z0-9_]+",


def cell_materials():
    """The cell's micro-parameters; a clear error for a bad setting or a calibration not there."""
    if CELL_GEOMETRY not in GEOMETRIES:
        raise ValueError(f"unit_cell: cell_geometry = {CELL_GEOMETRY} must be one of {', '.join(GEOMETRIES)}")
    if CELL_CASE not in STUDY["cases"] or STUDY["cases"][CELL_CASE]["column_radius_mm"] is None:
        raise ValueError(f"unit_cell: cell_case = {CELL_CASE} must be a column case of the config")
    if CELL_RAMP_S <= 0:
        raise ValueError(f"unit_cell: cell_ramp_s = {CELL_RAMP_S} must be a ramp time > 0 s")
    files = [f"{CELL_MATERIALS}/sand.json", f"{CELL_MATERIALS}/aggregate.json"]
    producible = os.path.normpath(CELL_MATERIALS) == os.path.normpath(f"{RESULTS}/materials")
    if not producible and not all(os.path.exists(f) for f in files):
        raise ValueError(f"unit_cell: cell_materials = {CELL_MATERIALS} holds no sand.json and aggregate.json")
    return files


def cell_common(run):
    case, materials = CELL_RUNS[run]
    return f"--config {CELL}/config.yaml --case {case} --seed 1 --materials {materials}"


rule cell_config:
    output:
        config=f"{CELL}/config.yaml",
    params:
        geometry=CELL_GEOMETRY,
    shell:
        "{PYTHON} -m gesc.unit_cell --scale {SCALE} --geometry {params.geometry} --out {output.config}"


rule cell_packing:
    input:
        config=f"{CELL}/config.yaml",
        materials=lambda w: cell_materials(),
    output:
        packing=f"{CELL}/packing.txt",
    log:
        f"{CELL}/packing.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("packing"),
    shell:
        "{YADE} -j1 yade_scripts/packing.py --config {input.config} --seed 1 --materials {CELL_MATERIALS}"
        " --out {output.packing} > {log} 2>&1"


rule cell_aggregate_as_sand:
    # the aggregate's micro-parameters as the sand's: the cell filled with the aggregate
    input:
        aggregate=lambda w: cell_materials()[1],
    output:
        sand=f"{CELL}/aggregate_as_sand/sand.json",
    run:
        with open(input.aggregate) as fh:
            data = json.load(fh)
        data["material"] = "sand"
        with open(output.sand, "w") as fh:
            json.dump(data, fh, indent=1)


rule cell_build:
    input:
        packing=f"{CELL}/packing.txt",
        materials=lambda w: cell_materials() if w.cell_run != "filled" else [f"{CELL}/aggregate_as_sand/sand.json"],
    output:
        report=f"{CELL}/build_{{cell_run}}/built.json",
    params:
        common=lambda w: cell_common(w.cell_run),
    log:
        f"{CELL}/build_{{cell_run}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("build_case"),
    shell:
        "{YADE} -j1 yade_scripts/build_case.py {params.common} --packing {input.packing}"
        " --out {CELL}/build_{wildcards.cell_run} > {log} 2>&1"


rule cell_state:
    input:
        report=f"{CELL}/build_{{cell_run}}/built.json",
    output:
        state=f"{CELL}/state_{{cell_run}}/state.json",
    params:
        common=lambda w: cell_common(w.cell_run),
    log:
        f"{CELL}/state_{{cell_run}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("build_case"),
    shell:
        "{YADE} -j1 yade_scripts/build_state.py {params.common} --from-built {CELL}/build_{wildcards.cell_run}/built.yade.gz"
        " --out {CELL}/state_{wildcards.cell_run} > {log} 2>&1"


rule cell_single_loading:
    input:
        report=f"{CELL}/build_{{cell_run}}/built.json",
    output:
        run=f"{CELL}/single_{{cell_run}}/single_loading.json",
    params:
        common=lambda w: cell_common(w.cell_run),
        ramp_s=CELL_RAMP_S,
    log:
        f"{CELL}/single_{{cell_run}}.log",
    threads: 1
    resources:
        mem_mb=job_mem_mb(),
        runtime=job_minutes("simulate_case"),
    shell:
        "{YADE} -j1 yade_scripts/single_loading.py {params.common}"
        " --from-built {CELL}/build_{wildcards.cell_run}/built.yade.gz --ramp-seconds {params.ramp_s}"
        " --out {CELL}/single_{wildcards.cell_run} > {log} 2>&1"


rule unit_cell:
    input:
        config=f"{CELL}/config.yaml",
        control=f"{CELL}/single_A/single_loading.json",
        column=f"{CELL}/single_{CELL_CASE}/single_loading.json",
        filled=f"{CELL}/single_filled/single_loading.json",
        control_state=f"{CELL}/state_A/state.json",
        column_state=f"{CELL}/state_{CELL_CASE}/state.json",
        materials=lambda w: cell_materials(),
    output:
        table=f"{CELL}/unit_cell.csv",
    params:
        case=CELL_CASE,
    shell:
        "{PYTHON} -m validation.unit_cell --config {input.config} --case {params.case}"
        " --aggregate-cell {input.filled} --control {input.control} --column {input.column}"
        " --materials {CELL_MATERIALS}"
        " --surface-mm $({PYTHON} -c 'import json; print(json.load(open(\"{input.control_state}\"))[\"surface_mm\"])')"
        " --out {output.table}"
