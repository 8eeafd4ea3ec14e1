# `make demo` renders the showcase, `make test` runs the whole suite; both create the
# project's virtual environment (.venv) on first use and install what is missing.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint system-deps clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

system-deps:
	bash scripts/system-deps.sh

demo: $(STAMP) system-deps
	$(BIN)/pyshade render scenes/showcase.toml -o out/showcase.png

lint: $(STAMP)
	$(BIN)/ruff check pyshade tests benchmarks examples
	$(BIN)/mypy

test: lint system-deps
	$(BIN)/python -m pytest -q

clean:
	rm -rf $(VENV) out test-artifacts .pytest_cache .mypy_cache .ruff_cache
