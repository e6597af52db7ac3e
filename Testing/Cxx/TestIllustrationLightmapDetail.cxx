// SPDX-License-Identifier: BSD-3-Clause
// Lightmap (the seed's "lightmaps to vary the amount of detail"): the detail d changes
// how many strokes draw a tone, not the tone.
//
// A flat, unlit quad fills a 300x300 window with a grey colour I (so the intensity is
// I at every pixel). For the halftone line screen and the default stroke map, at
// I = 0.2 ... 0.8 and d = 0, 0.5, 1 (a constant point array):
// - the mean ink stays within 0.05 of the ink without a lightmap (line screen); on the
//   stroke map within 0.05 of 1 - I, which the lightmap's octave code (with its tone
//   table) reproduces better than the plain filtered map (0.865 at I = 0.2), and 0.08
//   of the plain map;
// - the number of strokes crossed along the middle column and row (ink runs) at d = 0
//   is at most 0.65 of that at d = 1 on the line screen (one octave coarser: half as
//   many strokes), and at d = 1 it is that of the picture without a lightmap within
//   15%; on the stroke map (the built-in one, computed: its crossing strokes merge into
//   one run where they lie under a pixel apart) d = 0 draws what the map draws at twice
//   the stroke scale without a lightmap (under 1% of the pixels differ by more than
//   a quarter);
// The same with scale coherence, object space and edges (a geometry shader).
// A lightmap image (constant d = 0, and a ramp along u, placed by the texture
// coordinates) draws what the point array does. Changing LightmapOctaves changes uniforms only (no
// shader build, no upload). Bad input: a missing array, a 3-component array, a string array, an
// empty image, an image on a mesh without texture coordinates each give an error and
// exactly the picture without a lightmap.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::Says;

namespace
{
// ink runs crossed along a column and a row near the middle (a run: ink above 1/2)
int CountStrokes(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  auto inked = [&](int x, int y) { return rgb->GetValue(3 * (y * dims[0] + x) + 1) < 128; };
  int runs = 0;
  for (int pass = 0; pass < 2; ++pass)
  {
    bool before = false;
    for (int i = 2; i < (pass ? dims[0] : dims[1]) - 2; ++i)
    {
      // off the cell edges of the 4x4 quad (drawn when edges are on)
      const bool now = pass ? inked(i, dims[1] / 2 + 20) : inked(dims[0] / 2 + 20, i);
      runs += now && !before ? 1 : 0;
      before = now;
    }
  }
  return runs;
}

// share of the pixels whose green differs by more than 64
double DifferingShare(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const vtkIdType n = std::min(pa->GetNumberOfTuples(), pb->GetNumberOfTuples());
  long differ = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    differ += std::abs(static_cast<int>(pa->GetValue(3 * i + 1)) - pb->GetValue(3 * i + 1)) > 64;
  }
  return n > 0 ? static_cast<double>(differ) / n : 1.0;
}

void SetDetail(vtkPolyData* quad, double d)
{
  auto* detail = vtkFloatArray::SafeDownCast(quad->GetPointData()->GetArray("detail"));
  for (vtkIdType i = 0; i < detail->GetNumberOfTuples(); ++i)
  {
    detail->SetValue(i, static_cast<float>(d));
  }
  detail->Modified();
  quad->Modified();
}
}

