// SPDX-License-Identifier: BSD-3-Clause
// Frame-time benchmark: stock vtkOpenGLPolyDataMapper against the hatching
// configurations of vtkHatchingPolyDataMapper, in one render window with one actor.
//
//   vtkHatchingBenchmark [options]      (--help lists them)
//
// Method (see the project's notes on timing Mesa llvmpipe): absolute frame times on
// llvmpipe under Xvfb are bimodal and drift, so every case renders blocks of a few
// frames with the actor's mapper switched between stock (S) and each configuration
// (C1, C2, ...) in the order S C1 S C2 S ... S, round after round, after a first frame
// (shader build, timed separately) and a warm-up frame of each mapper. The ratio of a
// configuration is the median over rounds of its block time over the mean of the two
// stock blocks around it. Every frame ends with WaitForCompletion(); nothing reads the
// frame buffer back before or during the timed frames (a vtkWindowToImageFilter capture
// changes the figures; --snapshot writes pictures in a separate run).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkStrokeMapSource.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPrincipalCurvatureDirections.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureMapToCylinder.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTextureObject.h"
#include "vtkTexturedSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkWindowToImageFilter.h"

#include <execinfo.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h> // --callgrind: no-ops unless run under callgrind
#define HATCH_BENCH_CALLGRIND 1
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

//------------------------------------------------------------------------------
// Count C++ allocations of the whole process (VTK's included; Mesa allocates with
// malloc and is not counted), to see whether unchanged frames allocate.
namespace
{
std::atomic<long long> NewCount(0);
// --trace-allocations FILE: the call stack of every C++ allocation while set
int TraceFd = -1;
std::atomic<bool> TraceNew(false);
thread_local bool InTrace = false;

void TraceAllocation(std::size_t size)
{
  InTrace = true;
  void* stack[24];
  const int n = backtrace(stack, 24);
  const std::string head = "new " + std::to_string(size) + "\n";
  if (write(TraceFd, head.data(), head.size()) < 0)
  {
    TraceNew = false;
  }
  backtrace_symbols_fd(stack, n, TraceFd);
  InTrace = false;
}
}

void* operator new(std::size_t size)
{
  NewCount.fetch_add(1, std::memory_order_relaxed);
  if (TraceNew.load(std::memory_order_relaxed) && !InTrace)
  {
    TraceAllocation(size);
  }
  if (void* p = std::malloc(size ? size : 1))
  {
    return p;
  }
  throw std::bad_alloc();
}

void* operator new[](std::size_t size)
{
  return operator new(size);
}

namespace
{
// out of line, so that no inlined delete shows the compiler a free() of a new'd block
__attribute__((noinline)) void ReleaseBlock(void* p) noexcept
{
  std::free(p);
}
}

void operator delete(void* p) noexcept
{
  ReleaseBlock(p);
}

void operator delete[](void* p) noexcept
{
  ReleaseBlock(p);
}

void operator delete(void* p, std::size_t) noexcept
{
  ReleaseBlock(p);
}

void operator delete[](void* p, std::size_t) noexcept
{
  ReleaseBlock(p);
}

