// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingStyle
 * @brief   The look of a hatched surface: pattern, threshold, scale and colours.
 *
 * vtkHatchingStyle holds everything vtkHatchingPolyDataMapper needs to turn lighting
 * into ink, apart from the geometry. It is to the mapper what vtkProperty is to an
 * actor: one style can be shared by many mappers, and changing it between frames only
 * changes shader uniforms. Only the choices that change the shader's code (mode,
 * threshold kind, coordinate mode) rebuild shaders, and only the pattern image
 * (screen type or stroke map) re-uploads the texture.
 *
 * Two modes, after Freudenberg's real-time stroke-based halftoning:
 * - Halftone: a built-in tileable screen T (line, dot or cross-hatch) is compared with
 *   the intensity I at every pixel, so strokes thicken where the light falls off.
 * - StrokeMap: a texture of prioritized stroke layers, one grey level per layer
 *   (see vtkStrokeMapSource); the same threshold shows more layers as I falls.
 *
 * The threshold is `clamp(0.5 + c (T + I - 1))` by default (Calibrated): the seed's
 * `clamp(1 - c (1 - (T + I)))` (Seed) draws every mid tone 1/(2c) too light, the
 * centred ramp does not. Antialiased derives c from the screen's change across one
 * pixel so stroke edges stay about one pixel wide, at any zoom, for screens and for
 * stroke maps whose strokes grow from their centre line (vtkStrokeMapSource's default);
 * on a flat-level stroke map the layers then switch on sharply.
 *
 * Sizes: StrokeScale multiplies the size and spacing of the pattern. At 1, one
 * halftone period spans 8 units and one stroke-map texel spans 1 unit, where a unit is
 * a pixel for screen coordinates, 1/256 of the texture-coordinate range for the mesh's
 * own texture coordinates, and ObjectUnit (by default 1/512 of the bounding-box
 * diagonal) for object-space (triplanar) and curvature-aligned coordinates.
 *
 * @sa vtkHatchingPolyDataMapper vtkStrokeMapSource
 */

#ifndef vtkHatchingStyle_h
#define vtkHatchingStyle_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h"  // for members
#include "vtkWrappingHints.h" // for VTK_WRAPEXCLUDE

#include <string>  // for ToneArrayName
#include <utility> // for std::pair
#include <vector>  // for GetPatternTexels

class vtkAlgorithm;
class vtkAlgorithmOutput;
class vtkImageData;
class vtkDataArray;
class vtkPiecewiseFunction;
class vtkStrokeMapSource;
class vtkTexture;
class vtkTonalArtMapSource;

class VTKHATCHING_EXPORT vtkHatchingStyle : public vtkObject
{
public:
  static vtkHatchingStyle* New();
  vtkTypeMacro(vtkHatchingStyle, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ModeType
  {
    Halftone = 0,
    StrokeMap = 1
  };

  enum ScreenType
  {
    LineScreen = 0,
    DotScreen = 1,
    CrossHatchScreen = 2
  };

  enum ThresholdType
  {
    Calibrated = 0,
    Seed = 1,
    Antialiased = 2
  };

  enum CoordinateModeType
  {
    /// The mesh's own texture coordinates. A mesh without them gets curvature-aligned
    /// stroke coordinates computed once (AutomaticCoordinates: triangles only, at most
    /// AutomaticCoordinatesMaximumPoints points, not changing at every render, curvature
    /// that sets a direction), else object space (triplanar), with a warning.
    TextureCoordinates = 0,
    /// Fixed to the paper, in pixels: strokes do not follow the surface.
    ScreenSpace = 1,
    /// Triplanar: axis-aligned projections of the model coordinates, the one the normal
    /// faces most. Needs no texture coordinates; strokes stay on the surface. A mesh of
    /// polygons that holds still (the rule of AutomaticCoordinates: no vertex, line or
    /// strip cells, not changed at two or more of the last four renders) is projected
    /// once per mesh, each polygon along the axis its normal faces most, and drawn at the
    /// cost of mesh coordinates; otherwise, and with AutomaticCoordinates off, the
    /// projection is chosen per pixel (without scale coherence, two blended in narrow
    /// bands where they trade places). Both place the strokes alike on every piece of a
    /// distributed mesh (the projection is per polygon); projected, the octave level is
    /// taken at the vertices, from the triangles of their own piece, so on a piece's
    /// border it may differ a little from the whole mesh's.
    ObjectSpace = 2,
    /// Strokes along the principal curvature directions: the point array
    /// CurvatureCoordinatesArrayName (made by vtkCurvatureStrokeCoordinates), in model
    /// units scaled by ObjectUnit; ObjectSpace, with a warning, when the input has none.
    CurvatureAligned = 3
  };

  ///@{
  /**
   * Halftone screen or stroke map. Default StrokeMap, with the default cross-hatching
   * map of vtkStrokeMapSource when no map is set.
   */
  vtkSetClampMacro(Mode, int, Halftone, StrokeMap);
  vtkGetMacro(Mode, int);
  void SetModeToHalftone() { this->SetMode(Halftone); }
  void SetModeToStrokeMap() { this->SetMode(StrokeMap); }
  ///@}

  ///@{
  /**
   * Built-in halftone screen for the Halftone mode. Default LineScreen.
   */
  vtkSetClampMacro(Screen, int, LineScreen, CrossHatchScreen);
  vtkGetMacro(Screen, int);
  void SetScreenToLine() { this->SetScreen(LineScreen); }
  void SetScreenToDot() { this->SetScreen(DotScreen); }
  void SetScreenToCrossHatch() { this->SetScreen(CrossHatchScreen); }
  ///@}

  ///@{
  /**
   * Threshold function. Default Antialiased.
   */
  vtkSetClampMacro(Threshold, int, Calibrated, Antialiased);
  vtkGetMacro(Threshold, int);
  void SetThresholdToCalibrated() { this->SetThreshold(Calibrated); }
  void SetThresholdToSeed() { this->SetThreshold(Seed); }
  void SetThresholdToAntialiased() { this->SetThreshold(Antialiased); }
  ///@}

  ///@{
  /**
   * Where the pattern is placed. Default TextureCoordinates.
   */
  vtkSetClampMacro(CoordinateMode, int, TextureCoordinates, CurvatureAligned);
  vtkGetMacro(CoordinateMode, int);
  void SetCoordinateModeToTextureCoordinates() { this->SetCoordinateMode(TextureCoordinates); }
  void SetCoordinateModeToScreenSpace() { this->SetCoordinateMode(ScreenSpace); }
  void SetCoordinateModeToObjectSpace() { this->SetCoordinateMode(ObjectSpace); }
  void SetCoordinateModeToCurvatureAligned() { this->SetCoordinateMode(CurvatureAligned); }
  ///@}

  ///@{
  /**
   * The 2-component point array of stroke coordinates for CurvatureAligned: (u, v) in
   * model units, u along the principal direction the strokes follow, v across it, as
   * vtkCurvatureStrokeCoordinates makes them. Default "CurvatureStrokeCoordinates".
   * The strokes of the pattern at Angle 0 follow u (lines of constant v).
   */
  void SetCurvatureCoordinatesArrayName(const char* name);
  const char* GetCurvatureCoordinatesArrayName() const
  {
    return this->CurvatureCoordinatesArrayName.c_str();
  }
  ///@}

  ///@{
  /**
   * The float point array of each point's distance from the seams of the curvature
   * coordinates, in model units, as vtkCurvatureStrokeCoordinates makes it. Default
   * "CurvatureStrokeSeamDistance". Where it is there, the built-in stroke map on those
   * coordinates straightens its strokes over two periods of the line screen (16
   * ObjectUnit at StrokeScale 1) towards the seams, so that its rows run across them;
   * without it the strokes keep their jitter up to the seams, which then show.
   */
  void SetCurvatureSeamDistanceArrayName(const char* name);
  const char* GetCurvatureSeamDistanceArrayName() const
  {
    return this->CurvatureSeamDistanceArrayName.c_str();
  }
  ///@}

  ///@{
  /**
   * Curvature-aligned strokes for meshes without texture coordinates (default on). In
   * TextureCoordinates mode, a mesh that has no (2- or 3-component) texture coordinates
   * is drawn with stroke coordinates that vtkHatchingPolyDataMapper computes once per
   * mesh (vtkPrincipalCurvatureDirections, a line field smoothed over 0.15 of the bounds'
   * diagonal, then vtkCurvatureStrokeCoordinates; as CurvatureAligned draws them), kept
   * until the mesh changes. The rule, checked at every render: the mesh is made of
   * triangles only (no vertex, line or strip cells, no polygon of more than three
   * points: the drawn mesh then keeps the input's cell ids, for picking and cell data),
   * has at most AutomaticCoordinatesMaximumPoints points, and is not animated: a mesh
   * that changed (a new modification time or another object) at two or more of the last
   * four renders, this one included, is drawn in object space without computing; so a
   * mesh that changes at every render, or at every other one (frames saved through
   * vtkWindowToImageFilter, which renders again), costs one computation, at its first
   * render, and none until it holds still (the render that leaves one change in the last
   * four computes). After computing, object space is kept too when a filter
   * fails or warns of an inaccurate solve, and when the absolute principal curvatures
   * differ by more than 2 / (bounds' diagonal) on less than a tenth of the points (a
   * sphere, a plane: no lines of curvature to follow). Each fallback gives one warning per mesh
   * object and reason. Object space for a mesh of polygons that holds still is itself
   * projected once per mesh (each polygon along the axis its normal faces most, the
   * points on the seams duplicated) and drawn as stroke coordinates, at the cost of mesh
   * coordinates; an animated mesh is placed per pixel. The ObjectSpace mode asked for
   * follows the same rule, whatever the mesh's texture coordinates: a mesh of polygons
   * (no vertex, line or strip cells) that is not animated is projected once per mesh, an
   * animated one, or one with vertex, line or strip cells, is placed per pixel, without
   * a warning. Off: no coordinates computed or projected; TextureCoordinates on a mesh
   * without them and ObjectSpace place the strokes in object space (triplanar) per
   * pixel, the former with a warning: the switch for exactly the per-pixel placement.
   * vtkHatchingCompositePolyDataMapper applies the rule to each block.
   */
  vtkSetMacro(AutomaticCoordinates, bool);
  vtkGetMacro(AutomaticCoordinates, bool);
  vtkBooleanMacro(AutomaticCoordinates, bool);
  ///@}

  ///@{
  /**
   * The most points a mesh may have to get automatic coordinates (see
   * AutomaticCoordinates). Default 50,000: the two filters then take about a second of
   * processor time on one core of a 2020s desktop (35,000 points of the Stanford bunny,
   * 0.8 s); larger meshes are drawn in object space unless their coordinates are made
   * beforehand (vtkCurvatureStrokeCoordinates and the CurvatureAligned mode).
   */
  vtkSetClampMacro(AutomaticCoordinatesMaximumPoints, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(AutomaticCoordinatesMaximumPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Length of one coordinate unit in model coordinates for ObjectSpace. 0 (default)
   * makes it relative to the data: 1/512 of the diagonal of the input's bounds, so a
   * 256-texel stroke map tile spans half the diagonal and a halftone has 64 periods
   * along it.
   * Negative, NaN and infinite values are refused with an error.
   */
  void SetObjectUnit(double length);
  vtkGetMacro(ObjectUnit, double);
  ///@}

  enum ToneSourceType
  {
    /// the luminance of VTK's lit colour (default)
    ToneFromLight = 0,
    /// a point data array through ToneFunction: a flat tone per point, no shading
    ToneFromData = 1,
    /// the data tone times the light: the data sets how dark, the light modulates it
    ToneFromDataAndLight = 2
  };

  ///@{
  /**
   * What sets the target intensity I. With a data source, the point array ToneArrayName
   * (first component) is mapped through ToneFunction to I in [0,1]. A missing or
   * non-numeric array gives a warning and the light's tone; points whose value is NaN
   * are drawn as paper (with a warning). Changing these rebuilds the tone attribute
   * once, not per frame.
   */
  void SetToneSource(int source);
  vtkGetMacro(ToneSource, int);
  void SetToneSourceToLight() { this->SetToneSource(ToneFromLight); }
  void SetToneSourceToData() { this->SetToneSource(ToneFromData); }
  void SetToneSourceToDataAndLight() { this->SetToneSource(ToneFromDataAndLight); }
  void SetToneArrayName(const char* name);
  const char* GetToneArrayName() const { return this->ToneArrayName.c_str(); }
  ///@}

  enum LightToneType
  {
    /// LightOnlyTone for a surface coloured by scalars, by a texture or by a colour with a
    /// hue, and with colour ink; LitColorTone for white and grey surfaces (default)
    AutomaticLightTone = 0,
    /// the luminance of VTK's lit colour: a dark or saturated colour draws dark
    LitColorTone = 1,
    /// VTK's lights on a white material: the shape alone sets the tone
    LightOnlyTone = 2
  };

  ///@{
  /**
   * What the light's tone (ToneFromLight, and the light of ToneFromDataAndLight) is taken
   * from. A black ink can not show a hue, so the luminance of VTK's lit colour mixes two
   * things: the shape (how the light falls) and the colour (a red of luminance 0.2 draws
   * 80% ink where fully lit, a colormap sets the tone across the surface). With
   * LightOnlyTone, VTK's own lighting code (ambient, diffuse and specular of every light,
   * in every light complexity, PBR included) runs on a white material of the surface's
   * ambient and diffuse intensities, as an illustrator shades: the tone follows the
   * shape, and the surface colour goes into the ink with InkFromColor or is left out.
   * A white surface draws the same in both. A grey surface is taken as a request for a
   * darker tone: AutomaticLightTone keeps its lit colour, and uses the light alone where
   * the colour is a colormap, a texture or a hue (or is the ink). An unlit surface has no
   * light to take a tone from and keeps its colour's tone in every setting.
   */
  vtkSetClampMacro(LightTone, int, AutomaticLightTone, LightOnlyTone);
  vtkGetMacro(LightTone, int);
  void SetLightToneToAutomatic() { this->SetLightTone(AutomaticLightTone); }
  void SetLightToneToLitColor() { this->SetLightTone(LitColorTone); }
  void SetLightToneToLightOnly() { this->SetLightTone(LightOnlyTone); }
  ///@}

  /**
   * Whether the tone comes from the light alone for a surface coloured so (the
   * LightTone setting resolved): `scalarColors` when it is coloured by scalars or a
   * texture, `rgb` its colour otherwise. Used by the mapper.
   */
  bool UsesLightOnlyTone(bool scalarColors, const double rgb[3]) const;

  ///@{
  /**
   * Maps the tone array's values to intensity (clamped to [0,1]). Null (default): the
   * array's range, low values to paper white (1) and high values to black (0), so more
   * ink means more of the quantity.
   */
  void SetToneFunction(vtkPiecewiseFunction* function);
  vtkPiecewiseFunction* GetToneFunction();
  ///@}

  /**
   * Intensity per point of `array` (first component) through the tone function, NaN
   * values to paper (1). Returns the number of NaN values. Used by the mapper.
   */
  vtkIdType MapTone(vtkDataArray* array, std::vector<float>& intensities);

  /**
   * When the tone settings or the tone function last changed.
   */
  vtkMTimeType GetToneMTime();

  ///@{
  /**
   * Sharpness c of the Calibrated and Seed thresholds (c > 1): the grey ramp between
   * ink and paper spans 1/c of the intensity range. Default 4, as in the seed paper.
   * Values below 1 are clamped to 1 with a warning; NaN and infinity are refused.
   */
  void SetSharpness(double c);
  vtkGetMacro(Sharpness, double);
  ///@}

  ///@{
  /**
   * Size multiplier of strokes and their spacing (> 0). Default 1.
   * Values outside [1e-3, 1e3] are clamped with a warning; NaN and infinity, zero
   * and negative values are refused with an error (the old value stays).
   */
  void SetStrokeScale(double scale);
  vtkGetMacro(StrokeScale, double);
  ///@}

  ///@{
  /**
   * Rotation of the pattern in degrees, counter-clockwise. Default 0. On a mesh's own
   * texture coordinates, angles other than multiples of 90 open a seam where the
   * coordinates wrap around.
   */
  void SetAngle(double degrees);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /**
   * Ink and paper colours (RGB in [0,1]). Default black ink on white paper.
   */
  void SetInkColor(double r, double g, double b);
  void SetInkColor(const double rgb[3]) { this->SetInkColor(rgb[0], rgb[1], rgb[2]); }
  vtkGetVector3Macro(InkColor, double);
  void SetPaperColor(double r, double g, double b);
  void SetPaperColor(const double rgb[3]) { this->SetPaperColor(rgb[0], rgb[1], rgb[2]); }
  vtkGetVector3Macro(PaperColor, double);
  ///@}

  ///@{
  /**
   * Draw the ink in the surface's own colour (the actor's colour or its scalar colours)
   * instead of InkColor. The tone then comes from the light alone, so a red and a blue
   * region under the same light get the same amount of ink, in red and in blue: VTK's
   * lights on a white material (LightTone automatic or light only), or with LitColorTone
   * the lit colour's luminance divided by the surface colour's. Unlit surfaces keep the
   * tone of their colour. Default off.
   */
  void SetInkFromColor(bool on);
  vtkGetMacro(InkFromColor, bool);
  vtkBooleanMacro(InkFromColor, bool);
  ///@}

  ///@{
  /**
   * The stroke map for the StrokeMap mode: a one-component image (any scalar type;
   * unsigned char maps 0..255 to 0..1, float and double are taken as 0..1), as made
   * by vtkStrokeMapSource. Either the data itself or a pipeline connection, which is
   * updated when the mapper renders. Setting one clears the other. With neither, the
   * built-in cross-hatching is drawn: computed per pixel where scale coherence is on
   * (strokes in two directions, nested across octaves, no texture: on a software
   * rasterizer a texture fetch costs more than the rest of the pattern), and sampled
   * from a default vtkStrokeMapSource otherwise (and for regions). Its directions lie
   * at +-45 degrees to the pattern's axes, but on curvature coordinates (given or
   * automatic, not projected object space), where the first runs along the field (u)
   * and the second across it, each at the octave of the coordinate its rows cross.
   */
  void SetStrokeMapData(vtkImageData* image);
  void SetStrokeMapConnection(vtkAlgorithmOutput* output);
  ///@}

  /**
   * Whether the StrokeMap mode draws the built-in cross-hatching: no stroke map data or
   * connection is set, or the one set is unusable (reported as an error). Updates a
   * connection's pipeline.
   */
  bool UsesBuiltInStrokeMap();

  ///@{
  /**
   * A nested tonal art map for the StrokeMap mode, used as Praun et
   * al. use theirs: its levels become the mip levels of the pattern texture (the finest
   * level is mip level 0, each coarser level the next one), and the shader picks the
   * level per pixel from the screen-space derivative of the pattern coordinates, one
   * texel of the level per pixel, blending the two nearest levels (no popping). Each
   * level's strokes have the same width in texels, so strokes keep their width in
   * pixels while, as the surface grows on screen, finer levels add strokes between
   * them. One tile spans StrokeScale * Size units (the finest level's size); zooming
   * beyond the map's levels draws the finest level magnified or the coarsest minified.
   * With a map, its levels replace the octaves of ScaleCoherence. Setting it replaces
   * the stroke map (its finest level is the stroke map, through a connection updated
   * when the mapper renders); setting a stroke map clears it. Null (default): none.
   * Changing it rebuilds the shader and uploads the levels once.
   */
  void SetTonalArtMap(vtkTonalArtMapSource* source);
  vtkTonalArtMapSource* GetTonalArtMap();
  ///@}

  /**
   * Number of tonal art map levels the pattern texture holds as mip levels: the map's
   * levels that each halve the size of the finer one, counted from the finest (the
   * stroke map); 0 without a map (ordinary mipmaps) or in Halftone mode.
   */
  int GetPatternLevels();

  /**
   * The tonal art map's levels below the finest, finest first, that the pattern
   * texture holds as its mip levels 1, 2, ...: they stop (with a warning when `report`)
   * at the first level that is not half the size of the one before. Returns
   * GetPatternLevels(). Used by the rendering side when it uploads the pattern.
   */
  VTK_WRAPEXCLUDE int GetPatternMipLevels(std::vector<vtkImageData*>& levels, bool report);

  /**
   * The pattern the mapper uploads as texels in [0,1] (row-major, y up): the built-in
   * screen in Halftone mode, the stroke map otherwise. Returns false when there is none;
   * a malformed stroke map (empty, several components) gives an error and the default
   * map instead. Used by vtkHatchingPolyDataMapper; cheap when nothing changed.
   */
  bool GetPatternTexels(std::vector<float>& texels, int& width, int& height);

  /**
   * Modification time of what GetPatternTexels() returns (updates the stroke-map
   * pipeline). The mapper re-uploads its texture only when this changes.
   */
  vtkMTimeType GetPatternMTime();

  /**
   * Number of coordinate units one tile of the current pattern spans at StrokeScale 1
   * in each direction: 8 for a halftone screen (one period), the image size for a map.
   */
  void GetPatternTileUnits(double units[2]);

  /**
   * The threshold that the shader uses.
   */
  int GetEffectiveThreshold() const;

  ///@{
  /**
   * Tone curve: the target intensity I is remapped to
   * `ToneCurve(I ^ ToneGamma)` before the pattern is thresholded, so a flat patch of
   * intensity I draws `1 - ToneCurve(I ^ ToneGamma)` ink. ToneGamma above 1 darkens the
   * mid tones, below 1 lightens them; default 1 (the calibrated `1 - I`). Clamped to
   * [0.05, 20] with a warning; NaN and infinity are refused with an error. ToneCurve,
   * a vtkPiecewiseFunction from [0,1] to [0,1] (values clamped), is sampled at 65
   * points whenever it changes; null (default) is the identity. Both are uniforms:
   * changing them rebuilds no shader and uploads no texture, except that a mapper
   * builds its shader once when it first draws with a gamma other than 1 or a curve
   * (until then the shader has no tone-curve code, which costs on llvmpipe even unused).
   */
  void SetToneGamma(double gamma);
  vtkGetMacro(ToneGamma, double);
  void SetToneCurve(vtkPiecewiseFunction* curve);
  vtkPiecewiseFunction* GetToneCurve();
  ///@}

  ///@{
  /**
   * Scale coherence: on surface-attached coordinates (texture
   * coordinates, object space) the pattern is drawn at the power-of-two multiple of its
   * frequency that keeps one tile about StrokeScale * tile units pixels wide on screen,
   * blended with the next octave (Freudenberg's octave blending, Praun's nesting), so
   * strokes keep their width and spacing in pixels at any zoom while staying on the
   * surface, and the strokes of the next octave fade in between the old ones. The
   * blend keeps the tone, and the octave layers (GetOctaveLayers) also correct the tone
   * of filtered stroke maps (within 0.05 of 1 - I, measured), in every coordinate mode (screen
   * space keeps octave 0, its size already). 2D patterns choose the octave of each
   * axis from the change of that coordinate, so on anisotropic coordinates (a sphere's
   * near its poles) dots stay round and strokes keep their length. In a magnified
   * picture drawn in tiles the sizes are the window's times the tile scale. On by
   * default. Off: the pattern scales with the surface (one unit is a fixed share of the
   * coordinates). Changing it rebuilds the shader.
   */
  vtkSetMacro(ScaleCoherence, bool);
  vtkGetMacro(ScaleCoherence, bool);
  vtkBooleanMacro(ScaleCoherence, bool);
  ///@}

  /**
   * The octave table of the current pattern for scale coherence
   * (vtkHatching::OctaveCoverageTable) and the share of octave k + 1's strokes that
   * octave k holds. Null (share 1/2) for the line screen, whose blend is exact without
   * a table. Measured again only when the pattern changed. A tonal art map reads its
   * row f = 0 (the filtered pattern's tone correction); the octave-blended patterns
   * sample GetOctaveLayers instead.
   */
  const std::vector<float>* GetOctaveTable(float& share);

  /**
   * The octave layers of the current pattern for scale coherence
   * (vtkHatching::OctaveLayers): `dims` layers of dims[0] x dims[1] values, layer j at
   * blend j / (dims[2] - 1). What the octave-blended stroke maps and texture screens
   * sample instead of two octaves and the octave table. Null for the line screen.
   * Computed again only when the pattern changed. Used by the rendering side.
   */
  const std::vector<float>* GetOctaveLayers(int dims[3]);

  /**
   * The tone curve as the shader gets it: 65 values at I = i / 64, or null without a
   * curve. Resampled only when the curve changed.
   */
  const std::vector<float>* GetToneCurveSamples();

  ///@{
  /**
   * Lightmap (the seed's "lightmaps to vary the amount of detail"):
   * a detail value d in [0,1] per fragment, independent of the tone, from a
   * one-component point array (LightmapArrayName; values clamped to [0,1]) or from an
   * image placed by the mesh's texture coordinates (SetLightmapImage / Texture:
   * unsigned char and unsigned short scaled to [0,1], other types taken as [0,1]; the
   * luminance of RGB images; of a vtkTexture only its image is used). The image wins
   * when both are set. d = 1 draws the full
   * pattern at its spacing; d = 0 draws it LightmapOctaves octaves coarser (at
   * 2^-LightmapOctaves of its frequency): fewer strokes, as much wider, on a stroke map
   * its layers at twice the size, so the same ink is laid in fewer, bolder strokes.
   * In between the two octaves are blended as scale coherence blends them (the next
   * octave's strokes fade in between the coarse ones, each thresholded on its own and
   * united at shares that keep the tone), so a flat patch of intensity I draws 1 - I
   * ink at every d (within 0.05, measured). Why octaves: they are the only change of
   * detail that keeps both the tone and the pen-and-ink look (no grey strokes, no
   * bent strokes where d varies), the octave code and its tone table exist already and
   * cost two pattern lookups, and the strokes of the coarse level are a subset of
   * those of the fine one (nesting), so detail grows without strokes jumping. The
   * lightmap code is compiled in only when a lightmap is set; a missing array, one of
   * several components, or an image on a mesh without texture coordinates gives an
   * error and no lightmap. With ScaleCoherence on, d shifts the octave chosen for the
   * zoom. Region patterns (vtkHatchingRegionTable) ignore the lightmap.
   */
  void SetLightmapArrayName(const char* name);
  const char* GetLightmapArrayName() const { return this->LightmapArrayName.c_str(); }
  void SetLightmapImage(vtkImageData* image);
  vtkImageData* GetLightmapImage();
  void SetLightmapTexture(vtkTexture* texture);
  vtkTexture* GetLightmapTexture();
  ///@}

  ///@{
  /**
   * Octaves between full detail (d = 1) and the least (d = 0), in [0, 4]; default 1
   * (d = 0: half the frequency, twice the spacing). A uniform: no shader rebuild.
   */
  vtkSetClampMacro(LightmapOctaves, double, 0.0, 4.0);
  vtkGetMacro(LightmapOctaves, double);
  ///@}

  /**
   * The lightmap image in use (the image, else the texture's input, updated), or null.
   */
  vtkImageData* GetEffectiveLightmapImage();

  enum PaperPlacementType
  {
    /// fixed to the paper: the image tiles the window in pixels
    PaperOnScreen = 0,
    /// on the surface, placed by the mesh's texture coordinates (on screen without them)
    PaperOnSurface = 1
  };

  ///@{
  /**
   * Paper texture: an image (grey or RGB, any scalar type as for
   * the lightmap) that replaces the flat paper colour; it is multiplied by PaperColor
   * (white by default: the image itself). Null (default): flat PaperColor, and no
   * paper code in the shader. vtkHatchingPaperSource makes tileable grain. Of a
   * vtkTexture only the image is used (it is tiled and filtered linearly; the
   * texture's own settings do not apply); the image wins when both are set.
   */
  void SetPaperImage(vtkImageData* image);
  vtkImageData* GetPaperImage();
  void SetPaperTexture(vtkTexture* texture);
  vtkTexture* GetPaperTexture();
  /// The paper image in use (the image, else the texture's input, updated), or null.
  vtkImageData* GetEffectivePaperImage();
  ///@}

  ///@{
  /**
   * Where the paper image is placed. Default PaperOnScreen.
   */
  vtkSetClampMacro(PaperPlacement, int, PaperOnScreen, PaperOnSurface);
  vtkGetMacro(PaperPlacement, int);
  void SetPaperPlacementToScreen() { this->SetPaperPlacement(PaperOnScreen); }
  void SetPaperPlacementToSurface() { this->SetPaperPlacement(PaperOnSurface); }
  ///@}

  ///@{
  /**
   * Size of the paper image: on screen, the pixels one texel spans (default 1: the
   * image tiles the window texel for pixel); on the surface, the texture-coordinate
   * length one image spans. Clamped to [1e-3, 1e3]. A uniform.
   */
  vtkSetClampMacro(PaperScale, double, 1e-3, 1e3);
  vtkGetMacro(PaperScale, double);
  ///@}

  ///@{
  /**
   * How much the paper's grain breaks the ink, like a pen on rough paper: ink turns to
   * paper where the image's luminance (normalized to its own range) lies in the
   * brightest `PaperGrain` share of that range, with a soft edge. 0 (default): the ink
   * stays unbroken; clamped to [0,1]. A uniform.
   */
  vtkSetClampMacro(PaperGrain, double, 0.0, 1.0);
  vtkGetMacro(PaperGrain, double);
  ///@}

protected:
  vtkHatchingStyle();
  ~vtkHatchingStyle() override;

  vtkImageData* GetStrokeMapImage();

  /// `image` if it is a usable stroke map, else the default (with an error, once per
  /// problem and state of the image).
  vtkImageData* GetUsableStrokeMap(vtkImageData* image);
  const char* ReportedStrokeMapProblem = nullptr;
  vtkImageData* ReportedStrokeMap = nullptr; // compared only, never dereferenced
  vtkMTimeType ReportedStrokeMapTime = 0;

  int Mode = StrokeMap;
  int Screen = LineScreen;
  int Threshold = Antialiased;
  int CoordinateMode = TextureCoordinates;
  double Sharpness = 4.0;
  double StrokeScale = 1.0;
  double ObjectUnit = 0.0;
  std::string CurvatureCoordinatesArrayName = "CurvatureStrokeCoordinates";
  std::string CurvatureSeamDistanceArrayName = "CurvatureStrokeSeamDistance";
  bool AutomaticCoordinates = true;
  vtkIdType AutomaticCoordinatesMaximumPoints = 50000;
  double Angle = 0.0;
  int ToneSource = ToneFromLight;
  int LightTone = AutomaticLightTone;
  std::string ToneArrayName;
  vtkSmartPointer<vtkPiecewiseFunction> ToneFunction;
  vtkTimeStamp ToneTime;
  double InkColor[3] = { 0.0, 0.0, 0.0 };
  double PaperColor[3] = { 1.0, 1.0, 1.0 };
  bool InkFromColor = false;

  vtkSmartPointer<vtkImageData> StrokeMapData;
  vtkSmartPointer<vtkAlgorithmOutput> StrokeMapConnection;
  // the connection's source: an output port does not keep its algorithm alive, a
  // pipeline input does (vtkExecutive holds the producer), so the style holds it too
  vtkSmartPointer<vtkAlgorithm> StrokeMapProducer;
  vtkSmartPointer<vtkStrokeMapSource> DefaultStrokeMap;
  vtkSmartPointer<vtkTonalArtMapSource> TonalArtMap;

  // cache of the built-in screen texels
  int CachedScreen = -1;
  std::vector<float> ScreenTexels;
  vtkTimeStamp ScreenTime;

  // scale coherence and tone curve
  bool ScaleCoherence = true;
  std::vector<float> OctaveTable;
  float OctaveTableShare = 0.0f;
  vtkMTimeType OctaveTableTime = 0;
  int OctaveTableMode = -1;
  std::vector<float> OctaveLayers;
  int OctaveLayerDims[3] = { 0, 0, 0 };
  vtkMTimeType OctaveLayersTime = 0;
  int OctaveLayersMode = -1;
  double ToneGamma = 1.0;
  vtkSmartPointer<vtkPiecewiseFunction> ToneCurve;
  std::vector<float> ToneCurveSamples;
  vtkMTimeType ToneCurveSampledTime = 0;

  // lightmap and paper texture
  std::string LightmapArrayName;
  vtkSmartPointer<vtkImageData> LightmapImage;
  vtkSmartPointer<vtkTexture> LightmapTexture;
  double LightmapOctaves = 1.0;
  vtkSmartPointer<vtkImageData> PaperImage;
  vtkSmartPointer<vtkTexture> PaperTexture;
  int PaperPlacement = PaperOnScreen;
  double PaperScale = 1.0;
  double PaperGrain = 0.0;

private:
  vtkHatchingStyle(const vtkHatchingStyle&) = delete;
  void operator=(const vtkHatchingStyle&) = delete;
};

#endif
