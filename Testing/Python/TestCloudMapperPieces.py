"""vtkMiniBayCloudMapper drawing pieces of one grid, as the ranks of a parallel
render do: a cloud is baked in 2 pieces with ghost layers, each piece is
drawn alone (WholeExtent, PieceExtent, ClampColorToOpacity) on a transparent
background, and the RGBA images are blended front to back, as IceT's ordered
compositing does. The blend must equal the whole grid drawn at once, for both
lighting modes; without ghost layers the shadows break at the pieces' shared
face (the check fails). A PieceExtent outside the input is an error."""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonExecutionModel import vtkExtentTranslator
from vtkmodules.vtkRenderingCore import (vtkLight, vtkRenderWindow, vtkRenderer, vtkVolume,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from minibay.MiniBayClouds import vtkMiniBayCloudSource
from minibay.MiniBayRendering import vtkMiniBayCloudMapper

W, H = 240, 180


def source():
    s = vtkMiniBayCloudSource()
    s.SetCenter(-122.44, 37.765, 1200.0)
    s.SetRadius(500.0)
    s.SetVoxelSize(25.0)
    s.SetSeed(5)
    return s


whole_src = source()
whole_src.Update()
whole = whole_src.GetOutput()
wext = list(whole.GetExtent())

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetAlphaBitPlanes(1)
window.SetSize(W, H)
renderer = vtkRenderer()
renderer.SetBackground(0.0, 0.0, 0.0)
renderer.SetBackgroundAlpha(0.0)
renderer.AutomaticLightCreationOff()
sun = vtkLight()
sun.SetLightTypeToSceneLight()
sun.SetPositional(0)
sun.SetPosition(-1.0, -0.7, 0.6)  # low: shadows cross the pieces' face
sun.SetFocalPoint(0.0, 0.0, 0.0)
sun.SetIntensity(1.2)  # bright: over-bright samples are clipped to white
renderer.AddLight(sun)
window.AddRenderer(renderer)
b = whole.GetBounds()
c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(c)
camera.SetPosition(c[0] + 1100.0, c[1] - 1500.0, c[2] + 500.0)
camera.SetViewUp(0, 0, 1)
camera.SetViewAngle(35)


def draw(image, mode, piece=None):
    """Premultiplied RGBA in [0, 1] of image drawn alone."""
    mapper = vtkMiniBayCloudMapper()
    mapper.SetInputData(image)
    mapper.DitheringOff()
    mapper.SetLightingMode(mode)
    mapper.ClampColorToOpacityOn()
    if piece is not None:
        mapper.SetWholeExtent(wext)
        mapper.SetPieceExtent(piece)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    renderer.RemoveAllViewProps()
    renderer.AddVolume(volume)
    renderer.ResetCameraClippingRange(whole.GetBounds())  # the same on every "rank"
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGBA()
    grab.ReadFrontBufferOff()
    grab.Update()
    rgba = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(H, W, 4)
    return rgba.astype(float) / 255.0, mapper


def blended(mode, ghost):
    """The 2 pieces drawn apart and blended front to back (8-bit, as IceT)."""
    translator = vtkExtentTranslator()
    parts = []
    for p in range(2):
        s = source()
        s.UpdatePiece(p, 2, ghost)
        own = [0] * 6
        translator.PieceToExtentThreadSafe(p, 2, 0, wext, own, vtkExtentTranslator.BLOCK_MODE, 0)
        center = [whole.GetOrigin()[k] + whole.GetSpacing()[k] * (own[2 * k] + own[2 * k + 1]) / 2
                  for k in range(3)]
        distance = np.linalg.norm(np.subtract(center, camera.GetPosition()))
        parts.append((distance, draw(s.GetOutput(), mode, own)[0]))
    parts.sort(key=lambda t: t[0])
    front, back = parts[0][1], parts[1][1]
    return np.clip(front + back * (1.0 - front[..., 3:4]), 0.0, 1.0)


def over_sky(rgba):
    sky = np.array([0.35, 0.5, 0.75])
    return np.round(255.0 * (rgba[..., :3] + (1.0 - rgba[..., 3:4]) * sky))


status = 0
for mode, name in ((vtkMiniBayCloudMapper.DensityDrop, "density drop"),
                   (vtkMiniBayCloudMapper.PhysicallyBased, "physically based")):
    reference = over_sky(draw(whole, mode)[0])
    cloud = (np.abs(reference - over_sky(np.zeros((H, W, 4)))).max(axis=2) > 10).mean()
    # Ghost layers deep enough for the light march (the whole grid here).
    diff = np.abs(over_sky(blended(mode, max(wext[1] - wext[0], wext[5] - wext[4]))) - reference).max(axis=2)
    cut = np.abs(over_sky(blended(mode, 0)) - reference).max(axis=2)
    print("%s: cloud on %.1f%% of the pixels; 2 pieces vs whole: max %d, %.3f%% > 2; "
          "without ghost layers: max %d, %.3f%% > 2"
          % (name, 100 * cloud, diff.max(), 100 * (diff > 2).mean(), cut.max(), 100 * (cut > 2).mean()))
    if cloud < 0.05:
        print("FAILED: %s: no cloud drawn" % name)
        status = 1
    if diff.max() > 8 or (diff > 2).mean() > 0.005:
        print("FAILED: %s: the blended pieces differ from the whole grid" % name)
        status = 1
    if (cut > 2).mean() < 0.005:
        print("FAILED: %s: shadows do not cross the pieces' face (the check could not fail)" % name)
        status = 1

# A piece outside the input is an error, and nothing is drawn.
errors = []
image, mapper = draw(whole, 0)
mapper.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
mapper.SetPieceExtent(wext[0], wext[1] + 5, wext[2], wext[3], wext[4], wext[5])
window.Render()
if not errors:
    print("FAILED: no error for a PieceExtent outside the input")
    status = 1
sys.exit(status)
