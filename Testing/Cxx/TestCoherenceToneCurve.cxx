// SPDX-License-Identifier: BSD-3-Clause
// Tone reproduction: a flat, evenly lit patch of intensity I is drawn with about 1 - I
// ink, for every built-in style, in both placements that matter (the mesh's texture
// coordinates, fixed to the surface, and screen space), for I = 0, 0.1, ..., 1, with
// scale coherence (octave blending and its tone table) on.
//
// The patch is a unit quad, unlit, whose colour is the grey I (VTK's unlit colour is
// then I at every pixel). It fills the 256x256 window. For each style the mean ink read
// back from the GPU must be within 0.05 of 1 - I and grow strictly as I falls, and white
// must be paper and black ink: at most 0.005 ink at I = 1, at least 0.995 at I = 0
// (a centred ramp half-inks the darkest values: 0.05 at I = 1), also with scale
// coherence off, where the rest of the stroke map's curve is not checked. The
// tone curve controls then move the curve as asked: ToneGamma g draws 1 - I^g,
// ToneCurve a user function. The measured curves are written to
// <tempdir>/TestCoherenceToneCurve.csv for the README's plot.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkProperty.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

using vtkHatchingTest::Check;

namespace
{
struct Style
{
  const char* Name;
  int Mode;
  int Screen;
  int Threshold;
  int Coordinates;
};

std::vector<double> MeasureCurve(vtkHatchingTest::Scene& scene)
{
  std::vector<double> ink;
  for (int i = 0; i <= 10; ++i)
  {
    const double I = i / 10.0;
    scene.Actor->GetProperty()->SetColor(I, I, I);
    scene.Window->Render();
    ink.push_back(vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window)));
  }
  return ink;
}

/// Within `tolerance` of `expected(I)` everywhere and strictly growing as I falls.
bool CheckCurve(const std::string& name, const std::vector<double>& ink,
  const std::function<double(double)>& expected, double tolerance)
{
  double worst = 0.0;
  double worstI = 0.0;
  bool monotonic = true;
  std::ostringstream series;
  for (std::size_t i = 0; i < ink.size(); ++i)
  {
    const double I = i / 10.0;
    const double error = std::abs(ink[i] - expected(I));
    if (error > worst)
    {
      worst = error;
      worstI = I;
    }
    monotonic &= i == 0 || ink[i] < ink[i - 1];
    series << " " << std::round(ink[i] * 1000.0) / 1000.0;
  }
  std::ostringstream what;
  what << name << ": max |ink - expected| " << worst << " (at I = " << worstI
       << ") <= " << tolerance << ", monotonic " << (monotonic ? "yes" : "NO")
       << "; ink at I = 0..1:" << series.str();
  return Check(worst <= tolerance && monotonic, what.str());
}

/// White is paper (at most 0.005 ink at I = 1) and black is ink (at least 0.995 at I = 0).
bool CheckEnds(const std::string& name, const std::vector<double>& ink)
{
  return Check(ink.back() <= 0.005 && ink.front() >= 0.995,
    name + ": white is paper and black is ink (ink " + vtkHatchingTest::Num(ink.back()) +
      " at I = 1 <= 0.005, " + vtkHatchingTest::Num(ink.front()) + " at I = 0 >= 0.995)");
}
}

