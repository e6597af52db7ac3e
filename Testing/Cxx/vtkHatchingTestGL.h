// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file  vtkHatchingTestGL.h
 * @brief GL error count for tests that link the GL library (VTK::opengl).
 *
 * VTK's own vtkOpenGLCheckErrors is compiled out in release builds of VTK (Debian's),
 * so tests that assert "no GL error" ask GL themselves.
 */

#ifndef vtkHatchingTestGL_h
#define vtkHatchingTestGL_h

#include "vtkOpenGLError.h" // brings in the GL loader (glew in 9.1, glad in 9.4+)
#include "vtkRenderWindow.h"

namespace vtkHatchingTest
{
/// Number of pending GL errors of the window's context (cleared by reading them).
inline int GLErrors(vtkRenderWindow* window)
{
  window->MakeCurrent();
  int n = 0;
  while (glGetError() != GL_NO_ERROR && n < 100)
  {
    ++n;
  }
  return n;
}
}

#endif
