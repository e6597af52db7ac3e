// SPDX-License-Identifier: BSD-3-Clause
// vtkhatch: renders a data file as a pen-and-ink drawing (vtkHatchingPolyDataMapper)
// into a PNG file. Run `vtkhatch --help` for the options.
//
// Surfaces (.vtp, .vtk, .vtu, .ply, .stl, .obj) are drawn as they are (volumetric
// cells through their outer surface); images (.vti, .nii, .nii.gz, and legacy .vtk
// structured points) through an isosurface. Exit codes: 0 written, 1 bad input file,
// 2 bad command line, 3 rendering or writing failed.
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkhatchInputCheck.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExecutive.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#ifndef VTKHATCHING_VERSION
#define VTKHATCHING_VERSION "unknown"
#endif

namespace
{
enum ExitCode
{
  ExitOk = 0,
  ExitBadInput = 1,
  ExitUsage = 2,
  ExitRenderFailed = 3
};

const char* const Usage = R"(usage: vtkhatch [options] INPUT OUTPUT.png

Renders INPUT as a pen-and-ink drawing (vtkHatching) into the PNG file OUTPUT.

Input files:
  surfaces  .vtp  .vtk  .vtu (outer surface)  .ply  .stl  .obj
  volumes   .vti  .nii  .nii.gz  (and legacy .vtk images): an isosurface at --iso

Style:
  --style strokemap|halftone   stroke map (default: cross-hatching) or halftone screen
  --screen line|dot|cross      halftone screen (default line; implies --style halftone)
  --coords auto|texture|screen|object
                               where strokes live: the mesh's texture coordinates,
                               fixed to the paper, or triplanar in model space (auto,
                               the default: texture coordinates when the mesh has them,
                               object space otherwise)
  --stroke-scale S             size of strokes and spacing (default 1)
  --angle DEG                  rotation of the pattern (default 0)
  --ink COLOR --paper COLOR    colours: black, white, sepia, cream, navy, #rrggbb or
                               r,g,b in [0,1] (default black on white)
  --outline                    silhouette and crease lines in ink (vtkHatchingOutlinePass)
  --outline-width PX           their width in pixels (default 2; implies --outline)

Tone:
  --tone light|data|data-light what sets the darkness: the light (default), a point
                               array, or the array times the light
  --tone-array NAME            the point array (implies --tone data-light unless
                               --tone is given); its range goes from paper to ink;
                               of a volume: another array, carried onto the isosurface
  --light X,Y,Z                key light direction relative to the camera
                               (default -1,1,1: from the upper left), or `headlight`
  --specular S                 specular highlight strength (default 0.3)

Volumes:
  --iso VALUE                  isosurface value (default: middle of the scalar range)

View (the model is always fitted into the picture):
  --view +z|-z|+x|-x|+y|-y     look from that side of the model (default +z; view up
                               is +y for the z sides, +z for the others)
  --azimuth DEG --elevation DEG  then turn the camera around the model (default 0 0)
  --zoom F                     zoom after fitting the model into view (default 1)
  --size WxH                   picture size in pixels (default 800x800)
  --dpi DPI                    print resolution: DPI/96 times the pixels with strokes
                               scaled alike, so the drawing keeps its look (default 96)

Other:
  --quiet                      no progress lines on stderr
  --help                       this text;  --version  the version

Exit status: 0 written, 1 bad or unreadable input file, 2 bad command line,
3 rendering or writing failed, or nothing would be drawn (blank paper: no file is
written). Progress goes to stderr.
)";

bool Quiet = false;

void Progress(const std::string& text)
{
  if (!Quiet)
  {
    std::cerr << "vtkhatch: " << text << std::endl;
  }
}

