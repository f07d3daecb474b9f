<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>ExportText</name>
    <message>
        <location filename="../app/export/geo_export.cpp" line="+81"/>
        <source>Could not write %1: %2.</source>
        <translation>无法写入 %1：%2。</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>This walk has no anchor on the globe, so only local metres can be exported (the track CSV); set the floor plan&apos;s latitude, longitude and heading to export GeoJSON, GPX or KML.</source>
        <translation>此行走记录没有地理锚点，只能导出本地米制坐标（轨迹 CSV）；请设置平面图的纬度、经度和航向后再导出 GeoJSON、GPX 或 KML。</translation>
    </message>
    <message>
        <location line="+263"/>
        <source>There is no track to export yet: load or record a walk first.</source>
        <translation>还没有可导出的轨迹：请先加载或录制一段行走记录。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not create the folder %1.</source>
        <translation>无法创建文件夹 %1。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message numerus="yes">
        <location line="+7"/>
        <source>Wrote %n track file(s) in local metres to %1.</source>
        <translation>
            <numerusform>已将 %n 个本地米制坐标的轨迹文件写入 %1。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Wrote %1 (%2).</source>
        <translation>已写入 %1（%2）。</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n point(s) without a finite position were left out.</source>
        <translation>
            <numerusform>已略去 %n 个位置无效（非有限值）的点。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ImageText</name>
    <message>
        <location filename="../app/export/image_export.cpp" line="+45"/>
        <source>%1: choose a file name ending in .png or .svg.</source>
        <translation>%1：请选择以 .png 或 .svg 结尾的文件名。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>There is nothing to export: the panel has no size.</source>
        <translation>没有可导出的内容：该面板尺寸为零。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The image of %1 x %2 pixels is too large to make.</source>
        <translation>%1 x %2 像素的图像过大，无法生成。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1: the PNG could not be encoded.</source>
        <translation>%1：无法编码 PNG。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Could not write %1: %2.</source>
        <translation>无法写入 %1：%2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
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
        <translation>footnav 行走报告</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>generated %1</source>
        <translation>生成于 %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Log: %1</source>
        <translation>日志：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(unnamed)</source>
        <translation>（未命名）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 samples</source>
        <translation>%1 个样本</translation>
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
        <translation>航向 %1°（来自 %2）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>tracks aligned %1</source>
        <translation>轨迹对齐：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>parameters: %1</source>
        <translation>参数：%1</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>No track.</source>
        <translation>无轨迹。</translation>
    </message>
    <message>
        <location line="+62"/>
        <source> (%1 m)</source>
        <translation> (%1 米)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 m  (grid %2 m)</source>
        <translation>%1 m  （网格 %2 m）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>checkpoints</source>
        <translation>检查点</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Comparison of the filters (Table 4)</source>
        <translation>滤波器对比（表 4）</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No metrics for this walk.</source>
        <translation>此行走记录没有评估指标。</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>East</source>
        <translation>东向</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>North</source>
        <translation>北向</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 error range</source>
        <translation>%1 误差范围</translation>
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
        <translation>%1 残差率</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 confidence</source>
        <translation>%1 置信度</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>2D RMSE</source>
        <translation>二维 RMSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>2D max</source>
        <translation>二维最大值</translation>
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
        <translation>终点误差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Final error / distance</source>
        <translation>终点误差 / 距离</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Mean to checkpoints</source>
        <translation>到检查点的平均距离</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Distance travelled</source>
        <translation>行走距离</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Final position (x, y)</source>
        <translation>终点位置 (x, y)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>Errors are the track minus the truth interpolated at the track&apos;s times; residual rate is the normalised RMSE, confidence 100 − residual rate.</source>
        <translation>误差为轨迹减去在轨迹时刻插值得到的真值；残差率为归一化 RMSE，置信度为 100 − 残差率。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No timed truth: errors against the checkpoints where given.</source>
        <translation>没有带时间的真值：误差相对于给定的检查点计算。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>East error</source>
        <translation>东向误差</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>North error</source>
        <translation>北向误差</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No timed reference: no error curve.</source>
        <translation>没有带时间的参考：无误差曲线。</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>t (s)</source>
        <translation>t (s)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Receiver and log</source>
        <translation>接收端与日志</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>lost samples</source>
        <translation>丢失样本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skipped rows</source>
        <translation>跳过的行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stance intervals</source>
        <translation>支撑相区间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stationary fraction</source>
        <translation>静止比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>alignment (s)</source>
        <translation>初始对准 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>processing (s)</source>
        <translation>处理耗时 (s)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no counters recorded</source>
        <translation>未记录计数器</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Parameters (footnav-config/1, the file footnav-cli --config reads)</source>
        <translation>参数（footnav-config/1，即 footnav-cli --config 读取的文件）</translation>
    </message>
    <message>
        <location line="+69"/>
        <location line="+22"/>
        <source>Could not write %1: %2.</source>
        <translation>无法写入 %1：%2。</translation>
    </message>
    <message>
        <location line="-14"/>
        <source>footnav walk report: %1</source>
        <translation>footnav 行走报告：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Could not start the PDF %1.</source>
        <translation>无法开始生成 PDF %1。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Saved the report %1.</source>
        <translation>已保存报告 %1。</translation>
    </message>
</context>
<context>
    <name>WalkExportText</name>
    <message>
        <location filename="../app/export/walk_export.cpp" line="+28"/>
        <source>bytes received</source>
        <translation>已接收字节</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>frames ok</source>
        <translation>正确帧</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CRC errors</source>
        <translation>CRC 错误</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lost samples</source>
        <translation>丢失样本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rejected samples</source>
        <translation>被拒绝的样本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bad text lines</source>
        <translation>无效文本行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bytes skipped</source>
        <translation>跳过的字节</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>There is no walk to export.</source>
        <translation>没有可导出的行走记录。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Could not write %1.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>Wrote %n file(s) to %1.</source>
        <translation>
            <numerusform>已将 %n 个文件写入 %1。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>WidgetSvgText</name>
    <message>
        <location filename="../ui/widget_svg.cpp" line="+179"/>
        <source>There is nothing to export: the panel has no size.</source>
        <translation>没有可导出的内容：该面板没有尺寸。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>footnav %1</source>
        <translation>footnav %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Could not write %1: %2.</source>
        <translation>无法写入 %1：%2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Saved %1.</source>
        <translation>已保存 %1。</translation>
    </message>
