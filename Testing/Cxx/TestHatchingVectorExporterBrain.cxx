// SPDX-License-Identifier: BSD-3-Clause
// Vector export of real data: the brain isosurface (Colin 27 of Debian's mricron-data,
// shrunk by 3, smoothed, strokes along its principal curvature directions, as
// TestHatchingBrain), at 800 x 800 with an outline pass (vtkHatchingOutlinePass), as
// SVG and PDF. Checks: the rasterized files match the window's picture (ink
// intersection over union >= 0.9, mean ink within 0.02) and the SVG is at most 5 MB.
// Without mricron-data the test reports skipped (125); the file is ch2bet.nii.gz in
// VTKHATCHING_MRICRON_DIR, else in /usr/share/mricron/templates.
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingVectorTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestHatchingVectorExporterBrain(int argc, char* argv[])
{
  const std::string path = vtkHatchingTest::FindBrain();
  if (path.empty() || !vtkHatchingVectorTest::HaveRasterizers())
  {
    std::cout << "skipped: needs ch2bet.nii.gz"
              << " (mricron-data), rsvg-convert (librsvg2-bin) and pdftoppm (poppler-utils)"
              << std::endl;
    return 125;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(vtkHatchingTest::MakeBrainSurface(reader->GetOutput(), 3));
  curvature->SetSmoothingLength(10.0);
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->Update();

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr, 800, 800);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToCurvatureAligned();
  scene.Mapper->SetInputConnection(strokes->GetOutputPort());
  scene.Actor->GetProperty()->SetAmbient(0.3);
  scene.Actor->GetProperty()->SetDiffuse(0.8);
  scene.Actor->GetProperty()->SetSpecular(0.2);
  scene.Actor->GetProperty()->SetSpecularPower(20.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  double centre[3];
  strokes->GetOutput()->GetCenter(centre);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - 500.0, centre[1], centre[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.45);
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(key);
  vtkHatchingOutlinePass::Install(scene.Renderer);

  bool ok = true;
  vtkNew<vtkHatchingVectorExporter> exporter;
  vtkHatchingVectorTest::Result svg;
  ok &=
    vtkHatchingVectorTest::Faithful(exporter, scene.Window, "vector-brain.svg", argc, argv, &svg);
  ok &= Check(
    svg.Bytes <= 5 * 1024 * 1024, "the brain's SVG has " + Num(svg.Bytes) + " bytes, <= 5 MB");
  ok &= vtkHatchingVectorTest::Faithful(exporter, scene.Window, "vector-brain.pdf", argc, argv);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
