"""Hatched Surface in ParaView, headless: load the plugin, show a data set with the
"Hatched Surface" representation, save a screenshot.

    pvbatch hatched_surface.py --plugin <build>/lib/paraview-5.11/plugins/HatchedSurface/HatchedSurface.so \
        --output hatched.png
    mpiexec -n 2 pvbatch hatched_surface.py ...   # the same picture, the data split over 2 ranks
    pvbatch hatched_surface.py ... --export hatched.svg --export hatched.pdf   # and as vectors

The scene is an isosurface of ParaView's Wavelet source (vtkRTAnalyticSource): under
MPI every rank generates and contours its own part of the volume, so each rank
hatches one piece and IceT composites them. Options choose the hatching (see --help).
pvpython works too (one process).
"""
import argparse
import os
import sys

from paraview import servermanager, simple

MODES = {"halftone": "Halftone screen", "strokemap": "Stroke map"}
SCREENS = {"lines": "Lines", "dots": "Dots", "crosshatch": "Cross-hatching"}
COORDINATES = {"texture": "Texture coordinates", "screen": "Screen space", "object": "Object space"}
TONES = {"light": "Light", "data": "Data", "dataandlight": "Data and light"}
LIGHT_TONES = {"automatic": "Automatic", "litcolor": "Lit colour", "lightonly": "Light only"}


