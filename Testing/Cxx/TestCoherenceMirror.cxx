// SPDX-License-Identifier: BSD-3-Clause
// The GPU draws the octave-blended ink that the CPU mirror (vtkHatchingMath.h,
// PredictMeanInkOctaves) predicts.
//
// A unit quad with texture coordinates 0..1, unlit at grey I, seen straight on under a
// parallel projection in a 256x256 window: its pattern coordinates are affine in the
// pixel centres, so the mirror can simulate every pixel, octave choice and blend
// included (2D patterns take their level from the vertices' rates there, the line screen
// from its derivatives, each mirrored). For each style, two zooms (two blend values f)
// and I = 0.2 ... 0.8, the mean ink read back must be within 0.02 of the prediction,
// and the prediction must tell the octave path from the plain one (at least one case
// 0.03 apart). Then the same
// on anisotropic coordinates (the quad 4x wider along x, so s changes 4x slower than
// t on the surface): 2D patterns get two extra octaves along s, which the mirror must predict too.
// The stroke map both ways: the built-in one (no map set; computed per pixel, mirrored
// by CrossHatchValue), whose mirrored ink must also be within 0.05 of 1 - I, and a set
// map (vtkStrokeMapSource's layers, sampled from the octave layers). Then the built-in
// map on curvature coordinates (the quad's coordinates as vtkCurvatureStrokeCoordinates'
// array: rows along their axes, each direction at its own axis's octave), square and 4x
// wider, two zooms, I = 0.2 ... 0.8: the GPU's mean ink within 0.05 of 1 - I.
#include "vtkHatchingMath.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkStripper.h"
#include "vtkStrokeMapSource.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <iostream>
#include <sstream>

using vtkHatchingTest::Check;

