# twst — see README.md.  `make` does everything on a fresh machine; `make test` checks it.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PY     := $(BIN)/python
STAMP  := $(VENV)/.twst-installed
export PYTHONHASHSEED := 0

CC      ?= cc
CFLAGS_STRICT := -std=c99 -O3 -Wall -Wextra -Wpedantic -Werror
GEN_C   := generated/c/twst.c generated/c/twst.h
RUNTIME := $(shell find twst -name '*.py' -o -name '*.toml') $(wildcard generated/*.json generated/casadi/*.casadi)
REPORT  := build/report

.PHONY: all venv derive check build test bench report clean

## the main job on the paper's parameters: verify, build, write the report
all: $(STAMP) build
	$(BIN)/twst check
	@mkdir -p build
	$(BIN)/twst report --params paper --out $(REPORT)
	@echo
	@echo "report: $(abspath $(REPORT))/index.html"
	@$(BIN)/twst summary --params paper

$(BIN)/pip:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip

$(VENV)/.deps: requirements/dev.txt requirements/derive.txt | $(BIN)/pip
	$(BIN)/pip install --quiet -r requirements/dev.txt
	touch $@

# the runtime package, with the generated C compiled in by cffi
$(STAMP): $(VENV)/.deps pyproject.toml setup.py $(GEN_C) generated/c/twst_cdef.h $(RUNTIME)
	$(BIN)/pip install --quiet --no-build-isolation --no-deps .
	touch $@

venv: $(STAMP)

## regenerate generated/ from derive/ (byte for byte reproducible)
derive: $(VENV)/.deps
	$(PY) -m derive generate

## derive and verify against the paper, print the verdicts
check: $(VENV)/.deps
	$(PY) -m derive check

## shared and static library + pkg-config file under build/
build: build/libtwst.so build/libtwst.a build/twst.pc build/include/twst.h

build/twst.o: $(GEN_C)
	@mkdir -p build
	$(CC) $(CFLAGS_STRICT) -fPIC -c generated/c/twst.c -o $@

build/libtwst.so: build/twst.o
	$(CC) -shared -o $@ $< -lm

build/libtwst.a: build/twst.o
	ar rcs $@ $<

build/include/twst.h: generated/c/twst.h
	@mkdir -p build/include
	cp $< $@

build/twst.pc: Makefile
	@mkdir -p build
	printf 'prefix=%s\nlibdir=$${prefix}\nincludedir=$${prefix}/include\n\nName: twst\nDescription: TWST vibration models, generated C\nVersion: 0.1.0\nLibs: -L$${libdir} -ltwst -lm\nCflags: -I$${includedir}\n' "$(abspath build)" > $@

report: $(STAMP)
	@mkdir -p build
	$(BIN)/twst report --params paper --out $(REPORT)

test: $(STAMP) build
	$(BIN)/pytest -q

bench: $(STAMP) build
	$(PY) bench/bench.py

clean:
	rm -rf build .pytest_cache
