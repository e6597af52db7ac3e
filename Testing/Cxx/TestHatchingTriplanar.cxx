// SPDX-License-Identifier: BSD-3-Clause
// Object-space (triplanar) coordinates on surfaces without texture coordinates: a
// sphere and, behind it, an isosurface of VTK's wavelet source, under a key light.
// No warning about texture coordinates is given, and the changes between the three
// projections keep the tone: on the unlit sphere, every 32x32 pixel patch over its
// middle has the ink of its grey level within 0.15 (no seam), both with the projection
// chosen per pixel (AutomaticCoordinates off; not projected) and projected once per
// mesh (the default for a mesh of polygons that holds still; projected), which the
// regression image shows lit.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cstring>
#include <sstream>

int TestHatchingTriplanar(int argc, char* argv[])
{
  bool halftone = false;
  for (int i = 1; i < argc; ++i)
  {
    halftone |= std::strcmp(argv[i], "-halftone") == 0;
  }
  vtkNew<vtkSphereSource> sphere; // normals, no texture coordinates
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  scene.Mapper->SetInputConnection(sphere->GetOutputPort());
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToObjectSpace();
  style->SetStrokeScale(1.6); // the default density suits larger pictures
  if (halftone)
  {
    style->SetModeToHalftone();
    style->SetAngle(30.0);
  }
  scene.Actor->RotateY(30.0);
  scene.Actor->RotateX(20.0);
  scene.Renderer->ResetCamera();
  scene.Renderer->GetActiveCamera()->Zoom(1.8);

  // seam check: unlit grey, ink measured in patches over the middle of the sphere, with
  // the projection chosen per pixel (AutomaticCoordinates off) and projected once per
  // mesh (the default for a sphere that holds still)
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  bool ok = true;
  for (const bool automatic : { false, true })
  {
    style->SetAutomaticCoordinates(automatic);
    scene.Window->Render();
    auto flat = vtkHatchingTest::Capture(scene.Window);
    const bool projected = scene.Mapper->GetUsedProjectedCoordinates();
    double lowest = 1.0;
    double highest = 0.0;
    // (patches of 32 pixels: at this stroke scale the built-in map's rows of one
    // direction lie up to 15 pixels apart, so a smaller patch holds a stroke or none)
    const int patch = 32;
    for (int y = 54; y + patch <= 246; y += patch)
    {
      for (int x = 54; x + patch <= 246; x += patch)
      {
        const int cx = x + patch / 2 - 150;
        const int cy = y + patch / 2 - 150;
        if (cx * cx + cy * cy > 84 * 84)
        {
          continue; // keep to the middle of the sphere
        }
        const double ink = vtkHatchingTest::MeanInk(flat, x, x + patch, y, y + patch);
        lowest = std::min(lowest, ink);
        highest = std::max(highest, ink);
      }
    }
    std::ostringstream seam;
    seam << (automatic ? "projected once per mesh" : "per pixel") << " (projected " << projected
         << "): grey 0.5: ink of every 32x32 patch in [" << lowest << ", " << highest
         << "], within 0.5 +- 0.15 (the changes of projection keep the tone)";
    ok &=
      vtkHatchingTest::Check(projected == automatic && lowest > 0.35 && highest < 0.65, seam.str());
  }
  scene.Actor->GetProperty()->LightingOn();
  scene.Actor->GetProperty()->SetColor(1.0, 1.0, 1.0);

  // a key light from the upper left and a weaker headlight: the headlight of the first
  // render at full strength and the key summed past 1 and left most of the sphere paper
  scene.Renderer->RemoveAllLights();
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.35);
  scene.Renderer->AddLight(head);
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  key->SetIntensity(0.75);
  scene.Renderer->AddLight(key);
  scene.Window->Render();

  ok &= vtkHatchingTest::Check(!warnings->GetWarning(),
    "object space needs no texture coordinates: no warning (" + warnings->GetWarningMessage() +
      ")");
  ok &= vtkRegressionTestImage(scene.Window) != vtkTesting::FAILED;
  return ok ? 0 : 1;
}
