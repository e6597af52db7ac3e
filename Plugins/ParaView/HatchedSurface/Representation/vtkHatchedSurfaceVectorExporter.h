// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchedSurfaceVectorExporter
 * @brief   ParaView's face of vtkHatchingVectorExporter: a vtkExporter that writes a
 * render view's hatched strokes as SVG or PDF paths.
 *
 * ParaView exports views through vtkExporter subclasses (its exporter proxies call
 * SetRenderWindow() with the view's window, then Write()); vtkHatchingVectorExporter is
 * a vtkObject with vtkExporter's interface (VTK::IOExport is not in every VTK build the
 * module is built against), so this class, in the plugin where ParaView's VTK always has
 * VTK::IOExport, forwards to it. The proxy is "HatchedVectorExporter" of the group
 * "exporters" (HatchedSurface.xml).
 *
 * vtkHatchingVectorExporter renders the view's window itself, not through its
 * interactor (a ParaView window's interactor sends renders to the view proxy, whose
 * render sets the view's backgrounds again over the exporter's coverage render). It
 * needs one process (pvpython, pvbatch on one rank); on several
 * ranks it writes nothing and says why. Connected to a pvserver, the view must render
 * on the client (RemoteRenderThreshold above the data's size) for the client's window
 * to hold the geometry; otherwise it writes nothing and says so. From pvpython or
 * pvbatch:
 *
 * @code{.py}
 * exporter = servermanager._getPyProxy(
 *     servermanager.ProxyManager().NewProxy("exporters", "HatchedVectorExporter"))
 * exporter.FileName = "figure.svg"   # or .pdf
 * exporter.SMProxy.SetView(GetActiveView().SMProxy)
 * exporter.Write()
 * @endcode
 *
 * @sa vtkHatchingVectorExporter
 */
#ifndef vtkHatchedSurfaceVectorExporter_h
#define vtkHatchedSurfaceVectorExporter_h

#include "vtkExporter.h"
#include "vtkHatchingParaViewRepresentationModule.h" // for export macro

class VTKHATCHINGPARAVIEWREPRESENTATION_EXPORT vtkHatchedSurfaceVectorExporter : public vtkExporter
{
public:
  static vtkHatchedSurfaceVectorExporter* New();
  vtkTypeMacro(vtkHatchedSurfaceVectorExporter, vtkExporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to write: .svg or .pdf (any case) says the format.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Resolution of the PDF page (vtkHatchingVectorExporter::SetDPI). Default 72.
   */
  vtkSetClampMacro(DPI, double, 10.0, 10000.0);
  vtkGetMacro(DPI, double);
  ///@}

  /// Whether the last Write() wrote a file.
  vtkGetMacro(Written, bool);

protected:
  vtkHatchedSurfaceVectorExporter();
  ~vtkHatchedSurfaceVectorExporter() override;

  void WriteData() override;

  char* FileName = nullptr;
  double DPI = 72.0;
  bool Written = false;

private:
  vtkHatchedSurfaceVectorExporter(const vtkHatchedSurfaceVectorExporter&) = delete;
  void operator=(const vtkHatchedSurfaceVectorExporter&) = delete;
};

#endif
