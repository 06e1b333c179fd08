#!/usr/bin/env bash
# Flutter-onset and LCO sweep: one coupled run (scripts/run.sh) per dynamic pressure, then a table.
#
#   scripts/flutter_sweep.sh [CASE.toml] --q-psi "Q1 Q2 ..." [--structure MODEL] [--out DIR]
#                            [--jobs N] [--set SEC.KEY=VALUE ...]
#
#   CASE.toml      case file (default configs/delta_wing_coarse.toml)
#   --q-psi LIST   dynamic pressures [psi], space separated, e.g. "1.5 2.0 2.5 3.0"
#   --structure M  corotational | von-karman | linear (default: the case file's [structure] model)
#   --out DIR      sweep folder (default runs/sweep-<model>-<date>-<time>); one run folder per q,
#                  DIR/<model>-q<Q>, each with history.csv, summary.json and plots
#   --jobs N       runs at once (default 1; every run uses its own DDS domain and run id)
#   --set S.K=V    any other case-file override, passed to every run
#   --table-only   run nothing: tabulate the runs already in --out DIR (e.g. after adding runs)
#
# Writes DIR/sweep.csv, one line per q:
#   model, q_psi, status, growth_rate_per_s, frequency_Hz, damping_ratio,
#   lco_amplitude_m, lco_amplitude_uncertainty_m, lco_frequency_Hz, lco_settled, wall_time_s, run_dir
# (growth rate and frequency: matrix pencil of the TE tip z over the run, docs/coupling.md
# section 4; LCO: half peak to peak over the last cycles), and DIR/onset.txt: the flutter-onset
# dynamic pressure by linear interpolation of the growth rate between the two bracketing q
# (the first sign change from decay to growth), or why there is none.
# Exit status: 0 all runs completed; 1 some run failed (the table says which); 2 bad arguments.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

case_file="$here/configs/delta_wing_coarse.toml"
q_list=""
model=""
out=""
jobs=1
table_only=0
overrides=()
while (($#)); do
  case "$1" in
    --q-psi) q_list=$2; shift ;;
    --structure) model=$2; shift ;;
    --out) out=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --set) overrides+=(--set "$2"); shift ;;
    --table-only) table_only=1 ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    --*) echo "flutter_sweep.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) case_file=$1 ;;
  esac
  shift
done
if [ -z "$q_list" ]; then
  echo "flutter_sweep.sh: give the dynamic pressures, e.g. --q-psi \"1.5 2.0 2.5\" (see --help)" >&2
  exit 2
fi
for q in $q_list; do
  if ! [[ $q =~ ^[0-9]+([.][0-9]+)?$ ]]; then
    echo "flutter_sweep.sh: --q-psi: '$q' is not a positive number [psi]" >&2
    exit 2
  fi
done
if ! [[ $jobs =~ ^[1-9][0-9]*$ ]]; then
  echo "flutter_sweep.sh: --jobs: '$jobs' is not a positive integer" >&2
  exit 2
fi
if [ ! -f "$case_file" ]; then
  echo "flutter_sweep.sh: case file '$case_file' not found" >&2
  exit 2
fi
if [ -z "$model" ]; then
  model=$(sed -n '/^\[structure\]/,/^\[/ s/^[[:space:]]*model[[:space:]]*=[[:space:]]*"\([^"]*\)".*/\1/p' "$case_file" | head -1)
  model=${model:-corotational}
fi
[ -n "$out" ] || out="$here/runs/sweep-$model-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out" || { echo "flutter_sweep.sh: cannot create $out" >&2; exit 1; }
out=$(cd "$out" && pwd)
echo "flutter_sweep.sh: $model, q = [$q_list] psi, case $case_file, sweep folder $out"

