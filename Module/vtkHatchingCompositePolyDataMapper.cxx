// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingCompositePolyDataMapper.h"

#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataPipeline.h"
#include "vtkCompositeDataSet.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPlaneCollection.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

vtkStandardNewMacro(vtkHatchingCompositePolyDataMapper);

//------------------------------------------------------------------------------
vtkHatchingCompositePolyDataMapper::vtkHatchingCompositePolyDataMapper()
{
  this->Style = vtkSmartPointer<vtkHatchingStyle>::New();
}

//------------------------------------------------------------------------------
vtkHatchingCompositePolyDataMapper::~vtkHatchingCompositePolyDataMapper() = default;

//------------------------------------------------------------------------------
void vtkHatchingCompositePolyDataMapper::SetStyle(vtkHatchingStyle* style)
{
  if (style == this->Style && style)
  {
    return;
  }
  // not part of the modification time (as for vtkHatchingPolyDataMapper): blocks keep
  // their buffers, only their style changes
  this->Style = style ? style : vtkSmartPointer<vtkHatchingStyle>::New().GetPointer();
  for (auto& block : this->Blocks)
  {
    block->SetStyle(this->Style);
  }
}

//------------------------------------------------------------------------------
vtkHatchingStyle* vtkHatchingCompositePolyDataMapper::GetStyle()
{
  return this->Style;
}

//------------------------------------------------------------------------------
vtkHatchingPolyDataMapper* vtkHatchingCompositePolyDataMapper::GetBlockMapper(int i) const
{
  return i >= 0 && i < static_cast<int>(this->Blocks.size()) ? this->Blocks[i].GetPointer()
                                                             : nullptr;
}

//------------------------------------------------------------------------------
int vtkHatchingCompositePolyDataMapper::FillInputPortInformation(
  int vtkNotUsed(port), vtkInformation* info)
{
  // a composite dataset of polydata, or one polydata
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkExecutive* vtkHatchingCompositePolyDataMapper::CreateDefaultExecutive()
{
  return vtkCompositeDataPipeline::New();
}

//------------------------------------------------------------------------------
void vtkHatchingCompositePolyDataMapper::UpdateBlocks()
{
  vtkDataObject* input = this->GetExecutive()->GetInputData(0, 0);
  if (!input)
  {
    this->Blocks.clear();
    return;
  }
  auto* executive = vtkCompositeDataPipeline::SafeDownCast(this->GetExecutive());
  const vtkMTimeType inputTime =
    std::max(input->GetMTime(), executive ? executive->GetPipelineMTime() : 0);
  if (inputTime > this->BlocksTime.GetMTime())
  {
    // the leaves, in traversal order; block mappers are reused so that unchanged
    // blocks keep their GPU buffers
    std::vector<vtkPolyData*> leaves;
    bool warned = false;
    if (auto* composite = vtkCompositeDataSet::SafeDownCast(input))
    {
      vtkSmartPointer<vtkCompositeDataIterator> it;
      it.TakeReference(composite->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        if (auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
        {
          leaves.push_back(poly);
        }
        else if (!warned)
        {
          warned = true;
          vtkWarningMacro("Block of type "
            << it->GetCurrentDataObject()->GetClassName()
            << " is not polydata and is not drawn "
               "(extract its surface with vtkDataSetSurfaceFilter).");
        }
      }
    }
    else if (auto* poly = vtkPolyData::SafeDownCast(input))
    {
      leaves.push_back(poly);
    }
    else
    {
      vtkErrorMacro("Cannot draw input of type " << input->GetClassName()
                                                 << ": give polydata or a composite "
                                                    "dataset of polydata.");
    }
    this->Blocks.resize(leaves.size());
    for (std::size_t i = 0; i < leaves.size(); ++i)
    {
      if (!this->Blocks[i])
      {
        this->Blocks[i] = vtkSmartPointer<vtkHatchingPolyDataMapper>::New();
        this->Blocks[i]->SetStyle(this->Style);
      }
      if (this->Blocks[i]->GetInput() != leaves[i] ||
        leaves[i]->GetMTime() > this->BlocksTime.GetMTime())
      {
        this->Blocks[i]->SetInputData(leaves[i]);
      }
    }
    this->BlocksTime.Modified();
    this->SettingsTime = vtkTimeStamp(); // new blocks need the settings
  }
  if (this->GetMTime() > this->SettingsTime.GetMTime() ||
    (this->ClippingPlanes && this->ClippingPlanes->GetMTime() > this->SettingsTime.GetMTime()))
  {
    for (auto& block : this->Blocks)
    {
      block->vtkMapper::ShallowCopy(this);
      block->SetClippingPlanes(this->ClippingPlanes);
    }
    this->SettingsTime.Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingCompositePolyDataMapper::Render(vtkRenderer* ren, vtkActor* act)
{
  this->UpdateBlocks();
  this->TimeToDraw = 0.0;
  for (auto& block : this->Blocks)
  {
    // the actor draws opaque and translucent geometry in separate passes
    if (act->IsRenderingTranslucentPolygonalGeometry() == block->HasOpaqueGeometry())
    {
      continue;
    }
    block->Render(ren, act);
    this->TimeToDraw += block->GetTimeToDraw();
  }
}

//------------------------------------------------------------------------------
double* vtkHatchingCompositePolyDataMapper::GetBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  if (!this->GetExecutive()->GetInputData(0, 0))
  {
    return this->Bounds;
  }
  this->Update();
  this->UpdateBlocks();
  for (auto& block : this->Blocks)
  {
    double b[6];
    block->GetInput()->GetCellsBounds(b);
    if (!vtkMath::AreBoundsInitialized(b))
    {
      continue;
    }
    if (!vtkMath::AreBoundsInitialized(this->Bounds))
    {
      std::copy(b, b + 6, this->Bounds);
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Bounds[2 * k] = std::min(this->Bounds[2 * k], b[2 * k]);
      this->Bounds[2 * k + 1] = std::max(this->Bounds[2 * k + 1], b[2 * k + 1]);
    }
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkHatchingCompositePolyDataMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& block : this->Blocks)
  {
    block->ReleaseGraphicsResources(window);
  }
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
bool vtkHatchingCompositePolyDataMapper::HasOpaqueGeometry()
{
  this->UpdateBlocks();
  return std::any_of(this->Blocks.begin(), this->Blocks.end(),
    [](const vtkSmartPointer<vtkHatchingPolyDataMapper>& b) { return b->HasOpaqueGeometry(); });
}

//------------------------------------------------------------------------------
bool vtkHatchingCompositePolyDataMapper::HasTranslucentPolygonalGeometry()
{
  this->UpdateBlocks();
  return std::any_of(this->Blocks.begin(), this->Blocks.end(),
    [](const vtkSmartPointer<vtkHatchingPolyDataMapper>& b)
    { return b->HasTranslucentPolygonalGeometry(); });
}

//------------------------------------------------------------------------------
void vtkHatchingCompositePolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blocks: " << this->Blocks.size() << "\n";
  os << indent << "Style:\n";
  this->Style->PrintSelf(os, indent.GetNextIndent());
}
