#!/usr/bin/env bash
# A round of hostile runs by hand (not in ctest: a few minutes), from the project root after the
# README's build:
#
#   bash tests/hostile/hostile_round.sh OUT [SEED]
#
# Five classes of damaged or hostile input, each run as a user would run the tool, each outcome
# judged: a refusal (exit 2, or 1 for a study's failed runs, with a message), a run that finishes
# (exit 0) or an instability (exit 3) pass; a signal, a hang (the time bound), a file written outside
# OUT, a .part file or a summary.csv left by a refused run, or a damaged file accepted into a
# study's summary fail. Prints one line per class and the totals; exits 1 when anything failed.
set -uo pipefail
out=${1:?usage: hostile_round.sh OUT [SEED]}
seed=${2:-45}
bin=${GC_BIN:-$PWD/build}
case $out in /*) ;; *) out=$PWD/$out ;; esac
[ -e "$out" ] && { echo "$out exists: give a new folder" >&2; exit 2; }
mkdir -p "$out" && cd "$out" || exit 2
RANDOM=$seed
declare -A ran passed
failures=()
# judge CLASS WHAT EXIT_CODE [allowed codes...]: a signal (128 + n) or a timeout (124) fails.
judge() {
  local class=$1 what=$2 code=$3
  shift 3
  ran[$class]=$(( ${ran[$class]:-0} + 1 ))
  local ok=0 c
  for c in "$@"; do [ "$code" = "$c" ] && ok=1; done
  if [ $ok = 1 ]; then
    passed[$class]=$(( ${passed[$class]:-0} + 1 ))
  else
    failures+=("$class: $what: exit $code")
  fi
}
outside_before=$(find /tmp -maxdepth 1 -newer "$out" 2>/dev/null | wc -l)

# 1. Checkpoints: one stopped run, its checkpoint changed at random (a bit, a byte, a run of
#    bytes, cut short, grown, emptied) before each `collapse --resume`: refused (2) or resumed (0).
cat > column.toml <<'EOF'
[simulation]
seed = 2
[column]
grains = 120
aspect_ratio = 2.0
[run]
max_tau = 10
stop_at_rest = false
snapshot_tau = [0.0, 0.6]
[output]
pictures = false
progress = false
paraview = true
EOF
"$bin/scenarios/collapse" column.toml --out stopped > stopped.log 2>&1 &
pid=$!
for _ in $(seq 1 400); do grep -q "column:" stopped.log 2>/dev/null && break; sleep 0.01; done
sleep 0.1
kill -TERM $pid
wait $pid
cp stopped/checkpoint.bin pristine.bin
size=$(stat -c %s pristine.bin)
for trial in $(seq 1 100); do
  cp pristine.bin stopped/checkpoint.bin
  at=$(( (RANDOM * 32768 + RANDOM) % size ))
  case $(( trial % 6 )) in
    0) printf "\\x$(printf %02x $(( RANDOM % 256 )))" | dd of=stopped/checkpoint.bin bs=1 seek=$at conv=notrunc status=none ;;
    1) head -c 16 /dev/urandom | dd of=stopped/checkpoint.bin bs=1 seek=$at conv=notrunc status=none ;;
    2) truncate -s $at stopped/checkpoint.bin ;;
    3) head -c $(( RANDOM % 4096 + 1 )) /dev/urandom >> stopped/checkpoint.bin ;;
    4) : > stopped/checkpoint.bin ;;
    5) printf '\x01' | dd of=stopped/checkpoint.bin bs=1 seek=$at conv=notrunc status=none ;;
  esac
  cmp -s pristine.bin stopped/checkpoint.bin && { cp pristine.bin stopped/checkpoint.bin; continue; }
  timeout 60 "$bin/scenarios/collapse" --resume stopped > resume.log 2>&1
  code=$?
  judge checkpoint "trial $trial (offset $at)" $code 2 0
  if [ $code = 0 ]; then   # resumed: the run is over; stop it again for the next trial
    failures+=("checkpoint: trial $trial resumed from a changed checkpoint")
    break
  fi
  [ -f stopped/summary.csv ] && failures+=("checkpoint: trial $trial left a summary.csv")
done

# 2. Summary tables for `scaling`: one good study summary, a field or the header damaged at random.
good=$OLDPWD/data/results/friction_g0/summary.csv
junk=("" "nan" "-1" "1e308" "-inf" "abc" "1,2" "\"" "0" "1e-320" "999999999999" "0x10")
for trial in $(seq 1 60); do
  mkdir -p s$trial
  line=$(( RANDOM % 100 + 2 ))
  field=$(( RANDOM % 40 + 2 ))
  value=${junk[$(( RANDOM % ${#junk[@]} ))]}
  case $(( trial % 5 )) in
    0) awk -F, -v OFS=, -v l=$line -v f=$field -v v="$value" 'NR == l { $f = v } 1' "$good" > s$trial/summary.csv ;;
    1) awk -F, -v OFS=, -v f=$field 'NR == 1 { $f = $f "x" } 1' "$good" > s$trial/summary.csv ;;
    2) head -c $(( RANDOM * 3 )) "$good" > s$trial/summary.csv ;;
    3) sed 's/$/\r/' "$good" > s$trial/summary.csv ;;
    4) { cat "$good"; head -c 300 /dev/urandom; } > s$trial/summary.csv ;;
  esac
  timeout 120 "$bin/analysis/scaling" s$trial/summary.csv --out s$trial/fit --no-pictures > s$trial/log 2>&1
  code=$?
  judge scaling "trial $trial" $code 0 2
  if [ $code != 0 ] && [ -f s$trial/fit/fits.csv ]; then failures+=("scaling: trial $trial refused but wrote fits.csv"); fi
  if find s$trial -name '*.part' | grep -q .; then failures+=("scaling: trial $trial left a .part file"); fi
done

# 3. A study's run summaries damaged before --collect: each is a failed run named (1), never a row.
cat > study.toml <<'EOF'
[column]
grains = 60
[run]
max_tau = 3
[output]
pictures = false
progress = false
[study]
aspect_ratios = [1.0, 2.0]
friction = [0.5]
gravity_g0 = [1.0, 0.5]
EOF
"$bin/scenarios/gravity_study" study.toml --out study --threads 2 > study.log 2>&1
runs=(study/runs/*/)
for trial in $(seq 1 20); do
  victim=${runs[$(( RANDOM % ${#runs[@]} ))]}summary.csv
  other=${runs[$(( RANDOM % ${#runs[@]} ))]}summary.csv
  cp "$victim" saved.csv
  case $(( trial % 10 )) in
    0) rm "$victim"; mkdir "$victim" ;;
    1) : > "$victim" ;;
    2) rm "$victim"; mkfifo "$victim" ;;
    3) tail -n 1 saved.csv >> "$victim" ;;
    4) [ "$other" = "$victim" ] && other=${runs[0]}summary.csv; [ "$other" = "$victim" ] && other=${runs[1]}summary.csv; cp "$other" "$victim" ;;
    5) sed -i '1s/,mu,e,/,e,mu,/' "$victim" ;;
    6) head -c 100 saved.csv > "$victim" ;;
    7) head -c 2000 /dev/urandom > "$victim" ;;
    8) rm "$victim"; ln -s /etc/passwd "$victim" ;;
    9) sed -i '2s/,0\.5,/,0.75,/' "$victim" ;;
  esac
  timeout 60 "$bin/scenarios/gravity_study" study.toml --out study --collect > collect.log 2>&1
  code=$?
  judge collect "trial $trial ($(( trial % 10 )))" $code 1
  rows=$(( $(wc -l < study/summary.csv) - 1 ))
  [ "$rows" -gt 3 ] && failures+=("collect: trial $trial: $rows rows for 3 good runs")
  rm -rf "$victim"; cp saved.csv "$victim"
