# Two commands do everything on a fresh Debian 12 machine:
#   make study   run the whole study at the default scale (config.yaml: scale)
#   make test    run the test suite
# Both install what is missing first: Debian packages (YADE and the few Python modules
# its scripts use) with apt-get, via sudo when not root, and the workflow's .venv.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# yade brings Debian's numpy 1.24; python3-yaml and python3-jsonschema let the YADE scripts
# read and validate config.yaml with the same loader as the workflow.
APT_PACKAGES := yade python3-yaml python3-jsonschema python3-venv
SCALE ?=
CORES ?= all
SNAKEMAKE_ARGS ?=
SCALE_ARG := $(if $(SCALE),--config scale=$(SCALE),)
# extra config files laid over config.yaml (e.g. CONFIGFILES=configs/three_deposits.yaml: seeds 1-3)
CONFIGFILES ?=
# a model variant (configs/variants/<name>.yaml laid over config.yaml; results/<name>/<scale>/)
VARIANT ?=
STUDY_COMMAND := make study$(if $(SCALE), SCALE=$(SCALE),)$(if $(VARIANT), VARIANT=$(VARIANT),)$(if $(strip $(CONFIGFILES)), CONFIGFILES="$(strip $(CONFIGFILES))",)
override CONFIGFILES += $(if $(VARIANT),configs/variants/$(VARIANT).yaml,)
SCALE_ARG += $(if $(strip $(CONFIGFILES)),--configfile config.yaml $(CONFIGFILES),)

.PHONY: study test system-deps venv dry-run bench-dem bench-steps bench clean-results validate-extrapolation unit-cell \
  paper-resolution

system-deps:
	@missing=""; \
	for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -q --no-install-recommends $$missing; \
	fi

