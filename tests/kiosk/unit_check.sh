#!/bin/sh
# Checks the generated fandeck.service with systemd-analyze.
#   unit_check.sh verify|security SYSTEMD_ANALYZE UNIT BINARY WORKDIR
# Exit 77 (CTest: "Skipped") when systemd-analyze is not installed.
set -u
mode=$1 analyze=$2 unit=$3 binary=$4 work=$5

if [ ! -x "$analyze" ]; then
  echo "SKIP: systemd-analyze not found; the unit was not checked"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/unit" "$work/typo" || exit 1

# The installed binary does not exist at build time and verify rejects an
# ExecStart= that is not executable, so check a copy naming the built one.
sed "s|^ExecStart=[^ ]*|ExecStart=$binary|" "$unit" > "$work/unit/fandeck.service" || exit 1
grep -q "^ExecStart=$binary run\$" "$work/unit/fandeck.service" || {
  echo "FAIL: no ExecStart=<bin>/fandeck run line in $unit"; exit 1; }

# verify exits 0 on unknown keys and bad values: any output at all fails.
verify() {
  out=$("$analyze" verify "$1" 2>&1)
  rc=$?
  if [ $rc -ne 0 ] || [ -n "$out" ]; then
    printf '%s\n' "$out"
    return 1
  fi
  return 0
}

case $mode in
  verify)
    if ! verify "$work/unit/fandeck.service"; then
      echo "FAIL: systemd-analyze verify printed the above for $unit"
      exit 1
    fi
    # The check itself must catch a warning that leaves the exit code at 0.
    sed 's/^\[Service\]$/[Service]\nWatchDogSec=10s/' "$work/unit/fandeck.service" \
      > "$work/typo/fandeck.service"
    if verify "$work/typo/fandeck.service" >/dev/null; then
      echo "FAIL: a misspelt key went unnoticed"
      exit 1
    fi
    echo "OK: systemd-analyze verify is silent on $unit"
    ;;
  security)
    out=$("$analyze" security --offline=true "$work/unit/fandeck.service" 2>&1)
    printf '%s\n' "$out" | grep -v '^✓'
    level=$(printf '%s\n' "$out" | sed -n 's/.*Overall exposure level for fandeck.service: \([0-9.]*\).*/\1/p')
    if [ -z "$level" ]; then
      echo "FAIL: no exposure level in the output"
      exit 1
    fi
    if awk -v l="$level" 'BEGIN { exit !(l <= 2.0) }'; then
      echo "OK: exposure $level <= 2.0"
    else
      echo "FAIL: exposure $level > 2.0"
      exit 1
    fi
    ;;
  tuio)
    # The TUIO drop-in (next to the unit's source): the unit alone allows no
    # IP; with the drop-in, Internet sockets and one address, and the unit
    # still verifies silently.
    dropin=$(dirname "$0")/../../daemon/fandeck-tuio.conf
    alone=$("$analyze" security --offline=true "$work/unit/fandeck.service" 2>&1)
    printf '%s\n' "$alone" | grep -q '✓ RestrictAddressFamilies=~AF_(INET|INET6)' \
      || { echo "FAIL: the unit alone allows Internet sockets"; exit 1; }
    mkdir -p "$work/unit/fandeck.service.d" && cp "$dropin" "$work/unit/fandeck.service.d/" || exit 1
    with=$(SYSTEMD_UNIT_PATH="$work/unit:" "$analyze" security --offline=true fandeck.service 2>&1)
    printf '%s\n' "$with" | grep -q '✗ RestrictAddressFamilies=~AF_(INET|INET6)' \
      || { echo "FAIL: the drop-in does not allow Internet sockets"; printf '%s\n' "$with"; exit 1; }
    printf '%s\n' "$with" | grep -q 'IP address allow list with non-localhost' \
      || { echo "FAIL: the drop-in does not limit IP to an allow list"; exit 1; }
    if ! (cd "$work/unit" && SYSTEMD_UNIT_PATH="$work/unit:" verify fandeck.service); then
      echo "FAIL: the unit with the drop-in does not verify"; exit 1
    fi
    echo "OK: the TUIO drop-in opens Internet sockets to an allow list only"
    ;;
  *) echo "usage: $0 verify|security|tuio ANALYZE UNIT BINARY WORKDIR"; exit 2 ;;
esac
