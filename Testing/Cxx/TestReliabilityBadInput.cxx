// SPDX-License-Identifier: BSD-3-Clause
// Bad input beyond TestHatchingBadInput: colour and 16-bit layer images, a 1x1 stroke
// map given to the style, a map taller than GL_MAX_TEXTURE_SIZE, zero, negative, NaN
// and infinite AddLayer parameters. Each case checks the message and what is drawn.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestGL.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLError.h" // GL loader, glGetError
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

using vtkHatchingTest::Check;
using vtkHatchingTest::GLErrors;
using vtkHatchingTest::Num;
using vtkHatchingTest::Says;

namespace
{
// a 32x32 layer pattern: a diagonal ramp of grey levels, some ink, some paper
unsigned char Pattern(int x, int y)
{
  return static_cast<unsigned char>((x * 37 + y * 11) % 256);
}

vtkSmartPointer<vtkImageData> MakeLayer(int type, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 1);
  image->AllocateScalars(type, components);
  vtkDataArray* s = image->GetPointData()->GetScalars();
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      const vtkIdType i = y * 32 + x;
      for (int c = 0; c < components; ++c)
      {
        s->SetComponent(i, c, Pattern(x, y));
      }
    }
  }
  return image;
}

// stroke map made from the given layer images
vtkSmartPointer<vtkImageData> Composite(
  std::initializer_list<vtkImageData*> layers, vtkTest::ErrorObserver* observer)
{
  vtkNew<vtkStrokeMapSource> source;
  source->AddObserver(vtkCommand::WarningEvent, observer);
  source->AddObserver(vtkCommand::ErrorEvent, observer);
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  for (vtkImageData* layer : layers)
  {
    source->AddInputData(layer);
  }
  source->Update();
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->DeepCopy(source->GetOutput());
  return out;
}

// largest absolute byte difference of two one-component uchar images (-1: not comparable)
int MaxByteDifference(vtkImageData* a, vtkImageData* b)
{
  auto* sa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* sb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!sa || !sb || sa->GetNumberOfValues() != sb->GetNumberOfValues())
  {
    return -1;
  }
  int worst = 0;
  for (vtkIdType i = 0; i < sa->GetNumberOfValues(); ++i)
  {
    worst = std::max(worst, std::abs(int(sa->GetValue(i)) - int(sb->GetValue(i))));
  }
  return worst;
}

}

