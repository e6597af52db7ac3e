# A complete illustration: VTK features that keep working with the hatching
# mapper, outlines, shadows, print export. Tests measure (ink, widths, picks); image
# tests compare with Testing/Data/Baseline.

vtkhatching_add_tests(illustration
  TestIllustrationScalarColors.cxx,NO_VALID
  TestIllustrationPicking.cxx,NO_VALID
  TestIllustrationClipping.cxx,NO_VALID
  TestIllustrationTranslucent.cxx,NO_VALID
  TestIllustrationSSAO.cxx,NO_VALID
  TestIllustrationViewports.cxx,NO_VALID
  TestIllustrationEdgesLines.cxx,NO_VALID
  TestIllustrationComposite.cxx,NO_VALID
  # outlines (vtkHatchingOutlinePass)
  TestIllustrationOutlineWidth.cxx,NO_VALID
  TestIllustrationOutline.cxx
  # shadows (vtkShadowMapPass)
  TestIllustrationShadows.cxx
  # print export (vtkHatchingWindowToImageFilter)
  TestIllustrationPrintExport.cxx,NO_VALID
  TestIllustrationPrintExportComposite.cxx,NO_VALID
  # the seed's extensions: normal maps
  TestIllustrationNormalMap.cxx
  # coloured ink
  TestIllustrationColorInk.cxx
  )
# TestIllustrationSSAO reads GL errors itself (vtkHatchingTestGL.h) (VTK::opengl before 9.4;
# 9.4 loads OpenGL at run time through glad and no longer provides VTK::opengl (upstream
# "support runtime OpenGL window selection"): glGetError then comes from VTK::glad, which
# VTK::RenderingOpenGL2 links for its users)
if (TARGET VTK::opengl)
  target_link_libraries(vtkHatchingTests-illustration PRIVATE VTK::opengl)
endif ()
