#!/bin/bash
# socat feeds the conformance vector basic.bin into a pty -> record: the log
# equals basic.csv, with the vector's device info as metadata.
source "$(dirname "$0")/lib.sh"
socat -u "FILE:$DATA/vectors/basic.bin,ignoreeof" "PTY,link=$WORK/tty,raw,echo=0,wait-slave" 2>"$WORK/socat.err" &
PIDS+=($!)
wait_for_path "$WORK/tty"
"$CLI" record --port "$WORK/tty" --out "$WORK/rec.csv" --duration 3 2>"$WORK/rec.err" || fail "record failed"
"$COMPARE" --log "$DATA/vectors/basic.csv" "$WORK/rec.csv" || fail "recorded log differs from basic.csv"
[ "$(counter "$WORK/rec.err" lost_samples)" = 0 ] || fail "lost samples"
grep -q '^# device: ' "$WORK/rec.csv" || fail "no device metadata in the log"
echo "ok"
