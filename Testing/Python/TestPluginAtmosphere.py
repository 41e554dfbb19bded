"""Cloud shadows and haze through the plugin: a Cloud Volume with Cast
Shadows darkens the Stylized Surface under it (and nothing else); turning
Cast Shadows off, or the volume's removal, gives the unshadowed image back
exactly; Haze on a Stylized Surface moves the ground toward the haze color
and off restores it; a second surface with Haze off does not turn the
view's haze off."""
import os

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import minibay_pvtesting as T

args = T.parse_args()
T.load_plugin(args, globals())

view = T.plain_view((300, 300), background=(0.2, 0.3, 0.5))
T.add_sun(view, [-1.0, -0.5, 0.8], 1.0)
ground = Plane(Origin=[-4000, -4000, 0], Point1=[4000, -4000, 0], Point2=[-4000, 4000, 0])
g = Show(ground, view)
g.SetRepresentationType("Stylized Surface")
g.SurfaceStyle = "Blinn-Phong"
g.DiffuseColor = [0.8, 0.8, 0.8]
g.AmbientColor = [0.8, 0.8, 0.8]
g.Ambient = 0.2
g.Specular = 0.0
cloud = MiniBayCloud(**T.CLOUD_OVER_SF)
c = T.show_cloud_volume(cloud, view)
c.Opacity = 1.0
view.CameraParallelProjection = 1
Render(view)
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [0.0, 0.0, 20000.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelScale = 4000.0


def grab(name):
    Render(view)
    png = os.path.join(args.temp, name + ".png")
    SaveScreenshot(png, view, ImageResolution=[300, 300])
    return T.png_stats(png)[2].astype(int)


shadowed = grab("TestPluginAtmosphere_shadows")
c.CloudCastShadows = 0
clear = grab("TestPluginAtmosphere_clear")
darker = (clear.sum(axis=2) - shadowed.sum(axis=2) > 30)
brighter = (shadowed.sum(axis=2) - clear.sum(axis=2) > 3)
print("shadowed pixels %.3f, brighter %d" % (darker.mean(), brighter.sum()))
T.check(darker.mean() > 0.03, "Cast Shadows darkens %.3f of the view" % darker.mean())
T.check(brighter.sum() == 0, "shadows brightened %d pixels" % brighter.sum())
# The shadow lies down-sun of the cloud (+x, +y: right and up; VTK image rows start at the bottom).
ys, xs = np.nonzero(darker)
T.check(xs.mean() > 150 and ys.mean() > 150, "the shadow is not down-sun of the cloud "
        "(mean pixel %.0f, %.0f)" % (xs.mean(), ys.mean()))
c.CloudCastShadows = 1
T.check(np.array_equal(grab("TestPluginAtmosphere_again"), shadowed), "shadows on again differ")
Hide(cloud, view)
c.CloudCastShadows = 0
Show(cloud, view)
T.check(np.array_equal(grab("TestPluginAtmosphere_off"), clear), "shadows off again differ")

# Haze: a pale haze, dense enough to be seen from 20 km.
g.StyleHazeColor = [0.9, 0.9, 0.95]
g.StyleHazeDensity = 4e-5
g.StyleHazeHeightFalloff = 0.0
g.StyleHaze = 1
hazed = grab("TestPluginAtmosphere_haze")
corner = (slice(5, 40), slice(5, 40))  # open ground, no cloud
before = np.abs(clear[corner] - np.array([0.9, 0.9, 0.95]) * 255).mean()
after = np.abs(hazed[corner] - np.array([0.9, 0.9, 0.95]) * 255).mean()
print("distance to the haze color: %.1f without, %.1f with haze" % (before, after))
f = 1 - np.exp(-4e-5 * 20000.0)
T.check(after < before * (1 - f) + 3, "haze does not move the ground toward its color")
other = Show(Plane(Origin=[5000, 5000, 0], Point1=[5100, 5000, 0], Point2=[5000, 5100, 0]), view)
other.SetRepresentationType("Stylized Surface")
T.check(np.array_equal(grab("TestPluginAtmosphere_haze2"), hazed),
        "a second surface without haze changed the view's haze")
g.StyleHaze = 0
T.check(np.array_equal(grab("TestPluginAtmosphere_nohaze"), clear), "haze off differs")
print("TestPluginAtmosphere passed")
