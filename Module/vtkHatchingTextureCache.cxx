// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingTextureCache.h"

#include "vtkHatchingMath.h"
#include "vtkHatchingStyle.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h" // also brings in the GL loader (glew in 9.1, glad in 9.4+)
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkHatchingTextureCache);

namespace
{
constexpr int RegionScreenSize = 64;

// The caches of the live windows. A window's entry goes with its DeleteEvent, while
// the window (and its context) still exist, so its textures are released in it.
struct WindowCache
{
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  vtkSmartPointer<vtkHatchingTextureCache> Cache;
};

std::vector<WindowCache>& Registry()
{
  static std::vector<WindowCache> registry;
  return registry;
}

void DropWindow(vtkObject* caller, unsigned long, void*, void*)
{
  std::vector<WindowCache>& registry = Registry();
  // moved out first: the textures' release may call back into the registry
  std::vector<WindowCache> dropped;
  for (auto it = registry.begin(); it != registry.end();)
  {
    if (!it->Window || it->Window.GetPointer() == caller)
    {
      dropped.push_back(std::move(*it));
      it = registry.erase(it);
    }
    else
    {
      ++it;
    }
  }
}

double Clamp01(double v)
{
  return std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : 0.0;
}

// Stipple: 8 x 8 dots on a jittered grid per tile, the distance to the nearest dot
// centre (wrapped), histogram-equalized so a threshold inks exactly 1 - I.
std::vector<float> MakeStipple(int size)
{
  const int cells = 8;
  const float cell = static_cast<float>(size) / cells;
  std::vector<float> cx(cells * cells);
  std::vector<float> cy(cells * cells);
  unsigned int seed = 12345u;
  auto random = [&seed]()
  {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<float>((seed >> 8) & 0xffffu) / 65535.0f;
  };
  for (int j = 0; j < cells; ++j)
  {
    for (int i = 0; i < cells; ++i)
    {
      cx[j * cells + i] = (i + 0.2f + 0.6f * random()) * cell;
      cy[j * cells + i] = (j + 0.2f + 0.6f * random()) * cell;
    }
  }
  std::vector<float> tile(static_cast<std::size_t>(size) * size);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float px = x + 0.5f;
      const float py = y + 0.5f;
      const int ci = static_cast<int>(px / cell);
      const int cj = static_cast<int>(py / cell);
      float best = 1e30f;
      for (int dj = -1; dj <= 1; ++dj)
      {
        for (int di = -1; di <= 1; ++di)
        {
          const int i = ((ci + di) % cells + cells) % cells;
          const int j = ((cj + dj) % cells + cells) % cells;
          // the neighbour's centre, moved by whole tiles to the nearest copy
          float dx = cx[j * cells + i] - px;
          float dy = cy[j * cells + i] - py;
          dx -= size * std::round(dx / size);
          dy -= size * std::round(dy / size);
          best = std::min(best, dx * dx + dy * dy);
        }
      }
      tile[static_cast<std::size_t>(y) * size + x] = std::sqrt(best);
    }
  }
  vtkHatching::EqualizeHistogram(tile);
  return tile;
}
}

//------------------------------------------------------------------------------
vtkHatchingTextureCache::vtkHatchingTextureCache() = default;

//------------------------------------------------------------------------------
vtkHatchingTextureCache::~vtkHatchingTextureCache() = default;

//------------------------------------------------------------------------------
vtkHatchingTextureCache* vtkHatchingTextureCache::For(vtkOpenGLRenderWindow* window)
{
  if (!window)
  {
    return nullptr;
  }
  std::vector<WindowCache>& registry = Registry();
  for (const WindowCache& item : registry)
  {
    if (item.Window == window)
    {
      return item.Cache;
    }
  }
  WindowCache item;
  item.Window = window;
  item.Cache = vtkSmartPointer<vtkHatchingTextureCache>::New();
  item.Cache->Window = window;
  vtkNew<vtkCallbackCommand> drop;
  drop->SetCallback(DropWindow);
  window->AddObserver(vtkCommand::DeleteEvent, drop);
  registry.push_back(item);
  return item.Cache;
}