$(VENV)/.installed: requirements.txt
	@[ -x $(VPY) ] || $(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q -r requirements.txt
	@touch $@

venv: system-deps $(VENV)/.installed

study: venv
	$(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) $(SCALE_ARG) $(SNAKEMAKE_ARGS)
	$(VENV)/bin/snakemake --profile profiles/default --cores 1 $(SCALE_ARG) \
	  --report $$($(VPY) -m gesc.where $(if $(SCALE),--scale $(SCALE),) $(CONFIGFILES))/report.html

dry-run: venv
	$(VENV)/bin/snakemake --profile profiles/default -n $(SCALE_ARG)

test: venv
	$(VPY) -m pytest tests

# the screen of the paper's unstated choices (configs/regime_screen.yaml, rules/screen.smk): every
# level's single loadings, the cycles where the control yields; then its rows are recorded under
# docs/data/regime_screen/ (with commit, date and machine), so that a record stands for its run
.PHONY: screen
screen: venv
	$(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) $(SCALE_ARG) $(SNAKEMAKE_ARGS) regime_screen
	$(VPY) -m analysis.regime_screen publish

# a finished study's summary into docs/data/study/<variant>/<scale>/ (analysis.publish_study), and
# the pages' tables made anew from it (`make docs`): what README and docs/results.md show
.PHONY: publish
publish: venv
	$(VPY) -m analysis.publish_study --command '$(STUDY_COMMAND)' $$($(VPY) -m gesc.where $(if $(SCALE),--scale $(SCALE),) $(CONFIGFILES))
	$(MAKE) docs

# the tests that start no YADE and no subprocess (marks `dem` and `subprocess`: pyproject.toml, set by tests/conftest.py)
.PHONY: test-fast
test-fast: venv
	$(VPY) -m pytest -m "not dem and not subprocess" tests

# docs/configuration.md, generated from the schema's descriptions, and the pages' tables, made from
# the committed summaries under docs/data/ (tests/test_docs.py checks both are current)
.PHONY: docs
docs: venv
	$(VPY) -m gesc.config_doc
	$(VPY) -m analysis.doc_tables

# the pages' figures (docs/img/, committed): the default model's case D as built (the screen's
# reference build of seed 1, made by Snakemake if missing), and each published study's course
# over the cycles from its summary under docs/data/study/
MODEL_STATE := results/screen/quick/reference/D/seed1/built_state
.PHONY: docs-figures
docs-figures: venv
	[ -f $(MODEL_STATE)/state.json ] || $(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) \
	  $(MODEL_STATE)/state.json
	$(VPY) -m analysis.doc_figures model $(MODEL_STATE) --out docs/img/model.png
	for d in docs/data/study/*/*/; do [ -f $$d/cycles.csv ] || continue; \
	  v=$$(basename $$(dirname $$d)); s=$$(basename $$d); \
	  $(VPY) -m analysis.doc_figures course $$d --out docs/img/course_$${v}_$${s}.png || exit 1; done

# DEM cost at the paper scale: naive vs tuned engines vs full recorders, projected 1500 cycles.
# The packing and the build of case D are their own (logged, resumable-by-file) steps: at the paper
# scale they take hours. Micro-parameters: the scale's own material calibration, else the quick study's.
BENCH_SCALE := $(or $(SCALE),paper)
BENCH := results/$(BENCH_SCALE)
# threads of the benchmark scene's build (the benchmark itself runs one thread)
BUILD_THREADS ?= 1
BENCH_MATERIALS ?= $(patsubst %/aggregate.json,%,$(firstword $(wildcard \
  $(BENCH)/materials/aggregate.json results/quick/materials/aggregate.json)))
bench-dem: $(BENCH)/dem/D/seed1/built.yade.gz
	set -o pipefail; yade -n -x -j1 yade_scripts/bench_dem.py --scale $(BENCH_SCALE) --materials $(BENCH_MATERIALS) \
	  --from-built $< --out results/bench_dem_$(BENCH_SCALE).json 2>&1 | tee $(BENCH)/logs/bench_dem.log

$(BENCH)/packing/seed1.txt: | venv
	mkdir -p $(BENCH)/packing $(BENCH)/logs
	yade -n -x -j1 yade_scripts/packing.py --scale $(BENCH_SCALE) --seed 1 $(if $(BENCH_MATERIALS),--materials $(BENCH_MATERIALS)) \
	  --out $@ > $(BENCH)/logs/packing_seed1.log 2>&1

$(BENCH)/dem/D/seed1/built.yade.gz: $(BENCH)/packing/seed1.txt
	@[ -n "$(BENCH_MATERIALS)" ] || { echo "bench-dem: no material calibration (run make study, or set BENCH_MATERIALS=DIR)"; exit 2; }
	mkdir -p $(BENCH)/dem/D/seed1 $(BENCH)/logs
	yade -n -x -j$(BUILD_THREADS) yade_scripts/build_case.py --scale $(BENCH_SCALE) --case D --seed 1 --packing $< \
	  --materials $(BENCH_MATERIALS) --out $(BENCH)/dem/D/seed1 > $(BENCH)/logs/build_D_seed1.log 2>&1

# the search of the model time per cycle on the benchmark scene: one cycle per candidate
# (dem.step_calibration.candidates_s) from the build above, hours on one core at the paper scale
bench-steps: $(BENCH)/steps_per_cycle.json
$(BENCH)/steps_per_cycle.json: $(BENCH)/dem/D/seed1/built.yade.gz
	mkdir -p $(BENCH)/steps_per_cycle_run $(BENCH)/logs
	yade -n -x -j1 yade_scripts/steps_per_cycle.py --scale $(BENCH_SCALE) --case D --seed 1 --from-built $< \
	  --materials $(BENCH_MATERIALS) --out $(BENCH)/steps_per_cycle_run --resume \
	  > $(BENCH)/logs/steps_per_cycle.log 2>&1
	mv $(BENCH)/steps_per_cycle_run/steps_per_cycle.json $@

# the power-law extrapolation to 1500 cycles checked on runs that simulate all 1500 cycles
# (scale `long`: the smoke model; `make -j2 validate-extrapolation` runs the cases side by side)
LONG_CASES ?= A D
LONG := results/long
validate-extrapolation: $(addprefix $(LONG)/extrapolation_,$(addsuffix .json,$(LONG_CASES)))

$(LONG)/packing/seed1.txt: | venv
	mkdir -p $(LONG)/packing
	yade -n -x -j1 yade_scripts/packing.py --scale long --seed 1 --out $@ > $(LONG)/packing/seed1.log 2>&1

# each case built once (as the workflow does), then its own steps-per-cycle search (the control's dt
# is 3x the column cases': the chain discs) and its 1500 cycles both start from that build. The
# build has a directory of its own: a fresh build clears the run files of its --out
# directory, and must never touch a 1500-cycle run's history and checkpoint.
.PRECIOUS: $(LONG)/build/%/built.yade.gz $(LONG)/steps_per_cycle_%.json   # (not intermediate files)
$(LONG)/build/%/built.yade.gz: $(LONG)/packing/seed1.txt
	mkdir -p $(LONG)/build/$*
	yade -n -x -j1 yade_scripts/build_case.py --scale long --case $* --seed 1 --packing $< \
	  --out $(LONG)/build/$* > $(LONG)/build/$*/log.txt 2>&1

$(LONG)/steps_per_cycle_%.json: $(LONG)/build/%/built.yade.gz
	mkdir -p $(LONG)/steps_per_cycle_$*
	yade -n -x -j1 yade_scripts/steps_per_cycle.py --scale long --case $* --seed 1 --from-built $< \
	  --out $(LONG)/steps_per_cycle_$* --resume > $(LONG)/steps_per_cycle_$*/log.txt 2>&1
	mv $(LONG)/steps_per_cycle_$*/steps_per_cycle.json $@

$(LONG)/extrapolation_%.json: $(LONG)/build/%/built.yade.gz $(LONG)/steps_per_cycle_%.json
	mkdir -p $(LONG)/dem/$*/seed1
	yade -n -x -j1 yade_scripts/load_case.py --scale long --case $* --seed 1 --from-built $< \
	  --steps-file $(LONG)/steps_per_cycle_$*.json --out $(LONG)/dem/$*/seed1 --resume \
	  > $(LONG)/dem/$*/seed1/log.txt 2>&1
	$(VPY) -m analysis.extrapolation_check --run $(LONG)/dem/$*/seed1 --fit-cycles 10 20 50 150 --target 1500 \
	  --out $@ --figure $(LONG)/figures/extrapolation_$*.png

# the unit cell: one column in a cell of the spacing's width between smooth walls (gesc/unit_cell.py),
# A and the widest case single-loaded, against Balaam & Booker's plane cell (docs/validation/unit_cell.md).
# Micro-parameters: the scale's material calibration (made by the workflow if missing), or those in
# CELL_MATERIALS (the finer resolutions use the quick calibration's: docs/validation/resolution.md).
# CELL_GEOMETRY=balaam_booker: their own cell, no cushion and the column on the base.
CELL_SCALE := $(or $(SCALE),quick)
CELL_GEOMETRY ?= study
CELL_MATERIALS ?= results/$(CELL_SCALE)/materials
CELL := results/$(CELL_SCALE)/unit_cell$(if $(filter balaam_booker,$(CELL_GEOMETRY)),_balaam_booker)
CELL_CASE ?= D
# the cell's plate is a third of the study's: at 1.08 s its I is under the calibration's 1e-4
CELL_RAMP_S ?= 1.08
.PHONY: unit-cell
unit-cell: venv
	[ -f $(CELL_MATERIALS)/sand.json -a -f $(CELL_MATERIALS)/aggregate.json ] || \
	  $(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) \
	  results/$(CELL_SCALE)/materials/sand.json results/$(CELL_SCALE)/materials/aggregate.json \
	  --config scale=$(CELL_SCALE)
	mkdir -p $(CELL)
	$(VPY) -m gesc.unit_cell --scale $(CELL_SCALE) --geometry $(CELL_GEOMETRY) --out $(CELL)/config.yaml
	yade -n -x -j1 yade_scripts/packing.py --config $(CELL)/config.yaml --seed 1 --materials $(CELL_MATERIALS) \
	  --out $(CELL)/packing.txt > $(CELL)/packing.log 2>&1
	set -e; for c in A $(CELL_CASE); do \
	  common="--config $(CELL)/config.yaml --case $$c --seed 1 --materials $(CELL_MATERIALS)"; \
	  yade -n -x -j1 yade_scripts/build_case.py $$common --packing $(CELL)/packing.txt --out $(CELL)/build_$$c \
	    > $(CELL)/build_$$c.log 2>&1; \
	  yade -n -x -j1 yade_scripts/build_state.py $$common --from-built $(CELL)/build_$$c/built.yade.gz \
	    --out $(CELL)/state_$$c > $(CELL)/state_$$c.log 2>&1; \
	  yade -n -x -j1 yade_scripts/single_loading.py $$common --from-built $(CELL)/build_$$c/built.yade.gz \
	    --ramp-seconds $(CELL_RAMP_S) --out $(CELL)/single_$$c > $(CELL)/single_$$c.log 2>&1; \
	done
	# the cell filled with the aggregate (its micro-parameters given to the sand's deposit): M_a in place
	mkdir -p $(CELL)/aggregate_as_sand
	$(VPY) -c 'import json; d = json.load(open("$(CELL_MATERIALS)/aggregate.json")); d["material"] = "sand"; \
	  json.dump(d, open("$(CELL)/aggregate_as_sand/sand.json", "w"), indent=1)'
	common="--config $(CELL)/config.yaml --case A --seed 1 --materials $(CELL)/aggregate_as_sand"; \
	  yade -n -x -j1 yade_scripts/build_case.py $$common --packing $(CELL)/packing.txt --out $(CELL)/build_filled \
	    > $(CELL)/build_filled.log 2>&1 && \
	  yade -n -x -j1 yade_scripts/single_loading.py $$common --from-built $(CELL)/build_filled/built.yade.gz \
	    --ramp-seconds $(CELL_RAMP_S) --out $(CELL)/single_filled > $(CELL)/single_filled.log 2>&1
	$(VPY) -m analysis.unit_cell --config $(CELL)/config.yaml --case $(CELL_CASE) \
	  --aggregate-cell $(CELL)/single_filled/single_loading.json \
	  --control $(CELL)/single_A/single_loading.json --column $(CELL)/single_$(CELL_CASE)/single_loading.json \
	  --materials $(CELL_MATERIALS) \
	  --surface-mm $$($(VPY) -c 'import json; print(json.load(open("$(CELL)/state_A/state.json"))["surface_mm"])') \
	  --out $(CELL)/unit_cell.csv

# The paper's resolution for ten cycles, one deposit, every case (rules/validation/resolution.smk,
# docs/validation/resolution.md); `make paper-resolution VARIANT=paper_regime` for a variant.
# RES_SEED, RES_CASES ("A D"), RES_SCALE (smoke: a check of the target in minutes), RES_MATERIALS and
# RES_CYCLE_S (model time per cycle) as that file says; unset, its defaults.
RES_CONFIG = $(foreach k,SEED CASES SCALE MATERIALS CYCLE_S,$(if $(RES_$(k)),res_$(shell echo $(k) | tr A-Z a-z)="$(RES_$(k))",))
.PHONY: paper-resolution
paper-resolution: venv
	$(VENV)/bin/snakemake paper_resolution --profile profiles/default --cores $(CORES) $(SNAKEMAKE_ARGS) \
	  $(if $(strip $(CONFIGFILES)),--configfile config.yaml $(CONFIGFILES),) --config scale=quick $(RES_CONFIG)

# the SLURM profile run for real: a one-node SLURM from Debian's packages, started and stopped
# here, runs the smoke study through profiles/slurm; its tables must equal a local run's
# (profiles/slurm/test_local.py; KILL=1 also cancels a running job and checks its resume)
SLURM_PACKAGES := slurmctld slurmd slurm-client munge
.PHONY: test-slurm
test-slurm: venv
	$(MAKE) --no-print-directory system-deps APT_PACKAGES="$(SLURM_PACKAGES)"
	$(VPY) -m pip install -q -r requirements-slurm.txt
	time $(VPY) profiles/slurm/test_local.py $(if $(KILL),--kill-and-resume,)

# wall time of each stage of the study (Snakemake's benchmark files)
bench: venv
	$(VPY) -m analysis.bench_report results/$(or $(SCALE),quick)

clean-results:
	rm -rf results .snakemake
