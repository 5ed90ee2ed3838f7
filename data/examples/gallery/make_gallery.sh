#!/usr/bin/env bash
# The gallery's column pictures (docs/gallery.md), remade by the tool as it is: from the project
# root, after the README's build,
#   bash data/examples/gallery/make_gallery.sh OUT [default|variants|all]
# runs the default column (its snapshots, force chains and h*, x*), and with "variants" or "all"
# the same column released at a gate and columns of a = 0.5 and 20 (the default scene with one key
# changed), each into OUT/NAME, and copies the pictures into data/examples/gallery/.
set -euo pipefail
out=${1:?usage: make_gallery.sh OUT [default|variants|all]}
which=${2:-all}
bin=${GC_BIN:-./build/scenarios}
gallery=data/examples/gallery
scene=scenarios/scenes/default_column.toml
mkdir -p "$out"
if [ "$which" = default ] || [ "$which" = all ]; then
  "$bin"/collapse "$scene" --out "$out/default" --quiet
  for f in tau_0.00 tau_0.60 tau_3.00 final; do cp "$out/default/snapshots/grains_$f.png" "$gallery/default_$f.png"; done
  for f in tau_0.00 final; do
    cp "$out/default/snapshots/force_chains_$f.png" "$gallery/default_force_chains_$f.png"
  done
  cp "$out/default/height_runout.png" "$gallery/default_height_runout.png"
fi
if [ "$which" = variants ] || [ "$which" = all ]; then
  # name, then the one line of the default scene that changes
  while read -r name key value; do
    sed "s/^$key = .*/$key = $value/" "$scene" > "$out/$name.toml"
    grep -q "^$key = $value\$" "$out/$name.toml" || { echo "no line '$key = ...' in $scene" >&2; exit 1; }
    "$bin"/collapse "$out/$name.toml" --out "$out/$name" --quiet
  done << 'LIST'
gate_a2 release "gate"
a05 aspect_ratio 0.5
a20 aspect_ratio 20.0
LIST
  cp "$out/gate_a2/snapshots/grains_final.png" "$gallery/gate_a2_final.png"
  cp "$out/a05/snapshots/grains_final.png" "$gallery/a05_final.png"
  cp "$out/a20/snapshots/grains_tau_0.00.png" "$gallery/a20_tau_0.00.png"
  cp "$out/a20/snapshots/grains_final.png" "$gallery/a20_final.png"
fi
echo "pictures copied into $gallery"
