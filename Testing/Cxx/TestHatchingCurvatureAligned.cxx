// SPDX-License-Identifier: BSD-3-Clause
// Curvature-aligned strokes (vtkHatchingStyle::CurvatureAligned on the coordinates of
// vtkCurvatureStrokeCoordinates):
// 1. orientation measured on the GPU's pixels: a cylinder of irregular triangles seen
//    from the side, unlit grey, line screen. At Angle 0 the strokes follow the maximum
//    curvature direction, so they run around the cylinder (horizontal on the screen);
//    at Angle 90 along its axis (vertical). The dominant orientation of the picture's
//    luminance gradient (structure tensor over the middle of the cylinder) must be
//    within 0.3 degrees of that (measured 0.03) and strongly oriented (coherence > 0.8).
// 2. regression image: a lit torus, cross-hatched by the default stroke map: one
//    family of strokes along the meridians, the other along the parallels; and the
//    PBR and geometry-shader (edges) paths hatch in this mode too.
// 3. fallback: without the coordinate array the mapper warns, naming the filter to
//    run, and draws exactly what object space (triplanar) placed per pixel draws (the
//    object space asked for with AutomaticCoordinates off). The default mode
//    (texture coordinates) on a mesh that has none draws the mapper's automatic
//    curvature-aligned coordinates (GetUsedCoordinateMode), without a warning, a
//    picture with ink that differs from object space's; with AutomaticCoordinates off
//    it warns and draws exactly what object space per pixel draws.
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::LineDifference;
using vtkHatchingTest::Num;
using vtkHatchingTest::Orientation;

