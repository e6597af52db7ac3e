// SPDX-License-Identifier: BSD-3-Clause
// Writes the small input files the vtkhatch tests read, one per supported file type,
// and a few broken ones, into the folder given:
//
//   vtkhatchTestData <folder>
//
// Surfaces: a sphere (with a point array "Height") as .vtp, legacy .vtk, .ply, .stl,
// .obj (PLY and STL also as text), an ellipsoid (.vtp), a torus (.vtp: ring in the xy
// plane, no texture coordinates, lines of curvature known; of triangles and of quads); a
// block of voxels as .vtu; volumes: a sampled sphere distance field as .vti, .nii,
// .nii.gz and a legacy .vtk image, and a scan-like ball with outlier voxels
// (scan-outliers.nii.gz). Broken: garbage bytes, an empty file, a text file named .nii,
// polydata with lines only.
#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataSetWriter.h"
#include "vtkDoubleArray.h"
#include "vtkElevationFilter.h"
#include "vtkImageData.h"
#include "vtkImageShiftScale.h"
#include "vtkLineSource.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNIFTIImageWriter.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkSampleFunction.h"
#include "vtkSphere.h"
#include "vtkSphereSource.h"
#include "vtkThreshold.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
bool Check(bool ok, const std::string& file)
{
  if (!ok)
  {
    std::cerr << "vtkhatchTestData: could not write " << file << std::endl;
  }
  return ok;
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: vtkhatchTestData <folder>" << std::endl;
    return 2;
  }
  const std::string dir = std::string(argv[1]) + "/";
  bool ok = true;

  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->SetRadius(1.0);
  vtkNew<vtkElevationFilter> height; // point array "Height" for --tone-array
  height->SetInputConnection(sphere->GetOutputPort());
  height->SetLowPoint(0, -1, 0);
  height->SetHighPoint(0, 1, 0);
  height->Update();
  vtkPolyData* surface = vtkPolyData::SafeDownCast(height->GetOutput());
  surface->GetPointData()->GetScalars()->SetName("Height");

  // a cell array too: the tone needs point arrays
  vtkNew<vtkDoubleArray> cellValues;
  cellValues->SetName("CellValue");
  cellValues->SetNumberOfTuples(surface->GetNumberOfCells());
  cellValues->Fill(1.0);
  surface->GetCellData()->AddArray(cellValues);

  vtkNew<vtkXMLPolyDataWriter> vtp;
  vtp->SetInputData(surface);
  vtp->SetFileName((dir + "sphere.vtp").c_str());
  ok &= Check(vtp->Write() == 1, "sphere.vtp");

  vtkNew<vtkPolyDataWriter> legacy;
  legacy->SetInputData(surface);
  legacy->SetFileName((dir + "sphere.vtk").c_str());
  ok &= Check(legacy->Write() == 1, "sphere.vtk");

  vtkNew<vtkPLYWriter> ply;
  ply->SetInputData(surface);
  ply->SetFileName((dir + "sphere.ply").c_str());
  ok &= Check(ply->Write() == 1, "sphere.ply");
  // the text forms of PLY and STL too (the fuzzed-input test breaks both parsers)
  ply->SetFileTypeToASCII();
  ply->SetFileName((dir + "sphere-ascii.ply").c_str());
  ok &= Check(ply->Write() == 1, "sphere-ascii.ply");

  vtkNew<vtkSTLWriter> stl;
  stl->SetInputData(surface);
  stl->SetFileTypeToBinary();
  stl->SetFileName((dir + "sphere.stl").c_str());
  ok &= Check(stl->Write() == 1, "sphere.stl");
  stl->SetFileTypeToASCII();
  stl->SetFileName((dir + "sphere-ascii.stl").c_str());
  ok &= Check(stl->Write() == 1, "sphere-ascii.stl");

  vtkNew<vtkOBJWriter> obj;
  obj->SetInputData(surface);
  obj->SetFileName((dir + "sphere.obj").c_str());
  ok &= Check(obj->Write() == 1, "sphere.obj");

  // an ellipsoid with semi-axes 0.9 (x), 0.3 (y), 0.6 (z): wide seen from +z, tall seen
  // from -x, for the view tests
  vtkNew<vtkTransform> squash;
  squash->Scale(0.9, 0.3, 0.6);
  vtkNew<vtkTransformFilter> ellipsoid;
  ellipsoid->SetInputConnection(sphere->GetOutputPort());
  ellipsoid->SetTransform(squash);
  vtkNew<vtkXMLPolyDataWriter> ellipsoidWriter;
  ellipsoidWriter->SetInputConnection(ellipsoid->GetOutputPort());
  ellipsoidWriter->SetFileName((dir + "ellipsoid.vtp").c_str());
  ok &= Check(ellipsoidWriter->Write() == 1, "ellipsoid.vtp");

  // a torus (ring radius 1, tube 0.4) around the z axis, triangles, seams merged, no
  // texture coordinates: seen from +z, its lines of maximum curvature (around the tube)
  // run radially from the centre of the picture
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  vtkNew<vtkParametricFunctionSource> torusSource;
  torusSource->SetParametricFunction(torus);
  torusSource->SetUResolution(160);
  torusSource->SetVResolution(64);
  torusSource->SetScalarModeToNone();
  torusSource->GenerateTextureCoordinatesOff();
  torusSource->GenerateNormalsOff();
  vtkNew<vtkCleanPolyData> torusSeams;
  torusSeams->SetInputConnection(torusSource->GetOutputPort());
  torusSeams->SetTolerance(1e-9);
  torusSeams->ConvertPolysToLinesOff();
  torusSeams->ConvertLinesToPointsOff();
  vtkNew<vtkXMLPolyDataWriter> torusWriter;
  torusWriter->SetInputConnection(torusSeams->GetOutputPort());
  torusWriter->SetFileName((dir + "torus.vtp").c_str());
  ok &= Check(torusWriter->Write() == 1, "torus.vtp");

  // the same torus made of quads (a plane's grid wrapped around it, seams merged, its
  // texture coordinates dropped): vtkhatch triangulates it for the default strokes
  vtkNew<vtkPlaneSource> sheet;
  sheet->SetResolution(160, 64);
  sheet->Update();
  vtkNew<vtkPolyData> quads;
  quads->DeepCopy(sheet->GetOutput());
  quads->GetPointData()->SetTCoords(nullptr);
  quads->GetPointData()->SetNormals(nullptr);
  vtkPoints* points = quads->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p); // x, y in [-0.5, 0.5]: around the ring, around the tube
    const double ring = 2.0 * vtkMath::Pi() * (p[0] + 0.5);
    const double tube = 2.0 * vtkMath::Pi() * (p[1] + 0.5);
    const double r = 1.0 + 0.4 * std::cos(tube);
    points->SetPoint(i, r * std::cos(ring), r * std::sin(ring), 0.4 * std::sin(tube));
  }
  vtkNew<vtkCleanPolyData> quadSeams;
  quadSeams->SetInputData(quads);
  quadSeams->SetTolerance(1e-9);
  quadSeams->ConvertPolysToLinesOff();
  quadSeams->ConvertLinesToPointsOff();
  vtkNew<vtkXMLPolyDataWriter> quadWriter;
  quadWriter->SetInputConnection(quadSeams->GetOutputPort());
  quadWriter->SetFileName((dir + "torus-quads.vtp").c_str());
  ok &= Check(quadWriter->Write() == 1, "torus-quads.vtp");

  // a volume: signed distance to a sphere of radius 0.7, sampled on 32^3 points
  vtkNew<vtkSphere> ball;
  ball->SetRadius(0.7);
  vtkNew<vtkSampleFunction> sample;
  sample->SetImplicitFunction(ball);
  sample->SetModelBounds(-1, 1, -1, 1, -1, 1);
  sample->SetSampleDimensions(32, 32, 32);
  sample->ComputeNormalsOff();
  // to 0..255 bytes, as scanners write them: value 128 lies near radius 0.7
  vtkNew<vtkImageShiftScale> bytes;
  bytes->SetInputConnection(sample->GetOutputPort());
  bytes->SetShift(0.5);
  bytes->SetScale(255.0 / 1.5);
  bytes->SetOutputScalarTypeToUnsignedChar();
  bytes->ClampOverflowOn();
  bytes->Update();

  vtkNew<vtkXMLImageDataWriter> vti;
  vti->SetInputConnection(bytes->GetOutputPort());
  vti->SetFileName((dir + "ball.vti").c_str());
  ok &= Check(vti->Write() == 1, "ball.vti");

  for (const char* name : { "ball.nii", "ball.nii.gz" })
  {
    vtkNew<vtkNIFTIImageWriter> nii;
    nii->SetInputConnection(bytes->GetOutputPort());
    nii->SetFileName((dir + name).c_str());
    nii->Write();
    ok &= Check(nii->GetErrorCode() == 0, name);
  }

  // the same volume with a second point array, "Ramp" (x), for tone from data
  vtkNew<vtkImageData> withRamp;
  withRamp->DeepCopy(bytes->GetOutput());
  vtkNew<vtkDoubleArray> ramp;
  ramp->SetName("Ramp");
  ramp->SetNumberOfTuples(withRamp->GetNumberOfPoints());
  for (vtkIdType i = 0; i < withRamp->GetNumberOfPoints(); ++i)
  {
    ramp->SetValue(i, withRamp->GetPoint(i)[0]);
  }
  withRamp->GetPointData()->AddArray(ramp);
  vtkNew<vtkXMLImageDataWriter> vtiRamp;
  vtiRamp->SetInputData(withRamp);
  vtiRamp->SetFileName((dir + "ball-ramp.vti").c_str());
  ok &= Check(vtiRamp->Write() == 1, "ball-ramp.vti");

  // a scan-like volume whose range is stretched by a few outlier voxels: zero padding
  // around a head-like ball (a bright shell of radius 0.75 to 0.85 at 150, a dark gap at
  // 40, a core of radius 0.7 at 100, each with a little noise), and five hot voxels at
  // 32000 and three cold ones at -32000 in the padding. The middle of its range, 0, is
  // the padding itself; the object lies between 40 and 150.
  {
    const int n = 48;
    vtkNew<vtkImageData> scan;
    scan->SetDimensions(n, n, n);
    scan->SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1));
    scan->SetOrigin(-1.0, -1.0, -1.0);
    scan->AllocateScalars(VTK_SHORT, 1);
    auto voxels = static_cast<short*>(scan->GetScalarPointer());
    vtkNew<vtkMinimalStandardRandomSequence> noise;
    noise->SetSeed(7);
    for (vtkIdType i = 0; i < scan->GetNumberOfPoints(); ++i)
    {
      double p[3];
      scan->GetPoint(i, p);
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      noise->Next();
      const double jitter = 16.0 * (noise->GetValue() - 0.5);
      const double value = r > 0.85 ? 0.0
        : r > 0.75                  ? 150.0 + jitter
        : r > 0.7                   ? 40.0 + jitter
                                    : 100.0 + jitter;
      voxels[i] = static_cast<short>(std::lround(value));
    }
    const int hot[5][3] = { { 1, 1, 1 }, { 46, 2, 3 }, { 2, 45, 44 }, { 44, 44, 2 }, { 3, 40, 1 } };
    for (const auto& h : hot)
    {
      *static_cast<short*>(scan->GetScalarPointer(h[0], h[1], h[2])) = 32000;
    }
    const int cold[3][3] = { { 45, 45, 45 }, { 1, 46, 2 }, { 46, 1, 46 } };
    for (const auto& c : cold)
    {
      *static_cast<short*>(scan->GetScalarPointer(c[0], c[1], c[2])) = -32000;
    }
    vtkNew<vtkNIFTIImageWriter> nii;
    nii->SetInputData(scan);
    nii->SetFileName((dir + "scan-outliers.nii.gz").c_str());
    nii->Write();
    ok &= Check(nii->GetErrorCode() == 0, "scan-outliers.nii.gz");
  }

  vtkNew<vtkDataSetWriter> legacyImage;
  legacyImage->SetInputConnection(bytes->GetOutputPort());
  legacyImage->SetFileName((dir + "ball-image.vtk").c_str());
  ok &= Check(legacyImage->Write() == 1, "ball-image.vtk");

  // volumetric cells: the voxels inside the ball, as an unstructured grid
  vtkNew<vtkThreshold> inside;
  inside->SetInputConnection(sample->GetOutputPort());
  inside->SetLowerThreshold(-10.0);
  inside->SetUpperThreshold(0.0);
  inside->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  vtkNew<vtkAppendFilter> grid;
  grid->SetInputConnection(inside->GetOutputPort());
  vtkNew<vtkXMLUnstructuredGridWriter> vtu;
  vtu->SetInputConnection(grid->GetOutputPort());
  vtu->SetFileName((dir + "ball.vtu").c_str());
  ok &= Check(vtu->Write() == 1, "ball.vtu");

  // polydata with lines only: nothing to hatch
  vtkNew<vtkLineSource> line;
  vtkNew<vtkXMLPolyDataWriter> lines;
  lines->SetInputConnection(line->GetOutputPort());
  lines->SetFileName((dir + "lines.vtp").c_str());
  ok &= Check(lines->Write() == 1, "lines.vtp");

  // a binary STL of two small triangles 1e30 apart: fitting both into view leaves each
  // far below a pixel, nothing to see
  {
    std::ofstream far(dir + "far.stl", std::ios::binary);
    const std::string header(80, ' ');
    far.write(header.data(), 80);
    const unsigned int count = 2;
    far.write(reinterpret_cast<const char*>(&count), 4);
    const float triangles[2][12] = { { 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0 },
      { 0, 0, 1, 1e30f, 1e30f, 0, 1.000001e30f, 1e30f, 0, 1e30f, 1.000001e30f, 0 } };
    for (const auto& t : triangles)
    {
      far.write(reinterpret_cast<const char*>(t), sizeof(t));
      const unsigned short attributes = 0;
      far.write(reinterpret_cast<const char*>(&attributes), 2);
    }
  }

  // broken files
  {
    std::ofstream garbage(dir + "garbage.vtp", std::ios::binary);
    for (int i = 0; i < 4096; ++i)
    {
      garbage.put(static_cast<char>((i * 7919) % 251));
    }
  }
  {
    std::ofstream truncated(dir + "truncated.vtp");
    truncated << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n"
              << "<PolyData><Piece NumberOfPoints=\"3\" NumberOfPolys=\"1\">\n";
  }
  {
    std::ofstream text(dir + "text.nii");
    text << "this is a text file, not a NIfTI image\n";
  }
  {
    std::ofstream empty(dir + "empty.stl");
  }
  {
    std::ofstream picture(dir + "picture.png", std::ios::binary);
    picture << "\x89PNG\r\n\x1a\n";
  }
  {
    std::ofstream text(dir + "text.stl");
    text << "this is not an stl file\n";
  }
  {
    std::ofstream text(dir + "text.ply");
    text << "not a ply file\n";
  }
  if (ok)
  {
    std::cout << "vtkhatchTestData: wrote the test inputs into " << dir << std::endl;
  }
  return ok ? 0 : 1;
}
