// SPDX-License-Identifier: BSD-3-Clause
// Scalar colouring drives the tone when the tone comes from the lit colour
// (vtkHatchingStyle::LitColorTone): VTK's lit colour is the intensity I, so a quad whose
// halves get two colours from a data array is hatched with 1 - I ink in each half.
//
// A unit quad fills the window face-on under the headlight (diffuse 1, ambient 0, so
// the lit colour is the scalar colour). Three ways VTK colours by data are checked:
// direct RGB cell colours, point scalars through a lookup table (colours interpolated
// per vertex), and the same with InterpolateScalarsBeforeMapping (VTK then colours
// through a 1D texture and texture coordinates of its own, a separate shader path).
// Each half's mean ink must be within 0.06 of 1 - luminance(colour). With the default
// light tone (automatic: light only for scalar colours) the cell colours draw the
// light's tone instead, paper white in both halves (ink below 0.06).
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestUtilities.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
double Luminance(const double rgb[3])
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}
}

int TestIllustrationScalarColors(int argc, char* argv[])
{
  bool ok = true;
  // 2 x 1 cells: the left cell and the right cell
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(2, 1);
  plane->Update();
  vtkNew<vtkPolyData> quad;
  quad->DeepCopy(plane->GetOutput());

  const double dark[3] = { 0.6, 0.2, 0.2 };  // luminance 0.284
  const double light[3] = { 0.7, 0.8, 0.9 }; // luminance 0.786

  // direct RGB colours per cell
  vtkNew<vtkUnsignedCharArray> cellColors;
  cellColors->SetName("rgb");
  cellColors->SetNumberOfComponents(3);
  for (int c = 0; c < 2; ++c)
  {
    const double* rgb = c == 0 ? dark : light;
    cellColors->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
  }
  quad->GetCellData()->AddArray(cellColors);
  // a point value: 0 on the left edge, 1 on the right edge (x = -0.5 ... 0.5)
  vtkNew<vtkFloatArray> value;
  value->SetName("value");
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    double p[3];
    quad->GetPoint(i, p);
    value->InsertNextValue(static_cast<float>(p[0] + 0.5));
  }
  quad->GetPointData()->AddArray(value);

  vtkNew<vtkLookupTable> lut; // grey ramp from 0.2 to 0.9
  lut->SetHueRange(0, 0);
  lut->SetSaturationRange(0, 0);
  lut->SetValueRange(0.2, 0.9);
  lut->SetRampToLinear();
  lut->SetTableRange(0, 1);
  lut->Build();

  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(nullptr);
  scene.Mapper->SetInputData(quad);
  vtkHatchingTest::LookAtQuad(scene.Renderer, 0.5);
  scene.Actor->GetProperty()->SetAmbient(0.0);
  scene.Actor->GetProperty()->SetDiffuse(1.0);
  scene.Actor->GetProperty()->SetSpecular(0.0);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  style->SetModeToHalftone();
  style->SetScreenToLine();
  style->SetCoordinateModeToScreenSpace();
  style->SetLightToneToLitColor();

  // 1. direct cell colours
  scene.Mapper->SetScalarModeToUseCellFieldData();
  scene.Mapper->SelectColorArray("rgb");
  scene.Mapper->SetColorModeToDirectScalars();
  scene.Mapper->ScalarVisibilityOn();
  scene.Window->Render();
  auto image = vtkHatchingTest::Capture(scene.Window);
  vtkHatchingTest::Save(image, argc, argv, "TestIllustrationScalarColors-cells");
  // halves, 10 pixels away from the middle and the border
  double left = vtkHatchingTest::MeanInk(image, 10, 140, 10, 290);
  double right = vtkHatchingTest::MeanInk(image, 160, 290, 10, 290);
  ok &= Check(std::abs(left - (1 - Luminance(dark))) < 0.06,
    "cell colours, dark half: ink " + Num(left) + ", expected " + Num(1 - Luminance(dark)));
  ok &= Check(std::abs(right - (1 - Luminance(light))) < 0.06,
    "cell colours, light half: ink " + Num(right) + ", expected " + Num(1 - Luminance(light)));

  // the default light tone: the light alone, the same in both halves
  style->SetLightToneToAutomatic();
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  left = vtkHatchingTest::MeanInk(image, 10, 140, 10, 290);
  right = vtkHatchingTest::MeanInk(image, 160, 290, 10, 290);
  ok &= Check(left < 0.06 && right < 0.06,
    "cell colours, default light tone: ink " + Num(left) + " and " + Num(right) +
      ", expected the light's paper white in both halves");
  style->SetLightToneToLitColor();

  // 2. and 3. point scalars through a lookup table, colours interpolated after and
  // before mapping; the quarter columns x = 0.25 and 0.75 of the width have values
  // 0.25 and 0.75
  scene.Mapper->SetScalarModeToUsePointFieldData();
  scene.Mapper->SelectColorArray("value");
  scene.Mapper->SetColorModeToMapScalars();
  scene.Mapper->SetLookupTable(lut);
  scene.Mapper->UseLookupTableScalarRangeOn();
  for (int before = 0; before < 2; ++before)
  {
    scene.Mapper->SetInterpolateScalarsBeforeMapping(before);
    scene.Window->Render();
    image = vtkHatchingTest::Capture(scene.Window);
    vtkHatchingTest::Save(image, argc, argv,
      std::string("TestIllustrationScalarColors-lut") + (before ? "-before" : "-after"));
    const std::string name =
      before ? "lookup table, interpolated before mapping" : "lookup table, colours interpolated";
    for (int q = 0; q < 2; ++q)
    {
      const double v = q == 0 ? 0.25 : 0.75;
      const double grey = 0.2 + 0.7 * v;
      const int x = q == 0 ? 75 : 225;
      const double ink = vtkHatchingTest::MeanInk(image, x - 16, x + 16, 20, 280);
      ok &= Check(std::abs(ink - (1 - grey)) < 0.06,
        name + ", value " + Num(v) + ": ink " + Num(ink) + ", expected " + Num(1 - grey));
    }
  }

  // scalar visibility off: the actor's colour (white) sets the tone, near-white paper
  scene.Mapper->ScalarVisibilityOff();
  scene.Window->Render();
  image = vtkHatchingTest::Capture(scene.Window);
  const double off = vtkHatchingTest::MeanInk(image, 10, 290, 10, 290);
  ok &= Check(off < 0.06, "scalar visibility off: white actor, ink " + Num(off));
  return ok ? 0 : 1;
}
