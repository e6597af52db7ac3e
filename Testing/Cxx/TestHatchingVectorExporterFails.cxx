// SPDX-License-Identifier: BSD-3-Clause
// The comparison of the vector tests can fail: a lit sphere (halftone line screen,
// 400 x 400) is exported as SVG, then compared with pictures it should not match:
// - the window's picture after the camera turned up by 2 degrees (a shifted view): ink
//   intersection over union below 0.9;
// - the file written with the strokes removed (ink in the paper's colour) against the
//   window's picture with its black strokes: intersection over union below 0.1 and the
//   mean ink differs by more than 0.02.
// And the unchanged view matches (IoU >= 0.9), so the thresholds sit between the two.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingVectorTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestHatchingVectorExporterFails(int argc, char* argv[])
{
  if (!vtkHatchingVectorTest::HaveRasterizers())
  {
    std::cout << "skipped: rsvg-convert or pdftoppm not found" << std::endl;
    return 125;
  }
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 400, 400);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetStrokeScale(1.5);
  vtkNew<vtkHatchingVectorExporter> exporter;
  const std::string path = vtkHatchingVectorTest::TempPath(argc, argv, "vector-fails.svg");
  exporter->SetRenderWindow(scene.Window);
  exporter->SetFileName(path.c_str());

  // the same view matches
  scene.Window->Render();
  exporter->Write();
  auto file = vtkHatchingVectorTest::Rasterize(path, 400, 400);
  ok &= Check(file != nullptr, "rasterized");
  if (!file)
  {
    return EXIT_FAILURE;
  }
  const double same = vtkHatchingVectorTest::InkIoU(vtkHatchingTest::Capture(scene.Window), file);
  ok &= Check(same >= 0.9, "the same view: IoU " + Num(same) + " >= 0.9");

  // a shifted view does not
  scene.Renderer->GetActiveCamera()->Elevation(2.0);
  scene.Window->Render();
  const double shifted =
    vtkHatchingVectorTest::InkIoU(vtkHatchingTest::Capture(scene.Window), file);
  ok &= Check(shifted < 0.9, "a view turned up by 2 degrees: IoU " + Num(shifted) + " < 0.9");
  scene.Renderer->GetActiveCamera()->Elevation(-2.0);

  // a file without strokes does not
  style->SetInkColor(1.0, 1.0, 1.0);
  scene.Window->Render();
  exporter->Write();
  style->SetInkColor(0.0, 0.0, 0.0);
  scene.Window->Render();
  auto gpu = vtkHatchingTest::Capture(scene.Window);
  auto blank = vtkHatchingVectorTest::Rasterize(path, 400, 400);
  ok &= Check(blank != nullptr, "rasterized");
  if (!blank)
  {
    return EXIT_FAILURE;
  }
  const double removed = vtkHatchingVectorTest::InkIoU(gpu, blank);
  const double inkDifference =
    std::abs(vtkHatchingTest::MeanInk(gpu) - vtkHatchingTest::MeanInk(blank));
  ok &= Check(removed < 0.1, "strokes removed: IoU " + Num(removed) + " < 0.1");
  ok &= Check(inkDifference > 0.02, "strokes removed: mean ink differs by " + Num(inkDifference));
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
