// SPDX-License-Identifier: BSD-3-Clause
// A normal map (vtkProperty::SetNormalTexture, with tangents) changes the intensity I
// that the hatching follows, so single strokes respond to fine relief.
//
// A face-on quad under one light from the left (45 degrees), diffuse 1, ambient 0, is
// given a normal map of vertical stripes whose normals lean alternately towards the
// light and away from it by 30 degrees. VTK's lighting then gives I = cos(15) = 0.97
// on the stripes facing the light and cos(75) = 0.26 on the others; without the map
// I = cos(45) = 0.71 everywhere. The ink measured in the middle of each stripe must
// follow 1 - I within 0.08: the hatching draws the relief. The picture is also compared
// with a baseline.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataTangents.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkTexture.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestIllustrationNormalMap(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(triangles->GetOutputPort());
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(tangents->GetOutputPort());
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  vtkProperty* property = scene.Actor->GetProperty();
  property->SetAmbient(0.0);
  property->SetDiffuse(1.0);
  property->SetSpecular(0.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetCoordinateModeToScreenSpace();
  style->SetAngle(90); // strokes across the stripes

  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(-1, 0, 1);
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);

  // 4 pairs of stripes across the texture (u), 16 texels each
  const int width = 128;
  vtkNew<vtkImageData> map;
  map->SetDimensions(width, 4, 1);
  map->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const double s = std::sin(M_PI / 6.0);
  const double c = std::cos(M_PI / 6.0);
  for (int y = 0; y < 4; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double nx = (x / 16) % 2 == 0 ? -s : s; // towards the light, away from it
      auto* p = static_cast<unsigned char*>(map->GetScalarPointer(x, y, 0));
      p[0] = static_cast<unsigned char>(std::lround((nx * 0.5 + 0.5) * 255));
      p[1] = 128;
      p[2] = static_cast<unsigned char>(std::lround((c * 0.5 + 0.5) * 255));
    }
  }
  vtkNew<vtkTexture> normals;
  normals->SetInputData(map);
  normals->InterpolateOff();
  normals->RepeatOn();

  scene.Window->Render();
  auto flat = vtkHatchingTest::Capture(scene.Window);
  property->SetNormalTexture(normals);
  scene.Window->Render();
  auto relief = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(relief, argc, argv, "TestIllustrationNormalMap");

  const double flatInk = vtkHatchingTest::MeanInk(flat, 10, 290, 10, 290);
  ok &= Check(std::abs(flatInk - (1 - std::sqrt(0.5))) < 0.08,
    "without the map: ink " + Num(flatInk) + ", expected " + Num(1 - std::sqrt(0.5)));
  // stripe k spans pixels [k * 300 / 8, (k + 1) * 300 / 8)
  for (int k = 0; k < 8; ++k)
  {
    const int x0 = k * 300 / 8 + 8;
    const int x1 = (k + 1) * 300 / 8 - 8;
    const double ink = vtkHatchingTest::MeanInk(relief, x0, x1, 20, 280);
    const double expected = k % 2 == 0 ? 1 - std::cos(M_PI / 12) : 1 - std::cos(5 * M_PI / 12);
    ok &= Check(std::abs(ink - expected) < 0.08,
      "stripe " + Num(k) + (k % 2 == 0 ? " (towards the light)" : " (away)") + ": ink " + Num(ink) +
        ", expected " + Num(expected));
  }
  // and the picture against its baseline
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkTesting::FAILED ? 0 : 1;
}
