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
// Adds every triangle's metric (times its area) into the sums of its corners, metric
// as (H_ss, H_st), H_tt being 1 - H_ss, and the areas into weight. Points xyz and
// coordinates st of the types that the arrays hold, `pc` and `sc` components each.
template <typename PointType, typename CoordType>
void AddTriangleMetrics(vtkPolyData* poly, const PointType* xyz, int pc, const CoordType* st,
  int sc, float* sum, float* weight)
{
  const vtkIdType n = poly->GetNumberOfPoints();
  auto addTriangle = [&](vtkIdType i0, vtkIdType i1, vtkIdType i2)
  {
    const vtkIdType ids[3] = { i0, i1, i2 };
    for (const vtkIdType id : ids)
    {
      if (id < 0 || id >= n)
      {
        return; // a malformed cell: no metric from it (and no read past the arrays)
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
    glm::dvec3 H;
    if (vtkHatching::TriangleTCoordMetric(p, c, H))
    {
      const double area = glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
      for (const vtkIdType id : ids)
      {
        sum[2 * id] += static_cast<float>(area * H.x);
        sum[2 * id + 1] += static_cast<float>(area * H.y);
        weight[id] += static_cast<float>(area);
      }
    }
  };
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  // polygons as fans, strips as their triangles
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
  vtkDataArray* points = poly->GetPoints()->GetData();
  const int pc = points->GetNumberOfComponents();
  const int sc = tcoords->GetNumberOfComponents();
  std::vector<float> floatPoints;
  std::vector<double> doublePoints;
  std::vector<float> floatCoords;
  std::vector<double> doubleCoords;
  const bool doubleP = points->GetDataType() == VTK_DOUBLE;
  const bool doubleC = tcoords->GetDataType() == VTK_DOUBLE;
  if (doubleP && doubleC)
  {
    AddTriangleMetrics(poly, ValuesOf(points, doublePoints), pc, ValuesOf(tcoords, doubleCoords),
      sc, sum, weight.data());
  }
  else if (doubleP)
  {
    AddTriangleMetrics(poly, ValuesOf(points, doublePoints), pc, ValuesOf(tcoords, floatCoords), sc,
      sum, weight.data());
  }
  else if (doubleC)
  {
    AddTriangleMetrics(poly, ValuesOf(points, floatPoints), pc, ValuesOf(tcoords, doubleCoords), sc,
      sum, weight.data());
  }
  else
  {
    AddTriangleMetrics(poly, ValuesOf(points, floatPoints), pc, ValuesOf(tcoords, floatCoords), sc,
      sum, weight.data());
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const float w = weight[static_cast<std::size_t>(i)];
    sum[2 * i] = w > 0.0f ? sum[2 * i] / w : 0.5f; // none with area: isotropic
    sum[2 * i + 1] = w > 0.0f ? sum[2 * i + 1] / w : 0.0f;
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
  if (data && data->GetNumberOfComponents() == 2)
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
  vtkHatchingStyle* style, bool octaveAxes, bool lightmapArray, bool toneFromData) const
{
  // the curvature attribute is taken from the array the style names
  if (this->CurvatureArrayBuilt != style->GetCurvatureCoordinatesArrayName())
  {
    return true;
  }
  // the per-axis octave attribute, built once the shader needs it (and then kept)
  if (octaveAxes && !this->OctaveAxesBuilt)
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
  vtkDataArray* curvature, vtkDataArray* pointTone, vtkDataArray* lightmap)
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
  vbos->CacheDataArray("hatchTCoordMetricMC", this->OctaveAxesBuilt ? metric.GetPointer() : nullptr,
    window->GetVBOCache(), VTK_FLOAT);

  // curvature-aligned stroke coordinates, whatever the mode (a mode change then needs
  // no rebuild)
  this->CurvatureArrayBuilt = style->GetCurvatureCoordinatesArrayName();
  vbos->CacheDataArray("hatchCurvatureMC", curvature, window->GetVBOCache(), VTK_FLOAT);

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
  os << indent << "LightmapArrayBuilt: " << this->LightmapArrayBuilt << "\n";
  os << indent << "OctaveAxesBuilt: " << (this->OctaveAxesBuilt ? "On" : "Off") << "\n";
}
