# Thin front door to CMake/CTest. Every target installs what is missing first.
BUILD    ?= build
TYPE     ?= Release
JOBS     ?= $(shell nproc)
PROFILE  ?= quick
PYTHON   := /usr/bin/python3
CMAKE_FLAGS ?=
CASES    := $(notdir $(patsubst %/check.cpp,%,$(wildcard validation/*/check.cpp)))

.PHONY: deps build debug test validate bench bench-accuracy stress demo figures clean \
        reproduce-chapter3 reproduce-chapter4 reproduce-chapter5 reproduce-chapter6 \
        reproduce-chapter6-contact reproduce-chapter6-attribution archive-chapter6 reproduce-chapter4-resolution archive-chapter4-resolution \
        figures-chapter4 figures-chapter5 figures-chapter6

deps:
	@bash .ci/deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(TYPE) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

debug:
	$(MAKE) build BUILD=build-debug TYPE=Debug

test: build
	ctest --test-dir $(BUILD) -L 'unit|quick' --output-on-failure -j $(JOBS)

validate: build
	@mkdir -p results/validation
	@rc=0; for c in $(CASES); do echo "== validate $$c"; \
	  $(BUILD)/validation/validate_$$c --out results/validation > results/validation/$$c.log 2>&1 \
	    || { rc=1; echo "   FAILED (see results/validation/$$c.log)"; }; done; \
	$(BUILD)/validation/summarize_validation results/validation $(CASES) || rc=1; \
	$(PYTHON) paper-figures/validation_error_vs_time.py results/validation/summary.csv || true; exit $$rc

bench: build
	@bash .ci/deps.sh bench
	cmake -S . -B $(BUILD) -DBIOFSI_WITH_PALABOS_BENCH=ON >/dev/null
	cmake --build $(BUILD) -j $(JOBS)
	bash validation/bench/run.sh $(BUILD) results/bench $(LAMMPS)

# The accuracy-cost benchmark alone (make bench runs it as its step 5): builds only its two
# programs; ACCURACY_FULL=1 for the full sweep (validation/bench/accuracy.sh).
bench-accuracy: deps $(BUILD)/CMakeCache.txt
	@bash .ci/deps.sh bench
	cmake -S . -B $(BUILD) -DBIOFSI_WITH_PALABOS_BENCH=ON >/dev/null
	cmake --build $(BUILD) -j $(JOBS) --target biofsi_bench_accuracy biofsi_bench_palabos_accuracy
	bash validation/bench/accuracy.sh $(BUILD) results/bench

stress: build
	$(BUILD)/validation/stress/biofsi_stress results/stress
	$(BUILD)/validation/stress/biofsi_filament_stress results/stress
	$(PYTHON) paper-figures/stability_map.py results/stress/stability.csv

# The demo installs and builds only what it needs: the biofsi program, not the tests and validations.
demo:
	@bash .ci/deps.sh demo
	@$(MAKE) --no-print-directory $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target biofsi
	bash reproductions/demo.sh $(BUILD)

# Every figure that results/ and the committed run archives can give (paper-figures/make_all.py);
# the reports go beside the figures, the committed ones stay (figures-chapterN rewrites those).
figures:
	$(PYTHON) paper-figures/make_all.py results

reproduce-chapter3 reproduce-chapter4 reproduce-chapter5 reproduce-chapter6: build
	bash reproductions/$(subst reproduce-,,$@)/run.sh $(BUILD) $(PROFILE)

# The chapter 4 baseline at 10, 15 and 20 cells per cilium length (reproductions/chapter4/resolution);
# archive-chapter4-resolution copies its finished runs' tables into the committed archive.
reproduce-chapter4-resolution: build
	bash reproductions/reproduce_sweep.sh 4 $(BUILD) $(PROFILE) resolution

archive-chapter4-resolution:
	$(PYTHON) paper-figures/chapter4_resolution.py results/chapter4/resolution/$(PROFILE) reproductions/chapter4/resolution/REPORT.md --archive

# The cell-wall contact model's effect on the bonds (reproductions/chapter6/contact).
reproduce-chapter6-contact: build
	bash reproductions/reproduce_sweep.sh 6 $(BUILD) $(PROFILE) contact

# Which input moves each differing chapter 6 row (reproductions/chapter6/attribution).
reproduce-chapter6-attribution: build
	bash reproductions/reproduce_sweep.sh 6 $(BUILD) $(PROFILE) attribution

# Copy the ended chapter 6 runs' tables into reproductions/chapter6/runs/$(PROFILE) (committed:
# the report of a fresh clone keeps them; paper-figures/archive_ctc_runs.py). STUDY=contact or
# STUDY=attribution archives a side study's runs into reproductions/chapter6/STUDY/runs/$(PROFILE).
archive-chapter6:
	$(PYTHON) paper-figures/archive_ctc_runs.py results/chapter6/$(if $(STUDY),$(STUDY)/)$(PROFILE)

# Redraw the figures, comparison table and report of a finished (or partial) sweep.
figures-chapter4 figures-chapter5 figures-chapter6:
	$(PYTHON) paper-figures/$(subst figures-,,$@).py results/$(subst figures-,,$@)/$(PROFILE) reproductions/$(subst figures-,,$@)/REPORT.md

clean:
	rm -rf $(BUILD) build-debug
