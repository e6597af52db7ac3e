// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchInput.h"

#include "vtkhatchDisplay.h"
#include "vtkhatchErrors.h"
#include "vtkhatchInputCheck.h"
#include "vtkhatchIsoValue.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNIFTIImageReader.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkRenderWindow.h"
#include "vtkSTLReader.h"
#include "vtkTimerLog.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLReader.h"
#include "vtkXMLUnstructuredGridReader.h"

#include <new>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace vtkhatch
{
namespace
{
// Prints "stage NN%" lines for a filter's progress events (at most every 25%).
class ProgressReporter
{
public:
  ProgressReporter()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject* caller, unsigned long, void* client, void*)
      {
        auto self = static_cast<ProgressReporter*>(client);
        const double p = static_cast<vtkAlgorithm*>(caller)->GetProgress();
        const int step = static_cast<int>(p * 4.0);
        // only stages that take a while get a progress line
        if (step > self->LastStep && step < 4 &&
          vtkTimerLog::GetUniversalTime() - self->Start > 0.5)
        {
          self->LastStep = step;
          Progress(self->Stage + " " + std::to_string(step * 25) + "%");
        }
      });
  }
  void Watch(vtkAlgorithm* algorithm, const std::string& stage)
  {
    this->Stage = stage;
    this->LastStep = 0;
    this->Start = vtkTimerLog::GetUniversalTime();
    algorithm->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  std::string Stage;
  int LastStep = 0;
  double Start = 0.0;
  vtkNew<vtkCallbackCommand> Command;
};

}

// Reads the file into a data set; returns an exit code (ExitOk on success).
int Read(const Options& o, vtkRenderWindow* window, vtkSmartPointer<vtkDataObject>& data,
  vtkMatrix4x4*& niftiMatrix, vtkSmartPointer<vtkAlgorithm>& keepReader)
{
  struct stat info;
  if (stat(o.Input.c_str(), &info) != 0)
  {
    return Fail(ExitBadInput, "no such file: " + o.Input);
  }
  if (S_ISDIR(info.st_mode))
  {
    return Fail(ExitBadInput, o.Input + " is a directory, not a data file");
  }
  if (access(o.Input.c_str(), R_OK) != 0)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": permission denied");
  }
  if (info.st_size == 0)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": the file is empty");
  }

  const std::string name = Lower(o.Input);
  vtkSmartPointer<vtkAlgorithm> reader;
  std::string kind;
  bool valid = true;
  niftiMatrix = nullptr;
  if (EndsWith(name, ".vtp") || EndsWith(name, ".vtu") || EndsWith(name, ".vti"))
  {
    vtkXMLReader* xml = nullptr;
    if (EndsWith(name, ".vtp"))
    {
      kind = "VTK XML polydata (.vtp)";
      xml = vtkXMLPolyDataReader::New();
    }
    else if (EndsWith(name, ".vtu"))
    {
      kind = "VTK XML unstructured grid (.vtu)";
      xml = vtkXMLUnstructuredGridReader::New();
    }
    else
    {
      kind = "VTK XML image (.vti)";
      xml = vtkXMLImageDataReader::New();
    }
    xml->SetFileName(o.Input.c_str());
    reader = xml;
    xml->Delete();
    valid = xml->CanReadFile(o.Input.c_str()) != 0;
  }
  else if (EndsWith(name, ".vtk"))
  {
    kind = "legacy VTK (.vtk)";
    vtkNew<vtkDataSetReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    // the header names the data type: a file that is not legacy VTK has none
    ErrorCollector headerErrors;
    headerErrors.Watch(r);
    valid = r->ReadOutputType() >= 0 && headerErrors.Errors.empty();
  }
  else if (EndsWith(name, ".ply"))
  {
    kind = "PLY (.ply)";
    vtkNew<vtkPLYReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    valid = vtkPLYReader::CanReadFile(o.Input.c_str()) != 0;
    // VTK's PLY reader reads what the header announces, whatever the file holds
    const std::string why = valid ? vtkhatch::CheckPLY(o.Input) : std::string();
    if (!why.empty())
    {
      return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + why);
    }
  }
  else if (EndsWith(name, ".stl"))
  {
    kind = "STL (.stl)";
    vtkNew<vtkSTLReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
  }
  else if (EndsWith(name, ".obj"))
  {
    kind = "Wavefront OBJ (.obj)";
    vtkNew<vtkOBJReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
  }
  else if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    kind = "NIfTI (.nii, .nii.gz)";
    vtkNew<vtkNIFTIImageReader> r;
    r->SetFileName(o.Input.c_str());
    reader = r.Get();
    valid = r->CanReadFile(o.Input.c_str()) != 0;
  }
  else
  {
    const size_t dot = o.Input.find_last_of("./");
    const std::string ext = dot != std::string::npos && o.Input[dot] == '.'
      ? o.Input.substr(dot)
      : std::string("(no extension)");
    return Fail(ExitBadInput,
      "unsupported file type " + ext + " of " + o.Input +
        "; vtkhatch reads .vtp .vtk .vtu .ply .stl .obj .vti .nii .nii.gz");
  }
  if (!valid)
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + ": not a valid " + kind + " file");
  }

  // the recorded events to replay are an input too: checked before the display, whose
  // message would hide a wrong file name where no window can open
  struct stat events;
  if (!o.PlayEvents.empty() && stat(o.PlayEvents.c_str(), &events) != 0)
  {
    return Fail(ExitBadInput, "no such file of recorded events: " + o.PlayEvents);
  }

  // the file looks right; before the real work: can the window draw here?
  const int display = CheckDisplay(window, o.Interactive);
  if (display != ExitOk)
  {
    return display;
  }

  Progress("reading " + o.Input);
  ErrorCollector errors;
  errors.Watch(reader);
  ProgressReporter progress;
  progress.Watch(reader, "reading");
  const std::string tooLarge = vtkhatch::CheckExtent(reader);
  if (!tooLarge.empty())
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + tooLarge);
  }
  vtkhatch::MessageRecorder printed; // the messages of readers inside readers
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    // a size in the file (points, cells, an image's extent) beyond the memory
    return Fail(ExitBadInput,
      "cannot read " + o.Input + " as " + kind + ": it announces more data than fits in memory");
  }
  data = reader->GetOutputDataObject(0);
  const unsigned long code = reader->GetErrorCode();
  if (errors.Errors.empty() && !printed.ReadError().empty())
  {
    errors.Errors.push_back(printed.ReadError()); // e.g. a legacy file cut short
  }
  if (!errors.Errors.empty() || code != 0 || !data)
  {
    std::string why = Describe(errors.Errors);
    if (why.empty())
    {
      why = code != 0 ? "read error" : "no data";
    }
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + why);
  }
  // the readers do not check the cells they return; the filters after them trust them
  const std::string broken = vtkhatch::CheckCells(data);
  if (!broken.empty())
  {
    return Fail(ExitBadInput, "cannot read " + o.Input + " as " + kind + ": " + broken);
  }
  if (auto nifti = vtkNIFTIImageReader::SafeDownCast(reader))
  {
    niftiMatrix = nifti->GetSFormMatrix() ? nifti->GetSFormMatrix() : nifti->GetQFormMatrix();
  }
  keepReader = reader;
  return ExitOk;
}

