// SPDX-License-Identifier: BSD-3-Clause
// Vector export (vtkHatchingVectorExporter) is faithful, small and quick.
//
// Each view is rendered, written as SVG and as PDF, the files rasterized at the window's
// size (rsvg-convert, pdftoppm) and compared with the window's own picture: the ink
// (1 - luminance > 0.5) intersection over union is at least 0.9 and the mean ink
// differs by at most 0.02. Views: a lit sphere (texture coordinates) in each mode,
// halftone (line screen) and stroke map, at 400 x 400; the Stanford bunny (glmark2-data,
// triplanar strokes, the style's defaults: strokes about a pixel wide, the case where
// the outlines must hold each pixel's coverage) at 800 x 800, whose SVG is at most
// 2,000,000 bytes and written in at most
// 1 s (the quickest of three writes; another bound in VTKHATCHING_VECTOR_SECONDS, for
// a sanitizer build). The
// bunny is skipped with a message when glmark2-data is missing; the test reports
// skipped (125) without rsvg-convert or pdftoppm.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkHatchingVectorTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPolyDataNormals.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

int TestHatchingVectorExporter(int argc, char* argv[])
{
  if (!vtkHatchingVectorTest::HaveRasterizers())
  {
    std::cout << "skipped: rsvg-convert or pdftoppm not found (apt-get install librsvg2-bin "
                 "poppler-utils)"
              << std::endl;
    return 125;
  }
  bool ok = true;
  vtkNew<vtkHatchingVectorExporter> exporter;

  // a lit sphere in each mode
  auto sphere = vtkHatchingTest::MakeSphere();
  for (const bool strokeMap : { false, true })
  {
    vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 400, 400);
    vtkHatchingStyle* style = scene.Mapper->GetStyle();
    if (strokeMap)
    {
      style->SetModeToStrokeMap();
    }
    else
    {
      style->SetModeToHalftone();
      style->SetScreenToLine();
    }
    const std::string name = strokeMap ? "vector-sphere-strokemap" : "vector-sphere-halftone";
    ok &= vtkHatchingVectorTest::Faithful(exporter, scene.Window, name + ".svg", argc, argv);
    ok &= vtkHatchingVectorTest::Faithful(exporter, scene.Window, name + ".pdf", argc, argv);
  }

  // the bunny at 800 x 800
  const std::string bunny = "/usr/share/glmark2/models/bunny.obj";
  if (!std::ifstream(bunny).good())
  {
    std::cout << "bunny not checked: " << bunny << " not found (apt-get install glmark2-data)"
              << std::endl;
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(bunny.c_str());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SplittingOff();
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(normals->GetOutputPort(), 800, 800);
  scene.Mapper->GetStyle()->SetCoordinateModeToObjectSpace();
  // the whole bunny (MakeScene zooms 1.5)
  scene.Renderer->GetActiveCamera()->Zoom(1.3 / 1.5);
  vtkHatchingVectorTest::Result svg, again;
  ok &=
    vtkHatchingVectorTest::Faithful(exporter, scene.Window, "vector-bunny.svg", argc, argv, &svg);
  // the quickest of three writes (the first compiles the coverage shader; the machine
  // may be shared)
  for (int repeat = 0; repeat < 2; ++repeat)
  {
    vtkHatchingVectorTest::Faithful(exporter, scene.Window, "vector-bunny.svg", argc, argv, &again);
    svg.Seconds = std::min(svg.Seconds, again.Seconds);
  }
  const char* limit = std::getenv("VTKHATCHING_VECTOR_SECONDS");
  const double seconds = limit ? std::atof(limit) : 1.0;
  ok &= Check(svg.Bytes <= 2000000, "the bunny's SVG has " + Num(svg.Bytes) + " bytes, <= 2 MB");
  ok &= Check(svg.Seconds <= seconds,
    "the bunny's SVG is written in " + Num(svg.Seconds) + " s, <= " + Num(seconds) + " s");
  ok &= vtkHatchingVectorTest::Faithful(exporter, scene.Window, "vector-bunny.pdf", argc, argv);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
