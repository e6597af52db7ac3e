// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingVectorExporter.h"

#include "vtkHatchingCompositePolyDataMapper.h"
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkFlyingEdges2D.h"
#include "vtkImageData.h"
#include "vtkImageProcessingPass.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStripper.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkHatchingVectorExporter);
vtkInformationKeyMacro(vtkHatchingVectorExporter, COVERAGE, Integer);

namespace
{
/// A picture read back from the window: RGB bytes, rows bottom to top.
struct Picture
{
  int Width = 0;
  int Height = 0;
  std::vector<unsigned char> RGB;
  const unsigned char* At(int x, int y) const
  {
    return &this->RGB[3 * (static_cast<size_t>(y) * this->Width + x)];
  }
};

/// Render the window at `scale` (tiles) and read its colour.
Picture Grab(vtkRenderWindow* window, int scale)
{
  vtkNew<vtkHatchingWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetScale(scale);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOn();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  Picture picture;
  int dims[3];
  image->GetDimensions(dims);
  auto* rgb = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!rgb || rgb->GetNumberOfComponents() != 3)
  {
    return picture;
  }
  picture.Width = dims[0];
  picture.Height = dims[1];
  picture.RGB.assign(rgb->GetPointer(0), rgb->GetPointer(0) + 3 * dims[0] * dims[1]);
  return picture;
}

/// Whether `actor` is drawn by a hatching mapper with its hatching on.
bool IsHatched(vtkActor* actor)
{
  vtkMapper* mapper = actor->GetMapper();
  if (auto* hatching = vtkHatchingPolyDataMapper::SafeDownCast(mapper))
  {
    return hatching->GetHatching();
  }
  return vtkHatchingCompositePolyDataMapper::SafeDownCast(mapper) != nullptr;
}

vtkHatchingStyle* StyleOf(vtkActor* actor)
{
  vtkMapper* mapper = actor->GetMapper();
  if (auto* hatching = vtkHatchingPolyDataMapper::SafeDownCast(mapper))
  {
    return hatching->GetStyle();
  }
  if (auto* composite = vtkHatchingCompositePolyDataMapper::SafeDownCast(mapper))
  {
    return composite->GetStyle();
  }
  return nullptr;
}

/// The outline passes in a renderer's pass and its chain of delegates.
std::vector<vtkHatchingOutlinePass*> OutlinePasses(vtkRenderer* renderer)
{
  std::vector<vtkHatchingOutlinePass*> passes;
  vtkRenderPass* pass = renderer->GetPass();
  for (int depth = 0; pass && depth < 16; ++depth)
  {
    auto* processing = vtkImageProcessingPass::SafeDownCast(pass);
    if (auto* outline = vtkHatchingOutlinePass::SafeDownCast(pass))
    {
      passes.push_back(outline);
    }
    pass = processing ? processing->GetDelegatePass() : nullptr;
  }
  return passes;
}

/**
 * The window's props sorted by how they are written, and the changes the coverage and
 * overlay renders make to them, undone by Restore() (and the destructor, so that an
 * early return leaves the scene as it was).
 */
class Scene
{
public:
  struct RendererState
  {
    vtkRenderer* Renderer;
    double Background[3];
    bool Gradient;
    bool Textured;
    bool HadCoverageKey;
  };
  struct ActorState
  {
    vtkActor* Actor;
    vtkSmartPointer<vtkProperty> Property;
    vtkSmartPointer<vtkTexture> Texture;
    vtkTypeBool ScalarVisibility;
  };
  std::vector<RendererState> Renderers;
  std::vector<vtkActor*> Hatched;
  std::vector<ActorState> Plain;
  std::vector<vtkProp*> Overlay; // visible props that are not actors (2D, volumes)
  std::vector<std::pair<vtkHatchingOutlinePass*, std::vector<double>>> Outlines;
  bool NonFlatBackground = false;

