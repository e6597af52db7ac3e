// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingLegendActor.h"

#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCoordinate.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkViewport.h"
#include "vtkWindow.h"

#include <cmath>
#include <cstdio>

vtkStandardNewMacro(vtkHatchingLegendActor);

namespace
{
/// Rows of the strip: the tone is interpolated linearly between them.
const int StripRows = 64;
/// Depth of the strip in normalized device coordinates: just behind the near plane.
const double StripDepth = -0.999;

/// True for a printf format with exactly one conversion of a double (e, f, g).
bool IsDoubleFormat(const std::string& format)
{
  int conversions = 0;
  for (std::size_t i = 0; i < format.size(); ++i)
  {
    if (format[i] != '%')
    {
      continue;
    }
    ++i;
    if (i < format.size() && format[i] == '%')
    {
      continue;
    }
    while (i < format.size() && std::string("-+ #0123456789.").find(format[i]) != std::string::npos)
    {
      ++i;
    }
    if (i >= format.size() || std::string("eEfFgG").find(format[i]) == std::string::npos)
    {
      return false;
    }
    ++conversions;
  }
  return conversions == 1;
}
}

//------------------------------------------------------------------------------
vtkHatchingLegendActor::vtkHatchingLegendActor()
{
  this->Style = vtkSmartPointer<vtkHatchingStyle>::New();
  this->StripData = vtkSmartPointer<vtkPolyData>::New();
  this->StripMapper = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
  this->StripMapper->SetStyle(this->Style);
  this->StripMapper->SetCoordinateModeOverride(vtkHatchingStyle::ScreenSpace);
  this->StripMapper->SetInputData(this->StripData);
  this->Placement = vtkSmartPointer<vtkMatrix4x4>::New();
  this->Strip = vtkSmartPointer<vtkActor>::New();
  this->Strip->SetMapper(this->StripMapper);
  this->Strip->SetUserMatrix(this->Placement);
  // unlit white: the light's share of the tone is 1, the data's tone shows as it is
  this->Strip->GetProperty()->LightingOff();
  this->Strip->GetProperty()->SetColor(1.0, 1.0, 1.0);

  this->FrameData = vtkSmartPointer<vtkPolyData>::New();
  this->FrameMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  this->FrameMapper->SetInputData(this->FrameData);
  this->Frame = vtkSmartPointer<vtkActor>::New();
  this->Frame->SetMapper(this->FrameMapper);
  this->Frame->SetUserMatrix(this->Placement);
  this->Frame->GetProperty()->LightingOff();

  this->LabelProperty = vtkSmartPointer<vtkTextProperty>::New();
  this->LabelProperty->SetFontSize(12);
  this->LabelProperty->SetJustificationToLeft();
  this->LabelProperty->SetVerticalJustificationToCentered();
  this->TitleProperty = vtkSmartPointer<vtkTextProperty>::New();
  this->TitleProperty->SetFontSize(13);
  this->TitleProperty->SetJustificationToCentered();
  this->TitleProperty->SetVerticalJustificationToBottom();
  this->TitleActor = vtkSmartPointer<vtkTextActor>::New();
  this->TitleActor->SetTextProperty(this->TitleProperty);
  this->TitleActor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
}

//------------------------------------------------------------------------------
vtkHatchingLegendActor::~vtkHatchingLegendActor() = default;

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::SetStyle(vtkHatchingStyle* style)
{
  if (style == this->Style && style)
  {
    return;
  }
  this->Style = style ? style : vtkSmartPointer<vtkHatchingStyle>::New().GetPointer();
  this->StripMapper->SetStyle(this->Style);
  this->Modified();
}