int Fail(int code, const std::string& text)
{
  std::cerr << "vtkhatch: " << text << std::endl;
  if (code == ExitUsage)
  {
    std::cerr << "vtkhatch: see `vtkhatch --help`" << std::endl;
  }
  return code;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

bool ParseTriple(const std::string& text, double v[3])
{
  std::string t = text;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::string a, b, c, extra;
  if (!(in >> a >> b >> c) || (in >> extra))
  {
    return false;
  }
  return ParseDouble(a, v[0]) && ParseDouble(b, v[1]) && ParseDouble(c, v[2]);
}

bool ParseColor(const std::string& text, double rgb[3])
{
  const std::string t = Lower(text);
  struct Named
  {
    const char* Name;
    double RGB[3];
  };
  static const Named names[] = { { "black", { 0.0, 0.0, 0.0 } }, { "white", { 1.0, 1.0, 1.0 } },
    { "sepia", { 0.44, 0.26, 0.08 } }, { "cream", { 1.0, 0.97, 0.88 } },
    { "navy", { 0.0, 0.0, 0.5 } } };
  for (const Named& n : names)
  {
    if (t == n.Name)
    {
      std::copy(n.RGB, n.RGB + 3, rgb);
      return true;
    }
  }
  if (t.size() == 7 && t[0] == '#' &&
    t.find_first_not_of("0123456789abcdef", 1) == std::string::npos)
  {
    for (int i = 0; i < 3; ++i)
    {
      rgb[i] = std::strtol(t.substr(1 + 2 * i, 2).c_str(), nullptr, 16) / 255.0;
    }
    return true;
  }
  if (ParseTriple(t, rgb))
  {
    for (int i = 0; i < 3; ++i)
    {
      if (rgb[i] < 0.0 || rgb[i] > 1.0)
      {
        return false;
      }
    }
    return true;
  }
  return false;
}

struct Options
{
  std::string Input;
  std::string Output;
  int Mode = vtkHatchingStyle::StrokeMap;
  int Screen = vtkHatchingStyle::LineScreen;
  int Coordinates = -1; // auto
  double StrokeScale = 1.0;
  double Angle = 0.0;
  double Ink[3] = { 0.0, 0.0, 0.0 };
  double Paper[3] = { 1.0, 1.0, 1.0 };
  int Tone = -1; // light, or data-light when an array is given
  std::string ToneArray;
  bool Headlight = false;
  double Light[3] = { -1.0, 1.0, 1.0 };
  double Specular = 0.3;
  bool Outline = false;
  double OutlineWidth = 2.0;
  bool HasIso = false;
  double Iso = 0.0;
  int ViewAxis = 2; // look from +z
  int ViewSign = 1;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Zoom = 1.0;
  int Size[2] = { 800, 800 };
  double Dpi = 96.0;
};

// Returns -1 to go on, or an exit code.
int ParseArguments(int argc, char* argv[], Options& o)
{
  std::vector<std::string> positional;
  bool styleGiven = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      return ExitOk;
    }
    if (arg == "--version")
    {
      std::cout << "vtkhatch " << VTKHATCHING_VERSION << std::endl;
      return ExitOk;
    }
    if (arg == "--quiet" || arg == "-q")
    {
      Quiet = true;
      continue;
    }
    if (arg == "--outline")
    {
      o.Outline = true;
      continue;
    }
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--")
    {
      if (arg == "--")
      {
        for (++i; i < argc; ++i)
        {
          positional.emplace_back(argv[i]);
        }
        break;
      }
      if (arg.size() > 1 && arg[0] == '-')
      {
        return Fail(ExitUsage, "unknown option " + arg);
      }
      positional.push_back(arg);
      continue;
    }
    // every other option takes one value: --name VALUE or --name=VALUE
    std::string name = arg, value;
    const size_t eq = arg.find('=');
    if (eq != std::string::npos)
    {
      name = arg.substr(0, eq);
      value = arg.substr(eq + 1);
    }
    static const char* const known[] = { "--style", "--screen", "--coords", "--stroke-scale",
      "--angle", "--ink", "--paper", "--tone", "--tone-array", "--light", "--specular", "--iso",
      "--outline-width", "--view", "--azimuth", "--elevation", "--zoom", "--size", "--dpi" };
    if (std::find_if(std::begin(known), std::end(known),
          [&](const char* k) { return name == k; }) == std::end(known))
    {
      return Fail(ExitUsage, "unknown option " + name);
    }
    if (eq == std::string::npos)
    {
      if (i + 1 >= argc)
      {
        return Fail(ExitUsage, name + " needs a value");
      }
      value = argv[++i];
    }
    const std::string v = Lower(value);
    auto bad = [&](const std::string& what)
    { return Fail(ExitUsage, "bad value '" + value + "' for " + name + ": " + what); };
    double number = 0.0;
    if (name == "--style")
    {
      if (v == "strokemap" || v == "stroke-map")
        o.Mode = vtkHatchingStyle::StrokeMap;
      else if (v == "halftone")
        o.Mode = vtkHatchingStyle::Halftone;
      else
        return bad("expected strokemap or halftone");
      styleGiven = true;
    }
    else if (name == "--screen")
    {
      if (v == "line")
        o.Screen = vtkHatchingStyle::LineScreen;
      else if (v == "dot")
        o.Screen = vtkHatchingStyle::DotScreen;
      else if (v == "cross" || v == "crosshatch")
        o.Screen = vtkHatchingStyle::CrossHatchScreen;
      else
        return bad("expected line, dot or cross");
      if (!styleGiven)
      {
        o.Mode = vtkHatchingStyle::Halftone;
      }
    }
    else if (name == "--coords")
    {
      if (v == "auto")
        o.Coordinates = -1;
      else if (v == "texture")
        o.Coordinates = vtkHatchingStyle::TextureCoordinates;
      else if (v == "screen")
        o.Coordinates = vtkHatchingStyle::ScreenSpace;
      else if (v == "object")
        o.Coordinates = vtkHatchingStyle::ObjectSpace;
      else
        return bad("expected auto, texture, screen or object");
    }
    else if (name == "--tone")
    {
      if (v == "light")
        o.Tone = vtkHatchingStyle::ToneFromLight;
      else if (v == "data")
        o.Tone = vtkHatchingStyle::ToneFromData;
      else if (v == "data-light")
        o.Tone = vtkHatchingStyle::ToneFromDataAndLight;
      else
        return bad("expected light, data or data-light");
    }
    else if (name == "--tone-array")
    {
      if (value.empty())
        return bad("expected an array name");
      o.ToneArray = value;
    }
    else if (name == "--ink" || name == "--paper")
    {
      if (!ParseColor(value, name == "--ink" ? o.Ink : o.Paper))
        return bad("expected a colour name, #rrggbb or r,g,b in [0,1]");
    }
    else if (name == "--light")
    {
      if (v == "headlight")
      {
        o.Headlight = true;
      }
      else if (!ParseTriple(value, o.Light) ||
        (o.Light[0] == 0.0 && o.Light[1] == 0.0 && o.Light[2] == 0.0))
      {
        return bad("expected X,Y,Z (not all zero) or headlight");
      }
    }
    else if (name == "--view")
    {
      if (v.size() != 2 || (v[0] != '+' && v[0] != '-') || v[1] < 'x' || v[1] > 'z')
        return bad("expected +x, -x, +y, -y, +z or -z");
      o.ViewSign = v[0] == '+' ? 1 : -1;
      o.ViewAxis = v[1] - 'x';
    }
    else if (name == "--size")
    {
      const size_t x = v.find('x');
      double w = 0.0, h = 0.0;
      if (x == std::string::npos || !ParseDouble(v.substr(0, x), w) ||
        !ParseDouble(v.substr(x + 1), h) || w < 16 || h < 16 || w > 8192 || h > 8192 ||
        w != std::floor(w) || h != std::floor(h))
        return bad("expected WxH in pixels, 16 to 8192 each");
      o.Size[0] = static_cast<int>(w);
      o.Size[1] = static_cast<int>(h);
    }
    else if (!ParseDouble(value, number))
    {
      return bad("expected a number");
    }
    else if (name == "--stroke-scale")
    {
      if (number <= 0.0 || number > 100.0)
        return bad("expected a number in (0, 100]");
      o.StrokeScale = number;
    }
    else if (name == "--angle")
      o.Angle = number;
    else if (name == "--outline-width")
    {
      if (number < 0.5 || number > 32.0)
        return bad("expected a width in pixels in [0.5, 32]");
      o.Outline = true;
      o.OutlineWidth = number;
    }
    else if (name == "--specular")
    {
      if (number < 0.0 || number > 1.0)
        return bad("expected a number in [0, 1]");
      o.Specular = number;
    }
    else if (name == "--iso")
    {
      o.HasIso = true;
      o.Iso = number;
    }
    else if (name == "--azimuth")
      o.Azimuth = number;
    else if (name == "--elevation")
      o.Elevation = number;
    else if (name == "--zoom")
    {
      if (number <= 0.0 || number > 1000.0)
        return bad("expected a number in (0, 1000]");
      o.Zoom = number;
    }
    else if (name == "--dpi")
    {
      if (number < 24.0 || number > 2400.0)
        return bad("expected a number in [24, 2400]");
      o.Dpi = number;
    }
  }
  if (positional.size() != 2)
  {
    return Fail(ExitUsage,
      positional.empty()         ? std::string("no input and output file given")
        : positional.size() == 1 ? "no output file given (OUTPUT.png)"
                                 : "too many file names");
  }
  o.Input = positional[0];
  o.Output = positional[1];
  if (!EndsWith(Lower(o.Output), ".png"))
  {
    return Fail(ExitUsage, "the output file must end in .png: " + o.Output);
  }
  if (std::equal(o.Ink, o.Ink + 3, o.Paper))
  {
    return Fail(ExitUsage, "--ink and --paper are the same colour: nothing would show");
  }
  const double factor = o.Dpi / 96.0;
  for (int i = 0; i < 2; ++i)
  {
    const double s = std::round(o.Size[i] * factor);
    if (s > 8192.0)
    {
      return Fail(ExitUsage, "--size times --dpi/96 exceeds 8192 pixels");
    }
    o.Size[i] = static_cast<int>(std::max(16.0, s));
  }
  o.StrokeScale *= factor;
  o.OutlineWidth = std::min(32.0, o.OutlineWidth * factor);
  if (o.Tone < 0)
  {
    o.Tone = o.ToneArray.empty() ? vtkHatchingStyle::ToneFromLight
                                 : vtkHatchingStyle::ToneFromDataAndLight;
  }
  else if (o.Tone != vtkHatchingStyle::ToneFromLight && o.ToneArray.empty())
  {
    return Fail(ExitUsage, "--tone data and data-light need --tone-array NAME");
  }
  return -1;
}

