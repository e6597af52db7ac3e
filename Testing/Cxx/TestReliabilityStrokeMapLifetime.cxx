// SPDX-License-Identifier: BSD-3-Clause
// A stroke map connected by its output port alone: the source goes out of scope (as it
// does when a helper function or a Python expression makes it), and the style keeps it
// alive as a pipeline input would. Asserts: the render after the source's last outside
// reference is gone draws the same picture as before (no byte differs, ink above 0.03),
// and no error or warning is printed. Without the style's reference this render read a
// freed algorithm (a segmentation fault).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

using vtkHatchingTest::Check;

int TestReliabilityStrokeMapLifetime(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  {
    auto strokes = vtkSmartPointer<vtkStrokeMapSource>::New();
    strokes->AddLayer(30.0, 8.0, 2.0);
    scene.Mapper->GetStyle()->SetStrokeMapConnection(strokes->GetOutputPort());
  }
  scene.Window->Render();
  auto first = vtkHatchingTest::Capture(scene.Window);
  scene.Mapper->GetStyle()->Modified(); // the pattern is read again from the source
  scene.Window->Render();
  auto second = vtkHatchingTest::Capture(scene.Window);
  ok &= Check(
    vtkHatchingTest::DifferingBytes(first, second) == 0 && vtkHatchingTest::MeanInk(second) > 0.03,
    "the stroke map of a source with no other reference draws, again and again");
  ok &= Check(!observer->GetError() && !observer->GetWarning(), "no error or warning");
  return ok ? 0 : 1;
}
