// SPDX-License-Identifier: BSD-3-Clause
// Composite datasets are hatched: vtkHatchingCompositePolyDataMapper draws every polydata
// leaf of a multiblock dataset with the hatching mapper, in every VTK version.
//
// 1. A multiblock holding one sphere draws exactly (byte for byte) what a
//    vtkHatchingPolyDataMapper draws for the sphere.
// 2. A multiblock of a sphere, a torus and a nested multiblock with a quad, plus an
//    image block (not polydata: one warning, not drawn): three blocks, all sharing the
//    style; bounds are the union of the leaves; the picture is byte for byte the one
//    three actors with hatching mappers draw, and unlike VTK's own composite mapper's
//    (vtkCompositePolyDataMapper2 before 9.5, vtkCompositePolyDataMapper since), whose
//    smooth shading has no full-ink strokes.
// 3. Settings reach the blocks: scalar visibility and clipping planes set on the
//    composite mapper are the blocks' after the next render.
#include "vtkHatchingCompositePolyDataMapper.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkVersionMacros.h"

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 5, 0)
#include "vtkCompositePolyDataMapper.h"
using vtkStockCompositeMapper = vtkCompositePolyDataMapper;
#else
#include "vtkCompositePolyDataMapper2.h"
using vtkStockCompositeMapper = vtkCompositePolyDataMapper2;
#endif

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
vtkSmartPointer<vtkPolyData> Moved(vtkAlgorithm* source, double x, double y, double scale)
{
  vtkNew<vtkTransform> transform;
  transform->Translate(x, y, 0);
  transform->Scale(scale, scale, scale);
  vtkNew<vtkTransformFilter> filter;
  filter->SetInputConnection(source->GetOutputPort());
  filter->SetTransform(transform);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutputDataObject(0));
  return out;
}

}

