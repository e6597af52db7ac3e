# Installs the project into a fresh prefix and imports vtkhatching from there, with
# the build tree out of reach (no PYTHONPATH to it, no LD_LIBRARY_PATH): the installed
# Python module must find the installed library through its RPATH.
#
#   cmake -DBUILD_DIR=... -DPREFIX=... -DPYTHON=... -DDESTINATION=... -DSCRIPT=...
#         [-DVTK_PYTHONPATH=...] -P InstalledImport.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "InstalledImport: install failed (${rc}): ${err}")
endif ()
set(site "${PREFIX}/${DESTINATION}")
if (NOT EXISTS "${site}/vtkhatching/__init__.py")
  message(FATAL_ERROR "InstalledImport: no ${site}/vtkhatching/__init__.py")
endif ()
set(path "${site}")
if (VTK_PYTHONPATH)
  string(APPEND path ":${VTK_PYTHONPATH}")
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "PYTHONPATH=${path}"
    PYTHONDONTWRITEBYTECODE=1 "${PYTHON}" "${SCRIPT}" "${site}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "InstalledImport: importing the installed package failed (${rc})")
endif ()
