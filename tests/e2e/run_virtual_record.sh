#!/bin/bash
# virtual-device -> pty -> record: the recorded log equals the simulated walk
# sample for sample; the counters of both ends agree; SIGINT ends record with
# status 0 and clean files; the raw capture replays to the same log.
source "$(dirname "$0")/lib.sh"
start_virtual_device --route paper --rate 100 --seed 4 --speed 25
start_record --out "$WORK/rec.csv" --raw "$WORK/rec.raw"
stop_record_at_end_of_stream
[ "$REC_STATUS" -eq 0 ] || fail "record exited $REC_STATUS after SIGINT"
wait "$VD"; vrc=$?
[ "$vrc" -eq 0 ] || fail "virtual-device exited $vrc"
grep -q "stopped: interrupted" "$WORK/rec.err" || fail "record did not say why it stopped"
"$COMPARE" --sim paper 100 4 "$WORK/rec.csv" || fail "recorded log differs from what was sent"
wait_for_text "$WORK/vd.err" "counters:" 10  # printed after the receiver closes the port
sent=$(counter "$WORK/vd.err" samples_sent)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
[ "$sent" = "$got" ] || fail "sent $sent samples, record decoded $got"
[ "$lost" = 0 ] || fail "record counted $lost lost samples"
"$CLI" record --port "$WORK/rec.raw" --out "$WORK/replay.csv" 2>"$WORK/replay.err" || fail "replay of the raw capture failed"
"$COMPARE" --log "$WORK/rec.csv" "$WORK/replay.csv" || fail "raw capture replays to a different log"
echo "ok: $got samples sent, recorded and replayed identically"
