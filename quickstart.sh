#!/usr/bin/env bash
# vtkHatching quick start: install what is missing, build, then
#   ./quickstart.sh gallery [folder]   render the example gallery (default: ./gallery)
#   ./quickstart.sh test               run every test, headless
#
# Environment: BUILD_DIR (default ./build), VTK_DIR (a VTK other than Debian's),
# JOBS (default: number of cores), SKIP_APT=1 to install nothing.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${BUILD_DIR:-$here/build}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
what="${1:-}"

usage() {
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
}
case "$what" in
  gallery | test) ;;
  *) usage ;;
esac

# 1. packages (Debian 12 / Ubuntu): only what is missing, apt-get update once
install_packages() {
  [ "${SKIP_APT:-0}" = 1 ] && return 0
  command -v dpkg-query > /dev/null || { echo "quickstart: no dpkg; install VTK 9, GLM, cmake and Xvfb yourself (SKIP_APT=1)"; return 0; }
  local wanted=(cmake make g++ libglm-dev libosmesa6-dev libx11-dev xvfb xauth glmark2-data mricron-data)
  # python3-vtk9: the Python package and its tests (libvtk9-dev depends on it today)
  [ -z "${VTK_DIR:-}" ] && wanted+=(libvtk9-dev python3-vtk9)
  local missing=()
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "quickstart: installing ${missing[*]}"
  $sudo apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}
install_packages

# 2. configure and build
cmake_args=(-S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release)
[ -n "${VTK_DIR:-}" ] && cmake_args+=("-DVTK_DIR=$VTK_DIR")
cmake "${cmake_args[@]}"
cmake --build "$build" -j "$jobs"

# 3. headless rendering: VTK >= 9.4 renders through OSMesa with no display at all;
#    Debian's VTK 9.1 is built for X only and gets one Xvfb for the whole run.
headless=()
vtk_version="$(cat "$build/vtk-version.txt")"
vtk_minor="$(echo "$vtk_version" | awk -F. '{ printf "%d%03d", $1, $2 }')"
if [ "$vtk_minor" -ge 9004 ] && ldconfig -p 2> /dev/null | grep -q libOSMesa; then
  export VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
  echo "quickstart: VTK $vtk_version, rendering through OSMesa"
elif [ -z "${DISPLAY:-}" ]; then
  headless=(xvfb-run -a -s "-screen 0 1280x1024x24")
  echo "quickstart: VTK $vtk_version, rendering under Xvfb"
  # retry X connections that Xvfb refuses under load (Testing/XDisplayRetry)
  retry="$build/Testing/lib/libvtkHatchingXOpenDisplayRetry.so"
  [ -f "$retry" ] && export LD_PRELOAD="$retry${LD_PRELOAD:+:$LD_PRELOAD}"
fi

# 4. the job
case "$what" in
  gallery)
    folder="$(realpath -m "${2:-$here/gallery}")"
    mkdir -p "$folder"
    "${headless[@]}" "$build/bin/vtkHatchingGallery" "$folder"
    echo "quickstart: gallery in $folder"
    ;;
  test)
    cd "$build"
    "${headless[@]}" ctest --output-on-failure -j "$jobs"
    ;;
esac
