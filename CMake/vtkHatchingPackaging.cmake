# A Debian package of the install tree: `cpack -G DEB` in the build folder writes
# vtkhatching_<version>_<arch>.deb with the library, headers, CMake package
# configuration, the Python package and vtkhatch, installed under /usr (the Python
# package in /usr/lib/python3/dist-packages, where Debian's python3 finds it).
# Its dependencies come from dpkg-shlibdeps (libvtk9.1 and the rest, with versions);
# python3-vtk9 is added for the Python package, and the headers need VTK's own
# headers to compile against, so those are recommended.
set(CPACK_PACKAGE_NAME "vtkhatching")
set(CPACK_PACKAGE_VENDOR "vtkHatching developers")
set(CPACK_PACKAGE_CONTACT "vtkHatching developers <dev@vtkhatching.invalid>")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Pen-and-ink hatching for VTK: mapper, Python package and the vtkhatch renderer")
set(CPACK_PACKAGE_DESCRIPTION
  "vtkHatchingPolyDataMapper draws lit VTK surfaces as pen-and-ink illustrations in real time (stroke-based halftoning). The package holds the C++ module, its Python package vtkhatching and the command-line renderer vtkhatch.")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR "DEB" CACHE STRING "CPack generators")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_SOURCE_IGNORE_FILES "/build.*/;/\\\\.git/")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# our own library, which vtkhatch and the Python module link, is in the package itself
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "usr/${CMAKE_INSTALL_LIBDIR}")
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
if (vtkhatching_python_wrapped)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-vtk9 (>= ${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION})")
endif ()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libvtk9-dev")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/vtkhatching/vtkhatching")
include(CPack)

# Check (label `cli`): build the .deb, inspect it, unpack it and run vtkhatch and the
# Python package from the unpacked tree. The package depends on Debian's VTK packages,
# so the check applies only to a build against Debian's VTK (a VTK_DIR that a Debian
# package installed); against another VTK it is not declared, and configure says so.
find_program(VTKHATCHING_DPKG_DEB dpkg-deb)
find_program(VTKHATCHING_DPKG_QUERY dpkg-query)
mark_as_advanced(VTKHATCHING_DPKG_DEB VTKHATCHING_DPKG_QUERY)
set(vtkhatching_vtk_is_debian OFF)
if (VTKHATCHING_DPKG_QUERY)
  execute_process(COMMAND "${VTKHATCHING_DPKG_QUERY}" -S "${VTK_DIR}/vtk-config.cmake"
    RESULT_VARIABLE _vtkhatching_rc OUTPUT_QUIET ERROR_QUIET)
  if (_vtkhatching_rc EQUAL 0)
    set(vtkhatching_vtk_is_debian ON)
  endif ()
endif ()
if (BUILD_TESTING AND TARGET vtkhatch AND NOT vtkhatching_vtk_is_debian)
  message(STATUS "vtkHatching: the Debian package check does not apply: VTK (${VTK_DIR}) is not Debian's")
endif ()
if (BUILD_TESTING AND TARGET vtkhatch AND vtkhatching_vtk_is_debian)
  add_test(NAME vtkhatching-DebianPackage
    COMMAND "${CMAKE_COMMAND}"
      "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
      "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/DebianPackage"
      "-DDPKG_DEB=${VTKHATCHING_DPKG_DEB}"
      "-DPYTHON=$<$<BOOL:${vtkhatching_python_wrapped}>:${Python3_EXECUTABLE}>"
      "-DPYTHON_DESTINATION=${VTKHATCHING_PYTHON_DESTINATION}"
      "-DVTK_PYTHONPATH=${VTKHATCHING_VTK_PYTHONPATH}"
      "-DINPUTS=${CMAKE_BINARY_DIR}/Testing/Temporary/vtkhatch"
      "-DINK=$<TARGET_FILE:vtkhatchInk>"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Applications/vtkhatch/Testing/DebianPackage.cmake")
  set_tests_properties(vtkhatching-DebianPackage PROPERTIES LABELS cli TIMEOUT 600
    FIXTURES_REQUIRED vtkhatch-inputs RESOURCE_LOCK vtkhatching-install
    SKIP_REGULAR_EXPRESSION "DebianPackage: SKIP")
  if (TARGET vtkHatchingXOpenDisplayRetry)
    set_property(TEST vtkhatching-DebianPackage APPEND PROPERTY ENVIRONMENT
      "LD_PRELOAD=$<TARGET_FILE:vtkHatchingXOpenDisplayRetry>:libX11.so.6")
  endif ()
endif ()
