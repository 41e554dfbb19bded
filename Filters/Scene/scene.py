"""minibay.scene: open a MiniBay scene file in pvpython or ParaView.

    from paraview.simple import *
    LoadPlugin("/path/to/MiniBay.so", remote=False, ns=globals())
    from minibay.scene import OpenScene
    scene = OpenScene("Data/scenes/sf.json")
    SaveScreenshot("sf.png", scene.View, ImageResolution=[1280, 720])

OpenScene builds the pipeline `minibay render` draws, from the scene's own
description (vtkMiniBaySceneReader.GetSceneDescription): one MiniBay Scene
source per object (named by its catalog id), shown as Stylized Surface with
the object's style and material, or as Cloud Volume with the cloud mapper's
settings, or as MiniBay Labels (station names, map labels: the class the
command line draws them with); the sun as the view's one light; the camera,
the gradient background and the haze, without antialiasing (FXAA off, as
the command line draws); the text decorations (the map's attribution) as
the command line's own text actor, box behind the text included, in the
view's renderer (SceneObjects.Decorations); and the animation's time range
from the file's "time". Only the mapping onto ParaView's proxies lives here: what each value
means is decided by the reader and the representations, and every value comes
from the description (no defaults of this module's own: a value the
description lacks is an error, not a guess).
"""

import json
import os

__all__ = ["OpenScene", "SceneObjects"]

# Stylized Surface's style entries, by the scene file's style names.
_STYLES = {
    "blinn-phong": "Blinn-Phong",
    "cel": "Cel",
    "edge": "Edge",
    "outline": "Outline",
    "pixel": "Pixel",
    "stock": "Stock",
}


class SceneObjects(object):
    """What OpenScene made: the view, the scene source and one source and representation per object."""

    def __init__(self, view, scene, description):
        self.View = view
        self.Scene = scene
        self.Description = description
        self.Sources = {}
        self.Representations = {}
        self.Light = None
        self.Decorations = []


def _description(source):
    source.UpdatePipelineInformation()
    prop = source.GetProperty("SceneDescription")
    source.SMProxy.UpdatePropertyInformation(prop.SMProperty)
    text = prop.GetData()
    if isinstance(text, (list, tuple)):
        text = text[0] if text else ""
    if not text:
        raise RuntimeError("%s: the scene could not be read (see the error above)"
                           % source.FileName)
    return json.loads(text)


def _surface(simple, rep, obj, haze):
    style = obj["style"]
    prop = obj["property"]
    kind = prop["representation"]
    if kind == "surface":
        rep.SetRepresentationType("Stylized Surface")
        rep.SurfaceStyle = _STYLES[style["name"]]
        if "celThresholds" in style:
            rep.CelThresholds = style["celThresholds"]
            rep.CelFactors = style["celFactors"]
            rep.StyleEdgeThreshold = style["edgeThreshold"]
            rep.StyleEdgeWidth = style["edgeWidth"]
            rep.StyleEdgeColor = style["edgeColor"]
            rep.OutlineRange = style["outlineRange"]
            rep.StyleOutlineColor = style["outlineColor"]
            rep.PixelSize = style["pixelSize"]
        rep.StyleHaze = 1 if haze["enabled"] else 0
        rep.StyleHazeDensity = haze["density"]
        rep.StyleHazeColor = haze["color"]
        rep.StyleHazeHeightFalloff = haze["heightFalloff"]
    else:
        rep.SetRepresentationType("Wireframe" if kind == "wireframe" else "Points")
    rep.DiffuseColor = prop["color"]
    rep.AmbientColor = prop["ambientColor"]
    rep.SpecularColor = prop["specularColor"]
    rep.Ambient = prop["ambient"]
    rep.Diffuse = prop["diffuse"]
    rep.Specular = prop["specular"]
    rep.SpecularPower = prop["specularPower"]
    rep.Opacity = prop["opacity"]
    rep.LineWidth = prop["lineWidth"]
    rep.PointSize = prop["pointSize"]
    rep.RenderLinesAsTubes = 1 if prop["renderLinesAsTubes"] else 0
    rep.Interpolation = "Flat" if prop["interpolation"] == "flat" else "Gouraud"
    offset = prop["coincidentOffset"]
    if kind == "surface" and (offset[0] or offset[1]):
        rep.StyleCoincidentOffset = offset
    if prop["backfaceCulling"]:
        rep.BackfaceRepresentation = "Cull Backface"
    coloring = obj["coloring"]
    if coloring:
        assoc = "CELLS" if coloring["association"] == "cells" else "POINTS"
        simple.ColorBy(rep, (assoc, coloring["array"]))
        rep.MapScalars = 1 if coloring["mapScalars"] else 0
    else:
        rep.ColorArrayName = ["POINTS", ""]


