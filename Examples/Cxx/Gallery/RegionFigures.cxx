// SPDX-License-Identifier: BSD-3-Clause
// Gallery figures of the region patterns (vtkHatchingRegionTable):
// - regions-section.png: a synthetic geological cross-section, an unstructured
//   triangle mesh (Delaunay of random points) with a material id per cell, drawn from
//   above as a black-and-white figure with ink borders and its legend;
// - regions-sphere.png: a lit sphere whose latitude bands are regions, in object
//   space: the light still sets the stroke width inside each band (one band uses the
//   style's default cross-hatching stroke map).
#include "RegionFigures.h"

#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingRegionBorders.h"
#include "vtkHatchingRegionLegendSource.h"
#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCoordinate.h"
#include "vtkDelaunay2D.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"
#ifdef VTKHATCHING_GALLERY_LABELS
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#endif

#include <cmath>
#include <iostream>

namespace
{
enum Material
{
  Water = 1,
  Sand,
  Shale,
  Limestone,
  Sandstone,
  Salt,
  Basement
};

// the material at (x, y) of a 4 x 2 section: layers bent over a salt dome, cut by a
// fault, under the sea on the right
int MaterialAt(double x, double y)
{
  const double dome = 0.55 * std::exp(-std::pow((x - 2.7) / 0.45, 2.0));
  // the fault: a line from (1.2, 0) to (1.6, 2); right of it the layers drop by 0.18
  const double drop = x > 1.2 + 0.2 * y ? -0.18 : 0.0;
  const double bend = 0.08 * std::sin(1.7 * x) + dome + drop;
  if (y > 1.82 - 0.12 * x && x > 2.0 && y > 1.55)
  {
    return Water;
  }
  if ((x - 2.7) * (x - 2.7) / (0.32 * 0.32) + (y - 0.55) * (y - 0.55) / (0.9 * 0.9) < 1.0 &&
    y < 1.25)
  {
    return Salt;
  }
  if (y > 1.55 + bend * 0.4)
  {
    return Sand;
  }
  if (y > 1.15 + bend)
  {
    return Shale;
  }
  if (y > 0.8 + bend)
  {
    return Limestone;
  }
  if (y > 0.4 + bend)
  {
    return Sandstone;
  }
  return Basement;
}

vtkSmartPointer<vtkPolyData> MakeSection()
{
  // an unstructured mesh, as a simulation writes it: random points, Delaunay triangles
  vtkNew<vtkPoints> points;
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  for (int i = 0; i <= 40; ++i) // the frame
  {
    points->InsertNextPoint(0.1 * i, 0.0, 0.0);
    points->InsertNextPoint(0.1 * i, 2.0, 0.0);
    if (i > 0 && i < 20)
    {
      points->InsertNextPoint(0.0, 0.1 * i, 0.0);
      points->InsertNextPoint(4.0, 0.1 * i, 0.0);
    }
  }
  for (int i = 0; i < 16000; ++i)
  {
    const double x = 0.01 + 3.98 * random->GetValue();
    random->Next();
    const double y = 0.01 + 1.98 * random->GetValue();
    random->Next();
    points->InsertNextPoint(x, y, 0.0);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  auto section = vtkSmartPointer<vtkPolyData>::New();
  section->DeepCopy(delaunay->GetOutput());
  vtkNew<vtkIntArray> material;
  material->SetName("material");
  for (vtkIdType c = 0; c < section->GetNumberOfCells(); ++c)
  {
    // the centroid of the triangle
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    section->GetCellPoints(c, n, ids);
    double cx = 0.0;
    double cy = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      cx += section->GetPoint(ids[k])[0] / n;
      cy += section->GetPoint(ids[k])[1] / n;
    }
    material->InsertNextValue(MaterialAt(cx, cy));
  }
  section->GetCellData()->AddArray(material);
  // flat, facing the viewer: one normal for all
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < section->GetNumberOfPoints(); ++i)
  {
    normals->InsertNextTuple3(0.0, 0.0, 1.0);
  }
  section->GetPointData()->SetNormals(normals);
  return section;
}

vtkSmartPointer<vtkActor> MakeBorders(vtkPolyData* input, const char* array)
{
  vtkNew<vtkHatchingRegionBorders> borders;
  borders->SetInputData(input);
  borders->SetArrayName(array);
  borders->BoundaryEdgesOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(borders->GetOutputPort());
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0.0, -66000.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetLineWidth(1.5);
  return actor;
}

void Write(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  std::cout << "wrote " << path << std::endl;
}

