# GLM: header-only CPU mirror of the shader maths (vtkHatchingMath.h, a public
# header), so consumers of the installed package find it too.
vtk_module_find_package(PACKAGE glm)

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

# Classes used by the mapper alone: not installed, not wrapped.
set(private_classes
  vtkHatchingShaderComposer)
set(private_sources)
set(private_headers)
foreach (class IN LISTS private_classes)
  list(APPEND private_sources "${class}.cxx")
  list(APPEND private_headers "${class}.h")
endforeach ()

vtk_module_add_module(vtkHatching::Hatching
  CLASSES ${classes}
  NOWRAP_HEADERS ${nowrap_headers}
  SOURCES ${shader_sources} ${private_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})

vtk_module_link(vtkHatching::Hatching PUBLIC glm::glm)
