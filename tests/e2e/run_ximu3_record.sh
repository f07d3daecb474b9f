#!/bin/bash
# A live walk from the virtual x-IMU3 (binary messages, 400 Hz inertial, 20 Hz
# magnetometer, u64 timestamps crossing 2^32) through a pseudo-terminal into
# `footnav-cli record`: the protocol is found from the stream, the host's
# start-up commands are answered (serial number and firmware in the log's
# header), the rates set are the ones it streams, and no sample is lost.
source "$(dirname "$0")/lib.sh"
start_virtual_device --protocol x-imu3 --route paper --rate 400 --seed 5 --speed 10
start_record --out "$WORK/rec.csv" --raw "$WORK/rec.raw"
stop_record_at_end_of_stream
[ "$REC_STATUS" -eq 0 ] || fail "record exited $REC_STATUS after SIGINT"
wait "$VD"; vrc=$?
[ "$vrc" -eq 0 ] || fail "virtual-device exited $vrc"
grep -q "protocol=x-imu3" "$WORK/rec.err" || fail "record did not recognise the x-IMU3"
grep -q "the x-IMU3 answered: name x-IMU3, serial number 0F00DF00, firmware v1.0.0" "$WORK/rec.err" ||
  fail "record did not report the device's answers"
grep -q "^# device: .*serial_number=0F00DF00" "$WORK/rec.csv" || fail "no serial number in the log header"
grep -q "^# device: .*firmware_version=v1.0.0" "$WORK/rec.csv" || fail "no firmware in the log header"
grep -q "^# rate_hz: 400" "$WORK/rec.csv" || fail "the log header does not say 400 Hz"
"$COMPARE" --sim paper 400 5 "$WORK/rec.csv" --ximu3 || fail "recorded log differs from what was sent"
wait_for_text "$WORK/vd.err" "counters:" 10  # printed after the receiver closes the port
sent=$(counter "$WORK/vd.err" samples_sent)
got=$(counter "$WORK/rec.err" samples)
lost=$(counter "$WORK/rec.err" lost_samples)
damaged=$(( $(counter "$WORK/rec.err" unknown_id) + $(counter "$WORK/rec.err" bad_length) + $(counter "$WORK/rec.err" bad_escape) ))
answers=$(counter "$WORK/vd.err" answers)
[ "$sent" = "$got" ] || fail "sent $sent samples, record decoded $got"
[ "$lost" = 0 ] || fail "record counted $lost lost samples"
[ "$damaged" = 0 ] || fail "record counted $damaged damaged frames"
[ "$answers" -ge 10 ] || fail "the virtual x-IMU3 answered only $answers commands"
# The raw capture replays to the same log (content-detected, no commands sent).
"$CLI" record --port "$WORK/rec.raw" --out "$WORK/replay.csv" 2>"$WORK/replay.err" || fail "replay of the raw capture failed"
"$COMPARE" --log "$WORK/rec.csv" "$WORK/replay.csv" || fail "raw capture replays to a different log"
echo "ok: $got samples at 400 Hz sent, recorded and replayed identically; $answers answers"
