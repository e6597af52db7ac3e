// SPDX-License-Identifier: BSD-3-Clause
// vtkStrokeMapSource: prioritized layers, levels, tileability, determinism, image
// layers and PNG output.
#include "vtkHatchingMath.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

using vtkHatchingTest::Check;

namespace
{
std::vector<float> Values(vtkImageData* image)
{
  auto* scalars = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  std::vector<float> v(static_cast<std::size_t>(scalars->GetNumberOfTuples()));
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    v[i] = scalars->GetValue(static_cast<vtkIdType>(i)) / 255.0f;
  }
  return v;
}

// mean ink of a hard threshold at intensity I over the map
double InkAt(const std::vector<float>& map, float I)
{
  double ink = 0.0;
  for (float t : map)
  {
    ink += t < 1.0f - I ? 1.0 : 0.0;
  }
  return ink / map.size();
}

// mean absolute step across the tile's edges, relative to steps inside the tile
double EdgeStepRatio(const std::vector<float>& map, int n)
{
  double edge = 0.0;
  double inside = 0.0;
  for (int k = 0; k < n; ++k)
  {
    edge += std::abs(map[k] - map[static_cast<std::size_t>(n - 1) * n + k]);
    edge +=
      std::abs(map[static_cast<std::size_t>(k) * n] - map[static_cast<std::size_t>(k) * n + n - 1]);
    inside += std::abs(map[static_cast<std::size_t>(n / 2) * n + k] -
      map[static_cast<std::size_t>(n / 2 - 1) * n + k]);
    inside += std::abs(map[static_cast<std::size_t>(k) * n + n / 2] -
      map[static_cast<std::size_t>(k) * n + n / 2 - 1]);
  }
  return inside > 0.0 ? edge / inside : 1e9;
}
}

