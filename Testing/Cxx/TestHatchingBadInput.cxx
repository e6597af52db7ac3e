// SPDX-License-Identifier: BSD-3-Clause
// Bad input gets a clear message and a safe fallback, never a crash or a blank
// picture: out-of-range and NaN parameters, missing and mismatched layer images, a
// malformed stroke map, meshes without normals or texture coordinates, curvature
// arrays of the wrong size, empty data.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <limits>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Says;

namespace
{
// ink is drawn, and it is ink on paper, not a flat or black window
bool DrawsHatching(vtkHatchingTest::Scene& scene, const std::string& what)
{
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  const double ink = vtkHatchingTest::MeanInk(image);
  const double grey = vtkHatchingTest::GreyShare(image);
  std::ostringstream s;
  s << what << ": still draws hatching (ink " << ink << ", grey share " << grey << ")";
  return Check(ink > 0.03 && ink < 0.9 && grey < 0.3, s.str());
}

}

int TestHatchingBadInput(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;

  // parameters
  vtkNew<vtkHatchingStyle> style;
  style->AddObserver(vtkCommand::ErrorEvent, observer);
  style->AddObserver(vtkCommand::WarningEvent, observer);
  style->SetSharpness(std::nan(""));
  ok &= Says(observer, true, "Sharpness must be a finite", "NaN sharpness is refused");
  ok &= Check(style->GetSharpness() == 4.0, "sharpness keeps 4");
  style->SetSharpness(std::numeric_limits<double>::infinity());
  ok &= Says(observer, true, "Sharpness must be a finite", "infinite sharpness is refused");
  style->SetSharpness(0.0);
  ok &= Says(observer, false, "below 1", "zero sharpness warns");
  ok &= Check(style->GetSharpness() == 1.0, "zero sharpness becomes 1");
  style->SetSharpness(-3.0);
  ok &= Says(observer, false, "below 1", "negative sharpness warns");
  ok &= Check(style->GetSharpness() == 1.0, "negative sharpness becomes 1");
  style->SetStrokeScale(0.0);
  ok &= Says(observer, true, "StrokeScale must be", "zero scale is refused");
  style->SetStrokeScale(-2.0);
  ok &= Says(observer, true, "StrokeScale must be", "negative scale is refused");
  style->SetStrokeScale(std::nan(""));
  ok &= Says(observer, true, "StrokeScale must be", "NaN scale is refused");
  ok &= Check(style->GetStrokeScale() == 1.0, "scale keeps 1");
  style->SetAngle(std::nan(""));
  ok &= Says(observer, true, "Angle must be finite", "NaN angle is refused");
  style->SetInkColor(2.0, -1.0, 0.5);
  ok &= Says(observer, false, "clamped", "out-of-range ink colour warns");
  ok &= Check(style->GetInkColor()[0] == 1.0 && style->GetInkColor()[1] == 0.0,
    "ink colour clamped to [0,1]");

  // a missing layer image: the reader fails. On VTK 9.1 the stroke-map source still
  // runs and makes its procedural layers instead (and says so); on 9.7 the reader's
  // REQUEST_INFORMATION fails, the pipeline stops there, the source's output stays empty,
  // and the style says so and draws its default map. Either way an error names the
  // fallback and hatching is drawn.
  {
    vtkNew<vtkTest::ErrorObserver> readerErrors;
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName("/nonexistent/layer0.png");
    reader->AddObserver(vtkCommand::ErrorEvent, readerErrors);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, readerErrors);
    vtkNew<vtkStrokeMapSource> source;
    source->AddObserver(vtkCommand::ErrorEvent, readerErrors);
    source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, readerErrors);
    source->AddInputConnection(reader->GetOutputPort());
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
    scene.Mapper->GetStyle()->SetStrokeMapConnection(source->GetOutputPort());
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::ErrorEvent, observer);
    scene.Window->Render();
    const std::string pipeline = readerErrors->GetErrorMessage();
    const std::string style = observer->GetErrorMessage();
    const bool sourceFellBack = pipeline.find("Using procedural layers") != std::string::npos;
    const bool styleFellBack = style.find("using the built-in stroke map") != std::string::npos;
    readerErrors->Clear();
    observer->Clear();
    ok &= Check(pipeline.find("/nonexistent/layer0.png") != std::string::npos,
      "missing layer file: the reader names the file");
    ok &= Check(sourceFellBack || styleFellBack,
      std::string("missing layer file: the fallback is reported (") +
        (sourceFellBack     ? "procedural layers"
            : styleFellBack ? "default map"
                            : "none") +
        ")");
    ok &= DrawsHatching(scene, "missing layer file");
  }

  // layers of different sizes
  {
    vtkNew<vtkImageData> a;
    a->SetDimensions(16, 16, 1);
    a->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    a->GetPointData()->GetScalars()->Fill(255.0); // defined texels (valgrind)
    vtkNew<vtkImageData> b;
    b->SetDimensions(8, 16, 1);
    b->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    b->GetPointData()->GetScalars()->Fill(255.0);
    vtkNew<vtkStrokeMapSource> source;
    source->AddObserver(vtkCommand::ErrorEvent, observer);
    source->AddInputData(a);
    source->AddInputData(b);
    source->Update();
    ok &= Says(observer, true, "Using procedural layers",
      "mismatched layer sizes: error and procedural fallback");
    ok &= Check(source->GetOutput()->GetDimensions()[0] == 256, "mismatched layers: usable map");
  }

  // a stroke map with three components given to the style: error, default map drawn
  {
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
    vtkNew<vtkImageData> rgb;
    rgb->SetDimensions(32, 32, 1);
    rgb->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    rgb->GetPointData()->GetScalars()->Fill(255.0);
    scene.Mapper->GetStyle()->SetStrokeMapData(rgb);
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::ErrorEvent, observer);
    ok &= DrawsHatching(scene, "RGB stroke map");
    ok &= Says(observer, true, "more than one component", "RGB stroke map: error");

    vtkNew<vtkImageData> empty;
    scene.Mapper->GetStyle()->SetStrokeMapData(empty);
    ok &= DrawsHatching(scene, "empty stroke map");
    ok &= Says(observer, true, "is empty", "empty stroke map: error");
  }

  // no normals: a warning, faceted tone, still hatching
  {
    auto sphere = vtkHatchingTest::MakeSphere(32);
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Mapper->GetStyle()->SetModeToHalftone();
    sphere->Update();
    vtkNew<vtkPolyData> bare;
    bare->DeepCopy(vtkPolyData::SafeDownCast(sphere->GetOutputDataObject(0)));
    bare->GetPointData()->SetNormals(nullptr);
    scene.Mapper->SetInputData(bare);
    ok &= DrawsHatching(scene, "mesh without normals");
    ok &= Says(observer, false, "no normals", "mesh without normals: warning");
  }

  // no texture coordinates: a warning, the strokes in object space (triplanar)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(24);
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Mapper->SetInputConnection(sphere->GetOutputPort());
    scene.Renderer->ResetCamera();
    ok &= DrawsHatching(scene, "mesh without texture coordinates");
    ok &= Says(observer, false, "no texture coordinates",
      "mesh without texture coordinates: warning (object-space fallback)");
    // warned once per input, not every frame
    scene.Window->Render();
    ok &= Check(!observer->GetWarning(), "the warning is not repeated every frame");
  }

  // curvature coordinates and seam distances shorter than the points (a hand-made or
  // corrupt array): the coordinates are refused with a warning (object space instead),
  // and with good coordinates a short seam array is left out (the strokes keep their
  // jitter): never read past their ends
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(24);
    sphere->Update();
    vtkNew<vtkPolyData> mesh;
    mesh->DeepCopy(sphere->GetOutput());
    const vtkIdType n = mesh->GetNumberOfPoints();
    vtkNew<vtkFloatArray> uv;
    uv->SetName("CurvatureStrokeCoordinates");
    uv->SetNumberOfComponents(2);
    uv->SetNumberOfTuples(n / 2);
    uv->FillValue(0.0f);
    mesh->GetPointData()->AddArray(uv);
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Mapper->GetStyle()->SetCoordinateModeToCurvatureAligned();
    scene.Mapper->SetInputData(mesh);
    scene.Renderer->ResetCamera();
    ok &= DrawsHatching(scene, "curvature coordinates shorter than the points");
    ok &= Says(observer, false, "wrong type or size",
      "curvature coordinates shorter than the points: warning (object-space fallback)");
    uv->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      uv->SetTuple2(i, p[0], p[1]);
    }
    vtkNew<vtkFloatArray> seams;
    seams->SetName("CurvatureStrokeSeamDistance");
    seams->SetNumberOfTuples(n / 3);
    seams->FillValue(0.0f);
    mesh->GetPointData()->AddArray(seams);
    mesh->Modified();
    ok &= DrawsHatching(scene, "seam distances shorter than the points");
    ok &= Check(scene.Mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned,
      "seam distances shorter than the points: the coordinates are still used");
  }

  // empty polydata: a warning, nothing drawn, no crash; paper stays paper
  {
    vtkNew<vtkPolyData> empty;
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
    scene.Mapper->SetInputData(empty);
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Window->Render();
    ok &= Says(observer, false, "nothing to hatch", "empty polydata: warning");
    ok &= Check(vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window)) < 0.001,
      "empty polydata: the window shows paper");
  }
  return ok ? 0 : 1;
}
