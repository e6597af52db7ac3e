# Under Xvfb, retry refused X connections instead of aborting (see the source). VTK's
# test functions preload `_vtk_testing_ld_preload` into every test they declare. Only for
# a VTK that renders through X: with OSMesa or EGL nothing opens a display.
if (VTKHATCHING_VTK_WINDOW STREQUAL "X" OR VTKHATCHING_VTK_WINDOW STREQUAL "runtime")
  find_package(X11 QUIET)
endif ()
if (X11_FOUND AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_library(vtkHatchingXOpenDisplayRetry MODULE XDisplayRetry/vtkHatchingXOpenDisplayRetry.c)
  target_include_directories(vtkHatchingXOpenDisplayRetry PRIVATE ${X11_INCLUDE_DIR})
  target_link_libraries(vtkHatchingXOpenDisplayRetry PRIVATE ${CMAKE_DL_LIBS})
  if (CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
    # never instrumented (Scripts/sanitize.sh): it is preloaded into every process of a
    # test, compilers and xauth included, which would abort on a sanitizer runtime
    target_compile_options(vtkHatchingXOpenDisplayRetry PRIVATE -fno-sanitize=all)
    target_link_options(vtkHatchingXOpenDisplayRetry PRIVATE -fno-sanitize=all)
  endif ()
  set_target_properties(vtkHatchingXOpenDisplayRetry PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/lib")
  set(_vtk_testing_ld_preload
    "${CMAKE_BINARY_DIR}/Testing/lib/libvtkHatchingXOpenDisplayRetry.so")
endif ()
# more libraries to preload into every test (Scripts/sanitize.sh: Mesa's driver, so that
# AddressSanitizer's module map has it from the start)
set(VTKHATCHING_TEST_PRELOAD "" CACHE STRING
  "Libraries preloaded into every test (:-separated), after the X-connection retry library")
if (VTKHATCHING_TEST_PRELOAD)
  if (_vtk_testing_ld_preload)
    string(APPEND _vtk_testing_ld_preload ":${VTKHATCHING_TEST_PRELOAD}")
  else ()
    set(_vtk_testing_ld_preload "${VTKHATCHING_TEST_PRELOAD}")
  endif ()
endif ()

add_subdirectory(Cxx)

# A separate project builds against the install tree (find_package(vtkHatching)).
add_test(NAME vtkHatching-ConsumerBuild
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/ConsumerBuild"
    "-DVTK_DIR=${VTK_DIR}"
    # the picture must be a drawing in strokes (Applications/vtkhatch/Testing), when built
    "-DINK=$<$<TARGET_EXISTS:vtkhatchInk>:$<TARGET_FILE:vtkhatchInk>>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ConsumerBuild.cmake")
set_tests_properties(vtkHatching-ConsumerBuild PROPERTIES LABELS "core" TIMEOUT 600)
if (_vtk_testing_ld_preload)
  set_property(TEST vtkHatching-ConsumerBuild APPEND PROPERTY
    ENVIRONMENT "LD_PRELOAD=${_vtk_testing_ld_preload}")
endif ()
