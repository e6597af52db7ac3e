# Scientific surfaces: the hatched legend that decodes tone from data.

vtkhatching_add_tests(surfaces
  TestHatchingLegend.cxx
  )
