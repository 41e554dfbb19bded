"""ParaView macro "MiniBayOpenScene": draw the scene file opened with
File > Open (the active MiniBay Scene source) as `minibay render` does.

Add it once with Macros > Import new macro... (this file; installed in
<prefix>/share/minibay/). Then: File > Open a scene .json, Apply, and run
Macros > MiniBayOpenScene. The raw scene source is hidden and the scene's
objects, sun, camera, background and time range are set up by
minibay.scene.OpenScene in the active view.
"""
from paraview import simple
from minibay.scene import OpenScene

source = simple.GetActiveSource()
if source is None or source.GetXMLName() != "MiniBaySceneReader":
    raise RuntimeError("MiniBayOpenScene: select a MiniBay Scene source (File > Open a scene .json) first")
view = simple.GetActiveViewOrCreate("RenderView")
simple.Hide(source, view)
OpenScene(source.FileName, view=view, demDirectory=source.DEMDirectory or None)
simple.Render(view)
