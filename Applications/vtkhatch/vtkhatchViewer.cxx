// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchViewer.h"

#include "vtkHatchingViewerInteractorStyle.h"
#include "vtkhatchErrors.h"
#include "vtkhatchScene.h"

#include "vtkHatchingStyle.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkCornerAnnotation.h"
#include "vtkImageData.h"
#include "vtkInteractorEventRecorder.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <sys/stat.h>

using namespace vtkhatch;

namespace
{
// + and - scale the strokes by this factor
constexpr double StrokeStep = 1.25;

bool Exists(const std::string& file)
{
  struct stat info;
  return stat(file.c_str(), &info) == 0;
}

// OUTPUT without .png, or INPUT's name without folder and extension
std::string ScreenshotBase(const Options& o)
{
  if (!o.Output.empty())
  {
    return o.Output.substr(0, o.Output.size() - 4);
  }
  std::string name = o.Input.substr(o.Input.find_last_of('/') + 1);
  for (const char* tail : { ".gz", ".nii", ".vtp", ".vtk", ".vtu", ".vti", ".ply", ".stl", ".obj" })
  {
    if (EndsWith(Lower(name), tail))
    {
      name.resize(name.size() - std::string(tail).size());
    }
  }
  return name.empty() ? std::string("vtkhatch") : name;
}

const char* ModeName(int mode)
{
  return mode == vtkHatchingStyle::Halftone ? "halftone" : "stroke map";
}

const char* ScreenName(int screen)
{
  return screen == vtkHatchingStyle::DotScreen     ? "dot"
    : screen == vtkHatchingStyle::CrossHatchScreen ? "cross"
                                                   : "line";
}
}

vtkhatchViewer::vtkhatchViewer() = default;
vtkhatchViewer::~vtkhatchViewer() = default;

std::string vtkhatchViewer::Status() const
{
  vtkHatchingStyle* style = this->Scene->GetStyle();
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << ModeName(style->GetMode());
  if (style->GetMode() == vtkHatchingStyle::Halftone)
  {
    s << " (" << ScreenName(style->GetScreen()) << " screen)";
  }
  s << " on " << this->Scene->CoordinatesName() << "\nstroke scale " << style->GetStrokeScale()
    << ", outlines " << (this->Scene->GetOutline() ? "on" : "off") << ", light "
    << (this->Scene->GetLightFollowsCamera() ? "follows the camera" : "fixed");
  s.precision(1);
  if (this->FrameSeconds > 0.0)
  {
    s << "\n"
      << 1000.0 * this->FrameSeconds << " ms a frame (" << 1.0 / this->FrameSeconds << " fps)";
  }
  s << (this->Help ? "" : "   h: keys");
  return s.str();
}

void vtkhatchViewer::ShowText()
{
  this->Text->SetText(vtkCornerAnnotation::LowerLeft, this->Status().c_str());
  this->Text->SetText(
    vtkCornerAnnotation::UpperLeft, this->Help ? vtkhatchViewerKeysHelp("").c_str() : "");
}

bool vtkhatchViewer::OnKey(const std::string& keySym)
{
  vtkhatchViewerAction action;
  if (!vtkhatchFindViewerAction(keySym, action))
  {
    return false;
  }
  this->Apply(action);
  return true;
}

void vtkhatchViewer::Apply(vtkhatchViewerAction action)
{
  vtkHatchingStyle* style = this->Scene->GetStyle();
  std::ostringstream said;
  switch (action)
  {
    case vtkhatchViewerAction::Mode:
      style->SetMode(style->GetMode() == vtkHatchingStyle::StrokeMap ? vtkHatchingStyle::Halftone
                                                                     : vtkHatchingStyle::StrokeMap);
      said << "style " << ModeName(style->GetMode());
      break;
    case vtkhatchViewerAction::Screen:
      style->SetScreen((style->GetScreen() + 1) % 3);
      style->SetMode(vtkHatchingStyle::Halftone);
      said << "halftone, " << ScreenName(style->GetScreen()) << " screen";
      break;
    case vtkhatchViewerAction::Coordinates:
    {
      // the mesh's coordinates (for a mesh without texture coordinates: the automatic
      // choice, along the curvature or object space), screen, object
      int next = (style->GetCoordinateMode() + 1) % 3;
      style->SetCoordinateMode(next);
      this->Window->Render();
      said << "strokes on " << this->Scene->CoordinatesName();
      Progress(said.str());
      this->Scene->ReportCoordinates();
      return;
    }
    case vtkhatchViewerAction::Outline:
      this->Scene->SetOutline(!this->Scene->GetOutline());
      said << "outlines " << (this->Scene->GetOutline() ? "on" : "off");
      break;
    case vtkhatchViewerAction::Light:
      this->Scene->SetLightFollowsCamera(!this->Scene->GetLightFollowsCamera());
      said << "light " << (this->Scene->GetLightFollowsCamera() ? "follows the camera" : "fixed");
      break;
    case vtkhatchViewerAction::Coarser:
    case vtkhatchViewerAction::Finer:
      style->SetStrokeScale(style->GetStrokeScale() *
        (action == vtkhatchViewerAction::Coarser ? StrokeStep : 1.0 / StrokeStep));
      said << "stroke scale " << style->GetStrokeScale();
      break;
    case vtkhatchViewerAction::Fit:
      this->Scene->FitCamera();
      said << "camera fitted";
      break;
    case vtkhatchViewerAction::Help:
      this->Help = !this->Help;
      said << "help " << (this->Help ? "shown" : "hidden");
      break;
    case vtkhatchViewerAction::Screenshot:
      this->Screenshot();
      return;
    case vtkhatchViewerAction::Quit:
      Progress("quit");
      this->Interactor->ExitCallback();
      return;
  }
  Progress(said.str());
  this->Window->Render();
  this->Scene->ReportCoordinates();
}

