#!/usr/bin/env bash
# Cuts the real models of examples/models/real with --keep inside at each resolution and
# prints the README's table "Real models": hexes, validity, min/avg scaled Jacobian and
# shape, volume error against the model's enclosed volume, two-sided Hausdorff distance in
# % of the bounding-box diagonal, and the core's time (total_seconds of the report).
# Usage: bash examples/real_models.sh [CELLS...]   (default: 40 80); HEXCUT_BUILD_DIR as in
# paper_examples.sh. Writes the meshes and reports to $HEXCUT_BUILD_DIR/real-models-out/.
set -euo pipefail
cd "$(dirname "$0")/.."
hexcut="${HEXCUT_BUILD_DIR:-build}/examples/cli/hexcut"
out="${HEXCUT_BUILD_DIR:-build}/real-models-out"
mkdir -p "$out"
resolutions=("$@")
((${#resolutions[@]})) || resolutions=(40 80)

echo "| model | cells | hexes | valid | SJ min | SJ avg | shape min | shape avg | volume error % | Hausdorff % diag | time (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for model in flange elephant eight; do
  for cells in "${resolutions[@]}"; do
    name="${model}_${cells}"
    status=0
    "$hexcut" cut "examples/models/real/$model.glb" --keep inside --cells "$cells" \
      -o "$out/$name.vtu" --json > "$out/$name.json" || status=$?
    # Exit 3 is an invalid mesh, still written and measured; anything else is a failure.
    if ((status != 0 && status != 3)); then
      echo "hexcut cut $model.glb --cells $cells failed with exit code $status" >&2
      exit "$status"
    fi
    /usr/bin/python3 examples/models/real/measure.py "examples/models/real/$model.glb" \
      "$out/$name.vtu" "$out/$name.json" --row "$model"
  done
done
