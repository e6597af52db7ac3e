"""The scene of the ParaView GUI test (paraview --script): a sphere coloured by an array
(Elevation, ParaView's default colormap), white background, a fixed camera, shown as a
Surface. The test script (HatchedSurfaceGUI.xml) then switches it to Hatched Surface
through the representation menu."""
from paraview import simple

sphere = simple.Sphere(ThetaResolution=96, PhiResolution=48, Radius=1.0)
elevation = simple.Elevation(Input=sphere, LowPoint=[0.0, -1.0, 0.0], HighPoint=[0.0, 1.0, 0.0])
view = simple.GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
if "UseColorPaletteForBackground" in view.ListProperties():
    view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
rep = simple.Show(elevation, view)
rep.SetRepresentationType("Surface")
simple.ColorBy(rep, ("POINTS", "Elevation"))
rep.SetScalarBarVisibility(view, False)
view.CameraPosition = [2.0, 1.5, 5.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 30.0
simple.Render(view)
print("gui_scene: representations %s" % ", ".join(rep.Representation.Available))
