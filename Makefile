# Shardkit: `make demo` and `make test` work on a fresh Debian 12 machine as root.
# Both install what is missing, configure (CMake + Ninja, Release) and build.

BUILD_DIR ?= build
CMAKE_FLAGS ?=
# The one list of Debian packages the project needs to build, test, run its demo and
# its benchmarks (python3-venv holds the peers: trimesh, numpy, pyrender; libosmesa6 is
# pyrender's one-sample path; openexr has exrheader, which a test reads our EXR
# headers back with; slurm-wlm and munge run the job-array test on a local Slurm).
DEBIAN_PACKAGES := build-essential cmake ninja-build pkg-config \
  libcgal-dev libgmp-dev libmpfr-dev libtinygltf-dev nlohmann-json3-dev libstb-dev \
  libdraco-dev libtinyobjloader-dev libopenexr-dev openexr libisal-dev zlib1g-dev libtbb-dev libbullet-dev libbullet-extras-dev libgtest-dev libgmock-dev \
  libmeshoptimizer-dev \
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri \
  blender python3-numpy python3-venv libosmesa6 slurm-wlm munge
# Node runs the glTF-Validator. Debian's nodejs and npm are installed only when no
# node/npm is on the PATH (a machine may have its own Node, which Debian's npm would
# conflict with).
NODE_PACKAGES := $(if $(shell command -v node),,nodejs) $(if $(shell command -v npm),,npm)

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps configure build test demo bench sanitize sweep tsan fuzz clean

all: build

deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES) $(NODE_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi
	@[ -d tests/tools/node_modules/gltf-validator ] || \
	  (echo "Installing the Khronos glTF-Validator (npm)"; cd tests/tools && npm ci --no-audit --no-fund --loglevel=error)

configure: deps
	@[ -f $(BUILD_DIR)/build.ninja ] || cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j2

demo: build
	examples/demo.sh $(BUILD_DIR)

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer, in a build
# folder of its own (docs/robustness.md). intercept_tls_get_addr=0: GCC 12's
# LeakSanitizer otherwise crashes in its exit-time scan of a thread's dynamic TLS once
# Mesa has unloaded a module that had some ("Tracer caught signal 11").
ASAN_OPTIONS_FOR_TESTS := detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0
SANITIZE_DIR ?= build-sanitize
sanitize: deps
	@[ -f $(SANITIZE_DIR)/build.ninja ] || cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHARDKIT_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR)
	ASAN_OPTIONS=$(ASAN_OPTIONS_FOR_TESTS) UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j2

# The corpus sweep: every mesh in ../shared/data/meshes through the sanitizer build's
# fracture, simulate and render (tests/sweep/corpus_sweep.py, docs/robustness.md).
sweep: deps
	@[ -f $(SANITIZE_DIR)/build.ninja ] || cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHARDKIT_SANITIZE=ON $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) --target fracture simulate render
	tests/sweep/corpus_sweep.py $(SANITIZE_DIR) out/sweep

# ThreadSanitizer over the parallel paths: the parallel layer's tests, fracture's and
# the particle engine's any-thread-count tests, and fracture's and simulate's
# determinism tests (every thread count). render is left out: the GL stack under it
# (glvnd, Mesa, LLVM) is not built with TSan, which reports its internals
# (docs/robustness.md).
TSAN_DIR ?= build-tsan
TSAN_TESTS := ^Parallel\.|SameBitsForAnyThreadCount|^Determinism\.(Fracture|Simulate)
tsan: deps
	@[ -f $(TSAN_DIR)/build.ninja ] || cmake -S . -B $(TSAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHARDKIT_TSAN=ON $(CMAKE_FLAGS)
	cmake --build $(TSAN_DIR) --target formats_tests fracture_tests sim_tests pipeline_tests
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/tests/tsan.supp \
	  ctest --test-dir $(TSAN_DIR) -R '$(TSAN_TESTS)' --output-on-failure -j2

# libFuzzer targets for every parser (tests/fuzz, docs/robustness.md): clang builds
# them in a folder of their own; each runs FUZZ_SECONDS on FUZZ_JOBS processes over a
# corpus kept in FUZZ_OUT between runs. Needs the release build for its seed outputs.
FUZZ_DIR ?= build-fuzz
FUZZ_OUT ?= out/fuzz
FUZZ_PACKAGES := clang-14 libclang-rt-14-dev
fuzz: build
	@missing=$$(for p in $(FUZZ_PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi
	@[ -f $(FUZZ_DIR)/build.ninja ] || CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHARDKIT_FUZZ=ON $(CMAKE_FLAGS)
	cmake --build $(FUZZ_DIR) --target fuzzers
	tests/fuzz/run_fuzzers.sh $(FUZZ_DIR) $(BUILD_DIR) $(FUZZ_OUT) $(FUZZ_TARGETS)

bench: configure
	cmake --build $(BUILD_DIR) --target fracture_bench write_bench particles_bench render_bench exr_bench fracture simulate
	tests/bench/run_benchmarks.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(TSAN_DIR) $(FUZZ_DIR)