</context>
<context>
    <name>footnav::ParamTable</name>
    <message>
        <location filename="../nav/param_table.cpp" line="+111"/>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time and gravity</source>
        <translation>时间与重力</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gravity g</source>
        <translation>重力加速度 g</translation>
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
        <translation>当地重力加速度，检测器与力学编排使用同一数值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Irregular step below</source>
        <translation>不规则步长下限</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+4"/>
        <source>× period</source>
        <translation>× 周期</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>A step shorter than this many nominal periods is counted as irregular.</source>
        <translation>采样间隔短于该倍数的标称周期时计为不规则。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Irregular step above</source>
        <translation>不规则步长上限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A step longer than this many nominal periods is counted as irregular (lost samples).</source>
        <translation>采样间隔长于该倍数的标称周期时计为不规则（样本丢失）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Longest integrated step</source>
        <translation>最长积分步长</translation>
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
        <translation>更长但未构成间断的步长按此长度积分。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Regular sensor clock</source>
        <translation>规则传感器时钟</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Integrate whole periods of the sensor&apos;s clock behind the time stamps: jitter left out, lost samples kept.</source>
        <translation>按时间戳背后传感器时钟的整周期积分：去除抖动，保留丢失的采样。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Gap in the data</source>
        <translation>数据间断</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A longer step (lost rows, a reconnect) is never integrated: the estimators hold until the next stance and resume there.</source>
        <translation>更长的步长（丢失的行、重新连接）从不积分：估计器保持状态，直到下一次静止并在那里恢复。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Gap speed uncertainty</source>
        <translation>间断速度不确定度</translation>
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
        <translation>在间断期间扩大位置协方差的步行速度不确定度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gap heading uncertainty</source>
        <translation>间断航向不确定度</translation>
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
        <translation>间断每秒增加的航向不确定度。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Initial alignment</source>
        <translation>初始对准</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longest still interval</source>
        <translation>最长静止区间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At most this much of the first still period is averaged for roll, pitch and bias.</source>
        <translation>初始静止段中最多取这么长的数据求平均，用于横滚、俯仰和零偏。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest still interval</source>
        <translation>最短静止区间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>With less stillness than this the walk starts moving without a full alignment.</source>
        <translation>静止时间少于此值时，不进行完整对准即开始运动。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Motion threshold</source>
        <translation>运动阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An angular rate above this ends the initial still period.</source>
        <translation>角速率超过此值即结束初始静止段。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Initial gyro bias from stillness</source>
        <translation>由静止段估计初始陀螺零偏</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Take the mean gyro reading of the still period as the initial gyro bias.</source>
        <translation>以静止段陀螺读数的均值作为初始陀螺零偏。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Magnetic declination</source>
        <translation>磁偏角</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+173"/>
        <location line="+143"/>
        <location line="+8"/>
        <location line="+4"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-327"/>
        <source>Angle from true to magnetic north, east positive; turns magnetic heading into true.</source>
        <translation>真北到磁北的夹角，东偏为正；用于将磁航向换算为真航向。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quiet start test</source>
        <translation>静止起始检验</translation>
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
        <translation>当角速率偏离其前段离散度的此倍数时，静止窗口结束（0：整个窗口）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Quiet start floor</source>
        <translation>静止起始下限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The quiet start test never fires below this rate deviation.</source>
        <translation>角速率偏差低于此值时，静止起始检验从不触发。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quiet start guard</source>
        <translation>静止起始保护</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dropped before the first motion the quiet start test finds.</source>
        <translation>在静止起始检验发现的首次运动之前舍弃的时间。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude fusion</source>
        <translation>姿态融合</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Proportional gain Kp</source>
        <translation>比例增益 Kp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1/s</source>
        <translation>1/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mahony filter proportional gain, about 1 / time constant of the correction.</source>
        <translation>Mahony 滤波器比例增益，约为校正时间常数的倒数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integral gain Ki</source>
        <translation>积分增益 Ki</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>1/s²</source>
        <translation>1/s²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mahony filter integral gain: how fast the gyro bias estimate follows.</source>
        <translation>Mahony 滤波器积分增益：陀螺零偏估计的跟随速度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integral clamp</source>
        <translation>积分限幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anti-windup limit of the integral (gyro bias) term.</source>
        <translation>积分项（陀螺零偏）的抗饱和限幅。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer gate</source>
        <translation>加速度计门限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct from the accelerometer only while ||f| − g| is below this.</source>
        <translation>仅当 ||f| − g| 小于此值时用加速度计校正。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope gate</source>
        <translation>陀螺仪门限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>And only while the angular rate is below this.</source>
        <translation>且仅当角速率小于此值时。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correct in stance only</source>
        <translation>仅在支撑相校正</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apply the accelerometer correction only when the detector says the foot is still.</source>
        <translation>仅当检测器判定足部静止时才进行加速度计校正。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Use the magnetometer</source>
        <translation>使用磁力计</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct yaw from the tilt-compensated magnetometer where the log has one.</source>
        <translation>日志含磁力计数据时，用倾斜补偿后的磁力计校正偏航。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Magnetometer weight</source>
        <translation>磁力计权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight w_m of the magnetometer&apos;s yaw correction.</source>
        <translation>磁力计偏航校正的权重 w_m。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Detector</source>
        <translation>检测器</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Which zero-velocity detector decides stance.</source>
        <translation>由哪种零速检测器判定支撑相。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multi-condition (C1–C3)</source>
        <translation>多条件 (C1–C3)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SHOE (GLRT)</source>
        <translation>SHOE (GLRT)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multi-condition detector</source>
        <translation>多条件检测器</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|a| lower bound T_a,min</source>
        <translation>|a| 下限 T_a,min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C1: stance needs the specific force magnitude above this.</source>
        <translation>条件 C1：支撑相要求比力模值大于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>|a| upper bound T_a,max</source>
        <translation>|a| 上限 T_a,max</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C1: and below this.</source>
        <translation>条件 C1：且小于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Variance window</source>
        <translation>方差窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the centred window over which the |a| variance is taken.</source>
        <translation>计算 |a| 方差所用中心窗口的长度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>|a| variance threshold T_σa</source>
        <translation>|a| 方差阈值 T_σa</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(m/s²)²</source>
        <translation>(m/s²)²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C2: stance needs the windowed variance of |a| below this.</source>
        <translation>条件 C2：支撑相要求 |a| 的窗口方差小于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Angular rate threshold T_ω</source>
        <translation>角速率阈值 T_ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition C3: stance needs |ω| below this (0.87 rad/s = 50 deg/s).</source>
        <translation>条件 C3：支撑相要求 |ω| 小于此值（0.87 rad/s = 50 °/s）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Median filter window</source>
        <translation>中值滤波窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The binary stance decision is median-filtered over this long.</source>
        <translation>对二值支撑相判决在此时长内做中值滤波。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest stance</source>
        <translation>最短支撑相</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stance runs shorter than this are dropped.</source>
        <translation>短于此值的支撑相段将被舍弃。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SHOE detector</source>
        <translation>SHOE 检测器</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SHOE window W</source>
        <translation>SHOE 窗口 W</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the window of the generalised likelihood ratio test.</source>
        <translation>广义似然比检验 (GLRT) 的窗口长度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE σ_a</source>
        <translation>SHOE σ_a</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accelerometer noise weight of the SHOE statistic.</source>
        <translation>SHOE 统计量中加速度计噪声的权重。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE σ_ω</source>
        <translation>SHOE σ_ω</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gyroscope noise weight of the SHOE statistic (0.1 deg/s by default).</source>
        <translation>SHOE 统计量中陀螺仪噪声的权重（默认 0.1 °/s）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>SHOE threshold γ</source>
        <translation>SHOE 阈值 γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stance while the SHOE statistic stays below this.</source>
        <translation>SHOE 统计量低于此值时判为支撑相。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adaptive threshold</source>
        <translation>自适应阈值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Adapt to the walk</source>
        <translation>适应步行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scale the thresholds by tau from the quietest window of the last stride.</source>
        <translation>用上一步幅中最安静窗口得到的 tau 缩放阈值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Adaptation window</source>
        <translation>自适应窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Searched for the quietest window; at least one stride.</source>
        <translation>在其中搜索最安静的窗口；至少一个步幅。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quietest window</source>
        <translation>最安静窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the quietest window whose level sets tau.</source>
        <translation>其水平决定 tau 的最安静窗口的长度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Adaptation gain</source>
        <translation>自适应增益</translation>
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
        <translation>tau = 此值乘以安静水平（从不低于 1）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest adapted tau</source>
        <translation>最大自适应 tau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The adapted thresholds never exceed this many times the fixed ones.</source>
        <translation>自适应阈值从不超过固定阈值的此倍数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stance watchdog</source>
        <translation>静止看门狗</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Raise tau while the foot walks without an accepted stance.</source>
        <translation>当脚行走而没有检测到静止时提高 tau。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog after</source>
        <translation>看门狗触发于</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>strides</source>
        <translation>步幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stride periods without stance before the watchdog acts.</source>
        <translation>看门狗动作前无静止的步幅周期数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog boost</source>
        <translation>看门狗提升</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Factor tau is raised by at each action.</source>
        <translation>每次动作时 tau 提高的倍数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watchdog largest tau</source>
        <translation>看门狗最大 tau</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The watchdog never raises tau above this.</source>
        <translation>看门狗从不把 tau 提高到此值以上。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gait rate</source>
        <translation>步态角速率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak rate of the last window above which the foot is taken to be walking.</source>
        <translation>上一窗口的峰值角速率高于此值时，认为脚在行走。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shortest stance the watchdog seeks</source>
        <translation>看门狗寻找的最短静止</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After two watchdog actions without stance the windows shrink to find a flat this short (a run); 0 turns this off.</source>
        <translation>看门狗两次动作仍无静止时，窗口缩短以找到这么短的着地平放（如跑步）；0 表示关闭。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>KF</source>
        <translation>KF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Process noise densities</source>
        <translation>过程噪声密度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Accelerometer noise σ_a</source>
        <translation>加速度计噪声 σ_a</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²/√Hz</source>
        <translation>m/s²/√Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White noise density of the specific force.</source>
        <translation>比力的白噪声密度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope noise σ_g</source>
        <translation>陀螺仪噪声 σ_g</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s/√Hz</source>
        <translation>rad/s/√Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White noise density of the angular rate.</source>
        <translation>角速率的白噪声密度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer bias walk σ_ba</source>
        <translation>加速度计零偏游走 σ_ba</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s²/√s</source>
        <translation>m/s²/√s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random-walk density of the accelerometer bias.</source>
        <translation>加速度计零偏的随机游走密度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope bias walk σ_bg</source>
        <translation>陀螺仪零偏游走 σ_bg</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>rad/s/√s</source>
        <translation>rad/s/√s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random-walk density of the gyroscope bias.</source>
        <translation>陀螺仪零偏的随机游走密度。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Initial uncertainty (standard deviations)</source>
        <translation>初始不确定度（标准差）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Position</source>
        <translation>位置</translation>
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
        <translation>初始位置不确定度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Velocity</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Initial velocity uncertainty.</source>
        <translation>初始速度不确定度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Attitude</source>
        <translation>姿态</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial roll, pitch and yaw uncertainty.</source>
        <translation>初始横滚、俯仰和偏航不确定度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer bias</source>
        <translation>加速度计零偏</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial accelerometer bias uncertainty.</source>
        <translation>初始加速度计零偏不确定度。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope bias</source>
        <translation>陀螺仪零偏</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Initial gyroscope bias uncertainty.</source>
        <translation>初始陀螺仪零偏不确定度。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measurements</source>
        <translation>量测</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Zero-velocity noise σ_zv</source>
        <translation>零速量测噪声 σ_zv</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the zero-velocity measurement in stance.</source>
        <translation>支撑相中零速量测的标准差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Position hold in stance</source>
        <translation>支撑相位置保持</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a pseudo-measurement that the foot does not move during a stance.</source>
        <translation>加入伪量测：支撑相期间足部位置不变。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Position hold noise</source>
        <translation>位置保持噪声</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the position hold pseudo-measurement.</source>
        <translation>位置保持伪量测的标准差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading as consider state</source>
        <translation>航向作为考虑状态</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zero-velocity updates leave yaw and the vertical gyro bias alone (Schmidt).</source>
        <translation>零速更新不修正偏航和垂直陀螺零偏（Schmidt）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate update</source>
        <translation>零角速率修正 (ZARU)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>In stance, also measure that the angular rate is zero (observes the gyro bias).</source>
        <translation>在支撑相中同时量测角速率为零（可观测陀螺零偏）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate noise</source>
        <translation>零角速率量测噪声</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the zero angular-rate measurement.</source>
        <translation>零角速率量测的标准差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate gate</source>
        <translation>零角速度门限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Only while the bias-corrected rate is below this (the foot not turning); 0 always.</source>
        <translation>仅当去除零偏后的角速度低于此值（脚没有转动）时；0 表示始终。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Zero angular-rate updates</source>
        <translation>零角速度更新频率</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Accepted samples are averaged into this many updates a second; 0 updates at each.</source>
        <translation>通过门限的样本平均为每秒这么多次更新；0 表示每个样本都更新。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Innovation clip</source>
        <translation>新息截断</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limit |v_i| to this many sqrt(S_ii); 0 turns clipping off (the paper&apos;s KF).</source>
        <translation>将 |v_i| 限制在 sqrt(S_ii) 的此倍数以内；0 表示不截断（即论文中的 KF）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>OEKF</source>
        <translation>OEKF</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Adaptive measurement noise (Sage-Husa)</source>
        <translation>自适应量测噪声 (Sage-Husa)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Estimate R (Sage-Husa)</source>
        <translation>估计 R (Sage-Husa)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimate the zero-velocity noise R from the innovations.</source>
        <translation>由新息估计零速量测噪声 R。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Forgetting factor b</source>
        <translation>遗忘因子 b</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Forgetting factor of the weights d_k; closer to 1 remembers longer.</source>
        <translation>权重 d_k 的遗忘因子；越接近 1 记忆越长。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>R lower clamp</source>
        <translation>R 下限</translation>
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
        <translation>估计的 R 对角元不低于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>R upper clamp</source>
        <translation>R 上限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The estimated R diagonal never goes above this.</source>
        <translation>估计的 R 对角元不高于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Updates skipped per stance</source>
        <translation>每个支撑相跳过的更新数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>updates</source>
        <translation>次更新</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The first updates of each stance are not used to estimate R.</source>
        <translation>每个支撑相最初的这些更新不用于估计 R。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Outlier test</source>
        <translation>野值检验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Innovation orthogonality test with an activation weight per component.</source>
        <translation>新息正交性检验，每个分量一个激活权重。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Weight acts on R</source>
        <translation>权重作用于 R</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On: R_ii / f_i² with the optimal gain; off: the gain is scaled (a Huber limiter).</source>
        <translation>开：以最优增益使用 R_ii / f_i²；关：缩放增益（Huber 限幅）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gate κ</source>
        <translation>门限 κ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Outlier gate in standard deviations: ε_i = (κ² − 1) G_i.</source>
        <translation>以标准差计的野值门限：ε_i = (κ² − 1) G_i。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Divergence test and strong tracking</source>
        <translation>发散检验与强跟踪</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Divergence test</source>
        <translation>发散检验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Covariance matching test; on divergence the covariance is faded.</source>
        <translation>协方差匹配检验；发散时对协方差进行渐消。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reserve coefficient λ</source>
        <translation>储备系数 λ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Divergence when vᵀv &gt; λ tr(S); must lie between (κ² + 2)/3 and κ² to fire.</source>
        <translation>当 vᵀv &gt; λ tr(S) 时判为发散；须介于 (κ² + 2)/3 与 κ² 之间才会触发。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Forgetting factor ρ</source>
        <translation>遗忘因子 ρ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Forgetting of the innovation covariance V_k.</source>
        <translation>新息协方差 V_k 的遗忘因子。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Softening factor β</source>
        <translation>弱化因子 β</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Softening factor of the fading factor; larger fades less.</source>
        <translation>渐消因子的弱化因子；越大渐消越弱。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fading factor cap μ_max</source>
        <translation>渐消因子上限 μ_max</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>The fading factor never exceeds this.</source>
        <translation>渐消因子不超过此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Fade velocity only</source>
        <translation>仅渐消速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fade the velocity block only; off fades position, velocity, roll and pitch.</source>
        <translation>仅对速度块渐消；关闭时对位置、速度、横滚和俯仰渐消。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Trust the measurement on divergence</source>
        <translation>发散时信任量测</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>On divergence use the unclipped innovation (all weights 1).</source>
        <translation>发散时使用未截断的新息（所有权重为 1）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Slide test</source>
        <translation>滑动检验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A foot sliding in stance: innovations that point one way while the IMU sees the foot accelerate. The OEKF then rolls back and coasts on the INS.</source>
        <translation>支撑期内脚在滑动：新息持续指向同一方向，同时 IMU 测到脚在加速。此时 OEKF 回退并仅靠惯导推算。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Test window</source>
        <translation>检验窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The innovations of this long a window are summed and tested together.</source>
        <translation>对这一时长窗口内的新息求和后一起检验。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Slide threshold</source>
        <translation>滑动阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The window&apos;s sum, in its standard deviations, that makes a slide.</source>
        <translation>窗口新息和（以其标准差计）超过此值即判为滑动。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Longest coast</source>
        <translation>最长推算时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>After coasting this long the zero-velocity updates resume.</source>
        <translation>推算超过此时长后恢复零速更新。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Acceleration of a moving foot</source>
        <translation>脚运动的加速度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Horizontal acceleration above this shows the foot moving.</source>
        <translation>水平加速度高于此值表示脚在运动。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Slide refractory time</source>
        <translation>滑动不应期</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No second slide is called within this time of one (a slide is rare).</source>
        <translation>在一次滑动后的此时间内不判定第二次滑动（滑动很少见）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Magnetometer</source>
        <translation>磁力计</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading aiding</source>
        <translation>航向辅助</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correct KF and OEKF heading from the magnetometer in stance (only with a magnetometer).</source>
        <translation>在支撑相中用磁力计校正 KF 和 OEKF 的航向（仅在有磁力计时）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Heading noise</source>
        <translation>航向噪声</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Standard deviation of the magnetic heading measurement.</source>
        <translation>磁航向量测的标准差。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Field magnitude tolerance</source>
        <translation>磁场强度容差</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>× reference</source>
        <translation>× 参考值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse readings whose |m| differs from the reference by more than this fraction.</source>
        <translation>拒绝 |m| 与参考值相差超过此比例的读数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Dip tolerance</source>
        <translation>磁倾角容差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse readings whose dip angle differs from the reference by more than this.</source>
        <translation>拒绝磁倾角与参考值相差超过此值的读数。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading innovation gate</source>
        <translation>航向新息门限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Refuse heading corrections larger than this.</source>
        <translation>拒绝大于此值的航向校正。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stance before aiding</source>
        <translation>辅助前支撑时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Aid only after the stance has lasted this long.</source>
        <translation>支撑相持续达到此时长后才进行辅助。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heading recovery after</source>
        <translation>航向恢复时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>When every heading for this long (and at least 10) was refused by the innovation gate, the filter&apos;s own heading is taken to be lost and the next one is taken (0: never).</source>
        <translation>若在这段时间内（且至少 10 次）每个航向都被新息门限拒绝，则认为滤波器自身的航向已丢失，并采用下一个航向（0：从不）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Prefilter</source>
        <translation>预滤波</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Impulse rejection</source>
        <translation>脉冲剔除</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reject impulses</source>
        <translation>剔除脉冲</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A single sample between two still ones that stands off their mean is a glitch; it is replaced by that mean.</source>
        <translation>两个静止样本之间偏离其均值的单个样本是毛刺，用该均值替换。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Still: | |a| − g | below</source>
        <translation>静止：| |a| − g | 小于</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A neighbour is still when its specific force is this close to g.</source>
        <translation>相邻样本的比力与 g 相差在此范围内即为静止。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Still: |ω| below</source>
        <translation>静止：|ω| 小于</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>And its angular rate below this.</source>
        <translation>且其角速度小于此值。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Accelerometer impulse above</source>
        <translation>加速度计脉冲大于</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A sample this far from its neighbours&apos; mean is an impulse.</source>
        <translation>与相邻样本均值相差这么多的样本即为脉冲。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Gyroscope impulse above</source>
        <translation>陀螺仪脉冲大于</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Or with an angular rate this far from theirs.</source>
        <translation>或其角速度与相邻样本相差这么多。</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+2"/>
        <source>Wavelet denoising</source>
        <translation>小波去噪</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Denoise accelerometer and gyroscope before the pipeline (off by default).</source>
        <translation>在处理流程之前对加速度计和陀螺仪去噪（默认关闭）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Wavelet</source>
        <translation>小波</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Daubechies or symlet filter of the transform.</source>
        <translation>变换所用的 Daubechies 或 Symlet 滤波器。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Decomposition level J</source>
        <translation>分解层数 J</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>levels</source>
        <translation>层</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Number of wavelet levels; 3 or fewer for walking data.</source>
        <translation>小波分解层数；行走数据取 3 层或更少。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Threshold rule</source>
        <translation>阈值规则</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the detail-coefficient threshold is chosen.</source>
        <translation>细节系数阈值的选取方式。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>rigrsure (Stein&apos;s unbiased risk)</source>
        <translation>rigrsure（Stein 无偏风险）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>heursure (heuristic SURE)</source>
        <translation>heursure（启发式 SURE）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sqtwolog (universal)</source>
        <translation>sqtwolog（通用阈值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>minimaxi (minimax)</source>
        <translation>minimaxi（极小极大）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Soft thresholding</source>
        <translation>软阈值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shrink coefficients towards zero (soft) instead of cutting them (hard).</source>
        <translation>将系数向零收缩（软阈值），而不是直接截断（硬阈值）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Noise scaling</source>
        <translation>噪声缩放</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>How the threshold is scaled by the noise level.</source>
        <translation>阈值按噪声水平缩放的方式。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>one (no scaling)</source>
        <translation>one（不缩放）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sln (first-level noise)</source>
        <translation>sln（第一层噪声）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mln (level-dependent noise)</source>
        <translation>mln（逐层噪声）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Live block length</source>
        <translation>实时块长度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sliding block of the live variant; sets its delay.</source>
        <translation>实时版本的滑动块长度；决定其延迟。</translation>
    </message>
