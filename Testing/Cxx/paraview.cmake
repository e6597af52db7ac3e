# ParaView plugin tests (label `paraview`). The plugin is a project of its
# own, built against ParaView's VTK (Plugins/ParaView); the main project never
# loads ParaView's CMake package, whose VTK targets would clash with the VTK this
# project builds against. So this file only locates ParaView, and the tests build
# the plugin (paraview-PluginBuild, a fixture) and run pvbatch. Without ParaView the
# tests are declared anyway and report themselves skipped.
#
# Debian 12: paraview-dev, and python3-paraview unpacked (it conflicts with
# python3-vtk9, which libvtk9-dev needs); quickstart.sh sets both up.
option(VTKHATCHING_TEST_PARAVIEW
  "Declare the ParaView plugin's tests (they build against ParaView's own VTK)" ON)
if (NOT VTKHATCHING_TEST_PARAVIEW)
  message(STATUS "vtkHatching: the paraview tests are not declared (VTKHATCHING_TEST_PARAVIEW=OFF)")
  return ()
endif ()
set(VTKHATCHING_PARAVIEW_DIR "" CACHE PATH
  "Folder of paraview-config.cmake for the ParaView tests; empty: look for one under /usr")
set(VTKHATCHING_PARAVIEW_PYTHON "" CACHE PATH
  "python3-paraview unpacked with dpkg-deb -x (when ParaView's Python modules are not installed)")

set(pv_dir "${VTKHATCHING_PARAVIEW_DIR}")
if (NOT pv_dir)
  file(GLOB pv_configs
    "/usr/lib/*/cmake/paraview-*/paraview-config.cmake"
    "/usr/lib/cmake/paraview-*/paraview-config.cmake"
    "/usr/local/lib/cmake/paraview-*/paraview-config.cmake")
  if (pv_configs)
    list(GET pv_configs 0 pv_config)
    get_filename_component(pv_dir "${pv_config}" DIRECTORY)
  endif ()
endif ()
find_program(VTKHATCHING_PVBATCH pvbatch)
find_program(VTKHATCHING_PARAVIEW_GUI paraview)
find_program(VTKHATCHING_MPIEXEC NAMES mpiexec mpirun)
find_program(VTKHATCHING_PYTHON NAMES python3 python)

# ParaView's Python modules: installed next to pvbatch, or unpacked
set(pv_unpacked "")
set(pv_pythonpath "")
set(pv_skip "")
if (NOT pv_dir OR NOT EXISTS "${pv_dir}/paraview-config.cmake")
  set(pv_skip "ParaView's CMake package (paraview-dev) not found; set VTKHATCHING_PARAVIEW_DIR")
elseif (NOT VTKHATCHING_PVBATCH)
  set(pv_skip "pvbatch not found")
elseif (NOT VTKHATCHING_PYTHON)
  set(pv_skip "python3 not found")
elseif (VTKHATCHING_PARAVIEW_PYTHON AND
    EXISTS "${VTKHATCHING_PARAVIEW_PYTHON}/usr/lib/python3/dist-packages/paraview/simple.py")
  set(pv_unpacked "${VTKHATCHING_PARAVIEW_PYTHON}")
  set(pv_pythonpath "${pv_unpacked}/usr/lib/python3/dist-packages")
elseif (NOT EXISTS "${pv_dir}/../../../python3/dist-packages/paraview/simple.py" AND
    NOT EXISTS "${pv_dir}/../../python3/dist-packages/paraview/simple.py")
  set(pv_skip "ParaView's Python modules (python3-paraview) not found; set VTKHATCHING_PARAVIEW_PYTHON")
endif ()

set(pv_tests paraview-PluginBuild paraview-HatchedSurface paraview-VectorExport paraview-VectorExportPvpython
  paraview-VectorExportClientServer paraview-Distributed
  paraview-DistributedPerPiece paraview-DistributedTone paraview-ColorByArray
  paraview-ColorByArrayLitColor paraview-GUI)
