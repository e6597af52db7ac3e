// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingTestUtilities.h"

#include "vtkHatchingPolyDataMapper.h"

#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkHardwareSelector.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkImageShrink3D.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkTestUtilities.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace vtkHatchingTest
{
//------------------------------------------------------------------------------
Scene MakeScene(vtkAlgorithmOutput* input, int width, int height)
{
  Scene scene;
  scene.Window = vtkSmartPointer<vtkRenderWindow>::New();
  scene.Window->SetMultiSamples(0);
  scene.Window->SetSize(width, height);
  scene.Renderer = vtkSmartPointer<vtkRenderer>::New();
  scene.Renderer->SetBackground(1.0, 1.0, 1.0);
  scene.Window->AddRenderer(scene.Renderer);
  scene.Mapper = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
  if (input)
  {
    scene.Mapper->SetInputConnection(input);
  }
  scene.Actor = vtkSmartPointer<vtkActor>::New();
  scene.Actor->SetMapper(scene.Mapper);
  scene.Renderer->AddActor(scene.Actor);
  if (input)
  {
    scene.Renderer->ResetCamera();
    scene.Renderer->GetActiveCamera()->Zoom(1.5);
  }
  return scene;
}

//------------------------------------------------------------------------------
void LookAtQuad(vtkRenderer* renderer, double parallelScale)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(parallelScale);
  renderer->ResetCameraClippingRange();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkAlgorithm> MakeSphere(int resolution)
{
  // a textured sphere duplicates the seam's points, so u runs 0..1 without a jump;
  // its poles lie on z: turn them to y, so the camera sees the sphere from the side
  vtkNew<vtkTexturedSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution / 2);
  vtkNew<vtkTransform> turn;
  turn->RotateX(-90.0);
  turn->RotateZ(-90.0);
  auto transform = vtkSmartPointer<vtkTransformFilter>::New();
  transform->SetInputConnection(sphere->GetOutputPort());
  transform->SetTransform(turn);
  return transform;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkAlgorithm> MakeTorus()
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  auto source = vtkSmartPointer<vtkParametricFunctionSource>::New();
  source->SetParametricFunction(torus);
  source->SetUResolution(120);
  source->SetVResolution(48);
  source->SetScalarModeToNone();
  source->GenerateTextureCoordinatesOn();
  return source;
}

