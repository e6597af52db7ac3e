// SPDX-License-Identifier: BSD-3-Clause
// Object space precomputed: object space, asked for (vtkHatchingStyle::ObjectSpace) or
// as the fallback of a mesh without texture coordinates that gets no curvature-aligned
// coordinates (a sphere, polygons other than triangles), is drawn for a mesh of polygons
// that holds still with triplanar coordinates projected once per mesh, read from the
// mapper's GetUsedCoordinateMode and GetUsedProjectedCoordinates after each frame
// (200x200). The per-pixel reference is object space with AutomaticCoordinates off:
// - a sphere (vtkSphereSource, point normals, all umbilic), stroke map and line screen,
//   and a capped cylinder (quads and two 48-gons), stroke map: with the default style
//   and with object space asked for, object space, projected, with ink, no error; each
//   picture within a mean luminance difference of 0.03 of the per-pixel one (the same
//   placement, apart from where the projection changes: on the polygons' edges instead
//   of the line where two axes face the pixel alike), and the two projected pictures
//   within 0.001 of each other (the same drawing); object space asked for with
//   AutomaticCoordinates off is placed per pixel (not projected);
// - a second frame of each projects nothing again: the mapper builds no shader and no
//   buffer (its counts are unchanged) and still says projected (or per pixel);
// - the sphere coloured by a point scalar array (copied to the points duplicated on the
//   seams): projected, with ink and no error;
// - object space asked for on an input modified before every frame (a transform turned
//   a degree each time, 6 frames of a render and a capture): the first frame projected,
//   the next five per pixel, the first frame after it stops projected again;
// - object space asked for on the sphere as triangle strips (vtkStripper): per pixel,
//   with ink;
// - a multiblock of the sphere and the sphere as strips (vtkHatchingCompositePolyDataMapper)
//   with object space asked for: the first block's mapper projected, the second's per pixel;
// - during hardware selection the input itself is drawn, for the default style and
//   object space asked for: the selector's cell ids are below the cylinder's number of
//   cells, its point ids below its number of points.
#include "vtkHatchingCompositePolyDataMapper.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkActor.h"
#include "vtkCylinderSource.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkTestErrorObserver.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <iostream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::WithoutTCoords;

