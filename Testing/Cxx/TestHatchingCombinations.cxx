// SPDX-License-Identifier: BSD-3-Clause
// The style's switches, and the draw's switches around it, combined: every combination
// compiles, hatches, and is stable.
//
// Factors (levels): pattern (line screen, dot screen, cross-hatch screen, stroke map,
// stroke map with a tonal art map: the map replaces the screen, so they are one factor),
// threshold (calibrated, seed, antialiased), coordinates (texture, screen, object space,
// curvature-aligned), lightmap (none, point array, image), tone source (light, point
// data, point data and light, cell data), scale coherence, colour ink, paper (flat,
// image on screen, image on the surface), tone curve (gamma 1, 1.6), normal map,
// regions (a region table on a cell array), shadows (vtkShadowMapPass), outlines
// (vtkHatchingOutlinePass), edge visibility (VTK's geometry-shader path) and lighting
// (lit, unlit). The full product is about 1.7 million draws; the test draws a covering
// array of strength 3 (every triple of levels of any three factors appears in some
// row), built greedily with a fixed seed, so the rows are the same on every run
// (`-strength 2` draws the pairs only). It prints the number of rows.
//
// For every row, in a 160x160 window, a sphere with normals and texture coordinates:
// - no error or warning is reported (by the mapper, the window, or any other object,
//   shader programs included: a recording output window);
// - the sphere draws ink (more than 60 pixels darker than 0.35) and paper (more than 60
//   pixels whose every channel is above 0.7) on a green background that is neither;
// - a second frame builds no shader and uploads no pattern, image or cell buffer.
// Rows with an unlit surface under vtkShadowMapPass (whose code reads the lighting
// code's vertexVC: VTK 9.1's own mapper does not compile it and crashes) must draw,
// with no message, but only ink is asserted for them: some of these combinations are
// dark without the pass too (TestIllustrationShadows asserts that an unlit draw is the
// same with and without the pass).
// It fails if a combination emits a declaration twice (a compile error) or if the
// fallback of a failed compile draws the surface unhatched (no ink pattern).
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkTonalArtMapSource.h"

#include "vtkCamera.h"
#include "vtkCameraPass.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataTangents.h"
#include "vtkProperty.h"
#include "vtkRenderPassCollection.h"
#include "vtkSequencePass.h"
#include "vtkShadowMapBakerPass.h"
#include "vtkShadowMapPass.h"
#include "vtkTestErrorObserver.h"
#include "vtkTexture.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
// Every message of any object (shader programs report compile errors on themselves).
class RecordingOutputWindow : public vtkOutputWindow
{
public:
  static RecordingOutputWindow* New();
  vtkTypeMacro(RecordingOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    this->Messages += text ? text : "";
    this->Messages += "\n";
  }
  std::string Messages;
};
vtkStandardNewMacro(RecordingOutputWindow);

enum Factor
{
  Pattern,
  Threshold,
  Coordinates,
  Lightmap,
  Tone,
  Coherence,
  ColorInk,
  Paper,
  ToneCurve,
  NormalMap,
  Regions,
  Shadows,
  Outlines,
  Edges,
  Lighting,
  NumberOfFactors
};
const std::array<int, NumberOfFactors> Levels = { 5, 3, 4, 3, 4, 2, 2, 3, 2, 2, 2, 2, 2, 2, 2 };
const char* const FactorNames[NumberOfFactors] = { "pattern", "threshold", "coordinates",
  "lightmap", "tone", "coherence", "colour ink", "paper", "tone curve", "normal map", "regions",
  "shadows", "outlines", "edges", "lighting" };
using Row = std::array<int, NumberOfFactors>;

// A small deterministic generator (the standard distributions differ between libraries).
struct Random
{
  std::uint64_t State = 0x2545F4914F6CDD1Dull;
  int Below(int n)
  {
    this->State ^= this->State << 13;
    this->State ^= this->State >> 7;
    this->State ^= this->State << 17;
    return static_cast<int>(this->State % static_cast<std::uint64_t>(n));
  }
};

