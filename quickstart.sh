#!/usr/bin/env bash
# vtkHatching quick start: install what is missing, build, then
#   ./quickstart.sh gallery [folder]   render the example gallery (default: ./gallery)
#   ./quickstart.sh test               run every test, headless
#
# Environment: BUILD_DIR (default ./build), VTK_DIR (a VTK other than Debian's),
# JOBS (default: number of cores), SKIP_APT=1 to install nothing,
# SKIP_PARAVIEW=1 neither to install ParaView nor to declare the `paraview` tests.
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
  # dpkg-dev: dpkg-shlibdeps for the Debian package (CPack); cairo: the vector export;
  # rsvg-convert and pdftoppm: its tests rasterize the files it writes
  local wanted=(cmake make g++ dpkg-dev libglm-dev libeigen3-dev libsuitesparse-dev libopenblas0-pthread libcairo2-dev librsvg2-bin poppler-utils libosmesa6-dev libx11-dev xvfb xauth glmark2-data
    mricron-data)
  # python3-vtk9: the Python package and its tests (libvtk9-dev depends on it today)
  # python3-vedo: a VTK front end hatched through the object factory (a Python test)
  [ -z "${VTK_DIR:-}" ] && wanted+=(libvtk9-dev python3-vtk9 python3-vedo)
  # the ParaView plugin's tests: ParaView 5.11 (pvbatch, headers), MPI's mpiexec
  [ "${SKIP_PARAVIEW:-0}" = 1 ] || wanted+=(paraview-dev openmpi-bin)
  local missing=()
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q " ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "quickstart: installing ${missing[*]}"
  $sudo apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}
install_packages

# 1b. ParaView's Python modules (python3-paraview) conflict with python3-vtk9, which
#     libvtk9-dev needs: unpack them into the build folder instead of installing them
#     (the paraview tests point pvbatch and ParaView's CMake package at them).
paraview_python=""
unpack_paraview_python() {
  [ "${SKIP_PARAVIEW:-0}" = 1 ] && return 0
  command -v pvbatch > /dev/null || return 0
  [ -f /usr/lib/python3/dist-packages/paraview/simple.py ] && return 0 # installed
  local dest="$build/_paraview-python"
  if [ ! -f "$dest/usr/lib/python3/dist-packages/paraview/simple.py" ]; then
    [ "${SKIP_APT:-0}" = 1 ] && return 0
    local version deb
    version="$(dpkg-query -W -f='${Version}' paraview 2> /dev/null || true)"
    [ -n "$version" ] || return 0
    mkdir -p "$build/_downloads"
    echo "quickstart: unpacking python3-paraview $version into $dest"
    (cd "$build/_downloads" && { apt-get download -q "python3-paraview=$version" 2> /dev/null ||
      { apt-get update -q && apt-get download -q "python3-paraview=$version"; }; }) || return 0
    deb="$(ls "$build/_downloads"/python3-paraview_*.deb | head -n 1)"
    rm -rf "$dest"
    dpkg-deb -x "$deb" "$dest"
  fi
  paraview_python="$dest"
}
mkdir -p "$build"
unpack_paraview_python

# 2. configure and build
cmake_args=(-S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release)
[ -n "${VTK_DIR:-}" ] && cmake_args+=("-DVTK_DIR=$VTK_DIR")
[ -n "$paraview_python" ] && cmake_args+=("-DVTKHATCHING_PARAVIEW_PYTHON=$paraview_python")
# SKIP_PARAVIEW=1: the ParaView plugin's tests are not declared (rather than skipped)
[ "${SKIP_PARAVIEW:-0}" = 1 ] && cmake_args+=(-DVTKHATCHING_TEST_PARAVIEW=OFF)
cmake "${cmake_args[@]}"
cmake --build "$build" -j "$jobs"

# 3. headless rendering, from the window VTK renders through (CMake wrote it, read from
#    VTK's vtkRenderingOpenGLConfigure.h): a VTK built for OSMesa (or EGL) needs no display
#    on any version; VTK >= 9.4 chooses the window at run time: the one named by
#    VTK_DEFAULT_OPENGL_WINDOW when set, else OSMesa when Mesa has it; a VTK built for X
#    alone (Debian's 9.1) gets one Xvfb for the whole run.
headless=()
vtk_version="$(cat "$build/vtk-version.txt")"
vtk_window="$(cat "$build/vtk-window.txt" 2> /dev/null || echo X)"
if [ "$vtk_window" = OSMesa ] || [ "$vtk_window" = EGL ]; then
  echo "quickstart: VTK $vtk_version, rendering through ${VTK_DEFAULT_OPENGL_WINDOW:-$vtk_window} with no display"
elif [ "$vtk_window" = runtime ] && [ -n "${VTK_DEFAULT_OPENGL_WINDOW:-}" ] &&
  [ "$VTK_DEFAULT_OPENGL_WINDOW" != vtkXOpenGLRenderWindow ]; then
  # the caller chose the window (vtkEGLRenderWindow: surfaceless EGL, no display)
  echo "quickstart: VTK $vtk_version, rendering through $VTK_DEFAULT_OPENGL_WINDOW with no display"
elif [ "$vtk_window" = runtime ] && ldconfig -p 2> /dev/null | grep -q libOSMesa; then
  export VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
  echo "quickstart: VTK $vtk_version, rendering through OSMesa with no display"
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
    # the gallery program, then real data files drawn by vtkhatch, under one display
    "${headless[@]}" bash -c '"$1" "$2" && { [ ! -x "$4" ] || "$3" "$4" "$2"; }' gallery \
      "$build/bin/vtkHatchingGallery" "$folder" "$here/Applications/vtkhatch/gallery.sh" "$build/bin/vtkhatch"
    echo "quickstart: gallery in $folder"
    ;;
  test)
    cd "$build"
    # quickstart installed what every test needs, so a test that reports skipped means
    # something it installed does not work: that fails the run (not with SKIP_APT=1)
    if [ "${SKIP_APT:-0}" = 1 ]; then
      "${headless[@]}" ctest --output-on-failure -j "$jobs"
    else
      "${headless[@]}" "$here/Scripts/ctest-no-skips.sh" --output-on-failure -j "$jobs"
    fi
    ;;
esac
