# bladesail: the two newcomer commands and the developer chores.
#   make demo   install what is missing, build, run the main job on the bundled data
#   make test   install what is missing, build, run the whole test suite
# Other targets: build, test-slow (the long example studies), test-browser (the report in
# headless Chromium), regress (the regression studies against their stored baselines,
# docs/regression.md), sanitize (ASan+UBSan test run), fuzz / fuzz-ci (libFuzzer harnesses),
# docs, format, bench, deps, clean.

BUILD    ?= build/release
CHECK    ?= build/check
# Seconds per fuzz harness: `make fuzz` (long) and `make fuzz-ci` (the CI stage).
FUZZ_SECONDS    ?= 600
FUZZ_CI_SECONDS ?= 20
RESULTS  ?= results/demo
JOBS     ?= $(shell nproc)
BIN       = $(BUILD)/bin/bladesail

# Debian packages the build and the demo need (see cmake/Dependencies.cmake).
PACKAGES = cmake make g++ pkg-config libeigen3-dev nlohmann-json3-dev libnlopt-cxx-dev \
           coinor-libipopt-dev libsuitesparse-dev libcli11-dev libsqlite3-dev libgtest-dev \
           libbenchmark-dev gnuplot-nox libxxhash-dev libpagmo-dev zlib1g-dev

# The browser test renders a report in headless Chromium (tests/browser).
BROWSER_PACKAGES = chromium

# The fuzz build needs clang with its libFuzzer runtime and OpenMP (tests/fuzz).
FUZZ_PACKAGES = clang libclang-rt-dev libomp-dev

.PHONY: demo test test-slow test-browser regress build configure deps fuzz-deps check-build sanitize fuzz fuzz-ci docs format \
        bench clean

