// SPDX-License-Identifier: BSD-3-Clause
// The rule of the automatic stroke coordinates (vtkHatchingStyle::AutomaticCoordinates):
// which meshes without texture coordinates get curvature-aligned coordinates in the
// default TextureCoordinates mode, read from the mapper's GetUsedCoordinateMode,
// GetUsedProjectedCoordinates and GetAutomaticCoordinatesComputeCount after each frame (a
// render, then the capture of the picture, which renders again; 200x200, default style).
// Object space is projected once per mesh ("projected") for a mesh that holds still,
// chosen per pixel otherwise:
// - a triangulated cylinder (48 sides, no caps, texture coordinates removed): drawn
//   curvature-aligned, computed once, without a warning; a second frame computes nothing;
//   object space asked for then draws projected, without a warning, and the default
//   mode after it curvature-aligned again without computing;
// - the same cylinder with its quads: object space, projected, nothing computed, a
//   warning naming the cells other than triangles;
// - the cylinder with AutomaticCoordinatesMaximumPoints below its point count: object
//   space, projected, nothing computed, a warning naming the limit;
// - AutomaticCoordinates off: object space per pixel, nothing computed, a warning saying
//   so;
// - an input modified before every frame (a transform turned a degree each time, 6
//   frames, each a render and the capture's second render, as a movie is saved): the
//   first frame computes and draws curvature-aligned, the next five draw in object
//   space per pixel and compute nothing (one warning saying it changes at every render); the first
//   frame after it stops computes once more and draws curvature-aligned, the frame after
//   that computes nothing;
// - a sphere (vtkSphereSource, all umbilic): computed once, drawn in object space,
//   projected, a warning that there are no lines of curvature to follow; a second render computes
//   nothing;
// - the cylinder with one point set to NaN (the filters drop its triangles, the drawn
//   mesh gets them back on the input's points): drawn curvature-aligned, with ink, no
//   error;
// - the cylinder with every point at one place (the filters cannot compute): object
//   space (projected) after one computation, not computed again, one warning that the coordinates
//   could not be computed, no error;
// - the cylinder coloured by a point scalar array (the drawn mesh has more points than
//   the input, on its seam): drawn curvature-aligned, with ink and no error;
// - during hardware selection the input itself is drawn: the selector's point ids are
//   below the input's number of points.
// Every draw also has ink (the picture is not blank).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCylinderSource.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTriangleFilter.h"

#include <iostream>
#include <limits>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::Says;
using vtkHatchingTest::WithoutTCoords;

namespace
{
struct Draw
{
  int Mode;
  int Computed;
  double Ink;
  bool Projected;
};

Draw Render(vtkHatchingTest::Scene& scene)
{
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  return { scene.Mapper->GetUsedCoordinateMode(),
    scene.Mapper->GetAutomaticCoordinatesComputeCount(), vtkHatchingTest::MeanInk(image),
    scene.Mapper->GetUsedProjectedCoordinates() };
}

std::string Describe(const Draw& d)
{
  return " (mode " + std::to_string(d.Mode) + ", computed " + std::to_string(d.Computed) +
    ", ink " + Num(d.Ink) + ", projected " + std::to_string(d.Projected) + ")";
}

const int Curvature = vtkHatchingStyle::CurvatureAligned;
const int Object = vtkHatchingStyle::ObjectSpace;
}

