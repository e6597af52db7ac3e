// SPDX-License-Identifier: BSD-3-Clause
// Real data: the brain of Debian's mricron-data (ch2bet.nii.gz, the Colin 27 brain,
// skull stripped), hatched along its principal curvature directions. The volume is
// shrunk by 3 (1 mm voxels to 3 mm) to keep the test a few seconds long and made into
// the gallery's surface (vtkHatchingTest::MakeBrainSurface: isosurface, smoothing,
// normals).
//
// Checks: every stage's time is printed and the whole pipeline stays under 120 s
// (about 5 s on an idle machine); the curvature filter solves its global field (no
// "could not be solved" or "inaccurate" warning; others, about the data, are allowed);
// the mapper gives no warning;
// the integrated stroke coordinates follow the filter's direction field (mean angle
// between the gradient of v and the minimum direction, over triangles where the
// field is well defined, anisotropy > 0.3, is below 10 degrees); the picture has
// ink and paper; regression image. Without mricron-data the test reports skipped
// (exit 125) with a message. The file is ch2bet.nii.gz in the folder named by the
// environment variable VTKHATCHING_MRICRON_DIR, else in /usr/share/mricron/templates.
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
double Seconds(std::chrono::steady_clock::time_point& since)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - since).count();
  since = now;
  return s;
}

/// Mean angle (degrees) between the gradient of coordinate `component` and the
/// point array `direction`, over triangles whose corners all have anisotropy > 0.3.
double FieldAngle(vtkPolyData* mesh, int component, const char* direction, vtkIdType& used)
{
  vtkDataArray* uv = mesh->GetPointData()->GetArray("CurvatureStrokeCoordinates");
  vtkDataArray* dir = mesh->GetPointData()->GetArray(direction);
  vtkDataArray* aniso = mesh->GetPointData()->GetArray("CurvatureAnisotropy");
  used = 0;
  if (!uv || !dir || !aniso)
  {
    return 90.0;
  }
  double sum = 0.0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    double p[3][3], s[3], d[3] = { 0, 0, 0 };
    bool defined = true;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType id = ids->GetId(k);
      mesh->GetPoint(id, p[k]);
      s[k] = uv->GetComponent(id, component);
      defined &= aniso->GetComponent(id, 0) > 0.3;
      double dk[3];
      dir->GetTuple(id, dk);
      const double sign = (dk[0] * d[0] + dk[1] * d[1] + dk[2] * d[2]) < 0.0 ? -1.0 : 1.0;
      for (int j = 0; j < 3; ++j)
      {
        d[j] += sign * dk[j];
      }
    }
    if (!defined)
    {
      continue;
    }
    double e1[3], e2[3];
    for (int j = 0; j < 3; ++j)
    {
      e1[j] = p[1][j] - p[0][j];
      e2[j] = p[2][j] - p[0][j];
    }
    const double d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
    const double d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
    const double d22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    const double det = d11 * d22 - d12 * d12;
    if (!(det > 0.0))
    {
      continue;
    }
    const double r1 = s[1] - s[0];
    const double r2 = s[2] - s[0];
    const double a = (r1 * d22 - r2 * d12) / det;
    const double b = (r2 * d11 - r1 * d12) / det;
    double g[3];
    for (int j = 0; j < 3; ++j)
    {
      g[j] = a * e1[j] + b * e2[j];
    }
    const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    const double dl = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(gl > 0.0) || !(dl > 0.0))
    {
      continue;
    }
    const double cosine = std::fabs(g[0] * d[0] + g[1] * d[1] + g[2] * d[2]) / (gl * dl);
    sum += std::acos(std::min(1.0, cosine)) * 180.0 / 3.14159265358979323846;
    ++used;
  }
  return used ? sum / used : 90.0;
}
}

