// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchViewer.h
 * @brief vtkhatch's interactive viewer: the hatched scene in a window, to turn around
 * and restyle with keys (vtkhatchViewerKeys).
 *
 * The mouse turns the camera (vtkHatchingViewerInteractorStyle, a trackball camera); the
 * keys switch the style's mode, halftone screen and coordinate mode, the outlines, and
 * whether the light follows the camera, scale the strokes, fit the camera, and save a
 * screenshot: the drawing without the overlay, as a PNG. The overlay
 * (vtkCornerAnnotation on a renderer layer of its own, so that the outline pass leaves
 * it alone) shows the keys, the current settings and the time of the last frame.
 * With --play, the events recorded in a file (vtkInteractorEventRecorder) are replayed
 * and the viewer closes: that is how the tests drive it.
 */
#ifndef vtkhatchViewer_h
#define vtkhatchViewer_h

#include "vtkhatchOptions.h"
#include "vtkhatchViewerKeys.h"

#include "vtkNew.h"

#include <string>

class vtkCornerAnnotation;
class vtkHatchingViewerInteractorStyle;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkhatchScene;

class vtkhatchViewer
{
public:
  vtkhatchViewer();
  ~vtkhatchViewer();
  vtkhatchViewer(const vtkhatchViewer&) = delete;
  vtkhatchViewer& operator=(const vtkhatchViewer&) = delete;

  /// Opens the window and runs until it is closed (or the recorded events are played);
  /// returns an exit code.
  int Run(const vtkhatch::Options& o, vtkhatchScene& scene, vtkRenderWindow* window);

private:
  bool OnKey(const std::string& keySym);
  void Apply(vtkhatchViewerAction action);
  bool Screenshot();
  std::string Status() const;
  void ShowText();

  vtkhatch::Options Options;
  vtkhatchScene* Scene = nullptr;
  vtkRenderWindow* Window = nullptr;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkHatchingViewerInteractorStyle> Style;
  vtkNew<vtkRenderer> Overlay;
  vtkNew<vtkCornerAnnotation> Text;
  bool Help = true;
  int Screenshots = 0;
  double FrameStart = 0.0;
  double FrameSeconds = 0.0;
  int Frames = 0;
  double TotalSeconds = 0.0;
};

#endif
