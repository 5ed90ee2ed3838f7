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
if wanted shapes_pre_setup && [ -f "$results/shapes_pre_setup/summary.csv" ]; then
  scale shapes_pre_setup "$results/shapes_pre_setup/summary.csv"
  scale shapes_pre_setup "$results/shapes_pre_setup/summary_rolling.csv" _rolling
  made+=(shapes_pre_setup)
fi
if wanted preparation_beta; then
  scale preparation_beta "$results/preparation_beta/summary_random.csv" _random
  made+=(preparation_beta)
fi
if wanted g_dependence; then
  bash "$results/g_dependence/run.sh" "$out/g_dependence" means "$results/g_dependence/g_dependence.csv"
  made+=(g_dependence)
fi
# The tables of README.md and docs/ that cite these results, from the rows that each spec of
# data/results/tables/ names (each folder's table as made here, or as kept where the folder was not
# made): OUT/tables/NAME.md for data/results/tables/NAME.csv. --install writes each into the page
# that holds its markers ("<!-- table NAME: ..." and "<!-- end of table NAME -->"), and
# tests/analysis/regenerate_results_test.cpp holds every page to them. Spec columns: kind (law: a
# comparison.csv row; regime: a regimes.csv row; fit: a fits.csv row; series: a
# timeseries_summary.csv row, its run named in the quantity column), label, folder, quantity,
# group, source (the row's source begins with it; law rows only). A spec holds one kind.
table_of() {  # spec.csv
  local spec=$1 row kind label rest folder quantity group source file first=1
  tail -n +2 "$spec" | while IFS= read -r row; do
    kind=${row%%,*}
    rest=${row#*,}
    label=${rest%\"*}; label=${label#\"}
    IFS=, read -r folder quantity group source <<< "${rest##*\",}"
    case $kind in
      law) file=comparison.csv ;;
      regime) file=regimes.csv ;;
      fit) file=fits.csv ;;
      series) file=timeseries_summary.csv ;;
      *) echo "$spec: kind $kind" >&2; exit 1 ;;
    esac
    # A folder named with its file ("shapes_pre_setup/comparison_rolling.csv") reads that table.
    case $folder in */*) file=${folder#*/}; folder=${folder%%/*} ;; esac
    table=$out/$folder/$file
    [ -f "$table" ] || table=$results/$folder/$file
    if [ $first = 1 ]; then
      case $kind in
        law) echo "| published | value | this tool | points (runs), dof | t, p: verdict | prefactor: published, ours | from |"
             echo "|---|---|---|---|---|---|---|" ;;
        regime) echo "| quantity, study | two regimes or one power law | points | from |"
                echo "|---|---|---|---|" ;;
        fit) echo "| fit | beta | lambda | points (runs) | errors from | from |"
             echo "|---|---|---|---|---|---|" ;;
        series) echo "| run | free fall dh* = tau^2 (within 0.05) until tau | I, median over 1 < tau < 3 | I at the end | Ek* peak (at tau) | from |"
                echo "|---|---|---|---|---|---|" ;;
      esac
      first=0
    fi
    # The first fields of a row: none of them holds a comma (the note, last, is quoted).
    awk -v kind="$kind" -v q="$quantity" -v g="$group" -v src="$source" -v label="$label" -v from="$folder/$file" '
      NR > 1 && !done {
        split($0, f, ",")
        if (kind == "series" ? f[1] != q : (f[1] != q || f[2] != g || (kind == "law" && index(f[3], src) != 1))) next
        done = 1
        if (kind == "law") {
          pub = f[10] + 0 > 0 ? sprintf("%.3g +- %.3g", f[9], f[10]) : sprintf("%.3g (no error printed)", f[9])
          runs = f[7] + 0 > 0 && f[7] != f[6] ? sprintf(" (%d)", f[7]) : ""
          pre = f[17] != "" ? sprintf("%.3g, %.3g +- %.2g", f[17], f[18], f[19]) : ""
          printf "| %s | %s | %.3f +- %.3f | %d%s, %d | %+.1f, %.2g: %s | %s | `%s` |\n",
                 label, pub, f[11], f[12], f[6], runs, f[8], f[14], f[15], f[16], pre, from
        } else if (kind == "series") {
          printf "| %s | %.2f | %.4f | %.4f | %.3f (%.2f) | `%s` |\n", label, f[5], f[8], f[7], f[9], f[10], from
        } else if (kind == "fit") {
          runs = f[4] + 0 > 0 && f[4] != f[3] ? sprintf(" (%d)", f[4]) : ""
          printf "| %s | %+.3f +- %.3f | %.3f +- %.3f | %d%s | %s | `%s` |\n", label, f[7], f[8], f[11], f[12], f[3], runs, f[15], from
        } else {
          verdict = f[14] == "yes" ? sprintf("break at a = %.2f +- %.2f (%d below, %d above; AICc %.1f below one law)", f[3], f[4], f[5], f[6], f[13]) \
                                   : sprintf("no break: one power law, exponent %+.3f +- %.3f (AICc of two regimes %+.1f)", f[11], f[12], -f[13])
          printf "| %s | %s | %d %s | `%s` |\n", label, verdict, f[5] + f[6], f[15] == "" ? "runs" : f[15], from
        }
      }
      END { if (!done) { printf "no row %s [%s] %s in %s\n", q, g, src, FILENAME > "/dev/stderr"; exit 1 } }' "$table"
  done
}
# The LIGGGHTS cross-check's columns (docs/liggghts.md): for each scene (random_a2, random_a6), the
# mean and sd of h_inf/h0 and x* over its packings, by each code, of the runs at rest, and the mean
# paired difference (LIGGGHTS minus this tool) over the packings where both came to rest with its
# standard error. A LIGGGHTS run that ended with its dump, not at rest (end_reason end_of_dump), is
# counted and named, not averaged: its deposit was still moving.
# liggghts_columns TABLE [by_g]: a comparison_summary table's runs grouped by scene (run names
# SCENE_sSEED), or with by_g by gravity (g_dependence's rows: the column's packing is the seed).
liggghts_columns() {
  local table=$1 by=${2:-scene}
  awk -F, -v by="$by" '
    NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    {
      if (by == "by_g") { scene = "g/g0 = " $c["g_over_g0"]; seed = $1 }
      else { scene = $1; sub(/_s[0-9]+$/, "", scene); seed = $1; sub(/.*_s/, "", seed) }
      code = $c["code"]; rest = $c["at_rest"] == 1
      key = scene SUBSEP code
      if (!(scene in seen)) { seen[scene] = 1; order[++scenes] = scene }
      total[key]++
      if (!rest) { moving[key] = moving[key] (by == "by_g" ? " " : " s") seed; next }
      n[key]++; h[key] += $c["h_inf_over_h0"]; hh[key] += $c["h_inf_over_h0"] ^ 2
      x[key] += $c["x_star"]; xx[key] += $c["x_star"] ^ 2
      value[scene, seed, code, "h"] = $c["h_inf_over_h0"]; value[scene, seed, code, "x"] = $c["x_star"]
      rested[scene, seed, code] = 1
      if (!((scene, seed) in listed)) { listed[scene, seed] = 1; seeds[scene] = seeds[scene] " " seed }
    }
    function sd(s, ss, k) { return k > 1 ? sqrt((ss - s * s / k) / (k - 1)) : 0 }
    END {
      print "| scene | code | at rest | h_inf/h0: mean, sd | x*: mean, sd | not at rest (left out) |"
      print "|---|---|---|---|---|---|"
      for (i = 1; i <= scenes; ++i)
        for (j = 1; j <= 2; ++j) {
          code = j == 1 ? "this_tool" : "liggghts"; key = order[i] SUBSEP code
          printf "| %s | %s | %d of %d | %.3f, %.3f | %.2f, %.2f | %s |\n", order[i], code, n[key], total[key],
                 h[key] / n[key], sd(h[key], hh[key], n[key]), x[key] / n[key], sd(x[key], xx[key], n[key]),
                 moving[key] == "" ? "none" : (by == "by_g" ? "packings" : "seeds") moving[key]
        }
      print ""
      print "| scene | packings both at rest | h_inf/h0: LIGGGHTS minus this tool | x*: LIGGGHTS minus this tool |"
      print "|---|---|---|---|"
      for (i = 1; i <= scenes; ++i) {
        sc = order[i]; k = 0; dh = dhh = dx = dxx = 0
        m = split(seeds[sc], list, " ")
        for (q = 1; q <= m; ++q) {
          sd_ = list[q]
          if (!((sc, sd_, "this_tool") in rested) || !((sc, sd_, "liggghts") in rested)) continue
          a = value[sc, sd_, "liggghts", "h"] - value[sc, sd_, "this_tool", "h"]
          b = value[sc, sd_, "liggghts", "x"] - value[sc, sd_, "this_tool", "x"]
          k++; dh += a; dhh += a * a; dx += b; dxx += b * b
        }
        if (k == 0) { printf "| %s | 0 | | |\n", sc; continue }
        if (k == 1) { printf "| %s | 1 | %+.3f (one packing: no error) | %+.2f |\n", sc, dh, dx; continue }
        printf "| %s | %d | %+.3f +- %.3f | %+.2f +- %.2f |\n", sc, k, dh / k, sd(dh, dhh, k) / sqrt(k),
               dx / k, sd(dx, dxx, k) / sqrt(k)
      }
    }' "$table"
}

mkdir -p "$out/tables"
liggghts_columns "$results/liggghts_compare/summary.csv" > "$out/tables/liggghts_columns.md"
liggghts_columns "$results/g_dependence/liggghts_summary.csv" by_g > "$out/tables/liggghts_g_dependence.md"
for spec in "$results"/tables/*.csv; do
  table_of "$spec" > "$out/tables/$(basename "$spec" .csv).md"
done

echo "made: ${made[*]} (in $out)"

if [ "$install" = 1 ]; then
  for folder in "${made[@]}"; do
    for f in "$out/$folder"/*; do
      [ -f "$f" ] || continue
      cp "$f" "$results/$folder/$(basename "$f")"
    done
  done
  # Each table into the page that holds its markers, replaced whole.
  for md in "$out"/tables/*.md; do
    name=$(basename "$md" .md)
    for page in README.md docs/*.md data/results/README.md; do
      grep -q "<!-- table $name: data/results/regenerate.sh writes it -->" "$page" || continue
      awk -v table="$md" -v begin="<!-- table $name: data/results/regenerate.sh writes it -->" -v end="<!-- end of table $name -->" '
        $0 == begin { print; while ((getline l < table) > 0) print l; skip = 1; next }
        $0 == end { skip = 0 }
        !skip' "$page" > "$page.part" && mv "$page.part" "$page"
    done
  done
  echo "installed over the kept files of: ${made[*]}, and the tables of README.md and docs/"
fi
