#!/bin/sh
# Valgrind memcheck on the core tests through ctest's memcheck mode (ctest -T memcheck).
# A test fails when valgrind reports an error that Scripts/valgrind.supp does not
# suppress (--error-exitcode); leaks are reported as "definite" only.
#
#   Scripts/valgrind-core.sh [ctest arguments]   default: -L core -E ConsumerBuild
#
# Environment: BUILD_DIR (default /tmp/vtkhatching-valgrind, configured RelWithDebInfo
# when it has no CMakeCache.txt yet), VTK_DIR, JOBS (default 2). Not part of .ci/run.
set -eu
SRC=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR=${BUILD_DIR:-/tmp/vtkhatching-valgrind}
JOBS=${JOBS:-2}
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$SRC" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    ${VTK_DIR:+-DVTK_DIR="$VTK_DIR"}
fi
cmake "$BUILD_DIR" \
  -DMEMORYCHECK_COMMAND=/usr/bin/valgrind \
  -DMEMORYCHECK_SUPPRESSIONS_FILE="$SRC/Scripts/valgrind.supp" \
  "-DMEMORYCHECK_COMMAND_OPTIONS=--error-exitcode=42 --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite --track-origins=no --num-callers=30 --gen-suppressions=all"
cmake --build "$BUILD_DIR" -j "$JOBS"
[ $# -gt 0 ] || set -- -L core -E ConsumerBuild
export LIBGL_ALWAYS_SOFTWARE=1
# llvmpipe's rasterizer threads only slow valgrind (it serializes them)
export LP_NUM_THREADS=1
cd "$BUILD_DIR"
# rendering under valgrind is 20-50x slower
status=0
xvfb-run -a -s "-screen 0 1280x1024x24" ctest -T memcheck --output-on-failure --timeout 1800 "$@" || status=$?
# per-test valgrind logs: Testing/Temporary/MemoryChecker.<n>.log
for log in Testing/Temporary/MemoryChecker.*.log; do
  [ -f "$log" ] || continue
  errors=$(grep -c "^==[0-9]*== [A-Z].*\(Invalid\|uninitialised\|definitely lost\|Mismatched\|overlap\)" "$log" || true)
  echo "$log: $errors error lines"
done
exit $status