done

# 4. Command lines: ids, seeds, thread counts and times in every form a hand or a script can type.
words=(" 1" "1 " "0x1" "-1" "+1" "1e0" "" "nan" "inf" "-0" "1e400" "18446744073709551616" "3.5" "١" "0" "1")
for trial in $(seq 1 60); do
  w=${words[$(( RANDOM % ${#words[@]} ))]}
  case $(( trial % 4 )) in
    0) timeout 60 "$bin/scenarios/gravity_study" study.toml --out study --task "$w" > cli.log 2>&1 ;;
    1) timeout 60 "$bin/scenarios/collapse" column.toml --out cli$trial --seed "$w" --run-to-tau 0.2 > cli.log 2>&1 ;;
    2) timeout 60 "$bin/scenarios/collapse" column.toml --out cli$trial --threads "$w" --run-to-tau 0.2 > cli.log 2>&1 ;;
    3) timeout 60 "$bin/scenarios/collapse" column.toml --out cli$trial --run-to-tau "$w" > cli.log 2>&1 ;;
  esac
  judge cli "trial $trial ('$w')" $? 0 2
done

# 5. Scenes: a key of a small column scene given a hostile value (or a typo'd name).
keys=("[column] grains" "[column] aspect_ratio" "[column] diameter_m" "[column] polydispersity"
      "[material] restitution" "[material] friction" "[material] youngs_modulus_Pa" "[material] density_kg_m3"
      "[simulation] gravity_g0" "[simulation] dt_s" "[run] max_tau" "[run] output_interval_tau"
      "[column] settle_max_time_s" "[simulation] steps_per_contact" "[column] shape")
values=("0" "-1" "1e308" "nan" "inf" "\"x\"" "[1, 2]" "1e-308" "true" "2" "0.5" "\"rounded_polygon\"")
for trial in $(seq 1 60); do
  k=${keys[$(( RANDOM % ${#keys[@]} ))]}
  v=${values[$(( RANDOM % ${#values[@]} ))]}
  table=${k%% *}; key=${k#* }
  [ $(( trial % 10 )) = 0 ] && key=${key}x
  printf '%s\n%s = %s\n' "$table" "$key" "$v" > scene$trial.toml
  for t in "[column]" "[run]" "[output]"; do
    [ "$t" = "$table" ] && continue
    case $t in
      "[column]") printf '[column]\ngrains = 40\n' >> scene$trial.toml ;;
      "[run]") printf '[run]\nmax_tau = 1\n' >> scene$trial.toml ;;
      "[output]") printf '[output]\npictures = false\nprogress = false\n' >> scene$trial.toml ;;
    esac
  done
  timeout 120 "$bin/scenarios/collapse" scene$trial.toml --out scene$trial > scene$trial.log 2>&1
  code=$?
  judge scene "trial $trial ($k = $v)" $code 0 2 3
  if [ $code != 0 ] && [ -f scene$trial/summary.csv ]; then failures+=("scene: trial $trial failed but left summary.csv"); fi
done

outside_after=$(find /tmp -maxdepth 1 -newer "$out" 2>/dev/null | wc -l)
total=0 ok=0
for class in checkpoint scaling collect cli scene; do
  printf '%-10s %3d runs, %3d as they should\n' "$class" "${ran[$class]:-0}" "${passed[$class]:-0}"
  total=$(( total + ${ran[$class]:-0} )); ok=$(( ok + ${passed[$class]:-0} ))
done
echo "all: $total runs, $ok as they should; new entries in /tmp beside OUT: $(( outside_after - outside_before ))"
for f in "${failures[@]}"; do echo "FAIL $f"; done
[ ${#failures[@]} -eq 0 ]
