# MiniBay World (vtkMiniBayWorldSource) in pvpython: the world's tiles for a
# camera over San Francisco, deeper tiles closer, bad input. Needs the plugin
# (Plugin.cmake defines minibay_add_plugin_test) and skips without the data.
if (NOT COMMAND minibay_add_plugin_test OR NOT MINIBAY_PVPYTHON)
  return ()
endif ()
minibay_add_plugin_test(PluginWorld SCRIPT TestPluginWorld.py TIMEOUT 300)
set_property(TEST "MiniBay::PluginWorld" APPEND PROPERTY LABELS world)