namespace
{
using Clock = std::chrono::steady_clock;

// --shader-dir: where each mode's shaders are written (<mode>.vert.dump, .frag.dump) and,
// when <mode>.vert or .frag exists there, read back instead (variants without a rebuild)
std::string ShaderDir;
// replacements that did not compile: the run ends in an error after the frame that
// built them (StopOnShaderFailure)
int ShaderReplacementFailures = 0;

void StopOnShaderFailure()
{
  if (ShaderReplacementFailures > 0)
  {
    std::cerr << "vtkHatchingBenchmark: stopped: " << ShaderReplacementFailures
              << " --shader-dir replacement(s) did not compile" << std::endl;
    std::exit(EXIT_FAILURE);
  }
}
// --callgrind N: instructions of N unchanged frames per mode, counted by callgrind
int CallgrindFrames = 0;
std::string TraceFile;

double MsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time in ms: of the process (llvmpipe's rasterizer threads included), or of the
// calling thread (VTK, the GL driver front end and llvmpipe's vertex stage).
double CpuMs(bool thread)
{
  rusage usage;
  getrusage(thread ? RUSAGE_THREAD : RUSAGE_SELF, &usage);
  return (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
    (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-3;
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::nan("");
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator))
  {
    if (!part.empty())
    {
      parts.push_back(part);
    }
  }
  return parts;
}

struct Size
{
  int Width;
  int Height;
};

bool ParseSize(const std::string& text, Size& size)
{
  char x = 0;
  std::istringstream stream(text);
  return (stream >> size.Width >> x >> size.Height) && x == 'x' && size.Width > 0 &&
    size.Height > 0;
}

struct Options
{
  std::vector<std::string> Scenes{ "sphere10k", "sphere130k", "sphere2m", "sphere8m", "bunny",
    "brain" };
  std::vector<Size> Sizes{ { 1280, 720 }, { 1920, 1080 }, { 3840, 2160 } };
  std::vector<std::string> Modes{ "stock-b", "halftone-tcoord", "halftone-screen",
    "strokemap-tcoord", "strokemap-screen", "halftone-object", "strokemap-object",
    "halftone-object-perpixel", "strokemap-object-perpixel", "halftone-curvature",
    "strokemap-curvature", "strokemap-default" };
  int Rounds = 8;
  int Frames = 10;
  int MinRounds = 3;
  double CaseBudget = 0.0; // seconds of timed rounds per case; 0: no limit
  int UnchangedFrames = 100;
  std::vector<Size> UnchangedSizes{ { 1920, 1080 } };
  long long MaxPixelTriangles = 0; // skip cases with triangles * pixels above; 0: none
  bool StrokeMapTiming = true;
  std::string Csv = "benchmark.csv";
  std::string Details = "benchmark-details.csv";
  std::string StrokeMapCsv = "strokemap.csv";
  std::string SnapshotDir;
  Size SnapshotSize{ 640, 360 };
  std::string Bunny = "/usr/share/glmark2/models/bunny.obj";
  std::string Brain = "/usr/share/mricron/templates/ch2bet.nii.gz";
  vtkIdType MaxCurvatureTriangles = 200000; // -curvature modes skipped on larger scenes
  double BrainIso = 60.0;
};

void Usage(const char* program)
{
  std::cout
    << "usage: " << program << " [options]\n"
    << "  --scenes a,b,...     sphere10k sphere130k sphere2m sphere8m bunny brain\n"
    << "                       (default all; bunny and brain are skipped when missing)\n"
    << "  --sizes WxH,...      window sizes (default 1280x720,1920x1080,3840x2160)\n"
    << "  --modes a,b,...      stock-b (second stock mapper, a control) hatch-off\n"
    << "                       (hatching mapper, SetHatching(false)) halftone-tcoord\n"
    << "                       halftone-screen strokemap-tcoord strokemap-screen\n"
    << "                       halftone-object strokemap-object (triplanar, when the\n"
    << "                       style has vtkHatchingStyle::ObjectSpace: projected once\n"
    << "                       per mesh on a static scene)\n"
    << "                       halftone-object-perpixel strokemap-object-perpixel\n"
    << "                       (triplanar chosen per pixel: AutomaticCoordinates off)\n"
    << "                       halftone-curvature strokemap-curvature (stroke\n"
    << "                       coordinates from vtkCurvatureStrokeCoordinates)\n"
    << "                       strokemap-default halftone-default (the scene without\n"
    << "                       its texture coordinates, as a scan or an isosurface\n"
    << "                       comes: the mapper's automatic curvature coordinates,\n"
    << "                       computed in the first frame, or object space, projected\n"
    << "                       once per mesh); append\n"
    << "                       -calibrated for the Calibrated threshold (no fwidth),\n"
    << "                       -octaves / -nooctaves for ScaleCoherence on / off;\n"
    << "                       probe-procedural probe-r8 probe-r32f: the stock shader\n"
    << "                       plus a screen-space threshold on a procedural line\n"
    << "                       screen or an 8x8 texture stored as R8 or R32F\n"
    << "                       (default all but hatch-off); stock is always measured\n"
    << "  --rounds N           rounds of S C1 S C2 ... S (default 8)\n"
    << "  --frames N           frames per block (default 10)\n"
    << "  --case-budget S      fewer rounds (at least --min-rounds) when a case would take\n"
    << "                       longer than S seconds (default: no limit)\n"
    << "  --min-rounds N       (default 3)\n"
    << "  --unchanged N        shader builds and uploads over N unchanged frames (100)\n"
    << "  --unchanged-sizes WxH,...  where to run that check (default 1920x1080; all)\n"
    << "  --max-cost N         skip cases with triangles*pixels > N (e.g. 4e12)\n"
    << "  --no-strokemap-timing\n"
    << "  --csv F --details F --strokemap-csv F   outputs\n"
    << "  --bunny F            bunny OBJ (default /usr/share/glmark2/models/bunny.obj)\n"
    << "  --brain F            brain NIfTI volume, Debian's mricron-data (default\n"
    << "                       /usr/share/mricron/templates/ch2bet.nii.gz)\n"
    << "  --brain-iso V        its isosurface value (default 60)\n"
    << "  --max-curvature N    skip -curvature modes on scenes of more triangles (200000)\n"
    << "  --snapshot DIR       only render each mode once per scene and write PNGs\n"
    << "                       (640x360, or the first of --sizes when given)\n"
    << "  --shader-dir DIR     write each mode's vertex and fragment shaders to\n"
    << "                       DIR/<mode>.{vert,frag}.dump; use DIR/<mode>.vert or .frag\n"
    << "                       instead where they exist (a mode name\n"
    << "                       may end in @tag to time variants of one mode side by side)\n"
    << "  --trace-allocations F  append the call stack of every C++ allocation in one\n"
    << "                       unchanged frame per mode to F, then skip the timing\n"
    << "  --callgrind N        under valgrind --tool=callgrind --collect-atstart=no: count\n"
    << "                       the instructions of N unchanged frames per mode (all threads;\n"
    << "                       one dump per mode, named by it), then skip the timing\n"
    << "  --quick              sphere10k,sphere130k,bunny at 1280x720,1920x1080,\n"
    << "                       4 rounds of 5 frames, --case-budget 20, unchanged\n"
    << "                       frames at 1280x720 (options after it override it)\n";
}

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](std::string& out)
    {
      if (i + 1 >= argc)
      {
        std::cerr << arg << " needs a value" << std::endl;
        return false;
      }
      out = argv[++i];
      return true;
    };
    auto sizes = [&](std::vector<Size>& out)
    {
      std::string text;
      if (!value(text))
      {
        return false;
      }
      out.clear();
      if (text == "all")
      {
        out = options.Sizes;
        return true;
      }
      for (const std::string& part : Split(text, ','))
      {
        Size size;
        if (!ParseSize(part, size))
        {
          std::cerr << "bad size " << part << std::endl;
          return false;
        }
        out.push_back(size);
      }
      return true;
    };
    std::string text;
    if (arg == "--help" || arg == "-h")
    {
      Usage(argv[0]);
      std::exit(0);
    }
    else if (arg == "--quick")
    {
      options.Scenes = { "sphere10k", "sphere130k", "bunny" };
      options.Sizes = { { 1280, 720 }, { 1920, 1080 } };
      options.Rounds = 4;
      options.Frames = 5;
      options.CaseBudget = 20.0;
      options.UnchangedSizes = { { 1280, 720 } };
    }
    else if (arg == "--scenes" && value(text))
    {
      options.Scenes = Split(text, ',');
    }
    else if (arg == "--sizes")
    {
      if (!sizes(options.Sizes))
      {
        return false;
      }
      if (!options.Sizes.empty())
      {
        options.SnapshotSize = options.Sizes.front();
      }
    }
    else if (arg == "--unchanged-sizes")
    {
      if (!sizes(options.UnchangedSizes))
      {
        return false;
      }
    }
    else if (arg == "--modes" && value(text))
    {
      options.Modes = Split(text, ',');
      options.Modes.erase(
        std::remove(options.Modes.begin(), options.Modes.end(), "stock"), options.Modes.end());
    }
    else if (arg == "--rounds" && value(text))
    {
      options.Rounds = std::max(1, std::atoi(text.c_str()));
    }
    else if (arg == "--frames" && value(text))
    {
      options.Frames = std::max(1, std::atoi(text.c_str()));
    }
    else if (arg == "--min-rounds" && value(text))
    {
      options.MinRounds = std::max(1, std::atoi(text.c_str()));
    }
    else if (arg == "--case-budget" && value(text))
    {
      options.CaseBudget = std::atof(text.c_str());
    }
    else if (arg == "--unchanged" && value(text))
    {
      options.UnchangedFrames = std::max(0, std::atoi(text.c_str()));
    }
    else if (arg == "--max-cost" && value(text))
    {
      options.MaxPixelTriangles = static_cast<long long>(std::atof(text.c_str()));
    }
    else if (arg == "--no-strokemap-timing")
    {
      options.StrokeMapTiming = false;
    }
    else if (arg == "--csv" && value(text))
    {
      options.Csv = text;
    }
    else if (arg == "--details" && value(text))
    {
      options.Details = text;
    }
    else if (arg == "--strokemap-csv" && value(text))
    {
      options.StrokeMapCsv = text;
    }
    else if (arg == "--brain" && value(text))
    {
      options.Brain = text;
    }
    else if (arg == "--max-curvature" && value(text))
    {
      options.MaxCurvatureTriangles = std::atoll(text.c_str());
    }
    else if (arg == "--brain-iso" && value(text))
    {
      options.BrainIso = std::atof(text.c_str());
    }
    else if (arg == "--bunny" && value(text))
    {
      options.Bunny = text;
    }
    else if (arg == "--shader-dir" && value(text))
    {
      ShaderDir = text;
    }
    else if (arg == "--trace-allocations" && value(text))
    {
      TraceFile = text;
    }
    else if (arg == "--callgrind" && value(text))
    {
      CallgrindFrames = std::atoi(text.c_str());
    }
    else if (arg == "--snapshot" && value(text))
    {
      options.SnapshotDir = text;
    }
    else
    {
      std::cerr << "unknown or incomplete option " << arg << " (--help)" << std::endl;
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
// Scenes: polygonal data with point normals and texture coordinates, computed once.
vtkSmartPointer<vtkPolyData> MakeSphere(int resolution)
{
  vtkNew<vtkTexturedSphereSource> sphere; // normals and texture coordinates included
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkTransform> poleUp;
  poleUp->RotateX(-90.0);
  vtkNew<vtkTransformFilter> up;
  up->SetInputConnection(sphere->GetOutputPort());
  up->SetTransform(poleUp);
  up->Update();
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(vtkPolyData::SafeDownCast(up->GetOutputDataObject(0)));
  return data;
}

vtkSmartPointer<vtkPolyData> MakeBunny(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    return nullptr;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->SplittingOff();
  // coordinates wrapped around the bunny's vertical (y) axis, as in the gallery
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  const double cx = 0.5 * (bounds[0] + bounds[1]);
  const double cz = 0.5 * (bounds[4] + bounds[5]);
  vtkNew<vtkTextureMapToCylinder> map;
  map->SetInputConnection(normals->GetOutputPort());
  map->AutomaticCylinderGenerationOff();
  map->SetPoint1(cx, bounds[2], cz);
  map->SetPoint2(cx, bounds[3], cz);
  map->PreventSeamOff();
  map->Update();
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(vtkPolyData::SafeDownCast(map->GetOutputDataObject(0)));
  return data;
}

// The scientific case: an isosurface of the skull-stripped MNI brain (Debian's mricron-data),
// normals from the gradient, spherical texture coordinates for the tcoord modes.
vtkSmartPointer<vtkPolyData> MakeBrain(const std::string& path, double iso)
{
  if (!std::ifstream(path).good())
  {
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkFlyingEdges3D> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  surface->SetValue(0, iso);
  surface->ComputeNormalsOn();
  // no scalars: unsigned char values would be drawn as colours (dark grey)
  surface->ComputeScalarsOff();
  vtkNew<vtkTextureMapToSphere> map;
  map->SetInputConnection(surface->GetOutputPort());
  map->PreventSeamOff();
  map->Update();
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  data->ShallowCopy(vtkPolyData::SafeDownCast(map->GetOutputDataObject(0)));
  return data->GetNumberOfPolys() > 0 ? data : nullptr;
}

vtkSmartPointer<vtkPolyData> MakeScene(const std::string& name, const Options& options)
{
  // vtkTexturedSphereSource with resolution r on both axes: 2 r (r - 1) triangles
  if (name == "sphere10k")
  {
    return MakeSphere(71); // 9,940
  }
  if (name == "sphere130k")
  {
    return MakeSphere(256); // 130,560
  }
  if (name == "sphere2m")
  {
    return MakeSphere(1000); // 1,998,000
  }
  if (name == "sphere8m")
  {
    return MakeSphere(2000); // 7,996,000
  }
  if (name == "bunny")
  {
    return MakeBunny(options.Bunny);
  }
  if (name == "brain")
  {
    return MakeBrain(options.Brain, options.BrainIso);
  }
  return nullptr;
}

// The scene with curvature stroke coordinates for the -curvature modes (a CPU solve,
// seconds per 100k triangles, done once per scene; seam points are duplicated)
vtkSmartPointer<vtkPolyData> AddCurvatureCoordinates(vtkPolyData* data)
{
  const auto solved = std::chrono::steady_clock::now();
  vtkNew<vtkPrincipalCurvatureDirections> directions;
  directions->SetInputData(data);
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->SetInputConnection(directions->GetOutputPort());
  strokes->Update();
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(strokes->GetOutput());
  std::cout << "curvature stroke coordinates in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - solved).count()
            << " s (" << result->GetNumberOfPoints() << " points with the seams)" << std::endl;
  return result;
}

vtkIdType CountTriangles(vtkPolyData* data)
{
  // polygons as fans, strips as their triangles
  vtkIdType triangles = 0;
  vtkCellArray* polys = data->GetPolys();
  triangles += polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells();
  vtkCellArray* strips = data->GetStrips();
  triangles += strips->GetNumberOfConnectivityIds() - 2 * strips->GetNumberOfCells();
  return triangles;
}

//------------------------------------------------------------------------------
// The final fragment shader of a mapper (after every replacement): written out, or
// replaced by a file, to see and time what costs where (--shader-dir).
template <class Base>
class vtkBenchmarkShaderHook : public Base
{
public:
  static vtkBenchmarkShaderHook* New()
  {
    vtkBenchmarkShaderHook* result = new vtkBenchmarkShaderHook;
    result->InitializeObjectBase();
    return result;
  }
  std::string HookName;

protected:
  vtkBenchmarkShaderHook() = default;
  ~vtkBenchmarkShaderHook() override = default;

  void BuildShaders(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override
  {
    this->Base::BuildShaders(shaders, ren, act);
    if (ShaderDir.empty() || this->HookName.empty())
    {
      return;
    }
    const bool surface = !this->DrawingVertices &&
      (this->LastBoundBO == &this->Primitives[Base::PrimitiveTris] ||
        this->LastBoundBO == &this->Primitives[Base::PrimitiveTriStrips]);
    if (!surface)
    {
      return;
    }
    const std::pair<vtkShader::Type, const char*> stages[] = { { vtkShader::Vertex, ".vert" },
      { vtkShader::Fragment, ".frag" } };
    std::map<vtkShader::Type, std::string> built;
    std::string replaced;
    for (const auto& stage : stages)
    {
      const std::string path = ShaderDir + "/" + this->HookName + stage.second;
      built[stage.first] = shaders[stage.first]->GetSource();
      std::ofstream(path + ".dump") << built[stage.first];
      std::ifstream replacement(path);
      if (replacement)
      {
        std::stringstream text;
        text << replacement.rdbuf();
        shaders[stage.first]->SetSource(text.str());
        replaced += (replaced.empty() ? "" : ", ") + path;
      }
    }
    if (replaced.empty())
    {
      return;
    }
    // VTK 9.1's UpdateShaders dereferences the program without checking it: a replacement
    // that does not compile is compiled here first (copies, as the hatching mapper does:
    // the cache then finds the program VTK asks for) and, failing, the built shaders are
    // put back and the run ends with an error instead of a crash
    vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
    std::map<vtkShader::Type, vtkShader*> copies;
    vtkNew<vtkShader> copy[3];
    const vtkShader::Type types[3] = { vtkShader::Vertex, vtkShader::Fragment,
      vtkShader::Geometry };
    for (int i = 0; i < 3; ++i)
    {
      copy[i]->SetType(types[i]);
      copy[i]->SetSource(shaders[types[i]]->GetSource());
      copies[types[i]] = copy[i];
    }
    if (window && !window->GetShaderCache()->ReadyShaderProgram(copies))
    {
      for (const auto& stage : built)
      {
        shaders[stage.first]->SetSource(stage.second);
      }
      std::cerr << "vtkHatchingBenchmark: " << replaced
                << " does not compile (the log above): mode " << this->HookName << " is not timed"
                << std::endl;
      ++ShaderReplacementFailures;
      return;
    }
    std::cout << "(" << this->HookName << ": shader from " << replaced << ")" << std::endl;
  }

private:
  vtkBenchmarkShaderHook(const vtkBenchmarkShaderHook&) = delete;
  void operator=(const vtkBenchmarkShaderHook&) = delete;
};

//------------------------------------------------------------------------------
// Probes that isolate what a hatching shader costs on llvmpipe: the stock shader plus
// the same threshold, with T from a procedural line screen (no texture) or from an
// 8x8 line-screen texture sampled linearly as R8 (8-bit) or R32F (float, what the
// hatching mapper uploads), both in screen space.
class vtkBenchmarkProbeMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkBenchmarkProbeMapper* New();
  vtkTypeMacro(vtkBenchmarkProbeMapper, vtkOpenGLPolyDataMapper);

  enum
  {
    Procedural = 0,
    TextureR8 = 1,
    TextureR32F = 2
  };
  int Probe = Procedural;

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->Superclass::ReleaseGraphicsResources(window);
  }

protected:
  vtkBenchmarkProbeMapper() = default;
  ~vtkBenchmarkProbeMapper() override = default;

  void ReplaceShaderLight(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override
  {
    const bool surface = !this->DrawingVertices &&
      (this->LastBoundBO == &this->Primitives[PrimitiveTris] ||
        this->LastBoundBO == &this->Primitives[PrimitiveTriStrips]);
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    if (surface)
    {
      vtkShaderProgram::Substitute(
        fs, "//VTK::Light::Dec", "uniform sampler2D probePattern;\n//VTK::Light::Dec");
      shaders[vtkShader::Fragment]->SetSource(fs);
    }
    this->Superclass::ReplaceShaderLight(shaders, ren, act);
    if (surface)
    {
      fs = shaders[vtkShader::Fragment]->GetSource();
      const std::string t = this->Probe == Procedural
        ? "abs(2.0 * fract(gl_FragCoord.y / 8.0) - 1.0)"
        : "texture(probePattern, gl_FragCoord.xy / 8.0).r";
      vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
        "  {\n    float probeT = " + t +
          ";\n"
          "    float probeI = clamp(dot(gl_FragData[0].rgb, vec3(0.2126, 0.7152, 0.0722)), "
          "0.0, 1.0);\n"
          "    gl_FragData[0].rgb = vec3(clamp(0.5 + 4.0 * (probeT + probeI - 1.0), 0.0, "
          "1.0));\n  }\n  //VTK::Light::Impl\n",
        false);
      shaders[vtkShader::Fragment]->SetSource(fs);
    }
  }

  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::RenderPieceStart(ren, act);
    if (this->Probe == Procedural)
    {
      return;
    }
    vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
    if (this->Texture->GetContext() != window || !this->Texture->GetHandle())
    {
      this->Texture->SetContext(window);
      this->Texture->SetWrapS(vtkTextureObject::Repeat);
      this->Texture->SetWrapT(vtkTextureObject::Repeat);
      this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
      this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
      float values[64];
      unsigned char bytes[64];
      for (int i = 0; i < 64; ++i)
      {
        values[i] = std::abs(2.0f * ((i / 8) + 0.5f) / 8.0f - 1.0f);
        bytes[i] = static_cast<unsigned char>(255.0f * values[i] + 0.5f);
      }
      if (this->Probe == TextureR8)
      {
        this->Texture->Create2DFromRaw(8, 8, 1, VTK_UNSIGNED_CHAR, bytes);
      }
      else
      {
        this->Texture->Create2DFromRaw(8, 8, 1, VTK_FLOAT, values);
      }
    }
    this->Texture->Activate();
  }

  void RenderPieceFinish(vtkRenderer* ren, vtkActor* act) override
  {
    if (this->Probe != Procedural && this->Texture->GetContext())
    {
      this->Texture->Deactivate();
    }
    this->Superclass::RenderPieceFinish(ren, act);
  }

  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override
  {
    this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
    if (this->Probe != Procedural && cellBO.Program &&
      cellBO.Program->IsUniformUsed("probePattern"))
    {
      cellBO.Program->SetUniformi("probePattern", this->Texture->GetTextureUnit());
    }
  }

  vtkNew<vtkTextureObject> Texture;

private:
  vtkBenchmarkProbeMapper(const vtkBenchmarkProbeMapper&) = delete;
  void operator=(const vtkBenchmarkProbeMapper&) = delete;
};
vtkStandardNewMacro(vtkBenchmarkProbeMapper);

//------------------------------------------------------------------------------
// vtkHatchingStyle::ObjectSpace where it exists
constexpr int ObjectSpaceMode = 2;

struct Mode
{
  std::string Name;
  vtkSmartPointer<vtkOpenGLPolyDataMapper> Mapper;
  vtkHatchingPolyDataMapper* Hatching = nullptr; // null for the stock mappers
  vtkSmartPointer<vtkPolyData> Input;            // the mode's own input (-default), or null
  long long TextureBytes = 0;
  // results of one case
  double FirstFrameMs = 0.0;
  double WarmMs = 0.0;
  std::vector<double> BlockMs;   // per frame, per block
  std::vector<double> RatioList; // per round
  double CpuMs = 0.0;
  double ThreadCpuMs = 0.0;
  long long News = 0;
  int TimedFrames = 0;
  int BuildsTimed = 0;
  int UploadsTimed = 0;
  int BuildsUnchanged = -1;
  int UploadsUnchanged = -1;
  int UnchangedFrames = 0;
};

//------------------------------------------------------------------------------
// After a mode's first frame: what the default style made of the scene without texture
// coordinates, or how object space was placed (projected once per mesh or per pixel).
void SayPlacement(const Mode& mode)
{
  if (!mode.Hatching ||
    (!mode.Input && mode.Hatching->GetStyle()->GetCoordinateMode() != ObjectSpaceMode))
  {
    return;
  }
  const int used = mode.Hatching->GetUsedCoordinateMode();
  std::cout << "mode " << mode.Name << ": "
            << (used == vtkHatchingStyle::CurvatureAligned        ? "automatic curvature-aligned"
                   : mode.Hatching->GetUsedProjectedCoordinates() ? "projected object-space"
                                                                  : "per-pixel object-space")
            << " coordinates (" << mode.Hatching->GetAutomaticCoordinatesComputeCount()
            << " computed, "
            << static_cast<long>(1000.0 * mode.Hatching->GetAutomaticCoordinatesSeconds())
            << " ms of processor time)" << std::endl;
}

bool MakeMode(const std::string& fullName, vtkPolyData* data, Mode& mode)
{
  mode.Name = fullName;
  const std::string name = fullName.substr(0, fullName.find('@')); // @tag: a variant
  if (name == "stock" || name == "stock-b")
  {
    auto stock = vtkSmartPointer<vtkBenchmarkShaderHook<vtkOpenGLPolyDataMapper>>::New();
    stock->HookName = fullName;
    mode.Mapper = stock;
  }
  else if (name == "probe-procedural" || name == "probe-r8" || name == "probe-r32f")
  {
    vtkSmartPointer<vtkBenchmarkProbeMapper> probe =
      vtkSmartPointer<vtkBenchmarkProbeMapper>::New();
    probe->Probe = name == "probe-r8" ? vtkBenchmarkProbeMapper::TextureR8
      : name == "probe-r32f"          ? vtkBenchmarkProbeMapper::TextureR32F
                                      : vtkBenchmarkProbeMapper::Procedural;
    mode.Mapper = probe;
  }
  else
  {
    auto hooked = vtkSmartPointer<vtkBenchmarkShaderHook<vtkHatchingPolyDataMapper>>::New();
    hooked->HookName = fullName;
    vtkSmartPointer<vtkHatchingPolyDataMapper> hatching = hooked.GetPointer();
    vtkHatchingStyle* style = hatching->GetStyle();
    if (name == "hatch-off")
    {
      hatching->HatchingOff();
    }
    else if (name.compare(0, 9, "halftone-") == 0)
    {
      style->SetModeToHalftone();
      style->SetScreenToLine();
    }
    else if (name.compare(0, 10, "strokemap-") == 0)
    {
      style->SetModeToStrokeMap(); // the default vtkStrokeMapSource cross-hatching
    }
    else
    {
      std::cerr << "unknown mode " << name << std::endl;
      return false;
    }
    if (name.find("-calibrated") != std::string::npos)
    {
      style->SetThresholdToCalibrated(); // no fwidth() in the shader
    }
    // scale coherence (octave blending) on or off, whatever the style's default
    if (name.find("-nooctaves") != std::string::npos)
    {
      style->SetScaleCoherence(false);
    }
    else if (name.find("-octaves") != std::string::npos)
    {
      style->SetScaleCoherence(true);
    }
    if (name.find("-screen") != std::string::npos)
    {
      style->SetCoordinateModeToScreenSpace();
    }
    else if (name.find("-curvature") != std::string::npos)
    {
      // the scene carries stroke coordinates from vtkCurvatureStrokeCoordinates
      style->SetCoordinateModeToCurvatureAligned();
    }
    else if (name.find("-object") != std::string::npos)
    {
      // object space (triplanar) is new: set it by number so that this builds against
      // a style without it, and refuse the mode when the style clamps it away
      style->SetCoordinateMode(ObjectSpaceMode);
      if (style->GetCoordinateMode() != ObjectSpaceMode)
      {
        std::cerr << "mode " << name << ": this vtkHatchingStyle has no object space" << std::endl;
        return false;
      }
      if (name.find("-perpixel") != std::string::npos)
      {
        // nothing projected once per mesh: the projection chosen per pixel
        style->SetAutomaticCoordinates(false);
      }
    }
    const bool automatic = name.find("-default") != std::string::npos;
    if (automatic)
    {
      // the default TextureCoordinates mode on the scene without texture coordinates:
      // what vtkHatchingStyle::AutomaticCoordinates makes of it (curvature-aligned
      // coordinates computed once, in the first frame, within the style's rule; object
      // space otherwise)
      auto bare = vtkSmartPointer<vtkPolyData>::New();
      bare->ShallowCopy(data);
      bare->GetPointData()->SetTCoords(nullptr);
      mode.Input = bare;
    }
    if (hatching->GetHatching())
    {
      // what the mapper uploads: one float per texel (one level; stroke maps are
      // mipmapped, which adds a third)
      std::vector<float> texels;
      int width = 0;
      int height = 0;
      if (style->GetPatternTexels(texels, width, height))
      {
        mode.TextureBytes = 4LL * width * height;
      }
    }
    mode.Hatching = hatching;
    mode.Mapper = hatching;
  }
  mode.Mapper->SetInputData(mode.Input ? mode.Input.GetPointer() : data);
  return true;
}

int BuildCount(const Mode& mode)
{
  return mode.Hatching ? mode.Hatching->GetShaderBuildCount() : 0;
}

int UploadCount(const Mode& mode)
{
  return mode.Hatching ? mode.Hatching->GetPatternUploadCount() : 0;
}

//------------------------------------------------------------------------------
struct Stage
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkActor> Actor;

