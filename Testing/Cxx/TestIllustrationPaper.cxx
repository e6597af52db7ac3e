// SPDX-License-Identifier: BSD-3-Clause
// Paper texture: an image replaces the flat paper colour, on screen or on the surface,
// and its grain can break the ink.
//
// 0. vtkHatchingPaperSource is deterministic for a seed and tiles without a seam.
// 1. A flat, unlit quad (I = 0.5, line screen in screen space) fills a 300x300 window.
//    Against the picture without a paper image: every pixel that was paper now has the
//    colour of the texel under it (a 64x64 cream vtkHatchingPaperSource tile, one texel
//    per pixel: within 2/255), every pixel that was ink is still ink (black), grain 0.
// 2. On the surface (PaperScale 1: the image spans the quad's texture coordinates) the
//    paper pixels follow the image sampled bilinearly at the pixel's coordinates.
// 3. PaperGrain 0.25 and 0.5 break the ink (less ink, monotonic) and leave the paper
//    as it was; changing it rebuilds no shader and uploads nothing.
// 4. A print export at 3x in output pixels (vtkHatchingWindowToImageFilter, tiled):
//    every paper pixel of the 900x900 picture is the texel under it (within 2/255).
// 5. Bad input: an empty image gives an error and the flat paper; on the surface of a
//    mesh without texture coordinates a warning and the paper on screen.
// 6. Regression image: a lit sphere (stroke map, grain 0.2) over a stock textured quad
//    showing the same paper tile, one texel per pixel: fixed to the paper, the sphere's
//    paper joins the background's without a seam.
#include "vtkHatchingPaperSource.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkTestErrorObserver.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;
using vtkHatchingTest::Says;

namespace
{
// texel (i, j) of the paper tile, channel c, in 0..255 (the tile repeats)
double Texel(vtkImageData* paper, int i, int j, int c)
{
  int dims[3];
  paper->GetDimensions(dims);
  i = ((i % dims[0]) + dims[0]) % dims[0];
  j = ((j % dims[1]) + dims[1]) % dims[1];
  return static_cast<const unsigned char*>(paper->GetScalarPointer(i, j, 0))[c];
}

// bilinear sample at image coordinates (u, v), repeat
double Sample(vtkImageData* paper, double u, double v, int c)
{
  int dims[3];
  paper->GetDimensions(dims);
  const double x = u * dims[0] - 0.5;
  const double y = v * dims[1] - 0.5;
  const int i = static_cast<int>(std::floor(x));
  const int j = static_cast<int>(std::floor(y));
  const double a = x - i;
  const double b = y - j;
  return (1 - a) * (1 - b) * Texel(paper, i, j, c) + a * (1 - b) * Texel(paper, i + 1, j, c) +
    (1 - a) * b * Texel(paper, i, j + 1, c) + a * b * Texel(paper, i + 1, j + 1, c);
}

struct Comparison
{
  double PaperMean = 0.0; // mean |pixel - expected| over the paper pixels (0..255)
  double PaperMax = 0.0;
  double InkMax = 0.0; // the largest channel of a pixel that was ink
  long Paper = 0;
  long Ink = 0;
};

// pixels of `image` against `plain` (no paper image): paper pixels against the texel
// expected there (`surface`: bilinear at the quad's coordinates), ink pixels stay ink
Comparison Compare(vtkImageData* plain, vtkImageData* image, vtkImageData* paper, bool surface)
{
  Comparison result;
  auto* p = vtkUnsignedCharArray::SafeDownCast(plain->GetPointData()->GetScalars());
  auto* q = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (int y = 0; y < 300; ++y)
  {
    for (int x = 0; x < 300; ++x)
    {
      const vtkIdType n = 3 * (y * 300 + x);
      const int before = p->GetValue(n + 1);
      for (int c = 0; c < 3; ++c)
      {
        const double got = q->GetValue(n + c);
        if (before == 255)
        {
          const double expected =
            surface ? Sample(paper, (x + 0.5) / 300, (y + 0.5) / 300, c) : Texel(paper, x, y, c);
          result.PaperMean += std::abs(got - expected);
          result.PaperMax = std::max(result.PaperMax, std::abs(got - expected));
          result.Paper += c == 0 ? 1 : 0;
        }
        else if (before == 0)
        {
          result.InkMax = std::max(result.InkMax, got);
          result.Ink += c == 0 ? 1 : 0;
        }
      }
    }
  }
  result.PaperMean /= std::max(1L, 3 * result.Paper);
  return result;
}
}