</context>
<context>
    <name>footnav::app::Worker</name>
    <message>
        <location filename="../app/worker.cpp" line="+204"/>
        <source>Reading</source>
        <translation>读取中</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>%1 holds no samples.</source>
        <translation>%1 中没有样本。</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>Processing</source>
        <translation>处理中</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>%1: %2.</source>
        <translation>%1：%2。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>%1 (%2): %3 samples, %4 s (read in %5 s, processed in %6 s)</source>
        <translation>%1（%2）：%3 个采样，%4 秒（读取 %5 秒，处理 %6 秒）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: processing cancelled</source>
        <translation>%1：处理已取消</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>There is no walk to re-run.</source>
        <translation>没有可重新运行的行走记录。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Re-running</source>
        <translation>重新运行中</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-run done.</source>
        <translation>重新运行完成。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Re-run cancelled.</source>
        <translation>重新运行已取消。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The demo&apos;s virtual module speaks FNB1 and x-IMU3, not OpenShoe: it streams FNB1.</source>
        <translation>演示用的虚拟模块只支持 FNB1 和 x-IMU3，不支持 OpenShoe：它将以 FNB1 发送数据。</translation>
    </message>
    <message>
        <location line="+218"/>
        <source>Bad data on the link: %1 CRC errors, %2 unparsable lines, %3 rejected samples so far. Check the baud rate and the encoding.</source>
        <translation>链路上有错误数据：迄今 %1 个 CRC 错误，%2 行无法解析，%3 个样本被拒绝。请检查波特率和编码。</translation>
    </message>
    <message numerus="yes">
        <location line="+37"/>
        <source>%n gap(s) in the data (%1 s in all, longest %2 s): nothing was integrated across them; each track breaks there and resumes at the next stance.</source>
        <translation>
            <numerusform>数据中有 %n 处间断（共 %1 秒，最长 %2 秒）：未跨越间断积分；每条轨迹在此断开，并在下一次静止时恢复。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Stance watchdog: the foot walked without an accepted stance for more than 1.5 strides; the detector threshold was raised (%n time(s) so far, longest stretch without stance %1 s).</source>
        <translation>
            <numerusform>静止看门狗：脚在超过 1.5 个步幅内行走而未检测到静止；检测阈值已提高（迄今 %n 次，最长无静止时段 %1 秒）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+58"/>
        <source>The walk&apos;s store is full: %1 samples or records were not kept (the window holds at most %2 samples; record long sessions with footnav-cli record).</source>
        <translation>行走记录的存储已满：有 %1 个采样或记录未被保存（窗口最多保存 %2 个采样；长时间的记录请使用 footnav-cli record）。</translation>
    </message>
