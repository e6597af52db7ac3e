# Scientific surfaces: the mapper's coordinates without texture
# coordinates and tone from data.

set(TestHatchingTriplanarHalftone_ARGS -halftone)

vtkhatching_add_tests(surfaces
  TestHatchingTriplanar.cxx
  TestHatchingTriplanarHalftone,TestHatchingTriplanar.cxx
  TestHatchingToneFromData.cxx,NO_VALID
  )
