// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPointAttributes.h"

#include "vtkHatchingMath.h"
#include "vtkHatchingStyle.h"

#include "vtkAOSDataArrayTemplate.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkHatchingPointAttributes);

namespace
{
// Calls add(ids, p, st) for every triangle of `poly` (polygons as fans, strips as their
// triangles) with its corners' ids, positions and coordinates, for points xyz and
// coordinates st of the types that the arrays hold, `pc` and `sc` components each.
template <typename PointType, typename CoordType, typename Add>
void ForEachTriangle(
  vtkPolyData* poly, const PointType* xyz, int pc, const CoordType* st, int sc, Add&& add)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  auto addTriangle = [&](vtkIdType i0, vtkIdType i1, vtkIdType i2)
  {
    const vtkIdType ids[3] = { i0, i1, i2 };
    for (const vtkIdType id : ids)
    {
      if (id < 0 || id >= n)
      {
        return; // a malformed cell: nothing from it (and no read past the arrays)
      }
    }
    glm::dvec3 p[3];
    glm::dvec2 c[3];
    for (int k = 0; k < 3; ++k)
    {
      const PointType* x = xyz + ids[k] * pc;
      const CoordType* t = st + ids[k] * sc;
      p[k] = glm::dvec3(x[0], x[1], x[2]);
      c[k] = glm::dvec2(t[0], t[1]);
    }
    add(ids, p, c);
  };
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  auto polys = vtk::TakeSmartPointer(poly->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(npts, pts);
    for (vtkIdType k = 2; k < npts; ++k)
    {
      addTriangle(pts[0], pts[k - 1], pts[k]);
    }
  }
  auto strips = vtk::TakeSmartPointer(poly->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    strips->GetCurrentCell(npts, pts);
    for (vtkIdType k = 2; k < npts; ++k)
    {
      addTriangle(pts[k - 2], pts[k - 1], pts[k]);
    }
  }
}

// The values of an array of T in place, or a copy as T of an array of another type.
template <typename T>
const T* ValuesOf(vtkDataArray* array, std::vector<T>& copy)
{
  if (auto* typed = vtkAOSDataArrayTemplate<T>::FastDownCast(array))
  {
    return typed->GetPointer(0);
  }
  copy.resize(static_cast<std::size_t>(array->GetNumberOfValues()));
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    copy[static_cast<std::size_t>(i)] = static_cast<T>(array->GetVariantValue(i).ToDouble());
  }
  return copy.data();
}

// ForEachTriangle with the arrays' values as the types they hold (float or double read
// in place, others copied as double).
template <typename Add>
void ForEachTriangleOf(vtkPolyData* poly, vtkDataArray* coords, Add&& add)
{
  vtkDataArray* points = poly->GetPoints()->GetData();
  const int pc = points->GetNumberOfComponents();
  const int sc = coords->GetNumberOfComponents();
  std::vector<float> floatPoints;
  std::vector<double> doublePoints;
  std::vector<float> floatCoords;
  std::vector<double> doubleCoords;
  const bool doubleP = points->GetDataType() != VTK_FLOAT;
  const bool doubleC = coords->GetDataType() != VTK_FLOAT;
  if (doubleP && doubleC)
  {
    ForEachTriangle(
      poly, ValuesOf(points, doublePoints), pc, ValuesOf(coords, doubleCoords), sc, add);
  }
  else if (doubleP)
  {
    ForEachTriangle(
      poly, ValuesOf(points, doublePoints), pc, ValuesOf(coords, floatCoords), sc, add);
  }
  else if (doubleC)
  {
    ForEachTriangle(
      poly, ValuesOf(points, floatPoints), pc, ValuesOf(coords, doubleCoords), sc, add);
  }
  else
  {
    ForEachTriangle(
      poly, ValuesOf(points, floatPoints), pc, ValuesOf(coords, floatCoords), sc, add);
  }
}