def _cloud(simple, rep, obj):
    c = obj["cloud"]
    rep.SetRepresentationType("Cloud Volume")
    if c["densityArray"]:
        simple.ColorBy(rep, ("POINTS", c["densityArray"]))
    rep.CloudSteps = c["steps"]
    rep.CloudMaximumNumberOfSteps = c["maximumNumberOfSteps"]
    rep.CloudOpacityThreshold = c["opacityThreshold"]
    rep.CloudBoundsShape = "Box" if c["boundsShape"] == "box" else "Sphere"
    rep.CloudExtinction = c["extinction"]
    rep.CloudUseOpacityPerVoxel = 1 if c["useOpacityPerVoxel"] else 0
    rep.CloudOpacityPerVoxel = c["opacityPerVoxel"]
    rep.CloudReferenceLength = c["referenceLength"]
    rep.CloudColor = c["color"]
    rep.CloudSkyColor = c["skyColor"]
    rep.CloudAmbient = c["ambient"]
    rep.CloudLightingMode = (
        "Physically Based" if c["lightingMode"] == "physically-based" else "Density Drop")
    rep.CloudLightSteps = c["lightSteps"]
    rep.CloudDithering = 1 if c["dithering"] else 0
    rep.CloudCastShadows = 1 if c["castShadows"] else 0
    rep.CloudShadowStrength = c["shadowStrength"]
    if c["shadowResolution"]:
        rep.CloudShadowResolution = c["shadowResolution"]


_JUSTIFICATION = {"left": "Left", "center": "Center", "right": "Right"}
_VERTICAL = {"bottom": "Bottom", "center": "Center", "top": "Top"}


def _labels(rep, obj):
    lab = obj["labels"]
    rep.LabelMode = "Placed" if lab["mode"] == "placed" else "Billboard"
    rep.LabelArray = lab["labelArray"]
    rep.PriorityArray = lab["priorityArray"]
    rep.DeclutterDistance = lab["declutterDistance"]
    rep.ScreenDeclutter = 1 if lab["screenDeclutter"] else 0
    rep.FontSize = lab["fontSize"]
    rep.Color = lab["color"]
    rep.Opacity = lab["opacity"]
    rep.Bold = 1 if lab["bold"] else 0
    rep.Italic = 1 if lab["italic"] else 0
    rep.Shadow = 1 if lab["shadow"] else 0
    rep.BackgroundColor = lab["backgroundColor"]
    rep.BackgroundOpacity = lab["backgroundOpacity"]
    rep.Justification = _JUSTIFICATION[lab["justification"]]
    rep.VerticalJustification = _VERTICAL[lab["verticalJustification"]]


def _view(simple, view, desc, result):
    view.OrientationAxesVisibility = 0
    # The command line draws without antialiasing (no FXAA, no multisamples):
    # ParaView's FXAA, on by default, blurs coasts and drops sub-pixel roads.
    view.UseFXAA = 0
    # The command line blends translucent geometry (the labels' text) in draw
    # order, without depth peeling: so does the view.
    view.DepthPeeling = 0
    bg = desc["background"]
    view.UseColorPaletteForBackground = 0
    view.BackgroundColorMode = "Gradient"
    view.Background = bg["bottom"]
    view.Background2 = bg["top"]
    # The sun is the view's only light (the light kit and headlight off).
    view.UseLight = 0
    view.KeyLightIntensity = 0.0
    sun = desc["sun"]
    light = simple.AddLight(view=view)
    light.Coords = "Scene"
    light.Type = "Directional"
    light.Position = sun["direction"]
    light.FocalPoint = [0.0, 0.0, 0.0]
    light.DiffuseColor = sun["color"]
    light.Intensity = sun["intensity"]
    result.Light = light
    # paraview.simple resets the camera at a view's first render: render once
    # before placing it.
    simple.Render(view)
    cam = desc["camera"]
    view.CameraPosition = cam["position"]
    view.CameraFocalPoint = cam["focalPoint"]
    view.CameraViewUp = cam["viewUp"]
    view.CameraViewAngle = cam["viewAngle"]
    view.CameraParallelProjection = 1 if cam["parallel"] else 0
    view.CameraParallelScale = cam["parallelScale"]


