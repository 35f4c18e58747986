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

.PHONY: study test system-deps venv dry-run bench-dem bench-steps bench-threads bench clean-results validate-extrapolation unit-cell \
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

$(VENV)/.installed: requirements.txt requirements-dev.txt pyproject.toml
	@[ -x $(VPY) ] || $(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q -r requirements.txt -r requirements-dev.txt
	$(VPY) -m pip install -q --no-deps -e .
	@touch $@

venv: system-deps $(VENV)/.installed

study: venv
	$(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) $(SCALE_ARG) $(SNAKEMAKE_ARGS)
	$(VENV)/bin/snakemake --profile profiles/default --cores 1 $(SCALE_ARG) \
	  --report $$($(VPY) -m gesc.where $(if $(SCALE),--scale $(SCALE),) $(CONFIGFILES))/report.html

dry-run: venv
	$(VENV)/bin/snakemake --profile profiles/default -n $(SCALE_ARG)

test: venv lint
	$(VPY) -m pytest -p no:randomly tests

# the suite in a random order (pytest-randomly; SEED=n repeats an order, its seed printed at the start)
.PHONY: test-random
test-random: venv
	$(VPY) -m pytest $(if $(SEED),--randomly-seed=$(SEED),) tests

# pyflakes, the statement errors and flake8-bugbear over the Python (pyproject.toml's [tool.ruff])
.PHONY: lint
lint: venv
	$(VENV)/bin/ruff check .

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

# the tests that start no YADE and no subprocess (marks `dem` and `subprocess`: pyproject.toml, set by
# tests/conftest.py), across two processes (pytest-xdist)
.PHONY: test-fast
test-fast: venv
	$(VPY) -m pytest -p no:randomly -n 2 -m "not dem and not subprocess" tests

# docs/configuration.md, generated from the schema's descriptions, and the pages' tables, made from
# the committed summaries under docs/data/ (tests/test_docs.py checks both are current)
.PHONY: docs
docs: venv
	$(VPY) -m gesc.config_doc
	$(VPY) -m analysis.doc_tables

# the pages' figures (docs/img/, committed): the default model's case D as built (the screen's
# reference build of seed 1, made by Snakemake if missing), each published study's course over
# the cycles and D's bulge profile from its summary under docs/data/study/, and the screen's map
# of the grounds from its records under docs/data/regime_screen/
MODEL_STATE := results/screen/quick/reference/D/seed1/built_state
.PHONY: docs-figures
docs-figures: venv
	[ -f $(MODEL_STATE)/state.json ] || $(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) \
	  $(MODEL_STATE)/state.json
	$(VPY) -m analysis.doc_figures model $(MODEL_STATE) --out docs/img/model.png
	for d in docs/data/study/*/*/; do [ -f $$d/cycles.csv ] || continue; \
	  v=$$(basename $$(dirname $$d)); s=$$(basename $$d); \
	  $(VPY) -m analysis.doc_figures course $$d --out docs/img/course_$${v}_$${s}.png || exit 1; \
	  [ ! -f $$d/bulges.csv ] || $(VPY) -m analysis.doc_figures bulge $$d --out docs/img/bulge_$${v}_$${s}.png || exit 1; done
	for d in docs/data/regime_screen/*/; do \
	  $(VPY) -m analysis.doc_figures ground-map $$d --out docs/img/ground_map_$$(basename $$d).png || exit 1; done

# The validation studies are Snakemake targets (rules/validation/); each make target below only
# calls Snakemake, its variables passed as that study's settings (`--config key=value`), unset ones
# left to the rule file's defaults.
SNAKEMAKE := $(VENV)/bin/snakemake --profile profiles/default --cores $(CORES) $(SNAKEMAKE_ARGS)
# (after the target: --configfile takes every word up to the next option)
CONFIGFILE_ARG := $(if $(strip $(CONFIGFILES)),--configfile config.yaml $(CONFIGFILES),)
# name=value for each of the variables PREFIX_KEY given (PREFIX_KEY -> prefix_key)
settings = $(foreach k,$(2),$(if $($(1)_$(k)),$(shell echo $(1)_$(k) | tr A-Z a-z)="$($(1)_$(k))",))

# DEM cost at the paper scale (BENCH_SCALE; the steps' search on the same build: bench-steps);
# BENCH_MATERIALS, BUILD_THREADS (rules/validation/bench.smk)
BENCH_BUILD_THREADS ?= $(BUILD_THREADS)
.PHONY: bench-dem bench-steps
bench-dem: venv
	$(SNAKEMAKE) bench_dem $(CONFIGFILE_ARG) --config $(call settings,BENCH,SCALE MATERIALS BUILD_THREADS)
bench-steps: venv
	$(SNAKEMAKE) bench_steps $(CONFIGFILE_ARG) --config $(call settings,BENCH,SCALE MATERIALS BUILD_THREADS)

# YADE's speed-up at 1 and 2 threads on the quick study's build of D and the paper-resolution
# study's (VARIANT=paper_regime for that variant's; BENCH_THREADS_STEPS, RES_SEED)
.PHONY: bench-threads
bench-threads: venv
	$(SNAKEMAKE) bench_threads $(CONFIGFILE_ARG) --config scale=quick $(call settings,BENCH,THREADS_STEPS) $(call settings,RES,SEED)

# the power-law extrapolation to 1500 cycles checked on runs that simulate all 1500 cycles
# (scale `long`; LONG_CASES, rules/validation/extrapolation.smk)
validate-extrapolation: venv
	$(SNAKEMAKE) validate_extrapolation $(CONFIGFILE_ARG) --config $(call settings,LONG,CASES)

# the unit cell against Balaam & Booker's plane cell (rules/validation/unit_cell.smk, at SCALE;
# CELL_GEOMETRY=balaam_booker, CELL_CASE, CELL_MATERIALS, CELL_RAMP_S)
.PHONY: unit-cell
unit-cell: venv
	$(SNAKEMAKE) unit_cell $(CONFIGFILE_ARG) --config $(if $(SCALE),scale=$(SCALE),) $(call settings,CELL,GEOMETRY CASE MATERIALS RAMP_S)

# The paper's resolution for ten cycles, one deposit, every case (rules/validation/resolution.smk,
# docs/validation/resolution.md); `make paper-resolution VARIANT=paper_regime` for a variant.
# RES_SEED, RES_CASES ("A D"), RES_SCALE (smoke: a check of the target in minutes), RES_MATERIALS and
# RES_CYCLE_S (model time per cycle) as that file says; unset, its defaults.
.PHONY: paper-resolution
paper-resolution: venv
	$(SNAKEMAKE) paper_resolution $(CONFIGFILE_ARG) --config scale=quick $(call settings,RES,SEED CASES SCALE MATERIALS CYCLE_S)

# the SLURM profile run for real: a one-node SLURM from Debian's packages, started and stopped
# here, runs the smoke study through profiles/slurm; its tables must equal a local run's,
# and one loading run as a chain of one-minute jobs (profiles/slurm/chain_case.sh) must equal the
# uninterrupted run (tests/slurm/slurm_check.py; KILL=1 also cancels a running job and checks its resume)
SLURM_PACKAGES := slurmctld slurmd slurm-client munge
.PHONY: test-slurm
test-slurm: venv
	$(MAKE) --no-print-directory system-deps APT_PACKAGES="$(SLURM_PACKAGES)"
	$(VPY) -m pip install -q -r requirements-slurm.txt
	time $(VPY) tests/slurm/slurm_check.py --chain $(if $(KILL),--kill-and-resume,)

# wall time of each stage of the study (Snakemake's benchmark files)
bench: venv
	$(VPY) -m analysis.bench_report results/$(or $(SCALE),quick)

clean-results:
	rm -rf results .snakemake
