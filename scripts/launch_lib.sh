# Shared by scripts/run.sh and scripts/run_two_hosts.sh (sourced, not run): the command line,
# the run folder, the fresh DDS domain and run id, live progress from the coupler's log, waiting
# for the three nodes and forwarding Ctrl-C / SIGTERM to the coupler, and the post-processing at
# the end. How the run ended is the nodes' word (exit codes, summary.json; build/bin/run_summary
# prints it and gives the exit code, docs/exit_codes.md), never read from log text.
# The sourcing script defines start_node NAME LOGFILE ARGS... (start one node in the background
# and leave its pid in $!) and may define cleanup_extra (called on every exit).

launch_usage_options() {
  cat <<'USAGE'
  CASE.toml           case file (default configs/delta_wing_coarse.toml)
  --out DIR           run folder (default runs/<case name>-<date>-<time>); per-node logs
                      <node>.log, the resolved configurations, history.csv, summary.json land there
  --structure M       structural model: corotational | von-karman | linear  (structure.model)
  --q-psi Q           free-stream dynamic pressure [psi]  (case.dynamic_pressure_psi)
  --set S.K=V         any other case-file override, passed to all three nodes
  --restart RUN_DIR   continue the run in RUN_DIR (its coupler_node.resolved.toml: the case and
  --from-step K       overrides it ran with) from its checkpoints of step K ([coupler] restart_step);
                      history.csv / iterations.log are cut back to step K and continued; this
                      launch's logs are <node>.restart-K.log
  --continue-from OLD_RUN   with --from-step K: a new run folder (--out NEW, new or empty; default
                      runs/<case name>-<date>-<time>) that continues OLD_RUN from its complete
                      checkpoint set of step K with the case OLD_RUN ran with and the overrides;
                      of the keys a restart keeps fixed only the dynamic pressure may differ
                      (--q-psi Q or --set case.dynamic_pressure_pa=...); any other is refused,
                      named (exit 2). NEW continues at step K+1; its history.csv begins with
                      OLD_RUN's steps 1..K; summary.json says "continued_from"; OLD_RUN is only
                      read (docs/coupling.md section 6, "Continuation to another dynamic pressure")
  --no-postprocess    do not run scripts/postprocess.sh at the end
  --fluid-ranks N     run the fluid node on N MPI ranks of this host (mpirun -np N, shared memory;
                      [fluid] decomposition chooses the blocks; docs/fluid.md "Parallel (MPI)");
                      with scripts/run_two_hosts.sh the ranks span both hosts
  AEROELASTIC_BIN     environment: folder of the executables (default build/bin; PREFIX/bin
                      when run from an installation, cmake --install build --prefix PREFIX)
  OMP_NUM_THREADS     environment: the fluid's OpenMP threads (default: one a core); runs side
                      by side: 1 each (docs/performance.md)
  OMP_WAIT_POLICY     environment: passive unless set (waiting threads sleep: a shared machine
                      costs no more than its lost cores); active spins (docs/performance.md)
  Exit status: 0 completed (and post-processed); else the code of the node that failed (also
  when it failed after the coupler completed the run), 128 + N when stopped by signal N
  (Ctrl-C 130), or post-processing's code (docs/exit_codes.md)
USAGE
}

