#!/bin/bash
# A recorded log (basic.csv) streamed as text lines -> record (automatic
# encoding) at 115200 baud: the recorded log equals the log that was sent.
source "$(dirname "$0")/lib.sh"
start_virtual_device --log "$DATA/vectors/basic.csv" --encoding text --speed 10
start_record --baud 115200 --out "$WORK/rec.csv"
stop_record_at_end_of_stream
[ "$REC_STATUS" -eq 0 ] || fail "record failed"
grep -q "encoding=text" "$WORK/rec.err" || fail "record did not choose the text encoding"
[ "$(counter "$WORK/rec.err" bad_text_lines)" = 0 ] || fail "bad text lines"
"$COMPARE" --log "$DATA/vectors/basic.csv" "$WORK/rec.csv" || fail "recorded log differs from basic.csv"
echo "ok"
