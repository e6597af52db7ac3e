/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * Test-harness helper, preloaded (LD_PRELOAD) into rendering tests that run under Xvfb.
 *
 * On some hosts (seen on this project's CI machines) Xvfb refuses or resets a few of
 * many quick successive connections: XOpenDisplay() then returns NULL and VTK's X
 * render window aborts the test ("bad X server connection"). A plain C loop of
 * XOpenDisplay/XCloseDisplay fails after a few hundred connections there, with or
 * without VTK. This wrapper retries XOpenDisplay for up to two seconds before giving
 * up, so a transient refusal does not turn into a failed test. It changes nothing else
 * and is never part of the vtkHatching library.
 */
#define _GNU_SOURCE
#include <X11/Xlib.h>
#include <dlfcn.h>
#include <time.h>

Display* XOpenDisplay(const char* name)
{
  static Display* (*real)(const char*) = 0;
  int attempt;
  if (!real)
  {
    real = (Display * (*)(const char*)) dlsym(RTLD_NEXT, "XOpenDisplay");
    if (!real)
    {
      return 0;
    }
  }
  for (attempt = 0; attempt < 100; ++attempt)
  {
    Display* display = real(name);
    if (display)
    {
      return display;
    }
    {
      struct timespec pause = { 0, 20 * 1000 * 1000 };
      nanosleep(&pause, 0);
    }
  }
  return 0;
}
