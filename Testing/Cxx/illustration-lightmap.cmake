# A complete illustration: the seed's lightmap (detail independent of tone)
# and a paper texture. Measured properties, and regression images.

vtkhatching_add_tests(illustration
  TestIllustrationLightmapDetail.cxx,NO_VALID
  TestIllustrationLightmap.cxx
  TestIllustrationPaper.cxx
  )
