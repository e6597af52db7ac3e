#!/bin/sh
# Build the whole suite with AddressSanitizer + UndefinedBehaviorSanitizer in a separate
# build directory and run every ctest test under one Xvfb server.
#
#   Scripts/sanitize.sh [ctest arguments]     e.g. Scripts/sanitize.sh -L reliability
#
# Environment: BUILD_DIR (default /tmp/vtkhatching-asan), VTK_DIR, JOBS (default 2),
# LSAN=1 to also run LeakSanitizer.
# UBSan findings stop the test (halt_on_error) so they fail it. Not part of .ci/run.
#
# Leaks are checked by Scripts/valgrind-core.sh, not here by default: llvmpipe's first
# glClear allocates two 56-byte blocks it never frees, and LeakSanitizer cannot attribute
# them. Its fast unwinder stops one frame into the DRI driver (built without frame
# pointers), and ASan's module map, read before the driver was loaded, names that frame
# as part of libvtkHatching.so (an offset beyond the library's end), so no suppression
# can tell them from a leak of ours; the slow unwinder (fast_unwind_on_malloc=0)
# deadlocks in the driver. Valgrind unwinds the same stack to vtkOpenGLRenderer::Clear
# and suppresses it there (Scripts/valgrind.supp). With LSAN=1 the reports are filtered
# by Scripts/lsan.supp (Mesa, X and VTK internals only; each entry says why) and every
# rendering test shows exactly those two blocks.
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
export ASAN_OPTIONS="detect_leaks=${LSAN:-0}:verify_asan_link_order=0:detect_odr_violation=0:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$SRC/Scripts/lsan.supp:print_suppressions=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# llvmpipe: no GPU here, and a GPU driver would add its own leaks
export LIBGL_ALWAYS_SOFTWARE=1

cd "$BUILD_DIR"
# the soak test's 5,000 frames take about 3x longer under ASan
# Not run here: the tests of the install tree and packages (ConsumerBuild, package) and the
# Python tests: they load the instrumented library into uninstrumented programs (the
# consumer example, /usr/bin/python3), where the ASan runtime cannot come first.
[ $# -gt 0 ] || set -- -E "ConsumerBuild|DebianPackage" -LE python
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 900 "$@"
