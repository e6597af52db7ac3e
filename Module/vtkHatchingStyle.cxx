// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingStyle.h"

#include "vtkHatchingMath.h"
#include "vtkStrokeMapSource.h"
#include "vtkTonalArtMapSource.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkTexture.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkHatchingStyle);

namespace
{
constexpr int ScreenTileSize = 64;
constexpr double ScreenPeriodUnits = 8.0;

double Clamp01(double v)
{
  return std::isfinite(v) ? std::min(1.0, std::max(0.0, v)) : 0.0;
}
}

//------------------------------------------------------------------------------
vtkHatchingStyle::vtkHatchingStyle() = default;
// The textures release themselves with their context (VTK's resource callback), so
// the destructor only drops them: a window may already be gone.
vtkHatchingStyle::~vtkHatchingStyle() = default;

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetSharpness(double c)
{
  if (!std::isfinite(c))
  {
    vtkErrorMacro("Sharpness must be a finite number above 1, not " << c << "; keeping "
                                                                    << this->Sharpness << ".");
    return;
  }
  if (c < 1.0)
  {
    vtkWarningMacro("Sharpness " << c << " is below 1 (the ramp would be wider than the tone "
                                 << "range); using 1.");
    c = 1.0;
  }
  if (c > 1000.0)
  {
    vtkWarningMacro("Sharpness " << c << " is above 1000; using 1000.");
    c = 1000.0;
  }
  if (c != this->Sharpness)
  {
    this->Sharpness = c;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetStrokeScale(double scale)
{
  if (!std::isfinite(scale) || scale <= 0.0)
  {
    vtkErrorMacro("StrokeScale must be a finite number above 0, not " << scale << "; keeping "
                                                                      << this->StrokeScale << ".");
    return;
  }
  const double clamped = std::min(1e3, std::max(1e-3, scale));
  if (clamped != scale)
  {
    vtkWarningMacro(
      "StrokeScale " << scale << " is outside [0.001, 1000]; using " << clamped << ".");
  }
  if (clamped != this->StrokeScale)
  {
    this->StrokeScale = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetObjectUnit(double length)
{
  if (!std::isfinite(length) || length < 0.0)
  {
    vtkErrorMacro("ObjectUnit must be a finite length (0 for relative to the data), not "
      << length << "; keeping " << this->ObjectUnit << ".");
    return;
  }
  if (length != this->ObjectUnit)
  {
    this->ObjectUnit = length;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetToneSource(int source)
{
  source = std::min(
    static_cast<int>(ToneFromDataAndLight), std::max(static_cast<int>(ToneFromLight), source));
  if (source != this->ToneSource)
  {
    this->ToneSource = source;
    this->ToneTime.Modified(); // the mapper builds or drops the tone attribute
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkHatchingStyle::UsesLightOnlyTone(bool scalarColors, const double rgb[3]) const
{
  switch (this->LightTone)
  {
    case LitColorTone:
      return false;
    case LightOnlyTone:
      return true;
    default:
      break;
  }
  if (scalarColors || this->InkFromColor)
  {
    return true;
  }
  // a hue (not a grey): more than a couple of 8-bit levels between the channels
  const double spread = std::max({ rgb[0], rgb[1], rgb[2] }) - std::min({ rgb[0], rgb[1], rgb[2] });
  return spread > 2.0 / 255.0;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetToneArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->ToneArrayName)
  {
    this->ToneArrayName = value;
    this->ToneTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetCurvatureCoordinatesArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->CurvatureCoordinatesArrayName)
  {
    this->CurvatureCoordinatesArrayName = value; // the mapper re-reads the array
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetCurvatureSeamDistanceArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->CurvatureSeamDistanceArrayName)
  {
    this->CurvatureSeamDistanceArrayName = value; // the mapper re-reads the array
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetToneFunction(vtkPiecewiseFunction* function)
{
  if (function != this->ToneFunction)
  {
    this->ToneFunction = function;
    this->ToneTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkHatchingStyle::GetToneFunction()
{
  return this->ToneFunction;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkHatchingStyle::GetToneMTime()
{
  vtkMTimeType t = this->ToneTime.GetMTime();
  if (this->ToneFunction)
  {
    t = std::max(t, this->ToneFunction->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
vtkIdType vtkHatchingStyle::MapTone(vtkDataArray* array, std::vector<float>& intensities)
{
  const vtkIdType n = array ? array->GetNumberOfTuples() : 0;
  intensities.assign(static_cast<std::size_t>(n), 1.0f);
  double range[2] = { 0.0, 1.0 };
  if (!this->ToneFunction && n > 0)
  {
    array->GetRange(range, 0); // NaN values are skipped by GetRange
    if (!(range[1] > range[0]))
    {
      range[1] = range[0] + 1.0;
    }
  }
  vtkIdType nans = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double value = array->GetComponent(i, 0);
    if (!std::isfinite(value))
    {
      ++nans;
      continue;
    }
    const double tone = this->ToneFunction ? this->ToneFunction->GetValue(value)
                                           : 1.0 - (value - range[0]) / (range[1] - range[0]);
    intensities[static_cast<std::size_t>(i)] = static_cast<float>(Clamp01(tone));
  }
  return nans;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetAngle(double degrees)
{
  if (!std::isfinite(degrees))
  {
    vtkErrorMacro("Angle must be finite, not " << degrees << "; keeping " << this->Angle << ".");
    return;
  }
  if (degrees != this->Angle)
  {
    this->Angle = degrees;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetInkColor(double r, double g, double b)
{
  const double c[3] = { Clamp01(r), Clamp01(g), Clamp01(b) };
  if (c[0] != r || c[1] != g || c[2] != b)
  {
    vtkWarningMacro("InkColor (" << r << ", " << g << ", " << b << ") clamped to [0,1].");
  }
  if (!std::equal(c, c + 3, this->InkColor))
  {
    std::copy(c, c + 3, this->InkColor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetInkFromColor(bool on)
{
  if (on != this->InkFromColor)
  {
    this->InkFromColor = on;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetPaperColor(double r, double g, double b)
{
  const double c[3] = { Clamp01(r), Clamp01(g), Clamp01(b) };
  if (c[0] != r || c[1] != g || c[2] != b)
  {
    vtkWarningMacro("PaperColor (" << r << ", " << g << ", " << b << ") clamped to [0,1].");
  }
  if (!std::equal(c, c + 3, this->PaperColor))
  {
    std::copy(c, c + 3, this->PaperColor);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetStrokeMapData(vtkImageData* image)
{
  if (image == this->StrokeMapData && !this->StrokeMapConnection && !this->TonalArtMap)
  {
    return;
  }
  this->StrokeMapData = image;
  this->StrokeMapConnection = nullptr;
  this->StrokeMapProducer = nullptr;
  this->TonalArtMap = nullptr;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetStrokeMapConnection(vtkAlgorithmOutput* output)
{
  if (output == this->StrokeMapConnection && !this->StrokeMapData && !this->TonalArtMap)
  {
    return;
  }
  this->StrokeMapConnection = output;
  this->StrokeMapProducer = output ? output->GetProducer() : nullptr;
  this->StrokeMapData = nullptr;
  this->TonalArtMap = nullptr;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetTonalArtMap(vtkTonalArtMapSource* source)
{
  if (source == this->TonalArtMap)
  {
    return;
  }
  // its finest level (output port 0) is the stroke map; the coarser ones are uploaded
  // as its mip levels
  this->StrokeMapConnection = source ? source->GetOutputPort() : nullptr;
  this->StrokeMapProducer = nullptr; // TonalArtMap holds it
  this->StrokeMapData = nullptr;
  this->TonalArtMap = source;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkTonalArtMapSource* vtkHatchingStyle::GetTonalArtMap()
{
  return this->TonalArtMap;
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetStrokeMapImage()
{
  if (this->StrokeMapConnection)
  {
    vtkAlgorithm* producer = this->StrokeMapConnection->GetProducer();
    const int port = this->StrokeMapConnection->GetIndex();
    if (producer)
    {
      producer->Update(port);
      return vtkImageData::SafeDownCast(producer->GetOutputDataObject(port));
    }
    return nullptr;
  }
  if (this->StrokeMapData)
  {
    return this->StrokeMapData;
  }
  if (!this->DefaultStrokeMap)
  {
    this->DefaultStrokeMap = vtkSmartPointer<vtkStrokeMapSource>::New();
  }
  this->DefaultStrokeMap->Update();
  return this->DefaultStrokeMap->GetOutput();
}

//------------------------------------------------------------------------------
bool vtkHatchingStyle::UsesBuiltInStrokeMap()
{
  if (!this->StrokeMapData && !this->StrokeMapConnection)
  {
    return true;
  }
  vtkImageData* image = this->GetStrokeMapImage();
  return this->GetUsableStrokeMap(image) != image;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkHatchingStyle::GetPatternMTime()
{
  if (this->Mode == Halftone)
  {
    if (this->CachedScreen != this->Screen)
    {
      this->ScreenTexels =
        vtkHatching::MakeScreen(static_cast<vtkHatching::Screen>(this->Screen), ScreenTileSize);
      this->CachedScreen = this->Screen;
      this->ScreenTime.Modified();
    }
    return this->ScreenTime.GetMTime();
  }
  // a refused map falls back to the default one: a change to either counts
  vtkImageData* image = this->GetStrokeMapImage();
  vtkImageData* usable = this->GetUsableStrokeMap(image);
  return std::max(image ? image->GetMTime() : 0, usable->GetMTime());
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetUsableStrokeMap(vtkImageData* image)
{
  int dims[3] = { 0, 0, 0 };
  vtkDataArray* scalars = nullptr;
  if (image)
  {
    image->GetDimensions(dims);
    scalars = image->GetPointData()->GetScalars();
  }
  const char* problem = nullptr;
  if (!image || !scalars || dims[0] < 1 || dims[1] < 1 ||
    scalars->GetNumberOfTuples() < static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    problem = "is empty or has no scalars";
  }
  else if (dims[2] != 1)
  {
    problem = "is not a 2D image";
  }
  else if (dims[0] < 4 || dims[1] < 4)
  {
    problem = "is smaller than 4x4 texels (a failed reader gives 1x1)";
  }
  else if (scalars->GetNumberOfComponents() != 1)
  {
    problem = "has more than one component (use vtkStrokeMapSource, or vtkImageLuminance first)";
  }
  if (!problem)
  {
    return image;
  }
  // reported once per problem and image state, by whichever caller meets it first: the first
  // to update a failing pipeline may be a query (GetPatternMTime), and the next update
  // may already have given the map another fallback of its own
  const vtkMTimeType imageTime = image ? image->GetMTime() : 0;
  if (problem != this->ReportedStrokeMapProblem || image != this->ReportedStrokeMap ||
    imageTime != this->ReportedStrokeMapTime)
  {
    vtkErrorMacro("The stroke map " << problem << "; using the built-in stroke map instead.");
    this->ReportedStrokeMapProblem = problem;
    this->ReportedStrokeMap = image;
    this->ReportedStrokeMapTime = imageTime;
  }
  if (!this->DefaultStrokeMap)
  {
    this->DefaultStrokeMap = vtkSmartPointer<vtkStrokeMapSource>::New();
  }
  this->DefaultStrokeMap->Update();
  return this->DefaultStrokeMap->GetOutput();
}

//------------------------------------------------------------------------------
bool vtkHatchingStyle::GetPatternTexels(std::vector<float>& texels, int& width, int& height)
{
  if (this->Mode == Halftone)
  {
    this->GetPatternMTime();
    texels = this->ScreenTexels;
    width = height = ScreenTileSize;
    return true;
  }

  vtkImageData* image = this->GetUsableStrokeMap(this->GetStrokeMapImage());
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();

  // unsigned char and other integer types map their type range to [0,1];
  // floating point data is taken as [0,1] already
  double scale = 1.0;
  double shift = 0.0;
  const int type = scalars->GetDataType();
  if (type != VTK_FLOAT && type != VTK_DOUBLE)
  {
    shift = -scalars->GetDataTypeMin();
    scale = 1.0 / (scalars->GetDataTypeMax() - scalars->GetDataTypeMin());
  }
  width = dims[0];
  height = dims[1];
  const vtkIdType n = static_cast<vtkIdType>(width) * height;
  texels.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    texels[static_cast<std::size_t>(i)] =
      static_cast<float>(Clamp01((scalars->GetComponent(i, 0) + shift) * scale));
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkHatchingStyle::GetPatternMipLevels(std::vector<vtkImageData*>& levels, bool report)
{
  levels.clear();
  if (this->Mode != StrokeMap || !this->TonalArtMap)
  {
    return 0;
  }
  int finest[3] = { 0, 0, 0 };
  this->GetUsableStrokeMap(this->GetStrokeMapImage())->GetDimensions(finest);
  for (int l = this->TonalArtMap->GetNumberOfOutputLevels() - 2; l >= 0; --l)
  {
    vtkImageData* level = this->TonalArtMap->GetLevelImage(l);
    int dims[3] = { 0, 0, 0 };
    if (level)
    {
      level->GetDimensions(dims);
    }
    const int shift = static_cast<int>(levels.size()) + 1;
    if (!level || dims[0] != (finest[0] >> shift) || dims[1] != (finest[1] >> shift) ||
      !level->GetPointData()->GetScalars())
    {
      if (report)
      {
        vtkWarningMacro("Tonal art map level " << l << " is not half the size of the next "
                                               << "finer one; the coarser levels are not used.");
      }
      break;
    }
    levels.push_back(level);
  }
  return levels.empty() ? 0 : static_cast<int>(levels.size()) + 1;
}

//------------------------------------------------------------------------------
int vtkHatchingStyle::GetPatternLevels()
{
  std::vector<vtkImageData*> levels;
  return this->GetPatternMipLevels(levels, false);
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::GetPatternTileUnits(double units[2])
{
  if (this->Mode == Halftone)
  {
    units[0] = units[1] = ScreenPeriodUnits;
    return;
  }
  int dims[3];
  this->GetUsableStrokeMap(this->GetStrokeMapImage())->GetDimensions(dims);
  units[0] = dims[0] > 0 ? dims[0] : 256.0;
  units[1] = dims[1] > 0 ? dims[1] : 256.0;
}

//------------------------------------------------------------------------------
int vtkHatchingStyle::GetEffectiveThreshold() const
{
  return this->Threshold;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetToneGamma(double gamma)
{
  if (!std::isfinite(gamma))
  {
    vtkErrorMacro(
      "ToneGamma must be finite, not " << gamma << "; keeping " << this->ToneGamma << ".");
    return;
  }
  const double clamped = std::min(20.0, std::max(0.05, gamma));
  if (clamped != gamma)
  {
    vtkWarningMacro("ToneGamma " << gamma << " is outside [0.05, 20]; using " << clamped << ".");
  }
  if (clamped != this->ToneGamma)
  {
    this->ToneGamma = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetToneCurve(vtkPiecewiseFunction* curve)
{
  if (curve != this->ToneCurve)
  {
    this->ToneCurve = curve;
    this->ToneCurveSampledTime = 0;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPiecewiseFunction* vtkHatchingStyle::GetToneCurve()
{
  return this->ToneCurve;
}

//------------------------------------------------------------------------------
const std::vector<float>* vtkHatchingStyle::GetOctaveTable(float& share)
{
  const bool halftone = this->Mode == Halftone;
  if (halftone && this->Screen == LineScreen)
  {
    share = 0.5f;
    return nullptr;
  }
  const vtkMTimeType t = this->GetPatternMTime();
  const int mode = halftone ? this->Screen : -2;
  if (t != this->OctaveTableTime || mode != this->OctaveTableMode || this->OctaveTable.empty())
  {
    std::vector<float> texels;
    int width = 0;
    int height = 0;
    this->GetPatternTexels(texels, width, height);
    this->OctaveTableShare =
      vtkHatching::OctaveShare(halftone, static_cast<vtkHatching::Screen>(this->Screen));
    // the shader samples the screens' octaves at integer points + 1/2 (dot centres), plus
    // half a texel (texel x holds u = x / size)
    const float offset = halftone ? 0.5f + 0.5f / ScreenTileSize : 0.0f;
    this->OctaveTable =
      vtkHatching::OctaveCoverageTable(texels, width, height, this->OctaveTableShare, offset);
    this->OctaveTableTime = t;
    this->OctaveTableMode = mode;
  }
  share = this->OctaveTableShare;
  return &this->OctaveTable;
}

//------------------------------------------------------------------------------
const std::vector<float>* vtkHatchingStyle::GetOctaveLayers(int dims[3])
{
  const bool halftone = this->Mode == Halftone;
  if (halftone && this->Screen == LineScreen)
  {
    dims[0] = dims[1] = dims[2] = 0;
    return nullptr;
  }
  const vtkMTimeType t = this->GetPatternMTime();
  const int mode = halftone ? this->Screen : -2;
  if (t != this->OctaveLayersTime || mode != this->OctaveLayersMode || this->OctaveLayers.empty())
  {
    std::vector<float> texels;
    int width = 0;
    int height = 0;
    this->GetPatternTexels(texels, width, height);
    if (2 * std::max(width, height) > vtkHatching::OctaveLayerMaxSize)
    {
      vtkWarningMacro("The pattern (" << width << "x" << height
                                      << ") is larger than scale coherence samples: it is "
                                         "resampled to "
                                      << vtkHatching::OctaveLayerMaxSize / 2
                                      << " texels per axis and tile, finer strokes blur.");
    }
    const float share =
      vtkHatching::OctaveShare(halftone, static_cast<vtkHatching::Screen>(this->Screen));
    // sampled where the shader sampled the screens' octaves (as GetOctaveTable)
    const float offset = halftone ? 0.5f + 0.5f / ScreenTileSize : 0.0f;
    vtkHatching::OctaveLayerSet set =
      vtkHatching::OctaveLayers(texels, width, height, share, offset);
    this->OctaveLayers.swap(set.Values);
    this->OctaveLayerDims[0] = set.Width;
    this->OctaveLayerDims[1] = set.Height;
    this->OctaveLayerDims[2] = set.Depth;
    this->OctaveLayersTime = t;
    this->OctaveLayersMode = mode;
  }
  std::copy_n(this->OctaveLayerDims, 3, dims);
  return &this->OctaveLayers;
}

//------------------------------------------------------------------------------
const std::vector<float>* vtkHatchingStyle::GetToneCurveSamples()
{
  if (!this->ToneCurve)
  {
    return nullptr;
  }
  const vtkMTimeType t = this->ToneCurve->GetMTime();
  if (t != this->ToneCurveSampledTime || this->ToneCurveSamples.empty())
  {
    const int n = vtkHatching::ToneCurveSamples;
    this->ToneCurveSamples.resize(n);
    for (int i = 0; i < n; ++i)
    {
      const double v = this->ToneCurve->GetSize() > 0
        ? this->ToneCurve->GetValue(static_cast<double>(i) / (n - 1))
        : static_cast<double>(i) / (n - 1);
      this->ToneCurveSamples[i] = static_cast<float>(Clamp01(v));
    }
    this->ToneCurveSampledTime = t;
  }
  return &this->ToneCurveSamples;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* modes[] = { "Halftone", "StrokeMap" };
  static const char* screens[] = { "Line", "Dot", "CrossHatch" };
  static const char* thresholds[] = { "Calibrated", "Seed", "Antialiased" };
  static const char* coordinates[] = { "TextureCoordinates", "ScreenSpace", "ObjectSpace",
    "CurvatureAligned" };
  os << indent << "Mode: " << modes[this->Mode] << "\n";
  os << indent << "Screen: " << screens[this->Screen] << "\n";
  os << indent << "Threshold: " << thresholds[this->Threshold] << "\n";
  os << indent << "CoordinateMode: " << coordinates[this->CoordinateMode] << "\n";
  static const char* tones[] = { "Light", "Data", "DataAndLight" };
  os << indent << "ToneSource: " << tones[this->ToneSource] << "\n";
  static const char* lightTones[] = { "Automatic", "LitColor", "LightOnly" };
  os << indent << "LightTone: " << lightTones[this->LightTone] << "\n";
  os << indent << "ToneArrayName: " << this->ToneArrayName << "\n";
  os << indent << "ToneFunction: " << this->ToneFunction.GetPointer() << "\n";
  os << indent << "Sharpness: " << this->Sharpness << "\n";
  os << indent << "StrokeScale: " << this->StrokeScale << "\n";
  os << indent << "ObjectUnit: " << this->ObjectUnit << "\n";
  os << indent << "CurvatureCoordinatesArrayName: " << this->CurvatureCoordinatesArrayName << "\n";
  os << indent << "CurvatureSeamDistanceArrayName: " << this->CurvatureSeamDistanceArrayName
     << "\n";
  os << indent << "AutomaticCoordinates: " << (this->AutomaticCoordinates ? "On" : "Off") << "\n";
  os << indent << "AutomaticCoordinatesMaximumPoints: " << this->AutomaticCoordinatesMaximumPoints
     << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
  os << indent << "InkColor: (" << this->InkColor[0] << ", " << this->InkColor[1] << ", "
     << this->InkColor[2] << ")\n";
  os << indent << "PaperColor: (" << this->PaperColor[0] << ", " << this->PaperColor[1] << ", "
     << this->PaperColor[2] << ")\n";
  os << indent << "InkFromColor: " << (this->InkFromColor ? "On" : "Off") << "\n";
  os << indent << "StrokeMapData: " << this->StrokeMapData.GetPointer() << "\n";
  os << indent << "StrokeMapConnection: " << this->StrokeMapConnection.GetPointer() << "\n";
  os << indent << "TonalArtMap: " << this->TonalArtMap.GetPointer() << "\n";
  os << indent << "ScaleCoherence: " << (this->ScaleCoherence ? "On" : "Off") << "\n";
  os << indent << "ToneGamma: " << this->ToneGamma << "\n";
  os << indent << "ToneCurve: " << this->ToneCurve.GetPointer() << "\n";
  os << indent << "LightmapArrayName: " << this->LightmapArrayName << "\n";
  os << indent << "LightmapImage: " << this->LightmapImage.GetPointer() << "\n";
  os << indent << "LightmapTexture: " << this->LightmapTexture.GetPointer() << "\n";
  os << indent << "LightmapOctaves: " << this->LightmapOctaves << "\n";
  os << indent << "PaperImage: " << this->PaperImage.GetPointer() << "\n";
  os << indent << "PaperTexture: " << this->PaperTexture.GetPointer() << "\n";
  os << indent << "PaperPlacement: " << (this->PaperPlacement ? "Surface" : "Screen") << "\n";
  os << indent << "PaperScale: " << this->PaperScale << "\n";
  os << indent << "PaperGrain: " << this->PaperGrain << "\n";
}

//------------------------------------------------------------------------------
// Lightmap and paper texture
//------------------------------------------------------------------------------
void vtkHatchingStyle::SetLightmapArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->LightmapArrayName)
  {
    this->LightmapArrayName = value; // the mapper re-reads the array
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetLightmapImage(vtkImageData* image)
{
  if (image != this->LightmapImage)
  {
    this->LightmapImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetLightmapImage()
{
  return this->LightmapImage;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetLightmapTexture(vtkTexture* texture)
{
  if (texture != this->LightmapTexture)
  {
    this->LightmapTexture = texture;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkTexture* vtkHatchingStyle::GetLightmapTexture()
{
  return this->LightmapTexture;
}

namespace
{
// the image of a texture, its pipeline updated
vtkImageData* TextureImage(vtkTexture* texture)
{
  if (!texture)
  {
    return nullptr;
  }
  if (texture->GetInputAlgorithm())
  {
    texture->GetInputAlgorithm()->Update();
  }
  return texture->GetInput();
}
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetEffectiveLightmapImage()
{
  return this->LightmapImage ? this->LightmapImage.GetPointer()
                             : TextureImage(this->LightmapTexture);
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetPaperImage(vtkImageData* image)
{
  if (image != this->PaperImage)
  {
    this->PaperImage = image;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetPaperImage()
{
  return this->PaperImage;
}

//------------------------------------------------------------------------------
void vtkHatchingStyle::SetPaperTexture(vtkTexture* texture)
{
  if (texture != this->PaperTexture)
  {
    this->PaperTexture = texture;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkTexture* vtkHatchingStyle::GetPaperTexture()
{
  return this->PaperTexture;
}

//------------------------------------------------------------------------------
vtkImageData* vtkHatchingStyle::GetEffectivePaperImage()
{
  return this->PaperImage ? this->PaperImage.GetPointer() : TextureImage(this->PaperTexture);
}