// The metric of the texture coordinates at every point (vtkHatching::TriangleTCoordMetric
// of the triangles around it, weighted by their areas; isotropic where none has area)
// as (H_ss, H_st) (the trace is 1), from which the vertex shader takes the per-axis
// octaves of the style's pattern axes (vtkHatching::OctaveAxes). Computed when the
// buffers are built, so the fragment shader takes one input instead of the position's
// derivatives and a log2 per pixel. The sums go straight into the output (fresh memory
// is paid for by the page on millions of points: as little of it as possible).
void ComputeTCoordMetric(vtkPolyData* poly, vtkDataArray* tcoords, vtkFloatArray* out)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  out->SetNumberOfComponents(2);
  out->SetNumberOfTuples(n);
  float* sum = out->GetPointer(0);
  std::fill(sum, sum + 2 * n, 0.0f);
  std::vector<float> weight(static_cast<std::size_t>(n), 0.0f);
  ForEachTriangleOf(poly, tcoords,
    [&](const vtkIdType ids[3], const glm::dvec3 p[3], const glm::dvec2 c[3])
    {
      glm::dvec3 H;
      if (vtkHatching::TriangleTCoordMetric(p, c, H))
      {
        const double area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k)
        {
          sum[2 * ids[k]] += static_cast<float>(area * H.x);
          sum[2 * ids[k] + 1] += static_cast<float>(area * H.y);
          weight[ids[k]] += static_cast<float>(area);
        }
      }
    });
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float w = weight[static_cast<std::size_t>(i)];
    sum[2 * i] = w > 0.0f ? sum[2 * i] / w : 0.5f; // none with area: isotropic
    sum[2 * i + 1] = w > 0.0f ? sum[2 * i + 1] / w : 0.0f;
  }
}

// The frame of the coordinates at every point (vtkHatching::TriangleCoordinateFrame of
// the triangles around it, weighted by their areas; zero where none has one): dP/ds in
// `ts`, dP/dt in `tt`, from which the vertex shader takes the octave level (the screen's
// change of the pattern coordinates there), so the fragment shader needs no derivatives,
// no length and no logarithm for it.
void ComputeCoordinateFrame(
  vtkPolyData* poly, vtkDataArray* coords, vtkFloatArray* ts, vtkFloatArray* tt)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  ts->SetNumberOfComponents(3);
  ts->SetNumberOfTuples(n);
  tt->SetNumberOfComponents(3);
  tt->SetNumberOfTuples(n);
  float* s = ts->GetPointer(0);
  float* t = tt->GetPointer(0);
  std::fill(s, s + 3 * n, 0.0f);
  std::fill(t, t + 3 * n, 0.0f);
  std::vector<float> weight(static_cast<std::size_t>(n), 0.0f);
  ForEachTriangleOf(poly, coords,
    [&](const vtkIdType ids[3], const glm::dvec3 p[3], const glm::dvec2 c[3])
    {
      glm::dvec3 Ts;
      glm::dvec3 Tt;
      if (vtkHatching::TriangleCoordinateFrame(p, c, Ts, Tt))
      {
        const double area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
        for (int k = 0; k < 3; ++k)
        {
          for (int j = 0; j < 3; ++j)
          {
            s[3 * ids[k] + j] += static_cast<float>(area * Ts[j]);
            t[3 * ids[k] + j] += static_cast<float>(area * Tt[j]);
          }
          weight[ids[k]] += static_cast<float>(area);
        }
      }
    });
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float w = weight[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j)
    {
      s[3 * i + j] = w > 0.0f ? s[3 * i + j] / w : 0.0f;
      t[3 * i + j] = w > 0.0f ? t[3 * i + j] / w : 0.0f;
    }
  }
}
}

//------------------------------------------------------------------------------
vtkHatchingPointAttributes::vtkHatchingPointAttributes() = default;

