<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- The USGS DEM reader: File > Open on one or several .dem files. -->
    <SourceProxy name="MiniBayTerrainReader"
                 class="vtkMiniBayTerrainSource"
                 label="MiniBay USGS DEM Terrain">
      <Documentation
        short_help="Reads USGS DEMs into one seamless terrain in the MiniBay scene frame."
        long_help="Reads one or more USGS native ASCII DEMs and mosaics them into one terrain surface.">
        Reads one or more USGS native ASCII DEMs (UTM; NAD27, WGS72, WGS84 or
        NAD83; feet or meters) and mosaics them on their common post grid into
        one seamless polygonal surface in the MiniBay scene frame (meters, +X
        east, +Y north, +Z up, relative to the frame origin). Point arrays:
        Elevation (meters above sea level), Water (1 at or below the sea
        level), Normals and TerrainColors (RGB bytes: water blue, else a
        hypsometric tint; the Stylized Surface representation shows it by
        default). All files must share UTM zone, datum and post
        spacing. Select several .dem files in File &gt; Open to mosaic them.
      </Documentation>
      <StringVectorProperty name="FileNames"
                            command="AddFileName"
                            clean_command="RemoveAllFileNames"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The USGS DEM files (.dem) to mosaic.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Origin"
                            command="SetOrigin"
                            number_of_elements="3"
                            default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>
          The scene frame origin as longitude (degrees east), latitude
          (degrees north) and altitude (meters). Default (-122.4375, 37.75,
          0), the middle of San Francisco. Every MiniBay object of one scene
          must share it.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeaLevel"
                            command="SetSeaLevel"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-500" max="500" />
        <Documentation>
          Posts at or below this elevation (meters, default 0, in [-500, 500]) are water:
          they are flagged in the Water array and flattened to it.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateTerrainColors"
                         command="SetGenerateTerrainColors"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Add the TerrainColors point array (default on): RGB bytes, water
          (0.17, 0.39, 0.58) on water posts, elsewhere a tint interpolated
          in RGB over the elevation: 0 m (0.78, 0.72, 0.55), 5 m (0.58, 0.62,
          0.44), 40 m (0.42, 0.55, 0.33), 140 m (0.33, 0.47, 0.27), 240 m
          (0.50, 0.45, 0.33), 400 m and above (0.68, 0.64, 0.58).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="TargetTriangleCount"
                            command="SetTargetTriangleCount"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000" />
        <Documentation>
          Decimate the terrain to about this many triangles (topology not
          preserved), at most 1e9; 0 (default) keeps every post.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="SharedPosts"
                            command="GetSharedPosts"
                            information_only="1">
        <SimpleIdTypeInformationHelper />
        <Documentation>Posts shared by two files in the last mosaic.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="SharedPostMaxDifference"
                            command="GetSharedPostMaxDifference"
                            information_only="1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The largest elevation difference (meters) between the two copies of
          a shared post in the last mosaic.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <PropertyGroup label="Terrain">
        <Property name="SeaLevel" />
        <Property name="TargetTriangleCount" />
        <Property name="GenerateTerrainColors" />
      </PropertyGroup>
      <Hints>
        <ReaderFactory extensions="dem"
                       file_description="MiniBay USGS DEM Terrain" />
      </Hints>
    </SourceProxy>

    <!-- The same terrain as a source (Sources > MiniBay), files listed in the panel. -->
    <SourceProxy name="MiniBayTerrainSource"
                 class="vtkMiniBayTerrainSource"
                 label="MiniBay Terrain">
      <Documentation
        short_help="A seamless terrain surface in the MiniBay scene frame from USGS DEMs."
        long_help="Mosaics USGS DEMs listed in its panel into one terrain surface.">
        The terrain of a MiniBay scene: the USGS DEMs listed in File Names are
        mosaicked on their common post grid into one seamless surface in the
        scene frame (meters, +X east, +Y north, +Z up). Same output as the
        MiniBay USGS DEM Terrain reader.
      </Documentation>
      <StringVectorProperty name="FileNames"
                            command="AddFileName"
                            clean_command="RemoveAllFileNames"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The USGS DEM files (.dem) to mosaic.</Documentation>
        <Hints>
          <FileChooser extensions="dem" file_description="USGS DEM" />
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="Origin"
                            command="SetOrigin"
                            number_of_elements="3"
                            default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>
          The scene frame origin as longitude (degrees east), latitude
          (degrees north) and altitude (meters). Default (-122.4375, 37.75, 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeaLevel"
                            command="SetSeaLevel"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-500" max="500" />
        <Documentation>
          Posts at or below this elevation (meters, default 0, in [-500, 500]) are water.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateTerrainColors"
                         command="SetGenerateTerrainColors"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Add the TerrainColors point array (default on): RGB bytes, water
          (0.17, 0.39, 0.58) on water posts, elsewhere a tint interpolated
          in RGB over the elevation: 0 m (0.78, 0.72, 0.55), 5 m (0.58, 0.62,
          0.44), 40 m (0.42, 0.55, 0.33), 140 m (0.33, 0.47, 0.27), 240 m
          (0.50, 0.45, 0.33), 400 m and above (0.68, 0.64, 0.58).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="TargetTriangleCount"
                            command="SetTargetTriangleCount"
                            number_of_elements="1"
                            default_values="0">
        <IntRangeDomain name="range" min="0" max="1000000000" />
        <Documentation>
          Decimate to about this many triangles, at most 1e9; 0 (default)
          keeps every post.
        </Documentation>
      </IdTypeVectorProperty>
      <PropertyGroup label="Input">
        <Property name="FileNames" />
      </PropertyGroup>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <PropertyGroup label="Terrain">
        <Property name="SeaLevel" />
        <Property name="TargetTriangleCount" />
        <Property name="GenerateTerrainColors" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="MiniBayTerrainLOD"
                 class="vtkMiniBayTerrainLOD"
                 label="MiniBay Terrain LOD">
      <Documentation
        short_help="A coarse terrain of about Target Triangle Count triangles."
        long_help="Clusters a terrain on a regular grid in plan to about Target Triangle Count triangles, keeping its point data: a light stand-in while the view moves.">
        The terrain (MiniBay Terrain, or the same painted by MiniBay Ground
        Map) clustered with vtkQuadricClustering on a grid in plan sized for
        about Target Triangle Count triangles; each vertex takes the point
        data (TerrainColors, Water, Elevation) of the nearest input vertex,
        normals recomputed.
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
      <IdTypeVectorProperty name="TargetTriangleCount"
                            command="SetTargetTriangleCount"
                            number_of_elements="1"
                            default_values="150000">
        <IntRangeDomain name="range" min="2" max="1000000000" />
        <Documentation>Triangles of the coarse terrain (about), 2 to 1e9. Default 150000.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
