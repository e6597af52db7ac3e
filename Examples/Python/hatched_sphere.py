#!/usr/bin/env python3
"""A hatched sphere and torus from Python: vtkHatchingPolyDataMapper instead of
vtkPolyDataMapper, written to a PNG file.

    PYTHONPATH=<build>/lib/python3/dist-packages /usr/bin/python3 hatched_sphere.py out.png

(after `cmake --install`, PYTHONPATH=<prefix>/lib/python3/dist-packages; not needed for
the .deb or a /usr prefix). Under no display: xvfb-run -a /usr/bin/python3 ...
"""
import sys

from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformFilter
from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkRenderer,
    vtkRenderWindow,
    vtkWindowToImageFilter,
)

from vtkhatching import vtkHatchingPolyDataMapper, vtkHatchingStyle


def make_scene(size=300, hatched=True):
    """Returns a render window with a hatched sphere: left half of the picture a
    halftone line screen, right half the default cross-hatched stroke map."""
    window = vtkRenderWindow()
    window.SetSize(2 * size, size)
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    for i, mode in enumerate((vtkHatchingStyle.Halftone, vtkHatchingStyle.StrokeMap)):
        sphere = vtkTexturedSphereSource()  # texture coordinates place the strokes
        sphere.SetThetaResolution(64)
        sphere.SetPhiResolution(32)
        pole_up = vtkTransform()
        pole_up.RotateX(-90.0)
        upright = vtkTransformFilter()
        upright.SetInputConnection(sphere.GetOutputPort())
        upright.SetTransform(pole_up)

        if hatched:
            mapper = vtkHatchingPolyDataMapper()
            style = mapper.GetStyle()
            style.SetMode(mode)
            style.SetScreenToLine()  # used by Halftone only
        else:
            from vtkmodules.vtkRenderingCore import vtkPolyDataMapper

            mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(upright.GetOutputPort())

        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetSpecular(0.3)
        actor.GetProperty().SetSpecularPower(30.0)

        renderer = vtkRenderer()
        renderer.SetViewport(0.5 * i, 0.0, 0.5 * (i + 1), 1.0)
        renderer.SetBackground(1.0, 1.0, 1.0)  # paper
        renderer.AddActor(actor)
        light = vtkLight()  # a key light from the upper left
        light.SetLightTypeToCameraLight()
        light.SetPosition(-1.0, 1.0, 1.0)
        light.SetFocalPoint(0.0, 0.0, 0.0)
        renderer.AddLight(light)
        renderer.ResetCamera()
        renderer.GetActiveCamera().Zoom(1.4)
        window.AddRenderer(renderer)
    return window


def capture(window):
    """Renders the window and returns a copy of its pixels (a vtkImageData)."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    image = vtkImageData()
    image.DeepCopy(grab.GetOutput())  # the filter does not keep the window alive
    return image


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    window = make_scene()
    writer = vtkPNGWriter()
    writer.SetFileName(argv[1])
    writer.SetInputData(capture(window))
    writer.Write()
    print("wrote", argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