int TestCoherenceMirror(int, char*[])
{
  const int size = 256;
  vtkNew<vtkPlaneSource> plane; // (-0.5, -0.5) .. (0.5, 0.5), coordinates = position + 0.5
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(plane->GetOutputPort(), size, size);
  scene.Actor->GetProperty()->LightingOff();
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetScaleCoherence(true);
  style->SetAngle(30.0);

  struct Case
  {
    const char* Name;
    int Mode;
    int Screen;
    int Threshold;
    bool Sampled; ///< a stroke map set (vtkStrokeMapSource), else the built-in one
  };
  const Case cases[] = {
    { "line screen, antialiased", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen,
      vtkHatchingStyle::Antialiased, false },
    { "line screen, calibrated", vtkHatchingStyle::Halftone, vtkHatchingStyle::LineScreen,
      vtkHatchingStyle::Calibrated, false },
    { "dot screen, antialiased", vtkHatchingStyle::Halftone, vtkHatchingStyle::DotScreen,
      vtkHatchingStyle::Antialiased, false },
    { "cross-hatch screen, calibrated", vtkHatchingStyle::Halftone,
      vtkHatchingStyle::CrossHatchScreen, vtkHatchingStyle::Calibrated, false },
    { "built-in stroke map, antialiased", vtkHatchingStyle::StrokeMap, 0,
      vtkHatchingStyle::Antialiased, false },
    { "built-in stroke map, calibrated", vtkHatchingStyle::StrokeMap, 0,
      vtkHatchingStyle::Calibrated, false },
    { "sampled stroke map, antialiased", vtkHatchingStyle::StrokeMap, 0,
      vtkHatchingStyle::Antialiased, true },
    { "sampled stroke map, calibrated", vtkHatchingStyle::StrokeMap, 0,
      vtkHatchingStyle::Calibrated, true },
  };
  vtkNew<vtkStrokeMapSource> sampled; // the default layers, sampled from a texture

  bool ok = true;
  bool apart = false;
  for (const double stretch : { 1.0, 4.0 })
  {
    plane->SetOrigin(-0.5 * stretch, -0.5, 0.0);
    plane->SetPoint1(0.5 * stretch, -0.5, 0.0);
    plane->SetPoint2(-0.5 * stretch, 0.5, 0.0);
    style->SetAngle(stretch == 1.0 ? 30.0 : 0.0);
    for (const Case& c : cases)
    {
      style->SetMode(c.Mode);
      style->SetScreen(c.Screen);
      style->SetThreshold(c.Threshold);
      if (c.Sampled)
      {
        style->SetStrokeMapConnection(sampled->GetOutputPort());
      }
      else
      {
        style->SetStrokeMapConnection(nullptr);
      }
      const bool crossHatch = c.Mode == vtkHatchingStyle::StrokeMap && !c.Sampled;
      std::vector<float> texels;
      int w = 0;
      int h = 0;
      style->GetPatternTexels(texels, w, h);
      int dims[3] = { 0, 0, 0 };
      const std::vector<float>* values = style->GetOctaveLayers(dims);
      vtkHatching::OctaveLayerSet layers;
      if (values)
      {
        layers.Values = *values;
        layers.Width = dims[0];
        layers.Height = dims[1];
        layers.Depth = dims[2];
      }
      double tile[2];
      style->GetPatternTileUnits(tile);
      const bool halftone = c.Mode == vtkHatchingStyle::Halftone;
      const bool line = halftone && c.Screen == vtkHatchingStyle::LineScreen;
      const float target = static_cast<float>(1.0 / (style->GetStrokeScale() * tile[0]));

      double maxError = 0.0;
      double toneError = 0.0;
      for (double parallelScale : { 0.4, 0.13 })
      {
        vtkHatchingTest::LookAtQuad(scene.Renderer, parallelScale);
        // pixel centre -> texture coordinates -> pattern coordinates (the mapper's matrix)
        const float perPixel = static_cast<float>(2.0 * parallelScale / size);
        const float a = static_cast<float>(style->GetAngle() * M_PI / 180.0);
        const float sx = static_cast<float>(256.0 / (style->GetStrokeScale() * tile[0]));
        const float sy = static_cast<float>(256.0 / (style->GetStrokeScale() * tile[1]));
        const glm::mat2 M(glm::vec2(sx * std::cos(a), -sy * std::sin(a)),
          glm::vec2(sx * std::sin(a), sy * std::cos(a)));
        const glm::vec2 tc0(static_cast<float>(0.5 - parallelScale / stretch),
          static_cast<float>(0.5 - parallelScale));
        const glm::mat2 A = M *
          glm::mat2(
            glm::vec2(perPixel / static_cast<float>(stretch), 0.0f), glm::vec2(0.0f, perPixel));
        const glm::vec2 b = M * tc0;
        for (int i = 2; i <= 8; i += 2)
        {
          const float I = i / 10.0f;
          scene.Actor->GetProperty()->SetColor(I, I, I);
          scene.Window->Render();
          const double gpu = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
          const double cpu = vtkHatching::PredictMeanInkOctaves(line ? nullptr : &layers, halftone,
            I, c.Threshold == vtkHatchingStyle::Antialiased,
            static_cast<float>(style->GetSharpness()), A, b, target, size, size, crossHatch, !line);
          if (crossHatch)
          {
            // the built-in map's tone is exact by construction: 1 - I, less what the
            // ramp's white end and the 2x2 quads take
            toneError = std::max(toneError, std::abs(cpu - (1.0 - I)));
          }
          maxError = std::max(maxError, std::abs(gpu - cpu));
          if (std::abs(gpu - cpu) > 0.02)
          {
            std::cout << "  " << c.Name << ", stretch " << stretch << ", scale " << parallelScale
                      << ", I = " << I << ": GPU " << gpu << " CPU " << cpu << std::endl;
          }
          // the plain path's prediction (octave 0 of the mesh's own unit), for comparison
          if (c.Threshold == vtkHatchingStyle::Calibrated)
          {
            glm::mat2 plain = A;
            const double other =
              vtkHatching::PredictMeanInk(texels, w, h, I, vtkHatching::ThresholdKind::Calibrated,
                static_cast<float>(style->GetSharpness()), plain, size, size, halftone);
            apart |= std::abs(other - cpu) > 0.03;
          }
        }
      }
      std::ostringstream what;
      what << c.Name << ", coordinates stretched " << stretch
           << "x: GPU ink within 0.02 of the octave mirror (max difference " << maxError << ")";
      ok &= Check(maxError < 0.02, what.str());
      if (crossHatch)
      {
        std::ostringstream tone;
        tone << c.Name << ", coordinates stretched " << stretch
             << "x: the mirror's ink within 0.05 of 1 - I (max difference " << toneError << ")";
        ok &= Check(toneError < 0.05, tone.str());
      }
    }
  }
  // The per-vertex metric from every kind of cell and point type: the stretched quad as
  // triangle strips and with double points draws the quads' picture (a misread metric
  // would stretch the strokes and change most pixels).
  {
    style->SetModeToStrokeMap();
    style->SetThreshold(vtkHatchingStyle::Antialiased);
    scene.Actor->GetProperty()->SetColor(0.5, 0.5, 0.5);
    vtkHatchingTest::LookAtQuad(scene.Renderer, 0.4);
    scene.Window->Render();
    vtkSmartPointer<vtkImageData> quads = vtkHatchingTest::Capture(scene.Window);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkStripper> strips;
    strips->SetInputConnection(triangles->GetOutputPort());
    vtkNew<vtkPlaneSource> doublePlane;
    doublePlane->SetOrigin(plane->GetOrigin());
    doublePlane->SetPoint1(plane->GetPoint1());
    doublePlane->SetPoint2(plane->GetPoint2());
    doublePlane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    const std::pair<const char*, vtkAlgorithm*> inputs[] = { { "triangle strips", strips },
      { "double points", doublePlane } };
    for (const auto& input : inputs)
    {
      scene.Mapper->SetInputConnection(input.second->GetOutputPort());
      scene.Window->Render();
      vtkSmartPointer<vtkImageData> other = vtkHatchingTest::Capture(scene.Window);
      long differ = 0;
      const vtkIdType n = quads->GetNumberOfPoints();
      for (vtkIdType i = 0; i < n; ++i)
      {
        differ += std::abs(quads->GetPointData()->GetScalars()->GetComponent(i, 0) -
                    other->GetPointData()->GetScalars()->GetComponent(i, 0)) > 64.0
          ? 1
          : 0;
      }
      const double share = static_cast<double>(differ) / static_cast<double>(n);
      ok &= Check(share < 0.01 && vtkHatchingTest::MeanInk(quads) > 0.2,
        std::string("the stretched quad as ") + input.first + " draws the quads' strokes (" +
          std::to_string(100.0 * share) + "% of the pixels differ)");
    }
    scene.Mapper->SetInputConnection(plane->GetOutputPort());
  }
  // the stretched case's extra octaves, as the mirror computes them
  const glm::vec2 extra = vtkHatching::OctaveExtra(glm::vec2(0.25f, 1.0f));
  ok &= Check(extra.x == 2.0f && extra.y == 0.0f,
    "coordinates 4x less compressed along s: two extra octaves along s, none along t");
  // the same measure from a mesh, as the mapper computes it per vertex: a triangle 4
  // model units wide and 1 high whose coordinates span [0,1]^2
  {
    const glm::dvec3 p[3] = { glm::dvec3(0, 0, 0), glm::dvec3(4, 0, 0), glm::dvec3(0, 1, 0) };
    const glm::dvec3 q[3] = { glm::dvec3(4, 0, 0), glm::dvec3(4, 1, 0), glm::dvec3(0, 1, 0) };
    const glm::dvec2 st[3] = { glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1) };
    const glm::dvec2 stq[3] = { glm::dvec2(1, 0), glm::dvec2(1, 1), glm::dvec2(0, 1) };
    glm::dvec3 H(0.0);
    glm::dvec3 Hq(0.0);
    const bool built =
      vtkHatching::TriangleTCoordMetric(p, st, H) && vtkHatching::TriangleTCoordMetric(q, stq, Hq);
    const glm::vec4 identity(1, 0, 0, 1);
    const glm::vec4 turned(0, 1, -1, 0); // the pattern turned by 90 degrees
    const float axes = vtkHatching::OctaveAxes(glm::vec3(H), identity);
    const float axesTurned = vtkHatching::OctaveAxes(glm::vec3(H), turned);
    std::cout << "per-vertex measure: " << axes << " (turned pattern " << axesTurned << ")\n";
    ok &= Check(built && std::abs(axes - 2.0f) < 1e-5f && std::abs(axesTurned + 2.0f) < 1e-5f &&
        glm::length(H - Hq) < 1e-12,
      "a mesh triangle 4x wider than its coordinates: measure 2 (the stretched case's extra "
      "octaves along s), -2 for the pattern turned by 90 degrees, the same on both triangles");
    const glm::dvec3 flat[3] = { glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(2, 0, 0) };
    const glm::dvec2 same[3] = { glm::dvec2(0.5, 0.5), glm::dvec2(0.5, 0.5), glm::dvec2(0.5, 0.5) };
    ok &= Check(!vtkHatching::TriangleTCoordMetric(flat, st, H) &&
        !vtkHatching::TriangleTCoordMetric(p, same, H),
      "a triangle without area, or whose coordinates do not change, has no measure");
  }
  // The built-in map on curvature coordinates (rows along their axes, each direction at
  // its own axis's octave): the quad's coordinates given as the curvature array, square
  // and 4x wider, two zooms: the GPU's mean ink within 0.05 of 1 - I.
  {
    style->SetStrokeMapConnection(nullptr);
    style->SetModeToStrokeMap();
    style->SetThreshold(vtkHatchingStyle::Antialiased);
    style->SetAngle(0.0);
    style->SetCoordinateModeToCurvatureAligned();
    for (const double stretch : { 1.0, 4.0 })
    {
      plane->SetOrigin(-0.5 * stretch, -0.5, 0.0);
      plane->SetPoint1(0.5 * stretch, -0.5, 0.0);
      plane->SetPoint2(-0.5 * stretch, 0.5, 0.0);
      plane->Update();
      vtkNew<vtkPolyData> quad;
      quad->DeepCopy(plane->GetOutput());
      vtkNew<vtkFloatArray> coordinates;
      coordinates->DeepCopy(quad->GetPointData()->GetTCoords());
      coordinates->SetName("CurvatureStrokeCoordinates");
      quad->GetPointData()->SetTCoords(nullptr);
      quad->GetPointData()->AddArray(coordinates);
      scene.Mapper->SetInputData(quad);
      double toneError = 0.0;
      for (double parallelScale : { 0.4, 0.13 })
      {
        vtkHatchingTest::LookAtQuad(scene.Renderer, parallelScale);
        for (int i = 2; i <= 8; i += 2)
        {
          const double I = i / 10.0;
          scene.Actor->GetProperty()->SetColor(I, I, I);
          scene.Window->Render();
          const double gpu = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
          toneError = std::max(toneError, std::abs(gpu - (1.0 - I)));
        }
      }
      std::ostringstream tone;
      tone << "built-in stroke map on curvature coordinates, stretched " << stretch
           << "x: GPU ink within 0.05 of 1 - I (max difference " << toneError << ")";
      ok &= Check(toneError < 0.05 &&
          scene.Mapper->GetUsedCoordinateMode() == vtkHatchingStyle::CurvatureAligned,
        tone.str());
    }
    style->SetCoordinateModeToTextureCoordinates();
    scene.Mapper->SetInputConnection(plane->GetOutputPort());
  }
  ok &= Check(apart, "the octave mirror differs from the plain one somewhere by > 0.03");
  return ok ? 0 : 1;
}
