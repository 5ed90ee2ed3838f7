#!/usr/bin/env bash
# The g-dependence measurement (docs/validation.md, "What carries the g-dependence"). From the
# project root, after the README's build:
#   bash data/results/g_dependence/run.sh OUT [study|variants|gather] [SCENE]
# (no stage: all three in turn; "variants" collapses the packings whose g0 run is done, so it can
# run beside the study on a second core, and again to finish). SCENE is
# scenarios/scenes/thesis_g_dependence.toml (the a = 14.63 column) unless given; the shorter columns
# are scenarios/scenes/thesis_g_dependence_short.toml (a = 2.58 and 5.75), run into another OUT.
# 1. gravity_study of SCENE: 5 packings of each column, each collapsed at 0.1, 1 and 10 g0 (15 runs
#    per column);
# 2. the 0.1 and 10 g0 collapses of the same packings again, (a) with Y and the wall's Y scaled
#    with g (0.4 MPa at 0.1 g0, 40 MPa at 10 g0: the stiffness number Y d / (rho g h0) of g0), and
#    (b) with dt held at the g0 run's dt_s (20 runs, collapse --packing);
# 3. OUT/g_dependence.csv: h_inf/h0 of every collapse of steps 1-2 with its variant, and
#    OUT/g_dependence_means.csv: the mean and sd over the packings of each column, variant and g.
#    `run.sh OUT gather MORE_OUT ...` gathers several OUT folders (the two scenes') into OUT;
#    `run.sh OUT means TABLE` writes OUT/g_dependence_means.csv from a kept g_dependence.csv alone
#    (data/results/regenerate.sh).
set -euo pipefail
out=${1:?usage: run.sh OUT [study|variants|gather] [SCENE]}
stage=${2:-all}
scene_file=${3:-scenarios/scenes/thesis_g_dependence.toml}
bin=${GC_BIN:-./build/scenarios}   # the executables (a copy keeps a long run apart from rebuilds)
# The mean and sd over the packings of each (target a, variant, g) of a g_dependence.csv table; the
# target a is the column's name up to its packing (a14.63_p3: 14.63).
means() {  # table out.csv
  awk -F, 'NR > 1 { a = $2; sub(/^a/, "", a); sub(/_p[0-9]+$/, "", a); k = a "," $1 "," $3
                    n[k]++; s[k] += $4; q[k] += $4 * $4 }
           END { print "aspect_ratio,variant,g_over_g0,packings,h_inf_over_h0_mean,h_inf_over_h0_sd"
                 for (k in n) { m = s[k] / n[k]; v = n[k] > 1 ? (q[k] - n[k] * m * m) / (n[k] - 1) : 0
                                printf "%s,%d,%.4f,%.4f\n", k, n[k], m, sqrt(v > 0 ? v : 0) } }' "$1" |
    (read -r header; echo "$header"; LC_ALL=C sort -t, -k1,1n -k2,2 -k3,3n) > "$2"
}
if [ "$stage" = means ]; then
  mkdir -p "$out"
  means "${3:?usage: run.sh OUT means TABLE}" "$out/g_dependence_means.csv"
  exit 0
fi
if [ "$stage" = all ] || [ "$stage" = study ]; then
  "$bin"/gravity_study "$scene_file" --out "$out/study" --threads 1
fi
[ "$stage" = all ] || [ "$stage" = variants ] || [ "$stage" = gather ] || { echo "unknown stage $stage" >&2; exit 2; }
mkdir -p "$out/variants"
# GC_COLUMNS (a glob, e.g. "a5.75_*") and GC_VARIANTS (e.g. "stiffness_scaled") limit the variants
# to some columns and variants, to run the most telling first.
for packing in "$out"/study/packings/${GC_COLUMNS:-*}.csv; do
  [ "$stage" = gather ] && break
  column=$(basename "$packing" .csv)                     # e.g. a14.63_p3
  for g in 0.1 10; do
    case $g in 0.1) y=4.0e5 ;; 10) y=4.0e7 ;; esac
    # The g0 run of this packing gives the dt to hold.
    g0_run=${column}_mu0.5_g1
    g0_summary="$out/study/runs/$g0_run/summary.csv"
    if [ ! -f "$g0_summary" ]; then
      [ "$stage" = variants ] && continue   # not collapsed yet: a later call takes it
      echo "no g0 run $g0_run in $out/study/runs/" >&2; exit 1
    fi
    dt=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "dt_s") c = i; next } { print $c }' "$g0_summary")
    for variant in ${GC_VARIANTS:-stiffness_scaled dt_g0}; do
      name=${column}_g${g}_${variant}
      [ -f "$out/variants/$name/summary.csv" ] && continue   # done: a rerun resumes
      scene="$out/variants/$name.toml"
      {
        printf '[simulation]\nseed = 1\ngravity_g0 = %s\n' "$g"
        [ "$variant" = dt_g0 ] && printf 'dt_s = %s\n' "$dt"
        if [ "$variant" = stiffness_scaled ]; then
          printf '[material]\nyoungs_modulus_Pa = %s\n[wall_material]\nyoungs_modulus_Pa = %s\n' "$y" "$y"
        fi
        printf '[column]\ngrains = 2000\ndiameter_m = 0.9e-3\n[output]\npictures = false\nprogress = false\n'
      } > "$scene"
      "$bin"/collapse "$scene" --packing "$packing" --out "$out/variants/$name" --quiet
    done
  done
done
# Gather: one table of every collapse, the study's (variant fixed_Y: the scene's Y at every g) and the
# variants', then the mean and sd of h_inf/h0 over the packings of each (variant, g).
table="$out/g_dependence.csv"
sources=("$out")
[ "$stage" = gather ] && sources+=("${@:3}")   # run.sh OUT gather MORE_OUT ...: every folder into OUT
echo "variant,column,g_over_g0,h_inf_over_h0,x_star,at_rest,dt_s,youngs_modulus_scaled" > "$table"
row() {  # variant column summary.csv
  awk -F, -v variant="$1" -v column="$2" -v scaled="$([ "$1" = stiffness_scaled ] && echo 1 || echo 0)" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { print variant "," column "," $c["g_over_g0"] "," $c["h_inf_over_h0"] "," $c["x_star"] "," $c["at_rest"] "," $c["dt_s"] "," scaled }' "$3"
}
for src in "${sources[@]}"; do
  for d in "$src"/study/runs/*/; do
    [ -f "$d/summary.csv" ] || continue
    name=$(basename "$d")                                  # a14.63_p3_mu0.5_g10
    row fixed_Y "${name%%_mu*}" "$d/summary.csv" >> "$table"
  done
  for d in "$src"/variants/*/; do
    [ -f "$d/summary.csv" ] || continue
    name=$(basename "$d")
    case $name in
      *_stiffness_scaled) variant=stiffness_scaled ;;
      *_dt_g0) variant=dt_g0 ;;
    esac
    row "$variant" "${name%_g*_*}" "$d/summary.csv" >> "$table"
  done
done
means "$table" "$out/g_dependence_means.csv"
echo "tables: $table, $out/g_dependence_means.csv"
