#!/usr/bin/env bash
# apt_debian_mirrors (.ci/apt-mirrors.sh) on apt configurations written to a
# temporary folder: deb822, one-line, both, third-party entries, none.
# The host names below are placeholders (example.org, RFC 2606), not mirrors.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=../../.ci/apt-mirrors.sh
source "$here/../../.ci/apt-mirrors.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
expect() {  # expect NAME "WANTED OUTPUT"
  local got
  got=$(apt_debian_mirrors "$tmp/$1" | tr '\n' ';')
  if [ "$got" = "$2" ]; then echo "ok   $1: $got"; else echo "FAIL $1: got '$got', want '$2'"; fails=$((fails + 1)); fi
}

# deb822 as the Debian 12 installer writes it, with a comment, a disabled
# third-party stanza first and a continuation line.
mkdir -p "$tmp/deb822/sources.list.d"
cat > "$tmp/deb822/sources.list.d/aaa-vendor.sources" <<'X'
Types: deb
URIs: https://vendor.example.org/apt
Suites: stable-vendor
Components: main
X
cat > "$tmp/deb822/sources.list.d/debian.sources" <<'X'
# the archive
Types: deb deb-src
URIs: http://archive.example.org/debian/
Suites: bookworm
 bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
Enabled: no
URIs: http://old.example.org/debian-security
Suites: bookworm-security
Components: main

Types: deb
URIs: http://sec.example.org/debian-security
Suites: bookworm-security
Components: main
X
expect deb822 "mirror http://archive.example.org/debian;security http://sec.example.org/debian-security;"

# One-line sources.list with options, a comment, a deb-src and a cdrom line.
mkdir -p "$tmp/oneline"
cat > "$tmp/oneline/sources.list" <<'X'
# deb cdrom:[Debian GNU/Linux 12]/ bookworm main
deb cdrom:[Debian GNU/Linux 12]/ bookworm main
deb-src http://src.example.org/debian bookworm main
deb [arch=amd64 signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://one.example.org/debian bookworm main contrib
deb http://one.example.org/debian bookworm-updates main
  deb http://one.example.org/debian-security bookworm-security main  # indented
deb http://third.example.org/repo focal main
X
expect oneline "mirror http://one.example.org/debian;security http://one.example.org/debian-security;"

# The old security suite name, and a machine on trixie (its mirror still serves bookworm).
mkdir -p "$tmp/old"
printf 'deb http://a.example.org/debian trixie main\ndeb http://b.example.org/ buster/updates main\n' > "$tmp/old/sources.list"
expect old "mirror http://a.example.org/debian;security http://b.example.org;"

# Only the archive: no security line (the caller reports it).
mkdir -p "$tmp/nosec/sources.list.d"
printf 'Types: deb\nURIs: http://a.example.org/debian\nSuites: bookworm\nComponents: main\n' \
  > "$tmp/nosec/sources.list.d/debian.sources"
expect nosec "mirror http://a.example.org/debian;"

# Only third-party entries, and an empty configuration: nothing.
mkdir -p "$tmp/vendor/sources.list.d" "$tmp/empty"
printf 'deb https://deb.example.org/node_20.x nodistro main\n' > "$tmp/vendor/sources.list.d/node.list"
expect vendor ""
expect empty ""
expect missing ""

# resolve_debian_mirrors: the environment overrides; one sentence when none.
check_resolve() {  # check_resolve NAME ENV_MIRROR ENV_SECURITY "WANTED" (WANTED "fail: TEXT" for a failure)
  local out rc=0
  out=$(FOOTNAV_CI_MIRROR=$2 FOOTNAV_CI_SECURITY_MIRROR=$3 bash -c \
    'source "$1"; resolve_debian_mirrors "$2" > /dev/null && echo "$mirror $security_mirror"' _ \
    "$here/../../.ci/apt-mirrors.sh" "$tmp/$1" 2>&1) || rc=$?
  [ $rc -eq 0 ] || out="fail: $out"
  if [ "$out" = "$4" ]; then echo "ok   resolve $1: $out"; else echo "FAIL resolve $1: got '$out', want '$4'"; fails=$((fails + 1)); fi
}
check_resolve deb822 "" "" "http://archive.example.org/debian http://sec.example.org/debian-security"
check_resolve deb822 "http://env.example.org/debian" "" "http://env.example.org/debian http://sec.example.org/debian-security"
check_resolve nosec "" "http://s.example.org/ds" "http://a.example.org/debian http://s.example.org/ds"
check_resolve nosec "" "" "fail: .ci/run: install: no Debian security mirror in $tmp/nosec/sources.list.d/*.sources or $tmp/nosec/sources.list; set FOOTNAV_CI_MIRROR and FOOTNAV_CI_SECURITY_MIRROR"
check_resolve empty "" "" "fail: .ci/run: install: no Debian mirror in $tmp/empty/sources.list.d/*.sources or $tmp/empty/sources.list; set FOOTNAV_CI_MIRROR and FOOTNAV_CI_SECURITY_MIRROR"
check_resolve empty "http://m.example.org/d" "http://m.example.org/s" "http://m.example.org/d http://m.example.org/s"

[ $fails -eq 0 ] || { echo "$fails case(s) failed"; exit 1; }
echo "all cases passed"
