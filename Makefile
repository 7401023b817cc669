# The two commands of the README: `make demo` and `make test`. Each sets up what it needs.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# WeasyPrint's libraries (HarfBuzz subsetting makes PDFs fast and reproducible), a font.
RUNTIME_PACKAGES := libpango-1.0-0 libpangoft2-1.0-0 libharfbuzz-subset0 fonts-dejavu-core
# The tests also open datasheets in a real browser and look at PDF pages, and draw
# figures of a motor named in Chinese (a small font that has its characters, fc-list).
TEST_PACKAGES := $(RUNTIME_PACKAGES) chromium poppler-utils git fonts-wqy-microhei fontconfig

.PHONY: demo test coverage lint constraints system-packages-runtime system-packages-test

# the versions the tests last passed with (see its header), for what is installed and for
# what builds the package, here and in the tests (`python -m build`, pre-commit)
CONSTRAINTS := $(abspath .ci/constraints.txt)
export PIP_CONSTRAINT := $(CONSTRAINTS)
export PIP_BUILD_CONSTRAINT := $(CONSTRAINTS)
PIP_INSTALL := $(BIN)/python -m pip install --quiet

# inertia-calc alone for the demo; its test and lint tools besides for the tests;
# setuptools as well as pip, as `make constraints` has them: venv's own is that of the
# Python's release. Debian ships venv's ensurepip apart (python3.11-venv for its Python
# 3.11), installed here where it is missing.
$(BIN)/.installed: pyproject.toml $(CONSTRAINTS)
	@version=$$($(PYTHON) -c 'import sysconfig; print(sysconfig.get_python_version())') && \
		{ $(PYTHON) -c 'import ensurepip' 2>/dev/null || \
		  sh .ci/system-packages "python$$version-venv"; }
	$(PYTHON) -m venv $(VENV)
	$(PIP_INSTALL) --upgrade pip setuptools
	$(PIP_INSTALL) -e .
	touch $@

$(BIN)/.installed-test: $(BIN)/.installed
	$(PIP_INSTALL) -e '.[test]'
	touch $@

system-packages-runtime:
	@sh .ci/system-packages $(RUNTIME_PACKAGES)

system-packages-test:
	@sh .ci/system-packages $(TEST_PACKAGES)

demo: system-packages-runtime $(BIN)/.installed
	$(BIN)/inertia datasheet motors/hunstig2013.yaml -o out

lint: $(BIN)/.installed-test
	$(BIN)/ruff format --check .
	$(BIN)/ruff check .
	$(BIN)/mypy

# a worker process per core, at most four
PYTEST := $(BIN)/python -m pytest -n auto --maxprocesses=4

test: system-packages-test lint
	$(PYTEST)

# the same tests, measuring the lines and branches of calc/ they run: coverage's tracer
# makes them take about half as long again, so make test leaves it out
coverage: system-packages-test $(BIN)/.installed-test
	$(PYTEST) --cov --cov-report=term

# the newest releases the ranges in pyproject.toml allow, in a venv of their own
constraints: export PIP_CONSTRAINT :=
constraints: export PIP_BUILD_CONSTRAINT :=
constraints:
	set -e; new=$$(mktemp -d); trap 'rm -rf "$$new"' EXIT; $(PYTHON) -m venv $$new; \
	$$new/bin/python -m pip install --quiet --upgrade pip setuptools; \
	$$new/bin/python -m pip install --quiet -e '.[test]'; \
	{ grep '^#' $(CONSTRAINTS); $$new/bin/python -m pip freeze --all --exclude-editable; } \
		> $$new/c.txt; \
	mv $$new/c.txt $(CONSTRAINTS)