// the tuples of `strength` factors (in increasing order) and their levels, encoded
std::uint64_t TupleKey(const int* factors, const int* levels, int strength)
{
  std::uint64_t key = 0;
  for (int i = 0; i < strength; ++i)
  {
    key = key * 64 + static_cast<std::uint64_t>(factors[i]);
    key = key * 8 + static_cast<std::uint64_t>(levels[i]);
  }
  return key;
}

void ForEachFactorSet(int strength, const std::function<void(const int*)>& visit)
{
  int f[3] = { 0, 1, 2 };
  if (strength == 2)
  {
    for (f[0] = 0; f[0] < NumberOfFactors; ++f[0])
      for (f[1] = f[0] + 1; f[1] < NumberOfFactors; ++f[1])
        visit(f);
    return;
  }
  for (f[0] = 0; f[0] < NumberOfFactors; ++f[0])
    for (f[1] = f[0] + 1; f[1] < NumberOfFactors; ++f[1])
      for (f[2] = f[1] + 1; f[2] < NumberOfFactors; ++f[2])
        visit(f);
}

// tuples of `row` not yet in `covered`
int NewTuples(const Row& row, const std::set<std::uint64_t>& covered, int strength)
{
  int count = 0;
  ForEachFactorSet(strength,
    [&](const int* f)
    {
      int levels[3];
      for (int i = 0; i < strength; ++i)
      {
        levels[i] = row[f[i]];
      }
      count += covered.count(TupleKey(f, levels, strength)) ? 0 : 1;
    });
  return count;
}

// A covering array of the given strength: greedy (AETG-like), rows chosen among
// random candidates, each filled factor by factor with the level that covers most.
std::vector<Row> CoveringArray(int strength)
{
  std::set<std::uint64_t> uncovered;
  ForEachFactorSet(strength,
    [&](const int* f)
    {
      int levels[3] = { 0, 0, 0 };
      const int n =
        strength == 2 ? Levels[f[0]] * Levels[f[1]] : Levels[f[0]] * Levels[f[1]] * Levels[f[2]];
      for (int code = 0; code < n; ++code)
      {
        int rest = code;
        for (int i = 0; i < strength; ++i)
        {
          levels[i] = rest % Levels[f[i]];
          rest /= Levels[f[i]];
        }
        uncovered.insert(TupleKey(f, levels, strength));
      }
    });
  std::set<std::uint64_t> covered;
  std::vector<Row> rows;
  Random random;
  while (!uncovered.empty())
  {
    Row best{};
    int bestGain = -1;
    for (int candidate = 0; candidate < 20; ++candidate)
    {
      Row row;
      row.fill(-1);
      // start from an uncovered tuple, so every row covers something
      auto it = uncovered.begin();
      std::advance(it, random.Below(static_cast<int>(std::min<std::size_t>(uncovered.size(), 64))));
      std::uint64_t key = *it;
      for (int i = strength - 1; i >= 0; --i)
      {
        const int level = static_cast<int>(key % 8);
        key /= 8;
        const int factor = static_cast<int>(key % 64);
        key /= 64;
        row[factor] = level;
      }
      std::array<int, NumberOfFactors> order;
      for (int i = 0; i < NumberOfFactors; ++i)
      {
        order[i] = i;
      }
      for (int i = NumberOfFactors - 1; i > 0; --i)
      {
        std::swap(order[i], order[random.Below(i + 1)]);
      }
      for (int factor : order)
      {
        if (row[factor] >= 0)
        {
          continue;
        }
        int bestLevel = 0;
        int levelGain = -1;
        for (int level = 0; level < Levels[factor]; ++level)
        {
          Row trial = row;
          trial[factor] = level;
          for (int& v : trial)
          {
            v = v < 0 ? 0 : v; // unassigned factors: their first level, for counting only
          }
          const int gain = NewTuples(trial, covered, strength);
          if (gain > levelGain)
          {
            levelGain = gain;
            bestLevel = level;
          }
        }
        row[factor] = bestLevel;
      }
      const int gain = NewTuples(row, covered, strength);
      if (gain > bestGain)
      {
        bestGain = gain;
        best = row;
      }
    }
    ForEachFactorSet(strength,
      [&](const int* f)
      {
        int levels[3];
        for (int i = 0; i < strength; ++i)
        {
          levels[i] = best[f[i]];
        }
        const std::uint64_t key = TupleKey(f, levels, strength);
        covered.insert(key);
        uncovered.erase(key);
      });
    rows.push_back(best);
  }
  return rows;
}

