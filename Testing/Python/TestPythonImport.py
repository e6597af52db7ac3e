"""The Python package imports from a given site-packages folder only (the install
tree's or the build tree's) and provides the module's classes with their methods.

    python3 TestPythonImport.py <folder that must hold vtkhatching>
"""
import os
import sys

folder = os.path.realpath(sys.argv[1])
import vtkhatching  # noqa: E402

where = os.path.realpath(os.path.dirname(vtkhatching.__file__))
print("vtkhatching %s from %s" % (vtkhatching.__version__, where))
if os.path.dirname(where) != folder:
    print("FAILED: vtkhatching came from %s, not %s" % (where, folder))
    sys.exit(1)

from vtkhatching import (  # noqa: E402
    vtkHatchingObjectFactory,
    vtkHatchingPaperSource,
    vtkHatchingPolyDataMapper,
    vtkHatchingStyle,
    vtkPrincipalCurvatureDirections,
    vtkStrokeMapSource,
)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLPolyDataMapper  # noqa: E402
from vtkmodules.vtkRenderingCore import vtkRenderWindow  # noqa: E402

mapper = vtkHatchingPolyDataMapper()
checks = [
    (isinstance(mapper, vtkOpenGLPolyDataMapper), "the mapper is a vtkOpenGLPolyDataMapper"),
    (mapper.GetStyle().GetMode() == vtkHatchingStyle.StrokeMap, "default mode StrokeMap"),
    # autoinit: importing vtkhatching registered VTK's OpenGL classes
    (vtkRenderWindow().GetClassName() != "vtkRenderWindow", "an OpenGL render window"),
]
style = vtkHatchingStyle()
style.SetSharpness(5000.0)  # clamped to [1, 1000]
checks.append((style.GetSharpness() == 1000.0, "Sharpness clamped to 1000"))
style.SetInkColor(0.25, 0.5, 0.75)
checks.append((tuple(style.GetInkColor()) == (0.25, 0.5, 0.75), "InkColor round trip"))
style.SetToneArrayName("Height")
checks.append((style.GetToneArrayName() == "Height", "ToneArrayName round trip"))
# lightmap and paper texture
style.SetLightmapArrayName("Detail")
style.SetLightmapOctaves(9.0)  # clamped to [0, 4]
checks.append((style.GetLightmapArrayName() == "Detail" and style.GetLightmapOctaves() == 4.0,
               "lightmap settings"))
paper = vtkHatchingPaperSource()
paper.SetSize(16)
paper.Update()
style.SetPaperImage(paper.GetOutput())
style.SetPaperPlacementToSurface()
checks.append((style.GetPaperImage().GetDimensions() == (16, 16, 1) and
               style.GetPaperPlacement() == vtkHatchingStyle.PaperOnSurface, "paper image"))
strokes = vtkStrokeMapSource()
strokes.AddLayer(0.0, 10.0, 2.0)
checks.append((strokes.GetNumberOfLayers() == 1, "vtkStrokeMapSource.AddLayer"))
vtkHatchingObjectFactory.Install()
from vtkmodules.vtkRenderingCore import vtkPolyDataMapper  # noqa: E402
checks.append((vtkPolyDataMapper().IsA("vtkHatchingPolyDataMapper") == 1,
               "vtkHatchingObjectFactory.Install() overrides vtkPolyDataMapper"))
vtkHatchingObjectFactory.Uninstall()
checks.append((vtkPolyDataMapper().IsA("vtkHatchingPolyDataMapper") == 0, "Uninstall()"))
curvature = vtkPrincipalCurvatureDirections()
checks.append((curvature.GetClassName() == "vtkPrincipalCurvatureDirections", "the curvature filter"))

failed = [text for ok, text in checks if not ok]
for ok, text in checks:
    print("%s %s" % ("ok    " if ok else "FAILED", text))
sys.exit(1 if failed else 0)
