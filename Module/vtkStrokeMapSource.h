// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkStrokeMapSource
 * @brief   Makes a tileable prioritized stroke map for vtkHatchingPolyDataMapper.
 *
 * A stroke map (Freudenberg, after Winkenbach and Salesin's prioritized stroke
 * textures) composites several stroke layers into one grey-level texture: layer 0 has
 * the highest priority and the darkest level, each further layer a lighter one. The
 * mapper's threshold then shows layer 0 alone in light regions and more layers as the
 * surface darkens, in a single pass.
 *
 * The layers come from one of two places:
 * - procedural hatching (AddLayer): parallel strokes at an angle, spacing and width
 *   in texels, with a jitter that varies their position, length, angle and width, and
 *   a phase that shifts a layer between the lines of another. Different angles give
 *   cross-hatching. Randomness comes from Seed only, so the same settings give the
 *   same map on every platform.
 * - images (input connections on port 0, one per layer, in priority order): dark is
 *   ink. Any scalar type (integers are scaled by their type range, floating point is
 *   taken as 0..1); RGB and RGBA are converted to luminance with a warning. All
 *   layers must have the same size.
 *
 * The map tiles: strokes run on closed lines of the torus (their direction is the
 * nearest one with a rational slope that tiles, so angle and spacing may differ from
 * the request by a little; GetLayerActualAngle/Spacing tell), and strokes that cross
 * an edge continue on the opposite one.
 *
 * Composition:
 * - Growing (default, procedural layers): every stroke of layer k holds values from
 *   the coverage before the layer (on its centre line) to the coverage once it is
 *   drawn (at its edge). As the surface darkens a layer appears as hairlines that
 *   widen to full strokes, then the next layer starts; past the last layer the strokes
 *   merge into solid black. Strokes stay black, the tone follows 1 - I from white to
 *   black without steps, and the threshold's antialiasing works on strokes as it does
 *   on a halftone screen (vtkHatching::CompositeGrowingLayers).
 * - Flat (the seed's Fig. 2, and always for image layers): one grey level per layer,
 *   midway between the coverage before and after it is drawn
 *   (vtkHatching::LayerLevels), so the drawn tone follows 1 - I in steps.
 *
 * The output is a one-component unsigned char image (255 = paper) that vtkPNGWriter
 * writes as it is. Without layers or inputs, four layers of cross-hatching are made.
 *
 * @sa vtkHatchingStyle vtkHatchingPolyDataMapper
 */

#ifndef vtkStrokeMapSource_h
#define vtkStrokeMapSource_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <vector> // for layers

class VTKHATCHING_EXPORT vtkStrokeMapSource : public vtkImageAlgorithm
{
public:
  static vtkStrokeMapSource* New();
  vtkTypeMacro(vtkStrokeMapSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Edge length of the square map in texels for procedural layers. Default 256.
   */
  vtkSetClampMacro(Size, int, 16, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Seed of the random variation. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /**
   * Mean stroke length in texels; 0 draws unbroken lines. Default 40.
   */
  vtkSetClampMacro(StrokeLength, double, 0.0, 2048.0);
  vtkGetMacro(StrokeLength, double);
  ///@}

  enum CompositionType
  {
    Growing = 0,
    Flat = 1
  };

  ///@{
  /**
   * How procedural layers are composited (see above). Default Growing.
   */
  vtkSetClampMacro(Composition, int, Growing, Flat);
  vtkGetMacro(Composition, int);
  void SetCompositionToGrowing() { this->SetComposition(Growing); }
  void SetCompositionToFlat() { this->SetComposition(Flat); }
  ///@}

  /**
   * Append a procedural layer: strokes at `angle` degrees, `spacing` texels apart,
   * `width` texels wide, with `jitter` in [0,1] of random variation and `phase` in
   * [0,1) of a spacing as offset. Returns the layer's index (its priority), or -1 when a
   * value is out of range (spacing and width must be positive and finite, width below
   * spacing); then an error is reported and nothing is added.
   */
  int AddLayer(double angle, double spacing, double width, double jitter = 0.3, double phase = 0.0);

  /**
   * Remove every procedural layer (the default cross-hatching is used when no layer
   * and no input is given).
   */
  void RemoveAllLayers();

  /**
   * Number of procedural layers added.
   */
  int GetNumberOfLayers() const { return static_cast<int>(this->Layers.size()); }

  ///@{
  /**
   * Results of the last update, per layer in priority order: the grey level in [0,1]
   * at which the layer was composited (for Growing, the level of its centre lines), the ink
   * coverage of the map once it is drawn, and for procedural layers the angle and spacing actually
   * used.
   */
  int GetNumberOfOutputLayers() const { return static_cast<int>(this->Levels.size()); }
  double GetLayerLevel(int layer) const;
  double GetLayerCoverage(int layer) const;
  double GetLayerActualAngle(int layer) const;
  double GetLayerActualSpacing(int layer) const;
  ///@}

protected:
  vtkStrokeMapSource();
  ~vtkStrokeMapSource() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  struct Layer
  {
    double Angle;
    double Spacing;
    double Width;
    double Jitter;
    double Phase;
  };

  /// Rasterize one procedural layer into coverage (size x size).
  void DrawLayer(int index, const Layer& layer, int size, std::vector<float>& coverage,
    std::vector<float>& profile);

  /// Read the input images as layer coverage; false (with an error) on bad input.
  bool ReadInputLayers(vtkInformationVector* inputs, std::vector<std::vector<float>>& coverage,
    int& width, int& height);

  int Size = 256;
  unsigned int Seed = 1;
  double StrokeLength = 40.0;
  int Composition = Growing;
  std::vector<Layer> Layers;

  std::vector<double> Levels;
  std::vector<double> Coverage;
  std::vector<double> ActualAngles;
  std::vector<double> ActualSpacings;

private:
  vtkStrokeMapSource(const vtkStrokeMapSource&) = delete;
  void operator=(const vtkStrokeMapSource&) = delete;
};

#endif