std::string Describe(const Row& row)
{
  std::ostringstream text;
  for (int f = 0; f < NumberOfFactors; ++f)
  {
    text << (f ? " " : "") << FactorNames[f] << "=" << row[f];
  }
  return text.str();
}

// a grey image with values in [lo, hi] (lightmap detail, paper grain)
vtkSmartPointer<vtkImageData> MakeImage(int components, double lo, double hi)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      const double v = lo + (hi - lo) * (0.5 + 0.5 * std::sin(0.7 * x) * std::cos(0.5 * y));
      for (int c = 0; c < components; ++c)
      {
        *p++ = static_cast<unsigned char>(std::lround(255.0 * v));
      }
    }
  }
  return image;
}

// The sphere with every array a row may ask for: normals, texture coordinates, tangents,
// curvature-aligned stroke coordinates (texture coordinates in model lengths stand in
// for them: any 2-component point array draws), a lightmap and a tone point array,
// region ids and a tone per cell.
vtkSmartPointer<vtkPolyData> MakeInput()
{
  auto sphere = vtkHatchingTest::MakeSphere(48);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(triangles->GetOutputPort());
  normals->SplittingOff();
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputConnection(normals->GetOutputPort());
  tangents->Update();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->DeepCopy(tangents->GetOutput());
  vtkDataArray* tcoords = poly->GetPointData()->GetTCoords();
  const vtkIdType n = poly->GetNumberOfPoints();
  vtkNew<vtkFloatArray> curvature;
  curvature->SetName("StrokeCoordinates");
  curvature->SetNumberOfComponents(2);
  curvature->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> detail;
  detail->SetName("detail");
  detail->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> tone;
  tone->SetName("tone");
  tone->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double u = tcoords->GetComponent(i, 0);
    const double v = tcoords->GetComponent(i, 1);
    curvature->SetTuple2(i, 3.14 * u, 1.57 * v);
    detail->SetValue(i, static_cast<float>(0.5 + 0.5 * std::cos(6.28 * u)));
    tone->SetValue(i, static_cast<float>(v));
  }
  poly->GetPointData()->AddArray(curvature);
  poly->GetPointData()->AddArray(detail);
  poly->GetPointData()->AddArray(tone);
  const vtkIdType cells = poly->GetNumberOfCells();
  vtkNew<vtkIntArray> region;
  region->SetName("region");
  region->SetNumberOfTuples(cells);
  vtkNew<vtkFloatArray> cellTone;
  cellTone->SetName("cellTone");
  cellTone->SetNumberOfTuples(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    region->SetValue(c, static_cast<int>((c / 97) % 3));
    cellTone->SetValue(c, static_cast<float>((c % 11) / 10.0));
  }
  poly->GetCellData()->AddArray(region);
  poly->GetCellData()->AddArray(cellTone);
  return poly;
}

struct Counts
{
  int Shaders, Patterns, Images, Cells;
  bool operator==(const Counts& o) const
  {
    return this->Shaders == o.Shaders && this->Patterns == o.Patterns && this->Images == o.Images &&
      this->Cells == o.Cells;
  }
};

Counts CountsOf(vtkHatchingPolyDataMapper* mapper)
{
  return { mapper->GetShaderBuildCount(), mapper->GetPatternUploadCount(),
    mapper->GetImageUploadCount(), mapper->GetCellBufferUploadCount() };
}
}