namespace
{
const double Pi = 3.14159265358979323846;

/// A cylinder of radius 1 about the y axis, y in [0, 3], irregular triangles.
vtkSmartPointer<vtkPolyData> IrregularCylinder()
{
  const int around = 96;
  const int along = 49;
  std::uint64_t state = 5;
  auto next = [&state]()
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  vtkNew<vtkPoints> points;
  for (int j = 0; j < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double jj = (j == 0 || j == along - 1) ? 0.0 : 0.6 * (next() - 0.5);
      const double a = 2.0 * Pi * (i + 0.6 * (next() - 0.5)) / around;
      points->InsertNextPoint(std::sin(a), 3.0 * (j + jj) / (along - 1), std::cos(a));
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < along; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const vtkIdType a = j * around + i;
      const vtkIdType b = j * around + (i + 1) % around;
      const vtkIdType c = (j + 1) * around + (i + 1) % around;
      const vtkIdType d = (j + 1) * around + i;
      const bool flip = next() < 0.5;
      const vtkIdType t1[3] = { a, b, flip ? c : d };
      const vtkIdType t2[3] = { flip ? a : b, c, d };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}
}

int TestHatchingCurvatureAligned(int argc, char* argv[])
{
  bool ok = true;

  // 1. orientation on a cylinder
  vtkNew<vtkPolyDataNormals> cylinderNormals;
  cylinderNormals->SetInputData(IrregularCylinder());
  cylinderNormals->SplittingOff();
  cylinderNormals->Update();
  vtkPolyData* cylinder = cylinderNormals->GetOutput();
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(cylinder);
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->SetInputConnection(curvature->GetOutputPort());
  {
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
    vtkNew<vtkTest::ErrorObserver> warnings;
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
    scene.Mapper->SetInputConnection(strokes->GetOutputPort());
    vtkHatchingStyle* style = scene.Mapper->GetStyle();
    style->SetCoordinateModeToCurvatureAligned();
    style->SetModeToHalftone();
    style->SetScreenToLine();
    style->SetStrokeScale(1.5);
    scene.Actor->GetProperty()->LightingOff();
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(0.0, 1.5, 0.0);
    camera->SetPosition(0.0, 1.5, 10.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(1.6);
    scene.Renderer->ResetCameraClippingRange();
    const double expected[2] = { 90.0, 0.0 }; // gradient across the strokes
    const double angles[2] = { 0.0, 90.0 };
    for (int k = 0; k < 2; ++k)
    {
      style->SetAngle(angles[k]);
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      vtkHatchingTest::Save(image, argc, argv,
        "TestHatchingCurvatureAligned-cylinder-" + std::to_string(static_cast<int>(angles[k])));
      double angle = 0.0, coherence = 0.0;
      // the middle of the cylinder: it spans x in [56, 244], y in [9, 291]
      Orientation(image, 110, 190, 40, 260, angle, coherence);
      const double ink = vtkHatchingTest::MeanInk(image, 110, 190, 40, 260);
      std::ostringstream what;
      what << "cylinder, Angle " << angles[k] << ": gradient orientation " << angle
           << " deg (expected " << expected[k] << " +- 0.3), coherence " << coherence
           << " (> 0.8), ink " << ink << " (0.5 +- 0.1)";
      ok &= Check(
        LineDifference(angle, expected[k]) < 0.3 && coherence > 0.8 && std::fabs(ink - 0.5) < 0.1,
        what.str());
    }
    ok &= Check(
      !warnings->GetWarning(), "cylinder: no warning (" + warnings->GetWarningMessage() + ")");

    // 3. fallback: the plain cylinder has no coordinates; compare with object space
    scene.Mapper->SetInputData(cylinder);
    style->SetAngle(0.0);
    scene.Window->Render();
    ok &= vtkHatchingTest::Says(warnings, false, "vtkCurvatureStrokeCoordinates",
      "no coordinate array: warning naming the filter to run");
    auto fallback = vtkHatchingTest::Capture(scene.Window);
    style->SetCoordinateModeToObjectSpace();
    style->AutomaticCoordinatesOff(); // object space per pixel, not projected once
    scene.Window->Render();
    auto triplanar = vtkHatchingTest::Capture(scene.Window);
    style->AutomaticCoordinatesOn();
    ok &= Check(vtkHatchingTest::DifferingBytes(fallback, triplanar) == 0 &&
        vtkHatchingTest::MeanInk(fallback, 110, 190, 40, 260) > 0.3,
      "no coordinate array: drawn exactly as object space, not blank");
    warnings->Clear();
    // the default mode on a mesh without texture coordinates (an isosurface): the
    // mapper's own curvature-aligned coordinates, without a warning; with them off,
    // object space with a warning
    style->SetCoordinateModeToTextureCoordinates();
    scene.Mapper->SetInputData(nullptr);
    scene.Mapper->SetInputData(cylinder);
    scene.Window->Render();
    ok &= Check(scene.Mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned &&
        !warnings->GetWarning(),
      "no texture coordinates: automatic curvature-aligned coordinates, no warning (" +
        warnings->GetWarningMessage() + ")");
    auto automatic = vtkHatchingTest::Capture(scene.Window);
    ok &= Check(vtkHatchingTest::DifferingBytes(automatic, triplanar) > 0 &&
        vtkHatchingTest::MeanInk(automatic, 110, 190, 40, 260) > 0.3,
      "no texture coordinates: drawn otherwise than object space, not blank");
    style->AutomaticCoordinatesOff();
    scene.Window->Render();
    ok &= vtkHatchingTest::Says(
      warnings, false, "no texture coordinates", "automatic coordinates off: warning");
    auto fallbackTCoords = vtkHatchingTest::Capture(scene.Window);
    ok &= Check(vtkHatchingTest::DifferingBytes(fallbackTCoords, triplanar) == 0,
      "automatic coordinates off: drawn exactly as object space");
    style->AutomaticCoordinatesOn();
    // an array of the wrong size under the style's name: a warning saying so
    style->SetCoordinateModeToCurvatureAligned();
    style->SetCurvatureCoordinatesArrayName("Normals");
    scene.Window->Render();
    ok &= vtkHatchingTest::Says(
      warnings, false, "wrong type or size", "a 3-component coordinate array: warning");
    style->SetCurvatureCoordinatesArrayName("CurvatureStrokeCoordinates");
  }

  // 2. regression image: a lit torus, cross-hatched along both principal directions
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(120);
  source->SetVResolution(48);
  source->SetScalarModeToNone();
  vtkNew<vtkCleanPolyData> clean; // merge the parametric seams
  clean->SetInputConnection(source->GetOutputPort());
  clean->SetTolerance(1e-9);
  clean->ConvertPolysToLinesOff(); // drop the triangles that collapse
  clean->ConvertLinesToPointsOff();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(clean->GetOutputPort());
  normals->SplittingOff();
  vtkNew<vtkPrincipalCurvatureDirections> torusCurvature;
  torusCurvature->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkCurvatureStrokeCoordinates> torusStrokes;
  torusStrokes->SetInputConnection(torusCurvature->GetOutputPort());

  // other shader paths hatch too: physically based lighting and edge visibility (a
  // geometry shader, through which the stroke coordinates must pass)
  for (int path = 0; path < 2; ++path)
  {
    vtkHatchingTest::Scene other =
      vtkHatchingTest::MakeScene(torusStrokes->GetOutputPort(), 200, 200);
    other.Mapper->GetStyle()->SetCoordinateModeToCurvatureAligned();
    other.Mapper->GetStyle()->SetModeToHalftone();
    vtkProperty* property = other.Actor->GetProperty();
    if (path == 0)
    {
      property->SetInterpolationToPBR();
      property->SetMetallic(0.0);
      property->SetRoughness(0.6);
    }
    else
    {
      property->EdgeVisibilityOn();
      property->SetEdgeColor(0.0, 0.0, 0.0);
    }
    other.Window->Render();
    auto image = vtkHatchingTest::Capture(other.Window);
    const double ink = vtkHatchingTest::MeanInk(image);
    const double grey = vtkHatchingTest::GreyShare(image);
    ok &= Check(ink > 0.05 && ink < 0.8 && grey < 0.3,
      std::string(path == 0 ? "PBR" : "edges") + ", curvature-aligned: hatched (ink " + Num(ink) +
        ", grey share " + Num(grey) + ")");
  }

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(torusStrokes->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  scene.Mapper->GetStyle()->SetCoordinateModeToCurvatureAligned();
  scene.Mapper->GetStyle()->SetStrokeScale(2.0);
  scene.Actor->GetProperty()->SetSpecular(0.3);
  scene.Actor->GetProperty()->SetSpecularPower(30.0);
  scene.Renderer->GetActiveCamera()->Elevation(-55.0);
  scene.Renderer->GetActiveCamera()->OrthogonalizeViewUp();
  scene.Renderer->ResetCamera();
  scene.Renderer->GetActiveCamera()->Zoom(1.4);
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(key);
  scene.Window->Render();
  ok &= Check(!warnings->GetWarning(), "torus: no warning (" + warnings->GetWarningMessage() + ")");
  ok &= vtkRegressionTestImage(scene.Window) != vtkTesting::FAILED;
  return ok ? 0 : 1;
}