// Collects the errors and warnings VTK raises on an algorithm and its executive, so
// that a bad file gives one clear message instead of VTK's error dump.
class ErrorCollector
{
public:
  void Watch(vtkAlgorithm* algorithm)
  {
    for (vtkObject* object :
      { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
    {
      object->AddObserver(vtkCommand::ErrorEvent, this->Command);
      object->AddObserver(vtkCommand::WarningEvent, this->Command);
    }
  }
  ErrorCollector()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void* data)
      {
        auto self = static_cast<ErrorCollector*>(client);
        std::string text = data ? static_cast<const char*>(data) : "";
        // VTK's messages start with the C++ source file and line, then the object's
        // class and address: keep the text after those
        const size_t cut = text.find("): ");
        if (cut != std::string::npos)
        {
          text = text.substr(cut + 3);
        }
        std::replace(text.begin(), text.end(), '\n', ' ');
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        {
          text.pop_back();
        }
        (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(text);
      });
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkNew<vtkCallbackCommand> Command;
};

// Prints "stage NN%" lines for a filter's progress events (at most every 25%).
class ProgressReporter
{
public:
  ProgressReporter()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void*)
      {
        auto self = static_cast<ProgressReporter*>(client);
        const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
        const int step = static_cast<int>(p * 4.0);
        // only stages that take a while get a progress line
        if (step > self->LastStep && step < 4 &&
          vtkTimerLog::GetUniversalTime() - self->Start > 0.5)
        {
          self->LastStep = step;
          Progress(self->Stage + " " + std::to_string(step * 25) + "%");
        }
      });
  }
  void Watch(vtkAlgorithm* algorithm, const std::string& stage)
  {
    this->Stage = stage;
    this->LastStep = 0;
    this->Start = vtkTimerLog::GetUniversalTime();
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  std::string Stage;
  int LastStep = 0;
  double Start = 0.0;
  vtkNew<vtkCallbackCommand> Command;
};

