// SPDX-License-Identifier: BSD-3-Clause
// The light's tone without the surface colour (vtkHatchingStyle::LightTone).
//
// A unit quad fills the window face-on; one directional scene light falls on it at 60
// degrees from its normal (diffuse 1, ambient 0, specular 0), so a white material is lit
// to 0.5 everywhere. The quad is coloured by VTK's default colormap (red to blue across
// x, 32 cells). The mean ink of 10 columns across it is measured (line screen halftone
// in screen space):
//  1. by default (automatic: the quad is coloured by scalars) the ink is the light's: every
//     column within 0.06 of 0.5, and the spread (most minus least inked column) below
//     0.04;
//  2. LightOnlyTone draws the same picture as the default;
//  3. LitColorTone (the negative control, the tone before this setting existed): ink
//     1 - 0.5 luminance(colour) per column within 0.06, spread above 0.15;
//  4. without scalars, a grey actor (0.5) keeps its lit colour's tone by default (ink
//     within 0.06 of 0.75) and draws 0.5 with LightOnlyTone; a red actor (1, 0, 0) draws
//     the light's 0.5 by default and 1 - 0.5 * 0.2126 with LitColorTone; a white actor
//     draws the same picture (to the byte) in all three settings.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
constexpr int Columns = 10;

double Luminance(const double rgb[3])
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

// mean ink of each column (x from 15 to 285 in 10 columns of 27 pixels, y 20 to 280)
std::vector<double> ColumnInk(vtkImageData* image)
{
  std::vector<double> ink;
  for (int c = 0; c < Columns; ++c)
  {
    const int x0 = 15 + 27 * c;
    ink.push_back(vtkHatchingTest::MeanInk(image, x0, x0 + 27, 20, 280));
  }
  return ink;
}

double Spread(const std::vector<double>& ink)
{
  return *std::max_element(ink.begin(), ink.end()) - *std::min_element(ink.begin(), ink.end());
}

std::string List(const std::vector<double>& values)
{
  std::string text;
  for (double v : values)
  {
    text += (text.empty() ? "" : " ") + Num(v);
  }
  return text;
}
}

