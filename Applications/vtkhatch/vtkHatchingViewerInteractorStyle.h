// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkHatchingViewerInteractorStyle
 * @brief Trackball camera whose keys are the viewer's, not VTK's defaults.
 *
 * The mouse works as in vtkInteractorStyleTrackballCamera (left drag turns the camera
 * around the model, right drag and the wheel zoom, middle or shift+left drag pans).
 * Key presses go to a handler (vtkhatchViewer, through its key table); VTK's default
 * single-letter keys are not passed on, because some of them would spoil the drawing
 * or leave the viewer in a state its overlay does not show: `w`/`s` switch the actor to
 * wireframe or surface, `3` to stereo, `p` picks (here it takes a screenshot), `j`/`t`
 * change the style, `u` and `f` call observers or fly the camera, `e`/`q` quit without
 * the viewer's say.
 */
#ifndef vtkHatchingViewerInteractorStyle_h
#define vtkHatchingViewerInteractorStyle_h

#include "vtkInteractorStyleTrackballCamera.h"

#include <functional>
#include <string>

class vtkHatchingViewerInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkHatchingViewerInteractorStyle* New();
  vtkTypeMacro(vtkHatchingViewerInteractorStyle, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Called with the key symbol of each key press; returns whether it used the key.
  using KeyHandler = std::function<bool(const std::string& keySym)>;
  void SetKeyHandler(KeyHandler handler) { this->Handler = std::move(handler); }

  /// Hands the key to the handler; keys it does not use go to the superclass (a no-op).
  void OnKeyPress() override;

  /// VTK's single-letter defaults are not run (see the class description).
  void OnChar() override;

protected:
  vtkHatchingViewerInteractorStyle();
  ~vtkHatchingViewerInteractorStyle() override;

private:
  vtkHatchingViewerInteractorStyle(const vtkHatchingViewerInteractorStyle&) = delete;
  void operator=(const vtkHatchingViewerInteractorStyle&) = delete;

  KeyHandler Handler;
  int KeysHandled = 0;
};

#endif
