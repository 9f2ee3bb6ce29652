# coverage_planner: every target installs what it needs first (scripts/setup is idempotent).
SHELL := /bin/bash
ROOT := $(abspath .)
ENV := source $(ROOT)/scripts/env.sh &&
PY := $(ROOT)/.venv/bin/python
DEMO_OUT ?= $(ROOT)/out/demo
PYTEST_ARGS ?=
# serial by default: run on every core with PYTEST_PARALLEL='-n auto --dist loadfile' (pytest-xdist). Not the default
# yet: in one process, test_plan_mission after test_progress once failed (an order dependence still open).
PYTEST_PARALLEL ?=

.PHONY: setup demo test unit bench zip lint i18n sample-farm clean

setup:
	@scripts/setup

## The main job on the bundled sample farm, through headless qgis_process.
demo: setup
	@$(ENV) bash scripts/demo "$(DEMO_OUT)"

## All tests (unit and QGIS), pytest's summary at the end.
test: setup
	@$(ENV) $(PY) -m pytest $(PYTEST_PARALLEL) $(PYTEST_ARGS)

## Core tests only, without QGIS (fast).
unit: setup
	@$(ENV) $(PY) -m pytest -p no:pytest_qgis tests/unit $(PYTEST_ARGS)

## Benchmark tables (figures go in the issue notes).
bench: setup
	@$(ENV) $(PY) -m bench $(BENCH)

## A plugin zip that QGIS's Plugin Manager installs (build/coverage_planner.zip), made by qgis-plugin-ci.
zip: setup i18n
	@$(ENV) $(PY) scripts/make_zip.py build/coverage_planner.zip

i18n: setup
	@for ts in i18n/*.ts; do lrelease -silent "$$ts" -qm "$${ts%.ts}.qm"; done

lint: setup
	@$(PY) -m ruff check .

sample-farm: setup
	@$(ENV) $(PY) scripts/make_sample_farm.py --out tests/data/sample_farm

clean:
	rm -rf build out .tmp .xdg .qgis .qgis-settings .pytest_cache .hypothesis .ruff_cache
