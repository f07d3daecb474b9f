<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>ExportText</name>
    <message>
        <location filename="../app/export/geo_export.cpp" line="+81"/>
        <source>Could not write %1: %2.</source>
        <translation>Could not write %1: %2.</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>This walk has no anchor on the globe, so only local metres can be exported (the track CSV); set the floor plan&apos;s latitude, longitude and heading to export GeoJSON, GPX or KML.</source>
        <translation>This walk has no anchor on the globe, so only local metres can be exported (the track CSV); set the floor plan&apos;s latitude, longitude and heading to export GeoJSON, GPX or KML.</translation>
    </message>
    <message>
        <location line="+263"/>
        <source>There is no track to export yet: load or record a walk first.</source>
        <translation>There is no track to export yet: load or record a walk first.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not create the folder %1.</source>
        <translation>Could not create the folder %1.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Could not write %1: %2</source>
        <translation>Could not write %1: %2</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Wrote %n track file(s) in local metres to %1.</source>
        <translation>
            <numerusform>Wrote %n track file in local metres to %1.</numerusform>
            <numerusform>Wrote %n track files in local metres to %1.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Wrote %1 (%2).</source>
        <translation>Wrote %1 (%2).</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n point(s) without a finite position were left out.</source>
        <translation>
            <numerusform>%n point without a finite position was left out.</numerusform>
            <numerusform>%n points without a finite position were left out.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ImageText</name>
    <message>
        <location filename="../app/export/image_export.cpp" line="+45"/>
        <source>%1: choose a file name ending in .png or .svg.</source>
        <translation>%1: choose a file name ending in .png or .svg.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>There is nothing to export: the panel has no size.</source>
        <translation>There is nothing to export: the panel has no size.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The image of %1 x %2 pixels is too large to make.</source>
        <translation>The image of %1 x %2 pixels is too large to make.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: the PNG could not be encoded.</source>
        <translation>%1: the PNG could not be encoded.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Could not write %1: %2.</source>
        <translation>Could not write %1: %2.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1.</source>
        <translation>Saved %1.</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/connection_bar.cpp" line="+32"/>
        <source>%1 B</source>
        <translation>%1 B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 kB</source>
        <translation>%1 kB</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 MB</source>
        <translation>%1 MB</translation>
    </message>