//------------------------------------------------------------------------------
std::string FindBrain()
{
  const char* env = std::getenv("VTKHATCHING_MRICRON_DIR");
  const std::string dir = env ? env : "/usr/share/mricron/templates";
  const std::string path = dir + "/ch2bet.nii.gz";
  return std::ifstream(path).good() ? path : std::string();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> ReadBrain()
{
  const std::string path = FindBrain();
  if (path.empty())
  {
    std::cout << "skipped: ch2bet.nii.gz not found (apt-get install mricron-data, or set "
                 "VTKHATCHING_MRICRON_DIR)"
              << std::endl;
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> MakeBrainSurface(vtkImageData* volume, int shrink)
{
  double range[2];
  volume->GetScalarRange(range);
  vtkNew<vtkImageShrink3D> smaller;
  smaller->SetInputData(volume);
  smaller->SetShrinkFactors(shrink, shrink, shrink);
  smaller->AveragingOn();
  vtkNew<vtkFlyingEdges3D> iso;
  iso->SetInputConnection(smaller->GetOutputPort());
  iso->SetValue(0, range[0] + 0.25 * (range[1] - range[0]));
  iso->ComputeNormalsOff();
  iso->ComputeGradientsOff();
  iso->ComputeScalarsOff();
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(iso->GetOutputPort());
  smooth->SetNumberOfIterations(30);
  smooth->SetPassBand(0.02);
  smooth->NormalizeCoordinatesOn();
  smooth->BoundarySmoothingOff();
  smooth->NonManifoldSmoothingOn();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(smooth->GetOutputPort());
  normals->SplittingOff();
  normals->ConsistencyOn();
  normals->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(normals->GetOutput());
  return surface;
}

//------------------------------------------------------------------------------
SeamMeasure SeamJumps(
  vtkPolyData* output, vtkIdType inputPoints, const char* name, double period, double tolerance)
{
  SeamMeasure m;
  vtkDataArray* uv = output->GetPointData()->GetArray(name);
  vtkCellArray* polys = output->GetPolys();
  if (!uv || uv->GetNumberOfComponents() != 2 || !polys || !(period > 0.0))
  {
    m.Off = -1;
    return m;
  }
  // each point's input point, by position
  const vtkIdType n = output->GetNumberOfPoints();
  std::map<std::array<double, 3>, vtkIdType> byPosition;
  std::vector<vtkIdType> canonical(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    std::array<double, 3> p;
    output->GetPoint(i, p.data());
    if (i < inputPoints)
    {
      byPosition.emplace(p, i);
      canonical[i] = i;
    }
    else
    {
      auto it = byPosition.find(p);
      canonical[i] = it != byPosition.end() ? it->second : i;
    }
  }
  // the triangles around each edge of the input mesh: (triangle, point ids of the edge)
  struct Side
  {
    vtkIdType Triangle;
    vtkIdType Lo, Hi; // output ids at the ends with the smaller and larger input id
  };
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<Side>> edges;
  std::vector<std::array<vtkIdType, 3>> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    const vtkIdType t = static_cast<vtkIdType>(triangles.size());
    triangles.push_back({ { ids->GetId(0), ids->GetId(1), ids->GetId(2) } });
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType a = ids->GetId(k);
      vtkIdType b = ids->GetId((k + 1) % 3);
      if (canonical[a] > canonical[b])
      {
        std::swap(a, b);
      }
      edges[{ canonical[a], canonical[b] }].push_back({ t, a, b });
    }
  }
  // the gradients of u and v on a triangle
  auto gradients = [&](vtkIdType t, double gu[3], double gv[3])
  {
    double p[3][3], c[3][2];
    for (int k = 0; k < 3; ++k)
    {
      output->GetPoint(triangles[t][k], p[k]);
      uv->GetTuple(triangles[t][k], c[k]);
    }
    double e1[3], e2[3];
    for (int j = 0; j < 3; ++j)
    {
      e1[j] = p[1][j] - p[0][j];
      e2[j] = p[2][j] - p[0][j];
    }
    // G = a e1 + b e2 with G . e1 = du1, G . e2 = du2
    const double g11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
    const double g12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2];
    const double g22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    const double det = g11 * g22 - g12 * g12;
    for (int f = 0; f < 2; ++f)
    {
      const double d1 = c[1][f] - c[0][f];
      const double d2 = c[2][f] - c[0][f];
      const double a = det > 0.0 ? (g22 * d1 - g12 * d2) / det : 0.0;
      const double b = det > 0.0 ? (g11 * d2 - g12 * d1) / det : 0.0;
      double* g = f == 0 ? gu : gv;
      for (int j = 0; j < 3; ++j)
      {
        g[j] = a * e1[j] + b * e2[j];
      }
    }
  };
  auto offPeriod = [&](double c)
  {
    const double x = c / period;
    return std::fabs(x - std::floor(x + 0.5));
  };
  for (const auto& entry : edges)
  {
    const std::vector<Side>& sides = entry.second;
    if (sides.size() != 2 || (sides[0].Lo == sides[1].Lo && sides[0].Hi == sides[1].Hi))
    {
      continue; // a boundary, or an edge that is not cut
    }
    ++m.Edges;
    double gu[2][3], gv[2][3];
    gradients(sides[0].Triangle, gu[0], gv[0]);
    gradients(sides[1].Triangle, gu[1], gv[1]);
    double agree = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      agree += gu[0][j] * gu[1][j] + gv[0][j] * gv[1][j];
    }
    // the relation the gradients show, or the other where the coordinates meet that one
    // better (near a singularity the gradients are weak or bent, and the coordinates
    // near the fixed value of the reflection, where the two relations nearly agree)
    auto worstFor = [&](double sigma)
    {
      double worst = 0.0;
      for (int f = 0; f < 2; ++f)
      {
        const double lo =
          uv->GetComponent(sides[1].Lo, f) - sigma * uv->GetComponent(sides[0].Lo, f);
        const double hi =
          uv->GetComponent(sides[1].Hi, f) - sigma * uv->GetComponent(sides[0].Hi, f);
        worst = std::max(
          worst, std::max(std::max(offPeriod(lo), offPeriod(hi)), std::fabs(lo - hi) / period));
      }
      return worst;
    };
    double sigma = agree < 0.0 ? -1.0 : 1.0;
    double worst = worstFor(sigma);
    const double other = worstFor(-sigma);
    if (other < worst)
    {
      sigma = -sigma;
      worst = other;
      ++m.Ambiguous;
    }
    m.Flips += sigma < 0.0 ? 1 : 0;
    m.WorstOff = std::max(m.WorstOff, worst);
    const bool off = worst > tolerance;
    m.Off += off ? 1 : 0;
  }
  return m;
}

