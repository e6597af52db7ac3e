# Which window VTK's OpenGL2 module renders through, read from its configuration header
# (vtkRenderingOpenGLConfigure.h), so that the tests and quickstart.sh know whether a
# display is needed:
#   X        VTK before 9.4 built with VTK_USE_X: vtkXOpenGLRenderWindow, needs DISPLAY
#   OSMesa   VTK before 9.4 built with VTK_OPENGL_HAS_OSMESA and no X: no display at all
#   EGL      VTK before 9.4 built with VTK_OPENGL_HAS_EGL and no X
#   runtime  VTK 9.4 and later choose the window when it is created (VTK_DEFAULT_OPENGL_WINDOW;
#            upstream "vtkOpenGLRenderWindow: runtime selection of the window", 9.4)
# Sets VTKHATCHING_VTK_WINDOW and writes it to <build>/vtk-window.txt.
set(VTKHATCHING_VTK_WINDOW "X")
if (VTK_VERSION VERSION_GREATER_EQUAL "9.4")
  set(VTKHATCHING_VTK_WINDOW "runtime")
else ()
  get_target_property(_vtkhatching_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
  find_file(VTKHATCHING_OPENGL_CONFIGURE_HEADER vtkRenderingOpenGLConfigure.h
    PATHS ${_vtkhatching_gl_includes} NO_DEFAULT_PATH)
  if (VTKHATCHING_OPENGL_CONFIGURE_HEADER)
    file(STRINGS "${VTKHATCHING_OPENGL_CONFIGURE_HEADER}" _vtkhatching_defines
      REGEX "^#define VTK_(USE_X|OPENGL_HAS_OSMESA|OPENGL_HAS_EGL)$")
    if ("#define VTK_USE_X" IN_LIST _vtkhatching_defines)
      set(VTKHATCHING_VTK_WINDOW "X")
    elseif ("#define VTK_OPENGL_HAS_OSMESA" IN_LIST _vtkhatching_defines)
      set(VTKHATCHING_VTK_WINDOW "OSMesa")
    elseif ("#define VTK_OPENGL_HAS_EGL" IN_LIST _vtkhatching_defines)
      set(VTKHATCHING_VTK_WINDOW "EGL")
    endif ()
  else ()
    message(WARNING "vtkHatching: vtkRenderingOpenGLConfigure.h not found; assuming VTK renders through X")
  endif ()
endif ()
message(STATUS "vtkHatching: VTK renders through ${VTKHATCHING_VTK_WINDOW}")
file(WRITE "${CMAKE_BINARY_DIR}/vtk-window.txt" "${VTKHATCHING_VTK_WINDOW}\n")
