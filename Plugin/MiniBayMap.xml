<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MiniBayMapLayer"
                 class="vtkMiniBayMapLayerReader"
                 label="MiniBay Map Layer">
      <Documentation
        short_help="One layer of a map (GeoJSON or a folder of vector tiles) in the MiniBay scene frame."
        long_help="Reads the points, lines and polygons of a vector layer with GDAL/OGR into the scene frame, attributes as cell data.">
        Reads one vector layer through GDAL/OGR: a GeoJSON file (a .gz is
        read through /vsigzip/) or a folder of z/x/y.pbf Mapbox Vector Tiles
        (only the tiles the Lon Lat Box covers, each clipped to its own
        extent). Polygons are one cell per ring with cell data FeatureId,
        PartId, RingId (holes and multipolygons survive); every attribute is
        a cell array. A missing or unreadable file, an unknown layer or a bad
        attribute filter fails with one error naming the file and layer; bad
        features are skipped and counted in one warning. Map data ©
        OpenStreetMap contributors: credit it in images.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The vector file, or the root of a z/x/y.pbf tile folder.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="LayerName" command="SetLayerName"
                            number_of_elements="1" default_values="">
        <Documentation>The layer (default: the file's first; required for tiles, e.g. building).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AttributeFilter" command="SetAttributeFilter"
                            number_of_elements="1" default_values="">
        <Documentation>OGR SQL WHERE clause, e.g. class IN ('primary','secondary'). Default: every feature.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LonLatBox" command="SetLonLatBox"
                            number_of_elements="4" default_values="0 0 0 0">
        <Documentation>West, south, east, north in degrees. All 0 (default): the whole file.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Zoom" command="SetZoom"
                         number_of_elements="1" default_values="14">
        <IntRangeDomain name="range" min="0" max="24" />
        <Documentation>Zoom level of a tile folder. Default 14.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin"
                            number_of_elements="3" default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>The scene frame origin (lon, lat degrees; alt meters). Default (-122.4375, 37.75, 0).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="geojson geojson.gz"
                       file_description="MiniBay Map Layer (GeoJSON)" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="MiniBayBuildings"
                 class="vtkMiniBayBuildings"
                 label="MiniBay Buildings">
      <Documentation
        short_help="Building prisms from map footprints, standing on the terrain."
        long_help="Extrudes footprints (MiniBay Map Layer) from the lowest terrain point under each to base + render_height.">
        Each footprint polygon (holes kept) becomes a prism: its base at the
        lowest terrain point under the footprint (terrain vertices inside and
        samples along the rings), walls from base + render_min_height to base
        + render_height (meters), a flat roof triangulated once. One merged
        polydata with flat point Normals; cell data BuildingId, Height,
        MinHeight, Base and HeightKnown (0 where the height is the tile
        builder's default 3.66 m). Show it with the Stylized Surface
        representation for cel shading.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The footprints (MiniBay Map Layer of building).</Documentation>
      </InputProperty>
      <InputProperty name="Terrain" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain (same scene frame). Without it buildings stand on Ground Height.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="HeightArrayName" command="SetHeightArrayName"
                            number_of_elements="1" default_values="render_height">
        <Documentation>Cell array with the height above the ground (m). Default render_height.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="MinHeightArrayName" command="SetMinHeightArrayName"
                            number_of_elements="1" default_values="render_min_height">
        <Documentation>Cell array with a part's bottom above the ground (m). Default render_min_height.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DefaultHeight" command="SetDefaultHeight"
                            number_of_elements="1" default_values="3.66">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Height (m) of footprints with none, flagged HeightKnown 0. Default 3.66.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GroundHeight" command="SetGroundHeight"
                            number_of_elements="1" default_values="0">
        <Documentation>Ground level (m) without a terrain. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing"
                            number_of_elements="1" default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="1000" />
        <Documentation>Spacing (m) of the terrain samples along each footprint. Default 2.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>

    <SourceProxy name="MiniBayDrape"
                 class="vtkMiniBayDrape"
                 label="MiniBay Drape Roads">
      <Documentation
        short_help="Roads and rail as ribbons draped on the terrain."
        long_help="Turns transportation lines into ribbons following the terrain, widths and colors by class.">
        Each line (MiniBay Map Layer of transportation) becomes a ribbon of
        its class's width, resampled so that it follows the terrain, lifted
        by Lift; bridges run at deck height between the terrain at their
        chain's free ends, tunnels are left out. Cell data Colors (color by
        it with Map Scalars off), Width, Bridge.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The lines, with class and brunnel cell arrays.</Documentation>
      </InputProperty>
      <InputProperty name="Terrain" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain (same scene frame).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Lift" command="SetLift"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Height (m) of the ribbons above the terrain. Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WidthScale" command="SetWidthScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>Factor on every class width. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing"
                            number_of_elements="1" default_values="3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="1000" />
        <Documentation>Resampling step (m) along the lines. Default 3.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SkipClasses" command="SetSkipClasses"
                            number_of_elements="1" default_values="ferry,subway">
        <Documentation>Comma-separated classes to leave out. Default ferry,subway.</Documentation>
      </StringVectorProperty>
    </SourceProxy>

    <SourceProxy name="MiniBayGroundMap"
                 class="vtkMiniBayGroundMap"
                 label="MiniBay Ground Map">
      <Documentation
        short_help="Land, water and land cover of the map painted on the terrain."
        long_help="Recolors the terrain from OSM's land polygon and land cover; water where the map says water.">
        Inside the land polygons' extent the map decides water and land (the
        DEM's coast is reconciled with it), land cover is tinted by class.
        Replaces the terrain's Water and TerrainColors point arrays (color by
        TerrainColors with Map Scalars off) and adds MapClass.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain.</Documentation>
      </InputProperty>
      <InputProperty name="Land" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The land polygons (MiniBay Map Layer of land.geojson).</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <InputProperty name="LandCover" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>Land cover polygons with a class cell array (landcover.geojson).</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="SeaLevel" command="SetSeaLevel"
                            number_of_elements="1" default_values="0">
        <Documentation>Sea level (m). Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LandColor" command="SetLandColor"
                            number_of_elements="3" default_values="0.78 0.76 0.72">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Color of land. Default (0.78, 0.76, 0.72).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WaterColor" command="SetWaterColor"
                            number_of_elements="3" default_values="0.17 0.39 0.58">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Color of water. Default (0.17, 0.39, 0.58).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LandColorMode" command="SetLandColorMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Land Color" />
          <Entry value="1" text="Terrain Colors" />
        </EnumerationDomain>
        <Documentation>
          How land is colored. Land Color (the default): every land post is
          Land Color, land cover its class's tint. Terrain Colors: land keeps
          the terrain's TerrainColors and land cover is mixed over them (60 %
          of the class's tint), so the map joins the terrain beyond it
          without a seam. Water is Water Color in both.
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>

    <SourceProxy name="MiniBayMapLabels"
                 class="vtkMiniBayMapLabels"
                 label="MiniBay Map Labels">
      <Documentation
        short_help="Label anchors of places, peaks and landmarks, by priority."
        long_help="Picks the named points of map layers (place, mountain_peak, poi), ranks them and keeps the most important, lifted above the terrain.">
        Each input is a MiniBay Map Layer; its rules come from its layer
        name: place (city 100, town and island 80, neighbourhood 70, else
        30), mountain_peak (60 - rank), poi (landmarks only: attraction,
        museum, stadium, theatre, monument, castle, tower; 40 - rank), any
        other (40 - rank). The output is one point per label, highest
        priority first (ties in input order), at most Maximum Number Of
        Labels, Lift meters above the terrain, with point arrays Name,
        Priority and Size. Show it with the MiniBay Labels representation
        (Placed, label array Name). Map data © OpenStreetMap contributors.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
                     multiple_input="1" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The label layers (MiniBay Map Layer of place.geojson, mountain_peak.geojson, poi.geojson).</Documentation>
      </InputProperty>
      <InputProperty name="Terrain" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain (same scene frame). Without it the anchors stand Lift above 0.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="TextArrayName" command="SetTextArrayName"
                            number_of_elements="1" default_values="name:latin">
        <Documentation>Cell array with the text. Default name:latin.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumNumberOfLabels" command="SetMaximumNumberOfLabels"
                         number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="0" max="100000" />
        <Documentation>Most labels, the highest priorities. Default 60.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Lift" command="SetLift"
                            number_of_elements="1" default_values="25">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Height (m) of the anchors above the terrain. Default 25.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FontSize" command="SetFontSize"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="512" />
        <Documentation>The Size array: font size (pixels at a 900-pixel-high view). Default 16.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MiniBayRoadsLOD"
                 class="vtkMiniBayRoadsLOD"
                 label="MiniBay Roads LOD">
      <Documentation
        short_help="Only the wide roads of draped ribbons."
        long_help="Keeps the ribbons of MiniBay Drape Roads at least Minimum Width wide: a light stand-in while the view moves.">
        Keeps the polygons of MiniBay Drape Roads whose Width cell value is at
        least Minimum Width (meters; 12, the default, keeps motorway, trunk
        and primary), with their cell data; points are shared. An input
        without a Width cell array fails.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The ribbons (MiniBay Drape Roads).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumWidth" command="SetMinimumWidth"
                            number_of_elements="1" default_values="12">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Narrowest ribbon kept (m). Default 12; 0 keeps all.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
