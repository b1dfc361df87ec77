# A thin wrapper around CMake. `make demo` and `make test` set up a fresh
# Debian machine themselves: they install what is missing, then build.

BUILD     ?= build
SAN_BUILD ?= build-san
PREFIX    ?= /usr/local
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
DEPS      := cmake make gcc g++ pkg-config liblua5.4-dev libcjson-dev libtinyobjloader-dev libpolyclipping-dev check \
             libembree-dev libstb-dev zlib1g-dev libmeshoptimizer-dev time python3 parallel libmicrohttpd-dev libjs-three
# The tests' one npm package (Debian has none of it): the Khronos glTF
# validator, at the version tests/tools/package-lock.json pins, installed into
# tests/tools/node_modules. Node.js and npm are Debian's nodejs and npm unless a
# node and an npm are already on PATH (they may come from elsewhere, e.g.
# NodeSource, whose nodejs conflicts with Debian's npm).
NPM_DIR   := tests/tools
NPM_STAMP := $(NPM_DIR)/node_modules/.package-lock.json
DEMO_FRAME ?= trench
BENCH_MAX ?= 6
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
# Only `make fuzz` and `make check-valgrind` need these; `make test` never does.
FUZZ_DEPS := clang libclang-rt-dev
VALGRIND_DEPS := valgrind
# Blender and the numpy its Python needs (Debian's blender does not pull it in),
# for the test of the Blender add-on (tests/cli/test_blender.sh),
# which is skipped without it; CI installs it.
BLENDER_DEPS := blender python3-numpy
# Headless Chromium and the Python that drives it, for the studio's browser
# tests (tests/cli/test_studio.sh) and its bench, which are skipped without
# them; CI installs them.
BROWSER_DEPS := chromium chromium-driver python3-selenium

.PHONY: all deps deps-blender deps-browser studio-shot build san demo test test-fast bench kitbash install clean fuzz check-valgrind

all: build

# Installs the Debian packages that are missing, then the tests' npm package
# if it is missing or not the pinned version, and nothing else.
deps:
	@missing=""; for p in $(DEPS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	{ command -v node && command -v npm; } >/dev/null 2>&1 || missing="$$missing nodejs npm"; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing; \
	fi
	@$(MAKE) -s --no-print-directory $(NPM_STAMP)

# npm ci: exactly what the lock file says (no scripts run), into node_modules.
$(NPM_STAMP): $(NPM_DIR)/package.json $(NPM_DIR)/package-lock.json
	cd $(NPM_DIR) && npm ci --ignore-scripts --no-audit --no-fund

deps-blender:
	$(MAKE) deps DEPS="$(DEPS) $(BLENDER_DEPS)"

deps-browser:
	$(MAKE) deps DEPS="$(DEPS) $(BROWSER_DEPS)"

$(BUILD)/Makefile: CMakeLists.txt
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX=$(PREFIX)

build: $(BUILD)/Makefile
	cmake --build $(BUILD) -j $(JOBS)

$(SAN_BUILD)/Makefile: CMakeLists.txt
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DNN_SANITIZE=ON

san: $(SAN_BUILD)/Makefile
	cmake --build $(SAN_BUILD) -j $(JOBS)

demo: deps
	$(MAKE) build
	@mkdir -p out
	./$(BUILD)/nurnie run imperial examples/frames/$(DEMO_FRAME).json -o out/$(DEMO_FRAME).obj --seed 7 --layout out/$(DEMO_FRAME).svg --preview out/$(DEMO_FRAME).png

# The whole suite, in the plain build and under ASan + UBSan.
test: deps
	$(MAKE) build san
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cd $(SAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j $(JOBS)

# The plain build's suite only, for a quick look while working.
test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Re-bakes the kitbash library from its part scripts (kitbash/src/*.lua).
kitbash: build
	./$(BUILD)/nurnie bake kitbash/src kitbash

# Figures, not tests: each beside a baseline measured in the same run.
bench: build
	./$(BUILD)/nn_bench
	@echo
	./$(BUILD)/nn_hull_bench
	@echo
	BENCH_OUT=$(BENCH_OUT) sh bench/scale.sh ./$(BUILD)/nurnie $(BENCH_MAX)
	BENCH_OUT=$(BENCH_OUT) sh bench/node.sh ./$(BUILD)/nurnie
	BENCH_OUT=$(BENCH_OUT) sh bench/objread.sh ./$(BUILD)/nurnie ./$(BUILD)/nn_objread_bench
	BENCH_OUT=$(BENCH_OUT) sh bench/lod.sh ./$(BUILD)/nurnie $(BENCH_MAX)
	sh bench/hostile.sh ./$(BUILD)/nurnie .
	sh bench/fleet.sh ./$(BUILD)/nurnie
	BENCH_OUT=$(BENCH_OUT) BENCH_MAX=$(BENCH_MAX) sh bench/preview.sh ./$(BUILD)/nurnie
	sh bench/glb.sh ./$(BUILD)/nurnie $(BENCH_MAX)
	sh bench/studio.sh ./$(BUILD)/nurnie .

# The gallery's picture of the studio (docs/gallery/studio.png), taken in
# headless Chromium by the browser test's own driver.
studio-shot: build
	/usr/bin/python3 tests/tools/studio_browser.py shot ./$(BUILD)/nurnie . docs/gallery/studio.png

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The libFuzzer harnesses (tests/fuzz): the engine built again with clang, in a
# configuration of its own; each harness runs FUZZ_SECONDS from its corpus.
# Crashes land in $(FUZZ_BUILD)/artifacts/, with the log beside them.
fuzz:
	$(MAKE) deps DEPS="$(DEPS) $(FUZZ_DEPS)"
	CC=clang CXX=clang++ cmake -S tests/fuzz -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo
	cmake --build $(FUZZ_BUILD) -j $(JOBS)
	sh tests/fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# The example runs, and the error paths of hostile input, under valgrind in
# the plain build: no leak, no invalid read or write (a minute or two).
check-valgrind:
	$(MAKE) deps DEPS="$(DEPS) $(VALGRIND_DEPS)"
	$(MAKE) build
	sh tests/valgrind/run.sh ./$(BUILD)/nurnie

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(FUZZ_BUILD) out