int TestIllustrationComposite(int argc, char* argv[])
{
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(48);
  sphere->Update();

  // 1. one block draws what the plain mapper draws
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  scene.Window->Render();
  auto plain = vtkHatchingTest::Capture(scene.Window);
  vtkNew<vtkMultiBlockDataSet> single;
  single->SetNumberOfBlocks(1);
  single->SetBlock(0, sphere->GetOutputDataObject(0));
  vtkNew<vtkHatchingCompositePolyDataMapper> composite;
  composite->SetInputDataObject(single);
  scene.Actor->SetMapper(composite);
  scene.Window->Render();
  auto one = vtkHatchingTest::Capture(scene.Window);
  const long differing = vtkHatchingTest::DifferingBytes(plain, one);
  ok &= Check(differing == 0 && vtkHatchingTest::MeanInk(one) > 0.05,
    "one block: the same picture as vtkHatchingPolyDataMapper (" + Num(differing) +
      " bytes differ)");

  // 2. several blocks, nested, and one that is not polydata
  vtkNew<vtkPlaneSource> quadSource;
  auto torus = vtkHatchingTest::MakeTorus();
  vtkNew<vtkMultiBlockDataSet> nested;
  nested->SetNumberOfBlocks(2);
  nested->SetBlock(0, Moved(quadSource, 0.0, -1.3, 1.6));
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 2);
  nested->SetBlock(1, image);
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(3);
  blocks->SetBlock(0, Moved(sphere, -1.0, 0.6, 1.5));
  blocks->SetBlock(1, Moved(torus, 1.0, 0.6, 0.6));
  blocks->SetBlock(2, nested);
  vtkNew<vtkTest::ErrorObserver> observer;
  composite->AddObserver(vtkCommand::WarningEvent, observer);
  composite->SetInputDataObject(blocks);
  composite->GetStyle()->SetModeToHalftone();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  scene.Renderer->ResetCamera();
  camera->Zoom(1.3);
  scene.Window->Render();
  auto hatched = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(hatched, argc, argv, "TestIllustrationComposite");
  ok &= vtkHatchingTest::Says(observer, false, "not polydata", "the image block is reported");
  ok &= Check(composite->GetNumberOfBlocks() == 3,
    "three polydata blocks drawn (" + Num(composite->GetNumberOfBlocks()) + ")");
  bool shared = true;
  for (int i = 0; i < composite->GetNumberOfBlocks(); ++i)
  {
    shared &= composite->GetBlockMapper(i)->GetStyle() == composite->GetStyle();
  }
  ok &= Check(shared, "the blocks share the composite mapper's style");
  const double* b = composite->GetBounds();
  ok &= Check(std::abs(b[0] - (-1.75)) < 0.01 && std::abs(b[1] - 1.84) < 0.01 &&
      std::abs(b[2] - (-2.1)) < 0.01 && std::abs(b[3] - 1.44) < 0.01,
    "bounds are the union of the leaves (" + Num(b[0]) + " " + Num(b[1]) + " " + Num(b[2]) + " " +
      Num(b[3]) + ")");

  // the same leaves as three actors with plain hatching mappers (sharing the style):
  // byte for byte the same picture
  scene.Actor->SetMapper(scene.Mapper);
  scene.Actor->VisibilityOff();
  vtkPolyData* leaves[3] = { vtkPolyData::SafeDownCast(blocks->GetBlock(0)),
    vtkPolyData::SafeDownCast(blocks->GetBlock(1)),
    vtkPolyData::SafeDownCast(nested->GetBlock(0)) };
  vtkSmartPointer<vtkActor> separate[3];
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkHatchingPolyDataMapper> mapper;
    mapper->SetInputData(leaves[i]);
    mapper->SetStyle(composite->GetStyle());
    separate[i] = vtkSmartPointer<vtkActor>::New();
    separate[i]->SetMapper(mapper);
    scene.Renderer->AddActor(separate[i]);
  }
  scene.Window->Render();
  auto reference = vtkHatchingTest::Capture(scene.Window);
  const long blockDiff = vtkHatchingTest::DifferingBytes(reference, hatched);
  ok &= Check(blockDiff == 0 && vtkHatchingTest::MeanInk(hatched) > 0.03,
    "three blocks: the same picture as three hatching mappers (" + Num(blockDiff) +
      " bytes differ, ink " + Num(vtkHatchingTest::MeanInk(hatched)) + ")");
  for (auto& actor : separate)
  {
    scene.Renderer->RemoveActor(actor);
  }
  scene.Actor->VisibilityOn();

  // VTK's own composite mapper shades instead. It gets the polydata leaves only: VTK
  // 9.7's vtkCompositePolyDataMapper crashes on the image block (a null dereference in
  // vtkAbstractMapper::GetGhostArray, called from RecursiveHasTranslucentGeometry)
  vtkNew<vtkMultiBlockDataSet> polyLeaves;
  polyLeaves->SetNumberOfBlocks(3);
  polyLeaves->SetBlock(0, blocks->GetBlock(0));
  polyLeaves->SetBlock(1, blocks->GetBlock(1));
  polyLeaves->SetBlock(2, nested->GetBlock(0));
  vtkNew<vtkStockCompositeMapper> stock;
  stock->SetInputDataObject(polyLeaves);
  stock->AddObserver(vtkCommand::WarningEvent, observer);
  stock->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Actor->SetMapper(stock);
  scene.Window->Render();
  auto shaded = vtkHatchingTest::Capture(scene.Window);
  observer->Clear();
  // the hatching draws full-ink strokes; VTK's shading of these bright surfaces does not
  auto fullInk = [](vtkImageData* picture)
  {
    long n = 0;
    for (int y = 0; y < 300; ++y)
    {
      for (int x = 0; x < 300; ++x)
      {
        n += vtkHatchingTest::MeanInk(picture, x, x + 1, y, y + 1) > 0.9 ? 1 : 0;
      }
    }
    return n;
  };
  const long hatchedFull = fullInk(hatched);
  const long stockFull = fullInk(shaded);
  ok &= Check(hatchedFull > 1000 && stockFull < hatchedFull / 10,
    "full-ink pixels: " + Num(hatchedFull) + " hatched, " + Num(stockFull) +
      " with VTK's composite mapper");

  // 3. settings reach the blocks
  scene.Actor->SetMapper(composite);
  composite->ScalarVisibilityOff();
  vtkNew<vtkPlane> clip;
  clip->SetOrigin(0, 0, 0);
  clip->SetNormal(0, 1, 0);
  composite->AddClippingPlane(clip);
  scene.Window->Render();
  auto clipped = vtkHatchingTest::Capture(scene.Window);
  bool copied = true;
  for (int i = 0; i < composite->GetNumberOfBlocks(); ++i)
  {
    copied &= !composite->GetBlockMapper(i)->GetScalarVisibility() &&
      composite->GetBlockMapper(i)->GetClippingPlanes() == composite->GetClippingPlanes();
  }
  const double below = vtkHatchingTest::MeanInk(clipped, 80, 220, 20, 110);
  ok &= Check(copied && below < 0.002,
    "scalar visibility and clipping planes reach the blocks (ink below the plane " + Num(below) +
      ")");
  scene.Actor->SetMapper(scene.Mapper);
  composite->ReleaseGraphicsResources(scene.Window);
  stock->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
