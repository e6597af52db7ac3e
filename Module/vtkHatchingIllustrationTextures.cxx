// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingIllustrationTextures.h"

#include "vtkHatchingStyle.h"
#include "vtkHatchingTextureCache.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHatchingIllustrationTextures);

namespace
{
// The texels of an image's first slice, in [0,1]: unsigned char and unsigned short
// scaled to [0,1], other types taken as they are (clamped). `rgba`: colour (grey
// repeated) and in alpha the luminance normalized to the image's own range; else one
// channel, the luminance (the first component of grey images).
bool ImageTexels(vtkImageData* image, bool rgba, std::vector<float>& texels, int size[2])
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scalars->GetNumberOfComponents() < 1 || scalars->GetNumberOfComponents() > 4)
  {
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || scalars->GetNumberOfTuples() < vtkIdType(dims[0]) * dims[1])
  {
    return false;
  }
  size[0] = dims[0];
  size[1] = dims[1];
  const int type = scalars->GetDataType();
  const double scale = type == VTK_UNSIGNED_CHAR ? 1.0 / 255.0
    : type == VTK_UNSIGNED_SHORT                 ? 1.0 / 65535.0
                                                 : 1.0;
  const int comps = scalars->GetNumberOfComponents();
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1];
  texels.assign(n * (rgba ? 4 : 1), 0.0f);
  float lo = 1.0f;
  float hi = 0.0f;
  for (std::size_t i = 0; i < n; ++i)
  {
    double rgb[3];
    for (int c = 0; c < 3; ++c)
    {
      const double v = scalars->GetComponent(static_cast<vtkIdType>(i), comps >= 3 ? c : 0);
      rgb[c] = std::isfinite(v) ? std::min(1.0, std::max(0.0, v * scale)) : 0.0;
    }
    const float lum = static_cast<float>(0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]);
    if (rgba)
    {
      for (int c = 0; c < 3; ++c)
      {
        texels[4 * i + c] = static_cast<float>(rgb[c]);
      }
      texels[4 * i + 3] = lum;
      lo = std::min(lo, lum);
      hi = std::max(hi, lum);
    }
    else
    {
      texels[i] = lum;
    }
  }
  if (rgba)
  {
    const float span = hi - lo;
    for (std::size_t i = 0; i < n; ++i)
    {
      texels[4 * i + 3] = span > 0.0f ? (texels[4 * i + 3] - lo) / span : 0.0f;
    }
  }
  return true;
}

// Upload (again) when the image, its contents or the context changed.
bool UpdateImageTexture(vtkSmartPointer<vtkTextureObject>& texture, vtkOpenGLRenderWindow* renWin,
  vtkImageData* image, bool rgba, vtkImageData*& uploaded, vtkMTimeType& time, int size[2])
{
  if (texture && texture->GetHandle() && texture->GetContext() == renWin && uploaded == image &&
    time == image->GetMTime())
  {
    return false;
  }
  std::vector<float> texels;
  if (!ImageTexels(image, rgba, texels, size))
  {
    return false;
  }
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  texture->SetContext(renWin);
  texture->SetWrapS(vtkTextureObject::Repeat);
  texture->SetWrapT(vtkTextureObject::Repeat);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  if (rgba)
  {
    // paper: 8 bits per channel are enough, and much cheaper to filter than floats
    std::vector<unsigned char> bytes(texels.size());
    std::transform(texels.begin(), texels.end(), bytes.begin(),
      [](float v) { return static_cast<unsigned char>(std::lround(v * 255.0f)); });
    texture->Create2DFromRaw(static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]),
      4, VTK_UNSIGNED_CHAR, bytes.data());
  }
  else
  {
    texture->Create2DFromRaw(static_cast<unsigned int>(size[0]), static_cast<unsigned int>(size[1]),
      1, VTK_FLOAT, texels.data());
  }
  vtkOpenGLStaticCheckErrorMacro("failed after uploading a lightmap or paper image");
  uploaded = image;
  time = image->GetMTime();
  return true;
}

bool IsUsableImage(vtkImageData* image)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  return scalars && image->GetNumberOfPoints() > 0 && scalars->GetNumberOfComponents() >= 1 &&
    scalars->GetNumberOfComponents() <= 4;
}
}

//------------------------------------------------------------------------------
vtkHatchingIllustrationTextures::vtkHatchingIllustrationTextures() = default;

