#!/usr/bin/env bash
# The g-dependence measured by LIGGGHTS too (docs/validation.md, "What carries the g-dependence"):
# the a = 14.63 packings 1-3 of run.sh's study collapsed by both codes at 0.1 and 10 g0, with this
# tool's materials and time step (liggghts_compare). From the project root, after run.sh:
#   bash data/results/g_dependence/liggghts.sh OUT
# OUT/liggghts_summary.csv: every comparison_summary.csv row, with the packing and g in front.
set -euo pipefail
out=${1:?usage: liggghts.sh OUT}
bin=${GC_BIN:-./build/scenarios}   # the executables (a copy keeps a long run apart from rebuilds)
mkdir -p "$out/liggghts"
for g in 10 0.1; do     # 10 g0 first: its runs are the shorter (about a tenth of the steps)
  for p in 1 2 3; do
    name=a14.63_p${p}_g${g}
    [ -f "$out/liggghts/$name/comparison_summary.csv" ] && continue   # done: a rerun resumes
    scene="$out/liggghts/$name.toml"
    printf '[simulation]\nseed = 1\ngravity_g0 = %s\n[column]\ngrains = 2000\ndiameter_m = 0.9e-3\n[output]\npictures = false\nprogress = false\n' "$g" > "$scene"
    "$bin"/liggghts_compare "$scene" --packing "$out/study/packings/a14.63_p$p.csv" --out "$out/liggghts/$name" --quiet
  done
done
first=1
for d in "$out"/liggghts/*/; do
  name=$(basename "$d")
  [ -f "$d/comparison_summary.csv" ] || continue
  if [ $first = 1 ]; then head -1 "$d/comparison_summary.csv" | sed 's/^/column,g_over_g0,/'; first=0; fi
  g=${name##*_g}
  tail -n +2 "$d/comparison_summary.csv" | sed "s/^/${name%_g*},${g},/"
done > "$out/liggghts_summary.csv"
echo "liggghts: $out/liggghts_summary.csv"
