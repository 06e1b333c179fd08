#!/usr/bin/env bash
# LCO study: amplitude and frequency against dynamic pressure for one or more structural models,
# one coupled run (scripts/run.sh) per point, resumable. The study's state lives in its folder:
# run the same command again (or just `scripts/lco_study.sh DIR`) after an interruption and it
# goes on where it stopped.
#
#   scripts/lco_study.sh DIR [--case CASE.toml] [--models "M1 M2"] [--q-psi "Q1 Q2 ..."]
#                        [--checkpoint-interval N] [--set SEC.KEY=VALUE ...]
#
#   DIR            the study folder (created); DIR/study.conf records the plan on the first call,
#                  DIR/case.toml is the case file as it was then (later edits of the original do
#                  not change a study that is under way)
#   --case FILE    case file (default configs/delta_wing_coarse.toml)
#   --models LIST  structural models, space separated (default "corotational von-karman")
#   --q-psi LIST   dynamic pressures [psi], space separated (required on the first call)
#   --checkpoint-interval N  [coupler] checkpoint_interval of every run [steps] (default 50):
#                  how much of an interrupted run is computed again
#   --set S.K=V    any other case-file override, passed to every run
#   --table-only   run nothing: tabulate and plot what the folder holds
#   --retries N    restarts of a point whose run failed in a way a restart can cure (default 2;
#                  not part of the plan, each call may give its own): see below
#   --lease S      [coupler] liveliness_lease_s of the runs this call starts [s] (default 10; a
#                  --set of the plan wins): a node that stalls on a loaded machine for up to
#                  S - 0.5 s is not taken for lost, a dead one is noticed within S (docs/protocol.md,
#                  "Failures"); not part of the plan (the lease may change on a restart)
# On a later call the options may be left out; given, they must equal the recorded plan.
#
# Each point (model, q) is DIR/<model>/<model>-q<Q> (the layout of scripts/flutter_sweep.sh), in
# this order of the models and q. A point whose summary.json says "completed" is done; any other
# (stopped, still "running" after a lost machine, or no summary) continues from its last
# complete checkpoint set (`scripts/run.sh --restart`), or starts afresh when it has none.
# Retries: a run that fails in a way a restart can cure -- a node lost or killed (run.sh's exit
# 5, "another node failed or vanished", e.g. a DDS liveliness lost on a loaded machine; 7, a node
# that stopped answering; 128 + N, a node or the run killed by signal N), or a run left "stopped"
# or "running" -- is continued at once from its newest complete checkpoint set (afresh when it
# has none), at most --retries times a point over all calls (counted in
# DIR/<model>/<model>-q<Q>.retries, with the exit code of its last failure). A failure a restart
# would repeat (1 a defect, 2 bad input, 3 a bad input file, 4 the solution failed, e.g. a
# non-positive pressure, 6 an output could not be written; docs/exit_codes.md) is not retried:
# the point stays "failed" (its folder says why; delete it to run the point again), as does one
# whose retries are used up (a later call with a larger --retries continues it).
# run.sh post-processes every finished point (scripts/postprocess.sh). At the end, per model,
# scripts/flutter_sweep.sh --table-only writes DIR/<model>/sweep.csv, onset.txt and its plots;
# then DIR/lco_study.csv (the models' tables in one, with the model in the first column) and,
# with gnuplot, DIR/amplitude_frequency.png (LCO amplitude and frequency against q, every model).
# DIR/study.log gets one line per point and outcome, with the wall time.
# Exit status: 0 every point completed; 1 some point failed; 2 bad arguments or a plan that
# differs from the recorded one; 3 another lco_study.sh works on DIR.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
me=lco_study.sh

