// SPDX-License-Identifier: BSD-3-Clause
// Soak: 5,000 frames in a 128x128 window with sharpness, scale, angle, ink and paper
// colours and the light intensity changing every frame. The heap in use (bytes the
// program holds from malloc/new: glibc's mallinfo2, or the sanitizer allocator's count
// under AddressSanitizer) must grow by less than 1 MB from frame 500 to frame 5000, so
// a leak of 256 bytes per frame (1.15 MB over those 4,500 frames) fails. Resident memory
// is reported and bounded loosely (4 MB): the allocator's arenas make it move in steps;
// under AddressSanitizer, whose quarantine holds freed blocks, it is only reported.
// No GL error may be raised, and no shader may be rebuilt nor the pattern uploaded
// again after the first frame (the colours start other than black on white, so their mix
// is compiled in from it). First each parameter is changed alone for 3 frames to
// attribute shader rebuilds: the actor's colour (a vtkProperty) is reported, not
// asserted, since VTK 9.1's vtkOpenGLPolyDataMapper regenerates shader source whenever
// the actor's MTime changes.
// Pass -frames N to run another number of frames (the bound is then the same per frame:
// 1 MB per 4,500 frames, from frame N/10 on). Pass -inject-leak B to keep B more bytes
// allocated every frame: the test then passes only if the heap check catches it (the
// negative control TestReliabilitySoakLeak runs it with 256 bytes).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLError.h" // GL loader, glGetError
#include "vtkProperty.h"
#include "vtkTestErrorObserver.h"

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define VTKHATCHING_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VTKHATCHING_ASAN 1
#endif
#endif
#if defined(VTKHATCHING_ASAN)
// the sanitizer runtime's count (sanitizer/allocator_interface.h, which GCC does not ship)
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();
#elif defined(__GLIBC__)
#include <malloc.h>
#endif

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// resident set size in bytes (/proc/self/statm, second field, in pages)
long ResidentBytes()
{
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  statm >> size >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

// bytes allocated and not yet freed (malloc, new), or -1 where unknown
long HeapInUse()
{
#if defined(VTKHATCHING_ASAN)
  return static_cast<long>(__sanitizer_get_current_allocated_bytes());
#elif defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
  const struct mallinfo2 info = mallinfo2();
  return static_cast<long>(info.uordblks + info.hblkhd); // small chunks + mmapped blocks
#else
  return -1;
#endif
}

}

