# vtkhatch: the command-line renderer (a data file in, a hatched PNG out), installed
# into <prefix>/bin. Its tests (label `cli`) are in Testing/.
set(vtkhatch_components
  FiltersCore FiltersGeometry FiltersGeneral IOGeometry IOImage IOLegacy IOPLY IOXML)
foreach (component IN LISTS vtkhatch_components)
  if (NOT TARGET VTK::${component})
    message(STATUS "vtkHatching: vtkhatch skipped, VTK::${component} is missing")
    return ()
  endif ()
endforeach ()

add_executable(vtkhatch vtkhatch.cxx vtkhatchInputCheck.cxx)
target_compile_definitions(vtkhatch PRIVATE "VTKHATCHING_VERSION=\"${PROJECT_VERSION}\"")
target_link_libraries(vtkhatch PRIVATE vtkHatching::Hatching
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath
  VTK::CommonSystem VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral
  VTK::FiltersGeometry VTK::IOCore VTK::IOGeometry VTK::IOImage VTK::IOLegacy VTK::IOPLY
  VTK::IOXML VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS vtkhatch MODULES vtkHatching::Hatching VTK::RenderingOpenGL2)
# the installed program finds the installed library next to it (<prefix>/lib)
file(RELATIVE_PATH vtkhatch_rpath "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(vtkhatch PROPERTIES INSTALL_RPATH "$ORIGIN/${vtkhatch_rpath}")
install(TARGETS vtkhatch RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