if (pv_skip)
  message(STATUS "vtkHatching: the paraview tests will be skipped: ${pv_skip}")
  foreach (test IN LISTS pv_tests)
    # the reason goes in as an argument: it has quotes and brackets
    add_test(NAME ${test} COMMAND sh -c "echo \"skipped: $1\"; exit 125" sh "${pv_skip}")
    set_tests_properties(${test} PROPERTIES LABELS paraview SKIP_RETURN_CODE 125)
  endforeach ()
  return ()
endif ()
message(STATUS "vtkHatching: paraview tests with ${pv_dir}")

set(pv_work "${CMAKE_BINARY_DIR}/Testing/ParaView")
get_filename_component(pv_source "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_test(NAME paraview-PluginBuild
  COMMAND "${CMAKE_COMMAND}"
    "-DSOURCE_DIR=${pv_source}" "-DWORK_DIR=${pv_work}" "-DPARAVIEW_DIR=${pv_dir}"
    "-DUNPACKED=${pv_unpacked}" "-DPYTHON=${VTKHATCHING_PYTHON}"
    -P "${pv_source}/Testing/ParaView/PluginBuild.cmake")
set_tests_properties(paraview-PluginBuild PROPERTIES
  LABELS paraview TIMEOUT 900 FIXTURES_SETUP paraview-plugin)

set(pv_environment)
if (pv_pythonpath)
  list(APPEND pv_environment "PYTHONPATH=${pv_pythonpath}")
endif ()
if (_vtk_testing_ld_preload)
  list(APPEND pv_environment "LD_PRELOAD=${_vtk_testing_ld_preload}")
endif ()

# vtkhatching_paraview_test(<name> <output> [args for RunHatchedSurface.cmake...])
function (vtkhatching_paraview_test name output)
  set(defines)
  foreach (arg IN LISTS ARGN)
    list(APPEND defines "-D${arg}")
  endforeach ()
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}"
      "-DSOURCE_DIR=${pv_source}"
      "-DPLUGIN_GLOB=${pv_work}/build/lib/*/HatchedSurface.so"
      "-DPVBATCH=${VTKHATCHING_PVBATCH}" "-DMPIEXEC=${VTKHATCHING_MPIEXEC}"
      "-DPYTHON=${VTKHATCHING_PYTHON}" "-DOUTPUT=${pv_work}/${output}"
      ${defines}
      -P "${pv_source}/Testing/ParaView/RunHatchedSurface.cmake")
  set_tests_properties(${name} PROPERTIES
    LABELS paraview TIMEOUT 600 FIXTURES_REQUIRED paraview-plugin
    ENVIRONMENT "${pv_environment}")
endfunction ()

# The scene every test draws: hatched_surface.py's defaults (a stroke map in object
# space, tone from the light).
set(pv_scene "SCRIPT_ARGS=--size,300")

# one rank: the picture the README shows, against its baseline; ink but no shading
vtkhatching_paraview_test(paraview-HatchedSurface ParaViewHatchedSurface.png
  "${pv_scene}"
  COMPARE=same "REFERENCE=${pv_source}/Testing/Data/Baseline/ParaViewHatchedSurface.png"
  LIMIT=0.02 "CHECK_ARGS=--min-ink,0.05,--max-ink,0.6,--max-grey,0.25")
set_tests_properties(paraview-HatchedSurface PROPERTIES FIXTURES_SETUP paraview-one-rank)

# The plugin's exporter proxy (HatchedVectorExporter) from ParaView's Python: the script
# shows the hatched isosurface, saves the view's screenshot, writes the view's strokes as
# SVG and PDF, and saves a second screenshot. compare_images.py rasterizes both files at
# the view's size (rsvg-convert, pdftoppm) and fails unless each file's ink has an
# intersection over union of at least 0.9 with the screenshot's and a mean ink within
# 0.02 of it, or unless the second screenshot is the first (at most 0.1% of the pixels
# differ: the export leaves the view as it was). Strokes at scale 2 (about two pixels
# wide): at scale 1 the strokes are about a pixel wide and the exporter's outline
# (vector.md) rasterizes to IoU 0.91 / 0.89 (SVG / PDF) in this view.
# Under pvbatch, under pvpython, and under pvpython connected to a pvserver with the
# view rendering on the server (Testing/ParaView/with-pvserver.sh). The unpacked
# pvpython (python3-paraview, see quickstart.sh) has no ../lib beside it, so the loader
# finds ParaView's libraries under /lib (the merged-/usr alias of /usr/lib);
# vtkPythonInterpreter then looks for vtkmodules from there, finds python3-vtk9's
# (VTK 9.1) as //lib/python3/dist-packages, a path not yet in sys.path, and puts it
# before PYTHONPATH: ParaView's Python imports VTK 9.1's modules and crashes. With
# LD_LIBRARY_PATH naming ParaView's library folder the libraries are found there, as
# pvbatch's RUNPATH finds them, and the path found is /usr/lib/python3/dist-packages,
# already in sys.path after PYTHONPATH.
find_program(VTKHATCHING_RSVG_CONVERT rsvg-convert)
find_program(VTKHATCHING_PDFTOPPM pdftoppm)
set(pv_pvpython_hints)
if (pv_unpacked)
  list(APPEND pv_pvpython_hints "${pv_unpacked}/usr/bin")
