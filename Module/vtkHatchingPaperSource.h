// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingPaperSource
 * @brief   Makes a tileable paper texture: grain and fibres, deterministic for a seed.
 *
 * A pen-and-ink drawing sits on paper, and paper has a grain that shows between the
 * strokes and, on rough paper, breaks them where the pen skips the high points.
 * vtkHatchingPaperSource makes such an image for vtkHatchingStyle::SetPaperImage so
 * that a program (or a test) needs no data file: periodic value noise summed over
 * octaves (the grain; every octave's lattice wraps around the tile, so the image tiles
 * without seams) plus a few short, faint, wrapped fibres. Randomness comes from Seed
 * alone, so the same settings give the same image everywhere.
 *
 * The output is unsigned char RGB: luminance 1 - Contrast * grain, tinted towards
 * Color (white by default: grey paper; cream for a warm sheet). Grain 0 is the high
 * point of the paper (brightest), so the style's PaperGrain breaks the ink there.
 *
 * @sa vtkHatchingStyle
 */

#ifndef vtkHatchingPaperSource_h
#define vtkHatchingPaperSource_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class VTKHATCHING_EXPORT vtkHatchingPaperSource : public vtkImageAlgorithm
{
public:
  static vtkHatchingPaperSource* New();
  vtkTypeMacro(vtkHatchingPaperSource, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Edge length of the square tile in texels. Default 128.
   */
  vtkSetClampMacro(Size, int, 8, 4096);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Size of the coarsest grain in texels (rounded so that it divides the tile).
   * Default 4.
   */
  vtkSetClampMacro(GrainSize, int, 1, 4096);
  vtkGetMacro(GrainSize, int);
  ///@}

  ///@{
  /**
   * Darkness of the grain's valleys: the luminance spans [1 - Contrast, 1]. Default 0.12.
   */
  vtkSetClampMacro(Contrast, double, 0.0, 1.0);
  vtkGetMacro(Contrast, double);
  ///@}

  ///@{
  /**
   * Number of fibres per tile. Default 16.
   */
  vtkSetClampMacro(NumberOfFibres, int, 0, 10000);
  vtkGetMacro(NumberOfFibres, int);
  ///@}

  ///@{
  /**
   * Colour of the paper's high points (RGB in [0,1]). Default white.
   */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  ///@}

  ///@{
  /**
   * Seed of the random numbers. Default 1.
   */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkHatchingPaperSource();
  ~vtkHatchingPaperSource() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Size = 128;
  int GrainSize = 4;
  double Contrast = 0.12;
  int NumberOfFibres = 16;
  double Color[3] = { 1.0, 1.0, 1.0 };
  unsigned int Seed = 1;

private:
  vtkHatchingPaperSource(const vtkHatchingPaperSource&) = delete;
  void operator=(const vtkHatchingPaperSource&) = delete;
};

#endif
