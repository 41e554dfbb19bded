"""Cloud Volume's interactive LOD: with the view's LOD threshold at 0 every
interactive render uses LOD; the cloud is then drawn at half resolution
(Interactive Cloud Resolution) instead of ParaView's outline, close to the
still render, and every still render is full resolution again."""
import numpy as np
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

import minibay_pvtesting as T

args = T.parse_args()
T.load_plugin(args, globals())

cloud = MiniBayCloud(Radius=400.0, VoxelSize=20.0)
view = CreateRenderView()
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.35, 0.5, 0.75]
view.LODThreshold = 0.0
d = Show(cloud, view)
d.SetRepresentationType("Cloud Volume")
ColorBy(d, ("POINTS", "density"))
d.SetScalarBarVisibility(view, False)
d.CloudDithering = 0
T.check(d.CloudInteractiveReduction in (2, "Half"), "default Interactive Cloud Resolution %s" % d.CloudInteractiveReduction)
view.ResetCamera()
Render(view)


def grab():
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(view.GetRenderWindow())
    w2i.ShouldRerenderOff()
    w2i.ReadFrontBufferOff()
    w2i.Update()
    img = w2i.GetOutput()
    dims = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(dims[1], dims[0], -1)[:, :, :3]
    return a.astype(float)


def mapper():
    """The view's cloud mapper (the representation itself is not wrapped for Python)."""
    import minibay.MiniBayRendering  # noqa: F401  (wraps vtkMiniBayCloudMapper)
    volumes = view.GetRenderer().GetVolumes()
    for i in range(volumes.GetNumberOfItems()):
        m = volumes.GetItemAsObject(i).GetMapper()
        if m is not None and m.IsA("vtkMiniBayCloudMapper"):
            return m
    return None


view.StillRender()
still = grab()
m = mapper()
T.check(m is not None, "no cloud mapper in the view")
if m is not None:
    T.check(m.GetReductionFactor() == 1, "still render at 1/%d" % m.GetReductionFactor())
view.InteractiveRender()
moving = grab()
if m is not None:
    T.check(m.GetReductionFactor() == 2, "interactive render at 1/%d" % m.GetReductionFactor())
background = np.array([0.35, 0.5, 0.75]) * 255
cloudy_still = (np.abs(still - background).sum(axis=2) > 20).mean()
cloudy_moving = (np.abs(moving - background).sum(axis=2) > 20).mean()
rmse = np.sqrt(((moving - still) ** 2).mean())
print("cloud pixels still %.3f, interactive %.3f; RMSE %.2f" % (cloudy_still, cloudy_moving, rmse))
T.check(cloudy_still > 0.05, "no cloud in the still render")
# An outline would cover almost nothing; the half-resolution cloud covers the same pixels.
T.check(abs(cloudy_moving - cloudy_still) < 0.1 * cloudy_still, "the interactive render is not the cloud")
T.check(rmse < 3.0, "the interactive render differs from the still one by RMSE %.2f" % rmse)

d.CloudInteractiveReduction = "Full"
view.InteractiveRender()
if m is not None:
    T.check(m.GetReductionFactor() == 1, "Full: interactive render at 1/%d" % m.GetReductionFactor())
view.StillRender()
print("TestPluginCloudsInteractive passed")
