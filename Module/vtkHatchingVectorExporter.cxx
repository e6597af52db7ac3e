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
#include "vtkRenderWindowInteractor.h"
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
#include <functional>
#include <map>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkHatchingVectorExporter);
vtkInformationKeyMacro(vtkHatchingVectorExporter, COVERAGE, Integer);

namespace
{
/// Outline points are written on a grid of 2 Snap = 1/8 pixel (at most Snap away).
constexpr double Snap = 1.0 / 16.0;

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

/// The window set up for the exporter's own renders while it lives: read from the back
/// buffer and not shown (the window keeps its picture), and rendered by the window
/// itself, not through its interactor. vtkWindowToImageFilter renders through the
/// interactor when the window has one, and an application's interactor may do more
/// than render: ParaView's sends the render to the view proxy, whose render sets the
/// view's backgrounds again over the coverage render's marker (which would then be
/// read as ink), a GUI toolkit's may paint the widget in its own state.
class ExporterRenders
{
public:
  explicit ExporterRenders(vtkRenderWindow* window)
    : Window(window)
    , Swap(window->GetSwapBuffers())
    , Interactor(window->GetInteractor())
  {
    window->SwapBuffersOff();
    if (this->Interactor)
    {
      window->SetInteractor(nullptr);
    }
  }
  ~ExporterRenders()
  {
    this->Window->SetSwapBuffers(this->Swap);
    if (this->Interactor)
    {
      this->Window->SetInteractor(this->Interactor);
    }
  }
  ExporterRenders(const ExporterRenders&) = delete;
  ExporterRenders& operator=(const ExporterRenders&) = delete;

private:
  vtkRenderWindow* Window;
  vtkTypeBool Swap;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
};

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
 * Channel `channel` of `picture` (rendered at `scale` times the window) as a field to
 * contour at 127.5: one value per pixel, at the pixel's centre, padded with a row and a
 * column of 0 on every side so that every level line closes.
 */
vtkSmartPointer<vtkImageData> PixelField(const Picture& picture, int channel, int scale)
{
  const int w = picture.Width;
  const int h = picture.Height;
  auto field = vtkSmartPointer<vtkImageData>::New();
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
  return field;
}

/**
 * Channel `channel` of `picture` (a coverage in 0..255, rendered at `scale` times the
 * window) as a field on `sub` x `sub` subpixels of every pixel (padded as PixelField's)
 * whose 127.5 level line encloses, in each pixel, the area the pixel's coverage says:
 * the file rasterized at the window's size has the screen's coverage in every pixel.
 *
 * The 1/2 level line of the coverage interpolated between pixel centres does not: the
 * screen draws a stroke thinner than a pixel as a peak of coverage a little above 1/2
 * (the shader's ramp is a pixel wide), whose level line encloses a small part of the
 * pixel, and a thin diagonal stroke as a chain of such peaks that the interpolation
 * cuts apart at every pixel corner; thin strokes came out thinner, broken and fainter
 * than on screen. Here the coverage interpolated bilinearly between the pixel centres
 * only says where in a pixel the ink lies (towards the inked neighbours), and a level
 * per pixel, chosen from its subpixels' values, how much of the pixel is ink. Where the
 * coverage is a ramp (the edge of a wide stroke) the level is about 1/2 and the outline
 * the interpolated one. Pixels below `faint` (specks of a few percent of a pixel, that
 * a reader does not see and that would be most of the file's paths) hold no ink.
 */
vtkSmartPointer<vtkImageData> AreaField(
  const Picture& picture, int channel, int scale, int sub, int faint)
{
  const int w = picture.Width;
  const int h = picture.Height;
  const int fw = w * sub + 2;
  const int fh = h * sub + 2;
  auto field = vtkSmartPointer<vtkImageData>::New();
  const double spacing = 1.0 / (scale * sub);
  field->SetDimensions(fw, fh, 1);
  field->SetSpacing(spacing, spacing, 1.0);
  field->SetOrigin(-0.5 * spacing, -0.5 * spacing, 0.0);
  field->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(field->GetScalarPointer());
  std::fill(values, values + static_cast<size_t>(fw) * fh, 0.0f);
  // the coverage at pixel centres, paper outside
  auto at = [&](int x, int y) -> float {
    return x < 0 || y < 0 || x >= w || y >= h ? 0.0f : picture.At(x, y)[channel] * (1.0f / 255.0f);
  };
  const int count = sub * sub;
  std::vector<float> f(count), sorted(count);
  // subpixel centres from the pixel's centre, and a tie-break towards it (where the
  // coverage is flat the ink is a dot at the centre)
  std::vector<float> ux(sub);
  for (int a = 0; a < sub; ++a)
  {
    ux[a] = (a + 0.5f) / sub - 0.5f;
  }
  std::vector<float> bump(count);
  for (int b = 0; b < sub; ++b)
  {
    for (int a = 0; a < sub; ++a)
    {
      bump[b * sub + a] = -1e-4f * (ux[a] * ux[a] + ux[b] * ux[b]);
    }
  }
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const unsigned char coverage = picture.At(x, y)[channel];
      const unsigned char v = coverage < faint ? 0 : coverage;
      float n[3][3];
      bool flat = true;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          n[dy + 1][dx + 1] = at(x + dx, y + dy);
          flat &= n[dy + 1][dx + 1] == v * (1.0f / 255.0f);
        }
      }
      float* base = values + static_cast<size_t>(y * sub + 1) * fw + x * sub + 1;
      if (v == 0 || (flat && v == 255))
      {
        const float g = v ? 255.0f : 0.0f;
        for (int b = 0; b < sub; ++b)
        {
          std::fill(
            base + static_cast<size_t>(b) * fw, base + static_cast<size_t>(b) * fw + sub, g);
        }
        continue;
      }
      for (int b = 0; b < sub; ++b)
      {
        const float v0 = ux[b];
        const int sy = v0 < 0 ? 0 : 2;
        const float ty = std::fabs(v0);
        for (int a = 0; a < sub; ++a)
        {
          const float u0 = ux[a];
          const int sx = u0 < 0 ? 0 : 2;
          const float tx = std::fabs(u0);
          const float c0 = n[1][1] + tx * (n[1][sx] - n[1][1]);
          const float c1 = n[sy][1] + tx * (n[sy][sx] - n[sy][1]);
          f[b * sub + a] = c0 + ty * (c1 - c0) + bump[b * sub + a];
        }
      }
      // the level with the pixel's coverage times `count` subpixels above it: halfway
      // between two sorted values, moving to the next pair with the fraction of a
      // subpixel
      sorted = f;
      std::sort(sorted.begin(), sorted.end(), std::greater<float>());
      const float m = v * (1.0f / 255.0f) * count;
      auto between = [&](int i) -> float
      {
        const float above = i <= 0 ? sorted[0] + 1.0f : sorted[i - 1];
        const float below = i >= count ? sorted[count - 1] - 1.0f : sorted[i];
        return 0.5f * (above + below);
      };
      const int whole = std::min(static_cast<int>(m), count);
      const float part = m - whole;
      const float level =
        between(whole) + part * (between(std::min(whole + 1, count)) - between(whole));
      for (int b = 0; b < sub; ++b)
      {
        float* row = base + static_cast<size_t>(b) * fw;
        for (int a = 0; a < sub; ++a)
        {
          row[a] = 255.0f * std::min(1.0f, std::max(0.0f, 0.5f + f[b * sub + a] - level));
        }
      }
    }
  }
  return field;
}

