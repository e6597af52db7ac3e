# GLM: header-only CPU mirror of the shader maths (vtkHatchingMath.h, a public
# header), so consumers of the installed package find it too.
vtk_module_find_package(PACKAGE glm)
# Eigen: the sparse solvers of the curvature filters (header-only, used in .cxx files
# only, so a private, build-time dependency that the installed package does not need).
vtk_module_find_package(PRIVATE PACKAGE Eigen3)

set(classes
  vtkCurvatureStrokeCoordinates
  vtkHatchingCompositePolyDataMapper
  vtkHatchingLegendActor
  vtkHatchingObjectFactory
  vtkHatchingOutlinePass
  vtkHatchingPaperSource
  vtkHatchingPolyDataMapper
  vtkHatchingRegionBorders
  vtkHatchingRegionLegendSource
  vtkHatchingRegionTable
  vtkHatchingStyle
  vtkHatchingWindowToImageFilter
  vtkPrincipalCurvatureDirections
  vtkStrokeMapSource
  vtkTonalArtMapSource)

# Not wrapped: the GLM mirror is C++ templates, and parsing GLM would only slow the
# wrapping tools down (minutes) for nothing a wrapped language could call.
set(nowrap_headers
  vtkHatchingMath.h)

# GLSL snippets live as files and are embedded at build time.
set(shader_files
  glsl/vtkHatchingCoordinatesFS.glsl
  glsl/vtkHatchingIllustrationFS.glsl
  glsl/vtkHatchingInkFS.glsl
  glsl/vtkHatchingOctavesFS.glsl
  glsl/vtkHatchingToneCurveFS.glsl
  glsl/vtkHatchingOutlineCompositeFS.glsl
  glsl/vtkHatchingOutlineEdgeFS.glsl
  glsl/vtkHatchingRegionsFS.glsl
  glsl/vtkHatchingTonalArtMapFS.glsl
  glsl/vtkHatchingToneFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${file}"
    EXPORT_SYMBOL "VTKHATCHING_NO_EXPORT"
    EXPORT_HEADER "vtkHatchingModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(vtkHatching::Hatching
  CLASSES ${classes}
  NOWRAP_HEADERS ${nowrap_headers}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})

vtk_module_link(vtkHatching::Hatching PUBLIC glm::glm)
vtk_module_link(vtkHatching::Hatching PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
