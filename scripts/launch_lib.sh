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
  --no-postprocess    do not run scripts/postprocess.sh at the end
  --fluid-ranks N     run the fluid node on N MPI ranks of this host (mpirun -np N, shared memory;
                      [fluid] decomposition chooses the blocks; docs/fluid.md "Parallel (MPI)");
                      with scripts/run_two_hosts.sh the ranks span both hosts
  AEROELASTIC_BIN     environment: folder of the executables (default build/bin; PREFIX/bin
                      when run from an installation, cmake --install build --prefix PREFIX)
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
  if [ -n "$restart_dir$from_step" ]; then
    if [ -z "$restart_dir" ] || [ -z "$from_step" ]; then
      echo "$script: --restart RUN_DIR and --from-step K go together" >&2; exit 2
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
  else
    log_suffix=""
  fi
  if [ ! -f "$case_file" ]; then
    echo "$script: case file '$case_file' not found (give e.g. configs/delta_wing_coarse.toml)" >&2
    exit 2
  fi
  case_file=$(cd "$(dirname "$case_file")" && pwd)/$(basename "$case_file")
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
