# Scientific surfaces on real data: tests that need a Debian data
# package report skipped (exit 125, with a message) when it is not installed.

get_property(vtkhatching_data_before DIRECTORY PROPERTY TESTS)
vtkhatching_add_tests(surfaces
  TestCurvatureStrokeCoordinatesBrain.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesBrainPicture.cxx,NO_VALID
  TestHatchingBrain.cxx
  )
get_property(vtkhatching_data_tests DIRECTORY PROPERTY TESTS)
list(REMOVE_ITEM vtkhatching_data_tests ${vtkhatching_data_before})
set_tests_properties(${vtkhatching_data_tests} PROPERTIES SKIP_RETURN_CODE 125)
