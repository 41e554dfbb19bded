<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- The whole-Bay world (Sources > MiniBay): the tiles chosen for one view. -->
    <SourceProxy name="MiniBayWorldSource"
                 class="vtkMiniBayWorldSource"
                 label="MiniBay World">
      <Documentation
        short_help="The whole Bay's streamed world tiles chosen for one camera, as Ground, Buildings and Roads."
        long_help="Builds the tiled whole-Bay world and outputs the tiles a given camera and view size need, merged per layer.">
        The whole Bay as a Web Mercator quadtree of terrain and city tiles
        (the world of a scene file's world section): for the camera given
        here (Camera Position, Focal Point, View Up, View Angle) and the
        view size in pixels, every drawn tile is at most Max Screen Error
        pixels off; all of them are built (waiting for them) and merged
        into three blocks: Ground (the terrain painted with land, water and
        land cover; color it by its TerrainColors point array with Map
        Scalars off), Buildings and Roads. The output is a snapshot for that
        view: it is not refined when the render view's camera moves; set
        the camera properties and Apply for another view (tiles already
        built are reused from the tile cache). Scene frame: meters, +X
        east, +Y north, +Z up, relative to Origin.
      </Documentation>
      <StringVectorProperty name="TerrainFiles"
                            command="AddTerrainFile"
                            clean_command="RemoveAllTerrainFiles"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>
          The elevation sources: SRTM tiles (.hgt), GeoTIFFs or USGS DEMs
          (.dem); the finest covering a place wins. At least one.
        </Documentation>
        <Hints>
          <FileChooser extensions="hgt tif tiff dem" file_description="Elevation" />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="TileFolder"
                            command="SetTileFolder"
                            number_of_elements="1"
                            default_values=""
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>
          The city's z14 vector-tile folder (z/x/y.pbf, OpenStreetMap);
          empty (default): terrain only, no buildings or roads.
        </Documentation>
        <Hints>
          <UseDirectoryName />
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="LandFile"
                            command="SetLandFile"
                            number_of_elements="1"
                            default_values=""
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>
          Land polygons (e.g. GSHHG's shoreline) deciding the water inside
          their extent; empty (default): the terrain's own sea level.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Origin"
                            command="SetOrigin"
                            number_of_elements="3"
                            default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>
          The scene frame origin as longitude (degrees east), latitude
          (degrees north) and altitude (meters). Default (-122.4375, 37.75,
          0), the middle of San Francisco.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LonLatBox"
                            command="SetLonLatBox"
                            number_of_elements="4"
                            default_values="0 0 0 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -180 -85.0511" max="180 85.0511 180 85.0511" />
        <Documentation>
          The world's extent: west, south, east, north (degrees). All zero
          (default): the union of the terrain files.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxScreenError"
                            command="SetMaxScreenError"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0.25" max="1000" />
        <Documentation>
          The largest screen-space error of a drawn tile, in pixels at View
          Size (default 2, in [0.25, 1000]): smaller draws deeper tiles.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MemoryBudget"
                            command="SetMemoryBudget"
                            number_of_elements="1"
                            default_values="768"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="16" max="1048576" />
        <Documentation>
          The tile cache's budget in MiB (default 768, in [16, 1048576]);
          least recently used tiles are dropped first, never those of the
          current view.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>
          Worker threads building tiles (default 0: the machine's cores; at most 64).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraPosition"
                            command="SetCameraPosition"
                            number_of_elements="3"
                            default_values="0 0 20000">
        <Documentation>
          The camera the tiles are chosen for: its position in the scene
          frame, meters (default 20 km above the origin).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraFocalPoint"
                            command="SetCameraFocalPoint"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>The point the camera looks at, scene frame meters (default the origin).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewUp"
                            command="SetCameraViewUp"
                            number_of_elements="3"
                            default_values="0 1 0">
        <Documentation>
          The camera's up direction (default north, +Y); not parallel to the
          view direction.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewAngle"
                            command="SetViewAngle"
                            number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="1" max="179" />
        <Documentation>The camera's vertical view angle, degrees (default 30, in [1, 179]).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ViewSize"
                         command="SetViewSize"
                         number_of_elements="2"
                         default_values="1280 720">
        <IntRangeDomain name="range" min="1 1" max="16384 16384" />
        <Documentation>
          The view's size in pixels the screen-space error is measured at
          (default 1280 x 720; both positive).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfDrawnTiles"
                         command="GetNumberOfDrawnTiles"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Tiles in the last output.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DeepestDrawnZoom"
                         command="GetDeepestDrawnZoom"
                         information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>The deepest zoom level among the last output's tiles (-1: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CacheMiB"
                            command="GetCacheMiB"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>The tile cache's memory after the last output, MiB.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="World Data">
        <Property name="TerrainFiles" />
        <Property name="TileFolder" />
        <Property name="LandFile" />
        <Property name="LonLatBox" />
      </PropertyGroup>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <PropertyGroup label="View">
        <Property name="CameraPosition" />
        <Property name="CameraFocalPoint" />
        <Property name="CameraViewUp" />
        <Property name="ViewAngle" />
        <Property name="ViewSize" />
        <Property name="MaxScreenError" />
      </PropertyGroup>
      <PropertyGroup label="Tile Cache">
        <Property name="MemoryBudget" />
        <Property name="NumberOfThreads" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
