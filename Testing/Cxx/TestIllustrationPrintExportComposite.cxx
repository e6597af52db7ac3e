// SPDX-License-Identifier: BSD-3-Clause
// Print export of a composite dataset: vtkHatchingWindowToImageFilter gives the blocks
// of a vtkHatchingCompositePolyDataMapper the stroke sizes it gives a plain mapper.
//
// The same face-on quad of I = 0.5 (unlit grey), hatched with a screen-space line
// screen (period 8 pixels, strokes 4 pixels wide at StrokeScale 1), is drawn once by a
// vtkHatchingPolyDataMapper and once, as the only block of a vtkMultiBlockDataSet, by a
// vtkHatchingCompositePolyDataMapper, each in its own 120 x 120 window. Both are saved
// at Scale 2 with StrokeUnits OutputPixels (strokes keep their width in pixels) and
// with StrokeUnits Points at 144 dpi (a screen pixel becomes 2 output pixels). In every
// case the composite picture's period and stroke width equal the plain one's within
// 0.25 pixels and the expected ones (8 and 4, then 16 and 8) within 0.5; and the export
// leaves both styles untouched (their modification times do not change: the output
// scale is read while rendering, not written into the styles).
#include "vtkHatchingCompositePolyDataMapper.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
double Ink(vtkImageData* image, int x, int y)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const unsigned char* p = rgb->GetPointer((y * dims[0] + x) * rgb->GetNumberOfComponents());
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// period and mean stroke width of the horizontal lines down column x, rows [from, to)
void Strokes(vtkImageData* image, int x, int from, int to, double& period, double& width)
{
  int runs = 0;
  double ink = 0;
  bool inside = false;
  int first = -1;
  int last = -1;
  for (int y = from; y < to; ++y)
  {
    const double k = Ink(image, x, y);
    ink += k;
    const bool now = k > 0.5;
    if (now && !inside)
    {
      ++runs;
      first = first < 0 ? y : first;
      last = y;
    }
    inside = now;
  }
  period = runs > 1 ? static_cast<double>(last - first) / (runs - 1) : 0.0;
  width = runs > 0 ? ink / (to - from) * period : 0.0;
}

void SetUp(vtkRenderer* renderer, vtkActor* actor, vtkHatchingStyle* style)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.45);
  renderer->ResetCameraClippingRange();
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetCoordinateModeToScreenSpace();
  style->SetThresholdToCalibrated();
  style->SetSharpness(50);
}
}

int TestIllustrationPrintExportComposite(int, char*[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->Update();

  vtkHatchingTest::Scene plain = vtkHatchingTest::MakeScene(plane->GetOutputPort(), 120, 120);
  SetUp(plain.Renderer, plain.Actor, plain.Mapper->GetStyle());

  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(1);
  blocks->SetBlock(0, plane->GetOutput());
  vtkHatchingTest::Scene composite = vtkHatchingTest::MakeScene(nullptr, 120, 120);
  vtkNew<vtkHatchingCompositePolyDataMapper> compositeMapper;
  compositeMapper->SetInputDataObject(blocks);
  composite.Actor->SetMapper(compositeMapper);
  SetUp(composite.Renderer, composite.Actor, compositeMapper->GetStyle());

  struct Case
  {
    const char* Name;
    int Units;
    double Factor; // stroke sizes relative to the screen's
  };
  const Case cases[] = { { "OutputPixels", vtkHatchingWindowToImageFilter::OutputPixels, 1.0 },
    { "Points at 144 dpi", vtkHatchingWindowToImageFilter::Points, 2.0 } };
  vtkHatchingStyle* styles[2] = { plain.Mapper->GetStyle(), compositeMapper->GetStyle() };
  vtkRenderWindow* windows[2] = { plain.Window, composite.Window };
  for (int i = 0; i < 2; ++i)
  {
    windows[i]->Render();
  }
  const vtkMTimeType styleTimes[2] = { styles[0]->GetMTime(), styles[1]->GetMTime() };
  for (const Case& c : cases)
  {
    double period[2] = { 0, 0 };
    double width[2] = { 0, 0 };
    for (int i = 0; i < 2; ++i)
    {
      vtkNew<vtkHatchingWindowToImageFilter> print;
      print->SetInput(windows[i]);
      print->SetScale(2);
      print->SetStrokeUnits(c.Units);
      print->SetDPI(144);
      print->SetInputBufferTypeToRGB();
      print->ReadFrontBufferOff();
      print->Update();
      // inside the quad: column 120 of the 240-pixel picture, rows 30..210
      Strokes(print->GetOutput(), 120, 30, 210, period[i], width[i]);
    }
    const std::string what = std::string(c.Name) + ": plain period " + Num(period[0]) + ", width " +
      Num(width[0]) + "; composite period " + Num(period[1]) + ", width " + Num(width[1]) +
      " (expected " + Num(8 * c.Factor) + ", " + Num(4 * c.Factor) + ")";
    ok &=
      Check(std::abs(period[0] - 8 * c.Factor) < 0.5 && std::abs(width[0] - 4 * c.Factor) < 0.5 &&
          std::abs(period[1] - period[0]) < 0.25 && std::abs(width[1] - width[0]) < 0.25,
        what);
  }
  ok &= Check(styles[0]->GetMTime() == styleTimes[0] && styles[1]->GetMTime() == styleTimes[1],
    "the export leaves the styles untouched");
  return ok ? 0 : 1;
}
