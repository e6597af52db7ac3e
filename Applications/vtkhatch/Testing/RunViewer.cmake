# Runs the vtkhatch viewer on recorded events and checks its screenshots (one ctest,
# label `cli`):
#
#   cmake -DVTKHATCH=<exe> "-DARGS=<;-list>" -DBASE=<screenshot name without .png>
#         -DCOUNT=<screenshots> -DINK=<vtkhatchInk> -DCOMPARE_TOOL=<vtkhatchCompare>
#         -DSIZE=WxH "-DDRAWINGS=<screenshots drawn in strokes>"
#         "-DCOMPARES=<with>:<without>:<expectation>;..." [-DEXPECT_REGEX=<regex>]
#         -P RunViewer.cmake
#
# ARGS end with the OUTPUT.png whose name the screenshots take (BASE-1.png ...). The
# viewer must exit 0 and write COUNT screenshots; each in DRAWINGS must pass vtkhatchInk
# (a drawing in strokes), each of COMPARES must show the difference vtkhatchCompare
# expects between screenshot <with> and screenshot <without>. A VTK that renders off
# screen only (OSMesa, EGL) has no viewer: the test reports a skip.
file(GLOB old "${BASE}-*.png")
if (old)
  file(REMOVE ${old})
endif ()
execute_process(COMMAND "${VTKHATCH}" ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE ";" " " shown "${ARGS}")
message("vtkhatch ${shown}\n-> exit ${rc}\n${out}${err}")
if (rc EQUAL 1 AND "${err}" MATCHES "this VTK draws off screen")
  # VTK 9.4 and later told to draw through OSMesa or EGL (VTK_DEFAULT_OPENGL_WINDOW)
  # have no window to open: nothing to test here
  message("vtkhatch-test: SKIP, this VTK renders off screen")
  return ()
endif ()
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "vtkhatch-test: the viewer exited with ${rc}, expected 0")
endif ()
if (DEFINED EXPECT_REGEX AND NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "vtkhatch-test: the output does not match `${EXPECT_REGEX}`")
endif ()
foreach (i RANGE 1 ${COUNT})
  if (NOT EXISTS "${BASE}-${i}.png")
    message(FATAL_ERROR "vtkhatch-test: no screenshot ${BASE}-${i}.png")
  endif ()
endforeach ()
string(REPLACE "x" ";" wh "${SIZE}")
list(GET wh 0 w)
list(GET wh 1 h)
set(failed "")
foreach (i IN LISTS DRAWINGS)
  execute_process(COMMAND "${INK}" "${BASE}-${i}.png" ${w} ${h} 0.02 0.7
    RESULT_VARIABLE ink_rc OUTPUT_VARIABLE ink_out ERROR_VARIABLE ink_err)
  message("${ink_out}${ink_err}")
  if (NOT ink_rc EQUAL 0)
    string(APPEND failed " screenshot ${i} is not a drawing in strokes;")
  endif ()
endforeach ()
foreach (check IN LISTS COMPARES)
  string(REPLACE ":" ";" parts "${check}")
  list(GET parts 0 with)
  list(GET parts 1 without)
  list(GET parts 2 expectation)
  execute_process(
    COMMAND "${COMPARE_TOOL}" "${BASE}-${with}.png" "${BASE}-${without}.png" ${expectation}
    RESULT_VARIABLE compare_rc OUTPUT_VARIABLE compare_out ERROR_VARIABLE compare_err)
  message("screenshot ${with} against ${without}:\n${compare_out}${compare_err}")
  if (NOT compare_rc EQUAL 0)
    string(APPEND failed " screenshot ${with} against ${without}: no ${expectation} difference;")
  endif ()
endforeach ()
if (failed)
  message(FATAL_ERROR "vtkhatch-test:${failed}")
endif ()
