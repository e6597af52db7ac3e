// SPDX-License-Identifier: BSD-3-Clause
// The GPU draws the ink that the CPU mirror (vtkHatchingMath.h) predicts.
//
// A flat quad fills a 256x256 window, unlit, with a grey colour g: VTK's unlit colour
// is then g, so the target intensity is I = g at every pixel. The pattern is placed in
// screen space (pixel centres), so the mirror can simulate every pixel exactly,
// including the antialiased threshold's fwidth over 2x2 pixel quads. For each style
// and threshold and I = 0.1 ... 0.9, the mean ink read back from the framebuffer must
// be within 0.02 of the prediction (8-bit framebuffer and GPU filtering precision),
// and grow as I falls.
#include "vtkHatchingMath.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"

#include <cmath>
#include <iostream>
#include <sstream>

using vtkHatchingTest::Check;

int TestHatchingInkCoverage(int, char*[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane;
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.4); // the unit quad overfills the window

  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToScreenSpace();
  // the plain threshold path (PredictMeanInk); the octave path, on by default, is
  // checked against its own mirror in TestCoherenceMirror
  style->SetScaleCoherence(false);
  style->SetAngle(30.0);

  struct Case
  {
    const char* Name;
    int Mode;
    int Screen;
    int Threshold;
  };
  const Case cases[] = {
    { "line screen, calibrated", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen,
      vtkHatchingStyle::Calibrated },
    { "line screen, seed formula", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen,
      vtkHatchingStyle::Seed },
    { "line screen, antialiased", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen,
      vtkHatchingStyle::Antialiased },
    { "dot screen, antialiased", vtkHatchingStyle::Halftone, vtkHatchingStyle::DotScreen,
      vtkHatchingStyle::Antialiased },
    { "cross-hatch screen, calibrated", vtkHatchingStyle::Halftone,
      vtkHatchingStyle::CrossHatchScreen, vtkHatchingStyle::Calibrated },
    { "stroke map, antialiased", vtkHatchingStyle::StrokeMap, 0, vtkHatchingStyle::Antialiased },
    { "stroke map, calibrated", vtkHatchingStyle::StrokeMap, 0, vtkHatchingStyle::Calibrated },
  };

  bool ok = true;
  for (const Case& c : cases)
  {
    style->SetMode(c.Mode);
    style->SetScreen(c.Screen);
    style->SetThreshold(c.Threshold);
    style->SetStrokeScale(c.Mode == vtkHatchingStyle::StrokeMap ? 1.0 : 1.5);

    // the mirror's view of the same pattern and pattern matrix
    std::vector<float> texels;
    int w = 0;
    int h = 0;
    style->GetPatternTexels(texels, w, h);
    double tile[2];
    style->GetPatternTileUnits(tile);
    const double a = style->GetAngle() * M_PI / 180.0;
    const float sx = static_cast<float>(1.0 / (style->GetStrokeScale() * tile[0]));
    const float sy = static_cast<float>(1.0 / (style->GetStrokeScale() * tile[1]));
    const glm::mat2 pixelToST(glm::vec2(sx * std::cos(a), -sy * std::sin(a)),
      glm::vec2(sx * std::sin(a), sy * std::cos(a)));
    const vtkHatching::ThresholdKind kind = static_cast<vtkHatching::ThresholdKind>(c.Threshold);

    double maxError = 0.0;
    double lastInk = -1.0;
    bool monotonic = true;
    for (int i = 1; i <= 9; ++i)
    {
      const float I = 1.0f - i / 10.0f; // darker and darker
      scene.Actor->GetProperty()->SetColor(I, I, I);
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      const double gpu = vtkHatchingTest::MeanInk(image);
      const double cpu = vtkHatching::PredictMeanInk(texels, w, h, I, kind,
        static_cast<float>(style->GetSharpness()), pixelToST, size, size,
        c.Mode == vtkHatchingStyle::Halftone);
      maxError = std::max(maxError, std::abs(gpu - cpu));
      if (c.Threshold == vtkHatchingStyle::Calibrated && c.Mode == vtkHatchingStyle::Halftone &&
        i == 5)
      {
        // the comparison can tell thresholds apart: the seed's formula is 1/(2c) lighter
        const double seed =
          vtkHatching::PredictMeanInk(texels, w, h, I, vtkHatching::ThresholdKind::Seed,
            static_cast<float>(style->GetSharpness()), pixelToST, size, size);
        std::ostringstream apart;
        apart << c.Name << ": at I = 0.5 the seed formula would predict " << seed
              << ", the GPU drew " << gpu;
        ok &= Check(std::abs(gpu - seed) > 0.1, apart.str());
      }
      monotonic &= gpu > lastInk;
      lastInk = gpu;
      if (std::abs(gpu - cpu) > 0.02)
      {
        std::cout << "  " << c.Name << ": I = " << I << " GPU " << gpu << " CPU " << cpu
                  << std::endl;
      }
    }
    std::ostringstream what;
    what << c.Name << ": GPU ink within 0.02 of the CPU mirror (max difference " << maxError
         << "), growing as the tone darkens";
    ok &= Check(maxError < 0.02 && monotonic, what.str());
  }
  return ok ? 0 : 1;
}
