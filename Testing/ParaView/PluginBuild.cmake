# Configures and builds the ParaView plugin (Plugins/ParaView) against ParaView's own
# VTK, as a project of its own. Run by ctest (test paraview-PluginBuild, the fixture
# the other `paraview` tests need).
#
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DPARAVIEW_DIR=<paraview-config.cmake folder>
#         [-DUNPACKED=<python3-paraview unpacked>] [-DPYTHON=<python3>] -P PluginBuild.cmake
foreach (var SOURCE_DIR WORK_DIR PARAVIEW_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "PluginBuild: ${var} is not set")
  endif ()
endforeach ()

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "PluginBuild: `${ARGN}` failed (${result}):\n${out}\n${err}")
  endif ()
endfunction ()

set(paraview_dir "${PARAVIEW_DIR}")
if (UNPACKED)
  # python3-paraview is unpacked, not installed: a prefix that looks like /usr
  get_filename_component(config_name "${PARAVIEW_DIR}" NAME)
  get_filename_component(arch "${PARAVIEW_DIR}" DIRECTORY)
  get_filename_component(arch "${arch}" DIRECTORY)
  get_filename_component(arch "${arch}" NAME)
  run(bash "${SOURCE_DIR}/Testing/ParaView/paraview-prefix.sh"
    "${PARAVIEW_DIR}" "${UNPACKED}" "${WORK_DIR}/prefix")
  set(paraview_dir "${WORK_DIR}/prefix/lib/${arch}/cmake/${config_name}")
endif ()

set(args -S "${SOURCE_DIR}/Plugins/ParaView" -B "${WORK_DIR}/build"
  "-DParaView_DIR=${paraview_dir}" -DCMAKE_BUILD_TYPE=Release)
if (PYTHON)
  list(APPEND args "-DPython3_EXECUTABLE=${PYTHON}")
endif ()
# a build folder configured from another source folder (the plugin's folder moved) is
# started afresh: CMake refuses to reuse a cache made for another source
if (EXISTS "${WORK_DIR}/build/CMakeCache.txt")
  file(STRINGS "${WORK_DIR}/build/CMakeCache.txt" home REGEX "^CMAKE_HOME_DIRECTORY:")
  if (NOT home STREQUAL "CMAKE_HOME_DIRECTORY:INTERNAL=${SOURCE_DIR}/Plugins/ParaView")
    file(REMOVE_RECURSE "${WORK_DIR}/build")
  endif ()
endif ()
run("${CMAKE_COMMAND}" ${args})
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build" -j 2)
file(GLOB_RECURSE plugin "${WORK_DIR}/build/lib/*/HatchedSurface.so")
if (NOT plugin)
  message(FATAL_ERROR "PluginBuild: no HatchedSurface.so under ${WORK_DIR}/build/lib")
endif ()
message(STATUS "PluginBuild: built ${plugin}")