int TestHatchingAutomaticCoordinatesRule(int, char*[])
{
  bool ok = true;
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(48);
  cylinder->SetHeight(2.0);
  cylinder->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  auto quads = WithoutTCoords(cylinder);
  auto tris = WithoutTCoords(triangles);

  auto scene = [](vtkPolyData* mesh, vtkTest::ErrorObserver* observer)
  {
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
    s.Mapper->SetInputData(mesh);
    s.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    s.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    s.Renderer->ResetCamera();
    return s;
  };

  // triangles: computed once, drawn curvature-aligned
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto s = scene(tris, observer);
    const Draw a = Render(s);
    const Draw b = Render(s);
    ok &= Check(a.Mode == Curvature && a.Computed == 1 && a.Ink > 0.02,
      "a triangle mesh is drawn curvature-aligned" + Describe(a));
    ok &= Check(
      b.Mode == Curvature && b.Computed == 1, "a second frame computes nothing" + Describe(b));
    ok &= Check(!observer->GetWarning() && !observer->GetError(),
      "no warning: '" + observer->GetWarningMessage() + observer->GetErrorMessage() + "'");
    // object space asked for in between: projected, and the curvature coordinates kept
    s.Mapper->GetStyle()->SetCoordinateModeToObjectSpace();
    const Draw object = Render(s);
    s.Mapper->GetStyle()->SetCoordinateModeToTextureCoordinates();
    const Draw back = Render(s);
    ok &= Check(object.Mode == Object && object.Projected && object.Computed == 1 &&
        back.Mode == Curvature && back.Computed == 1,
      "object space asked for in between is projected, and the curvature coordinates are "
      "not computed again" +
        Describe(object) + Describe(back));
    ok &= Check(!observer->GetWarning(),
      "object space asked for: no warning '" + observer->GetWarningMessage() + "'");
  }
  // quads
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto s = scene(quads, observer);
    const Draw a = Render(s);
    ok &= Check(a.Mode == Object && a.Computed == 0 && a.Ink > 0.02 && a.Projected,
      "a quad mesh is drawn in projected object space without computing" + Describe(a));
    ok &= Says(observer, false, "cells other than triangles", "the quad mesh's warning");
  }
  // over the point limit
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto s = scene(tris, observer);
    s.Mapper->GetStyle()->SetAutomaticCoordinatesMaximumPoints(tris->GetNumberOfPoints() - 1);
    const Draw a = Render(s);
    ok &= Check(a.Mode == Object && a.Computed == 0 && a.Ink > 0.02 && a.Projected,
      "a mesh over the point limit is drawn in projected object space without computing" +
        Describe(a));
    ok &= Says(observer, false, "AutomaticCoordinatesMaximumPoints", "the limit's warning");
  }
  // off
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto s = scene(tris, observer);
    s.Mapper->GetStyle()->AutomaticCoordinatesOff();
    const Draw a = Render(s);
    ok &= Check(a.Mode == Object && a.Computed == 0 && !a.Projected,
      "AutomaticCoordinates off: object space per pixel, nothing computed" + Describe(a));
    ok &= Says(observer, false, "AutomaticCoordinates is off", "the switch's warning");
  }
  // animated: modified before every render
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkTransform> turn;
    vtkNew<vtkTransformFilter> moving;
    moving->SetInputData(tris);
    moving->SetTransform(turn);
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(moving->GetOutputPort(), 200, 200);
    s.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    const Draw first = Render(s);
    ok &= Check(first.Mode == Curvature && first.Computed == 1,
      "an input's first frame computes" + Describe(first));
    bool still = true;
    for (int i = 0; i < 5; ++i)
    {
      turn->RotateZ(1.0);
      const Draw d = Render(s);
      still &= Check(d.Mode == Object && d.Computed == 1 && d.Ink > 0.02 && !d.Projected,
        "frame " + std::to_string(i + 2) +
          " of an input changed at every frame: object space per pixel, nothing computed" +
          Describe(d));
    }
    ok &= still;
    ok &= Says(observer, false, "changes at every render", "the animation's warning");
    const Draw stopped = Render(s);
    ok &= Check(stopped.Mode == Curvature && stopped.Computed == 2,
      "the first frame after the animation stops computes" + Describe(stopped));
    const Draw after = Render(s);
    ok &= Check(after.Mode == Curvature && after.Computed == 2,
      "the frame after that computes nothing" + Describe(after));
  }
  // umbilic
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(32);
    auto ball = WithoutTCoords(sphere);
    auto s = scene(ball, observer);
    const Draw a = Render(s);
    const Draw b = Render(s);
    ok &= Check(a.Mode == Object && a.Computed == 1 && a.Ink > 0.02 && a.Projected,
      "a sphere is drawn in projected object space after one computation" + Describe(a));
    ok &= Check(b.Mode == Object && b.Computed == 1,
      "and not computed again in a second frame" + Describe(b));
    ok &= Says(observer, false, "no lines of curvature", "the sphere's warning");
  }
  // a non-finite point: the filters drop its triangles, which are put back
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto broken = vtkSmartPointer<vtkPolyData>::New();
    broken->DeepCopy(tris);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    broken->GetPoints()->SetPoint(0, nan, nan, nan);
    auto s = scene(broken, observer);
    const Draw a = Render(s);
    ok &= Check(a.Mode == Curvature && a.Computed == 1 && a.Ink > 0.02 && !observer->GetError(),
      "a mesh with a non-finite point draws curvature-aligned" + Describe(a));
  }
  // the filters fail (every point at one place: no bounds, no usable triangle)
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto collapsed = vtkSmartPointer<vtkPolyData>::New();
    collapsed->DeepCopy(tris);
    for (vtkIdType i = 0; i < collapsed->GetNumberOfPoints(); ++i)
    {
      collapsed->GetPoints()->SetPoint(i, 0.5, 0.5, 0.5);
    }
    auto s = scene(collapsed, observer);
    const Draw a = Render(s);
    const Draw b = Render(s);
    ok &= Check(a.Mode == Object && a.Computed == 1 && b.Computed == 1 && b.Projected &&
        !observer->GetError(),
      "a mesh the filters cannot use: projected object space, computed once" + Describe(b));
    ok &= Says(observer, false, "could not be computed", "the failure's warning");
  }
  // point scalars: coloured through the drawn mesh's points
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto coloured = vtkSmartPointer<vtkPolyData>::New();
    coloured->DeepCopy(tris);
    vtkNew<vtkFloatArray> height;
    height->SetName("height");
    for (vtkIdType i = 0; i < coloured->GetNumberOfPoints(); ++i)
    {
      height->InsertNextValue(static_cast<float>(coloured->GetPoint(i)[1]));
    }
    coloured->GetPointData()->SetScalars(height);
    auto s = scene(coloured, observer);
    s.Mapper->ScalarVisibilityOn();
    s.Mapper->SetScalarRange(-1.0, 1.0);
    const Draw a = Render(s);
    ok &= Check(a.Mode == Curvature && a.Ink > 0.02 && !observer->GetError(),
      "a mesh coloured by point scalars draws curvature-aligned" + Describe(a));

    // hardware selection of points draws the input: ids below its point count
    vtkIdType largest = -1;
    const vtkIdType count = vtkHatchingTest::SelectAll(
      s.Renderer, vtkDataObject::FIELD_ASSOCIATION_POINTS, 200, 200, largest);
    ok &= Check(count > 0 && largest < coloured->GetNumberOfPoints(),
      "point selection returns the input's point ids (" + std::to_string(count) + " ids, largest " +
        std::to_string(largest) + " of " + std::to_string(coloured->GetNumberOfPoints()) + ")");
    const Draw b = Render(s);
    ok &= Check(b.Mode == Curvature && b.Computed == 1,
      "after the selection: curvature-aligned, not computed again" + Describe(b));
  }
  return ok ? 0 : 1;
}
