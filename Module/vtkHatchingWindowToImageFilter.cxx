// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHatchingWindowToImageFilter);
vtkInformationKeyMacro(vtkHatchingWindowToImageFilter, STROKE_FACTOR, Double);

//------------------------------------------------------------------------------
vtkHatchingWindowToImageFilter::vtkHatchingWindowToImageFilter()
{
  // overlapping tiles: image-space passes (outlines) see past the tile borders
  this->FixBoundary = true;
}

//------------------------------------------------------------------------------
vtkHatchingWindowToImageFilter::~vtkHatchingWindowToImageFilter() = default;

//------------------------------------------------------------------------------
double vtkHatchingWindowToImageFilter::GetStrokeFactor()
{
  const int* scale = this->GetScale();
  const double magnification = std::max(1, std::max(scale[0], scale[1]));
  switch (this->StrokeUnits)
  {
    case OutputPixels:
      return 1.0 / magnification;
    case Points:
      return this->DPI / (72.0 * magnification);
    default:
      return 1.0;
  }
}

//------------------------------------------------------------------------------
double vtkHatchingWindowToImageFilter::GetStrokeFactor(vtkRenderer* renderer)
{
  vtkInformation* info = renderer ? renderer->GetInformation() : nullptr;
  if (!info || !info->Has(STROKE_FACTOR()))
  {
    return 1.0;
  }
  const double factor = info->Get(STROKE_FACTOR());
  return std::isfinite(factor) && factor > 0.0 ? factor : 1.0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkHatchingWindowToImageFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  const double factor = this->GetStrokeFactor();
  auto* window = vtkRenderWindow::SafeDownCast(this->GetInput());
  if (!request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_DATA()) || !window || factor == 1.0)
  {
    return this->Superclass::ProcessRequest(request, in, out);
  }
  // the renderers carry the factor while the tiles are rendered; whatever draws reads
  // it then (the users' styles and passes keep their numbers)
  std::vector<vtkSmartPointer<vtkRenderer>> renderers;
  vtkRendererCollection* collection = window->GetRenderers();
  collection->InitTraversal();
  while (vtkRenderer* renderer = collection->GetNextItem())
  {
    renderers.emplace_back(renderer);
    if (!renderer->GetInformation())
    {
      vtkNew<vtkInformation> info;
      renderer->SetInformation(info);
    }
    renderer->GetInformation()->Set(STROKE_FACTOR(), factor);
  }
  const vtkTypeBool result = this->Superclass::ProcessRequest(request, in, out);
  for (vtkRenderer* renderer : renderers)
  {
    renderer->GetInformation()->Remove(STROKE_FACTOR());
  }
  return result;
}

//------------------------------------------------------------------------------
void vtkHatchingWindowToImageFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* units[] = { "Screen", "OutputPixels", "Points" };
  os << indent << "StrokeUnits: " << units[this->StrokeUnits] << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
}
