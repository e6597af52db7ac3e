// SPDX-License-Identifier: BSD-3-Clause
// Unchanged frames allocate no more with the hatching mapper than with the stock
// mapper. Counts every C++ allocation of the process (operator new
// is replaced in this test's own executable) over blocks of unchanged frames, for
// stock, stock drawing with a texture (VTK 9.1's texture activation allocates a map
// node per frame, which every texture pays), and hatching configurations: the
// computed line screen (on texture coordinates, in object space placed per pixel, and
// with scale coherence) must allocate what stock does, textured patterns what stock
// with a texture does; so must the default style on an ellipsoid without texture
// coordinates, drawn with its automatic curvature-aligned coordinates (computed once,
// before the counted frames).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkActor.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>

namespace
{
std::atomic<long long> NewCount(0);

__attribute__((noinline)) void ReleaseBlock(void* p) noexcept
{
  std::free(p);
}
}

void* operator new(std::size_t size)
{
  NewCount.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1))
  {
    return p;
  }
  throw std::bad_alloc();
}

void* operator new[](std::size_t size)
{
  return operator new(size);
}

void operator delete(void* p) noexcept
{
  ReleaseBlock(p);
}

void operator delete[](void* p) noexcept
{
  ReleaseBlock(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  ReleaseBlock(p);
}

void operator delete[](void* p, std::size_t) noexcept
{
  ReleaseBlock(p);
}

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
constexpr int Frames = 20;

// allocations per frame over unchanged frames (the fewest of three blocks, so that a
// stray allocation of some other part does not count)
double AllocationsPerFrame(
  vtkRenderWindow* window, vtkHatchingPolyDataMapper* mapper = nullptr, int* builds = nullptr)
{
  long long fewest = -1;
  window->Render();
  const int built = mapper ? mapper->GetShaderBuildCount() : 0;
  for (int block = 0; block < 3; ++block)
  {
    window->Render();
    const long long before = NewCount.load();
    for (int i = 0; i < Frames; ++i)
    {
      window->Render();
    }
    const long long count = NewCount.load() - before;
    fewest = fewest < 0 ? count : std::min(fewest, count);
  }
  if (builds)
  {
    *builds = mapper ? mapper->GetShaderBuildCount() - built : 0;
  }
  return static_cast<double>(fewest) / Frames;
}
}

int TestBenchmarkAllocations(int, char*[])
{
  auto sphere = vtkHatchingTest::MakeSphere(48);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();

  vtkNew<vtkOpenGLPolyDataMapper> stock;
  stock->SetInputConnection(sphere->GetOutputPort());
  scene.Actor->SetMapper(stock);
  const double stockPerFrame = AllocationsPerFrame(scene.Window);

  // stock with a texture on the actor
  vtkNew<vtkImageData> image;
  image->SetDimensions(8, 8, 1);
  vtkNew<vtkUnsignedCharArray> texels;
  texels->SetNumberOfTuples(64);
  for (int i = 0; i < 64; ++i)
  {
    texels->SetValue(i, static_cast<unsigned char>(32 * (i % 8)));
  }
  image->GetPointData()->SetScalars(texels);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  scene.Actor->SetTexture(texture);
  const double texturedPerFrame = AllocationsPerFrame(scene.Window);
  scene.Actor->SetTexture(nullptr);

  scene.Actor->SetMapper(scene.Mapper);
  struct Case
  {
    const char* Name;
    bool Textured; // the shader samples the pattern texture
    void (*Set)(vtkHatchingStyle*);
  };
  const Case cases[] = {
    { "halftone line screen, texture coordinates", false,
      [](vtkHatchingStyle* s)
      {
        s->SetModeToHalftone();
        s->SetScreenToLine();
        s->SetCoordinateModeToTextureCoordinates();
      } },
    { "halftone line screen, triplanar per pixel", false,
      [](vtkHatchingStyle* s)
      {
        s->SetCoordinateModeToObjectSpace();
        s->AutomaticCoordinatesOff(); // chosen per pixel, not projected once per mesh
      } },
    { "halftone line screen, scale coherence", false,
      [](vtkHatchingStyle* s)
      {
        s->SetCoordinateModeToTextureCoordinates();
        s->SetScaleCoherence(true);
      } },
    { "stroke map", true,
      [](vtkHatchingStyle* s)
      {
        s->SetScaleCoherence(false);
        s->SetModeToStrokeMap();
      } },
    { "dot screen", true,
      [](vtkHatchingStyle* s)
      {
        s->SetModeToHalftone();
        s->SetScreenToDot();
      } },
  };
  bool ok = Check(stockPerFrame > 0.0 && texturedPerFrame >= stockPerFrame,
    "the count sees the stock mapper's allocations: " + Num(stockPerFrame) +
      " per frame, with a texture " + Num(texturedPerFrame));
  for (const Case& c : cases)
  {
    c.Set(style);
    int builds = -1;
    const double perFrame = AllocationsPerFrame(scene.Window, scene.Mapper, &builds);
    const double reference = c.Textured ? texturedPerFrame : stockPerFrame;
    ok &= Check(perFrame <= reference,
      std::string(c.Name) + ": " + Num(perFrame) + " C++ allocations per unchanged frame, " +
        (c.Textured ? "stock with a texture " : "stock ") + Num(reference));
    ok &= Check(builds == 0, std::string(c.Name) + ": no shader build over the counted frames");
  }

  // the default style on a mesh without texture coordinates: the automatic
  // curvature-aligned coordinates, computed once, then frames like any stroke map's
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkTransform> stretch; // an ellipsoid: curvature that sets a direction
  stretch->Scale(1.6, 1.0, 0.6);
  vtkNew<vtkTransformFilter> ellipsoid;
  ellipsoid->SetInputConnection(triangles->GetOutputPort());
  ellipsoid->SetTransform(stretch);
  ellipsoid->Update();
  vtkNew<vtkPolyData> bare;
  bare->DeepCopy(ellipsoid->GetOutput());
  bare->GetPointData()->SetTCoords(nullptr);
  scene.Mapper->SetStyle(nullptr); // a default style
  scene.Mapper->SetInputData(bare);
  int builds = -1;
  const double perFrame = AllocationsPerFrame(scene.Window, scene.Mapper, &builds);
  ok &= Check(scene.Mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned &&
      scene.Mapper->GetAutomaticCoordinatesComputeCount() == 1,
    "default style, no texture coordinates: automatic coordinates, computed once (mode " +
      std::to_string(scene.Mapper->GetUsedCoordinateMode()) + ", computed " +
      std::to_string(scene.Mapper->GetAutomaticCoordinatesComputeCount()) + ")");
  ok &= Check(perFrame <= texturedPerFrame,
    "default style, automatic coordinates: " + Num(perFrame) +
      " C++ allocations per unchanged frame, stock with a texture " + Num(texturedPerFrame));
  ok &= Check(builds == 0, "default style, automatic coordinates: no shader build");
  return ok ? 0 : 1;
}
