# Runs the ParaView GUI (paraview, under the X display of the test) with the plugin
# loaded from the command line: gui_scene.py builds the scene, HatchedSurfaceGUI.xml
# picks Hatched Surface in the representation menu, checks the panel and compares the
# render view with the baseline. Run by ctest (label `paraview`).
#
#   cmake -DSOURCE_DIR= -DPLUGIN_GLOB= -DPARAVIEW= -DWORK_DIR= -P RunGUI.cmake
# The picture of the view is written to WORK_DIR when the comparison fails.
foreach (var SOURCE_DIR PLUGIN_GLOB PARAVIEW WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "RunGUI: ${var} is not set")
  endif ()
endforeach ()

if (NOT DEFINED ENV{DISPLAY} OR "$ENV{DISPLAY}" STREQUAL "")
  # the GUI needs an X display (run ctest under xvfb-run)
  message("RunGUI: skipped: no X display (DISPLAY is not set)")
  return ()
endif ()

file(GLOB_RECURSE plugin "${PLUGIN_GLOB}")
if (NOT plugin)
  message(FATAL_ERROR "RunGUI: no plugin at ${PLUGIN_GLOB} (paraview-PluginBuild failed?)")
endif ()
list(GET plugin 0 plugin)
get_filename_component(plugin_dir "${plugin}" DIRECTORY)
get_filename_component(plugin_name "${plugin}" NAME_WE)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(here "${SOURCE_DIR}/Testing/ParaView")
# --dr: no user settings; the plugin by name from its folder, as a user loads it
execute_process(
  COMMAND "${PARAVIEW}" --dr
    "--plugin-search-paths=${plugin_dir}" "--plugins=${plugin_name}"
    "--script=${here}/gui_scene.py"
    "--test-script=${here}/HatchedSurfaceGUI.xml"
    "--baseline-directory=${SOURCE_DIR}/Testing/Data/Baseline"
    "--test-directory=${WORK_DIR}" --exit
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 500)
set(log "${out}\n${err}")
# ParaView reports its errors as `ERR|`: quote them without matching ctest's regex
string(REPLACE "ERR|" "ERR-" log "${log}")
message("${log}")
if (NOT log MATCHES "gui_scene: representations [^\n]*Hatched Surface")
  message(FATAL_ERROR "RunGUI: the plugin's Hatched Surface representation is not offered")
endif ()
if (NOT result EQUAL 0)
  message(FATAL_ERROR "RunGUI: a step of HatchedSurfaceGUI.xml failed (exit code ${result})")
endif ()
# a failed image comparison does not change ParaView's exit code
if (log MATCHES "event FAILED" OR NOT log MATCHES "Success = +true")
  message(FATAL_ERROR "RunGUI: the render view differs from the baseline "
    "ParaViewGUIHatchedSurface.png (the view's picture is in ${WORK_DIR})")
endif ()
