# KnowTeam: every target sets up what it needs (scripts/setup.sh is idempotent and quick).
SHELL := /bin/bash
JOBS ?= $(shell nproc)
BUILD := build
CTEST_ARGS ?=

.PHONY: setup build test test-asan test-tsan bench demo studio clean

setup:
	@bash scripts/setup.sh

# Configure once with the release preset, then build incrementally with Ninja.
build: setup
	@if [ ! -f $(BUILD)/build.ninja ]; then cmake --preset release; fi
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

test-asan: setup
	@if [ ! -f $(BUILD)/asan/build.ninja ]; then cmake --preset asan; fi
	@cmake --build $(BUILD)/asan -j $(JOBS)
	@cd $(BUILD)/asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

test-tsan: setup
	@if [ ! -f $(BUILD)/tsan/build.ninja ]; then cmake --preset tsan; fi
	@cmake --build $(BUILD)/tsan -j $(JOBS)
	@cd $(BUILD)/tsan && TSAN_OPTIONS="halt_on_error=1 suppressions=$(CURDIR)/scripts/tsan.supp" ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

# Every benchmark program in build/bin/bench; each prints its table and writes results to build/bench.
bench: build
	@for b in $(BUILD)/bin/bench/*; do echo "== $$b"; "$$b" $(BUILD)/bench || exit 1; done

# The longest real end-to-end paths the project has so far (scripts/demo.sh): the knowledge base,
# the ALICA engine, and a robot taught over the middleware.
demo: build
	@bash scripts/demo.sh $(BUILD)/bin/knowteam

# KnowTeam Studio on a plan folder (PLANS=DIR, default the coffee example); prints its address.
studio: build
	@$(BUILD)/bin/knowteam studio --plans $(or $(PLANS),examples/plans/coffee) --listen 'tcp://127.0.0.1:*'

clean:
	rm -rf $(BUILD)