def parse(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", required=True, help="HatchedSurface.so")
    parser.add_argument("--output", required=True, help="PNG to write")
    parser.add_argument("--size", type=int, default=300, help="square picture size in pixels")
    parser.add_argument("--mode", choices=MODES, default="strokemap")
    parser.add_argument("--screen", choices=SCREENS, default="crosshatch")
    parser.add_argument("--coordinates", choices=COORDINATES, default="object")
    parser.add_argument("--tone", choices=TONES, default="light")
    parser.add_argument("--light-tone", choices=LIGHT_TONES, default="automatic",
                        help="the light's tone: automatic, the lit colour, or the light only")
    parser.add_argument("--color-by", default="",
                        help="colour the surface by this point array (ParaView's default "
                             "colormap), as ParaView does when a data set has one")
    parser.add_argument("--stroke-scale", type=float, default=1.0)
    parser.add_argument("--angle", type=float, default=0.0)
    parser.add_argument("--sharpness", type=float, default=4.0)
    parser.add_argument("--ink", type=float, nargs=3, default=[0.0, 0.0, 0.0])
    parser.add_argument("--paper", type=float, default=[1.0, 1.0, 1.0], nargs=3)
    parser.add_argument("--per-piece", action="store_true",
                        help="scale strokes and tones by each rank's piece, not the whole data")
    parser.add_argument("--export", action="append", default=[],
                        help="also write the view's strokes as vector paths to this .svg or "
                             ".pdf (the plugin's HatchedVectorExporter); may repeat")
    parser.add_argument("--connect", default="",
                        help="run the pipeline on this server (cs://host:port, a pvserver): "
                             "client-server mode")
    parser.add_argument("--remote-render", action="store_true",
                        help="connected: the view renders on the server (RemoteRenderThreshold 0)")
    parser.add_argument("--output-after", default="",
                        help="a second screenshot after the exports (the view as it was)")
    parser.add_argument("--representation", default="Hatched Surface",
                        help="'Surface' draws the same scene without hatching")
    return parser.parse_args(argv)


def main(argv):
    args = parse(argv)
    if args.connect:
        host, _, port = args.connect.replace("cs://", "").rpartition(":")
        simple.Connect(host, int(port))
    # the client's proxy definitions, and the server's classes when there is a server
    simple.LoadPlugin(args.plugin, remote=False, ns=globals())
    if servermanager.ActiveConnection.IsRemote():
        simple.LoadPlugin(args.plugin, remote=True, ns=globals())

    # the volume is split by extent over the ranks; the isosurface of each piece is
    # computed where the piece lives
    wavelet = simple.Wavelet()
    contour = simple.Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
    contour.ComputeNormals = 1
    elevation = simple.Elevation(Input=contour, LowPoint=[0.0, -10.0, 0.0], HighPoint=[0.0, 10.0, 0.0])
    # which rank each point lives on (the filter's name changed in 5.11)
    process_ids = getattr(simple, "ProcessIds", None) or simple.ProcessIdScalars
    pieces = process_ids(Input=elevation)
    pieces.UpdatePipeline()
    ranks = pieces.PointData["ProcessId"].GetRange()
    print("hatched_surface: ParaView %s, %d points, piece ids %d..%d"
          % (simple.GetParaViewVersion(), pieces.GetDataInformation().GetNumberOfPoints(),
             ranks[0], ranks[1]))

    view = simple.CreateView("RenderView")
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    if "UseColorPaletteForBackground" in view.ListProperties():
        view.UseColorPaletteForBackground = 0
    view.Background = list(args.paper)
    view.CameraPosition = [30.0, 22.0, 48.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    if args.remote_render:
        view.RemoteRenderThreshold = 0.0
        if servermanager.ActiveConnection.IsRemote():
            print("hatched_surface: connected to a server, the view rendering there")

    rep = simple.Show(elevation, view)
    rep.SetRepresentationType(args.representation)
    rep.DiffuseColor = [1.0, 1.0, 1.0]
    if args.color_by:
        simple.ColorBy(rep, ("POINTS", args.color_by))
        rep.SetScalarBarVisibility(view, False)
    else:
        rep.ColorArrayName = ["POINTS", ""]
    rep.HatchingMode = MODES[args.mode]
    rep.HatchingScreen = SCREENS[args.screen]
    rep.HatchingCoordinateMode = COORDINATES[args.coordinates]
    rep.HatchingToneSource = TONES[args.tone]
    rep.HatchingLightTone = LIGHT_TONES[args.light_tone]
    rep.HatchingToneArray = ["POINTS", "Elevation"]
    rep.HatchingStrokeScale = args.stroke_scale
    rep.HatchingAngle = args.angle
    rep.HatchingSharpness = args.sharpness
    rep.HatchingInkColor = list(args.ink)
    rep.HatchingPaperColor = list(args.paper)
    rep.HatchingReduceOverRanks = 0 if args.per_piece else 1

    simple.Render(view)
    simple.SaveScreenshot(args.output, view, ImageResolution=[args.size, args.size])
    print("hatched_surface: wrote %s" % args.output)
    for path in args.export:
        export_vectors(view, path)
    if args.output_after:
        simple.Render(view)
        simple.SaveScreenshot(args.output_after, view, ImageResolution=[args.size, args.size])
        print("hatched_surface: wrote %s" % args.output_after)


def export_vectors(view, path):
    """Write the view's hatched strokes as SVG or PDF paths (by the name's extension)."""
    proxy = servermanager.ProxyManager().NewProxy("exporters", "HatchedVectorExporter")
    if proxy is None:
        raise RuntimeError("the plugin has no HatchedVectorExporter (an older build?)")
    exporter = servermanager._getPyProxy(proxy)
    exporter.FileName = path
    exporter.SMProxy.SetView(view.SMProxy)
    if os.path.exists(path):
        os.remove(path)
    # the exporter reads this process's window: connected to a server, the view must
    # render here (the exporter proxy's own switch to local rendering does not reach
    # the view in ParaView 5.11)
    threshold = view.RemoteRenderThreshold
    view.RemoteRenderThreshold = 1.0e9
    simple.Render(view)
    exporter.Write()
    view.RemoteRenderThreshold = threshold
    # an error writes nothing (and says why above)
    if not os.path.exists(path):
        raise RuntimeError("%s was not written (see the message above)" % path)
    print("hatched_surface: wrote %s" % path)


if __name__ == "__main__":
    main(sys.argv[1:])
