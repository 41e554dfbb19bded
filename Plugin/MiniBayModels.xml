<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MiniBayGLTFModelReader"
                 class="vtkMiniBayGLTFModelReader"
                 label="MiniBay glTF Model">
      <Documentation
        short_help="Reads a glTF 2.0 model (.gltf, .glb) with its materials."
        long_help="Reads a glTF 2.0 model, one polydata block per primitive, with its base colors.">
        Reads a glTF 2.0 model (.gltf or .glb) with VTK's glTF importer.
        Each mesh primitive becomes one block in model units (glTF axes: +Y
        up, +Z forward), with point data Colors (base color times vertex
        colors; color by it with Map Scalars off) and field data BaseColor,
        Metallic, Roughness. A missing, truncated or corrupt file, or a glTF
        extension VTK cannot load (named), fails with a one-line error.
        Place it in the scene with MiniBay Model Placement.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The .gltf or .glb file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="glb gltf"
                       file_description="MiniBay glTF Model" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="MiniBayModelPlacement"
                 class="vtkMiniBayModelPlacement"
                 label="MiniBay Model Placement">
      <Documentation
        short_help="Places a model at a longitude/latitude/altitude in the MiniBay scene frame."
        long_help="Moves a model from its own units into the scene frame at a position, heading, pitch, roll and scale.">
        Places a model (a point set, or the blocks of MiniBay glTF Model) in
        the MiniBay scene frame: at Longitude/Latitude (degrees, WGS84) and
        Altitude (meters), turned by Heading (degrees clockwise from north;
        90 faces east), Pitch (nose up) and Roll (right side down), scaled by
        Scale (meters per model unit). With Altitude Mode "Relative To
        Terrain" the model's lowest point sits on the Terrain input, sampled
        under its position, plus Altitude. Bad values (non-finite, latitude
        outside Web Mercator, pitch outside [-90, 90], scale of 0 or less, a
        position off the terrain) fail with an error naming the parameter.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkPointSet" />
          <DataType value="vtkCompositeDataSet" />
        </DataTypeDomain>
        <Documentation>The model, in its own units.</Documentation>
      </InputProperty>
      <InputProperty name="Terrain" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain (same scene frame), for Relative To Terrain.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="Longitude" command="SetLongitude"
                            number_of_elements="1" default_values="-122.4375">
        <DoubleRangeDomain name="range" min="-180" max="180" />
        <Documentation>Longitude of the model's origin, degrees east (WGS84). Default -122.4375.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Latitude" command="SetLatitude"
                            number_of_elements="1" default_values="37.75">
        <DoubleRangeDomain name="range" min="-85.051128779806589" max="85.051128779806589" />
        <Documentation>
          Latitude of the model's origin, degrees north (WGS84), within Web
          Mercator's [-85.0511, 85.0511]. Default 37.75.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Altitude" command="SetAltitude"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-1e6" max="1e6" />
        <Documentation>
          Meters above sea level, or above the terrain with Relative To
          Terrain, in [-1e6, 1e6]. Default 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AltitudeMode" command="SetAltitudeMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Absolute" />
          <Entry value="1" text="Relative To Terrain" />
        </EnumerationDomain>
        <Documentation>
          Absolute (default), or Relative To Terrain: ground clamped on the
          Terrain input.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Heading" command="SetHeading"
                            number_of_elements="1" default_values="0">
        <Documentation>Degrees clockwise from north (90 faces east). Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Pitch" command="SetPitch"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-90" max="90" />
        <Documentation>Degrees, nose up, in [-90, 90]. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Roll" command="SetRoll"
                            number_of_elements="1" default_values="0">
        <Documentation>Degrees, right side down. Default 0.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>Meters per model unit, greater than 0, at most 1e6. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ModelAxes" command="SetModelAxes"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="glTF (Y up, Z forward)" />
          <Entry value="1" text="Z up, Y forward" />
        </EnumerationDomain>
        <Documentation>The model's axes convention. Default glTF's.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin"
                            number_of_elements="3" default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>The scene frame origin (lon, lat degrees; alt meters). Default (-122.4375, 37.75, 0).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Position">
        <Property name="Longitude" />
        <Property name="Latitude" />
        <Property name="Altitude" />
        <Property name="AltitudeMode" />
      </PropertyGroup>
      <PropertyGroup label="Orientation and Scale">
        <Property name="Heading" />
        <Property name="Pitch" />
        <Property name="Roll" />
        <Property name="Scale" />
        <Property name="ModelAxes" />
      </PropertyGroup>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="MiniBayTrainSource"
                 class="vtkMiniBayTimedTrainSource"
                 label="MiniBay Trains">
      <Documentation
        short_help="Trains running on a route by timetable, one oriented point per car."
        long_help="Trains on a lon/lat route, positioned at the animation time: one point per car, with an Orientation quaternion.">
        Apply to the terrain. Trains run on a route of longitude/latitude
        points (ground clamped on the input terrain, or absolute altitudes)
        with stations in route order, each train departing at its time in
        one direction, with the speed profile and dwell below. At the view's
        time (the Animation View's time, in seconds) each car is one point
        placed by arc length with its bogies on the track, with point data
        Orientation (a quaternion for a Z-up, +Y-forward model: show the
        output as 3D Glyphs, Orientation Mode Quaternion, the car model as
        glyph), Heading, Pitch, Speed, TrainId and CarIndex.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain, for ground-clamped routes.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="RoutePoints"
                            command="AddRoutePoint"
                            clean_command="RemoveAllRoutePoints"
                            repeat_command="1"
                            number_of_elements_per_command="3"
                            use_index="0"
                            number_of_elements="0">
        <Documentation>
          The route: longitude, latitude (degrees), altitude (meters) per
          point, at least two points.
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Stations"
                            command="AddStation"
                            clean_command="RemoveAllStations"
                            repeat_command="1"
                            number_of_elements_per_command="3"
                            element_types="2 1 1"
                            number_of_elements="0">
        <Documentation>Stations in route order: name, longitude, latitude.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Trains"
                            command="AddTrain"
                            clean_command="RemoveAllTrains"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            element_types="1 0"
                            number_of_elements="0">
        <Documentation>
          Trains: departure from the first station (seconds of scene time)
          and direction (1 in route order, -1 reversed) per train.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="AltitudeMode" command="SetAltitudeMode"
                         number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Absolute" />
          <Entry value="1" text="Relative To Terrain" />
        </EnumerationDomain>
        <Documentation>Relative To Terrain (default): the route is ground clamped.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ClampSpacing" command="SetClampSpacing"
                            number_of_elements="1" default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.5" max="1000" />
        <Documentation>Resampling step of a ground-clamped route, meters. Default 10.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StationTolerance" command="SetStationTolerance"
                            number_of_elements="1" default_values="150" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100000" />
        <Documentation>Largest distance from a station to the route, meters. Default 150.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfCars" command="SetNumberOfCars"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="20" />
        <Documentation>Cars per train, 1 to 20. Default 8.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CarLength" command="SetCarLength"
                            number_of_elements="1" default_values="21.3">
        <DoubleRangeDomain name="range" min="1" max="100" />
        <Documentation>Car length, meters. Default 21.3 (a BART car).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CarGap" command="SetCarGap"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Gap between cars, meters. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BogieSpacing" command="SetBogieSpacing"
                            number_of_elements="1" default_values="15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Distance between a car's bogies, meters. Default 15.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxSpeed" command="SetMaxSpeed"
                            number_of_elements="1" default_values="22">
        <DoubleRangeDomain name="range" min="0.1" max="150" />
        <Documentation>Top speed, m/s. Default 22.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Acceleration" command="SetAcceleration"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Acceleration and braking, m/s^2. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" command="SetTimeRange"
                            number_of_elements="2" default_values="0 3600">
        <Documentation>
          The scene time range (seconds) the trains advertise to ParaView,
          so the Animation View runs over it (ParaView's time keeper reads
          this property). Default 0 to 3600.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DwellTime" command="SetDwellTime"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="3600" />
        <Documentation>Stop at each station, seconds. Default 30.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin"
                            number_of_elements="3" default_values="-122.4375 37.75 0">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>The scene frame origin. Default (-122.4375, 37.75, 0).</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Line">
        <Property name="RoutePoints" />
        <Property name="Stations" />
        <Property name="AltitudeMode" />
        <Property name="ClampSpacing" />
        <Property name="StationTolerance" />
      </PropertyGroup>
      <PropertyGroup label="Trains">
        <Property name="Trains" />
        <Property name="NumberOfCars" />
        <Property name="CarLength" />
        <Property name="CarGap" />
        <Property name="BogieSpacing" />
      </PropertyGroup>
      <PropertyGroup label="Timetable">
        <Property name="TimeRange" />
        <Property name="MaxSpeed" />
        <Property name="Acceleration" />
        <Property name="DwellTime" />
      </PropertyGroup>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="MiniBayTrainCars"
                 class="vtkMiniBayTrainCars"
                 label="MiniBay Train Cars">
      <Documentation
        short_help="A copy of a car model at every car of MiniBay Trains."
        long_help="Turns the car points of MiniBay Trains into car geometry: the model placed and turned at each car.">
        Places a copy of the Model (MiniBay glTF Model, or any polydata) at
        every car of the Input (MiniBay Trains: points with an Orientation
        quaternion), turned like the car and scaled by Scale (meters per model
        unit). The copies keep the model's point Colors (or each part's base
        color), and TrainId and CarIndex are copied to the cells, so the cars can be
        shown with Surface or Stylized Surface and colored by their material,
        train or car. Moves with the animation time like its input.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="4" />
        <Documentation>The cars: MiniBay Trains.</Documentation>
      </InputProperty>
      <InputProperty name="Model" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkPolyData" />
          <DataType value="vtkCompositeDataSet" />
        </DataTypeDomain>
        <Documentation>The car model, in its own units (MiniBay glTF Model).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Scale" command="SetScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Meters per model unit (must be greater than 0). Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ModelAxes" command="SetModelAxes"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="glTF (Y up, Z forward)" />
          <Entry value="1" text="Z up, Y forward" />
        </EnumerationDomain>
        <Documentation>The model's axes convention. Default glTF's.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