  Stage()
  {
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Renderer->AddActor(this->Actor);
    this->Actor->GetProperty()->SetSpecular(0.3);
    this->Actor->GetProperty()->SetSpecularPower(30.0);
    // the gallery's key light from the upper left
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(-1.0, 1.0, 1.0);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    this->Renderer->AddLight(light);
  }

  void FrameScene()
  {
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Zoom(1.4);
  }

  // one frame, finished
  double Frame()
  {
    const Clock::time_point start = Clock::now();
    this->Window->Render();
    this->Window->WaitForCompletion();
    StopOnShaderFailure();
    return MsSince(start);
  }

  // a block of frames with the given mapper; returns ms per frame
  double Block(Mode& mode, int frames, bool record)
  {
    this->Actor->SetMapper(mode.Mapper);
    const long long news = NewCount.load();
    const double cpu = CpuMs(false);
    const double threadCpu = CpuMs(true);
    const Clock::time_point start = Clock::now();
    for (int i = 0; i < frames; ++i)
    {
      this->Window->Render();
      this->Window->WaitForCompletion();
    }
    const double ms = MsSince(start) / frames;
    StopOnShaderFailure();
    if (record)
    {
      mode.BlockMs.push_back(ms);
      mode.CpuMs += CpuMs(false) - cpu;
      mode.ThreadCpuMs += CpuMs(true) - threadCpu;
      mode.News += NewCount.load() - news;
      mode.TimedFrames += frames;
    }
    return ms;
  }
};

