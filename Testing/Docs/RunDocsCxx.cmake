# Builds the program made of the documentation's C++ blocks and runs it: a block that no
# longer compiles, or that makes VTK report an error, fails the test with its page and
# line. Run by ctest (test vtkHatching-DocsCxx).
#
#   cmake -DBUILD_DIR=... -DCONFIG=... -DTARGET=... -DPROGRAM=... -P RunDocsCxx.cmake
execute_process(
  COMMAND "${CMAKE_COMMAND}" --build "${BUILD_DIR}" --target "${TARGET}" --config "${CONFIG}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  # the compiler's messages name README.md or Documentation/<page>.md and the line
  string(REGEX MATCHALL "[^\n]*(README|Documentation/)[^\n]*error[^\n]*" errors "${out}\n${err}")
  string(REPLACE ";" "\n" errors "${errors}")
  message(FATAL_ERROR "DocsCxx: a C++ block of the documentation does not compile:\n"
    "${errors}\n\n${out}\n${err}")
endif ()

execute_process(COMMAND "${PROGRAM}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
message("${all}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "DocsCxx: the blocks' program failed (${rc})")
endif ()
# each block's run starts with a line "docs: <page>:<line>"; name the block an error follows
# (brackets and semicolons would split CMake list elements; colour codes are noise)
string(ASCII 27 escape)
string(REGEX REPLACE "${escape}\\[[0-9;]*m" "" all "${all}")
string(REGEX REPLACE "[][;]" " " all "${all}")
string(REGEX MATCHALL "docs: [^\n]*|ERROR:[^\n]*|[^\n]* ERR\\| [^\n]*" lines "${all}")
set(block "")
set(failed "")
foreach (line IN LISTS lines)
  if (line MATCHES "^docs: ")
    set(block "${line}")
  else ()
    string(APPEND failed "${block}: ${line}\n")
  endif ()
endforeach ()
if (failed)
  message(FATAL_ERROR "DocsCxx: VTK reported errors:\n${failed}")
endif ()
