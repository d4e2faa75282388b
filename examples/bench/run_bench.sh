#!/usr/bin/env bash
# The benchmark natively and in WebAssembly under Node, each row run natively and then in wasm
# back to back (the shared machine's speed drifts over minutes, so the two runs of a ratio are
# made within seconds of each other): the native table, the wasm table and the wasm/native
# time ratio of every row. Arguments go to wasm/bench/bench.mjs, e.g.
#   examples/bench/run_bench.sh --cells 50,100 --cases two_cylinders
#   HEXCUT_NATIVE_BUILD  native build with examples/bench/hexcut_bench (default: build)
#   HEXCUT_WASM_DIR      the wasm module (default: build-wasm/wasm)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bench="${HEXCUT_NATIVE_BUILD:-$root/build}/examples/bench/hexcut_bench"
export HEXCUT_WASM_DIR="${HEXCUT_WASM_DIR:-$root/build-wasm/wasm}"
for need in "$bench" "$HEXCUT_WASM_DIR/hexcut.wasm"; do
  [[ -e "$need" ]] || { echo "run_bench: $need is missing: build it first" >&2; exit 1; }
done
echo "($(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg))"
node "$root/wasm/bench/bench.mjs" --native-bench "$bench" "$@"
echo "(load $(cut -d' ' -f1-3 /proc/loadavg))"
