// SPDX-License-Identifier: BSD-3-Clause
// The opt-in factory override: vtkPolyDataMapper::New() gives hatching mappers only
// while installed, and they share one style.
#include "vtkHatchingObjectFactory.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkTexturedSphereSource.h"

#include <string>

using vtkHatchingTest::Check;

int TestHatchingFactory(int, char*[])
{
  bool ok = true;
  {
    vtkNew<vtkPolyDataMapper> stock;
    ok &= Check(!vtkHatchingPolyDataMapper::SafeDownCast(stock),
      std::string("without the override: ") + stock->GetClassName());
  }

  vtkHatchingObjectFactory::Install();
  vtkHatchingObjectFactory::GetSharedStyle()->SetModeToHalftone();
  {
    vtkNew<vtkPolyDataMapper> a;
    vtkNew<vtkPolyDataMapper> b;
    auto* ha = vtkHatchingPolyDataMapper::SafeDownCast(a);
    auto* hb = vtkHatchingPolyDataMapper::SafeDownCast(b);
    ok &= Check(ha && hb, std::string("installed: ") + a->GetClassName());
    ok &= Check(ha && hb && ha->GetStyle() == hb->GetStyle() &&
        ha->GetStyle() == vtkHatchingObjectFactory::GetSharedStyle(),
      "mappers of the factory share one style");

    // and they draw ink
    vtkNew<vtkTexturedSphereSource> sphere;
    a->SetInputConnection(sphere->GetOutputPort());
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
    scene.Actor->SetMapper(a);
    scene.Renderer->ResetCamera();
    scene.Window->Render();
    auto image = vtkHatchingTest::Capture(scene.Window);
    const double ink = vtkHatchingTest::MeanInk(image);
    ok &= Check(ink > 0.05 && vtkHatchingTest::GreyShare(image) < 0.1,
      "an application's vtkPolyDataMapper draws hatching");
  }

  vtkHatchingObjectFactory::Uninstall();
  {
    vtkNew<vtkPolyDataMapper> stock;
    ok &= Check(!vtkHatchingPolyDataMapper::SafeDownCast(stock),
      std::string("uninstalled: ") + stock->GetClassName());
  }
  return ok ? 0 : 1;
}
