#!/bin/bash
# The virtual x-IMU3 starting in ASCII form; `record` asks for binary (its
# default), so the stream switches form mid-session after `apply`: every
# sample still arrives, none lost. Then recorded x-IMU3 byte streams (the
# spec's vectors, whatever their file names) open in `process` by content.
source "$(dirname "$0")/lib.sh"
start_virtual_device --protocol x-imu3 --encoding ascii --route paper --rate 400 --seed 6 --speed 10
start_record --out "$WORK/rec.csv"
stop_record_at_end_of_stream
[ "$REC_STATUS" -eq 0 ] || fail "record exited $REC_STATUS after SIGINT"
wait "$VD"
grep -q "protocol=x-imu3 form=mixed" "$WORK/rec.err" || fail "the stream did not switch from ASCII to binary"
wait_for_text "$WORK/vd.err" "counters:" 10  # printed after the receiver closes the port
sent=$(counter "$WORK/vd.err" samples_sent)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
[ "$sent" = "$got" ] || fail "sent $sent samples, record decoded $got"
[ "$lost" = 0 ] || fail "record counted $lost lost samples"
"$COMPARE" --sim paper 400 6 "$WORK/rec.csv" --ximu3 >/dev/null 2>&1 && fail "ASCII (4 decimals) cannot equal the f32 walk"
V="$DATA/vectors/ximu3"
cp "$V/binary.bin" "$WORK/walk.dat"  # no telling extension
for f in "$WORK/walk.dat" "$V/ascii.txt" "$V/hostile.bin"; do
  "$CLI" process "$f" --json >"$WORK/p.json" 2>"$WORK/p.err" || fail "process $f failed"
  grep -q '"accel_clipped_samples": 0' "$WORK/p.json" || fail "process $f: no clipping count"
done
grep -q '"samples": 789' "$WORK/p.json" || fail "process hostile.bin: not the 789 recovered samples"
grep -q "12 of 845 frames damaged" "$WORK/p.err" || fail "process hostile.bin did not say what was skipped"
echo "ok: $got samples across the form switch; the vectors open in process"
