// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchScene.h
 * @brief The hatched scene vtkhatch draws, the same for a PNG and for the viewer.
 *
 * One surface through a vtkHatchingPolyDataMapper styled from the options, lit by one
 * key light (relative to the camera, from the upper left unless --light says otherwise),
 * on paper, optionally with outlines (vtkHatchingOutlinePass), and the camera fitted to
 * the model's outline on the screen. The viewer changes it while it runs: the style, the
 * outlines, and whether the light follows the camera or stays where it is in the scene.
 */
#ifndef vtkhatchScene_h
#define vtkhatchScene_h

#include "vtkhatchErrors.h"
#include "vtkhatchOptions.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkActor;
class vtkHatchingPolyDataMapper;
class vtkHatchingStyle;
class vtkLight;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;

class vtkhatchScene
{
public:
  vtkhatchScene();
  ~vtkhatchScene();
  vtkhatchScene(const vtkhatchScene&) = delete;
  vtkhatchScene& operator=(const vtkhatchScene&) = delete;

  /// Builds the scene from the options and puts it into the window (at o.Size).
  void Build(const vtkhatch::Options& o, vtkPolyData* surface, vtkRenderWindow* window);

  /// The camera from --view, --azimuth, --elevation, fitted, then --zoom.
  void FitCamera();

  void SetOutline(bool on);
  bool GetOutline() const { return this->Outline; }

  /// true: the light keeps its place relative to the camera; false: it stays where it
  /// is now in the scene while the camera turns
  void SetLightFollowsCamera(bool follows);
  bool GetLightFollowsCamera() const { return this->LightFollowsCamera; }

  /// whether the surface has (2- or 3-component) texture coordinates
  bool HasTextureCoordinates() const { return this->TextureCoordinates; }

  /// Where the strokes are, for the viewer's overlay: texture coordinates, screen,
  /// object, or for a mesh without texture coordinates in the default mode "automatic"
  /// before the first ReportCoordinates, then what the mapper chose (curvature or
  /// object).
  std::string CoordinatesName();

  /// After a render: prints (Progress) where the strokes went when that changed, with
  /// the mapper's reason when a mesh without texture coordinates keeps object space, and
  /// its other warnings.
  void ReportCoordinates();

  vtkHatchingStyle* GetStyle();
  vtkHatchingPolyDataMapper* GetMapper() { return this->Mapper; }
  vtkRenderer* GetRenderer() { return this->Renderer; }
  vtkPolyData* GetSurface();

private:
  vtkhatch::Options Options;
  vtkSmartPointer<vtkPolyData> Surface;
  vtkNew<vtkHatchingPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkLight> Light;
  bool Outline = false;
  bool LightFollowsCamera = true;
  bool TextureCoordinates = false;
  vtkhatch::ErrorCollector Warnings; // the mapper's warnings, until reported
  bool Drawn = false;                // ReportCoordinates was called
  bool ReportedAutomatic = false;
  int ReportedUsed = -1;
  std::string ObjectSpaceReason; // the mapper's, for a mesh without texture coordinates
};

#endif
