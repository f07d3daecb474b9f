#!/bin/bash
# An unplugged cable (fault unplug=3:1: the pty closes, a new one opens behind
# the same --link a second later): record reconnects by itself, the recording
# goes on in the same file, and only the outage's samples are missing.
source "$(dirname "$0")/lib.sh"
"$CLI" virtual-device --route paper --seed 3 --speed 5 --faults unplug=3:1 --link "$WORK/tty" \
  >"$WORK/vd.out" 2>"$WORK/vd.err" &
VD=$!
PIDS+=($VD)
wait_for_path "$WORK/tty"
"$CLI" record --port "$WORK/tty" --out "$WORK/rec.csv" --reconnect-timeout 5 2>"$WORK/rec.err" &
REC=$!
PIDS+=($REC)
wait_for_text "$WORK/vd.err" "end of stream" 30
sleep 0.5
kill -INT "$REC"
wait "$REC" || fail "record failed"
grep -q "Reconnected" "$WORK/rec.err" || fail "record did not reconnect"
sent=$(counter "$WORK/vd.err" samples_sent)
outage=$(counter "$WORK/vd.err" unplugged_samples)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
[ "$got" = "$sent" ] || fail "sent $sent, received $got"
[ "$lost" = "$outage" ] || fail "lost $lost, the outage held $outage"
[ "$outage" -ge 90 ] || fail "the outage held only $outage samples"
"$COMPARE" --sim paper 100 3 "$WORK/rec.csv" --by-seq || fail "samples differ"
echo "ok: $got samples, $lost lost in the outage"