int TestHatchingBrain(int argc, char* argv[])
{
  vtkSmartPointer<vtkImageData> volume = vtkHatchingTest::ReadBrain();
  if (!volume)
  {
    return 125;
  }
  bool ok = true;
  auto clock = std::chrono::steady_clock::now();
  const auto start = clock;

  double range[2];
  volume.GetPointer()->GetScalarRange(range);
  int dims[3];
  volume.GetPointer()->GetDimensions(dims);
  std::cout << "read " << vtkHatchingTest::FindBrain() << ": " << dims[0] << "x" << dims[1] << "x"
            << dims[2] << ", values " << range[0] << ".." << range[1] << ", " << Seconds(clock)
            << " s" << std::endl;

  // VTKHATCHING_BRAIN_SHRINK (1-4) times other resolutions (the baseline is at 3)
  const char* factor = std::getenv("VTKHATCHING_BRAIN_SHRINK");
  const int f = factor ? std::max(1, std::min(4, std::atoi(factor))) : 3;
  auto surface = vtkHatchingTest::MakeBrainSurface(volume.GetPointer(), f);
  std::cout << "isosurface, smoothing and normals: " << surface->GetNumberOfPolys()
            << " triangles, " << Seconds(clock) << " s" << std::endl;

  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(surface);
  curvature->SetSmoothingLength(10.0); // mm, as the gallery
  vtkNew<vtkTest::ErrorObserver> fieldWarnings;
  curvature->AddObserver(vtkCommand::WarningEvent, fieldWarnings);
  curvature->Update();
  std::cout << "curvature directions: " << Seconds(clock) << " s" << std::endl;
  // the data may warn (VTK 9.7's smoothing leaves zero-area triangles, which are
  // skipped), but the global field must be solved, and accurately
  const std::string field = fieldWarnings->GetWarningMessage();
  ok &= Check(field.find("could not be solved") == std::string::npos &&
      field.find("inaccurate") == std::string::npos,
    "the direction field is solved (" + field + ")");

  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->Update();
  std::cout << "stroke coordinates: " << Seconds(clock) << " s, "
            << "residual " << strokes->GetResidual() << ", " << strokes->GetNumberOfSeamEdges()
            << " seam edges of " << strokes->GetNumberOfTriangles() << " triangles" << std::endl;

  vtkIdType usedU = 0, usedV = 0;
  const double angleV = FieldAngle(strokes->GetOutput(), 1, "MinCurvatureDirection", usedV);
  const double angleU = FieldAngle(strokes->GetOutput(), 0, "MaxCurvatureDirection", usedU);
  ok &= Check(angleV < 10.0 && angleU < 10.0 && usedV > 1000,
    "the coordinates follow the field where it is defined: mean " + Num(angleU) + " deg (u), " +
      Num(angleV) + " deg (v) over " + Num(usedV) + " triangles, < 10");

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  vtkNew<vtkTest::ErrorObserver> warnings;
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetCoordinateModeToCurvatureAligned();
  scene.Mapper->SetInputConnection(strokes->GetOutputPort());
  style->SetStrokeScale(1.5);
  scene.Actor->GetProperty()->SetAmbient(0.3); // lift the deep folds a little
  scene.Actor->GetProperty()->SetDiffuse(0.8);
  scene.Actor->GetProperty()->SetSpecular(0.2);
  scene.Actor->GetProperty()->SetSpecularPower(20.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  double centre[3];
  strokes->GetOutput()->GetCenter(centre);
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - 500.0, centre[1], centre[2]); // from the left
  camera->SetViewUp(0.0, 0.0, 1.0);
  scene.Renderer->ResetCamera();
  camera->Zoom(1.45);
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.0);
  key->SetFocalPoint(0.0, 0.0, 0.0);
  scene.Renderer->AddLight(key);
  scene.Window->Render();
  std::cout << "first frame: " << Seconds(clock) << " s" << std::endl;
  const double total = std::chrono::duration<double>(clock - start).count();
  // a bound for hangs and gross regressions only: the machine may be shared (5 s
  // alone here, 23 s beside a parallel test run)
  ok &= Check(total < 120.0, "the whole pipeline in " + Num(total) + " s (< 120)");
  ok &= Check(!warnings->GetWarning(), "no warning (" + warnings->GetWarningMessage() + ")");
  auto image = vtkHatchingTest::Capture(scene.Window);
  const double ink = vtkHatchingTest::MeanInk(image);
  ok &= Check(ink > 0.08 && ink < 0.6, "ink and paper: mean ink " + Num(ink));
  ok &= vtkRegressionTestImage(scene.Window) != vtkTesting::FAILED;
  return ok ? 0 : 1;
}
