#!/usr/bin/env bash
# Builds VTK 9.1 for off-screen rendering through OSMesa (no X, no EGL) from Debian's own
# source packages, with only the modules this project uses, into a cache folder outside
# the clone, and prints the folder to pass as VTK_DIR.
#
#   Scripts/build-vtk-osmesa.sh            build (or reuse) and print VTK_DIR
#   Scripts/build-vtk-osmesa.sh --print    print VTK_DIR if a complete build is there, else fail
#
# Environment: VTKHATCHING_CACHE (default ${XDG_CACHE_HOME:-$HOME/.cache}/vtkhatching),
# JOBS (default: number of cores), SKIP_APT=1 to install nothing.
#
# Why from source: Debian's libvtk9 is built for X only, and Debian's libGLEW for GLX, which
# cannot load functions in an OSMesa context; VTK 9.1 chooses its window at build time
# (VTK_OPENGL_HAS_OSMESA), so the OSMesa VTK and an OSMesa glew are built here. Debian's
# tarball strips the bundled third-party libraries, so the system ones are used
# (VTK_USE_EXTERNAL) except those VTK still bundles.
#
# The build is reused while the stamp in the prefix matches this recipe (a hash of this
# file and of the source versions); a changed recipe or a half-finished build rebuilds.
# About 31 minutes of two cores on a fresh machine, 90 MB installed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cache="${VTKHATCHING_CACHE:-${XDG_CACHE_HOME:-${HOME:-/var/tmp}/.cache}/vtkhatching}"
jobs="${JOBS:-$(nproc 2> /dev/null || echo 2)}"
prefix="$cache/vtk-9.1-osmesa"
stamp_file="$prefix/.recipe"
vtk_dir="$prefix/lib/cmake/vtk-9.1"

recipe="$(sha256sum "${BASH_SOURCE[0]}" | cut -d' ' -f1)"
complete() { [ -f "$stamp_file" ] && [ "$(cat "$stamp_file")" = "$recipe" ] && [ -f "$vtk_dir/vtk-config.cmake" ]; }

if [ "${1:-}" = "--print" ]; then
  complete || { echo "build-vtk-osmesa: no complete build in $prefix" >&2; exit 1; }
  echo "$vtk_dir"
  exit 0
fi
if complete; then
  echo "build-vtk-osmesa: reusing $prefix" >&2
  echo "$vtk_dir"
  exit 0
fi

# 1. packages: the compilers, OSMesa, and the system libraries Debian's VTK source expects
if [ "${SKIP_APT:-0}" != 1 ]; then
  wanted=(cmake ninja-build g++ make dpkg-dev libosmesa6-dev libglu1-mesa-dev
    libexpat1-dev libfreetype-dev libjpeg-dev libpng-dev libtiff-dev zlib1g-dev liblz4-dev
    liblzma-dev libdouble-conversion-dev libeigen3-dev libjsoncpp-dev libxml2-dev
    libutfcpp-dev libpugixml-dev)
  missing=()
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q " ok installed" || missing+=("$p")
  done
  # deb-src for bookworm: the same mirror and key as the binary entries
  src_list=/etc/apt/sources.list.d/vtkhatching-deb-src.sources
  updated=0
  if ! apt-get source --print-uris vtk9 > /dev/null 2>&1; then
    uris="$(sed -n 's/^URIs: *//p' /etc/apt/sources.list.d/debian.sources 2> /dev/null | head -n 1)"
    cat > "$src_list" << EOF
