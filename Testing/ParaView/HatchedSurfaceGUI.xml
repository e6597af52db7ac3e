<?xml version="1.0" ?>
<!-- ParaView GUI test (RunGUI.cmake): gui_scene.py shows a sphere coloured by an array as
     a Surface; this script checks that the Hatched Surface panel settings are hidden, picks
     Hatched Surface in the representation menu of the toolbar, checks that the panel shows
     the hatching settings with their defaults, and compares the render view with the
     baseline. A missing menu entry, widget or wrong value stops the script (exit code 1);
     a failed comparison is reported and RunGUI.cmake fails on it. -->
<pqevents>
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcheck object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" property="currentText" arguments="Surface" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingMode/ComboBox" property="visible" arguments="false" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Hatched Surface" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqcheck object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" property="currentText" arguments="Hatched Surface" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingMode/ComboBox" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingMode/ComboBox" property="currentText" arguments="Stroke map" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingScreen/ComboBox" property="currentText" arguments="Lines" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingCoordinateMode/ComboBox" property="currentText" arguments="Object space" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingToneSource/ComboBox" property="currentText" arguments="Light" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/DisplayFrame/ProxyPanel/HatchingLightTone/ComboBox" property="currentText" arguments="Automatic" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" baseline="$PARAVIEW_TEST_BASELINE_DIR/ParaViewGUIHatchedSurface.png" width="300" height="300" threshold="10" />
</pqevents>
