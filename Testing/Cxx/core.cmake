# The foundation: the mapper, its styles and stroke maps.

# extra arguments of tests that share a source file
set(TestHatchingStrokeMapTorus_ARGS -torus)

vtkhatching_add_tests(core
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
  TestHatchingShaderPaths.cxx,NO_VALID
  TestHatchingCombinations.cxx,NO_VALID
  TestHatchingLightTone.cxx,NO_VALID
  TestHatchingTextureSharing.cxx,NO_VALID
  TestHatchingAutomaticCoordinatesRule.cxx,NO_VALID
  TestHatchingProjectedCoordinates.cxx,NO_VALID
  TestStrokeMapSource.cxx,NO_VALID
  )
