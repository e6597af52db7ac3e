#!/usr/bin/env bash
# Mutation check: do the tests notice when the drawing is broken? Applies a fixed list
# of small changes to the module (and to vtkhatch), one at a time, each to a scratch
# copy of the source tree (the working tree is never touched), rebuilds incrementally,
# runs the tests of the labels that should see it, and reports which tests failed. A
# change that no test notices is a hole in the suite: the script then exits 1.
#
#   Scripts/mutation-check.sh [mutant names...]     (default: all of them)
#
# Environment: WORK_DIR (default /tmp/vtkhatching-mutation: the scratch source and
# build), VTK_DIR, JOBS (default 2), TABLE (default: WORK_DIR/mutation-check.md, the
# Markdown table of the results; Documentation/testing/mutation-check.md keeps one).
# Each change is a sed expression on one file; the script checks that it changed the
# file, so a change that no longer applies to the tree is reported, not skipped.
# Under X (VTK 9.1) the tests run under one xvfb-run per change. BASELINE=0 skips the
# run of the unchanged tree (only when it was just seen to pass).
set -uo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
WORK_DIR=${WORK_DIR:-/tmp/vtkhatching-mutation}
JOBS=${JOBS:-2}
TABLE=${TABLE:-$WORK_DIR/mutation-check.md}
scratch="$WORK_DIR/src"
build="$scratch/build"
pristine="$WORK_DIR/pristine"

# name | file | sed expression | ctest labels (regex) | what it breaks
mutants=(
  "no-strokes|Module/glsl/vtkHatchingInkFS.glsl|s/float hatchPaper = hatchPaperAmount(hatchApplyToneCurve(hatchI));/float hatchPaper = hatchApplyToneCurve(hatchI);/|core|no strokes: a flat grey of the right tone"
  "seed-threshold|Module/glsl/vtkHatchingToneFS.glsl|s/return hatchRamp(T, 1.0 - I, 1.0 \/ c);/return hatchThresholdSeed(T, I, c);/|core|the seed's literal threshold clamp(1 - c (1 - (T + I))) instead of the centred ramp"
  "spacing-1.2|Module/vtkHatchingPolyDataMapper.cxx|s/(unit \* style->GetStrokeScale() \* tileUnits\[\([01]\)\])/(unit * 1.2 * style->GetStrokeScale() * tileUnits[\1])/|core|strokes 1.2 times as far apart"
  "dots|Module/vtkStrokeMapSource.cxx|s/\(const double d[xy] = ([^;]*\) \* 0\.5 \* strokeLength;/\1 * 0.0 * strokeLength;/|core|stroke maps of dots instead of lines (every stroke shrunk to its width)"
  "turned-15|Module/vtkHatchingPolyDataMapper.cxx|s/const double angle = style->GetAngle() \* M_PI \/ 180\.0;/const double angle = (style->GetAngle() + 15.0) * M_PI \/ 180.0;/|core|the pattern turned by 15 degrees"
  "regions-default|Module/glsl/vtkHatchingCoordinatesFS.glsl|s/^\( *\)return hatchRegionPaperAt(p, I);/\1\/\/ regions ignored/|regions|regions drawn with the style's pattern"
  "vtkhatch-screen|Applications/vtkhatch/vtkhatchScene.cxx|s/^\( *\)style->SetScreen(o\.Screen);/\1\/\/ --screen ignored/|cli|vtkhatch ignores --screen"
  "vtkhatch-dpi|Applications/vtkhatch/vtkhatchOptions.cxx|s/const double factor = o\.Dpi \/ 96\.0;/const double factor = 1.0;/|cli|vtkhatch ignores --dpi"
  "outlines-off|Module/glsl/vtkHatchingOutlineCompositeFS.glsl|s/return clamp(0\.5 \* hatchOutlineWidth + 0\.5 - nearest, 0\.0, 1\.0);/return 0.0;/|illustration|outlines off (the outline pass draws no ink)"
)

