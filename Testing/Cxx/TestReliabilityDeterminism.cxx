// SPDX-License-Identifier: BSD-3-Clause
// Determinism: two stroke maps generated separately from the same settings and seed
// are equal byte for byte (and a different seed gives a different map, so the check
// can fail); two scenes built separately in one process draw the same picture byte for
// byte, and so does a scene drawn again. It prints the stroke map's and the picture's
// hashes and the GL renderer: TestReliabilityDeterminismProcesses runs it in two
// processes and compares them with each other and with Testing/Data/Hashes
// (Testing/SameInTwoProcesses.cmake; the picture's hash only on the renderer it was
// stored for).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkOpenGLError.h" // GL loader, glGetString

#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <sstream>
#include <string>

using vtkHatchingTest::Check;
using vtkHatchingTest::DifferingBytes;

namespace
{
// FNV-1a of the bytes, printed so that runs can be compared across processes
unsigned long long Hash(vtkImageData* image)
{
  auto* r = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  unsigned long long h = 1469598103934665603ull;
  for (vtkIdType i = 0; r && i < r->GetNumberOfValues(); ++i)
  {
    h = (h ^ r->GetValue(i)) * 1099511628211ull;
  }
  return h;
}

vtkSmartPointer<vtkStrokeMapSource> MakeStrokes(unsigned int seed)
{
  auto strokes = vtkSmartPointer<vtkStrokeMapSource>::New();
  strokes->SetSeed(seed);
  strokes->SetSize(128);
  strokes->AddLayer(30.0, 7.0, 1.5, 0.6);
  strokes->AddLayer(-60.0, 9.0, 2.0, 0.6, 0.3);
  strokes->AddLayer(80.0, 5.0, 1.0, 0.9, 0.5);
  return strokes;
}

vtkSmartPointer<vtkImageData> Render(unsigned int seed, std::string* renderer = nullptr)
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  auto strokes = MakeStrokes(seed);
  scene.Mapper->GetStyle()->SetStrokeMapConnection(strokes->GetOutputPort());
  scene.Mapper->GetStyle()->SetAngle(20.0);
  scene.Window->Render();
  if (renderer)
  {
    scene.Window->MakeCurrent();
    const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    *renderer = std::string(name ? name : "?") + " / " + (version ? version : "?");
  }
  return vtkHatchingTest::Capture(scene.Window);
}
}

int TestReliabilityDeterminism(int, char*[])
{
  bool ok = true;
  auto a = MakeStrokes(42);
  auto b = MakeStrokes(42);
  auto c = MakeStrokes(43);
  a->Update();
  b->Update();
  c->Update();
  const long ab = DifferingBytes(a->GetOutput(), b->GetOutput());
  const long ac = DifferingBytes(a->GetOutput(), c->GetOutput());
  std::cout << "stroke map hash (seed 42): " << std::hex << Hash(a->GetOutput()) << std::dec
            << std::endl;
  ok &= Check(ab == 0,
    "same seed: stroke maps equal byte for byte (" + std::to_string(ab) + " bytes differ)");
  ok &= Check(ac > 0, "another seed: the maps differ (" + std::to_string(ac) + " bytes)");

  std::string renderer;
  auto first = Render(42, &renderer);
  std::cout << "renderer: " << renderer << std::endl;
  auto second = Render(42);
  auto other = Render(43);
  std::cout << "picture hash (seed 42): " << std::hex << Hash(first) << std::dec << std::endl;
  const long d12 = DifferingBytes(first, second);
  const long d13 = DifferingBytes(first, other);
  ok &= Check(d12 == 0,
    "same scene and seed: pictures equal byte for byte (" + std::to_string(d12) + " bytes differ)");
  ok &= Check(d13 > 0, "another seed: the pictures differ (" + std::to_string(d13) + " bytes)");

  // the same scene rendered twice, and after its resources were released
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  auto strokes = MakeStrokes(42);
  scene.Mapper->GetStyle()->SetStrokeMapConnection(strokes->GetOutputPort());
  scene.Mapper->GetStyle()->SetAngle(20.0);
  scene.Window->Render();
  auto again1 = vtkHatchingTest::Capture(scene.Window);
  scene.Window->Render();
  auto again2 = vtkHatchingTest::Capture(scene.Window);
  ok &= Check(DifferingBytes(first, again1) == 0 && DifferingBytes(again1, again2) == 0,
    "a third scene and its second frame: equal byte for byte");
  return ok ? 0 : 1;
}
