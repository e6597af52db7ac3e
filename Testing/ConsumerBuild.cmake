# Installs the built module into a fresh prefix, configures and builds
# Examples/Cxx/Consumer against that install tree only, runs it and checks that it
# wrote a hatched picture: drawn in strokes, ink and paper with little flat grey
# (vtkhatchInk, given as INK; without it, only a picture that does not compress like a
# blank one). Run by ctest (test vtkHatching-ConsumerBuild).
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DVTK_DIR=... [-DINK=<vtkhatchInk>]
#         -P ConsumerBuild.cmake
foreach (var BUILD_DIR SOURCE_DIR WORK_DIR VTK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "ConsumerBuild: ${var} is not set")
  endif ()
endforeach ()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/install")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "ConsumerBuild: `${ARGN}` failed (${result}):\n${out}\n${err}")
  endif ()
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Examples/Cxx/Consumer" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DVTK_DIR=${VTK_DIR}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
# the consumer must find the installed library, not the build tree's
run("${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=${prefix}/lib:${prefix}/lib64"
  "${WORK_DIR}/build/HatchedSphere" "${WORK_DIR}/sphere.png")
if (NOT EXISTS "${WORK_DIR}/sphere.png")
  message(FATAL_ERROR "ConsumerBuild: no picture written")
endif ()
file(SIZE "${WORK_DIR}/sphere.png" size)
# a 300x300 PNG of hatching compresses far worse than a blank one (~1 KB)
if (size LESS 5000)
  message(FATAL_ERROR "ConsumerBuild: the picture is ${size} bytes, blank or flat")
endif ()
if (INK)
  # the example draws a 300x300 halftone sphere covering about 40% of the frame
  execute_process(COMMAND "${INK}" "${WORK_DIR}/sphere.png" 300 300 0.02 0.6
    RESULT_VARIABLE ink_rc OUTPUT_VARIABLE ink_out ERROR_VARIABLE ink_err)
  message(STATUS "${ink_out}${ink_err}")
  if (NOT ink_rc EQUAL 0)
    message(FATAL_ERROR "ConsumerBuild: the picture is not a drawing in strokes")
  endif ()
else ()
  message(STATUS "ConsumerBuild: vtkhatchInk not built; the stroke check is skipped")
endif ()
message(STATUS "ConsumerBuild: built against ${prefix}, picture ${size} bytes")
