// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingViewerInteractorStyle.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

vtkStandardNewMacro(vtkHatchingViewerInteractorStyle);

vtkHatchingViewerInteractorStyle::vtkHatchingViewerInteractorStyle() = default;
vtkHatchingViewerInteractorStyle::~vtkHatchingViewerInteractorStyle() = default;

void vtkHatchingViewerInteractorStyle::OnKeyPress()
{
  vtkRenderWindowInteractor* interactor = this->GetInteractor();
  const char* keySym = interactor ? interactor->GetKeySym() : nullptr;
  if (keySym && this->Handler && this->Handler(keySym))
  {
    ++this->KeysHandled;
    return;
  }
  this->Superclass::OnKeyPress();
}

void vtkHatchingViewerInteractorStyle::OnChar()
{
  // deliberately not Superclass::OnChar(): its defaults are VTK's keys, not the viewer's
}

void vtkHatchingViewerInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "KeyHandler: " << (this->Handler ? "set" : "none") << "\n";
  os << indent << "KeysHandled: " << this->KeysHandled << "\n";
}