//------------------------------------------------------------------------------
vtkHatchingIllustrationTextures::~vtkHatchingIllustrationTextures() = default;

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingIllustrationTextures::GetLightmapArray(
  vtkPolyData* input, vtkHatchingStyle* style)
{
  const char* name = style->GetLightmapArrayName();
  if (*name == '\0' || !input)
  {
    return nullptr;
  }
  vtkDataArray* data = vtkDataArray::SafeDownCast(input->GetPointData()->GetAbstractArray(name));
  return data && data->GetNumberOfComponents() == 1 ? data : nullptr;
}

//------------------------------------------------------------------------------
void vtkHatchingIllustrationTextures::Resolve(
  vtkPolyData* input, vtkHatchingStyle* style, bool haveTCoords)
{
  vtkObject* owner = this->Owner ? this->Owner : this;
  vtkImageData* lightmapImage = style->GetEffectiveLightmapImage();
  vtkImageData* paperImage = style->GetEffectivePaperImage();
  const char* name = style->GetLightmapArrayName(); // never null
  const bool named = *name != '\0';
  vtkAbstractArray* array =
    input && named ? input->GetPointData()->GetAbstractArray(name) : nullptr;

  // errors once per change of what is checked (compared field by field: nothing is
  // allocated on unchanged frames, which this runs on)
  Inputs seen;
  seen.Input = input;
  seen.InputTime = input ? input->GetMTime() : 0;
  seen.HaveTCoords = haveTCoords;
  seen.Lightmap = lightmapImage;
  seen.LightmapTime = lightmapImage ? lightmapImage->GetMTime() : 0;
  seen.Paper = paperImage;
  seen.PaperTime = paperImage ? paperImage->GetMTime() : 0;
  seen.PaperPlacement = style->GetPaperPlacement();
  const bool report = !(seen == this->Checked) || name != this->CheckedArray;
  if (report)
  {
    this->Checked = seen;
    this->CheckedArray = name;
  }

  this->Lightmap = 0;
  const char* fallback = "; drawing without a lightmap (full detail) instead.";
  if (lightmapImage)
  {
    if (!IsUsableImage(lightmapImage))
    {
      if (report)
      {
        vtkErrorWithObjectMacro(
          owner, "The lightmap image is empty or has no scalars of 1 to 4 components" << fallback);
      }
    }
    else if (!haveTCoords)
    {
      if (report)
      {
        vtkErrorWithObjectMacro(owner,
          "A lightmap image is placed by the texture coordinates, and the input has "
          "none (use a point array for the lightmap, or generate coordinates)"
            << fallback);
      }
    }
    else
    {
      this->Lightmap = 2;
    }
  }
  else if (named && input)
  {
    vtkDataArray* data = vtkDataArray::SafeDownCast(array);
    if (!array)
    {
      if (report)
      {
        vtkErrorWithObjectMacro(
          owner, "The input has no point array '" << name << "' for the lightmap" << fallback);
      }
    }
    else if (!data)
    {
      if (report)
      {
        vtkErrorWithObjectMacro(owner,
          "The lightmap array '" << name << "' is not numeric (" << array->GetClassName() << ")"
                                 << fallback);
      }
    }
    else if (data->GetNumberOfComponents() != 1)
    {
      if (report)
      {
        vtkErrorWithObjectMacro(owner,
          "The lightmap array '" << name << "' has " << data->GetNumberOfComponents()
                                 << " components; the detail has one" << fallback);
      }
    }
    else
    {
      this->Lightmap = 1;
    }
  }

  this->PaperImage = false;
  this->PaperOnSurface = false;
  if (paperImage)
  {
    if (!IsUsableImage(paperImage))
    {
      if (report)
      {
        vtkErrorWithObjectMacro(owner,
          "The paper image is empty or has no scalars of 1 to 4 components; drawing "
          "the flat paper colour instead.");
      }
    }
    else
    {
      this->PaperImage = true;
      this->PaperOnSurface = style->GetPaperPlacement() == vtkHatchingStyle::PaperOnSurface;
      if (this->PaperOnSurface && !haveTCoords)
      {
        this->PaperOnSurface = false;
        if (report)
        {
          vtkWarningWithObjectMacro(owner,
            "Paper on the surface is placed by the texture coordinates, and the "
            "input has none; the paper is placed on screen instead.");
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkHatchingIllustrationTextures::Bind(vtkOpenGLRenderWindow* window, vtkHatchingStyle* style)
{
  this->Pattern = nullptr;
  this->PatternBound = false;
  this->Layers = nullptr;
  this->LightmapBound = false;
  this->PaperBound = false;
  this->Window = window;
  this->Style = style;
  if (!window)
  {
    return;
  }
  int size[2] = { 1, 1 };
  if (this->Lightmap == 2)
  {
    if (UpdateImageTexture(this->LightmapTexture, window, style->GetEffectiveLightmapImage(), false,
          this->LightmapUploaded, this->LightmapUploadTime, size))
    {
      ++this->ImageUploadCount;
    }
    if (this->LightmapTexture && this->LightmapTexture->GetHandle())
    {
      this->LightmapTexture->Activate();
      this->LightmapBound = true;
    }
  }
  if (this->PaperImage)
  {
    if (UpdateImageTexture(this->PaperTexture, window, style->GetEffectivePaperImage(), true,
          this->PaperUploaded, this->PaperUploadTime, size))
    {
      ++this->ImageUploadCount;
      this->PaperSize[0] = size[0];
      this->PaperSize[1] = size[1];
    }
    if (this->PaperTexture && this->PaperTexture->GetHandle())
    {
      this->PaperTexture->Activate();
      this->PaperBound = true;
    }
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkHatchingIllustrationTextures::FindPattern()
{
  if (!this->Pattern && this->Window && this->Style)
  {
    // the window keeps one pattern texture per style for all the mappers that share it;
    // fetched (and uploaded) only by a draw that samples it: the octave layers take its
    // place in the octave-blended modes, the line screen is computed
    bool uploaded = false;
    this->Pattern = vtkHatchingTextureCache::For(this->Window)
                      ->GetPatternTexture(this->Style, &uploaded, &this->PatternLevels);
    if (uploaded)
    {
      ++this->PatternUploadCount;
    }
  }
  return this->Pattern;
}

//------------------------------------------------------------------------------
int vtkHatchingIllustrationTextures::GetPatternLevels()
{
  this->FindPattern();
  return this->PatternLevels;
}

//------------------------------------------------------------------------------
int vtkHatchingIllustrationTextures::BindPattern()
{
  if (!this->FindPattern())
  {
    return -1;
  }
  if (!this->PatternBound)
  {
    this->Pattern->Activate();
    this->PatternBound = true;
  }
  return this->Pattern->GetTextureUnit();
}

//------------------------------------------------------------------------------
int vtkHatchingIllustrationTextures::BindOctaveLayers()
{
  if (!this->Layers && this->Window && this->Style)
  {
    bool uploaded = false;
    this->Layers =
      vtkHatchingTextureCache::For(this->Window)->GetOctaveLayersTexture(this->Style, &uploaded);
    if (uploaded)
    {
      ++this->PatternUploadCount;
    }
    if (this->Layers)
    {
      this->Layers->Activate();
    }
  }
  return this->Layers ? this->Layers->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
void vtkHatchingIllustrationTextures::Unbind()
{
  if (this->Pattern && this->PatternBound)
  {
    this->Pattern->Deactivate();
  }
  if (this->Layers)
  {
    this->Layers->Deactivate();
  }
  this->Layers = nullptr;
  this->Window = nullptr;
  this->Style = nullptr;
  this->Pattern = nullptr;
  this->PatternBound = false;
  if (this->LightmapBound)
  {
    this->LightmapTexture->Deactivate();
    this->LightmapBound = false;
  }
  if (this->PaperBound)
  {
    this->PaperTexture->Deactivate();
    this->PaperBound = false;
  }
}

//------------------------------------------------------------------------------
int vtkHatchingIllustrationTextures::GetLightmapUnit() const
{
  return this->LightmapBound ? this->LightmapTexture->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
int vtkHatchingIllustrationTextures::GetPaperUnit() const
{
  return this->PaperBound ? this->PaperTexture->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
void vtkHatchingIllustrationTextures::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Pattern = nullptr;
  this->PatternBound = false;
  for (vtkTextureObject* texture : { this->LightmapTexture.Get(), this->PaperTexture.Get() })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(window);
    }
  }
  this->LightmapUploaded = nullptr;
  this->PaperUploaded = nullptr;
}

//------------------------------------------------------------------------------
void vtkHatchingIllustrationTextures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lightmap: " << this->Lightmap << "\n";
  os << indent << "PaperImage: " << (this->PaperImage ? "On" : "Off") << "\n";
  os << indent << "PaperOnSurface: " << (this->PaperOnSurface ? "On" : "Off") << "\n";
  os << indent << "PatternUploadCount: " << this->PatternUploadCount << "\n";
  os << indent << "ImageUploadCount: " << this->ImageUploadCount << "\n";
}
