// SPDX-License-Identifier: BSD-3-Clause
// vtkhatch: renders a data file as a pen-and-ink drawing (vtkHatchingPolyDataMapper)
// into a PNG file, or shows it in the interactive viewer. Run `vtkhatch --help` for the
// options and the viewer's keys.
//
// Surfaces (.vtp, .vtk, .vtu, .ply, .stl, .obj) are drawn as they are (volumetric
// cells through their outer surface); images (.vti, .nii, .nii.gz, and legacy .vtk
// structured points) through an isosurface. Exit codes: 0 written (or the viewer
// closed), 1 bad input file or no display for the viewer, 2 bad command line,
// 3 rendering or writing failed.
#include "vtkhatchErrors.h"
#include "vtkhatchInput.h"
#include "vtkhatchOptions.h"
#include "vtkhatchScene.h"
#include "vtkhatchViewer.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingVectorExporter.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <string>

using namespace vtkhatch;

namespace
{
// Share of the picture's pixels nearer the ink than the paper colour.
double InkShare(vtkImageData* image, const double ink[3], const double paper[3])
{
  vtkUnsignedCharArray* pixels =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (!pixels || pixels->GetNumberOfComponents() < 3)
  {
    return 0.0;
  }
  const vtkIdType n = pixels->GetNumberOfTuples();
  vtkIdType inked = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double toInk = 0.0, toPaper = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double v = pixels->GetValue(i * pixels->GetNumberOfComponents() + c) / 255.0;
      toInk += (v - ink[c]) * (v - ink[c]);
      toPaper += (v - paper[c]) * (v - paper[c]);
    }
    inked += toInk < toPaper ? 1 : 0;
  }
  return n > 0 ? static_cast<double>(inked) / n : 0.0;
}

// Draws the scene into o.Output; returns an exit code.
int WritePicture(
  const Options& o, vtkhatchScene& scene, vtkRenderWindow* window, vtkTimerLog* timer)
{
  vtkPolyData* surface = scene.GetSurface();
  ErrorCollector renderErrors;
  window->AddObserver(vtkCommand::ErrorEvent, renderErrors.Command);
  scene.GetMapper()->AddObserver(vtkCommand::ErrorEvent, renderErrors.Command);
  std::ostringstream what;
  what << "rendering " << surface->GetNumberOfPolys() + surface->GetNumberOfStrips()
       << " polygons at " << o.Size[0] << "x" << o.Size[1];
  if (o.Outline)
  {
    what << " with " << o.OutlineWidth << " px outlines";
  }
  Progress(what.str());
  window->Render();
  scene.ReportCoordinates();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* picture = grab->GetOutput();
  int dims[3];
  picture->GetDimensions(dims);
  if (!renderErrors.Errors.empty() || dims[0] != o.Size[0] || dims[1] != o.Size[1])
  {
    return Fail(ExitRenderFailed, "rendering failed: " + Describe(renderErrors.Errors));
  }
  const double ink = InkShare(picture, o.Ink, o.Paper);
  if (ink == 0.0)
  {
    // blank paper is never the drawing someone asked for: say so instead of writing it
    std::ostringstream b;
    const double* bounds = surface->GetBounds();
    b << bounds[0] << ".." << bounds[1] << ", " << bounds[2] << ".." << bounds[3] << ", "
      << bounds[4] << ".." << bounds[5];
    return Fail(ExitRenderFailed,
      "nothing was drawn, the picture is blank paper: the model is out of view "
      "(--view, --zoom) or its points are far apart or broken (bounds " +
        b.str() + "); no file written");
  }

  std::string lower = o.Output;
  for (char& c : lower)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  const std::string extension = lower.size() > 4 ? lower.substr(lower.size() - 4) : "";
  if (extension == ".svg" || extension == ".pdf")
  {
    // every stroke and outline a filled path, from the same view
    vtkNew<vtkHatchingVectorExporter> exporter;
    ErrorCollector exportErrors;
    exporter->AddObserver(vtkCommand::ErrorEvent, exportErrors.Command);
    exporter->SetRenderWindow(window);
    exporter->SetFileName(o.Output.c_str());
    exporter->SetDPI(o.Dpi * 72.0 / 96.0); // the PDF page: the --size at 96 dpi
    exporter->Write();
    if (!exporter->GetWritten())
    {
      return Fail(ExitRenderFailed,
        "cannot write " + o.Output + ": " +
          (exportErrors.Errors.empty() ? std::string("write error")
                                       : Describe(exportErrors.Errors)));
    }
    timer->StopTimer();
    char summary[200];
    std::snprintf(summary, sizeof(summary),
      "wrote %s (%dx%d, %lld stroke outlines%s, %.1f%% ink, %.2f s)", o.Output.c_str(), o.Size[0],
      o.Size[1], static_cast<long long>(exporter->GetNumberOfPaths()),
      exporter->GetStrokesAsRaster() ? " embedded as a raster" : "", 100.0 * ink,
      timer->GetElapsedTime());
    Progress(summary);
    return ExitOk;
  }

  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(o.Output.c_str());
  ErrorCollector writeErrors;
  writeErrors.Watch(writer);
  writer->Write();
  if (!writeErrors.Errors.empty() || writer->GetErrorCode() != 0)
  {
    return Fail(ExitRenderFailed,
      "cannot write " + o.Output + ": " +
        (writeErrors.Errors.empty() ? std::string("write error") : Describe(writeErrors.Errors)));
  }
  timer->StopTimer();
  char summary[160];
  std::snprintf(summary, sizeof(summary), "wrote %s (%dx%d, %.1f%% ink, %.2f s)", o.Output.c_str(),
    o.Size[0], o.Size[1], 100.0 * ink, timer->GetElapsedTime());
  Progress(summary);
  return ExitOk;
}
}

int main(int argc, char* argv[])
{
  Options o;
  const int parsed = ParseArguments(argc, argv, o);
  if (parsed >= 0)
  {
    return parsed;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkNew<vtkRenderWindow> window;

  vtkSmartPointer<vtkDataObject> data;
  vtkMatrix4x4* niftiMatrix = nullptr;
  vtkSmartPointer<vtkAlgorithm> reader;
  int code = Read(o, window, data, niftiMatrix, reader);
  if (code != ExitOk)
  {
    return code;
  }
  vtkSmartPointer<vtkPolyData> surface;
  code = MakeSurface(o, data, niftiMatrix, surface);
  if (code != ExitOk)
  {
    return code;
  }

  if (!o.Interactive)
  {
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
  }
  vtkhatchScene scene;
  scene.Build(o, surface, window);
  scene.FitCamera();
  if (o.Interactive)
  {
    vtkhatchViewer viewer;
    return viewer.Run(o, scene, window);
  }
  return WritePicture(o, scene, window, timer);
}
