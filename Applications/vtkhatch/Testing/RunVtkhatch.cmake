# Runs vtkhatch once and checks what it did (one ctest, label `cli`):
#
#   cmake -DVTKHATCH=<exe> "-DARGS=<;-list>" -DEXPECT_RC=<code> [-DEXPECT_REGEX=<regex>]
#         [-DPNG=<file> -DINK=<exe> -DSIZE=WxH -DMIN_DARK=<share> -DMAX_DARK=<share>]
#         [-DNO_PNG=<file>] [-DREQUIRE_FILE=<file>] [-DNO_DISPLAY=1] [-DBAD_DISPLAY=1]
#         [-DCHECK=<vtkhatchInk options>] [-DCOMPARE=<expectation> -DCOMPARE_TOOL=<exe>
#          -DWITHOUT=<arguments without the output>] -P RunVtkhatch.cmake
#
# EXPECT_REGEX must match what vtkhatch printed (stdout and stderr). With PNG, the
# picture must exist, have the size, a dark share in [MIN_DARK, MAX_DARK] and be drawn
# in strokes (vtkhatchInk, given the CHECK options). COMPARE: vtkhatch draws WITHOUT
# (the same drawing without the option under test) and vtkhatchCompare checks that the
# option makes the difference it must.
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
if (BAD_DISPLAY)
  # a display no server answers on (and no retrying of refused connections)
  set(launcher "${CMAKE_COMMAND}" -E env --unset=LD_PRELOAD DISPLAY=:7913)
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
  execute_process(COMMAND "${INK}" "${PNG}" ${w} ${h} ${MIN_DARK} ${MAX_DARK} ${CHECK}
    RESULT_VARIABLE ink_rc OUTPUT_VARIABLE ink_out ERROR_VARIABLE ink_err)
  message("${ink_out}${ink_err}")
  if (NOT ink_rc EQUAL 0)
    message(FATAL_ERROR "vtkhatch-test: the picture fails the ink check")
  endif ()
  if (DEFINED COMPARE)
    set(base "${PNG}.without.png")
    file(REMOVE "${base}")
    execute_process(COMMAND ${launcher} "${VTKHATCH}" --quiet ${WITHOUT} "${base}"
      RESULT_VARIABLE base_rc ERROR_VARIABLE base_err)
    string(REPLACE ";" " " shown "${WITHOUT}")
    message("without the option: vtkhatch ${shown} -> exit ${base_rc}\n${base_err}")
    if (NOT base_rc EQUAL 0)
      message(FATAL_ERROR "vtkhatch-test: the run without the option failed")
    endif ()
    set(colours)
    foreach (option IN ITEMS --ink --paper)
      list(FIND CHECK ${option} at)
      if (at GREATER -1)
        math(EXPR at "${at} + 1")
        list(GET CHECK ${at} colour)
        list(APPEND colours ${option} ${colour})
      endif ()
    endforeach ()
    execute_process(COMMAND "${COMPARE_TOOL}" "${PNG}" "${base}" ${COMPARE} ${colours}
      RESULT_VARIABLE compare_rc OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_err)
    message("${compare_out}${compare_err}")
    if (NOT compare_rc EQUAL 0)
      message(FATAL_ERROR "vtkhatch-test: the option does not make the ${COMPARE} difference")
    endif ()
  endif ()
endif ()
# a failed run must not leave a picture behind
if (DEFINED NO_PNG AND EXISTS "${NO_PNG}")
  message(FATAL_ERROR "vtkhatch-test: failed, yet wrote ${NO_PNG}")
endif ()
