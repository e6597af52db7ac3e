#!/bin/sh
# Build the module and the tests of the labels core, reliability and coherence with
# AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer on) in a separate build
# directory and run them under one Xvfb server. Part of CI (.ci/run).
#
#   Scripts/sanitize.sh [ctest arguments]     default: -L '^(core|reliability|coherence)$'
#
# Environment: BUILD_DIR (default /tmp/vtkhatching-asan), VTK_DIR, JOBS (default 2),
# LSAN=0 to leave LeakSanitizer off, TEST_GROUPS (default benchmark;core;reliability;
# coherence: the Testing/Cxx/<group>.cmake files to build; the core label lives in
# benchmark.cmake and core.cmake).
# Only what those labels need is built: no Python package, examples, vtkhatch or other
# test groups. Any sanitizer finding fails its test: UBSan and ASan stop the test
# (halt_on_error), LeakSanitizer exits non-zero at the end.
#
# Leaks: LeakSanitizer's reports are filtered by Scripts/lsan.supp (Mesa, X, GLVND,
# fontconfig and VTK internals only; each entry says why); a leak of ours in
# libvtkHatching or a test is still reported. Mesa's software driver (swrast_dri.so) is
# preloaded: loaded later by dlopen, ASan's module map did not know it when the first
# allocations in it were recorded, and their frames were named after the library
# mapped before it (libvtkHatching.so, at an offset beyond its end), so no suppression
# could tell them from ours. Preloaded, the driver is in the map from the start and its
# allocations are suppressed by its own name.
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-/tmp/vtkhatching-asan}
JOBS=${JOBS:-2}
TEST_GROUPS=${TEST_GROUPS:-benchmark;core;reliability;coherence}
FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"

# the driver in ASan's module map from the start (see above), preloaded into every test
driver=""
for d in /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so /usr/lib64/dri/swrast_dri.so /usr/lib/dri/swrast_dri.so; do
  [ -f "$d" ] && driver="$d" && break
done

start=$(date +%s)
cmake -S "$SRC" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  ${VTK_DIR:+-DVTK_DIR="$VTK_DIR"} \
  -DVTKHATCHING_WRAP_PYTHON=OFF -DVTKHATCHING_BUILD_EXAMPLES=OFF \
  -DVTKHATCHING_BUILD_VTKHATCH=OFF "-DVTKHATCHING_TEST_GROUPS=$TEST_GROUPS" \
  "-DVTKHATCHING_TEST_PRELOAD=$driver" \
  -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_MODULE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$BUILD_DIR" -j "$JOBS"
built=$(date +%s)

# verify_asan_link_order=0: ctest preloads the X-connection retry library
#   (LD_PRELOAD), which then comes before libasan; the retry library does not allocate
#   before main, so interception is complete anyway.
# detect_odr_violation=0: VTK's shared libraries and the test driver both define
#   VTK's test globals; not our code.
# new_delete_type_mismatch=0 is NOT set: we want those reports.
export ASAN_OPTIONS="detect_leaks=${LSAN:-1}:verify_asan_link_order=0:detect_odr_violation=0:halt_on_error=1:abort_on_error=0:strict_string_checks=1:check_initialization_order=1"
export LSAN_OPTIONS="suppressions=$SRC/Scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# llvmpipe: no GPU here, and a GPU driver would add its own leaks
export LIBGL_ALWAYS_SOFTWARE=1
cd "$BUILD_DIR"
# Not run here: the tests of the install tree and packages (ConsumerBuild, package):
# they build and run uninstrumented programs against the instrumented library; and
# TestBenchmarkAllocations, which replaces the global operator new and delete to count
# allocations: under ASan, memory Mesa's LLVM JIT gets from that operator new and gives
# back with free() is reported as an alloc-dealloc mismatch.
[ $# -gt 0 ] || set -- -L '^(core|reliability|coherence)$' \
  -E "ConsumerBuild|DebianPackage|TestBenchmarkAllocations"
status=0
xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --output-on-failure --timeout 900 -j "$JOBS" "$@" || status=$?
end=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s"
exit $status