//------------------------------------------------------------------------------
Pair MakePair()
{
  Pair pair;
  pair.Window = vtkSmartPointer<vtkRenderWindow>::New();
  pair.Window->SetMultiSamples(0);
  pair.Window->SetSize(300, 150);
  auto sphere = MakeSphere();
  auto torus = MakeTorus();
  vtkAlgorithm* sources[2] = { sphere, torus };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(1.0, 1.0, 1.0);
    renderer->SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0);
    auto mapper = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
    mapper->SetInputConnection(sources[i]->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    pair.Window->AddRenderer(renderer);
    if (i == 1)
    {
      pair.Torus = mapper;
      mapper->SetStyle(pair.Sphere->GetStyle());
      renderer->GetActiveCamera()->Elevation(50.0);
    }
    else
    {
      pair.Sphere = mapper;
    }
    renderer->ResetCamera();
    renderer->GetActiveCamera()->Zoom(1.5);
  }
  return pair;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

namespace
{
double InkAt(vtkUnsignedCharArray* rgb, vtkIdType i)
{
  const int n = rgb->GetNumberOfComponents();
  const unsigned char* p = rgb->GetPointer(i * n);
  const double lum = (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
  return 1.0 - lum;
}
}

//------------------------------------------------------------------------------
double MeanInk(vtkImageData* image, int x0, int x1, int y0, int y1)
{
  int dims[3];
  image->GetDimensions(dims);
  if (x1 <= x0)
  {
    x0 = 0;
    x1 = dims[0];
    y0 = 0;
    y1 = dims[1];
  }
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  double sum = 0.0;
  long count = 0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      sum += InkAt(rgb, static_cast<vtkIdType>(y) * dims[0] + x);
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

//------------------------------------------------------------------------------
double GreyShare(vtkImageData* image)
{
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const vtkIdType n = rgb->GetNumberOfTuples();
  long grey = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double ink = InkAt(rgb, i);
    grey += (ink > 0.1 && ink < 0.9) ? 1 : 0;
  }
  return n ? static_cast<double>(grey) / n : 0.0;
}

//------------------------------------------------------------------------------
double MeanDifference(vtkImageData* a, vtkImageData* b)
{
  int da[3];
  int db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return 1.0;
  }
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!ra || !rb)
  {
    return 1.0;
  }
  double sum = 0.0;
  const vtkIdType n = ra->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    sum += std::abs(InkAt(ra, i) - InkAt(rb, i));
  }
  return n ? sum / n : 1.0;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> ReadPNG(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

//------------------------------------------------------------------------------
void Save(vtkImageData* image, int argc, char* argv[], const std::string& name)
{
  char* dir = vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", ".");
  const std::string path = std::string(dir) + "/" + name + ".png";
  delete[] dir;
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->Write();
}

//------------------------------------------------------------------------------
bool Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "ok:     " : "FAILED: ") << what << std::endl;
  return condition;
}

//------------------------------------------------------------------------------
bool Says(
  vtkTest::ErrorObserver* observer, bool error, const std::string& part, const std::string& what)
{
  const bool got = error ? observer->GetError() : observer->GetWarning();
  const std::string message = error ? observer->GetErrorMessage() : observer->GetWarningMessage();
  const bool ok = got && message.find(part) != std::string::npos;
  observer->Clear();
  return Check(ok, what + (ok ? "" : " (got: '" + message + "')"));
}

//------------------------------------------------------------------------------
long DifferingBytes(vtkImageData* a, vtkImageData* b)
{
  auto* ra = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* rb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!ra || !rb || ra->GetNumberOfValues() != rb->GetNumberOfValues())
  {
    return -1;
  }
  long n = 0;
  for (vtkIdType i = 0; i < ra->GetNumberOfValues(); ++i)
  {
    n += ra->GetValue(i) != rb->GetValue(i) ? 1 : 0;
  }
  return n;
}

