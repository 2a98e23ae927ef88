# bouncing-book: `make book` builds the site, `make test` runs every check.
# Both create the virtual environment first, so each works on a fresh clone.

PYTHON ?= python3.11
# Results are computed once per version of the code and kept here
# (bouncing.diskcache: the comparison registry, the pages' ensembles, sweeps
# and orbit diagrams), so the notebooks of a build and the tests after it
# share one computation and a fresh clone computes everything once.
export BOUNCING_CACHE ?= $(CURDIR)/_build/.bouncing-cache
# matplotlib's font cache per checkout: a cache written by another checkout's
# environment points at its fonts, and every figure then warns on stderr
export MPLCONFIGDIR ?= $(CURDIR)/_build/.matplotlib
# the maps' stores, per checkout too (bouncing.maps.cached_map)
export BOUNCING_MAP_CACHE ?= $(BOUNCING_CACHE)/maps
# OpenBLAS on one thread: the package's matrices are 4x4 (expm, eig, solve in the
# orbit searches), where a second BLAS thread only waits; a 4x4 expm took 2.9 ms
# with OpenBLAS's default threads on this 2-core machine while a kernel ran, and
# 0.1 ms on one. (numba's own threads, NUMBA_NUM_THREADS, are not affected.)
export OPENBLAS_NUM_THREADS ?= 1
# One set of OpenBLAS kernels and numpy loops on every x86-64 machine. OpenBLAS
# picks its kernels by processor (Haswell's on AVX2, SkylakeX's on AVX-512) and
# LAPACK's last bits differ between them; the modal decompositions of the Python
# exact path feed chaotic trajectories, and Beyond's 400 s QR spectra moved by up
# to 10 % between an AMD and an Intel machine (0.346 against 0.308 1/s at
# 1860 N/m). numpy's AVX-512 loops are switched off for the same reason.
export OPENBLAS_CORETYPE ?= Haswell
export NPY_DISABLE_CPU_FEATURES ?= X86_V4 AVX512_ICL AVX512_SPR
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
NOTEBOOKS := $(wildcard book/*.ipynb)

# Fingerprint of everything the notebooks' results depend on besides the
# notebooks themselves; jupyter-cache only watches the notebooks, and Sphinx
# re-reads (so executes) only the pages it sees change, so both are cleared.
FINGERPRINT = $(shell cat $(sort $(wildcard bouncing/*.py bouncing/*/*.py bouncing/*/*/*.py bouncing/book/data/*)) requirements.txt | sha256sum | cut -c1-16)

# numba keeps each compiled kernel in __pycache__ beside its module (cache=True),
# keyed on that module's own source: a kernel that inlines code of another module
# (the sweep's and the Lyapunov kernels' RK4 steps) kept its old machine code when
# only that code changed, and then failed ("NRT_adapt_ndarray_to_python: descr is
# NULL") or could give the old bits. So every cached kernel is dropped when a
# module that defines one changes (each compiles again on first use).
KERNEL_SOURCES = $(shell grep -rlE --include='*.py' '@(njit|jit)' bouncing)
KERNEL_PRINT = $(shell cat $(sort $(KERNEL_SOURCES)) | sha256sum | cut -c1-16)

.PHONY: venv book pdf test lint notebooks lab clean distclean lock mutation kernels

venv: $(STAMP)

# Rebuilt only when the pins or the package metadata change. uv installs the
# pins (the same wheels pip would take): about 70 s on a fresh machine, where
# pip took 130-240 s, since uv fetches, unpacks and compiles in parallel.
UV := uv==0.13.8
$(STAMP): requirements.txt pyproject.toml
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "error: $(PYTHON) not found; run 'make PYTHON=/path/to/python3.11 ...'"; exit 1; }
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade "pip==26.3" "$(UV)"
	@# every module's .pyc is written now (--compile-bytecode): with
	@# PYTHONDONTWRITEBYTECODE set, as on this machine, no import could write it
	@# later, and each process of a build would compile its modules again
	@# (measured: make book 1.5x slower)
	$(BIN)/uv pip install --python $(BIN)/python --quiet --compile-bytecode -r requirements.txt
	$(BIN)/uv pip install --python $(BIN)/python --quiet --no-deps -e .
	touch $(STAMP)

# MathJax is served with the site (not from a CDN), so pages render offline
# and the browser test sees no failed requests. It comes from the npm registry.
# (_vendor/ is copied to the site's root as it is, see html_extra_path.)
MATHJAX := _vendor/mathjax/tex-chtml.js
$(MATHJAX):
	@command -v npm >/dev/null 2>&1 || { echo "error: npm is needed to fetch MathJax"; exit 1; }
	rm -rf _vendor/mathjax /tmp/bouncing-mathjax && mkdir -p /tmp/bouncing-mathjax _vendor
	cd /tmp/bouncing-mathjax && npm pack --silent mathjax@3.2.2 >/dev/null && tar xzf mathjax-3.2.2.tgz
	mv /tmp/bouncing-mathjax/package/es5 _vendor/mathjax

kernels:
	@if [ "$$(cat _build/.kernels 2>/dev/null)" != "$(KERNEL_PRINT)" ]; then \
	  find bouncing -name '*.nbi' -delete -o -name '*.nbc' -delete; \
	  mkdir -p _build && echo "$(KERNEL_PRINT)" > _build/.kernels; fi

book: venv kernels $(MATHJAX)
	@if [ "$$(cat _build/.fingerprint 2>/dev/null)" != "$(FINGERPRINT)" ]; then \
	  echo "bouncing/ or requirements changed: clearing the execution cache"; \
	  rm -rf _build/.jupyter_cache _build/.doctrees; fi
	@# the notebooks run on every core first, into the execution cache, so
	@# Sphinx (which would run them one by one) finds each one executed
	$(BIN)/python book/_execute/parallel.py
	$(BIN)/jupyter-book build . -W -n --keep-going
	@echo "$(FINGERPRINT)" > _build/.fingerprint
	@echo "site: _build/html/index.html"

# The PDF edition, printed from the built site by the system's Chromium
# (book/_pdf/build.py); also copied into the site for its "Download PDF" link.
pdf: venv
	@test -f _build/html/index.html || { echo "error: no built site: run make book first"; exit 1; }
	$(BIN)/python book/_pdf/build.py

# Unit tests and nbval in one run: every notebook is re-executed and each
# text output compared with the committed one. The test files run on every core
# (pytest-xdist), each file whole in one worker so its fixtures are built once
# (the browser tests' page loads, a notebook's kernel); PYTEST_WORKERS=0 runs
# them in this process.
PYTEST_WORKERS ?= auto
test: venv lint kernels
	$(BIN)/python -m pytest -n $(PYTEST_WORKERS) --dist loadfile --nbval --nbval-current-env tests $(NOTEBOOKS)

# Mutation testing of the library's analyses (not part of CI: thousands of
# mutants, each run against the tests that reach the mutated function). The
# modules and their test files are in pyproject.toml's [tool.mutmut]; mutmut
# works in mutants/ and remembers what it has done, so a second run resumes.
# `$(BIN)/mutmut results` lists the survivors, `mutmut show NAME` one of them.
MUTMUT := mutmut==3.8.1
# Resumable across machines: the results committed in tests/mutation_state.json
# are put back first, and saved again when mutmut stops, even when interrupted.
mutation: venv
	$(BIN)/python -m pip install --quiet "$(MUTMUT)"
	$(BIN)/python tests/mutation_state.py restore
	-$(BIN)/mutmut run --max-children $(or $(MUTATION_CHILDREN),2)
	$(BIN)/python tests/mutation_state.py save
	$(BIN)/python tests/mutation_report.py

lint: venv
	$(BIN)/ruff check bouncing tests benchmarks book/_ext book/_pdf book/_execute $(NOTEBOOKS)
	$(BIN)/ruff format --check bouncing tests benchmarks book/_ext book/_pdf book/_execute $(NOTEBOOKS)

# Re-execute the notebooks in place (after a change to bouncing/ that is meant
# to change results), so the committed outputs that nbval compares are current.
notebooks: venv kernels
	$(BIN)/jupyter nbconvert --to notebook --execute --inplace \
	  --ExecutePreprocessor.timeout=900 --ExecutePreprocessor.kernel_name=python3 \
	  --ExecutePreprocessor.record_timing=False \
	  $(NOTEBOOKS)

lab: venv kernels
	$(BIN)/jupyter lab book/

# Regenerate requirements.txt from requirements.in in a throwaway environment.
# Existing pins are kept (so a new dependency does not move numpy or numba and
# with them the results' bits); `make lock UPGRADE=1` re-resolves everything.
lock:
	rm -rf /tmp/bouncing-lock && $(PYTHON) -m venv /tmp/bouncing-lock
	/tmp/bouncing-lock/bin/python -m pip install --quiet --upgrade "pip==26.3"
	/tmp/bouncing-lock/bin/python -m pip install --quiet -r requirements.in \
	  $(if $(UPGRADE),,$(if $(wildcard requirements.txt),-c requirements.txt))
	{ echo "# Pinned for Python 3.11 (generated from requirements.in by \`make lock\`; do not edit by hand)"; \
	  /tmp/bouncing-lock/bin/python -m pip freeze --exclude-editable; } > requirements.txt

clean:
	rm -rf _build .pytest_cache .ruff_cache _vendor mutants
	find . -name __pycache__ -not -path "./$(VENV)/*" -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
