// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchOptions.h"

#include "vtkhatchViewerKeys.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#ifndef VTKHATCHING_VERSION
#define VTKHATCHING_VERSION "unknown"
#endif

namespace vtkhatch
{
namespace
{
const char* const Usage = R"(usage: vtkhatch [options] INPUT OUTPUT.png     draw into a PNG file
       vtkhatch [options] INPUT OUTPUT.svg     every stroke a vector path (or .pdf)
       vtkhatch [options] INPUT                the interactive viewer

Renders INPUT as a pen-and-ink drawing (vtkHatching) into the file OUTPUT (PNG; SVG
or PDF with every stroke a filled path, by the extension), or, without OUTPUT (or with
--interactive), in a window to turn around and restyle.

Input files:
  surfaces  .vtp  .vtk  .vtu (outer surface)  .ply  .stl  .obj
  volumes   .vti  .nii  .nii.gz  (and legacy .vtk images): an isosurface at --iso

Style:
  --style strokemap|halftone   stroke map (default: cross-hatching) or halftone screen
  --screen line|dot|cross      halftone screen (default line; implies --style halftone)
  --coords auto|texture|screen|object
                               where strokes live. auto (the default): the mesh's
                               texture coordinates; without them, along its lines of
                               curvature (stroke coordinates computed once, about a
                               second at 50,000 points; cells other than triangles
                               are triangulated for them), or object space where
                               that does not apply (a sphere or a plane, more than
                               50,000 points; printed). texture: the mesh's own
                               (object space without); screen: fixed to the paper;
                               object: triplanar in model space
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
  --iso VALUE                  isosurface value (default: Otsu's threshold of the
                               histogram, leaving out the 0.1% brightest and darkest
                               voxels and the background; printed, to adjust from)

View (the model is always fitted into the picture):
  --view +z|-z|+x|-x|+y|-y     look from that side of the model (default +z; view up
                               is +y for the z sides, +z for the others)
  --azimuth DEG --elevation DEG  then turn the camera around the model (default 0 0)
  --zoom F                     zoom after fitting the model into view (default 1)
  --size WxH                   picture size in pixels (default 800x800)
  --dpi DPI                    print resolution: DPI/96 times the pixels with strokes
                               scaled alike, so the drawing keeps its look (default 96)

Viewer:
  --interactive                open the viewer even with OUTPUT.png given; its
                               screenshots are then named OUTPUT-1.png, OUTPUT-2.png...
                               (without OUTPUT: INPUT's name-1.png... in the current
                               folder)
  --play EVENTS                replay interaction recorded by vtkInteractorEventRecorder
                               in the viewer, then quit (for tests and demonstrations)
  Mouse: left drag turns the model (trackball), right drag or wheel zooms, middle
  drag or shift+left drag pans.
)";

const char* const UsageTail = R"(
Other:
  --quiet                      no progress lines on stderr
  --help                       this text;  --version  the version

Exit status: 0 written (or the viewer closed), 1 bad or unreadable input file, or no
display for the viewer, 2 bad command line, 3 rendering or writing failed, or nothing
would be drawn (blank paper: no file is written). Progress goes to stderr.
)";

bool Quiet = false;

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
}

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
      std::cout << Usage << "  Keys:\n" << vtkhatchViewerKeysHelp("    ") << UsageTail;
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
    if (arg == "--interactive")
    {
      o.Interactive = true;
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
      "--outline-width", "--view", "--azimuth", "--elevation", "--zoom", "--size", "--dpi",
      "--play" };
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
    else if (name == "--play")
    {
      if (value.empty())
        return bad("expected a file of recorded events");
      o.PlayEvents = value;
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
  if (positional.empty() || positional.size() > 2)
  {
    return Fail(
      ExitUsage, positional.empty() ? std::string("no input file given") : "too many file names");
  }
  o.Input = positional[0];
  o.Output = positional.size() == 2 ? positional[1] : std::string();
  o.Interactive = o.Interactive || o.Output.empty() || !o.PlayEvents.empty();
  const std::string lower = Lower(o.Output);
  const bool vector = !o.Interactive && (EndsWith(lower, ".svg") || EndsWith(lower, ".pdf"));
  if (!o.Output.empty() && !EndsWith(lower, ".png") && !vector)
  {
    return Fail(ExitUsage,
      o.Interactive ? "the screenshots' name must end in .png: " + o.Output
                    : "the output file must end in .png, .svg or .pdf: " + o.Output);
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
}
