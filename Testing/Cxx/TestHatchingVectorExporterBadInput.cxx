// SPDX-License-Identifier: BSD-3-Clause
// Bad input to vtkHatchingVectorExporter: each gives a clear message and writes nothing
// (a file already at the name is left as it was, no partial file is left beside it):
// no render window; no file name; a name whose format cannot be told; a window with no
// hatched prop; a folder that does not exist. A view with more stroke outlines than
// MaximumNumberOfPaths (set to 50 here, as a view with millions of strokes meets the
// default) is written with a warning, its strokes embedded as a raster: the file holds
// an image, its size stays bounded, and it still matches the window's picture. A
// translucent hatched prop (opacity 0.5) is written, with a warning that says it is
// written opaque.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingVectorTestUtilities.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::Says;

namespace
{
std::string Contents(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return file ? text.str() : std::string();
}

bool Exists(const std::string& path)
{
  return std::ifstream(path).good();
}
}

int TestHatchingVectorExporterBadInput(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> messages;
  vtkNew<vtkHatchingVectorExporter> exporter;
  exporter->AddObserver(vtkCommand::ErrorEvent, messages);
  exporter->AddObserver(vtkCommand::WarningEvent, messages);
  const std::string path = vtkHatchingVectorTest::TempPath(argc, argv, "vector-bad.svg");
  {
    std::ofstream old(path);
    old << "old";
  }
  exporter->SetFileName(path.c_str());

  // no window
  exporter->Write();
  ok &= Says(messages, true, "render window", "no window: an error");
  ok &= Check(!exporter->GetWritten() && Contents(path) == "old", "no window: nothing written");

  // a window with a plain actor only
  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> plain;
  plain->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> plainActor;
  plainActor->SetMapper(plain);
  renderer->AddActor(plainActor);
  window->Render();
  exporter->SetRenderWindow(window);
  exporter->Write();
  ok &= Says(messages, true, "no visible hatched prop", "no hatched prop: an error");
  ok &=
    Check(!exporter->GetWritten() && Contents(path) == "old", "no hatched prop: nothing written");

  // a hatched prop; then bad names
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->RemoveActor(plainActor);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  window->Render();
  exporter->SetFileName(nullptr);
  exporter->Write();
  ok &= Says(messages, true, "No file name", "no file name: an error");
  const std::string png = vtkHatchingVectorTest::TempPath(argc, argv, "vector-bad.png");
  std::remove(png.c_str());
  exporter->SetFileName(png.c_str());
  exporter->Write();
  ok &= Says(messages, true, "Cannot tell the format", "a .png name: an error");
  ok &= Check(!Exists(png), "a .png name: nothing written");
  const std::string missing = "/nonexistent-folder-of-the-test/vector.pdf";
  exporter->SetFileName(missing.c_str());
  exporter->Write();
  ok &= Says(messages, true, "Cannot write", "a missing folder: an error");
  ok &= Check(!exporter->GetWritten(), "a missing folder: nothing written");
  ok &= Check(!Exists(path + ".part"), "no partial file is left");

  // the cap: strokes as a raster, with a warning
  if (vtkHatchingVectorTest::HaveRasterizers())
  {
    exporter->SetMaximumNumberOfPaths(50);
    vtkHatchingVectorTest::Result result;
    ok &=
      vtkHatchingVectorTest::Faithful(exporter, window, "vector-capped.svg", argc, argv, &result);
    ok &= Says(messages, false, "embedded as a raster", "over the cap: a warning");
    const std::string text =
      Contents(vtkHatchingVectorTest::TempPath(argc, argv, "vector-capped.svg"));
    ok &= Check(exporter->GetStrokesAsRaster() && text.find("<image") != std::string::npos,
      "over the cap: the strokes are an image");
    ok &= Check(result.Bytes < 1024 * 1024, "over the cap: " + Num(result.Bytes) + " bytes");
    exporter->SetMaximumNumberOfPaths(500000);
  }
  // translucent: written opaque, with a warning
  actor->GetProperty()->SetOpacity(0.5);
  window->Render();
  messages->Clear();
  exporter->SetFileName(path.c_str());
  exporter->Write();
  ok &= Check(exporter->GetWritten(), "a translucent hatched prop: written");
  ok &= Says(messages, false, "written opaque", "a translucent hatched prop: a warning");
  actor->GetProperty()->SetOpacity(1.0);

  ok &= Check(!messages->GetError(), "no other error: " + messages->GetErrorMessage());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
