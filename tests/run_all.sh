#!/usr/bin/env bash
# The whole test suite, as CI runs it: dependencies, then one step per kind of test.
# Each step is a function called at the bottom; new steps (wasm under Node, browser) are
# added the same way.
set -euo pipefail
cd "$(dirname "$0")/.."

JOBS="${HEXCUT_JOBS:-2}"
BUILD="${HEXCUT_BUILD_DIR:-build}"

# Native build (in build/) and every ctest: Catch2 suite, CLI tests, VTK interop.
native_tests() {
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$BUILD" -j "$JOBS"
  ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS"
}

# The core as WebAssembly (build-wasm): the Catch2 suite under Node, and the JS API tests,
# which compare with the native CLI of the native step.
wasm_tests() {
  echo "run_all: step wasm: Catch2 suite and JS API tests under Node"
  HEXCUT_NATIVE_BUILD="$PWD/$BUILD" bash wasm/build_and_test.sh
}

# The browser tool: npm ci, vite build against build-wasm/wasm, unit and Playwright tests in
# headless Chromium.
browser_tests() {
  echo "run_all: step browser: web unit tests and Playwright tests"
  HEXCUT_WASM_DIR="$PWD/build-wasm/wasm" HEXCUT_CLI="$PWD/$BUILD/examples/cli/hexcut" \
    bash web/build_and_test.sh
}

# The Catch2 suite under ASan + UBSan, in build-asan (in two halves, each bounded by
# SANITIZE_TIMEOUT, 1500 s).
sanitizer_tests() {
  echo "run_all: step sanitizers: Catch2 suite under ASan + UBSan"
  bash tests/run_sanitizers.sh
}

# Each libFuzzer target for FUZZ_SECONDS (15 s: about 60 s for the four), in build-fuzz.
fuzz_tests() {
  echo "run_all: step fuzz: 4 targets x ${FUZZ_SECONDS:-15} s"
  bash tests/fuzz/run_fuzz.sh
}

bash .ci/install-deps.sh
native_tests
wasm_tests
browser_tests
sanitizer_tests
fuzz_tests
echo "run_all: all test steps passed"
