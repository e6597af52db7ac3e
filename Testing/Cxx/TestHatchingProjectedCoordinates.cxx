// SPDX-License-Identifier: BSD-3-Clause
// Object space precomputed: a mesh without texture coordinates that holds still and
// gets no curvature-aligned coordinates (a sphere, polygons other than triangles) is
// drawn with triplanar coordinates projected once per mesh, read from the mapper's
// GetUsedCoordinateMode and GetUsedProjectedCoordinates after each frame (200x200):
// - a sphere (vtkSphereSource, point normals, all umbilic), default style, stroke map
//   and line screen: object space, projected; its picture within a mean luminance
//   difference of 0.03 of the same style asked for object space explicitly (chosen per
//   pixel, not projected): the same placement, apart from where the projection changes
//   (on the polygons' edges instead of the line where two axes face the pixel alike);
// - a capped cylinder (quads and two 48-gons): object space, projected, ink, no error,
//   within 0.03 of the per-pixel placement; during hardware selection the input itself
//   is drawn: the selector's cell ids are below the input's number of cells;
// - the sphere coloured by a point scalar array (copied to the points duplicated on the
//   seams): projected, with ink and no error;
// - a second frame of each projects nothing again (the placement is kept): the mapper
//   builds no shader and rebuilds no buffer (its build count is unchanged).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCylinderSource.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <iostream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::WithoutTCoords;

namespace
{
struct Drawn
{
  int Mode = -1;
  bool Projected = false;
  double Ink = 0.0;
  vtkSmartPointer<vtkImageData> Image;
};

/// Draws `mesh` with `mode` (or the style's default with -1) and pattern `look`.
Drawn Draw(vtkPolyData* mesh, int mode, int look, vtkTest::ErrorObserver* observer, bool& unchanged,
  int argc, char* argv[], const std::string& name)
{
  vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
  s.Mapper->SetInputData(mesh);
  s.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  s.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkHatchingStyle* style = s.Mapper->GetStyle();
  if (look == 1)
  {
    style->SetModeToHalftone();
    style->SetScreenToLine();
  }
  if (mode >= 0)
  {
    style->SetCoordinateMode(mode);
  }
  s.Renderer->ResetCamera();
  s.Window->Render();
  Drawn d;
  d.Image = vtkHatchingTest::Capture(s.Window);
  d.Mode = s.Mapper->GetUsedCoordinateMode();
  d.Projected = s.Mapper->GetUsedProjectedCoordinates();
  d.Ink = vtkHatchingTest::MeanInk(d.Image);
  const int builds = s.Mapper->GetShaderBuildCount();
  s.Window->Render();
  unchanged = s.Mapper->GetShaderBuildCount() == builds &&
    s.Mapper->GetUsedProjectedCoordinates() == d.Projected;
  vtkHatchingTest::Save(d.Image, argc, argv, name);
  return d;
}

const int Object = vtkHatchingStyle::ObjectSpace;
}

int TestHatchingProjectedCoordinates(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkSphereSource> sphereSource;
  sphereSource->SetThetaResolution(64);
  sphereSource->SetPhiResolution(32);
  auto sphere = WithoutTCoords(sphereSource);
  vtkNew<vtkCylinderSource> cylinderSource;
  cylinderSource->SetResolution(48);
  cylinderSource->SetHeight(1.5);
  auto cylinder = WithoutTCoords(cylinderSource);

  struct Case
  {
    vtkPolyData* Mesh;
    int Look;
    std::string Name;
  };
  const Case cases[] = { { sphere, 0, "sphere, stroke map" }, { sphere, 1, "sphere, line screen" },
    { cylinder, 0, "capped cylinder, stroke map" } };
  int index = 0;
  for (const Case& c : cases)
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    bool unchanged = false;
    bool unchangedPixel = false;
    const std::string tag = "TestHatchingProjectedCoordinates-" + std::to_string(index++);
    const Drawn a = Draw(c.Mesh, -1, c.Look, observer, unchanged, argc, argv, tag + "-default");
    const Drawn b =
      Draw(c.Mesh, Object, c.Look, observer, unchangedPixel, argc, argv, tag + "-per-pixel");
    const double difference = vtkHatchingTest::MeanDifference(a.Image, b.Image);
    ok &= Check(a.Mode == Object && a.Projected && a.Ink > 0.05,
      c.Name + ": the default style draws object space from projected coordinates (mode " +
        std::to_string(a.Mode) + ", projected " + std::to_string(a.Projected) + ", ink " +
        Num(a.Ink) + ")");
    ok &= Check(b.Mode == Object && !b.Projected,
      c.Name + ": object space asked for is chosen per pixel (projected " +
        std::to_string(b.Projected) + ")");
    ok &= Check(difference < 0.03,
      c.Name + ": the projected picture within 0.03 of the per-pixel one (" + Num(difference) +
        ")");
    ok &= Check(unchanged && unchangedPixel, c.Name + ": a second frame builds nothing");
    ok &= Check(!observer->GetError(), c.Name + ": no error '" + observer->GetErrorMessage() + "'");
  }

  // point scalars, copied to the seam points
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto coloured = vtkSmartPointer<vtkPolyData>::New();
    coloured->DeepCopy(sphere);
    vtkNew<vtkFloatArray> height;
    height->SetName("height");
    for (vtkIdType i = 0; i < coloured->GetNumberOfPoints(); ++i)
    {
      height->InsertNextValue(static_cast<float>(coloured->GetPoint(i)[1]));
    }
    coloured->GetPointData()->SetScalars(height);
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
    s.Mapper->SetInputData(coloured);
    s.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    s.Mapper->ScalarVisibilityOn();
    s.Mapper->SetScalarRange(-0.5, 0.5);
    s.Renderer->ResetCamera();
    s.Window->Render();
    auto image = vtkHatchingTest::Capture(s.Window);
    ok &= Check(s.Mapper->GetUsedProjectedCoordinates() && vtkHatchingTest::MeanInk(image) > 0.05 &&
        !observer->GetError(),
      "a sphere coloured by point scalars draws from projected coordinates, with ink");
  }

  // hardware selection draws the input: the cylinder's cell ids
  {
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
    s.Mapper->SetInputData(cylinder);
    s.Renderer->ResetCamera();
    s.Window->Render();
    vtkIdType largest = -1;
    const vtkIdType count = vtkHatchingTest::SelectAll(
      s.Renderer, vtkDataObject::FIELD_ASSOCIATION_CELLS, 200, 200, largest);
    ok &= Check(count > 0 && largest < cylinder->GetNumberOfCells(),
      "cell selection returns the input's cell ids (" + std::to_string(count) + " ids, largest " +
        std::to_string(largest) + " of " + std::to_string(cylinder->GetNumberOfCells()) + ")");
  }
  return ok ? 0 : 1;
}
