// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingAutomaticCoordinates.h"

#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingProjectedCoordinates.h"
#include "vtkHatchingStyle.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <ctime>

vtkStandardNewMacro(vtkHatchingAutomaticCoordinates);

namespace
{
/// The name of the computed coordinates in the drawn mesh (the mapper takes the array
/// itself, not the style's array name).
const char* const CoordinatesName = "AutomaticStrokeCoordinates";
const char* const ProjectedName = "ProjectedStrokeCoordinates";
const char* const SeamDistanceName = "AutomaticStrokeSeamDistance";

/// Collects the filters' errors and warnings instead of printing them: the mapper gives
/// one warning of its own.
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    // Only what makes the coordinates unusable fails them: errors, a field or coordinates
    // that could not be solved or are inaccurate, a mesh without usable triangles. The
    // filters' notes about the data (degenerate triangles skipped, non-manifold edges,
    // seam points whose jump disagrees) leave coordinates that draw well.
    const bool fatal = event == vtkCommand::ErrorEvent ||
      text.find("could not be solved") != std::string::npos ||
      text.find("inaccurate") != std::string::npos ||
      text.find("no usable triangles") != std::string::npos ||
      text.find("is empty") != std::string::npos;
    if (fatal && this->Problem.empty())
    {
      this->Problem = text;
      while (
        !this->Problem.empty() && (this->Problem.back() == '\n' || this->Problem.back() == ' '))
      {
        this->Problem.pop_back();
      }
    }
  }
  std::string Problem;
};

/// Whether output triangle `out` (ids in the output) is input triangle `in`: the same
/// corners, each the input's point or a seam duplicate of it (same position).
bool SameTriangle(vtkPolyData* input, vtkPolyData* output, vtkIdList* in, vtkIdList* out)
{
  if (in->GetNumberOfIds() != 3 || out->GetNumberOfIds() != 3)
  {
    return false;
  }
  const vtkIdType nIn = input->GetNumberOfPoints();
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType a = in->GetId(k);
    const vtkIdType b = out->GetId(k);
    if (a == b)
    {
      continue;
    }
    if (b < nIn || a < 0 || a >= nIn)
    {
      return false;
    }
    double p[3];
    double q[3];
    input->GetPoint(a, p);
    output->GetPoint(b, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return true;
}

/// Puts back into `output` the input's triangles the filter skipped (degenerate ones),
/// on the input's points, so its cells are the input's in their order. False when the
/// output's triangles do not follow the input's.
bool RestoreCells(vtkPolyData* input, vtkPolyData* output)
{
  vtkCellArray* inPolys = input->GetPolys();
  vtkCellArray* outPolys = output->GetPolys();
  const vtkIdType nIn = inPolys->GetNumberOfCells();
  const vtkIdType nOut = outPolys->GetNumberOfCells();
  if (nOut == nIn)
  {
    return true;
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateEstimate(nIn, 3);
  vtkNew<vtkIdList> in;
  vtkNew<vtkIdList> out;
  vtkIdType f = 0;
  for (vtkIdType c = 0; c < nIn; ++c)
  {
    inPolys->GetCellAtId(c, in);
    if (f < nOut)
    {
      outPolys->GetCellAtId(f, out);
      if (SameTriangle(input, output, in, out))
      {
        polys->InsertNextCell(out);
        ++f;
        continue;
      }
    }
    polys->InsertNextCell(in); // skipped by the filter: the input's points (same ids)
  }
  if (f != nOut)
  {
    return false;
  }
  output->SetPolys(polys);
  return true;
}
}

//------------------------------------------------------------------------------
vtkHatchingAutomaticCoordinates::vtkHatchingAutomaticCoordinates() = default;

//------------------------------------------------------------------------------
vtkHatchingAutomaticCoordinates::~vtkHatchingAutomaticCoordinates() = default;

//------------------------------------------------------------------------------
int vtkHatchingAutomaticCoordinates::Eligibility(vtkPolyData* input, vtkHatchingStyle* style)
{
  if (!style->GetAutomaticCoordinates())
  {
    return Disabled;
  }
  // triangles only: the drawn mesh's cells are then the input's, in their order
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() > 0 ||
    input->GetNumberOfPolys() == 0)
  {
    return NotTriangles;
  }
  // before the scan of every polygon's size, which a mesh of millions of triangles
  // would pay at every frame
  if (input->GetNumberOfPoints() > style->GetAutomaticCoordinatesMaximumPoints())
  {
    return TooLarge;
  }
  // polygons of three points, scanned once per input and time
  if (input != this->ScannedInput || input->GetMTime() != this->ScannedTime)
  {
    this->ScannedInput = input;
    this->ScannedTime = input->GetMTime();
    this->ScannedTriangles = input->GetPolys()->IsHomogeneous() == 3;
  }
  return this->ScannedTriangles ? Computed : NotTriangles;
}

