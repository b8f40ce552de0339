# catana: the two set-up commands are `make run` and `make test`.
BUILD ?= build
SANITIZE_BUILD ?= build-sanitize
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=

.PHONY: all build deps browser-deps run test sanitize bench install clean

# Test-only Debian packages: libxml2 parses the SVG plots, libpng reads the
# browser test's screenshot (both needed to configure the test suite);
# Chromium renders the HTML report (make test only).
TEST_LIBS = libxml2-dev libpng-dev
BROWSER = chromium

all: build

deps:
	@scripts/install-deps.sh $(TEST_LIBS)

browser-deps:
	@scripts/install-deps.sh $(TEST_LIBS) $(BROWSER)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

run: deps build
	$(BUILD)/catana droppers

test: deps browser-deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The tests again, built with AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCATANA_SANITIZE=ON -DCATANA_BENCH=OFF
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)

bench: deps build
	$(BUILD)/catana-bench

install: build
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
