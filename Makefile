# Two commands on a fresh machine: `make demo` (main job) and `make test`.
PY      ?= python3
VENV    ?= .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
export JAX_ENABLE_X64 := 1
# Persistent JAX compilation cache, shared by every checkout: rollouts compile once per machine.
export JAX_COMPILATION_CACHE_DIR ?= $(HOME)/.cache/legopt/jax

# The report test opens pages in Debian's Chromium (headless, driven by Playwright)
CHROMIUM := /usr/bin/chromium
SUDO    := $(shell [ "$$(id -u)" -ne 0 ] && command -v sudo)
DEMO    := out/demo/femur-smav

.PHONY: demo test test-slow setup lock clean

# Installs are pinned: requirements.lock holds the exact versions (and hashes) CI tested, for every
# platform; `make lock` refreshes it from pyproject.toml's ranges (which stay for library users).
UV      := uv==0.13.15

$(STAMP): pyproject.toml requirements.lock
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q $(UV)
	$(BIN)/uv pip install -q --python $(BIN)/python --require-hashes -r requirements.lock
	$(BIN)/uv pip install -q --python $(BIN)/python --no-deps --no-build-isolation -e .
	touch $(STAMP)

setup: $(STAMP)

# The newest versions pyproject.toml admits (with the build backend), resolved for every platform.
lock: $(STAMP)
	printf 'setuptools>=68\nwheel\n' | $(BIN)/uv pip compile -q pyproject.toml - --extra test --universal \
		--python-version 3.11 --upgrade --generate-hashes --custom-compile-command "make lock" -o requirements.lock

$(CHROMIUM):
	$(SUDO) apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq chromium >/dev/null

# The main job on a small real problem: the Dog V2 femur study for SMAV (examples/femur-smav.toml),
# validated in MuJoCo, as an HTML report. A second `make demo` resumes (or reuses) the run.
demo: $(STAMP)
	@if [ -f $(DEMO)/config.json ]; then $(BIN)/legopt optimize --out $(DEMO) --resume --progress always; \
	else $(BIN)/legopt optimize --config examples/femur-smav.toml --progress always; fi
	$(BIN)/legopt report $(DEMO) --out out/demo/report --progress always
	@echo "open $(abspath out/demo/report/index.html) in a browser"

# Test processes (pytest-xdist): one per core, at most 4 (each holds ~2 GB of compiled rollouts). A test
# file runs in one process, so a module's fixtures are made once; the compile cache is shared; the
# files go out longest first (tests/conftest.py), not by their number of tests. The log ends with the
# 25 slowest tests (where the suite's time goes, on the machine that ran it).
WORKERS ?= $(shell n=$$(nproc 2>/dev/null || echo 1); [ $$n -gt 4 ] && n=4; echo $$n)
PYTEST  := $(BIN)/python -m pytest -q -n $(WORKERS) --dist loadfile --no-loadscope-reorder --durations=25

test: $(STAMP) $(CHROMIUM)
	$(PYTEST) -m "not slow"

# Full 508-step horizons of every Table II design (minutes); CI runs their reduced form.
test-slow: $(STAMP) $(CHROMIUM)
	$(PYTEST) -m slow

clean:
	rm -rf $(VENV) .cache out