std::string Describe(const std::vector<std::string>& messages)
{
  // the first error says what went wrong; the pipeline's echoes of it add nothing
  for (const std::string& m : messages)
  {
    if (!m.empty())
    {
      return m;
    }
  }
  return std::string();
}

// Reads the file into a data set; returns an exit code (ExitOk on success).
int Read(const Options& o, vtkRenderWindow* window, vtkSmartPointer<vtkDataObject>& data,
  vtkMatrix4x4*& niftiMatrix, vtkSmartPointer<vtkAlgorithm>& keepReader)
{
  struct stat info;
  if (stat(o.Input.c_str(), &info) != 0)
  {
    return Fail(ExitBadInput, "no such file: " + o.Input);
  }
  if (S_ISDIR(info.st_mode))
  {
    return Fail(ExitBadInput, o.Input + " is a directory, not a data file");
  }
  if (access(o.Input.c_str(), R_OK) != 0)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": permission denied");
  }
  if (info.st_size == 0)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": the file is empty");
  }

  const std::string name = Lower(o.Input);
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string kind;
  bool valid = true;
  niftiMatrix = nullptr;
  if (EndsWith(name, ".vtp") || EndsWith(name, ".vtu") || EndsWith(name, ".vti"))
  {
    vtkXMLReader* xml = nullptr;
    if (EndsWith(name, ".vtp"))
    {
      kind = "VTK XML polydata (.vtp)";
      xml = vtkXMLPolyDataReader::New();
    }
    else if (EndsWith(name, ".vtu"))
    {
      kind = "VTK XML unstructured grid (.vtu)";
      xml = vtkXMLUnstructuredGridReader::New();
    }
    else
    {
      kind = "VTK XML image (.vti)";
      xml = vtkXMLImageDataReader::New();
    }
    xml->SetFileName(o.Input.c_str());
    reader = xml;
    xml->Delete();
    valid = xml->CanReadFile(o.Input.c_str()) != 0;
  }
  else if (EndsWith(name, ".vtk"))
  {
    kind = "legacy VTK (.vtk)";
    vtkNew<vtkDataSetReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    // the header names the data type: a file that is not legacy VTK has none
    ErrorCollector headerErrors;
    headerErrors.Watch(r);
    valid = r->ReadOutputType() >= 0 && headerErrors.Errors.empty();
  }
  else if (EndsWith(name, ".ply"))
  {
    kind = "PLY (.ply)";
    vtkNew<vtkPLYReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    valid = vtkPLYReader::CanReadFile(o.Input.c_str()) != 0;
    // VTK's PLY reader reads what the header announces, whatever the file holds
    const std::string why = valid ? vtkhatch::CheckPLY(o.Input) : std::string();
    if (!why.empty())
    {
      return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + why);
    }
  }
  else if (EndsWith(name, ".stl"))
  {
    kind = "STL (.stl)";
    vtkNew<vtkSTLReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
  }
  else if (EndsWith(name, ".obj"))
  {
    kind = "Wavefront OBJ (.obj)";
    vtkNew<vtkOBJReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    kind = "NIfTI (.nii, .nii.gz)";
    vtkNew<vtkNIFTIImageReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    valid = r->CanReadFile(o.Input.c_str()) != 0;
  }
  else
  {
    const size_t dot = o.Input.find_last_of("./");
    const std::string ext = dot != std::string::npos && o.Input[dot] == '.'
      ? o.Input.substr(dot)
      : std::string("(no extension)");
    return Fail(ExitBadInput,
      "unsupported file type " + ext + " of " + o.Input +
        "; vtkhatch reads .vtp .vtk .vtu .ply .stl .obj .vti .nii .nii.gz");
  }
  if (!valid)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": not a valid " + kind + " file");
  }

  // the file looks right; before the real work: a VTK that renders through X cannot
  // draw without a display
  if (std::strcmp(window->GetClassName(), "vtkXOpenGLRenderWindow") == 0 &&
    !(std::getenv("DISPLAY") && *std::getenv("DISPLAY")))
  {
    return Fail(ExitRenderFailed,
      "this VTK renders through X and DISPLAY is not set: run under `xvfb-run -a vtkhatch ...`");
  }

  Progress("reading " + o.Input);
  ErrorCollector errors;
  errors.Watch(reader);
  ProgressReporter progress;
  progress.Watch(reader, "reading");
  const std::string tooLarge = vtkhatch::CheckExtent(reader);
  if (!tooLarge.empty())
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + tooLarge);
  }
  vtkhatch::MessageRecorder printed; // the messages of readers inside readers
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    // a size in the file (points, cells, an image's extent) beyond the memory
    return Fail(ExitBadInput,
      "cannot read " + o.Input + " as " + kind + ": it announces more data than fits in memory");
  }
  data = reader->GetOutputDataObject(0);
  const unsigned long code = reader->GetErrorCode();
  if (errors.Errors.empty() && !printed.ReadError().empty())
  {
    errors.Errors.push_back(printed.ReadError()); // e.g. a legacy file cut short
  }
  if (!errors.Errors.empty() || code != 0 || !data)
  {
    std::string why = Describe(errors.Errors);
    if (why.empty())
    {
      why = code != 0 ? "read error" : "no data";
    }
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + why);
  }
  // the readers do not check the cells they return; the filters after them trust them
  const std::string broken = vtkhatch::CheckCells(data);
  if (!broken.empty())
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + broken);
  }
  if (auto nifti = vtkNIFTIImageReader::SafeDownCast(reader))
  {
    niftiMatrix = nifti->GetSFormMatrix() ? nifti->GetSFormMatrix() : nifti->GetQFormMatrix();
  }
  keepReader = reader;
  return ExitOk;
}

