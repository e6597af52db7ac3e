# Runs a test of a test driver in two separate processes and compares the lines it
# prints that contain "hash": they must be there and be equal in both runs. With
# STORED, the lines of that file must also be among them: a line as it is, whatever
# the renderer (results computed on the CPU); a line "[<renderer>] <line>" only where
# the test printed "renderer: <renderer>" (pictures: another GL driver may round
# differently), otherwise it is reported as not compared.
#
#   cmake -DDRIVER=<executable> -DTEST=<test name> [-DSTORED=<file>] -P SameInTwoProcesses.cmake
foreach (var IN ITEMS DRIVER TEST)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "SameInTwoProcesses: ${var} not given")
  endif ()
endforeach ()

set(runs)
foreach (run IN ITEMS 1 2)
  execute_process(COMMAND "${DRIVER}" "${TEST}"
    OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "SameInTwoProcesses: run ${run} of ${TEST} failed (${rc}):\n${out}\n${err}")
  endif ()
  string(REGEX MATCHALL "[^\n]*hash[^\n]*" hashes "${out}")
  if (NOT hashes)
    message(FATAL_ERROR "SameInTwoProcesses: run ${run} of ${TEST} printed no hash:\n${out}")
  endif ()
  set(hashes_${run} "${hashes}")
  set(renderer "")
  if (out MATCHES "(^|\n)renderer: ([^\n]*)")
    set(renderer "${CMAKE_MATCH_2}")
  endif ()
endforeach ()

list(LENGTH hashes_1 count)
message(STATUS "${TEST}: ${count} hashes in two processes (renderer: ${renderer})")
if (NOT hashes_1 STREQUAL hashes_2)
  string(REPLACE ";" "\n  " a "${hashes_1}")
  string(REPLACE ";" "\n  " b "${hashes_2}")
  message(FATAL_ERROR "ERROR: ${TEST} printed other hashes in its second process:\n"
    "first:\n  ${a}\nsecond:\n  ${b}")
endif ()
message(STATUS "equal in both processes:\n  ${hashes_1}")

if (DEFINED STORED)
  file(STRINGS "${STORED}" stored REGEX "^[^#]")
  set(failed 0)
  foreach (line IN LISTS stored)
    set(expected "${line}")
    if (line MATCHES "^\\[([^]]*)\\] (.*)$")
      set(expected "${CMAKE_MATCH_2}")
      if (NOT CMAKE_MATCH_1 STREQUAL renderer)
        message(STATUS "not compared (stored for renderer ${CMAKE_MATCH_1}): ${expected}")
        continue ()
      endif ()
    endif ()
    list(FIND hashes_1 "${expected}" at)
    if (at EQUAL -1)
      message(STATUS "ERROR: stored line not printed: ${expected}")
      set(failed 1)
    else ()
      message(STATUS "as stored: ${expected}")
    endif ()
  endforeach ()
  if (failed)
    message(FATAL_ERROR "ERROR: ${TEST} differs from ${STORED}")
  endif ()
endif ()