int TestHatchingCombinations(int argc, char* argv[])
{
  int strength = 3;
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::strcmp(argv[i], "-strength") == 0)
    {
      strength = std::atoi(argv[i + 1]) == 2 ? 2 : 3;
    }
  }
  const std::vector<Row> rows = CoveringArray(strength);
  std::cout << "Covering array of strength " << strength << ": " << rows.size() << " rows\n";

  vtkNew<RecordingOutputWindow> output;
  vtkOutputWindow::SetInstance(output);

  vtkSmartPointer<vtkPolyData> input = MakeInput();
  vtkNew<vtkTonalArtMapSource> tam;
  tam->SetSize(128);
  tam->SetNumberOfLevels(3);
  auto lightmap = MakeImage(1, 0.0, 1.0);
  auto paper = MakeImage(3, 0.8, 1.0);
  vtkNew<vtkTexture> normalMap;
  {
    vtkNew<vtkImageData> bumps;
    bumps->SetDimensions(32, 32, 1);
    bumps->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    auto* p = static_cast<unsigned char*>(bumps->GetScalarPointer());
    for (int i = 0; i < 32 * 32; ++i)
    {
      const double nx = 0.3 * std::sin(0.8 * (i % 32));
      *p++ = static_cast<unsigned char>(std::lround((nx * 0.5 + 0.5) * 255));
      *p++ = 128;
      *p++ = static_cast<unsigned char>(std::lround((std::sqrt(1 - nx * nx) * 0.5 + 0.5) * 255));
    }
    normalMap->SetInputData(bumps);
    normalMap->RepeatOn();
  }

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(160, 160);
  vtkNew<vtkTest::ErrorObserver> windowErrors;
  window->AddObserver(vtkCommand::ErrorEvent, windowErrors);
  window->AddObserver(vtkCommand::WarningEvent, windowErrors);

  bool ok = true;
  int failures = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
  {
    const Row& row = rows[r];
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.0, 0.6, 0.0);
    window->AddRenderer(renderer);
    vtkNew<vtkHatchingPolyDataMapper> mapper;
    mapper->SetInputData(input);
    vtkNew<vtkTest::ErrorObserver> mapperErrors;
    mapper->AddObserver(vtkCommand::ErrorEvent, mapperErrors);
    mapper->AddObserver(vtkCommand::WarningEvent, mapperErrors);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    vtkProperty* property = actor->GetProperty();
    vtkHatchingStyle* style = mapper->GetStyle();
    style->SetStrokeScale(0.75);

    switch (row[Pattern])
    {
      case 0:
      case 1:
      case 2:
        style->SetModeToHalftone();
        style->SetScreen(row[Pattern]);
        break;
      case 4:
        style->SetTonalArtMap(tam);
        style->SetModeToStrokeMap();
        break;
      default:
        style->SetModeToStrokeMap();
        break;
    }
    style->SetThreshold(row[Threshold]);
    style->SetCoordinateMode(row[Coordinates]);
    style->SetCurvatureCoordinatesArrayName("StrokeCoordinates");
    if (row[Lightmap] == 1)
    {
      style->SetLightmapArrayName("detail");
    }
    else if (row[Lightmap] == 2)
    {
      style->SetLightmapImage(lightmap);
    }
    if (row[Tone] != 0)
    {
      style->SetToneSource(
        row[Tone] == 2 ? vtkHatchingStyle::ToneFromDataAndLight : vtkHatchingStyle::ToneFromData);
      style->SetToneArrayName(row[Tone] == 3 ? "cellTone" : "tone");
    }
    style->SetScaleCoherence(row[Coherence] == 1);
    if (row[ColorInk])
    {
      style->SetInkFromColor(true);
      property->SetColor(0.45, 0.2, 0.8); // luminance 0.3: its ink counts as ink
    }
    if (row[Paper] != 0)
    {
      style->SetPaperImage(paper);
      style->SetPaperPlacement(
        row[Paper] == 2 ? vtkHatchingStyle::PaperOnSurface : vtkHatchingStyle::PaperOnScreen);
    }
    if (row[ToneCurve])
    {
      style->SetToneGamma(1.6);
    }
    if (row[NormalMap])
    {
      property->SetNormalTexture(normalMap);
    }
    vtkNew<vtkHatchingRegionTable> regions;
    if (row[Regions])
    {
      regions->SetArrayName("region");
      regions->SetRegion(0, vtkHatchingRegionTable::Lines);
      regions->SetRegion(1, vtkHatchingRegionTable::CrossHatch, 45.0);
      regions->SetRegion(2, vtkHatchingRegionTable::StrokeMap, 0.0, 1.0, 0.8);
      mapper->SetRegionTable(regions);
    }
    if (row[Edges])
    {
      property->EdgeVisibilityOn();
      property->SetEdgeColor(1.0, 1.0, 1.0); // paper: the ink is the hatching's
    }
    if (row[Lighting])
    {
      property->LightingOff();
      if (!row[ColorInk])
      {
        property->SetColor(0.5, 0.5, 0.5);
      }
    }
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(1.5, 1.5, 3.0);
    light->SetFocalPoint(0, 0, 0);
    renderer->AddLight(light);
    vtkNew<vtkShadowMapPass> shadows;
    vtkNew<vtkCameraPass> cameraPass;
    if (row[Shadows])
    {
      vtkNew<vtkSequencePass> sequence;
      vtkNew<vtkRenderPassCollection> passes;
      passes->AddItem(shadows->GetShadowMapBakerPass());
      passes->AddItem(shadows);
      sequence->SetPasses(passes);
      cameraPass->SetDelegatePass(sequence);
      renderer->SetPass(cameraPass);
    }
    if (row[Outlines])
    {
      vtkHatchingOutlinePass::Install(renderer)->SetWidth(1.0);
    }
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.4);

    const std::string name = "row " + std::to_string(r) + " (" + Describe(row) + ")";
    std::cout << "drawing " << name << std::endl;
    output->Messages.clear();
    window->Render();
    const Counts first = CountsOf(mapper);
    window->Render();
    const Counts second = CountsOf(mapper);
    auto image = vtkHatchingTest::Capture(window);

    // ink and paper pixels
    int ink = 0;
    int paperPixels = 0;
    auto* rgb = vtkArrayDownCast<vtkUnsignedCharArray>(image->GetPointData()->GetScalars());
    const int comps = rgb->GetNumberOfComponents();
    for (vtkIdType i = 0; i < rgb->GetNumberOfTuples(); ++i)
    {
      const double cr = rgb->GetValue(i * comps) / 255.0;
      const double cg = rgb->GetValue(i * comps + 1) / 255.0;
      const double cb = rgb->GetValue(i * comps + 2) / 255.0;
      const double lum = 0.2126 * cr + 0.7152 * cg + 0.0722 * cb;
      ink += lum < 0.35 ? 1 : 0;
      paperPixels += std::min(cr, std::min(cg, cb)) > 0.7 ? 1 : 0;
    }
    bool rowOk = true;
    rowOk &= Check(!mapperErrors->GetWarning() && !mapperErrors->GetError() &&
        !windowErrors->GetError() && !windowErrors->GetWarning() && output->Messages.empty(),
      name + ": no message" +
        (output->Messages.empty() ? std::string() : ", got: " + output->Messages.substr(0, 600)) +
        mapperErrors->GetErrorMessage() + mapperErrors->GetWarningMessage() +
        windowErrors->GetErrorMessage() + windowErrors->GetWarningMessage());
    const bool unlitShadows = row[Shadows] == 1 && row[Lighting] == 1;
    rowOk &= Check(ink > 60 && (unlitShadows || paperPixels > 60),
      name + (unlitShadows ? ": drawn" : ": ink and paper") + " (" + std::to_string(ink) +
        " ink pixels, " + std::to_string(paperPixels) + " paper pixels)");
    rowOk &= Check(first == second,
      name + ": the second frame rebuilds nothing (shaders " + std::to_string(first.Shaders) +
        " -> " + std::to_string(second.Shaders) + ", patterns " + std::to_string(first.Patterns) +
        " -> " + std::to_string(second.Patterns) + ", images " + std::to_string(first.Images) +
        " -> " + std::to_string(second.Images) + ", cells " + std::to_string(first.Cells) + " -> " +
        std::to_string(second.Cells) + ")");
    mapperErrors->Clear();
    windowErrors->Clear();
    if (!rowOk)
    {
      ++failures;
      ok = false;
    }
    if (renderer->GetPass())
    {
      renderer->GetPass()->ReleaseGraphicsResources(window);
    }
    shadows->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
    mapper->ReleaseGraphicsResources(window);
    window->RemoveRenderer(renderer);
  }
  vtkOutputWindow::SetInstance(nullptr);
  std::cout << failures << " of " << rows.size() << " rows failed\n";
  return ok ? 0 : 1;
}
