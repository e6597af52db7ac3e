# Scientific surfaces (issue: surfaces): coordinates without texture coordinates.

set(TestHatchingTriplanarHalftone_ARGS -halftone)

vtkhatching_add_tests(surfaces
  TestHatchingTriplanar.cxx
  TestHatchingTriplanarHalftone,TestHatchingTriplanar.cxx
  )
