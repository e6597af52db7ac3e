// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingProjectedCoordinates.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHatchingProjectedCoordinates);

namespace
{
/// The axis a normal faces most (the first of equal ones, as the per-pixel placement).
int DominantAxis(const double n[3])
{
  const double x = std::fabs(n[0]);
  const double y = std::fabs(n[1]);
  const double z = std::fabs(n[2]);
  const double drawn = std::max(x, std::max(y, z));
  return x == drawn ? 0 : (y == drawn ? 1 : 2);
}
}

//------------------------------------------------------------------------------
vtkHatchingProjectedCoordinates::vtkHatchingProjectedCoordinates() = default;

//------------------------------------------------------------------------------
vtkHatchingProjectedCoordinates::~vtkHatchingProjectedCoordinates() = default;

//------------------------------------------------------------------------------
void vtkHatchingProjectedCoordinates::SetOutputArrayName(const std::string& name)
{
  if (name != this->OutputArrayName)
  {
    this->OutputArrayName = name;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkHatchingProjectedCoordinates::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->NumberOfSeamPoints = 0;
  if (!input || !output)
  {
    return 0;
  }
  vtkPoints* points = input->GetPoints();
  vtkCellArray* polys = input->GetPolys();
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() > 0)
  {
    vtkErrorMacro("The input has cells other than polygons: no projected coordinates.");
    return 0;
  }
  if (!points || !polys || polys->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no polygons: no projected coordinates.");
    return 0;
  }
  const vtkIdType count = input->GetNumberOfPoints();
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  if (normals && (normals->GetNumberOfComponents() != 3 || normals->GetNumberOfTuples() != count))
  {
    normals = nullptr;
  }

  // the id of point i in the projection along axis a (copy[3 i + a], -1: not used); the
  // axis of each output point (an input point no polygon uses: along z) and the input
  // point each seam copy repeats
  std::vector<vtkIdType> copy(3 * static_cast<std::size_t>(count), -1);
  std::vector<unsigned char> axes(static_cast<std::size_t>(count), 3);
  std::vector<vtkIdType> sources;
  vtkNew<vtkCellArray> projected;
  projected->AllocateExact(polys->GetNumberOfCells(), polys->GetNumberOfConnectivityIds());
  std::vector<vtkIdType> ids;
  auto cell = vtk::TakeSmartPointer(polys->NewIterator());
  for (cell->GoToFirstCell(); !cell->IsDoneWithTraversal(); cell->GoToNextCell())
  {
    vtkIdType size = 0;
    const vtkIdType* pts = nullptr;
    cell->GetCurrentCell(size, pts);
    double n[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (pts[k] < 0 || pts[k] >= count)
      {
        vtkErrorMacro("A polygon names a point the input does not have.");
        return 0;
      }
      if (normals)
      {
        double m[3];
        normals->GetTuple(pts[k], m);
        n[0] += m[0];
        n[1] += m[1];
        n[2] += m[2];
      }
    }
    if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)
    {
      vtkPolygon::ComputeNormal(points, static_cast<int>(size), pts, n);
    }
    const int axis = DominantAxis(n);
    ids.resize(static_cast<std::size_t>(size));
    for (vtkIdType k = 0; k < size; ++k)
    {
      const vtkIdType p = pts[k];
      vtkIdType& id = copy[3 * static_cast<std::size_t>(p) + axis];
      if (id < 0)
      {
        if (axes[p] == 3)
        {
          id = p; // the first projection of this point keeps its id
          axes[p] = static_cast<unsigned char>(axis);
        }
        else
        {
          id = count + static_cast<vtkIdType>(sources.size());
          sources.push_back(p);
          axes.push_back(static_cast<unsigned char>(axis));
        }
      }
      ids[k] = id;
    }
    projected->InsertNextCell(size, ids.data());
  }

  const vtkIdType seams = static_cast<vtkIdType>(sources.size());
  const vtkIdType total = count + seams;
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(points->GetDataType());
  outPoints->SetNumberOfPoints(total);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, total);
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName(this->OutputArrayName.c_str());
  coordinates->SetNumberOfComponents(2);
  coordinates->SetNumberOfTuples(total);
  for (vtkIdType i = 0; i < total; ++i)
  {
    const vtkIdType source = i < count ? i : sources[static_cast<std::size_t>(i - count)];
    double x[3];
    points->GetPoint(source, x);
    outPoints->SetPoint(i, x);
    outPD->CopyData(inPD, source, i);
    const int axis = axes[static_cast<std::size_t>(i)] < 3 ? axes[static_cast<std::size_t>(i)] : 2;
    // as hatchProject: x -> (y, z), y -> (z, x), z -> (x, y)
    coordinates->SetTypedComponent(i, 0, x[(axis + 1) % 3]);
    coordinates->SetTypedComponent(i, 1, x[(axis + 2) % 3]);
  }
  outPD->AddArray(coordinates);

  output->SetPoints(outPoints);
  output->SetPolys(projected);
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());
  this->NumberOfSeamPoints = seams;
  return 1;
}

//------------------------------------------------------------------------------
void vtkHatchingProjectedCoordinates::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutputArrayName: " << this->OutputArrayName << "\n";
  os << indent << "NumberOfSeamPoints: " << this->NumberOfSeamPoints << "\n";
}
