# A --shader-dir replacement that does not compile ends the benchmark with an error that
# names the file (exit status 1), never with a crash: VTK 9.1's mapper dereferences a
# program that failed to compile, so the benchmark compiles a replacement first.
#   cmake -DBENCHMARK=<vtkHatchingBenchmark> -DWORK_DIR=<folder> -P TestBenchmarkShaderReplacement.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(WRITE "${WORK_DIR}/halftone-tcoord@broken.frag" "this is not GLSL\n")
execute_process(
  COMMAND "${BENCHMARK}" --scenes sphere10k --sizes 64x64 --modes halftone-tcoord@broken
    --rounds 1 --frames 1 --unchanged 1 --no-strokemap-timing --shader-dir "${WORK_DIR}"
    --csv "${WORK_DIR}/benchmark.csv" --details "${WORK_DIR}/details.csv"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if (NOT "${status}" STREQUAL "1")
  message(FATAL_ERROR "ERROR: exit status ${status} (1 expected):\n${out}\n${err}")
endif ()
if (NOT err MATCHES "halftone-tcoord@broken.frag does not compile")
  message(FATAL_ERROR "ERROR: no message naming the replacement:\n${err}")
endif ()
message(STATUS "the broken replacement ends the run with status 1 and names the file")