launch_parse() {
  case_file="$here/configs/delta_wing_coarse.toml"
  out=""
  overrides=()
  restart_dir=""
  continue_dir=""
  from_step=""
  postprocess=1
  case_given=0
  fluid_ranks=1
  while (($#)); do
    case "$1" in
      --out) out=$2; shift ;;
      --structure) overrides+=(--set "structure.model=\"$2\""); shift ;;
      --q-psi) overrides+=(--set "case.dynamic_pressure_psi=$2"); shift ;;
      --set) overrides+=(--set "$2"); shift ;;
      --restart) restart_dir=$2; shift ;;
      --continue-from) continue_dir=$2; shift ;;
      --from-step) from_step=$2; shift ;;
      --no-postprocess) postprocess=0 ;;
      --fluid-ranks) fluid_ranks=$2; shift
        if ! [[ "$fluid_ranks" =~ ^[0-9]+$ ]] || ((fluid_ranks < 1)); then
          echo "$script: --fluid-ranks '$fluid_ranks': give a rank count >= 1" >&2; exit 2
        fi ;;
      -h|--help) launch_help; exit 0 ;;
      --*) echo "$script: unknown option '$1' (see --help)" >&2; exit 2 ;;
      *) case_file=$1; case_given=1 ;;
    esac
    shift
  done
  log_suffix=""
  if [ -n "$continue_dir" ]; then
    launch_parse_continuation
  elif [ -n "$restart_dir$from_step" ]; then
    if [ -z "$restart_dir" ] || [ -z "$from_step" ]; then
      echo "$script: --restart RUN_DIR (or --continue-from OLD_RUN) and --from-step K go together" >&2; exit 2
    fi
    if ! [[ "$from_step" =~ ^[0-9]+$ ]] || ((from_step < 1)); then
      echo "$script: --from-step '$from_step': give a step number >= 1 with checkpoints in RUN_DIR/checkpoints" >&2; exit 2
    fi
    if [ ! -f "$restart_dir/coupler_node.resolved.toml" ]; then
      echo "$script: --restart $restart_dir: no coupler_node.resolved.toml there (give the run folder of an earlier run)" >&2
      exit 2
    fi
    if ((case_given)) || [ -n "$out" ]; then
      echo "$script: --restart takes the case and the folder from RUN_DIR: leave out CASE.toml and --out" >&2; exit 2
    fi
    if ((${#overrides[@]})); then
      echo "$script: warning: an override with --restart of a key that enters the restart hash (the 'restart' column" \
           "of docs/configuration.md: all but the run's length, outputs and timeouts) makes the checkpoints refused" >&2
    fi
    out=$(cd "$restart_dir" && pwd)
    # The resolved configuration of the run holds every key it ran with (defaults and overrides).
    case_file="$out/coupler_node.resolved.toml"
    # Kept aside: the nodes rewrite <node>.resolved.toml when they start.
    cp "$case_file" "$out/restart-$from_step.case.toml"
    case_file="$out/restart-$from_step.case.toml"
    overrides+=(--set "coupler.restart_step=$from_step")
    log_suffix=".restart-$from_step"
  fi
  if [ ! -f "$case_file" ]; then
    echo "$script: case file '$case_file' not found (give e.g. configs/delta_wing_coarse.toml)" >&2
    exit 2
  fi
  case_file=$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")
}

# --continue-from OLD_RUN --from-step K (docs/coupling.md section 6, "Continuation to another
# dynamic pressure"): the checks of the command line and of OLD_RUN that need no executable; the
# case is OLD_RUN's resolved configuration (every key it ran with), read from there.
launch_parse_continuation() {
  local old=$continue_dir
  if [ -n "$restart_dir" ]; then
    echo "$script: --continue-from and --restart exclude each other: --restart RUN_DIR continues a run in its own" \
         "folder, --continue-from OLD_RUN --from-step K starts a new one (--out NEW) from OLD_RUN's checkpoints" >&2
    exit 2
  fi
  if [ -z "$from_step" ]; then
    echo "$script: --continue-from $old needs --from-step K: the step of OLD_RUN's checkpoint set to start from" >&2
    exit 2
  fi
  if ! [[ "$from_step" =~ ^[0-9]+$ ]] || ((10#$from_step < 1)); then
    echo "$script: --from-step '$from_step': give a step number >= 1 with a complete checkpoint set in $old/checkpoints" >&2
    exit 2
  fi
  from_step=$((10#$from_step))
  if ((case_given)); then
    echo "$script: --continue-from takes the case from OLD_RUN (its coupler_node.resolved.toml): leave out CASE.toml" \
         "(the dynamic pressure: --q-psi Q or --set case.dynamic_pressure_pa=...)" >&2
    exit 2
  fi
  if [ ! -d "$old" ]; then
    echo "$script: --continue-from $old: no such folder (give the run folder of an earlier run)" >&2
    exit 2
  fi
  if [ ! -f "$old/coupler_node.resolved.toml" ]; then
    echo "$script: --continue-from $old: no coupler_node.resolved.toml there (give the run folder of an earlier run)" >&2
    exit 2
  fi
  old=$(cd "$old" && pwd)
  continue_dir=$old
  # A set is complete when the coupler's file of the step is there (it is written last) with
  # both nodes' files.
  local k n complete=() missing=() f
  k=$(printf '%06d' "$from_step")
  for n in fluid_node structure_node coupler_node; do
    [ -f "$old/checkpoints/${n}_step_$k.bin" ] || missing+=("${n}_step_$k.bin")
  done
  if ((${#missing[@]})); then
    for f in "$old"/checkpoints/coupler_node_step_??????.bin; do
      [ -f "$f" ] || continue
      k=${f##*_step_}; k=${k%.bin}
      [ -f "$old/checkpoints/fluid_node_step_$k.bin" ] && [ -f "$old/checkpoints/structure_node_step_$k.bin" ] &&
        complete+=("$((10#$k))")
    done
    echo "$script: --continue-from $old --from-step $from_step: no complete checkpoint set of step $from_step in" \
         "$old/checkpoints (missing ${missing[*]}); steps with a complete set: ${complete[*]:-none}" \
         "(checkpoints are written every [coupler] checkpoint_interval steps)" >&2
    exit 2
  fi
  if [ -n "$out" ]; then launch_check_new_folder "$out"; fi
  case_file="$old/coupler_node.resolved.toml"
}

# The folder of a continuation: new, or empty, and not inside OLD_RUN (which is only read).
launch_check_new_folder() {
  local new=$1 abs
  if [ -e "$new" ] && { [ ! -d "$new" ] || [ -n "$(ls -A "$new" 2>/dev/null)" ]; }; then
    echo "$script: --out $new: exists and is not an empty folder: a continuation starts a new run folder" \
         "(give a new --out, or empty it)" >&2
    exit 2
  fi
  abs=$(realpath -m "$new")
  case "$abs/" in
    "$continue_dir/"*)
      echo "$script: --out $new: inside $continue_dir: a continuation leaves OLD_RUN as it is (give a folder outside it)" >&2
      exit 2 ;;
  esac
}

# Makes the continuation's run folder $out: the case (OLD_RUN's resolved configuration; without
# its dynamic pressure when an override gives one, so that either unit may be given), checked by
# coupler_node --check-continuation against OLD_RUN's checkpoint set of step K (the restart-hash
# rule, config::judge_restart_hash: a refusal names each key that differs) before anything is
# written; then the set, the restart records and the histories a restart cuts back are copied into
# $out, and the launch is a restart there from step K ([coupler] restart_step, with
# continued_from and continued_from_step). On any failure nothing is left in $out.
launch_prepare_continuation() {
  local old=$continue_dir k q_given=0 o tmp said rc esc
  launch_check_new_folder "$out"
  out=$(realpath -m "$out")
  for o in "${overrides[@]}"; do
    case "$o" in case.dynamic_pressure_psi=* | case.dynamic_pressure_pa=*) q_given=1 ;; esac
  done
  tmp=$(mktemp "${TMPDIR:-/tmp}/aero_continue_XXXXXX") || { echo "$script: cannot make a temporary file" >&2; exit 6; }
  if ((q_given)); then
    awk '/^\[.*\]$/ { section = $0 }
         section == "[case]" && /^dynamic_pressure_(pa|psi) = / { next }
         { print }' "$old/coupler_node.resolved.toml" >"$tmp"
  else
    cp "$old/coupler_node.resolved.toml" "$tmp"
  fi || { rm -f "$tmp"; echo "$script: cannot read $old/coupler_node.resolved.toml" >&2; exit 2; }
  esc=${old//\\/\\\\}
  esc=${esc//\"/\\\"}
  overrides+=(--set "coupler.restart_step=$from_step" --set "coupler.continued_from=\"$esc\""
              --set "coupler.continued_from_step=$from_step")
  said=$("$bin/coupler_node" --config "$tmp" "${overrides[@]}" --log-level info --check-continuation 2>&1)
  rc=$?
  if ((rc != 0)); then
    rm -f "$tmp"
    # The tool's final line is its ERROR line (docs/exit_codes.md); a bad override prints its usage first.
    said=$(printf '%s\n' "$said" | grep -E '\[coupler_node\] ERROR ' | tail -1 | sed 's/^.*\[coupler_node\] ERROR  *//')
    echo "$script: --continue-from $old --from-step $from_step: ${said:-refused (exit $rc)}" >&2
    exit "$rc"
  fi
  said=$(printf '%s\n' "$said" | grep -E '\[coupler_node\] INFO ' | tail -1 | sed 's/^.*\[coupler_node\] INFO  *//')
  [ -z "$said" ] || echo "$script: $said"
  local made=0 fail=""
  if [ ! -d "$out" ]; then mkdir -p "$out" && made=1 || fail="cannot create $out"; fi
  k=$(printf '%06d' "$from_step")
  if [ -z "$fail" ]; then
    (
      mkdir -p "$out/checkpoints" &&
        cp "$old/checkpoints/fluid_node_step_$k.bin" "$old/checkpoints/structure_node_step_$k.bin" \
          "$old/checkpoints/coupler_node_step_$k.bin" "$out/checkpoints/" &&
        for o in "$old"/checkpoints/restart_config_*.txt; do
          [ ! -f "$o" ] || cp "$o" "$out/checkpoints/" || exit 1
        done &&
        for o in history.csv iterations.log timing.csv fluid_history.csv; do
          [ ! -f "$old/$o" ] || cp "$old/$o" "$out/$o" || exit 1
        done &&
        cp "$tmp" "$out/continue-$from_step.case.toml"
    ) || fail="cannot copy OLD_RUN's checkpoint set and histories into $out (disk full?)"
  fi
  rm -f "$tmp"
  if [ -n "$fail" ]; then
    if ((made)); then rm -rf "$out"; else find "$out" -mindepth 1 -delete 2>/dev/null; fi
    echo "$script: --continue-from $old --from-step $from_step: $fail; nothing left in it" >&2
    exit 6
  fi
  case_file="$out/continue-$from_step.case.toml"
  echo "$script: continuing $old from step $from_step in $out (its checkpoint set of step $from_step," \
       "history.csv and the restart records copied; $old is not written to)"
}

launch_prepare() {
  nodes=(fluid_node structure_node coupler_node)
  for n in "${nodes[@]}"; do
    if [ ! -x "$bin/$n" ]; then
      if ((aero_installed)); then
        echo "$script: $bin/$n missing: this installation is incomplete (cmake --install build --prefix PREFIX installs it)" >&2
        exit 1
      fi
      echo "$script: $bin/$n missing: setting up (scripts/setup.sh)"
      "$here/scripts/setup.sh" || { echo "$script: setup failed" >&2; exit 1; }
      break
    fi
  done
  case_name=$(sed -n 's/^[[:space:]]*name[[:space:]]*=[[:space:]]*"\([^"]*\)".*/\1/p' "$case_file" | head -1)
  # One safe folder-name component (as the nodes' config::run_folder_name): no '/', no "..", no
  # spaces, at most 64 characters, so that the run folder stays under runs/ and the run id is short.
  case_name=$(printf '%s' "$case_name" | LC_ALL=C tr -c 'A-Za-z0-9._-' '_' | cut -c1-64)
  case_name=${case_name/#./_}
  stamp=$(date +%Y%m%d-%H%M%S)
  [ -n "$out" ] || out="$aero_runs/${case_name:-run}-$stamp"
  if [ -n "$continue_dir" ]; then launch_prepare_continuation; fi
  mkdir -p "$out" || { echo "$script: cannot create $out" >&2; exit 1; }
  out=$(cd "$out" && pwd)
  # A fresh domain (1..200) and run id per run (and per restart).
  domain=$(( (RANDOM + $$) % 200 + 1 ))
  run_id="${case_name:-run}-$stamp-$$"
  common=(--config "$case_file" --domain "$domain" --run-id "$run_id" --run-dir "$out" "${overrides[@]}")
  coupler_log="$out/coupler_node$log_suffix.log"
  rm -f "$out/progress.txt"   # of an earlier launch in this folder (a restart)
  # An updating progress line only on a terminal that can redraw it.
  interactive=0
  if [ -t 1 ] && [ "${TERM:-dumb}" != dumb ]; then interactive=1; fi
}

declare -A pid
progress_pid=""
ticker_pid=""

launch_stop_all() {
  local k alive
  for k in "${nodes[@]}"; do [ -n "${pid[$k]:-}" ] && kill -TERM "${pid[$k]}" 2>/dev/null; done
  for _ in $(seq 20); do
    alive=0
    for k in "${nodes[@]}"; do [ -n "${pid[$k]:-}" ] && kill -0 "${pid[$k]}" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  for k in "${nodes[@]}"; do [ -n "${pid[$k]:-}" ] && kill -KILL "${pid[$k]}" 2>/dev/null; done
  for k in "${nodes[@]}"; do [ -n "${pid[$k]:-}" ] && wait "${pid[$k]}" 2>/dev/null; done
  return 0
}

launch_stop_progress() {
  if [ -n "$ticker_pid" ]; then
    for _ in $(seq 30); do kill -0 "$ticker_pid" 2>/dev/null || break; sleep 0.1; done  # its last line
    kill "$ticker_pid" 2>/dev/null && printf '\n'
    wait "$ticker_pid" 2>/dev/null
    ticker_pid=""
  fi
  if [ -n "$progress_pid" ]; then
    for _ in $(seq 30); do kill -0 "$progress_pid" 2>/dev/null || break; sleep 0.1; done  # the last lines
    kill "$progress_pid" 2>/dev/null
    wait "$progress_pid" 2>/dev/null
    progress_pid=""
    sleep 0.1
  fi
}

launch_cleanup() {
  launch_stop_all
  launch_stop_progress
  if declare -F cleanup_extra >/dev/null; then cleanup_extra; fi
}

# Starts the three nodes (start_node of the sourcing script, each in a session of its own: a
# Ctrl-C on the terminal reaches only this script, which forwards it to the coupler) and the live
# progress display.
launch_start() {
  echo "$script: case $case_file, run folder $out, DDS domain $domain, run id $run_id"
  # OpenMP threads that wait sleep instead of spinning unless the environment says otherwise
  # (docs/performance.md, "OpenMP wait policy"): the coarse case beside one busy process took
  # 10x longer with libgomp's spinning default and the same time as on the idle machine with
  # passive waiting; idle, both cost the same. OMP_WAIT_POLICY=active for cores of the run alone.
  export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
  interrupted=""
  trap 'launch_forward 2' INT
  trap 'launch_forward 15' TERM
  : >"$coupler_log"
  for n in "${nodes[@]}"; do
    start_node "$n" "$out/$n$log_suffix.log" "${common[@]}"
    pid[$n]=$!
  done
  # Progress on the terminal (docs/coupling.md section 5): step k of N, percent, elapsed and
  # estimated remaining time, tip amplitude; the info lines of the start and the end; warnings
  # and errors. On an interactive terminal the progress is one line, redrawn every second from
  # the coupler's RUN_DIR/progress.txt; otherwise (a pipe, a log, CI) the coupler's progress lines
  # as it logs them (every [coupler] progress_interval steps), without the numerical detail that
  # the log keeps. The per-node logs stay whole; tail ends by itself once the coupler has exited.
  local shown='\[coupler_node\] (INFO  (step [0-9]+ |restart|coupled run|mapping built|stopped)|WARN|ERROR)'
  local lead=''
  if ((interactive)); then
    shown='\[coupler_node\] (INFO  (restart|coupled run|mapping built|stopped)|WARN|ERROR)'
    lead=$'\r\033[K'   # back to the start of the line and clear it: the updating line is there
  fi
  tail -n +1 -F --pid="${pid[coupler_node]}" "$coupler_log" 2>/dev/null > >(
    grep --line-buffered -E "$shown" |
      sed -u -e 's/^[^ ]* \[coupler_node\] \(INFO  \)\{0,1\}/  /' -e 's/  |  .*//' -e "s/^/$lead/") &
  progress_pid=$!
  if ((interactive)); then
    (
      local line cols t0=$SECONDS
      while :; do
        # The width now (the window may be resized), from the terminal itself: the line must
        # not wrap, or the carriage return no longer goes back to its start.
        cols=$(stty size < /dev/tty 2>/dev/null | awk '{ print $2 }')
        [[ "$cols" =~ ^[0-9]+$ ]] && ((cols > 20)) || cols=80
        alive=0
        kill -0 "${pid[coupler_node]}" 2>/dev/null && alive=1
        line=""
        [ -s "$out/progress.txt" ] && { IFS= read -r line < "$out/progress.txt" || true; }
        [ -n "$line" ] || line="starting: handshake, steady flow and initial state ($((SECONDS - t0)) s)"
        printf '\r\033[K  %s' "${line:0:$((cols - 3))}"
        ((alive)) || break
        sleep 1
      done
      printf '\n'
    ) &
    ticker_pid=$!
  fi
}

# SIGINT / SIGTERM to this script: the coupler is told (it stops the run after the current step,
# tells the nodes, writes summary.json "stopped"); launch_wait waits for it.
launch_forward() {
  if [ -n "$interrupted" ]; then return; fi
  interrupted=$1
  echo "$script: interrupted: stopping the run after the current step (the coupler tells the nodes)" >&2
  [ -n "${pid[coupler_node]:-}" ] && kill -TERM "${pid[coupler_node]}" 2>/dev/null
}

# Waits for the coupler, whose exit and summary.json say how the run ended (docs/exit_codes.md).
# A physics node that dies by itself first gives the coupler a liveliness lease and more to
# notice; a coupler that does not end in time (or after a forwarded signal) is stopped. Then the
# rest is stopped and build/bin/run_summary writes the final state if the coupler could not,
# prints the outcome line and gives the exit code. No log text is read here.
launch_wait() {
  local n first="" deadline="" alive
  local -A code
  while :; do
    if [ -z "$deadline" ]; then wait -n "${pid[@]}" 2>/dev/null; else sleep 0.2; fi
    for n in "${nodes[@]}"; do
      [ -n "${code[$n]:-}" ] && continue
      kill -0 "${pid[$n]}" 2>/dev/null && continue
      wait "${pid[$n]}"; code[$n]=$?
      if ((code[$n] != 0)) && [ -z "$first" ] && [ -z "$interrupted" ]; then first=$n; fi
    done
    [ -n "${code[coupler_node]:-}" ] && break
    if [ -n "$interrupted" ] && [ -z "$deadline" ]; then deadline=$((SECONDS + ${AERO_STOP_GRACE_S:-30})); fi
    if [ -n "$first" ] && [ -z "$deadline" ]; then deadline=$((SECONDS + ${AERO_LAUNCH_GRACE_S:-10})); fi
    if [ -n "$deadline" ] && ((SECONDS >= deadline)); then
      kill -TERM "${pid[coupler_node]}" 2>/dev/null
      for _ in $(seq 20); do kill -0 "${pid[coupler_node]}" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "${pid[coupler_node]}" 2>/dev/null
    fi
  done
  # The physics nodes end by themselves (STOP, ABORT or the coupler's lost liveliness); a lease
  # and a little more, then whatever is left is stopped.
  for _ in $(seq 40); do
    alive=0
    for n in fluid_node structure_node; do kill -0 "${pid[$n]}" 2>/dev/null && alive=1; done
    ((alive)) || break
    sleep 0.1
  done
  local late=()
  for n in "${nodes[@]}"; do
    if [ -z "${code[$n]:-}" ] && ! kill -0 "${pid[$n]}" 2>/dev/null; then wait "${pid[$n]}"; code[$n]=$?; fi
    # Still running: stopped below; its exit code is then this script's signal, not its own.
    [ -z "${code[$n]:-}" ] && late+=(--late "$n")
  done
  launch_stop_all
  for n in "${nodes[@]}"; do
    if [ -z "${code[$n]:-}" ]; then wait "${pid[$n]}" 2>/dev/null; code[$n]=$?; fi
  done
  launch_stop_progress
  trap - INT TERM
  local args=("$out" --script "$script" --log-suffix "$log_suffix" --run-id "$run_id")
  [ -n "$first" ] && args+=(--first "$first")
  [ -n "$interrupted" ] && args+=(--interrupted "$interrupted")
  for n in "${nodes[@]}"; do args+=("$n=${code[$n]}"); done
  args+=("${late[@]}")
  # The outcome line (stderr) is kept for the end: after a completed run whose physics node
  # then failed, the run is post-processed first and the failure is still the last word.
  local said
  said=$(mktemp "${TMPDIR:-/tmp}/aero_outcome_XXXXXX") || said=/dev/null
  run_status=$("$bin/run_summary" "${args[@]}" 2>"$said")
  run_code=$?
  run_outcome=""
  [ "$said" = /dev/null ] || { run_outcome=$(cat "$said"); rm -f "$said"; }
  if ((run_code != 0)) && [ "$run_status" != completed ]; then
    [ -z "$run_outcome" ] || echo "$run_outcome" >&2
    if declare -F cleanup_extra >/dev/null; then cleanup_extra; fi
    echo "$script: logs in $out" >&2
    exit "$run_code"
  fi
  if ((run_code == 0)) && [ -n "$run_outcome" ]; then echo "$run_outcome" >&2; fi  # its warnings
}

launch_finish() {
  if declare -F cleanup_extra >/dev/null; then cleanup_extra; fi
  if [ "$run_status" = transport-check ]; then
    # Its last line says plainly that nothing physical was computed (summary.json's verdict).
    echo "$script: all three nodes finished cleanly; logs in $out"
    echo "$script: transport check: no physics computed (synthetic fields exchanged and checked; [coupler] mode = \"coupled\" runs the case): nothing to post-process"
    exit 0
  fi
  if ((run_code == 0)); then
    echo "$script: all three nodes finished cleanly; logs and results in $out"
  else
    echo "$script: the coupled run completed, but a node failed after it (below); logs and results in $out"
  fi
  local rc=0
  if [ "$run_status" != completed ]; then
    echo "$script: no summary.json from this run: nothing to post-process"
  elif ((postprocess)); then
    echo "$script: post-processing (scripts/postprocess.sh $out)"
    AEROELASTIC_BIN="$bin" "$here/scripts/postprocess.sh" "$out" || rc=$?
    if ((rc != 0)); then
      echo "$script: scripts/postprocess.sh failed (exit $rc); the run itself completed (history.csv, summary.json)" >&2
    fi
  fi
  # A node's failure after the completed run is the last line and the exit code (its code comes
  # before post-processing's: the node's failure is the one a restart or a fix must address).
  if ((run_code != 0)); then
    echo "$run_outcome" >&2
    exit "$run_code"
  fi
  exit "$rc"
}
