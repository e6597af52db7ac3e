#!/bin/bash
# Builds vtkHatching (Release) and runs vtkHatchingBenchmark headless under Xvfb over
# Mesa llvmpipe; writes benchmark.csv, benchmark-details.csv, strokemap.csv,
# benchmark.png, benchmark.log and snapshots/ into the output folder.
#
#   Examples/Benchmark/run_benchmark.sh <output folder> [benchmark options]
#
# The benchmark options go to vtkHatchingBenchmark as they are (its --help): the
# matrix (--quick, --scenes, --sizes, --modes, --frames, --rounds, --min-rounds), the
# data (--bunny, --brain, --brain-iso), the cost limits (--max-cost, --case-budget,
# --max-curvature) and what is measured (--unchanged, --unchanged-sizes, --callgrind,
# --trace-allocations, --no-strokemap-timing).
#
# e.g. run_benchmark.sh /tmp/bench --quick      (a couple of minutes)
#      run_benchmark.sh /tmp/bench              (the whole matrix: long on llvmpipe)
# Environment: BUILD_DIR (default /tmp/bench-build), JOBS (default 2), SKIP_APT=1.
set -euo pipefail

if [ $# -lt 1 ]; then
  sed -n '2,16p' "$0"
  exit 2
fi
out=$(mkdir -p "$1" && cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build_dir=${BUILD_DIR:-/tmp/bench-build}
jobs=${JOBS:-2}

# gnuplot for the plot (Debian), once, only when missing
if ! command -v gnuplot > /dev/null && [ "${SKIP_APT:-0}" != 1 ]; then
  sudo=""
  [ "$(id -u)" != 0 ] && sudo=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update
  $sudo apt-get install -y --no-install-recommends gnuplot-nox
fi

cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs" --target vtkHatchingBenchmark vtkHatchingXOpenDisplayRetry

preload="$build_dir/Testing/lib/libvtkHatchingXOpenDisplayRetry.so"
bench="$build_dir/bin/vtkHatchingBenchmark"
# one X server per run; the screen must hold 3840x2160 windows
xvfb=(xvfb-run -a -s "-screen 0 4096x2304x24")
# cold first frames: no Mesa shader disk cache
export MESA_SHADER_CACHE_DISABLE=true

{
  echo "# $(date -u +%FT%TZ) $(uname -srm)"
  lscpu | head -20 | sed 's/^/# /'
  echo "# options: $*"
} > "$out/benchmark.log"

# the timed run (no frame-buffer capture in this process)
LD_PRELOAD="$preload" "${xvfb[@]}" "$bench" "$@" \
  --csv "$out/benchmark.csv" --details "$out/benchmark-details.csv" \
  --strokemap-csv "$out/strokemap.csv" 2>&1 |
  grep --line-buffered -v "Hardware does not support the number of textures" | tee -a "$out/benchmark.log"

# pictures of what was timed, in a separate process (a capture changes the timings)
mkdir -p "$out/snapshots"
LD_PRELOAD="$preload" "${xvfb[@]}" "$bench" --scenes sphere10k,bunny \
  --snapshot "$out/snapshots" > /dev/null 2>&1 || echo "snapshots failed (ignored)"

"$here/plot_benchmark.sh" "$out/benchmark.csv" "$out/benchmark.png"
echo "wrote $out/benchmark.csv and $out/benchmark.png"