selected=("$@")
want() {
  [ ${#selected[@]} -eq 0 ] && return 0
  local n
  for n in "${selected[@]}"; do [ "$n" = "$1" ] && return 0; done
  return 1
}

# the scratch copy: the files git knows, as they are in the working tree. A file whose
# content changed since the last run gets a new time stamp (its own could be older than
# the object built from the previous copy, and make would not rebuild it).
mkdir -p "$scratch" "$pristine" "$build"
rm -rf "$pristine"
mkdir -p "$pristine"
(cd "$SRC" && git ls-files -z --cached --others --exclude-standard |
  xargs -0 tar -cf - 2> /dev/null) | tar -xf - -C "$pristine"
(cd "$pristine" && find . -type f -print0) | while IFS= read -r -d '' f; do
  if ! cmp -s "$pristine/$f" "$scratch/$f"; then
    mkdir -p "$(dirname "$scratch/$f")"
    cp "$pristine/$f" "$scratch/$f"
  fi
done

launcher=()
[ -x "$(command -v ccache)" ] && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# ccache only within the scratch tree: with a base directory covering another tree it
# returned an object of an older version of a changed file here
export CCACHE_BASEDIR="$WORK_DIR"
cmake -S "$scratch" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  ${VTK_DIR:+-DVTK_DIR="$VTK_DIR"} -DVTKHATCHING_BUILD_EXAMPLES=OFF -DVTKHATCHING_WRAP_PYTHON=OFF \
  "-DVTKHATCHING_TEST_GROUPS=benchmark;core;regions;illustration;illustration-lightmap" \
  > "$WORK_DIR/configure.log" ||
  { echo "mutation-check: configure failed (see $WORK_DIR/configure.log)"; exit 2; }

headless=()
vtk_minor="$(awk -F. '{ printf "%d%03d", $1, $2 }' "$build/vtk-version.txt")"
if [ "$vtk_minor" -ge 9004 ] && ldconfig -p 2> /dev/null | grep -q libOSMesa; then
  export VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow
elif [ -z "${DISPLAY:-}" ]; then
  headless=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi

build_tree() {
  cmake --build "$build" -j "$JOBS" > "$WORK_DIR/build.log" 2>&1
}
# runs the labels; prints the failed tests' names, one per line
run_labels() {
  local log="$WORK_DIR/ctest-$1.log"
  (cd "$build" && "${headless[@]}" ctest -L "$2" -j "$JOBS" --timeout 600 \
    -E "ConsumerBuild|DebianPackage|paraview|fuzzed-input" > "$log" 2>&1)
  sed -n '/The following tests FAILED:/,$p' "$log" | sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) .*/\1/p'
}

echo "mutation-check: building the unchanged tree in $build"
build_tree || { echo "mutation-check: the unchanged tree does not build (see $WORK_DIR/build.log)"; exit 2; }

# the labels must pass unchanged, or a failure says nothing about the change
labels=$(for m in "${mutants[@]}"; do IFS='|' read -r name _ _ label _ <<< "$m"; want "$name" && echo "$label"; done | sort -u | paste -sd'|')
echo "mutation-check: the unchanged tree, labels $labels"
failed_before=""
[ "${BASELINE:-1}" = 0 ] || failed_before=$(run_labels unchanged "^($labels)\$")
if [ -n "$failed_before" ]; then
  echo "mutation-check: tests fail without any change, fix them first:"
  echo "$failed_before" | sed 's/^/  /'
  exit 2
fi

{
  echo "| change | file | labels run | tests that fail | caught |"
  echo "|---|---|---|---|---|"
} > "$TABLE"
survivors=0
for m in "${mutants[@]}"; do
  IFS='|' read -r name file expr label what <<< "$m"
  want "$name" || continue
  echo "mutation-check: $name ($what)"
  sed -i "$expr" "$scratch/$file"
  if cmp -s "$scratch/$file" "$pristine/$file"; then
    echo "  ERROR: the change does not apply to $file any more"
    echo "| $what (\`$name\`) | $file | - | the change no longer applies | **no** |" >> "$TABLE"
    survivors=$((survivors + 1))
    continue
  fi
  diff -u "$pristine/$file" "$scratch/$file" | sed -n '/^[-+][^-+]/p' | sed 's/^/  /'
  if ! build_tree; then
    # not a test noticing: the change must build for the check to mean anything
    cp "$WORK_DIR/build.log" "$WORK_DIR/build-$name.log"
    result="the build failed (build-$name.log)"
    caught="**error**"
    survivors=$((survivors + 1))
  else
    failed=$(run_labels "$name" "^($label)\$")
    if [ -n "$failed" ]; then
      count=$(echo "$failed" | wc -l)
      result="$count: $(echo "$failed" | sed 's/^vtkHatching::HatchingCxx-//' | paste -sd' ' | sed 's/ /, /g')"
      caught="yes"
    else
      result="none"
      caught="**no**"
      survivors=$((survivors + 1))
    fi
  fi
  echo "  failed: $result"
  echo "| $what (\`$name\`) | \`$file\` | $label | $result | $caught |" >> "$TABLE"
  # restore the file, always
  cp -p "$pristine/$file" "$scratch/$file"
  touch "$scratch/$file"
done
# the tree left as it was: the next run starts from the unchanged build
build_tree > /dev/null 2>&1 || true
echo
cat "$TABLE"
if [ $survivors -gt 0 ]; then
  echo "mutation-check: $survivors change(s) no test notices"
  exit 1
fi
echo "mutation-check: every change makes a test fail"
