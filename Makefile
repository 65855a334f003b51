# Quick start: `make run` (main experiment) and `make test` (test suite) on a fresh clone.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
EXPERIMENT ?= paper1
ARGS ?=
# make test: pytest-xdist processes, each running whole test files (a file's module fixtures
# are built once), handed out in collection order (tests/conftest.py puts the longest first;
# xdist's default would sort the files by their number of tests); TEST_WORKERS=0 runs the
# tests in this one process.
TEST_WORKERS ?= 2

.PHONY: run test test-slow bench lint clean-venv

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

run: $(STAMP)
	$(PY) -m locomo +experiment=$(EXPERIMENT) $(ARGS)

test: $(STAMP)
	$(PY) -m pytest -n $(TEST_WORKERS) --dist loadfile --no-loadscope-reorder $(ARGS)

test-slow: $(STAMP)
	$(PY) -m pytest -m slow $(ARGS)

bench: $(STAMP)
	$(PY) -m benchmarks $(ARGS)

lint: $(STAMP)
	$(PY) -m ruff check locomo tests benchmarks

clean-venv:
	rm -rf $(VENV)