// Turns what was read into a lit surface with normals; returns an exit code.
int MakeSurface(const Options& o, vtkDataObject* data, vtkMatrix4x4* niftiMatrix,
  vtkSmartPointer<vtkPolyData>& surface)
{
  ErrorCollector errors;
  ProgressReporter progress;
  vtkSmartPointer<vtkPolyData> poly;
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  if (image)
  {
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars)
    {
      return Fail(ExitBadInput, o.Input + " is an image without point scalars: no isosurface");
    }
    double range[2];
    scalars->GetRange(range, 0);
    const double iso = o.HasIso ? o.Iso : 0.5 * (range[0] + range[1]);
    std::ostringstream what;
    what << "isosurface at " << iso << " (scalar range " << range[0] << " to " << range[1] << ", "
         << image->GetNumberOfPoints() << " voxels)";
    Progress(what.str());
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, iso);
    contour->ComputeNormalsOn();
    contour->ComputeScalarsOff();
    // the volume's other point arrays onto the surface, for --tone-array
    contour->SetInterpolateAttributes(!o.ToneArray.empty());
    errors.Watch(contour);
    progress.Watch(contour, "isosurface");
    contour->Update();
    poly = contour->GetOutput();
    if (!errors.Errors.empty())
    {
      return Fail(ExitBadInput, "isosurface of " + o.Input + " failed: " + Describe(errors.Errors));
    }
    if (poly->GetNumberOfPolys() == 0)
    {
      std::ostringstream msg;
      msg << "the isosurface at " << iso << " of " << o.Input
          << " is empty: choose --iso inside the scalar range " << range[0] << " to " << range[1];
      return Fail(ExitBadInput, msg.str());
    }
    if (niftiMatrix)
    {
      // NIfTI: voxel to patient (RAS) coordinates, so the anatomy is the right way round
      vtkNew<vtkTransform> transform;
      transform->SetMatrix(niftiMatrix);
      vtkNew<vtkTransformFilter> place;
      place->SetInputData(poly);
      place->SetTransform(transform);
      place->Update();
      poly = vtkPolyData::SafeDownCast(place->GetOutput());
    }
  }
  else if (vtkPolyData* p = vtkPolyData::SafeDownCast(data))
  {
    poly = p;
    if (o.HasIso)
    {
      Progress("--iso ignored: " + o.Input + " is a surface");
    }
  }
  else if (vtkDataSet* set = vtkDataSet::SafeDownCast(data))
  {
    Progress("extracting the outer surface");
    vtkNew<vtkDataSetSurfaceFilter> outer;
    outer->SetInputData(set);
    errors.Watch(outer);
    outer->Update();
    poly = outer->GetOutput();
  }
  else
  {
    return Fail(ExitBadInput,
      o.Input + " holds a " + data->GetClassName() + ", not a surface, grid or image");
  }

  // lines and vertices are not hatched: keep the polygons (and strips)
  const vtkIdType polygons = poly->GetNumberOfPolys() + poly->GetNumberOfStrips();
  if (polygons == 0)
  {
    std::ostringstream msg;
    msg << o.Input << " has no polygons to draw (" << poly->GetNumberOfPoints() << " points, "
        << poly->GetNumberOfLines() << " lines)";
    return Fail(ExitBadInput, msg.str());
  }

  if (!o.ToneArray.empty() && !poly->GetPointData()->GetArray(o.ToneArray.c_str()) &&
    poly->GetCellData()->GetArray(o.ToneArray.c_str()))
  {
    return Fail(ExitBadInput,
      "'" + o.ToneArray + "' in " + o.Input +
        " is a cell array; the tone comes from point arrays only (convert it with "
        "vtkCellDataToPointData first)");
  }
  if (!o.ToneArray.empty() && !poly->GetPointData()->GetArray(o.ToneArray.c_str()))
  {
    std::string names;
    for (int i = 0; i < poly->GetPointData()->GetNumberOfArrays(); ++i)
    {
      const char* n = poly->GetPointData()->GetArrayName(i);
      if (n)
      {
        names += std::string(names.empty() ? "" : ", ") + n;
      }
    }
    return Fail(ExitBadInput,
      "no point array '" + o.ToneArray + "' in " + o.Input +
        (names.empty() ? std::string(" (it has no point arrays)")
                       : " (point arrays: " + names + ")"));
  }

  if (!poly->GetPointData()->GetNormals())
  {
    Progress("computing normals");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(poly);
    normals->SetFeatureAngle(60.0);
    normals->ConsistencyOn();
    errors.Watch(normals);
    progress.Watch(normals, "normals");
    normals->Update();
    poly = normals->GetOutput();
  }
  surface = poly;
  return ExitOk;
}

