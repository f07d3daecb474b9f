#!/bin/bash
# 1 kHz through a pty with all three estimators running (short CTest version
# of the 60 s run in docs/link.md): zero samples lost. A correctness check,
# not a speed assertion.
source "$(dirname "$0")/lib.sh"
start_virtual_device --route paper --rate 1000 --loop
"$CLI" live --port "$WORK/tty" --duration 5 --json --out "$WORK/out" >"$WORK/live.json" 2>"$WORK/live.err" \
  || fail "live failed"
got=$(counter "$WORK/live.err" samples)
lost=$(counter "$WORK/live.err" lost_samples)
crc=$(counter "$WORK/live.err" crc_errors)
[ "$got" -ge 4000 ] || fail "only $got samples in 5 s at 1 kHz"
[ "$lost" = 0 ] || fail "$lost samples lost at 1 kHz"
[ "$crc" = 0 ] || fail "$crc CRC errors at 1 kHz"
grep -q '"format": "footnav-metrics/1"' "$WORK/live.json" || fail "no metrics JSON"
for f in ins kf oekf; do [ -s "$WORK/out/track_$f.csv" ] || fail "no track_$f.csv"; done
echo "ok: $got samples at 1 kHz, none lost"