int TestStrokeMapSource(int argc, char* argv[])
{
  bool ok = true;

  // the default: four layers of cross-hatching
  vtkNew<vtkStrokeMapSource> source;
  source->Update();
  vtkImageData* map = source->GetOutput();
  int dims[3];
  map->GetDimensions(dims);
  ok &= Check(dims[0] == 256 && dims[1] == 256 && dims[2] == 1, "default map is 256x256");
  ok &= Check(map->GetScalarType() == VTK_UNSIGNED_CHAR && map->GetNumberOfScalarComponents() == 1,
    "output is one-component unsigned char (PNG-ready)");
  ok &= Check(source->GetNumberOfOutputLayers() == 4, "default map has 4 layers");

  bool increasing = true;
  for (int k = 1; k < source->GetNumberOfOutputLayers(); ++k)
  {
    increasing &= source->GetLayerLevel(k) > source->GetLayerLevel(k - 1);
    increasing &= source->GetLayerCoverage(k) > source->GetLayerCoverage(k - 1);
  }
  ok &= Check(increasing, "layer levels and cumulative coverage increase with the layer index");
  std::ostringstream cov;
  cov << "coverage once all layers are drawn: " << source->GetLayerCoverage(3);
  ok &= Check(source->GetLayerCoverage(3) > 0.5 && source->GetLayerCoverage(0) < 0.35, cov.str());

  // darker intensities show more layers: ink at a hard threshold follows 1 - I
  const std::vector<float> values = Values(map);
  double maxError = 0.0;
  double last = -1.0;
  bool monotonic = true;
  for (int i = 0; i <= 20; ++i)
  {
    const float I = 1.0f - i / 20.0f;
    const double ink = InkAt(values, I);
    maxError = std::max(maxError, std::abs(ink - (1.0 - I)));
    monotonic &= ink >= last;
    last = ink;
  }
  std::ostringstream tone;
  std::cout << "ink at I = 1, 0.95, ..., 0:";
  for (int i = 0; i <= 20; ++i)
  {
    std::cout << " " << InkAt(values, 1.0f - i / 20.0f);
  }
  std::cout << std::endl;
  tone << "growing layers: ink follows 1 - I from white to black (max error " << maxError
       << " < 0.04) and grows monotonically";
  ok &= Check(maxError < 0.04 && monotonic, tone.str());

  // tileable: steps across the tile edge are like steps inside it
  const double ratio = EdgeStepRatio(values, dims[0]);
  std::ostringstream tiles;
  tiles << "the map tiles (edge/inside step ratio " << ratio << ")";
  ok &= Check(ratio > 0.6 && ratio < 1.6, tiles.str());

  // deterministic for a seed, different for another seed
  vtkNew<vtkStrokeMapSource> again;
  again->Update();
  ok &= Check(Values(again->GetOutput()) == values, "same settings, same map");
  again->SetSeed(7);
  again->Update();
  ok &= Check(Values(again->GetOutput()) != values, "another seed, another map");

  // procedural layers: angle, spacing, width; a bad layer is refused
  vtkNew<vtkStrokeMapSource> custom;
  custom->SetSize(128);
  ok &= Check(custom->AddLayer(0.0, 8.0, 2.0, 0.0) == 0, "layer 0 added");
  ok &= Check(custom->AddLayer(90.0, 8.0, 2.0, 0.0) == 1, "layer 1 added");
  ok &= Check(custom->AddLayer(30.0, 6.0, 1.5, 0.2) == 2, "layer 2 added");
  vtkNew<vtkTest::ErrorObserver> errors;
  custom->AddObserver(vtkCommand::ErrorEvent, errors);
  ok &= Check(custom->AddLayer(0.0, 4.0, 5.0) == -1 && errors->GetError(),
    "a layer wider than its spacing is refused with an error");
  errors->Clear();
  ok &= Check(custom->AddLayer(0.0, std::nan(""), 1.0) == -1 && errors->GetError(),
    "a NaN spacing is refused with an error");
  custom->SetStrokeLength(0.0);
  custom->SetCompositionToFlat();
  custom->Update();
  ok &= Check(custom->GetNumberOfOutputLayers() == 3, "three procedural layers");
  ok &= Check(std::abs(custom->GetLayerActualAngle(0) - 0.0) < 1e-9 &&
      std::abs(custom->GetLayerActualAngle(1) - 90.0) < 1e-9 &&
      std::abs(custom->GetLayerActualAngle(2) - 30.0) < 3.0,
    "actual angles are close to the requested ones");
  ok &= Check(std::abs(custom->GetLayerActualSpacing(0) - 8.0) < 1e-9,
    "spacing 8 tiles exactly in a 128 map");
  // unbroken horizontal lines 2 texels wide every 8 texels: coverage 1/4
  std::ostringstream c0;
  c0 << "layer 0 covers a quarter of the map (" << custom->GetLayerCoverage(0) << ")";
  ok &= Check(std::abs(custom->GetLayerCoverage(0) - 0.25) < 0.01, c0.str());
  // flat composition: each texel holds one of the layer levels or paper
  const std::vector<float> flat = Values(custom->GetOutput());
  std::vector<float> allowed = { 1.0f };
  for (int k = 0; k < 3; ++k)
  {
    allowed.push_back(static_cast<float>(custom->GetLayerLevel(k)));
  }
  long onLevel = 0;
  for (float t : flat)
  {
    for (float a : allowed)
    {
      if (std::abs(t - a) < 1.0f / 255.0f)
      {
        ++onLevel;
        break;
      }
    }
  }
  ok &= Check(onLevel > 0.8 * flat.size(), "flat composition: one grey level per layer");

  // image layers: composite user images, one per priority, dark = ink
  // 4x4 images whose columns are: layer a only, layer b only, both, none
  vtkNew<vtkImageData> a;
  a->SetDimensions(4, 4, 1);
  a->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  vtkNew<vtkImageData> b;
  b->SetDimensions(4, 4, 1);
  b->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  const unsigned char pa[4] = { 0, 255, 0, 255 };
  const unsigned char pb[4] = { 255, 0, 0, 255 };
  for (int y = 0; y < 4; ++y)
  {
    for (int i = 0; i < 4; ++i)
    {
      a->SetScalarComponentFromDouble(i, y, 0, 0, pa[i]);
      b->SetScalarComponentFromDouble(i, y, 0, 0, pb[i]);
    }
  }
  vtkNew<vtkStrokeMapSource> images;
  images->AddInputData(a);
  images->AddInputData(b);
  images->Update();
  const std::vector<float> composed = Values(images->GetOutput());
  ok &= Check(images->GetNumberOfOutputLayers() == 2 && composed.size() == 16,
    "two image layers give a 4x4 map");
  ok &= Check(composed[3] == 1.0f && composed[0] < composed[1] && composed[2] == composed[0],
    "image layers: paper where no layer, layer 0 wins where both overlap");

  // the map can be written as PNG and looked at
  char* tmp = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string path = std::string(tmp) + "/TestStrokeMapSource.png";
  delete[] tmp;
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  auto back = vtkHatchingTest::ReadPNG(path);
  ok &= Check(back && Values(back) == values, "written PNG reads back identically");

  return ok ? 0 : 1;
}
