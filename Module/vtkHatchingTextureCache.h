// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingTextureCache
 * @brief   The hatching textures of one render window, shared by all its mappers.
 *
 * A vtkHatchingStyle holds settings only; what its pattern becomes on the GPU lives
 * here, on the rendering side, as vtkTexture's image becomes vtkOpenGLTexture's texture
 * object. VTK's OpenGL contexts share no objects (OSMesa's each have their own), so a
 * texture belongs to one render window: each window has one cache (For()), and in it
 * one pattern texture per style. Every mapper drawing with a style in that window uses
 * the same texture, and the first to draw a changed pattern uploads it: two mappers
 * with one style in one window upload once, a style drawn in two windows once per
 * window. The built-in region screens (one texture for every region table) are kept
 * here too.
 *
 * The texture objects register with their window (vtkTextureObject::SetContext), so
 * the window's own ReleaseGraphicsResources releases them; a released texture is
 * uploaded again on its next use. A window's cache is dropped when the window is
 * deleted, a style's textures once the style is gone.
 *
 * Private to the module: not installed, not wrapped.
 *
 * @sa vtkHatchingStyle vtkHatchingPolyDataMapper
 */

#ifndef vtkHatchingTextureCache_h
#define vtkHatchingTextureCache_h

#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members
#include "vtkWeakPointer.h"  // for members

#include <vector> // for members

class vtkHatchingStyle;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class vtkHatchingTextureCache : public vtkObject
{
public:
  static vtkHatchingTextureCache* New();
  vtkTypeMacro(vtkHatchingTextureCache, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The cache of `window`, made on first use (null for a null window). Owned by the
   * module and dropped when the window is deleted.
   */
  static vtkHatchingTextureCache* For(vtkOpenGLRenderWindow* window);

  /**
   * Release the textures of `style` in `window` (every window when null; every style
   * of the window when `style` is null). Harmless for a window that never drew.
   */
  static void Release(vtkWindow* window, vtkHatchingStyle* style);

  /**
   * The pattern of `style` as a texture of this window, uploaded (`*uploaded` set) only
   * when the pattern changed since its last upload here or the texture was released.
   * `*levels`: the tonal art map levels the texture holds as mip levels (0: none).
   * Patterns larger than the context's maximum texture size are cropped with a warning.
   */
  vtkTextureObject* GetPatternTexture(
    vtkHatchingStyle* style, bool* uploaded = nullptr, int* levels = nullptr);

  /**
   * The octave layers of `style`'s pattern (vtkHatchingStyle::GetOctaveLayers) as a 3D
   * texture of this window (repeating across the tile, clamped across the layers,
   * trilinear), uploaded (`*uploaded` set) only when the pattern changed since its
   * last upload here or the texture was released. Null for the line screen.
   */
  vtkTextureObject* GetOctaveLayersTexture(vtkHatchingStyle* style, bool* uploaded = nullptr);

  /**
   * The built-in screens of the region patterns (line, dot, cross-hatch, stipple in
   * the four channels of one RGBA texture), uploaded once per window.
   */
  vtkTextureObject* GetRegionScreens();

  /**
   * Number of pattern uploads made in this window (for tests).
   */
  vtkGetMacro(PatternUploadCount, int);

protected:
  vtkHatchingTextureCache();
  ~vtkHatchingTextureCache() override;

  struct PatternEntry
  {
    vtkWeakPointer<vtkHatchingStyle> Style;
    vtkSmartPointer<vtkTextureObject> Texture;
    vtkMTimeType Time = 0;
    int Mode = -1;
    int Levels = 0;
    vtkSmartPointer<vtkTextureObject> Layers;
    vtkMTimeType LayersTime = 0;
    int LayersMode = -1;
  };
  /// The entry of `style`, made on first use (entries of deleted styles dropped).
  PatternEntry* FindEntry(vtkHatchingStyle* style);
  /// Upload the pattern of `entry.Style` into its texture.
  void UploadPattern(PatternEntry& entry, vtkMTimeType patternTime);

  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  std::vector<PatternEntry> Patterns;
  vtkSmartPointer<vtkTextureObject> RegionScreens;
  int PatternUploadCount = 0;

private:
  vtkHatchingTextureCache(const vtkHatchingTextureCache&) = delete;
  void operator=(const vtkHatchingTextureCache&) = delete;
};

#endif