//------------------------------------------------------------------------------
void vtkHatchingTextureCache::Release(vtkWindow* window, vtkHatchingStyle* style)
{
  for (const WindowCache& item : Registry())
  {
    if (window && item.Window.GetPointer() != window)
    {
      continue;
    }
    vtkHatchingTextureCache* cache = item.Cache;
    for (auto it = cache->Patterns.begin(); it != cache->Patterns.end();)
    {
      if (!style || !it->Style || it->Style == style)
      {
        if (it->Texture && item.Window)
        {
          it->Texture->ReleaseGraphicsResources(item.Window);
        }
        if (it->Layers && item.Window)
        {
          it->Layers->ReleaseGraphicsResources(item.Window);
        }
        it = cache->Patterns.erase(it);
      }
      else
      {
        ++it;
      }
    }
    if (!style && cache->RegionScreens && item.Window)
    {
      cache->RegionScreens->ReleaseGraphicsResources(item.Window);
    }
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkHatchingTextureCache::GetPatternTexture(
  vtkHatchingStyle* style, bool* uploaded, int* levels)
{
  if (uploaded)
  {
    *uploaded = false;
  }
  if (levels)
  {
    *levels = 0;
  }
  vtkOpenGLRenderWindow* context = this->Window;
  if (!context || !style)
  {
    return nullptr;
  }
  PatternEntry* entry = this->FindEntry(style);
  if (!entry->Texture || !entry->Texture->GetHandle() || entry->Texture->GetContext() != context)
  {
    // new, or released with the window's resources (Finalize, a new context): start
    // from a fresh texture object
    entry->Texture = vtkSmartPointer<vtkTextureObject>::New();
    entry->Time = 0;
    entry->Texture->SetContext(context);
    entry->Texture->SetWrapS(vtkTextureObject::Repeat);
    entry->Texture->SetWrapT(vtkTextureObject::Repeat);
    entry->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  }
  const vtkMTimeType patternTime = style->GetPatternMTime();
  if (patternTime != entry->Time || style->GetMode() != entry->Mode || !entry->Texture->GetHandle())
  {
    this->UploadPattern(*entry, patternTime);
    ++this->PatternUploadCount;
    if (uploaded)
    {
      *uploaded = true;
    }
  }
  if (levels)
  {
    *levels = entry->Levels;
  }
  return entry->Texture;
}

//------------------------------------------------------------------------------
vtkHatchingTextureCache::PatternEntry* vtkHatchingTextureCache::FindEntry(vtkHatchingStyle* style)
{
  PatternEntry* entry = nullptr;
  for (auto it = this->Patterns.begin(); it != this->Patterns.end();)
  {
    if (!it->Style)
    {
      it = this->Patterns.erase(it); // its style is gone
      continue;
    }
    if (it->Style == style)
    {
      entry = &*it;
    }
    ++it;
  }
  if (!entry)
  {
    this->Patterns.emplace_back();
    entry = &this->Patterns.back();
    entry->Style = style;
  }
  return entry;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkHatchingTextureCache::GetOctaveLayersTexture(
  vtkHatchingStyle* style, bool* uploaded)
{
  if (uploaded)
  {
    *uploaded = false;
  }
  vtkOpenGLRenderWindow* context = this->Window;
  if (!context || !style)
  {
    return nullptr;
  }
  PatternEntry* entry = this->FindEntry(style);
  if (!entry->Layers || !entry->Layers->GetHandle() || entry->Layers->GetContext() != context)
  {
    entry->Layers = vtkSmartPointer<vtkTextureObject>::New();
    entry->LayersTime = 0;
    entry->Layers->SetContext(context);
    // the tile repeats; f runs from the first layer's centre to the last's
    entry->Layers->SetWrapS(vtkTextureObject::Repeat);
    entry->Layers->SetWrapT(vtkTextureObject::Repeat);
    entry->Layers->SetWrapR(vtkTextureObject::ClampToEdge);
    entry->Layers->SetMinificationFilter(vtkTextureObject::Linear);
    entry->Layers->SetMagnificationFilter(vtkTextureObject::Linear);
  }
  const vtkMTimeType patternTime = style->GetPatternMTime();
  if (patternTime != entry->LayersTime || style->GetMode() != entry->LayersMode ||
    !entry->Layers->GetHandle())
  {
    int dims[3] = { 0, 0, 0 };
    const std::vector<float>* layers = style->GetOctaveLayers(dims);
    if (!layers || layers->empty())
    {
      return nullptr; // the line screen: computed, nothing to sample
    }
    // (GL 3.2 promises 3D textures of 256 texels only; llvmpipe and GPUs take 2048)
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
    if (maxSize > 0 && (dims[0] > maxSize || dims[1] > maxSize || dims[2] > maxSize))
    {
      vtkWarningWithObjectMacro(style,
        "The octave layers (" << dims[0] << "x" << dims[1] << "x" << dims[2]
                              << ") exceed the largest texture this context takes (" << maxSize
                              << "); the pattern is drawn as paper.");
      return nullptr;
    }
    entry->Layers->Create3DFromRaw(static_cast<unsigned int>(dims[0]),
      static_cast<unsigned int>(dims[1]), static_cast<unsigned int>(dims[2]), 1, VTK_FLOAT,
      const_cast<float*>(layers->data()));
    vtkOpenGLCheckErrorMacro("failed after uploading the hatching octave layers");
    entry->LayersTime = patternTime;
    entry->LayersMode = style->GetMode();
    ++this->PatternUploadCount;
    if (uploaded)
    {
      *uploaded = true;
    }
  }
  return entry->Layers;
}

//------------------------------------------------------------------------------
void vtkHatchingTextureCache::UploadPattern(PatternEntry& entry, vtkMTimeType patternTime)
{
  vtkHatchingStyle* style = entry.Style;
  vtkOpenGLRenderWindow* context = this->Window;
  std::vector<float> texels;
  int width = 0;
  int height = 0;
  if (!style->GetPatternTexels(texels, width, height) || texels.empty())
  {
    // cannot happen with the built-in fallbacks; draw paper rather than garbage
    texels.assign(1, 1.0f);
    width = height = 1;
  }
  bool croppedPattern = false;
  const int maxSize = vtkTextureObject::GetMaximumTextureSize(context);
  if (maxSize > 0 && (width > maxSize || height > maxSize))
  {
    // reported by the style: its pattern is what does not fit
    vtkWarningWithObjectMacro(style,
      "The pattern (" << width << "x" << height
                      << ") exceeds the largest texture this context takes (" << maxSize
                      << "); it is cropped to " << maxSize << ".");
    const int w = std::min(width, maxSize);
    const int h = std::min(height, maxSize);
    std::vector<float> cropped(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
    {
      std::copy_n(texels.begin() + static_cast<std::ptrdiff_t>(y) * width, w,
        cropped.begin() + static_cast<std::ptrdiff_t>(y) * w);
    }
    texels.swap(cropped);
    width = w;
    height = h;
    croppedPattern = true;
  }

  // Halftone screens are sampled without mipmaps: averaging a screen turns it into a
  // flat grey that a threshold cannot reproduce; the antialiased threshold fades to the
  // flat tone itself. Stroke maps are mipmapped so distant strokes blend to tone.
  vtkTextureObject* texture = entry.Texture;
  const bool mipmaps = style->GetMode() == vtkHatchingStyle::StrokeMap;
  texture->SetMinificationFilter(
    mipmaps ? vtkTextureObject::LinearMipmapLinear : vtkTextureObject::Linear);
  texture->Create2DFromRaw(static_cast<unsigned int>(width), static_cast<unsigned int>(height), 1,
    VTK_FLOAT, texels.data());
  // a tonal art map's levels are the mip levels (finest first); other maps get GL's
  // box-filtered ones
  std::vector<vtkImageData*> levels;
  if (mipmaps && !croppedPattern)
  {
    style->GetPatternMipLevels(levels, true);
  }
  entry.Levels = levels.empty() ? 0 : static_cast<int>(levels.size()) + 1;
  if (mipmaps)
  {
    texture->Activate();
    if (levels.empty())
    {
      // (vtkTextureObject's MaxLevel is 0: the octaves sample level 0, which their tone
      // table is measured on; the generated levels are there for a larger MaxLevel)
      texture->SetMaxLevel(0);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
      glGenerateMipmap(GL_TEXTURE_2D);
    }
    else
    {
      const GLint format = static_cast<GLint>(texture->GetInternalFormat(VTK_FLOAT, 1, false));
      std::vector<float> values;
      for (std::size_t m = 0; m < levels.size(); ++m)
      {
        vtkDataArray* scalars = levels[m]->GetPointData()->GetScalars();
        const int w = width >> (m + 1);
        const int h = height >> (m + 1);
        values.resize(static_cast<std::size_t>(w) * h);
        // threshold maps are unsigned char (255 = paper), as the finest level
        const double scale =
          scalars->GetDataType() == VTK_FLOAT || scalars->GetDataType() == VTK_DOUBLE ? 1.0
                                                                                      : 1.0 / 255.0;
        for (std::size_t i = 0; i < values.size(); ++i)
        {
          values[i] = static_cast<float>(
            Clamp01(scalars->GetComponent(static_cast<vtkIdType>(i), 0) * scale));
        }
        glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(m + 1), format, w, h, 0, GL_RED, GL_FLOAT,
          values.data());
      }
      texture->SetMaxLevel(static_cast<int>(levels.size()));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size()));
    }
    texture->Deactivate();
  }
  vtkOpenGLCheckErrorMacro("failed after uploading the hatching pattern");
  entry.Time = patternTime;
  entry.Mode = style->GetMode();
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkHatchingTextureCache::GetRegionScreens()
{
  vtkOpenGLRenderWindow* context = this->Window;
  if (!context)
  {
    return nullptr;
  }
  if (!this->RegionScreens || !this->RegionScreens->GetHandle() ||
    this->RegionScreens->GetContext() != context)
  {
    // the built-in screens as one RGBA texture
    const int n = RegionScreenSize;
    const std::vector<float> line = vtkHatching::MakeScreen(vtkHatching::Screen::Line, n);
    const std::vector<float> dot = vtkHatching::MakeScreen(vtkHatching::Screen::Dot, n);
    const std::vector<float> cross = vtkHatching::MakeScreen(vtkHatching::Screen::CrossHatch, n);
    const std::vector<float> stipple = MakeStipple(n);
    std::vector<float> texels(4 * static_cast<std::size_t>(n) * n);
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      texels[4 * i + 0] = line[i];
      texels[4 * i + 1] = dot[i];
      texels[4 * i + 2] = cross[i];
      texels[4 * i + 3] = stipple[i];
    }
    this->RegionScreens = vtkSmartPointer<vtkTextureObject>::New();
    this->RegionScreens->SetContext(context);
    this->RegionScreens->SetWrapS(vtkTextureObject::Repeat);
    this->RegionScreens->SetWrapT(vtkTextureObject::Repeat);
    this->RegionScreens->SetMagnificationFilter(vtkTextureObject::Linear);
    this->RegionScreens->SetMinificationFilter(vtkTextureObject::Linear);
    this->RegionScreens->Create2DFromRaw(
      static_cast<unsigned int>(n), static_cast<unsigned int>(n), 4, VTK_FLOAT, texels.data());
    vtkOpenGLCheckErrorMacro("failed after uploading the region screens");
  }
  return this->RegionScreens;
}

//------------------------------------------------------------------------------
void vtkHatchingTextureCache::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Window: " << this->Window.GetPointer() << "\n";
  os << indent << "Patterns: " << this->Patterns.size() << "\n";
  os << indent << "PatternUploadCount: " << this->PatternUploadCount << "\n";
}
