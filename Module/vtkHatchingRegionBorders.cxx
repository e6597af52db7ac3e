// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingRegionBorders.h"

#include "vtkHatchingRegionTable.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkHatchingRegionBorders);

namespace
{
struct EdgeUse
{
  double Region = 0.0;
  int Count = 0;
  bool Differs = false;
};
}

//------------------------------------------------------------------------------
vtkHatchingRegionBorders::vtkHatchingRegionBorders() = default;
vtkHatchingRegionBorders::~vtkHatchingRegionBorders() = default;

//------------------------------------------------------------------------------
void vtkHatchingRegionBorders::SetArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->ArrayName)
  {
    this->ArrayName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkHatchingRegionBorders::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!input || !output)
  {
    return 0;
  }
  output->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> lines;
  output->SetLines(lines);
  if (input->GetNumberOfPoints() == 0)
  {
    return 1;
  }

  vtkAbstractArray* cell = input->GetCellData()->GetAbstractArray(this->ArrayName.c_str());
  vtkAbstractArray* array =
    cell ? cell : input->GetPointData()->GetAbstractArray(this->ArrayName.c_str());
  std::vector<double> regions;
  std::vector<std::string> names;
  if (!array && !this->BoundaryEdges)
  {
    vtkErrorMacro(
      "The input has no cell or point array '" << this->ArrayName << "'; no borders are output.");
    return 1;
  }
  if (array && !vtkDataArray::SafeDownCast(array) && array->GetDataType() != VTK_STRING)
  {
    vtkErrorMacro("The region array '" << this->ArrayName << "' is neither numeric nor strings; "
                                       << "no borders are output.");
    return 1;
  }
  vtkHatchingRegionTable::ComputeCellRegions(input, array, cell != nullptr, regions, names);

  // every edge of the surface cells, with whether the cells using it agree
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  std::unordered_map<unsigned long long, EdgeUse> edges;
  std::vector<std::pair<vtkIdType, vtkIdType>> order; // first use, for a stable output
  auto use = [&](vtkIdType a, vtkIdType b, double region)
  {
    if (a == b)
    {
      return;
    }
    const vtkIdType lo = std::min(a, b);
    const vtkIdType hi = std::max(a, b);
    const unsigned long long key =
      (static_cast<unsigned long long>(lo) << 32) ^ static_cast<unsigned long long>(hi);
    auto found = edges.find(key);
    if (found == edges.end())
    {
      EdgeUse e;
      e.Region = region;
      e.Count = 1;
      edges.emplace(key, e);
      order.emplace_back(lo, hi);
      return;
    }
    found->second.Differs |= found->second.Region != region;
    ++found->second.Count;
  };
  vtkIdType cellId = first;
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell(), ++cellId)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    polys->GetCurrentCell(n, pts);
    const double region = regions[static_cast<std::size_t>(cellId)];
    for (vtkIdType k = 0; k < n; ++k)
    {
      use(pts[k], pts[(k + 1) % n], region);
    }
  }
  auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell(), ++cellId)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    strips->GetCurrentCell(n, pts);
    const double region = regions[static_cast<std::size_t>(cellId)];
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      use(pts[k], pts[k + 1], region);
      use(pts[k + 1], pts[k + 2], region);
      use(pts[k], pts[k + 2], region);
    }
  }
  for (const auto& edge : order)
  {
    const unsigned long long key = (static_cast<unsigned long long>(edge.first) << 32) ^
      static_cast<unsigned long long>(edge.second);
    const EdgeUse& e = edges[key];
    if ((array && e.Differs) || (this->BoundaryEdges && e.Count == 1))
    {
      const vtkIdType line[2] = { edge.first, edge.second };
      lines->InsertNextCell(2, line);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionBorders::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << this->ArrayName << "\n";
  os << indent << "BoundaryEdges: " << (this->BoundaryEdges ? "On" : "Off") << "\n";
}
