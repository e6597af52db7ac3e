// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchDisplay.h
 * @brief Whether vtkhatch's render window can draw here, asked before the real work.
 *
 * A VTK that renders through X aborts the process when it cannot open the display, and
 * a VTK that renders off screen (EGL, OSMesa) can write pictures but open no window.
 * vtkhatch asks first and says what to do instead: a PNG without a display needs
 * `xvfb-run`, or an off-screen VTK; the viewer needs a display.
 */
#ifndef vtkhatchDisplay_h
#define vtkhatchDisplay_h

class vtkRenderWindow;

namespace vtkhatch
{
/// ExitOk when the window can draw (in a window of its own when interactive); otherwise
/// prints why and returns the exit code: 1 for the viewer, 3 for a picture.
int CheckDisplay(vtkRenderWindow* window, bool interactive);
}

#endif
