#!/bin/sh
# run.sh -- the installed wheelrail, as a user gets it (CTest test install/package).
#
# usage: sh run.sh CMAKE BUILD_DIR SOURCE_DIR BUILD_TREE_CLI CC "EXTRA_LDFLAGS"
# with WR_VERSION, WR_SOVERSION and the install directories WR_BINDIR, WR_LIBDIR,
# WR_INCLUDEDIR, WR_DATADIR (relative to the prefix) in the environment.
#
# Checks:
#  - cmake --install BUILD_DIR --prefix P installs libwheelrail.a, libwheelrail.so with its
#    SOVERSION link, the public headers with the generated version.h (not its template),
#    bin/wheelrail, the plotting scripts in share/wheelrail/tools and lib/pkgconfig/wheelrail.pc;
#    P is then moved (nothing installed may depend on the prefix it was installed into);
#  - pkg-config finds wheelrail (PKG_CONFIG_PATH only) at the project's version;
#  - tests/install/consumer.c, built with nothing but `pkg-config --cflags --libs wheelrail`,
#    warning-free, links the shared library (NEEDED libwheelrail.so.SOVERSION) and, with
#    --static and libwheelrail.a, the static one (no NEEDED libwheelrail); both run and print
#    the same line;
#  - the installed command prints the version and finds its plot scripts in P/share, not in
#    the source tree; $WHEELRAIL_TOOLS overrides; the build-tree command uses the source tree;
#  - the installed command's geometry --plot runs P/share/.../plot_geometry.py (seen by a
#    stand-in for Python); with a real Python it makes the table and its PNG plot (the plot
#    part is skipped, with a message, when no Python with matplotlib is found).
set -eu
cmake=$1 build=$2 src=$3 tree_cli=$4 cc=$5 extra=$6
fails=0
ok() { echo "ok:   $1"; }
bad() { echo "FAIL: $1"; fails=$((fails + 1)); }
check() { # check WHAT COMMAND...
  what=$1; shift
  if "$@"; then ok "$what"; else bad "$what"; fi
}