endif ()
find_program(VTKHATCHING_PVPYTHON pvpython HINTS ${pv_pvpython_hints})
find_program(VTKHATCHING_PVSERVER pvserver)
get_filename_component(pv_libdir "${pv_dir}/../.." ABSOLUTE)
foreach (python IN ITEMS pvbatch pvpython pvserver)
  set(script_args "")
  set(expect "")
  set(environment ${pv_environment})
  if (python STREQUAL "pvbatch")
    set(name paraview-VectorExport)
    set(executable "${VTKHATCHING_PVBATCH}")
  elseif (python STREQUAL "pvpython")
    set(name paraview-VectorExportPvpython)
    set(executable "${VTKHATCHING_PVPYTHON}")
    list(APPEND environment "LD_LIBRARY_PATH=${pv_libdir}")
  else ()
    # client-server: pvpython connected to a pvserver of its own, the view rendering on
    # the server (the export must make it render on the client)
    set(name paraview-VectorExportClientServer)
    set(executable "${pv_source}/Testing/ParaView/with-pvserver.sh")
    if (NOT VTKHATCHING_PVSERVER OR NOT VTKHATCHING_PVPYTHON)
      set(executable "")
    endif ()
    set(script_args ",--remote-render")
    set(expect "EXPECT_OUTPUT=connected to a server, the view rendering there")
    list(APPEND environment "LD_LIBRARY_PATH=${pv_libdir}"
      "PVPYTHON=${VTKHATCHING_PVPYTHON}" "PVSERVER=${VTKHATCHING_PVSERVER}")
  endif ()
  set(skip "")
  if (NOT VTKHATCHING_RSVG_CONVERT OR NOT VTKHATCHING_PDFTOPPM)
    set(skip "rsvg-convert (librsvg2-bin) or pdftoppm (poppler-utils) not found")
  elseif (NOT executable)
    set(skip "${python} not found (python3-paraview; set VTKHATCHING_PVPYTHON)")
  endif ()
  if (skip)
    add_test(NAME ${name} COMMAND sh -c "echo \"skipped: $1\"; exit 125" sh "${skip}")
    set_tests_properties(${name} PROPERTIES LABELS "paraview;vector" SKIP_RETURN_CODE 125)
    continue ()
  endif ()
  set(files "${pv_work}/${name}")
  vtkhatching_paraview_test(${name} ${name}.png
    "PVBATCH=${executable}"
    "SCRIPT_ARGS=--size,300,--stroke-scale,2,--export,${files}.svg,--export,${files}.pdf,--output-after,${files}-after.png${script_args}"
    COMPARE=vector ${expect}
    "CHECK_ARGS=--vector,${files}.svg,--vector,${files}.pdf,--unchanged,${files}-after.png,--max-differing,0.001")
  set_tests_properties(${name} PROPERTIES LABELS "paraview;vector" ENVIRONMENT "${environment}")
endforeach ()

# ParaView's default when a data set has an array: coloured by it through the default
# colormap. The light alone sets the tone by default, so the picture is the white
# surface's (strokes whose tone follows the light, not the colormap); with the tone from
# the lit colour (the negative control) the colormap darkens it
vtkhatching_paraview_test(paraview-ColorByArray ParaViewColorByArray.png
  "SCRIPT_ARGS=--color-by,Elevation"
  COMPARE=same "REFERENCE=${pv_work}/ParaViewHatchedSurface.png" LIMIT=0.02
  "CHECK_ARGS=--min-ink,0.05,--max-ink,0.6,--max-grey,0.25")
