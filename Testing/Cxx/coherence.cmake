# Scale coherence, antialiasing and tone reproduction.

vtkhatching_add_tests(coherence
  TestCoherenceToneCurve.cxx,NO_VALID
  TestCoherenceZoom.cxx,NO_VALID
  TestCoherenceRotation.cxx,NO_VALID
  TestCoherenceMirror.cxx,NO_VALID
  TestCoherenceAntialiasing.cxx,NO_VALID
  TestCoherenceZoomStrip.cxx,NO_VALID
  TestCoherencePerspective.cxx,NO_VALID
  TestCoherenceTonalArtMap.cxx,NO_VALID
  TestCoherenceTonalArtMapZoom.cxx,NO_VALID
  )
