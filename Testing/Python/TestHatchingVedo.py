"""vedo (a VTK front end) hatched through the object factory, as a new user would.

vtkHatchingObjectFactory.Install() before vedo builds its scene; vedo then loads the
Stanford bunny and shows it with its own defaults: vedo colours the OBJ by its cell
scalars, which its lookup table draws bright red (ambient 0, diffuse 1, one headlight).
Checks:
  1. the mesh's mapper is a vtkHatchingPolyDataMapper;
  2. by default (the style's automatic light tone: the bunny is coloured by scalars) the
     screenshot is a drawing in strokes, checked by vtkhatchInk: dark share (pixels
     darker than half way from ink to paper) between 0.03 and 0.15 of the picture (the
     bunny covers about a quarter of it), the ink spanning at least 0.4 of its width and
     height, little flat grey, ink/paper edges every few pixels;
  3. the negative control: the same scene with the tone from the lit colour (the tone
     before the light-only tone existed) is an almost solid blot: its dark share is
     above 0.15 and at least twice the default's, which vtkhatchInk refuses.

    python3 TestHatchingVedo.py <bunny.obj> <vtkhatchInk> <output dir>
Exit 0 when every check passes, 1 when one fails, 125 (skipped) without vedo, the
bunny or vtkhatchInk.
"""
import os
import re
import subprocess
import sys

bunny, ink_checker, out_dir = sys.argv[1], sys.argv[2], sys.argv[3]
if not os.path.exists(bunny):
    print("skipped: no %s (Debian package glmark2-data)" % bunny)
    sys.exit(125)
if not ink_checker:
    print("skipped: vtkhatchInk is not built (VTKHATCHING_BUILD_VTKHATCH=OFF)")
    sys.exit(125)

import vtkhatching  # noqa: E402

# before vedo creates a mapper
vtkhatching.vtkHatchingObjectFactory.Install()

try:
    import vedo  # noqa: E402
except ImportError:
    print("skipped: vedo is not installed (Debian package python3-vedo)")
    sys.exit(125)

SIZE = 400
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def ink_check(png, low, high):
    """vtkhatchInk's verdict (exit code) and the dark share it measured."""
    run = subprocess.run(
        [ink_checker, png, str(SIZE), str(SIZE), str(low), str(high), "--min-extent", "0.4"],
        capture_output=True, text=True)
    print(run.stdout.strip())
    print(run.stderr.strip())
    found = re.search(r"dark share ([0-9.e-]+)", run.stdout)
    return run.returncode, float(found.group(1)) if found else -1.0


os.makedirs(out_dir, exist_ok=True)
mesh = vedo.load(bunny)
mapper = mesh.GetMapper()
check(mapper.IsA("vtkHatchingPolyDataMapper"),
      "vedo's mesh is drawn by %s (expected vtkHatchingPolyDataMapper)" % mapper.GetClassName())
check(mapper.GetScalarVisibility() == 1, "vedo colours the bunny by its scalars")
plotter = vedo.Plotter(offscreen=True, size=(SIZE, SIZE), bg="white")
plotter.show(mesh)

default_png = os.path.join(out_dir, "TestHatchingVedo.png")
plotter.screenshot(default_png)
code, dark = ink_check(default_png, 0.03, 0.15)
check(code == 0, "default: the bunny is a drawing in strokes, dark share %.3f in [0.03, 0.15]"
      % dark)

if mapper.IsA("vtkHatchingPolyDataMapper"):
    mapper.GetStyle().SetLightToneToLitColor()
    plotter.render()
    lit_png = os.path.join(out_dir, "TestHatchingVedo-litcolor.png")
    plotter.screenshot(lit_png)
    lit_code, lit_dark = ink_check(lit_png, 0.03, 0.15)
    check(lit_dark > 0.15 and lit_dark > 2.0 * dark,
          "negative control, tone from the lit colour: dark share %.3f above 0.15 and twice "
          "the default's %.3f" % (lit_dark, dark))
    check(lit_code != 0, "negative control: vtkhatchInk refuses the lit colour's picture")
plotter.close()

if failures:
    print("TestHatchingVedo: %d check(s) failed" % len(failures))
    sys.exit(1)
print("TestHatchingVedo: passed")