</context>
<context>
    <name>footnav::link::SerialSource</name>
    <message>
        <location filename="../app/link/serial_source.cpp" line="+110"/>
        <source>The port %1 does not exist: is the module plugged in and switched on?</source>
        <translation>端口 %1 不存在：模块是否已插好并开机？</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The port %1 is busy: another program has it open (close it, or another footnav window).</source>
        <translation>端口 %1 正被占用：另一个程序（或另一个 footnav 窗口）已打开它，请先将其关闭。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Permission denied on %1. On Linux, add yourself to the &apos;dialout&apos; group (sudo usermod -aG dialout $USER), then log out and in again.</source>
        <translation>无权访问 %1。在 Linux 上请把自己加入 &apos;dialout&apos; 组（sudo usermod -aG dialout $USER），然后注销并重新登录。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Cannot open the port %1: %2.</source>
        <translation>无法打开端口 %1：%2。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Connected to %1 at %2 baud.</source>
        <translation>已连接到 %1，波特率 %2。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Closed %1.</source>
        <translation>已关闭 %1。</translation>
    </message>
    <message>
        <location line="+65"/>
        <source>Error on %1: %2.</source>
        <translation>%1 出错：%2。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up. Waiting for it to come back.</source>
        <translation>与 %1 的连接已断开：线缆被拔出或模块已挂断。正在等待其恢复。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up.</source>
        <translation>与 %1 的连接已断开：线缆被拔出或模块已挂断。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up (%2). Waiting for it to come back.</source>
        <translation>与 %1 的连接已断开：线缆被拔出或模块已挂断（%2）。正在等待其恢复。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lost the connection to %1: the cable was unplugged or the module hung up (%2).</source>
        <translation>与 %1 的连接已断开：线缆被拔出或模块已挂断（%2）。</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Reconnected to %1.</source>
        <translation>已重新连接到 %1。</translation>
    </message>
