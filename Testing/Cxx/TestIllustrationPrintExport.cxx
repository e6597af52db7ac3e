// SPDX-License-Identifier: BSD-3-Clause
// Print export: saving at a magnification keeps screen-space patterns seamless and the
// stroke sizes as requested.
//
// A face-on quad of I = 0.5 fills the left half of a 200 x 200 window, hatched with a
// screen-space line screen (period 8 pixels at StrokeScale 1, strokes half of it at
// I = 0.5), and an outline of 2 pixels surrounds a small stock quad on the paper. Saved with
// vtkHatchingWindowToImageFilter at Scale 3 (tiles of 200 pixels; 200 is no multiple of
// the 24-pixel magnified period, so a tile without the tile offset would be out of
// phase):
// - StrokeUnits Screen: period and stroke width measured in the 600-pixel picture are
//   3 times the 1x ones, and the picture equals the 1x one magnified (no seams);
// - OutputPixels: period and stroke width equal the 1x ones;
// - Points at 144 dpi: a screen pixel becomes a point, 2 pixels at 144 dpi: period 16;
// - the outline is 6, 2 and 4 pixels wide respectively; the small quad's top and bottom
//   edges lie exactly on tile borders (rows 200 and 400), which the filter's default
//   FixBoundary (overlapping tiles) handles; they are checked in the picture.
// Lines run horizontally and vertically in turn, so both tile directions are crossed.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <vector>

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

// Period (pixels per stroke) and mean stroke width of the ink profile along a line
// through the image: along y at column x (horizontal lines), or along x at row y.
void Strokes(
  vtkImageData* image, bool alongY, int fixed, int from, int to, double& period, double& width)
{
  int runs = 0;
  double ink = 0;
  bool inside = false;
  int first = -1;
  int last = -1;
  for (int i = from; i < to; ++i)
  {
    const double k = alongY ? Ink(image, fixed, i) : Ink(image, i, fixed);
    ink += k;
    const bool now = k > 0.5;
    if (now && !inside)
    {
      ++runs;
      first = first < 0 ? i : first;
      last = i;
    }
    inside = now;
  }
  period = runs > 1 ? static_cast<double>(last - first) / (runs - 1) : 0.0;
  width = runs > 0 ? ink / (to - from) * period : 0.0;
}

// ink summed across the outline's left edge (row y, columns x0..x1), mean of 5 rows
double AcrossOutline(vtkImageData* image, int x0, int x1, int y)
{
  double sum = 0;
  for (int r = 0; r < 5; ++r)
  {
    for (int x = x0; x < x1; ++x)
    {
      sum += Ink(image, x, y + r);
    }
  }
  return sum / 5;
}
}