int TestIllustrationLightmapDetail(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  vtkNew<vtkPolyData> quad;
  quad->DeepCopy(plane->GetOutput());
  vtkNew<vtkFloatArray> detail;
  detail->SetName("detail");
  detail->SetNumberOfTuples(quad->GetNumberOfPoints());
  quad->GetPointData()->AddArray(detail);
  SetDetail(quad, 1.0);

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  scene.Mapper->SetInputData(quad);
  scene.Actor->GetProperty()->LightingOff();
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();

  for (int mode = 0; mode < 2; ++mode)
  {
    const std::string name = mode == 0 ? "line screen" : "stroke map";
    if (mode == 0)
    {
      style->SetModeToHalftone();
      style->SetCoordinateModeToScreenSpace();
    }
    else
    {
      style->SetModeToStrokeMap();
      style->SetCoordinateModeToTextureCoordinates();
      style->SetStrokeScale(0.6);
    }
    for (double I : { 0.2, 0.4, 0.6, 0.8 })
    {
      scene.Actor->GetProperty()->SetColor(I, I, I);
      style->SetLightmapArrayName(nullptr);
      scene.Window->Render();
      auto plain = vtkHatchingTest::Capture(scene.Window);
      const double ink0 = vtkHatchingTest::MeanInk(plain);
      const int strokes0 = CountStrokes(plain);
      style->SetLightmapArrayName("detail");
      int strokes[3] = { 0, 0, 0 };
      double coarser = 1.0; // share of pixels that differ from the map one octave coarser
      for (int k = 0; k < 3; ++k)
      {
        const double d = 0.5 * k;
        SetDetail(quad, d);
        scene.Window->Render();
        auto image = vtkHatchingTest::Capture(scene.Window);
        const double ink = vtkHatchingTest::MeanInk(image);
        strokes[k] = CountStrokes(image);
        if (mode == 1 && k == 0)
        {
          // the built-in map one octave coarser: the same style at twice the stroke scale
          style->SetLightmapArrayName(nullptr);
          style->SetStrokeScale(2.0 * style->GetStrokeScale());
          scene.Window->Render();
          coarser = DifferingShare(image, vtkHatchingTest::Capture(scene.Window));
          style->SetStrokeScale(0.5 * style->GetStrokeScale());
          style->SetLightmapArrayName("detail");
        }
        std::cout << name << " I " << I << " d " << d << ": ink " << ink << " (no lightmap " << ink0
                  << "), strokes " << strokes[k] << " (no lightmap " << strokes0 << ")\n";
        if (mode == 0)
        {
          ok &= Check(std::abs(ink - ink0) < 0.05,
            name + ", I " + Num(I) + ", d " + Num(d) + ": ink " + Num(ink) +
              " within 0.05 of the ink without a lightmap, " + Num(ink0));
        }
        else
        {
          // the octave code's table calibrates the filtered map: 1 - I, where the plain
          // map is up to 0.07 off
          ok &= Check(std::abs(ink - (1.0 - I)) < 0.05 && std::abs(ink - ink0) < 0.08,
            name + ", I " + Num(I) + ", d " + Num(d) + ": ink " + Num(ink) +
              " within 0.05 of 1 - I (and 0.08 of the plain map's " + Num(ink0) + ")");
        }
      }
      if (mode == 0)
      {
        ok &= Check(strokes[0] <= 0.65 * strokes[2],
          name + ", I " + Num(I) + ": fewer strokes at d = 0 (" + Num(strokes[0]) +
            ") than at d = 1 (" + Num(strokes[2]) + ")");
      }
      else
      {
        ok &= Check(coarser < 0.01,
          name + ", I " + Num(I) + ": d = 0 draws the map one octave coarser (" +
            Num(100.0 * coarser) +
            "% of the pixels differ from the map at twice the stroke scale)");
      }
      ok &= Check(mode == 1 || std::abs(strokes[2] - strokes0) <= 0.15 * strokes0,
        name + ", I " + Num(I) + ": d = 1 draws as many strokes (" + Num(strokes[2]) +
          ") as no lightmap (" + Num(strokes0) + ")");
    }
  }

  // other shader paths with a lightmap: scale coherence (d shifts the octave chosen
  // for the zoom), object space (three projections), edges (a geometry shader)
  style->SetModeToHalftone();
  style->SetStrokeScale(1.0);
  for (int path = 0; path < 3; ++path)
  {
    const char* names[] = { "scale coherence", "object space", "edges (geometry shader)" };
    style->SetCoordinateModeToScreenSpace();
    style->SetScaleCoherence(path == 0);
    if (path == 1)
    {
      style->SetCoordinateModeToObjectSpace();
    }
    scene.Actor->GetProperty()->SetEdgeVisibility(path == 2);
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    style->SetLightmapArrayName(nullptr);
    scene.Window->Render();
    auto plain = vtkHatchingTest::Capture(scene.Window);
    style->SetLightmapArrayName("detail");
    SetDetail(quad, 0.0);
    scene.Window->Render();
    auto coarse = vtkHatchingTest::Capture(scene.Window);
    SetDetail(quad, 1.0);
    scene.Window->Render();
    auto fine = vtkHatchingTest::Capture(scene.Window);
    const double ink0 = vtkHatchingTest::MeanInk(plain);
    const double ink = vtkHatchingTest::MeanInk(coarse);
    ok &= Check(ink0 > 0.3 && std::abs(ink - ink0) < 0.05,
      std::string(names[path]) + ": ink at d = 0 " + Num(ink) + " within 0.05 of " + Num(ink0));
    ok &= Check(CountStrokes(coarse) <= 0.65 * CountStrokes(fine),
      std::string(names[path]) + ": fewer strokes at d = 0 (" + Num(CountStrokes(coarse)) +
        ") than at d = 1 (" + Num(CountStrokes(fine)) + ")");
  }
  style->SetScaleCoherence(false);
  style->SetCoordinateModeToScreenSpace();
  scene.Actor->GetProperty()->SetEdgeVisibility(false);

  // a lightmap image draws what the point array does; uniforms only for the octaves
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  SetDetail(quad, 0.0);
  scene.Window->Render();
  auto fromArray = vtkHatchingTest::Capture(scene.Window);
  vtkNew<vtkImageData> map;
  map->SetDimensions(4, 4, 1);
  map->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  std::fill_n(static_cast<unsigned char*>(map->GetScalarPointer()), 16, 0);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(map);
  style->SetLightmapTexture(texture);
  scene.Window->Render();
  auto fromImage = vtkHatchingTest::Capture(scene.Window);
  const double difference = vtkHatchingTest::MeanDifference(fromArray, fromImage);
  ok &= Check(difference < 0.01,
    "a lightmap image at d = 0 draws as the point array does (difference " + Num(difference) + ")");
  // varying: an image ramp along u (texel i holds (i + 0.5) / 256) draws what a point
  // array d = x + 1/2 does (both linear across the quad)
  {
    vtkNew<vtkImageData> ramp;
    ramp->SetDimensions(256, 1, 1);
    ramp->AllocateScalars(VTK_FLOAT, 1);
    auto* values = static_cast<float*>(ramp->GetScalarPointer());
    for (int i = 0; i < 256; ++i)
    {
      values[i] = (i + 0.5f) / 256.0f;
    }
    style->SetLightmapTexture(nullptr);
    for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
    {
      detail->SetValue(i, static_cast<float>(quad->GetPoint(i)[0] + 0.5));
    }
    detail->Modified();
    quad->Modified();
    scene.Window->Render();
    auto rampArray = vtkHatchingTest::Capture(scene.Window);
    style->SetLightmapImage(ramp);
    scene.Window->Render();
    auto rampImage = vtkHatchingTest::Capture(scene.Window);
    vtkHatchingTest::Save(rampImage, argc, argv, "TestIllustrationLightmapDetail-ramp");
    style->SetLightmapImage(nullptr);
    const double rampDifference = vtkHatchingTest::MeanDifference(rampArray, rampImage);
    ok &= Check(rampDifference < 0.01,
      "a lightmap ramp image draws as the ramp array (difference " + Num(rampDifference) + ")");
    ok &= Check(vtkHatchingTest::MeanInk(rampImage) > 0.4, "the ramp is drawn");
    SetDetail(quad, 0.0);
  }
  style->SetLightmapTexture(texture);
  scene.Window->Render();
  const int builds = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetImageUploadCount();
  style->SetLightmapOctaves(2.0);
  scene.Window->Render();
  style->SetLightmapOctaves(1.0);
  scene.Window->Render();
  ok &= Check(
    scene.Mapper->GetShaderBuildCount() == builds && scene.Mapper->GetImageUploadCount() == uploads,
    "LightmapOctaves changes uniforms only (shader builds " +
      Num(scene.Mapper->GetShaderBuildCount() - builds) + ", image uploads " +
      Num(scene.Mapper->GetImageUploadCount() - uploads) + ")");

  // bad input: an error and the picture without a lightmap
  vtkNew<vtkTest::ErrorObserver> observer;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  style->SetLightmapTexture(nullptr);
  style->SetLightmapArrayName(nullptr);
  scene.Window->Render();
  auto reference = vtkHatchingTest::Capture(scene.Window);
  style->SetLightmapArrayName("no such array");
  scene.Window->Render();
  ok &= Says(observer, true, "no point array 'no such array'", "a missing lightmap array");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(reference, vtkHatchingTest::Capture(scene.Window)) == 0,
      "a missing lightmap array draws without a lightmap");
  scene.Window->Render();
  ok &= Check(!observer->GetError(), "the error comes once, not every frame");
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("vectors");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(quad->GetNumberOfPoints());
  vectors->Fill(0.0);
  quad->GetPointData()->AddArray(vectors);
  style->SetLightmapArrayName("vectors");
  scene.Window->Render();
  ok &= Says(observer, true, "has 3 components", "a 3-component lightmap array");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(reference, vtkHatchingTest::Capture(scene.Window)) == 0,
      "a 3-component lightmap array draws without a lightmap");
  vtkNew<vtkStringArray> words;
  words->SetName("words");
  words->SetNumberOfValues(quad->GetNumberOfPoints());
  quad->GetPointData()->AddArray(words);
  style->SetLightmapArrayName("words");
  scene.Window->Render();
  ok &= Says(observer, true, "is not numeric", "a string lightmap array");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(reference, vtkHatchingTest::Capture(scene.Window)) == 0,
      "a string lightmap array draws without a lightmap");
  vtkNew<vtkImageData> empty;
  style->SetLightmapImage(empty);
  scene.Window->Render();
  ok &= Says(observer, true, "lightmap image is empty", "an empty lightmap image");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(reference, vtkHatchingTest::Capture(scene.Window)) == 0,
      "an empty lightmap image draws without a lightmap");
  style->SetLightmapImage(nullptr);
  style->SetLightmapArrayName(nullptr);
  quad->GetPointData()->SetTCoords(nullptr);
  quad->Modified();
  scene.Window->Render();
  reference = vtkHatchingTest::Capture(scene.Window);
  style->SetLightmapImage(map);
  scene.Window->Render();
  ok &= Says(observer, true, "texture coordinates", "a lightmap image without texture coordinates");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(reference, vtkHatchingTest::Capture(scene.Window)) == 0,
      "a lightmap image without texture coordinates draws without a lightmap");
  return ok ? 0 : 1;
}