  explicit Scene(vtkRenderWindow* window)
  {
    vtkRendererCollection* renderers = window->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* renderer = renderers->GetNextItem())
    {
      RendererState state{ renderer, { 0, 0, 0 }, renderer->GetGradientBackground(),
        renderer->GetTexturedBackground(), false };
      renderer->GetBackground(state.Background);
      state.HadCoverageKey = renderer->GetInformation()->Has(vtkHatchingVectorExporter::COVERAGE());
      this->NonFlatBackground |= (state.Gradient || state.Textured) && renderer->GetErase();
      this->Renderers.push_back(state);
      for (vtkHatchingOutlinePass* outline : OutlinePasses(renderer))
      {
        this->Outlines.emplace_back(
          outline, std::vector<double>(outline->GetColor(), outline->GetColor() + 3));
      }
      vtkPropCollection* props = renderer->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp())
      {
        if (!prop->GetVisibility())
        {
          continue;
        }
        auto* actor = vtkActor::SafeDownCast(prop);
        if (actor && actor->GetMapper() && IsHatched(actor))
        {
          this->Hatched.push_back(actor);
        }
        else if (actor)
        {
          ActorState saved{ actor, vtkSmartPointer<vtkProperty>::New(), actor->GetTexture(),
            actor->GetMapper() ? actor->GetMapper()->GetScalarVisibility() : 0 };
          saved.Property->DeepCopy(actor->GetProperty());
          this->Plain.push_back(saved);
        }
        else
        {
          this->Overlay.push_back(prop);
        }
      }
    }
  }
  ~Scene() { this->Restore(); }
  Scene(const Scene&) = delete;
  void operator=(const Scene&) = delete;

  /// Flat backgrounds of the colour no prop writes in the coverage render: (0, 0, 1).
  void MarkBackgrounds()
  {
    for (const RendererState& state : this->Renderers)
    {
      state.Renderer->SetBackground(0.0, 0.0, 1.0);
      state.Renderer->GradientBackgroundOff();
      state.Renderer->TexturedBackgroundOff();
    }
  }

  /// Hatched props write their coverage, outlines full coverage, plain actors black,
  /// the rest is hidden.
  void EnterCoverage()
  {
    this->MarkBackgrounds();
    for (const RendererState& state : this->Renderers)
    {
      state.Renderer->GetInformation()->Set(vtkHatchingVectorExporter::COVERAGE(), 1);
    }
    for (auto& outline : this->Outlines)
    {
      outline.first->SetColor(1.0, 1.0, 0.0);
    }
    for (const ActorState& state : this->Plain)
    {
      vtkProperty* property = state.Actor->GetProperty();
      property->LightingOff();
      property->SetColor(0.0, 0.0, 0.0);
      property->SetEdgeColor(0.0, 0.0, 0.0);
      state.Actor->SetTexture(nullptr);
      if (state.Actor->GetMapper())
      {
        state.Actor->GetMapper()->ScalarVisibilityOff();
      }
    }
    for (vtkProp* prop : this->Overlay)
    {
      prop->VisibilityOff();
    }
  }

  /// Only the props that are not actors, on the marked backgrounds.
  void EnterOverlay()
  {
    this->MarkBackgrounds();
    for (vtkActor* actor : this->Hatched)
    {
      actor->VisibilityOff();
    }
    for (const ActorState& state : this->Plain)
    {
      state.Actor->VisibilityOff();
    }
  }

  void Restore()
  {
    for (const RendererState& state : this->Renderers)
    {
      state.Renderer->SetBackground(state.Background);
      state.Renderer->SetGradientBackground(state.Gradient);
      state.Renderer->SetTexturedBackground(state.Textured);
      if (!state.HadCoverageKey)
      {
        state.Renderer->GetInformation()->Remove(vtkHatchingVectorExporter::COVERAGE());
      }
    }
    for (auto& outline : this->Outlines)
    {
      outline.first->SetColor(outline.second.data());
    }
    for (const ActorState& state : this->Plain)
    {
      state.Actor->VisibilityOn();
      state.Actor->GetProperty()->DeepCopy(state.Property);
      state.Actor->SetTexture(state.Texture);
      if (state.Actor->GetMapper())
      {
        state.Actor->GetMapper()->SetScalarVisibility(state.ScalarVisibility);
      }
    }
    for (vtkActor* actor : this->Hatched)
    {
      actor->VisibilityOn();
    }
    for (vtkProp* prop : this->Overlay)
    {
      prop->VisibilityOn();
    }
  }
};