unset DESTDIR # the prefix below is the whole destination
tmp=$(mktemp -d "${TMPDIR:-/tmp}/wheelrail-install-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/staged" > "$tmp/install.log" || {
  cat "$tmp/install.log"; echo "FAIL: cmake --install"; exit 1; }
mv "$tmp/staged" "$tmp/prefix"
p=$tmp/prefix
lib=$p/$WR_LIBDIR

for f in "$lib/libwheelrail.a" "$lib/libwheelrail.so.$WR_SOVERSION" \
         "$p/$WR_INCLUDEDIR/wheelrail/wheelrail.h" "$p/$WR_INCLUDEDIR/wheelrail/version.h" \
         "$p/$WR_INCLUDEDIR/wheelrail/geometry.h" "$p/$WR_BINDIR/wheelrail" \
         "$p/$WR_DATADIR/wheelrail/tools/plot_geometry.py" \
         "$p/$WR_DATADIR/wheelrail/tools/wrplot.py" "$lib/pkgconfig/wheelrail.pc"; do
  check "installed ${f#"$p/"}" test -f "$f"
done
check "libwheelrail.so is a link to libwheelrail.so.$WR_SOVERSION" \
  test "$(readlink -f "$lib/libwheelrail.so")" = "$(readlink -f "$lib/libwheelrail.so.$WR_SOVERSION")"
check "no header template installed" test ! -e "$p/$WR_INCLUDEDIR/wheelrail/version.h.in"

PKG_CONFIG_PATH=$lib/pkgconfig
export PKG_CONFIG_PATH
check "pkg-config --modversion wheelrail = $WR_VERSION" \
  test "$(pkg-config --modversion wheelrail)" = "$WR_VERSION"

# the consumer, shared and static
flags="-std=c11 -Wall -Wextra -Wpedantic -Werror"
# shellcheck disable=SC2086,SC2046
if $cc $flags "$src/tests/install/consumer.c" -o "$tmp/consumer_shared" \
     $(pkg-config --cflags --libs wheelrail) -Wl,-rpath,"$lib" $extra; then
  ok "consumer built with pkg-config --cflags --libs wheelrail"
  check "consumer_shared needs libwheelrail.so.$WR_SOVERSION" \
    sh -c "readelf -d '$tmp/consumer_shared' | grep -q 'NEEDED.*\[libwheelrail.so.$WR_SOVERSION\]'"
  check "consumer_shared runs" sh -c "'$tmp/consumer_shared' > '$tmp/shared.out'"
else
  bad "consumer built with pkg-config --cflags --libs wheelrail"
fi
static_libs=$(pkg-config --static --libs wheelrail | sed 's/-lwheelrail\( \|$\)/-l:libwheelrail.a\1/')
# shellcheck disable=SC2086,SC2046
if $cc $flags "$src/tests/install/consumer.c" -o "$tmp/consumer_static" \
     $(pkg-config --cflags wheelrail) $static_libs $extra; then
  ok "consumer built with pkg-config --static (libwheelrail.a)"
  check "consumer_static does not need libwheelrail.so" \
    sh -c "! readelf -d '$tmp/consumer_static' | grep -q 'NEEDED.*libwheelrail'"
  check "consumer_static runs" sh -c "'$tmp/consumer_static' > '$tmp/static.out'"
else
  bad "consumer built with pkg-config --static (libwheelrail.a)"
fi
if [ -f "$tmp/shared.out" ] && [ -f "$tmp/static.out" ]; then
  cat "$tmp/shared.out"
  check "static and shared consumers print the same" cmp -s "$tmp/shared.out" "$tmp/static.out"
  check "consumer reports version $WR_VERSION" grep -q "^wheelrail $WR_VERSION: roll " "$tmp/shared.out"
fi

# the installed command, run outside the source and build trees
unset WHEELRAIL_TOOLS
cd "$tmp"
cli=$p/$WR_BINDIR/wheelrail
tools=$(cd "$p/$WR_DATADIR/wheelrail/tools" && pwd -P)
"$cli" --version > version.out
cat version.out
check "installed wheelrail --version: wheelrail $WR_VERSION" \
  test "$(sed -n 1p version.out)" = "wheelrail $WR_VERSION"
check "installed wheelrail finds its scripts in the prefix ($tools)" \
  test "$(sed -n 2p version.out)" = "plot scripts: $tools"
check "\$WHEELRAIL_TOOLS overrides" \
  test "$(WHEELRAIL_TOOLS=/elsewhere "$cli" --version | sed -n 2p)" = "plot scripts: /elsewhere"
check "build-tree wheelrail uses the source tree's tools/" \
  test "$("$tree_cli" --version | sed -n 2p)" = "plot scripts: $src/tools"

# which script the installed command runs, seen by a stand-in for Python (works without
# matplotlib): it accepts the CLI's matplotlib probe (python -c CODE) and records the
# script's path (the CLI runs python -c BOOT SCRIPT ARGS: cli/common.c)
cat > fakepy <<FAKE
#!/bin/sh
[ "\$1" = -c ] && [ \$# -le 2 ] && exit 0
[ "\$1" = -c ] && shift 2
echo "\$1" >> "$tmp/fakepy.log"
test -f "\$1"
FAKE
chmod +x fakepy
check "installed wheelrail geometry --plot runs an installed script" \
  env WHEELRAIL_PYTHON="$tmp/fakepy" "$cli" geometry --y-from 0 --y-to 1 --step 1 \
    --plot fake.png -o fake.csv
check "... namely $tools/plot_geometry.py" \
  test "$(cat fakepy.log 2> /dev/null)" = "$tools/plot_geometry.py"

py=${WHEELRAIL_PYTHON:-/usr/bin/python3}  # the CLI's default (cli/common.c)
if "$py" -c 'import matplotlib, numpy' > /dev/null 2>&1; then
  check "installed wheelrail geometry with a PNG plot" \
    "$cli" geometry --y-from 0 --y-to 2 --step 1 --plot geometry.png -o geometry.csv
  check "the plot exists and is not empty" test -s geometry.png
else
  echo "skipped: the plot check (no Python with matplotlib and numpy)"
  check "installed wheelrail geometry (no plot)" \
    "$cli" geometry --y-from 0 --y-to 2 --step 1 --no-plot -o geometry.csv
fi
check "geometry table has a header and 6 contact rows" test "$(wc -l < geometry.csv)" -eq 7

echo "$fails failed"
[ "$fails" -eq 0 ]
