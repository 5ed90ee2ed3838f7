#!/usr/bin/env bash
# Every derived table and picture of data/results/, made again from the summaries kept there by this
# version's `scaling` (from the project root, after the README's build):
#
#   bash data/results/regenerate.sh OUT [--no-pictures] [--install] [FOLDER ...]
#
# OUT/<folder>/ receives what <folder> keeps beside its summary: fits.csv, comparison.csv,
# regimes.csv, linear_laws.csv, laws_at_mu.csv, laws_of_mu_per_g.csv, column_means.csv, points.csv,
# scaling_report.txt and the plots (with --no-pictures, the tables alone), for every folder or the
# FOLDERs named. --install then copies them over the kept files; the kept files are what this script
# writes, and tests/analysis/regenerate_results_test.cpp holds some folders to it.
#
# Not derived from a kept summary, so kept as measured and never written here: each folder's
# summary.csv, timeseries_summary.csv and flank_angles.csv (they need the runs' time series and final
# snapshots, which are not kept), the gravity article's Fig. 4b and 5 plots (time series), and
# g_dependence/g_dependence.csv, liggghts_summary.csv.
set -euo pipefail
usage="usage: bash data/results/regenerate.sh OUT [--no-pictures] [--install] [FOLDER ...]"
out=${1:?$usage}
shift
pictures=1 install=0 only=()
for arg in "$@"; do
  case $arg in
    --no-pictures) pictures=0 ;;
    --install) install=1 ;;
    -*) echo "$usage" >&2; exit 2 ;;
    *) only+=("$arg") ;;
  esac
