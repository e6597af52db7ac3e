// SPDX-License-Identifier: BSD-3-Clause
// Other shader paths of VTK's mapper still hatch: physically based interpolation (its
// own lighting code) and edge visibility (a geometry shader,
// through which the hatching inputs must pass), for every coordinate mode. A shader that
// fails to compile or link prints an error (which fails the test) and draws nothing.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkProperty.h"

#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestHatchingShaderPaths(int, char*[])
{
  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(48);
  const char* coordinates[] = { "texture coordinates", "screen space", "object space" };
  for (int mode = 0; mode < 3; ++mode)
  {
    for (int path = 0; path < 2; ++path)
    {
      vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
      scene.Mapper->GetStyle()->SetModeToHalftone();
      scene.Mapper->GetStyle()->SetCoordinateMode(mode);
      vtkProperty* property = scene.Actor->GetProperty();
      std::string name;
      if (path == 0)
      {
        property->SetInterpolationToPBR();
        property->SetMetallic(0.0);
        property->SetRoughness(0.6);
        name = "PBR";
      }
      else
      {
        property->EdgeVisibilityOn();
        property->SetEdgeColor(0.0, 0.0, 0.0);
        name = "edges";
      }
      scene.Window->Render();
      auto image = vtkHatchingTest::Capture(scene.Window);
      const double ink = vtkHatchingTest::MeanInk(image);
      const double grey = vtkHatchingTest::GreyShare(image);
      ok &= Check(ink > 0.05 && ink < 0.8 && grey < 0.3,
        name + ", " + coordinates[mode] + ": hatched (ink " + Num(ink) + ", grey share " +
          Num(grey) + ")");
    }
  }
  return ok ? 0 : 1;
}
