# shellcheck shell=bash
# Sourced by .ci/run (and tests/ci/apt_mirrors.sh): where this machine's apt
# fetches Debian from, so the project never writes a mirror's address itself.
#
# apt_debian_mirrors [APT_ETC]   (default /etc/apt)
#   prints "mirror URL" and "security URL" (either line missing when the
#   configuration has none) from APT_ETC/sources.list.d/*.sources (deb822),
#   APT_ETC/sources.list.d/*.list and APT_ETC/sources.list (one-line form).
#   Only enabled "deb" entries with a Debian suite count (a codename, or
#   stable/testing/unstable...), so third-party repositories are passed over;
#   the first suite "<name>-security" or "<name>/updates" gives the security
#   mirror, the first other Debian suite the mirror. Schemes http, https, ftp,
#   file only (debootstrap fetches those; cdrom: and mirror+ are skipped).
apt_debian_mirrors() {
  local etc=${1:-/etc/apt} f
  local files=()
  for f in "$etc"/sources.list.d/*.sources; do [ -f "$f" ] && files+=("822:$f"); done
  [ -f "$etc/sources.list" ] && files+=("one:$etc/sources.list")
  for f in "$etc"/sources.list.d/*.list; do [ -f "$f" ] && files+=("one:$f"); done
  [ ${#files[@]} -gt 0 ] || return 0
  local spec
  for spec in "${files[@]}"; do
    printf '%s\n' "@file ${spec%%:*}"
    cat "${spec#*:}"
    printf '\n'
  done | awk '
    function debian_suite(s) {
      sub(/-(security|updates|backports|proposed-updates)$/, "", s); sub(/\/updates$/, "", s)
      return s ~ /^(buzz|rex|bo|hamm|slink|potato|woody|sarge|etch|lenny|squeeze|wheezy|jessie|stretch|buster|bullseye|bookworm|trixie|forky|duke|sid|stable|testing|unstable|oldstable|oldoldstable|experimental)$/
    }
    function take(types, uris, suites, enabled,   n, u, s, i, j, nu, ns) {
      if (tolower(enabled) == "no" || (" " types " ") !~ / deb /) return
      nu = split(uris, u, /[ \t]+/); ns = split(suites, s, /[ \t]+/)
      for (i = 1; i <= nu; i++) {
        if (u[i] !~ /^(https?|ftp|file):/) continue
        sub(/\/+$/, "", u[i])
        for (j = 1; j <= ns; j++) {
          if (s[j] == "" || !debian_suite(s[j])) continue
          if (s[j] ~ /(-security|\/updates)$/) { if (sec == "") sec = u[i] }
          else if (main == "") main = u[i]
        }
      }
    }
    function flush() { if (inst) take(ty, ur, su, en); inst = 0; ty = ur = su = en = ""; last = "" }
    /^@file / { flush(); mode = $2; next }
    mode == "one" {
      line = $0; sub(/#.*/, "", line)
      gsub(/\[[^]]*\]/, " ", line)
      n = split(line, w, /[ \t]+/); k = (w[1] == "") ? 2 : 1
      if (n - k + 1 >= 3) take(w[k], w[k + 1], w[k + 2], "yes")
      next
    }
    # deb822: stanzas split by blank lines, "Field: value", continuation lines indented.
    /^[ \t]*$/ { flush(); next }
    /^#/ { next }
    /^[ \t]/ { v = $0; sub(/^[ \t]+/, "", v)
      if (last == "types") ty = ty " " v; else if (last == "uris") ur = ur " " v
      else if (last == "suites") su = su " " v
      next }
    {
      inst = 1
      key = tolower($0); sub(/:.*/, "", key)
      v = $0; sub(/^[^:]*:[ \t]*/, "", v); sub(/[ \t]+$/, "", v)
      last = key
      if (key == "types") ty = v; else if (key == "uris") ur = v
      else if (key == "suites") su = v; else if (key == "enabled") en = v
    }
    END { flush(); if (main != "") print "mirror " main; if (sec != "") print "security " sec }
  '
}

# resolve_debian_mirrors [APT_ETC]: sets mirror and security_mirror from
# FOOTNAV_CI_MIRROR / FOOTNAV_CI_SECURITY_MIRROR, else from apt_debian_mirrors;
# fails with one sentence when either stays empty.
resolve_debian_mirrors() {
  local etc=${1:-/etc/apt} found
  found=$(apt_debian_mirrors "$etc")
  mirror=${FOOTNAV_CI_MIRROR:-$(sed -n 's/^mirror //p' <<< "$found")}
  security_mirror=${FOOTNAV_CI_SECURITY_MIRROR:-$(sed -n 's/^security //p' <<< "$found")}
  if [ -z "$mirror" ] || [ -z "$security_mirror" ]; then
    echo ".ci/run: install: no Debian ${mirror:+security }mirror in $etc/sources.list.d/*.sources or $etc/sources.list; set FOOTNAV_CI_MIRROR and FOOTNAV_CI_SECURITY_MIRROR" >&2
    return 1
  fi
  echo "mirrors: $mirror, $security_mirror"
}
