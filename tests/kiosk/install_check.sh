#!/bin/sh
# Installs the build into a DESTDIR and checks the file list.
#   install_check.sh BUILD_DIR STAGE BINDIR UNITDIR SYSUSERSDIR UDEVRULESDIR SYSCONFDIR PREFIX
set -u
build=$1 stage=$2 bindir=$3 unitdir=$4 sysusersdir=$5 rulesdir=$6 sysconfdir=$7 prefix=$8
fail() { echo "FAIL: $*"; exit 1; }

rm -rf "$stage"
DESTDIR="$stage" cmake --install "$build" > "$stage.log" 2>&1 || { cat "$stage.log"; fail "cmake --install"; }

for f in "$bindir/fandeck" "$unitdir/fandeck.service" "$sysusersdir/fandeck.conf" \
         "$rulesdir/70-fandeck.rules" "$sysconfdir/fandeck/fandeck.toml" \
         "$prefix/share/fandeck/tour.yml" "$prefix/share/fandeck/fandeck-tuio.conf"; do
  [ -f "$stage$f" ] || fail "missing $f"
  echo "installed $f"
done
[ -x "$stage$bindir/fandeck" ] || fail "$bindir/fandeck is not executable"

# Nothing lands outside the places a package may own.
find "$stage" -type f | sed "s|^$stage||" | while read -r f; do
  case $f in
    "$prefix"/*|"$unitdir"/*|"$sysusersdir"/*|"$rulesdir"/*|"$sysconfdir"/fandeck/*) ;;
    *) echo "FAIL: unexpected file $f"; exit 1 ;;
  esac
done || exit 1

grep -qx "ExecStart=$bindir/fandeck run" "$stage$unitdir/fandeck.service" \
  || fail "the installed unit does not start $bindir/fandeck"
grep -q '@[A-Z_]*@' "$stage$unitdir/fandeck.service" && fail "unsubstituted @VAR@ in the unit"
grep -q '^u fandeck ' "$stage$sysusersdir/fandeck.conf" || fail "sysusers file has no fandeck user"
# The sysusers.d file parses and would create the user (in an empty root).
if command -v systemd-sysusers >/dev/null 2>&1; then
  mkdir -p "$stage.root/etc"
  systemd-sysusers --root="$stage.root" --dry-run "$stage$sysusersdir/fandeck.conf" > "$stage.sysusers" 2>&1 \
    || { cat "$stage.sysusers"; fail "systemd-sysusers rejects fandeck.conf"; }
  grep -q "Creating user 'fandeck'" "$stage.sysusers" || { cat "$stage.sysusers"; fail "no fandeck user created"; }
  rm -rf "$stage.root"
fi
echo "OK"
