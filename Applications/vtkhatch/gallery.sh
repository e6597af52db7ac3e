#!/usr/bin/env bash
# The command-line part of the gallery: real data files drawn by vtkhatch.
#   gallery.sh <vtkhatch> <folder>
# Draws the T1 brain template of Debian's mricron-data and the Stanford bunny of
# glmark2-data when they are installed (says so and skips them otherwise). Needs a
# display or VTK's off-screen window, like the gallery program (quickstart.sh).
set -euo pipefail
vtkhatch="$1"
folder="$2"
mkdir -p "$folder"
brain=/usr/share/mricron/templates/ch2bet.nii.gz
bunny=/usr/share/glmark2/models/bunny.obj
if [ -f "$brain" ]; then
  # an isosurface of the skull-stripped T1 template, seen from the left
  "$vtkhatch" --size 400x400 --iso 60 --view -x "$brain" "$folder/cli-brain-strokemap.png"
  "$vtkhatch" --size 400x400 --iso 60 --view -x --style halftone --screen dot --stroke-scale 0.75 \
    "$brain" "$folder/cli-brain-dots.png"
else
  echo "gallery.sh: no $brain (apt-get install mricron-data); skipping the brain"
fi
if [ -f "$bunny" ]; then
  "$vtkhatch" --size 400x400 --ink sepia --paper cream "$bunny" "$folder/cli-bunny-sepia.png"
  "$vtkhatch" --size 400x400 --outline "$bunny" "$folder/cli-bunny-outline.png"
else
  echo "gallery.sh: no $bunny (apt-get install glmark2-data); skipping the bunny"
fi
