#!/usr/bin/env bash
# The README's results table: the six cases of the shared models on the paper's block at
# each resolution, one Markdown row per cut (quality from `hexcut cut --json`).
# Usage: bash examples/quality_table.sh [CELLS...]   (default 20 40 80; needs the native build)
set -euo pipefail
cd "$(dirname "$0")/.."
hexcut="${HEXCUT_BUILD_DIR:-build}/examples/cli/hexcut"
models=../shared/models
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
resolutions=("$@")
[ ${#resolutions[@]} -gt 0 ] || resolutions=(20 40 80)
for cells in "${resolutions[@]}"; do
  for job in "cylinder outside" "two_cylinders outside" "torus outside" "sphere inside" \
             "sphere outside" "wavy_sheet all"; do
    set -- $job
    # Exit 3 (an invalid mesh) still gives a row, with "NO" in the valid column.
    "$hexcut" cut "$models/$1.glb" --box -0.5,-0.5,-0.5,0.5,0.5,0.5 --cells "$cells" \
      --keep "$2" -o "$out/mesh.vtu" --json > "$out/report.json" || [ $? -eq 3 ]
    python3 - "$1" "$2" "$cells" "$out/report.json" <<'PY'
import json, sys
model, keep, cells, path = sys.argv[1:]
d = json.load(open(path))
sj, shape = d['quality']['metrics']['scaled_jacobian'], d['quality']['metrics']['shape']
print('| %s | %s | %s | %d | %s | %.4f | %.4f | %.4f | %.4f | %.4f | %.4f | %.2f |' % (
    model, keep, cells, d['counts']['hexes'], 'yes' if d['valid'] else 'NO', sj['average'],
    sj['std_dev'], sj['min'], shape['average'], shape['std_dev'], shape['min'],
    d['total_seconds']))
PY
  done
done