int TestCoherenceToneCurve(int argc, char* argv[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane; // texture coordinates 0..1 over the unit quad
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.4); // the quad overfills the window
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetScaleCoherence(true);
  style->SetAngle(30.0);

  const int tc = vtkHatchingStyle::TextureCoordinates;
  const int ss = vtkHatchingStyle::ScreenSpace;
  const int aa = vtkHatchingStyle::Antialiased;
  const int cal = vtkHatchingStyle::Calibrated;
  const int ht = vtkHatchingStyle::Halftone;
  const Style styles[] = {
    { "line screen", ht, vtkHatchingStyle::LineScreen, aa, tc },
    { "dot screen", ht, vtkHatchingStyle::DotScreen, aa, tc },
    { "cross-hatch screen", ht, vtkHatchingStyle::CrossHatchScreen, aa, tc },
    { "stroke map", vtkHatchingStyle::StrokeMap, 0, aa, tc },
    { "line screen, screen space", ht, vtkHatchingStyle::LineScreen, aa, ss },
    { "dot screen, screen space", ht, vtkHatchingStyle::DotScreen, aa, ss },
    { "cross-hatch screen, screen space", ht, vtkHatchingStyle::CrossHatchScreen, aa, ss },
    { "stroke map, screen space", vtkHatchingStyle::StrokeMap, 0, aa, ss },
    { "line screen, calibrated", ht, vtkHatchingStyle::LineScreen, cal, tc },
    { "dot screen, calibrated", ht, vtkHatchingStyle::DotScreen, cal, tc },
    { "cross-hatch screen, calibrated", ht, vtkHatchingStyle::CrossHatchScreen, cal, tc },
    { "stroke map, calibrated", vtkHatchingStyle::StrokeMap, 0, cal, tc },
  };

  char* dir = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  std::ofstream csv(std::string(dir) + "/TestCoherenceToneCurve.csv");
  delete[] dir;
  csv << "style";
  for (int i = 0; i <= 10; ++i)
  {
    csv << "," << i / 10.0;
  }
  csv << "\n";
  auto write = [&](const std::string& name, const std::vector<double>& ink)
  {
    csv << '"' << name << '"';
    for (double v : ink)
    {
      csv << "," << v;
    }
    csv << "\n";
  };

  bool ok = true;
  for (const Style& s : styles)
  {
    style->SetMode(s.Mode);
    style->SetScreen(s.Screen);
    style->SetThreshold(s.Threshold);
    style->SetCoordinateMode(s.Coordinates);
    const std::vector<double> ink = MeasureCurve(scene);
    write(s.Name, ink);
    ok &= CheckCurve(
      s.Name, ink, [](double I) { return 1.0 - I; }, 0.05);
    ok &= CheckEnds(s.Name, ink);
  }
  // the plain path (ScaleCoherence off) keeps white and black too
  style->SetScaleCoherence(false);
  for (const Style& s : styles)
  {
    style->SetMode(s.Mode);
    style->SetScreen(s.Screen);
    style->SetThreshold(s.Threshold);
    style->SetCoordinateMode(s.Coordinates);
    ok &= CheckEnds(std::string(s.Name) + ", ScaleCoherence off", MeasureCurve(scene));
  }
  style->SetScaleCoherence(true);

  // for the README's plot only (not checked): the stroke map without scale coherence,
  // whose filtered texels draw mid tones up to 0.08 off
  style->SetModeToStrokeMap();
  style->SetScaleCoherence(false);
  write("stroke map, ScaleCoherence off (not checked)", MeasureCurve(scene));
  style->SetScaleCoherence(true);

  // the tone curve controls: a gamma, then a user function instead; uniforms only
  style->SetThreshold(aa);
  style->SetCoordinateMode(tc);
  style->SetModeToHalftone();
  style->SetScreenToLine();

  for (const Style& s : { styles[0], styles[3] })
  {
    style->SetMode(s.Mode);
    style->SetScreen(s.Screen);
    for (double gamma : { 2.0, 0.5 })
    {
      style->SetToneGamma(gamma);
      const std::vector<double> ink = MeasureCurve(scene);
      const std::string name = std::string(s.Name) + ", ToneGamma " + vtkHatchingTest::Num(gamma);
      write(name, ink);
      ok &= CheckCurve(
        name, ink, [gamma](double I) { return 1.0 - std::pow(I, gamma); }, 0.05);
      ok &= CheckEnds(name, ink);
    }
    style->SetToneGamma(1.0);
  }

  // a curve that keeps light tones paper and compresses the rest (an "S" would do too)
  vtkNew<vtkPiecewiseFunction> curve;
  curve->AddPoint(0.0, 0.0);
  curve->AddPoint(0.5, 0.2);
  curve->AddPoint(0.8, 1.0);
  curve->AddPoint(1.0, 1.0);
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetToneCurve(curve);
  {
    const std::vector<double> ink = MeasureCurve(scene);
    write("line screen, ToneCurve", ink);
    // flat (paper) above I = 0.8: check the strictly monotonic part, the rest separately
    std::vector<double> low(ink.begin(), ink.begin() + 9);
    ok &= CheckCurve(
      "line screen, ToneCurve (I <= 0.8)", low, [&](double I) { return 1.0 - curve->GetValue(I); },
      0.05);
    ok &= Check(ink[9] < 0.03 && ink[10] < 0.03, "ToneCurve: I = 0.9 and 1 stay paper");
  }
  // changing the curve afterwards is seen, and removing it restores the identity
  curve->AddPoint(0.5, 0.5);
  {
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    scene.Window->Render();
    const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
    ok &= Check(std::abs(ink - 0.5) < 0.05,
      "an edited ToneCurve is used at once: I = 0.5 draws " + vtkHatchingTest::Num(ink));
  }
  style->SetToneCurve(nullptr);
  {
    scene.Actor->GetProperty()->SetColor(0.3, 0.3, 0.3);
    scene.Window->Render();
    const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
    ok &= Check(std::abs(ink - 0.7) < 0.05,
      "without a ToneCurve, I = 0.3 draws 0.7 ink again: " + vtkHatchingTest::Num(ink));
  }
  // gamma and curve are uniforms: changing them builds no shader and uploads nothing
  scene.Window->Render();
  const int built = scene.Mapper->GetShaderBuildCount();
  const int uploaded = scene.Mapper->GetPatternUploadCount();
  for (int frame = 0; frame < 6; ++frame)
  {
    style->SetToneGamma(1.0 + 0.2 * frame);
    style->SetToneCurve(frame % 2 ? curve.GetPointer() : nullptr);
    curve->AddPoint(0.3, 0.1 * frame);
    scene.Window->Render();
  }
  // bad values: refused or clamped, with a message
  vtkNew<vtkTest::ErrorObserver> observer;
  style->AddObserver(vtkCommand::ErrorEvent, observer);
  style->AddObserver(vtkCommand::WarningEvent, observer);
  style->SetToneGamma(1.5);
  style->SetToneGamma(std::nan(""));
  ok &= vtkHatchingTest::Says(observer, true, "ToneGamma must be finite", "NaN gamma is refused");
  ok &= Check(style->GetToneGamma() == 1.5, "a refused gamma keeps the old one");
  style->SetToneGamma(100.0);
  ok &= vtkHatchingTest::Says(observer, false, "outside [0.05, 20]", "gamma 100 warns");
  ok &= Check(style->GetToneGamma() == 20.0, "gamma 100 is clamped to 20");
  style->SetToneGamma(1.0);
  ok &= Check(scene.Mapper->GetShaderBuildCount() == built &&
      scene.Mapper->GetPatternUploadCount() == uploaded,
    "6 frames of changed ToneGamma and ToneCurve: no shader build, no upload");
  return ok ? 0 : 1;
}
