// SPDX-License-Identifier: BSD-3-Clause
// Many actors sharing one vtkHatchingStyle (one stroke map) in one window: one texture
// upload for all of them. Prints the count; fails while every mapper
// uploads its own copy of the pattern.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkNew.h"

#include <iostream>
#include <vector>

using vtkHatchingTest::Check;

int TestReliabilitySharedUpload(int, char*[])
{
  constexpr int Actors = 16;
  auto sphere = vtkHatchingTest::MakeSphere(32);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  vtkNew<vtkStrokeMapSource> strokes;
  style->SetStrokeMapConnection(strokes->GetOutputPort());
  std::vector<vtkSmartPointer<vtkHatchingPolyDataMapper>> mappers{ scene.Mapper };
  for (int i = 1; i < Actors; ++i)
  {
    auto mapper = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    mapper->SetStyle(style);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetPosition((i % 4) * 1.2, (i / 4) * 1.2, 0.0);
    scene.Renderer->AddActor(actor);
    mappers.push_back(mapper);
  }
  scene.Renderer->ResetCamera();
  auto count = [&]()
  {
    int n = 0;
    for (auto& m : mappers)
    {
      n += m->GetPatternUploadCount();
    }
    return n;
  };
  scene.Window->Render();
  const int first = count();
  scene.Window->Render();
  const int unchanged = count() - first;
  strokes->SetSeed(3);
  scene.Window->Render();
  const int change = count() - first - unchanged;
  std::cout << "actors sharing one style: " << Actors << "\n"
            << "texture uploads, first frame: " << first << "\n"
            << "texture uploads, unchanged frame: " << unchanged << "\n"
            << "texture uploads after one stroke-map change: " << change << std::endl;
  bool ok = Check(unchanged == 0, "an unchanged frame uploads nothing");
  ok &= Check(first == 1,
    "one upload for " + std::to_string(Actors) + " actors sharing a style (got " +
      std::to_string(first) + ")");
  ok &= Check(change == 1,
    "one upload per stroke-map change for all actors (got " + std::to_string(change) + ")");
  return ok ? 0 : 1;
}