std::string Machine(vtkRenderWindow* window)
{
  std::ostringstream text;
  if (vtkOpenGLRenderWindow* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    int major = 0;
    int minor = 0;
    gl->GetOpenGLVersion(major, minor);
    text << "OpenGL " << major << "." << minor << "; ";
    const std::string caps = gl->ReportCapabilities();
    for (const std::string& line : Split(caps, '\n'))
    {
      if (line.find("OpenGL vendor") != std::string::npos ||
        line.find("OpenGL renderer") != std::string::npos ||
        line.find("OpenGL version") != std::string::npos)
      {
        text << line << "; ";
      }
    }
  }
  return text.str();
}

//------------------------------------------------------------------------------
void TimeStrokeMaps(const Options& options)
{
  struct Case
  {
    std::string Name;
    int Size;
    int Layers; // 0: the default cross-hatching
  };
  const std::vector<Case> cases{ { "default-256", 256, 0 }, { "1024-8layers", 1024, 8 } };
  std::ofstream csv(options.StrokeMapCsv);
  csv << std::fixed << std::setprecision(2);
  csv << "map,width,height,layers,generate_ms_median,texels_ms_median,texture_bytes\n";
  std::cout << "\nvtkStrokeMapSource generation (median of 5 updates)\n";
  for (const Case& c : cases)
  {
    vtkNew<vtkStrokeMapSource> source;
    source->SetSize(c.Size);
    for (int i = 0; i < c.Layers; ++i)
    {
      // four directions, each twice at a half-spacing phase
      source->AddLayer(45.0 * (i % 4), 12.0, 2.0, 0.3, i < 4 ? 0.0 : 0.5);
    }
    std::vector<double> generate;
    std::vector<double> convert;
    int width = 0;
    int height = 0;
    for (int run = 0; run < 5; ++run)
    {
      source->Modified();
      Clock::time_point start = Clock::now();
      source->Update();
      generate.push_back(MsSince(start));
      // the style's conversion to texels, done on every upload
      vtkNew<vtkHatchingStyle> style;
      style->SetModeToStrokeMap();
      style->SetStrokeMapData(source->GetOutput());
      std::vector<float> texels;
      start = Clock::now();
      style->GetPatternTexels(texels, width, height);
      convert.push_back(MsSince(start));
    }
    const int layers = source->GetNumberOfOutputLayers();
    csv << c.Name << "," << width << "," << height << "," << layers << "," << Median(generate)
        << "," << Median(convert) << "," << 4LL * width * height << "\n";
    std::cout << "  " << std::setw(14) << c.Name << " " << width << "x" << height << ", " << layers
              << " layers: generate " << std::fixed << std::setprecision(1) << Median(generate)
              << " ms, to texels " << Median(convert) << " ms, texture " << 4LL * width * height
              << " bytes (+1/3 mipmaps)" << std::endl;
  }
}

