// SPDX-License-Identifier: BSD-3-Clause
// Regions on a lit 3D surface in object space (triplanar): a sphere cut into a left
// and a right half by a cell array, then into latitude bands. Measured: the left half
// is solid ink and the right half is paper up to the border; a half with lines keeps
// the light's shading (more ink away from the headlight); then a regression image of
// six bands, each with its own pattern under the same light. With edge visibility (a
// geometry shader that must pass gl_PrimitiveID on) the regions stay.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSphereSource.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestHatchingRegionsSphere(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(96);
  source->SetPhiResolution(48);
  source->Update();
  vtkNew<vtkPolyData> sphere;
  sphere->DeepCopy(source->GetOutput());
  vtkNew<vtkIntArray> half;
  half->SetName("half");
  vtkNew<vtkIntArray> band;
  band->SetName("band");
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    double b[6];
    sphere->GetCellBounds(c, b);
    half->InsertNextValue(b[0] + b[1] < 0.0 ? 1 : 2);
    const double y = std::max(-1.0, std::min(1.0, (b[2] + b[3]))); // centre y / radius
    band->InsertNextValue(std::min(5, static_cast<int>((std::asin(y) / M_PI + 0.5) * 6.0)));
  }
  sphere->GetCellData()->AddArray(half);
  sphere->GetCellData()->AddArray(band);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  vtkNew<vtkTest::ErrorObserver> messages;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, messages);
  scene.Mapper->SetInputData(sphere);
  scene.Renderer->ResetCamera();
  scene.Mapper->GetStyle()->SetCoordinateModeToObjectSpace();
  scene.Mapper->GetStyle()->SetModeToHalftone();
  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("half");
  table->SetRegion(1, vtkHatchingRegionTable::Solid);
  table->SetRegion(2, vtkHatchingRegionTable::Blank);
  scene.Mapper->SetRegionTable(table);
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  // the sphere spans about x, y in [46, 254): boxes inside it on either side of x = 150
  double left = vtkHatchingTest::MeanInk(image, 80, 148, 110, 190);
  double right = vtkHatchingTest::MeanInk(image, 152, 220, 110, 190);
  ok &= Check(left > 0.99 && right < 0.01,
    "halves: solid left (ink " + Num(left) + "), blank right (ink " + Num(right) + ")");

  // lines at intensity 1: the light shades them (the headlight: the rim is darker)
  table->SetRegion(2, vtkHatchingRegionTable::Lines, 0.0, 1.0, 1.0);
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  const double centre = vtkHatchingTest::MeanInk(image, 152, 180, 130, 170);
  const double rim = vtkHatchingTest::MeanInk(image, 225, 245, 130, 170);
  ok &= Check(centre < 0.15 && rim > centre + 0.15,
    "lit lines: little ink facing the light (" + Num(centre) + "), more at the rim (" + Num(rim) +
      ")");

  // edge visibility: a geometry shader; the regions must pass through it
  table->SetRegion(2, vtkHatchingRegionTable::Blank);
  scene.Actor->GetProperty()->EdgeVisibilityOn();
  scene.Actor->GetProperty()->SetEdgeColor(1.0, 1.0, 1.0);
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  left = vtkHatchingTest::MeanInk(image, 80, 148, 110, 190);
  right = vtkHatchingTest::MeanInk(image, 152, 220, 110, 190);
  // the edges keep their (white) colour over the hatching (vtkHatchingPolyDataMapper's
  // HATCH_EDGE_MIX), so the solid left half is ink between its many edges only
  ok &= Check(left > 0.15 && right < 0.01,
    "edges (geometry shader): the left half is still ink between the white edges (" + Num(left) +
      "), the right blank (" + Num(right) + ")");
  scene.Actor->GetProperty()->EdgeVisibilityOff();

  // the bands, each its own pattern under the same headlight
  table->SetArrayName("band");
  table->RemoveAllRegions();
  table->SetRegion(0, vtkHatchingRegionTable::CrossHatch, 0.0, 1.0, 1.0);
  table->SetRegion(1, vtkHatchingRegionTable::Lines, 45.0, 1.0, 1.0);
  table->SetRegion(2, vtkHatchingRegionTable::Dots, 0.0, 1.0, 1.0);
  table->SetRegion(3, vtkHatchingRegionTable::Lines, 0.0, 1.0, 1.0);
  table->SetRegion(4, vtkHatchingRegionTable::Stipple, 0.0, 1.0, 1.0);
  table->SetRegion(5, vtkHatchingRegionTable::Lines, 90.0, 1.0, 1.0);
  scene.Mapper->GetStyle()->SetStrokeScale(1.5);
  scene.Renderer->GetActiveCamera()->Zoom(1.4);
  scene.Window->Render();
  ok &= Check(!messages->GetError(), "no error");
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result == vtkRegressionTester::PASSED ? 0 : 1;
}
