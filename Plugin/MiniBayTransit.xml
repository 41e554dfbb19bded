<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MiniBayGTFSFeed"
                 class="vtkMiniBayGTFSReader"
                 label="MiniBay GTFS Feed">
      <Documentation
        short_help="A GTFS transit feed: its network, stations and the trains running at the animation time."
        long_help="Reads a GTFS feed (.zip or folder) and runs its timetable on a service date.">
        Reads a GTFS Schedule feed (a .zip or a folder of its .txt files) and
        runs its timetable on Service Date (YYYY-MM-DD in Service Time Zone,
        by default the agency's; empty: the first date of the feed). Time is
        seconds elapsed since local midnight of that date (Time Reference
        Local Midnight, the scene clock's count) or GTFS's own seconds since
        noon minus 12 h (Service Day): the Animation View plays the day (Snap
        To TimeSteps steps by a minute). Four outputs in the scene frame:
        Network (one polyline per shape, cell data RouteId, RouteName,
        ShapeId, RouteColor: color by it with Map Scalars off), Stations
        (StopId, StopName), Trains (one point per running train: TripId,
        RouteId, Heading, Speed, NextStopId, DistanceAlong, RouteColor) and
        Cars (one point per car with an Orientation quaternion: show as 3D
        Glyphs with the car model, Orientation Mode Quaternion, or apply
        MiniBay Train Cars). With a Shared Track Spacing the trains run on
        the lines MiniBay Transit Lines draws side by side with the same
        Shared Track Spacing and Tolerance. With a Terrain the network, stations and
        trains sit on the ground where it covers them, at sea level
        elsewhere. A bad feed fails with one line naming the file, line and
        column.
      </Documentation>
      <InputProperty name="Terrain" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The terrain (same scene frame) to ground clamp on; optional.</Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The feed: a GTFS .zip, or a folder of its .txt files.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ServiceDate"
                            command="SetServiceDate"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Service date, YYYY-MM-DD, in Service Time Zone (by default the
          agency's). Empty
          (default): the first date of the feed's service. A date outside
          the feed's service is an error.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ServiceTimeZone"
                            command="SetServiceTimeZone"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <Documentation>
          The time zone service dates and the clock count in (IANA name,
          e.g. America/Los_Angeles). Empty (default): the agency's. A name
          the system's tzdata lacks is an error.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TimeReference" command="SetTimeReference"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Local Midnight" />
          <Entry value="1" text="Service Day" />
        </EnumerationDomain>
        <Documentation>
          What time counts. Local Midnight (default): seconds elapsed since
          local midnight of the service date, as the scene clock and the sun
          count. Service Day: GTFS's own seconds since noon minus 12 h of the
          date. The two differ by an hour on the days clocks change.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Routes"
                            command="AddRoute"
                            clean_command="RemoveAllRoutes"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>route_id of each route to run; none (default) runs every route.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfCars" command="SetNumberOfCars"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="20" />
        <Documentation>Cars per train (default 10, BART's longest trains).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RouteNumberOfCars"
                            command="SetRouteNumberOfCars"
                            clean_command="RemoveAllRouteNumberOfCars"
                            repeat_command="1"
                            number_of_elements_per_command="2"
                            element_types="2 0"
                            number_of_elements="0">
        <Documentation>Cars per train of one route: route_id, count (pairs).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="CarLength" command="SetCarLength"
                            number_of_elements="1" default_values="21.3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="100" />
        <Documentation>Car length, meters. Default 21.3 (BART's B car).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CarGap" command="SetCarGap"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Gap between cars, meters. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BogieSpacing" command="SetBogieSpacing"
                            number_of_elements="1" default_values="15"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Distance between a car's bogies, meters. Default 15.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackOffset" command="SetTrackOffset"
                            number_of_elements="1" default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-10" max="10" />
        <Documentation>
          Sideways offset of the cars, meters to the right of travel (a shape
          is one centerline for both tracks). Default 2.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Acceleration" command="SetAcceleration"
                            number_of_elements="1" default_values="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="10" />
        <Documentation>Acceleration and braking between stops, m/s^2. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxSpeed" command="SetMaxSpeed"
                            number_of_elements="1" default_values="150"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.1" max="150" />
        <Documentation>Top speed between stops, m/s: a leg timetabled to cruise faster cruises at it, accelerating harder to keep its times. Default 150 (the timetable alone sets the speeds).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SharedTrackSpacing" command="SetSharedTrackSpacing"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Meters between neighbouring routes' lines where they share track:
          the trains run side by side on the lines MiniBay Transit Lines
          draws with the same value (give both the same). Default 0: on the
          track.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SharedTrackTolerance" command="SetSharedTrackTolerance"
                            number_of_elements="1" default_values="5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Meters within which two routes' lines share track; the same value
          as MiniBay Transit Lines'. Default 5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep"
                            number_of_elements="1" default_values="60"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" max="3600" />
        <Documentation>Spacing of the advertised time steps, seconds. Default 60.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Origin" command="SetOrigin"
                            number_of_elements="3" default_values="-122.4375 37.75 0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="-180 -85.0511 -11000" max="180 85.0511 100000" />
        <Documentation>The scene frame origin (lon, lat degrees; alt meters). Default (-122.4375, 37.75, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>The service date's minutes, first departure to last arrival.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper />
        <Documentation>First departure and last arrival of the service date, seconds.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Network" index="0" />
      <OutputPort name="Stations" index="1" />
      <OutputPort name="Trains" index="2" />
      <OutputPort name="Cars" index="3" />
      <PropertyGroup label="Feed">
        <Property name="FileName" />
        <Property name="ServiceDate" />
        <Property name="ServiceTimeZone" />
        <Property name="TimeReference" />
        <Property name="Routes" />
      </PropertyGroup>
      <PropertyGroup label="Trains">
        <Property name="NumberOfCars" />
        <Property name="RouteNumberOfCars" />
        <Property name="CarLength" />
        <Property name="CarGap" />
        <Property name="BogieSpacing" />
        <Property name="TrackOffset" />
        <Property name="Acceleration" />
        <Property name="MaxSpeed" />
        <Property name="SharedTrackSpacing" />
        <Property name="SharedTrackTolerance" />
        <Property name="TimeStep" />
      </PropertyGroup>
      <PropertyGroup label="Scene Frame">
        <Property name="Origin" />
      </PropertyGroup>
      <Hints>
        <ReaderFactory extensions="zip" file_description="MiniBay GTFS Feed" />
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="MiniBayTransitLines"
                 class="vtkMiniBayTransitLines"
                 label="MiniBay Transit Lines">
      <Documentation
        short_help="A transit network's lines as ribbons or tubes in their route colors."
        long_help="Sweeps the Network output of MiniBay GTFS Feed into ribbons or tubes, lifted above the ground.">
        Apply to the Network output (port 0) of MiniBay GTFS Feed. Each
        polyline is split where the track turns back on itself (a ribbon
        cannot bevel a U-turn), lifted Height meters and swept into a flat
        ribbon Width wide or a tube Width across, as the scene files draw
        the network. Where routes share track (their lines within Shared
        Track Tolerance and near parallel), Shared Track Spacing sets their
        lines side by side, that many meters apart, in route_sort_order;
        give MiniBay GTFS Feed the same two values to run its trains on
        them. RouteColor is the active cell scalars: color by it with Map
        Scalars off to see every line in its route color.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>The network: output 0 of MiniBay GTFS Feed.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Style" command="SetStyle"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ribbon" />
          <Entry value="1" text="Tube" />
        </EnumerationDomain>
        <Documentation>Ribbon (default): a flat band facing up; Tube: an 8-sided capped tube.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Width" command="SetWidth"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0.1" max="10000" />
        <Documentation>Width of a ribbon, diameter of a tube, meters. Default 30.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="-100" max="10000" />
        <Documentation>Lift above the track, meters. Default 2.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SharedTrackSpacing" command="SetSharedTrackSpacing"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Meters between neighbouring routes' lines where they share track;
          the ribbon Width draws them edge to edge. Default 0: every line on
          its track. Give MiniBay GTFS Feed the same value.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SharedTrackTolerance" command="SetSharedTrackTolerance"
                            number_of_elements="1" default_values="5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Meters within which two routes' lines share track. Default 5. Give
          MiniBay GTFS Feed the same value.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MiniBay" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
