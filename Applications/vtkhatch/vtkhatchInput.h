// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchInput.h
 * @brief vtkhatch's input: a data file read and made into a lit surface.
 *
 * Read checks the file (exists, readable, not empty, of a type vtkhatch reads, with the
 * header of that type) before reading it, so that a bad file gives one clear message;
 * MakeSurface turns what was read into polygons with normals: a surface as it is, the
 * outer surface of volumetric cells, or the isosurface of an image at --iso or at the
 * threshold its histogram suggests (vtkhatchIsoValue).
 */
#ifndef vtkhatchInput_h
#define vtkhatchInput_h

#include "vtkhatchOptions.h"

#include "vtkSmartPointer.h"

class vtkAlgorithm;
class vtkDataObject;
class vtkMatrix4x4;
class vtkPolyData;
class vtkRenderWindow;

namespace vtkhatch
{
/// Reads o.Input; returns an exit code (ExitOk on success). The window is asked whether
/// it can draw (vtkhatchDisplay) once the file looks right and before the real work.
int Read(const Options& o, vtkRenderWindow* window, vtkSmartPointer<vtkDataObject>& data,
  vtkMatrix4x4*& niftiMatrix, vtkSmartPointer<vtkAlgorithm>& keepReader);

/// Turns what was read into a lit surface with normals; returns an exit code.
int MakeSurface(const Options& o, vtkDataObject* data, vtkMatrix4x4* niftiMatrix,
  vtkSmartPointer<vtkPolyData>& surface);
}

#endif
