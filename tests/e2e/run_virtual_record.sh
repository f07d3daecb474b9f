#!/bin/bash
# virtual-device -> pty -> record: the recorded log equals the simulated walk
# sample for sample; the counters of both ends agree; SIGINT ends record with
# status 0 and clean files; the raw capture replays to the same log.
source "$(dirname "$0")/lib.sh"
"$CLI" virtual-device --route paper --rate 100 --seed 4 --speed 25 --link "$WORK/tty" \
  >"$WORK/vd.out" 2>"$WORK/vd.err" &
PIDS+=($!)
VD=$!
wait_for_path "$WORK/tty"
"$CLI" record --port "$WORK/tty" --out "$WORK/rec.csv" --raw "$WORK/rec.raw" 2>"$WORK/rec.err" &
REC=$!
PIDS+=($REC)
wait_for_text "$WORK/vd.err" "end of stream" 30
sleep 0.5
kill -INT "$REC"
wait "$REC"; rc=$?
[ "$rc" -eq 0 ] || fail "record exited $rc after SIGINT"
wait "$VD"; vrc=$?
[ "$vrc" -eq 0 ] || fail "virtual-device exited $vrc"
grep -q "stopped: interrupted" "$WORK/rec.err" || fail "record did not say why it stopped"
"$COMPARE" --sim paper 100 4 "$WORK/rec.csv" || fail "recorded log differs from what was sent"
sent=$(counter "$WORK/vd.err" samples_sent)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
[ "$sent" = "$got" ] || fail "sent $sent samples, record decoded $got"
[ "$lost" = 0 ] || fail "record counted $lost lost samples"
"$CLI" record --port "$WORK/rec.raw" --out "$WORK/replay.csv" 2>"$WORK/replay.err" || fail "replay of the raw capture failed"
"$COMPARE" --log "$WORK/rec.csv" "$WORK/replay.csv" || fail "raw capture replays to a different log"
echo "ok: $got samples sent, recorded and replayed identically"
