# Scientific surfaces: curvature-aligned strokes, the stroke
# coordinates integrated from vtkPrincipalCurvatureDirections' field.

vtkhatching_add_tests(surfaces
  TestHatchingAutomaticCoordinates.cxx,NO_VALID
  TestCurvatureStrokeCoordinates.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesPicture.cxx,NO_VALID
  TestCurvatureStrokeCoordinatesSeams.cxx,NO_VALID
  TestHatchingCurvatureSeams.cxx,NO_VALID
  TestHatchingCurvatureAligned.cxx
  )