//------------------------------------------------------------------------------
vtkHatchingPointAttributes::~vtkHatchingPointAttributes() = default;

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPointAttributes::GetToneArray(vtkPolyData* input, vtkHatchingStyle* style)
{
  if (style->GetToneSource() == vtkHatchingStyle::ToneFromLight || !input)
  {
    return nullptr;
  }
  vtkObject* owner = this->Owner ? this->Owner : this;
  vtkAbstractArray* array = input->GetPointData()->GetAbstractArray(style->GetToneArrayName());
  if (!array)
  {
    // a cell array: one flat tone per cell, through the per-cell buffer
    array = input->GetCellData()->GetAbstractArray(style->GetToneArrayName());
  }
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  const vtkMTimeType checked = std::max(input->GetMTime(), style->GetToneMTime());
  if (!data && checked != this->WarnedToneTime)
  {
    this->WarnedToneTime = checked;
    if (array)
    {
      vtkWarningWithObjectMacro(owner,
        "The tone array '" << style->GetToneArrayName() << "' is not numeric ("
                           << array->GetClassName() << "); the light sets the tone instead.");
    }
    else
    {
      vtkWarningWithObjectMacro(owner,
        "The input has no point array '" << style->GetToneArrayName()
                                         << "' (nor cell array) for the tone; the "
                                            "light sets the tone instead.");
    }
  }
  return data;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPointAttributes::GetCurvatureCoordinates(
  vtkPolyData* input, vtkHatchingStyle* style, bool warn)
{
  if (!input)
  {
    return nullptr;
  }
  const char* name = style->GetCurvatureCoordinatesArrayName();
  vtkAbstractArray* array = input->GetPointData()->GetAbstractArray(name);
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (data && data->GetNumberOfComponents() == 2 &&
    data->GetNumberOfTuples() == input->GetNumberOfPoints())
  {
    return data;
  }
  if (warn && (input->GetMTime() != this->WarnedCurvatureTime || this->WarnedCurvatureName != name))
  {
    this->WarnedCurvatureTime = input->GetMTime();
    this->WarnedCurvatureName = name;
    vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
      "Curvature-aligned strokes need the 2-component numeric point array '"
        << name << "'" << (array ? " (the input's has the wrong type or size)" : "")
        << " made by vtkCurvatureStrokeCoordinates (after vtkPrincipalCurvatureDirections); "
           "the strokes are placed in object space (triplanar) instead.");
  }
  return nullptr;
}