//------------------------------------------------------------------------------
int Snapshots(const Options& options)
{
  for (const std::string& sceneName : options.Scenes)
  {
    vtkSmartPointer<vtkPolyData> data = MakeScene(sceneName, options);
    if (!data)
    {
      continue;
    }
    for (const std::string& name : options.Modes)
    {
      if (name.find("-curvature") != std::string::npos)
      {
        data = AddCurvatureCoordinates(data);
        break;
      }
    }
    std::vector<std::string> names{ "stock" };
    names.insert(names.end(), options.Modes.begin(), options.Modes.end());
    for (const std::string& name : names)
    {
      Mode mode;
      if (!MakeMode(name, data, mode))
      {
        return 1;
      }
      Stage stage;
      stage.Window->SetSize(options.SnapshotSize.Width, options.SnapshotSize.Height);
      stage.Actor->SetMapper(mode.Mapper);
      stage.FrameScene();
      stage.Window->Render();
      SayPlacement(mode);
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(stage.Window);
      grab->SetInputBufferTypeToRGB();
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      const std::string path = options.SnapshotDir + "/" + sceneName + "-" + name + ".png";
      writer->SetFileName(path.c_str());
      writer->Write();
      std::cout << "wrote " << path << std::endl;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
bool SameSize(const Size& a, const Size& b)
{
  return a.Width == b.Width && a.Height == b.Height;
}

void RunCase(Stage& stage, const std::string& sceneName, vtkIdType triangles,
  std::vector<Mode>& modes, const Size& size, const Options& options, std::ofstream& csv,
  std::ofstream& details)
{
  vtkRenderWindow* window = stage.Window;
  // Start from nothing: free every mapper's buffers and textures and the window's
  // shader programs (VTK's shader cache), so that each first frame builds what it
  // needs. (vtkOpenGLRenderWindow::ReleaseGraphicsResources would leave 9.1's window
  // without texture units.)
  stage.Actor->SetMapper(nullptr);
  window->Render();
  if (vtkOpenGLRenderWindow* gl = vtkOpenGLRenderWindow::SafeDownCast(window))
  {
    for (Mode& mode : modes)
    {
      mode.Mapper->ReleaseGraphicsResources(gl);
    }
    gl->GetShaderCache()->ReleaseGraphicsResources(gl);
  }
  window->SetSize(size.Width, size.Height);

  // A primer (stock, not timed) uploads the vertex buffers that every mapper then
  // shares through the window's VBO cache and compiles the stock shader, so that each
  // measured first frame holds its own index buffer, shader build and pattern upload.
  Mode primer;
  MakeMode("stock", modes[0].Mapper->GetInput(), primer);
  stage.Actor->SetMapper(primer.Mapper);
  const double primerMs = stage.Frame();

  for (Mode& mode : modes)
  {
    mode.BlockMs.clear();
    mode.RatioList.clear();
    mode.CpuMs = mode.ThreadCpuMs = 0.0;
    mode.News = 0;
    mode.TimedFrames = 0;
    mode.BuildsUnchanged = mode.UploadsUnchanged = -1;
    stage.Actor->SetMapper(mode.Mapper);
    mode.FirstFrameMs = stage.Frame();
    if (mode.Hatching && mode.Hatching->GetPatternUploadCount() == 0)
    {
      // a computed pattern (the line screen, the built-in stroke map): no texture
      mode.TextureBytes = 0;
    }
    SayPlacement(mode);
  }
  // warm-up: a second frame of each
  double roundMs = 0.0;
  for (Mode& mode : modes)
  {
    stage.Actor->SetMapper(mode.Mapper);
    stage.Frame();
    mode.WarmMs = stage.Frame();
    roundMs += options.Frames * mode.WarmMs * (&mode == &modes[0] ? modes.size() : 1);
  }
  if (!TraceFile.empty())
  {
    TraceFd = open(TraceFile.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    void* warm[4];
    backtrace(warm, 4); // loads what backtrace needs before tracing
    for (Mode& mode : modes)
    {
      stage.Actor->SetMapper(mode.Mapper);
      stage.Frame();
      stage.Frame();
      const std::string head = "== " + sceneName + " " + mode.Name + "\n";
      if (write(TraceFd, head.data(), head.size()) < 0)
      {
        break;
      }
      const long long before = NewCount.load();
      TraceNew = true;
      stage.Frame();
      TraceNew = false;
      std::cout << mode.Name << ": " << NewCount.load() - before << " C++ allocations in one frame"
                << std::endl;
    }
    close(TraceFd);
    stage.Actor->SetMapper(nullptr);
    primer.Mapper->ReleaseGraphicsResources(window);
    return;
  }
#ifdef HATCH_BENCH_CALLGRIND
  if (CallgrindFrames > 0)
  {
    // deterministic per-frame work, whatever else the machine runs
    for (Mode& mode : modes)
    {
      stage.Actor->SetMapper(mode.Mapper);
      stage.Frame();
      CALLGRIND_ZERO_STATS;
      CALLGRIND_START_INSTRUMENTATION;
      for (int i = 0; i < CallgrindFrames; ++i)
      {
        stage.Frame();
      }
      CALLGRIND_STOP_INSTRUMENTATION;
      const std::string name = sceneName + " " + std::to_string(size.Width) + "x" +
        std::to_string(size.Height) + " " + mode.Name;
      CALLGRIND_DUMP_STATS_AT(name.c_str());
    }
    stage.Actor->SetMapper(nullptr);
    primer.Mapper->ReleaseGraphicsResources(window);
    return;
  }
#endif
  int rounds = options.Rounds;
  if (options.CaseBudget > 0.0 && roundMs > 0.0)
  {
    const int fit = static_cast<int>(options.CaseBudget * 1e3 / roundMs);
    rounds = std::max(options.MinRounds, std::min(rounds, fit));
  }
  std::cout << "\n== " << sceneName << " (" << triangles << " triangles) at " << size.Width << "x"
            << size.Height << ": primer " << std::fixed << std::setprecision(1) << primerMs
            << " ms, " << rounds << " rounds of " << options.Frames << " frames (estimated "
            << std::setprecision(0) << rounds * roundMs / 1e3 << " s)" << std::endl;

  std::vector<int> builds0;
  std::vector<int> uploads0;
  for (const Mode& mode : modes)
  {
    builds0.push_back(BuildCount(mode));
    uploads0.push_back(UploadCount(mode));
  }
  Mode& stock = modes[0];
  for (int round = 0; round < rounds; ++round)
  {
    double before = stage.Block(stock, options.Frames, true);
    for (std::size_t m = 1; m < modes.size(); ++m)
    {
      const double ms = stage.Block(modes[m], options.Frames, true);
      const double after = stage.Block(stock, options.Frames, true);
      modes[m].RatioList.push_back(ms / (0.5 * (before + after)));
      before = after;
    }
  }
  for (std::size_t m = 0; m < modes.size(); ++m)
  {
    modes[m].BuildsTimed = BuildCount(modes[m]) - builds0[m];
    modes[m].UploadsTimed = UploadCount(modes[m]) - uploads0[m];
  }

  // unchanged frames: the same mapper frame after frame
  bool unchanged = false;
  for (const Size& s : options.UnchangedSizes)
  {
    unchanged = unchanged || SameSize(s, size);
  }
  double unchangedMs = 0.0;
  for (const Mode& mode : modes)
  {
    unchangedMs += mode.Hatching ? options.UnchangedFrames * mode.WarmMs : 0.0;
  }
  if (unchanged && options.CaseBudget > 0.0 && unchangedMs > options.CaseBudget * 1e3)
  {
    std::cout << "  (no unchanged-frames check: about " << std::setprecision(0) << unchangedMs / 1e3
              << " s, over --case-budget; counts are over the timed frames)" << std::endl;
    unchanged = false;
  }
  if (unchanged && options.UnchangedFrames > 0)
  {
    for (Mode& mode : modes)
    {
      if (!mode.Hatching)
      {
        continue;
      }
      stage.Actor->SetMapper(mode.Mapper);
      window->Render();
      const int builds = BuildCount(mode);
      const int uploads = UploadCount(mode);
      for (int i = 0; i < options.UnchangedFrames; ++i)
      {
        window->Render();
      }
      window->WaitForCompletion();
      mode.UnchangedFrames = options.UnchangedFrames;
      mode.BuildsUnchanged = BuildCount(mode) - builds;
      mode.UploadsUnchanged = UploadCount(mode) - uploads;
    }
  }

  std::cout << "  " << std::left << std::setw(17) << "mode" << std::right << std::setw(9)
            << "ms/frame" << std::setw(8) << "ratio" << std::setw(8) << "min" << std::setw(8)
            << "max" << std::setw(11) << "first ms" << std::setw(9) << "cpu ms" << std::setw(10)
            << "thread ms" << std::setw(8) << "new/f" << std::setw(12) << "builds/100"
            << std::setw(12) << "uploads/100" << std::endl;
  for (Mode& mode : modes)
  {
    const bool isStock = &mode == &stock;
    const double ratio = isStock ? 1.0 : Median(mode.RatioList);
    const double ratioMin =
      isStock ? 1.0 : *std::min_element(mode.RatioList.begin(), mode.RatioList.end());
    const double ratioMax =
      isStock ? 1.0 : *std::max_element(mode.RatioList.begin(), mode.RatioList.end());
    const int frames = std::max(1, mode.TimedFrames);
    // per 100 unchanged frames when that check ran, else over the timed frames (which
    // switch mappers between blocks)
    const bool fromUnchanged = mode.BuildsUnchanged >= 0;
    const double builds100 = !mode.Hatching ? 0.0
      : fromUnchanged                       ? 100.0 * mode.BuildsUnchanged / mode.UnchangedFrames
                                            : 100.0 * mode.BuildsTimed / frames;
    const double uploads100 = !mode.Hatching ? 0.0
      : fromUnchanged                        ? 100.0 * mode.UploadsUnchanged / mode.UnchangedFrames
                                             : 100.0 * mode.UploadsTimed / frames;
    const double msMedian = Median(mode.BlockMs);
    const double cpu = mode.CpuMs / frames;
    const double threadCpu = mode.ThreadCpuMs / frames;
    const double news = static_cast<double>(mode.News) / frames;

    std::cout << "  " << std::left << std::setw(17) << mode.Name << std::right << std::fixed
              << std::setprecision(2) << std::setw(9) << msMedian << std::setprecision(3)
              << std::setw(8) << ratio << std::setw(8) << ratioMin << std::setw(8) << ratioMax
              << std::setprecision(1) << std::setw(11) << mode.FirstFrameMs << std::setw(9) << cpu
              << std::setw(10) << threadCpu << std::setw(8) << news << std::setw(12) << builds100
              << std::setw(12) << uploads100 << std::endl;

    csv << sceneName << "," << triangles << "," << size.Width << "," << size.Height << ","
        << mode.Name << "," << std::setprecision(3) << msMedian << "," << std::setprecision(4)
        << ratio << "," << std::setprecision(2) << mode.FirstFrameMs << "," << cpu << ","
        << mode.TextureBytes << "," << std::setprecision(1) << builds100 << "," << uploads100
        << "\n";
    details << sceneName << "," << triangles << "," << size.Width << "," << size.Height << ","
            << mode.Name << "," << rounds << "," << options.Frames << "," << std::setprecision(4)
            << ratioMin << "," << ratioMax << "," << std::setprecision(3) << threadCpu << ","
            << news << "," << mode.BuildsTimed << "," << mode.UploadsTimed << ","
            << mode.TimedFrames << "," << mode.BuildsUnchanged << "," << mode.UploadsUnchanged
            << "," << mode.UnchangedFrames << "," << std::setprecision(2) << mode.WarmMs << ",\"";
    for (std::size_t i = 0; i < mode.BlockMs.size(); ++i)
    {
      details << (i ? " " : "") << std::setprecision(2) << mode.BlockMs[i];
    }
    details << "\",\"";
    for (std::size_t i = 0; i < mode.RatioList.size(); ++i)
    {
      details << (i ? " " : "") << std::setprecision(3) << mode.RatioList[i];
    }
    details << "\"\n";
  }
  csv.flush();
  details.flush();
  stage.Actor->SetMapper(nullptr);
  primer.Mapper->ReleaseGraphicsResources(window);
}
}

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    return 2;
  }
  for (const std::string& name : options.Modes)
  {
    Mode probe;
    vtkNew<vtkPolyData> empty;
    if (!MakeMode(name, empty, probe))
    {
      return 2;
    }
  }
  if (!options.SnapshotDir.empty())
  {
    return Snapshots(options);
  }

  std::ofstream csv(options.Csv);
  std::ofstream details(options.Details);
  if (!csv || !details)
  {
    std::cerr << "cannot write " << options.Csv << " or " << options.Details << std::endl;
    return 1;
  }
  csv << std::fixed;
  details << std::fixed;
  csv << "scene,triangles,width,height,mode,ms_median,ratio_to_stock,first_frame_ms,"
         "cpu_ms_per_frame,texture_bytes,rebuilds_per_100,uploads_per_100\n";
  details << "scene,triangles,width,height,mode,rounds,frames_per_block,ratio_min,ratio_max,"
             "thread_cpu_ms_per_frame,cxx_allocations_per_frame,builds_timed,uploads_timed,"
             "timed_frames,builds_unchanged,uploads_unchanged,unchanged_frames,warm_ms,"
             "block_ms,round_ratios\n";

  if (options.StrokeMapTiming)
  {
    TimeStrokeMaps(options);
  }

  Stage stage;
  bool reported = false;
  const Clock::time_point start = Clock::now();
  for (const std::string& sceneName : options.Scenes)
  {
    const Clock::time_point made = Clock::now();
    vtkSmartPointer<vtkPolyData> data = MakeScene(sceneName, options);
    if (!data)
    {
      std::cout << "\nscene " << sceneName
                << " skipped (unknown, or its data is missing: " << options.Bunny
                << " from glmark2-data, " << options.Brain << " from mricron-data)" << std::endl;
      continue;
    }
    const vtkIdType triangles = CountTriangles(data);
    std::cout << "\nscene " << sceneName << ": " << triangles << " triangles, "
              << data->GetNumberOfPoints() << " points, made in " << std::fixed
              << std::setprecision(0) << MsSince(made) << " ms" << std::endl;

    // curvature-aligned modes need the stroke coordinates, made once per scene (a CPU
    // solve: seconds per 100k triangles); every mode then draws the same polydata
    std::vector<std::string> sceneModes;
    bool curvature = false;
    for (const std::string& name : options.Modes)
    {
      if (name.find("-curvature") == std::string::npos)
      {
        sceneModes.push_back(name);
      }
      else if (triangles <= options.MaxCurvatureTriangles)
      {
        sceneModes.push_back(name);
        curvature = true;
      }
      else
      {
        std::cout << "mode " << name << " skipped on " << sceneName << " (more than "
                  << options.MaxCurvatureTriangles << " triangles: --max-curvature)" << std::endl;
      }
    }
    if (curvature)
    {
      data = AddCurvatureCoordinates(data);
    }
    std::vector<Mode> modes(1 + sceneModes.size());
    MakeMode("stock", data, modes[0]);
    for (std::size_t m = 0; m < sceneModes.size(); ++m)
    {
      MakeMode(sceneModes[m], data, modes[m + 1]);
    }
    stage.Actor->SetMapper(modes[0].Mapper);
    stage.FrameScene();

    for (const Size& size : options.Sizes)
    {
      const long long cost = static_cast<long long>(triangles) * size.Width * size.Height;
      if (options.MaxPixelTriangles > 0 && cost > options.MaxPixelTriangles)
      {
        std::cout << "\n== " << sceneName << " at " << size.Width << "x" << size.Height
                  << " skipped (--max-cost)" << std::endl;
        continue;
      }
      RunCase(stage, sceneName, triangles, modes, size, options, csv, details);
      if (!reported)
      {
        std::cout << "\nrenderer: " << Machine(stage.Window) << std::endl;
        reported = true;
      }
    }
    stage.Actor->SetMapper(nullptr);
    stage.Window->Render();
    for (Mode& mode : modes)
    {
      mode.Mapper->ReleaseGraphicsResources(stage.Window);
    }
  }
  std::cout << "\ntotal " << std::fixed << std::setprecision(0) << MsSince(start) / 1e3
            << " s; wrote " << options.Csv << ", " << options.Details
            << (options.StrokeMapTiming ? ", " + options.StrokeMapCsv : std::string()) << std::endl;
  return 0;
}