bool vtkhatchViewer::Screenshot()
{
  const std::string base = ScreenshotBase(this->Options);
  std::string file;
  do
  {
    file = base + "-" + std::to_string(++this->Screenshots) + ".png";
  } while (Exists(file));
  // the drawing alone: the overlay is hidden for this frame
  this->Text->VisibilityOff();
  this->Window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(this->Window);
  grab->ReadFrontBufferOff();
  grab->Update();
  this->Text->VisibilityOn();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(file.c_str());
  ErrorCollector errors;
  errors.Watch(writer);
  writer->Write();
  const bool ok = errors.Errors.empty() && writer->GetErrorCode() == 0;
  if (ok)
  {
    Progress("screenshot " + file);
  }
  else
  {
    Fail(ExitRenderFailed, "cannot write the screenshot " + file + ": " + Describe(errors.Errors));
  }
  this->Window->Render();
  return ok;
}

int vtkhatchViewer::Run(const vtkhatch::Options& o, vtkhatchScene& scene, vtkRenderWindow* window)
{
  this->Options = o;
  this->Scene = &scene;
  this->Window = window;
  if (!o.PlayEvents.empty() && !Exists(o.PlayEvents))
  {
    return Fail(ExitBadInput, "no such file of recorded events: " + o.PlayEvents);
  }

  // the overlay: a layer of its own above the drawing, in the ink colour
  window->SetNumberOfLayers(2);
  this->Overlay->SetLayer(1);
  this->Overlay->InteractiveOff();
  this->Overlay->AddViewProp(this->Text);
  window->AddRenderer(this->Overlay);
  this->Text->SetMaximumFontSize(13);
  this->Text->SetLinearFontScaleFactor(2.0);
  this->Text->SetNonlinearFontScaleFactor(1.0);
  this->Text->GetTextProperty()->SetColor(o.Ink[0], o.Ink[1], o.Ink[2]);
  this->Text->GetTextProperty()->SetFontFamilyToCourier();
  // on a paper-coloured ground, readable over the strokes
  this->Text->GetTextProperty()->SetBackgroundColor(o.Paper[0], o.Paper[1], o.Paper[2]);
  this->Text->GetTextProperty()->SetBackgroundOpacity(0.8);
  this->Text->SetText(
    vtkCornerAnnotation::UpperRight, o.Input.substr(o.Input.find_last_of('/') + 1).c_str());
  this->ShowText();

  window->SetWindowName(("vtkhatch " + o.Input).c_str());
  window->SetMultiSamples(0);
  this->Interactor->SetRenderWindow(window);
  this->Style->SetKeyHandler([this](const std::string& keySym) { return this->OnKey(keySym); });
  this->Interactor->SetInteractorStyle(this->Style);

  // the frame time: from the window's start of a render to its end; the overlay shows
  // the last frame's as the next one starts
  vtkNew<vtkCallbackCommand> frame;
  frame->SetClientData(this);
  frame->SetCallback(
    [](vtkObject*, unsigned long event, void* client, void*)
    {
      auto self = static_cast<vtkhatchViewer*>(client);
      const double now = vtkTimerLog::GetUniversalTime();
      if (event == vtkCommand::StartEvent)
      {
        self->FrameStart = now;
        self->ShowText();
      }
      else
      {
        self->FrameSeconds = now - self->FrameStart;
        self->Frames += 1;
        self->TotalSeconds += self->FrameSeconds;
      }
    });
  window->AddObserver(vtkCommand::StartEvent, frame);
  window->AddObserver(vtkCommand::EndEvent, frame);

  ErrorCollector renderErrors;
  window->AddObserver(vtkCommand::ErrorEvent, renderErrors.Command);
  Progress("viewer: " + std::to_string(o.Size[0]) + "x" + std::to_string(o.Size[1]) +
    " window; h shows the keys, q quits");
  this->Interactor->Initialize();
  window->Render();
  if (!renderErrors.Errors.empty())
  {
    return Fail(ExitRenderFailed, "rendering failed: " + Describe(renderErrors.Errors));
  }
  const std::string unknown = this->Scene->CoordinatesName();
  this->Scene->ReportCoordinates();
  if (this->Scene->CoordinatesName() != unknown)
  {
    window->Render(); // the overlay names what the first frame chose (nothing recomputed)
  }

  if (!o.PlayEvents.empty())
  {
    vtkNew<vtkInteractorEventRecorder> recorder;
    recorder->SetInteractor(this->Interactor);
    recorder->SetFileName(o.PlayEvents.c_str());
    Progress("playing " + o.PlayEvents);
    recorder->Play();
    recorder->Off();
    char frames[120];
    std::snprintf(frames, sizeof(frames), " (%d frames, %.1f ms a frame on average)", this->Frames,
      this->Frames > 0 ? 1000.0 * this->TotalSeconds / this->Frames : 0.0);
    Progress("played " + o.PlayEvents + frames);
  }
  else
  {
    this->Interactor->Start();
  }
  window->RemoveObserver(frame);
  this->Interactor->SetInteractorStyle(nullptr);
  return renderErrors.Errors.empty() ? ExitOk : ExitRenderFailed;
}
