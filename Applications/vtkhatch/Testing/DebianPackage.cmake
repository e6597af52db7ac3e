# Builds the Debian package with CPack, checks its control data and contents with
# dpkg-deb, unpacks it (no dpkg -i: this runs on shared machines) and runs the
# unpacked vtkhatch and Python package, with the build tree out of the way.
#
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DDPKG_DEB=... -DINPUTS=... -DINK=...
#         [-DPYTHON=... -DPYTHON_DESTINATION=... -DVTK_PYTHONPATH=...] -P DebianPackage.cmake
if (NOT DPKG_DEB OR NOT EXISTS "${DPKG_DEB}")
  message("DebianPackage: SKIP, no dpkg-deb on this machine")
  return ()
endif ()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "DebianPackage: `${ARGN}` failed (${rc}):\n${out}\n${err}")
  endif ()
  set(out "${out}" PARENT_SCOPE)
endfunction ()

run("${CMAKE_COMMAND}" -E chdir "${WORK_DIR}"
  cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK_DIR}")
file(GLOB debs "${WORK_DIR}/vtkhatching_*.deb")
list(LENGTH debs count)
if (NOT count EQUAL 1)
  message(FATAL_ERROR "DebianPackage: expected one vtkhatching_*.deb in ${WORK_DIR}, found ${count}")
endif ()
message("DebianPackage: ${debs}")

# control data: name, dependencies found by dpkg-shlibdeps
run("${DPKG_DEB}" -I "${debs}")
set(info "${out}")
message("${info}")
foreach (expected "Package: vtkhatching" "Depends:[^\n]*libvtk9\\.1" "Architecture: ")
  if (NOT info MATCHES "${expected}")
    message(FATAL_ERROR "DebianPackage: the control data lacks `${expected}`")
  endif ()
endforeach ()
if (PYTHON AND NOT info MATCHES "Depends:[^\n]*python3-vtk9")
  message(FATAL_ERROR "DebianPackage: the package does not depend on python3-vtk9")
endif ()

# every dependency is a package this machine has (Debian 12 with libvtk9-dev): the
# .deb installs beside it without pulling anything else in
string(REGEX MATCH "Depends: [^\n]*" depends "${info}")
string(REGEX REPLACE "^Depends: " "" depends "${depends}")
string(REGEX REPLACE " *\\([^)]*\\)" "" depends "${depends}")
string(REPLACE ", " ";" depends "${depends}")
find_program(DPKG_QUERY dpkg-query)
foreach (package IN LISTS depends)
  execute_process(COMMAND "${DPKG_QUERY}" -W -f=\${Status} "${package}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE status ERROR_QUIET)
  if (NOT status MATCHES " ok installed$")  # "install" or "hold"
    message(FATAL_ERROR "DebianPackage: dependency ${package} is not installed here (${status})")
  endif ()
endforeach ()
message("DebianPackage: dependencies all installed here: ${depends}")
if (info MATCHES "Conflicts:|Breaks:")
  message(FATAL_ERROR "DebianPackage: the package conflicts with something")
endif ()

# contents: library, headers, CMake configuration, vtkhatch, Python package
run("${DPKG_DEB}" -c "${debs}")
set(contents "${out}")
set(expected_files
  "./usr/bin/vtkhatch"
  "./usr/lib[^ \n]*/libvtkHatching\\.so"
  "./usr/include/vtkHatching/vtkHatchingPolyDataMapper\\.h"
  "./usr/include/vtkHatching/vtkHatchingStyle\\.h"
  "./usr/lib[^ \n]*/cmake/vtkHatching/vtkHatchingConfig\\.cmake"
  "./usr/lib[^ \n]*/cmake/vtkHatching/vtkHatching-targets\\.cmake")
if (PYTHON)
  list(APPEND expected_files
    "./usr/${PYTHON_DESTINATION}/vtkhatching/__init__\\.py"
    "./usr/${PYTHON_DESTINATION}/vtkhatching/vtkHatching[^ \n]*\\.so")
endif ()
foreach (f IN LISTS expected_files)
  if (NOT contents MATCHES "${f}")
    message(FATAL_ERROR "DebianPackage: the package lacks ${f}\n${contents}")
  endif ()
endforeach ()
foreach (f "Testing" "vtkHatchingTests" "XOpenDisplayRetry" "/build/")
  if (contents MATCHES "${f}")
    message(FATAL_ERROR "DebianPackage: the package holds test files (${f})")
  endif ()
endforeach ()

# unpack and run: vtkhatch finds the unpacked library through its RPATH
set(root "${WORK_DIR}/root")
run("${DPKG_DEB}" -x "${debs}" "${root}")
run("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "${root}/usr/bin/vtkhatch" --version)
if (NOT out MATCHES "^vtkhatch [0-9]")
  message(FATAL_ERROR "DebianPackage: vtkhatch --version printed `${out}`")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "${root}/usr/bin/vtkhatch" --size 200x200 "${INPUTS}/sphere.ply" "${WORK_DIR}/sphere.png"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "DebianPackage: the unpacked vtkhatch failed (${rc})")
endif ()
run("${INK}" "${WORK_DIR}/sphere.png" 200 200 0.02 0.6)
message("${out}")
# the unpacked program must have used the unpacked library, not the build tree's
run(ldd "${root}/usr/bin/vtkhatch")
if (NOT out MATCHES "libvtkHatching\\.so[^\n]*${root}")
  message(FATAL_ERROR "DebianPackage: vtkhatch does not resolve the unpacked library:\n${out}")
endif ()

if (PYTHON)
  set(path "${root}/usr/${PYTHON_DESTINATION}")
  if (VTK_PYTHONPATH)
    string(APPEND path ":${VTK_PYTHONPATH}")
  endif ()
  run("${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH "PYTHONPATH=${path}"
    PYTHONDONTWRITEBYTECODE=1 "${PYTHON}" -c
    # (no semicolons: CMake would split the argument there)
    "import vtkhatching\nm = vtkhatching.vtkHatchingPolyDataMapper()\nprint(vtkhatching.__file__, m.GetClassName())")
  message("${out}")
  if (NOT out MATCHES "${root}.*vtkHatchingPolyDataMapper")
    message(FATAL_ERROR "DebianPackage: the unpacked Python package did not load")
  endif ()
endif ()
message("DebianPackage: ok")
