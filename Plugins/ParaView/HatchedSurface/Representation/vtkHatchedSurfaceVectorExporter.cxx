// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchedSurfaceVectorExporter.h"

#include "vtkHatchingVectorExporter.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkSmartPointer.h"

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
  vtkRenderWindow* window = this->RenderWindow;
  if (!window)
  {
    vtkErrorMacro("No render window to export (the exporter has no view). Nothing written.");
    return;
  }
  // The export renders the window of this process alone, between the view's renders,
  // where the other ranks of a parallel pvbatch or pvserver take no part (the export
  // does not end). One process only.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    vtkErrorMacro("The hatched vector export renders the view on one process; this one "
                  "runs on "
      << controller->GetNumberOfProcesses()
      << " ranks. Run pvbatch or pvpython on one process. "
         "Nothing written.");
    return;
  }

  // The design: the exporter renders the view's own window, window->Render(), with its
  // renderers and props as the view left them, and reads it back; not through the view's
  // render path (vtkSMViewProxy::StillRender()). A ParaView view's window has an
  // interactor whose Render() is sent to the view proxy's StillRender() (by
  // vtkSMViewProxyInteractorHelper), and vtkWindowToImageFilter renders through the
  // interactor when there is one. That path calls vtkPVRenderView::Render(), which sets
  // the renderers' backgrounds from the view's properties again: the coverage render then
  // has the view's background (white, read as full coverage) where the exporter marked it
  // blue, and the file has the background written as ink. Rendering through the view
  // would need every change the coverage render makes (backgrounds, outline colours,
  // hidden props) made through view and representation properties instead. So the
  // interactor is taken off the window while the exporter renders and reads back, and put
  // back after. On one process the window's props are the whole view:
  // vtkSMRenderViewExporterProxy renders the view locally (RemoteRenderThreshold at its
  // maximum) before Write(), and image reduction and compositing
  // (vtkPVSynchronizedRenderer) are enabled only inside vtkPVRenderView::Render(), off
  // between the view's renders.
  vtkSmartPointer<vtkRenderWindowInteractor> interactor = window->GetInteractor();
  if (interactor)
  {
    window->SetInteractor(nullptr);
  }
  vtkNew<vtkHatchingVectorExporter> exporter;
  exporter->SetRenderWindow(window);
  exporter->SetFileName(this->FileName);
  exporter->SetDPI(this->DPI);
  // the messages (no hatched prop, an unwritable path, a cap) are the exporter's own
  exporter->Write();
  this->Written = exporter->GetWritten();
  if (interactor)
  {
    window->SetInteractor(interactor);
  }
}

//------------------------------------------------------------------------------
void vtkHatchedSurfaceVectorExporter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DPI: " << this->DPI << "\n";
  os << indent << "Written: " << this->Written << "\n";
}
