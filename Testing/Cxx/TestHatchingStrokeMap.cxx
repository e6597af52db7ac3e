// SPDX-License-Identifier: BSD-3-Clause
// Stroke map (seed Fig. 2-3) with three prioritized layers, under a key light from the
// upper left: the lit side shows layer 0 only, darker regions add the cross-hatching
// of layer 1, then the diagonals of layer 2, and the deepest shadows merge into black.
// Argument -torus draws a torus instead.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"

#include <cstring>

int TestHatchingStrokeMap(int argc, char* argv[])
{
  bool torus = false;
  for (int i = 1; i < argc; ++i)
  {
    torus |= std::strcmp(argv[i], "-torus") == 0;
  }
  vtkNew<vtkStrokeMapSource> strokes;
  strokes->AddLayer(0.0, 7.0, 1.5);  // layer 0: along u
  strokes->AddLayer(90.0, 7.0, 1.5); // layer 1: cross-hatching
  strokes->AddLayer(45.0, 6.0, 1.2); // layer 2: diagonals, darkest tones

  auto source = torus ? vtkHatchingTest::MakeTorus() : vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(source->GetOutputPort());
  scene.Mapper->GetStyle()->SetModeToStrokeMap();
  // some ambient light keeps the shadow side from going solid black
  scene.Actor->GetProperty()->SetAmbient(0.25);
  scene.Actor->GetProperty()->SetDiffuse(0.75);
  scene.Mapper->GetStyle()->SetStrokeMapConnection(strokes->GetOutputPort());
  if (torus)
  {
    scene.Renderer->GetActiveCamera()->Elevation(50.0);
    scene.Renderer->ResetCamera();
    scene.Renderer->GetActiveCamera()->Zoom(1.4);
  }
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.5);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(key);
  scene.Window->Render();
  return vtkRegressionTestImage(scene.Window) == vtkTesting::FAILED ? 1 : 0;
}
