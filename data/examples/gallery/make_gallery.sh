#!/usr/bin/env bash
# The gallery's column pictures (docs/gallery.md), remade by the tool as it is: from the project
# root, after the README's build,
#   bash data/examples/gallery/make_gallery.sh OUT [default|variants|small|study|all]
# runs the default column (its snapshots, force chains and h*, x*); "variants": the same column
# released at a gate and columns of a = 0.5 and 20 (the default scene with one key changed);
# "small": a 300-grain column with its movie and ParaView frames (and a ParaView picture when
# pvbatch and xvfb-run are installed); "study": the quick gravity study through `scaling`, its plots
# coloured by mu (at g0) and by g (at mu = 0.5). Each run goes into OUT/NAME; the pictures are
# copied into data/examples/gallery/. "all" (the default) does every part.
set -euo pipefail
out=${1:?usage: make_gallery.sh OUT [default|variants|small|study|all]}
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
if [ "$which" = small ] || [ "$which" = all ]; then
  sed -e 's/^grains = .*/grains = 300/' -e 's/^seed = .*/seed = 3/' "$scene" > "$out/small.toml"
  printf '\n[output]\nmovie = true\nparaview = true\n' >> "$out/small.toml"
  "$bin"/collapse "$out/small.toml" --out "$out/small" --quiet
  cp "$out/small/collapse.gif" "$gallery/small_collapse.gif"
  if command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null; then
    xvfb-run -a pvbatch scenarios/paraview/frame_picture.py "$out/small/paraview/collapse.pvd" tau_0.60 \
      "$gallery/paraview_tau_0.60.png"
  else
    echo "pvbatch or xvfb-run not installed: $gallery/paraview_tau_0.60.png not remade" >&2
  fi
fi
if [ "$which" = study ] || [ "$which" = all ]; then
  "$bin"/gravity_study scenarios/scenes/gravity_study_quick.toml --out "$out/study" --threads 2 > "$out/study.txt"
  # The subsets sit beside the runs, so that scaling finds their time series.
  subset() {  # subset COLUMN VALUE NAME: the rows whose COLUMN is VALUE
    awk -F, -v c="$1" -v v="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; print; next }
                                 $k + 0 == v + 0' "$out/study/summary.csv" > "$out/study/$3.csv"
    ./build/analysis/scaling "$out/study/$3.csv" --out "$out/study/$3" > "$out/study/$3.txt"
  }
  ./build/analysis/scaling "$out/study/summary.csv" --out "$out/study/scaling" > "$out/study/scaling.txt"
  cp "$out/study/scaling/h_inf_over_h0.png" data/examples/gravity_quick_h_inf_over_h0.png  # docs/scaling.md
  subset g_over_g0 1 at_g0
  subset mu 0.5 at_mu0.5
  cp "$out/study/at_g0/h_inf_over_h0.png" "$gallery/study_h_inf_over_h0_by_mu.png"
  cp "$out/study/at_mu0.5/h_inf_over_h0.png" "$gallery/study_h_inf_over_h0_by_g.png"
  cp "$out/study/at_mu0.5/energy.png" "$gallery/study_energy.png"
fi
echo "pictures copied into $gallery"
