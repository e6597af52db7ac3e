// SPDX-License-Identifier: BSD-3-Clause
// Hardware picking sees hatched actors: vtkHardwareSelector and vtkPropPicker return the
// actor under the cursor, and the selector the cell, although the hatching rewrites the
// colour (VTK's picking code replaces it after the lighting code; opacity stays > 0).
//
// Two hatched actors: a sphere on the left (stroke map, texture coordinates) and a
// plane of 10 x 10 cells on the right (halftone, screen space). At several pixels the
// selector's actor and cell id are compared with a ray cast on the CPU (vtkCellPicker),
// and vtkPropPicker's actor with the actor the ray hits. Pixels on the paper must pick
// nothing.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellPicker.h"
#include "vtkDataObject.h"
#include "vtkHardwareSelector.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkPropPicker.h"
#include "vtkProperty.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkTransform.h"

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestIllustrationPicking(int, char*[])
{
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(48);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 300, 200);
  scene.Actor->SetPosition(-0.7, 0.0, 0.0);

  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(10, 10);
  vtkNew<vtkHatchingPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  planeMapper->GetStyle()->SetModeToHalftone();
  planeMapper->GetStyle()->SetCoordinateModeToScreenSpace();
  vtkNew<vtkActor> planeActor;
  planeActor->SetMapper(planeMapper);
  planeActor->SetPosition(0.7, 0.0, 0.0);
  planeActor->GetProperty()->SetColor(0.6, 0.6, 0.6);
  scene.Renderer->AddActor(planeActor);

  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  ok &= Check(ink > 0.05, "the scene is hatched (ink " + Num(ink) + ")");

  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.Renderer);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  selector->SetArea(0, 0, 299, 199);
  if (!selector->CaptureBuffers())
  {
    return Check(false, "the selector captured its buffers") ? 0 : 1;
  }

  vtkNew<vtkCellPicker> ray;
  ray->SetTolerance(0.0);
  vtkNew<vtkPropPicker> propPicker;
  // sphere (left), plane (right, rows 69..131), paper
  const int pixels[][2] = { { 80, 100 }, { 60, 130 }, { 100, 70 }, { 205, 100 }, { 230, 125 },
    { 185, 75 }, { 250, 110 }, { 150, 100 }, { 10, 10 } };
  int hits = 0;
  for (const auto& px : pixels)
  {
    const std::string where = "pixel (" + Num(px[0]) + ", " + Num(px[1]) + ")";
    ray->Pick(px[0], px[1], 0, scene.Renderer);
    vtkProp* expected = ray->GetProp3D();
    const vtkIdType expectedCell = expected ? ray->GetCellId() : -1;

    unsigned int p[2] = { static_cast<unsigned int>(px[0]), static_cast<unsigned int>(px[1]) };
    unsigned int out[2];
    vtkHardwareSelector::PixelInformation info = selector->GetPixelInformation(p, 0, out);
    vtkProp* selected = info.Valid ? info.Prop : nullptr;
    const vtkIdType cell = info.Valid ? info.AttributeID : -1;
    // a pixel centre may fall on a cell border, where rasterization and the ray
    // disagree: the selected cell must then touch the ray's hit point
    bool cellOk = cell == expectedCell;
    if (!cellOk && selected && selected == expected && cell >= 0)
    {
      auto* actor = vtkActor::SafeDownCast(selected);
      double hit[3];
      ray->GetPickPosition(hit);
      const double* position = actor->GetPosition();
      double x[3] = { hit[0] - position[0], hit[1] - position[1], hit[2] - position[2] };
      vtkPolyData* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
      double closest[3];
      double pcoords[3];
      double weights[64];
      double dist2 = 1.0;
      int subId = 0;
      data->GetCell(cell)->EvaluatePosition(x, closest, subId, pcoords, dist2, weights);
      cellOk = dist2 < 0.02 * 0.02; // about one pixel
    }
    ok &= Check(selected == expected && cellOk,
      "hardware selector at " + where + ": " + (selected ? selected->GetClassName() : "nothing") +
        (selected == scene.Actor     ? " (sphere)"
            : selected == planeActor ? " (plane)"
                                     : "") +
        ", cell " + Num(cell) + "; ray cast: cell " + Num(expectedCell));

    propPicker->Pick(px[0], px[1], 0, scene.Renderer);
    ok &= Check(propPicker->GetViewProp() == expected,
      "vtkPropPicker at " + where + " returns the actor the ray hits");
    hits += expected ? 1 : 0;
  }
  ok &= Check(hits == 7, "7 of the pixels lie on the actors (" + Num(hits) + ")");

  // an area selection finds both actors
  selector->SetArea(0, 0, 299, 199);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  bool sawSphere = false;
  bool sawPlane = false;
  for (unsigned int n = 0; n < selection->GetNumberOfNodes(); ++n)
  {
    vtkObjectBase* prop = selection->GetNode(n)->GetProperties()->Get(vtkSelectionNode::PROP());
    sawSphere |= prop == scene.Actor.GetPointer();
    sawPlane |= prop == planeActor.GetPointer();
  }
  ok &= Check(sawSphere && sawPlane, "an area selection lists both hatched actors");
  return ok ? 0 : 1;
}