//------------------------------------------------------------------------------
bool vtkHatchingPointAttributes::NeedsRebuild(
  vtkHatchingStyle* style, bool octaveAxes, int frame, bool lightmapArray, bool toneFromData) const
{
  // the curvature attribute is taken from the array the style names
  if (this->CurvatureArrayBuilt != style->GetCurvatureCoordinatesArrayName() ||
    this->SeamArrayBuilt != style->GetCurvatureSeamDistanceArrayName())
  {
    return true;
  }
  // the per-axis octave attribute, built once the shader needs it (and then kept)
  if (octaveAxes && !this->OctaveAxesBuilt)
  {
    return true;
  }
  // the frame of the coordinates the octave level is taken from
  if (frame != this->FrameBuilt)
  {
    return true;
  }
  // the lightmap attribute is taken from the array the style names
  if (this->LightmapArrayBuilt != (lightmapArray ? style->GetLightmapArrayName() : ""))
  {
    return true;
  }
  // the tone attribute depends on the style's tone settings, not on the mapper's time
  return toneFromData && style->GetToneMTime() > this->ToneBuildTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkHatchingPointAttributes::Build(vtkOpenGLVertexBufferObjectGroup* vbos,
  vtkOpenGLRenderWindow* window, vtkPolyData* input, vtkHatchingStyle* style, bool octaveAxes,
  int frame, vtkDataArray* curvature, vtkDataArray* seams, vtkDataArray* pointTone,
  vtkDataArray* lightmap)
{
  vtkDataArray* tcoords = input ? input->GetPointData()->GetTCoords() : nullptr;
  if (tcoords && tcoords->GetNumberOfComponents() != 2 && tcoords->GetNumberOfComponents() != 3)
  {
    tcoords = nullptr;
  }
  vbos->CacheDataArray("hatchTCoordMC", tcoords, window->GetVBOCache(), VTK_FLOAT);
  // the per-axis octave measure of 2D patterns on those coordinates, when drawn so
  vtkNew<vtkFloatArray> metric;
  this->OctaveAxesBuilt = tcoords && input && octaveAxes;
  if (this->OctaveAxesBuilt)
  {
    ComputeTCoordMetric(input, tcoords, metric);
  }
  vbos->CacheDataArray("hatchMetricMC", this->OctaveAxesBuilt ? metric.GetPointer() : nullptr,
    window->GetVBOCache(), VTK_FLOAT);

  // curvature-aligned stroke coordinates, whatever the mode (a mode change then needs
  // no rebuild)
  this->CurvatureArrayBuilt = style->GetCurvatureCoordinatesArrayName();
  vbos->CacheDataArray("hatchStrokeUVMC", curvature, window->GetVBOCache(), VTK_FLOAT);
  this->SeamArrayBuilt = style->GetCurvatureSeamDistanceArrayName();
  vbos->CacheDataArray("hatchSeamMC", seams, window->GetVBOCache(), VTK_FLOAT);

  // the frame of the coordinates the pattern is placed by, for the octave level per
  // vertex (when the draw takes it so)
  vtkDataArray* frameCoords = frame == TCoordFrame ? tcoords
    : frame == CurvatureFrame                      ? curvature
                                                   : nullptr;
  vtkNew<vtkFloatArray> frameS;
  vtkNew<vtkFloatArray> frameT;
  if (frameCoords && input)
  {
    ComputeCoordinateFrame(input, frameCoords, frameS, frameT);
  }
  this->FrameBuilt = frame;
  vbos->CacheDataArray(
    "hatchFrameSMC", frameCoords ? frameS.GetPointer() : nullptr, window->GetVBOCache(), VTK_FLOAT);
  vbos->CacheDataArray(
    "hatchFrameTMC", frameCoords ? frameT.GetPointer() : nullptr, window->GetVBOCache(), VTK_FLOAT);

  // tone from data: the array through the tone function, once per change
  vtkNew<vtkFloatArray> tone;
  if (pointTone)
  {
    std::vector<float> values;
    const vtkIdType nans = style->MapTone(pointTone, values);
    if (nans > 0)
    {
      vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
        "The tone array '" << pointTone->GetName() << "' has " << nans
                           << " NaN or infinite values; they are drawn as paper.");
    }
    tone->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), tone->GetPointer(0));
  }
  vbos->CacheDataArray(
    "hatchToneMC", pointTone ? tone.GetPointer() : nullptr, window->GetVBOCache(), VTK_FLOAT);
  // the lightmap's point array
  this->LightmapArrayBuilt = lightmap ? style->GetLightmapArrayName() : "";
  vbos->CacheDataArray("hatchLightmapMC", lightmap, window->GetVBOCache(), VTK_FLOAT);
  this->ToneBuildTime.Modified();
}

//------------------------------------------------------------------------------
void vtkHatchingPointAttributes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CurvatureArrayBuilt: " << this->CurvatureArrayBuilt << "\n";
  os << indent << "SeamArrayBuilt: " << this->SeamArrayBuilt << "\n";
  os << indent << "LightmapArrayBuilt: " << this->LightmapArrayBuilt << "\n";
  os << indent << "OctaveAxesBuilt: " << (this->OctaveAxesBuilt ? "On" : "Off") << "\n";
  os << indent << "FrameBuilt: " << this->FrameBuilt << "\n";
}
