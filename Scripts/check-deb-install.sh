#!/usr/bin/env bash
# Installs the Debian package of this build (cpack -G DEB), runs the installed
# /usr/bin/vtkhatch and imports the installed Python package with Debian's python3,
# then removes the package again. .ci/run calls it after the tests; the ctest
# vtkhatching-DebianPackage checks the same package unpacked, without installing it.
#
#   Scripts/check-deb-install.sh            (BUILD_DIR: default ./build)
#
# Skipped (exit 0, with a message) when vtkhatching is already installed (not ours to
# remove), without dpkg/apt, or with SKIP_APT=1.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$here/build}"
say() { echo "check-deb-install: $*"; }

if [ "${SKIP_APT:-0}" = 1 ] || ! command -v dpkg-query > /dev/null || ! command -v apt-get > /dev/null; then
  say "SKIP (no apt, or SKIP_APT=1)"
  exit 0
fi
if dpkg-query -W -f='${Status}' vtkhatching 2> /dev/null | grep -q " ok installed"; then
  say "SKIP: a vtkhatching package is installed already; not replacing it"
  exit 0
fi
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"

work="$(mktemp -d)"
installed=0
cleanup() {
  if [ "$installed" = 1 ]; then
    $sudo env DEBIAN_FRONTEND=noninteractive apt-get purge -y -q -o DPkg::Lock::Timeout=300 vtkhatching > /dev/null
    say "removed the package again"
  fi
  rm -rf "$work"
}
trap cleanup EXIT

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" > cpack.log)
deb="$(ls "$work"/vtkhatching_*.deb)"
say "installing $(basename "$deb")"
# apt-get, not dpkg -i: it waits for the package lock and checks the dependencies
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
  -o DPkg::Lock::Timeout=300 "$deb"
installed=1

# the installed program, on an input written by the test-data tool, under a display
"$build/bin/vtkhatchTestData" "$work" > /dev/null
headless=()
if [ -z "${DISPLAY:-}" ] && [ -z "${VTK_DEFAULT_OPENGL_WINDOW:-}" ]; then
  headless=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
# (ldd's output in a variable: `ldd | grep -q` fails under pipefail when grep stops early)
libs="$(ldd /usr/bin/vtkhatch)"
grep -Eq "libvtkHatching.so[^ ]* => /usr/(bin/\.\./)?lib/" <<< "$libs" ||
  { say "FAILED: /usr/bin/vtkhatch does not load /usr/lib/libvtkHatching:"; echo "$libs"; exit 1; }
(cd / && env -u LD_LIBRARY_PATH "${headless[@]}" /usr/bin/vtkhatch --size 200x200 "$work/sphere.ply" "$work/sphere.png")
"$build/bin/vtkhatchInk" "$work/sphere.png" 200 200 0.02 0.6

# the installed Python package, found by /usr/bin/python3 with no PYTHONPATH
(cd / && env -u PYTHONPATH -u LD_LIBRARY_PATH /usr/bin/python3 -c '
import vtkhatching
m = vtkhatching.vtkHatchingPolyDataMapper()
assert vtkhatching.__file__.startswith("/usr/lib/python3/dist-packages/vtkhatching/"), vtkhatching.__file__
print("check-deb-install: python3 imports", vtkhatching.__file__, m.GetClassName())
')
say "ok: the package installs, /usr/bin/vtkhatch draws, python3 imports vtkhatching"