namespace
{
/// A hatching mapper that counts its buffer builds.
class vtkCountingHatchingMapper : public vtkHatchingPolyDataMapper
{
public:
  static vtkCountingHatchingMapper* New();
  vtkTypeMacro(vtkCountingHatchingMapper, vtkHatchingPolyDataMapper);
  int BufferBuilds = 0;

protected:
  vtkCountingHatchingMapper() = default;
  ~vtkCountingHatchingMapper() override = default;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override
  {
    ++this->BufferBuilds;
    this->Superclass::BuildBufferObjects(ren, act);
  }

private:
  vtkCountingHatchingMapper(const vtkCountingHatchingMapper&) = delete;
  void operator=(const vtkCountingHatchingMapper&) = delete;
};
vtkStandardNewMacro(vtkCountingHatchingMapper);

/// A 200x200 scene drawing `input` (data or, when null, `port`) with a counting mapper.
vtkHatchingTest::Scene MakeCountingScene(vtkPolyData* input, vtkAlgorithmOutput* port = nullptr)
{
  vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
  vtkNew<vtkCountingHatchingMapper> mapper;
  if (input)
  {
    mapper->SetInputData(input);
  }
  else
  {
    mapper->SetInputConnection(port);
  }
  s.Actor->SetMapper(mapper);
  s.Mapper = mapper.GetPointer();
  s.Renderer->ResetCamera();
  return s;
}

int BufferBuilds(vtkHatchingTest::Scene& s)
{
  return static_cast<vtkCountingHatchingMapper*>(s.Mapper.GetPointer())->BufferBuilds;
}

struct Drawn
{
  int Mode = -1;
  bool Projected = false;
  double Ink = 0.0;
  bool Unchanged = false; // a second frame built nothing and kept the placement
  vtkSmartPointer<vtkImageData> Image;
};

std::string Describe(const Drawn& d)
{
  return " (mode " + std::to_string(d.Mode) + ", projected " + std::to_string(d.Projected) +
    ", ink " + Num(d.Ink) + ")";
}

/// Draws `mesh` with coordinate mode `mode` (or the style's default with -1),
/// AutomaticCoordinates `automatic` and pattern `look` (0 stroke map, 1 line screen),
/// then a second frame.
Drawn Draw(vtkPolyData* mesh, int mode, bool automatic, int look, vtkTest::ErrorObserver* observer,
  int argc, char* argv[], const std::string& name)
{
  vtkHatchingTest::Scene s = MakeCountingScene(mesh);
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
  style->SetAutomaticCoordinates(automatic);
  s.Window->Render();
  Drawn d;
  d.Image = vtkHatchingTest::Capture(s.Window);
  d.Mode = s.Mapper->GetUsedCoordinateMode();
  d.Projected = s.Mapper->GetUsedProjectedCoordinates();
  d.Ink = vtkHatchingTest::MeanInk(d.Image);
  const int builds = s.Mapper->GetShaderBuildCount();
  const int buffers = BufferBuilds(s);
  s.Window->Render();
  d.Unchanged = s.Mapper->GetShaderBuildCount() == builds && BufferBuilds(s) == buffers &&
    s.Mapper->GetUsedProjectedCoordinates() == d.Projected &&
    s.Mapper->GetUsedCoordinateMode() == d.Mode;
  vtkHatchingTest::Save(d.Image, argc, argv, name);
  return d;
}

/// One frame as a movie is saved: a render, then the capture's render.
Drawn Frame(vtkHatchingTest::Scene& s)
{
  s.Window->Render();
  auto image = vtkHatchingTest::Capture(s.Window);
  Drawn d;
  d.Mode = s.Mapper->GetUsedCoordinateMode();
  d.Projected = s.Mapper->GetUsedProjectedCoordinates();
  d.Ink = vtkHatchingTest::MeanInk(image);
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
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(sphere);
  stripper->Update();
  auto strips = vtkSmartPointer<vtkPolyData>::New();
  strips->ShallowCopy(stripper->GetOutput());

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
    const std::string tag = "TestHatchingProjectedCoordinates-" + std::to_string(index++);
    const Drawn fallback = Draw(c.Mesh, -1, true, c.Look, observer, argc, argv, tag + "-default");
    const Drawn asked = Draw(c.Mesh, Object, true, c.Look, observer, argc, argv, tag + "-object");
    // (AutomaticCoordinates off warns for the default style only: object space asked for
    // is silent)
    const Drawn pixel =
      Draw(c.Mesh, Object, false, c.Look, observer, argc, argv, tag + "-per-pixel");
    ok &= Check(fallback.Mode == Object && fallback.Projected && fallback.Ink > 0.05,
      c.Name + ": the default style draws object space from projected coordinates" +
        Describe(fallback));
    ok &= Check(asked.Mode == Object && asked.Projected && asked.Ink > 0.05,
      c.Name + ": object space asked for draws from projected coordinates" + Describe(asked));
    ok &= Check(pixel.Mode == Object && !pixel.Projected && pixel.Ink > 0.05,
      c.Name + ": object space asked for with AutomaticCoordinates off is chosen per pixel" +
        Describe(pixel));
    const double fromFallback = vtkHatchingTest::MeanDifference(fallback.Image, pixel.Image);
    const double fromAsked = vtkHatchingTest::MeanDifference(asked.Image, pixel.Image);
    const double between = vtkHatchingTest::MeanDifference(asked.Image, fallback.Image);
    ok &= Check(fromFallback < 0.03 && fromAsked < 0.03,
      c.Name + ": the projected pictures within 0.03 of the per-pixel one (default " +
        Num(fromFallback) + ", asked for " + Num(fromAsked) + ")");
    ok &= Check(between < 0.001,
      c.Name + ": object space asked for draws as the fallback does (" + Num(between) + ")");
    ok &= Check(fallback.Unchanged && asked.Unchanged && pixel.Unchanged,
      c.Name + ": a second frame builds nothing and keeps the placement (default " +
        std::to_string(fallback.Unchanged) + ", asked for " + std::to_string(asked.Unchanged) +
        ", per pixel " + std::to_string(pixel.Unchanged) + ")");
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

  // object space asked for on an animated input: per pixel while it changes
  {
    vtkNew<vtkTransform> turn;
    vtkNew<vtkTransformFilter> moving;
    moving->SetInputData(sphere);
    moving->SetTransform(turn);
    vtkHatchingTest::Scene s = MakeCountingScene(nullptr, moving->GetOutputPort());
    s.Mapper->GetStyle()->SetCoordinateModeToObjectSpace();
    const Drawn first = Frame(s);
    ok &= Check(first.Mode == Object && first.Projected,
      "object space asked for: an input's first frame is projected" + Describe(first));
    bool perPixel = true;
    for (int i = 0; i < 5; ++i)
    {
      turn->RotateZ(1.0);
      const Drawn d = Frame(s);
      perPixel &= Check(d.Mode == Object && !d.Projected && d.Ink > 0.05,
        "object space asked for: frame " + std::to_string(i + 2) +
          " of an input changed at every frame is placed per pixel" + Describe(d));
    }
    ok &= perPixel;
    const Drawn stopped = Frame(s);
    ok &= Check(stopped.Mode == Object && stopped.Projected,
      "object space asked for: the first frame after the animation stops is projected" +
        Describe(stopped));
  }

  // object space asked for on triangle strips: per pixel
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    const Drawn d = Draw(
      strips, Object, true, 0, observer, argc, argv, "TestHatchingProjectedCoordinates-strips");
    ok &= Check(strips->GetNumberOfStrips() > 0 && d.Mode == Object && !d.Projected &&
        d.Ink > 0.05 && !observer->GetError(),
      "object space asked for on triangle strips is placed per pixel" + Describe(d));
  }

