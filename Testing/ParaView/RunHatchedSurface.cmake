# Runs Examples/ParaView/hatched_surface.py under pvbatch (RANKS > 1: under mpiexec)
# and checks the picture with compare_images.py. Run by ctest (label `paraview`).
#
#   cmake -DSOURCE_DIR= -DPLUGIN_GLOB= -DPVBATCH= -DPYTHON= -DOUTPUT= [-DRANKS=2 -DMPIEXEC=]
#         (PVBATCH: pvbatch, or pvpython, which runs the script the same way)
#         [-DSCRIPT_ARGS=a,b] [-DCOMPARE=same|differ -DREFERENCE=png -DLIMIT=0.01]
#         [-DCOMPARE=vector -DCHECK_ARGS=--vector,file.svg]
#         [-DCHECK_ARGS=--min-ink,0.05] [-DEXPECT_PIECES=0..1] [-DEXPECT_OUTPUT=regex]
#         -P RunHatchedSurface.cmake
# (SCRIPT_ARGS and CHECK_ARGS: comma-separated, so that they pass through add_test)
foreach (var SOURCE_DIR PLUGIN_GLOB PVBATCH PYTHON OUTPUT)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "RunHatchedSurface: ${var} is not set")
  endif ()
endforeach ()

string(REPLACE "," ";" SCRIPT_ARGS "${SCRIPT_ARGS}")
string(REPLACE "," ";" CHECK_ARGS "${CHECK_ARGS}")

file(GLOB_RECURSE plugin "${PLUGIN_GLOB}")
if (NOT plugin)
  message(FATAL_ERROR "RunHatchedSurface: no plugin at ${PLUGIN_GLOB} (paraview-PluginBuild failed?)")
endif ()
list(GET plugin 0 plugin)

file(REMOVE "${OUTPUT}")
set(command "${PVBATCH}")
if (RANKS AND RANKS GREATER 1)
  # OpenMPI refuses root without these; every rank gets the environment
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
  set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
  set(command "${MPIEXEC}" --oversubscribe -n "${RANKS}")
  foreach (var PYTHONPATH LD_PRELOAD DISPLAY XAUTHORITY)
    if (DEFINED ENV{${var}})
      list(APPEND command -x "${var}")
    endif ()
  endforeach ()
  list(APPEND command "${PVBATCH}")
endif ()
execute_process(
  COMMAND ${command} "${SOURCE_DIR}/Examples/ParaView/hatched_surface.py"
    --plugin "${plugin}" --output "${OUTPUT}" ${SCRIPT_ARGS}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err
  TIMEOUT 500)
message("${out}")
if (NOT result EQUAL 0 OR NOT EXISTS "${OUTPUT}")
  # pvbatch reports its errors as `ERR|`: quote them without matching ctest's regex
  string(REPLACE "ERR|" "ERR-" err "${err}")
  message(FATAL_ERROR "RunHatchedSurface: pvbatch failed (${result}), no ${OUTPUT}:\n${err}")
endif ()
if (EXPECT_PIECES)
  # with RANKS ranks, every rank must have had its own piece of the isosurface
  if (NOT out MATCHES "piece ids ${EXPECT_PIECES}")
    message(FATAL_ERROR "RunHatchedSurface: expected pieces ${EXPECT_PIECES}, the data was not split")
  endif ()
endif ()

if (EXPECT_OUTPUT AND NOT out MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "RunHatchedSurface: the script did not say '${EXPECT_OUTPUT}'")
endif ()

set(check measure "${OUTPUT}")
if (COMPARE STREQUAL "vector")
  # the picture against the vector files named in CHECK_ARGS (--vector,<file>)
  set(check vector "${OUTPUT}")
elseif (COMPARE)
  set(check "${COMPARE}" "${OUTPUT}" "${REFERENCE}")
  if (COMPARE STREQUAL "same")
    list(APPEND check --max-differing "${LIMIT}")
  else ()
    list(APPEND check --min-differing "${LIMIT}")
  endif ()
endif ()
execute_process(
  COMMAND "${PYTHON}" "${SOURCE_DIR}/Testing/ParaView/compare_images.py" ${check} ${CHECK_ARGS}
  RESULT_VARIABLE result)
if (NOT result EQUAL 0)
  message(FATAL_ERROR "RunHatchedSurface: the picture ${OUTPUT} failed its checks")
endif ()
