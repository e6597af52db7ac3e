// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchedSurfaceRepresentation.h"

#include "vtkBoundingBox.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataGeometryFilter.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVView.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkHatchedSurfaceRepresentation);

//------------------------------------------------------------------------------
vtkHatchedSurfaceRepresentation::vtkHatchedSurfaceRepresentation()
{
  this->HatchingMapper->SetStyle(this->Style);
  this->HatchingLODMapper->SetStyle(this->Style);
  // the default tone function maps each piece's own range; ours is global
  this->Style->SetToneFunction(this->ToneFunction);
  this->Actor->SetMapper(this->HatchingMapper);
  this->Actor->SetLODMapper(this->HatchingLODMapper);
}

//------------------------------------------------------------------------------
vtkHatchedSurfaceRepresentation::~vtkHatchedSurfaceRepresentation() = default;

//------------------------------------------------------------------------------
vtkHatchingStyle* vtkHatchedSurfaceRepresentation::GetHatchingStyle()
{
  return this->Style;
}

//------------------------------------------------------------------------------
int vtkHatchedSurfaceRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  // every rank gets here (the superclass re-executes its geometry filter, which
  // communicates, on all of them), so the reduction below cannot deadlock
  this->ReduceGlobalRanges(this->MultiBlockMaker->GetOutputDataObject(0));
  this->UpdateGlobalStyle();
  return result;
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::ReduceGlobalRanges(vtkDataObject* geometry)
{
  vtkBoundingBox box;
  double tone[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  auto addDataSet = [&](vtkDataSet* ds)
  {
    if (!ds || ds->GetNumberOfPoints() == 0)
    {
      return;
    }
    double b[6];
    ds->GetBounds(b);
    box.AddBounds(b);
    vtkDataArray* array =
      this->ToneArray.empty() ? nullptr : ds->GetPointData()->GetArray(this->ToneArray.c_str());
    if (array && array->GetNumberOfTuples() > 0)
    {
      double r[2];
      array->GetRange(r, 0); // NaN values are skipped
      if (r[0] <= r[1])
      {
        tone[0] = std::min(tone[0], r[0]);
        tone[1] = std::max(tone[1], r[1]);
      }
    }
  };
  if (auto composite = vtkCompositeDataSet::SafeDownCast(geometry))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      addDataSet(vtkDataSet::SafeDownCast(it->GetCurrentDataObject()));
    }
  }
  else
  {
    addDataSet(vtkDataSet::SafeDownCast(geometry));
  }

  // one MIN reduction: minima as they are, maxima negated
  const double big = std::numeric_limits<double>::max();
  double local[8] = { big, big, big, big, big, big, tone[0], -tone[1] };
  if (box.IsValid())
  {
    const double* lo = box.GetMinPoint();
    const double* hi = box.GetMaxPoint();
    for (int i = 0; i < 3; ++i)
    {
      local[i] = lo[i];
      local[3 + i] = -hi[i];
    }
  }
  double global[8];
  std::copy(local, local + 8, global);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (this->HatchingReduceOverRanks && controller && controller->GetNumberOfProcesses() > 1)
  {
    controller->AllReduce(local, global, 8, vtkCommunicator::MIN_OP);
  }

  this->GlobalDiagonal = 0.0;
  if (global[0] <= -global[3] && global[1] <= -global[4] && global[2] <= -global[5])
  {
    const double dx = -global[3] - global[0];
    const double dy = -global[4] - global[1];
    const double dz = -global[5] - global[2];
    this->GlobalDiagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  this->GlobalToneRange[0] = global[6];
  this->GlobalToneRange[1] = -global[7];
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::UpdateGlobalStyle()
{
  this->Style->SetObjectUnit(this->GetEffectiveObjectUnit());

  // low values to paper, high values to ink, as the style's default but global
  double lo = this->GlobalToneRange[0];
  double hi = this->GlobalToneRange[1];
  if (!(lo <= hi))
  {
    lo = 0.0;
    hi = 1.0;
  }
  if (lo == hi)
  {
    hi = lo + 1.0; // one value: the middle of the ramp would be arbitrary, paper it is
  }
  double node[4];
  const bool same = this->ToneFunction->GetSize() == 2 &&
    this->ToneFunction->GetNodeValue(0, node) == 1 && node[0] == lo && node[1] == 1.0 &&
    this->ToneFunction->GetNodeValue(1, node) == 1 && node[0] == hi && node[1] == 0.0;
  if (!same) // rebuilding would re-upload the tone attribute for nothing
  {
    this->ToneFunction->RemoveAllPoints();
    this->ToneFunction->AddPoint(lo, 1.0);
    this->ToneFunction->AddPoint(hi, 0.0);
  }
}

//------------------------------------------------------------------------------
double vtkHatchedSurfaceRepresentation::GetEffectiveObjectUnit()
{
  if (this->HatchingObjectUnit > 0.0)
  {
    return this->HatchingObjectUnit;
  }
  return this->GlobalDiagonal > 0.0 ? this->GlobalDiagonal / 512.0 : 0.0;
}

//------------------------------------------------------------------------------
int vtkHatchedSurfaceRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    // the superclass gave the delivered pieces to its composite mappers and set
    // their colouring; the hatching mappers draw the same, merged
    const bool full = this->UpdateHatchingMapper(
      this->HatchingMapper, this->Mapper, this->Merge, this->Mapper->GetInputDataObject(0, 0));
    const bool lod = this->UpdateHatchingMapper(this->HatchingLODMapper, this->LODMapper,
      this->MergeLOD, this->LODMapper->GetInputDataObject(0, 0));
    // a rank with nothing to draw uses the stock mapper (on its empty input) rather
    // than warn that it has nothing to hatch
    this->Actor->SetMapper(full ? static_cast<vtkMapper*>(this->HatchingMapper) : this->Mapper);
    this->Actor->SetLODMapper(
      lod ? static_cast<vtkMapper*>(this->HatchingLODMapper) : this->LODMapper);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkHatchedSurfaceRepresentation::UpdateHatchingMapper(vtkHatchingPolyDataMapper* hatching,
  vtkMapper* source, vtkCompositeDataGeometryFilter* merge, vtkDataObject* data)
{
  vtkPolyData* polydata = vtkPolyData::SafeDownCast(data);
  if (!polydata && vtkCompositeDataSet::SafeDownCast(data))
  {
    merge->SetInputDataObject(data); // no re-execution while the data is unchanged
    merge->Update();
    polydata = merge->GetOutput();
  }
  // colouring (array, lookup table, scalar mode) and polygon offsets, as ParaView set
  // them on its mapper; unchanged values do not modify the mapper
  hatching->vtkMapper::ShallowCopy(source);
  if (auto stock = vtkOpenGLPolyDataMapper::SafeDownCast(source))
  {
    hatching->SetVBOShiftScaleMethod(stock->GetVBOShiftScaleMethod());
  }
  if (!polydata || polydata->GetNumberOfPoints() == 0 || polydata->GetNumberOfCells() == 0)
  {
    return false;
  }
  hatching->SetInputDataObject(polydata);
  return true;
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingMode(int mode)
{
  this->Style->SetMode(mode);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingScreen(int screen)
{
  this->Style->SetScreen(screen);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingThreshold(int threshold)
{
  this->Style->SetThreshold(threshold);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingCoordinateMode(int mode)
{
  this->Style->SetCoordinateMode(mode);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingStrokeScale(double scale)
{
  this->Style->SetStrokeScale(scale);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingSharpness(double sharpness)
{
  this->Style->SetSharpness(sharpness);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingAngle(double degrees)
{
  this->Style->SetAngle(degrees);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingInkColor(double r, double g, double b)
{
  this->Style->SetInkColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingPaperColor(double r, double g, double b)
{
  this->Style->SetPaperColor(r, g, b);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingToneSource(int source)
{
  this->Style->SetToneSource(source);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingLightTone(int lightTone)
{
  this->Style->SetLightTone(lightTone);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingObjectUnit(double length)
{
  if (!std::isfinite(length) || length < 0.0)
  {
    vtkErrorMacro("HatchingObjectUnit must be a finite length (0 for relative to the data), not "
      << length << "; keeping " << this->HatchingObjectUnit << ".");
    return;
  }
  if (length != this->HatchingObjectUnit)
  {
    this->HatchingObjectUnit = length;
    this->Style->SetObjectUnit(this->GetEffectiveObjectUnit());
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingReduceOverRanks(bool reduce)
{
  if (reduce != this->HatchingReduceOverRanks)
  {
    this->HatchingReduceOverRanks = reduce;
    this->MarkModified(); // reduced (or not) with the data, on every rank
  }
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::SetHatchingToneArray(
  int, int, int, int association, const char* name)
{
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS && name && *name)
  {
    vtkWarningMacro("The tone array must be a point array; '" << name << "' is not used.");
    name = nullptr;
  }
  const std::string value = name ? name : "";
  if (value != this->ToneArray)
  {
    this->ToneArray = value;
    this->Style->SetToneArrayName(value.c_str());
    // its global range is reduced with the data, on every rank
    this->MarkModified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HatchingObjectUnit: " << this->HatchingObjectUnit << "\n";
  os << indent << "HatchingReduceOverRanks: " << this->HatchingReduceOverRanks << "\n";
  os << indent << "ToneArray: " << this->ToneArray << "\n";
  os << indent << "GlobalDiagonal: " << this->GlobalDiagonal << "\n";
  os << indent << "GlobalToneRange: " << this->GlobalToneRange[0] << " " << this->GlobalToneRange[1]
     << "\n";
  os << indent << "Style:\n";
  this->Style->PrintSelf(os, indent.GetNextIndent());
}
