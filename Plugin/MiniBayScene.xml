<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- A MiniBay scene file: File > Open on a .json scene, or one object of it. -->
    <SourceProxy name="MiniBaySceneReader"
                 class="vtkMiniBaySceneReader"
                 label="MiniBay Scene">
      <Documentation short_help="A MiniBay scene file (terrain, models, trains, city, clouds)."
                     long_help="Reads a MiniBay scene file with the same parser and validation as minibay render.">
        Reads a MiniBay scene file (docs/scene-format.md) with the same
        parser, validation and sections as `minibay render`. With Object
        Name empty the output is every object of the scene as a multiblock
        dataset (one block per object, named by its catalog id); with an
        object's id it is that object alone: polygonal data for surfaces,
        image data for cloud fields. To draw the scene as minibay render
        does (each object with its style, the sun, the camera, the
        background and the time range), run in the Python shell:
        `from minibay.scene import OpenScene; OpenScene("scene.json")`.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0">
        <FileListDomain name="files" />
        <Documentation>The scene file (JSON).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="DEMDirectory"
                            label="DEM Directory"
                            command="SetDEMDirectory"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <Documentation>
          Where the scene's DEM file names resolve. Empty (the default):
          $MINIBAY_DEM_DIR, else the build's default folder.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ObjectName"
                            label="Object Name"
                            command="SetObjectName"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          The one object to read, by its id in the scene (terrain,
          BART-12, buildings, clouds, ...). Empty (the default): every
          object, as a multiblock dataset.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ViewSize"
                         label="View Size"
                         command="SetViewSize"
                         number_of_elements="2"
                         default_values="1280 720"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1 1" max="16384 16384" />
        <Documentation>
          The size the scene is drawn at, in pixels (minibay render's
          --size): text sizes and the buildings' screen-size cull at the
          scene's camera follow it. Default 1280 720.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SceneDescription"
                            command="GetSceneDescription"
                            number_of_elements="1"
                            information_only="1"
                            panel_visibility="never">
        <SimpleStringInformationHelper />
        <Documentation>
          The scene as JSON: each object's style and display settings, the
          sun, ambient light, camera, background, haze and time range.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange"
                            information_only="1">
        <TimeRangeInformationHelper />
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="json"
                       file_description="MiniBay Scene Files" />
        <!-- Apply shows the scene as minibay render draws it. -->
        <Representation view="RenderView" type="MiniBaySceneRepresentation" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