int TestIllustrationPrintExport(int argc, char* argv[])
{
  bool ok = true;
  // the hatched quad covers the left half of the view, x in [-0.45, -0.05]
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.5, -0.5, 0);
  plane->SetPoint1(-0.05, -0.5, 0);
  plane->SetPoint2(-0.5, 0.5, 0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), 200, 200);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.45);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetCoordinateModeToScreenSpace();
  style->SetThresholdToCalibrated(); // crisp: measured widths independent of antialiasing
  style->SetSharpness(50);

  // a white stock quad on the paper to the right, outlined: x in [0.1, 0.3]
  vtkNew<vtkPlaneSource> small;
  small->SetOrigin(0.1, -0.15, 0.1);
  small->SetPoint1(0.3, -0.15, 0.1);
  small->SetPoint2(0.1, 0.15, 0.1);
  vtkNew<vtkPolyDataMapper> smallMapper;
  smallMapper->SetInputConnection(small->GetOutputPort());
  vtkNew<vtkActor> smallActor;
  smallActor->SetMapper(smallMapper);
  smallActor->GetProperty()->LightingOff();
  scene.Renderer->AddActor(smallActor);
  scene.Renderer->ResetCameraClippingRange();
  vtkHatchingOutlinePass* outline = vtkHatchingOutlinePass::Install(scene.Renderer);
  outline->SetWidth(2.0);
  outline->CreasesOff();

  // the small quad's left edge: x = 0.1 -> pixel (0.5 + 0.1 / 0.9) * 200 = 122.2
  struct Case
  {
    const char* Name;
    int Units;
    double Factor; // expected stroke size, relative to the 1x one
    double OutlineWidth;
  };
  const Case cases[] = { { "Screen", vtkHatchingWindowToImageFilter::Screen, 3.0, 6.0 },
    { "OutputPixels", vtkHatchingWindowToImageFilter::OutputPixels, 1.0, 2.0 },
    { "Points at 144 dpi", vtkHatchingWindowToImageFilter::Points, 2.0, 4.0 } };

  for (int direction = 0; direction < 2; ++direction)
  {
    style->SetAngle(direction == 0 ? 0.0 : 90.0); // horizontal, then vertical lines
    const bool alongY = direction == 0;
    const std::string lines = alongY ? "horizontal lines" : "vertical lines";
    scene.Window->Render();
    auto screen = vtkHatchingTest::Capture(scene.Window);
    if (direction == 0)
    {
      vtkHatchingTest::Save(screen, argc, argv, "TestIllustrationPrintExport-1x");
    }
    double period1 = 0;
    double width1 = 0;
    // inside the hatched quad: column 30 (rows 20..180) or row 30 (columns 10..80)
    Strokes(screen, alongY, 30, alongY ? 20 : 10, alongY ? 180 : 80, period1, width1);
    ok &= Check(std::abs(period1 - 8) < 0.3 && std::abs(width1 - 4) < 0.5,
      lines + ", 1x: period " + Num(period1) + ", stroke width " + Num(width1));
    const double outline1 = AcrossOutline(screen, 112, 132, 95);
    ok &= Check(std::abs(outline1 - 2.0) < 0.3, lines + ", 1x: outline " + Num(outline1));

    for (const Case& c : cases)
    {
      vtkNew<vtkHatchingWindowToImageFilter> print;
      print->SetInput(scene.Window);
      print->SetScale(3);
      print->SetStrokeUnits(c.Units);
      print->SetDPI(144);
      print->SetInputBufferTypeToRGB();
      print->ReadFrontBufferOff();
      print->Update();
      vtkImageData* image = print->GetOutput();
      int dims[3];
      image->GetDimensions(dims);
      if (!Check(dims[0] == 600 && dims[1] == 600, "the 3x picture is 600 x 600"))
      {
        return 1;
      }
      if (direction == 0 && c.Units == vtkHatchingWindowToImageFilter::Screen)
      {
        vtkHatchingTest::Save(image, argc, argv, "TestIllustrationPrintExport-3x");
      }
      double period = 0;
      double width = 0;
      Strokes(image, alongY, 90, alongY ? 60 : 30, alongY ? 540 : 240, period, width);
      ok &= Check(std::abs(period - 8 * c.Factor) < 0.3 * c.Factor &&
          std::abs(width - 4 * c.Factor) < 0.5 * c.Factor,
        lines + ", 3x, " + c.Name + ": period " + Num(period) + ", stroke width " + Num(width) +
          " (expected " + Num(8 * c.Factor) + ", " + Num(4 * c.Factor) + ")");
      const double outline3 = AcrossOutline(image, 3 * 112, 3 * 132, 3 * 95);
      // the bottom edge, on the tile border at row 200: ink summed down column 400
      double bottom = 0;
      for (int y = 190; y < 210; ++y)
      {
        bottom += Ink(image, 400, y);
      }
      ok &= Check(std::abs(bottom - c.OutlineWidth) < 0.5,
        lines + ", 3x, " + c.Name + ": outline on a tile border " + Num(bottom) + " pixels");
      ok &= Check(std::abs(outline3 - c.OutlineWidth) < 0.5,
        lines + ", 3x, " + c.Name + ": outline " + Num(outline3) + " pixels (expected " +
          Num(c.OutlineWidth) + ")");

      if (c.Units == vtkHatchingWindowToImageFilter::Screen)
      {
        // no seams: the picture is the 1x one magnified, up to the strokes' edges
        double difference = 0;
        for (int y = 0; y < 600; ++y)
        {
          for (int x = 0; x < 600; ++x)
          {
            difference += std::abs(Ink(image, x, y) - Ink(screen, x / 3, y / 3));
          }
        }
        difference /= 600.0 * 600.0;
        ok &= Check(difference < 0.08,
          lines + ", 3x: equals the 1x picture magnified, no seams (mean difference " +
            Num(difference) + ")");
      }
    }
    ok &= Check(style->GetStrokeScale() == 1.0 && outline->GetWidth() == 2.0,
      "stroke scale and outline width restored after export");
  }
  scene.Renderer->SetPass(nullptr);
  outline->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
