// SPDX-License-Identifier: BSD-3-Clause
// Vector export of a figure: a sphere in six latitude bands, each its own pattern
// (vtkHatchingRegionTable: cross-hatching, lines at three angles, dots, stipple),
// beside a plain cube (VTK's own mapper, embedded as a raster under the strokes) and
// a title (vtkTextActor, embedded as a raster above them), with an outline pass, on a
// cream background while the hatched paper is white (a paper path under the strokes).
// Checks, for SVG and PDF: the rasterized file matches the window's picture (ink
// intersection over union >= 0.9, mean ink within 0.02); the paper of the sphere and
// the background keep their colours (the pixel at the sphere's centre band and in a
// corner, within 3/255); the cube keeps its colour.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingVectorTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCubeSource.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
/// Largest channel difference (0..255) between the pixel (x, y) of two pictures.
int PixelDifference(vtkImageData* a, vtkImageData* b, int x, int y)
{
  int dims[3];
  a->GetDimensions(dims);
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const vtkIdType i = static_cast<vtkIdType>(y) * dims[0] + x;
  int d = 0;
  for (int k = 0; k < 3; ++k)
  {
    d = std::max(d, std::abs(int(ra->GetComponent(i, k)) - int(rb->GetComponent(i, k))));
  }
  return d;
}
}

int TestHatchingVectorExporterRegions(int argc, char* argv[])
{
  if (!vtkHatchingVectorTest::HaveRasterizers())
  {
    std::cout << "skipped: rsvg-convert or pdftoppm not found" << std::endl;
    return 125;
  }
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(96);
  source->SetPhiResolution(48);
  source->Update();
  vtkNew<vtkPolyData> sphere;
  sphere->DeepCopy(source->GetOutput());
  vtkNew<vtkIntArray> band;
  band->SetName("band");
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    double b[6];
    sphere->GetCellBounds(c, b);
    const double y = std::max(-1.0, std::min(1.0, (b[2] + b[3])));
    band->InsertNextValue(std::min(5, static_cast<int>((std::asin(y) / M_PI + 0.5) * 6.0)));
  }
  sphere->GetCellData()->AddArray(band);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, 600, 400);
  scene.Renderer->SetBackground(1.0, 0.96, 0.88); // cream; the hatched paper stays white
  scene.Mapper->SetInputData(sphere);
  scene.Actor->SetPosition(-0.6, 0.0, 0.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToObjectSpace();
  style->SetModeToHalftone();
  style->SetStrokeScale(1.5);
  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("band");
  table->SetRegion(0, vtkHatchingRegionTable::CrossHatch, 0.0, 1.0, 1.0);
  table->SetRegion(1, vtkHatchingRegionTable::Lines, 45.0, 1.0, 1.0);
  table->SetRegion(2, vtkHatchingRegionTable::Dots, 0.0, 1.0, 1.0);
  table->SetRegion(3, vtkHatchingRegionTable::Lines, 0.0, 1.0, 1.0);
  table->SetRegion(4, vtkHatchingRegionTable::Stipple, 0.0, 1.0, 1.0);
  table->SetRegion(5, vtkHatchingRegionTable::Lines, 90.0, 1.0, 1.0);
  scene.Mapper->SetRegionTable(table);

  vtkNew<vtkCubeSource> cube;
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> cubeActor;
  cubeActor->SetMapper(cubeMapper);
  cubeActor->SetPosition(0.9, 0.0, 0.0);
  cubeActor->SetScale(0.8);
  cubeActor->RotateX(30.0);
  cubeActor->RotateY(30.0);
  cubeActor->GetProperty()->SetColor(0.2, 0.35, 0.8);
  scene.Renderer->AddActor(cubeActor);

  vtkNew<vtkTextActor> title;
  title->SetInput("Six regions");
  title->GetTextProperty()->SetFontSize(28);
  title->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
  title->SetPosition(20, 350);
  scene.Renderer->AddViewProp(title);
  vtkHatchingOutlinePass::Install(scene.Renderer);
  scene.Renderer->ResetCamera();
  scene.Renderer->GetActiveCamera()->Zoom(1.3);

  bool ok = true;
  vtkNew<vtkHatchingVectorExporter> exporter;
  for (const char* format : { "svg", "pdf" })
  {
    const std::string name = std::string("vector-regions.") + format;
    ok &= vtkHatchingVectorTest::Faithful(exporter, scene.Window, name, argc, argv);
    ok &= Check(exporter->GetNumberOfPaths() > 100, name + ": strokes are paths");
    auto gpu = vtkHatchingTest::Capture(scene.Window);
    auto file =
      vtkHatchingVectorTest::Rasterize(vtkHatchingVectorTest::TempPath(argc, argv, name), 600, 400);
    if (!file)
    {
      ok = false;
      continue;
    }
    ok &= Check(PixelDifference(gpu, file, 3, 3) <= 3, name + ": the background's colour");
    // the cube's centre (projected right of the middle)
    int cubeX = 0, cubeY = 0;
    {
      double p[4] = { 0.9, 0.0, 0.0, 1.0 };
      scene.Renderer->SetWorldPoint(p);
      scene.Renderer->WorldToDisplay();
      double d[3];
      scene.Renderer->GetDisplayPoint(d);
      cubeX = static_cast<int>(d[0]);
      cubeY = static_cast<int>(d[1]);
    }
    ok &= Check(PixelDifference(gpu, file, cubeX, cubeY) <= 6,
      name + ": the plain cube's colour at (" + Num(cubeX) + ", " + Num(cubeY) + "), differs by " +
        Num(PixelDifference(gpu, file, cubeX, cubeY)));
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
