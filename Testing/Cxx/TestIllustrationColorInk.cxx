// SPDX-License-Identifier: BSD-3-Clause
// Coloured ink: from the surface's colours (InkFromColor) and per actor (InkColor,
// PaperColor of each actor's style).
//
// 1. A face-on quad with a red and a blue half (cell colours) under one light at 60
//    degrees (light share cos 60 = 0.5) with InkFromColor: each half gets the same ink
//    coverage, 0.5 within 0.06 (black ink would give 1 - luminance: 0.89 and 0.96), in
//    its own colour: the inked pixels of the red half are red, of the blue half blue.
// 2. A regression image: a sphere coloured by height through a lookup table, its
//    strokes in the data's colours, next to a torus with dark blue ink on cream paper
//    (its own style).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestIllustrationColorInk(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(2, 1);
  plane->Update();
  vtkNew<vtkPolyData> quad;
  quad->DeepCopy(plane->GetOutput());
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->InsertNextTuple3(255, 0, 0);
  colours->InsertNextTuple3(0, 0, 255);
  quad->GetCellData()->SetScalars(colours);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  scene.Mapper->SetInputData(quad);
  scene.Mapper->SetColorModeToDirectScalars();
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  scene.Actor->GetProperty()->SetAmbient(0.0);
  scene.Actor->GetProperty()->SetDiffuse(1.0);
  scene.Actor->GetProperty()->SetSpecular(0.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetCoordinateModeToScreenSpace();
  style->InkFromColorOn();
  vtkNew<vtkLight> light; // 60 degrees from the quad's normal
  light->SetLightTypeToSceneLight();
  light->SetPosition(std::sin(M_PI / 3), 0, std::cos(M_PI / 3));
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationColorInk-quad");

  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (int half = 0; half < 2; ++half)
  {
    // coverage: how far each pixel is from the paper towards the half's colour
    const int target = half == 0 ? 0 : 2; // the channel that stays at 255
    double coverage = 0;
    double wrongHue = 0;
    long n = 0;
    for (int y = 10; y < 290; ++y)
    {
      for (int x = half * 150 + 10; x < half * 150 + 140; ++x)
      {
        const unsigned char* p = rgb->GetPointer((y * 300 + x) * 3);
        const int other = target == 0 ? 2 : 0;
        coverage += 1.0 - p[1] / 255.0; // green leaves paper as the ink comes
        wrongHue += std::abs(p[target] - 255) + std::abs(p[other] - p[1]);
        ++n;
      }
    }
    coverage /= n;
    wrongHue /= n;
    const char* name = half == 0 ? "red half" : "blue half";
    ok &= Check(std::abs(coverage - 0.5) < 0.06,
      std::string(name) + ": ink coverage " + Num(coverage) + " (the light's share 0.5)");
    ok &= Check(wrongHue < 8,
      std::string(name) + ": ink in the half's colour (mean deviation " + Num(wrongHue) +
        " of 255)");
  }

  // 2. the picture: data-coloured strokes and a per-actor ink
  auto sphere = vtkHatchingTest::MakeSphere(64);
  vtkNew<vtkElevationFilter> height;
  height->SetInputConnection(sphere->GetOutputPort());
  height->SetLowPoint(0, -0.5, 0);
  height->SetHighPoint(0, 0.5, 0);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.66, 0.0);
  lut->SetSaturationRange(0.9, 0.9);
  lut->SetValueRange(0.8, 0.8);
  lut->Build();
  scene.Renderer->RemoveAllLights();
  scene.Mapper->SetInputConnection(height->GetOutputPort());
  scene.Mapper->SetColorModeToMapScalars();
  scene.Mapper->SetLookupTable(lut);
  scene.Mapper->SetScalarRange(0, 1);
  style->SetModeToStrokeMap();
  style->SetCoordinateModeToTextureCoordinates();
  scene.Actor->SetPosition(-0.6, 0, 0);

  auto torus = vtkHatchingTest::MakeTorus();
  vtkNew<vtkHatchingPolyDataMapper> torusMapper;
  torusMapper->SetInputConnection(torus->GetOutputPort());
  torusMapper->GetStyle()->SetModeToHalftone();
  torusMapper->GetStyle()->SetInkColor(0.1, 0.15, 0.45);
  torusMapper->GetStyle()->SetPaperColor(0.98, 0.95, 0.85);
  vtkNew<vtkActor> torusActor;
  torusActor->SetMapper(torusMapper);
  torusActor->SetScale(0.3);
  torusActor->RotateX(60);
  torusActor->SetPosition(0.6, 0, 0);
  scene.Renderer->AddActor(torusActor);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetPosition(0, 0, 5.5);
  camera->SetFocalPoint(0, 0, 0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkTesting::FAILED ? 0 : 1;
}
