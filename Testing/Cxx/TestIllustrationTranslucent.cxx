// SPDX-License-Identifier: BSD-3-Clause
// Translucency with depth peeling: a hatched translucent quad in front of a hatched
// opaque quad; both stay visible where they overlap.
//
// The back quad (opaque, I = 0.5) is hatched with horizontal lines, the front quad
// (opacity 0.5, I = 0.5) with vertical lines; the quads overlap in the middle third.
// Where only the front quad covers the paper, its ink is drawn at half strength: no
// pixel is full ink, mean ink about 0.25. In the overlap both line sets show: the
// pixel ink takes the four values of (back ink, front ink) in {0,1}^2 -> 0, 0.5 (front
// ink only), 0.5 (back ink only, seen through the front), 1 (both), so full-ink and
// paper pixels both occur, and both the rows (the back's lines, at half contrast: a
// quarter of their variance alone) and the columns (the front's lines, as alone) vary.
// The renderer must report that it used depth peeling.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// ink of pixel (x, y)
double Ink(vtkImageData* image, int x, int y)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const unsigned char* p = rgb->GetPointer((y * dims[0] + x) * rgb->GetNumberOfComponents());
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// variance of the means of the columns (rows when `rows`) of a region
double ProfileVariance(vtkImageData* image, int x0, int x1, int y0, int y1, bool rows)
{
  std::vector<double> means;
  const int n0 = rows ? y0 : x0;
  const int n1 = rows ? y1 : x1;
  for (int i = n0; i < n1; ++i)
  {
    double sum = 0;
    int count = 0;
    for (int j = rows ? x0 : y0; j < (rows ? x1 : y1); ++j)
    {
      sum += rows ? Ink(image, j, i) : Ink(image, i, j);
      ++count;
    }
    means.push_back(sum / count);
  }
  double mean = 0;
  for (double m : means)
  {
    mean += m / means.size();
  }
  double var = 0;
  for (double m : means)
  {
    var += (m - mean) * (m - mean) / means.size();
  }
  return var;
}
}

int TestIllustrationTranslucent(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> backQuad;
  backQuad->SetOrigin(-0.5, -0.3, 0.0);
  backQuad->SetPoint1(0.2, -0.3, 0.0);
  backQuad->SetPoint2(-0.5, 0.3, 0.0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(backQuad->GetOutputPort());
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkHatchingStyle* backStyle = scene.Mapper->GetStyle();
  backStyle->SetModeToHalftone();
  backStyle->SetCoordinateModeToScreenSpace();
  backStyle->SetStrokeScale(1.5);
  backStyle->SetAngle(0.0); // horizontal lines

  vtkNew<vtkPlaneSource> frontQuad;
  frontQuad->SetOrigin(-0.2, -0.3, 0.1);
  frontQuad->SetPoint1(0.5, -0.3, 0.1);
  frontQuad->SetPoint2(-0.2, 0.3, 0.1);
  vtkNew<vtkHatchingPolyDataMapper> frontMapper;
  frontMapper->SetInputConnection(frontQuad->GetOutputPort());
  vtkHatchingStyle* frontStyle = frontMapper->GetStyle();
  frontStyle->SetModeToHalftone();
  frontStyle->SetCoordinateModeToScreenSpace();
  frontStyle->SetStrokeScale(1.5);
  frontStyle->SetAngle(90.0); // vertical lines
  vtkNew<vtkActor> front;
  front->SetMapper(frontMapper);
  front->GetProperty()->LightingOff();
  front->GetProperty()->SetColor(0.5, 0.5, 0.5);
  front->GetProperty()->SetOpacity(0.5);
  scene.Renderer->AddActor(front);
  scene.Renderer->ResetCameraClippingRange();

  scene.Renderer->UseDepthPeelingOn();
  scene.Renderer->SetMaximumNumberOfPeels(8);
  scene.Renderer->SetOcclusionRatio(0.0);
  scene.Window->SetAlphaBitPlanes(1);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationTranslucent");
  ok &= Check(scene.Renderer->GetLastRenderingUsedDepthPeeling() != 0, "depth peeling was used");

  // window pixels: x = (X + 0.5) * 300; back x in [0, 210), front [90, 300), overlap
  // [90, 210); y in [60, 240)
  const int y0 = 70;
  const int y1 = 230;
  auto stats = [&](int x0, int x1, double& mean, double& full, double& paper)
  {
    long n = 0;
    mean = full = paper = 0;
    for (int y = y0; y < y1; ++y)
    {
      for (int x = x0; x < x1; ++x)
      {
        const double k = Ink(image, x, y);
        mean += k;
        full += k > 0.9 ? 1 : 0;
        paper += k < 0.1 ? 1 : 0;
        ++n;
      }
    }
    mean /= n;
    full /= n;
    paper /= n;
  };
  double mean;
  double full;
  double paper;
  stats(10, 80, mean, full, paper);
  ok &= Check(std::abs(mean - 0.5) < 0.06 && full > 0.3,
    "back quad alone: opaque hatching (ink " + Num(mean) + ", full-ink share " + Num(full) + ")");
  const double backRows = ProfileVariance(image, 10, 80, y0, y1, true);

  stats(220, 290, mean, full, paper);
  ok &= Check(std::abs(mean - 0.25) < 0.06 && full < 0.01,
    "front quad alone over paper: half-strength ink (ink " + Num(mean) + ", full-ink share " +
      Num(full) + ")");
  const double frontColumns = ProfileVariance(image, 220, 290, y0, y1, false);

  stats(100, 200, mean, full, paper);
  const double overlapRows = ProfileVariance(image, 100, 200, y0, y1, true);
  const double overlapColumns = ProfileVariance(image, 100, 200, y0, y1, false);
  ok &= Check(std::abs(mean - 0.5) < 0.08 && full > 0.1 && paper > 0.1,
    "overlap: both quads' ink (ink " + Num(mean) + ", full-ink share " + Num(full) +
      ", paper share " + Num(paper) + ")");
  ok &= Check(overlapRows > 0.15 * backRows && overlapColumns > 0.5 * frontColumns,
    "overlap: horizontal lines of the back (row variance " + Num(overlapRows) + " of " +
      Num(backRows) + ") and vertical lines of the front (column variance " + Num(overlapColumns) +
      " of " + Num(frontColumns) + ") both show");
  return ok ? 0 : 1;
}