//------------------------------------------------------------------------------
void Orientation(
  vtkImageData* image, int x0, int x1, int y0, int y1, double& angle, double& coherence)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const int n = rgb->GetNumberOfComponents();
  auto lum = [&](int x, int y)
  {
    const unsigned char* p = rgb->GetPointer((static_cast<vtkIdType>(y) * dims[0] + x) * n);
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
  };
  x0 = std::max(x0, 1);
  y0 = std::max(y0, 1);
  x1 = std::min(x1, dims[0] - 1);
  y1 = std::min(y1, dims[1] - 1);
  double jxx = 0.0, jyy = 0.0, jxy = 0.0;
  for (int y = y0; y < y1; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      // Scharr's derivative: central differences smoothed 3:10:3 across, nearly
      // isotropic up to fine strokes (plain central differences turn a 5-pixel period
      // at 70 degrees by 4 degrees towards the axes)
      const double gx = 3.0 * (lum(x + 1, y + 1) - lum(x - 1, y + 1)) +
        10.0 * (lum(x + 1, y) - lum(x - 1, y)) + 3.0 * (lum(x + 1, y - 1) - lum(x - 1, y - 1));
      const double gy = 3.0 * (lum(x + 1, y + 1) - lum(x + 1, y - 1)) +
        10.0 * (lum(x, y + 1) - lum(x, y - 1)) + 3.0 * (lum(x - 1, y + 1) - lum(x - 1, y - 1));
      jxx += gx * gx;
      jyy += gy * gy;
      jxy += gx * gy;
    }
  }
  angle = 0.5 * std::atan2(2.0 * jxy, jxx - jyy) * 180.0 / 3.14159265358979323846;
  const double trace = jxx + jyy;
  coherence = trace > 0.0 ? std::sqrt((jxx - jyy) * (jxx - jyy) + 4.0 * jxy * jxy) / trace : 0.0;
}

std::vector<double> StructureTensor(vtkImageData* image, double sigma)
{
  int dims[3];
  image->GetDimensions(dims);
  const int w = dims[0];
  const int h = dims[1];
  std::vector<double> tensor(static_cast<std::size_t>(3) * w * h, 0.0);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!rgb || w < 3 || h < 3)
  {
    return tensor;
  }
  const int n = rgb->GetNumberOfComponents();
  auto at = [w](int x, int y) { return static_cast<vtkIdType>(y) * w + x; };
  auto lum = [&](int x, int y)
  {
    const unsigned char* c = rgb->GetPointer(at(x, y) * n);
    return n >= 3 ? (0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]) / 255.0 : c[0] / 255.0;
  };
  for (int y = 1; y + 1 < h; ++y)
  {
    for (int x = 1; x + 1 < w; ++x)
    {
      // Scharr's derivative, as Orientation
      const double gx = 3.0 * (lum(x + 1, y + 1) - lum(x - 1, y + 1)) +
        10.0 * (lum(x + 1, y) - lum(x - 1, y)) + 3.0 * (lum(x + 1, y - 1) - lum(x - 1, y - 1));
      const double gy = 3.0 * (lum(x + 1, y + 1) - lum(x + 1, y - 1)) +
        10.0 * (lum(x, y + 1) - lum(x, y - 1)) + 3.0 * (lum(x - 1, y + 1) - lum(x - 1, y - 1));
      double* v = &tensor[3 * at(x, y)];
      v[0] = gx * gx;
      v[1] = gx * gy;
      v[2] = gy * gy;
    }
  }
  if (!(sigma > 0.0))
  {
    return tensor;
  }
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  for (int i = -radius; i <= radius; ++i)
  {
    kernel[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  }
  auto blur = [&](const std::vector<double>& in, std::vector<double>& out, int sx, int sy)
  {
    out.assign(in.size(), 0.0);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        double sum[3] = { 0.0, 0.0, 0.0 };
        double weight = 0.0;
        for (int i = -radius; i <= radius; ++i)
        {
          const int xx = x + i * sx;
          const int yy = y + i * sy;
          if (xx < 0 || yy < 0 || xx >= w || yy >= h)
          {
            continue;
          }
          const double k = kernel[i + radius];
          const double* v = &in[3 * at(xx, yy)];
          sum[0] += k * v[0];
          sum[1] += k * v[1];
          sum[2] += k * v[2];
          weight += k;
        }
        double* o = &out[3 * at(x, y)];
        o[0] = sum[0] / weight;
        o[1] = sum[1] / weight;
        o[2] = sum[2] / weight;
      }
    }
  };
  std::vector<double> rows;
  blur(tensor, rows, 1, 0);
  blur(rows, tensor, 0, 1);
  return tensor;
}

double TensorAngle(const double* t)
{
  return 0.5 * std::atan2(2.0 * t[1], t[0] - t[2]) * 180.0 / 3.14159265358979323846;
}

double TensorCoherence(const double* t)
{
  const double trace = t[0] + t[2];
  return trace > 0.0 ? std::sqrt((t[0] - t[2]) * (t[0] - t[2]) + 4.0 * t[1] * t[1]) / trace : 0.0;
}

vtkSmartPointer<vtkImageData> CaptureDepth(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToZBuffer();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> depth = vtkSmartPointer<vtkImageData>::New();
  depth->DeepCopy(grab->GetOutput());
  return depth;
}

