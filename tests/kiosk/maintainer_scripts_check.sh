#!/bin/sh
# Runs the generated postinst/prerm/postrm against stub commands and checks
# that whatever needs a running systemd or udevd happens only when there is one.
#   maintainer_scripts_check.sh DEBIAN_DIR WORKDIR
set -u
dir=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }

for s in postinst prerm postrm; do
  [ -x "$dir/$s" ] || fail "$s missing or not executable"
  sh -n "$dir/$s" || fail "$s: syntax"
  head -1 "$dir/$s" | grep -qx '#!/bin/sh' || fail "$s: not a /bin/sh script"
  grep -q '@[A-Z_]*@' "$dir/$s" && fail "$s: unsubstituted @VAR@"
done

rm -rf "$work" && mkdir -p "$work/bin" || exit 1
log="$work/calls"
for cmd in systemd-sysusers udevadm systemctl deb-systemd-helper adduser; do
  printf '#!/bin/sh\necho "%s $*" >> "%s"\n' "$cmd" "$log" > "$work/bin/$cmd"
  chmod +x "$work/bin/$cmd"
done
run() { : > "$log"; PATH="$work/bin:/usr/bin:/bin" sh "$dir/$1" "$2" ${3:-} || fail "$1 $2 failed"; }
has() { grep -q "^$1" "$log"; }

run postinst configure
has "systemd-sysusers /" || fail "postinst does not create the user"
has "deb-systemd-helper enable fandeck.service" || fail "postinst does not enable the unit"
if [ -d /run/systemd/system ]; then
  has "systemctl daemon-reload" || fail "postinst: no daemon-reload under systemd"
else
  has "systemctl" && fail "postinst called systemctl without a running systemd"
fi
if [ -d /run/udev ]; then has "udevadm trigger" || fail "postinst: no udev trigger"
else has "udevadm" && fail "postinst called udevadm without udevd"; fi
has "systemctl start" && fail "postinst starts the kiosk (it would take tty1)"

run postinst configure 0.0.9
if [ -d /run/systemd/system ]; then has "systemctl try-restart" || fail "upgrade: no restart"; fi

run prerm remove
if [ ! -d /run/systemd/system ]; then has "systemctl" && fail "prerm called systemctl"; fi

run postrm remove
has "deb-systemd-helper mask fandeck.service" || fail "postrm remove does not mask"
run postrm purge
has "deb-systemd-helper purge fandeck.service" || fail "postrm purge does not purge"
echo "OK (systemd running: $([ -d /run/systemd/system ] && echo yes || echo no))"
