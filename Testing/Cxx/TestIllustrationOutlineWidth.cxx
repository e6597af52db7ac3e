// SPDX-License-Identifier: BSD-3-Clause
// vtkHatchingOutlinePass draws lines of the requested width, for every actor of the
// renderer, hatching and stock mappers mixed.
//
// Two face-on white quads (unlit, so the hatching leaves them paper), the left one drawn
// by the hatching mapper, the right one by VTK's stock mapper, on white paper. For each
// width W the ink summed across the quads' vertical edges (a row through the middle) is
// W within 0.25 pixel more than without the pass, on both quads; the quads' interiors and
// the paper away from the edges are left as they were. Then a cube (stock mapper, unlit white,
// turned so three faces show): its crease lines appear inside its silhouette, and disappear with
// creases off.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
double Ink(vtkImageData* image, int x, int y)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const unsigned char* p = rgb->GetPointer((y * dims[0] + x) * rgb->GetNumberOfComponents());
  return 1.0 - (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
}

// ink summed along row y over [x0, x1), averaged over rows y .. y + 9
double RowInk(vtkImageData* image, int x0, int x1, int y)
{
  double sum = 0;
  for (int r = 0; r < 10; ++r)
  {
    for (int x = x0; x < x1; ++x)
    {
      sum += Ink(image, x, y + r);
    }
  }
  return sum / 10.0;
}
}

int TestIllustrationOutlineWidth(int argc, char* argv[])
{
  bool ok = true;
  // quads x in [-0.8, -0.1] and [0.1, 0.8], y in [-0.5, 0.5]; the view spans [-1, 1]
  vtkNew<vtkPlaneSource> left;
  left->SetOrigin(-0.8, -0.5, 0);
  left->SetPoint1(-0.1, -0.5, 0);
  left->SetPoint2(-0.8, 0.5, 0);
  vtkNew<vtkPlaneSource> right;
  right->SetOrigin(0.1, -0.5, 0);
  right->SetPoint1(0.8, -0.5, 0);
  right->SetPoint2(0.1, 0.5, 0);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(left->GetOutputPort(), 300, 300);
  scene.Actor->GetProperty()->LightingOff();
  // halftone: white is clean paper (the default stroke map leaves about 5% ink at I = 1)
  scene.Mapper->GetStyle()->SetModeToHalftone();
  vtkNew<vtkPolyDataMapper> stock;
  stock->SetInputConnection(right->GetOutputPort());
  vtkNew<vtkActor> stockActor;
  stockActor->SetMapper(stock);
  stockActor->GetProperty()->LightingOff();
  scene.Renderer->AddActor(stockActor);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 1.0);

  // the drawing without outlines: the ink the outlines add is measured against it (the
  // hatching leaves a trace of ink even on white: line centres at I = 1)
  scene.Window->Render();
  auto reference = vtkHatchingTest::Capture(scene.Window);

  vtkHatchingOutlinePass* outline = vtkHatchingOutlinePass::Install(scene.Renderer);
  ok &= Check(outline && scene.Renderer->GetPass() == outline &&
      vtkHatchingOutlinePass::Install(scene.Renderer) == outline,
    "Install sets the pass once");

  // pixel x = (X + 1) * 150: edges at 30, 135 (hatching quad) and 165, 270 (stock quad)
  for (double width : { 1.0, 2.0, 3.0, 5.0 })
  {
    outline->SetWidth(width);
    scene.Window->Render();
    auto image = vtkHatchingTest::Capture(scene.Window);
    if (width == 3.0)
    {
      vtkHatchingTest::Save(image, argc, argv, "TestIllustrationOutlineWidth");
    }
    const int edges[4] = { 30, 135, 165, 270 };
    const char* names[4] = { "hatching quad, left edge", "hatching quad, right edge",
      "stock quad, left edge", "stock quad, right edge" };
    for (int e = 0; e < 4; ++e)
    {
      const double measured = RowInk(image, edges[e] - 8, edges[e] + 8, 140) -
        RowInk(reference, edges[e] - 8, edges[e] + 8, 140);
      ok &= Check(std::abs(measured - width) < 0.25,
        std::string(names[e]) + ": width " + Num(width) + ", measured " + Num(measured));
    }
    const double inside = std::abs(vtkHatchingTest::MeanInk(image, 40, 125, 90, 210) -
                            vtkHatchingTest::MeanInk(reference, 40, 125, 90, 210)) +
      vtkHatchingTest::MeanInk(image, 175, 260, 90, 210);
    const double paper = vtkHatchingTest::MeanInk(image, 0, 300, 240, 300);
    ok &= Check(inside < 0.002 && paper < 0.002,
      "width " + Num(width) + ": clean inside the quads (ink " + Num(inside) +
        ") and on the paper (" + Num(paper) + ")");
  }

  // creases of a cube
  outline->SetWidth(2.0);
  scene.Renderer->RemoveAllViewProps();
  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->GetProperty()->LightingOff();
  cubeActor->RotateX(30);
  cubeActor->RotateY(40);
  scene.Renderer->AddActor(cubeActor);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOff();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  auto creased = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(creased, argc, argv, "TestIllustrationOutlineCube");
  outline->CreasesOff();
  scene.Window->Render();
  auto silhouette = vtkHatchingTest::Capture(scene.Window);
  // inside the silhouette (a disc of radius 40 around the centre)
  double withCreases = 0;
  double without = 0;
  for (int y = 110; y < 190; ++y)
  {
    for (int x = 110; x < 190; ++x)
    {
      if ((x - 150) * (x - 150) + (y - 150) * (y - 150) < 40 * 40)
      {
        withCreases += Ink(creased, x, y);
        without += Ink(silhouette, x, y);
      }
    }
  }
  const double total = vtkHatchingTest::MeanInk(silhouette);
  ok &= Check(withCreases > 100 && without < 1 && total > 0.01,
    "cube: crease ink inside the silhouette " + Num(withCreases) + " pixels, " + Num(without) +
      " with creases off (silhouette ink " + Num(total) + ")");
  scene.Renderer->SetPass(nullptr);
  scene.Window->Render();
  outline->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