Types: deb-src
URIs: ${uris:-http://deb.debian.org/debian}
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
    apt-get update -q
    updated=1
  fi
  if [ ${#missing[@]} -gt 0 ]; then
    [ "$updated" = 1 ] || apt-get update -q
    echo "build-vtk-osmesa: installing ${missing[*]}" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
  fi
fi

work="$cache/work"
rm -rf "$work" "$prefix"
mkdir -p "$work" "$prefix"
cd "$work"

# 2. sources, with Debian's patches applied by dpkg-source
apt-get source -q --download-only vtk9 glew > /dev/null
dpkg-source -x vtk9_*.dsc vtk-src > /dev/null
dpkg-source -x glew_*.dsc glew-src > /dev/null
sources="$(ls vtk9_*.dsc glew_*.dsc | tr '\n' ' ')"

# 3. glew for OSMesa, into the same prefix (VTK's install RPATH finds it there)
make -C glew-src -j "$jobs" SYSTEM=linux-osmesa GLEW_PREFIX="$prefix" GLEW_DEST="$prefix" \
  LIBDIR="$prefix/lib" glew.lib install.include install.lib > glew-build.log 2>&1 ||
  { tail -n 30 glew-build.log >&2; exit 1; }

# 4. VTK: only the modules the project, its tests, examples and vtkhatch use
modules=(CommonCore CommonDataModel CommonExecutionModel CommonSystem CommonMath CommonMisc
  CommonTransforms CommonComputationalGeometry CommonColor
  FiltersCore FiltersGeneral FiltersSources FiltersTexture FiltersGeometry FiltersModeling
  IOCore IOImage IOGeometry IOLegacy IOPLY IOXML
  ImagingCore ImagingHybrid
  RenderingCore RenderingFreeType RenderingOpenGL2 RenderingAnnotation
  InteractionStyle TestingCore TestingRendering ParallelCore)
args=(-S vtk-src -B vtk-build -G Ninja
  -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_INSTALL_PREFIX="$prefix"
  -DCMAKE_INSTALL_LIBDIR=lib
  -DCMAKE_INSTALL_RPATH="$prefix/lib"
  -DBUILD_SHARED_LIBS=ON
  -DVTK_BUILD_TESTING=OFF -DVTK_BUILD_EXAMPLES=OFF -DVTK_BUILD_DOCUMENTATION=OFF
  -DVTK_WRAP_PYTHON=OFF -DVTK_WRAP_JAVA=OFF -DVTK_ENABLE_REMOTE_MODULES=OFF
  -DVTK_USE_X=OFF -DVTK_OPENGL_HAS_OSMESA=ON -DVTK_OPENGL_HAS_EGL=OFF
  -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON
  -DGLEW_INCLUDE_DIR="$prefix/include" -DGLEW_LIBRARY="$prefix/lib/libGLEW.so"
  -DVTK_USE_EXTERNAL=ON
  -DVTK_BUILD_ALL_MODULES=OFF)
for bundled in fmt loguru exprtk pegtl kissfft cli11 diy2 verdict; do
  args+=("-DVTK_MODULE_USE_EXTERNAL_VTK_$bundled=OFF")
done
for group in StandAlone Rendering Imaging MPI Qt Views Web; do
  args+=("-DVTK_GROUP_ENABLE_$group=DONT_WANT")
done
for m in "${modules[@]}"; do
  args+=("-DVTK_MODULE_ENABLE_VTK_$m=YES")
done
cmake "${args[@]}" > vtk-configure.log 2>&1 || { tail -n 40 vtk-configure.log >&2; exit 1; }
echo "build-vtk-osmesa: building VTK (${#modules[@]} modules requested) in $work/vtk-build" >&2
cmake --build vtk-build -j "$jobs" > vtk-build.log 2>&1 || { grep -m 20 -B 2 -A 10 'error' vtk-build.log >&2; exit 1; }
cmake --install vtk-build > vtk-install.log 2>&1

# 5. done: stamp the prefix and drop the sources and objects (about 1.5 GB)
printf '%s' "$recipe" > "$stamp_file"
echo "$sources" > "$prefix/.sources"
cd "$cache"
rm -rf "$work"
echo "build-vtk-osmesa: VTK with OSMesa in $prefix" >&2
echo "$vtk_dir"
