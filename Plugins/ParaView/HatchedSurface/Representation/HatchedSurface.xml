<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- The Surface representation drawn by vtkHatchingPolyDataMapper. -->
    <RepresentationProxy name="HatchedSurfaceRepresentation"
      class="vtkHatchedSurfaceRepresentation"
      processes="client|dataserver|renderserver"
      base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        Pen-and-ink hatching of the surface (vtkHatching): the light, or a point
        array, sets how much ink a stroke pattern leaves.
      </Documentation>

      <IntVectorProperty name="HatchingMode" command="SetHatchingMode"
        number_of_elements="1" default_values="1" label="Hatching Mode">
        <EnumerationDomain name="enum">
          <Entry text="Halftone screen" value="0" />
          <Entry text="Stroke map" value="1" />
        </EnumerationDomain>
        <Documentation>Halftone screen (strokes thicken as the light falls off) or a
          stroke map (more layers of strokes appear).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HatchingScreen" command="SetHatchingScreen"
        number_of_elements="1" default_values="0" label="Screen">
        <EnumerationDomain name="enum">
          <Entry text="Lines" value="0" />
          <Entry text="Dots" value="1" />
          <Entry text="Cross-hatching" value="2" />
        </EnumerationDomain>
        <Documentation>The halftone screen (Halftone mode).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HatchingThreshold" command="SetHatchingThreshold"
        number_of_elements="1" default_values="0" label="Threshold"
        panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Calibrated" value="0" />
          <Entry text="Seed" value="1" />
          <Entry text="Antialiased" value="2" />
        </EnumerationDomain>
      </IntVectorProperty>

      <IntVectorProperty name="HatchingCoordinateMode" command="SetHatchingCoordinateMode"
        number_of_elements="1" default_values="2" label="Stroke Coordinates">
        <EnumerationDomain name="enum">
          <Entry text="Texture coordinates" value="0" />
          <Entry text="Screen space" value="1" />
          <Entry text="Object space" value="2" />
        </EnumerationDomain>
        <Documentation>Where the pattern lives: the mesh's texture coordinates
          (without them, curvature-aligned coordinates computed once per piece), the
          paper (pixels), or the model (triplanar; continuous across pieces and
          ranks).</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="HatchingStrokeScale" command="SetHatchingStrokeScale"
        number_of_elements="1" default_values="1" label="Stroke Scale">
        <DoubleRangeDomain name="range" min="0.001" max="1000" />
      </DoubleVectorProperty>

      <DoubleVectorProperty name="HatchingSharpness" command="SetHatchingSharpness"
        number_of_elements="1" default_values="4" label="Sharpness">
        <DoubleRangeDomain name="range" min="1" max="64" />
      </DoubleVectorProperty>

      <DoubleVectorProperty name="HatchingAngle" command="SetHatchingAngle"
        number_of_elements="1" default_values="0" label="Stroke Angle">
        <DoubleRangeDomain name="range" min="-180" max="180" />
      </DoubleVectorProperty>

      <DoubleVectorProperty name="HatchingObjectUnit" command="SetHatchingObjectUnit"
        number_of_elements="1" default_values="0" label="Object Unit"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Object-space unit in model coordinates; 0: the diagonal of the
          whole data set (all ranks) / 512.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="HatchingReduceOverRanks" command="SetHatchingReduceOverRanks"
        number_of_elements="1" default_values="1" label="Same Strokes On All Ranks"
        panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Scale object-space strokes and data tones by the whole data set
          (all ranks). Off: by each rank's piece (strokes break at piece borders; for
          comparisons).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HatchingToneSource" command="SetHatchingToneSource"
        number_of_elements="1" default_values="0" label="Tone From">
        <EnumerationDomain name="enum">
          <Entry text="Light" value="0" />
          <Entry text="Data" value="1" />
          <Entry text="Data and light" value="2" />
        </EnumerationDomain>
      </IntVectorProperty>

      <IntVectorProperty name="HatchingLightTone" command="SetHatchingLightTone"
        number_of_elements="1" default_values="0" label="Light Tone">
        <EnumerationDomain name="enum">
          <Entry text="Automatic" value="0" />
          <Entry text="Lit colour" value="1" />
          <Entry text="Light only" value="2" />
        </EnumerationDomain>
        <Documentation>What the light's tone is taken from. Light only: the lights on a
          white material (the shape, as an illustrator shades; the colour map does not
          darken the ink). Lit colour: the luminance of the coloured, lit surface.
          Automatic: light only for a surface coloured by an array or a colour with a
          hue, the lit colour for a white or grey one.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="HatchingToneArray" command="SetHatchingToneArray"
        number_of_elements="5" element_types="0 0 0 0 2" label="Tone Array"
        default_values="0 0 0 0 ">
        <ArrayListDomain name="array_list" attribute_type="Scalars"
          input_domain_name="input_array_point">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array whose global range maps to paper (low) .. ink
          (high) when the tone comes from data.</Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="HatchingInkColor" command="SetHatchingInkColor"
        number_of_elements="3" default_values="0 0 0" label="Ink Color">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
      </DoubleVectorProperty>

      <DoubleVectorProperty name="HatchingPaperColor" command="SetHatchingPaperColor"
        number_of_elements="3" default_values="1 1 1" label="Paper Color">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
      </DoubleVectorProperty>

    </RepresentationProxy>

    <!-- "Hatched Surface" in the Representation menu of GeometryRepresentation -->
    <Extension name="GeometryRepresentation">
      <RepresentationType subproxy="HatchedSurfaceRepresentation"
        subtype="Surface" text="Hatched Surface" />
      <SubProxy>
        <Proxy name="HatchedSurfaceRepresentation"
          proxygroup="representations" proxyname="HatchedSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hatching">
            <Property name="HatchingMode" />
            <Property name="HatchingScreen" />
            <Property name="HatchingCoordinateMode" />
            <Property name="HatchingStrokeScale" />
            <Property name="HatchingSharpness" />
            <Property name="HatchingAngle" />
            <Property name="HatchingToneSource" />
            <Property name="HatchingLightTone" />
            <Property name="HatchingToneArray" />
            <Property name="HatchingInkColor" />
            <Property name="HatchingPaperColor" />
            <Property name="HatchingThreshold" />
            <Property name="HatchingObjectUnit" />
            <Property name="HatchingReduceOverRanks" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Hatched Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <!-- "Hatched Surface" in the Representation menu of UnstructuredGridRepresentation -->
    <Extension name="UnstructuredGridRepresentation">
      <RepresentationType subproxy="HatchedSurfaceRepresentation"
        subtype="Surface" text="Hatched Surface" />
      <SubProxy>
        <Proxy name="HatchedSurfaceRepresentation"
          proxygroup="representations" proxyname="HatchedSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hatching">
            <Property name="HatchingMode" />
            <Property name="HatchingScreen" />
            <Property name="HatchingCoordinateMode" />
            <Property name="HatchingStrokeScale" />
            <Property name="HatchingSharpness" />
            <Property name="HatchingAngle" />
            <Property name="HatchingToneSource" />
            <Property name="HatchingToneArray" />
            <Property name="HatchingInkColor" />
            <Property name="HatchingPaperColor" />
            <Property name="HatchingThreshold" />
            <Property name="HatchingObjectUnit" />
            <Property name="HatchingReduceOverRanks" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Hatched Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <!-- "Hatched Surface" in the Representation menu of StructuredGridRepresentation -->
    <Extension name="StructuredGridRepresentation">
      <RepresentationType subproxy="HatchedSurfaceRepresentation"
        subtype="Surface" text="Hatched Surface" />
      <SubProxy>
        <Proxy name="HatchedSurfaceRepresentation"
          proxygroup="representations" proxyname="HatchedSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hatching">
            <Property name="HatchingMode" />
            <Property name="HatchingScreen" />
            <Property name="HatchingCoordinateMode" />
            <Property name="HatchingStrokeScale" />
            <Property name="HatchingSharpness" />
            <Property name="HatchingAngle" />
            <Property name="HatchingToneSource" />
            <Property name="HatchingToneArray" />
            <Property name="HatchingInkColor" />
            <Property name="HatchingPaperColor" />
            <Property name="HatchingThreshold" />
            <Property name="HatchingObjectUnit" />
            <Property name="HatchingReduceOverRanks" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Hatched Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <!-- "Hatched Surface" in the Representation menu of UniformGridRepresentation -->
    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="HatchedSurfaceRepresentation"
        subtype="Surface" text="Hatched Surface" />
      <SubProxy>
        <Proxy name="HatchedSurfaceRepresentation"
          proxygroup="representations" proxyname="HatchedSurfaceRepresentation" />
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Hatching">
            <Property name="HatchingMode" />
            <Property name="HatchingScreen" />
            <Property name="HatchingCoordinateMode" />
            <Property name="HatchingStrokeScale" />
            <Property name="HatchingSharpness" />
            <Property name="HatchingAngle" />
            <Property name="HatchingToneSource" />
            <Property name="HatchingToneArray" />
            <Property name="HatchingInkColor" />
            <Property name="HatchingPaperColor" />
            <Property name="HatchingThreshold" />
            <Property name="HatchingObjectUnit" />
            <Property name="HatchingReduceOverRanks" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Hatched Surface" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
  <ProxyGroup name="exporters">
    <!-- The view's hatched strokes as SVG or PDF paths (vtkHatchingVectorExporter). -->
    <RenderViewExporterProxy name="HatchedVectorExporter"
      class="vtkHatchedSurfaceVectorExporter"
      label="Hatched strokes as vectors">
      <Documentation>
        Writes the render view's hatched surfaces as SVG or PDF, every stroke a filled
        path, from the view as it is shown; what is not hatched as a raster.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
        number_of_elements="1">
        <Documentation>The file to write: .svg or .pdf.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DPI" command="SetDPI" number_of_elements="1"
        default_values="72">
        <DoubleRangeDomain name="range" min="10" max="10000" />
        <Documentation>Resolution of the PDF page: the view's pixels at this many dots
          per inch.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ExporterFactory extensions="svg pdf" />
      </Hints>
    </RenderViewExporterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