/// A closed outline, in window pixels (y up), and its colour.
struct Loop
{
  std::vector<double> XY;
  double Color[3] = { 0, 0, 0 };
};

/**
 * Douglas-Peucker simplification of the closed loop `xy` (x, y pairs): no point of the
 * loop is farther than `tolerance` from the simplified one. vtkDecimatePolylineFilter
 * bounds each removal's distance to its neighbours' chord only, so its errors add up
 * along a loop (and it takes small loops down to a segment); this bounds the distance
 * to the level line itself.
 */
void Simplify(const std::vector<double>& xy, double tolerance, std::vector<double>& out)
{
  const size_t n = xy.size() / 2;
  out.clear();
  if (tolerance <= 0.0 || n < 4)
  {
    out = xy;
    return;
  }
  // split the loop at its first point and the point farthest from it
  size_t far = 0;
  double farthest = -1.0;
  for (size_t i = 1; i < n; ++i)
  {
    const double d = std::hypot(xy[2 * i] - xy[0], xy[2 * i + 1] - xy[1]);
    if (d > farthest)
    {
      farthest = d;
      far = i;
    }
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  std::vector<std::pair<size_t, size_t>> spans{ { 0, far }, { far, n } }; // n: point 0 again
  const double tolerance2 = tolerance * tolerance;
  while (!spans.empty())
  {
    const auto span = spans.back();
    spans.pop_back();
    const size_t a = span.first;
    const size_t b = span.second % n;
    const double ax = xy[2 * a], ay = xy[2 * a + 1];
    const double dx = xy[2 * b] - ax, dy = xy[2 * b + 1] - ay;
    const double length2 = dx * dx + dy * dy;
    double worst = -1.0;
    size_t at = a;
    for (size_t i = a + 1; i < span.second; ++i)
    {
      const double px = xy[2 * i] - ax, py = xy[2 * i + 1] - ay;
      double d2;
      if (length2 > 0.0)
      {
        const double t = std::max(0.0, std::min(1.0, (px * dx + py * dy) / length2));
        const double ex = px - t * dx, ey = py - t * dy;
        d2 = ex * ex + ey * ey;
      }
      else
      {
        d2 = px * px + py * py;
      }
      if (d2 > worst)
      {
        worst = d2;
        at = i;
      }
    }
    if (worst > tolerance2)
    {
      keep[at] = 1;
      spans.emplace_back(a, at);
      spans.emplace_back(at, span.second);
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (keep[i])
    {
      out.push_back(xy[2 * i]);
      out.push_back(xy[2 * i + 1]);
    }
  }
}

/**
 * The 0.5 level lines of channel `channel` of `picture` (rendered at `scale` times the
 * window), closed (the picture is padded with 0), joined into polylines and simplified
 * within `tolerance` window pixels.
 */
std::vector<Loop> LevelLines(const Picture& picture, int channel, int scale, double tolerance)
{
  const int w = picture.Width;
  const int h = picture.Height;
  vtkNew<vtkImageData> field;
  // pixel (i, j) covers [i, i+1] / scale: its centre is at (i + 0.5) / scale; the
  // padding column and row are at index 0
  field->SetDimensions(w + 2, h + 2, 1);
  field->SetSpacing(1.0 / scale, 1.0 / scale, 1.0);
  field->SetOrigin(-0.5 / scale, -0.5 / scale, 0.0);
  field->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* values = static_cast<unsigned char*>(field->GetScalarPointer());
  const size_t rowLength = static_cast<size_t>(w) + 2;
  std::fill(values, values + rowLength * (h + 2), static_cast<unsigned char>(0));
  for (int y = 0; y < h; ++y)
  {
    unsigned char* row = values + (y + 1) * rowLength + 1;
    for (int x = 0; x < w; ++x)
    {
      row[x] = picture.At(x, y)[channel];
    }
  }
  vtkNew<vtkFlyingEdges2D> contour;
  contour->SetInputData(field);
  contour->SetValue(0, 127.5);
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(contour->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->SetMaximumLength(VTK_INT_MAX);
  stripper->Update();
  vtkPolyData* lines = stripper->GetOutput();
  std::vector<Loop> loops;
  vtkCellArray* cells = lines->GetLines();
  vtkPoints* points = lines->GetPoints();
  if (!cells || !points)
  {
    return loops;
  }
  loops.reserve(cells->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  std::vector<double> xy;
  for (cells->InitTraversal(); cells->GetNextCell(ids);)
  {
    vtkIdType n = ids->GetNumberOfIds();
    if (n > 1 && ids->GetId(0) == ids->GetId(n - 1))
    {
      --n; // closed: the first point is repeated at the end
    }
    if (n < 3)
    {
      continue;
    }
    xy.resize(2 * n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      points->GetPoint(ids->GetId(i), p);
      xy[2 * i] = p[0];
      xy[2 * i + 1] = p[1];
    }
    Loop loop;
    Simplify(xy, tolerance, loop.XY);
    if (loop.XY.size() < 6)
    {
      loop.XY = xy; // a small loop (a dot, a hole) keeps its level line
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

/**
 * The ink colours of the strokes: the inked pixels of `coverage` (above 1/2) are cut
 * into connected pieces (8-neighbours, as the level lines may join pieces at a corner),
 * each piece gets the mean colour of its pixels in the ordinary render `color` (its
 * fully inked pixels; a piece without any, its most inked pixel unmixed from `paper`),
 * and each loop the colour of the piece next to its first point. So an outline and the
 * holes inside it always get one colour, and fall in one even-odd path.
 */
void InkColors(std::vector<Loop>& loops, const Picture& coverage, const Picture& color, int scale,
  const double paper[3], const double fallback[3])
{
  const int w = coverage.Width;
  const int h = coverage.Height;
  std::vector<int> label(static_cast<size_t>(w) * h, -1);
  std::vector<std::array<double, 4>> pieces; // colour sum, weight
  std::vector<int> best;                     // a piece's most inked pixel
  std::vector<int> stack;
  for (int start = 0; start < w * h; ++start)
  {
    if (label[start] >= 0 || coverage.RGB[3 * start] <= 127)
    {
      continue;
    }
    const int id = static_cast<int>(pieces.size());
    pieces.push_back({ 0.0, 0.0, 0.0, 0.0 });
    best.push_back(start);
    label[start] = id;
    stack.assign(1, start);
    while (!stack.empty())
    {
      const int i = stack.back();
      stack.pop_back();
      const unsigned char a = coverage.RGB[3 * i];
      if (a >= 230)
      {
        const unsigned char* c = &color.RGB[3 * i];
        for (int k = 0; k < 3; ++k)
        {
          pieces[id][k] += c[k] / 255.0;
        }
        pieces[id][3] += 1.0;
      }
      if (a > coverage.RGB[3 * best[id]])
      {
        best[id] = i;
      }
      const int x = i % w;
      const int y = i / w;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int nx = x + dx;
          const int ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h)
          {
            continue;
          }
          const int n = ny * w + nx;
          if (label[n] < 0 && coverage.RGB[3 * n] > 127)
          {
            label[n] = id;
            stack.push_back(n);
          }
        }
      }
    }
  }
  std::vector<std::array<double, 3>> colors(pieces.size());
  for (size_t id = 0; id < pieces.size(); ++id)
  {
    if (pieces[id][3] > 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        colors[id][k] = pieces[id][k] / pieces[id][3];
      }
      continue;
    }
    // ink = (c - (1 - a) paper) / a
    const int i = best[id];
    const double a = coverage.RGB[3 * i] / 255.0;
    for (int k = 0; k < 3; ++k)
    {
      const double value = (color.RGB[3 * i + k] / 255.0 - (1.0 - a) * paper[k]) / a;
      colors[id][k] = std::min(1.0, std::max(0.0, value));
    }
  }
  for (Loop& loop : loops)
  {
    const int cx = static_cast<int>(std::floor(loop.XY[0] * scale));
    const int cy = static_cast<int>(std::floor(loop.XY[1] * scale));
    int piece = -1;
    int most = 127;
    for (int y = std::max(0, cy - 1); y <= std::min(h - 1, cy + 1); ++y)
    {
      for (int x = std::max(0, cx - 1); x <= std::min(w - 1, cx + 1); ++x)
      {
        const int i = y * w + x;
        if (coverage.RGB[3 * i] > most)
        {
          most = coverage.RGB[3 * i];
          piece = label[i];
        }
      }
    }
    const double* rgb = piece >= 0 ? colors[piece].data() : fallback;
    std::copy(rgb, rgb + 3, loop.Color);
  }
}

/// Fill `loops` (grouped by colour, quantized to 1/32) with the even-odd rule.
void FillLoops(cairo_t* cr, const std::vector<Loop>& loops, double height)
{
  std::map<int, std::vector<const Loop*>> groups;
  for (const Loop& loop : loops)
  {
    int key = 0;
    for (int k = 0; k < 3; ++k)
    {
      key =
        key * 32 + static_cast<int>(std::lround(std::min(1.0, std::max(0.0, loop.Color[k])) * 31));
    }
    groups[key].push_back(&loop);
  }
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  for (const auto& group : groups)
  {
    const int key = group.first;
    cairo_set_source_rgb(cr, (key / 1024) / 31.0, ((key / 32) % 32) / 31.0, (key % 32) / 31.0);
    cairo_new_path(cr);
    for (const Loop* loop : group.second)
    {
      const std::vector<double>& xy = loop->XY;
      cairo_move_to(cr, xy[0], height - xy[1]);
      for (size_t i = 2; i < xy.size(); i += 2)
      {
        cairo_line_to(cr, xy[i], height - xy[i + 1]);
      }
      cairo_close_path(cr);
    }
    cairo_fill(cr);
  }
}

/**
 * Paint `color` where `alpha` (0..255 per pixel of the magnified picture, rows bottom
 * to top) is not 0, as one image cropped to those pixels, scaled to window pixels.
 */
void PaintRaster(cairo_t* cr, const Picture& color, const std::vector<unsigned char>& alpha,
  int scale, double height)
{
  const int w = color.Width;
  const int h = color.Height;
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (alpha[static_cast<size_t>(y) * w + x])
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < x0)
  {
    return;
  }
  const int cw = x1 - x0 + 1;
  const int ch = y1 - y0 + 1;
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, cw, ch);
  if (cairo_surface_status(image) != CAIRO_STATUS_SUCCESS)
  {
    cairo_surface_destroy(image);
    return;
  }
  cairo_surface_flush(image);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int row = 0; row < ch; ++row)
  {
    const int y = y1 - row; // cairo's rows go top to bottom
    auto* out = reinterpret_cast<uint32_t*>(data + static_cast<size_t>(row) * stride);
    for (int col = 0; col < cw; ++col)
    {
      const int x = x0 + col;
      const uint32_t a = alpha[static_cast<size_t>(y) * w + x];
      const unsigned char* c = color.At(x, y);
      // premultiplied, native-endian ARGB
      const uint32_t r = (c[0] * a + 127) / 255;
      const uint32_t g = (c[1] * a + 127) / 255;
      const uint32_t b = (c[2] * a + 127) / 255;
      out[col] = (a << 24) | (r << 16) | (g << 8) | b;
    }
  }
  cairo_surface_mark_dirty(image);
  cairo_save(cr);
  // window pixels: the crop's top left corner is at (x0, h - 1 - y1) magnified pixels
  cairo_translate(
    cr, static_cast<double>(x0) / scale, height - static_cast<double>(y1 + 1) / scale);
  cairo_scale(cr, 1.0 / scale, 1.0 / scale);
  cairo_set_source_surface(cr, image, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(image);
}

bool EndsWith(const std::string& name, const std::string& extension)
{
  if (name.size() < extension.size())
  {
    return false;
  }
  std::string tail = name.substr(name.size() - extension.size());
  std::transform(tail.begin(), tail.end(), tail.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == extension;
}
}

//------------------------------------------------------------------------------
vtkHatchingVectorExporter::vtkHatchingVectorExporter() = default;

//------------------------------------------------------------------------------
vtkHatchingVectorExporter::~vtkHatchingVectorExporter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkHatchingVectorExporter::SetRenderWindow(vtkRenderWindow* window)
{
  if (this->RenderWindow != window)
  {
    this->RenderWindow = window;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkHatchingVectorExporter::GetRenderWindow()
{
  return this->RenderWindow;
}

//------------------------------------------------------------------------------
void vtkHatchingVectorExporter::Write()
{
  this->WriteData();
}

//------------------------------------------------------------------------------
bool vtkHatchingVectorExporter::IsCoverageRender(vtkRenderer* renderer)
{
  vtkInformation* info = renderer ? renderer->GetInformation() : nullptr;
  return info && info->Has(COVERAGE()) && info->Get(COVERAGE()) == 1;
}

//------------------------------------------------------------------------------
int vtkHatchingVectorExporter::ResolveFormat() const
{
  if (this->Format != FromExtension)
  {
    return this->Format;
  }
  const std::string name = this->FileName ? this->FileName : "";
  if (EndsWith(name, ".svg"))
  {
    return SVG;
  }
  if (EndsWith(name, ".pdf"))
  {
    return PDF;
  }
  return FromExtension;
}

//------------------------------------------------------------------------------
void vtkHatchingVectorExporter::WriteData()
{
  this->NumberOfPaths = 0;
  this->NumberOfPoints = 0;
  this->StrokesAsRaster = false;
  this->Written = false;
  vtkRenderWindow* window = this->RenderWindow;
  if (!window)
  {
    vtkErrorMacro("No render window to export: SetRenderWindow() first. Nothing written.");
    return;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No file name: SetFileName() first. Nothing written.");
    return;
  }
  const std::string fileName = this->FileName;
  const int format = this->ResolveFormat();
  if (format == FromExtension)
  {
    vtkErrorMacro("Cannot tell the format of '" << fileName
                                                << "': name it .svg or .pdf, or call "
                                                   "SetFormatToSVG() / SetFormatToPDF(). "
                                                   "Nothing written.");
    return;
  }
  const int* size = window->GetSize();
  const int width = size[0];
  const int height = size[1];
  if (width <= 0 || height <= 0)
  {
    vtkErrorMacro(
      "The render window has no size (" << width << " x " << height << "). Nothing written.");
    return;
  }
  Scene scene(window);
  if (scene.Hatched.empty())
  {
    vtkErrorMacro("The render window has no visible hatched prop (an actor drawn by "
                  "vtkHatchingPolyDataMapper or vtkHatchingCompositePolyDataMapper): "
                  "there are no strokes to write as vectors. Nothing written; save a "
                  "picture with vtkWindowToImageFilter instead.");
    return;
  }
  // the file is written beside its place and renamed when complete
  const std::string partial = fileName + ".part";
  {
    std::ofstream probe(partial, std::ios::binary);
    if (!probe)
    {
      vtkErrorMacro("Cannot write '" << fileName << "' (its folder does not exist or is not "
                                     << "writable). Nothing written.");
      return;
    }
  }
  std::remove(partial.c_str());

  const int scale = this->Magnification;
  // the ordinary picture (colours), the coverage, and the props that are not actors
  // the coverage first; the ordinary picture only when colours or rasters need it. The
  // renders are read from the back buffer and not shown: the window keeps its picture.
  const vtkTypeBool swap = window->GetSwapBuffers();
  window->SwapBuffersOff();
  scene.EnterCoverage();
  const Picture coverage = Grab(window, scale);
  scene.Restore();
  Picture overlay;
  if (!scene.Overlay.empty())
  {
    scene.EnterOverlay();
    overlay = Grab(window, scale);
    scene.Restore();
  }
  if (coverage.RGB.empty() || (!scene.Overlay.empty() && overlay.Width != coverage.Width))
  {
    window->SetSwapBuffers(swap);
    vtkErrorMacro("Could not read the window's pictures back. Nothing written.");
    return;
  }

  // the strokes' outlines
  std::vector<Loop> ink = LevelLines(coverage, 0, scale, this->SimplificationTolerance);
  vtkIdType points = 0;
  for (const Loop& loop : ink)
  {
    points += static_cast<vtkIdType>(loop.XY.size() / 2);
  }
  this->NumberOfPaths = static_cast<vtkIdType>(ink.size());
  this->NumberOfPoints = points;
  this->StrokesAsRaster =
    this->NumberOfPaths > this->MaximumNumberOfPaths || points > this->MaximumNumberOfPoints;
  if (this->StrokesAsRaster)
  {
    vtkWarningMacro("The view has "
      << this->NumberOfPaths << " stroke outlines with " << points
      << " points, more than the caps (MaximumNumberOfPaths " << this->MaximumNumberOfPaths
      << ", MaximumNumberOfPoints " << this->MaximumNumberOfPoints
      << "): the strokes are embedded as a raster in '" << fileName << "'.");
    ink.clear();
  }
  // one ink colour for every stroke: the styles' ink, without ink from colour, edges or
  // outlines of another colour
  double inkColor[3] = { 0, 0, 0 };
  double paper[3] = { 1, 1, 1 };
  if (vtkHatchingStyle* style = StyleOf(scene.Hatched[0]))
  {
    style->GetInkColor(inkColor);
    style->GetPaperColor(paper);
  }
  auto same = [](const double* a, const double* b)
  { return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]) < 1e-6; };
  bool uniformInk = true;
  for (vtkActor* actor : scene.Hatched)
  {
    vtkHatchingStyle* style = StyleOf(actor);
    vtkProperty* property = actor->GetProperty();
    uniformInk &= style && !style->GetInkFromColor() && same(style->GetInkColor(), inkColor) &&
      (!property->GetEdgeVisibility() || same(property->GetEdgeColor(), inkColor));
  }
  for (const auto& outline : scene.Outlines)
  {
    uniformInk &= same(outline.second.data(), inkColor);
  }
  // rasters: plain actors (and non-flat backgrounds) below the strokes, the rest above
  const size_t pixels = static_cast<size_t>(coverage.Width) * coverage.Height;
  std::vector<unsigned char> below(pixels, 0), above;
  bool belowUsed = this->StrokesAsRaster;
  for (size_t i = 0; i < pixels; ++i)
  {
    const unsigned char* c = &coverage.RGB[3 * i];
    const int background = scene.NonFlatBackground ? 0 : c[2];
    // the hatched and background marks sum to 1 (to rounding) where they blend
    const int alpha = this->StrokesAsRaster ? 255 : std::max(0, 255 - c[1] - background);
    below[i] = static_cast<unsigned char>(alpha < 8 ? 0 : std::min(255, alpha));
    belowUsed |= below[i] != 0;
  }
  if (!scene.Overlay.empty())
  {
    above.assign(pixels, 0);
    for (size_t i = 0; i < pixels; ++i)
    {
      const unsigned char* o = &overlay.RGB[3 * i];
      const int distance = std::max(std::max(int(o[0]), int(o[1])), 255 - int(o[2]));
      above[i] = static_cast<unsigned char>(std::min(255, 2 * distance));
    }
  }
  Picture color;
  if (!uniformInk || belowUsed || !above.empty())
  {
    color = Grab(window, scale);
  }
  window->SetSwapBuffers(swap);
  if (!color.RGB.empty() && (color.Width != coverage.Width || color.Height != coverage.Height))
  {
    vtkErrorMacro("Could not read the window's pictures back. Nothing written.");
    return;
  }
  if (uniformInk)
  {
    for (Loop& loop : ink)
    {
      std::copy(inkColor, inkColor + 3, loop.Color);
    }
  }
  else
  {
    InkColors(ink, coverage, color, scale, paper, inkColor);
  }
  // the paper of hatched surfaces where it is not the background's colour
  bool surfacePaper = false;
  for (const auto& state : scene.Renderers)
  {
    surfacePaper |= !same(state.Background, paper) && state.Renderer->GetErase();
  }
  std::vector<Loop> paperLoops;
  if (surfacePaper && !this->StrokesAsRaster)
  {
    paperLoops = LevelLines(coverage, 1, scale, this->SimplificationTolerance);
    for (Loop& loop : paperLoops)
    {
      std::copy(paper, paper + 3, loop.Color);
    }
  }
  // write
  const double pageScale = format == PDF ? 72.0 / this->DPI : 1.0;
  cairo_surface_t* surface = format == PDF
    ? cairo_pdf_surface_create(partial.c_str(), width * pageScale, height * pageScale)
    : cairo_svg_surface_create(partial.c_str(), width, height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
  {
    vtkErrorMacro("Cannot write '" << fileName
                                   << "': " << cairo_status_to_string(cairo_surface_status(surface))
                                   << ". Nothing written.");
    cairo_surface_destroy(surface);
    std::remove(partial.c_str());
    return;
  }
  if (format == SVG)
  {
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
    // one user unit per window pixel, sized in pixels (cairo_svg_surface_set_document_unit
    // came with cairo 1.16; before, the size is in points)
    cairo_svg_surface_set_document_unit(surface, CAIRO_SVG_UNIT_PX);
#endif
  }
  else
  {
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "vtkHatching");
#endif
  }
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, pageScale, pageScale);
  cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
  // backgrounds, renderer by renderer, in their viewports
  for (const auto& state : scene.Renderers)
  {
    if (!state.Renderer->GetErase() || state.Renderer->GetLayer() > 0)
    {
      continue;
    }
    const double* viewport = state.Renderer->GetViewport();
    cairo_set_source_rgb(cr, state.Background[0], state.Background[1], state.Background[2]);
    cairo_rectangle(cr, viewport[0] * width, (1.0 - viewport[3]) * height,
      (viewport[2] - viewport[0]) * width, (viewport[3] - viewport[1]) * height);
    cairo_fill(cr);
  }
  FillLoops(cr, paperLoops, height);
  if (belowUsed)
  {
    PaintRaster(cr, color, below, scale, height);
  }
  FillLoops(cr, ink, height);
  if (!above.empty())
  {
    PaintRaster(cr, color, above, scale, height);
  }
  cairo_show_page(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const cairo_status_t status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS)
  {
    vtkErrorMacro("Writing '" << fileName << "' failed: " << cairo_status_to_string(status)
                              << ". Nothing written.");
    std::remove(partial.c_str());
    return;
  }
  if (std::rename(partial.c_str(), fileName.c_str()) != 0)
  {
    vtkErrorMacro(
      "Cannot move the written file into place as '" << fileName << "'. Nothing written.");
    std::remove(partial.c_str());
    return;
  }
  this->Written = true;
}

//------------------------------------------------------------------------------
void vtkHatchingVectorExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->RenderWindow.Get() << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Format: " << this->Format << "\n";
  os << indent << "Magnification: " << this->Magnification << "\n";
  os << indent << "SimplificationTolerance: " << this->SimplificationTolerance << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
  os << indent << "MaximumNumberOfPaths: " << this->MaximumNumberOfPaths << "\n";
  os << indent << "MaximumNumberOfPoints: " << this->MaximumNumberOfPoints << "\n";
  os << indent << "NumberOfPaths: " << this->NumberOfPaths << "\n";
  os << indent << "NumberOfPoints: " << this->NumberOfPoints << "\n";
  os << indent << "StrokesAsRaster: " << this->StrokesAsRaster << "\n";
  os << indent << "Written: " << this->Written << "\n";
}
