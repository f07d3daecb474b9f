#!/bin/bash
# A port the user may not open: live says so in plain words (the dialout
# hint), keeps no half-open state and exits 4. Run as "nobody" (setpriv), as
# root would open any port. Skipped (77) where that cannot be arranged.
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] || { echo "skip: needs root to drop to nobody"; exit 77; }
command -v setpriv >/dev/null || { echo "skip: no setpriv"; exit 77; }
as_nobody() { setpriv --reuid=65534 --regid=65534 --clear-groups -- "$@"; }
as_nobody test -x "$CLI" || { echo "skip: nobody cannot run $CLI"; exit 77; }
socat -d "PTY,link=$WORK/tty,raw,echo=0,perm=0600" "PTY,link=$WORK/other,raw,echo=0,perm=0600" \
  2>"$WORK/socat.err" &
PIDS+=($!)
wait_for_path "$WORK/tty"
port=$(readlink -f "$WORK/tty")  # /dev/pts/N, root's, mode 0600
as_nobody env HOME=/tmp "$CLI" live --port "$port" --duration 2 >"$WORK/live.out" 2>"$WORK/live.err"
rc=$?
[ "$rc" -eq 4 ] || fail "live exited $rc, expected 4"
grep -q "Permission denied on $port" "$WORK/live.err" || fail "no permission-denied message"
grep -q "dialout" "$WORK/live.err" || fail "no hint to join the dialout group"
echo "ok"
