// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchedSurfaceVectorExporter.h"

#include "vtkHatchingCompositePolyDataMapper.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingVectorExporter.h"

#include "vtkActor.h"
#include "vtkDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVSession.h"
#include "vtkProcessModule.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

namespace
{
/// Whether this process is the client of a separate server (client-server mode).
bool IsClientOfServer()
{
  vtkProcessModule* pm = vtkProcessModule::GetProcessModule();
  // the active session is set only while the server manager talks to it; GetSession()
  // falls back to the first
  auto* session = pm ? vtkPVSession::SafeDownCast(pm->GetSession()) : nullptr;
  return session && session->GetController(vtkPVSession::DATA_SERVER) != nullptr;
}

/// Whether a renderer of `window` shows a hatched actor with points on this process.
bool HasLocalHatchedData(vtkRenderWindow* window)
{
  vtkRendererCollection* renderers = window->GetRenderers();
  renderers->InitTraversal();
  while (vtkRenderer* renderer = renderers->GetNextItem())
  {
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      auto* actor = vtkActor::SafeDownCast(prop);
      vtkMapper* mapper = actor && actor->GetVisibility() ? actor->GetMapper() : nullptr;
      auto* hatching = vtkHatchingPolyDataMapper::SafeDownCast(mapper);
      auto* composite = vtkHatchingCompositePolyDataMapper::SafeDownCast(mapper);
      auto* data = mapper ? vtkDataSet::SafeDownCast(mapper->GetInputDataObject(0, 0)) : nullptr;
      if (((hatching && hatching->GetHatching()) || composite) &&
        (composite || (data && data->GetNumberOfPoints() > 0)))
      {
        return true;
      }
    }
  }
  return false;
}
}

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

  // The exporter renders the view's own window with its renderers and props as the view
  // left them (vtkHatchingVectorExporter renders the window itself, not through the
  // interactor, whose render ParaView sends to the view proxy), not through the view's
  // render path: that would need every change the coverage render makes (backgrounds,
  // outline colours, hidden props) made through view and representation properties. On
  // one process the window's props are the whole view: vtkSMRenderViewExporterProxy
  // renders the view locally (RemoteRenderThreshold at its maximum) before Write(), and
  // image reduction and compositing (vtkPVSynchronizedRenderer) are enabled only inside
  // vtkPVRenderView::Render(), off between the view's renders.
  // In client-server mode the client's window holds the geometry only when the view
  // renders on the client. vtkSMRenderViewExporterProxy sets the view's
  // RemoteRenderThreshold to its maximum for that before Write(), but does not push the
  // property to the view (no UpdateVTKObjects(), ParaView 5.11), so a view that
  // renders on the server leaves the client's hatched actors without data.
  if (IsClientOfServer() && !HasLocalHatchedData(window))
  {
    vtkErrorMacro("The view renders on the server, so this client's window has no hatched "
                  "surface to export. Set the view's RemoteRenderThreshold above the data's "
                  "size (in MB) and render it before the export. Nothing written.");
    return;
  }

  vtkNew<vtkHatchingVectorExporter> exporter;
  exporter->SetRenderWindow(window);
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