/**
 * The 127.5 level lines of `field` (closed: it is padded with 0), joined into loops and
 * simplified within `tolerance` window pixels.
 */
std::vector<Loop> LevelLines(vtkImageData* field, double tolerance)
{
  vtkNew<vtkFlyingEdges2D> contour;
  contour->SetInputData(field);
  contour->SetValue(0, 127.5);
  contour->Update();
  std::vector<Loop> loops;
  vtkPolyData* segments = contour->GetOutput();
  vtkCellArray* cells = segments->GetLines();
  vtkPoints* points = segments->GetPoints();
  if (!cells || !points || cells->GetNumberOfCells() == 0)
  {
    return loops;
  }
  // Every point of the level lines of a padded field is on one edge of the pixel grid
  // and ends two segments (the two cells beside its edge): the lines are loops, walked
  // from each point to its other neighbour. (vtkStripper joins general polylines, at
  // several times the cost on the millions of segments of a large view.)
  const vtkIdType count = points->GetNumberOfPoints();
  std::vector<vtkIdType> next(2 * static_cast<size_t>(count), -1);
  bool degreeTwo = true;
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (cells->InitTraversal(); degreeTwo && cells->GetNextCell(n, ids);)
    {
      if (n != 2)
      {
        degreeTwo = false;
        break;
      }
      for (int end = 0; end < 2; ++end)
      {
        const vtkIdType p = ids[end];
        const vtkIdType q = ids[1 - end];
        vtkIdType* slots = &next[2 * static_cast<size_t>(p)];
        if (slots[0] < 0)
        {
          slots[0] = q;
        }
        else if (slots[1] < 0)
        {
          slots[1] = q;
        }
        else
        {
          degreeTwo = false;
        }
      }
    }
  }
  std::vector<std::vector<vtkIdType>> chains;
  if (degreeTwo)
  {
    std::vector<char> seen(static_cast<size_t>(count), 0);
    for (vtkIdType start = 0; start < count; ++start)
    {
      if (seen[start] || next[2 * start] < 0)
      {
        continue;
      }
      std::vector<vtkIdType> chain;
      vtkIdType previous = -1;
      vtkIdType current = start;
      while (current >= 0 && !seen[current])
      {
        seen[current] = 1;
        chain.push_back(current);
        const vtkIdType* slots = &next[2 * static_cast<size_t>(current)];
        const vtkIdType following = slots[0] != previous ? slots[0] : slots[1];
        previous = current;
        current = following;
      }
      chains.push_back(std::move(chain));
    }
  }
  else
  {
    vtkNew<vtkStripper> stripper;
    stripper->SetInputData(segments);
    stripper->JoinContiguousSegmentsOn();
    stripper->SetMaximumLength(VTK_INT_MAX);
    stripper->Update();
    vtkCellArray* lines = stripper->GetOutput()->GetLines();
    points = stripper->GetOutput()->GetPoints();
    vtkNew<vtkIdList> ids;
    for (lines->InitTraversal(); lines->GetNextCell(ids);)
    {
      vtkIdType n = ids->GetNumberOfIds();
      if (n > 1 && ids->GetId(0) == ids->GetId(n - 1))
      {
        --n; // closed: the first point is repeated at the end
      }
      chains.emplace_back(ids->GetPointer(0), ids->GetPointer(0) + n);
    }
  }
  loops.reserve(chains.size());
  std::vector<double> xy;
  for (const std::vector<vtkIdType>& chain : chains)
  {
    const size_t n = chain.size();
    if (n < 3)
    {
      continue;
    }
    xy.resize(2 * n);
    for (size_t i = 0; i < n; ++i)
    {
      double p[3];
      points->GetPoint(chain[i], p);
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

/**
 * Fill `loops` (grouped by colour, quantized to 1/32) with the even-odd rule, their
 * points on a grid of 2 Snap pixels (short numbers in the file) when `snap` is Snap,
 * as they are when it is 0.
 */
void FillLoops(cairo_t* cr, const std::vector<Loop>& loops, double height, double snap)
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
      auto grid = [snap](double v)
      { return snap > 0.0 ? std::round(v * 0.5 / snap) * 2.0 * snap : v; };
      double px = grid(xy[0]), py = grid(height - xy[1]);
      cairo_move_to(cr, px, py);
      for (size_t i = 2; i < xy.size(); i += 2)
      {
        const double x = grid(xy[i]), y = grid(height - xy[i + 1]);
        if (x != px || y != py)
        {
          cairo_line_to(cr, x, y);
          px = x;
          py = y;
        }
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
  // translucency is not written: the coverage render draws every hatched prop opaque
  vtkIdType translucent = 0;
  for (vtkActor* actor : scene.Hatched)
  {
    translucent += actor->GetProperty()->GetOpacity() < 1.0 ? 1 : 0;
  }
  if (translucent > 0)
  {
    vtkWarningMacro(<< translucent << " hatched prop(s) with an opacity under 1 are written opaque "
                    << "in '" << fileName << "': their strokes hide what is behind them.");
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
  // the coverage first; the ordinary picture only when colours or rasters need it
  std::unique_ptr<ExporterRenders> renders(new ExporterRenders(window));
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
    vtkErrorMacro("Could not read the window's pictures back. Nothing written.");
    return;
  }

  // the strokes' outlines
  // outlines that hold each pixel's coverage, on 4 x 4 subpixels of the window's
  // pixels (fewer when the coverage is magnified: its pixels are already smaller);
  // pixels under 1/4 hold no ink
  const int subpixels = std::max(1, 4 / scale);
  const double snap = this->SimplificationTolerance >= Snap ? Snap : 0.0;
  std::vector<Loop> ink =
    LevelLines(AreaField(coverage, 0, scale, subpixels, 64), this->SimplificationTolerance - snap);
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
  renders.reset(); // the window as it was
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
    paperLoops = LevelLines(PixelField(coverage, 1, scale), this->SimplificationTolerance - snap);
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
  FillLoops(cr, paperLoops, height, snap);
  if (belowUsed)
  {
    PaintRaster(cr, color, below, scale, height);
  }
  FillLoops(cr, ink, height, snap);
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
