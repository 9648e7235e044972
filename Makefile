# Thin wrapper over CMake: the README's two commands, each working alone on a fresh machine.
# SANITIZE=address,undefined (or thread): a sanitizer build in a tree of its own.
SANITIZE ?=
comma := ,
BUILD ?= $(if $(SANITIZE),build-sanitize-$(subst $(comma),-,$(SANITIZE)),build)
JOBS ?= $(shell nproc)
SCENARIO ?= scenarios/paper.yaml
DEMO_OUT ?= out/demo
DEMO_SEEDS ?= 1-30
# Sixteen UAVs per learner fly side by side (one Q-table each), so the 60 learners of the
# demo need 16 times fewer lockstep ticks; the single-UAV run is --parallel-envs 1.
DEMO_PARALLEL_ENVS ?= 16
# The demo records into this run file (the default selection, about 51 MB; add
# --record-topics all to the launch for every topic, about 0.95 GB); RECORD= skips it.
RECORD ?= $(DEMO_OUT)/run.db

# The in-process unit tests under AddressSanitizer and UndefinedBehaviorSanitizer (CI).
UNIT_TESTS = common_test cellular_channel_test sim_world_test planner_test learner_test results_test \
             experiment_test mission_test federated_test fleet_learning_test \
             recorder_test viz_render_test architecture_test gym_env_test

# The threaded parts under ThreadSanitizer: the experiment runner's worker threads, the
# recorder's DDS threads and main loop and its storing thread, the launcher's watch fed by
# DDS threads, a federation's learners on threads (CI).
THREAD_TESTS = experiment_test recorder_node_test launcher_test recorder_test federated_test

# The libFuzzer targets (fuzz/), built with clang in a tree of their own.
FUZZ_BUILD = build-fuzz
FUZZ_SECONDS ?= 600

.PHONY: all deps configure build test demo bench clean format sanitize-unit sanitize-thread \
        fuzz-build fuzz \
        fuzz-corpus

all: build

deps:
	bash scripts/install-deps.sh

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKYROUTE_SANITIZE=$(SANITIZE)

configure: $(BUILD)/build.ninja

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

# Fast DDS 2.9 as Debian builds it deletes an RTPSReader through a pointer of the wrong
# size (ASan's new-delete-type-mismatch in RTPSReader::~RTPSReader, in every DDS process
# at exit): the whole-suite ASan run turns that one check off, and only there.
SANITIZER_ENV = $(if $(findstring address,$(SANITIZE)),ASAN_OPTIONS=new_delete_type_mismatch=0,)

test: build
	cd $(BUILD) && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS)

demo: build
	rm -rf $(DEMO_OUT)
	$(BUILD)/bin/skyroute launch $(SCENARIO) --algo qlearning,sarsa,optimal --seeds $(DEMO_SEEDS) \
	  --parallel-envs $(DEMO_PARALLEL_ENVS) --out $(DEMO_OUT) $(if $(RECORD),--record $(RECORD),--figures $(DEMO_OUT)/figures)
	$(if $(RECORD),$(BUILD)/bin/skyroute info $(RECORD))
	$(if $(RECORD),$(BUILD)/bin/skyroute render $(RECORD) --out $(DEMO_OUT)/figures)
	$(BUILD)/bin/skyroute export $(or $(RECORD),$(DEMO_OUT)) --algo optimal --all --out $(DEMO_OUT)/optimal
	$(BUILD)/bin/skyroute export $(or $(RECORD),$(DEMO_OUT)) --algo best --all --out $(DEMO_OUT)/best_learned

bench: build
	$(BUILD)/bin/bench_training --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --benchmark_enable_random_interleaving=true
	bash bench/bench_handover_reward.sh $(BUILD) 5
	$(BUILD)/bin/bench_codec
	$(BUILD)/bin/bench_lockstep --steps 5000 --secure
	$(BUILD)/bin/bench_render --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(BUILD)/bin/bench_tower_list --rows 2000000 --repetitions 5
	$(BUILD)/bin/bench_optimum
	$(BUILD)/bin/bench_city_scale
	$(BUILD)/bin/bench_learners
	$(BUILD)/bin/bench_federated --rules minimum,visit_weighted --learners 1,2,4,8
	$(BUILD)/bin/bench_federated --rules minimum,visit_weighted --learners 1,2,4,8 --round-steps 50
	$(BUILD)/bin/bench_federated --rules minimum --learners 1,2,4,8 --round-steps 50 --spread
	$(BUILD)/bin/bench_federated --map paper --learners 5 --poisoned 1 \
	  --rules fedavg,visit_weighted,trimmed_mean,median,minimum
	$(BUILD)/bin/bench_generalisation --scenario tests/data/small.yaml --missions-per-learner 6 \
	  --held-out 8 --episodes 1000 --round-episodes 10 --min-trip-m 500
	$(BUILD)/bin/bench_generalisation --scenario tests/data/small.yaml --missions-per-learner 2 \
	  --held-out 10 --episodes 1000 --round-episodes 10 --min-trip-m 750
	$(BUILD)/bin/bench_generalisation --seeds 1
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 10 --header
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 30
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 100
	$(BUILD)/bin/bench_fleet --map 10000:50 --uavs 100
	$(BUILD)/bin/bench_fleet --map 40000:50 --uavs 100
	$(BUILD)/bin/bench_fleet --map 40000:50 --uavs 300 --skip-independent
	$(BUILD)/bin/bench_fleet --map 40000:50 --uavs 1000 --skip-independent
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 10 --interference --header
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 30 --interference
	$(BUILD)/bin/bench_fleet --map 20000:100 --uavs 100 --interference
	$(BUILD)/bin/bench_fleet_flight --map 20000:100 --uavs 100 --worlds 1,2 --header
	$(BUILD)/bin/bench_fleet_flight --map 40000:50 --uavs 1000 --heard-sites 32 --repetitions 1 \
	  --worlds 1,2
	PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/bench_python_envs.py --bin $(BUILD)/bin --header

sanitize-unit: deps
	cmake -S . -B build-sanitize-unit -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSKYROUTE_SANITIZE=address,undefined
	cmake --build build-sanitize-unit -j $(JOBS) --target $(UNIT_TESTS)
	set -e; for t in $(UNIT_TESTS); do \
	  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 build-sanitize-unit/bin/$$t \
	    --gtest_brief=1; done

sanitize-thread: deps
	cmake -S . -B build-sanitize-thread -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSKYROUTE_SANITIZE=thread
	cmake --build build-sanitize-thread -j $(JOBS) --target $(THREAD_TESTS)
	set -e; for t in $(THREAD_TESTS); do \
	  TSAN_OPTIONS="halt_on_error=1 suppressions=$(CURDIR)/scripts/tsan.supp" \
	    build-sanitize-thread/bin/$$t --gtest_brief=1; done

fuzz-build: deps
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSKYROUTE_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_targets

# Every target for FUZZ_SECONDS (default 10 minutes), JOBS at a time.
fuzz: fuzz-build
	bash scripts/fuzz.sh run $(FUZZ_BUILD) $(FUZZ_SECONDS) $(JOBS)

# Every checked-in input through its target once (CI).
fuzz-corpus: fuzz-build
	bash scripts/fuzz.sh corpus $(FUZZ_BUILD)

clean:
	rm -rf $(BUILD)

format:
	git ls-files '*.h' '*.cc' | xargs clang-format -i