//------------------------------------------------------------------------------
vtkHatchingStyle* vtkHatchingLegendActor::GetStyle()
{
  return this->Style;
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::SetLabelFormat(const char* format)
{
  const std::string value = format ? format : "";
  if (!IsDoubleFormat(value))
  {
    vtkWarningMacro("The label format '" << value
                                         << "' is not a printf format of one double (%e, %f, %g "
                                            "with flags); the format stays '"
                                         << this->LabelFormat << "'.");
    return;
  }
  if (value != this->LabelFormat)
  {
    this->LabelFormat = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::SetTitle(const char* title)
{
  const std::string value = title ? title : "";
  if (value != this->Title)
  {
    this->Title = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkTextProperty* vtkHatchingLegendActor::GetLabelTextProperty()
{
  return this->LabelProperty;
}

//------------------------------------------------------------------------------
vtkTextProperty* vtkHatchingLegendActor::GetTitleTextProperty()
{
  return this->TitleProperty;
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::GetEffectiveRange(double range[2])
{
  range[0] = this->Range[0];
  range[1] = this->Range[1];
  vtkPiecewiseFunction* function = this->Style->GetToneFunction();
  if (range[0] == range[1] && function && function->GetSize() > 0)
  {
    function->GetRange(range);
  }
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::BuildGeometry(const double range[2])
{
  // the strip: two columns of points, the data value rising from bottom to top
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> values;
  values->SetName(this->Style->GetToneArrayName());
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> triangles;
  for (int row = 0; row <= StripRows; ++row)
  {
    const double t = static_cast<double>(row) / StripRows;
    for (int column = 0; column < 2; ++column)
    {
      points->InsertNextPoint(column, t, 0.0);
      values->InsertNextValue(range[0] + t * (range[1] - range[0]));
      normals->InsertNextTuple3(0.0, 0.0, 1.0);
    }
    if (row > 0)
    {
      const vtkIdType a = 2 * (row - 1);
      const vtkIdType t1[3] = { a, a + 1, a + 3 };
      const vtkIdType t2[3] = { a, a + 3, a + 2 };
      triangles->InsertNextCell(3, t1);
      triangles->InsertNextCell(3, t2);
    }
  }
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetPolys(triangles);
  strip->GetPointData()->AddArray(values);
  strip->GetPointData()->SetNormals(normals);
  this->StripData->ShallowCopy(strip);

  // the frame and the ticks
  vtkNew<vtkPoints> framePoints;
  vtkNew<vtkCellArray> lines;
  const double corners[5][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0, 0 } };
  vtkIdType outline[5];
  for (int k = 0; k < 5; ++k)
  {
    outline[k] = framePoints->InsertNextPoint(corners[k][0], corners[k][1], 0.0);
  }
  lines->InsertNextCell(5, outline);
  const int labels = this->NumberOfLabels;
  for (int k = 0; k < labels; ++k)
  {
    const double t = labels > 1 ? static_cast<double>(k) / (labels - 1) : 0.5;
    const vtkIdType tick[2] = { framePoints->InsertNextPoint(1.0, t, 0.0),
      framePoints->InsertNextPoint(1.35, t, 0.0) };
    lines->InsertNextCell(2, tick);
  }
  vtkNew<vtkPolyData> frame;
  frame->SetPoints(framePoints);
  frame->SetLines(lines);
  this->FrameData->ShallowCopy(frame);

  // labels
  this->Labels.resize(static_cast<std::size_t>(labels));
  for (int k = 0; k < labels; ++k)
  {
    const double t = labels > 1 ? static_cast<double>(k) / (labels - 1) : 0.5;
    vtkSmartPointer<vtkTextActor>& label = this->Labels[k];
    if (!label)
    {
      label = vtkSmartPointer<vtkTextActor>::New();
      label->SetTextProperty(this->LabelProperty);
      label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    }
    char text[64];
    std::snprintf(
      text, sizeof(text), this->LabelFormat.c_str(), range[0] + t * (range[1] - range[0]));
    label->SetInput(text);
  }
  this->TitleActor->SetInput(this->Title.c_str());
}

//------------------------------------------------------------------------------
bool vtkHatchingLegendActor::Update(vtkRenderer* renderer)
{
  vtkHatchingStyle* style = this->Style;
  const vtkMTimeType toneTime = style->GetToneMTime();
  if (style->GetToneSource() == vtkHatchingStyle::ToneFromLight || !*style->GetToneArrayName())
  {
    if (!this->Warned || toneTime != this->WarnedTime)
    {
      this->Warned = true;
      this->WarnedTime = toneTime;
      vtkWarningMacro("The style's tone comes from the light"
        << (style->GetToneSource() == vtkHatchingStyle::ToneFromLight ? ""
                                                                      : " (no tone array name)")
        << ": there are no data tones to decode, so the legend is not drawn.");
    }
    return false;
  }
  double range[2];
  this->GetEffectiveRange(range);
  if (!(range[0] != range[1]) || !std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    if (!this->Warned || std::max(toneTime, this->GetMTime()) != this->WarnedTime)
    {
      this->Warned = true;
      this->WarnedTime = std::max(toneTime, this->GetMTime());
      vtkWarningMacro("The legend has no range (set Range to the data's range, or give the "
                      "style a tone function); it shows 0 to 1.");
    }
    range[0] = 0.0;
    range[1] = 1.0;
  }
  const std::string name = style->GetToneArrayName();
  if (this->GetMTime() > this->BuiltTime || range[0] != this->BuiltRange[0] ||
    range[1] != this->BuiltRange[1] || name != this->BuiltArrayName)
  {
    this->BuildGeometry(range);
    this->BuiltTime = this->GetMTime();
    this->BuiltRange[0] = range[0];
    this->BuiltRange[1] = range[1];
    this->BuiltArrayName = name;
  }
  if (!this->ColoursSet)
  {
    this->ColoursSet = true;
    this->LabelProperty->SetColor(style->GetInkColor());
    this->TitleProperty->SetColor(style->GetInkColor());
  }
  this->Frame->GetProperty()->SetColor(style->GetInkColor()); // no-op when unchanged

  // model [0,1]^2 -> normalized device coordinates of the viewport -> world, so the
  // camera's own transform puts the strip back on the screen
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> toWorld;
  toWorld->DeepCopy(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0));
  toWorld->Invert();
  vtkNew<vtkMatrix4x4> toDevice;
  toDevice->Zero();
  toDevice->SetElement(0, 0, 2.0 * this->Size[0]);
  toDevice->SetElement(0, 3, 2.0 * this->Position[0] - 1.0);
  toDevice->SetElement(1, 1, 2.0 * this->Size[1]);
  toDevice->SetElement(1, 3, 2.0 * this->Position[1] - 1.0);
  toDevice->SetElement(2, 2, 1e-3); // flat, but not singular
  toDevice->SetElement(2, 3, StripDepth);
  toDevice->SetElement(3, 3, 1.0);
  vtkNew<vtkMatrix4x4> placement;
  vtkMatrix4x4::Multiply4x4(toWorld, toDevice, placement);
  bool changed = false;
  for (int i = 0; i < 16 && !changed; ++i)
  {
    changed = placement->GetData()[i] != this->Placement->GetData()[i];
  }
  if (changed)
  {
    this->Placement->DeepCopy(placement); // a matrix change: no buffer is rebuilt
  }

  const double labelX = this->Position[0] + 1.6 * this->Size[0];
  for (std::size_t k = 0; k < this->Labels.size(); ++k)
  {
    const int labels = static_cast<int>(this->Labels.size());
    const double t = labels > 1 ? static_cast<double>(k) / (labels - 1) : 0.5;
    this->Labels[k]->GetPositionCoordinate()->SetValue(
      labelX, this->Position[1] + t * this->Size[1]);
  }
  this->TitleActor->GetPositionCoordinate()->SetValue(
    this->Position[0] + 0.5 * this->Size[0], this->Position[1] + this->Size[1] + 0.02);
  return true;
}

//------------------------------------------------------------------------------
int vtkHatchingLegendActor::RenderOpaqueGeometry(vtkViewport* viewport)
{
  vtkRenderer* renderer = vtkRenderer::SafeDownCast(viewport);
  if (!renderer || !this->GetVisibility() || !this->Update(renderer))
  {
    return 0;
  }
  int drawn = this->Strip->RenderOpaqueGeometry(viewport);
  drawn += this->Frame->RenderOpaqueGeometry(viewport);
  for (auto& label : this->Labels)
  {
    drawn += label->RenderOpaqueGeometry(viewport);
  }
  if (!this->Title.empty())
  {
    drawn += this->TitleActor->RenderOpaqueGeometry(viewport);
  }
  return drawn;
}

//------------------------------------------------------------------------------
int vtkHatchingLegendActor::RenderOverlay(vtkViewport* viewport)
{
  vtkRenderer* renderer = vtkRenderer::SafeDownCast(viewport);
  if (!renderer || !this->GetVisibility() || this->BuiltTime == 0)
  {
    return 0;
  }
  int drawn = 0;
  for (auto& label : this->Labels)
  {
    drawn += label->RenderOverlay(viewport);
  }
  if (!this->Title.empty())
  {
    drawn += this->TitleActor->RenderOverlay(viewport);
  }
  return drawn;
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Strip->ReleaseGraphicsResources(window);
  this->Frame->ReleaseGraphicsResources(window);
  for (auto& label : this->Labels)
  {
    label->ReleaseGraphicsResources(window);
  }
  this->TitleActor->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
void vtkHatchingLegendActor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Position: (" << this->Position[0] << ", " << this->Position[1] << ")\n";
  os << indent << "Size: (" << this->Size[0] << ", " << this->Size[1] << ")\n";
  os << indent << "Range: (" << this->Range[0] << ", " << this->Range[1] << ")\n";
  os << indent << "NumberOfLabels: " << this->NumberOfLabels << "\n";
  os << indent << "LabelFormat: " << this->LabelFormat << "\n";
  os << indent << "Title: " << this->Title << "\n";
  os << indent << "Style: " << this->Style.GetPointer() << "\n";
}
