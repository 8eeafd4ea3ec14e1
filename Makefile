# `make demo` renders the showcase, `make test` runs the whole suite; both create the
# project's virtual environment (.venv) on first use and install what is missing.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
RUN_STAMP := $(VENV)/.installed-run

.PHONY: demo test lint system-deps system-deps-render figures clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	# pyrender, the peer tests/compare/test_conformance_corpus.py renders against, pins
	# PyOpenGL==3.1.0 (2017) in its metadata but runs on the PyOpenGL the dev extra has:
	# installed without its pins, then the dependencies it imports.
	$(BIN)/python -m pip install --quiet --no-deps 'pyrender>=0.1.45'
	$(BIN)/python -m pip install --quiet freetype-py imageio networkx pyglet scipy six
	touch $(STAMP)

# What rendering needs and nothing more (no test, lint or benchmark tools): for `make demo`.
$(RUN_STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e .
	touch $(RUN_STAMP)

system-deps:
	bash scripts/system-deps.sh test

# The demo renders and needs no browser or virtual screen.
system-deps-render:
	bash scripts/system-deps.sh render

demo: $(RUN_STAMP) system-deps-render
	$(BIN)/pyshade render scenes/showcase.toml -o out/showcase.png

# Every image in README.md and docs/, from the commands quoted under it (the speed/accuracy plots
# need the plot and metrics extras: pip install -e '.[plot,metrics]'; the benches take
# about half an hour on a loaded 2-core machine). BENCH_NOTE goes into the bench reports'
# header: say there what else loaded the machine.
BENCH_NOTE ?=
figures: $(STAMP) system-deps
	$(BIN)/pyshade render scenes/showcase.toml -o docs/images/showcase.png
	$(BIN)/pyshade figure shading-comparison -o docs/images/shading-comparison.png
	$(BIN)/pyshade render scenes/textured.toml -o docs/images/textured.png
	$(BIN)/pyshade render scenes/textured.toml -o docs/images/textured-srgb.png --encoding srgb
	$(BIN)/pyshade render scenes/shadows.toml -o docs/images/shadows.png --size 384x288
	$(BIN)/pyshade render scenes/lantern.toml -o docs/images/lantern.png --size 384x288
	$(BIN)/pyshade render scenes/reflections.toml -o docs/images/reflections.png
	$(BIN)/pyshade render scenes/mirror.toml -o docs/images/mirror.png --size 384x288
	$(BIN)/pyshade render scenes/transparency.toml -o docs/images/transparency.png
	$(BIN)/pyshade figure twin-heatmaps -o docs/images/twin-heatmaps.png --size 160x128
	$(BIN)/python scripts/large_coordinates.py --figure docs/images/large-coordinates.png \
		--above docs/records/large-coordinates-before.png
	$(BIN)/pyshade render tests/assets/Duck.glb -o docs/images/model-duck.png --size 256x256 \
		--elevation 15
	$(BIN)/pyshade render tests/assets/link.obj -o docs/images/model-link.png --size 256x256
	$(BIN)/pyshade render tests/assets/reference.ply -o docs/images/model-scan.png \
		--size 256x256 --azimuth 0 --elevation 10
	$(BIN)/pyshade bench scenes/single_directional.toml scenes/materials.toml \
		scenes/showcase.toml scenes/seed_comparison.toml --size 256x256 --note "$(BENCH_NOTE)" \
		--markdown docs/bench.md --csv docs/bench.csv --plot docs/images/speed-vs-error.png
	$(BIN)/pyshade bench scenes/shadows.toml scenes/textured.toml --size 128x96 \
		--note "$(BENCH_NOTE)" --markdown docs/bench-shadows-textures.md \
		--csv docs/bench-shadows-textures.csv \
		--plot docs/images/speed-vs-error-shadows-textures.png

lint: $(STAMP)
	$(BIN)/ruff check pyshade tests benchmarks examples
	$(BIN)/mypy

test: lint system-deps
	$(BIN)/python -m pytest -q

clean:
	rm -rf $(VENV) out test-artifacts .pytest_cache .mypy_cache .ruff_cache
