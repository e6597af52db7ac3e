# Which window VTK's OpenGL2 module renders through, read from its configuration header
# (vtkRenderingOpenGLConfigure.h), so that the tests and quickstart.sh know whether a
# display is needed:
#   X        VTK before 9.4 built with VTK_USE_X: vtkXOpenGLRenderWindow, needs DISPLAY
#   OSMesa   built with VTK_OPENGL_HAS_OSMESA (or 9.4+ without X and EGL): no display at all
#   EGL      built with VTK_OPENGL_HAS_EGL and no X: no display at all
#   runtime  VTK 9.4 and later built with X choose the window when it is created
#            (VTK_DEFAULT_OPENGL_WINDOW; upstream "vtkOpenGLRenderWindow: runtime selection
#            of the window", 9.4): X, or EGL / OSMesa when asked
# Sets VTKHATCHING_VTK_WINDOW and writes it to <build>/vtk-window.txt.
set(VTKHATCHING_VTK_WINDOW "X")
get_target_property(_vtkhatching_gl_includes VTK::RenderingOpenGL2 INTERFACE_INCLUDE_DIRECTORIES)
# 9.7's imported module targets carry no include folder of their own: look in the
# install's include folder too
find_file(VTKHATCHING_OPENGL_CONFIGURE_HEADER vtkRenderingOpenGLConfigure.h
  PATHS ${_vtkhatching_gl_includes}
    "${VTK_PREFIX_PATH}/include/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}"
  NO_DEFAULT_PATH)
set(_vtkhatching_defines)
if (VTKHATCHING_OPENGL_CONFIGURE_HEADER)
  file(STRINGS "${VTKHATCHING_OPENGL_CONFIGURE_HEADER}" _vtkhatching_defines
    REGEX "^#define VTK_(USE_X|OPENGL_HAS_OSMESA|OPENGL_HAS_EGL)$")
else ()
  message(WARNING "vtkHatching: vtkRenderingOpenGLConfigure.h not found; assuming VTK renders through X")
  set(_vtkhatching_defines "#define VTK_USE_X")
endif ()
if ("#define VTK_USE_X" IN_LIST _vtkhatching_defines)
  if (VTK_VERSION VERSION_GREATER_EQUAL "9.4")
    set(VTKHATCHING_VTK_WINDOW "runtime")
  endif ()
elseif ("#define VTK_OPENGL_HAS_EGL" IN_LIST _vtkhatching_defines)
  # 9.4+ without X tries EGL first, then OSMesa (vtkOpenGLRenderWindow::New): no display
  set(VTKHATCHING_VTK_WINDOW "EGL")
elseif ("#define VTK_OPENGL_HAS_OSMESA" IN_LIST _vtkhatching_defines
    OR VTK_VERSION VERSION_GREATER_EQUAL "9.4")
  # 9.4+ always builds its OSMesa window (loaded at run time through glad)
  set(VTKHATCHING_VTK_WINDOW "OSMesa")
endif ()
message(STATUS "vtkHatching: VTK renders through ${VTKHATCHING_VTK_WINDOW}")
file(WRITE "${CMAKE_BINARY_DIR}/vtk-window.txt" "${VTKHATCHING_VTK_WINDOW}\n")
