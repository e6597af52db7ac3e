# Tests of the vtkHatching module, one executable per capability; each capability
# has a ctest label: `ctest -L core` runs the foundation's tests.
#
# Image tests compare against Testing/Data/Baseline/<Test>.png (plain PNG files,
# alternates <Test>_1.png ...). Tests that only measure pass NO_VALID.
#
# vtkhatching_add_tests(<label> <test spec>...) declares tests in the executable
# vtkHatchingTests-<file>, named after the .cmake file next to this one that calls it,
# and gives them the label. A capability's tests live in one or more such files.

function (vtkhatching_add_tests label)
  get_filename_component(group "${CMAKE_CURRENT_LIST_FILE}" NAME_WE)
  set(exe "vtkHatchingTests-${group}")
  get_property(before DIRECTORY PROPERTY TESTS)
  vtk_add_test_cxx(${exe} tests ${ARGN})
  # a source that serves several tests is listed once in the driver
  list(REMOVE_DUPLICATES tests)
  vtk_test_cxx_executable(${exe} tests RENDERING_FACTORY vtkHatchingTestUtilities.cxx)
  # some tests check the module's private CPU twins (vtkHatchingMath.h, over GLM)
  target_link_libraries(${exe} PRIVATE glm::glm)
  # the test that checks image tests can fail reads a baseline itself
  target_compile_definitions(${exe} PRIVATE
    "VTKHATCHING_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
  get_property(after DIRECTORY PROPERTY TESTS)
  list(REMOVE_ITEM after ${before})
  set_tests_properties(${after} PROPERTIES LABELS "${label}")
endfunction ()

set(VTKHATCHING_TEST_GROUPS "" CACHE STRING
  "Test groups to build (names of Testing/Cxx/<group>.cmake, ;-separated); empty: all")
file(GLOB vtkhatching_test_groups "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach (group IN LISTS vtkhatching_test_groups)
  get_filename_component(name "${group}" NAME_WE)
  if (NOT VTKHATCHING_TEST_GROUPS OR name IN_LIST VTKHATCHING_TEST_GROUPS)
    include("${group}")
  endif ()
endforeach ()
