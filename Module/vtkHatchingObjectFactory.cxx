// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingObjectFactory.h"

#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"

vtkStandardNewMacro(vtkHatchingObjectFactory);

namespace
{
vtkSmartPointer<vtkHatchingObjectFactory>& InstalledFactory()
{
  static vtkSmartPointer<vtkHatchingObjectFactory> factory;
  return factory;
}

vtkSmartPointer<vtkHatchingStyle>& SharedStyle()
{
  static vtkSmartPointer<vtkHatchingStyle> style;
  return style;
}

vtkObject* CreateHatchingMapper()
{
  vtkHatchingPolyDataMapper* mapper = vtkHatchingPolyDataMapper::New();
  mapper->SetStyle(vtkHatchingObjectFactory::GetSharedStyle());
  return mapper;
}
}

//------------------------------------------------------------------------------
vtkHatchingObjectFactory::vtkHatchingObjectFactory()
{
  this->RegisterOverride("vtkPolyDataMapper", "vtkHatchingPolyDataMapper",
    "Hatching: pen-and-ink polydata mapper", 1, CreateHatchingMapper);
}

//------------------------------------------------------------------------------
const char* vtkHatchingObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

//------------------------------------------------------------------------------
const char* vtkHatchingObjectFactory::GetDescription()
{
  return "vtkHatching: draws every vtkPolyDataMapper as pen-and-ink hatching";
}

//------------------------------------------------------------------------------
void vtkHatchingObjectFactory::Install()
{
  if (InstalledFactory())
  {
    return;
  }
  InstalledFactory() = vtkSmartPointer<vtkHatchingObjectFactory>::New();
  // Factories answer in registration order; VTK's OpenGL factory registered its
  // vtkPolyDataMapper override first, so switch the others off while installed.
  vtkObjectFactory::SetAllEnableFlags(0, "vtkPolyDataMapper");
  vtkObjectFactory::RegisterFactory(InstalledFactory());
  vtkObjectFactory::SetAllEnableFlags(1, "vtkPolyDataMapper", "vtkHatchingPolyDataMapper");
}

//------------------------------------------------------------------------------
void vtkHatchingObjectFactory::Uninstall()
{
  if (!InstalledFactory())
  {
    return;
  }
  vtkObjectFactory::UnRegisterFactory(InstalledFactory());
  InstalledFactory() = nullptr;
  vtkObjectFactory::SetAllEnableFlags(1, "vtkPolyDataMapper");
}

//------------------------------------------------------------------------------
bool vtkHatchingObjectFactory::IsInstalled()
{
  return InstalledFactory() != nullptr;
}

//------------------------------------------------------------------------------
vtkHatchingStyle* vtkHatchingObjectFactory::GetSharedStyle()
{
  if (!SharedStyle())
  {
    SharedStyle() = vtkSmartPointer<vtkHatchingStyle>::New();
  }
  return SharedStyle();
}

//------------------------------------------------------------------------------
void vtkHatchingObjectFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (IsInstalled() ? "yes" : "no") << "\n";
}