vtkhatching_paraview_test(paraview-ColorByArrayLitColor ParaViewColorByArrayLitColor.png
  "SCRIPT_ARGS=--color-by,Elevation,--light-tone,litcolor"
  COMPARE=differ "REFERENCE=${pv_work}/ParaViewHatchedSurface.png" LIMIT=0.05)
set_tests_properties(paraview-ColorByArray paraview-ColorByArrayLitColor PROPERTIES
  FIXTURES_REQUIRED "paraview-plugin;paraview-one-rank")

if (VTKHATCHING_MPIEXEC)
  # two ranks, each hatching its piece, composited by IceT: the one-rank picture
  vtkhatching_paraview_test(paraview-Distributed ParaViewDistributed.png
    "${pv_scene}" RANKS=2 EXPECT_PIECES=0..1
    COMPARE=same "REFERENCE=${pv_work}/ParaViewHatchedSurface.png" LIMIT=0.005)
  # the same without the reduction over ranks: strokes and tones break at the piece
  # border, so the comparison above would have caught a per-piece representation
  vtkhatching_paraview_test(paraview-DistributedPerPiece ParaViewDistributedPerPiece.png
    "SCRIPT_ARGS=--per-piece"
    RANKS=2 EXPECT_PIECES=0..1
    COMPARE=differ "REFERENCE=${pv_work}/ParaViewHatchedSurface.png" LIMIT=0.02)
  set_tests_properties(paraview-Distributed paraview-DistributedPerPiece PROPERTIES
    FIXTURES_REQUIRED "paraview-plugin;paraview-one-rank" PROCESSORS 2)
  # tone from a point array (elevation along y) on two ranks: the tone function spans
  # the global range, so the picture is the one-rank baseline (drawn by
  # `hatched_surface.py --tone data` on one rank)
  vtkhatching_paraview_test(paraview-DistributedTone ParaViewDistributedTone.png
    "SCRIPT_ARGS=--tone,data" RANKS=2 EXPECT_PIECES=0..1
    COMPARE=same "REFERENCE=${pv_source}/Testing/Data/Baseline/ParaViewHatchedSurfaceToneData.png"
    LIMIT=0.005 "CHECK_ARGS=--min-ink,0.1")
  set_tests_properties(paraview-DistributedTone PROPERTIES PROCESSORS 2)
else ()
  foreach (test paraview-Distributed paraview-DistributedPerPiece paraview-DistributedTone)
    add_test(NAME ${test}
      COMMAND sh -c "echo \"skipped: $1\"; exit 125" sh "mpiexec not found (openmpi-bin)")
    set_tests_properties(${test} PROPERTIES LABELS paraview SKIP_RETURN_CODE 125)
  endforeach ()
endif ()

# the GUI: the plugin loaded by paraview's command line, Hatched Surface picked in the
# representation menu, its panel's settings, the render view against a baseline
if (VTKHATCHING_PARAVIEW_GUI)
  add_test(NAME paraview-GUI
    COMMAND "${CMAKE_COMMAND}"
      "-DSOURCE_DIR=${pv_source}"
      "-DPLUGIN_GLOB=${pv_work}/build/lib/*/HatchedSurface.so"
      "-DPARAVIEW=${VTKHATCHING_PARAVIEW_GUI}" "-DWORK_DIR=${pv_work}/GUI"
      -P "${pv_source}/Testing/ParaView/RunGUI.cmake")
  set_tests_properties(paraview-GUI PROPERTIES
    LABELS paraview TIMEOUT 600 FIXTURES_REQUIRED paraview-plugin
    SKIP_REGULAR_EXPRESSION "RunGUI: skipped" ENVIRONMENT "${pv_environment}")
else ()
  add_test(NAME paraview-GUI
    COMMAND sh -c "echo \"skipped: $1\"; exit 125" sh "the ParaView GUI (paraview) not found")
  set_tests_properties(paraview-GUI PROPERTIES LABELS paraview SKIP_RETURN_CODE 125)
endif ()
