# Entry points for a fresh Debian machine (Python 3.11, root, maybe no display):
#   make run   set up and open the example project in AFC Studio
#   make test  set up and run the whole test suite (Qt offscreen) and every static check
#   make quick the tests without the wall-clock ones (pytest -m "not slow") and the checks
#   make fuzz  the long fuzz: 10,000 mutated projects, 10,000 studies, calibrations and scheduler
#              addresses, 2,500 catalog CSVs, 10,000 measured files, 1,000 damaged stores
#   make lock  requirements/lock.txt after a change to pyproject.toml (keeps the locked versions)
#   make lock-upgrade  the lock at today's newest versions (after make upgrade-check passed)
#   make upgrade-check  the newest versions in a throw-away venv against the quick suite
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
EXAMPLE := resources/examples/sgz1000-2000.afc
# Every dependency (runtime, test, lint, bundle, build backend) at an exact version with its
# hashes: what setup, CI and the tests install. pyproject.toml keeps the lower bounds.
LOCK := requirements/lock.txt
LOCK_COMPILE = pyproject.toml requirements/build.in --extra test --extra bundle --generate-hashes \
  --python-version 3.11 --custom-compile-command "make lock"
# The suite on every core; the wall-clock tests (marker slow) after it, alone on the machine.
XDIST := -n auto --dist loadgroup

.PHONY: run test quick lint bench validate setup sysdeps displaydeps bundle fuzz warm lock lock-upgrade upgrade-check

# The packages mypy checks (strict per pyproject.toml); the rest is typed loosely.
TYPED := afc_studio/project afc_studio/engine afc_studio/evaluate afc_studio/calibrate afc_studio/study afc_studio/monitor

setup: $(VENV)/.stamp-installed

# Qt needs a few shared libraries even offscreen; install them only when missing.
sysdeps:
	@if ! ldconfig -p | grep -q 'libEGL.so.1' || ! ldconfig -p | grep -q 'libxkbcommon.so.0' \
	   || ! ldconfig -p | grep -q 'libfontconfig.so.1' || ! ldconfig -p | grep -q 'libdbus-1.so.3'; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	      libegl1 libgl1 libxkbcommon0 libfontconfig1 libdbus-1-3 libglib2.0-0 >/dev/null; \
	  else echo "Install the Qt runtime libraries (libegl1 libgl1 libxkbcommon0 libfontconfig1 libdbus-1-3)"; fi; \
	fi

# Installs exactly the lock (hash-checked, nothing resolved), then the project itself without
# its dependencies; pip check proves the lock satisfies what pyproject.toml asks for.
$(VENV)/.stamp-installed: $(LOCK) pyproject.toml
	$(MAKE) sysdeps
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --require-hashes --no-deps -r $(LOCK)
	$(BIN)/pip install -q --no-deps --no-build-isolation -e .
	$(BIN)/pip check
	$(MAKE) warm
	touch $@

# The libraries Qt's xcb platform (a real display) loads, found missing by ldd on the plugin
# itself; installed as root, named otherwise (afc_studio/qt/platform_check.py, which the app
# also runs before it starts Qt).
displaydeps: setup
	@$(BIN)/python -m afc_studio.qt.platform_check --install

lock:
	$(BIN)/uv pip compile -q $(LOCK_COMPILE) -o $(LOCK)

lock-upgrade:
	$(BIN)/uv pip compile -q --upgrade $(LOCK_COMPILE) -o $(LOCK)

# The newest release of everything in .venv-upgrade (thrown away first), the static checks and
# the quick suite; it ends naming each package whose version differs from the lock.
upgrade-check:
	bash requirements/upgrade-check.sh

# The engine compiled ahead for this machine, stored with the installation (afc_studio/_compiled):
# a new data folder's first run loads it instead of compiling (afc_studio/engine/cache.py).
warm:
	$(BIN)/afc-studio warm --install

run: setup displaydeps
	$(BIN)/afc-studio $(EXAMPLE)

# The static checks first: they fail fast. Then the suite in parallel, then the wall-clock
# tests on an otherwise idle machine (a loaded one is what they measure against). The bundle
# those test (PyInstaller, mostly one core for two minutes) is built meanwhile, beside the
# checks and the suite, and its log kept in build/; the slow tests reuse it (--if-stale).
# It builds at low priority: the single-core checks leave it a core, and it fills the suite's
# idle moments (tests waiting on servers, subprocesses, the last worker's tail) without
# taking time from the suite's workers, whose replay and interrupt tests keep real time.
BUNDLE_LOG := build/bundle-build.log
test: setup
	@mkdir -p build
	@( nice -n 10 $(BIN)/python packaging/build.py --if-stale > $(BUNDLE_LOG) 2>&1 || \
	   echo "the bundle's build failed: $(BUNDLE_LOG); the slow tests build it again" ) & \
	$(MAKE) --no-print-directory lint && \
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q $(XDIST) -m "not slow"; \
	status=$$?; wait; exit $$status
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q -m slow

quick: lint
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q $(XDIST) -m "not slow"

# Style, types and the import contracts (pyproject.toml [tool.importlinter]).
lint: setup
	$(BIN)/ruff check afc_studio tests benchmarks
	$(BIN)/mypy $(TYPED)
	$(BIN)/lint-imports

# Projects in-process through the loader and the simulation the command line uses (60 s limit
# per case), then the catalog CSV property under its long profile; each prints its counts.
FUZZ_PROJECTS ?= 10000
fuzz: setup
	QT_QPA_PLATFORM=offscreen $(BIN)/python tests/project/fuzz_projects.py $(FUZZ_PROJECTS)
	QT_QPA_PLATFORM=offscreen $(BIN)/python tests/study/fuzz_runs.py $(FUZZ_RUNS)
	QT_QPA_PLATFORM=offscreen $(BIN)/python -m pytest -q -p no:cacheprovider --hypothesis-profile=fuzz \
	  --hypothesis-show-statistics tests/catalog/test_catalog_csv_fuzz.py
	QT_QPA_PLATFORM=offscreen $(BIN)/python -W ignore tests/calibrate/fuzz_files.py 10000 1000

bench: setup
	$(BIN)/python benchmarks/bench_engine.py

# The example against the paper's published figures: rewrites the table in docs/validation.md.
validate: setup
	$(BIN)/python -m afc_studio.calibrate.validation --write docs/validation.md

# The frozen one-folder application in dist/afc-studio (PyInstaller's work files in build/).
bundle: setup
	$(BIN)/python packaging/build.py
