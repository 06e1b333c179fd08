#!/usr/bin/env bash
# Feeds every case of corpus.tsv to the node that reads it and checks the outcome (README.md):
#   clear        non-zero exit (no signal), a final line containing the case's expected text (a
#                node's: its one "<time> [<node>] ERROR ..." log line, the only ERROR line of the
#                output; run.sh's: its "run.sh: ..." line, before at most "run.sh: logs in DIR"),
#                no raw library text, nothing half-written left behind
#   accepted     exit 0 on bad input            signal   killed by a signal (crash, abort)
#   hang         still running after the limit  unclear  non-zero exit but no such line, or raw text
#   half-written an output left behind that looks valid (a --json file, a *.tmp* file)
#   defect       exit 1, the code of an unexpected error (docs/exit_codes.md): bad input gets the
#                code of its kind (2 command line or case file, 3 input file, 6 output, ...)
# A case marked xfail is bad input whose fix belongs to another part (see its note); it is
# reported as XFAIL while it fails and XPASS once it passes (then drop the mark).
#
#   run_corpus.sh BIN_DIR WORK_DIR [ID_PATTERN]      (exit 0 when every case ends as expected)
set -uo pipefail
bin=$(cd "$1" && pwd); work=$2; only=${3:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
src=$(cd "$here/../.." && pwd)
rm -rf "$work"; mkdir -p "$work"; work=$(cd "$work" && pwd)
export OMP_NUM_THREADS=1
FLUID=$bin/fluid_node STRUCT=$bin/structure_node COUPLER=$bin/coupler_node RUN=$src/scripts/run.sh
C=$here/cases G=$work/generated CFG=$C/base.toml
mkdir -p "$G"
limit=${CORPUS_TIMEOUT_S:-60}

# Generated inputs: grids of the base case (make_fuzz_grids), a checkpoint of a tiny forced-motion
# run, damaged copies of it (cut, one byte flipped: the checksum's part) and whole record files
# that hold what the case cannot restart from (make_fuzz_checkpoints: another grid, a huge or
# negative step, a steady-start file), a case name and a run id longer than 65535 characters.
if [ -x "$bin/make_fuzz_grids" ]; then "$bin/make_fuzz_grids" "$CFG" "$G" > "$G/grids.log" 2>&1; fi
FORCED=(--forced-motion --set 'fluid.forced_motion="pitch"' --set fluid.forced_amplitude=0.5
        --set fluid.forced_periods=0.25 --set fluid.forced_steps_per_period=16)
"$FLUID" --config "$CFG" "${FORCED[@]}" --run-dir "$G/forced" > "$G/forced.log" 2>&1
CKPT=$G/forced/fluid_checkpoint.bin
if [ -s "$CKPT" ]; then
  size=$(stat -c %s "$CKPT")
  head -c $((size / 2)) "$CKPT" > "$G/ckpt_truncated.bin"
  cp "$CKPT" "$G/ckpt_flipped.bin"   # one payload byte flipped (a density deep in U^n)
  printf '\x55' | dd of="$G/ckpt_flipped.bin" bs=1 seek=$((size / 3)) conv=notrunc status=none
  "$bin/make_fuzz_checkpoints" "$CFG" "$CKPT" "$G" > "$G/checkpoints.log" 2>&1
fi
LONG=$(head -c 70000 /dev/zero | tr '\0' r)
sed "s/^name = \"fuzz\"/name = \"$LONG\"/" "$CFG" > "$G/name_70000.toml"
mkdir -p "$G/not_a_run" "$G/fake_run"
# A coupled run's folder without checkpoints; and a transport-check run's (nothing to restart).
sed 's/^\[coupler\]$/[coupler]\nmode = "coupled"/' "$CFG" > "$G/fake_run/coupler_node.resolved.toml"
mkdir -p "$G/check_run" && sed 's/^\[coupler\]$/[coupler]\nmode = "transport-check"/' "$CFG" > "$G/check_run/coupler_node.resolved.toml"
# A run folder for --continue-from whose checkpoint set of step 2 is there but empty (damaged).
mkdir -p "$G/cont_run/checkpoints" && cp "$G/fake_run/coupler_node.resolved.toml" "$G/cont_run/"
for n in fluid_node structure_node coupler_node; do : > "$G/cont_run/checkpoints/${n}_step_000002.bin"; done

declare -A count
total=0 bad=0
printf '%-28s %-12s %s\n' case outcome "line" > "$work/outcomes.txt"
while IFS=$'\t' read -r id mark expect cmd note; do
  [[ -z "$id" || "$id" == \#* ]] && continue
  [[ -n "$only" && ! "$id" =~ $only ]] && continue
  W=$work/cases/$id
  mkdir -p "$W"
  total=$((total + 1))
  ( cd "$W" && export W C G CFG FLUID STRUCT COUPLER RUN CKPT LONG && timeout -s KILL "$limit" bash -c "$cmd" ) \
    < /dev/null > "$W/out.txt" 2>&1
  rc=$?
  prog=$(printf '%s' "$cmd" | sed -n 's/^[^$]*\$\(FLUID\|STRUCT\|COUPLER\|RUN\).*/\1/p')
  case "$prog" in FLUID) p=fluid_node ;; STRUCT) p=structure_node ;; COUPLER) p=coupler_node ;; RUN) p=run.sh ;; *) p='[a-z_.]+' ;; esac
  [[ "$cmd" == *'"$RUN"'* ]] && p=run.sh  # (AEROELASTIC_BIN="${FLUID%/*}" "$RUN" ...)
  # The final line: a node's one ERROR log line (docs/exit_codes.md); run.sh's outcome line (it
  # relays the failing node's line inside its own), which only "run.sh: logs in DIR" may follow.
  final=$(grep -v -E '^[[:space:]]*$' "$W/out.txt" | tail -n 1)
  if [ "$p" = run.sh ]; then
    [[ "$final" == "run.sh: logs in "* ]] && final=$(grep -v -E '^[[:space:]]*$' "$W/out.txt" | tail -n 2 | head -n 1)
    final_re='^run\.sh: '
    nerr=$(grep -c -E '^run\.sh: [a-z_]+ failed \(exit ' "$W/out.txt")
  else
    final_re="^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}\.[0-9]{3}Z \[$p\] ERROR "
    nerr=$(grep -c -E '^[^ ]+ \[(fluid_node|structure_node|coupler_node)\] ERROR ' "$W/out.txt")
  fi
  line=""
  if [[ "$final" =~ $final_re ]] && [[ "$final" == *"$expect"* ]]; then line=$final; fi
  if ((rc == 137)); then outcome=hang
  elif ((rc > 128)); then outcome=signal
  elif ((rc == 0)); then outcome=accepted
  elif ((rc == 1)); then outcome=defect
  elif grep -q -E 'std::|bad_alloc|vector::|basic_string|filesystem error|terminate called|Assertion|CHOLMOD|cholmod|Segmentation' "$W/out.txt"; then outcome=unclear
  elif [ -z "$line" ] || ((nerr > 1)); then outcome=unclear
  elif [ -e "$W/out.json" ] || [ -n "$(find "$W" -name '*.tmp*' -print -quit)" ]; then outcome=half-written
  else outcome=clear
  fi
  if [ "$expect" = "EXIT0" ]; then  # a sanitising case: the run succeeds, its check must hold
    if ((rc == 0)) && (cd "$W" && export W C G && bash -c "$note"); then outcome=clear; elif [ "$outcome" = clear ]; then outcome=unclear; fi
  fi
  count[$outcome]=$(( ${count[$outcome]:-0} + 1 ))
  verdict=ok
  if [ "$mark" = xfail ]; then
    if [ "$outcome" = clear ]; then verdict=XPASS; bad=$((bad + 1)); else verdict=XFAIL; fi
  elif [ "$outcome" != clear ]; then verdict=FAIL; bad=$((bad + 1))
  fi
  shown=${line:-$final}
  printf '%-28s %-12s %-5s rc=%-3s %s\n' "$id" "$outcome" "$verdict" "$rc" "${shown:0:220}" | tee -a "$work/outcomes.txt"
done < "$here/corpus.tsv"
rm -rf "$src/runs/_._.._escape"-* 2>/dev/null  # the run.sh traversal case's folder (inside runs/)

echo
echo "outcomes of $total cases:" $(for k in "${!count[@]}"; do printf '%s=%s ' "$k" "${count[$k]}"; done)
echo "$((total - bad)) passed, $bad failed"
((bad == 0))
