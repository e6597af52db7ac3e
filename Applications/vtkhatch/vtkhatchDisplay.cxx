// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchDisplay.h"

#include "vtkhatchOptions.h"

#include "vtkRenderWindow.h"

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(VTKHATCH_HAVE_X11)
#include <X11/Xlib.h>
#endif

namespace vtkhatch
{
int CheckDisplay(vtkRenderWindow* window, bool interactive)
{
  const char* display = std::getenv("DISPLAY");
  const bool hasDisplay = display && *display;
  const std::string kind = window->GetClassName();
  const int code = interactive ? ExitBadInput : ExitRenderFailed;
  const char* instead = interactive
    ? "the viewer needs a display: run it on a desktop or under `xvfb-run -a`, or give an "
      "OUTPUT.png to draw into a file"
    : "run under `xvfb-run -a vtkhatch ...`";
  if (kind == "vtkXOpenGLRenderWindow")
  {
    if (!hasDisplay)
    {
      return Fail(
        code, std::string("this VTK renders through X and DISPLAY is not set: ") + instead);
    }
#if defined(VTKHATCH_HAVE_X11)
    // VTK aborts when it cannot open the display: try it first
    Display* x = XOpenDisplay(nullptr);
    if (!x)
    {
      return Fail(code, std::string("cannot open the X display '") + display + "': " + instead);
    }
    XCloseDisplay(x);
#endif
    return ExitOk;
  }
  if (interactive && (kind == "vtkEGLRenderWindow" || kind == "vtkOSOpenGLRenderWindow"))
  {
    return Fail(
      code, "this VTK draws off screen (" + kind + ") and has no window to open here: " + instead);
  }
  return ExitOk;
}
}