# Installs whichever of $(1) is missing (apt-get update first, only when needed).
define install_missing
	@missing=$$(for p in $(1); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null \
	  | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing missing Debian packages:" $$missing; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	else echo "All Debian packages present."; fi
endef

deps:
	$(call install_missing,$(PACKAGES))

fuzz-deps: deps
	$(call install_missing,$(FUZZ_PACKAGES))

# The benchmarks are built by `make bench` only (no test runs them).
configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DBLADESAIL_BUILD_BENCHMARKS=OFF

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Leaves out the labels `slow`, `regress` (the fast regression study runs:
# cli.regress_flap_damper_fast) and `browser` (make test-browser).
test: build
	cd $(BUILD) && ctest -LE 'slow|regress|browser' --output-on-failure -j $(JOBS)

# The report rendered by headless Chromium (installed if missing; label `browser`).
test-browser: build
	$(call install_missing,$(BROWSER_PACKAGES))
	cd $(BUILD) && ctest -L browser --output-on-failure

# The long tests the default test command leaves out (label `slow`: the example studies).
test-slow: build
	cd $(BUILD) && ctest -L slow --output-on-failure

# Every regression study (the ctest label `regress` and the fast one) with its pass/fail table;
# the table is also written to results/regress/regress.json and regress.csv.
regress: build
	$(BIN) regress studies/regression --threads $(JOBS) --out results/regress

demo: build
	@rm -rf $(RESULTS) && mkdir -p $(RESULTS)
	$(BIN) validate --json data/rotors/*.json data/verification/*.json studies/examples/*.json \
	  > $(RESULTS)/validate.json
	@echo "All bundled inputs are valid (report: $(RESULTS)/validate.json)."
	$(BIN) modal data/rotors/h46.json --speeds-pct 0,10,20,30,40,50,60,70,80,90,100,110,120 \
	  --out $(RESULTS)/h46_fan_diagram > $(RESULTS)/h46_fan_diagram.txt
	@echo "H-46 fan diagram: $(RESULTS)/h46_fan_diagram.txt, plot $(RESULTS)/h46_fan_diagram/fan.svg"
	$(BIN) run studies/examples/h46_engage_linear.json --out $(RESULTS)/h46_engage_linear --threads $(JOBS)
	$(BIN) run studies/examples/h46_engage_torque.json --out $(RESULTS)/h46_engage_torque --threads $(JOBS)
	$(BIN) run studies/examples/gimbal_engage_uncontrolled.json --out $(RESULTS)/gimbal_engage_uncontrolled
	$(BIN) run studies/examples/gimbal_engage_lqr.json --out $(RESULTS)/gimbal_engage_lqr
	@echo "H-46 engagement plots: $(RESULTS)/h46_engage_linear/tip_vs_time.svg, hinge_angles.svg, ..."
	@echo "Gimballed rotor, gimbal tilt without and with the swashplate LQR:"
	@echo "  $(RESULTS)/gimbal_engage_uncontrolled/metrics.json, $(RESULTS)/gimbal_engage_lqr/metrics.json (hub, control)"
	@echo "  plots: $(RESULTS)/gimbal_engage_uncontrolled/hub_tilt.svg, $(RESULTS)/gimbal_engage_lqr/hub_tilt.svg"
	$(BIN) shol studies/examples/shol_h46_benchmark.json --out $(RESULTS)/shol_h46_frigate --threads $(JOBS)
	$(BIN) study studies/examples/study_spoiler.json --out $(RESULTS)/study_spoiler --threads $(JOBS)
	$(BIN) study studies/examples/pareto_spoiler_torque.json --out $(RESULTS)/pareto_spoiler_torque \
	  --threads $(JOBS)
	$(BIN) report $(RESULTS) --out $(RESULTS)/report.html
	@echo "Results are in $(RESULTS)/ (SHOL plot: $(RESULTS)/shol_h46_frigate/shol.svg; design study:"
	@echo "  $(RESULTS)/study_spoiler/summary.txt, optimum.json, cases.svg: baseline vs optimum per case;"
	@echo "  Pareto front: $(RESULTS)/pareto_spoiler_torque/pareto.svg, pareto.csv, summary.txt)"
	@echo "All of it in one page: $(RESULTS)/report.html (open it in a browser; plots and their"
	@echo "  scripts in $(RESULTS)/report_files/)"

# The long physics tests that `make sanitize` leaves out: each runs the same code as a shorter
# sibling that it keeps (the modal-space periodic starts, the other transients), and together they
# took 334 s of its 352 s under gcc's ASan (measured 2026-12-23); `make test` runs them all in Release.
ASAN_SKIP := PeriodicStartsAtLowRotorSpeedSettleInFullSpace
ASAN_SKIP := $(ASAN_SKIP)|JacobiIntegralIsConservedAtConstantRotorSpeed
ASAN_SKIP := $(ASAN_SKIP)|CobylaOnTheWorstCaseAndIpoptOnTheEpigraphAgree
ASAN_SKIP := $(ASAN_SKIP)|HubAndLaggingBladeOscillateAtTheCoupledFrequency
ASAN_SKIP := $(ASAN_SKIP)|DefaultModalSpaceAgreesWithTheFullSpaceAndImpactsMeanTheSame

# One clang build serves the sanitizer tests and the fuzz harnesses (CI compiles the tree once
# for both stages): ASan + UBSan, libFuzzer's coverage instrumentation in every library
# (BLADESAIL_FUZZ), assertions on, -O1 with frame pointers and line tables only (-g1: reports
# keep functions, files and lines, and the build is quicker).
check-build: fuzz-deps
	cmake -S . -B $(CHECK) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DBLADESAIL_BUILD_BENCHMARKS=OFF -DBLADESAIL_FUZZ=ON
	cmake --build $(CHECK) -j $(JOBS)

# The unit, verification and cli tests (not the bundled examples, not ASAN_SKIP) once more under
# AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: check-build
	cd $(CHECK) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest -LE 'slow|examples|regress|browser' -E '$(ASAN_SKIP)' --output-on-failure -j $(JOBS)

# libFuzzer harnesses (tests/fuzz, docs/validation/fuzzing.md) of that build: every harness for
# FUZZ_SECONDS (default 10 min each), the corpora kept in $(CHECK)/fuzz-corpus.
fuzz: check-build
	FUZZ_JOBS=$(JOBS) tests/fuzz/run_all.sh $(CHECK) $(FUZZ_SECONDS)

# The bounded CI stage: every harness for FUZZ_CI_SECONDS.
fuzz-ci: check-build
	FUZZ_JOBS=$(JOBS) tests/fuzz/run_all.sh $(CHECK) $(FUZZ_CI_SECONDS)

# The generated key tables of docs/file-formats.md, and the pictures of README.md and
# docs/tutorial.md (docs/images), drawn by the program from bundled examples.
PICTURES = build/docs-pictures
docs: build
	$(BUILD)/bin/bladesail_docs docs/file-formats.md
	rm -rf $(PICTURES) && mkdir -p docs/images
	$(BIN) run studies/examples/h46_engage_linear.json --out $(PICTURES)/engage
	$(BIN) shol studies/examples/shol_h46_resupply_spot1.json --out $(PICTURES)/shol --threads $(JOBS)
	$(BIN) study studies/examples/study_spoiler.json --out $(PICTURES)/study --threads $(JOBS)
	cp $(PICTURES)/engage/tip_vs_time.svg docs/images/tutorial_tip_vs_time.svg
	cp $(PICTURES)/engage/hinge_angles.svg docs/images/tutorial_hinge_angles.svg
	cp $(PICTURES)/shol/shol.svg docs/images/tutorial_shol.svg
	cp $(PICTURES)/study/convergence.svg docs/images/tutorial_convergence.svg
	cp $(PICTURES)/study/cases.svg docs/images/tutorial_cases.svg

format:
	find src optim tests -name '*.cpp' -o -name '*.hpp' | xargs clang-format -i

bench: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DBLADESAIL_BUILD_BENCHMARKS=ON
	cmake --build $(BUILD) -j $(JOBS) --target bladesail_bench
	$(BUILD)/tests/bladesail_bench

clean:
	rm -rf $(BUILD) $(CHECK) results
