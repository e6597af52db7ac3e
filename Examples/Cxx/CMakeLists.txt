set(vtkhatching_example_components
  FiltersCore FiltersSources FiltersGeneral FiltersTexture IOGeometry IOImage CommonComputationalGeometry
  CommonTransforms)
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
  VTK::RenderingOpenGL2)
set(vtkhatching_gallery_autoinit vtkHatching::Hatching VTK::RenderingOpenGL2)
# the region figure's legend labels need text rendering (optional)
if (TARGET VTK::RenderingFreeType)
  target_compile_definitions(vtkHatchingGallery PRIVATE VTKHATCHING_GALLERY_LABELS)
  target_link_libraries(vtkHatchingGallery PRIVATE VTK::RenderingFreeType)
  list(APPEND vtkhatching_gallery_autoinit VTK::RenderingFreeType)
endif ()
vtk_module_autoinit(TARGETS vtkHatchingGallery MODULES ${vtkhatching_gallery_autoinit})