// Turns what was read into a lit surface with normals; returns an exit code.
int MakeSurface(const Options& o, vtkDataObject* data, vtkMatrix4x4* niftiMatrix,
  vtkSmartPointer<vtkPolyData>& surface)
{
  ErrorCollector errors;
  ProgressReporter progress;
  vtkSmartPointer<vtkPolyData> poly;
  vtkImageData* image = vtkImageData::SafeDownCast(data);
  if (image)
  {
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    if (!scalars)
    {
      return Fail(ExitBadInput, o.Input + " is an image without point scalars: no isosurface");
    }
    double range[2];
    scalars->GetRange(range, 0);
    double iso = o.Iso;
    std::ostringstream what;
    if (o.HasIso)
    {
      what << "isosurface at " << iso << " (--iso; ";
    }
    else
    {
      vtkhatchIsoValue chosen;
      std::string why;
      if (!vtkhatchOtsuIsoValue(image, chosen, why))
      {
        return Fail(ExitBadInput, "no isosurface in " + o.Input + ": " + why);
      }
      iso = chosen.Value;
      what << "isosurface at " << iso << " (Otsu's threshold of the voxels from " << chosen.Low
           << " to " << chosen.High << ", leaving out " << 100.0 * chosen.OutlierShare
           << "% outliers and " << 100.0 * chosen.BackgroundShare
           << "% background; --iso VALUE sets another; ";
    }
    what << "scalar range " << range[0] << " to " << range[1] << ", " << image->GetNumberOfPoints()
         << " voxels)";
    Progress(what.str());
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputData(image);
    contour->SetValue(0, iso);
    contour->ComputeNormalsOn();
    contour->ComputeScalarsOff();
    // the volume's other point arrays onto the surface, for --tone-array
    contour->SetInterpolateAttributes(!o.ToneArray.empty());
    errors.Watch(contour);
    progress.Watch(contour, "isosurface");
    contour->Update();
    poly = contour->GetOutput();
    if (!errors.Errors.empty())
    {
      return Fail(ExitBadInput, "isosurface of " + o.Input + " failed: " + Describe(errors.Errors));
    }
    if (poly->GetNumberOfPolys() > 0)
    {
      Progress("isosurface: " + std::to_string(poly->GetNumberOfPolys()) + " triangles");
    }
    else
    {
      std::ostringstream msg;
      msg << "the isosurface at " << iso << " of " << o.Input
          << " is empty: choose --iso inside the scalar range " << range[0] << " to " << range[1];
      return Fail(ExitBadInput, msg.str());
    }
    if (niftiMatrix)
    {
      // NIfTI: voxel to patient (RAS) coordinates, so the anatomy is the right way round
      vtkNew<vtkTransform> transform;
      transform->SetMatrix(niftiMatrix);
      vtkNew<vtkTransformFilter> place;
      place->SetInputData(poly);
      place->SetTransform(transform);
      place->Update();
      poly = vtkPolyData::SafeDownCast(place->GetOutput());
    }
  }
  else if (vtkPolyData* p = vtkPolyData::SafeDownCast(data))
  {
    poly = p;
    if (o.HasIso)
    {
      Progress("--iso ignored: " + o.Input + " is a surface");
    }
  }
  else if (vtkDataSet* set = vtkDataSet::SafeDownCast(data))
  {
    Progress("extracting the outer surface");
    vtkNew<vtkDataSetSurfaceFilter> outer;
    outer->SetInputData(set);
    errors.Watch(outer);
    outer->Update();
    poly = outer->GetOutput();
  }
  else
  {
    return Fail(ExitBadInput,
      o.Input + " holds a " + data->GetClassName() + ", not a surface, grid or image");
  }

  // lines and vertices are not hatched: keep the polygons (and strips)
  const vtkIdType polygons = poly->GetNumberOfPolys() + poly->GetNumberOfStrips();
  if (polygons == 0)
  {
    std::ostringstream msg;
    msg << o.Input << " has no polygons to draw (" << poly->GetNumberOfPoints() << " points, "
        << poly->GetNumberOfLines() << " lines)";
    return Fail(ExitBadInput, msg.str());
  }

  if (!o.ToneArray.empty() && !poly->GetPointData()->GetArray(o.ToneArray.c_str()) &&
    poly->GetCellData()->GetArray(o.ToneArray.c_str()))
  {
    return Fail(ExitBadInput,
      "'" + o.ToneArray + "' in " + o.Input +
        " is a cell array; the tone comes from point arrays only (convert it with "
        "vtkCellDataToPointData first)");
  }
  if (!o.ToneArray.empty() && !poly->GetPointData()->GetArray(o.ToneArray.c_str()))
  {
    std::string names;
    for (int i = 0; i < poly->GetPointData()->GetNumberOfArrays(); ++i)
    {
      const char* n = poly->GetPointData()->GetArrayName(i);
      if (n)
      {
        names += std::string(names.empty() ? "" : ", ") + n;
      }
    }
    return Fail(ExitBadInput,
      "no point array '" + o.ToneArray + "' in " + o.Input +
        (names.empty() ? std::string(" (it has no point arrays)")
                       : " (point arrays: " + names + ")"));
  }

  // A mesh without texture coordinates is drawn along its lines of curvature only when it
  // is made of triangles (the library keeps other cells, and their ids, in object
  // space): vtkhatch needs no cell ids, so quads, polygons and strips become triangles
  vtkDataArray* tcoords = poly->GetPointData()->GetTCoords();
  const bool textured =
    tcoords && (tcoords->GetNumberOfComponents() == 2 || tcoords->GetNumberOfComponents() == 3);
  if (o.Coordinates < 0 && !textured &&
    (poly->GetNumberOfStrips() > 0 || poly->GetPolys()->IsHomogeneous() != 3))
  {
    Progress("triangulating (for strokes along the lines of curvature)");
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(poly);
    triangles->PassVertsOff();
    triangles->PassLinesOff();
    errors.Watch(triangles);
    triangles->Update();
    poly = triangles->GetOutput();
  }

  if (!poly->GetPointData()->GetNormals())
  {
    Progress("computing normals");
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(poly);
    normals->SetFeatureAngle(60.0);
    normals->ConsistencyOn();
    errors.Watch(normals);
    progress.Watch(normals, "normals");
    normals->Update();
    poly = normals->GetOutput();
  }
  surface = poly;
  return ExitOk;
}
}