done
cd "$(dirname "$0")/../.."
results=data/results
scaling=${GC_SCALING:-./build/analysis/scaling}
[ -x "$scaling" ] || { echo "no $scaling: build first (README), or set GC_SCALING" >&2; exit 2; }
case $out in /*) ;; *) out=$PWD/$out ;; esac
mkdir -p "$out"

wanted() {  # folder: true when it is to be made
  [ ${#only[@]} -eq 0 ] && return 0
  local f
  for f in "${only[@]}"; do [ "$f" = "$1" ] && return 0; done
  return 1
}

# The tables scaling derives from a summary; timeseries_summary.csv and flank_angles.csv are not in
# the list (without the runs' files scaling writes them empty).
derived_tables="fits.csv comparison.csv regimes.csv linear_laws.csv laws_at_mu.csv laws_of_mu_per_g.csv
column_means.csv points.csv"
# Time-series plots: drawn from the runs' timeseries.csv, which a kept summary does not have.
time_series_plots="energy.png inertial_number.png dh_star.png"

# scale FOLDER SUMMARY [SUFFIX]: scaling on a kept summary into OUT/FOLDER; with SUFFIX (the
# preparation_beta folder's "_random") each table is kept as NAME_SUFFIX.csv beside another study's.
scale() {
  local folder=$1 summary=$2 suffix=${3:-} tmp
  tmp=$(mktemp -d "$out/.scaling.XXXXXX")
  local flags=()
  [ "$pictures" = 1 ] || flags+=(--no-pictures)
  # The summary path as the kept folder names it, so that column_means.csv's `source` column is the
  # same wherever OUT is; the report's last line names the kept folder, not OUT.
  "$scaling" "$summary" --out "$tmp/s" "${flags[@]}" > "$tmp/report.txt"
  mkdir -p "$out/$folder"
  sed -e "s|$tmp/s|$results/$folder|g" "$tmp/report.txt" > "$out/$folder/scaling_report$suffix.txt"
  local f base
  for f in $derived_tables; do
    [ -f "$tmp/s/$f" ] && cp "$tmp/s/$f" "$out/$folder/${f%.csv}$suffix.csv"
  done
  for f in "$tmp"/s/*.png; do
    [ -f "$f" ] || continue
    base=$(basename "$f")
    case " $time_series_plots " in *" $base "*) continue ;; esac
    cp "$f" "$out/$folder/${base%.png}$suffix.png"
  done
  rm -rf "$tmp"
}

# subset FOLDER NAME REGEX: the rows of FOLDER's summary whose run matches REGEX, scaled into
# OUT/FOLDER/NAME/ and kept as FOLDER/NAME_<plot>.png (the gravity article's Fig. 6 from
# gravity_mu0.5, say).
subset() {
  local folder=$1 name=$2 regex=$3 tmp
  [ "$pictures" = 1 ] || return 0
  tmp=$(mktemp -d "$out/.subset.XXXXXX")
  awk -F, -v re="$regex" 'NR == 1 || $1 ~ re' "$results/$folder/summary.csv" > "$tmp/$name.csv"
  "$scaling" "$tmp/$name.csv" --out "$tmp/s" > /dev/null
  [ -f "$tmp/s/height_vs_gravity.png" ] && cp "$tmp/s/height_vs_gravity.png" "$out/$folder/${name}_height_vs_gravity.png"
  rm -rf "$tmp"
}

made=()
for folder in friction_g0 friction_g0_this_version gravity_grid gravity_grid_mu0.7 gravity_grid_mu0.95 \
              gravity_grid_n5000 gravity_mu0.5 gravity_n5000_mu0.5 packings_random polygons shapes \
              shapes_circles_this_version; do
  wanted "$folder" || continue
  scale "$folder" "$results/$folder/summary.csv"
  made+=("$folder")
done
if wanted gravity_mu0.5; then subset gravity_mu0.5 fig6 '^a(2.58|5.75|14.63)_'; fi
if wanted gravity_n5000_mu0.5; then subset gravity_n5000_mu0.5 fig6 '^a(2.58|5.75|14.63)_'; fi
if wanted preparation_beta; then
  scale preparation_beta "$results/preparation_beta/summary_random.csv" _random
  made+=(preparation_beta)
fi
if wanted g_dependence; then
  bash "$results/g_dependence/run.sh" "$out/g_dependence" means "$results/g_dependence/g_dependence.csv"
  made+=(g_dependence)
fi
# The README's headline table, from the comparison.csv rows data/results/headline_rows.csv names
# (each folder's as made here, or as kept where the folder was not made): OUT/headline.md, which
# --install writes into README.md between its two headline markers and
# tests/analysis/regenerate_results_test.cpp holds README.md to.
headline() {
  local spec=$results/headline_rows.csv row label folder quantity group source table
  {
    echo "| published | value | this tool | points (runs), dof | t, p: verdict | from |"
    echo "|---|---|---|---|---|---|"
    tail -n +2 "$spec" | while IFS= read -r row; do
      label=${row%\"*}; label=${label#\"}
      IFS=, read -r folder quantity group source <<< "${row##*\",}"
      table=$out/$folder/comparison.csv
      [ -f "$table" ] || table=$results/$folder/comparison.csv
      awk -v q="$quantity" -v g="$group" -v src="$source" -v label="$label" -v folder="$folder" '
        # the first 16 fields of a row: none of them holds a comma (the note, last, is quoted)
        NR > 1 {
          n = split($0, f, ",")
          if (f[1] != q || f[2] != g || index(f[3], src) != 1 || done) next
          done = 1
          pub = f[10] + 0 > 0 ? sprintf("%.3g +- %.3g", f[9], f[10]) : sprintf("%.3g (no error printed)", f[9])
          runs = f[7] + 0 > 0 && f[7] != f[6] ? sprintf(" (%d)", f[7]) : ""
          printf "| %s | %s | %.3f +- %.3f | %d%s, %d | %+.1f, %.2g: %s | `%s/comparison.csv` |\n",
                 label, pub, f[11], f[12], f[6], runs, f[8], f[14], f[15], f[16], folder
        }
        END { if (!done) { printf "no row %s [%s] %s in %s\n", q, g, src, FILENAME > "/dev/stderr"; exit 1 } }' "$table"
    done
  } > "$out/headline.md"
}
headline

echo "made: ${made[*]} (in $out)"

if [ "$install" = 1 ]; then
  for folder in "${made[@]}"; do
    for f in "$out/$folder"/*; do
      [ -f "$f" ] || continue
      cp "$f" "$results/$folder/$(basename "$f")"
    done
  done
  # README.md's table between its markers, replaced whole.
  awk -v table="$out/headline.md" '
    /<!-- headline table: data\/results\/regenerate.sh writes it -->/ { print; while ((getline l < table) > 0) print l; skip = 1; next }
    /<!-- end of the headline table -->/ { skip = 0 }
    !skip' README.md > README.md.part && mv README.md.part README.md
  echo "installed over the kept files of: ${made[*]}, and README.md's headline table"
fi
