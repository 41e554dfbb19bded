# SPDX-License-Identifier: BSD-3-Clause
"""vtkMiniBayFlightStyle from pvpython (minibay.MiniBayInteraction): the
parameters clamp as documented, a flight key moves the camera by the step its
height gives, the eye stays above the ground, R returns home and every other
key is handed to the application through KeyEvent."""
import sys

from paraview import vtk  # noqa: F401  (loads ParaView's VTK)
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkCamera, vtkRenderer, vtkRenderWindow, vtkRenderWindowInteractor
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factory)

from minibay.MiniBayInteraction import vtkMiniBayFlightStyle


def fail(msg):
    print("TestFlightStylePython: " + msg, file=sys.stderr)
    sys.exit(1)


def close(a, b):
    return all(abs(x - y) < 1e-6 for x, y in zip(a, b))


style = vtkMiniBayFlightStyle()
if not style.IsA("vtkInteractorStyle"):
    fail("the style should be a vtkInteractorStyle")
if vtkMiniBayFlightStyle.KeyEvent != vtkCommand.UserEvent + 1401:
    fail("KeyEvent should be vtkCommand.UserEvent + 1401")
if vtkMiniBayFlightStyle.HoverEvent != vtkCommand.UserEvent + 1402:
    fail("HoverEvent should be vtkCommand.UserEvent + 1402")

# Clamps.
for setter, value, expected in (("FlightSpeed", 0.0, 1e-4), ("MinimumStep", 0.0, 0.01),
                                ("Clearance", -5.0, 0.0), ("MinimumElevation", 120.0, 89.0),
                                ("OrbitRate", 50.0, 10.0), ("ClickTolerance", 1000, 100)):
    getattr(style, "Set" + setter)(value)
    got = getattr(style, "Get" + setter)()
    if abs(got - expected) > 1e-12:
        fail("Set%s(%s) should clamp to %s, got %s" % (setter, value, expected, got))
style.SetFlightSpeed(0.1)
style.SetMinimumStep(5.0)
style.SetClearance(10.0)

# A window and an interactor that is never started (nothing is rendered).
renderer = vtkRenderer()
window = vtkRenderWindow()
window.SetSize(200, 200)
window.AddRenderer(renderer)
interactor = vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.SetInteractorStyle(style)
style.SetCurrentRenderer(renderer)
camera = renderer.GetActiveCamera()
camera.SetPosition(0, -1000, 500)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 0, 1)
home = vtkCamera()
home.DeepCopy(camera)
style.SetHomeCamera(home)

# No terrain: sea level. The step is a tenth of the height (500 m).
if abs(style.GroundHeight(12.0, 34.0)) > 0:
    fail("GroundHeight without a terrain should be 0")
if abs(style.FlightStep() - 50.0) > 1e-9:
    fail("FlightStep at 500 m should be 50, got %s" % style.FlightStep())


def key(code):
    interactor.SetEventInformation(100, 100, 0, 0, code, 0, code)
    interactor.InvokeEvent(vtkCommand.CharEvent)


key("w")  # forward: the view direction on the ground, +Y
if not close(camera.GetPosition(), (0, -950, 500)) or not close(camera.GetFocalPoint(), (0, 50, 0)):
    fail("W should fly 50 m along +Y, got %s" % (camera.GetPosition(),))
key("d")  # right: +X
if not close(camera.GetPosition(), (50, -950, 500)):
    fail("D should fly 50 m along +X, got %s" % (camera.GetPosition(),))

# Never below the ground plus the clearance.
camera.SetPosition(50, -950, -30)
style.ClampToTerrain()
if abs(camera.GetPosition()[2] - 10.0) > 1e-9:
    fail("ClampToTerrain should lift the eye to 10 m, got %s" % (camera.GetPosition(),))

key("r")
if not close(camera.GetPosition(), (0, -1000, 500)):
    fail("R should return to the home view, got %s" % (camera.GetPosition(),))

# Keys the style does not use go to the application.
seen = []
style.AddObserver(vtkMiniBayFlightStyle.KeyEvent, lambda obj, event: seen.append(interactor.GetKeyCode()))
key("x")
key("w")
if seen != ["x"]:
    fail("KeyEvent should be invoked for X only, got %s" % seen)
print("TestFlightStylePython: ok")
