# One server-manager XML file per piece of MiniBay (in Plugin/).
set(minibay_plugin_xmls
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayTerrain.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayWorld.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayGeolocate.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayModels.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayClouds.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayRepresentations.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayMap.xml"
  "${MINIBAY_PLUGIN_XML_DIR}/MiniBayScene.xml")

set(minibay_plugin_modules MiniBay::Core MiniBay::Terrain MiniBay::Models MiniBay::Clouds
  MiniBay::Map MiniBay::Rendering MiniBay::Scene MiniBay::Representations MiniBay::World)

# Transit (GTFS feeds).
if (TARGET MiniBay::Transit)
  list(APPEND minibay_plugin_xmls "${MINIBAY_PLUGIN_XML_DIR}/MiniBayTransit.xml")
  list(APPEND minibay_plugin_modules MiniBay::Transit)
endif ()

paraview_add_plugin(MiniBay
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES ${minibay_plugin_modules}
  SERVER_MANAGER_XML ${minibay_plugin_xmls})