int TestReliabilityBadInput(int, char*[])
{
  bool ok = true;
  vtkNew<vtkTest::ErrorObserver> observer;

  // --- colour layers: converted to luminance with a warning -------------------------
  {
    auto grey = MakeLayer(VTK_UNSIGNED_CHAR, 1);
    auto reference = Composite({ grey }, observer);
    ok &= Check(!observer->GetWarning() && !observer->GetError(), "grey layer: no message");
    observer->Clear();

    auto rgb = MakeLayer(VTK_UNSIGNED_CHAR, 3);
    auto fromRGB = Composite({ rgb }, observer);
    ok &= Says(observer, false, "converted to luminance", "RGB layer: warning");
    ok &= Check(MaxByteDifference(fromRGB, reference) == 0,
      "RGB layer with R=G=B gives the grey layer's map, byte for byte (max difference " +
        Num(MaxByteDifference(fromRGB, reference)) + ")");

    // RGBA: alpha is ignored
    auto rgba = MakeLayer(VTK_UNSIGNED_CHAR, 4);
    vtkDataArray* s = rgba->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    {
      s->SetComponent(i, 3, (i * 7) % 256);
    }
    auto fromRGBA = Composite({ rgba }, observer);
    ok &= Says(observer, false, "converted to luminance", "RGBA layer: warning");
    ok &= Check(MaxByteDifference(fromRGBA, reference) == 0, "RGBA layer: alpha ignored");

    // pure colours: luminance weights 0.2126, 0.7152, 0.0722 (Rec. 709), as a double
    // grey layer in [0,1] gives them
    auto colour = MakeLayer(VTK_UNSIGNED_CHAR, 3);
    auto lum = MakeLayer(VTK_DOUBLE, 1);
    vtkDataArray* c = colour->GetPointData()->GetScalars();
    vtkDataArray* l = lum->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < c->GetNumberOfTuples(); ++i)
    {
      const double r = (i % 3 == 0) ? 255 : 0;
      const double g = (i % 3 == 1) ? 255 : 0;
      const double b = (i % 5 == 0) ? 255 : 0;
      c->SetComponent(i, 0, r);
      c->SetComponent(i, 1, g);
      c->SetComponent(i, 2, b);
      l->SetComponent(i, 0, (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0);
    }
    auto fromColour = Composite({ colour }, observer);
    observer->Clear();
    auto fromLum = Composite({ lum }, observer);
    ok &= Check(MaxByteDifference(fromColour, fromLum) <= 1,
      "RGB layer of pure colours = its Rec. 709 luminance (max byte difference " +
        Num(MaxByteDifference(fromColour, fromLum)) + ")");
    observer->Clear();

    // --- 16-bit layers: scaled by the type range ------------------------------------
    auto u16 = MakeLayer(VTK_UNSIGNED_SHORT, 1);
    auto s16 = MakeLayer(VTK_SHORT, 1);
    vtkDataArray* su = u16->GetPointData()->GetScalars();
    vtkDataArray* ss = s16->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < su->GetNumberOfTuples(); ++i)
    {
      const double v = su->GetComponent(i, 0);   // the uchar pattern value
      su->SetComponent(i, 0, 257.0 * v);         // 255 -> 65535
      ss->SetComponent(i, 0, 257.0 * v - 32768); // 0 -> -32768, 255 -> 32767
    }
    auto fromU16 = Composite({ u16 }, observer);
    ok &= Check(!observer->GetWarning() && !observer->GetError(), "16-bit layer: no message");
    observer->Clear();
    ok &= Check(MaxByteDifference(fromU16, reference) == 0,
      "unsigned 16-bit layer (v*257) gives the 8-bit layer's map (max difference " +
        Num(MaxByteDifference(fromU16, reference)) + ")");
    auto fromS16 = Composite({ s16 }, observer);
    observer->Clear();
    ok &= Check(MaxByteDifference(fromS16, reference) == 0,
      "signed 16-bit layer (v*257-32768) gives the 8-bit layer's map (max difference " +
        Num(MaxByteDifference(fromS16, reference)) + ")");
    // an unsigned 16-bit layer taken as 0..255 would be nearly all paper: the map must
    // still have ink
    double sum = 0;
    auto* m = vtkUnsignedCharArray::SafeDownCast(fromU16->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < m->GetNumberOfValues(); ++i)
    {
      sum += m->GetValue(i);
    }
    ok &= Check(sum / m->GetNumberOfValues() < 200, "16-bit layer map has ink");
  }

  // --- 16-bit stroke map given to the style: same picture as the 8-bit map ----------
  {
    vtkNew<vtkStrokeMapSource> maps;
    maps->Update();
    vtkImageData* map8 = maps->GetOutput();
    vtkNew<vtkImageData> map16;
    map16->SetDimensions(map8->GetDimensions());
    map16->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
    auto* in = vtkUnsignedCharArray::SafeDownCast(map8->GetPointData()->GetScalars());
    auto* out = vtkUnsignedShortArray::SafeDownCast(map16->GetPointData()->GetScalars());
    for (vtkIdType i = 0; i < in->GetNumberOfValues(); ++i)
    {
      out->SetValue(i, static_cast<unsigned short>(257 * in->GetValue(i)));
    }
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::ErrorEvent, observer);
    scene.Mapper->GetStyle()->SetStrokeMapData(map8);
    scene.Window->Render();
    auto picture8 = vtkHatchingTest::Capture(scene.Window);
    scene.Mapper->GetStyle()->SetStrokeMapData(map16);
    scene.Window->Render();
    auto picture16 = vtkHatchingTest::Capture(scene.Window);
    const double d = vtkHatchingTest::MeanDifference(picture8, picture16);
    ok &= Check(!observer->GetError(), "16-bit stroke map accepted by the style");
    ok &= Check(d < 1e-3, "16-bit stroke map draws as the 8-bit one (difference " + Num(d) + ")");
    observer->Clear();
  }

  // --- a 1x1 stroke map given to the style: error, the default map drawn ------------
  {
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
    scene.Window->Render();
    auto reference = vtkHatchingTest::Capture(scene.Window); // default map
    vtkNew<vtkImageData> tiny;
    tiny->SetDimensions(1, 1, 1);
    tiny->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    tiny->GetPointData()->GetScalars()->SetComponent(0, 0, 0);
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::ErrorEvent, observer);
    scene.Mapper->GetStyle()->SetStrokeMapData(tiny);
    scene.Window->Render();
    ok &= Says(observer, true, "smaller than 4x4", "1x1 stroke map: error");
    auto picture = vtkHatchingTest::Capture(scene.Window);
    const double d = vtkHatchingTest::MeanDifference(reference, picture);
    const double grey = vtkHatchingTest::GreyShare(picture);
    ok &= Check(d < 0.01,
      "1x1 stroke map: the default map is drawn as it is without a map (difference " + Num(d) +
        ", grey share " + Num(grey) + " against " + Num(vtkHatchingTest::GreyShare(reference)) +
        ")");
    scene.Window->Render();
    ok &= Check(!observer->GetError(), "1x1 stroke map: the error is not repeated every frame");
    observer->Clear();
  }

  // --- a map taller than GL_MAX_TEXTURE_SIZE: cropped with a warning ----------------
  {
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
    scene.Mapper->GetStyle()->SetModeToHalftone();
    scene.Window->Render();
    auto* glWin = vtkOpenGLRenderWindow::SafeDownCast(scene.Window);
    const int maxSize = vtkTextureObject::GetMaximumTextureSize(glWin);
    std::cout << "GL_MAX_TEXTURE_SIZE: " << maxSize << std::endl;
    ok &= Check(maxSize >= 1024, "maximum texture size known");
    // 8 x (max+16) texels: 8 x 16400 on llvmpipe, 0.5 MB of float texels
    const int w = 8;
    const int h = maxSize + 16;
    vtkNew<vtkImageData> tall;
    tall->SetDimensions(w, h, 1);
    tall->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* t = vtkUnsignedCharArray::SafeDownCast(tall->GetPointData()->GetScalars());
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        t->SetValue(static_cast<vtkIdType>(y) * w + x, x < 2 ? 0 : 255); // vertical lines
      }
    }
    scene.Mapper->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Mapper->AddObserver(vtkCommand::ErrorEvent, observer);
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::ErrorEvent, observer);
    // the style uploads the shared pattern texture, so it reports the cropping
    scene.Mapper->GetStyle()->AddObserver(vtkCommand::WarningEvent, observer);
    scene.Mapper->GetStyle()->SetModeToStrokeMap();
    scene.Mapper->GetStyle()->SetStrokeMapData(tall);
    const int uploads = scene.Mapper->GetPatternUploadCount();
    scene.Window->Render();
    ok &= Check(!observer->GetError(), "tall map: no error");
    // (scale coherence samples the map's octave layers, at most 512 texels a tile per
    // axis: the style resamples it and says so; the plain texture would be cropped)
    ok &= Says(observer, false, "is resampled", "tall map: resampled with a warning");
    ok &= Check(scene.Mapper->GetPatternUploadCount() == uploads + 1, "tall map: uploaded once");
    ok &= Check(GLErrors(scene.Window) == 0, "tall map: no GL error");
    auto picture = vtkHatchingTest::Capture(scene.Window);
    const double ink = vtkHatchingTest::MeanInk(picture);
    ok &= Check(ink > 0.02 && ink < 0.9, "tall map: something is drawn (ink " + Num(ink) + ")");
    scene.Window->Render();
    ok &= Check(!observer->GetWarning(), "tall map: the warning is not repeated every frame");
    observer->Clear();
  }

  // --- AddLayer: zero, negative, NaN, infinite ---------------------------------------
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    struct Case
    {
      double angle, spacing, width, jitter, phase;
      const char* what;
    };
    const Case refused[] = {
      { 0, 0, 1, 0.3, 0, "zero spacing" },
      { 0, -8, 1, 0.3, 0, "negative spacing" },
      { 0, nan, 1, 0.3, 0, "NaN spacing" },
      { 0, inf, 1, 0.3, 0, "infinite spacing" },
      { 0, 8, 0, 0.3, 0, "zero width" },
      { 0, 8, -1, 0.3, 0, "negative width" },
      { 0, 8, nan, 0.3, 0, "NaN width" },
      { 0, 8, inf, 0.3, 0, "infinite width" },
      { 0, 8, 8, 0.3, 0, "width equal to spacing" },
      { nan, 8, 1, 0.3, 0, "NaN angle" },
      { inf, 8, 1, 0.3, 0, "infinite angle" },
      { -inf, 8, 1, 0.3, 0, "minus infinite angle" },
      { 0, 8, 1, nan, 0, "NaN jitter" },
      { 0, 8, 1, inf, 0, "infinite jitter" },
      { 0, 8, 1, 0.3, nan, "NaN phase" },
      { 0, 8, 1, 0.3, inf, "infinite phase" },
      { 0, 1e6, 1, 0.3, 0, "spacing above the map size" },
    };
    vtkNew<vtkStrokeMapSource> source;
    source->AddObserver(vtkCommand::ErrorEvent, observer);
    for (const Case& k : refused)
    {
      const int index = source->AddLayer(k.angle, k.spacing, k.width, k.jitter, k.phase);
      ok &= Check(
        index == -1 && source->GetNumberOfLayers() == 0, std::string("AddLayer refuses ") + k.what);
      ok &= Says(observer, true, "Layer not added", std::string(k.what) + ": error");
    }
    // out-of-range jitter and phase are folded into range: accepted, same as in range
    vtkNew<vtkStrokeMapSource> a;
    vtkNew<vtkStrokeMapSource> b;
    a->AddObserver(vtkCommand::ErrorEvent, observer);
    ok &= Check(a->AddLayer(30, 8, 2, -1.0, -0.75) == 0, "negative jitter and phase accepted");
    ok &= Check(a->AddLayer(-30, 8, 2, 5.0, 1.5) == 1, "jitter above 1, phase above 1 accepted");
    b->AddLayer(30, 8, 2, 0.0, 0.25);
    b->AddLayer(-30, 8, 2, 1.0, 0.5);
    ok &= Check(!observer->GetError(), "no error for folded jitter and phase");
    a->Update();
    b->Update();
    ok &= Check(MaxByteDifference(a->GetOutput(), b->GetOutput()) == 0,
      "jitter clamped to [0,1] and phase wrapped to [0,1) (max difference " +
        Num(MaxByteDifference(a->GetOutput(), b->GetOutput())) + ")");
    // after the refusals the source still makes its (default) map and it draws
    source->Update();
    ok &= Check(
      source->GetOutput()->GetDimensions()[0] == 256 && source->GetNumberOfOutputLayers() == 4,
      "after refused layers the default cross-hatching is made");
    auto sphere = vtkHatchingTest::MakeSphere();
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 200, 200);
    scene.Mapper->GetStyle()->SetStrokeMapConnection(source->GetOutputPort());
    scene.Window->Render();
    auto picture = vtkHatchingTest::Capture(scene.Window);
    const double ink = vtkHatchingTest::MeanInk(picture);
    ok &= Check(ink > 0.03 && vtkHatchingTest::GreyShare(picture) < 0.3,
      "after refused layers the sphere is hatched (ink " + Num(ink) + ")");
  }
  return ok ? 0 : 1;
}
