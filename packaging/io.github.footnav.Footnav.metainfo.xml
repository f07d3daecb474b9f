<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metainfo (https://www.freedesktop.org/software/appstream/docs/).
     Checked in CI with appstreamcli validate (no network); see docs/packaging.md. -->
<component type="desktop-application">
  <id>io.github.footnav.Footnav</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>footnav</name>
  <summary>Ground station for foot-mounted inertial navigation</summary>
  <developer_name>footnav developers</developer_name>
  <description>
    <p>
      footnav turns the stream of a 9-axis IMU strapped to a shoe into a
      walked track on a floor plan, indoors where satellite positioning fails:
      live from the foot module's serial port, or replayed from a recorded walk.
    </p>
    <p>
      It implements the pipeline of the Optimal Enhanced Kalman Filter (OEKF)
      for pedestrian indoor positioning and compares its three estimators:
    </p>
    <ul>
      <li>sensor error analysis with Allan deviation and wavelet variance</li>
      <li>wavelet denoising, PI complementary attitude fusion and multi-condition zero-velocity detection</li>
      <li>strapdown INS, an error-state Kalman filter and the OEKF, with their errors against ground truth</li>
      <li>lossless recording from FNB1, text-line and OpenShoe/oblu modules, with reconnect on unplug</li>
      <li>a built-in virtual foot module for trying everything without hardware</li>
    </ul>
    <p>
      The package also holds footnav-cli for batch processing of many walks.
    </p>
  </description>
  <launchable type="desktop-id">io.github.footnav.Footnav.desktop</launchable>
  <url type="homepage">https://github.com/footnav/footnav</url>
  <url type="bugtracker">https://github.com/footnav/footnav/issues</url>
  <categories>
    <category>Science</category>
    <category>Geography</category>
  </categories>
  <keywords>
    <keyword>IMU</keyword>
    <keyword>Kalman filter</keyword>
    <keyword>ZUPT</keyword>
    <keyword>pedestrian dead reckoning</keyword>
    <keyword>indoor positioning</keyword>
  </keywords>
  <provides>
    <binary>footnav</binary>
    <binary>footnav-cli</binary>
    <mediatype>text/x-footnav-log</mediatype>
    <mediatype>application/x-footnav-raw</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: the window, the serial link and footnav-cli.</p>
      </description>
    </release>
  </releases>
</component>