</context>
<context>
    <name>ReportText</name>
    <message>
        <location filename="../app/export/report_pdf.cpp" line="+94"/>
        <source>footnav walk report</source>
        <translation>footnav walk report</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>generated %1</source>
        <translation>generated %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Log: %1</source>
        <translation>Log: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(unnamed)</source>
        <translation>(unnamed)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 samples</source>
        <translation>%1 samples</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>heading %1° from %2</source>
        <translation>heading %1° from %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>tracks aligned %1</source>
        <translation>tracks aligned %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>parameters: %1</source>
        <translation>parameters: %1</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>No track.</source>
        <translation>No track.</translation>
    </message>
    <message>
        <location line="+62"/>
        <source> (%1 m)</source>
        <translation> (%1 m)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 m  (grid %2 m)</source>
        <translation>%1 m  (grid %2 m)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>truth</source>
        <translation>truth</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>checkpoints</source>
        <translation>checkpoints</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Comparison of the filters (Table 4)</source>
        <translation>Comparison of the filters (Table 4)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No metrics for this walk.</source>
        <translation>No metrics for this walk.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>East</source>
        <translation>East</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>North</source>
        <translation>North</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 error range</source>
        <translation>%1 error range</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <location line="+8"/>
        <location line="+2"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+4"/>
        <location line="+6"/>
        <location line="+9"/>
        <location line="+2"/>
        <location line="+120"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="-153"/>
        <source>%1 RMSE</source>
        <translation>%1 RMSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 residual rate</source>
        <translation>%1 residual rate</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 confidence</source>
        <translation>%1 confidence</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>2D RMSE</source>
        <translation>2D RMSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>2D max</source>
        <translation>2D max</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CEP50</source>
        <translation>CEP50</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CEP95</source>
        <translation>CEP95</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Final error</source>
        <translation>Final error</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Final error / distance</source>
        <translation>Final error / distance</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mean to checkpoints</source>
        <translation>Mean to checkpoints</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Distance travelled</source>
        <translation>Distance travelled</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Final position (x, y)</source>
        <translation>Final position (x, y)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Errors are the track minus the truth interpolated at the track&apos;s times; residual rate is the normalised RMSE, confidence 100 − residual rate.</source>
        <translation>Errors are the track minus the truth interpolated at the track&apos;s times; residual rate is the normalised RMSE, confidence 100 − residual rate.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No timed truth: errors against the checkpoints where given.</source>
        <translation>No timed truth: errors against the checkpoints where given.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>East error</source>
        <translation>East error</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>North error</source>
        <translation>North error</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No timed reference: no error curve.</source>
        <translation>No timed reference: no error curve.</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Receiver and log</source>
        <translation>Receiver and log</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>lost samples</source>
        <translation>lost samples</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skipped rows</source>
        <translation>skipped rows</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stance intervals</source>
        <translation>stance intervals</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stationary fraction</source>
        <translation>stationary fraction</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>alignment (s)</source>
        <translation>alignment (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>processing (s)</source>
        <translation>processing (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no counters recorded</source>
        <translation>no counters recorded</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Parameters (footnav-config/1, the file footnav-cli --config reads)</source>
        <translation>Parameters (footnav-config/1, the file footnav-cli --config reads)</translation>
    </message>
    <message>
        <location line="+69"/>
        <location line="+22"/>
        <source>Could not write %1: %2.</source>
        <translation>Could not write %1: %2.</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>footnav walk report: %1</source>
        <translation>footnav walk report: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not start the PDF %1.</source>
        <translation>Could not start the PDF %1.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Saved the report %1.</source>
        <translation>Saved the report %1.</translation>
    </message>
</context>
<context>
    <name>WalkExportText</name>
    <message>
        <location filename="../app/export/walk_export.cpp" line="+28"/>
        <source>bytes received</source>
        <translation>bytes received</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>frames ok</source>
        <translation>frames ok</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CRC errors</source>
        <translation>CRC errors</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lost samples</source>
        <translation>lost samples</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rejected samples</source>
        <translation>rejected samples</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bad text lines</source>
        <translation>bad text lines</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bytes skipped</source>
        <translation>bytes skipped</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>There is no walk to export.</source>
        <translation>There is no walk to export.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Could not write %1.</source>
        <translation>Could not write %1.</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>Wrote %n file(s) to %1.</source>
        <translation>
            <numerusform>Wrote %n file to %1.</numerusform>
            <numerusform>Wrote %n files to %1.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>WidgetSvgText</name>
    <message>
        <location filename="../ui/widget_svg.cpp" line="+179"/>
        <source>There is nothing to export: the panel has no size.</source>
        <translation>There is nothing to export: the panel has no size.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>footnav %1</source>
        <translation>footnav %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not write %1: %2.</source>
        <translation>Could not write %1: %2.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1.</source>
        <translation>Saved %1.</translation>
    </message>
</context>
<context>
    <name>footnav::ParamTable</name>
    <message>
        <location filename="../nav/param_table.cpp" line="+111"/>
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time and gravity</source>
        <translation>Time and gravity</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity g</source>
        <translation>Gravity g</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+81"/>
        <location line="+27"/>
        <location line="+4"/>
        <location line="+29"/>
        <location line="+87"/>
        <location line="+125"/>
        <location line="+46"/>
        <location line="+8"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location line="-406"/>
        <source>Local gravity, the same value in the detector and the mechanization.</source>
        <translation>Local gravity, the same value in the detector and the mechanization.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Irregular step below</source>
        <translation>Irregular step below</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>× period</source>
        <translation>× period</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>A step shorter than this many nominal periods is counted as irregular.</source>
        <translation>A step shorter than this many nominal periods is counted as irregular.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Irregular step above</source>
        <translation>Irregular step above</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A step longer than this many nominal periods is counted as irregular (lost samples).</source>
        <translation>A step longer than this many nominal periods is counted as irregular (lost samples).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Longest integrated step</source>
        <translation>Longest integrated step</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+9"/>
        <location line="+14"/>
        <location line="+4"/>
        <location line="+25"/>
        <location line="+52"/>
        <location line="+12"/>
        <location line="+4"/>
        <location line="+5"/>
        <location line="+21"/>
        <location line="+4"/>
        <location line="+32"/>
        <location line="+147"/>
        <location line="+8"/>
        <location line="+8"/>
        <location line="+26"/>
        <location line="+4"/>
        <location line="+59"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="-433"/>
        <source>A longer step, short of a gap, is integrated as this long.</source>
        <translation>A longer step, short of a gap, is integrated as this long.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Regular sensor clock</source>
        <translation>Regular sensor clock</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Integrate whole periods of the sensor&apos;s clock behind the time stamps: jitter left out, lost samples kept.</source>
        <translation>Integrate whole periods of the sensor&apos;s clock behind the time stamps: jitter left out, lost samples kept.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Gap in the data</source>
        <translation>Gap in the data</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A longer step (lost rows, a reconnect) is never integrated: the estimators hold until the next stance and resume there.</source>
        <translation>A longer step (lost rows, a reconnect) is never integrated: the estimators hold until the next stance and resume there.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Gap speed uncertainty</source>
        <translation>Gap speed uncertainty</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+195"/>
        <location line="+16"/>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <location line="-210"/>
        <source>Walking-speed uncertainty that widens the position covariance over a gap.</source>
        <translation>Walking-speed uncertainty that widens the position covariance over a gap.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gap heading uncertainty</source>
        <translation>Gap heading uncertainty</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+13"/>
        <location line="+17"/>
        <location line="+17"/>
        <location line="+8"/>
        <location line="+39"/>
        <location line="+21"/>
        <location line="+45"/>
        <location line="+67"/>
        <location line="+4"/>
        <location line="+142"/>
        <location line="+8"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="-380"/>
        <source>Heading uncertainty gained per second of gap.</source>
        <translation>Heading uncertainty gained per second of gap.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Initial alignment</source>
        <translation>Initial alignment</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longest still interval</source>
        <translation>Longest still interval</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At most this much of the first still period is averaged for roll, pitch and bias.</source>
        <translation>At most this much of the first still period is averaged for roll, pitch and bias.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest still interval</source>
        <translation>Shortest still interval</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>With less stillness than this the walk starts moving without a full alignment.</source>
        <translation>With less stillness than this the walk starts moving without a full alignment.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion threshold</source>
        <translation>Motion threshold</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An angular rate above this ends the initial still period.</source>
        <translation>An angular rate above this ends the initial still period.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Initial gyro bias from stillness</source>
        <translation>Initial gyro bias from stillness</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Take the mean gyro reading of the still period as the initial gyro bias.</source>
        <translation>Take the mean gyro reading of the still period as the initial gyro bias.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Magnetic declination</source>
        <translation>Magnetic declination</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+173"/>
        <location line="+143"/>
        <location line="+8"/>
        <location line="+4"/>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <location line="-327"/>
        <source>Angle from true to magnetic north, east positive; turns magnetic heading into true.</source>
        <translation>Angle from true to magnetic north, east positive; turns magnetic heading into true.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quiet start test</source>
        <translation>Quiet start test</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+214"/>
        <location line="+35"/>
        <location line="+41"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location line="-289"/>
        <source>The still window ends where the rate leaves this many spreads of its first part (0: the whole window).</source>
        <translation>The still window ends where the rate leaves this many spreads of its first part (0: the whole window).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Quiet start floor</source>
        <translation>Quiet start floor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The quiet start test never fires below this rate deviation.</source>
        <translation>The quiet start test never fires below this rate deviation.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quiet start guard</source>
        <translation>Quiet start guard</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped before the first motion the quiet start test finds.</source>
        <translation>Dropped before the first motion the quiet start test finds.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude fusion</source>
        <translation>Attitude fusion</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Proportional gain Kp</source>
        <translation>Proportional gain Kp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mahony filter proportional gain, about 1 / time constant of the correction.</source>
        <translation>Mahony filter proportional gain, about 1 / time constant of the correction.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integral gain Ki</source>
        <translation>Integral gain Ki</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1/s²</source>
        <translation>1/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mahony filter integral gain: how fast the gyro bias estimate follows.</source>
        <translation>Mahony filter integral gain: how fast the gyro bias estimate follows.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integral clamp</source>
        <translation>Integral clamp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anti-windup limit of the integral (gyro bias) term.</source>
        <translation>Anti-windup limit of the integral (gyro bias) term.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer gate</source>
        <translation>Accelerometer gate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct from the accelerometer only while ||f| − g| is below this.</source>
        <translation>Correct from the accelerometer only while ||f| − g| is below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope gate</source>
        <translation>Gyroscope gate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>And only while the angular rate is below this.</source>
        <translation>And only while the angular rate is below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correct in stance only</source>
        <translation>Correct in stance only</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apply the accelerometer correction only when the detector says the foot is still.</source>
        <translation>Apply the accelerometer correction only when the detector says the foot is still.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use the magnetometer</source>
        <translation>Use the magnetometer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct yaw from the tilt-compensated magnetometer where the log has one.</source>
        <translation>Correct yaw from the tilt-compensated magnetometer where the log has one.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Magnetometer weight</source>
        <translation>Magnetometer weight</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight w_m of the magnetometer&apos;s yaw correction.</source>
        <translation>Weight w_m of the magnetometer&apos;s yaw correction.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Detector</source>
        <translation>Detector</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Which zero-velocity detector decides stance.</source>
        <translation>Which zero-velocity detector decides stance.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multi-condition (C1–C3)</source>
        <translation>Multi-condition (C1–C3)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SHOE (GLRT)</source>
        <translation>SHOE (GLRT)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multi-condition detector</source>
        <translation>Multi-condition detector</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|a| lower bound T_a,min</source>
        <translation>|a| lower bound T_a,min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C1: stance needs the specific force magnitude above this.</source>
        <translation>Condition C1: stance needs the specific force magnitude above this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>|a| upper bound T_a,max</source>
        <translation>|a| upper bound T_a,max</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C1: and below this.</source>
        <translation>Condition C1: and below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Variance window</source>
        <translation>Variance window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the centred window over which the |a| variance is taken.</source>
        <translation>Length of the centred window over which the |a| variance is taken.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>|a| variance threshold T_σa</source>
        <translation>|a| variance threshold T_σa</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(m/s²)²</source>
        <translation>(m/s²)²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C2: stance needs the windowed variance of |a| below this.</source>
        <translation>Condition C2: stance needs the windowed variance of |a| below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Angular rate threshold T_ω</source>
        <translation>Angular rate threshold T_ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C3: stance needs |ω| below this (0.87 rad/s = 50 deg/s).</source>
        <translation>Condition C3: stance needs |ω| below this (0.87 rad/s = 50 deg/s).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Median filter window</source>
        <translation>Median filter window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The binary stance decision is median-filtered over this long.</source>
        <translation>The binary stance decision is median-filtered over this long.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest stance</source>
        <translation>Shortest stance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stance runs shorter than this are dropped.</source>
        <translation>Stance runs shorter than this are dropped.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SHOE detector</source>
        <translation>SHOE detector</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SHOE window W</source>
        <translation>SHOE window W</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the window of the generalised likelihood ratio test.</source>
        <translation>Length of the window of the generalised likelihood ratio test.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE σ_a</source>
        <translation>SHOE σ_a</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accelerometer noise weight of the SHOE statistic.</source>
        <translation>Accelerometer noise weight of the SHOE statistic.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE σ_ω</source>
        <translation>SHOE σ_ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyroscope noise weight of the SHOE statistic (0.1 deg/s by default).</source>
        <translation>Gyroscope noise weight of the SHOE statistic (0.1 deg/s by default).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE threshold γ</source>
        <translation>SHOE threshold γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stance while the SHOE statistic stays below this.</source>
        <translation>Stance while the SHOE statistic stays below this.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adaptive threshold</source>
        <translation>Adaptive threshold</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adapt to the walk</source>
        <translation>Adapt to the walk</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale the thresholds by tau from the quietest window of the last stride.</source>
        <translation>Scale the thresholds by tau from the quietest window of the last stride.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Adaptation window</source>
        <translation>Adaptation window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Searched for the quietest window; at least one stride.</source>
        <translation>Searched for the quietest window; at least one stride.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quietest window</source>
        <translation>Quietest window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the quietest window whose level sets tau.</source>
        <translation>Length of the quietest window whose level sets tau.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Adaptation gain</source>
        <translation>Adaptation gain</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <location line="+12"/>
        <location line="+4"/>
        <source>×</source>
        <translation>×</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>tau = this times the quiet level (never below 1).</source>
        <translation>tau = this times the quiet level (never below 1).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest adapted tau</source>
        <translation>Largest adapted tau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The adapted thresholds never exceed this many times the fixed ones.</source>
        <translation>The adapted thresholds never exceed this many times the fixed ones.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stance watchdog</source>
        <translation>Stance watchdog</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raise tau while the foot walks without an accepted stance.</source>
        <translation>Raise tau while the foot walks without an accepted stance.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog after</source>
        <translation>Watchdog after</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>strides</source>
        <translation>strides</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stride periods without stance before the watchdog acts.</source>
        <translation>Stride periods without stance before the watchdog acts.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog boost</source>
        <translation>Watchdog boost</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Factor tau is raised by at each action.</source>
        <translation>Factor tau is raised by at each action.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog largest tau</source>
        <translation>Watchdog largest tau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The watchdog never raises tau above this.</source>
        <translation>The watchdog never raises tau above this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gait rate</source>
        <translation>Gait rate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak rate of the last window above which the foot is taken to be walking.</source>
        <translation>Peak rate of the last window above which the foot is taken to be walking.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest stance the watchdog seeks</source>
        <translation>Shortest stance the watchdog seeks</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After two watchdog actions without stance the windows shrink to find a flat this short (a run); 0 turns this off.</source>
        <translation>After two watchdog actions without stance the windows shrink to find a flat this short (a run); 0 turns this off.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>KF</source>
        <translation>KF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Process noise densities</source>
        <translation>Process noise densities</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Accelerometer noise σ_a</source>
        <translation>Accelerometer noise σ_a</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²/√Hz</source>
        <translation>m/s²/√Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White noise density of the specific force.</source>
        <translation>White noise density of the specific force.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope noise σ_g</source>
        <translation>Gyroscope noise σ_g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s/√Hz</source>
        <translation>rad/s/√Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White noise density of the angular rate.</source>
        <translation>White noise density of the angular rate.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer bias walk σ_ba</source>
        <translation>Accelerometer bias walk σ_ba</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²/√s</source>
        <translation>m/s²/√s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random-walk density of the accelerometer bias.</source>
        <translation>Random-walk density of the accelerometer bias.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope bias walk σ_bg</source>
        <translation>Gyroscope bias walk σ_bg</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s/√s</source>
        <translation>rad/s/√s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random-walk density of the gyroscope bias.</source>
        <translation>Random-walk density of the gyroscope bias.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Initial uncertainty (standard deviations)</source>
        <translation>Initial uncertainty (standard deviations)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Position</source>
        <translation>Position</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+27"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Initial position uncertainty.</source>
        <translation>Initial position uncertainty.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Velocity</source>
        <translation>Velocity</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Initial velocity uncertainty.</source>
        <translation>Initial velocity uncertainty.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial roll, pitch and yaw uncertainty.</source>
        <translation>Initial roll, pitch and yaw uncertainty.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer bias</source>
        <translation>Accelerometer bias</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial accelerometer bias uncertainty.</source>
        <translation>Initial accelerometer bias uncertainty.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope bias</source>
        <translation>Gyroscope bias</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg/s</source>
        <translation>deg/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial gyroscope bias uncertainty.</source>
        <translation>Initial gyroscope bias uncertainty.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measurements</source>
        <translation>Measurements</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zero-velocity noise σ_zv</source>
        <translation>Zero-velocity noise σ_zv</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the zero-velocity measurement in stance.</source>
        <translation>Standard deviation of the zero-velocity measurement in stance.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Position hold in stance</source>
        <translation>Position hold in stance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a pseudo-measurement that the foot does not move during a stance.</source>
        <translation>Add a pseudo-measurement that the foot does not move during a stance.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Position hold noise</source>
        <translation>Position hold noise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the position hold pseudo-measurement.</source>
        <translation>Standard deviation of the position hold pseudo-measurement.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading as consider state</source>
        <translation>Heading as consider state</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zero-velocity updates leave yaw and the vertical gyro bias alone (Schmidt).</source>
        <translation>Zero-velocity updates leave yaw and the vertical gyro bias alone (Schmidt).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate update</source>
        <translation>Zero angular-rate update</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In stance, also measure that the angular rate is zero (observes the gyro bias).</source>
        <translation>In stance, also measure that the angular rate is zero (observes the gyro bias).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate noise</source>
        <translation>Zero angular-rate noise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the zero angular-rate measurement.</source>
        <translation>Standard deviation of the zero angular-rate measurement.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate gate</source>
        <translation>Zero angular-rate gate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only while the bias-corrected rate is below this (the foot not turning); 0 always.</source>
        <translation>Only while the bias-corrected rate is below this (the foot not turning); 0 always.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate updates</source>
        <translation>Zero angular-rate updates</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accepted samples are averaged into this many updates a second; 0 updates at each.</source>
        <translation>Accepted samples are averaged into this many updates a second; 0 updates at each.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Innovation clip</source>
        <translation>Innovation clip</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limit |v_i| to this many sqrt(S_ii); 0 turns clipping off (the paper&apos;s KF).</source>
        <translation>Limit |v_i| to this many sqrt(S_ii); 0 turns clipping off (the paper&apos;s KF).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>OEKF</source>
        <translation>OEKF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive measurement noise (Sage-Husa)</source>
        <translation>Adaptive measurement noise (Sage-Husa)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Estimate R (Sage-Husa)</source>
        <translation>Estimate R (Sage-Husa)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimate the zero-velocity noise R from the innovations.</source>
        <translation>Estimate the zero-velocity noise R from the innovations.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Forgetting factor b</source>
        <translation>Forgetting factor b</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forgetting factor of the weights d_k; closer to 1 remembers longer.</source>
        <translation>Forgetting factor of the weights d_k; closer to 1 remembers longer.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>R lower clamp</source>
        <translation>R lower clamp</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>(m/s)²</source>
        <translation>(m/s)²</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>The estimated R diagonal never goes below this.</source>
        <translation>The estimated R diagonal never goes below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>R upper clamp</source>
        <translation>R upper clamp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The estimated R diagonal never goes above this.</source>
        <translation>The estimated R diagonal never goes above this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Updates skipped per stance</source>
        <translation>Updates skipped per stance</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>updates</source>
        <translation>updates</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first updates of each stance are not used to estimate R.</source>
        <translation>The first updates of each stance are not used to estimate R.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Outlier test</source>
        <translation>Outlier test</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Innovation orthogonality test with an activation weight per component.</source>
        <translation>Innovation orthogonality test with an activation weight per component.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Weight acts on R</source>
        <translation>Weight acts on R</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On: R_ii / f_i² with the optimal gain; off: the gain is scaled (a Huber limiter).</source>
        <translation>On: R_ii / f_i² with the optimal gain; off: the gain is scaled (a Huber limiter).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gate κ</source>
        <translation>Gate κ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Outlier gate in standard deviations: ε_i = (κ² − 1) G_i.</source>
        <translation>Outlier gate in standard deviations: ε_i = (κ² − 1) G_i.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Divergence test and strong tracking</source>
        <translation>Divergence test and strong tracking</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Divergence test</source>
        <translation>Divergence test</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Covariance matching test; on divergence the covariance is faded.</source>
        <translation>Covariance matching test; on divergence the covariance is faded.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reserve coefficient λ</source>
        <translation>Reserve coefficient λ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Divergence when vᵀv &gt; λ tr(S); must lie between (κ² + 2)/3 and κ² to fire.</source>
        <translation>Divergence when vᵀv &gt; λ tr(S); must lie between (κ² + 2)/3 and κ² to fire.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Forgetting factor ρ</source>
        <translation>Forgetting factor ρ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Forgetting of the innovation covariance V_k.</source>
        <translation>Forgetting of the innovation covariance V_k.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Softening factor β</source>
        <translation>Softening factor β</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Softening factor of the fading factor; larger fades less.</source>
        <translation>Softening factor of the fading factor; larger fades less.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fading factor cap μ_max</source>
        <translation>Fading factor cap μ_max</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The fading factor never exceeds this.</source>
        <translation>The fading factor never exceeds this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fade velocity only</source>
        <translation>Fade velocity only</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fade the velocity block only; off fades position, velocity, roll and pitch.</source>
        <translation>Fade the velocity block only; off fades position, velocity, roll and pitch.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trust the measurement on divergence</source>
        <translation>Trust the measurement on divergence</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On divergence use the unclipped innovation (all weights 1).</source>
        <translation>On divergence use the unclipped innovation (all weights 1).</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Slide test</source>
        <translation>Slide test</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A foot sliding in stance: innovations that point one way while the IMU sees the foot accelerate. The OEKF then rolls back and coasts on the INS.</source>
        <translation>A foot sliding in stance: innovations that point one way while the IMU sees the foot accelerate. The OEKF then rolls back and coasts on the INS.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Test window</source>
        <translation>Test window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The innovations of this long a window are summed and tested together.</source>
        <translation>The innovations of this long a window are summed and tested together.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Slide threshold</source>
        <translation>Slide threshold</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The window&apos;s sum, in its standard deviations, that makes a slide.</source>
        <translation>The window&apos;s sum, in its standard deviations, that makes a slide.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Longest coast</source>
        <translation>Longest coast</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After coasting this long the zero-velocity updates resume.</source>
        <translation>After coasting this long the zero-velocity updates resume.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Acceleration of a moving foot</source>
        <translation>Acceleration of a moving foot</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Horizontal acceleration above this shows the foot moving.</source>
        <translation>Horizontal acceleration above this shows the foot moving.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Slide refractory time</source>
        <translation>Slide refractory time</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No second slide is called within this time of one (a slide is rare).</source>
        <translation>No second slide is called within this time of one (a slide is rare).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Magnetometer</source>
        <translation>Magnetometer</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading aiding</source>
        <translation>Heading aiding</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct KF and OEKF heading from the magnetometer in stance (only with a magnetometer).</source>
        <translation>Correct KF and OEKF heading from the magnetometer in stance (only with a magnetometer).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Heading noise</source>
        <translation>Heading noise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the magnetic heading measurement.</source>
        <translation>Standard deviation of the magnetic heading measurement.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Field magnitude tolerance</source>
        <translation>Field magnitude tolerance</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>× reference</source>
        <translation>× reference</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse readings whose |m| differs from the reference by more than this fraction.</source>
        <translation>Refuse readings whose |m| differs from the reference by more than this fraction.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Dip tolerance</source>
        <translation>Dip tolerance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse readings whose dip angle differs from the reference by more than this.</source>
        <translation>Refuse readings whose dip angle differs from the reference by more than this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading innovation gate</source>
        <translation>Heading innovation gate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse heading corrections larger than this.</source>
        <translation>Refuse heading corrections larger than this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stance before aiding</source>
        <translation>Stance before aiding</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aid only after the stance has lasted this long.</source>
        <translation>Aid only after the stance has lasted this long.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading recovery after</source>
        <translation>Heading recovery after</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>When every heading for this long (and at least 10) was refused by the innovation gate, the filter&apos;s own heading is taken to be lost and the next one is taken (0: never).</source>
        <translation>When every heading for this long (and at least 10) was refused by the innovation gate, the filter&apos;s own heading is taken to be lost and the next one is taken (0: never).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Prefilter</source>
        <translation>Prefilter</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Impulse rejection</source>
        <translation>Impulse rejection</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reject impulses</source>
        <translation>Reject impulses</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A single sample between two still ones that stands off their mean is a glitch; it is replaced by that mean.</source>
        <translation>A single sample between two still ones that stands off their mean is a glitch; it is replaced by that mean.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Still: | |a| − g | below</source>
        <translation>Still: | |a| − g | below</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A neighbour is still when its specific force is this close to g.</source>
        <translation>A neighbour is still when its specific force is this close to g.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Still: |ω| below</source>
        <translation>Still: |ω| below</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>And its angular rate below this.</source>
        <translation>And its angular rate below this.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer impulse above</source>
        <translation>Accelerometer impulse above</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A sample this far from its neighbours&apos; mean is an impulse.</source>
        <translation>A sample this far from its neighbours&apos; mean is an impulse.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope impulse above</source>
        <translation>Gyroscope impulse above</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Or with an angular rate this far from theirs.</source>
        <translation>Or with an angular rate this far from theirs.</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Wavelet denoising</source>
        <translation>Wavelet denoising</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Denoise accelerometer and gyroscope before the pipeline (off by default).</source>
        <translation>Denoise accelerometer and gyroscope before the pipeline (off by default).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Wavelet</source>
        <translation>Wavelet</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Daubechies or symlet filter of the transform.</source>
        <translation>Daubechies or symlet filter of the transform.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Decomposition level J</source>
        <translation>Decomposition level J</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>levels</source>
        <translation>levels</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of wavelet levels; 3 or fewer for walking data.</source>
        <translation>Number of wavelet levels; 3 or fewer for walking data.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Threshold rule</source>
        <translation>Threshold rule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the detail-coefficient threshold is chosen.</source>
        <translation>How the detail-coefficient threshold is chosen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rigrsure (Stein&apos;s unbiased risk)</source>
        <translation>rigrsure (Stein&apos;s unbiased risk)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>heursure (heuristic SURE)</source>
        <translation>heursure (heuristic SURE)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sqtwolog (universal)</source>
        <translation>sqtwolog (universal)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>minimaxi (minimax)</source>
        <translation>minimaxi (minimax)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Soft thresholding</source>
        <translation>Soft thresholding</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shrink coefficients towards zero (soft) instead of cutting them (hard).</source>
        <translation>Shrink coefficients towards zero (soft) instead of cutting them (hard).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise scaling</source>
        <translation>Noise scaling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the threshold is scaled by the noise level.</source>
        <translation>How the threshold is scaled by the noise level.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>one (no scaling)</source>
        <translation>one (no scaling)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sln (first-level noise)</source>
        <translation>sln (first-level noise)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mln (level-dependent noise)</source>
        <translation>mln (level-dependent noise)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Live block length</source>
        <translation>Live block length</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sliding block of the live variant; sets its delay.</source>
        <translation>Sliding block of the live variant; sets its delay.</translation>
    </message>
</context>
<context>
    <name>footnav::app::Worker</name>
    <message>
        <location filename="../app/worker.cpp" line="+204"/>
        <source>Reading</source>
        <translation>Reading</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1: %2</source>
        <translation>Could not open %1: %2</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1 holds no samples.</source>
        <translation>%1 holds no samples.</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Processing</source>
        <translation>Processing</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1: %2.</source>
        <translation>%1: %2.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 (%2): %3 samples, %4 s (read in %5 s, processed in %6 s)</source>
        <translation>%1 (%2): %3 samples, %4 s (read in %5 s, processed in %6 s)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: processing cancelled</source>
        <translation>%1: processing cancelled</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>There is no walk to re-run.</source>
        <translation>There is no walk to re-run.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Re-running</source>
        <translation>Re-running</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-run done.</source>
        <translation>Re-run done.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Re-run cancelled.</source>
        <translation>Re-run cancelled.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The demo&apos;s virtual module speaks FNB1 and x-IMU3, not OpenShoe: it streams FNB1.</source>
        <translation>The demo&apos;s virtual module speaks FNB1 and x-IMU3, not OpenShoe: it streams FNB1.</translation>
    </message>
    <message>
        <location line="+218"/>
        <source>Bad data on the link: %1 CRC errors, %2 unparsable lines, %3 rejected samples so far. Check the baud rate and the encoding.</source>
        <translation>Bad data on the link: %1 CRC errors, %2 unparsable lines, %3 rejected samples so far. Check the baud rate and the encoding.</translation>
    </message>
    <message numerus="yes">
        <location line="+37"/>
        <source>%n gap(s) in the data (%1 s in all, longest %2 s): nothing was integrated across them; each track breaks there and resumes at the next stance.</source>
        <translation>
            <numerusform>%n gap in the data (%1 s in all, longest %2 s): nothing was integrated across them; each track breaks there and resumes at the next stance.</numerusform>
            <numerusform>%n gaps in the data (%1 s in all, longest %2 s): nothing was integrated across them; each track breaks there and resumes at the next stance.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Stance watchdog: the foot walked without an accepted stance for more than 1.5 strides; the detector threshold was raised (%n time(s) so far, longest stretch without stance %1 s).</source>
        <translation>
            <numerusform>Stance watchdog: the foot walked without an accepted stance for more than 1.5 strides; the detector threshold was raised (%n time so far, longest stretch without stance %1 s).</numerusform>
            <numerusform>Stance watchdog: the foot walked without an accepted stance for more than 1.5 strides; the detector threshold was raised (%n times so far, longest stretch without stance %1 s).</numerusform>
        </translation>
    </message>
    <message>
        <location line="+58"/>
        <source>The walk&apos;s store is full: %1 samples or records were not kept (the window holds at most %2 samples; record long sessions with footnav-cli record).</source>
        <translation>The walk&apos;s store is full: %1 samples or records were not kept (the window holds at most %2 samples; record long sessions with footnav-cli record).</translation>
    </message>
</context>
<context>
    <name>footnav::link::SerialSource</name>
    <message>
        <location filename="../app/link/serial_source.cpp" line="+110"/>
        <source>The port %1 does not exist: is the module plugged in and switched on?</source>
        <translation>The port %1 does not exist: is the module plugged in and switched on?</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The port %1 is busy: another program has it open (close it, or another footnav window).</source>
        <translation>The port %1 is busy: another program has it open (close it, or another footnav window).</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Permission denied on %1. On Linux, add yourself to the &apos;dialout&apos; group (sudo usermod -aG dialout $USER), then log out and in again.</source>
        <translation>Permission denied on %1. On Linux, add yourself to the &apos;dialout&apos; group (sudo usermod -aG dialout $USER), then log out and in again.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot open the port %1: %2.</source>
        <translation>Cannot open the port %1: %2.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>(none)</source>
        <translation>(none)</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Connected to %1 at %2 baud.</source>
        <translation>Connected to %1 at %2 baud.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Closed %1.</source>
        <translation>Closed %1.</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Error on %1: %2.</source>
        <translation>Error on %1: %2.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up. Waiting for it to come back.</source>
        <translation>Lost the connection to %1: the cable was unplugged or the module hung up. Waiting for it to come back.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up.</source>
        <translation>Lost the connection to %1: the cable was unplugged or the module hung up.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up (%2). Waiting for it to come back.</source>
        <translation>Lost the connection to %1: the cable was unplugged or the module hung up (%2). Waiting for it to come back.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up (%2).</source>
        <translation>Lost the connection to %1: the cable was unplugged or the module hung up (%2).</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Reconnected to %1.</source>
        <translation>Reconnected to %1.</translation>
    </message>
</context>
<context>
    <name>footnav::link::VirtualModuleSource</name>
    <message>
        <location filename="../app/link/virtual_module.cpp" line="+420"/>
        <source>virtual module (%1, %2 Hz)</source>
        <translation>virtual module (%1, %2 Hz)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The virtual module has no samples to send.</source>
        <translation>The virtual module has no samples to send.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Connected to the %1.</source>
        <translation>Connected to the %1.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Closed the virtual module.</source>
        <translation>Closed the virtual module.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The virtual module was unplugged (injected fault).</source>
        <translation>The virtual module was unplugged (injected fault).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The virtual module is back (injected fault ended).</source>
        <translation>The virtual module is back (injected fault ended).</translation>
    </message>
</context>
<context>
    <name>footnav::ui::AttitudeIndicator</name>
    <message>
        <location filename="../ui/attitude_indicator.cpp" line="+39"/>
        <source>roll %1°  pitch %2°</source>
        <translation>roll %1°  pitch %2°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no attitude yet</source>
        <translation>no attitude yet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>hdg %1°  yaw %2°</source>
        <translation>hdg %1°  yaw %2°</translation>
    </message>
</context>
<context>
    <name>footnav::ui::AttitudePanel</name>
    <message>
        <location filename="../ui/attitude_panel.cpp" line="+17"/>
        <source>Attitude of:</source>
        <translation>Attitude of:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude fusion</source>
        <translation>Attitude fusion</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Raw measurement</source>
        <translation>Raw measurement</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overlay the raw attitude: roll and pitch from the accelerometer, yaw from the tilt-compensated magnetometer</source>
        <translation>Overlay the raw attitude: roll and pitch from the accelerometer, yaw from the tilt-compensated magnetometer</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Roll, pitch, yaw</source>
        <translation>Roll, pitch, yaw</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll</source>
        <translation>roll</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch</source>
        <translation>pitch</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yaw</source>
        <translation>yaw</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>raw %1</source>
        <translation>raw %1</translation>
    </message>
</context>
<context>
    <name>footnav::ui::Banner</name>
    <message>
        <location filename="../ui/banner.cpp" line="+37"/>
        <source>Reconnect</source>
        <translation>Reconnect</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss</source>
        <translation>Dismiss</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>  (×%1)</source>
        <translation>  (×%1)</translation>
    </message>
    <message>
        <location line="+36"/>
        <source> Everything received so far is kept.</source>
        <translation> Everything received so far is kept.</translation>
    </message>
</context>
<context>
    <name>footnav::ui::ConnectionBar</name>
    <message>
        <location filename="../ui/connection_bar.cpp" line="+104"/>
        <source>Connection</source>
        <translation>Connection</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> Source </source>
        <translation> Source </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a port or a path, e.g. /dev/footmodule</source>
        <translation>a port or a path, e.g. /dev/footmodule</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The built-in virtual foot module, a serial port (the list follows hot-plug, with the /dev/serial/by-id names), or any path typed in: a pseudo-terminal or a udev symlink</source>
        <translation>The built-in virtual foot module, a serial port (the list follows hot-plug, with the /dev/serial/by-id names), or any path typed in: a pseudo-terminal or a udev symlink</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>  Baud </source>
        <translation>  Baud </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>  Encoding </source>
        <translation>  Encoding </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Auto</source>
        <translation>Auto</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Binary FNB1</source>
        <translation>Binary FNB1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Text lines</source>
        <translation>Text lines</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x-IMU3</source>
        <translation>x-IMU3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OpenShoe</source>
        <translation>OpenShoe</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OpenShoe, lossless</source>
        <translation>OpenShoe, lossless</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the module speaks: FNB1 binary or text lines (Auto tells them, and an x-IMU3, by the stream), the x-IMU3 forced, or OpenShoe / oblu (told to start on connect; lossless: every package is acknowledged)</source>
        <translation>How the module speaks: FNB1 binary or text lines (Auto tells them, and an x-IMU3, by the stream), the x-IMU3 forced, or OpenShoe / oblu (told to start on connect; lossless: every package is acknowledged)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Commands</source>
        <translation>Commands</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ask for the device info</source>
        <translation>Ask for the device info</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Start streaming at the module&apos;s rate (stop on disconnect)</source>
        <translation>Start streaming at the module&apos;s rate (stop on disconnect)</translation>
    </message>
    <message>
        <location line="-11"/>
        <location line="+164"/>
        <source>Connect</source>
        <translation>Connect</translation>
    </message>
    <message>
        <location line="-168"/>
        <source>Commands the window sends an FNB1 module on every connect, and the link settings</source>
        <translation>Commands the window sends an FNB1 module on every connect, and the link settings</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Link settings…</source>
        <translation>Link settings…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Record the live link: samples as a footnav CSV log and the raw bytes</source>
        <translation>Record the live link: samples as a footnav CSV log and the raw bytes</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Start streaming at %1 Hz (stop on disconnect)</source>
        <translation>Start streaming at %1 Hz (stop on disconnect)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Demo: virtual module (office)</source>
        <translation>Demo: virtual module (office)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 (→ %2)</source>
        <translation>%1 (→ %2)</translation>
    </message>
    <message>
        <location line="-30"/>
        <location line="+164"/>
        <source>Disconnect</source>
        <translation>Disconnect</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;span style=&apos;color:#C62828&apos;&gt;●&lt;/span&gt; REC %1:%2  %3</source>
        <translation>&lt;span style=&apos;color:#C62828&apos;&gt;●&lt;/span&gt; REC %1:%2  %3</translation>
    </message>
    <message numerus="yes">
        <location line="+14"/>
        <source>  &lt;span style=&apos;color:#C62828&apos;&gt;%n sample(s) clipped&lt;/span&gt;</source>
        <translation>
            <numerusform>  &lt;span style=&apos;color:#C62828&apos;&gt;%n sample clipped&lt;/span&gt;</numerusform>
            <numerusform>  &lt;span style=&apos;color:#C62828&apos;&gt;%n samples clipped&lt;/span&gt;</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The accelerometer reached its range (x-IMU3: 24 g, 16 g before 2020): a clipped heel strike makes the track drift.</source>
        <translation>The accelerometer reached its range (x-IMU3: 24 g, 16 g before 2020): a clipped heel strike makes the track drift.</translation>
    </message>
</context>
<context>
    <name>footnav::ui::ErrorsPanel</name>
    <message>
        <location filename="../ui/errors_panel.cpp" line="+47"/>
        <source>East error</source>
        <translation>East error</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+1"/>
        <source>m</source>
        <translation>m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>North error</source>
        <translation>North error</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>no truth: errors over time need a timed reference</source>
        <translation>no truth: errors over time need a timed reference</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>OEKF internals: weights f and fading μ (left), √R in mm/s (right)</source>
        <translation>OEKF internals: weights f and fading μ (left), √R in mm/s (right)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>f x</source>
        <translation>f x</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>f y</source>
        <translation>f y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>f z</source>
        <translation>f z</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>μ fading</source>
        <translation>μ fading</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>√R x</source>
        <translation>√R x</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no OEKF updates yet</source>
        <translation>no OEKF updates yet</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>E min, max (m)</source>
        <translation>E min, max (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E RMSE (m)</source>
        <translation>E RMSE (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E resid. / conf. (%)</source>
        <translation>E resid. / conf. (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N min, max (m)</source>
        <translation>N min, max (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N RMSE (m)</source>
        <translation>N RMSE (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N resid. / conf. (%)</source>
        <translation>N resid. / conf. (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>2-D RMSE (m)</source>
        <translation>2-D RMSE (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CEP50 (m)</source>
        <translation>CEP50 (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CEP95 (m)</source>
        <translation>CEP95 (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Final (m, % dist.)</source>
        <translation>Final (m, % dist.)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Distance (m)</source>
        <translation>Distance (m)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Table 4 of the seed paper, recomputed (docs/algorithms.md 11.1, 11.2)</source>
        <translation>Table 4 of the seed paper, recomputed (docs/algorithms.md 11.1, 11.2)</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Reference: truth (errors = track − truth at the same time)</source>
        <translation>Reference: truth (errors = track − truth at the same time)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reference: checkpoints (final error and distance to each checkpoint)</source>
        <translation>Reference: checkpoints (final error and distance to each checkpoint)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No reference loaded: only the distance walked is known</source>
        <translation>No reference loaded: only the distance walked is known</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; tracks rotated so their first metre matches the truth</source>
        <translation>; tracks rotated so their first metre matches the truth</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The truth has moved less than %1 m along this axis so far: the residual rate (error over the truth&apos;s spread) is not meaningful yet.</source>
        <translation>The truth has moved less than %1 m along this axis so far: the residual rate (error over the truth&apos;s spread) is not meaningful yet.</translation>
    </message>
</context>
<context>
    <name>footnav::ui::FloorPlanPanel</name>
    <message>
        <location filename="../ui/floor_plan_panel.cpp" line="+114"/>
        <source>Show the %1 track</source>
        <translation>Show the %1 track</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Truth</source>
        <translation>Truth</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Footfalls</source>
        <translation>Footfalls</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the floor-plan image</source>
        <translation>Show the floor-plan image</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow</source>
        <translation>Follow</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep the current position in the centre</source>
        <translation>Keep the current position in the centre</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>Fit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole walk (double-click the plan does the same)</source>
        <translation>Show the whole walk (double-click the plan does the same)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss before</source>
        <translation>Dismiss before</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hide the faint tracks of the run before the last Apply</source>
        <translation>Hide the faint tracks of the run before the last Apply</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Map</source>
        <translation>Map</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the map estimator&apos;s track (held on the plan by its walls)</source>
        <translation>Show the map estimator&apos;s track (held on the plan by its walls)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Walls</source>
        <translation>Walls</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the walls the map estimator uses (plan pixels darker than the threshold)</source>
        <translation>Show the walls the map estimator uses (plan pixels darker than the threshold)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>below </source>
        <translation>below </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wall threshold: plan pixels with a grey level below this are walls</source>
        <translation>Wall threshold: plan pixels with a grey level below this are walls</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set start</source>
        <translation>Set start</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Press where the walk starts on the plan and drag its walking direction (Escape cancels)</source>
        <translation>Press where the walk starts on the plan and drag its walking direction (Escape cancels)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>map: waiting for the first stride</source>
        <translation>map: waiting for the first stride</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>map %1  ±%2 m  %3/%4 particles</source>
        <translation>map %1  ±%2 m  %3/%4 particles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(smoothed)</source>
        <translation>(smoothed)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(live)</source>
        <translation>(live)</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>  lost %n×</source>
        <translation>
            <numerusform>  lost %n×</numerusform>
            <numerusform>  lost %n×</numerusform>
        </translation>
    </message>
    <message>
        <location line="+24"/>
        <source>OEKF  x %1  y %2 m  yaw %3°</source>
        <translation>OEKF  x %1  y %2 m  yaw %3°</translation>
    </message>
</context>
<context>
    <name>footnav::ui::FloorPlanView</name>
    <message>
        <location filename="../ui/floor_plan_view.cpp" line="+63"/>
        <source>Drag to pan, wheel to zoom, double-click to fit, click a track to move the cursor</source>
        <translation>Drag to pan, wheel to zoom, double-click to fit, click a track to move the cursor</translation>
    </message>
    <message>
        <location line="+439"/>
        <source>start %1°</source>
        <translation>start %1°</translation>
    </message>
    <message>
        <location line="+215"/>
        <source>%1 (%2 m)</source>
        <translation>%1 (%2 m)</translation>
    </message>
    <message>
        <location line="+131"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>x %1 m   y %2 m</source>
        <translation>x %1 m   y %2 m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>waiting for the first epochs…</source>
        <translation>waiting for the first epochs…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no walk: open a file or connect</source>
        <translation>no walk: open a file or connect</translation>
    </message>
</context>
<context>
    <name>footnav::ui::LaneStrip</name>
    <message>
        <location filename="../ui/zupt_panel.cpp" line="+25"/>
        <source>raw</source>
        <translation>raw</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stance</source>
        <translation>stance</translation>
    </message>
</context>
<context>
    <name>footnav::ui::LinkSettingsDialog</name>
    <message>
        <location filename="../ui/link_settings_dialog.cpp" line="+23"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Leave as it is</source>
        <translation>Leave as it is</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Link settings</source>
        <translation>Link settings</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The module&apos;s default</source>
        <translation>The module&apos;s default</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The rate of the FNB1 start command the Commands menu sends on connect (footnav-cli --start-rate)</source>
        <translation>The rate of the FNB1 start command the Commands menu sends on connect (footnav-cli --start-rate)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FNB1 start rate:</source>
        <translation>FNB1 start rate:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>x-IMU3: the inertial rate to set on connect (--ximu3-rate)</source>
        <translation>x-IMU3: the inertial rate to set on connect (--ximu3-rate)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 inertial rate:</source>
        <translation>x-IMU3 inertial rate:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: the magnetometer rate to set on connect (--ximu3-mag-rate)</source>
        <translation>x-IMU3: the magnetometer rate to set on connect (--ximu3-mag-rate)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 magnetometer rate:</source>
        <translation>x-IMU3 magnetometer rate:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Binary</source>
        <translation>Binary</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ASCII</source>
        <translation>ASCII</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x-IMU3: the data messages to ask for (--ximu3-form)</source>
        <translation>x-IMU3: the data messages to ask for (--ximu3-form)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 data messages:</source>
        <translation>x-IMU3 data messages:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Only identify the device; change none of its settings</source>
        <translation>Only identify the device; change none of its settings</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: --ximu3-keep-settings</source>
        <translation>x-IMU3: --ximu3-keep-settings</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 settings:</source>
        <translation>x-IMU3 settings:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 g</source>
        <translation>%1 g</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: the accelerometer&apos;s range, for the clipping count (--accel-range; 16 g on units made before 2020)</source>
        <translation>x-IMU3: the accelerometer&apos;s range, for the clipping count (--accel-range; 16 g on units made before 2020)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x-IMU3 accelerometer range:</source>
        <translation>x-IMU3 accelerometer range:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Applies at the next connect.</source>
        <translation>Applies at the next connect.</translation>
    </message>
</context>
<context>
    <name>footnav::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+125"/>
        <location line="+882"/>
        <source>Messages</source>
        <translation>Messages</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Raw sensors</source>
        <translation>Raw sensors</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Attitude</source>
        <translation>Attitude</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ZUPT detector</source>
        <translation>ZUPT detector</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Floor plan</source>
        <translation>Floor plan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Errors and OEKF internals</source>
        <translation>Errors and OEKF internals</translation>
    </message>
    <message>
        <location line="-761"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open walk…</source>
        <translation>&amp;Open walk…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;recent</source>
        <translation>Open &amp;recent</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start the &amp;demo</source>
        <translation>Start the &amp;demo</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rena&amp;me the last recording…</source>
        <translation>Rena&amp;me the last recording…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rename the recording</source>
        <translation>Rename the recording</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Settings…</source>
        <translation>&amp;Settings…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dismiss the &quot;before&quot; tracks</source>
        <translation>Dismiss the &quot;before&quot; tracks</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Reset layout</source>
        <translation>&amp;Reset layout</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Playback</source>
        <translation>&amp;Playback</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause</source>
        <translation>Play / pause</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Follow the newest sample</source>
        <translation>Follow the newest sample</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About footnav</source>
        <translation>&amp;About footnav</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About footnav</source>
        <translation>About footnav</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;footnav&lt;/b&gt; %1&lt;br&gt;Ground station for foot-mounted inertial navigation: INS, KF and OEKF side by side.</source>
        <translation>&lt;b&gt;footnav&lt;/b&gt; %1&lt;br&gt;Ground station for foot-mounted inertial navigation: INS, KF and OEKF side by side.</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>Recorded to %1. File ▸ Rename the last recording… gives it another name.</source>
        <translation>Recorded to %1. File ▸ Rename the last recording… gives it another name.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot record: the folder %1 cannot be made.</source>
        <translation>Cannot record: the folder %1 cannot be made.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Recording to %1 (and its raw bytes beside it); rename it once stopped.</source>
        <translation>Recording to %1 (and its raw bytes beside it); rename it once stopped.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>There is no finished recording to rename (stop the recording first).</source>
        <translation>There is no finished recording to rename (stop the recording first).</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Not renamed: %1 exists already.</source>
        <translation>Not renamed: %1 exists already.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Could not rename %1 to %2.</source>
        <translation>Could not rename %1 to %2.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The log is now %1, but its raw capture %2 could not be renamed.</source>
        <translation>The log is now %1, but its raw capture %2 could not be renamed.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The recording is now %1</source>
        <translation>The recording is now %1</translation>
    </message>
    <message>
        <location line="+181"/>
        <source>Unsaved checkpoints</source>
        <translation>Unsaved checkpoints</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n checkpoint(s) placed on the plan are not saved. Save them before quitting?</source>
        <translation>
            <numerusform>%n checkpoint placed on the plan are not saved. Save them before quitting?</numerusform>
            <numerusform>%n checkpoints placed on the plan are not saved. Save them before quitting?</numerusform>
        </translation>
    </message>
    <message>
        <location line="+78"/>
        <source>open a floor plan (File ▸ Open floor plan…), then in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of its origin</source>
        <translation>open a floor plan (File ▸ Open floor plan…), then in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of its origin</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of the plan&apos;s origin</source>
        <translation>in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of the plan&apos;s origin</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 needs the plan&apos;s place on the globe, and there is none: %2. The track CSV needs no anchor.</source>
        <translation>%1 needs the plan&apos;s place on the globe, and there is none: %2. The track CSV needs no anchor.</translation>
    </message>
    <message>
        <location line="+246"/>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample rate measured over the last second (module clock for files)</source>
        <translation>Sample rate measured over the last second (module clock for files)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples received or loaded</source>
        <translation>Samples received or loaded</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples lost on the link (sequence gaps) or in the log (time gaps)</source>
        <translation>Samples lost on the link (sequence gaps) or in the log (time gaps)</translation>
    </message>
    <message>
        <location line="-354"/>
        <location line="+355"/>
        <source>Frames whose CRC failed, and text lines that did not parse</source>
        <translation>Frames whose CRC failed, and text lines that did not parse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share of epochs in stance (last 10 s live, whole walk on replay)</source>
        <translation>Share of epochs in stance (last 10 s live, whole walk on replay)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <location line="+270"/>
        <source>, saved beside %1</source>
        <translation>, saved beside %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Start x %1 m, y %2 m, heading %3°%4</source>
        <translation>Start x %1 m, y %2 m, heading %3°%4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Start set; the map estimator needs a calibrated floor plan (File ▸ Open floor plan, Calibrate floor plan).</source>
        <translation>Start set; the map estimator needs a calibrated floor plan (File ▸ Open floor plan, Calibrate floor plan).</translation>
    </message>
    <message numerus="yes">
        <location line="+27"/>
        <source>Map estimator: the walk was lost (every particle&apos;s step crossed a wall) and the particles were re-initialised around the last estimate; %n time(s) so far, the last at %1 s. Check the start pose and the wall threshold.</source>
        <translation>
            <numerusform>Map estimator: the walk was lost (every particle&apos;s step crossed a wall) and the particles were re-initialised around the last estimate; %n time so far, the last at %1 s. Check the start pose and the wall threshold.</numerusform>
            <numerusform>Map estimator: the walk was lost (every particle&apos;s step crossed a wall) and the particles were re-initialised around the last estimate; %n times so far, the last at %1 s. Check the start pose and the wall threshold.</numerusform>
        </translation>
    </message>
    <message>
        <location line="-967"/>
        <source>no walk</source>
        <translation>no walk</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>footnav — %1</source>
        <translation>footnav — %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open a walk</source>
        <translation>Open a walk</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Walk logs (*.csv *.txt *.fnraw *.raw *.bin);;All files (*)</source>
        <translation>Walk logs (*.csv *.txt *.fnraw *.raw *.bin);;All files (*)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Reading %p%</source>
        <translation>Reading %p%</translation>
    </message>
    <message>
        <location line="-126"/>
        <source>footnav walk log (*.csv)</source>
        <translation>footnav walk log (*.csv)</translation>
    </message>
    <message>
        <location line="+281"/>
        <source>%1 %p%</source>
        <translation>%1 %p%</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>No source</source>
        <translation>No source</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>● Connected: %1</source>
        <translation>● Connected: %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>○ Not connected: %1</source>
        <translation>○ Not connected: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Replay: %1</source>
        <translation>Replay: %1</translation>
    </message>
    <message>
        <location line="-315"/>
        <location line="+318"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location line="-317"/>
        <location line="+318"/>
        <source>%1 samples</source>
        <translation>%1 samples</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>lost %1</source>
        <translation>lost %1</translation>
    </message>
    <message>
        <location line="-320"/>
        <location line="+321"/>
        <source>CRC errors %1</source>
        <translation>CRC errors %1</translation>
    </message>
    <message>
        <location line="-320"/>
        <location line="+326"/>
        <source>stance %1 %</source>
        <translation>stance %1 %</translation>
    </message>
    <message numerus="yes">
        <location line="-328"/>
        <location line="+319"/>
        <source>lost %1, %n gap(s) held</source>
        <translation>
            <numerusform>lost %1, %n gap held</numerusform>
            <numerusform>lost %1, %n gaps held</numerusform>
        </translation>
    </message>
    <message>
        <location line="+71"/>
        <source>&amp;Export</source>
        <translation>&amp;Export</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks (CSV)…</source>
        <translation>Tracks (CSV)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>GeoJSON…</source>
        <translation>GeoJSON…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>GPX…</source>
        <translation>GPX…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>KML…</source>
        <translation>KML…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Report (PDF)…</source>
        <translation>Report (PDF)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the report</source>
        <translation>Save the report</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF document (*.pdf)</source>
        <translation>PDF document (*.pdf)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Paper figures (Figures 8-17, Tables 2-4)…</source>
        <translation>Paper figures (Figures 8-17, Tables 2-4)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Folder for the paper figures</source>
        <translation>Folder for the paper figures</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Screenshot of the window…</source>
        <translation>Screenshot of the window…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the window</source>
        <translation>the window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Screenshot of panel</source>
        <translation>Screenshot of panel</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Folder for the track files</source>
        <translation>Folder for the track files</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export the tracks</source>
        <translation>Export the tracks</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 files (*.%2)</source>
        <translation>%1 files (*.%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save a screenshot of %1</source>
        <translation>Save a screenshot of %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG image (*.png);;SVG drawing (*.svg)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exporting…</source>
        <translation>Exporting…</translation>
    </message>
    <message>
        <location line="-51"/>
        <location line="+66"/>
        <location line="+15"/>
        <location line="+20"/>
        <source>There is no walk to export.</source>
        <translation>There is no walk to export.</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>Wrote %n paper figure(s) and table(s) to %1</source>
        <translation>
            <numerusform>Wrote %n paper figure and table to %1</numerusform>
            <numerusform>Wrote %n paper figures and tables to %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; not made: see README.txt</source>
        <translation>; not made: see README.txt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper figures not made: %1</source>
        <translation>Paper figures not made: %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The saved parameters could not be read (%1); the defaults are used.</source>
        <translation>The saved parameters could not be read (%1); the defaults are used.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Parameters saved; they apply to the next walk.</source>
        <translation>Parameters saved; they apply to the next walk.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-running %p%</source>
        <translation>Re-running %p%</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>Open &amp;floor plan…</source>
        <translation>Open &amp;floor plan…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a floor plan</source>
        <translation>Open a floor plan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Floor plans (*.png *.jpg *.jpeg *.svg);;All files (*)</source>
        <translation>Floor plans (*.png *.jpg *.jpeg *.svg);;All files (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Calibrate floor plan…</source>
        <translation>&amp;Calibrate floor plan…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check&amp;points</source>
        <translation>Check&amp;points</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open…</source>
        <translation>Open…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open checkpoints</source>
        <translation>Open checkpoints</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Checkpoints (*.csv);;All files (*)</source>
        <translation>Checkpoints (*.csv);;All files (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save…</source>
        <translation>Save…</translation>
    </message>
    <message>
        <location line="-353"/>
        <location line="+354"/>
        <source>Save checkpoints</source>
        <translation>Save checkpoints</translation>
    </message>
    <message>
        <location line="-353"/>
        <location line="+354"/>
        <source>Checkpoints (*.csv)</source>
        <translation>Checkpoints (*.csv)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Ctrl+click on the plan adds one, Ctrl+Shift+click removes one</source>
        <translation>Ctrl+click on the plan adds one, Ctrl+Shift+click removes one</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not read the floor plan %1 (PNG, JPEG or SVG).</source>
        <translation>Could not read the floor plan %1 (PNG, JPEG or SVG).</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The plan is not calibrated: shown at 1 px = 1 cm. Use File ▸ Calibrate floor plan.</source>
        <translation>The plan is not calibrated: shown at 1 px = 1 cm. Use File ▸ Calibrate floor plan.</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Open a floor plan first (File ▸ Open floor plan).</source>
        <translation>Open a floor plan first (File ▸ Open floor plan).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibrate %1</source>
        <translation>Calibrate %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Plan scale %1 m/px</source>
        <translation>Plan scale %1 m/px</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>%n checkpoint(s) from %1</source>
        <translation>
            <numerusform>%n checkpoint from %1</numerusform>
            <numerusform>%n checkpoints from %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Checkpoints saved to %1</source>
        <translation>Checkpoints saved to %1</translation>
    </message>
</context>
<context>
    <name>footnav::ui::PlanCalibrationDialog</name>
    <message>
        <location filename="../ui/plan_calibration.cpp" line="+95"/>
        <source>unknown key &apos;%1&apos; in the plan calibration</source>
        <translation>unknown key &apos;%1&apos; in the plan calibration</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&apos;format&apos; must be &quot;%1&quot;</source>
        <translation>&apos;format&apos; must be &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;metres_per_pixel&apos; must be a number of at least 0</source>
        <translation>&apos;metres_per_pixel&apos; must be a number of at least 0</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;origin_px&apos; must be two numbers [x, y]</source>
        <translation>&apos;origin_px&apos; must be two numbers [x, y]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;rotation_deg&apos; must be a number</source>
        <translation>&apos;rotation_deg&apos; must be a number</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;image_size&apos; must be two numbers [width, height]</source>
        <translation>&apos;image_size&apos; must be two numbers [width, height]</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unknown key &apos;anchor.%1&apos; in the plan calibration</source>
        <translation>unknown key &apos;anchor.%1&apos; in the plan calibration</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&apos;anchor&apos; needs latitude_deg in [-90, 90] and longitude_deg in [-180, 180]</source>
        <translation>&apos;anchor&apos; needs latitude_deg in [-90, 90] and longitude_deg in [-180, 180]</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Could not save the calibration to %1: %2</source>
        <translation>Could not save the calibration to %1: %2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: cannot read (%2)</source>
        <translation>%1: cannot read (%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: not a JSON object (%2)</source>
        <translation>%1: not a JSON object (%2)</translation>
    </message>
    <message>
        <location line="+109"/>
        <source>Could not save the checkpoints to %1: %2</source>
        <translation>Could not save the checkpoints to %1: %2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Calibrate floor plan</source>
        <translation>Calibrate floor plan</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Click two points whose real distance you know, type the distance and press Apply scale. Right-click to put the origin (local 0, 0).</source>
        <translation>Click two points whose real distance you know, type the distance and press Apply scale. Right-click to put the origin (local 0, 0).</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+59"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="-54"/>
        <source> deg</source>
        <translation> deg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Apply scale</source>
        <translation>Apply scale</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Distance between the two points:</source>
        <translation>Distance between the two points:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rotation of the image&apos;s x axis from east:</source>
        <translation>Rotation of the image&apos;s x axis from east:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Origin (local 0, 0) in the image:</source>
        <translation>Origin (local 0, 0) in the image:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Anchor on the globe (for GeoJSON, GPX, KML)</source>
        <translation>Anchor on the globe (for GeoJSON, GPX, KML)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source> ° N</source>
        <translation> ° N</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> ° E</source>
        <translation> ° E</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Direction of the plan&apos;s local +y axis, degrees clockwise from true north.</source>
        <translation>Direction of the plan&apos;s local +y axis, degrees clockwise from true north.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Latitude of the origin:</source>
        <translation>Latitude of the origin:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longitude of the origin:</source>
        <translation>Longitude of the origin:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading of +y from true north:</source>
        <translation>Heading of +y from true north:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ellipsoidal height:</source>
        <translation>Ellipsoidal height:</translation>
    </message>
    <message>
        <location line="+131"/>
        <source>Type the latitude and longitude of the origin: the anchor is saved once they are set (0 N, 0 E counts as not set).</source>
        <translation>Type the latitude and longitude of the origin: the anchor is saved once they are set (0 N, 0 E counts as not set).</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Click point %1 of 2.</source>
        <translation>Click point %1 of 2.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The points are %1 px apart.</source>
        <translation>The points are %1 px apart.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scale: %1 m/px (%2 px/m).</source>
        <translation>Scale: %1 m/px (%2 px/m).</translation>
    </message>
</context>
<context>
    <name>footnav::ui::RawPanel</name>
    <message>
        <location filename="../ui/raw_panel.cpp" line="+16"/>
        <source>Live window:</source>
        <translation>Live window:</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How much of the live stream the time plots show</source>
        <translation>How much of the live stream the time plots show</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Denoised</source>
        <translation>Denoised</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overlay the wavelet-denoised accelerometer and gyroscope (the prefilter&apos;s settings)</source>
        <translation>Overlay the wavelet-denoised accelerometer and gyroscope (the prefilter&apos;s settings)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Wavelet-denoised accelerometer and gyroscope overlaid</source>
        <translation>Wavelet-denoised accelerometer and gyroscope overlaid</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not denoised: %1</source>
        <translation>Not denoised: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Accelerometer</source>
        <translation>Accelerometer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Gyroscope</source>
        <translation>Gyroscope</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Magnetometer</source>
        <translation>Magnetometer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>µT</source>
        <translation>µT</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1 denoised</source>
        <translation>%1 denoised</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>no magnetometer in this walk</source>
        <translation>no magnetometer in this walk</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>t %1 s  a %2 %3 %4  ω %5 %6 %7</source>
        <translation>t %1 s  a %2 %3 %4  ω %5 %6 %7</translation>
    </message>
</context>
<context>
    <name>footnav::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings_dialog.cpp" line="+145"/>
        <source>on</source>
        <translation>on</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>off</source>
        <translation>off</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1
Default: %2 %3
Profile key: %4</source>
        <translation>%1
Default: %2 %3
Profile key: %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Allowed: %1 %2</source>
        <translation>Allowed: %1 %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>default: %1</source>
        <translation>default: %1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Settings</source>
        <translation>Settings</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Language:</source>
        <translation>Language:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System</source>
        <translation>System</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The window&apos;s language; takes effect when applied.</source>
        <translation>The window&apos;s language; takes effect when applied.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reset to defaults</source>
        <translation>Reset to defaults</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load profile…</source>
        <translation>Load profile…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save profile…</source>
        <translation>Save profile…</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>%1 = %2 is not a finite number: not applied, %1 stays %3.</source>
        <translation>%1 = %2 is not a finite number: not applied, %1 stays %3.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 = %2 is below %3 %4: not applied, %1 stays %5.</source>
        <translation>%1 = %2 is below %3 %4: not applied, %1 stays %5.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 = %2 is outside %3..%4 %5: not applied, %1 stays %6.</source>
        <translation>%1 = %2 is outside %3..%4 %5: not applied, %1 stays %6.</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>The profile was not loaded: %1</source>
        <translation>The profile was not loaded: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The profile was not saved: %1</source>
        <translation>The profile was not saved: %1</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+4"/>
        <source>Load profile</source>
        <translation>Load profile</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>footnav profiles (*.json);;All files (*)</source>
        <translation>footnav profiles (*.json);;All files (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+5"/>
        <source>Save profile</source>
        <translation>Save profile</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>footnav profiles (*.json)</source>
        <translation>footnav profiles (*.json)</translation>
    </message>
</context>
<context>
    <name>footnav::ui::TimelineBar</name>
    <message>
        <location filename="../ui/timeline_bar.cpp" line="+72"/>
        <source>Timeline</source>
        <translation>Timeline</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause the replay (Space)</source>
        <translation>Play / pause the replay (Space)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Replay speed; Max shows the whole walk at once</source>
        <translation>Replay speed; Max shows the whole walk at once</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scrub through the walk</source>
        <translation>Scrub through the walk</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>● Live</source>
        <translation>● Live</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow the newest sample</source>
        <translation>Follow the newest sample</translation>
    </message>
    <message>
        <location line="-5"/>
        <location line="+47"/>
        <source>%1 / %2 s</source>
        <translation>%1 / %2 s</translation>
    </message>
</context>
<context>
    <name>footnav::ui::ZuptPanel</name>
    <message>
        <location filename="../ui/zupt_panel.cpp" line="+85"/>
        <source>Stance: –</source>
        <translation>Stance: –</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>⚠ Almost no stance detected: is the module on the foot? Are the thresholds right?</source>
        <translation>⚠ Almost no stance detected: is the module on the foot? Are the thresholds right?</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>|a| specific force</source>
        <translation>|a| specific force</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|a|</source>
        <translation>|a|</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>|ω| and variance of |a|</source>
        <translation>|ω| and variance of |a|</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s</source>
        <translation>rad/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>|ω|</source>
        <translation>|ω|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(m/s²)²</source>
        <translation>(m/s²)²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ²|a|</source>
        <translation>σ²|a|</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>adapted T ω</source>
        <translation>adapted T ω</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Detector</source>
        <translation>Detector</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Velocity of:</source>
        <translation>Velocity of:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Velocity (ZUPT-corrected), stance shaded</source>
        <translation>Velocity (ZUPT-corrected), stance shaded</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>east</source>
        <translation>east</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>north</source>
        <translation>north</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>up</source>
        <translation>up</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ground speed</source>
        <translation>ground speed</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Velocity</source>
        <translation>Velocity</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>T a,min %1</source>
        <translation>T a,min %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>T a,max %1</source>
        <translation>T a,max %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T ω %1</source>
        <translation>T ω %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>T σa %1</source>
        <translation>T σa %1</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Stance: %1 %</source>
        <translation>Stance: %1 %</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../ui/main.cpp" line="+75"/>
        <source>Ground station for foot-mounted inertial navigation.</source>
        <translation>Ground station for foot-mounted inertial navigation.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Walk log or raw capture to open.</source>
        <translation>Walk log or raw capture to open.</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Open on the built-in demo.</source>
        <translation>Open on the built-in demo.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Connect to a serial port.</source>
        <translation>Connect to a serial port.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Baud rate for --connect.</source>
        <translation>Baud rate for --connect.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open this floor plan first (its calibration beside it); the map estimator runs on it.</source>
        <translation>Open this floor plan first (its calibration beside it); the map estimator runs on it.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save a screenshot of the window.</source>
        <translation>Save a screenshot of the window.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Seconds before the screenshot (default 5).</source>
        <translation>Seconds before the screenshot (default 5).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quit after this many seconds.</source>
        <translation>Quit after this many seconds.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Process FILE as the window does, write its exports (track CSVs, zupt.csv, metrics.json, report.pdf) to DIR and quit; no display needed.</source>
        <translation>Process FILE as the window does, write its exports (track CSVs, zupt.csv, metrics.json, report.pdf) to DIR and quit; no display needed.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>With --export: the truth file.</source>
        <translation>With --export: the truth file.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>With --export: the checkpoint file.</source>
        <translation>With --export: the checkpoint file.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>With --export: parameters (JSON) instead of the saved ones.</source>
        <translation>With --export: parameters (JSON) instead of the saved ones.</translation>
    </message>
</context>
</TS>