die() { echo "$me: $*" >&2; exit 2; }
[ $# -ge 1 ] || die "give the study folder (see --help)"
case "$1" in -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
dir=$1
shift
case_file="" models="" q_list="" interval="" table_only=0 retries=2 lease=10
sets=()
while (($#)); do
  case "$1" in
    --case) case_file=$2; shift ;;
    --models) models=$2; shift ;;
    --q-psi) q_list=$2; shift ;;
    --checkpoint-interval) interval=$2; shift ;;
    --set) sets+=("$2"); shift ;;
    --table-only) table_only=1 ;;
    --retries) retries=$2; shift
      [[ $retries =~ ^[0-9]+$ ]] || die "--retries: '$retries' is not a count >= 0" ;;
    --lease) lease=$2; shift
      [[ $lease =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--lease: '$lease' is not a time [s] (e.g. 10)" ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
  shift
done
command -v jq > /dev/null 2>&1 || die "jq is needed to read summary.json (scripts/setup.sh installs it)"
mkdir -p "$dir" || die "cannot create the study folder '$dir'"
dir=$(cd "$dir" && pwd)
exec 9> "$dir/.lock"
flock -n 9 || { echo "$me: another $me works on $dir (its lock $dir/.lock is held)" >&2; exit 3; }

# The plan: recorded on the first call, compared on every later one.
conf=$dir/study.conf
if [ -f "$conf" ]; then
  rec() { sed -n "s/^$1=//p" "$conf"; }
  check() {  # option name, given value, recorded value
    [ -z "$2" ] || [ "$2" = "$3" ] ||
      die "$dir holds a study with $1 '$3', not '$2': continue it without the option, or use another folder"
  }
  check --models "$models" "$(rec models)"
  check --q-psi "$q_list" "$(rec q_psi)"
  check --checkpoint-interval "$interval" "$(rec checkpoint_interval)"
  if [ -n "$case_file" ]; then
    cmp -s "$case_file" "$dir/case.toml" || die "$dir holds a study of another case file (its copy: $dir/case.toml)"
  fi
  if ((${#sets[@]})); then
    [ "$(printf '%s\n' "${sets[@]}")" = "$(sed -n 's/^set=//p' "$conf")" ] ||
      die "$dir holds a study with other --set overrides (see $conf)"
  fi
  models=$(rec models) q_list=$(rec q_psi) interval=$(rec checkpoint_interval)
  mapfile -t sets < <(sed -n 's/^set=//p' "$conf")
else
  [ -n "$q_list" ] || die "give the dynamic pressures of a new study, e.g. --q-psi \"2.0 3.0 3.88\""
  case_file=${case_file:-$here/configs/delta_wing_coarse.toml}
  [ -f "$case_file" ] || die "case file '$case_file' not found"
  models=${models:-corotational von-karman}
  interval=${interval:-50}
  for m in $models; do
    case "$m" in corotational|von-karman|linear) ;; *) die "--models: '$m' is not corotational, von-karman or linear" ;; esac
  done
  for q in $q_list; do
    [[ $q =~ ^[0-9]+([.][0-9]+)?$ ]] || die "--q-psi: '$q' is not a positive number [psi]"
  done
  [[ $interval =~ ^[1-9][0-9]*$ ]] || die "--checkpoint-interval: '$interval' is not a positive integer [steps]"
  for s in "${sets[@]}"; do
    [[ $s == *=* && $s != *$'\n'* ]] || die "--set '$s': expected SECTION.KEY=VALUE on one line"
  done
  cp "$case_file" "$dir/case.toml.tmp" && mv "$dir/case.toml.tmp" "$dir/case.toml" || die "cannot copy the case file"
  {
    echo "# $me plan, written $(date -u +%Y-%m-%dT%H:%M:%SZ); the study's copy of the case: case.toml"
    echo "case_source=$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")"
    echo "models=$models"
    echo "q_psi=$q_list"
    echo "checkpoint_interval=$interval"
    for s in "${sets[@]}"; do echo "set=$s"; done
  } > "$conf.tmp" && mv "$conf.tmp" "$conf" || die "cannot write $conf"
fi
# The lease first, so that a --set of the plan overrides it.
overrides=(--set "coupler.checkpoint_interval=$interval" --set "coupler.liveliness_lease_s=$lease")
for s in "${sets[@]}"; do overrides+=(--set "$s"); done

log() { echo "$me: $*"; echo "$(date -u +%Y-%m-%dT%H:%M:%SZ) $*" >> "$dir/study.log"; }

# Ctrl-C or SIGTERM: passed to the run in progress, which stops cleanly after its step
# (summary.json "stopped"); the next call continues it from its last checkpoint.
child=""
stop() {
  log "stopped by a signal; run the same command again to continue"
  [ -n "$child" ] && kill -TERM "$child" 2> /dev/null && wait "$child"
  exit 130
}
trap stop INT TERM
# Runs a command in the background (so that the trap above can act) and waits for it.
in_background() {
  "$@" &
  child=$!
  wait "$child"
  local rc=$?
  child=""
  return $rc
}

# The last step with a complete checkpoint set (the coupler writes its file last), or nothing.
last_checkpoint() {
  local f k best=""
  for f in "$1"/checkpoints/coupler_node_step_*.bin; do
    [ -f "$f" ] || continue
    k=$(basename "$f" .bin)
    k=$((10#${k##*_}))
    [ -z "$best" ] || ((k > best)) && best=$k
  done
  echo "$best"
}

# Whether a failed run's exit code (run.sh's: the failed node's, docs/exit_codes.md) is one that
# a restart from the last checkpoint can cure: a node that vanished or was killed, or stopped
# answering, not a defect, bad input, a failed solution or a full disk, which a restart repeats.
curable() {
  case "$1" in
    5|7) return 0 ;;
    *) (($1 > 128)) ;;
  esac
}
# The point's retry record DIR/<model>/<model>-q<Q>.retries: "used=K" and "last_exit=RC".
retry_field() { [ -f "$1.retries" ] && sed -n "s/^$2=//p" "$1.retries" | tail -1; }
record_retry() {  # run folder, retries used, last exit code
  printf 'used=%s\nlast_exit=%s\n' "$2" "$3" > "$1.retries.tmp" && mv "$1.retries.tmp" "$1.retries"
}

failed=0
n_models=$(wc -w <<< "$models")
n_q=$(wc -w <<< "$q_list")
total=$((n_models * n_q))
k=0
if ((!table_only)); then
  for m in $models; do
    for q in $q_list; do
      k=$((k + 1))
      run=$dir/$m/$m-q$q
      point="[$k/$total] $m q = $q psi"
      status=""
      [ -f "$run/summary.json" ] && status=$(jq -r '.status // ""' "$run/summary.json" 2>/dev/null)
      used=$(retry_field "$run" used)
      used=${used:-0}
      last_exit=$(retry_field "$run" last_exit)
      case "$status" in
        completed) echo "$me: $point: completed earlier"; continue ;;
        failed)
          why=$(jq -r '.message // "see its logs"' "$run/summary.json" 2>/dev/null)
          if [ -n "$last_exit" ] && curable "$last_exit" && ((used < retries)); then
            used=$((used + 1))
            record_retry "$run" "$used" "$last_exit"
            log "$point: failed earlier (exit $last_exit), retry $used of $retries"
          else
            if [ -z "$last_exit" ]; then
              reason="no retry record (it failed before this driver kept one)"
            elif curable "$last_exit"; then
              reason="exit $last_exit, its $used retries used up: a larger --retries continues it"
            else
              reason="exit $last_exit, which a restart would repeat"
            fi
            echo "$me: $point: failed earlier ($why; $reason); delete $run to run it again"
            failed=1
            continue
          fi ;;
      esac
      mkdir -p "$dir/$m"
      while :; do
        from=""
        [ -d "$run" ] && from=$(last_checkpoint "$run")
        t0=$SECONDS
        if [ -n "$from" ]; then
          log "$point: continues from its checkpoint of step $from (was '${status:-no summary}')"
          in_background "$here/scripts/run.sh" --restart "$run" --from-step "$from" >> "$run.run.log" 2>&1
        else
          [ -d "$run" ] && rm -rf "$run"
          log "$point: starts"
          in_background "$here/scripts/run.sh" "$dir/case.toml" --structure "$m" --q-psi "$q" --out "$run" \
            "${overrides[@]}" >> "$run.run.log" 2>&1
        fi
        rc=$?  # run.sh post-processes the run itself (scripts/postprocess.sh)
        status=$(jq -r '.status // "missing"' "$run/summary.json" 2>/dev/null || echo missing)
        log "$point: $status (exit $rc, $((SECONDS - t0)) s); log $run.run.log"
        [ "$status" = completed ] && break
        # A run stopped from outside (summary "stopped") continues like one a restart can cure;
        # run.sh killed leaves "running" and exit 128 + N.
        if ! curable "$rc" && [ "$status" != stopped ]; then
          record_retry "$run" "$used" "$rc"
          log "$point: not retried: exit $rc is a failure a restart would repeat (docs/exit_codes.md); see $run.run.log"
          failed=1
          break
        fi
        if ((used >= retries)); then
          record_retry "$run" "$used" "$rc"
          log "$point: not retried: its $used of $retries retries are used up (a larger --retries continues it)"
          failed=1
          break
        fi
        used=$((used + 1))
        record_retry "$run" "$used" "$rc"
        log "$point: retry $used of $retries (exit $rc: a node lost, killed or stopped; a restart can cure it)"
      done
    done
  done
