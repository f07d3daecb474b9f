# Shared by the run_*.sh scenarios: arguments, a scratch folder, the processes
# each scenario starts (ended by their own pid at exit), and small waits.
set -u
CLI=$1
COMPARE=$2
DATA=$3
WORK=$(mktemp -d)
PIDS=()

cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  for f in "$WORK"/*.err; do
    [ -e "$f" ] && { echo "--- $f" >&2; cat "$f" >&2; }
  done
  exit 1
}

# wait_for_path PATH [SECONDS]
wait_for_path() {
  local n=$(( ${2:-5} * 20 ))
  for _ in $(seq 1 "$n"); do [ -e "$1" ] && return 0; sleep 0.05; done
  fail "$1 did not appear"
}

# wait_for_text FILE TEXT [SECONDS]
wait_for_text() {
  local n=$(( ${3:-20} * 20 ))
  for _ in $(seq 1 "$n"); do grep -q -- "$2" "$1" 2>/dev/null && return 0; sleep 0.05; done
  fail "'$2' did not appear in $1"
}

# counter FILE NAME: the last NAME=value on a "counters:" line
counter() {
  grep '^counters:' "$1" | tail -1 | grep -o "[ :]$2=[0-9]*" | cut -d= -f2
}

# start_virtual_device ARGS...: `footnav-cli virtual-device ARGS` behind the
# link $WORK/tty (its output in vd.out and vd.err); sets VD, waits for the pty.
start_virtual_device() {
  "$CLI" virtual-device "$@" --link "$WORK/tty" >"$WORK/vd.out" 2>"$WORK/vd.err" &
  VD=$!
  PIDS+=("$VD")
  wait_for_path "$WORK/tty"
}

# start_record ARGS...: `footnav-cli record --port $WORK/tty ARGS` (stderr in
# rec.err); sets REC.
start_record() {
  "$CLI" record --port "$WORK/tty" "$@" 2>"$WORK/rec.err" &
  REC=$!
  PIDS+=("$REC")
}

# stop_record_at_end_of_stream: once the virtual device says "end of stream",
# SIGINT the record started by start_record; sets REC_STATUS to its exit status.
stop_record_at_end_of_stream() {
  wait_for_text "$WORK/vd.err" "end of stream" 30
  sleep 0.5
  kill -INT "$REC"
  REC_STATUS=0
  wait "$REC" || REC_STATUS=$?
}
