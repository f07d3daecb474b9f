#!/usr/bin/env bash
# footnav --help, --version and a bad option are answered without a display
# (no DISPLAY, no WAYLAND_DISPLAY, no QT_QPA_PLATFORM): issue 15.
# Usage: cli_no_display.sh FOOTNAV VERSION
set -uo pipefail
bin=$1 version=$2
fails=0
run() { env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM LANG=C.UTF-8 "$bin" "$@" 2>&1; }
check() {  # check WHAT RC WANT_RC OUTPUT PATTERN
  if [ "$2" -ne "$3" ] || ! grep -qE -- "$5" <<< "$4"; then
    echo "FAIL $1: rc $2 (want $3), output:"; echo "$4"; fails=$((fails + 1))
  else
    echo "ok   $1"
  fi
}
out=$(run --help); rc=$?
check --help $rc 0 "$out" '--screenshot-after <SECONDS>'
out=$(run -h); rc=$?
check -h $rc 0 "$out" 'Ground station for foot-mounted inertial navigation'
out=$(run --version); rc=$?
check --version $rc 0 "$out" "^footnav $version\$"
out=$(run --no-such-option); rc=$?
check "unknown option" $rc 1 "$out" 'Unknown option.*no-such-option'
if grep -q "could not connect to display\|qt.qpa" <<< "$out"; then
  echo "FAIL the bad option reached the platform plugin"; fails=$((fails + 1))
fi
[ $fails -eq 0 ] || exit 1
