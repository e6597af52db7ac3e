// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingPatternPlacement.h"

#include "vtkHatchingAutomaticCoordinates.h"
#include "vtkHatchingPointAttributes.h"
#include "vtkHatchingStyle.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkHatchingPatternPlacement);

//------------------------------------------------------------------------------
vtkHatchingPatternPlacement::vtkHatchingPatternPlacement() = default;

//------------------------------------------------------------------------------
vtkHatchingPatternPlacement::~vtkHatchingPatternPlacement() = default;

//------------------------------------------------------------------------------
void vtkHatchingPatternPlacement::SetOwner(vtkObject* owner)
{
  this->Automatic->SetOwner(owner);
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::HasTCoords(vtkPolyData* input)
{
  vtkDataArray* tcoords = input ? input->GetPointData()->GetTCoords() : nullptr;
  return tcoords &&
    (tcoords->GetNumberOfComponents() == 2 || tcoords->GetNumberOfComponents() == 3);
}

//------------------------------------------------------------------------------
vtkPolyData* vtkHatchingPatternPlacement::GetDrawnInput(
  vtkPolyData* input, vtkHatchingStyle* style, int requested, bool hatched)
{
  if (!this->DrawnChosen)
  {
    this->DrawnChosen = true;
    vtkPolyData* drawn = nullptr;
    if (input && hatched && input->GetNumberOfPolys() + input->GetNumberOfStrips() > 0)
    {
      if (requested == vtkHatchingStyle::TextureCoordinates && !HasTCoords(input))
      {
        drawn = this->Automatic->GetDrawnInput(input, style);
      }
      else if (requested == vtkHatchingStyle::ObjectSpace)
      {
        // the triplanar placement projected once per mesh, under the same rule
        drawn = this->Automatic->GetProjectedInput(input, style);
      }
    }
    // assigned once: releasing the mesh and taking it again would run VTK's garbage
    // collector, which allocates, at every frame
    this->DrawnInput = drawn;
  }
  return this->DrawnInput;
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::IsDrawnInput(const vtkPolyData* current) const
{
  return this->DrawnInput && current == this->DrawnInput;
}

//------------------------------------------------------------------------------
int vtkHatchingPatternPlacement::ResolveCoordinates(
  vtkPolyData* current, vtkHatchingStyle* style, int requested, vtkHatchingPointAttributes* points)
{
  this->Coordinates = requested;
  if (this->Coordinates == vtkHatchingStyle::ObjectSpace && this->IsDrawnInput(current))
  {
    // object space projected once per mesh: drawn as stroke coordinates
    this->Coordinates = vtkHatchingStyle::CurvatureAligned;
  }
  if (this->Coordinates == vtkHatchingStyle::TextureCoordinates && !HasTCoords(current))
  {
    // the automatic stroke coordinates, else object space (warned)
    this->Coordinates = this->IsDrawnInput(current) ? vtkHatchingStyle::CurvatureAligned
                                                    : vtkHatchingStyle::ObjectSpace;
  }
  if (this->Coordinates == vtkHatchingStyle::CurvatureAligned &&
    !this->GetCurvatureCoordinates(current, style, requested, points))
  {
    this->Coordinates = vtkHatchingStyle::ObjectSpace; // warned: triplanar instead
  }
  return this->Coordinates;
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::IsProjected() const
{
  return this->Coordinates == vtkHatchingStyle::CurvatureAligned && this->DrawnInput &&
    this->Automatic->IsProjected();
}

//------------------------------------------------------------------------------
int vtkHatchingPatternPlacement::GetUsedCoordinateMode() const
{
  return this->IsProjected() ? vtkHatchingStyle::ObjectSpace : this->Coordinates;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPatternPlacement::GetCurvatureCoordinates(
  vtkPolyData* current, vtkHatchingStyle* style, int requested, vtkHatchingPointAttributes* points)
{
  if (this->IsDrawnInput(current))
  {
    return this->Automatic->GetCoordinates();
  }
  return points->GetCurvatureCoordinates(
    current, style, requested == vtkHatchingStyle::CurvatureAligned);
}

//------------------------------------------------------------------------------
vtkDataArray* vtkHatchingPatternPlacement::GetCurvatureSeamDistances(
  vtkPolyData* current, vtkHatchingStyle* style)
{
  if (this->IsDrawnInput(current))
  {
    return this->Automatic->GetSeamDistances();
  }
  vtkDataArray* data = current
    ? current->GetPointData()->GetArray(style->GetCurvatureSeamDistanceArrayName())
    : nullptr;
  // (an array of another size would be read past its end by the vertex buffer)
  return data && data->GetNumberOfComponents() == 1 &&
      data->GetNumberOfTuples() == current->GetNumberOfPoints()
    ? data
    : nullptr;
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::UseTonalArtMap(vtkHatchingStyle* style)
{
  return style->GetMode() == vtkHatchingStyle::StrokeMap && style->GetTonalArtMap();
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::UseOctaves(vtkHatchingStyle* style)
{
  return style->GetScaleCoherence() && !UseTonalArtMap(style);
}

//------------------------------------------------------------------------------
bool vtkHatchingPatternPlacement::UseOctaveAxes(vtkHatchingStyle* style) const
{
  // object-space and curvature coordinates are model lengths along both axes already;
  // the line screen is one-dimensional
  return UseOctaves(style) && this->Coordinates == vtkHatchingStyle::TextureCoordinates &&
    !(style->GetMode() == vtkHatchingStyle::Halftone &&
      style->GetScreen() == vtkHatchingStyle::LineScreen);
}

//------------------------------------------------------------------------------
int vtkHatchingPatternPlacement::GetOctaveLevelFrame(
  vtkHatchingStyle* style, bool hatched, bool regions) const
{
  // The octave level from the vertices: the coordinates are the mesh's own (texture or
  // curvature coordinates, affine on each triangle), so their frame per vertex tells the
  // screen's change of the pattern there. The level is then interpolated over the
  // triangles instead of measured per pixel (exact at the vertices; on triangles that
  // span a wide range of depths the strokes' spacing drifts a little between them).
  if (!hatched || !UseOctaves(style) || regions)
  {
    return vtkHatchingPointAttributes::NoFrame;
  }
  // The line screen takes its level from the pixel's derivatives of its one coordinate
  // instead: the rates would take a third input slot, which costs llvmpipe more per
  // small triangle than the derivatives cost per pixel
  // (vtkHatchingShaderComposer::LineCoordinate)
  if (style->GetMode() == vtkHatchingStyle::Halftone &&
    style->GetScreen() == vtkHatchingStyle::LineScreen)
  {
    return vtkHatchingPointAttributes::NoFrame;
  }
  if (this->Coordinates == vtkHatchingStyle::TextureCoordinates)
  {
    return vtkHatchingPointAttributes::TCoordFrame;
  }
  return this->Coordinates == vtkHatchingStyle::CurvatureAligned
    ? vtkHatchingPointAttributes::CurvatureFrame
    : vtkHatchingPointAttributes::NoFrame;
}

//------------------------------------------------------------------------------
void vtkHatchingPatternPlacement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Coordinates: " << this->Coordinates << "\n";
  os << indent << "DrawnInput: " << this->DrawnInput.GetPointer() << "\n";
  os << indent << "AutomaticCoordinates:\n";
  this->Automatic->PrintSelf(os, indent.GetNextIndent());
}