def _text_actor(deco):
    """The command line's text actor (vtkTextActor) from a text decoration."""
    from vtkmodules.vtkRenderingCore import vtkTextActor
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (the text renderer)
    actor = vtkTextActor()
    actor.SetInput(deco["text"])
    p = actor.GetTextProperty()
    p.SetFontFamilyAsString(deco["fontFamily"])
    p.SetFontSize(deco["fontSize"])
    p.SetBold(1 if deco["bold"] else 0)
    p.SetItalic(1 if deco["italic"] else 0)
    p.SetShadow(1 if deco["shadow"] else 0)
    p.SetColor(deco["color"])
    p.SetOpacity(deco["opacity"])
    p.SetBackgroundColor(deco["backgroundColor"])
    p.SetBackgroundOpacity(deco["backgroundOpacity"])
    p.SetJustification({"left": 0, "center": 1, "right": 2}[deco["justification"]])
    p.SetVerticalJustification({"bottom": 0, "center": 1, "top": 2}[deco["verticalJustification"]])
    actor.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    actor.GetPositionCoordinate().SetValue(deco["position"][0], deco["position"][1])
    return actor


def _decorations(simple, view, desc, result):
    from paraview import servermanager
    remote = servermanager.ActiveConnection is not None and servermanager.ActiveConnection.IsRemote()
    for deco in desc["decorations"]:
        if deco["type"] != "text" or not deco["text"]:
            continue
        if not remote:
            # The command line's own text actor in the view's renderer (the
            # one the view renders and saves): the same font, size, place and
            # box behind the text, pixel for pixel. A Text source cannot draw
            # it so (its border widget pads and places the text itself).
            actor = _text_actor(deco)
            view.GetRenderer().AddActor2D(actor)
            result.Decorations.append(actor)
            continue
        # Connected to a server, the client's renderer is not the one that
        # draws: a Text source, without the box and a few pixels off the corner.
        text = simple.Text(registrationName=deco["id"], Text=deco["text"])
        rep = simple.Show(text, view)
        rep.WindowLocation = (
            "Lower Right Corner" if deco["justification"] == "right" else "Lower Left Corner")
        rep.FontSize = deco["fontSize"]
        rep.Color = deco["color"]
        rep.Opacity = deco["opacity"]
        result.Decorations.append(text)


def OpenScene(fileName, view=None, demDirectory=None, size=None):
    """Open a MiniBay scene file as `minibay render` draws it; returns a SceneObjects.

    fileName: the scene (.json). view: the render view (default: the active
    one, created if needed). demDirectory: where DEM names resolve (default
    $MINIBAY_DEM_DIR, else the build's folder). size: the picture's size in
    pixels, as minibay render --size (default the view's size): text sizes
    and the buildings' screen-size cull follow it. Errors in the file raise
    RuntimeError after the reader's one-line message.
    """
    from paraview import simple, servermanager
    if not hasattr(simple, "MiniBayScene"):
        # LoadPlugin(..., ns=globals()) puts the constructors in the caller's
        # namespace only: add them to paraview.simple as LoadPlugin(ns=None) does.
        if not hasattr(servermanager.sources, "MiniBayScene"):
            raise RuntimeError("OpenScene: load the MiniBay plugin first (LoadPlugin)")
        simple._add_functions(vars(simple))
    fileName = os.path.abspath(fileName)
    name = os.path.basename(fileName)
    dem = demDirectory or ""
    if view is None:
        view = simple.GetActiveViewOrCreate("RenderView")
    size = list(size) if size else [int(v) for v in view.ViewSize]
    if size[0] < 16 or size[1] < 16:
        size = [1280, 720]
    scene = simple.MiniBayScene(registrationName=name, FileName=fileName,
                                DEMDirectory=dem, ObjectName="", ViewSize=size)
    try:
        desc = _description(scene)
    except Exception:
        simple.Delete(scene)
        raise
    result = SceneObjects(view, scene, desc)
    haze = desc["haze"]
    for obj in desc["objects"]:
        src = simple.MiniBayScene(registrationName=obj["id"], FileName=fileName,
                                  DEMDirectory=dem, ObjectName=obj["id"], ViewSize=size)
        if obj["kind"] == "cloud":
            rep = simple.Show(src, view, "UniformGridRepresentation")
            _cloud(simple, rep, obj)
        elif obj["kind"] == "labels":
            rep = simple.Show(src, view, "MiniBayLabelsRepresentation")
            _labels(rep, obj)
        else:
            rep = simple.Show(src, view, "GeometryRepresentation")
            _surface(simple, rep, obj, haze)
        rep.Visibility = 1 if obj["visible"] else 0
        result.Sources[obj["id"]] = src
        result.Representations[obj["id"]] = rep
    _view(simple, view, desc, result)
    _decorations(simple, view, desc, result)
    t = desc["time"]
    anim = simple.GetAnimationScene()
    anim.UpdateAnimationUsingDataTimeSteps()
    if t["end"] > t["start"]:
        anim.StartTime = t["start"]
        anim.EndTime = t["end"]
    anim.AnimationTime = t["start"]
    view.ViewTime = t["start"]
    simple.SetActiveSource(scene)
    return result
