#!/usr/bin/env python3
"""The hatched sphere of hatched_sphere.py written as vector files: every stroke a
filled path in an SVG or PDF file (vtkHatchingVectorExporter; the format from the
extension), beside the PNG of the window.

    PYTHONPATH=<build>/lib/python3/dist-packages /usr/bin/python3 vector_export.py out.svg [out.pdf ...]

Under no display: xvfb-run -a /usr/bin/python3 ...
"""
import sys

from hatched_sphere import make_scene

from vtkhatching import vtkHatchingVectorExporter


def export(window, path, magnification=2):
    """Writes the window's drawing to path (.svg or .pdf); returns the exporter, whose
    GetWritten(), GetNumberOfPaths() and GetStrokesAsRaster() say what was written."""
    exporter = vtkHatchingVectorExporter()
    exporter.SetRenderWindow(window)
    exporter.SetFileName(path)
    exporter.SetMagnification(magnification)  # the coverage rendered at 2x: finer outlines
    exporter.Write()
    return exporter


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    window = make_scene()
    window.Render()
    for path in argv[1:]:
        exporter = export(window, path)
        if not exporter.GetWritten():
            return 1
        print("wrote", path, "with", exporter.GetNumberOfPaths(), "stroke outlines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