fi

# The tables and plots: per model by flutter_sweep.sh, then every model in one.
study_csv=$dir/lco_study.csv
first=1
for m in $models; do
  [ -d "$dir/$m" ] || continue
  "$here/scripts/flutter_sweep.sh" "$dir/case.toml" --structure "$m" --q-psi "$q_list" --out "$dir/$m" --table-only \
    > "$dir/$m/table.log" 2>&1 || true
  [ -f "$dir/$m/sweep.csv" ] || continue
  if ((first)); then head -1 "$dir/$m/sweep.csv"; first=0; fi
  tail -n +2 "$dir/$m/sweep.csv"
done > "$study_csv.tmp" && mv "$study_csv.tmp" "$study_csv"

n_lco=$(awk -F, 'NR > 1 && $4 == "limit-cycle"' "$study_csv" | wc -l)
plot=""
if ((n_lco == 0)); then
  echo "$me: no point has settled on a limit cycle yet: no plot"
elif ! command -v gnuplot > /dev/null 2>&1; then
  echo "$me: gnuplot not installed (scripts/setup.sh installs gnuplot-nox): no plot" >&2
else
  colours=("#1f77b4" "#d62728" "#2ca02c")
  amp="" freq="" i=0
  for m in $models; do
    f="$dir/.$m.sorted.csv"
    awk -F, -v m="$m" 'NR > 1 && $1 == m' "$study_csv" | sort -t, -k2,2g > "$f"
    c=${colours[$((i % 3))]}
    i=$((i + 1))
    amp+="${amp:+, }\"$f\" using 2:(strcol(4) eq \"limit-cycle\" ? column(10) : 1/0):(column(11)) with yerrorlines pt 7 lw 2 lc rgb \"$c\" title \"$m\""
    freq+="${freq:+, }\"$f\" using 2:(strcol(4) eq \"limit-cycle\" ? column(12) : 1/0) with linespoints pt 7 lw 2 lc rgb \"$c\" title \"$m\""
  done
  gnuplot <<GNUPLOT || echo "$me: gnuplot failed: no plot" >&2
set terminal pngcairo size 1000,900 noenhanced font ",11"
set datafile separator ","
set datafile missing "nan"
set grid
set key top left opaque box
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
set output "$dir/amplitude_frequency.png.tmp"
set multiplot layout 2,1 title "$(sed -n 's/^name[[:space:]]*=[[:space:]]*"\(.*\)".*/\1/p' "$dir/case.toml" | head -1): limit cycles against dynamic pressure"
set ylabel "LCO amplitude, TE tip [mm]"
plot $amp
set ylabel "LCO frequency [Hz]"
set xlabel "dynamic pressure q [psi]"
plot $freq
unset multiplot
GNUPLOT
  [ -s "$dir/amplitude_frequency.png.tmp" ] && mv "$dir/amplitude_frequency.png.tmp" "$dir/amplitude_frequency.png" &&
    plot=", plot $dir/amplitude_frequency.png"
  rm -f "$dir"/.*.sorted.csv "$dir/amplitude_frequency.png.tmp"
fi
column -s, -t "$study_csv" 2>/dev/null || cat "$study_csv"
echo "$me: table $study_csv$plot; log $dir/study.log"
exit $failed