//------------------------------------------------------------------------------
bool vtkHatchingAutomaticCoordinates::RecordRender(vtkPolyData* input)
{
  const vtkMTimeType time = input->GetMTime();
  const bool changed = input != this->SeenInput || time != this->SeenTime;
  this->ChangeHistory = ((this->ChangeHistory << 1) | (changed ? 1u : 0u)) & 0xFu;
  int changes = 0;
  for (unsigned int bits = this->ChangeHistory; bits; bits >>= 1)
  {
    changes += static_cast<int>(bits & 1u);
  }
  this->SeenInput = input;
  this->SeenTime = time;
  return changes >= 2;
}

//------------------------------------------------------------------------------
bool vtkHatchingAutomaticCoordinates::StartRender(
  vtkPolyData* input, vtkHatchingStyle* style, bool& animated)
{
  this->Drawn = nullptr;
  if (!input || !style)
  {
    this->Result = NotTriangles;
    return false;
  }
  // the history, whatever the answer, so that turning the setting on during an
  // animation does not compute at once
  animated = this->RecordRender(input);
  return true;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkHatchingAutomaticCoordinates::GetProjectedInput(
  vtkPolyData* input, vtkHatchingStyle* style)
{
  bool animated = false;
  if (!this->StartRender(input, style, animated))
  {
    return nullptr;
  }
  this->Result = !style->GetAutomaticCoordinates() ? Disabled
    : animated                                     ? Animated
    : input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() > 0 ||
      input->GetNumberOfPolys() == 0
    ? NotTriangles
    : ObjectSpaceAsked;
  return this->Project(input);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkHatchingAutomaticCoordinates::GetDrawnInput(
  vtkPolyData* input, vtkHatchingStyle* style)
{
  bool animated = false;
  if (!this->StartRender(input, style, animated))
  {
    return nullptr;
  }
  const vtkMTimeType time = input->GetMTime();

  this->Result = Eligibility(input, style);
  if (this->Result == Computed && animated)
  {
    this->Result = Animated;
    // an animated mesh's coordinates are not for the next frame: free them
    this->Output = nullptr;
    this->OutputInput = nullptr;
  }
  if (this->Result != Computed)
  {
    this->Report(input);
    return this->Project(input);
  }
  if (this->Output && this->OutputInput == input && this->OutputTime == time)
  {
    this->Drawn = this->Output;
    return this->Drawn;
  }
  if (this->FailedInput == input && this->FailedTime == time)
  {
    this->Result = this->FailedResult; // warned when it failed
    return this->Project(input);
  }
  std::string problem;
  this->Result = this->Compute(input, problem);
  if (this->Result != Computed)
  {
    this->FailedInput = input;
    this->FailedTime = time;
    this->FailedResult = this->Result;
    this->Output = nullptr;
    this->OutputInput = nullptr;
    if (this->Result == Umbilic)
    {
      this->Report(input);
      return this->Project(input);
    }
    vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
      "The input has no texture coordinates and its curvature-aligned stroke coordinates "
      "could not be computed ("
        << problem
        << "): the strokes are placed in object space (triplanar) instead. Choose that "
           "mode (SetCoordinateModeToObjectSpace) or turn AutomaticCoordinates off to "
           "silence this.");
    this->WarnedInput = input;
    this->WarnedResult = Failed;
    return this->Project(input);
  }
  this->OutputInput = input;
  this->OutputTime = time;
  this->Drawn = this->Output;
  return this->Drawn;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingAutomaticCoordinates::GetCoordinates()
{
  return this->Drawn
    ? this->Drawn->GetPointData()->GetArray(this->IsProjected() ? ProjectedName : CoordinatesName)
    : nullptr;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingAutomaticCoordinates::GetSeamDistances()
{
  return this->Drawn && !this->IsProjected()
    ? this->Drawn->GetPointData()->GetArray(SeamDistanceName)
    : nullptr;
}

//------------------------------------------------------------------------------
vtkPolyData* vtkHatchingAutomaticCoordinates::Project(vtkPolyData* input)
{
  // an animated mesh is projected per pixel (no work per frame on the CPU); with
  // AutomaticCoordinates off nothing is computed; vertex, line and strip cells would
  // renumber the cells
  if (this->Result == Disabled || this->Result == Animated ||
    input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() > 0 ||
    input->GetNumberOfPolys() == 0)
  {
    this->Projected = nullptr;
    this->ProjectedInput = nullptr;
    return nullptr;
  }
  const vtkMTimeType time = input->GetMTime();
  if (!this->Projected || this->ProjectedInput != input || this->ProjectedTime != time)
  {
    if (this->Result != ObjectSpaceAsked)
    {
      this->Output = nullptr; // the curvature coordinates are not drawn
      this->OutputInput = nullptr;
    }
    vtkNew<vtkPolyData> source; // the input alone: the filter runs outside its pipeline
    source->ShallowCopy(input);
    vtkNew<vtkHatchingProjectedCoordinates> projection;
    projection->SetOutputArrayName(ProjectedName);
    projection->SetInputData(source);
    projection->Update();
    vtkPolyData* result = projection->GetOutput();
    if (result->GetNumberOfCells() != input->GetNumberOfCells() ||
      !result->GetPointData()->GetArray(ProjectedName))
    {
      this->Projected = nullptr; // (the filter said why): per pixel
      this->ProjectedInput = nullptr;
      return nullptr;
    }
    this->Projected = vtkSmartPointer<vtkPolyData>::New();
    this->Projected->ShallowCopy(result);
    this->ProjectedInput = input;
    this->ProjectedTime = time;
  }
  this->Drawn = this->Projected;
  return this->Drawn;
}

//------------------------------------------------------------------------------
int vtkHatchingAutomaticCoordinates::Compute(vtkPolyData* input, std::string& problem)
{
  const std::clock_t start = std::clock();
  ++this->ComputeCount;
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    problem = "the input's bounds are empty or not finite";
    return Failed;
  }

  vtkNew<MessageCollector> messages;
  vtkNew<vtkPolyData> source; // the input alone: the filters run outside its pipeline
  source->ShallowCopy(input);
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->AddObserver(vtkCommand::ErrorEvent, messages);
  curvature->AddObserver(vtkCommand::WarningEvent, messages);
  curvature->SetInputData(source);
  // A line field smoothed over 0.15 of the diagonal: strokes that run around the body,
  // the haunch and the ear of the bunny, along the tube of a torus, and along gyri on
  // the brain, where the default (4 edge lengths) follows every bump and swirls.
  curvature->SetSmoothingLength(SmoothingShare * diagonal);
  curvature->Update();
  if (!messages->Problem.empty())
  {
    problem = messages->Problem;
    return Failed;
  }
  // where the principal curvatures set a direction for strokes: their absolute values
  // (the line field's measure) differ by more than a bend of radius half the diagonal
  // makes them (2 / diagonal). A sphere (all umbilic, its differences noise) and a plane
  // have none, a cylinder, a torus, a bunny and a brain most of their points.
  vtkPolyData* curved = curvature->GetOutput();
  vtkDataArray* k1 = curved->GetPointData()->GetArray(curvature->GetMaxCurvatureArrayName());
  vtkDataArray* k2 = curved->GetPointData()->GetArray(curvature->GetMinCurvatureArrayName());
  vtkIdType anisotropic = 0;
  const vtkIdType n = curved->GetNumberOfPoints();
  for (vtkIdType i = 0; k1 && k2 && i < n; ++i)
  {
    const double dk =
      std::fabs(std::fabs(k1->GetComponent(i, 0)) - std::fabs(k2->GetComponent(i, 0)));
    anisotropic += dk * diagonal > 2.0 ? 1 : 0;
  }
  if (static_cast<double>(anisotropic) < AnisotropicShare * static_cast<double>(n))
  {
    this->ComputeSeconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    return Umbilic;
  }
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->AddObserver(vtkCommand::ErrorEvent, messages);
  strokes->AddObserver(vtkCommand::WarningEvent, messages);
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->SetOutputArrayName(CoordinatesName);
  strokes->SetSeamDistanceArrayName(SeamDistanceName);
  strokes->Update();
  this->ComputeSeconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  if (!messages->Problem.empty())
  {
    problem = messages->Problem;
    return Failed;
  }
  vtkPolyData* result = strokes->GetOutput();
  vtkDataArray* coordinates = result->GetPointData()->GetArray(CoordinatesName);
  if (!coordinates || coordinates->GetNumberOfComponents() != 2 ||
    result->GetNumberOfPoints() < input->GetNumberOfPoints())
  {
    problem = "the stroke-coordinate filter gave no coordinates";
    return Failed;
  }
  this->Output = vtkSmartPointer<vtkPolyData>::New();
  this->Output->ShallowCopy(result);
  if (!RestoreCells(input, this->Output) ||
    this->Output->GetNumberOfCells() != input->GetNumberOfCells())
  {
    this->Output = nullptr;
    problem = "the stroke-coordinate filter's triangles do not follow the input's";
    return Failed;
  }
  // the input's cells, so its cell data as it is
  this->Output->GetCellData()->ShallowCopy(input->GetCellData());
  // the curvature filter's arrays are not drawn: not kept (unless the input had its own)
  vtkPointData* pd = this->Output->GetPointData();
  const char* added[5] = { curvature->GetMaxCurvatureDirectionArrayName(),
    curvature->GetMinCurvatureDirectionArrayName(), curvature->GetMaxCurvatureArrayName(),
    curvature->GetMinCurvatureArrayName(), curvature->GetAnisotropyArrayName() };
  for (const char* name : added)
  {
    if (name && !input->GetPointData()->GetAbstractArray(name))
    {
      pd->RemoveArray(name);
    }
  }
  this->ComputeSeconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return Computed;
}

//------------------------------------------------------------------------------
void vtkHatchingAutomaticCoordinates::Report(vtkPolyData* input)
{
  if (input == this->WarnedInput && this->Result == this->WarnedResult)
  {
    return;
  }
  this->WarnedInput = input;
  this->WarnedResult = this->Result;
  const char* why = nullptr;
  switch (this->Result)
  {
    case Disabled:
      why = "AutomaticCoordinates is off";
      break;
    case NotTriangles:
      if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
      {
        return; // points and lines: not hatched
      }
      why = "it has cells other than triangles (run vtkTriangleFilter for curvature-aligned "
            "strokes)";
      break;
    case TooLarge:
      why = "it has more points than AutomaticCoordinatesMaximumPoints";
      break;
    case Umbilic:
      why = "its principal curvatures are nearly equal almost everywhere (no lines of "
            "curvature to follow)";
      break;
    case Animated:
      why = "it changes at every render (curvature-aligned coordinates are computed once "
            "it holds still for a render)";
      break;
    default:
      return;
  }
  vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
    "The input has no texture coordinates and "
      << why
      << ": the strokes are placed in object space (triplanar) instead. Choose that mode "
         "(SetCoordinateModeToObjectSpace) to silence this, or generate coordinates (e.g. "
         "vtkCurvatureStrokeCoordinates, vtkTextureMapToSphere).");
}

//------------------------------------------------------------------------------
void vtkHatchingAutomaticCoordinates::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Result: " << this->Result << "\n";
  os << indent << "ComputeCount: " << this->ComputeCount << "\n";
  os << indent << "ComputeSeconds: " << this->ComputeSeconds << "\n";
  os << indent << "Output: " << this->Output.GetPointer() << "\n";
  os << indent << "Projected: " << this->Projected.GetPointer() << "\n";
}
