# Tests of the vtkHatching module, one executable per capability; each capability
# has a ctest label (the issue's label): `ctest -L core` runs the foundation's tests.
#
# Image tests compare against Testing/Data/Baseline/<Test>.png (plain PNG files,
# alternates <Test>_1.png ...). Tests that only measure pass NO_VALID.
#
# vtkhatching_add_tests(<label> <test spec>...) declares the tests of one capability in
# the executable vtkHatching<Label>Tests and gives them the label. Each label's tests are
# listed in <label>.cmake next to this file.

function (vtkhatching_add_tests label)
  string(SUBSTRING "${label}" 0 1 first)
  string(TOUPPER "${first}" first)
  string(SUBSTRING "${label}" 1 -1 rest)
  set(exe "vtkHatching${first}${rest}Tests")
  get_property(before DIRECTORY PROPERTY TESTS)
  vtk_add_test_cxx(${exe} tests ${ARGN})
  # a source that serves several tests is listed once in the driver
  list(REMOVE_DUPLICATES tests)
  vtk_test_cxx_executable(${exe} tests RENDERING_FACTORY vtkHatchingTestUtilities.cxx)
  # the test that checks image tests can fail reads a baseline itself
  target_compile_definitions(${exe} PRIVATE
    "VTKHATCHING_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
  get_property(after DIRECTORY PROPERTY TESTS)
  list(REMOVE_ITEM after ${before})
  set_tests_properties(${after} PROPERTIES LABELS "${label}")
endfunction ()

file(GLOB vtkhatching_test_groups "${CMAKE_CURRENT_SOURCE_DIR}/*.cmake")
foreach (group IN LISTS vtkhatching_test_groups)
  include("${group}")
endforeach ()
