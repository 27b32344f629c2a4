# Two commands on a fresh machine: `make demo` (main job) and `make test`.
PY      ?= python3
VENV    ?= .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
export JAX_ENABLE_X64 := 1
# Persistent JAX compilation cache, shared by every checkout: rollouts compile once per machine.
export JAX_COMPILATION_CACHE_DIR ?= $(HOME)/.cache/legopt/jax

.PHONY: demo test test-slow setup clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e '.[test]'
	touch $(STAMP)

setup: $(STAMP)

demo: $(STAMP)
	mkdir -p out
	$(BIN)/legopt export --robot dog-v3 --out out/dog-v3.xml
	$(BIN)/legopt evaluate --robot dog-v3

test: $(STAMP)
	$(BIN)/python -m pytest -q -m "not slow"

# Full 508-step horizons of every Table II design (minutes); CI runs their reduced form.
test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -m slow

clean:
	rm -rf $(VENV) .cache out
