// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchScene.h"

#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkLight.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdio>

vtkhatchScene::vtkhatchScene() = default;
vtkhatchScene::~vtkhatchScene() = default;

vtkHatchingStyle* vtkhatchScene::GetStyle()
{
  return this->Mapper->GetStyle();
}

void vtkhatchScene::Build(const vtkhatch::Options& o, vtkPolyData* surface, vtkRenderWindow* window)
{
  this->Options = o;
  this->Surface = surface;
  this->Mapper->SetInputData(surface);
  // the tone comes from the light or from --tone-array, never from colour-mapped scalars
  this->Mapper->ScalarVisibilityOff();
  vtkHatchingStyle* style = this->Mapper->GetStyle();
  style->SetMode(o.Mode);
  style->SetScreen(o.Screen);
  // usable texture coordinates as the mapper counts them: 2 or 3 components
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  this->TextureCoordinates =
    tcoords && (tcoords->GetNumberOfComponents() == 2 || tcoords->GetNumberOfComponents() == 3);
  int coordinates = o.Coordinates;
  if (coordinates < 0)
  {
    // the library's default: the mesh's texture coordinates, else stroke coordinates
    // along the lines of curvature that the mapper computes once, else (its rule) object
    // space, with the reason reported after the render
    coordinates = vtkHatchingStyle::TextureCoordinates;
  }
  else if (coordinates == vtkHatchingStyle::TextureCoordinates && !this->TextureCoordinates)
  {
    vtkhatch::Progress(
      "--coords texture: " + o.Input + " has no texture coordinates, using object space");
    coordinates = vtkHatchingStyle::ObjectSpace;
  }
  style->SetCoordinateMode(coordinates);
  // the mapper's warnings (why a mesh keeps object space) are reported by
  // ReportCoordinates, in vtkhatch's words, instead of VTK's message dump
  this->Mapper->AddObserver(vtkCommand::WarningEvent, this->Warnings.Command);
  style->SetStrokeScale(o.StrokeScale);
  style->SetAngle(o.Angle);
  style->SetInkColor(o.Ink[0], o.Ink[1], o.Ink[2]);
  style->SetPaperColor(o.Paper[0], o.Paper[1], o.Paper[2]);
  style->SetToneSource(o.Tone);
  if (!o.ToneArray.empty())
  {
    style->SetToneArrayName(o.ToneArray.c_str());
  }

  this->Actor->SetMapper(this->Mapper);
  this->Actor->GetProperty()->SetSpecular(o.Specular);
  this->Actor->GetProperty()->SetSpecularPower(30.0);

  this->Renderer->SetBackground(o.Paper[0], o.Paper[1], o.Paper[2]);
  this->Renderer->AddActor(this->Actor);
  this->Renderer->AddLight(this->Light);
  this->SetLightFollowsCamera(true);
  this->SetOutline(o.Outline);

  window->SetSize(o.Size[0], o.Size[1]);
  window->AddRenderer(this->Renderer);
}

void vtkhatchScene::FitCamera()
{
  const vtkhatch::Options& o = this->Options;
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double eye[3] = { 0.0, 0.0, 0.0 };
  eye[o.ViewAxis] = o.ViewSign;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(eye);
  camera->SetViewUp(0.0, o.ViewAxis == 2 ? 1.0 : 0.0, o.ViewAxis == 2 ? 0.0 : 1.0);
  this->Renderer->ResetCamera();
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  // fitted to the model's outline on the screen (its box), not to its bounding sphere
  this->Renderer->ResetCameraScreenSpace();
  camera->Zoom(o.Zoom);
}

void vtkhatchScene::SetOutline(bool on)
{
  this->Outline = on;
  if (on)
  {
    // lines where the depth jumps or turns, over every actor, in the ink colour
    vtkHatchingOutlinePass* outline = vtkHatchingOutlinePass::Install(this->Renderer);
    outline->SetWidth(this->Options.OutlineWidth);
    outline->SetColor(this->Options.Ink[0], this->Options.Ink[1], this->Options.Ink[2]);
  }
  else if (vtkRenderPass* pass = this->Renderer->GetPass())
  {
    // back to the renderer's own drawing; the pass's buffers go with it
    pass->ReleaseGraphicsResources(this->Renderer->GetRenderWindow());
    this->Renderer->SetPass(nullptr);
  }
}