run_one() {
  local q=$1 dir="$out/$model-q$1"
  local t0=$SECONDS
  "$here/scripts/run.sh" "$case_file" --structure "$model" --q-psi "$q" --out "$dir" "${overrides[@]}" \
    > "$dir.run.log" 2>&1
  local rc=$?
  [ -f "$dir/history.csv" ] && "$here/scripts/postprocess.sh" "$dir" >> "$dir.run.log" 2>&1
  echo "flutter_sweep.sh: q = $q psi finished (exit $rc, $((SECONDS - t0)) s); log $dir.run.log"
  return $rc
}

failed=0
running=0
((table_only)) && q_run="" || q_run=$q_list
for q in $q_run; do
  mkdir -p "$out/$model-q$q"
  run_one "$q" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done

# The value of "key" in a pretty summary.json: the n-th occurrence (nested members included).
json_number() {
  local file=$1 key=$2 nth=${3:-1}
  [ -f "$file" ] || { echo "nan"; return; }
  grep -o "\"$key\": *[-+0-9.eEnulatrfs]*" "$file" | sed -n "${nth}p" | sed 's/.*: *//' | sed 's/^null$/nan/;s/^$/nan/' |
    { read -r v || true; echo "${v:-nan}"; }
}
json_string() {
  local file=$1 key=$2
  [ -f "$file" ] || { echo "missing"; return; }
  grep -o "\"$key\": *\"[^\"]*\"" "$file" | head -1 | sed 's/.*: *"//;s/"$//'
}

table="$out/sweep.csv"
{
  echo "model,q_psi,status,growth_rate_per_s,frequency_Hz,damping_ratio,lco_amplitude_m,lco_amplitude_uncertainty_m,lco_frequency_Hz,lco_settled,wall_time_s,run_dir"
  for q in $q_list; do
    s="$out/$model-q$q/summary.json"
    echo "$model,$q,$(json_string "$s" status),$(json_number "$s" growth_rate_per_s),$(json_number "$s" frequency_Hz 1),$(json_number "$s" damping_ratio),$(json_number "$s" amplitude),$(json_number "$s" amplitude_uncertainty),$(json_number "$s" frequency_Hz 2),$(json_number "$s" settled),$(json_number "$s" wall_time_s),$model-q$q"
  done
} > "$table.tmp" && mv "$table.tmp" "$table"

# Onset: first bracket (in increasing q) where the growth rate goes from < 0 to > 0. A run that
# ended on a settled limit cycle is left out: its growth rate over the whole run mixes the growth,
# the overshoot and the cycle (it lies above onset; its LCO columns are what it measures).
sort -t, -k2,2g <(tail -n +2 "$table") | awk -F, '
  $3 == "completed" && $10 == "true" { lco = lco " " $2 }
  $3 == "completed" && $4 != "nan" && $10 != "true" { n++; q[n] = $2; s[n] = $4 }
  END { if (lco != "") printf "settled limit cycles (above onset, not used for the onset) at q =%s psi\n", lco }
  END {
    for (i = 2; i <= n; i++)
      if (s[i - 1] < 0 && s[i] > 0) {
        qo = q[i - 1] + (q[i] - q[i - 1]) * (-s[i - 1]) / (s[i] - s[i - 1]);
        printf "flutter onset q = %.4g psi (linear interpolation of the growth rate between q = %s psi, sigma = %s 1/s, and q = %s psi, sigma = %s 1/s)\n", qo, q[i - 1], s[i - 1], q[i], s[i];
        exit
      }
    if (n == 0) print "no completed run without a settled limit cycle: no onset estimate";
    else if (s[1] > 0) printf "every run grows (lowest q = %s psi has sigma = %s 1/s): onset lies below; add lower q\n", q[1], s[1];
    else printf "every run decays (highest q = %s psi has sigma = %s 1/s): onset lies above; add higher q\n", q[n], s[n];
  }' > "$out/onset.txt"

column -s, -t "$table" 2>/dev/null || cat "$table"
cat "$out/onset.txt"
echo "flutter_sweep.sh: table $table"
exit $failed
