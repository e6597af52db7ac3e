# Scientific surfaces: curvature-aligned strokes, the stroke
# coordinates integrated from vtkPrincipalCurvatureDirections' field.

vtkhatching_add_tests(surfaces
  TestHatchingAutomaticCoordinates.cxx,NO_VALID
  TestCurvatureStrokeCoordinates.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesPicture.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesSeams.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesAllocationHooks.cxx,NO_VALID
  TestHatchingCurvatureSeams.cxx,NO_VALID
  TestHatchingCurvatureAligned.cxx
  )

# the allocation-hook test reads SuiteSparse_config, as the module does (its own library)
if (VTKHATCHING_WITH_CHOLMOD)
  target_include_directories(vtkHatchingTests-surfaces-curvature PRIVATE
    "${VTKHATCHING_CHOLMOD_INCLUDE_DIR}")
  target_link_libraries(vtkHatchingTests-surfaces-curvature PRIVATE
    "${VTKHATCHING_SUITESPARSECONFIG_LIBRARY}")
  target_compile_definitions(vtkHatchingTests-surfaces-curvature PRIVATE VTKHATCHING_HAS_CHOLMOD)
endif ()
