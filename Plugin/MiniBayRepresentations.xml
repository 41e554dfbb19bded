<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- Stylized Surface: polygonal data drawn with a MiniBay style. -->
    <RepresentationProxy name="MiniBayStylizedRepresentation"
                         class="vtkMiniBayStylizedRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="SurfaceRepresentation">
      <Documentation>
        Draws the surface with one of MiniBay's stylized shadings:
        Blinn-Phong, cel (four diffuse bands), edge (Roberts-cross edges of
        the object's screen image), outline (silhouettes where the surface
        turns away from the viewer) or pixel (drawn in N x N pixel blocks).
        Coloring by array, opacity, selection and Shader Replacements work as
        for Surface. A MiniBay terrain is shown in its own colors (its
        TerrainColors array) unless Terrain Colors is off.
      </Documentation>
      <IntVectorProperty name="UseTerrainColors"
                         label="Terrain Colors"
                         command="SetUseTerrainColors"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          When the input has a TerrainColors point array (RGB bytes, as the
          MiniBay terrain makes: a hypsometric tint with water), show those
          colors directly, whatever Color By says, so the terrain looks as in
          minibay render. Default on; turn it off to color the terrain by an
          array or a solid color. Inputs without the array are not affected.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceStyle"
                         label="Style"
                         command="SetStyle"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Blinn-Phong" />
          <Entry value="1" text="Cel" />
          <Entry value="2" text="Edge" />
          <Entry value="3" text="Outline" />
          <Entry value="4" text="Pixel" />
          <Entry value="5" text="Stock" />
        </EnumerationDomain>
        <Documentation>
          The shading style. Default Blinn-Phong: ambient, diffuse and
          specular from the view's lights and the surface's material,
          evaluated per fragment.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CelThresholds"
                            label="Cel Thresholds"
                            command="SetCelThresholds"
                            number_of_elements="3"
                            default_values="0.8 0.5 0.2">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>
          The diffuse intensity (N.L, 0 to 1) limits between the four cel
          bands, brightest first; must be strictly decreasing (otherwise
          rejected with an error). Default 0.8, 0.5, 0.2.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CelFactors"
                            label="Cel Band Factors"
                            command="SetCelFactors"
                            number_of_elements="4"
                            default_values="1.0 0.75 0.5 0.3">
        <DoubleRangeDomain name="range" min="0 0 0 0" max="2 2 2 2" />
        <Documentation>
          The factor applied to the base color in each band, brightest first,
          each in [0, 2]. Default 1, 0.75, 0.5, 0.3.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StyleEdgeThreshold"
                            label="Edge Threshold"
                            command="SetEdgeThreshold"
                            number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0.001" max="2" />
        <Documentation>
          Roberts-cross gradient magnitude (of RGBA in [0, 1]) at which a
          pixel is fully edge-colored; edges fade in from half of it.
          Default 0.2.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StyleEdgeWidth"
                         label="Edge Width"
                         command="SetEdgeWidth"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Distance in pixels of the compared neighbours (wider edges). Default 1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StyleEdgeColor"
                            label="Edge Color"
                            command="SetStyleEdgeColor"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The color of detected edges. Default black.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="SurfaceStyle" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OutlineRange"
                            label="Outline Range"
                            command="SetOutlineRange"
                            number_of_elements="2"
                            default_values="0.2 0.4">
        <DoubleRangeDomain name="range" min="0 0" max="1 1" />
        <Documentation>
          The smoothstep edges on |N.V|: below the first the fragment takes
          the outline color, above the second it is Blinn-Phong. Must be
          increasing (otherwise rejected). Default 0.2, 0.4.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StyleOutlineColor"
                            label="Outline Color"
                            command="SetOutlineColor"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The outline color. Default black.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PixelSize"
                         label="Pixel Size"
                         command="SetPixelSize"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="1" max="256" />
        <Documentation>The pixel style's block size N, in screen pixels. Default 10.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StyleCoincidentOffset"
                            label="Coincident Offset"
                            command="SetCoincidentOffset"
                            number_of_elements="2"
                            default_values="0 0"
                            panel_visibility="advanced">
        <Documentation>
          Polygon offset (factor, units) against coincident geometry;
          negative values draw this surface in front. Default 0 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StyleHaze"
                         label="Haze"
                         command="SetHaze"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Distance haze (aerial perspective) in this view: far surfaces and
          clouds fade toward the haze color, f = 1 - exp(-tau) with tau the
          haze's optical depth along the view ray. The view is hazy while any
          Stylized Surface in it has Haze on, with the settings of the one
          changed last. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StyleHazeDensity"
                            label="Haze Density"
                            command="SetHazeDensity"
                            number_of_elements="1"
                            default_values="2e-5">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>Haze optical depth per meter at sea level. Default 2e-5 (18 % over 10 km).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StyleHazeColor"
                            label="Haze Color"
                            command="SetHazeColor"
                            number_of_elements="3"
                            default_values="0.78 0.84 0.91">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints><PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="StyleHaze" value="1" /></Hints>
        <Documentation>The color far surfaces fade to. Default a pale horizon blue.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StyleHazeHeightFalloff"
                            label="Haze Height Falloff"
                            command="SetHazeHeightFalloff"
                            number_of_elements="1"
                            default_values="5e-4">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>Decay of the haze with height, per meter (0: uniform haze). Default 5e-4 (2 km scale height).</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <!-- Cloud Volume: image data ray-marched by the MiniBay cloud mapper. -->
    <RepresentationProxy name="MiniBayCloudVolumeRepresentation"
                         class="vtkMiniBayCloudVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        Ray-marches a density grid (image data, a point scalar in [0, 1],
        by default the array named density) as clouds lit by the view's
        first directional light, composited with the opaque geometry.
      </Documentation>
      <IntVectorProperty name="CloudSteps"
                         label="Steps"
                         command="SetSteps"
                         number_of_elements="1"
                         default_values="100">
        <IntRangeDomain name="range" min="1" max="65536" />
        <Documentation>
          Ray steps across twice the cloud's reference length (by default its
          bounding-sphere radius: steps across its diameter); the step is
          2 / Steps of the reference length. As a scene file's
          clouds.rendering.steps. Default 100.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloudMaximumNumberOfSteps"
                         label="Maximum Steps"
                         command="SetMaximumNumberOfSteps"
                         number_of_elements="1"
                         default_values="1024">
        <IntRangeDomain name="range" min="1" max="65536" />
        <Documentation>The most steps a ray takes. Default 1024.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudOpacityThreshold"
                            label="Opacity Threshold"
                            command="SetOpacityThreshold"
                            number_of_elements="1"
                            default_values="0.99">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>A ray stops once its opacity reaches this. Default 0.99.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CloudBoundsShape"
                         label="Ray Bounds"
                         command="SetBoundsShape"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Sphere" />
          <Entry value="1" text="Box" />
        </EnumerationDomain>
        <Documentation>
          Rays are clipped to the grid's bounding sphere (default) or box.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudExtinction"
                            label="Extinction"
                            command="SetExtinction"
                            number_of_elements="1"
                            default_values="10">
        <DoubleRangeDomain name="range" min="0" max="1000000" />
        <Documentation>Optical depth per reference length at density 1 (not used with Opacity Per Voxel). Default 10.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CloudUseOpacityPerVoxel"
                         label="Opacity Per Voxel"
                         command="SetUseOpacityPerVoxel"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Give the extinction as the opacity of one voxel at density 1
          (Voxel Opacity) instead of Extinction, as a scene file's
          clouds.opacity. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudOpacityPerVoxel"
                            label="Voxel Opacity"
                            command="SetOpacityPerVoxel"
                            number_of_elements="1"
                            default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With Opacity Per Voxel on: the opacity of one voxel (the grid's
          shortest spacing) at density 1; the extinction per meter is
          -ln(1 - opacity) / voxel. Default 0.8.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudReferenceLength"
                            label="Reference Length"
                            command="SetReferenceLength"
                            number_of_elements="1"
                            default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Length unit of Extinction and Steps, in world units.
          Default 0: the bounding-sphere radius of the grid. Scene files
          set it to the cloud radius, so a field of many clouds marches
          like one.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudColor"
                            label="Cloud Color"
                            command="SetCloudColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The cloud's albedo. Default white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudSkyColor"
                            label="Sky Color"
                            command="SetSkyColor"
                            number_of_elements="3"
                            default_values="0.62 0.72 0.86">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The ambient (sky) light color. Default (0.62, 0.72, 0.86).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudAmbient"
                            label="Ambient"
                            command="SetCloudAmbient"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>Ambient intensity (multiplies the sky color). Default 0.5.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CloudLightingMode"
                         label="Lighting"
                         command="SetLightingMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Density Drop" />
          <Entry value="1" text="Physically Based" />
        </EnumerationDomain>
        <Documentation>
          Density Drop (default): the drop of density toward the sun gives
          the lit fraction. Physically Based: Beer-Lambert light march, dual
          Henyey-Greenstein phase, multiple-scattering octaves, sky ambient.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloudLightSteps"
                         label="Light Steps"
                         command="SetLightSteps"
                         number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Physically Based: light-march steps toward the sun. Default 6.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudLightOffset"
                            label="Light Offset"
                            command="SetLightOffset"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0.000001" max="1" />
        <Documentation>
          Density Drop: distance toward the sun of the second density sample,
          as a fraction of the reference length. Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudShadowDensityRange"
                            label="Shadow Density Range"
                            command="SetShadowDensityRange"
                            number_of_elements="1"
                            default_values="0.25">
        <DoubleRangeDomain name="range" min="0.000001" max="1" />
        <Documentation>Density Drop: the density drop that counts as fully lit. Default 0.25.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudLightMarchLength"
                            label="Light March Length"
                            command="SetLightMarchLength"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.000001" max="4" />
        <Documentation>
          Physically Based: length of the light march toward the sun, as a
          fraction of the reference length. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudForwardG"
                            label="Forward Scattering"
                            command="SetForwardG"
                            number_of_elements="1"
                            default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="0.99" />
        <Documentation>Physically Based: Henyey-Greenstein asymmetry of the forward lobe. Default 0.7.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudBackwardG"
                            label="Backward Scattering"
                            command="SetBackwardG"
                            number_of_elements="1"
                            default_values="-0.3">
        <DoubleRangeDomain name="range" min="-0.99" max="0" />
        <Documentation>Physically Based: Henyey-Greenstein asymmetry of the backward lobe. Default -0.3.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CloudForwardWeight"
                            label="Forward Weight"
                            command="SetForwardWeight"
                            number_of_elements="1"
                            default_values="0.7">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Physically Based: weight of the forward lobe (the backward lobe has the rest). Default 0.7.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CloudScatterOctaves"
                         label="Scattering Octaves"
                         command="SetScatterOctaves"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="1" max="8" />
        <Documentation>Physically Based: octaves of multiple scattering. Default 4.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloudDithering"
                         label="Blue-Noise Dithering"
                         command="SetDithering"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Offset each ray's start by blue noise, so few steps look smooth.
          The pattern is the same at every render of an unchanged view.
          Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloudInteractiveReduction"
                         label="Interactive Cloud Resolution"
                         command="SetInteractiveReduction"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Full" />
          <Entry value="2" text="Half" />
          <Entry value="4" text="Quarter" />
        </EnumerationDomain>
        <Documentation>
          While the view renders interactively with LOD (camera moves past
          the LOD threshold), the clouds are marched at this fraction of the
          view's resolution and upsampled with the depth, instead of the
          outline; still renders are full resolution. Default Half.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CloudCastShadows"
                         label="Cast Shadows"
                         command="SetCastShadows"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          The cloud shadows the sunlight on every Stylized Surface of the view
          (Beer-Lambert transmittance toward the view's first directional
          light, from a shadow map rebuilt when the clouds or the sun change).
          Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CloudShadowStrength"
                            label="Shadow Strength"
                            command="SetShadowStrength"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>How much of the shadow reaches the surfaces: 0 none, 1 Beer-Lambert. The view's value: the one set last applies. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CloudShadowResolution"
                         label="Shadow Resolution"
                         command="SetShadowResolution"
                         number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="16" max="4096" />
        <Documentation>Shadow map texels along the longer side of the shadows' footprint. Default 256.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <!-- MiniBay Labels: text at the points of a polydata, as minibay render draws a scene's labels. -->
    <RepresentationProxy name="MiniBayLabelsRepresentation"
                         class="vtkMiniBayLabelsRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation>
        Draws each point of a polydata as a text label (vtkMiniBayLabels,
        the class minibay render draws a scene's labels with): Billboard
        text faces the viewer at the point and is hidden by what stands in
        front of it; Placed labels are an overlay, decluttered by the
        Priority Array (a label overlapping a higher one is left out).
        Both first drop the lower-priority label of two closer on the
        ground than the Declutter Distance, as minibay render declutters a
        transit scene's station names. minibay.scene.OpenScene shows a
        scene's labels with it.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1" />
      </InputProperty>
      <IntVectorProperty name="Visibility"
                         command="SetVisibility"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="LabelMode"
                         label="Label Mode"
                         command="SetMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Billboard" />
          <Entry value="1" text="Placed" />
        </EnumerationDomain>
        <Documentation>
          Billboard (default): one text per point, facing the viewer, at the
          point's depth. Placed: an overlay drawn over everything,
          decluttered by priority.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LabelArrayName"
                            label="Label Array"
                            command="SetLabelArrayName"
                            number_of_elements="1"
                            default_values="Label">
        <Documentation>The string point array with each point's text. Default Label.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PriorityArrayName"
                            label="Priority Array"
                            command="SetPriorityArrayName"
                            number_of_elements="1"
                            default_values="Priority">
        <Documentation>The numeric point array ordering labels that overlap (Placed) or lie closer than the Declutter Distance (higher wins; without it every label is equal). Default Priority.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="LabelDeclutterDistance"
                            label="Declutter Distance"
                            command="SetDeclutterDistance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e6" />
        <Documentation>
          Ground distance in metres (X and Y; Z does not count): of two
          labels closer than it, the one of lower priority is dropped, of
          equal priorities the later point (so without a Priority Array the
          points' order decides). A transit scene's stations.labelSpacing.
          Default 0: no label is dropped so.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LabelScreenDeclutter"
                         label="Screen Declutter"
                         command="SetScreenDeclutter"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Billboards only: of two labels whose text boxes overlap on the
          screen, the one of lower priority is not drawn (of equal priorities
          the later point), recomputed when the camera moves. A transit
          scene's station labels turn it on. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LabelFontSize"
                         label="Font Size"
                         command="SetFontSize"
                         number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="1" max="512" />
        <Documentation>Text height in pixels. Default 12.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LabelColor"
                            label="Color"
                            command="SetColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>The text color. Default white.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelOpacity"
                            label="Opacity"
                            command="SetOpacity"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The text opacity. Default 1.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LabelBold"
                         label="Bold"
                         command="SetBold"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="LabelItalic"
                         label="Italic"
                         command="SetItalic"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <IntVectorProperty name="LabelShadow"
                         label="Shadow"
                         command="SetShadow"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="LabelBackgroundColor"
                            label="Background Color"
                            command="SetBackgroundColor"
                            number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LabelBackgroundOpacity"
                            label="Background Opacity"
                            command="SetBackgroundOpacity"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The opacity of the box behind each text. Default 0 (none).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LabelJustification"
                         label="Justification"
                         command="SetJustification"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Left" />
          <Entry value="1" text="Center" />
          <Entry value="2" text="Right" />
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="LabelVerticalJustification"
                         label="Vertical Justification"
                         command="SetVerticalJustification"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Bottom" />
          <Entry value="1" text="Center" />
          <Entry value="2" text="Top" />
        </EnumerationDomain>
        <Documentation>Where the anchor point is on the text. Default Bottom: the text stands on its point.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <!-- MiniBay Scene: a scene file's multiblock drawn as minibay render draws it. -->
    <MiniBaySceneRepresentationProxy name="MiniBaySceneRepresentation"
                                     class="vtkMiniBaySceneRepresentation"
                                     processes="client|renderserver|dataserver">
      <Documentation>
        Draws the objects of a MiniBay scene file (the MiniBay Scene
        reader's multiblock) each as minibay render does, from the reader's
        scene description: surfaces as Stylized Surface with their style,
        material and coloring, cloud fields as Cloud Volume with the scene's
        cloud settings, labels as MiniBay Labels, and the map's attribution
        text. The first time it is shown in a render view it sets the view's
        camera, its one light (the sun) and gradient background from the
        scene, and turns the orientation axes and depth peeling off; the sun
        shines while the scene is visible, and Reset Camera returns to the
        scene's camera. File > Open a scene .json and Apply shows it (the
        reader's hint).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataObject" />
        </DataTypeDomain>
      </InputProperty>
      <IntVectorProperty name="Visibility"
                         command="SetVisibility"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <StringVectorProperty name="SceneDescription"
                            command="SetSceneDescription"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="never">
        <Documentation>
          The scene description (the reader's SceneDescription, JSON); the
          proxy copies it from its input before each push.
        </Documentation>
      </StringVectorProperty>
    </MiniBaySceneRepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds the MiniBay "Stylized Surface" representation.</Documentation>
      <RepresentationType subproxy="MiniBayStylizedRepresentation"
                          subtype="Surface"
                          text="Stylized Surface" />
      <SubProxy>
        <Proxy name="MiniBayStylizedRepresentation"
               proxygroup="representations"
               proxyname="MiniBayStylizedRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Stylized Surface">
            <Property name="SurfaceStyle" />
            <Property name="UseTerrainColors" />
            <Property name="CelThresholds" />
            <Property name="CelFactors" />
            <Property name="StyleEdgeThreshold" />
            <Property name="StyleEdgeWidth" />
            <Property name="StyleEdgeColor" />
            <Property name="OutlineRange" />
            <Property name="StyleOutlineColor" />
            <Property name="PixelSize" />
            <Property name="StyleCoincidentOffset" />
            <Property name="StyleHaze" />
            <Property name="StyleHazeDensity" />
            <Property name="StyleHazeColor" />
            <Property name="StyleHazeHeightFalloff" panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Stylized Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the MiniBay "Cloud Volume" representation.</Documentation>
      <RepresentationType subproxy="MiniBayCloudVolumeRepresentation"
                          text="Cloud Volume" />
      <SubProxy>
        <Proxy name="MiniBayCloudVolumeRepresentation"
               proxygroup="representations"
               proxyname="MiniBayCloudVolumeRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Cloud Volume">
            <Property name="CloudSteps" />
            <Property name="CloudMaximumNumberOfSteps" panel_visibility="advanced" />
            <Property name="CloudOpacityThreshold" panel_visibility="advanced" />
            <Property name="CloudBoundsShape" />
            <Property name="CloudExtinction" />
            <Property name="CloudUseOpacityPerVoxel" />
            <Property name="CloudOpacityPerVoxel" />
            <Property name="CloudReferenceLength" panel_visibility="advanced" />
            <Property name="CloudColor" />
            <Property name="CloudSkyColor" />
            <Property name="CloudAmbient" />
            <Property name="CloudLightingMode" />
            <Property name="CloudLightSteps" panel_visibility="advanced" />
            <Property name="CloudLightOffset" panel_visibility="advanced" />
            <Property name="CloudShadowDensityRange" panel_visibility="advanced" />
            <Property name="CloudLightMarchLength" panel_visibility="advanced" />
            <Property name="CloudForwardG" panel_visibility="advanced" />
            <Property name="CloudBackwardG" panel_visibility="advanced" />
            <Property name="CloudForwardWeight" panel_visibility="advanced" />
            <Property name="CloudScatterOctaves" panel_visibility="advanced" />
            <Property name="CloudDithering" />
            <Property name="CloudInteractiveReduction" />
            <Property name="CloudCastShadows" />
            <Property name="CloudShadowStrength" />
            <Property name="CloudShadowResolution" panel_visibility="advanced" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="Cloud Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
