# Tests of the vtkHatching module. Each capability has a ctest label (issue
# labels): `ctest -L core` runs the foundation's tests.
#
# Image tests compare against Testing/Data/Baseline/<Test>.png (plain PNG files,
# alternates <Test>_1.png ...). Tests that only measure pass NO_VALID.

# extra arguments of tests that share a source file
set(TestHatchingStrokeMapTorus_ARGS -torus)

vtk_add_test_cxx(vtkHatchingCxxTests core_tests
  TestHatchingMath.cxx,NO_VALID
  TestHatchingInkCoverage.cxx,NO_VALID
  TestHatchingLineScreen.cxx
  TestHatchingDotScreen.cxx
  TestHatchingStrokeMap.cxx
  TestHatchingStrokeMapTorus,TestHatchingStrokeMap.cxx
  TestHatchingLights.cxx
  TestHatchingSpotLight.cxx
  TestHatchingUnlit.cxx
  TestHatchingOffFails.cxx,NO_VALID
  TestHatchingMonotonic.cxx,NO_VALID
  TestHatchingUniforms.cxx,NO_VALID
  TestHatchingFactory.cxx,NO_VALID
  TestHatchingBadInput.cxx,NO_VALID
  TestStrokeMapSource.cxx,NO_VALID
  )

# a source that serves several tests is listed once in the driver
list(REMOVE_DUPLICATES core_tests)
vtk_test_cxx_executable(vtkHatchingCxxTests core_tests RENDERING_FACTORY
  vtkHatchingTestUtilities.cxx)

# every test declared so far belongs to the foundation
get_property(vtkhatching_core_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${vtkhatching_core_tests} PROPERTIES LABELS "core")

# the test that checks the image tests can fail reads a baseline itself
target_compile_definitions(vtkHatchingCxxTests PRIVATE
  "VTKHATCHING_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\"")
