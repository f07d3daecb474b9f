#!/bin/bash
# socat writes basic.bin and exits (the writer hangs up): record reports it,
# its log stays valid, and it exits 4 after --reconnect-timeout.
source "$(dirname "$0")/lib.sh"
socat -u "FILE:$DATA/vectors/basic.bin" "PTY,link=$WORK/tty,raw,echo=0,wait-slave" 2>"$WORK/socat.err" &
PIDS+=($!)
wait_for_path "$WORK/tty"
"$CLI" record --port "$WORK/tty" --out "$WORK/rec.csv" --reconnect-timeout 1 2>"$WORK/rec.err"
rc=$?
[ "$rc" -eq 4 ] || fail "record exited $rc, expected 4"
grep -q "Lost the connection" "$WORK/rec.err" || fail "the hang-up was not reported"
"$COMPARE" --log "$DATA/vectors/basic.csv" "$WORK/rec.csv" --prefix || fail "the log is not valid"
echo "ok"
