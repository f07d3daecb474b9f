#!/bin/bash
# A recorded log (basic.csv) streamed as text lines -> record (automatic
# encoding) at 115200 baud: the recorded log equals the log that was sent.
source "$(dirname "$0")/lib.sh"
"$CLI" virtual-device --log "$DATA/vectors/basic.csv" --encoding text --speed 10 --link "$WORK/tty" \
  >"$WORK/vd.out" 2>"$WORK/vd.err" &
VD=$!
PIDS+=($VD)
wait_for_path "$WORK/tty"
"$CLI" record --port "$WORK/tty" --baud 115200 --out "$WORK/rec.csv" 2>"$WORK/rec.err" &
REC=$!
PIDS+=($REC)
wait_for_text "$WORK/vd.err" "end of stream" 30
sleep 0.5
kill -INT "$REC"
wait "$REC" || fail "record failed"
grep -q "encoding=text" "$WORK/rec.err" || fail "record did not choose the text encoding"
[ "$(counter "$WORK/rec.err" bad_text_lines)" = 0 ] || fail "bad text lines"
"$COMPARE" --log "$DATA/vectors/basic.csv" "$WORK/rec.csv" || fail "recorded log differs from basic.csv"
echo "ok"