</context>
<context>
    <name>footnav::link::VirtualModuleSource</name>
    <message>
        <location filename="../app/link/virtual_module.cpp" line="+420"/>
        <source>virtual module (%1, %2 Hz)</source>
        <translation>虚拟模块（%1，%2 Hz）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The virtual module has no samples to send.</source>
        <translation>虚拟模块没有可发送的样本。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Connected to the %1.</source>
        <translation>已连接到%1。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Closed the virtual module.</source>
        <translation>已关闭虚拟模块。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The virtual module was unplugged (injected fault).</source>
        <translation>虚拟模块已被拔出（注入的故障）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The virtual module is back (injected fault ended).</source>
        <translation>虚拟模块已恢复（注入的故障结束）。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::AttitudeIndicator</name>
    <message>
        <location filename="../ui/attitude_indicator.cpp" line="+39"/>
        <source>roll %1°  pitch %2°</source>
        <translation>横滚 %1°  俯仰 %2°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no attitude yet</source>
        <translation>尚无姿态</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>hdg %1°  yaw %2°</source>
        <translation>航向 %1°  偏航 %2°</translation>
    </message>
</context>
<context>
    <name>footnav::ui::AttitudePanel</name>
    <message>
        <location filename="../ui/attitude_panel.cpp" line="+17"/>
        <source>Attitude of:</source>
        <translation>姿态来源：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Attitude fusion</source>
        <translation>姿态融合</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Raw measurement</source>
        <translation>原始测量</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overlay the raw attitude: roll and pitch from the accelerometer, yaw from the tilt-compensated magnetometer</source>
        <translation>叠加原始姿态：由加速度计得横滚和俯仰，由倾斜补偿磁力计得偏航</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Roll, pitch, yaw</source>
        <translation>横滚、俯仰、偏航</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll</source>
        <translation>横滚</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pitch</source>
        <translation>俯仰</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>yaw</source>
        <translation>偏航</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>raw %1</source>
        <translation>原始 %1</translation>
    </message>