int TestReliabilitySoak(int argc, char* argv[])
{
  int frames = 5000;
  long injectLeak = 0;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (!std::strcmp(argv[i], "-frames"))
    {
      frames = std::max(600, std::atoi(argv[i + 1]));
    }
    if (!std::strcmp(argv[i], "-inject-leak"))
    {
      injectLeak = std::max(0, std::atoi(argv[i + 1]));
    }
  }
  // memory is measured from the first ink capture on (frame 500 of 5000), so the
  // capture's own buffers are in the baseline
  const int Baseline = frames / 10;
  const double HeapBound = 1048576.0 * (frames - Baseline) / 4500.0;
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;
  auto sphere = vtkHatchingTest::MakeSphere(64);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 128, 128);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetThresholdToCalibrated(); // so that the sharpness matters
  // not black on white: the colours' mix is in the shader from the first frame (black
  // ink on white paper builds it once when the colours first change)
  style->SetInkColor(0.05, 0.0, 0.0);
  style->AddObserver(vtkCommand::WarningEvent, observer);
  style->AddObserver(vtkCommand::ErrorEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkNew<vtkLight> light;
  light->SetLightTypeToHeadlight();
  scene.Renderer->AddLight(light);
  scene.Renderer->AutomaticLightCreationOff();

  scene.Window->Render();
  scene.Window->MakeCurrent();
  while (glGetError() != GL_NO_ERROR)
  {
  }
  // which changes rebuild the shader: each parameter alone for 3 frames
  struct Knob
  {
    const char* name;
    bool mustNotRebuild;
    std::function<void(int)> set;
  };
  vtkProperty* property = scene.Actor->GetProperty();
  const Knob knobs[] = {
    { "sharpness", true, [&](int i) { style->SetSharpness(3.0 + i); } },
    { "stroke scale", true, [&](int i) { style->SetStrokeScale(1.0 + 0.1 * i); } },
    { "angle", true, [&](int i) { style->SetAngle(5.0 * i); } },
    { "ink colour", true, [&](int i) { style->SetInkColor(0.1 * i, 0.0, 0.0); } },
    { "paper colour", true, [&](int i) { style->SetPaperColor(1.0, 1.0 - 0.1 * i, 1.0); } },
    { "light intensity", true, [&](int i) { light->SetIntensity(1.0 - 0.1 * i); } },
    { "actor colour (vtkProperty)", false,
      [&](int i) { property->SetColor(1.0, 1.0 - 0.1 * i, 1.0); } },
  };
  for (const Knob& knob : knobs)
  {
    const int before = scene.Mapper->GetShaderBuildCount();
    for (int i = 1; i <= 3; ++i)
    {
      knob.set(i);
      scene.Window->Render();
    }
    const int rebuilt = scene.Mapper->GetShaderBuildCount() - before;
    std::cout << "shader builds in 3 frames changing " << knob.name << ": " << rebuilt << std::endl;
    if (knob.mustNotRebuild)
    {
      ok &= Check(rebuilt == 0, std::string(knob.name) + " changes uniforms only");
    }
  }

  // the injected leak: blocks held until the end (so LeakSanitizer stays quiet), the
  // list reserved now so that it does not grow during the run
  std::vector<std::unique_ptr<char[]>> leaked;
  leaked.reserve(injectLeak > 0 ? frames : 0);

  const int builds = scene.Mapper->GetShaderBuildCount();
  const int uploads = scene.Mapper->GetPatternUploadCount();
  long rssBaseline = 0;
  long heapBaseline = 0;
  std::vector<long> heapSamples; // at every ink capture from the baseline on
  long glErrors = 0;
  double inkMin = 1.0;
  double inkMax = 0.0;
  auto start = std::chrono::steady_clock::now();
  auto startBaseline = start;
  for (int f = 1; f <= frames; ++f)
  {
    const double t = f / 100.0;
    style->SetSharpness(2.0 + 6.0 * (0.5 + 0.5 * std::sin(t)));
    style->SetStrokeScale(0.75 + 0.5 * (0.5 + 0.5 * std::sin(1.3 * t)));
    style->SetAngle(std::fmod(f * 0.7, 360.0));
    style->SetInkColor(0.1 * (f % 3), 0.05 * (f % 5), 0.2 * (0.5 + 0.5 * std::cos(t)));
    style->SetPaperColor(1.0, 1.0 - 0.1 * (0.5 + 0.5 * std::sin(t)), 0.9 + 0.1 * std::cos(t));
    light->SetIntensity(0.4 + 0.6 * (0.5 + 0.5 * std::sin(0.7 * t)));
    scene.Window->Render();
    if (injectLeak > 0)
    {
      leaked.emplace_back(new char[injectLeak]);
      std::memset(leaked.back().get(), f & 0xff, injectLeak);
    }
    GLenum e;
    int n = 0;
    while ((e = glGetError()) != GL_NO_ERROR && n++ < 16)
    {
      if (glErrors++ < 5)
      {
        std::cout << "GL error 0x" << std::hex << e << std::dec << " at frame " << f << std::endl;
      }
    }
    if (f % Baseline == 0)
    {
      const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
      inkMin = std::min(inkMin, ink);
      inkMax = std::max(inkMax, ink);
      heapSamples.push_back(HeapInUse());
    }
    if (f == Baseline)
    {
      rssBaseline = ResidentBytes();
      heapBaseline = HeapInUse();
      startBaseline = std::chrono::steady_clock::now();
    }
  }
  scene.Window->WaitForCompletion();
  const auto end = std::chrono::steady_clock::now();
  const long rssEnd = ResidentBytes();
  const long heapEnd = HeapInUse();
  const double seconds = std::chrono::duration<double>(end - start).count();
  const double steady = std::chrono::duration<double>(end - startBaseline).count();
  const double growth = (rssEnd - rssBaseline) / 1024.0;
  const double heapGrowth = static_cast<double>(heapEnd - heapBaseline);
  std::cout << "frames: " << frames << ", " << seconds << " s, " << frames / seconds
            << " frames/s (" << (frames - Baseline) / steady << " frames/s after frame " << Baseline
            << ")\n"
            << "resident memory at frame " << Baseline << ": " << rssBaseline / 1024
            << " KiB, at frame " << frames << ": " << rssEnd / 1024 << " KiB, growth " << growth
            << " KiB\n"
            << "heap in use at frame " << Baseline << ": " << heapBaseline << " bytes, at frame "
            << frames << ": " << heapEnd << " bytes, growth " << heapGrowth << " bytes ("
            << heapGrowth / (frames - Baseline) << " per frame)";
  if (injectLeak > 0)
  {
    std::cout << "; injected leak " << injectLeak << " bytes per frame";
  }
  std::cout << "\nheap growth per " << Baseline << " frames (bytes):";
  for (size_t i = 1; i < heapSamples.size(); ++i)
  {
    std::cout << " " << heapSamples[i] - heapSamples[i - 1];
  }
  std::cout << std::endl;
  ok &= Check(
    heapBaseline > 0, "the heap in use is known (" + std::to_string(heapBaseline) + " bytes)");
  const bool heapHeld = heapGrowth < HeapBound;
  if (injectLeak > 0)
  {
    ok &= Check(!heapHeld,
      "the injected leak of " + std::to_string(injectLeak) +
        " bytes per frame is caught: the heap grows by " +
        std::to_string(static_cast<long>(heapGrowth)) + " bytes, bound " +
        std::to_string(static_cast<long>(HeapBound)));
  }
  else
  {
    ok &= Check(heapHeld,
      "heap in use grows by less than " + std::to_string(static_cast<long>(HeapBound)) +
        " bytes from frame " + Num(Baseline) + " to " + Num(frames) + " (" +
        std::to_string(static_cast<long>(heapGrowth)) + ")");
  }
#if defined(VTKHATCHING_ASAN)
  // Under AddressSanitizer freed blocks wait in its quarantine (256 MB by default) before
  // they are reused, so the resident set grows until the quarantine is full, however
  // much leaks: by 1.2 to 9.5 MB from frame 150 to 1500 between builds of the same
  // program (what llvmpipe frees per frame early on), by under 0.5 MB with a 1 MB
  // quarantine (ASAN_OPTIONS=quarantine_size_mb=1, measured). The sanitizer's own
  // count of the bytes in use (above) is the leak check there; the resident set is only
  // reported.
  std::cout << "resident memory: not bounded under AddressSanitizer (its quarantine)\n";
#else
  ok &= Check(growth < 4096.0 + (injectLeak * frames) / 1024.0,
    "resident memory grows by less than 4 MB (" + Num(growth) + " KiB)");
#endif
  ok &= Check(glErrors == 0, "no GL error (" + Num(glErrors) + ")");
  ok &= Check(scene.Mapper->GetShaderBuildCount() == builds,
    "no shader rebuilt (" + Num(scene.Mapper->GetShaderBuildCount() - builds) + ")");
  ok &= Check(scene.Mapper->GetPatternUploadCount() == uploads,
    "no pattern upload (" + Num(scene.Mapper->GetPatternUploadCount() - uploads) + ")");
  ok &= Check(inkMin > 0.02 && inkMax < 0.98 && inkMax > inkMin,
    "hatching drawn and changing (ink " + Num(inkMin) + " .. " + Num(inkMax) + ")");
  ok &= Check(!observer->GetError() && !observer->GetWarning(), "no error or warning");
  return ok ? 0 : 1;
}