std::vector<unsigned char> SurfaceInterior(vtkImageData* depth, int margin)
{
  int dims[3];
  depth->GetDimensions(dims);
  const int w = dims[0];
  const int h = dims[1];
  auto at = [w](int x, int y) { return static_cast<vtkIdType>(y) * w + x; };
  std::vector<unsigned char> inner(static_cast<std::size_t>(w) * h, 0);
  vtkDataArray* z = depth->GetPointData()->GetScalars();
  if (!z)
  {
    return inner;
  }
  std::vector<unsigned char> surface(inner.size(), 0);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(surface.size()); ++i)
  {
    surface[i] = z->GetComponent(i, 0) < 1.0 ? 1 : 0;
  }
  // a square neighbourhood (the Chebyshev distance): first along the rows, then the columns
  std::vector<unsigned char> rows(inner.size(), 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = margin; x < w - margin; ++x)
    {
      bool all = true;
      for (int d = -margin; d <= margin && all; ++d)
      {
        all = surface[at(x + d, y)] != 0;
      }
      rows[at(x, y)] = all ? 1 : 0;
    }
  }
  for (int y = margin; y < h - margin; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      bool all = true;
      for (int d = -margin; d <= margin && all; ++d)
      {
        all = rows[at(x, y + d)] != 0;
      }
      inner[at(x, y)] = all ? 1 : 0;
    }
  }
  return inner;
}

vtkIdType SingularTriangles(vtkPolyData* mesh, const char* name, int symmetry, double& area)
{
  const double pi = 3.14159265358979323846;
  vtkDataArray* dir = mesh->GetPointData()->GetArray(name);
  area = 0.0;
  if (!dir || symmetry < 1)
  {
    return -1;
  }
  const double period = 2.0 * pi / symmetry;
  // an angle difference reduced to [-period/2, period/2)
  auto reduce = [period](double a) { return a - period * std::floor(a / period + 0.5); };
  vtkIdType count = 0;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    polys->GetCellAtId(c, ids);
    if (ids->GetNumberOfIds() != 3)
    {
      continue;
    }
    double p[3][3], d[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids->GetId(k), p[k]);
      dir->GetTuple(ids->GetId(k), d[k]);
    }
    double e1[3], e2[3], nn[3];
    for (int j = 0; j < 3; ++j)
    {
      e1[j] = p[1][j] - p[0][j];
      e2[j] = p[2][j] - p[0][j];
    }
    nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const double l = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    const double el = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    if (!(l > 0.0) || !(el > 0.0))
    {
      continue;
    }
    area += 0.5 * l;
    double x[3], y[3];
    for (int j = 0; j < 3; ++j)
    {
      x[j] = e1[j] / el;
      nn[j] /= l;
    }
    y[0] = nn[1] * x[2] - nn[2] * x[1];
    y[1] = nn[2] * x[0] - nn[0] * x[2];
    y[2] = nn[0] * x[1] - nn[1] * x[0];
    double angle[3];
    bool defined = true;
    for (int k = 0; k < 3; ++k)
    {
      const double a = d[k][0] * x[0] + d[k][1] * x[1] + d[k][2] * x[2];
      const double b = d[k][0] * y[0] + d[k][1] * y[1] + d[k][2] * y[2];
      defined &= a * a + b * b > 1e-12;
      angle[k] = std::atan2(b, a);
    }
    if (!defined)
    {
      continue;
    }
    const double turn =
      reduce(angle[1] - angle[0]) + reduce(angle[2] - angle[1]) + reduce(angle[0] - angle[2]);
    if (std::fabs(turn) > 0.5 * period)
    {
      ++count;
    }
  }
  return count;
}

double LineDifference(double a, double b)
{
  double d = std::fmod(std::fabs(a - b), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

std::string Num(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}
//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> WithoutTCoords(vtkAlgorithm* source)
{
  source->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  mesh->GetPointData()->SetTCoords(nullptr);
  return mesh;
}

//------------------------------------------------------------------------------
vtkIdType SelectAll(
  vtkRenderer* renderer, int association, int width, int height, vtkIdType& largest)
{
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(renderer);
  selector->SetArea(0, 0, width - 1, height - 1);
  selector->SetFieldAssociation(association);
  vtkSmartPointer<vtkSelection> selection;
  selection.TakeReference(selector->Select());
  largest = -1;
  vtkIdType count = 0;
  for (unsigned int n = 0; selection && n < selection->GetNumberOfNodes(); ++n)
  {
    auto* ids = vtkIdTypeArray::SafeDownCast(selection->GetNode(n)->GetSelectionList());
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    {
      largest = std::max(largest, ids->GetValue(i));
      ++count;
    }
  }
  return count;
}

}
