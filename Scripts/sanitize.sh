#!/bin/sh
# Build the whole suite with AddressSanitizer + UndefinedBehaviorSanitizer in a separate
# build directory and run every ctest test under one Xvfb server.
#
#   Scripts/sanitize.sh [ctest arguments]     e.g. Scripts/sanitize.sh -L reliability
#
# Environment: BUILD_DIR (default /tmp/vtkhatching-asan), VTK_DIR, JOBS (default 2).
# Leak reports are filtered by Scripts/lsan.supp (Mesa, X and VTK internals only; each
# entry says why). UBSan findings stop the test (halt_on_error) so they fail it.
# Not part of .ci/run.
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-/tmp/vtkhatching-asan}
JOBS=${JOBS:-2}
FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

cmake -S "$SRC" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  ${VTK_DIR:+-DVTK_DIR="$VTK_DIR"} \
  -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$BUILD_DIR" -j "$JOBS"

# verify_asan_link_order=0: ctest preloads the X-connection retry library
#   (LD_PRELOAD), which then comes before libasan; the retry library does not allocate
#   before main, so interception is complete anyway.
# detect_odr_violation=0: VTK's shared libraries and the test driver both define
#   VTK's test globals; not our code.
# new_delete_type_mismatch=0 is NOT set: we want those reports.
export ASAN_OPTIONS="detect_leaks=1:verify_asan_link_order=0:detect_odr_violation=0:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$SRC/Scripts/lsan.supp:print_suppressions=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# llvmpipe: no GPU here, and a GPU driver would add its own leaks
export LIBGL_ALWAYS_SOFTWARE=1

cd "$BUILD_DIR"
# the soak test's 5,000 frames take about 3x longer under ASan
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 900 "$@"
