# The Python package `vtkhatching`: the module wrapped with VTK's own wrapping tools,
# plus an __init__.py that loads the wrapped module.
#
#   build tree:   <build>/lib/python3/dist-packages/vtkhatching   (PYTHONPATH)
#   install tree: <prefix>/<VTKHATCHING_PYTHON_DESTINATION>/vtkhatching
#
# The destination is VTK's default (vtk_module_python_default_destination): on Debian
# `lib/python3/dist-packages`, which /usr/bin/python3 searches when the prefix is /usr.
set(vtkhatching_python_wrapped FALSE)
if (NOT VTKHATCHING_WRAP_PYTHON)
  return ()
endif ()
if (NOT VTK_WRAP_PYTHON OR NOT TARGET VTK::WrappingPythonCore OR NOT TARGET VTK::Python)
  message(STATUS "vtkHatching: Python package skipped, this VTK has no Python wrapping")
  return ()
endif ()

vtk_module_python_default_destination(vtkhatching_python_default_destination)
set(VTKHATCHING_PYTHON_DESTINATION "${vtkhatching_python_default_destination}" CACHE STRING
  "Where the Python package vtkhatching is installed, relative to the prefix")
mark_as_advanced(VTKHATCHING_PYTHON_DESTINATION)

vtk_module_wrap_python(
  MODULES             ${vtkhatching_modules}
  TARGET              vtkHatching::vtkhatchingpython
  PYTHON_PACKAGE      "vtkhatching"
  MODULE_DESTINATION  "${VTKHATCHING_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION   "${vtkhatching_cmake_destination}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF
  COMPONENT           python
  WRAPPED_MODULES     vtkhatching_python_modules)

set(vtkhatching_python_package_dir
  "${CMAKE_BINARY_DIR}/${VTKHATCHING_PYTHON_DESTINATION}/vtkhatching")
configure_file("${CMAKE_CURRENT_LIST_DIR}/../Wrapping/Python/vtkhatching/__init__.py"
  "${vtkhatching_python_package_dir}/__init__.py" @ONLY)
install(
  FILES       "${vtkhatching_python_package_dir}/__init__.py"
  DESTINATION "${VTKHATCHING_PYTHON_DESTINATION}/vtkhatching"
  COMPONENT   python)

# The folder that holds VTK's own `vtkmodules`, for tests run with a VTK outside the
# interpreter's default path: walk up from VTK_DIR to the prefix that has VTK_PYTHONPATH.
set(VTKHATCHING_VTK_PYTHONPATH "")
if (VTK_PYTHONPATH)
  set(dir "${VTK_DIR}")
  foreach (i RANGE 5)
    get_filename_component(dir "${dir}" DIRECTORY)
    if (EXISTS "${dir}/${VTK_PYTHONPATH}/vtkmodules/__init__.py")
      set(VTKHATCHING_VTK_PYTHONPATH "${dir}/${VTK_PYTHONPATH}")
      break ()
    endif ()
  endforeach ()
endif ()
set(vtkhatching_python_wrapped TRUE)
message(STATUS "vtkHatching: Python package vtkhatching for ${Python3_EXECUTABLE} "
  "(${Python3_VERSION}), installed into <prefix>/${VTKHATCHING_PYTHON_DESTINATION}")

# Tests (label `python`): a picture against a baseline, and the package importing
# from the build tree and from an install tree.
if (NOT BUILD_TESTING)
  return ()
endif ()
set(vtkhatching_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${VTKHATCHING_PYTHON_DESTINATION}:${VTKHATCHING_VTK_PYTHONPATH}"
  # no .pyc files in the source tree
  "PYTHONDONTWRITEBYTECODE=1")
if (TARGET vtkHatchingXOpenDisplayRetry)
  # The retry library finds the real XOpenDisplay with RTLD_NEXT, which sees no libX11
  # in a Python process (VTK's modules load it later, with dlopen): alone it fails
  # every connection there. Preloading libX11 after it gives it one to call.
  list(APPEND vtkhatching_python_env
    "LD_PRELOAD=$<TARGET_FILE:vtkHatchingXOpenDisplayRetry>:libX11.so.6")
endif ()
set(vtkhatching_python_tests "${CMAKE_CURRENT_LIST_DIR}/../Testing/Python")
add_test(NAME vtkHatching-Python-Render
  COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_python_tests}/TestHatchingPython.py"
    "${CMAKE_CURRENT_LIST_DIR}/../Examples/Python"
    "${CMAKE_CURRENT_LIST_DIR}/../Testing/Data/Baseline/TestHatchingPython.png"
    "${CMAKE_BINARY_DIR}/Testing/Temporary")
add_test(NAME vtkHatching-Python-Import
  COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_python_tests}/TestPythonImport.py"
    "${CMAKE_BINARY_DIR}/${VTKHATCHING_PYTHON_DESTINATION}")
add_test(NAME vtkHatching-Python-InstalledImport
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DPREFIX=${CMAKE_BINARY_DIR}/Testing/PythonInstall"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DDESTINATION=${VTKHATCHING_PYTHON_DESTINATION}"
    "-DVTK_PYTHONPATH=${VTKHATCHING_VTK_PYTHONPATH}"
    "-DSCRIPT=${vtkhatching_python_tests}/TestPythonImport.py"
    -P "${vtkhatching_python_tests}/InstalledImport.cmake")
# vector export from Python (vtkHatchingVectorExporter)
add_test(NAME vtkHatching-Python-Vector
  COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_python_tests}/TestHatchingVectorPython.py"
    "${CMAKE_CURRENT_LIST_DIR}/../Examples/Python"
    "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(vtkHatching-Python-Render vtkHatching-Python-Import
  PROPERTIES LABELS python TIMEOUT 120 ENVIRONMENT "${vtkhatching_python_env}")
# vedo, a VTK front end, hatched through the object factory with its own defaults; the
# picture is checked by vtkhatchInk (Applications/vtkhatch). Skipped without python3-vedo,
# the bunny of glmark2-data or vtkhatchInk.
add_test(NAME vtkHatching-Python-Vedo
  COMMAND "${Python3_EXECUTABLE}" "${vtkhatching_python_tests}/TestHatchingVedo.py"
    /usr/share/glmark2/models/bunny.obj
    "$<$<TARGET_EXISTS:vtkhatchInk>:$<TARGET_FILE:vtkhatchInk>>"
    "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(vtkHatching-Python-Vedo PROPERTIES LABELS python TIMEOUT 120
  SKIP_RETURN_CODE 125 ENVIRONMENT "${vtkhatching_python_env}")
set_tests_properties(vtkHatching-Python-Vector PROPERTIES LABELS "python;vector" TIMEOUT 120
  ENVIRONMENT "${vtkhatching_python_env}" SKIP_RETURN_CODE 125)
set_tests_properties(vtkHatching-Python-InstalledImport PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "${vtkhatching_python_env}"
  # installs into its own prefix: not at the same time as the other install tests
  RESOURCE_LOCK vtkhatching-install)
