# Included before find_package(VTK): asks VTK for its Python components when the
# Python package is wanted, and points FindPython3 at the interpreter VTK was built
# for. The wrapping must compile against that Python, and another `python3` earlier
# on PATH (pyenv, a virtualenv) has no `vtkmodules` of this VTK.
option(VTKHATCHING_WRAP_PYTHON
  "Build the Python package vtkhatching (when VTK has Python wrapping)" ON)
if (NOT VTKHATCHING_WRAP_PYTHON)
  return ()
endif ()
list(APPEND vtkhatching_vtk_optional_components Python WrappingPythonCore)
# Debian's VTK (found under /usr) is built for Debian's /usr/bin/python3; for any other
# VTK, pass -DPython3_EXECUTABLE=<its python> when the first python3 on PATH is not it.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS "/usr/bin/python3" AND
    (NOT DEFINED VTK_DIR OR VTK_DIR MATCHES "^/usr/"))
  set(Python3_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "The Python interpreter VTK's Python modules are built for")
endif ()
