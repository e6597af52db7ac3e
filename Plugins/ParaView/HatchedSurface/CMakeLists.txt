# The plugin: the vtkHatching module (../../../Module, built here against
# ParaView's VTK) and the representation module that uses it.
paraview_add_plugin(HatchedSurface
  VERSION       "${PROJECT_VERSION}"
  # the help pages need Qt's help tools; the panel shows each property's documentation
  XML_DOCUMENTATION OFF
  MODULES       vtkHatching::Hatching vtkHatching::ParaViewRepresentation
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../../../Module/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module")
