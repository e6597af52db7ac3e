"""Python test (labels `python`, `vector`): vtkHatchingVectorExporter from Python.
Writes Examples/Python/vector_export.py's scene (hatched_sphere.py: halftone and stroke
map side by side, 600 x 300) as SVG and as PDF and checks
  1. each file is written, its strokes as paths (more than 100 outlines, no raster),
  2. rasterized at the window's size (rsvg-convert, pdftoppm), it matches the window's
     picture: ink (luminance below 1/2) intersection over union >= 0.9, mean ink within
     0.02,
  3. a bad name (.png) writes nothing and reports an error.
Reports skipped (exit 125) without rsvg-convert or pdftoppm.

    python3 TestHatchingVectorPython.py <example dir> <output dir>
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, sys.argv[1])
from hatched_sphere import capture, make_scene  # noqa: E402
from vector_export import export  # noqa: E402

from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402

out_dir = sys.argv[2]
rsvg, pdftoppm = shutil.which("rsvg-convert"), shutil.which("pdftoppm")
if not rsvg or not pdftoppm:
    print("skipped: rsvg-convert (librsvg2-bin) or pdftoppm (poppler-utils) not found")
    sys.exit(125)
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def inks(image):
    """per pixel: luminance below 1/2"""
    scalars = image.GetPointData().GetScalars()
    n, c = scalars.GetNumberOfTuples(), scalars.GetNumberOfComponents()
    values = [scalars.GetValue(i) for i in range(n * c)]
    ink, total = [], 0.0
    for i in range(n):
        r, g, b = values[c * i : c * i + 3]
        k = 1.0 - (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0
        ink.append(k > 0.5)
        total += k
    return ink, total / n


def rasterize(path, width, height):
    png = path + ".png"
    if path.endswith(".pdf"):
        command = [pdftoppm, "-png", "-singlefile", "-scale-to-x", str(width),
                   "-scale-to-y", str(height), path, path]
    else:
        command = [rsvg, "-w", str(width), "-h", str(height), "-o", png, path]
    subprocess.run(command, check=True)
    reader = vtkPNGReader()
    reader.SetFileName(png)
    reader.Update()
    return reader.GetOutput()


window = make_scene()
gpu_ink, gpu_mean = inks(capture(window))
width, height = window.GetSize()
for name in ("python-vector.svg", "python-vector.pdf"):
    path = os.path.join(out_dir, name)
    exporter = export(window, path)
    check(exporter.GetWritten(), name + " written")
    check(exporter.GetNumberOfPaths() > 100 and not exporter.GetStrokesAsRaster(),
          "%s: %d stroke outlines as paths" % (name, exporter.GetNumberOfPaths()))
    file_ink, file_mean = inks(rasterize(path, width, height))
    both = sum(1 for a, b in zip(gpu_ink, file_ink) if a and b)
    either = sum(1 for a, b in zip(gpu_ink, file_ink) if a or b)
    iou = both / either if either else 1.0
    check(iou >= 0.9, "%s: ink intersection over union %.3f >= 0.9" % (name, iou))
    check(abs(file_mean - gpu_mean) <= 0.02,
          "%s: mean ink %.4f, window %.4f" % (name, file_mean, gpu_mean))

bad = os.path.join(out_dir, "python-vector-bad.png")
if os.path.exists(bad):
    os.remove(bad)
exporter = export(window, bad)  # prints VTK's error message
check(not exporter.GetWritten() and not os.path.exists(bad), "a .png name writes nothing")

sys.exit(1 if failures else 0)
