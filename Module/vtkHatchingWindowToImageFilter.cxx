// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingWindowToImageFilter.h"

#include "vtkActor.h"
#include "vtkHatchingOutlinePass.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <map>
#include <vector>

vtkStandardNewMacro(vtkHatchingWindowToImageFilter);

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
vtkTypeBool vtkHatchingWindowToImageFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  const double factor = this->GetStrokeFactor();
  auto* window = vtkRenderWindow::SafeDownCast(this->GetInput());
  if (!request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_DATA()) || !window || factor == 1.0)
  {
    return this->Superclass::ProcessRequest(request, in, out);
  }

  // every style and outline pass once, with the size to restore
  std::map<vtkHatchingStyle*, double> styles;
  std::map<vtkHatchingStyle*, double> papers; // paper texel sizes, as the strokes
  std::map<vtkHatchingOutlinePass*, double> outlines;
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* renderer = renderers->GetNextItem())
  {
    if (auto* outline = vtkHatchingOutlinePass::SafeDownCast(renderer->GetPass()))
    {
      outlines.emplace(outline, outline->GetWidth());
    }
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      auto* actor = vtkActor::SafeDownCast(prop);
      auto* mapper = actor ? vtkHatchingPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
      if (mapper)
      {
        styles.emplace(mapper->GetStyle(), mapper->GetStyle()->GetStrokeScale());
        papers.emplace(mapper->GetStyle(), mapper->GetStyle()->GetPaperScale());
      }
    }
  }
  // held while rendering: a style must outlive its restore
  std::vector<vtkSmartPointer<vtkObject>> keep;
  for (auto& style : styles)
  {
    keep.emplace_back(style.first);
    style.first->SetStrokeScale(style.second * factor);
    if (style.first->GetPaperPlacement() == vtkHatchingStyle::PaperOnScreen)
    {
      style.first->SetPaperScale(papers[style.first] * factor);
    }
  }
  for (auto& outline : outlines)
  {
    keep.emplace_back(outline.first);
    outline.first->SetWidth(outline.second * factor);
  }
  const vtkTypeBool result = this->Superclass::ProcessRequest(request, in, out);
  for (auto& style : styles)
  {
    style.first->SetStrokeScale(style.second);
    style.first->SetPaperScale(papers[style.first]);
  }
  for (auto& outline : outlines)
  {
    outline.first->SetWidth(outline.second);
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