  // the composite mapper decides per block
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetBlock(0, sphere);
    auto shifted = vtkSmartPointer<vtkPolyData>::New();
    shifted->DeepCopy(strips);
    vtkNew<vtkTransform> shift;
    shift->Translate(1.2, 0.0, 0.0);
    vtkNew<vtkTransformFilter> mover;
    mover->SetInputData(shifted);
    mover->SetTransform(shift);
    mover->Update();
    blocks->SetBlock(1, mover->GetOutput());
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
    vtkNew<vtkHatchingCompositePolyDataMapper> composite;
    composite->SetInputDataObject(blocks);
    composite->GetStyle()->SetCoordinateModeToObjectSpace();
    s.Actor->SetMapper(composite);
    s.Renderer->ResetCamera();
    s.Window->Render();
    vtkHatchingPolyDataMapper* first = composite->GetBlockMapper(0);
    vtkHatchingPolyDataMapper* second = composite->GetBlockMapper(1);
    ok &= Check(first && second && first->GetUsedCoordinateMode() == Object &&
        first->GetUsedProjectedCoordinates() && second->GetUsedCoordinateMode() == Object &&
        !second->GetUsedProjectedCoordinates(),
      "composite, object space asked for: the polygon block projected, the strip block per "
      "pixel");
  }

  // hardware selection draws the input: the cylinder's cell and point ids
  for (int mode : { -1, Object })
  {
    vtkHatchingTest::Scene s = vtkHatchingTest::MakeScene(nullptr, 200, 200);
    s.Mapper->SetInputData(cylinder);
    if (mode >= 0)
    {
      s.Mapper->GetStyle()->SetCoordinateMode(mode);
    }
    s.Renderer->ResetCamera();
    s.Window->Render();
    const bool projected = s.Mapper->GetUsedProjectedCoordinates();
    const std::string which = mode < 0 ? "default style" : "object space asked for";
    vtkIdType largest = -1;
    const vtkIdType count = vtkHatchingTest::SelectAll(
      s.Renderer, vtkDataObject::FIELD_ASSOCIATION_CELLS, 200, 200, largest);
    ok &= Check(projected && count > 0 && largest < cylinder->GetNumberOfCells(),
      which + ": cell selection returns the input's cell ids (" + std::to_string(count) +
        " ids, largest " + std::to_string(largest) + " of " +
        std::to_string(cylinder->GetNumberOfCells()) + ")");
    vtkIdType largestPoint = -1;
    const vtkIdType points = vtkHatchingTest::SelectAll(
      s.Renderer, vtkDataObject::FIELD_ASSOCIATION_POINTS, 200, 200, largestPoint);
    ok &= Check(points > 0 && largestPoint < cylinder->GetNumberOfPoints(),
      which + ": point selection returns the input's point ids (" + std::to_string(points) +
        " ids, largest " + std::to_string(largestPoint) + " of " +
        std::to_string(cylinder->GetNumberOfPoints()) + ")");
  }
  return ok ? 0 : 1;
}
