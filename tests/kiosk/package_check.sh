#!/bin/sh
# Builds the .deb with CPack and checks its files, control fields and scripts.
#   package_check.sh BUILD_DIR OUTDIR BINDIR UNITDIR SYSUSERSDIR UDEVRULESDIR CONFIG_FILE
# Exit 77 (CTest: "Skipped") without dpkg-deb, dpkg-shlibdeps or file.
set -u
build=$1 out=$2 bindir=$3 unitdir=$4 sysusersdir=$5 rulesdir=$6 config=$7
fail() { echo "FAIL: $*"; exit 1; }
for tool in dpkg-deb dpkg-shlibdeps file; do
  command -v $tool >/dev/null 2>&1 || { echo "SKIP: $tool not installed (dpkg-dev, file)"; exit 77; }
done

rm -rf "$out" && mkdir -p "$out" || exit 1
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$out" > "$out.log" 2>&1 \
  || { cat "$out.log"; fail "cpack"; }
deb=$(ls "$out"/fandeck_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "no fandeck_*.deb in $out"
echo "built $(basename "$deb")"

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\.||' > "$out.files"
for f in "$bindir/fandeck" "$unitdir/fandeck.service" "$sysusersdir/fandeck.conf" \
         "$rulesdir/70-fandeck.rules" "$config"; do
  grep -qx "$f" "$out.files" || fail "$f not in the package"
done

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
case $depends in *fonts-dejavu-core*) ;; *) fail "Depends lacks fonts-dejavu-core" ;; esac
case $depends in *libc6*) ;; *) fail "Depends has no shlibdeps entries" ;; esac

mkdir -p "$out/control" && dpkg-deb -e "$deb" "$out/control" || fail "dpkg-deb -e"
for s in postinst prerm postrm; do
  [ -x "$out/control/$s" ] || fail "$s missing or not executable"
done
grep -qx "$config" "$out/control/conffiles" || fail "$config is not a conffile"
echo "OK"
