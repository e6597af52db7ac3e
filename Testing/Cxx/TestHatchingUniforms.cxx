// SPDX-License-Identifier: BSD-3-Clause
// Uniforms that change between frames rebuild neither shaders nor buffers nor the
// pattern texture (but for the first change away from black ink on white paper, which
// builds the shader once with the colours' mix, then kept); only shader-affecting
// choices rebuild, and only pattern changes upload. The picture still changes with
// every uniform.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkStrokeMapSource.h"

#include <sstream>

using vtkHatchingTest::Check;

int TestHatchingUniforms(int, char*[])
{
  auto sphere = vtkHatchingTest::MakeSphere();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort());
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  scene.Window->Render();
  scene.Window->Render();

  const int builds = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetPatternUploadCount();
  const vtkMTimeType mapperTime = scene.Mapper->GetMTime();
  // (the line screen is computed: no pattern to upload)
  bool ok = Check(builds >= 1 && uploads == 0, "first frame builds the shader and uploads nothing");

  auto before = vtkHatchingTest::Capture(scene.Window);
  bool changes = true;
  for (int frame = 0; frame < 20; ++frame)
  {
    style->SetSharpness(2.0 + frame);
    style->SetStrokeScale(1.0 + 0.05 * frame);
    style->SetAngle(3.0 * frame);
    style->SetInkColor(0.1, 0.0, 0.02 * frame);
    style->SetPaperColor(1.0, 1.0, 0.9);
    scene.Window->Render();
    if (frame == 10)
    {
      changes =
        vtkHatchingTest::MeanDifference(before, vtkHatchingTest::Capture(scene.Window)) > 0.02;
    }
  }
  ok &= Check(changes, "the picture follows the uniforms");
  std::ostringstream a;
  a << "20 frames of changed uniforms: shader builds "
    << scene.Mapper->GetShaderBuildCount() - builds << ", uploads "
    << scene.Mapper->GetPatternUploadCount() - uploads << ", mapper MTime "
    << (scene.Mapper->GetMTime() == mapperTime ? "unchanged" : "changed");
  // (leaving black ink on white paper compiles the colours' mix in, once)
  ok &= Check(scene.Mapper->GetShaderBuildCount() == builds + 1 &&
      scene.Mapper->GetPatternUploadCount() == uploads && scene.Mapper->GetMTime() == mapperTime,
    a.str());
  style->SetInkColor(0.0, 0.0, 0.0);
  style->SetPaperColor(1.0, 1.0, 1.0);
  scene.Window->Render();
  ok &= Check(scene.Mapper->GetShaderBuildCount() == builds + 1,
    "back to black on white: the colours' mix kept, no build");
  const int colourBuilds = scene.Mapper->GetShaderBuildCount();

  // the line screen is computed in the shader, the others are sampled: leaving it
  // builds the shader once; between sampled screens only the texture changes
  style->SetScreenToDot();
  scene.Window->Render();
  const int dotBuilds = scene.Mapper->GetShaderBuildCount();
  scene.Window->Render();
  ok &= Check(dotBuilds > colourBuilds && scene.Mapper->GetShaderBuildCount() == dotBuilds &&
      scene.Mapper->GetPatternUploadCount() == uploads + 1,
    "line to dot screen: shaders built once, one upload");
  style->SetScreenToCrossHatch();
  scene.Window->Render();
  scene.Window->Render();
  ok &= Check(scene.Mapper->GetShaderBuildCount() == dotBuilds &&
      scene.Mapper->GetPatternUploadCount() == uploads + 2,
    "dot to cross-hatch screen: one upload, no shader build");
  const int screenBuilds = scene.Mapper->GetShaderBuildCount();

  // a new mode is a new shader, built once
  style->SetModeToStrokeMap();
  scene.Window->Render();
  const int modeBuilds = scene.Mapper->GetShaderBuildCount();
  scene.Window->Render();
  scene.Window->Render();
  ok &= Check(modeBuilds > screenBuilds && scene.Mapper->GetShaderBuildCount() == modeBuilds,
    "another mode: shaders rebuilt once");

  // a stroke map changed upstream is uploaded exactly once per change
  vtkNew<vtkStrokeMapSource> strokes;
  style->SetStrokeMapConnection(strokes->GetOutputPort());
  scene.Window->Render();
  const int mapUploads = scene.Mapper->GetPatternUploadCount();
  strokes->SetSeed(3);
  scene.Window->Render();
  scene.Window->Render();
  scene.Window->Render();
  ok &= Check(scene.Mapper->GetPatternUploadCount() == mapUploads + 1,
    "a changed stroke map is uploaded once");
  return ok ? 0 : 1;
}