int TestIllustrationPaper(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<vtkHatchingPaperSource> source;
  source->SetSize(64);
  source->SetContrast(0.15);
  source->SetColor(1.0, 0.94, 0.82);
  source->Update();
  vtkImageData* paper = source->GetOutput();

  // 0. the paper source: the same for a seed, another for another seed, and tileable
  // (across the wrap the grain changes as little as between neighbours inside)
  {
    vtkNew<vtkHatchingPaperSource> same;
    same->SetSize(64);
    same->SetContrast(0.15);
    same->SetColor(1.0, 0.94, 0.82);
    same->Update();
    ok &= Check(vtkHatchingTest::DifferingBytes(paper, same->GetOutput()) == 0,
      "the paper source is deterministic");
    same->SetSeed(2);
    same->Update();
    ok &= Check(vtkHatchingTest::DifferingBytes(paper, same->GetOutput()) > 1000,
      "another seed, another paper");
    double inside = 0.0;
    double across = 0.0;
    for (int j = 0; j < 64; ++j)
    {
      for (int i = 0; i < 63; ++i)
      {
        inside += std::abs(Texel(paper, i + 1, j, 1) - Texel(paper, i, j, 1)) / 63.0;
      }
      across += std::abs(Texel(paper, 0, j, 1) - Texel(paper, 63, j, 1));
    }
    ok &= Check(across < 2.0 * inside + 64.0,
      "the paper tiles (change across the wrap " + Num(across / 64) + ", inside " +
        Num(inside / 64) + " per texel)");
  }

  vtkNew<vtkPlaneSource> plane;
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort());
  scene.Actor->GetProperty()->LightingOff();
  scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetCoordinateModeToScreenSpace();
  scene.Window->Render();
  auto plain = vtkHatchingTest::Capture(scene.Window);

  // 1. on screen
  style->SetPaperImage(paper);
  scene.Window->Render();
  auto onScreen = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(onScreen, argc, argv, "TestIllustrationPaper-screen");
  Comparison c = Compare(plain, onScreen, paper, false);
  std::cout << "on screen: " << c.Paper << " paper pixels, " << c.Ink << " ink pixels\n";
  ok &= Check(c.Paper > 20000 && c.Ink > 20000, "the quad has paper and ink pixels");
  ok &= Check(c.PaperMean < 0.5 && c.PaperMax <= 2.0,
    "on screen, paper pixels follow the texture (mean difference " + Num(c.PaperMean) +
      ", largest " + Num(c.PaperMax) + " of 255)");
  ok &= Check(c.InkMax <= 1.0, "ink pixels stay ink (largest channel " + Num(c.InkMax) + ")");

  // 2. on the surface
  style->SetPaperPlacementToSurface();
  scene.Window->Render();
  c = Compare(plain, vtkHatchingTest::Capture(scene.Window), paper, true);
  ok &= Check(c.PaperMean < 1.0 && c.PaperMax <= 4.0,
    "on the surface, paper pixels follow the texture (mean difference " + Num(c.PaperMean) +
      ", largest " + Num(c.PaperMax) + " of 255)");
  ok &= Check(c.InkMax <= 1.0, "ink pixels stay ink (largest channel " + Num(c.InkMax) + ")");

  // 3. grain
  style->SetPaperPlacementToScreen();
  scene.Window->Render();
  const double ink0 = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
  const int builds = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetImageUploadCount();
  double previous = ink0;
  for (double grain : { 0.25, 0.5 })
  {
    style->SetPaperGrain(grain);
    scene.Window->Render();
    auto image = vtkHatchingTest::Capture(scene.Window);
    const double ink = vtkHatchingTest::MeanInk(image);
    c = Compare(plain, image, paper, false);
    ok &= Check(ink < previous - 0.01,
      "grain " + Num(grain) + " breaks the ink: " + Num(ink) + " (was " + Num(previous) + ")");
    ok &= Check(c.PaperMax <= 2.0, "grain " + Num(grain) + ": the paper stays as it was");
    previous = ink;
  }
  ok &= Check(previous > 0.5 * ink0, "the grain breaks a little, not all (" + Num(previous) + ")");
  ok &= Check(
    scene.Mapper->GetShaderBuildCount() == builds && scene.Mapper->GetImageUploadCount() == uploads,
    "the grain is a uniform (no shader build, no upload)");
  style->SetPaperGrain(0.0);

  // 4. a print export at 3x with the stroke sizes in output pixels: tiled, the paper
  // keeps one texel per pixel of the picture, across the tile borders
  vtkNew<vtkHatchingWindowToImageFilter> print;
  print->SetInput(scene.Window);
  print->SetScale(3);
  print->SetStrokeUnitsToOutputPixels();
  print->Update();
  vtkImageData* printed = print->GetOutput();
  {
    auto* rgb = vtkUnsignedCharArray::SafeDownCast(printed->GetPointData()->GetScalars());
    double worst = 0.0;
    long paperPixels = 0;
    for (int y = 0; y < 900; ++y)
    {
      for (int x = 0; x < 900; ++x)
      {
        const vtkIdType n = 3 * (static_cast<vtkIdType>(y) * 900 + x);
        // paper: as light as the paper there (the line screen's ink is black)
        const double expected = Texel(paper, x, y, 1);
        if (rgb->GetValue(n + 1) + 3 >= expected)
        {
          ++paperPixels;
          for (int ch = 0; ch < 3; ++ch)
          {
            worst = std::max(worst, std::abs(rgb->GetValue(n + ch) - Texel(paper, x, y, ch)));
          }
        }
      }
    }
    ok &= Check(paperPixels > 200000 && worst <= 2.0,
      "3x print in output pixels: " + Num(paperPixels) +
        " paper pixels follow the texel under them (largest difference " + Num(worst) + ")");
  }

  // 5. bad input
  vtkNew<vtkTest::ErrorObserver> observer;
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  vtkNew<vtkImageData> empty;
  style->SetPaperImage(empty);
  scene.Window->Render();
  ok &= Says(observer, true, "paper image is empty", "an empty paper image");
  ok &= Check(vtkHatchingTest::DifferingBytes(plain, vtkHatchingTest::Capture(scene.Window)) == 0,
    "an empty paper image draws the flat paper");
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(plane->GetOutput());
  bare->GetPointData()->SetTCoords(nullptr);
  scene.Mapper->SetInputData(bare);
  style->SetPaperImage(paper);
  style->SetPaperPlacementToSurface();
  scene.Window->Render();
  ok &= Says(observer, false, "placed on screen instead", "paper on a surface without coordinates");
  ok &=
    Check(vtkHatchingTest::DifferingBytes(onScreen, vtkHatchingTest::Capture(scene.Window)) == 0,
      "paper on a surface without coordinates is placed on screen");
  scene.Mapper->RemoveAllObservers();

  // 6. the picture: a lit sphere on a sheet of the same paper
  auto sphere = vtkHatchingTest::MakeSphere(96);
  scene.Mapper->SetInputConnection(sphere->GetOutputPort());
  scene.Actor->GetProperty()->LightingOn();
  scene.Actor->GetProperty()->SetColor(1, 1, 1);
  scene.Actor->GetProperty()->SetSpecular(0.3);
  scene.Actor->SetScale(0.85);
  style->SetModeToStrokeMap();
  style->SetCoordinateModeToTextureCoordinates();
  style->SetStrokeScale(0.5);
  style->SetPaperPlacementToScreen();
  style->SetPaperGrain(0.2);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1, 1, 1);
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);
  // the sheet: a stock textured quad behind, one texel per pixel
  vtkNew<vtkPlaneSource> sheet;
  sheet->SetCenter(0, 0, -1);
  sheet->Update();
  vtkNew<vtkPolyData> sheetData;
  sheetData->DeepCopy(sheet->GetOutput());
  auto* tcoords = vtkFloatArray::SafeDownCast(sheetData->GetPointData()->GetTCoords());
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(
      i, tcoords->GetComponent(i, 0) * 300.0 / 64.0, tcoords->GetComponent(i, 1) * 300.0 / 64.0);
  }
  vtkNew<vtkTexture> sheetTexture;
  sheetTexture->SetInputData(paper);
  sheetTexture->RepeatOn();
  sheetTexture->InterpolateOff();
  vtkNew<vtkPolyDataMapper> sheetMapper;
  sheetMapper->SetInputData(sheetData);
  vtkNew<vtkActor> sheetActor;
  sheetActor->SetMapper(sheetMapper);
  sheetActor->SetTexture(sheetTexture);
  sheetActor->GetProperty()->LightingOff();
  scene.Renderer->AddActor(sheetActor);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const int result = vtkRegressionTestImage(scene.Window);
  return ok && result != vtkTesting::FAILED ? 0 : 1;
}