</context>
<context>
    <name>footnav::ui::Banner</name>
    <message>
        <location filename="../ui/banner.cpp" line="+37"/>
        <source>Reconnect</source>
        <translation>重新连接</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>  (×%1)</source>
        <translation>  (×%1)</translation>
    </message>
    <message>
        <location line="+36"/>
        <source> Everything received so far is kept.</source>
        <translation> 目前已接收的数据全部保留。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::ConnectionBar</name>
    <message>
        <location filename="../ui/connection_bar.cpp" line="+104"/>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> Source </source>
        <translation> 数据源 </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a port or a path, e.g. /dev/footmodule</source>
        <translation>端口或路径，例如 /dev/footmodule</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The built-in virtual foot module, a serial port (the list follows hot-plug, with the /dev/serial/by-id names), or any path typed in: a pseudo-terminal or a udev symlink</source>
        <translation>内置虚拟足部模块、串口（列表随热插拔更新，含 /dev/serial/by-id 名称），或输入的任意路径：伪终端或 udev 符号链接</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>  Baud </source>
        <translation>  波特率 </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>  Encoding </source>
        <translation>  编码 </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Binary FNB1</source>
        <translation>二进制 FNB1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Text lines</source>
        <translation>文本行</translation>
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
        <translation>OpenShoe（无损）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the module speaks: FNB1 binary or text lines (Auto tells them, and an x-IMU3, by the stream), the x-IMU3 forced, or OpenShoe / oblu (told to start on connect; lossless: every package is acknowledged)</source>
        <translation>模块的通信方式：FNB1 二进制或文本行（“自动”根据数据流区分它们以及 x-IMU3）、强制 x-IMU3，或 OpenShoe / oblu（连接时命令其开始输出；无损：每个数据包都予以确认）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Commands</source>
        <translation>命令</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ask for the device info</source>
        <translation>请求设备信息</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Start streaming at the module&apos;s rate (stop on disconnect)</source>
        <translation>以模块的速率开始发送数据（断开时停止）</translation>
    </message>
    <message>
        <location line="-11"/>
        <location line="+164"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="-168"/>
        <source>Commands the window sends an FNB1 module on every connect, and the link settings</source>
        <translation>窗口在每次连接时向 FNB1 模块发送的命令，以及链路设置</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Link settings…</source>
        <translation>链路设置…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record</source>
        <translation>录制</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Record the live link: samples as a footnav CSV log and the raw bytes</source>
        <translation>录制实时链路：样本存为 footnav CSV 日志，并保存原始字节</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Start streaming at %1 Hz (stop on disconnect)</source>
        <translation>以 %1 Hz 开始发送数据（断开时停止）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Demo: virtual module (office)</source>
        <translation>演示：虚拟模块（办公室）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 (→ %2)</source>
        <translation>%1（→ %2）</translation>
    </message>
    <message>
        <location line="-30"/>
        <location line="+164"/>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&lt;span style=&apos;color:#C62828&apos;&gt;●&lt;/span&gt; REC %1:%2  %3</source>
        <translation>&lt;span style=&apos;color:#C62828&apos;&gt;●&lt;/span&gt; 录制 %1:%2  %3</translation>
    </message>
    <message numerus="yes">
        <location line="+14"/>
        <source>  &lt;span style=&apos;color:#C62828&apos;&gt;%n sample(s) clipped&lt;/span&gt;</source>
        <translation>
            <numerusform>  &lt;span style=&apos;color:#C62828&apos;&gt;%n 个样本削顶&lt;/span&gt;</numerusform>
        </translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The accelerometer reached its range (x-IMU3: 24 g, 16 g before 2020): a clipped heel strike makes the track drift.</source>
        <translation>加速度计达到量程上限（x-IMU3：24 g，2020 年以前的设备为 16 g）：脚跟着地的冲击被削顶会使轨迹漂移。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::ErrorsPanel</name>
    <message>
        <location filename="../ui/errors_panel.cpp" line="+47"/>
        <source>East error</source>
        <translation>东向误差</translation>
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
        <translation>北向误差</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>no truth: errors over time need a timed reference</source>
        <translation>无真值：随时间变化的误差需要带时间的参考</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>OEKF internals: weights f and fading μ (left), √R in mm/s (right)</source>
        <translation>OEKF 内部量：权重 f 与渐消因子 μ（左），√R，单位 mm/s（右）</translation>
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
        <translation>μ 渐消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>√R x</source>
        <translation>√R x</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no OEKF updates yet</source>
        <translation>尚无 OEKF 更新</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>E min, max (m)</source>
        <translation>东向最小、最大 (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E RMSE (m)</source>
        <translation>东向 RMSE (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>E resid. / conf. (%)</source>
        <translation>东向残差率 / 置信度 (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N min, max (m)</source>
        <translation>北向最小、最大 (m)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>N RMSE (m)</source>
        <translation>北向 RMSE (m)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>N resid. / conf. (%)</source>
        <translation>北向残差率 / 置信度 (%)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>2-D RMSE (m)</source>
        <translation>二维 RMSE (m)</translation>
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
        <translation>终点误差 (m, 占距离 %)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Distance (m)</source>
        <translation>距离 (m)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Table 4 of the seed paper, recomputed (docs/algorithms.md 11.1, 11.2)</source>
        <translation>重新计算的原论文表 4（docs/algorithms.md 11.1、11.2）</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>Reference: truth (errors = track − truth at the same time)</source>
        <translation>参考：真值（误差 = 同一时刻的轨迹 − 真值）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reference: checkpoints (final error and distance to each checkpoint)</source>
        <translation>参考：检查点（终点误差及到各检查点的距离）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No reference loaded: only the distance walked is known</source>
        <translation>未加载参考：仅知行走距离</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; tracks rotated so their first metre matches the truth</source>
        <translation>；轨迹已旋转，使其第一米与真值重合</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The truth has moved less than %1 m along this axis so far: the residual rate (error over the truth&apos;s spread) is not meaningful yet.</source>
        <translation>到目前为止，真值沿此轴的移动不足 %1 米：残差率（误差与真值离散度之比）尚无意义。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::FloorPlanPanel</name>
    <message>
        <location filename="../ui/floor_plan_panel.cpp" line="+114"/>
        <source>Show the %1 track</source>
        <translation>显示 %1 轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Truth</source>
        <translation>真值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Footfalls</source>
        <translation>落脚点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plan</source>
        <translation>平面图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the floor-plan image</source>
        <translation>显示平面图图像</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow</source>
        <translation>跟随</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Keep the current position in the centre</source>
        <translation>保持当前位置居中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit</source>
        <translation>全览</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole walk (double-click the plan does the same)</source>
        <translation>显示整段行走（双击平面图效果相同）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dismiss before</source>
        <translation>清除之前轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hide the faint tracks of the run before the last Apply</source>
        <translation>隐藏上次“应用”之前那次运行的淡色轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Map</source>
        <translation>地图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the map estimator&apos;s track (held on the plan by its walls)</source>
        <translation>显示地图估计器的轨迹（由平面图的墙体约束）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Walls</source>
        <translation>墙体</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Show the walls the map estimator uses (plan pixels darker than the threshold)</source>
        <translation>显示地图估计器使用的墙体（比阈值更暗的平面图像素）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>below </source>
        <translation>低于 </translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Wall threshold: plan pixels with a grey level below this are walls</source>
        <translation>墙体阈值：灰度低于此值的平面图像素视为墙体</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Set start</source>
        <translation>设置起点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Press where the walk starts on the plan and drag its walking direction (Escape cancels)</source>
        <translation>在平面图上按下行走的起点并拖动行走方向（按 Esc 取消）</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>map: waiting for the first stride</source>
        <translation>地图：等待第一步</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>map %1  ±%2 m  %3/%4 particles</source>
        <translation>地图 %1  ±%2 米  %3/%4 个粒子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>(smoothed)</source>
        <translation>（平滑）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>(live)</source>
        <translation>（实时）</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>  lost %n×</source>
        <translation>
            <numerusform>  丢失 %n 次</numerusform>
        </translation>
    </message>
    <message>
        <location line="+24"/>
        <source>OEKF  x %1  y %2 m  yaw %3°</source>
        <translation>OEKF  x %1  y %2 m  偏航 %3°</translation>
    </message>
</context>
<context>
    <name>footnav::ui::FloorPlanView</name>
    <message>
        <location filename="../ui/floor_plan_view.cpp" line="+63"/>
        <source>Drag to pan, wheel to zoom, double-click to fit, click a track to move the cursor</source>
        <translation>拖动平移，滚轮缩放，双击全览，单击轨迹移动光标</translation>
    </message>
    <message>
        <location line="+439"/>
        <source>start %1°</source>
        <translation>起点 %1°</translation>
    </message>
    <message>
        <location line="+215"/>
        <source>%1 (%2 m)</source>
        <translation>%1（%2 m）</translation>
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
        <translation>北</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>x %1 m   y %2 m</source>
        <translation>x %1 m   y %2 m</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>waiting for the first epochs…</source>
        <translation>正在等待最初的历元…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no walk: open a file or connect</source>
        <translation>无行走记录：请打开文件或连接设备</translation>
    </message>
</context>
<context>
    <name>footnav::ui::LaneStrip</name>
    <message>
        <location filename="../ui/zupt_panel.cpp" line="+25"/>
        <source>raw</source>
        <translation>原始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stance</source>
        <translation>支撑相</translation>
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
        <translation>保持不变</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Link settings</source>
        <translation>链路设置</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The module&apos;s default</source>
        <translation>模块的默认值</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The rate of the FNB1 start command the Commands menu sends on connect (footnav-cli --start-rate)</source>
        <translation>“命令”菜单在连接时发送的 FNB1 开始命令的速率（footnav-cli --start-rate）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FNB1 start rate:</source>
        <translation>FNB1 开始速率：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>x-IMU3: the inertial rate to set on connect (--ximu3-rate)</source>
        <translation>x-IMU3：连接时设置的惯性数据速率（--ximu3-rate）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 inertial rate:</source>
        <translation>x-IMU3 惯性数据速率：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: the magnetometer rate to set on connect (--ximu3-mag-rate)</source>
        <translation>x-IMU3：连接时设置的磁力计速率（--ximu3-mag-rate）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 magnetometer rate:</source>
        <translation>x-IMU3 磁力计速率：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Binary</source>
        <translation>二进制</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ASCII</source>
        <translation>ASCII</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x-IMU3: the data messages to ask for (--ximu3-form)</source>
        <translation>x-IMU3：请求的数据消息格式（--ximu3-form）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 data messages:</source>
        <translation>x-IMU3 数据消息：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Only identify the device; change none of its settings</source>
        <translation>仅识别设备，不更改其任何设置</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: --ximu3-keep-settings</source>
        <translation>x-IMU3：--ximu3-keep-settings</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>x-IMU3 settings:</source>
        <translation>x-IMU3 设置：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 g</source>
        <translation>%1 g</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>x-IMU3: the accelerometer&apos;s range, for the clipping count (--accel-range; 16 g on units made before 2020)</source>
        <translation>x-IMU3：加速度计量程，用于削顶计数（--accel-range；2020 年以前的设备为 16 g）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>x-IMU3 accelerometer range:</source>
        <translation>x-IMU3 加速度计量程：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Applies at the next connect.</source>
        <translation>下次连接时生效。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+125"/>
        <location line="+882"/>
        <source>Messages</source>
        <translation>消息</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Raw sensors</source>
        <translation>原始传感器</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Attitude</source>
        <translation>姿态</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ZUPT detector</source>
        <translation>零速检测 (ZUPT)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Floor plan</source>
        <translation>平面图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Errors and OEKF internals</source>
        <translation>误差与 OEKF 内部量</translation>
    </message>
    <message>
        <location line="-761"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open walk…</source>
        <translation>打开行走记录(&amp;O)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start the &amp;demo</source>
        <translation>启动演示(&amp;D)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rena&amp;me the last recording…</source>
        <translation>重命名上一次录制(&amp;M)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rename the recording</source>
        <translation>重命名录制文件</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Settings…</source>
        <translation>设置(&amp;S)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Dismiss the &quot;before&quot; tracks</source>
        <translation>清除“之前”的轨迹</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Playback</source>
        <translation>回放(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause</source>
        <translation>播放 / 暂停</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Follow the newest sample</source>
        <translation>跟随最新样本</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About footnav</source>
        <translation>关于 footnav(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>About footnav</source>
        <translation>关于 footnav</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;b&gt;footnav&lt;/b&gt; %1&lt;br&gt;Ground station for foot-mounted inertial navigation: INS, KF and OEKF side by side.</source>
        <translation>&lt;b&gt;footnav&lt;/b&gt; %1&lt;br&gt;足部惯性导航地面站：INS、KF 与 OEKF 并列对比。</translation>
    </message>
    <message>
        <location line="+140"/>
        <source>Recorded to %1. File ▸ Rename the last recording… gives it another name.</source>
        <translation>已录制到 %1。可用 文件 ▸ 重命名上一次录制… 改名。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot record: the folder %1 cannot be made.</source>
        <translation>无法录制：无法创建文件夹 %1。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Recording to %1 (and its raw bytes beside it); rename it once stopped.</source>
        <translation>正在录制到 %1（原始字节保存在其旁）；停止后可重命名。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>There is no finished recording to rename (stop the recording first).</source>
        <translation>没有已完成的录制可重命名（请先停止录制）。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Not renamed: %1 exists already.</source>
        <translation>未重命名：%1 已存在。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Could not rename %1 to %2.</source>
        <translation>无法将 %1 重命名为 %2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The log is now %1, but its raw capture %2 could not be renamed.</source>
        <translation>日志现为 %1，但其原始捕获 %2 无法重命名。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The recording is now %1</source>
        <translation>录制文件现为 %1</translation>
    </message>
    <message>
        <location line="+181"/>
        <source>Unsaved checkpoints</source>
        <translation>未保存的检查点</translation>
    </message>
    <message numerus="yes">
        <location line="+1"/>
        <source>%n checkpoint(s) placed on the plan are not saved. Save them before quitting?</source>
        <translation>
            <numerusform>平面图上放置的 %n 个检查点尚未保存。退出前保存吗？</numerusform>
        </translation>
    </message>
    <message>
        <location line="+78"/>
        <source>open a floor plan (File ▸ Open floor plan…), then in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of its origin</source>
        <translation>先打开平面图（文件 ▸ 打开平面图…），再在 文件 ▸ 标定平面图… 中勾选“地理锚点”并输入其原点的纬度和经度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>in File ▸ Calibrate floor plan… tick &quot;Anchor on the globe&quot; and type the latitude and longitude of the plan&apos;s origin</source>
        <translation>在 文件 ▸ 标定平面图… 中勾选“地理锚点”并输入平面图原点的纬度和经度</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 needs the plan&apos;s place on the globe, and there is none: %2. The track CSV needs no anchor.</source>
        <translation>%1 需要平面图在地球上的位置，但尚未设置：%2。轨迹 CSV 不需要锚点。</translation>
    </message>
    <message>
        <location line="+246"/>
        <source>Source</source>
        <translation>数据源</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample rate measured over the last second (module clock for files)</source>
        <translation>最近一秒测得的采样率（文件按模块时钟计）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples received or loaded</source>
        <translation>已接收或已加载的样本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples lost on the link (sequence gaps) or in the log (time gaps)</source>
        <translation>链路上丢失的样本（序号间断）或日志中丢失的样本（时间间断）</translation>
    </message>
    <message>
        <location line="-354"/>
        <location line="+355"/>
        <source>Frames whose CRC failed, and text lines that did not parse</source>
        <translation>CRC 校验失败的帧以及无法解析的文本行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share of epochs in stance (last 10 s live, whole walk on replay)</source>
        <translation>处于支撑相的历元比例（实时为最近 10 s，回放为整段行走）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+270"/>
        <source>, saved beside %1</source>
        <translation>，已保存在 %1 旁</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Start x %1 m, y %2 m, heading %3°%4</source>
        <translation>起点 x %1 米，y %2 米，航向 %3°%4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Start set; the map estimator needs a calibrated floor plan (File ▸ Open floor plan, Calibrate floor plan).</source>
        <translation>起点已设置；地图估计器需要已标定的平面图（文件 ▸ 打开平面图、标定平面图）。</translation>
    </message>
    <message numerus="yes">
        <location line="+27"/>
        <source>Map estimator: the walk was lost (every particle&apos;s step crossed a wall) and the particles were re-initialised around the last estimate; %n time(s) so far, the last at %1 s. Check the start pose and the wall threshold.</source>
        <translation>
            <numerusform>地图估计器：行走轨迹丢失（每个粒子的步伐都穿过了墙体），粒子已在最后的估计附近重新初始化；迄今 %n 次，最近一次在 %1 秒。请检查起点位姿和墙体阈值。</numerusform>
        </translation>
    </message>
    <message>
        <location line="-967"/>
        <source>no walk</source>
        <translation>无行走记录</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>footnav — %1</source>
        <translation>footnav — %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open a walk</source>
        <translation>打开行走记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Walk logs (*.csv *.txt *.fnraw *.raw *.bin);;All files (*)</source>
        <translation>行走日志 (*.csv *.txt *.fnraw *.raw *.bin);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Reading %p%</source>
        <translation>读取中 %p%</translation>
    </message>
    <message>
        <location line="-126"/>
        <source>footnav walk log (*.csv)</source>
        <translation>footnav 行走日志 (*.csv)</translation>
    </message>
    <message>
        <location line="+281"/>
        <source>%1 %p%</source>
        <translation>%1 %p%</translation>
    </message>
    <message>
        <location line="+105"/>
        <source>No source</source>
        <translation>无数据源</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>● Connected: %1</source>
        <translation>● 已连接：%1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>○ Not connected: %1</source>
        <translation>○ 未连接：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Replay: %1</source>
        <translation>回放：%1</translation>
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
        <translation>%1 个样本</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>lost %1</source>
        <translation>丢失 %1</translation>
    </message>
    <message>
        <location line="-320"/>
        <location line="+321"/>
        <source>CRC errors %1</source>
        <translation>CRC 错误 %1</translation>
    </message>
    <message>
        <location line="-320"/>
        <location line="+326"/>
        <source>stance %1 %</source>
        <translation>支撑相 %1 %</translation>
    </message>
    <message numerus="yes">
        <location line="-328"/>
        <location line="+319"/>
        <source>lost %1, %n gap(s) held</source>
        <translation>
            <numerusform>丢失 %1，%n 处间断已保持</numerusform>
        </translation>
    </message>
    <message>
        <location line="+71"/>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tracks (CSV)…</source>
        <translation>轨迹 (CSV)…</translation>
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
        <translation>报告 (PDF)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the report</source>
        <translation>保存报告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PDF document (*.pdf)</source>
        <translation>PDF 文档 (*.pdf)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Paper figures (Figures 8-17, Tables 2-4)…</source>
        <translation>论文图表（图 8-17，表 2-4）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Folder for the paper figures</source>
        <translation>论文图表的文件夹</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Screenshot of the window…</source>
        <translation>窗口截图…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the window</source>
        <translation>窗口</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Screenshot of panel</source>
        <translation>面板截图</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Folder for the track files</source>
        <translation>轨迹文件的保存文件夹</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Export the tracks</source>
        <translation>导出轨迹</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 files (*.%2)</source>
        <translation>%1 文件 (*.%2)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Save a screenshot of %1</source>
        <translation>保存%1的截图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>PNG 图像 (*.png);;SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exporting…</source>
        <translation>正在导出…</translation>
    </message>
    <message>
        <location line="-51"/>
        <location line="+66"/>
        <location line="+15"/>
        <location line="+20"/>
        <source>There is no walk to export.</source>
        <translation>没有可导出的行走记录。</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>Wrote %n paper figure(s) and table(s) to %1</source>
        <translation>
            <numerusform>已将 %n 个论文图表写入 %1</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; not made: see README.txt</source>
        <translation>；未生成的：见 README.txt</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Paper figures not made: %1</source>
        <translation>论文图表未生成：%1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>The saved parameters could not be read (%1); the defaults are used.</source>
        <translation>无法读取已保存的参数（%1）；将使用默认值。</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Parameters saved; they apply to the next walk.</source>
        <translation>参数已保存；将应用于下一段行走。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Re-running %p%</source>
        <translation>重新运行中 %p%</translation>
    </message>
    <message>
        <location line="+102"/>
        <source>Open &amp;floor plan…</source>
        <translation>打开平面图(&amp;F)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open a floor plan</source>
        <translation>打开平面图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Floor plans (*.png *.jpg *.jpeg *.svg);;All files (*)</source>
        <translation>平面图 (*.png *.jpg *.jpeg *.svg);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Calibrate floor plan…</source>
        <translation>标定平面图(&amp;C)…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check&amp;points</source>
        <translation>检查点(&amp;P)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open…</source>
        <translation>打开…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open checkpoints</source>
        <translation>打开检查点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Checkpoints (*.csv);;All files (*)</source>
        <translation>检查点 (*.csv);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <location line="-353"/>
        <location line="+354"/>
        <source>Save checkpoints</source>
        <translation>保存检查点</translation>
    </message>
    <message>
        <location line="-353"/>
        <location line="+354"/>
        <source>Checkpoints (*.csv)</source>
        <translation>检查点 (*.csv)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Ctrl+click on the plan adds one, Ctrl+Shift+click removes one</source>
        <translation>在平面图上 Ctrl+单击添加一个，Ctrl+Shift+单击删除一个</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not read the floor plan %1 (PNG, JPEG or SVG).</source>
        <translation>无法读取平面图 %1（支持 PNG、JPEG 或 SVG）。</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The plan is not calibrated: shown at 1 px = 1 cm. Use File ▸ Calibrate floor plan.</source>
        <translation>平面图尚未标定：按 1 px = 1 cm 显示。请使用“文件 ▸ 标定平面图”。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Open a floor plan first (File ▸ Open floor plan).</source>
        <translation>请先打开平面图（文件 ▸ 打开平面图）。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Calibrate %1</source>
        <translation>标定 %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Plan scale %1 m/px</source>
        <translation>平面图比例尺 %1 m/px</translation>
    </message>
    <message numerus="yes">
        <location line="+13"/>
        <source>%n checkpoint(s) from %1</source>
        <translation>
            <numerusform>来自 %1 的 %n 个检查点</numerusform>
        </translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Checkpoints saved to %1</source>
        <translation>检查点已保存到 %1</translation>
    </message>
</context>
<context>
    <name>footnav::ui::PlanCalibrationDialog</name>
    <message>
        <location filename="../ui/plan_calibration.cpp" line="+95"/>
        <source>unknown key &apos;%1&apos; in the plan calibration</source>
        <translation>平面图标定中有未知键“%1”</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&apos;format&apos; must be &quot;%1&quot;</source>
        <translation>“format”必须为 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;metres_per_pixel&apos; must be a number of at least 0</source>
        <translation>“metres_per_pixel”必须是不小于 0 的数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;origin_px&apos; must be two numbers [x, y]</source>
        <translation>“origin_px”必须是两个数 [x, y]</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;rotation_deg&apos; must be a number</source>
        <translation>“rotation_deg”必须是数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;image_size&apos; must be two numbers [width, height]</source>
        <translation>“image_size”必须是两个数 [width, height]</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unknown key &apos;anchor.%1&apos; in the plan calibration</source>
        <translation>平面图标定中有未知键“anchor.%1”</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&apos;anchor&apos; needs latitude_deg in [-90, 90] and longitude_deg in [-180, 180]</source>
        <translation>“anchor”要求 latitude_deg 在 [-90, 90] 内、longitude_deg 在 [-180, 180] 内</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Could not save the calibration to %1: %2</source>
        <translation>无法将标定保存到 %1：%2</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: cannot read (%2)</source>
        <translation>%1：无法读取（%2）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: not a JSON object (%2)</source>
        <translation>%1：不是 JSON 对象（%2）</translation>
    </message>
    <message>
        <location line="+109"/>
        <source>Could not save the checkpoints to %1: %2</source>
        <translation>无法将检查点保存到 %1：%2</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Calibrate floor plan</source>
        <translation>标定平面图</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Click two points whose real distance you know, type the distance and press Apply scale. Right-click to put the origin (local 0, 0).</source>
        <translation>单击两个已知实际距离的点，输入距离后按“应用比例尺”。右键单击设置原点（本地坐标 0, 0）。</translation>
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
        <translation> °</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Apply scale</source>
        <translation>应用比例尺</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Distance between the two points:</source>
        <translation>两点间距离：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Rotation of the image&apos;s x axis from east:</source>
        <translation>图像 x 轴相对东向的旋转角：</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Origin (local 0, 0) in the image:</source>
        <translation>原点（本地坐标 0, 0）在图像中的位置：</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Anchor on the globe (for GeoJSON, GPX, KML)</source>
        <translation>地理锚点（用于 GeoJSON、GPX、KML）</translation>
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
        <translation>平面图本地 +y 轴的方向，自真北顺时针计的度数。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Latitude of the origin:</source>
        <translation>原点纬度：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Longitude of the origin:</source>
        <translation>原点经度：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Heading of +y from true north:</source>
        <translation>+y 轴相对真北的航向：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Ellipsoidal height:</source>
        <translation>椭球高：</translation>
    </message>
    <message>
        <location line="+131"/>
        <source>Type the latitude and longitude of the origin: the anchor is saved once they are set (0 N, 0 E counts as not set).</source>
        <translation>请输入原点的纬度和经度：设置后才保存锚点（0°N、0°E 视为未设置）。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Click point %1 of 2.</source>
        <translation>请单击第 %1 个点（共 2 个）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The points are %1 px apart.</source>
        <translation>两点相距 %1 px。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scale: %1 m/px (%2 px/m).</source>
        <translation>比例尺：%1 m/px（%2 px/m）。</translation>
    </message>
</context>
<context>
    <name>footnav::ui::RawPanel</name>
    <message>
        <location filename="../ui/raw_panel.cpp" line="+16"/>
        <source>Live window:</source>
        <translation>实时窗口时长：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How much of the live stream the time plots show</source>
        <translation>时间曲线显示的实时数据时长</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Denoised</source>
        <translation>去噪</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Overlay the wavelet-denoised accelerometer and gyroscope (the prefilter&apos;s settings)</source>
        <translation>叠加小波去噪后的加速度计和陀螺仪（使用预滤波器的设置）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Wavelet-denoised accelerometer and gyroscope overlaid</source>
        <translation>已叠加小波去噪后的加速度计和陀螺仪</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not denoised: %1</source>
        <translation>未去噪：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Accelerometer</source>
        <translation>加速度计</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Gyroscope</source>
        <translation>陀螺仪</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Magnetometer</source>
        <translation>磁力计</translation>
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
        <translation>%1 去噪</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>no magnetometer in this walk</source>
        <translation>此行走记录没有磁力计数据</translation>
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
        <translation>开</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>off</source>
        <translation>关</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1
Default: %2 %3
Profile key: %4</source>
        <translation>%1
默认值：%2 %3
配置键：%4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Allowed: %1 %2</source>
        <translation>允许范围：%1 %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>default: %1</source>
        <translation>默认：%1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Language:</source>
        <translation>语言：</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The window&apos;s language; takes effect when applied.</source>
        <translation>窗口界面语言；应用后生效。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Reset to defaults</source>
        <translation>恢复默认值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Load profile…</source>
        <translation>加载参数配置…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save profile…</source>
        <translation>保存参数配置…</translation>
    </message>
    <message>
        <location line="+95"/>
        <source>%1 = %2 is not a finite number: not applied, %1 stays %3.</source>
        <translation>%1 = %2 不是有限数值：未应用，%1 保持为 %3。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 = %2 is below %3 %4: not applied, %1 stays %5.</source>
        <translation>%1 = %2 低于 %3 %4：未应用，%1 保持为 %5。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 = %2 is outside %3..%4 %5: not applied, %1 stays %6.</source>
        <translation>%1 = %2 超出 %3..%4 %5：未应用，%1 保持为 %6。</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>The profile was not loaded: %1</source>
        <translation>未加载参数配置：%1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The profile was not saved: %1</source>
        <translation>未保存参数配置：%1</translation>
    </message>
    <message>
        <location line="+35"/>
        <location line="+4"/>
        <source>Load profile</source>
        <translation>加载参数配置</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>footnav profiles (*.json);;All files (*)</source>
        <translation>footnav 参数配置 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+5"/>
        <source>Save profile</source>
        <translation>保存参数配置</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>footnav profiles (*.json)</source>
        <translation>footnav 参数配置 (*.json)</translation>
    </message>
</context>
<context>
    <name>footnav::ui::TimelineBar</name>
    <message>
        <location filename="../ui/timeline_bar.cpp" line="+72"/>
        <source>Timeline</source>
        <translation>时间轴</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play / pause the replay (Space)</source>
        <translation>播放 / 暂停回放（空格键）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Max</source>
        <translation>最快</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Replay speed; Max shows the whole walk at once</source>
        <translation>回放速度；“最快”一次显示整段行走</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Scrub through the walk</source>
        <translation>拖动浏览整段行走</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>● Live</source>
        <translation>● 实时</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Follow the newest sample</source>
        <translation>跟随最新样本</translation>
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
        <translation>支撑相：–</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>⚠ Almost no stance detected: is the module on the foot? Are the thresholds right?</source>
        <translation>⚠ 几乎未检测到支撑相：模块是否佩戴在脚上？阈值是否正确？</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>|a| specific force</source>
        <translation>|a| 比力</translation>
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
        <translation>|ω| 与 |a| 的方差</translation>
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
        <translation>自适应 T ω</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Detector</source>
        <translation>检测器</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Velocity of:</source>
        <translation>速度来自：</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Velocity (ZUPT-corrected), stance shaded</source>
        <translation>速度（零速修正后），静止区间加阴影</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>east</source>
        <translation>东</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>north</source>
        <translation>北</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>up</source>
        <translation>天</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ground speed</source>
        <translation>地速</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Velocity</source>
        <translation>速度</translation>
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
        <translation>支撑相：%1 %</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <location filename="../ui/main.cpp" line="+75"/>
        <source>Ground station for foot-mounted inertial navigation.</source>
        <translation>足部惯性导航地面站。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Walk log or raw capture to open.</source>
        <translation>要打开的行走日志或原始采集文件。</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Open on the built-in demo.</source>
        <translation>以内置演示启动。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Connect to a serial port.</source>
        <translation>连接到串口。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Baud rate for --connect.</source>
        <translation>--connect 使用的波特率。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Open this floor plan first (its calibration beside it); the map estimator runs on it.</source>
        <translation>先打开此平面图（其标定文件在旁边）；地图估计器在其上运行。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save a screenshot of the window.</source>
        <translation>保存窗口截图。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Seconds before the screenshot (default 5).</source>
        <translation>截图前等待的秒数（默认 5）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Quit after this many seconds.</source>
        <translation>经过这么多秒后退出。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Process FILE as the window does, write its exports (track CSVs, zupt.csv, metrics.json, report.pdf) to DIR and quit; no display needed.</source>
        <translation>像窗口一样处理 FILE，将其导出文件（轨迹 CSV、zupt.csv、metrics.json、report.pdf）写入 DIR 后退出；无需显示器。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>With --export: the truth file.</source>
        <translation>与 --export 一起使用：真值文件。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>With --export: the checkpoint file.</source>
        <translation>与 --export 一起使用：检查点文件。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>With --export: parameters (JSON) instead of the saved ones.</source>
        <translation>与 --export 一起使用：使用该参数文件（JSON）代替已保存的参数。</translation>
    </message>
</context>
</TS>
