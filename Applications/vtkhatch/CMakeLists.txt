# vtkhatch: the command-line renderer (a data file in, a hatched PNG out) and viewer
# (a data file in a window), installed into <prefix>/bin. Its tests (label `cli`) are in
# Testing/.
set(vtkhatch_components
  FiltersCore FiltersGeometry FiltersGeneral IOGeometry IOImage IOLegacy IOPLY IOXML
  InteractionStyle RenderingAnnotation RenderingFreeType RenderingUI)
foreach (component IN LISTS vtkhatch_components)
  if (NOT TARGET VTK::${component})
    message(STATUS "vtkHatching: vtkhatch skipped, VTK::${component} is missing")
    return ()
  endif ()
endforeach ()

add_executable(vtkhatch
  vtkhatch.cxx
  vtkhatchDisplay.cxx
  vtkhatchInput.cxx
  vtkhatchInputCheck.cxx
  vtkhatchIsoValue.cxx
  vtkhatchOptions.cxx
  vtkhatchScene.cxx
  vtkhatchViewer.cxx
  vtkhatchViewerKeys.cxx
  vtkHatchingViewerInteractorStyle.cxx)
target_compile_definitions(vtkhatch PRIVATE "VTKHATCHING_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(vtkhatch PRIVATE vtkHatching::Hatching
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::CommonSystem VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersGeometry VTK::IOCore VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY
  VTK::IOXML VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingCore
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
vtk_module_autoinit(TARGETS vtkhatch MODULES vtkHatching::Hatching VTK::InteractionStyle
  VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
# the display is tried before VTK opens it (VTK aborts when it cannot)
find_package(X11 QUIET)
if (X11_FOUND)
  target_compile_definitions(vtkhatch PRIVATE VTKHATCH_HAVE_X11)
  target_include_directories(vtkhatch PRIVATE ${X11_INCLUDE_DIR})
  target_link_libraries(vtkhatch PRIVATE ${X11_LIBRARIES})
endif ()
# the installed program finds the installed library next to it (<prefix>/lib)
file(RELATIVE_PATH vtkhatch_rpath "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(vtkhatch PROPERTIES INSTALL_RPATH "$ORIGIN/${vtkhatch_rpath}")
install(TARGETS vtkhatch RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