// Share of the picture's pixels nearer the ink than the paper colour.
double InkShare(vtkImageData* image, const double ink[3], const double paper[3])
{
  vtkUnsignedCharArray* pixels =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!pixels || pixels->GetNumberOfComponents() < 3)
  {
    return 0.0;
  }
  const vtkIdType n = pixels->GetNumberOfTuples();
  vtkIdType inked = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double toInk = 0.0, toPaper = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double v = pixels->GetValue(i * pixels->GetNumberOfComponents() + c) / 255.0;
      toInk += (v - ink[c]) * (v - ink[c]);
      toPaper += (v - paper[c]) * (v - paper[c]);
    }
    inked += toInk < toPaper ? 1 : 0;
  }
  return n > 0 ? static_cast<double>(inked) / n : 0.0;
}
} // namespace

int main(int argc, char* argv[])
{
  Options o;
  const int parsed = ParseArguments(argc, argv, o);
  if (parsed >= 0)
  {
    return parsed;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkNew<vtkRenderWindow> window;

  vtkSmartPointer<vtkDataObject> data;
  vtkMatrix4x4* niftiMatrix = nullptr;
  vtkSmartPointer<vtkAlgorithm> reader;
  int code = Read(o, window, data, niftiMatrix, reader);
  if (code != ExitOk)
  {
    return code;
  }
  vtkSmartPointer<vtkPolyData> surface;
  code = MakeSurface(o, data, niftiMatrix, surface);
  if (code != ExitOk)
  {
    return code;
  }

  vtkNew<vtkHatchingPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  // the tone comes from the light or from --tone-array, never from colour-mapped scalars
  mapper->ScalarVisibilityOff();
  vtkHatchingStyle* style = mapper->GetStyle();
  style->SetMode(o.Mode);
  style->SetScreen(o.Screen);
  const bool hasTCoords = surface->GetPointData()->GetTCoords() != nullptr;
  int coordinates = o.Coordinates;
  if (coordinates < 0)
  {
    coordinates = hasTCoords ? vtkHatchingStyle::TextureCoordinates : vtkHatchingStyle::ObjectSpace;
  }
  else if (coordinates == vtkHatchingStyle::TextureCoordinates && !hasTCoords)
  {
    Progress("--coords texture: " + o.Input + " has no texture coordinates, using object space");
    coordinates = vtkHatchingStyle::ObjectSpace;
  }
  style->SetCoordinateMode(coordinates);
  style->SetStrokeScale(o.StrokeScale);
  style->SetAngle(o.Angle);
  style->SetInkColor(o.Ink);
  style->SetPaperColor(o.Paper);
  style->SetToneSource(o.Tone);
  if (!o.ToneArray.empty())
  {
    style->SetToneArrayName(o.ToneArray.c_str());
  }

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(o.Specular);
  actor->GetProperty()->SetSpecularPower(30.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(o.Paper[0], o.Paper[1], o.Paper[2]);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  double eye[3] = { 0.0, 0.0, 0.0 };
  eye[o.ViewAxis] = o.ViewSign;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(eye);
  camera->SetViewUp(0.0, o.ViewAxis == 2 ? 1.0 : 0.0, o.ViewAxis == 2 ? 0.0 : 1.0);
  renderer->ResetCamera();
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(o.Zoom);
  if (!o.Headlight)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToCameraLight();
    light->SetPosition(o.Light);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    renderer->AddLight(light);
  }

  if (o.Outline)
  {
    // lines where the depth jumps or turns, over every actor, in the ink colour
    vtkHatchingOutlinePass* outline = vtkHatchingOutlinePass::Install(renderer);
    outline->SetWidth(o.OutlineWidth);
    outline->SetColor(o.Ink[0], o.Ink[1], o.Ink[2]);
  }
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(o.Size[0], o.Size[1]);
  window->AddRenderer(renderer);
  ErrorCollector renderErrors;
  window->AddObserver(vtkCommand::ErrorEvent, renderErrors.Command);
  mapper->AddObserver(vtkCommand::ErrorEvent, renderErrors.Command);
  std::ostringstream what;
  what << "rendering " << surface->GetNumberOfPolys() + surface->GetNumberOfStrips()
       << " polygons at " << o.Size[0] << "x" << o.Size[1];
  if (o.Outline)
  {
    what << " with " << o.OutlineWidth << " px outlines";
  }
  Progress(what.str());
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* picture = grab->GetOutput();
  int dims[3];
  picture->GetDimensions(dims);
  if (!renderErrors.Errors.empty() || dims[0] != o.Size[0] || dims[1] != o.Size[1])
  {
    return Fail(ExitRenderFailed, "rendering failed: " + Describe(renderErrors.Errors));
  }
  const double ink = InkShare(picture, o.Ink, o.Paper);
  if (ink == 0.0)
  {
    // blank paper is never the drawing someone asked for: say so instead of writing it
    return Fail(
      ExitRenderFailed,
      "nothing was drawn, the picture is blank paper: the model is out of view "
      "(--view, --zoom) or its points are far apart or broken (bounds " +
        [&]()
        {
          std::ostringstream b;
          const double* bounds = surface->GetBounds();
          b << bounds[0] << ".." << bounds[1] << ", " << bounds[2] << ".." << bounds[3] << ", "
            << bounds[4] << ".." << bounds[5];
          return b.str();
        }() +
        "); no file written");
  }

  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(o.Output.c_str());
  ErrorCollector writeErrors;
  writeErrors.Watch(writer);
  writer->Write();
  if (!writeErrors.Errors.empty() || writer->GetErrorCode() != 0)
  {
    return Fail(ExitRenderFailed,
      "cannot write " + o.Output + ": " +
        (writeErrors.Errors.empty() ? std::string("write error") : Describe(writeErrors.Errors)));
  }
  timer->StopTimer();
  char summary[160];
  std::snprintf(summary, sizeof(summary), "wrote %s (%dx%d, %.1f%% ink, %.2f s)", o.Output.c_str(),
    o.Size[0], o.Size[1], 100.0 * ink, timer->GetElapsedTime());
  Progress(summary);
  return ExitOk;
}
