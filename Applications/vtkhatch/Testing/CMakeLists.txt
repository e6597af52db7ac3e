# Tests of vtkhatch (label `cli`): every supported file type renders a picture with
# ink in it, and every kind of bad input or command line gives its message and exit
# code. The inputs are written at test time (vtkhatchTestData); the Stanford bunny
# (glmark2-data) and the brain template (mricron-data) are used when installed.
add_executable(vtkhatchTestData vtkhatchTestData.cxx)
target_link_libraries(vtkhatchTestData PRIVATE VTK::CommonComputationalGeometry
  VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::CommonTransforms VTK::ImagingCore VTK::ImagingHybrid VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY
  VTK::IOXML)
# the picture checks: one picture (vtkhatchInk), a picture against the one drawn
# without the option under test (vtkhatchCompare), both measured by vtkhatchPicture
add_library(vtkhatchPicture STATIC vtkhatchPicture.cxx)
target_link_libraries(vtkhatchPicture PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
add_executable(vtkhatchInk vtkhatchInk.cxx)
target_link_libraries(vtkhatchInk PRIVATE vtkhatchPicture)
add_executable(vtkhatchCompare vtkhatchCompare.cxx)
target_link_libraries(vtkhatchCompare PRIVATE vtkhatchPicture)

set(vtkhatch_test_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/vtkhatch")
set(vtkhatch_preload "")
if (TARGET vtkHatchingXOpenDisplayRetry)
  # retry X connections that Xvfb refuses under load (Testing/XDisplayRetry)
  set(vtkhatch_preload "LD_PRELOAD=$<TARGET_FILE:vtkHatchingXOpenDisplayRetry>")
endif ()

add_test(NAME vtkhatch-data
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${vtkhatch_test_dir}")
add_test(NAME vtkhatch-data-write COMMAND vtkhatchTestData "${vtkhatch_test_dir}")
set_tests_properties(vtkhatch-data PROPERTIES LABELS cli FIXTURES_SETUP vtkhatch-dir)
set_tests_properties(vtkhatch-data-write PROPERTIES LABELS cli
  FIXTURES_REQUIRED vtkhatch-dir FIXTURES_SETUP vtkhatch-inputs)

# vtkhatch_test(<name> EXIT <code> [MATCH <regex>] [INK <min> <max>] [SIZE WxH]
#               [CHECK <vtkhatchInk options>...] [REQUIRE <file>]
#               [COMPARE <expectation> WITHOUT <arguments>...] ARGS <vtkhatch arguments>...)
# With INK, the last argument is the output picture and is checked by vtkhatchInk (a
# dark share in [min, max], drawn in strokes); CHECK passes it --ink/--paper/--min-extent.
# COMPARE: vtkhatch runs again with the WITHOUT arguments (the same drawing without the
# option under test, no output file) and vtkhatchCompare checks the difference the
# option makes. `@OUT@` in ARGS stands for the test's own output picture.
function (vtkhatch_test name)
  cmake_parse_arguments(PARSE_ARGV 1 t "NO_DISPLAY;BAD_DISPLAY" "EXIT;MATCH;SIZE;REQUIRE;COMPARE"
    "INK;ARGS;CHECK;WITHOUT")
  set(out "${vtkhatch_test_dir}/${name}.png")
  string(REPLACE "@OUT@" "${out}" args "${t_ARGS}")
  string(REPLACE ";" "\\;" args "${args}")
  set(defs "-DVTKHATCH=$<TARGET_FILE:vtkhatch>" "-DARGS=${args}" "-DEXPECT_RC=${t_EXIT}")
  if (DEFINED t_MATCH)
    list(APPEND defs "-DEXPECT_REGEX=${t_MATCH}")
  endif ()
  if (t_INK)
    list(GET t_INK 0 lo)
    list(GET t_INK 1 hi)
    if (NOT t_SIZE)
      set(t_SIZE 300x300)
    endif ()
    list(APPEND defs "-DPNG=${out}" "-DINK=$<TARGET_FILE:vtkhatchInk>" "-DSIZE=${t_SIZE}"
      "-DMIN_DARK=${lo}" "-DMAX_DARK=${hi}")
  else ()
    list(APPEND defs "-DNO_PNG=${out}")
  endif ()
  if (t_CHECK)
    string(REPLACE ";" "\\;" check "${t_CHECK}")
    list(APPEND defs "-DCHECK=${check}")
  endif ()
  if (t_REQUIRE)
    list(APPEND defs "-DREQUIRE_FILE=${t_REQUIRE}")
  endif ()
  if (t_NO_DISPLAY)
    list(APPEND defs "-DNO_DISPLAY=1")
  endif ()
  if (t_BAD_DISPLAY)
    list(APPEND defs "-DBAD_DISPLAY=1")
  endif ()
  if (t_COMPARE)
    string(REPLACE ";" "\\;" without "${t_WITHOUT}")
    list(APPEND defs "-DCOMPARE=${t_COMPARE}" "-DCOMPARE_TOOL=$<TARGET_FILE:vtkhatchCompare>"
      "-DWITHOUT=${without}")
  endif ()
  add_test(NAME vtkhatch-${name}
    COMMAND "${CMAKE_COMMAND}" ${defs} -P "${CMAKE_CURRENT_SOURCE_DIR}/RunVtkhatch.cmake")
  set_tests_properties(vtkhatch-${name} PROPERTIES LABELS cli TIMEOUT 120
    FIXTURES_REQUIRED vtkhatch-inputs
    SKIP_REGULAR_EXPRESSION "vtkhatch-test: SKIP")
  if (vtkhatch_preload)
    set_property(TEST vtkhatch-${name} APPEND PROPERTY ENVIRONMENT "${vtkhatch_preload}")
  endif ()
endfunction ()

set(d "${vtkhatch_test_dir}")
set(small --size 300x300)
# every file type: a drawing in strokes (a hatched sphere or ball covers about 40% of
# the frame; its dark share is well above 2% and below 60%)
foreach (file sphere.vtp sphere.vtk sphere.ply sphere.stl sphere.obj ball.vtu)
  string(REPLACE "." "-" name "${file}")
  vtkhatch_test(${name} EXIT 0 MATCH "wrote .*${name}\\.png \\(300x300"
    INK 0.02 0.6 ARGS ${small} "${d}/${file}" @OUT@)
endforeach ()
foreach (file ball.vti ball.nii ball.nii.gz ball-image.vtk)
  string(REPLACE "." "-" name "${file}")
  vtkhatch_test(${name} EXIT 0 MATCH "isosurface at 128 .*wrote"
    INK 0.02 0.6 ARGS ${small} --iso 128 "${d}/${file}" @OUT@)
endforeach ()

# defaults from the data: a mesh seen lit from the upper left; a volume's isosurface
# from its histogram, printed. The scan-like ball's range is stretched to -32000..32000
# by eight outlier voxels: the default must still be the ball (between its classes at
# 40, 100 and 150, thousands of triangles, filling the fitted view), not specks
vtkhatch_test(default-light EXIT 0 INK 0.02 0.6 CHECK --lit-from-upper-left
  ARGS ${small} "${d}/sphere.vtp" @OUT@)
vtkhatch_test(default-iso EXIT 0 INK 0.02 0.6 CHECK --min-extent 0.6
  MATCH "isosurface at [0-9.]+ \\(Otsu's threshold.*--iso VALUE sets another"
  ARGS ${small} "${d}/ball.vti" @OUT@)
vtkhatch_test(default-iso-outliers EXIT 0 INK 0.05 0.6 CHECK --min-extent 0.6
  MATCH "isosurface at (4[0-9]|[5-9][0-9]|1[0-4][0-9])(\\.[0-9]+)? \\(Otsu.*range -32000 to 32000.*isosurface: [0-9][0-9][0-9][0-9]+ triangles"
  ARGS ${small} "${d}/scan-outliers.nii.gz" @OUT@)
# a mesh without texture coordinates gets the library's default: strokes along its
# lines of curvature (stroke coordinates computed once by the mapper), said on stderr.
# The torus seen along its axis in the line screen: its strokes run around the tube,
# radially in the picture (vtkhatchInk --min-radial: 0.85 of the one-way windows within
# 15 degrees; object space, parallel lines, 0.14)
vtkhatch_test(default-curvature EXIT 0 INK 0.02 0.6 CHECK --min-radial 0.6
  MATCH "strokes along the lines of curvature \\(stroke coordinates computed in"
  ARGS ${small} --style halftone "${d}/torus.vtp" @OUT@)
# the same torus of quads: triangulated for it, the same strokes
vtkhatch_test(default-curvature-quads EXIT 0 INK 0.02 0.6 CHECK --min-radial 0.6
  MATCH "triangulating.*strokes along the lines of curvature"
  ARGS ${small} --style halftone "${d}/torus-quads.vtp" @OUT@)
# an explicit --coords object still draws object space on the same torus: said, and
# other strokes than the default's
vtkhatch_test(coords-object EXIT 0 INK 0.02 0.6 COMPARE restroked
  MATCH "strokes in object space \\(triplanar\\)[^:]"
  ARGS ${small} --style halftone --coords object "${d}/torus.vtp" @OUT@
  WITHOUT ${small} --style halftone "${d}/torus.vtp")
# a sphere has no lines of curvature: object space, with the library's reason
vtkhatch_test(default-sphere-object EXIT 0 INK 0.02 0.6
  MATCH "strokes in object space \\(triplanar\\): the mesh has no texture coordinates and its principal curvatures are nearly equal"
  ARGS ${small} "${d}/sphere.vtp" @OUT@)

# options: each drawing against the one without the option, for the difference the
# option must make
vtkhatch_test(options-halftone EXIT 0 INK 0.02 0.6 COMPARE pattern
  ARGS ${small} --style halftone --screen dot --coords screen --light 1,1,1 --azimuth 30
    --elevation 20 --zoom 1.2 "${d}/sphere.vtp" @OUT@
  WITHOUT ${small} --coords screen --light 1,1,1 --azimuth 30 --elevation 20 --zoom 1.2
    "${d}/sphere.vtp")
# the screen alone: dots against the default line screen, both halftone
vtkhatch_test(options-screen EXIT 0 INK 0.02 0.6 COMPARE pattern
  ARGS ${small} --style halftone --screen dot --coords screen --light 1,1,1 --azimuth 30
    --elevation 20 --zoom 1.2 "${d}/sphere.vtp" @OUT@
  WITHOUT ${small} --style halftone --coords screen --light 1,1,1 --azimuth 30 --elevation 20
    --zoom 1.2 "${d}/sphere.vtp")
# Height rises from the bottom (0) to the top (1): ink follows it up, where the light
# from the upper left leaves the top lighter
vtkhatch_test(options-tone-array EXIT 0 INK 0.02 0.6 COMPARE darker-top
  ARGS ${small} --tone-array Height --tone data "${d}/sphere.vtp" @OUT@
  WITHOUT ${small} "${d}/sphere.vtp")
# Ramp rises from left to right; the light comes from the right
vtkhatch_test(options-volume-tone EXIT 0 INK 0.02 0.6 MATCH "isosurface at 128"
  COMPARE darker-right
  ARGS ${small} --iso 128 --light 1,0,1 --tone-array Ramp --tone data "${d}/ball-ramp.vti" @OUT@
  WITHOUT ${small} --iso 128 --light 1,0,1 "${d}/ball-ramp.vti")
vtkhatch_test(options-colours EXIT 0 INK 0.02 0.6 CHECK --ink navy --paper cream COMPARE hue
  ARGS ${small} --ink navy --paper cream --light headlight "${d}/sphere.ply" @OUT@
  WITHOUT ${small} --light headlight "${d}/sphere.ply")
# twice the pixels, strokes twice as wide: half the ink/paper edges per dark pixel
vtkhatch_test(options-dpi EXIT 0 SIZE 400x400 INK 0.02 0.6 MATCH "wrote .* \\(400x400"
  COMPARE coarser
  ARGS --size 200x200 --dpi 192 "${d}/sphere.stl" @OUT@
  WITHOUT --size 400x400 "${d}/sphere.stl")
# the ellipsoid is wide from +z (the default) and tall from -x
vtkhatch_test(options-view EXIT 0 INK 0.02 0.6 COMPARE silhouette
  ARGS ${small} --view -x --elevation 10 --style halftone --screen cross --outline
    "${d}/ellipsoid.vtp" @OUT@
  WITHOUT ${small} --style halftone --screen cross --outline "${d}/ellipsoid.vtp")
# outlines draw ink over the unchanged hatching: paper turns to ink, no ink to paper
vtkhatch_test(options-outline EXIT 0 INK 0.02 0.6 MATCH "with 3 px outlines" COMPARE adds-ink
  ARGS ${small} --outline-width 3 "${d}/ball.vtu" @OUT@
  WITHOUT ${small} "${d}/ball.vtu")
vtkhatch_test(help EXIT 0 MATCH "usage: vtkhatch.*--iso VALUE.*Exit status" ARGS --help)
# real data from Debian packages, when installed
# the bunny (35k points, no texture coordinates) along its lines of curvature; the brain's
# isosurface (over 50,000 points) in object space, saying why
vtkhatch_test(bunny EXIT 0 INK 0.02 0.6 REQUIRE /usr/share/glmark2/models/bunny.obj
  MATCH "strokes along the lines of curvature"
  ARGS ${small} /usr/share/glmark2/models/bunny.obj @OUT@)
vtkhatch_test(brain EXIT 0 INK 0.02 0.7 REQUIRE /usr/share/mricron/templates/ch2bet.nii.gz
  MATCH "isosurface at 60.*strokes in object space \\(triplanar\\): .*more than 50000 points"
  ARGS ${small} --iso 60 /usr/share/mricron/templates/ch2bet.nii.gz @OUT@)
vtkhatch_test(brain-default-iso EXIT 0 INK 0.02 0.7 CHECK --min-extent 0.6
  REQUIRE /usr/share/mricron/templates/ch2bet.nii.gz MATCH "isosurface at [0-9.]+ \\(Otsu"
  ARGS ${small} /usr/share/mricron/templates/ch2bet.nii.gz @OUT@)

# errors: exit 1 for a bad input file, 2 for a bad command line, 3 for a failed write
vtkhatch_test(error-missing EXIT 1 MATCH "no such file: .*nothere\\.vtp"
  ARGS "${d}/nothere.vtp" @OUT@)
vtkhatch_test(error-directory EXIT 1 MATCH "is a directory" ARGS "${d}" @OUT@)
vtkhatch_test(error-type EXIT 1 MATCH "unsupported file type \\.png .*reads \\.vtp"
  ARGS "${d}/picture.png" @OUT@)
vtkhatch_test(error-garbage EXIT 1 MATCH "cannot read .*garbage\\.vtp: not a valid VTK XML polydata"
  ARGS "${d}/garbage.vtp" @OUT@)
vtkhatch_test(error-truncated EXIT 1 MATCH "cannot read .*truncated\\.vtp as VTK XML polydata \\(\\.vtp\\): Error parsing"
  ARGS "${d}/truncated.vtp" @OUT@)
vtkhatch_test(error-not-nifti EXIT 1 MATCH "cannot read .*text\\.nii: not a valid NIfTI"
  ARGS "${d}/text.nii" @OUT@)
vtkhatch_test(error-not-ply EXIT 1 MATCH "cannot read .*text\\.ply: not a valid PLY"
  ARGS "${d}/text.ply" @OUT@)
vtkhatch_test(error-empty EXIT 1 MATCH "empty\\.stl: the file is empty" ARGS "${d}/empty.stl" @OUT@)
vtkhatch_test(error-no-polygons EXIT 1 MATCH "lines\\.vtp has no polygons"
  ARGS "${d}/lines.vtp" @OUT@)
vtkhatch_test(error-iso-empty EXIT 1 MATCH "isosurface at 300 .* is empty: choose --iso inside"
  ARGS --iso 300 "${d}/ball.vti" @OUT@)
vtkhatch_test(error-tone-array EXIT 1 MATCH "no point array 'Pressure' .*point arrays: .*Height"
  ARGS --tone-array Pressure "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-tone-cell-array EXIT 1 MATCH "'CellValue' in .* is a cell array"
  ARGS --tone-array CellValue "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-blank EXIT 3 MATCH "nothing was drawn, the picture is blank paper.*no file written"
  ARGS ${small} "${d}/far.stl" @OUT@)
# the reader's own words follow: VTK 9.1 says "Expecting 'solid'", 9.7 "Premature EOF"
vtkhatch_test(error-not-stl EXIT 1 MATCH "cannot read .*text\\.stl as STL .*(Expecting 'solid'|Premature EOF)"
  ARGS "${d}/text.stl" @OUT@)
vtkhatch_test(error-same-colours EXIT 2 MATCH "--ink and --paper are the same colour"
  ARGS --ink white "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-outline-width EXIT 2 MATCH "bad value '40' for --outline-width"
  ARGS --outline-width 40 "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-option EXIT 2 MATCH "unknown option --colour.*vtkhatch --help"
  ARGS --colour red "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-value EXIT 2 MATCH "bad value 'big' for --size"
  ARGS --size big "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-view EXIT 2 MATCH "bad value 'side' for --view: expected \\+x"
  ARGS --view side "${d}/sphere.vtp" @OUT@)
vtkhatch_test(error-output-name EXIT 2 MATCH "must end in \\.png" ARGS "${d}/sphere.vtp" "${d}/out.jpg")
vtkhatch_test(error-no-input EXIT 2 MATCH "no input file given" ARGS --size 300x300)
vtkhatch_test(error-events EXIT 1 MATCH "no such file of recorded events: .*nothere\\.log"
  ARGS ${small} --play "${d}/nothere.log" "${d}/sphere.vtp")
if (VTKHATCHING_VTK_WINDOW STREQUAL "X" AND NOT APPLE AND NOT WIN32)
  # a VTK built for X alone cannot draw without a display: no DISPLAY, a clear message
  vtkhatch_test(error-no-display EXIT 3 NO_DISPLAY MATCH "DISPLAY is not set: run under `xvfb-run"
    ARGS ${small} "${d}/sphere.vtp" @OUT@)
elseif (VTKHATCHING_VTK_WINDOW STREQUAL "OSMesa" OR VTKHATCHING_VTK_WINDOW STREQUAL "EGL")
  # a VTK built for OSMesa or EGL alone needs no display: it draws with DISPLAY unset
  vtkhatch_test(no-display EXIT 0 NO_DISPLAY INK 0.02 0.6 ARGS ${small} "${d}/sphere.vtp" @OUT@)
endif ()
# the viewer without a display (and without a VTK that could open a window): says so
vtkhatch_test(viewer-no-display EXIT 1 NO_DISPLAY MATCH "the viewer needs a display"
  ARGS ${small} "${d}/sphere.vtp")
if (NOT APPLE AND NOT WIN32)
  # a display that does not answer: tried before VTK opens it (VTK would abort)
  vtkhatch_test(viewer-bad-display EXIT 1 BAD_DISPLAY
    MATCH "(cannot open the X display ':7913'|draws off screen).*the viewer needs a display"
    ARGS ${small} "${d}/sphere.vtp")
endif ()

# the viewer, driven by recorded events (vtkhatchViewerEvents.log: keys and a drag, a
# screenshot after each step). Screenshots: 1 as opened, 2 halftone (m), 3 outlines (o),
# 4 three times + , 5 six times - , 6 dot screen (n), 7 strokes on the screen (c), 8 the
# camera turned by a drag with the light fixed (l), 9 the light following it again (l),
# 10 fitted again (r). The ellipsoid is wide from the front and less so from below.
# Declared for a VTK that opens windows through X: with OSMesa or EGL alone the viewer
# has no window to open, which viewer-no-display checks.
if (VTKHATCHING_VTK_WINDOW STREQUAL "X")
  set(viewer_args --size 300x300 --play "${CMAKE_CURRENT_SOURCE_DIR}/vtkhatchViewerEvents.log"
    "${d}/ellipsoid.vtp" "${d}/viewer.png")
  set(viewer_drawings 1 2 3 4 5 6 7 9 10)
  set(viewer_compares 2:1:pattern 3:1:adds-ink 4:1:coarser 5:1:finer 6:2:pattern
    7:1:restroked 9:1:silhouette 8:9:more-ink 10:1:same-outline)
  add_test(NAME vtkhatch-viewer-keys
    COMMAND "${CMAKE_COMMAND}" "-DVTKHATCH=$<TARGET_FILE:vtkhatch>" "-DARGS=${viewer_args}"
      "-DBASE=${d}/viewer" -DCOUNT=10 -DSIZE=300x300
      "-DINK=$<TARGET_FILE:vtkhatchInk>" "-DCOMPARE_TOOL=$<TARGET_FILE:vtkhatchCompare>"
      "-DDRAWINGS=${viewer_drawings}" "-DCOMPARES=${viewer_compares}"
      "-DEXPECT_REGEX=style halftone.*outlines on.*stroke scale 1\\.95.*stroke scale 0\\.51.*halftone, dot screen.*strokes on screen.*light fixed.*light follows the camera.*camera fitted.*screenshot [^ ]*viewer-10\\.png"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunViewer.cmake")
  set_tests_properties(vtkhatch-viewer-keys PROPERTIES LABELS cli TIMEOUT 300
    FIXTURES_REQUIRED vtkhatch-inputs SKIP_REGULAR_EXPRESSION "vtkhatch-test: SKIP")
  if (vtkhatch_preload)
    set_property(TEST vtkhatch-viewer-keys APPEND PROPERTY ENVIRONMENT "${vtkhatch_preload}")
  endif ()
endif ()

vtkhatch_test(error-write EXIT 3 MATCH "cannot write .*no-such-folder"
  ARGS ${small} "${d}/sphere.vtp" "${d}/no-such-folder/out.png")

# fuzzed input: a seeded set of truncated, bit-flipped and oversized variants of every
# file type above, made at test time; vtkhatch must end each run with exit 0, 1 or 3
# and a message, never a crash or a hang (vtkhatchFuzz.cxx)
add_executable(vtkhatchFuzz vtkhatchFuzz.cxx)
add_test(NAME vtkhatch-fuzzed-input
  COMMAND vtkhatchFuzz "$<TARGET_FILE:vtkhatch>" "${vtkhatch_test_dir}"
    "${vtkhatch_test_dir}/fuzz" -seed 1 -timeout 30 -jobs 2)
add_test(NAME vtkhatch-fuzzed-input-dir
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${vtkhatch_test_dir}/fuzz")
set_tests_properties(vtkhatch-fuzzed-input-dir PROPERTIES LABELS cli
  FIXTURES_REQUIRED vtkhatch-dir FIXTURES_SETUP vtkhatch-fuzz-dir)
set_tests_properties(vtkhatch-fuzzed-input PROPERTIES LABELS cli TIMEOUT 600
  FIXTURES_REQUIRED "vtkhatch-inputs;vtkhatch-fuzz-dir"
  FAIL_REGULAR_EXPRESSION "ERROR: ")
if (vtkhatch_preload)
  set_property(TEST vtkhatch-fuzzed-input APPEND PROPERTY ENVIRONMENT "${vtkhatch_preload}")
endif ()

# vector output by the extension (vtkHatchingVectorExporter): an SVG and a PDF with the
# strokes as paths; a folder that does not exist fails with the exporter's message
vtkhatch_test(vector-svg EXIT 0 MATCH "wrote .*vector-svg\\.svg \\(300x300, [1-9][0-9]+ stroke outlines,"
  ARGS ${small} "${d}/sphere.vtp" "${vtkhatch_test_dir}/vector-svg.svg")
vtkhatch_test(vector-pdf EXIT 0 MATCH "wrote .*vector-pdf\\.pdf \\(300x300, [1-9][0-9]+ stroke outlines,"
  ARGS ${small} --style halftone "${d}/sphere.vtp" "${vtkhatch_test_dir}/vector-pdf.pdf")
vtkhatch_test(vector-unwritable EXIT 3 MATCH "cannot write .*Cannot write"
  ARGS ${small} "${d}/sphere.vtp" /nonexistent-folder-of-the-test/out.svg)
set_property(TEST vtkhatch-vector-svg vtkhatch-vector-pdf vtkhatch-vector-unwritable
  APPEND PROPERTY LABELS vector)
