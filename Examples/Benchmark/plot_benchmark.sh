#!/bin/bash
# Plots ms per frame against triangles, stock and each hatching mode, one panel per
# window size, from the CSV of vtkHatchingBenchmark.
#
#   plot_benchmark.sh benchmark.csv benchmark.png
set -euo pipefail
csv=$1
png=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# one data file per (size, mode), sorted by triangles: triangles ms scene
tail -n +2 "$csv" | awk -F, -v dir="$tmp" '
  { key = $3 "x" $4 "_" $5; print $2, $6, $1 > (dir "/" key ".dat"); sizes[$3 "x" $4] = $3 * $4; modes[$5] = 1 }
  END {
    n = 0; for (s in sizes) { order[n++] = s }
    for (i = 0; i < n; ++i) for (j = i + 1; j < n; ++j)
      if (sizes[order[j]] < sizes[order[i]]) { t = order[i]; order[i] = order[j]; order[j] = t }
    for (i = 0; i < n; ++i) print order[i] > (dir "/sizes")
    for (m in modes) print m > (dir "/modes")
  }'
for f in "$tmp"/*.dat; do sort -n -o "$f" "$f"; done
sort -o "$tmp/modes" "$tmp/modes"
nsizes=$(wc -l < "$tmp/sizes")

{
  echo "set terminal pngcairo size $((560 * nsizes)),520 font ',10'"
  echo "set output '$png'"
  echo "set multiplot layout 1,$nsizes title 'vtkHatchingBenchmark: median ms per frame (Mesa llvmpipe)'"
  echo "set logscale xy"
  echo "set xlabel 'triangles'"
  echo "set ylabel 'ms per frame'"
  echo "set grid"
  echo "set key top left font ',8'"
  echo "set format x '%.0s%c'"
  while read -r size; do
    echo "set title '$size'"
    plot="plot"
    sep=""
    while read -r mode; do
      f="$tmp/${size}_${mode}.dat"
      [ -s "$f" ] || continue
      case "$mode" in
        stock) style="lw 3 lc rgb 'black' pt 7" ;;
        stock-b) style="lw 1 dt 2 lc rgb 'gray50' pt 6" ;;
        *) style="lw 1.5 pt 5" ;;
      esac
      plot="$plot$sep '$f' using 1:2 with linespoints $style title '$mode'"
      sep=","
    done < "$tmp/modes"
    echo "$plot"
  done < "$tmp/sizes"
  echo "unset multiplot"
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
echo "wrote $png"
