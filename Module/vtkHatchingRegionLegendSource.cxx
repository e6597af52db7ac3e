// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingRegionLegendSource.h"

#include "vtkHatchingRegionTable.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>

vtkStandardNewMacro(vtkHatchingRegionLegendSource);

//------------------------------------------------------------------------------
vtkHatchingRegionLegendSource::vtkHatchingRegionLegendSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkHatchingRegionLegendSource::~vtkHatchingRegionLegendSource() = default;

//------------------------------------------------------------------------------
void vtkHatchingRegionLegendSource::SetRegionTable(vtkHatchingRegionTable* table)
{
  if (table != this->RegionTable)
  {
    this->RegionTable = table;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkHatchingRegionTable* vtkHatchingRegionLegendSource::GetRegionTable()
{
  return this->RegionTable;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkHatchingRegionLegendSource::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->RegionTable)
  {
    t = std::max(t, this->RegionTable->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionLegendSource::GetLabelPosition(int i, double position[3])
{
  position[0] = this->Origin[0] + this->SwatchSize[0] + 0.5 * this->SwatchSize[1];
  position[1] = this->Origin[1] - i * (this->SwatchSize[1] + this->Gap) - 0.5 * this->SwatchSize[1];
  position[2] = this->Origin[2];
}

//------------------------------------------------------------------------------
int vtkHatchingRegionLegendSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!output)
  {
    return 0;
  }
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  vtkNew<vtkDoubleArray> values;
  vtkNew<vtkStringArray> labels;
  vtkHatchingRegionTable* table = this->RegionTable;
  const char* name = table ? table->GetArrayName() : "region";
  values->SetName(name);
  labels->SetName(name);
  if (!table)
  {
    vtkWarningMacro("No region table: the legend is empty.");
  }
  const int n = table ? table->GetNumberOfRegions() : 0;
  const double w = this->SwatchSize[0];
  const double h = this->SwatchSize[1];
  for (int i = 0; i < n; ++i)
  {
    const double x0 = this->Origin[0];
    const double y1 = this->Origin[1] - i * (h + this->Gap);
    const double y0 = y1 - h;
    const double z = this->Origin[2];
    const vtkIdType base = points->GetNumberOfPoints();
    points->InsertNextPoint(x0, y0, z);
    points->InsertNextPoint(x0 + w, y0, z);
    points->InsertNextPoint(x0 + w, y1, z);
    points->InsertNextPoint(x0, y1, z);
    for (int k = 0; k < 4; ++k)
    {
      normals->InsertNextTuple3(0.0, 0.0, 1.0);
    }
    const vtkIdType quad[4] = { base, base + 1, base + 2, base + 3 };
    quads->InsertNextCell(4, quad);
    values->InsertNextValue(table->GetRegionValue(i));
    labels->InsertNextValue(table->GetRegionLabel(i));
  }
  output->SetPoints(points);
  output->SetPolys(quads);
  output->GetPointData()->SetNormals(normals);
  if (this->LabelsAsValues)
  {
    output->GetCellData()->AddArray(labels);
  }
  else
  {
    output->GetCellData()->AddArray(values);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionLegendSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionTable: " << this->RegionTable.GetPointer() << "\n";
  os << indent << "Origin: (" << this->Origin[0] << ", " << this->Origin[1] << ", "
     << this->Origin[2] << ")\n";
  os << indent << "SwatchSize: (" << this->SwatchSize[0] << ", " << this->SwatchSize[1] << ")\n";
  os << indent << "Gap: " << this->Gap << "\n";
  os << indent << "LabelsAsValues: " << (this->LabelsAsValues ? "On" : "Off") << "\n";
}
