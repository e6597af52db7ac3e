# GLM: the header-only CPU mirror of the shader maths (vtkHatchingMath.h) and the
# pattern synthesis use it; the header is private, so GLM is a private dependency (the
# project's CMakeLists finds it): a consumer of the installed package needs no GLM.
# Eigen: the sparse solvers of the curvature filters (header-only, used in .cxx files
# only, so a private, build-time dependency that the installed package does not need).
vtk_module_find_package(PRIVATE PACKAGE Eigen3)
# CHOLMOD (SuiteSparse): the supernodal factorisation the curvature filters use when it
# is there (vtkHatchingSparseCholesky.h); SuiteSparse ships no CMake package on Debian 12,
# so the header and library are found directly. A private, shared-library dependency.
option(VTKHATCHING_USE_CHOLMOD "Factor the curvature filters' systems with CHOLMOD when found" ON)
# VTKHATCHING_WITH_CHOLMOD: the outcome, for the module and its tests
set(VTKHATCHING_WITH_CHOLMOD OFF CACHE INTERNAL "")
if (VTKHATCHING_USE_CHOLMOD)
  find_path(VTKHATCHING_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(VTKHATCHING_CHOLMOD_LIBRARY cholmod)
  # (SuiteSparse_config, whose allocation hooks the filters set: its own library)
  find_library(VTKHATCHING_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
  if (VTKHATCHING_CHOLMOD_INCLUDE_DIR AND VTKHATCHING_CHOLMOD_LIBRARY AND
      VTKHATCHING_SUITESPARSECONFIG_LIBRARY)
    set(VTKHATCHING_WITH_CHOLMOD ON CACHE INTERNAL "")
    message(STATUS "vtkHatching: curvature filters factor with CHOLMOD (${VTKHATCHING_CHOLMOD_LIBRARY})")
  else ()
    message(STATUS "vtkHatching: CHOLMOD not found (libsuitesparse-dev); the curvature filters use Eigen's SimplicialLDLT")
  endif ()
endif ()
# cairo: the SVG and PDF surfaces of vtkHatchingVectorExporter (found with pkg-config;
# used in its .cxx only, so a private dependency: consumers of the package need none of
# its headers)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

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
  vtkHatchingVectorExporter
  vtkHatchingWindowToImageFilter
  vtkPrincipalCurvatureDirections
  vtkStrokeMapSource
  vtkTonalArtMapSource)

# GLSL snippets live as files and are embedded at build time.
set(shader_files
  glsl/vtkHatchingCoordinatesFS.glsl
  glsl/vtkHatchingCrossHatchFS.glsl
  glsl/vtkHatchingCrossWidthsVS.glsl
  glsl/vtkHatchingIllustrationFS.glsl
  glsl/vtkHatchingInkFS.glsl
  glsl/vtkHatchingOctaveLevelVS.glsl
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
  vtkHatchingAutomaticCoordinates
  vtkHatchingCellAttributes
  vtkHatchingIllustrationTextures
  vtkHatchingPatternPlacement
  vtkHatchingPointAttributes
  vtkHatchingProjectedCoordinates
  vtkHatchingShaderComposer
  vtkHatchingTextureCache
  vtkHatchingUniforms)
set(private_sources)
# the GLSL twins and pattern maths (C++ templates over GLM): the module's own
set(private_headers
  vtkHatchingMath.h
  vtkHatchingSparseCholesky.h)
foreach (class IN LISTS private_classes)
  list(APPEND private_sources "${class}.cxx")
  list(APPEND private_headers "${class}.h")
endforeach ()

vtk_module_add_module(vtkHatching::Hatching
  CLASSES ${classes}
  SOURCES ${shader_sources} ${private_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})

vtk_module_link(vtkHatching::Hatching PRIVATE glm::glm $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:PkgConfig::CAIRO>)
if (VTKHATCHING_WITH_CHOLMOD)
  vtk_module_include(vtkHatching::Hatching PRIVATE "${VTKHATCHING_CHOLMOD_INCLUDE_DIR}")
  vtk_module_link(vtkHatching::Hatching PRIVATE "${VTKHATCHING_CHOLMOD_LIBRARY}"
    "${VTKHATCHING_SUITESPARSECONFIG_LIBRARY}")
  vtk_module_definitions(vtkHatching::Hatching PRIVATE VTKHATCHING_HAS_CHOLMOD)
  # CHOLMOD's supernodal factorisation opens OpenMP regions of a fixed thread count; the
  # filters run them on the calling thread (vtkHatchingSparse::CallingThreadOnly), which
  # needs the OpenMP runtime CHOLMOD uses, and look OpenBLAS's thread count up at run time
  vtk_module_link(vtkHatching::Hatching PRIVATE ${CMAKE_DL_LIBS})
  find_package(OpenMP COMPONENTS CXX)
  if (OpenMP_CXX_FOUND)
    vtk_module_link(vtkHatching::Hatching PRIVATE $<BUILD_INTERFACE:OpenMP::OpenMP_CXX>)
    vtk_module_definitions(vtkHatching::Hatching PRIVATE VTKHATCHING_HAS_OPENMP)
  endif ()
endif ()
