#!/bin/bash
# The writer end closes mid-stream: record reports the hang-up at once, keeps
# its log valid (every sample equal to what was sent), waits its reconnect
# timeout and exits 4.
source "$(dirname "$0")/lib.sh"
start_virtual_device --route paper --seed 2 --speed 2
start_record --out "$WORK/rec.csv" --raw "$WORK/rec.raw" --reconnect-timeout 2
wait_for_text "$WORK/vd.err" "streaming" 10
sleep 2
kill "$VD"  # the module goes away mid-walk
start=$(date +%s%N)
wait "$REC"; rc=$?
elapsed=$(( ($(date +%s%N) - start) / 1000000 ))  # ms
[ "$rc" -eq 4 ] || fail "record exited $rc, expected 4"
grep -q "Lost the connection" "$WORK/rec.err" || fail "the hang-up was not reported"
grep -q "did not come back within 2 s" "$WORK/rec.err" || fail "the reconnect timeout was not said"
[ "$elapsed" -ge 1800 ] && [ "$elapsed" -lt 6000 ] || fail "record took $elapsed ms to give up (timeout 2 s)"
"$COMPARE" --sim paper 100 2 "$WORK/rec.csv" --prefix --min 200 || fail "the log is not valid up to the hang-up"
"$CLI" record --port "$WORK/rec.raw" --out "$WORK/replay.csv" 2>"$WORK/replay.err" || fail "raw replay failed"
"$COMPARE" --log "$WORK/rec.csv" "$WORK/replay.csv" || fail "raw capture and log disagree"
echo "ok: exit 4 after ${elapsed} ms"
