// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchedSurfaceVectorExporter.h"

#include "vtkHatchingVectorExporter.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"

vtkStandardNewMacro(vtkHatchedSurfaceVectorExporter);

//------------------------------------------------------------------------------
vtkHatchedSurfaceVectorExporter::vtkHatchedSurfaceVectorExporter() = default;

//------------------------------------------------------------------------------
vtkHatchedSurfaceVectorExporter::~vtkHatchedSurfaceVectorExporter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceVectorExporter::WriteData()
{
  this->Written = false;
  vtkNew<vtkHatchingVectorExporter> exporter;
  exporter->SetRenderWindow(this->RenderWindow);
  exporter->SetFileName(this->FileName);
  exporter->SetDPI(this->DPI);
  // the messages (no hatched prop, an unwritable path, a cap) are the exporter's own
  exporter->Write();
  this->Written = exporter->GetWritten();
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceVectorExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
  os << indent << "Written: " << this->Written << "\n";
}
