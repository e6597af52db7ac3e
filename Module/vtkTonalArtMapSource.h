// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTonalArtMapSource
 * @brief   Makes a nested, multi-level tonal art map (Praun et al. 2001) as threshold maps.
 *
 * A tonal art map is a set of stroke images over tones (light to dark) and levels
 * (coarse to fine resolution) with Praun's nesting property: every stroke of a tone
 * is present in every darker tone of its level, and in the same tone of every finer
 * level, where it has the same width in texels (so the same width on screen when the
 * level is seen at one texel per pixel); finer levels add strokes to reach the tone.
 * That is what keeps strokes from swimming when the camera moves in and out.
 *
 * Strokes are placed greedily: for each tone (light to dark) and each level (coarse to
 * fine), candidate strokes at random places are scored by how much paper they would
 * ink, and the best of a few is drawn, into its level and every finer one, until the
 * level's ink reaches the tone's target coverage. Strokes vary in length and bend
 * slightly (a hand-drawn look); hatching strokes run in one direction in light tones
 * and cross from the middle tone on (Praun's cross-hatching). The Stipple kind places
 * dots instead. Everything wraps around the tile, so the maps tile, and randomness
 * comes from Seed only, so the same settings give the same maps everywhere.
 *
 * Every level is output as a threshold map (Webb et al. 2002, the format
 * vtkHatchingStyle takes as a stroke map): each texel holds the coverage at which it
 * turns to ink, the texels a tone adds ranked from the stroke centres outwards, and the
 * paper left after the last stroke tone ranked by its distance to ink (it fills in the
 * darkest tone), so a threshold at 1 - I inks 1 - I of the map at every level. Output
 * port 0 is the finest level (usable as a stroke map as it is); GetLevelImage() gives
 * every level.
 *
 * @sa vtkStrokeMapSource vtkHatchingStyle
 */

#ifndef vtkTonalArtMapSource_h
#define vtkTonalArtMapSource_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // for levels

#include <vector> // for levels

class vtkImageData;

class VTKHATCHING_EXPORT vtkTonalArtMapSource : public vtkImageAlgorithm
{
public:
  static vtkTonalArtMapSource* New();
  vtkTypeMacro(vtkTonalArtMapSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Edge length of the finest level in texels (rounded down to a multiple of
   * 2^(levels - 1)). Default 256.
   */
  vtkSetClampMacro(Size, int, 32, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Number of levels; level l has Size / 2^(levels - 1 - l) texels, level 0 is the
   * coarsest. Default 3. Levels smaller than 16 texels are not made.
   */
  vtkSetClampMacro(NumberOfLevels, int, 1, 8);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /**
   * Number of tones (at least 6, as in Praun's maps). Tone j of n targets the coverage
   * j / n; the last tone is solid black, filled from the strokes outwards. Default 8.
   */
  vtkSetClampMacro(NumberOfTones, int, 6, 32);
  vtkGetMacro(NumberOfTones, int);
  ///@}

  enum StrokeKindType
  {
    Hatching = 0,
    Stipple = 1
  };

  ///@{
  /**
   * Strokes (default) or stipple dots.
   */
  vtkSetClampMacro(StrokeKind, int, Hatching, Stipple);
  vtkGetMacro(StrokeKind, int);
  void SetStrokeKindToHatching() { this->SetStrokeKind(Hatching); }
  void SetStrokeKindToStipple() { this->SetStrokeKind(Stipple); }
  ///@}

  ///@{
  /**
   * Stroke (or dot) width in texels, the same at every level. Default 1.5.
   */
  vtkSetClampMacro(StrokeWidth, double, 0.5, 16.0);
  vtkGetMacro(StrokeWidth, double);
  ///@}

  ///@{
  /**
   * Mean stroke length as a share of the coarsest level's size; lengths vary by +-30%
   * and strokes bend by up to Curvature times their length. Defaults 0.25 and 0.04.
   */
  vtkSetClampMacro(StrokeLength, double, 0.02, 0.45);
  vtkGetMacro(StrokeLength, double);
  vtkSetClampMacro(Curvature, double, 0.0, 0.2);
  vtkGetMacro(Curvature, double);
  ///@}

  ///@{
  /**
   * Direction of the first hatching strokes, degrees. Default 45.
   */
  vtkSetMacro(Angle, double);
  vtkGetMacro(Angle, double);
  ///@}

  ///@{
  /**
   * Seed of the random placement. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  /**
   * Number of levels of the last update.
   */
  int GetNumberOfOutputLevels() const { return static_cast<int>(this->Levels.size()); }

  /**
   * Level `level` (0 coarsest) of the last update, a one-component unsigned char
   * threshold map (255 = paper); null when out of range.
   */
  vtkImageData* GetLevelImage(int level);

  /**
   * Ink coverage that the strokes of tones 0..`tone` reached at `level` (the targets are
   * (tone + 1) / NumberOfTones; the last tone is filled, so it is 1).
   */
  double GetToneCoverage(int level, int tone) const;

  /**
   * Number of strokes drawn at `level` (those of the coarser levels included).
   */
  int GetNumberOfStrokes(int level) const;

protected:
  vtkTonalArtMapSource();
  ~vtkTonalArtMapSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Size = 256;
  int NumberOfLevels = 3;
  int NumberOfTones = 8;
  int StrokeKind = Hatching;
  double StrokeWidth = 1.5;
  double StrokeLength = 0.25;
  double Curvature = 0.04;
  double Angle = 45.0;
  unsigned int Seed = 1;

  std::vector<vtkSmartPointer<vtkImageData>> Levels;
  std::vector<std::vector<double>> ToneCoverage;
  std::vector<int> StrokeCounts;

private:
  vtkTonalArtMapSource(const vtkTonalArtMapSource&) = delete;
  void operator=(const vtkTonalArtMapSource&) = delete;
};

#endif