void RenderSection(const std::string& folder)
{
  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("material");
  table->SetRegion(Water, vtkHatchingRegionTable::Blank, 0.0, 1.0, 1.0, "sea water");
  table->SetRegion(Sand, vtkHatchingRegionTable::Stipple, 0.0, 1.0, 0.75, "sand");
  table->SetRegion(Shale, vtkHatchingRegionTable::Lines, 0.0, 0.75, 0.55, "shale");
  table->SetRegion(Limestone, vtkHatchingRegionTable::CrossHatch, 0.0, 1.25, 0.5, "limestone");
  table->SetRegion(Sandstone, vtkHatchingRegionTable::Dots, 0.0, 0.9, 0.65, "sandstone");
  table->SetRegion(Salt, vtkHatchingRegionTable::Lines, 45.0, 1.0, 0.7, "salt");
  table->SetRegion(Basement, vtkHatchingRegionTable::CrossHatch, 45.0, 1.0, 0.25, "basement");

  vtkNew<vtkHatchingStyle> style;
  style->SetCoordinateModeToObjectSpace();
  // one unit for the section and the legend: an 8-unit line period spans 0.04, about
  // 6 pixels in this 900-pixel-wide figure
  style->SetObjectUnit(0.005);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);

  auto section = MakeSection();
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  mapper->SetInputData(section);
  mapper->SetStyle(style);
  mapper->SetRegionTable(table);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  renderer->AddActor(MakeBorders(section, "material"));

  // the legend: swatches right of the section, hatched by the same style and table
  vtkNew<vtkHatchingRegionLegendSource> legend;
  legend->SetRegionTable(table);
  legend->SetOrigin(4.25, 1.95, 0.0);
  legend->SetSwatchSize(0.36, 0.2);
  legend->SetGap(0.07);
  legend->Update();
  vtkNew<vtkHatchingPolyDataMapper> legendMapper;
  legendMapper->SetInputConnection(legend->GetOutputPort());
  legendMapper->SetStyle(style);
  legendMapper->SetRegionTable(table);
  vtkNew<vtkActor> legendActor;
  legendActor->SetMapper(legendMapper);
  renderer->AddActor(legendActor);
  renderer->AddActor(MakeBorders(legend->GetOutput(), "material"));
#ifdef VTKHATCHING_GALLERY_LABELS
  for (int i = 0; i < table->GetNumberOfRegions(); ++i)
  {
    double p[3];
    legend->GetLabelPosition(i, p);
    vtkNew<vtkTextActor> label;
    label->SetInput(table->GetRegionLabel(i));
    label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    label->GetPositionCoordinate()->SetValue(p[0] - 0.05, p[1], p[2]);
    label->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
    label->GetTextProperty()->SetFontSize(16);
    label->GetTextProperty()->SetFontFamilyToTimes();
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    renderer->AddViewProp(label);
  }
#endif

  // from above, the whole figure
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(2.62, 1.0, 0.0);
  camera->SetPosition(2.62, 1.0, 10.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(1.1);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(900, 360);
  window->AddRenderer(renderer);
  window->Render();
  Write(window, folder + "/regions-section.png");
}

void RenderSphere(const std::string& folder)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(160);
  sphere->SetPhiResolution(80);
  sphere->Update();
  vtkNew<vtkPolyData> banded;
  banded->DeepCopy(sphere->GetOutput());
  // latitude bands of 30 degrees, ids 0..5 from the south pole
  vtkNew<vtkIntArray> band;
  band->SetName("band");
  for (vtkIdType c = 0; c < banded->GetNumberOfCells(); ++c)
  {
    double b[6];
    banded->GetCellBounds(c, b);
    const double z = 0.5 * (b[4] + b[5]) / 0.5;
    const double latitude = std::asin(std::max(-1.0, std::min(1.0, z))) * 180.0 / M_PI;
    band->InsertNextValue(std::min(5, static_cast<int>((latitude + 90.0) / 30.0)));
  }
  banded->GetCellData()->AddArray(band);

  vtkNew<vtkHatchingRegionTable> table;
  table->SetArrayName("band");
  // intensity 1: the light alone sets the tone, each band its own pattern
  table->SetRegion(0, vtkHatchingRegionTable::CrossHatch, 0.0, 1.0, 1.0);
  table->SetRegion(1, vtkHatchingRegionTable::Lines, 45.0, 1.0, 1.0);
  table->SetRegion(2, vtkHatchingRegionTable::Dots, 0.0, 1.0, 1.0);
  table->SetRegion(3, vtkHatchingRegionTable::Lines, -45.0, 1.0, 1.0);
  table->SetRegion(4, vtkHatchingRegionTable::StrokeMap, 0.0, 1.0, 1.0);
  table->SetRegion(5, vtkHatchingRegionTable::Lines, 0.0, 1.0, 1.0);
  vtkNew<vtkHatchingPolyDataMapper> mapper;
  mapper->SetInputData(banded);
  mapper->SetRegionTable(table);
  mapper->GetStyle()->SetCoordinateModeToObjectSpace();
  mapper->GetStyle()->SetStrokeScale(1.5);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->RotateX(-70.0);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);
  vtkNew<vtkLight> light;
  light->SetLightTypeToCameraLight();
  light->SetPosition(-1.0, 1.0, 1.0);
  light->SetFocalPoint(0.0, 0.0, 0.0);
  renderer->AddLight(light);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  window->Render();
  Write(window, folder + "/regions-sphere.png");
}
}

void RenderRegionFigures(const std::string& folder)
{
  RenderSection(folder);
  RenderSphere(folder);
}
