#!/bin/bash
# An unplugged cable (fault unplug=3:1: the pty closes, a new one opens behind
# the same --link a second later): record reconnects by itself, the recording
# goes on in the same file, and only the outage's samples are missing.
source "$(dirname "$0")/lib.sh"
start_virtual_device --route paper --seed 3 --speed 5 --faults unplug=3:1
start_record --out "$WORK/rec.csv" --reconnect-timeout 5
stop_record_at_end_of_stream
[ "$REC_STATUS" -eq 0 ] || fail "record failed"
grep -q "Reconnected" "$WORK/rec.err" || fail "record did not reconnect"
# The device prints its counters once it has seen the receiver close the
# port, which can be after record has exited: wait for them.
wait_for_text "$WORK/vd.err" "counters:" 10
sent=$(counter "$WORK/vd.err" samples_sent)
outage=$(counter "$WORK/vd.err" unplugged_samples)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
[ "$got" = "$sent" ] || fail "sent $sent, received $got"
[ "$lost" = "$outage" ] || fail "lost $lost, the outage held $outage"
[ "$outage" -ge 90 ] || fail "the outage held only $outage samples"
"$COMPARE" --sim paper 100 3 "$WORK/rec.csv" --by-seq || fail "samples differ"
# Issue 15: the outage is in the log as a gap record (docs/link.md "Outages").
gapline=$(grep -c "^# gap: from_s=" "$WORK/rec.csv")
[ "$gapline" = "1" ] || fail "the log has $gapline gap records, not 1"
grep "^# gap: " "$WORK/rec.csv" | grep -q "lost_samples=$outage," || fail "the gap record does not count the $outage samples"
echo "ok: $got samples, $lost lost in the outage"