int TestHatchingLightTone(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(32, 1);
  plane->Update();
  vtkNew<vtkPolyData> quad;
  quad->DeepCopy(plane->GetOutput());
  vtkNew<vtkFloatArray> value; // 0 on the left edge, 1 on the right edge
  value->SetName("value");
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    double p[3];
    quad->GetPoint(i, p);
    value->InsertNextValue(static_cast<float>(p[0] + 0.5));
  }
  quad->GetPointData()->SetScalars(value);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  scene.Mapper->SetInputData(quad);
  scene.Mapper->SetScalarRange(0.0, 1.0); // VTK's default colormap: red (0) to blue (1)
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  vtkNew<vtkLight> light; // 60 degrees from the quad's normal: a white quad lit to 0.5
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(std::sqrt(3.0) / 2.0, 0.0, 0.5);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(light);
  vtkProperty* property = scene.Actor->GetProperty();
  property->SetAmbient(0.0);
  property->SetDiffuse(1.0);
  property->SetSpecular(0.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetCoordinateModeToScreenSpace();
  ok &= Check(style->GetLightTone() == vtkHatchingStyle::AutomaticLightTone,
    "the default light tone is automatic");

  auto render = [&](int lightTone, const std::string& name)
  {
    style->SetLightTone(lightTone);
    scene.Window->Render();
    auto image = vtkHatchingTest::Capture(scene.Window);
    vtkHatchingTest::Save(image, argc, argv, "TestHatchingLightTone-" + name);
    return image;
  };

  // 1. the default on a colormapped quad: the light's tone, the same across the colormap
  auto automatic = render(vtkHatchingStyle::AutomaticLightTone, "colormap-automatic");
  const std::vector<double> light0 = ColumnInk(automatic);
  for (int c = 0; c < Columns; ++c)
  {
    ok &= Check(std::abs(light0[c] - 0.5) < 0.06,
      "colormap, automatic: column " + std::to_string(c) + " ink " + Num(light0[c]) +
        ", expected the light's 0.5");
  }
  ok &= Check(Spread(light0) < 0.04,
    "colormap, automatic: ink spread " + Num(Spread(light0)) + " (" + List(light0) +
      "), expected below 0.04");

  // 2. light only: the same picture
  auto lightOnly = render(vtkHatchingStyle::LightOnlyTone, "colormap-lightonly");
  ok &= Check(vtkHatchingTest::DifferingBytes(automatic, lightOnly) == 0,
    "colormap: light only draws what the default draws (" +
      std::to_string(vtkHatchingTest::DifferingBytes(automatic, lightOnly)) + " bytes differ)");

  // 3. the lit colour: the colormap sets much of the tone
  auto lit = render(vtkHatchingStyle::LitColorTone, "colormap-litcolor");
  const std::vector<double> litInk = ColumnInk(lit);
  vtkScalarsToColors* lut = scene.Mapper->GetLookupTable();
  for (int c = 0; c < Columns; ++c)
  {
    // the column's middle in x, as a scalar value
    const double v = (15 + 27 * c + 13.5) / 300.0;
    double rgb[3];
    lut->GetColor(v, rgb);
    const double expected = 1.0 - 0.5 * Luminance(rgb);
    ok &= Check(std::abs(litInk[c] - expected) < 0.06,
      "colormap, lit colour: column " + std::to_string(c) + " ink " + Num(litInk[c]) +
        ", expected " + Num(expected));
  }
  ok &= Check(Spread(litInk) > 0.15,
    "colormap, lit colour: ink spread " + Num(Spread(litInk)) + " (" + List(litInk) +
      "), expected above 0.15 (the colormap's tone)");

  // 4. an actor's colour without scalars
  scene.Mapper->ScalarVisibilityOff();
  struct Case
  {
    const char* Name;
    double Color[3];
    double Automatic, LightOnly, LitColor; // expected mean ink
  };
  const Case cases[] = { { "grey", { 0.5, 0.5, 0.5 }, 0.75, 0.5, 0.75 },
    { "red", { 1.0, 0.0, 0.0 }, 0.5, 0.5, 1.0 - 0.5 * 0.2126 },
    { "white", { 1.0, 1.0, 1.0 }, 0.5, 0.5, 0.5 } };
  for (const Case& test : cases)
  {
    property->SetColor(test.Color[0], test.Color[1], test.Color[2]);
    const std::string name = test.Name;
    std::vector<vtkSmartPointer<vtkImageData>> images;
    const int tones[3] = { vtkHatchingStyle::AutomaticLightTone, vtkHatchingStyle::LightOnlyTone,
      vtkHatchingStyle::LitColorTone };
    const double expected[3] = { test.Automatic, test.LightOnly, test.LitColor };
    const char* tonesNames[3] = { "automatic", "light only", "lit colour" };
    for (int t = 0; t < 3; ++t)
    {
      images.push_back(render(tones[t], name + "-" + std::to_string(t)));
      const double ink = vtkHatchingTest::MeanInk(images.back(), 15, 285, 20, 280);
      ok &= Check(std::abs(ink - expected[t]) < 0.06,
        name + " actor, " + tonesNames[t] + ": ink " + Num(ink) + ", expected " + Num(expected[t]));
    }
    if (name == "white")
    {
      for (int t = 1; t < 3; ++t)
      {
        const long differing = vtkHatchingTest::DifferingBytes(images[0], images[t]);
        ok &= Check(differing == 0,
          std::string("white actor: ") + tonesNames[t] + " draws what the default draws (" +
            std::to_string(differing) + " bytes differ)");
      }
    }
  }
  return ok ? 0 : 1;
}
