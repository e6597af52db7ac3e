// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingIllustrationTextures
 * @brief   The textures one hatching draw samples: pattern, lightmap image, paper.
 *
 * What the style describes as settings (a stroke map or tonal art map, a lightmap
 * image, a paper image) this class turns into bound textures for one mapper's draw, as
 * vtkOpenGLTexture does for a vtkTexture: the pattern comes from the window's
 * vtkHatchingTextureCache (shared by every mapper of the window that draws with the
 * style, uploaded when the pattern changes), the lightmap and paper images are
 * uploaded here once per image change and context. It also decides which of the
 * lightmap and the paper the input can use (vtkHatchingIllustrationFS.glsl), with an
 * error or warning once per change of what it checked and a fallback (no lightmap,
 * paper on screen or the flat paper colour), and counts the uploads for tests.
 *
 * Errors and warnings are reported by the owner (the mapper), whose observers see
 * them. Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingTextureCache vtkHatchingPolyDataMapper vtkHatchingStyle
 */

#ifndef vtkHatchingIllustrationTextures_h
#define vtkHatchingIllustrationTextures_h

#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include <string> // for members

class vtkDataArray;
class vtkHatchingStyle;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkTextureObject;
class vtkWindow;

class vtkHatchingIllustrationTextures : public vtkObject
{
public:
  static vtkHatchingIllustrationTextures* New();
  vtkTypeMacro(vtkHatchingIllustrationTextures, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The object whose errors and warnings these are (not referenced).
  void SetOwner(vtkObject* owner) { this->Owner = owner; }

  /**
   * Decide which lightmap and paper `input` can use with `style` (`haveTCoords`: the
   * input has usable texture coordinates). Reports once per change of what it checks.
   */
  void Resolve(vtkPolyData* input, vtkHatchingStyle* style, bool haveTCoords);

  /// The lightmap drawn: 0 none, 1 a point array, 2 an image on the texture coordinates.
  int GetLightmap() const { return this->Lightmap; }
  /// A paper image is drawn.
  bool GetPaperImage() const { return this->PaperImage; }
  /// The paper image is placed by the texture coordinates (else on screen).
  bool GetPaperOnSurface() const { return this->PaperOnSurface; }

  /// The style's one-component lightmap point array of `input`, or null.
  static vtkDataArray* GetLightmapArray(vtkPolyData* input, vtkHatchingStyle* style);

  /**
   * Upload what changed for a draw in `window` and bind the lightmap and paper images
   * that Resolve() chose; the pattern and its octave layers are uploaded and bound when
   * first sampled (BindPattern(), BindOctaveLayers()).
   */
  void Bind(vtkOpenGLRenderWindow* window, vtkHatchingStyle* style);

  /**
   * The texture unit of the pattern, activated on the first call of a draw (every
   * activation costs an allocation in VTK's texture-unit bookkeeping,
   * vtkOpenGLState::ActivateTexture, so only shaders that sample it bind it); -1
   * without a pattern texture.
   */
  int BindPattern();

  /**
   * The texture unit of the pattern's octave layers (the window's cache uploads them on
   * first use), activated on the first call of a draw as BindPattern(); -1 without.
   */
  int BindOctaveLayers();

  /// Unbind what this draw bound.
  void Unbind();

  /// Texture units of the bound lightmap and paper images; -1 when not bound.
  int GetLightmapUnit() const;
  int GetPaperUnit() const;

  /// Size in texels of the paper image of the last upload.
  const int* GetPaperSize() const { return this->PaperSize; }

  /// The tonal art map levels the pattern texture holds as mip levels (0: none).
  int GetPatternLevels();

  /// Release the lightmap and paper textures in `window`'s context (and forget the
  /// pattern, which the window's cache keeps).
  void ReleaseGraphicsResources(vtkWindow* window);

  ///@{
  /// Uploads this object caused: of the pattern (to the window's cache) and of the
  /// lightmap and paper images.
  vtkGetMacro(PatternUploadCount, int);
  vtkGetMacro(ImageUploadCount, int);
  ///@}

protected:
  vtkHatchingIllustrationTextures();
  ~vtkHatchingIllustrationTextures() override;

  vtkObject* Owner = nullptr;

  int Lightmap = 0;
  bool PaperImage = false;
  bool PaperOnSurface = false;
  // what the lightmap and paper checks last saw: they report once per change of it
  struct Inputs
  {
    const void* Input = nullptr;
    vtkMTimeType InputTime = 0;
    bool HaveTCoords = false;
    const void* Lightmap = nullptr;
    vtkMTimeType LightmapTime = 0;
    const void* Paper = nullptr;
    vtkMTimeType PaperTime = 0;
    int PaperPlacement = 0;
    bool operator==(const Inputs& o) const
    {
      return this->Input == o.Input && this->InputTime == o.InputTime &&
        this->HaveTCoords == o.HaveTCoords && this->Lightmap == o.Lightmap &&
        this->LightmapTime == o.LightmapTime && this->Paper == o.Paper &&
        this->PaperTime == o.PaperTime && this->PaperPlacement == o.PaperPlacement;
    }
  };
  Inputs Checked;
  std::string CheckedArray; // the lightmap array name of that check

  /// The window's pattern texture for this draw, uploaded if it changed.
  vtkTextureObject* FindPattern();

  vtkTextureObject* Pattern = nullptr; // the window's, for this draw
  bool PatternBound = false;
  vtkOpenGLRenderWindow* Window = nullptr; // this draw's, for the octave layers
  vtkHatchingStyle* Style = nullptr;
  vtkTextureObject* Layers = nullptr; // the window's, once bound in this draw
  int PatternLevels = 0;
  int PatternUploadCount = 0;

  vtkSmartPointer<vtkTextureObject> LightmapTexture;
  vtkSmartPointer<vtkTextureObject> PaperTexture;
  vtkImageData* LightmapUploaded = nullptr; // image and time of the uploads
  vtkMTimeType LightmapUploadTime = 0;
  vtkImageData* PaperUploaded = nullptr;
  vtkMTimeType PaperUploadTime = 0;
  bool LightmapBound = false;
  bool PaperBound = false;
  int PaperSize[2] = { 1, 1 };
  int ImageUploadCount = 0;

private:
  vtkHatchingIllustrationTextures(const vtkHatchingIllustrationTextures&) = delete;
  void operator=(const vtkHatchingIllustrationTextures&) = delete;
};

#endif
