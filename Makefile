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

.PHONY: study test system-deps venv dry-run bench-dem bench clean-results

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
	  --report results/$$($(VPY) -c 'import sys; sys.path.insert(0, "."); from gesc.config import load_config; \
	  print(load_config(scale="$(SCALE)" or None)["scale"])')/report.html

dry-run: venv
	$(VENV)/bin/snakemake --profile profiles/default -n $(SCALE_ARG)

test: venv
	$(VPY) -m pytest tests

# DEM cost at the paper scale: naive vs tuned engines vs full recorders, projected 1500 cycles
bench-dem: venv
	yade -n -x -j1 yade_scripts/bench_dem.py --scale $(or $(SCALE),paper) --out results/bench_dem_$(or $(SCALE),paper).json

# wall time of each stage of the study (Snakemake's benchmark files)
bench: venv
	$(VPY) -m analysis.bench_report results/$(or $(SCALE),quick)

clean-results:
	rm -rf results .snakemake
