// SPDX-License-Identifier: BSD-3-Clause
// The smallest complete use of vtkHatching: a sphere drawn as a pen-and-ink hatching
// and written to a PNG file.
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexturedSphereSource.h"
#include "vtkWindowToImageFilter.h"

int main(int argc, char* argv[])
{
  vtkNew<vtkTexturedSphereSource> sphere; // a surface with texture coordinates
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);

  vtkNew<vtkHatchingPolyDataMapper> mapper; // instead of vtkPolyDataMapper
  mapper->SetInputConnection(sphere->GetOutputPort());
  mapper->GetStyle()->SetModeToHalftone(); // or keep the default cross-hatching

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1); // paper
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(300, 300);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argc > 1 ? argv[1] : "sphere.png");
  writer->Write();
  return 0;
}
