# A pattern per region: a categorical cell or point array picks the
# hatch pattern per value; tone from a cell array through the same per-cell buffer.

vtkhatching_add_tests(regions
  TestHatchingRegions.cxx,NO_VALID
  TestHatchingRegionsSphere.cxx
  TestHatchingRegionLegend.cxx,NO_VALID
  TestHatchingCellTone.cxx,NO_VALID
  )