void vtkhatchScene::SetLightFollowsCamera(bool follows)
{
  this->LightFollowsCamera = follows;
  vtkLight* light = this->Light;
  if (follows)
  {
    if (this->Options.Headlight)
    {
      light->SetLightTypeToHeadlight();
    }
    else
    {
      // relative to the camera: x to the right, y up, z towards the viewer
      light->SetLightTypeToCameraLight();
      light->SetPosition(this->Options.Light);
      light->SetFocalPoint(0.0, 0.0, 0.0);
    }
    return;
  }
  // where the light is now in the scene, from the camera as it is
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double position[3], focal[3];
  if (this->Options.Headlight)
  {
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
  }
  else
  {
    light->SetTransformMatrix(camera->GetCameraLightTransformMatrix());
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
  }
  light->SetLightTypeToSceneLight();
  light->SetTransformMatrix(nullptr);
  light->SetPosition(position);
  light->SetFocalPoint(focal);
}

vtkPolyData* vtkhatchScene::GetSurface()
{
  return this->Surface;
}

std::string vtkhatchScene::CoordinatesName()
{
  const int requested = this->Mapper->GetStyle()->GetCoordinateMode();
  if (requested == vtkHatchingStyle::ScreenSpace)
  {
    return "screen";
  }
  if (requested == vtkHatchingStyle::ObjectSpace)
  {
    return "object";
  }
  if (requested == vtkHatchingStyle::TextureCoordinates && this->TextureCoordinates)
  {
    return "texture coordinates";
  }
  if (!this->Drawn)
  {
    return "automatic";
  }
  return this->Mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned
    ? "curvature (automatic)"
    : "object (automatic)";
}

void vtkhatchScene::ReportCoordinates()
{
  this->Drawn = true;
  // the reason the library gives for object space, from its warning: "The input has no
  // texture coordinates and <reason>: the strokes are placed in object space ..."
  const std::string lead = "The input has no texture coordinates and ";
  const std::string tail = ": the strokes are placed in object space";
  std::string& reason = this->ObjectSpaceReason; // the library says it once per mesh
  for (const std::string& warning : this->Warnings.Warnings)
  {
    const size_t from = warning.find(lead);
    const size_t to = from == std::string::npos ? from : warning.find(tail, from);
    if (to != std::string::npos)
    {
      reason = warning.substr(from + lead.size(), to - from - lead.size());
      // the limit by its value: vtkhatch has no option for it
      const std::string limit = "more points than AutomaticCoordinatesMaximumPoints";
      const size_t at = reason.find(limit);
      if (at != std::string::npos)
      {
        reason.replace(at, limit.size(),
          "more than " +
            std::to_string(this->Mapper->GetStyle()->GetAutomaticCoordinatesMaximumPoints()) +
            " points, the most for which stroke coordinates along the curvature are computed");
      }
    }
    else
    {
      vtkhatch::Progress("warning: " + warning);
    }
  }
  this->Warnings.Warnings.clear();
  const int requested = this->Mapper->GetStyle()->GetCoordinateMode();
  const int used = this->Mapper->GetUsedCoordinateMode();
  const bool automatic =
    requested == vtkHatchingStyle::TextureCoordinates && !this->TextureCoordinates;
  if (automatic == this->ReportedAutomatic && used == this->ReportedUsed)
  {
    return; // said already (the viewer renders the same choice again)
  }
  this->ReportedAutomatic = automatic;
  this->ReportedUsed = used;
  std::string said;
  switch (used)
  {
    case vtkHatchingStyle::TextureCoordinates:
      said = "strokes on the mesh's texture coordinates";
      break;
    case vtkHatchingStyle::ScreenSpace:
      said = "strokes fixed to the paper (screen space)";
      break;
    case vtkHatchingStyle::CurvatureAligned:
    {
      char seconds[160];
      std::snprintf(seconds, sizeof(seconds),
        " (stroke coordinates computed in %.2f s of processor time; --coords object for "
        "object space)",
        this->Mapper->GetAutomaticCoordinatesSeconds());
      said = std::string("strokes along the lines of curvature") + seconds;
      break;
    }
    default:
      said = "strokes in object space (triplanar)";
      if (automatic)
      {
        said += ": the mesh has no texture coordinates and " +
          (reason.empty() ? std::string("its stroke coordinates could not be computed") : reason) +
          "; --coords object chooses object space";
      }
      break;
  }
  vtkhatch::Progress(said);
}
