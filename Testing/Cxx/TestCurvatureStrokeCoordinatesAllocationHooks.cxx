// SPDX-License-Identifier: BSD-3-Clause
// The curvature filters' CHOLMOD allocation hooks (vtkHatchingSparseCholesky.h: while
// they factor, SuiteSparse_config's malloc, calloc and realloc put large blocks on huge
// pages) are the process's business for the length of a run only, and never replace an
// application's own.
//
// Asserted, with vtkPrincipalCurvatureDirections' global field and
// vtkCurvatureStrokeCoordinates on a closed torus (R = 1, r = 0.4, 300 x 150 quads,
// seams merged) large enough that their factors take blocks of several MiB: after the two filters
// ran with SuiteSparse_config holding the C library's functions, it holds them again; with an
// application's counting hooks in SuiteSparse_config, the filters leave them there and CHOLMOD
// allocates through them (their count grows by the run, blocks of 4 MiB and more among them). Both
// runs solve without error. Built without CHOLMOD the test reports skipped (exit 125).
#include "vtkCurvatureStrokeCoordinates.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkPrincipalCurvatureDirections.h"

#include "vtkCleanPolyData.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <cstdlib>
#include <iostream>

#ifdef VTKHATCHING_HAS_CHOLMOD
#include <SuiteSparse_config.h>
#endif

using vtkHatchingTest::Check;

#ifdef VTKHATCHING_HAS_CHOLMOD
namespace
{
int Calls = 0;
int LargeCalls = 0;
void Count(std::size_t size)
{
  ++Calls;
  LargeCalls += size >= (std::size_t(4) << 20) ? 1 : 0;
}
void* CountingMalloc(std::size_t size)
{
  Count(size);
  return std::malloc(size);
}
void* CountingCalloc(std::size_t count, std::size_t size)
{
  Count(count * size);
  return std::calloc(count, size);
}
void* CountingRealloc(void* block, std::size_t size)
{
  Count(size);
  return std::realloc(block, size);
}

/// Both filters on the surface; true when they ran without error or warning
bool RunFilters(vtkPolyData* surface)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkPrincipalCurvatureDirections> curvature;
  curvature->SetInputData(surface);
  curvature->AddObserver(vtkCommand::ErrorEvent, observer);
  curvature->AddObserver(vtkCommand::WarningEvent, observer);
  vtkNew<vtkCurvatureStrokeCoordinates> strokes;
  strokes->SetInputConnection(curvature->GetOutputPort());
  strokes->AddObserver(vtkCommand::ErrorEvent, observer);
  strokes->AddObserver(vtkCommand::WarningEvent, observer);
  strokes->Update();
  if (observer->GetError() || observer->GetWarning())
  {
    std::cout << observer->GetErrorMessage() << observer->GetWarningMessage() << std::endl;
  }
  return !observer->GetError() && !observer->GetWarning() &&
    strokes->GetOutput()->GetNumberOfPoints() > 0;
}
}
#endif

int TestCurvatureStrokeCoordinatesAllocationHooks(int, char*[])
{
#ifndef VTKHATCHING_HAS_CHOLMOD
  std::cout << "skipped: the module is built without CHOLMOD" << std::endl;
  return 125;
#else
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.4);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(300);
  source->SetVResolution(150);
  source->SetScalarModeToNone();
  source->GenerateNormalsOff();
  vtkNew<vtkCleanPolyData> clean; // merge the parametric seams
  clean->SetInputConnection(source->GetOutputPort());
  clean->ConvertPolysToLinesOff();
  clean->ConvertLinesToPointsOff();
  clean->SetTolerance(1e-9);
  clean->Update();
  vtkPolyData* surface = clean->GetOutput();
  bool ok = Check(SuiteSparse_config.malloc_func == &std::malloc &&
      SuiteSparse_config.calloc_func == &std::calloc &&
      SuiteSparse_config.realloc_func == &std::realloc,
    "SuiteSparse_config starts with the C library's functions");
  ok &= Check(RunFilters(surface), "the filters ran without error or warning");
  ok &= Check(SuiteSparse_config.malloc_func == &std::malloc &&
      SuiteSparse_config.calloc_func == &std::calloc &&
      SuiteSparse_config.realloc_func == &std::realloc,
    "after the filters SuiteSparse_config holds the C library's functions again");

  SuiteSparse_config.malloc_func = &CountingMalloc;
  SuiteSparse_config.calloc_func = &CountingCalloc;
  SuiteSparse_config.realloc_func = &CountingRealloc;
  ok &= Check(RunFilters(surface), "with the application's hooks the filters ran cleanly");
  ok &= Check(SuiteSparse_config.malloc_func == &CountingMalloc &&
      SuiteSparse_config.calloc_func == &CountingCalloc &&
      SuiteSparse_config.realloc_func == &CountingRealloc,
    "the application's hooks are left in place");
  ok &= Check(Calls > 0 && LargeCalls > 0,
    "CHOLMOD allocated through the application's hooks (" + std::to_string(Calls) + " calls, " +
      std::to_string(LargeCalls) + " of 4 MiB or more)");
  SuiteSparse_config.malloc_func = &std::malloc;
  SuiteSparse_config.calloc_func = &std::calloc;
  SuiteSparse_config.realloc_func = &std::realloc;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
#endif
}
