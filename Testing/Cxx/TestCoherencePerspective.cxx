// SPDX-License-Identifier: BSD-3-Clause
// Scale coherence in perspective on a coarse mesh: the octave level the vertices give
// keeps the strokes' spacing on screen between the vertices too.
//
// A plane of two triangles with its own texture coordinates (vtkPlaneSource, one quad),
// unlit at intensity I, is seen in perspective from low above, so that its far edge is
// about 8 times farther than its near one; the same plane as 64 x 64 quads is the
// reference (its vertices are close, so its level is that of every pixel). Both are drawn
// with the line screen and with the stroke map, scale coherence on. For each, the
// picture is cut into 8 bands of rows from the near edge to the far one, and in each the
// ink/paper transitions along the columns (twice the strokes crossed) are counted:
// - in every band mostly covered by the plane (half its pixels, the plane drawn black),
//   the coarse plane's count is within
//   15% of the fine one's (the spacing the level gives between far-apart vertices; a
//   level interpolated in perspective without the depth taken out drifts by about a
//   third of an octave in the middle);
// - the fine plane's count per row of the plane (the band's transitions over its share
//   covered) stays within a factor 2.2 across those bands (the
//   spacing stays about constant on screen while the plane recedes 8 times: octaves).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <iostream>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;

namespace
{
constexpr int Bands = 8;

/// Per band of rows: ink/paper transitions along the columns (ink crossing 0.5) per
/// covered pixel row, and the share of the band's pixels the plane covers (not white
/// background: the paper is white too, so covered means a transition or ink in its
/// column somewhere in the band).
void BandTransitions(vtkImageData* image, std::vector<double>& perRow, std::vector<double>& cover)
{
  int d[3];
  image->GetDimensions(d);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = rgb->GetNumberOfComponents();
  auto ink = [&](int x, int y)
  {
    const unsigned char* p = rgb->GetPointer((y * d[0] + x) * n);
    return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0 > 0.5;
  };
  perRow.assign(Bands, 0.0);
  cover.assign(Bands, 0.0);
  const int rows = d[1] / Bands;
  for (int b = 0; b < Bands; ++b)
  {
    long transitions = 0;
    long inked = 0;
    for (int y = b * rows + 1; y < (b + 1) * rows; ++y)
    {
      for (int x = 0; x < d[0]; ++x)
      {
        transitions += ink(x, y) != ink(x, y - 1) ? 1 : 0;
        inked += ink(x, y) ? 1 : 0;
      }
    }
    // transitions per column and per row of the band
    perRow[b] = static_cast<double>(transitions) / (static_cast<double>(rows - 1) * d[0]);
    cover[b] = static_cast<double>(inked) / (static_cast<double>(rows - 1) * d[0]);
  }
}

vtkSmartPointer<vtkImageData> Draw(
  int resolution, int mode, int argc, char* argv[], const std::string& name, double I = 0.6)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, 0.0, 0.0);
  plane->SetPoint1(1.0, 0.0, 0.0);
  plane->SetPoint2(-1.0, 0.0, -8.0); // receding from the camera, coordinates 0..1 over it
  plane->SetResolution(resolution, resolution);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), 256, 256);
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(I, I, I);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetMode(mode);
  style->SetScreen(vtkHatchingStyle::LineScreen);
  style->SetScaleCoherence(true);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetViewAngle(40.0);
  camera->SetPosition(0.0, 0.45, 0.9);
  camera->SetFocalPoint(0.0, 0.0, -2.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  if (!name.empty())
  {
    vtkHatchingTest::Save(image, argc, argv, name);
  }
  return image;
}
}

int TestCoherencePerspective(int argc, char* argv[])
{
  struct Case
  {
    const char* Name;
    int Mode;
  };
  const Case cases[] = { { "line screen", vtkHatchingStyle::Halftone },
    { "stroke map", vtkHatchingStyle::StrokeMap } };
  bool ok = true;
  for (const Case& c : cases)
  {
    const std::string tag = c.Mode == vtkHatchingStyle::Halftone ? "line" : "strokemap";
    auto coarse = Draw(1, c.Mode, argc, argv, "TestCoherencePerspective-" + tag + "-coarse");
    auto fine = Draw(64, c.Mode, argc, argv, "TestCoherencePerspective-" + tag + "-fine");
    std::vector<double> coarseRows;
    std::vector<double> fineRows;
    std::vector<double> coarseCover;
    std::vector<double> fineCover;
    BandTransitions(coarse, coarseRows, coarseCover);
    BandTransitions(fine, fineRows, fineCover);
    // where the plane is: drawn black (I = 0), all ink
    std::vector<double> maskRows;
    std::vector<double> plane;
    BandTransitions(Draw(64, c.Mode, argc, argv, "", 0.0), maskRows, plane);
    double worst = 1.0;
    double low = 1e30;
    double high = 0.0;
    int used = 0;
    for (int b = 0; b < Bands; ++b)
    {
      std::cout << "  " << c.Name << ", band " << b << ": transitions per pixel row coarse "
                << coarseRows[b] << ", fine " << fineRows[b] << " (ink " << fineCover[b] << ")\n";
      if (plane[b] < 0.5 || fineRows[b] <= 0.0)
      {
        continue; // the band is mostly background
      }
      ++used;
      const double ratio = coarseRows[b] / fineRows[b];
      worst = std::abs(ratio - 1.0) > std::abs(worst - 1.0) ? ratio : worst;
      // per row of the plane (a band's rows without it would count as rows without strokes)
      low = std::min(low, fineRows[b] / plane[b]);
      high = std::max(high, fineRows[b] / plane[b]);
    }
    std::ostringstream a;
    a << c.Name << ": the two-triangle plane's stroke count within 15% of the 64 x 64 plane's in "
      << used << " bands (worst ratio " << worst << ")";
    ok &= Check(used >= 4 && worst >= 0.85 && worst <= 1.15, a.str());
    std::ostringstream b;
    b << c.Name << ": the fine plane's stroke count per row from " << low << " to " << high
      << " across the bands (within a factor 2.2) while the plane recedes 8 times";
    ok &= Check(used >= 4 && high <= 2.2 * low, b.str());
  }
  return ok ? 0 : 1;
}
