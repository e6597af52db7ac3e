set(vtkhatching_example_components
  FiltersCore FiltersSources FiltersGeneral FiltersTexture IOGeometry IOImage CommonComputationalGeometry
  CommonTransforms ImagingCore RenderingFreeType)
set(vtkhatching_examples_ok TRUE)
foreach (component IN LISTS vtkhatching_example_components)
  if (NOT TARGET VTK::${component})
    message(STATUS "vtkHatching: examples skipped, VTK::${component} is missing")
    set(vtkhatching_examples_ok FALSE)
  endif ()
endforeach ()
if (NOT vtkhatching_examples_ok)
  return ()
endif ()

add_executable(vtkHatchingGallery Gallery/Gallery.cxx Gallery/RegionFigures.cxx)
target_link_libraries(vtkHatchingGallery PRIVATE vtkHatching::Hatching
  VTK::CommonComputationalGeometry VTK::CommonSystem VTK::CommonTransforms VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersSources VTK::FiltersTexture VTK::IOGeometry VTK::IOImage
  VTK::ImagingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
# text rendering (the legends' labels): required by the module too
target_compile_definitions(vtkHatchingGallery PRIVATE VTKHATCHING_GALLERY_LABELS)
vtk_module_autoinit(TARGETS vtkHatchingGallery MODULES vtkHatching::Hatching VTK::RenderingFreeType
  VTK::RenderingOpenGL2)

# an A5 page at 300 dpi, saved in tiles with stroke sizes in points
add_executable(vtkHatchingPrintExport PrintExport/PrintExport.cxx)
target_link_libraries(vtkHatchingPrintExport PRIVATE vtkHatching::Hatching
  VTK::CommonComputationalGeometry VTK::CommonSystem VTK::FiltersSources VTK::IOImage
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS vtkHatchingPrintExport MODULES vtkHatching::Hatching VTK::RenderingOpenGL2)

# a figure as SVG and PDF, every stroke a path
add_executable(vtkHatchingVectorExport VectorExport/VectorExport.cxx)
target_link_libraries(vtkHatchingVectorExport PRIVATE vtkHatching::Hatching
  VTK::FiltersCore VTK::FiltersSources VTK::CommonComputationalGeometry VTK::IOGeometry
  VTK::IOImage VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS vtkHatchingVectorExport MODULES vtkHatching::Hatching VTK::RenderingOpenGL2)
