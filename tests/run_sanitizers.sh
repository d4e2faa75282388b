#!/usr/bin/env bash
# Builds the Catch2 suite with AddressSanitizer + UndefinedBehaviorSanitizer (clang,
# HEXCUT_SANITIZE=ON, every finding fatal) in build-asan and runs it, bounded in time.
#   HEXCUT_ASAN_BUILD_DIR (default build-asan)   HEXCUT_JOBS (default 2)
#   SANITIZE_TIMEOUT seconds for each half of the suite (default 1500; on 2 cores the larger
#   half took about 14 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."

BUILD="${HEXCUT_ASAN_BUILD_DIR:-build-asan}"

cmake -S . -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHEXCUT_SANITIZE=ON >/dev/null
cmake --build "$BUILD" -j "${HEXCUT_JOBS:-2}" --target hexcut_tests

# Leaks count as failures too; a report names the frames (symbolizer from clang's package).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
run_tests() {
  timeout "${SANITIZE_TIMEOUT:-1500}" "$BUILD/tests/hexcut_tests" --order decl --durations no "$@"
}
# The suite in two halves at once, one per core (single-threaded, it took over 15 minutes): the
# cuts of the shared models, about half of the time, and the rest.
# The cuts of the shared models and the tests tagged [slow] beside the rest.
run_tests "cut models*,[slow]" > "$BUILD/sanitize-cut-models.log" 2>&1 &
models=$!
status=0
run_tests "~[slow]~cut models*" || status=$?
wait "$models" || status=$?
cat "$BUILD/sanitize-cut-models.log"
if ((status != 0)); then
  echo "run_sanitizers: FAILED (exit $status; 124 is the timeout)" >&2
  exit "$status"
fi
echo "run_sanitizers: the Catch2 suite is clean under ASan + UBSan"
