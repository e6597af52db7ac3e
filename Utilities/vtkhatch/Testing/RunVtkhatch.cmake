# Runs vtkhatch once and checks what it did (one ctest, label `cli`):
#
#   cmake -DVTKHATCH=<exe> "-DARGS=<;-list>" -DEXPECT_RC=<code> [-DEXPECT_REGEX=<regex>]
#         [-DPNG=<file> -DINK=<exe> -DSIZE=WxH -DMIN_DARK=<share> -DMAX_DARK=<share>]
#         [-DNO_PNG=<file>] [-DREQUIRE_FILE=<file>] [-DNO_DISPLAY=1]
#         [-DMORE_INK_THAN=<arguments without the output>] -P RunVtkhatch.cmake
#
# EXPECT_REGEX must match what vtkhatch printed (stdout and stderr). With PNG, the
# picture must exist, have the size and a dark share in [MIN_DARK, MAX_DARK] (vtkhatchInk).
# MORE_INK_THAN: the run without the option under test, whose picture must be lighter.
# NO_PNG: a picture the run must not write. REQUIRE_FILE: data from a Debian package; missing, the test reports a skip.
if (DEFINED REQUIRE_FILE AND NOT EXISTS "${REQUIRE_FILE}")
  message("vtkhatch-test: SKIP, ${REQUIRE_FILE} is not installed")
  return ()
endif ()
foreach (f IN ITEMS ${PNG} ${NO_PNG})
  file(REMOVE "${f}")
endforeach ()
set(launcher)
if (NO_DISPLAY)
  set(launcher "${CMAKE_COMMAND}" -E env --unset=DISPLAY)
endif ()
execute_process(COMMAND ${launcher} "${VTKHATCH}" ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE ";" " " shown "${ARGS}")
message("vtkhatch ${shown}\n-> exit ${rc}\n${out}${err}")
if (NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "vtkhatch-test: exit code ${rc}, expected ${EXPECT_RC}")
endif ()
if (DEFINED EXPECT_REGEX AND NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "vtkhatch-test: the output does not match `${EXPECT_REGEX}`")
endif ()
if (DEFINED PNG)
  if (NOT EXISTS "${PNG}")
    message(FATAL_ERROR "vtkhatch-test: no picture ${PNG}")
  endif ()
  string(REPLACE "x" ";" wh "${SIZE}")
  list(GET wh 0 w)
  list(GET wh 1 h)
  execute_process(COMMAND "${INK}" "${PNG}" ${w} ${h} ${MIN_DARK} ${MAX_DARK}
    RESULT_VARIABLE ink_rc OUTPUT_VARIABLE ink_out ERROR_VARIABLE ink_err)
  message("${ink_out}${ink_err}")
  if (NOT ink_rc EQUAL 0)
    message(FATAL_ERROR "vtkhatch-test: the picture fails the ink check")
  endif ()
  if (DEFINED MORE_INK_THAN)
    # the same drawing without the option under test must have less ink
    set(base "${PNG}.without.png")
    execute_process(COMMAND ${launcher} "${VTKHATCH}" --quiet ${MORE_INK_THAN} "${base}"
      RESULT_VARIABLE base_rc)
    execute_process(COMMAND "${INK}" "${base}" ${w} ${h} 0 1 OUTPUT_VARIABLE base_out)
    string(REGEX MATCH "dark share ([0-9.e+-]+)" m "${ink_out}")
    set(with "${CMAKE_MATCH_1}")
    string(REGEX MATCH "dark share ([0-9.e+-]+)" m "${base_out}")
    set(without "${CMAKE_MATCH_1}")
    message("vtkhatch-test: dark share ${with}, without the option ${without}")
    if (NOT base_rc EQUAL 0 OR "${without}" STREQUAL "" OR NOT with GREATER without)
      message(FATAL_ERROR "vtkhatch-test: the option adds no ink (${with} against ${without})")
    endif ()
  endif ()
endif ()
# a failed run must not leave a picture behind
if (DEFINED NO_PNG AND EXISTS "${NO_PNG}")
  message(FATAL_ERROR "vtkhatch-test: failed, yet wrote ${NO_PNG}")
endif ()
