"""Python test (label `python`): the wrapped module renders from Python like it does
from C++. Renders Examples/Python/hatched_sphere.py's scene and checks
  1. the picture against the baseline TestHatchingPython.png (vtkImageDifference, the
     thresholded error of VTK 9.1's regression test, threshold 0.15),
  2. the ink share of each half: hatching, not flat shading (measured on the pixels),
  3. the same scene with stock vtkPolyDataMapper FAILS against the baseline, so the
     comparison can fail.

    python3 TestHatchingPython.py <example dir> <baseline png> <output dir>
"""
import os
import sys

sys.path.insert(0, sys.argv[1])
from hatched_sphere import capture, make_scene  # noqa: E402

from vtkmodules.vtkImagingCore import vtkImageExtractComponents  # noqa: E402
from vtkmodules.vtkImagingCore import vtkImageDifference  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter  # noqa: E402

import vtkhatching  # noqa: E402

baseline_file, out_dir = sys.argv[2], sys.argv[3]
failures = []


def rgb(image):
    """the RGB components of an image or of an algorithm's output"""
    extract = vtkImageExtractComponents()
    if hasattr(image, "GetOutputPort"):
        extract.SetInputConnection(image.GetOutputPort())
    else:
        extract.SetInputData(image)
    extract.SetComponents(0, 1, 2)
    extract.Update()
    return extract


def difference(image, baseline):
    diff = vtkImageDifference()
    diff.SetInputConnection(image.GetOutputPort())
    diff.SetImageConnection(baseline.GetOutputPort())
    diff.Update()
    return diff.GetThresholdedError()


def dark_shares(image):
    """share of pixels with luminance below 1/2 in the left and the right half"""
    data = image.GetOutput()
    w, h, _ = data.GetDimensions()
    scalars = data.GetPointData().GetScalars()
    shares = []
    for x0 in (0, w // 2):
        dark = 0
        for y in range(h):
            for x in range(x0, x0 + w // 2):
                r, g, b = scalars.GetTuple3(y * w + x)
                dark += (0.2126 * r + 0.7152 * g + 0.0722 * b) < 127.5
        shares.append(dark / (h * (w // 2)))
    return shares


def write(image, name):
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(out_dir, name))
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()


window = make_scene(size=150, hatched=True)
hatched = rgb(capture(window))
write(hatched, "TestHatchingPython.png")
if not os.path.exists(baseline_file):
    print("no baseline %s; the picture is in %s" % (baseline_file, out_dir))
    sys.exit(1)
reader = vtkPNGReader()
reader.SetFileName(baseline_file)
baseline = rgb(reader)

error = difference(hatched, baseline)
print("vtkhatching %s: error against the baseline %.3f (threshold 0.15)"
      % (vtkhatching.__version__, error))
if error > 0.15:
    failures.append("the picture differs from the baseline (error %.3f)" % error)

shares = dark_shares(hatched)
print("dark share: halftone %.3f, stroke map %.3f" % tuple(shares))
# a hatched sphere of this size: 10-35% of each half is ink
for name, share in zip(("halftone", "stroke map"), shares):
    if not 0.10 <= share <= 0.35:
        failures.append("%s half: dark share %.3f outside [0.10, 0.35]" % (name, share))

stock_window = make_scene(size=150, hatched=False)
stock = rgb(capture(stock_window))
write(stock, "TestHatchingPython-stock.png")
stock_error = difference(stock, baseline)
print("stock mapper against the baseline: error %.3f (must exceed 0.15)" % stock_error)
if stock_error <= 0.15:
    failures.append("stock shading passes the comparison: it cannot fail")

for f in failures:
    print("FAILED: " + f)
sys.exit(1 if failures else 0)
