<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>QObject</name>
    <message>
        <source>No motion is open.</source>
        <translation>没有打开的运动数据。</translation>
    </message>
    <message>
        <source>%1: cannot read the file</source>
        <translation>%1：无法读取该文件</translation>
    </message>
    <message>
        <source>Joint mapping not loaded</source>
        <translation>未加载关节映射</translation>
    </message>
    <message>
        <source>The analysis is unchanged. The format: docs/file-formats.md, &quot;Joint mapping JSON&quot;.</source>
        <translation>分析保持不变。格式见 docs/file-formats.md 的“Joint mapping JSON”一节。</translation>
    </message>
    <message>
        <source>Load joint mapping</source>
        <translation>加载关节映射</translation>
    </message>
    <message>
        <source>Joint mapping (*.json);;All files (*)</source>
        <translation>关节映射 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Use current frame as &amp;zero</source>
        <translation>以当前帧为零位(&amp;Z)</translation>
    </message>
    <message>
        <source>Every joint reads zero at the frame shown, except the shoulder&apos;s elevation (kinema analyze --reference-frame N)</source>
        <translation>除肩关节上举外，所有关节在当前帧读数为零（kinema analyze --reference-frame N）</translation>
    </message>
    <message>
        <source>&amp;Neutral from the motion</source>
        <translation>由运动求中立位(&amp;N)</translation>
    </message>
    <message>
        <source>The default: the zero found from the motion itself (knee and elbow axes from the frames where they bend, feet levelled where they stand flat)</source>
        <translation>默认方式：由运动本身确定零位（膝、肘的轴取自其屈曲的帧，足在平放时取水平）</translation>
    </message>
    <message>
        <source>Load joint &amp;mapping…</source>
        <translation>加载关节映射(&amp;M)…</translation>
    </message>
    <message>
        <source>A JSON file naming which joint is the pelvis, each hip, knee, ... when the names do not say (kinema analyze --mapping FILE)</source>
        <translation>当关节名称无法识别时，用 JSON 文件指明哪个关节是骨盆、各侧髋、膝……（kinema analyze --mapping FILE）</translation>
    </message>
    <message>
        <source>&amp;Clear joint mapping</source>
        <translation>清除关节映射(&amp;C)</translation>
    </message>
    <message>
        <source>Frame &amp;all</source>
        <translation>显示全部(&amp;A)</translation>
    </message>
    <message>
        <source>Show the whole clip and every lane&apos;s whole angle range</source>
        <translation>显示整段数据及每条曲线的全部角度范围</translation>
    </message>
    <message>
        <source>&amp;Frame chosen range</source>
        <translation>显示所选范围(&amp;F)</translation>
    </message>
    <message>
        <source>Show the range of frames chosen on the timeline</source>
        <translation>显示在时间轴上选定的帧范围</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>放大(&amp;I)</translation>
    </message>
    <message>
        <source>Show a shorter time span</source>
        <translation>显示更短的时间段</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>缩小(&amp;O)</translation>
    </message>
    <message>
        <source>Show a longer time span</source>
        <translation>显示更长的时间段</translation>
    </message>
    <message>
        <source>&amp;Edit curve</source>
        <translation>编辑曲线(&amp;E)</translation>
    </message>
    <message>
        <source>Fit Bézier keys to the selected joint&apos;s curve over the frames in view and edit them</source>
        <translation>对所选关节在可见帧内的曲线拟合贝塞尔关键点并编辑</translation>
    </message>
    <message>
        <source>&amp;Delete selected keys</source>
        <translation>删除所选关键点(&amp;D)</translation>
    </message>
    <message>
        <source>Remove the selected keys of the edited curve</source>
        <translation>删除所编辑曲线中选中的关键点</translation>
    </message>
    <message>
        <source>&amp;Copy chart as image</source>
        <translation>将图表复制为图像(&amp;C)</translation>
    </message>
    <message>
        <source>Put the chart as it is shown on the clipboard</source>
        <translation>将当前显示的图表放到剪贴板</translation>
    </message>
    <message>
        <source>&amp;Key time and value…</source>
        <translation>关键点时间和数值(&amp;K)…</translation>
    </message>
    <message>
        <source>Type the selected key&apos;s time and angle</source>
        <translation>输入所选关键点的时间和角度</translation>
    </message>
    <message>
        <source>Key time</source>
        <translation>关键点时间</translation>
    </message>
    <message>
        <source>Time (% of the gait cycle):</source>
        <translation>时间（步态周期的 %）：</translation>
    </message>
    <message>
        <source>Time (s):</source>
        <translation>时间（秒）：</translation>
    </message>
    <message>
        <source>Key value</source>
        <translation>关键点数值</translation>
    </message>
    <message>
        <source>Angle (°):</source>
        <translation>角度（°）：</translation>
    </message>
    <message>
        <source>Copy left to &amp;right (half a cycle later)</source>
        <translation>左侧复制到右侧(&amp;R)（延后半个周期）</translation>
    </message>
    <message>
        <source>The right side&apos;s curve becomes the left&apos;s, shifted by 50 % of the gait cycle</source>
        <translation>右侧曲线改为左侧曲线，并平移步态周期的 50 %</translation>
    </message>
    <message>
        <source>Key &amp;handle type</source>
        <translation>关键点控制柄类型(&amp;H)</translation>
    </message>
    <message>
        <source>Auto-clamped (no overshoot)</source>
        <translation>自动限幅（无过冲）</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Aligned</source>
        <translation>对齐</translation>
    </message>
    <message>
        <source>Free (broken tangent)</source>
        <translation>自由（切线断开）</translation>
    </message>
    <message>
        <source>Vector (towards the neighbours)</source>
        <translation>矢量（指向相邻点）</translation>
    </message>
    <message>
        <source>Flat</source>
        <translation>水平</translation>
    </message>
    <message>
        <source>&amp;Large text and lines</source>
        <translation>大号文字和线条(&amp;L)</translation>
    </message>
    <message>
        <source>For a classroom projector</source>
        <translation>用于教室投影仪</translation>
    </message>
    <message>
        <source>Replace the file?</source>
        <translation>替换该文件？</translation>
    </message>
    <message>
        <source>%1 exists. Replace it?</source>
        <translation>%1 已存在。是否替换？</translation>
    </message>
    <message>
        <source>Exported %1.</source>
        <translation>已导出 %1。</translation>
    </message>
    <message>
        <source>Open when done</source>
        <translation>完成后打开</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>导出</translation>
    </message>
    <message>
        <source>Export &amp;image…</source>
        <translation>导出图像(&amp;I)…</translation>
    </message>
    <message>
        <source>Save the 3D view (larger than the screen), the chart or the table as PNG, JPEG or TIFF</source>
        <translation>将三维视图（可大于屏幕）、图表或表格保存为 PNG、JPEG 或 TIFF</translation>
    </message>
    <message>
        <source>Export &amp;frames / animation…</source>
        <translation>导出帧序列/动画(&amp;F)…</translation>
    </message>
    <message>
        <source>Save the 3D figure over a range or a gait cycle as an animated GIF or PNG frames</source>
        <translation>将一段范围或一个步态周期内的三维人体保存为 GIF 动画或 PNG 帧序列</translation>
    </message>
    <message>
        <source>Could not compare</source>
        <translation>无法比较</translation>
    </message>
    <message>
        <source>&amp;Compare with another session…</source>
        <translation>与另一次检查比较(&amp;C)…</translation>
    </message>
    <message>
        <source>Open another capture of the same patient (before or after therapy) and compare its cycles, parameters and scores with this one</source>
        <translation>打开同一患者的另一次采集（治疗前或治疗后），将其步态周期、参数和评分与本次比较</translation>
    </message>
    <message>
        <source>Compare with another session</source>
        <translation>与另一次检查比较</translation>
    </message>
    <message>
        <source>BVH motion (*.bvh);;All files (*)</source>
        <translation>BVH 运动数据 (*.bvh);;所有文件 (*)</translation>
    </message>
    <message>
        <source>C&amp;lear the comparison</source>
        <translation>清除比较(&amp;L)</translation>
    </message>
    <message>
        <source>Show this session alone again</source>
        <translation>重新只显示本次检查</translation>
    </message>
    <message>
        <source>&amp;Detect events again</source>
        <translation>重新检测事件(&amp;D)</translation>
    </message>
    <message>
        <source>Replace the edited gait events by those found from the motion (undoable)</source>
        <translation>用从运动中检测到的事件替换已编辑的步态事件（可撤销）</translation>
    </message>
    <message>
        <source>Detect gait events again</source>
        <translation>重新检测步态事件</translation>
    </message>
    <message>
        <source>Load &amp;normal bands…</source>
        <translation>加载正常范围带(&amp;N)…</translation>
    </message>
    <message>
        <source>Compare with a lab&apos;s own normative bands (gait band JSON, docs/gait-bands.md)</source>
        <translation>与本实验室自己的常模范围带比较（步态范围带 JSON，见 docs/gait-bands.md）</translation>
    </message>
    <message>
        <source>Load normal bands</source>
        <translation>加载正常范围带</translation>
    </message>
    <message>
        <source>Gait bands (*.json);;All files (*)</source>
        <translation>步态范围带 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Could not load the bands</source>
        <translation>无法加载范围带</translation>
    </message>
    <message>
        <source>Use the &amp;shipped bands (Schwartz 2008)</source>
        <translation>使用内置范围带(&amp;S)（Schwartz 2008）</translation>
    </message>
    <message>
        <source>Typically developing children at five walking speeds (Schwartz et al. 2008)</source>
        <translation>正常发育儿童在五种步行速度下的数据（Schwartz 等，2008）</translation>
    </message>
    <message>
        <source>Copy cycle view as &amp;image</source>
        <translation>将周期视图复制为图像(&amp;I)</translation>
    </message>
    <message>
        <source>Put the gait cycle page on the clipboard</source>
        <translation>将步态周期页面放到剪贴板</translation>
    </message>
    <message>
        <source>&amp;Save cycle view as PNG…</source>
        <translation>将周期视图保存为 PNG(&amp;S)…</translation>
    </message>
    <message>
        <source>Save the gait cycle page as a PNG image</source>
        <translation>将步态周期页面保存为 PNG 图像</translation>
    </message>
    <message>
        <source>Save cycle view</source>
        <translation>保存周期视图</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Could not save</source>
        <translation>无法保存</translation>
    </message>
    <message>
        <source>Could not write %1</source>
        <translation>无法写入 %1</translation>
    </message>
    <message>
        <source>%1 (built with %2)</source>
        <translation>%1（构建时为 %2）</translation>
    </message>
    <message>
        <source>windows, charts, reports</source>
        <translation>窗口、图表、报告</translation>
    </message>
    <message>
        <source>the 3D view</source>
        <translation>三维视图</translation>
    </message>
    <message>
        <source>Library</source>
        <translation>库</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>Used for</source>
        <translation>用途</translation>
    </message>
    <message>
        <source>Licence: %1.</source>
        <translation>许可：%1。</translation>
    </message>
    <message>
        <source>The built-in norm sets cannot be read: %1</source>
        <translation>无法读取内置常模集：%1</translation>
    </message>
    <message>
        <source>Clinical joint angles from BVH motion capture, compared with range-of-motion norms and the normal gait band; edited demo gaits for teaching.</source>
        <translation>由 BVH 动作捕捉计算临床关节角度，并与关节活动度常模和正常步态范围带比较；附带可编辑的教学示例步态。</translation>
    </message>
    <message>
        <source>Licence:</source>
        <translation>许可：</translation>
    </message>
    <message>
        <source>Libraries</source>
        <translation>库</translation>
    </message>
    <message>
        <source>Norm sets and their sources</source>
        <translation>常模集及其来源</translation>
    </message>
    <message>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <source>Built-in data from %1 (%2).</source>
        <translation>内置数据来自 %1（%2）。</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;About Kinema</source>
        <translation>关于 Kinema(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Demo gaits</source>
        <translation>示例步态(&amp;D)</translation>
    </message>
    <message>
        <source>(demos unavailable: %1)</source>
        <translation>（示例不可用：%1）</translation>
    </message>
    <message>
        <source>&amp;Save edited motion as…</source>
        <translation>将编辑后的运动另存为(&amp;S)…</translation>
    </message>
    <message>
        <source>Save gait &amp;curve set as…</source>
        <translation>将步态曲线集另存为(&amp;C)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Copy deviation table</source>
        <translation>复制偏差表(&amp;C)</translation>
    </message>
    <message>
        <source>Save edited motion as</source>
        <translation>将编辑后的运动另存为</translation>
    </message>
    <message>
        <source>BVH motion (*.bvh)</source>
        <translation>BVH 运动数据 (*.bvh)</translation>
    </message>
    <message>
        <source>Replace the captured file?</source>
        <translation>替换原始采集文件？</translation>
    </message>
    <message>
        <source>%1 is the captured file. Replacing it loses the measured data; the edits are normally saved to a new file.</source>
        <translation>%1 是原始采集文件。替换它会丢失测量数据；编辑结果通常保存到新文件。</translation>
    </message>
    <message>
        <source>Unsaved edits</source>
        <translation>未保存的编辑</translation>
    </message>
    <message>
        <source>The edits of %1 are not saved. Save the edited motion first?</source>
        <translation>%1 的编辑尚未保存。是否先保存编辑后的运动？</translation>
    </message>
    <message>
        <source>Export &amp;report…</source>
        <translation>导出报告(&amp;R)…</translation>
    </message>
    <message>
        <source>Write a PDF report of this motion: the patient and session, the deviation table, a page per joint with its curves and the 3D figure, the gait pages</source>
        <translation>为本运动生成 PDF 报告：患者和检查信息、偏差表、每个关节一页（含曲线和三维人体）、步态页</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>设置(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Lines (stick figure)</source>
        <translation>线条(&amp;L)（火柴人）</translation>
    </message>
    <message>
        <source>&amp;Surfaces (capsules)</source>
        <translation>曲面(&amp;S)（胶囊体）</translation>
    </message>
    <message>
        <source>&amp;Mesh body</source>
        <translation>网格人体(&amp;M)</translation>
    </message>
    <message>
        <source>Load body &amp;part for the selected joint…</source>
        <translation>为所选关节加载身体部件(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;Front view</source>
        <translation>前视图(&amp;F)</translation>
    </message>
    <message>
        <source>Si&amp;de view</source>
        <translation>侧视图(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Top view</source>
        <translation>俯视图(&amp;T)</translation>
    </message>
    <message>
        <source>F&amp;ollow the pelvis</source>
        <translation>跟随骨盆(&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Reset camera</source>
        <translation>重置相机(&amp;R)</translation>
    </message>
    <message>
        <source>Floor &amp;shadow</source>
        <translation>地面阴影(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Trail of the selected joint</source>
        <translation>所选关节的轨迹(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Play / pause</source>
        <translation>播放/暂停(&amp;P)</translation>
    </message>
    <message>
        <source>Step &amp;forward</source>
        <translation>前进一帧(&amp;F)</translation>
    </message>
    <message>
        <source>Step &amp;back</source>
        <translation>后退一帧(&amp;B)</translation>
    </message>
    <message>
        <source>Known flaws of this table: too permissive for hip flexion (145° against 120–125° in AAOS, Merck and VA), too strict for hip and shoulder external rotation (30° against 45–90°).</source>
        <translation>此表的已知缺陷：髋屈曲过宽（145°，而 AAOS、Merck 和 VA 为 120–125°），髋和肩外旋过严（30°，而其他为 45–90°）。</translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n 帧</numerusform>
        </translation>
    </message>
    <message>
        <source>zero at frame %1 of the timeline (kinema analyze --reference-frame %2)</source>
        <translation>零位取时间轴第 %1 帧（kinema analyze --reference-frame %2）</translation>
    </message>
    <message>
        <source>joint mapping %1 (--mapping)</source>
        <translation>关节映射 %1（--mapping）</translation>
    </message>
    <message>
        <source>&lt;b&gt;Neutral:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;中立位：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Chosen:&lt;/b&gt; %1</source>
        <translation>&lt;b&gt;已选择：&lt;/b&gt;%1</translation>
    </message>
    <message>
        <source>• … %1 more: hover here to read every note</source>
        <translation>• ……另有 %1 条：鼠标悬停此处可阅读全部说明</translation>
    </message>
    <message>
        <source>• within %1° of the Z-X-Y gimbal lock (abduction near ±90°, flexion and rotation unreliable there): %2</source>
        <translation>• 距 Z-X-Y 万向节锁 %1° 以内（外展接近 ±90°，此时屈曲和旋转不可靠）：%2</translation>
    </message>
    <message>
        <source>frames %1–%2 of %3 analysed</source>
        <translation>已分析第 %1–%2 帧（共 %3 帧）</translation>
    </message>
    <message>
        <source> (the first, a held reference pose, left out)</source>
        <translation>（第一帧为保持的参考姿势，已排除）</translation>
    </message>
    <message>
        <source> (the first %1, a held reference pose, left out)</source>
        <translation>（前 %1 帧为保持的参考姿势，已排除）</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2; borderline within %3°, (0, 0) entries ±%4°. Click a cell: its worst frame.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;：%2；超出 %3° 以内为临界，(0, 0) 项允许 ±%4°。单击单元格可跳到其最差帧。</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;b&gt;Notes:&lt;/b&gt;</source>
        <translation>&lt;br&gt;&lt;b&gt;说明：&lt;/b&gt;</translation>
    </message>
    <message>
        <source>&lt;br&gt;The command line gives the same numbers: kinema analyze FILE%1%2 --norms %3</source>
        <translation>&lt;br&gt;命令行给出相同的数值：kinema analyze FILE%1%2 --norms %3</translation>
    </message>
    <message>
        <source>within the norm (%1)</source>
        <translation>在常模范围内（%1）</translation>
    </message>
    <message>
        <source>borderline (%1)</source>
        <translation>临界（%1）</translation>
    </message>
    <message>
        <source>outside the norm (%1)</source>
        <translation>超出常模范围（%1）</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>未分析</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>%1 gait cycle, frames %2-%3 (%4-%5 s)</source>
        <translation>%1步态周期，第 %2-%3 帧（%4-%5 秒）</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>frames %1-%2 (0-based; %3-%4 s)</source>
        <translation>第 %1-%2 帧（从 0 起计；%3-%4 秒）</translation>
    </message>
    <message>
        <source>frame %1 (0-based) of %2, %3 s</source>
        <translation>第 %1 帧（从 0 起计，共 %2 帧），%3 秒</translation>
    </message>
    <message>
        <source>%1, %2, %3, %4 view</source>
        <translation>%1，%2，%3，%4视图</translation>
    </message>
    <message>
        <source>3D figure</source>
        <translation>三维人体</translation>
    </message>
    <message>
        <source>chart</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>deviation table</source>
        <translation>偏差表</translation>
    </message>
    <message>
        <source>Gait: spatio-temporal parameters and scores</source>
        <translation>步态：时空参数和评分</translation>
    </message>
    <message>
        <source>Normative band: %1 (%2).</source>
        <translation>常模范围带：%1（%2）。</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>双侧</translation>
    </message>
    <message>
        <source>Symmetry index %</source>
        <translation>对称指数 %</translation>
    </message>
    <message>
        <source>Gait Profile Score and Movement Analysis Profile</source>
        <translation>步态概况评分（GPS）和运动分析概况（MAP）</translation>
    </message>
    <message>
        <source>No scores: %1</source>
        <translation>无评分：%1</translation>
    </message>
    <message>
        <source>GPS %1° (left %2°, right %3°): the RMS difference from the band&apos;s mean over %4 points of the cycle, against %5; a change of more than %6° is clinically meaningful (Baker 2009).</source>
        <translation>GPS %1°（左 %2°，右 %3°）：在周期的 %4 个点上与范围带均值之差的均方根，对照 %5；变化超过 %6° 具有临床意义（Baker 2009）。</translation>
    </message>
    <message>
        <source>No scores: no normative band.</source>
        <translation>无评分：没有常模范围带。</translation>
    </message>
    <message>
        <source>Bars: the Gait Variable Score of each variable, left red, right blue hatched; the dashed line is the MCID (%1°).</source>
        <translation>柱形：各变量的步态变量评分（GVS），左侧红色，右侧蓝色斜线；虚线为最小临床重要差异 MCID（%1°）。</translation>
    </message>
    <message>
        <source>Gait: kinematics over the cycle</source>
        <translation>步态：整个周期的运动学</translation>
    </message>
    <message>
        <source>Degrees in Plug-in Gait signs over 0–100 % of the cycle, from foot strike to the next; band: %1.</source>
        <translation>按 Plug-in Gait 符号约定的角度（度），覆盖周期的 0–100 %，从一次足触地到下一次；范围带：%1。</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>%1 %2 edited: frames %3–%4 (%5–%6)</source>
        <translation>%1%2已编辑：第 %3–%4 帧（%5–%6）</translation>
    </message>
    <message>
        <source>Summary</source>
        <translation>摘要</translation>
    </message>
    <message>
        <source>the motion was edited (channels without clinical angles)</source>
        <translation>运动已被编辑（无临床角度的通道）</translation>
    </message>
    <message>
        <source>Gait: parameters and scores</source>
        <translation>步态：参数和评分</translation>
    </message>
    <message>
        <source>Joint-angle and gait report</source>
        <translation>关节角度与步态报告</translation>
    </message>
    <message>
        <source>EDITED DATA ON THIS PAGE</source>
        <translation>本页含编辑过的数据</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>第 %1 页，共 %2 页</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source>Patient: %1     Born / age: %2     Session: %3     Clinician: %4</source>
        <translation>患者：%1     出生日期/年龄：%2     检查日期：%3     医师：%4</translation>
    </message>
    <message>
        <source>Motion: %1 (built into Kinema, no file)</source>
        <translation>运动数据：%1（Kinema 内置，无文件）</translation>
    </message>
    <message>
        <source>File: %1     SHA-256: %2</source>
        <translation>文件：%1     SHA-256：%2</translation>
    </message>
    <message>
        <source>Kinema %1 · made %2 · norm set: %3 [%4]</source>
        <translation>Kinema %1 · 生成于 %2 · 常模集：%3 [%4]</translation>
    </message>
    <message>
        <source>%1 (%2 only)</source>
        <translation>%1（仅%2侧）</translation>
    </message>
    <message>
        <source>; walking speed %1 m/s</source>
        <translation>；步行速度 %1 m/s</translation>
    </message>
    <message>
        <source>; GPS %1° against %2</source>
        <translation>；GPS %1°，对照 %2</translation>
    </message>
    <message>
        <source>no gait cycles: %1</source>
        <translation>无步态周期：%1</translation>
    </message>
    <message>
        <source>the motion does not walk</source>
        <translation>该运动不是步行</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Joints analysed</source>
        <translation>已分析的关节</translation>
    </message>
    <message>
        <source> (left and right unless said)</source>
        <translation>（除另有说明外均为左右两侧）</translation>
    </message>
    <message>
        <source>Norm set</source>
        <translation>常模集</translation>
    </message>
    <message>
        <source>Angle convention</source>
        <translation>角度约定</translation>
    </message>
    <message>
        <source>Joint coordinate system (Grood &amp; Suntay 1983), Z-X-Y Cardan angles of the distal segment in the proximal one, in degrees: flexion, abduction and internal rotation positive (ankle: dorsiflexion, inversion; elbow: pronation); the same signs on both sides</source>
        <translation>关节坐标系（Grood &amp; Suntay 1983），远端节段相对近端节段的 Z-X-Y 卡尔丹角，单位为度：屈曲、外展和内旋为正（踝：背屈、内翻；肘：旋前）；两侧符号相同</translation>
    </message>
    <message>
        <source>Neutral</source>
        <translation>中立位</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>容差</translation>
    </message>
    <message>
        <source>a normal value of 0° counts as ±%1°; outside by at most %2° is borderline</source>
        <translation>正常值 0° 按 ±%1° 计；超出不多于 %2° 为临界</translation>
    </message>
    <message>
        <source>Gait</source>
        <translation>步态</translation>
    </message>
    <message>
        <source>Edits</source>
        <translation>编辑</translation>
    </message>
    <message>
        <source>none: the motion as captured</source>
        <translation>无：运动数据与采集时相同</translation>
    </message>
    <message>
        <source>Notes of the analysis</source>
        <translation>分析说明</translation>
    </message>
    <message>
        <source>Item</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>Deviations from the normal range (%1)</source>
        <translation>偏离正常范围情况（%1）</translation>
    </message>
    <message>
        <source>, %1 % of frames, worst at %2</source>
        <translation>，占 %1 % 的帧，最差在 %2</translation>
    </message>
    <message>
        <source>No joint was judged against this norm set.</source>
        <translation>没有关节按此常模集判定。</translation>
    </message>
    <message>
        <source>Clinician&apos;s notes</source>
        <translation>医师备注</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source> (%1 beyond the range by %2°, %3 % of frames)</source>
        <translation>（%1超出范围 %2°，占 %3 % 的帧）</translation>
    </message>
    <message>
        <source>The vertical line marks frame %1 (%2), the worst frame of this joint%3.%4</source>
        <translation>竖线标示第 %1 帧（%2），即该关节的最差帧%3。%4</translation>
    </message>
    <message>
        <source>; the figures below show it</source>
        <translation>；下方人体图显示该帧</translation>
    </message>
    <message>
        <source> The chart shows the %1 s around it, of %2 s.</source>
        <translation>图表显示其前后 %1 秒（共 %2 秒）。</translation>
    </message>
    <message>
        <source>front</source>
        <translation>前</translation>
    </message>
    <message>
        <source>side</source>
        <translation>侧</translation>
    </message>
    <message>
        <source>3D figures left out, as asked.</source>
        <translation>按要求省略了三维人体图。</translation>
    </message>
    <message>
        <source>Left/right asymmetry (°)</source>
        <translation>左右不对称（°）</translation>
    </message>
    <message>
        <source>Needs both sides.</source>
        <translation>需要两侧数据。</translation>
    </message>
    <message>
        <source>DOF</source>
        <translation>自由度</translation>
    </message>
    <message>
        <source>range L</source>
        <translation>活动范围 左</translation>
    </message>
    <message>
        <source>range R</source>
        <translation>活动范围 右</translation>
    </message>
    <message>
        <source>L − R</source>
        <translation>左 − 右</translation>
    </message>
    <message>
        <source>peak L − R</source>
        <translation>峰值 左 − 右</translation>
    </message>
    <message>
        <source>Outside the normal range</source>
        <translation>超出正常范围</translation>
    </message>
    <message>
        <source>%1–%2, peak %3° (+%4°)</source>
        <translation>%1–%2，峰值 %3°（+%4°）</translation>
    </message>
    <message>
        <source>%1 %2 (%3): %4 s</source>
        <translation>%1侧%2（%3）：%4 秒</translation>
    </message>
    <message>
        <source>; and %1 more</source>
        <translation>；另有 %1 处</translation>
    </message>
    <message>
        <source>Within the normal range on every DOF of both sides.</source>
        <translation>两侧所有自由度均在正常范围内。</translation>
    </message>
    <message>
        <source>3D figures left out: no display to draw them with</source>
        <translation>省略了三维人体图：没有可用于绘制的显示器</translation>
    </message>
    <message>
        <source>Kinema report: %1</source>
        <translation>Kinema 报告：%1</translation>
    </message>
    <message>
        <source>Kinema report: %1, %2</source>
        <translation>Kinema 报告：%1，%2</translation>
    </message>
    <message>
        <source>Joints:</source>
        <translation>关节：</translation>
    </message>
    <message>
        <source>Curves from %1</source>
        <translation>曲线来自 %1</translation>
    </message>
    <message>
        <source>&amp;Acquisition panel</source>
        <translation>采集面板(&amp;A)</translation>
    </message>
    <message>
        <source>Show the suit&apos;s Acquisition panel</source>
        <translation>显示动捕服的采集面板</translation>
    </message>
    <message>
        <source>&amp;Connect or disconnect</source>
        <translation>连接/断开(&amp;C)</translation>
    </message>
    <message>
        <source>Ca&amp;librate</source>
        <translation>校准(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Record or stop</source>
        <translation>录制/停止(&amp;R)</translation>
    </message>
    <message>
        <source>Cop&amp;y keys</source>
        <translation>复制关键点(&amp;Y)</translation>
    </message>
    <message>
        <source>Remember the selected keys, to paste them at another time</source>
        <translation>记住所选关键点，以便粘贴到其他时间</translation>
    </message>
    <message>
        <source>&amp;Paste keys</source>
        <translation>粘贴关键点(&amp;P)</translation>
    </message>
    <message>
        <source>Add the copied keys to the edited curve, the first at the current time (one undo step)</source>
        <translation>将复制的关键点加入所编辑的曲线，第一个位于当前时间（一个撤销步骤）</translation>
    </message>
    <message>
        <source>&amp;Unify tangents</source>
        <translation>统一切线(&amp;U)</translation>
    </message>
    <message>
        <source>Make the selected keys&apos; broken tangents (Alt-drag on a handle) one again: handle type Aligned</source>
        <translation>将所选关键点断开的切线（按住 Alt 拖动控制柄所致）重新合为一条：控制柄类型改为“对齐”</translation>
    </message>
    <message>
        <source>Lock right cursor to left + &amp;50 %</source>
        <translation>锁定右光标线 = 左 + 50 %(&amp;5)</translation>
    </message>
    <message>
        <source>On a gait curve set: keep the right cursor line half a cycle after the left while either is dragged</source>
        <translation>用于步态曲线集：拖动任一条光标线时，使右光标线始终比左光标线晚半个周期</translation>
    </message>
    <message>
        <source>Right cursor line 1 % earlier</source>
        <translation>右光标线提前 1 %</translation>
    </message>
    <message>
        <source>Move the right cursor line back by 1 % of the gait cycle (locked: the frame moves with it)</source>
        <translation>将右光标线向前移动步态周期的 1 %（锁定时当前帧随之移动）</translation>
    </message>
    <message>
        <source>Right cursor line 1 % la&amp;ter</source>
        <translation>右光标线推后 1 %(&amp;T)</translation>
    </message>
    <message>
        <source>Move the right cursor line on by 1 % of the gait cycle (locked: the frame moves with it)</source>
        <translation>将右光标线向后移动步态周期的 1 %（锁定时当前帧随之移动）</translation>
    </message>
    <message>
        <source>Export &amp;baked motion as BVH…</source>
        <translation>将烘焙后的运动导出为 BVH(&amp;B)…</translation>
    </message>
    <message>
        <source>Write the motion as it plays (the gait&apos;s curve set baked, with every edit) to a BVH file</source>
        <translation>将正在播放的运动（由步态曲线集烘焙而成，含所有编辑）写入 BVH 文件</translation>
    </message>
    <message>
        <source>Copy c&amp;hart as image</source>
        <translation>将图表复制为图像(&amp;H)</translation>
    </message>
    <message>
        <source>Time in % of the gait &amp;cycle</source>
        <translation>以步态周期百分比显示时间(&amp;C)</translation>
    </message>
    <message>
        <source>Show one gait cycle, 0-100 %, following the current frame (a curve set&apos;s cycle, or a capture&apos;s left foot cycles); zooming or Home go back to seconds</source>
        <translation>显示一个步态周期（0–100 %），随当前帧切换周期（曲线集的周期，或采集数据的左脚周期）；缩放或按 Home 返回以秒显示</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>关闭(&amp;C)</translation>
    </message>
    <message>
        <source>Reset &amp;layout</source>
        <translation>重置布局(&amp;L)</translation>
    </message>
    <message>
        <source>Put the panels back where they were at the first start, at their first sizes</source>
        <translation>将各面板恢复到首次启动时的位置和大小</translation>
    </message>
    <message>
        <source>&amp;Presentation</source>
        <translation>演示模式(&amp;P)</translation>
    </message>
    <message>
        <source>For a classroom projector: the 3D view and the timeline alone, larger text, thicker lines</source>
        <translation>用于课堂投影：只显示三维视图和时间轴，文字更大，线条更粗</translation>
    </message>
    <message>
        <source>&amp;Full screen</source>
        <translation>全屏(&amp;F)</translation>
    </message>
    <message>
        <source>Frame the whole &amp;path</source>
        <translation>框选整条路径(&amp;P)</translation>
    </message>
    <message>
        <source>Turn Follow off and frame the whole path of the motion</source>
        <translation>关闭跟随，并框选动作的整条路径</translation>
    </message>
    <message>
        <source>Back one &amp;second</source>
        <translation>后退一秒(&amp;S)</translation>
    </message>
    <message>
        <source>Forward one seco&amp;nd</source>
        <translation>前进一秒(&amp;N)</translation>
    </message>
    <message>
        <source>Go to s&amp;tart</source>
        <translation>转到开头(&amp;T)</translation>
    </message>
    <message>
        <source>Go to &amp;end</source>
        <translation>转到结尾(&amp;E)</translation>
    </message>
    <message>
        <source>Map &amp;joints…</source>
        <translation>映射关节(&amp;J)…</translation>
    </message>
    <message>
        <source>Choose which joint is the pelvis, each hip, knee, ... from a list; the choice can be saved as a joint mapping file</source>
        <translation>从列表中选择哪个关节是骨盆、各侧髋、膝……；所选可保存为关节映射文件</translation>
    </message>
    <message>
        <source>made in Map joints…</source>
        <translation>在“映射关节…”中设置</translation>
    </message>
    <message>
        <source>Joint mapping not applied</source>
        <translation>关节映射未应用</translation>
    </message>
    <message>
        <source>%1, %2, %3 at %4 fps, %5, %6 view</source>
        <translation>%1，%2，%3，%4 fps，%5，%6视图</translation>
    </message>
    <message>
        <source>%1 left, %2 right; events %3.</source>
        <translation>左侧 %1，右侧 %2 个；事件%3。</translation>
    </message>
    <message numerus="yes">
        <source>%n cycle(s)</source>
        <translation>
            <numerusform>%n 个周期</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 s, %2 at %3 Hz; frames %4–%5 analysed</source>
        <translation>%1 秒，%2，%3 Hz；已分析第 %4–%5 帧</translation>
    </message>
    <message numerus="yes">
        <source> (the first %n frame(s) are a reference pose)</source>
        <translation>
            <numerusform>（前 %n 帧为参考姿势）</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 left, %2 right; events %3</source>
        <translation>左侧 %1，右侧 %2 个；事件%3</translation>
    </message>
</context>
<context>
    <name>kinema::cli</name>
    <message>
        <source>Run &apos;kinema %1 --help&apos; for usage.</source>
        <translation>运行 &apos;kinema %1 --help&apos; 查看用法。</translation>
    </message>
    <message>
        <source>Run &apos;kinema --help&apos; for the list of commands.</source>
        <translation>运行 &apos;kinema --help&apos; 查看命令列表。</translation>
    </message>
    <message>
        <source>internal error: %1</source>
        <translation>内部错误：%1</translation>
    </message>
    <message>
        <source>no command given</source>
        <translation>未给出命令</translation>
    </message>
    <message>
        <source>file:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>norm set:</source>
        <translation>常模集：</translation>
    </message>
    <message>
        <source>citation:</source>
        <translation>出处：</translation>
    </message>
    <message>
        <source>per joint (worst DOF):</source>
        <translation>各关节（最差自由度）：</translation>
    </message>
    <message>
        <source>left-right asymmetry (left minus right):</source>
        <translation>左右不对称（左减右）：</translation>
    </message>
    <message>
        <source>no norm in this set for:</source>
        <translation>本常模集中无以下常模：</translation>
    </message>
    <message>
        <source>note: </source>
        <translation>说明：</translation>
    </message>
    <message>
        <source>warning: </source>
        <translation>警告：</translation>
    </message>
    <message>
        <source>joints:</source>
        <translation>关节：</translation>
    </message>
    <message>
        <source>%1 (+%2 End Sites, %3 in all)</source>
        <translation>%1（另有 %2 个末端点，共 %3 个）</translation>
    </message>
    <message>
        <source>roots:</source>
        <translation>根节点：</translation>
    </message>
    <message>
        <source>channels:</source>
        <translation>通道：</translation>
    </message>
    <message>
        <source>%1 per frame</source>
        <translation>每帧 %1 个</translation>
    </message>
    <message>
        <source>%1 joints with %2</source>
        <translation>%1 个关节各有 %2 个通道</translation>
    </message>
    <message>
        <source>rotation order:</source>
        <translation>旋转顺序：</translation>
    </message>
    <message>
        <source>frames:</source>
        <translation>帧：</translation>
    </message>
    <message>
        <source>%1 present, %2 declared</source>
        <translation>实有 %1 帧，声明 %2 帧</translation>
    </message>
    <message>
        <source>frame time:</source>
        <translation>帧时长：</translation>
    </message>
    <message>
        <source>duration:</source>
        <translation>时长：</translation>
    </message>
    <message>
        <source>units:</source>
        <translation>单位：</translation>
    </message>
    <message>
        <source>warnings:</source>
        <translation>警告：</translation>
    </message>
    <message>
        <source>joint list (index parent name: channels):</source>
        <translation>关节列表（序号 父节点 名称：通道）：</translation>
    </message>
    <message>
        <source>%1: no such file</source>
        <translation>%1：文件不存在</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is neither a command nor a file.</source>
        <translation>“%1”既不是命令也不是文件。</translation>
    </message>
    <message>
        <source>Commands:</source>
        <translation>命令：</translation>
    </message>
    <message>
        <source>Run &apos;kinema FILE.bvh&apos; to open a capture in the desktop program, &apos;kinema COMMAND --help&apos; for a command&apos;s options.</source>
        <translation>运行“kinema 文件.bvh”在桌面程序中打开捕捉文件，运行“kinema 命令 --help”查看命令的选项。</translation>
    </message>
    <message>
        <source>no display (DISPLAY is not set), so the desktop program cannot start; these commands work without one: %1.</source>
        <translation>没有显示器（未设置 DISPLAY），桌面程序无法启动；以下命令无需显示器即可使用：%1。</translation>
    </message>
    <message>
        <source>gait band:</source>
        <translation>范围带：</translation>
    </message>
    <message>
        <source>%1, nearest to the walking speed %2 m/s; judged: the frames of %3 gait cycles against mean +- 2 SD at each % of the cycle</source>
        <translation>%1，与步行速度 %2 m/s 最接近；判定方式：%3 个步态周期的各帧对照周期每个 % 处的均值 ± 2 SD</translation>
    </message>
    <message>
        <source>%1, as the walking speed is not known; judged: the frames of %2 gait cycles against mean +- 2 SD at each % of the cycle</source>
        <translation>%1，因步行速度未知；判定方式：%2 个步态周期的各帧对照周期每个 % 处的均值 ± 2 SD</translation>
    </message>
    <message>
        <source>%1-%2 (%3-%4 s), %5 leading reference frames excluded</source>
        <translation>%1-%2（%3-%4 秒），已排除开头 %5 帧参考姿势</translation>
    </message>
    <message>
        <source>zero:</source>
        <translation>零位：</translation>
    </message>
    <message>
        <source>tolerance:</source>
        <translation>容差：</translation>
    </message>
    <message>
        <source>%1 deg for (0, 0) entries; borderline margin %2 deg</source>
        <translation>(0, 0) 项 %1°；临界容差 %2°</translation>
    </message>
    <message>
        <source>(0,0 +- tolerance)</source>
        <translation>（0,0 ± 容差）</translation>
    </message>
    <message>
        <source>worst %1 %2 deg beyond, %3% of frames</source>
        <translation>最差 %1 超出 %2°，占 %3% 的帧</translation>
    </message>
    <message>
        <source>range %1 vs %2 (%3)  peak %4 vs %5 (%6)</source>
        <translation>活动范围 %1 对 %2（%3）  峰值 %4 对 %5（%6）</translation>
    </message>
    <message>
        <source>--reference-frame %1 is beyond the last frame (%2 frames)</source>
        <translation>--reference-frame %1 超出了最后一帧（共 %2 帧）</translation>
    </message>
    <message>
        <source>--joints: unknown joint &apos;%1&apos; (expected hip, knee, ankle, shoulder, elbow)</source>
        <translation>--joints：未知关节 &apos;%1&apos;（应为 hip、knee、ankle、shoulder、elbow）</translation>
    </message>
    <message>
        <source>--base motion needs --skeleton FILE.bvh</source>
        <translation>--base motion 需要 --skeleton FILE.bvh</translation>
    </message>
    <message>
        <source>%1 has no motion frames to use as a base</source>
        <translation>%1 没有可用作基础的运动帧</translation>
    </message>
    <message>
        <source>--fps cannot change the frame rate of a base motion (use --base rest)</source>
        <translation>--fps 不能改变基础运动的帧率（请使用 --base rest）</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps, %4 curves, base %5</source>
        <translation>已写入 %1：%2 帧，%3 fps，%4 条曲线，基础 %5</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps, %4 curves, base %5, walking at %6 units/s</source>
        <translation>已写入 %1：%2 帧，%3 fps，%4 条曲线，基础 %5，步行速度 %6 单位/秒</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps, %4 curves, base %5, cycle %6 s</source>
        <translation>已写入 %1：%2 帧，%3 fps，%4 条曲线，基础 %5，周期 %6 秒</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames at %3 fps, %4 curves, base %5, cycle %6 s, walking at %7 units/s</source>
        <translation>已写入 %1：%2 帧，%3 fps，%4 条曲线，基础 %5，周期 %6 秒，步行速度 %7 单位/秒</translation>
    </message>
    <message>
        <source>wrote %1: %2 joints, %3 frames</source>
        <translation>已写入 %1：%2 个关节，%3 帧</translation>
    </message>
    <message>
        <source>-o OUT.bvh is required to bake a demo</source>
        <translation>烘焙示例需要 -o OUT.bvh</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames of &quot;%3&quot;</source>
        <translation>已写入 %1：“%3”的 %2 帧</translation>
    </message>
    <message>
        <source>Without a suit, &apos;kinema record --device emulator&apos; records from the software suit.</source>
        <translation>没有动捕服时，&apos;kinema record --device emulator&apos; 从软件模拟服录制。</translation>
    </message>
    <message>
        <source>%1 suit connected:</source>
        <translation>已连接 %1 套动捕服：</translation>
    </message>
    <message>
        <source>%1 suits connected:</source>
        <translation>已连接 %1 套动捕服：</translation>
    </message>
    <message>
        <source>Record from one with &apos;kinema record --device SERIAL&apos;. Opening it needs read and write access to its /dev/hidraw node (resources/udev/70-kinema-suit.rules).</source>
        <translation>用 &apos;kinema record --device SERIAL&apos; 从其中一套录制。打开它需要对其 /dev/hidraw 节点有读写权限（resources/udev/70-kinema-suit.rules）。</translation>
    </message>
    <message>
        <source>give either -o LOG.suitlog or --uhid</source>
        <translation>请给出 -o LOG.suitlog 或 --uhid 二者之一</translation>
    </message>
    <message>
        <source>--uhid needs /dev/uhid (the uhid kernel module, usually root), which this system does not have; write a log with -o LOG.suitlog instead</source>
        <translation>--uhid 需要 /dev/uhid（uhid 内核模块，通常需要 root 权限），本系统没有；请改用 -o LOG.suitlog 写入日志</translation>
    </message>
    <message>
        <source>playing %1 on a virtual suit (/dev/uhid, 1209:5EED, serial %2) for %3 s</source>
        <translation>正在虚拟动捕服（/dev/uhid，1209:5EED，序列号 %2）上播放 %1，时长 %3 秒</translation>
    </message>
    <message>
        <source>sent %1 reports</source>
        <translation>已发送 %1 个报告</translation>
    </message>
    <message>
        <source>wrote %1: %2 reports, %3 frames (%4 s at %5 Hz: %6 frames standing still, then %7 of %8), %9 chunks lost</source>
        <translation>已写入 %1：%2 个报告，%3 帧（%4 秒，%5 Hz：先静止站立 %6 帧，然后是 %8 的 %7 帧），丢失 %9 个数据块</translation>
    </message>
    <message>
        <source>replay it with: kinema record --device replay:%1 -o OUT.bvh --seconds N</source>
        <translation>回放方法：kinema record --device replay:%1 -o OUT.bvh --seconds N</translation>
    </message>
    <message>
        <source>--joints: unknown joint or angle &apos;%1&apos; (expected hip, knee, ankle, shoulder, elbow or a column such as knee_left_flexion)</source>
        <translation>--joints：未知关节或角度 &apos;%1&apos;（应为 hip、knee、ankle、shoulder、elbow 或 knee_left_flexion 这样的列名）</translation>
    </message>
    <message>
        <source>%1 expects FIRST:LAST (a half-open frame range)</source>
        <translation>%1 需要 FIRST:LAST（左闭右开的帧范围）</translation>
    </message>
    <message>
        <source>%1 %2 holds fewer than 2 frames</source>
        <translation>%1 %2 不足 2 帧</translation>
    </message>
    <message>
        <source>--reference-frame %1 is beyond the last frame</source>
        <translation>--reference-frame %1 超出了最后一帧</translation>
    </message>
    <message>
        <source>nothing to fit: none of the chosen joints was found in %1</source>
        <translation>没有可拟合的内容：在 %1 中找不到所选的任何关节</translation>
    </message>
    <message>
        <source>wrote %1: %2 curves fitted to frames %3..%4 (one gait cycle, 0-100 %) within %5 deg</source>
        <translation>已写入 %1：%2 条曲线拟合第 %3..%4 帧（一个步态周期，0-100 %），误差在 %5° 以内</translation>
    </message>
    <message>
        <source>wrote %1: %2 curves fitted to frames %3..%4 within %5 deg</source>
        <translation>已写入 %1：%2 条曲线拟合第 %3..%4 帧，误差在 %5° 以内</translation>
    </message>
    <message>
        <source>--speed %1: no such band in %2 (%3)</source>
        <translation>--speed %1：%2 中没有该范围带（%3）</translation>
    </message>
    <message>
        <source>gait:</source>
        <translation>步态：</translation>
    </message>
    <message>
        <source>%1, %2 cycles (%3 left, %4 right)</source>
        <translation>%1，%2 个周期（左侧 %3，右侧 %4）</translation>
    </message>
    <message>
        <source>events:</source>
        <translation>事件：</translation>
    </message>
    <message>
        <source>left out:</source>
        <translation>已排除：</translation>
    </message>
    <message>
        <source>frames %1-%2 (%3-%4 s): %5</source>
        <translation>第 %1-%2 帧（%3-%4 秒）：%5</translation>
    </message>
    <message>
        <source>scaling:</source>
        <translation>缩放：</translation>
    </message>
    <message>
        <source>band:</source>
        <translation>范围带：</translation>
    </message>
    <message>
        <source>note:</source>
        <translation>说明：</translation>
    </message>
    <message>
        <source>cycles:</source>
        <translation>周期：</translation>
    </message>
    <message>
        <source>spatio-temporal parameters (means over cycles; %1):</source>
        <translation>时空参数（各周期的均值；%1）：</translation>
    </message>
    <message>
        <source>scores against %1 (Baker 2009: RMS difference from the band&apos;s mean over %2 points of the cycle, degrees; MCID %3):</source>
        <translation>对照 %1 的评分（Baker 2009：周期 %2 个点上与范围带均值之差的均方根，单位为度；MCID %3）：</translation>
    </message>
    <message>
        <source>comparison: before %1, after %2 (after minus before; * beyond the MCID of %3 deg)</source>
        <translation>比较：之前 %1，之后 %2（之后减之前；* 表示超出 %3° 的 MCID）</translation>
    </message>
    <message>
        <source>events written to %1</source>
        <translation>事件已写入 %1</translation>
    </message>
    <message>
        <source>%1 s (%2 fps exact, nearest common rate %3 fps)</source>
        <translation>%1 秒（精确为 %2 fps，最接近的常用帧率为 %3 fps）</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>give --list or --show NAME</source>
        <translation>请给出 --list 或 --show NAME</translation>
    </message>
    <message>
        <source>tolerance %1 deg</source>
        <translation>容差 %1°</translation>
    </message>
    <message>
        <source>gait band: mean +- 2 SD per % of the cycle</source>
        <translation>步态范围带：周期每个 % 处的均值 ± 2 SD</translation>
    </message>
    <message>
        <source>idle: %1</source>
        <translation>空闲：%1</translation>
    </message>
    <message>
        <source>connecting: %1</source>
        <translation>正在连接：%1</translation>
    </message>
    <message>
        <source>streaming: %1</source>
        <translation>正在接收数据：%1</translation>
    </message>
    <message>
        <source>calibrating: %1</source>
        <translation>正在校准：%1</translation>
    </message>
    <message>
        <source>calibrated: %1</source>
        <translation>已校准：%1</translation>
    </message>
    <message>
        <source>recording: %1</source>
        <translation>正在录制：%1</translation>
    </message>
    <message>
        <source>disconnected: %1</source>
        <translation>连接已断开：%1</translation>
    </message>
    <message>
        <source>ended: %1</source>
        <translation>已结束：%1</translation>
    </message>
    <message>
        <source>stopped: %1</source>
        <translation>已停止：%1</translation>
    </message>
    <message>
        <source>--pose must be npose or tpose, not &quot;%1&quot;</source>
        <translation>--pose 必须为 npose 或 tpose，而不是 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>--fast is for --device emulator or replay:LOG; a suit streams in real time</source>
        <translation>--fast 用于 --device emulator 或 replay:LOG；动捕服按实时传输数据</translation>
    </message>
    <message>
        <source>no suit %1 is connected; &apos;kinema devices&apos; lists the suits, &apos;--device emulator&apos; records from the software suit</source>
        <translation>未连接动捕服 %1；&apos;kinema devices&apos; 列出已连接的动捕服，&apos;--device emulator&apos; 从软件模拟服录制</translation>
    </message>
    <message>
        <source>no suit %1 is connected (%2); &apos;kinema devices&apos; lists the suits, &apos;--device emulator&apos; records from the software suit</source>
        <translation>未连接动捕服 %1（%2）；&apos;kinema devices&apos; 列出已连接的动捕服，&apos;--device emulator&apos; 从软件模拟服录制</translation>
    </message>
    <message>
        <source>calibrating: stand still in the %1 for %2 s after a countdown of %3 s</source>
        <translation>正在校准：倒计时 %3 秒后，请以 %1 保持静止 %2 秒</translation>
    </message>
    <message>
        <source>calibrating: stand still in the %1 for %2 s</source>
        <translation>正在校准：请以 %1 保持静止 %2 秒</translation>
    </message>
    <message>
        <source>recording %1 s, %2 frames, %3 Hz, lost %4</source>
        <translation>正在录制 %1 秒，%2 帧，%3 Hz，丢帧 %4</translation>
    </message>
    <message>
        <source>the suit was never calibrated (%1); nothing was recorded</source>
        <translation>动捕服始终未完成校准（%1）；未录制任何内容</translation>
    </message>
    <message>
        <source>%1 interpolated, %2 held, %3 incomplete; lost frames %4, CRC errors %5, reconnects %6</source>
        <translation>插值 %1 帧，保持 %2 帧，不完整 %3 帧；丢帧 %4，CRC 错误 %5，重新连接 %6 次</translation>
    </message>
    <message>
        <source>recorded %1: %2 frames (%3 s at %4 Hz) from %5; %6</source>
        <translation>已录制 %1：来自 %5 的 %2 帧（%3 秒，%4 Hz）；%6</translation>
    </message>
    <message>
        <source>raw log %1, metadata %2</source>
        <translation>原始日志 %1，元数据 %2</translation>
    </message>
    <message>
        <source>the stream ended after %1 of the %2 frames asked for</source>
        <translation>数据流在要求的 %2 帧中的第 %1 帧后结束</translation>
    </message>
    <message>
        <source>--frames: &quot;%1&quot; is not a frame row (use e.g. 0,10,-1 or 5:20)</source>
        <translation>--frames：&quot;%1&quot; 不是帧行号（可用例如 0,10,-1 或 5:20）</translation>
    </message>
    <message>
        <source>--frames: row %1 is outside the %2 frames of the file</source>
        <translation>--frames：行 %1 超出了文件的 %2 帧</translation>
    </message>
    <message>
        <source>--range &quot;%1&quot;: not a frame range A:B (0-based, B excluded; e.g. 0:120 or 60:)</source>
        <translation>--range &quot;%1&quot;：不是帧范围 A:B（从 0 起计，不含 B；例如 0:120 或 60:）</translation>
    </message>
    <message>
        <source>--range %1: outside the %2 frames of the motion, or empty (A:B draws frames A to B-1, 0 &lt;= A &lt; B &lt;= %2)</source>
        <translation>--range %1：超出了运动的 %2 帧，或为空（A:B 绘制第 A 到 B-1 帧，0 &lt;= A &lt; B &lt;= %2）</translation>
    </message>
    <message>
        <source>--cycle &quot;%1&quot;: expected left or right, optionally with the cycle&apos;s number (right:2)</source>
        <translation>--cycle &quot;%1&quot;：应为 left 或 right，可附带周期编号（right:2）</translation>
    </message>
    <message>
        <source>%1: an animation is written as .gif (animated GIF) or .png (a numbered sequence)</source>
        <translation>%1：动画只能写为 .gif（GIF 动画）或 .png（编号序列）</translation>
    </message>
    <message>
        <source>%1: --cycle: no gait analysis: %2</source>
        <translation>%1：--cycle：没有步态分析：%2</translation>
    </message>
    <message>
        <source>wrote %1: %2 frames of %3x%4 at %5 fps (frames %6-%7)</source>
        <translation>已写入 %1：%2 帧 %3x%4，%5 fps（第 %6-%7 帧）</translation>
    </message>
    <message>
        <source>wrote %1: %2 pages</source>
        <translation>已写入 %1：%2 页</translation>
    </message>
    <message>
        <source>wrote %1: %2 pages, %3 sha256 %4</source>
        <translation>已写入 %1：%2 页，%3 的 sha256 为 %4</translation>
    </message>
    <message>
        <source>--time %1: outside the motion (0 to %2 s)</source>
        <translation>--time %1：超出了运动范围（0 到 %2 秒）</translation>
    </message>
    <message>
        <source>--frame %1: outside the %2 frames of the motion (0 to %3, or -1 for the last)</source>
        <translation>--frame %1：超出了运动的 %2 帧（0 到 %3，或用 -1 表示最后一帧）</translation>
    </message>
    <message>
        <source>%1: no chart: %2</source>
        <translation>%1：没有图表：%2</translation>
    </message>
    <message>
        <source>wrote %1: %2x%3, %4</source>
        <translation>已写入 %1：%2x%3，%4</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a size WIDTHxHEIGHT in pixels (e.g. 1920x1080)</source>
        <translation>&quot;%1&quot; 不是以像素为单位的尺寸 WIDTHxHEIGHT（例如 1920x1080）</translation>
    </message>
    <message>
        <source>size %1 is too small (at least 16x16)</source>
        <translation>尺寸 %1 太小（至少 16x16）</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a size WIDTHxHEIGHT</source>
        <translation>&quot;%1&quot; 不是尺寸 WIDTHxHEIGHT</translation>
    </message>
    <message>
        <source>cannot draw the 3D figure for %1: %2</source>
        <translation>无法为 %1 绘制三维人体：%2</translation>
    </message>
    <message>
        <source>no display to draw the 3D figure with (DISPLAY is not set) and no xvfb-run to start one (Debian package xvfb)</source>
        <translation>没有可用于绘制三维人体的显示器（未设置 DISPLAY），也没有可启动显示器的 xvfb-run（Debian 软件包 xvfb）</translation>
    </message>
    <message>
        <source>%1: %2 (the figure is drawn with every joint not analysed)</source>
        <translation>%1：%2（人体图照常绘制，所有关节显示为未分析）</translation>
    </message>
    <message>
        <source>cannot write %1: the folder %2 is not a folder</source>
        <translation>无法写入 %1：%2 不是文件夹</translation>
    </message>
    <message>
        <source>cannot write %1: the folder %2 does not exist</source>
        <translation>无法写入 %1：文件夹 %2 不存在</translation>
    </message>
    <message>
        <source>%1: its curves are over a gait cycle; they edit a gait made from curves (a demo gait or a .cset opened as the motion), not a capture</source>
        <translation>%1：其曲线以步态周期为时间基准；只能编辑由曲线生成的步态（示例步态或作为运动打开的 .cset），不能编辑捕捉数据</translation>
    </message>
    <message>
        <source>The following argument was not expected: %1</source>
        <translation>多余的参数：%1</translation>
    </message>
    <message>
        <source>The following arguments were not expected: %1</source>
        <translation>多余的参数：%1</translation>
    </message>
    <message>
        <source>Could not convert: %1</source>
        <translation>无法转换：%1</translation>
    </message>
    <message>
        <source>File does not exist: %1</source>
        <translation>文件不存在：%1</translation>
    </message>
    <message>
        <source>A subcommand is required</source>
        <translation>需要一个命令</translation>
    </message>
    <message>
        <source>%1 is required</source>
        <translation>缺少 %1</translation>
    </message>
    <message>
        <source>%1: Value %2 not in range %3 to %4</source>
        <translation>%1：值 %2 不在 %3 到 %4 的范围内</translation>
    </message>
    <message>
        <source>%1: %2 required %3 missing</source>
        <translation>%1：缺少 %2 个 %3 值</translation>
    </message>
</context>
<context>
    <name>kinema::cli::CmdAnalyze</name>
    <message>
        <source>joint</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>side</source>
        <translation>侧</translation>
    </message>
    <message>
        <source>dof</source>
        <translation>自由度</translation>
    </message>
    <message>
        <source>min</source>
        <translation>最小</translation>
    </message>
    <message>
        <source>max</source>
        <translation>最大</translation>
    </message>
    <message>
        <source>range</source>
        <translation>活动范围</translation>
    </message>
    <message>
        <source>norm_min</source>
        <translation>常模最小</translation>
    </message>
    <message>
        <source>norm_max</source>
        <translation>常模最大</translation>
    </message>
    <message>
        <source>outside%</source>
        <translation>超出%</translation>
    </message>
    <message>
        <source>worst_deg</source>
        <translation>最差/°</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>帧</translation>
    </message>
    <message>
        <source>time_s</source>
        <translation>时间/秒</translation>
    </message>
    <message>
        <source>eps</source>
        <translation>时段</translation>
    </message>
    <message>
        <source>severity</source>
        <translation>严重程度</translation>
    </message>
</context>
<context>
    <name>kinema::cli::CmdDevices</name>
    <message>
        <source>serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>product</source>
        <translation>产品</translation>
    </message>
    <message>
        <source>path</source>
        <translation>路径</translation>
    </message>
    <message>
        <source>usage page:usage</source>
        <translation>用途页:用途</translation>
    </message>
</context>
<context>
    <name>kinema::cli::CmdFit</name>
    <message>
        <source>curve</source>
        <translation>曲线</translation>
    </message>
    <message>
        <source>keys</source>
        <translation>关键点</translation>
    </message>
    <message>
        <source>rms_deg</source>
        <translation>均方根/°</translation>
    </message>
    <message>
        <source>max_error_deg</source>
        <translation>最大误差/°</translation>
    </message>
</context>
<context>
    <name>kinema::cli::CmdGait</name>
    <message>
        <source>side</source>
        <translation>侧</translation>
    </message>
    <message>
        <source>start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>foot_off</source>
        <translation>足离地</translation>
    </message>
    <message>
        <source>end</source>
        <translation>结束</translation>
    </message>
    <message>
        <source>duration_s</source>
        <translation>时长/秒</translation>
    </message>
    <message>
        <source>foot_off%</source>
        <translation>足离地%</translation>
    </message>
    <message>
        <source>confidence</source>
        <translation>置信度</translation>
    </message>
    <message>
        <source>parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>both</source>
        <translation>双侧</translation>
    </message>
    <message>
        <source>SI%</source>
        <translation>对称指数%</translation>
    </message>
    <message>
        <source>variable (GVS)</source>
        <translation>变量（GVS）</translation>
    </message>
    <message>
        <source>GPS (side)</source>
        <translation>GPS（单侧）</translation>
    </message>
    <message>
        <source>GPS (overall)</source>
        <translation>GPS（总体）</translation>
    </message>
    <message>
        <source>before</source>
        <translation>之前</translation>
    </message>
    <message>
        <source>after</source>
        <translation>之后</translation>
    </message>
    <message>
        <source>change</source>
        <translation>变化</translation>
    </message>
</context>
<context>
    <name>kinema::core::ClinicalAnalysis</name>
    <message>
        <source>reference frame %1 is beyond the last frame (%2 frames)</source>
        <translation>参考帧 %1 超出了最后一帧（共 %2 帧）</translation>
    </message>
    <message>
        <source>Kinema&apos;s own skeleton: its standing rest pose is the neutral by construction</source>
        <translation>Kinema 自带的骨架：其站立静止姿势按构造即为中立位</translation>
    </message>
    <message>
        <source>nothing judged against the gait band: %1</source>
        <translation>未对照步态范围带进行判定：%1</translation>
    </message>
    <message>
        <source>no gait cycles found</source>
        <translation>未找到步态周期</translation>
    </message>
    <message>
        <source>%1 %2: %3 frames within %4 deg of the Z-X-Y gimbal lock (abduction near +-90): flexion and rotation are unreliable there (kinema angles --shoulder-isb gives the ISB Y-X-Y shoulder angles)</source>
        <translation>%1 %2：%3 帧距 Z-X-Y 万向节锁 %4° 以内（外展接近 ±90°）：这些帧的屈曲和旋转不可靠（kinema angles --shoulder-isb 可给出 ISB Y-X-Y 肩关节角度）</translation>
    </message>
</context>
<context>
    <name>kinema::core::ClinicalAngles</name>
    <message>
        <source>no clinical angles for the %1 (its joints were not found)</source>
        <translation>%1 没有临床角度（未找到其关节）</translation>
    </message>
    <message>
        <source>joint %1 has %2 rotation channels; setting the %3 angles needs three</source>
        <translation>关节 %1 有 %2 个旋转通道；设置 %3 的角度需要三个</translation>
    </message>
    <message>
        <source>frames %1..%2 beyond the motion&apos;s %3</source>
        <translation>第 %1..%2 帧超出了运动的 %3 帧</translation>
    </message>
</context>
<context>
    <name>kinema::core::ClinicalEdit</name>
    <message>
        <source>a curve over no frames</source>
        <translation>曲线不含任何帧</translation>
    </message>
    <message>
        <source>frames %1..%2 beyond the motion&apos;s %3</source>
        <translation>第 %1..%2 帧超出了运动的 %3 帧</translation>
    </message>
    <message>
        <source>no clinical angles for the %1 (its joints were not found)</source>
        <translation>%1 没有临床角度（未找到其关节）</translation>
    </message>
    <message>
        <source>the curve&apos;s value at frame %1 is not a number</source>
        <translation>曲线在第 %1 帧的值不是数字</translation>
    </message>
</context>
<context>
    <name>kinema::core::Curve</name>
    <message>
        <source>key %1 (id %2)</source>
        <translation>关键点 %1（id %2）</translation>
    </message>
    <message>
        <source>curve %1: time, value and handles must be finite</source>
        <translation>曲线中的%1：时间、数值和控制柄必须为有限值</translation>
    </message>
    <message>
        <source>curve %1: time %2 is outside the gait cycle [0, 100) %</source>
        <translation>曲线中的%1：时间 %2 超出了步态周期 [0, 100) %</translation>
    </message>
    <message>
        <source>curve %1: key times must be strictly increasing</source>
        <translation>曲线中的%1：关键点的时间必须严格递增</translation>
    </message>
    <message>
        <source>curve %1: duplicate key id</source>
        <translation>曲线中的%1：关键点 id 重复</translation>
    </message>
    <message>
        <source>%1: incoming handle pointed forward in time; clamped</source>
        <translation>%1：入控制柄指向较晚的时间；已截断</translation>
    </message>
    <message>
        <source>%1: outgoing handle pointed backward in time; clamped</source>
        <translation>%1：出控制柄指向较早的时间；已截断</translation>
    </message>
    <message>
        <source>segment %1 → %2: handles shortened by factor %3 so that time never runs backwards</source>
        <translation>区段 %1 → %2：控制柄按系数 %3 缩短，使时间不会倒退</translation>
    </message>
    <message>
        <source>curve: t(x) solver did not converge at x = %1</source>
        <translation>曲线：t(x) 求解在 x = %1 处未收敛</translation>
    </message>
</context>
<context>
    <name>kinema::core::CurveBake</name>
    <message>
        <source>bake: the cycle duration must be a positive number of seconds</source>
        <translation>烘焙：周期时长必须为正的秒数</translation>
    </message>
    <message>
        <source>bake: the frame rate must be positive</source>
        <translation>烘焙：帧率必须为正数</translation>
    </message>
    <message>
        <source>bake: at least one gait cycle is needed</source>
        <translation>烘焙：至少需要一个步态周期</translation>
    </message>
    <message>
        <source>bake: phases must be finite</source>
        <translation>烘焙：相位必须为有限值</translation>
    </message>
    <message>
        <source>bake: the base motion has %1 channels, the skeleton %2</source>
        <translation>烘焙：基础运动有 %1 个通道，骨架有 %2 个</translation>
    </message>
    <message>
        <source>skipped %1: that joint was not found in the skeleton</source>
        <translation>已跳过 %1：骨架中未找到该关节</translation>
    </message>
    <message>
        <source>bake: joint %1 has %2 rotation channels; setting its clinical angles needs three</source>
        <translation>烘焙：关节 %1 有 %2 个旋转通道；设置其临床角度需要三个</translation>
    </message>
    <message>
        <source>bake: the curve set&apos;s time base changed</source>
        <translation>烘焙：曲线集的时间基准已改变</translation>
    </message>
    <message>
        <source>skipped curve %1 %2 %3: not a clinical joint angle Kinema bakes</source>
        <translation>已跳过曲线 %1 %2 %3：不是 Kinema 可烘焙的临床关节角度</translation>
    </message>
    <message>
        <source>bake: the curve&apos;s time base differs from the set&apos;s</source>
        <translation>烘焙：曲线的时间基准与曲线集的不同</translation>
    </message>
    <message>
        <source>walking root: the skeleton has no joints</source>
        <translation>根节点步行位移：骨架没有关节</translation>
    </message>
    <message>
        <source>walking root: the root joint %1 needs three position channels</source>
        <translation>根节点步行位移：根关节 %1 需要三个位置通道</translation>
    </message>
    <message>
        <source>walking root: both ankle joints are needed (joint roles)</source>
        <translation>根节点步行位移：需要两侧踝关节（关节角色）</translation>
    </message>
    <message>
        <source>walking root: the body&apos;s up and forward directions are unknown</source>
        <translation>根节点步行位移：身体的向上和向前方向未知</translation>
    </message>
    <message>
        <source>walking root: the body faces straight up or down at rest</source>
        <translation>根节点步行位移：身体在静止姿势中正面朝上或朝下</translation>
    </message>
</context>
<context>
    <name>kinema::core::CurveEdit</name>
    <message>
        <source>cannot insert a key at %1: a key already exists there</source>
        <translation>无法在 %1 处插入关键点：该处已有关键点</translation>
    </message>
</context>
<context>
    <name>kinema::core::CurveSet</name>
    <message>
        <source>curve set: curve %1/%2/%3 has a different time base than the set</source>
        <translation>曲线集：曲线 %1/%2/%3 的时间基准与曲线集不同</translation>
    </message>
</context>
<context>
    <name>kinema::core::DeviationAnalysis</name>
    <message>
        <source>no frames to analyse: frames %1 to %2 of %3</source>
        <translation>没有可分析的帧：第 %1 至 %2 帧（共 %3 帧）</translation>
    </message>
</context>
<context>
    <name>kinema::core::EditLayer</name>
    <message>
        <source>an edit over no frames</source>
        <translation>编辑不含任何帧</translation>
    </message>
    <message>
        <source>a span of %1 values for an edit of %2 frames</source>
        <translation>一段 %1 个数值，而编辑为 %2 帧</translation>
    </message>
    <message>
        <source>column %1 given twice</source>
        <translation>第 %1 列给出了两次</translation>
    </message>
    <message>
        <source>edits of other channels or frames apart do not combine</source>
        <translation>不同通道或互不相邻的帧上的编辑不能合并</translation>
    </message>
</context>
<context>
    <name>kinema::core::Error</name>
    <message>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
</context>
<context>
    <name>kinema::core::ForwardKinematics</name>
    <message>
        <source>motion has %1 channels, skeleton %2</source>
        <translation>运动有 %1 个通道，骨架有 %2 个</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitAnalysis</name>
    <message>
        <source>lengths in file units: the length unit could not be guessed (%1)</source>
        <translation>长度采用文件单位：无法推断长度单位（%1）</translation>
    </message>
    <message>
        <source>lengths in metres: standing height %1 m in the motion (%2)</source>
        <translation>长度单位为米：运动中的站立身高为 %1 m（%2）</translation>
    </message>
    <message>
        <source>no gait cycles: no foot strikes or foot offs were found</source>
        <translation>没有步态周期：未找到足触地或足离地</translation>
    </message>
    <message>
        <source>no gait cycles: no foot has two foot strikes with a foot off between</source>
        <translation>没有步态周期：没有一只脚有两次足触地且其间有一次足离地</translation>
    </message>
    <message>
        <source>gait band &apos;%1&apos; is not in %2; using the band nearest to the walking speed</source>
        <translation>步态范围带 &apos;%1&apos; 不在 %2 中；改用与步行速度最接近的范围带</translation>
    </message>
    <message>
        <source>chosen by the user</source>
        <translation>由用户选择</translation>
    </message>
    <message>
        <source>nearest to the measured walking speed %1 m/s</source>
        <translation>与测得的步行速度 %1 m/s 最接近</translation>
    </message>
    <message>
        <source>as the walking speed is not known</source>
        <translation>因步行速度未知</translation>
    </message>
    <message>
        <source>%1 (dimensionless %2 with a leg length of %3 m; the band&apos;s %4)</source>
        <translation>%1（按腿长 %3 m 计的无量纲速度为 %2；范围带的为 %4）</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitBand</name>
    <message>
        <source>a band curve needs at least two points from 0 to 100 % with one value each</source>
        <translation>范围带曲线至少需要两个从 0 到 100 % 的点，每点一个数值</translation>
    </message>
    <message>
        <source>a band curve&apos;s percents must increase</source>
        <translation>范围带曲线的百分比必须递增</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitDeviation</name>
    <message>
        <source>no frames to analyse: frames %1 to %2 of %3</source>
        <translation>没有可分析的帧：第 %1 至 %2 帧（共 %3 帧）</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitEvents</name>
    <message>
        <source>foot contact (height above the floor and horizontal speed, relative to the leg length) for timing, confirmed by Zeni 2008 (heel and toe relative to the pelvis along the walking direction)</source>
        <translation>以足部接触（离地面的高度和水平速度，均相对于腿长）确定时刻，并由 Zeni 2008（足跟和足尖沿步行方向相对于骨盆的位置）确认</translation>
    </message>
    <message>
        <source>the skeleton has no feet: ankles not found, so no gait events</source>
        <translation>骨架没有脚：未找到踝关节，因此没有步态事件</translation>
    </message>
    <message>
        <source>the capture is too short for gait analysis (under a second)</source>
        <translation>采集太短，无法进行步态分析（不足一秒）</translation>
    </message>
    <message>
        <source>no walking found: the legs have no length in the motion</source>
        <translation>未发现步行：运动中腿的长度为零</translation>
    </message>
    <message>
        <source>no walking found: the pelvis does not move (standing, or jumping or dancing in place)</source>
        <translation>未发现步行：骨盆没有移动（站立，或原地跳跃、跳舞）</translation>
    </message>
    <message>
        <source>no walking found: the pelvis does not move forward steadily (jumping or dancing in place, or turning all the time)</source>
        <translation>未发现步行：骨盆没有稳定地向前移动（原地跳跃或跳舞，或一直在转身）</translation>
    </message>
    <message>
        <source>no walking found: the feet do not step forward in turn (stepping on the spot or dancing)</source>
        <translation>未发现步行：双脚没有交替向前迈步（原地踏步或跳舞）</translation>
    </message>
    <message>
        <source>no gait cycle found: a single step only (a cycle needs two foot strikes of one foot)</source>
        <translation>未找到步态周期：只有一步（一个周期需要同一只脚的两次足触地）</translation>
    </message>
    <message>
        <source>no gait cycle found: the steps are interrupted by turns, stops or missing foot offs</source>
        <translation>未找到步态周期：步伐被转身、停顿或缺失的足离地打断</translation>
    </message>
    <message>
        <source>no toe joints: foot off from the ankle</source>
        <translation>没有足趾关节：足离地由踝关节确定</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitKinematics</name>
    <message>
        <source>gait variables: %1 frames of angles, %2 of poses and %3 walking directions (they must be the same)</source>
        <translation>步态变量：角度 %1 帧，姿势 %2 帧，步行方向 %3 个（三者必须相同）</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitScores</name>
    <message>
        <source>the band &apos;%1&apos; has no %2 curve: the Gait Profile Score needs all nine of its variables (pelvis tilt, obliquity and rotation, hip flexion, adduction and rotation, knee flexion, ankle dorsiflexion, foot progression)</source>
        <translation>范围带 &apos;%1&apos; 没有 %2 曲线：步态概况评分（GPS）需要其全部九个变量（骨盆前后倾、侧倾和旋转，髋屈曲、内收和旋转，膝屈曲，踝背屈，足前进角）</translation>
    </message>
    <message>
        <source>no left cycles: the left side&apos;s scores are not computed</source>
        <translation>没有左侧周期：不计算左侧的评分</translation>
    </message>
    <message>
        <source>no right cycles: the right side&apos;s scores are not computed</source>
        <translation>没有右侧周期：不计算右侧的评分</translation>
    </message>
    <message>
        <source>%1 %2: %3 of %4 cycles have a curve</source>
        <translation>%1 %2：%4 个周期中有 %3 个有曲线</translation>
    </message>
    <message>
        <source>the overall GPS is that of one side only (the RMS of its nine GVS)</source>
        <translation>总 GPS 仅为一侧的 GPS（该侧九个 GVS 的均方根）</translation>
    </message>
</context>
<context>
    <name>kinema::core::GaitSynthesis</name>
    <message>
        <source>a demo gait must be a gait-cycle curve set (timeBase gaitCyclePercent)</source>
        <translation>示例步态必须是步态周期曲线集（timeBase gaitCyclePercent）</translation>
    </message>
    <message>
        <source>a demo needs at least one cycle and a positive frame rate</source>
        <translation>示例至少需要一个周期和正的帧率</translation>
    </message>
</context>
<context>
    <name>kinema::core::JointRoleShape</name>
    <message>
        <source>its joint positions are not finite numbers</source>
        <translation>其关节位置不是有限数值</translation>
    </message>
    <message>
        <source>all its joints are at one point</source>
        <translation>其所有关节都在同一点上</translation>
    </message>
    <message>
        <source>it has no pair of limbs branching off a trunk</source>
        <translation>它没有从躯干分出的成对肢体</translation>
    </message>
    <message>
        <source>it has only one pair of limbs (no arms, or no legs)</source>
        <translation>它只有一对肢体（没有手臂，或没有腿）</translation>
    </message>
    <message>
        <source>its limbs do not split into hip, knee and ankle, or shoulder, elbow and wrist</source>
        <translation>其肢体不能分为髋、膝、踝，或肩、肘、腕</translation>
    </message>
    <message>
        <source>left and right cannot be told apart (the feet do not point forward)</source>
        <translation>无法区分左右（双脚没有指向前方）</translation>
    </message>
    <message>
        <source>%1 limbs point the same way, across its trunk (an animal on four legs?)</source>
        <translation>%1 条肢体指向同一方向，且与躯干垂直（四足动物？）</translation>
    </message>
    <message>
        <source>%1 limbs point the same way, along its trunk (a rest pose that does not stand?)</source>
        <translation>%1 条肢体指向同一方向，且沿着躯干（不是站立的静止姿势？）</translation>
    </message>
    <message>
        <source>no two legs leave one end of its trunk downward, with two arms and a head at the other end</source>
        <translation>躯干一端没有向下伸出的两条腿、另一端没有两条手臂和头部</translation>
    </message>
</context>
<context>
    <name>kinema::core::JointRoles</name>
    <message>
        <source>the joint names do not say which joints are the legs and arms, and no frame was given to find them from the skeleton&apos;s shape</source>
        <translation>关节名称没有表明哪些关节是腿和手臂，也没有给出可用来根据骨架形状找到它们的帧</translation>
    </message>
    <message>
        <source>the joint names do not say which joints are the legs, and no frame was given to find them from the skeleton&apos;s shape</source>
        <translation>关节名称没有表明哪些关节是腿，也没有给出可用来根据骨架形状找到它们的帧</translation>
    </message>
    <message>
        <source>the joint names do not say which joints are the arms, and no frame was given to find them from the skeleton&apos;s shape</source>
        <translation>关节名称没有表明哪些关节是手臂，也没有给出可用来根据骨架形状找到它们的帧</translation>
    </message>
    <message>
        <source>the skeleton does not look like a standing human: %1; no joint roles were guessed from its shape</source>
        <translation>该骨架看起来不像站立的人：%1；未根据其形状推测关节角色</translation>
    </message>
    <message>
        <source>the legs and arms were not found from the skeleton&apos;s shape: %1</source>
        <translation>未能根据骨架形状找到腿和手臂：%1</translation>
    </message>
    <message>
        <source>the legs were not found from the skeleton&apos;s shape: %1</source>
        <translation>未能根据骨架形状找到腿：%1</translation>
    </message>
    <message>
        <source>the arms were not found from the skeleton&apos;s shape: %1</source>
        <translation>未能根据骨架形状找到手臂：%1</translation>
    </message>
    <message>
        <source>roles found from the skeleton&apos;s shape for the legs and arms (their joint names were not recognised): check them, or name them in a joint mapping file (see docs/file-formats.md)</source>
        <translation>腿和手臂的关节角色是根据骨架形状找到的（其关节名称无法识别）：请检查，或在关节映射文件中指明（见 docs/file-formats.md）</translation>
    </message>
    <message>
        <source>roles found from the skeleton&apos;s shape for the legs (their joint names were not recognised): check them, or name them in a joint mapping file (see docs/file-formats.md)</source>
        <translation>腿的关节角色是根据骨架形状找到的（其关节名称无法识别）：请检查，或在关节映射文件中指明（见 docs/file-formats.md）</translation>
    </message>
    <message>
        <source>roles found from the skeleton&apos;s shape for the arms (their joint names were not recognised): check them, or name them in a joint mapping file (see docs/file-formats.md)</source>
        <translation>手臂的关节角色是根据骨架形状找到的（其关节名称无法识别）：请检查，或在关节映射文件中指明（见 docs/file-formats.md）</translation>
    </message>
    <message>
        <source>joint roles not found: %1 (name them in a joint mapping file, see docs/file-formats.md)</source>
        <translation>未找到关节角色：%1（请在关节映射文件中指明，见 docs/file-formats.md）</translation>
    </message>
</context>
<context>
    <name>kinema::core::MotionAnalysis</name>
    <message>
        <source>frame %1 beyond the analysis&apos; %2</source>
        <translation>第 %1 帧超出了分析的 %2 帧</translation>
    </message>
    <message>
        <source>no rotations for edited frame %1</source>
        <translation>编辑过的第 %1 帧没有旋转数据</translation>
    </message>
    <message>
        <source>poses of %1 frames for an analysis of %2</source>
        <translation>姿势有 %1 帧，而分析有 %2 帧</translation>
    </message>
</context>
<context>
    <name>kinema::core::MotionCalibration</name>
    <message>
        <source>the line between the hip joints lies %1 deg from the shoulders&apos; line and %2 deg from the knees&apos; flexion axes: the pelvis&apos;s left-right axis is taken from the shoulders and knees</source>
        <translation>两髋关节的连线与两肩连线成 %1°，与两膝的屈曲轴成 %2°：骨盆的左右轴改取自肩和膝</translation>
    </message>
    <message>
        <source>the shoulders&apos; line lies %1 deg from the hip line and the knees&apos; axes: the thorax&apos;s left-right axis is taken from the pelvis</source>
        <translation>两肩连线与两髋连线及两膝的轴成 %1°：胸廓的左右轴改取自骨盆</translation>
    </message>
    <message>
        <source>the line between the hip joints lies %1 deg from the shoulders&apos; line (no bent knee to tell which is right): hip rotation may be off</source>
        <translation>两髋关节的连线与两肩连线成 %1°（没有屈曲的膝可判断哪一个正确）：髋旋转可能有偏差</translation>
    </message>
    <message>
        <source>cannot tell left from right: neither both hips nor both shoulders were found</source>
        <translation>无法区分左右：既未找到两侧髋关节，也未找到两侧肩关节</translation>
    </message>
    <message>
        <source>no trunk or legs to find the up direction: using the file&apos;s +Y</source>
        <translation>没有躯干或腿可用来确定向上方向：使用文件的 +Y</translation>
    </message>
    <message>
        <source>the up direction is parallel to the left-right direction</source>
        <translation>向上方向与左右方向平行</translation>
    </message>
    <message>
        <source>the left knee never bends more than 20 deg: the left thigh&apos;s and shank&apos;s axes are taken from the pelvis</source>
        <translation>左膝屈曲从未超过 20°：左大腿和左小腿的轴取自骨盆</translation>
    </message>
    <message>
        <source>the right knee never bends more than 20 deg: the right thigh&apos;s and shank&apos;s axes are taken from the pelvis</source>
        <translation>右膝屈曲从未超过 20°：右大腿和右小腿的轴取自骨盆</translation>
    </message>
    <message>
        <source>the left foot is never flat on the floor: the left ankle&apos;s zero is its mean position over the motion</source>
        <translation>左脚从未平放在地面上：左踝的零位取其在整个运动中的平均位置</translation>
    </message>
    <message>
        <source>the right foot is never flat on the floor: the right ankle&apos;s zero is its mean position over the motion</source>
        <translation>右脚从未平放在地面上：右踝的零位取其在整个运动中的平均位置</translation>
    </message>
    <message>
        <source>the left elbow never bends more than 20 deg: the left arm&apos;s axes are taken from the thorax</source>
        <translation>左肘屈曲从未超过 20°：左臂的轴取自胸廓</translation>
    </message>
    <message>
        <source>the right elbow never bends more than 20 deg: the right arm&apos;s axes are taken from the thorax</source>
        <translation>右肘屈曲从未超过 20°：右臂的轴取自胸廓</translation>
    </message>
    <message>
        <source>the skeleton has no joints</source>
        <translation>骨架没有关节</translation>
    </message>
    <message>
        <source>the motion has no frames</source>
        <translation>运动没有帧</translation>
    </message>
    <message>
        <source>the knees bend forward for the facing the joint names imply: the file is mirrored or its sides are swapped, so the joints named left are analysed as the right side and those named right as the left</source>
        <translation>按关节名称所示的朝向，膝关节向前弯曲：文件是镜像的或其左右两侧对调了，因此名为左的关节按右侧分析，名为右的关节按左侧分析</translation>
    </message>
    <message>
        <source>from the motion: knee axes from %1/%2 bent frames, elbow axes from %3/%4, feet level in %5/%6 flat frames (left/right, of %7 examined), vertical %8</source>
        <translation>由运动确定：膝轴取自 %1/%2 个屈曲帧，肘轴取自 %3/%4 个，足在 %5/%6 个平放帧中取水平（左/右，共检查 %7 帧），竖直方向 %8</translation>
    </message>
    <message>
        <source>frame %1 (every joint reads zero there but the shoulder&apos;s elevation); axes %2</source>
        <translation>第 %1 帧（除肩关节上举外，所有关节在该帧读数为零）；各轴%2</translation>
    </message>
    <message>
        <source>no motion to calibrate on: the zero-channel rest pose is the neutral</source>
        <translation>没有可用于校准的运动：以所有通道为零的静止姿势为中立位</translation>
    </message>
</context>
<context>
    <name>kinema::core::MotionFit</name>
    <message>
        <source>fit: the tolerance must be a positive number of degrees</source>
        <translation>拟合：容差必须为正的度数</translation>
    </message>
    <message>
        <source>fit: frames %1..%2 of %3 hold fewer than %4 frames</source>
        <translation>拟合：第 %1..%2 帧（共 %3 帧）不足 %4 帧</translation>
    </message>
    <message>
        <source>fit: angle column %1 out of range</source>
        <translation>拟合：角度列 %1 超出范围</translation>
    </message>
</context>
<context>
    <name>kinema::core::NormSet</name>
    <message>
        <source>norm set %1: zero_tolerance_deg is negative</source>
        <translation>常模集 %1：zero_tolerance_deg 为负数</translation>
    </message>
    <message>
        <source>norm set %1: %2: min %3 &gt; max %4</source>
        <translation>常模集 %1：%2：min %3 &gt; max %4</translation>
    </message>
</context>
<context>
    <name>kinema::core::Platform</name>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>cannot read %1: not a regular file</source>
        <translation>无法读取 %1：不是普通文件</translation>
    </message>
    <message>
        <source>cannot map %1: %2</source>
        <translation>无法映射 %1：%2</translation>
    </message>
    <message>
        <source>cannot create %1: %2</source>
        <translation>无法创建 %1：%2</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>cannot flush %1: %2</source>
        <translation>无法将 %1 写入磁盘：%2</translation>
    </message>
</context>
<context>
    <name>kinema::core::SegmentFrames</name>
    <message>
        <source>no clinical angles for: %1</source>
        <translation>以下部位没有临床角度：%1</translation>
    </message>
    <message>
        <source>frame %1</source>
        <translation>第 %1 帧</translation>
    </message>
    <message>
        <source>a chosen frame</source>
        <translation>选定的一帧</translation>
    </message>
    <message>
        <source>the zero-channel rest pose</source>
        <translation>所有通道为零的静止姿势</translation>
    </message>
    <message>
        <source>the skeleton has no joints</source>
        <translation>骨架没有关节</translation>
    </message>
    <message>
        <source>cannot tell left from right: neither both hips nor both shoulders were found</source>
        <translation>无法区分左右：既未找到两侧髋关节，也未找到两侧肩关节</translation>
    </message>
    <message>
        <source>no trunk or legs to find the up direction: using the file&apos;s +Y</source>
        <translation>没有躯干或腿可用来确定向上方向：使用文件的 +Y</translation>
    </message>
    <message>
        <source>the up direction is parallel to the left-right direction</source>
        <translation>向上方向与左右方向平行</translation>
    </message>
    <message>
        <source>the left thigh has no length (joint %1)</source>
        <translation>左大腿长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the right thigh has no length (joint %1)</source>
        <translation>右大腿长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the left shank has no length (joint %1)</source>
        <translation>左小腿长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the right shank has no length (joint %1)</source>
        <translation>右小腿长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the left upper arm has no length (joint %1)</source>
        <translation>左上臂长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the right upper arm has no length (joint %1)</source>
        <translation>右上臂长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the left forearm has no length (joint %1)</source>
        <translation>左前臂长度为零（关节 %1）</translation>
    </message>
    <message>
        <source>the right forearm has no length (joint %1)</source>
        <translation>右前臂长度为零（关节 %1）</translation>
    </message>
</context>
<context>
    <name>kinema::core::Skeleton</name>
    <message>
        <source>joint %1 has parent index %2: a parent must precede its children</source>
        <translation>关节 %1 的父节点序号为 %2：父节点必须位于其子节点之前</translation>
    </message>
    <message>
        <source>joint %1 has more than three rotation channels</source>
        <translation>关节 %1 的旋转通道多于三个</translation>
    </message>
</context>
<context>
    <name>kinema::core::SkeletonMetrics</name>
    <message>
        <source>millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <source>CMU units (1/0.45 inch)</source>
        <translation>CMU 单位（1/0.45 英寸）</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>standing height in the motion</source>
        <translation>运动中的站立身高</translation>
    </message>
    <message>
        <source>rest height</source>
        <translation>静止姿势的高度</translation>
    </message>
    <message>
        <source>%1 %2 units: no common unit gives a human height</source>
        <translation>%1为 %2 个单位：没有常用单位能给出人的身高</translation>
    </message>
    <message>
        <source>%1 %2 units: probably %3 (%4 m)</source>
        <translation>%1为 %2 个单位：可能是%3（%4 m）</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitBody</name>
    <message>
        <source>t-pose</source>
        <translation>T 姿势</translation>
    </message>
    <message>
        <source>n-pose</source>
        <translation>N 姿势</translation>
    </message>
    <message>
        <source>the subject&apos;s height must be a positive number of centimetres (got %1)</source>
        <translation>受试者的身高必须为正的厘米数（实际为 %1）</translation>
    </message>
    <message>
        <source>the measured thigh length (%1 cm) must be positive and below half the height (%2 cm)</source>
        <translation>测得的大腿长度（%1 cm）必须为正且小于身高的一半（%2 cm）</translation>
    </message>
    <message>
        <source>the measured shank length (%1 cm) must be positive and below half the height (%2 cm)</source>
        <translation>测得的小腿长度（%1 cm）必须为正且小于身高的一半（%2 cm）</translation>
    </message>
    <message>
        <source>the measured upper arm length (%1 cm) must be positive and below half the height (%2 cm)</source>
        <translation>测得的上臂长度（%1 cm）必须为正且小于身高的一半（%2 cm）</translation>
    </message>
    <message>
        <source>the measured forearm length (%1 cm) must be positive and below half the height (%2 cm)</source>
        <translation>测得的前臂长度（%1 cm）必须为正且小于身高的一半（%2 cm）</translation>
    </message>
    <message>
        <source>the measured foot length (%1 cm) must be positive and below half the height (%2 cm)</source>
        <translation>测得的足部长度（%1 cm）必须为正且小于身高的一半（%2 cm）</translation>
    </message>
    <message>
        <source>the suit skeleton&apos;s N-pose (its rest pose), the pose the suit was calibrated on</source>
        <translation>动捕服骨架的 N 姿势（即其静息姿势），也就是动捕服校准时所用的姿势</translation>
    </message>
    <message>
        <source>the suit skeleton lacks the joints %1 (make it with the suit&apos;s default skeleton)</source>
        <translation>动捕服骨架缺少关节 %1（请用动捕服的默认骨架创建它）</translation>
    </message>
    <message>
        <source>the suit skeleton&apos;s %1 has no anatomical frame: unknown</source>
        <translation>动捕服骨架的%1没有解剖坐标系：原因不明</translation>
    </message>
    <message>
        <source>the suit skeleton&apos;s %1 has no anatomical frame: %2</source>
        <translation>动捕服骨架的%1没有解剖坐标系：%2</translation>
    </message>
    <message>
        <source>the suit skeleton has no %1 joint for the T-pose</source>
        <translation>动捕服骨架没有用于 T 姿势的 %1 关节</translation>
    </message>
    <message>
        <source>the suit skeleton&apos;s %1 joint has no Zrotation channel</source>
        <translation>动捕服骨架的 %1 关节没有 Zrotation 通道</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitCalibration</name>
    <message>
        <source>the pelvis sensor&apos;s forward axis points within %1 degrees of the vertical, so the heading is unknown: strap it with its x axis forward and stand upright</source>
        <translation>骨盆传感器的前向轴与竖直方向的夹角在 %1 度以内，因此无法确定航向：请将其 x 轴朝前绑好，并直立站立</translation>
    </message>
    <message>
        <source>the pelvis sensor sent no orientation during the calibration: the heading comes from it</source>
        <translation>骨盆传感器在校准期间没有发送任何姿态：航向由它得出</translation>
    </message>
    <message>
        <source>the pelvis sensor is not calibrated: calibrate the suit before a heading reset</source>
        <translation>骨盆传感器尚未校准：请先校准动捕服，再进行航向重置</translation>
    </message>
    <message>
        <source>the pelvis sensor has no fresh orientation in this frame: the heading reset needs it</source>
        <translation>骨盆传感器在此帧中没有新的姿态：航向重置需要它</translation>
    </message>
    <message>
        <source>the pelvis faces up or down, so the heading is unknown: stand upright for the heading reset</source>
        <translation>骨盆朝上或朝下，因此无法确定航向：航向重置时请直立站立</translation>
    </message>
    <message>
        <source>the calibration must last a positive number of seconds</source>
        <translation>校准时长必须为正的秒数</translation>
    </message>
    <message>
        <source>the calibration&apos;s stillness limit must be a positive number of degrees</source>
        <translation>校准的静止限度必须为正的度数</translation>
    </message>
    <message>
        <source>the calibration&apos;s countdown must be zero or more seconds</source>
        <translation>校准的倒计时必须为零秒或更长</translation>
    </message>
    <message>
        <source>The %1 sensor moved %2 degrees: stand still in the %3 and try again</source>
        <translation>%1传感器移动了 %2 度：请以 %3保持静止，然后重试</translation>
    </message>
    <message>
        <source>Calibrated in the %1 (epoch %2)</source>
        <translation>已以 %1完成校准（第 %2 次）</translation>
    </message>
    <message>
        <source>Stand still in the %1: waiting for the suit</source>
        <translation>请以 %1保持静止：正在等待动捕服</translation>
    </message>
    <message>
        <source>Stand still in the %1: collecting in %2 s</source>
        <translation>请以 %1保持静止：%2 秒后开始采集</translation>
    </message>
    <message>
        <source>Stand still in the %1: waiting for the pelvis sensor</source>
        <translation>请以 %1保持静止：正在等待骨盆传感器</translation>
    </message>
    <message>
        <source>Hold still in the %1: %2 s left</source>
        <translation>请以 %1保持静止：还剩 %2 秒</translation>
    </message>
    <message>
        <source>the suit is not calibrated yet: %1</source>
        <translation>动捕服尚未校准：%1</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitEmulator</name>
    <message>
        <source>the emulator&apos;s rate of %1 Hz is not between 1 and %2 Hz</source>
        <translation>模拟器的帧率 %1 Hz 不在 1 到 %2 Hz 之间</translation>
    </message>
    <message>
        <source>the sensor track&apos;s frame time must be a positive number of seconds</source>
        <translation>传感器轨迹的帧时长必须为正的秒数</translation>
    </message>
    <message>
        <source>the chunk loss probability %1 is not between 0 and 1</source>
        <translation>数据块丢失概率 %1 不在 0 到 1 之间</translation>
    </message>
    <message>
        <source>the chunk duplication probability %1 is not between 0 and 1</source>
        <translation>数据块重复概率 %1 不在 0 到 1 之间</translation>
    </message>
    <message>
        <source>the chunk reordering probability %1 is not between 0 and 1</source>
        <translation>数据块乱序概率 %1 不在 0 到 1 之间</translation>
    </message>
    <message>
        <source>the CRC corruption probability %1 is not between 0 and 1</source>
        <translation>CRC 损坏概率 %1 不在 0 到 1 之间</translation>
    </message>
    <message>
        <source>the emulator&apos;s noise must be zero or more degrees and its drift a finite number</source>
        <translation>模拟器的噪声必须为零度或更大，其漂移必须为有限数</translation>
    </message>
    <message>
        <source>the stale sensor %1 is not one of 0..16</source>
        <translation>过时传感器 %1 不在 0..16 之内</translation>
    </message>
    <message>
        <source>the absent sensor %1 is not one of 0..16</source>
        <translation>缺失传感器 %1 不在 0..16 之内</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitFrames</name>
    <message>
        <source>the reorder window of %1 frames is not between 1 and %2</source>
        <translation>%1 帧的重排窗口不在 1 到 %2 之间</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitProtocol</name>
    <message>
        <source>sensor map entry %1 names no body segment (0..16 or 255)</source>
        <translation>传感器映射项 %1 未指向任何身体节段（0..16 或 255）</translation>
    </message>
    <message>
        <source>battery level %1 % is above 100 %</source>
        <translation>电池电量 %1 % 超过 100 %</translation>
    </message>
    <message>
        <source>the sensor-present mask has bits beyond the 17 sensors</source>
        <translation>传感器在位掩码中有超出 17 个传感器的位</translation>
    </message>
    <message>
        <source>temperature %1 °C cannot be sent</source>
        <translation>无法发送温度 %1 °C</translation>
    </message>
    <message>
        <source>the report is valid</source>
        <translation>报告有效</translation>
    </message>
    <message>
        <source>the report is not 64 bytes long</source>
        <translation>报告长度不是 64 字节</translation>
    </message>
    <message>
        <source>the report ID is not the one expected</source>
        <translation>报告 ID 不是预期的 ID</translation>
    </message>
    <message>
        <source>the report&apos;s checksum is wrong</source>
        <translation>报告的校验和错误</translation>
    </message>
    <message>
        <source>the report is of another protocol version</source>
        <translation>报告属于另一个协议版本</translation>
    </message>
    <message>
        <source>a field of the report is out of its range</source>
        <translation>报告的某个字段超出其取值范围</translation>
    </message>
    <message>
        <source>the report is invalid</source>
        <translation>报告无效</translation>
    </message>
    <message>
        <source>chunk index %1 is not 0, 1 or 2</source>
        <translation>数据块序号 %1 不是 0、1 或 2</translation>
    </message>
    <message>
        <source>serial number &quot;%1&quot; is longer than 16 characters</source>
        <translation>序列号 &quot;%1&quot; 超过 16 个字符</translation>
    </message>
    <message>
        <source>serial number &quot;%1&quot; has a character that is not printable ASCII</source>
        <translation>序列号 &quot;%1&quot; 含有不可打印的 ASCII 字符</translation>
    </message>
    <message>
        <source>protocol version %1 does not fit in 0..255</source>
        <translation>协议版本 %1 超出 0..255</translation>
    </message>
    <message>
        <source>firmware major version %1 does not fit in 0..255</source>
        <translation>固件主版本号 %1 超出 0..255</translation>
    </message>
    <message>
        <source>firmware minor version %1 does not fit in 0..255</source>
        <translation>固件次版本号 %1 超出 0..255</translation>
    </message>
    <message>
        <source>sensor count %1 does not fit in 0..255</source>
        <translation>传感器数量 %1 超出 0..255</translation>
    </message>
    <message>
        <source>sensors per chunk %1 does not fit in 0..255</source>
        <translation>每个数据块的传感器数 %1 超出 0..255</translation>
    </message>
    <message>
        <source>chunks per frame %1 does not fit in 0..255</source>
        <translation>每帧的数据块数 %1 超出 0..255</translation>
    </message>
    <message>
        <source>quaternion format %1 does not fit in 0..255</source>
        <translation>四元数格式 %1 超出 0..255</translation>
    </message>
    <message>
        <source>default rate %1 does not fit in 0..65535</source>
        <translation>默认帧率 %1 超出 0..65535</translation>
    </message>
    <message>
        <source>maximum rate %1 does not fit in 0..65535</source>
        <translation>最大帧率 %1 超出 0..65535</translation>
    </message>
    <message>
        <source>stream command %1 is not stop, start or restart</source>
        <translation>数据流命令 %1 不是停止、开始或重新开始</translation>
    </message>
    <message>
        <source>rate %1 does not fit in 0..65535</source>
        <translation>帧率 %1 超出 0..65535</translation>
    </message>
    <message>
        <source>the stale-sensor mask has bits beyond the 17 sensors</source>
        <translation>过时传感器掩码中有超出 17 个传感器的位</translation>
    </message>
    <message>
        <source>device command %1 is unknown</source>
        <translation>设备命令 %1 未知</translation>
    </message>
    <message>
        <source>sensor %1 is not one of the 17 sensors (0..16)</source>
        <translation>传感器 %1 不是 17 个传感器（0..16）之一</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitSolver</name>
    <message>
        <source>the suit skeleton&apos;s root joint %1 needs three position channels</source>
        <translation>动捕服骨架的根关节 %1 需要三个位置通道</translation>
    </message>
</context>
<context>
    <name>kinema::core::SuitTrack</name>
    <message>
        <source>the capture has no frames to play on the suit</source>
        <translation>采集数据中没有可在动捕服上播放的帧</translation>
    </message>
    <message>
        <source>the calibration time must be zero or more seconds</source>
        <translation>校准时间必须为零秒或更长</translation>
    </message>
    <message>
        <source>the mounting spread must be zero or more degrees</source>
        <translation>安装偏差范围必须为零度或更大</translation>
    </message>
    <message>
        <source>the capture&apos;s frame time must be a positive number of seconds</source>
        <translation>采集数据的帧时长必须为正的秒数</translation>
    </message>
    <message>
        <source>the capture has no pelvis frame to put the suit on: no hips found</source>
        <translation>采集数据中没有可放置动捕服的骨盆坐标系：未找到髋部</translation>
    </message>
    <message>
        <source>the capture has no pelvis frame to put the suit on: %1</source>
        <translation>采集数据中没有可放置动捕服的骨盆坐标系：%1</translation>
    </message>
    <message>
        <source>the %1 sensor moves with the %2: the capture has no such segment</source>
        <translation>%1传感器随%2一起运动：采集数据中没有该节段</translation>
    </message>
    <message>
        <source>the %1 sensor moves with the %2: the capture has no such joint</source>
        <translation>%1传感器随%2一起运动：采集数据中没有该关节</translation>
    </message>
</context>
<context>
    <name>kinema::io::AtomicFile</name>
    <message>
        <source>cannot write %1: the folder %2 is not a folder</source>
        <translation>无法写入 %1：%2 不是文件夹</translation>
    </message>
    <message>
        <source>cannot write %1: the folder %2 does not exist</source>
        <translation>无法写入 %1：文件夹 %2 不存在</translation>
    </message>
    <message>
        <source>cannot write %1: it is a folder; give a file name</source>
        <translation>无法写入 %1：这是一个文件夹；请给出文件名</translation>
    </message>
    <message>
        <source>cannot replace %1: %2</source>
        <translation>无法替换 %1：%2</translation>
    </message>
    <message>
        <source>cannot open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>cannot read %1</source>
        <translation>无法读取 %1</translation>
    </message>
</context>
<context>
    <name>kinema::io::BvhLexer</name>
    <message>
        <source>the end of the file</source>
        <translation>文件末尾</translation>
    </message>
    <message>
        <source>the end of the line</source>
        <translation>行尾</translation>
    </message>
</context>
<context>
    <name>kinema::io::BvhReader</name>
    <message>
        <source>expected %1, found %2</source>
        <translation>应为 %1，实际为 %2</translation>
    </message>
    <message>
        <source>expected a finite number for OFFSET of the End Site of joint %1, found %2</source>
        <translation>关节 %1 的末端点的 OFFSET 应为有限数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected a number for OFFSET of the End Site of joint %1, found %2</source>
        <translation>关节 %1 的末端点的 OFFSET 应为数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected a finite number for OFFSET of joint %1, found %2</source>
        <translation>关节 %1 的 OFFSET 应为有限数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected a number for OFFSET of joint %1, found %2</source>
        <translation>关节 %1 的 OFFSET 应为数值，实际为 %2</translation>
    </message>
    <message>
        <source>the hierarchy is nested more than %1 joints deep</source>
        <translation>层级嵌套超过 %1 层关节</translation>
    </message>
    <message>
        <source>expected a joint name, found %1</source>
        <translation>应为关节名称，实际为 %1</translation>
    </message>
    <message>
        <source>joint name &quot;%1&quot; is used twice</source>
        <translation>关节名称 &quot;%1&quot; 被使用了两次</translation>
    </message>
    <message>
        <source>expected &quot;Site&quot; after &quot;End&quot;, found %1</source>
        <translation>&quot;End&quot; 之后应为 &quot;Site&quot;，实际为 %1</translation>
    </message>
    <message>
        <source>expected OFFSET or &quot;}&quot; in the End Site of joint %1, found %2</source>
        <translation>关节 %1 的末端点中应为 OFFSET 或 &quot;}&quot;，实际为 %2</translation>
    </message>
    <message>
        <source>expected OFFSET, CHANNELS, JOINT, End Site or &quot;}&quot; in joint %1, found %2</source>
        <translation>关节 %1 中应为 OFFSET、CHANNELS、JOINT、End Site 或 &quot;}&quot;，实际为 %2</translation>
    </message>
    <message>
        <source>the End Site of joint %1 has no OFFSET; using 0 0 0</source>
        <translation>关节 %1 的末端点没有 OFFSET；使用 0 0 0</translation>
    </message>
    <message>
        <source>joint %1 has no OFFSET; using 0 0 0</source>
        <translation>关节 %1 没有 OFFSET；使用 0 0 0</translation>
    </message>
    <message>
        <source>expected a finite channel count for joint %1, found %2</source>
        <translation>关节 %1 的通道数应为有限数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected a channel count for joint %1, found %2</source>
        <translation>应为关节 %1 的通道数，实际为 %2</translation>
    </message>
    <message>
        <source>expected a channel count from 0 to 6 for joint %1, found &quot;%2&quot;</source>
        <translation>关节 %1 的通道数应为 0 到 6，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <source>expected %1 channel names for joint %2 (CHANNELS %1), found %3</source>
        <translation>关节 %2 应有 %1 个通道名称（CHANNELS %1），实际为 %3 个</translation>
    </message>
    <message>
        <source>expected a channel name (Xposition ... Zrotation) for joint %1, found %2</source>
        <translation>应为关节 %1 的通道名称（Xposition ... Zrotation），实际为 %2</translation>
    </message>
    <message>
        <source>channel %1 is listed twice for joint %2</source>
        <translation>关节 %2 的通道 %1 列出了两次</translation>
    </message>
    <message>
        <source>expected the end of the line after %1 channel names for joint %2 (CHANNELS %1), found %3</source>
        <translation>关节 %2 的 %1 个通道名称（CHANNELS %1）之后应为行尾，实际为 %3</translation>
    </message>
    <message>
        <source>expected a finite number for the frame count after &quot;Frames:&quot;, found %1</source>
        <translation>&quot;Frames:&quot; 之后的帧数应为有限数值，实际为 %1</translation>
    </message>
    <message>
        <source>expected the frame count after &quot;Frames:&quot;, found %1</source>
        <translation>&quot;Frames:&quot; 之后应为帧数，实际为 %1</translation>
    </message>
    <message>
        <source>expected a whole number of frames after &quot;Frames:&quot;, found &quot;%1&quot;</source>
        <translation>&quot;Frames:&quot; 之后的帧数应为整数，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected a finite number for the frame time in seconds, found %1</source>
        <translation>帧时间（秒）应为有限数值，实际为 %1</translation>
    </message>
    <message>
        <source>expected the frame time in seconds, found %1</source>
        <translation>应为帧时间（秒），实际为 %1</translation>
    </message>
    <message>
        <source>expected a positive frame time in seconds, found &quot;%1&quot;</source>
        <translation>帧时间（秒）应为正数，实际为 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected a finite number for channel %1 of joint %2, found %3</source>
        <translation>关节 %2 的通道 %1 应为有限数值，实际为 %3</translation>
    </message>
    <message>
        <source>expected a number for channel %1 of joint %2, found %3</source>
        <translation>关节 %2 的通道 %1 应为数值，实际为 %3</translation>
    </message>
    <message>
        <source>expected a finite number for column %1, found %2</source>
        <translation>第 %1 列应为有限数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected a number for column %1, found %2</source>
        <translation>第 %1 列应为数值，实际为 %2</translation>
    </message>
    <message>
        <source>expected the end of the file (the skeleton has no channels), found %1</source>
        <translation>应为文件末尾（骨架没有通道），实际为 %1</translation>
    </message>
    <message>
        <source>the last frame row has %1 of %2 values; it was dropped</source>
        <translation>最后一行帧数据只有 %1 个值（应有 %2 个），已舍弃</translation>
    </message>
    <message>
        <source>declares Frames: %1 but has %2 complete frame rows; all %2 were loaded</source>
        <translation>声明了 Frames: %1，但有 %2 行完整的帧数据；这 %2 帧已全部加载</translation>
    </message>
</context>
<context>
    <name>kinema::io::CurveSetFile</name>
    <message>
        <source>expected an object, found %1</source>
        <translation>应为对象，实际为 %1</translation>
    </message>
    <message>
        <source>missing</source>
        <translation>缺失</translation>
    </message>
    <message>
        <source>expected a string, found %1</source>
        <translation>应为字符串，实际为 %1</translation>
    </message>
    <message>
        <source>expected a number, found %1</source>
        <translation>应为数值，实际为 %1</translation>
    </message>
    <message>
        <source>number out of range</source>
        <translation>数值超出范围</translation>
    </message>
    <message>
        <source>expected an integer in [0, %1], found %2</source>
        <translation>应为 [0, %1] 内的整数，实际为 %2</translation>
    </message>
    <message>
        <source>expected true or false, found %1</source>
        <translation>应为 true 或 false，实际为 %1</translation>
    </message>
    <message>
        <source>expected [dx, dy], found %1</source>
        <translation>应为 [dx, dy]，实际为 %1</translation>
    </message>
    <message>
        <source>key ids start at 1</source>
        <translation>关键点 id 从 1 开始</translation>
    </message>
    <message>
        <source>unknown handle type &quot;%1&quot;</source>
        <translation>未知的控制柄类型 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>unknown interpolation &quot;%1&quot;</source>
        <translation>未知的插值方式 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot; or &quot;%2&quot;, found &quot;%3&quot;</source>
        <translation>应为 &quot;%1&quot; 或 &quot;%2&quot;，实际为 &quot;%3&quot;</translation>
    </message>
    <message>
        <source>expected an array, found %1</source>
        <translation>应为数组，实际为 %1</translation>
    </message>
    <message>
        <source>curve set: extra fields are not valid JSON: %1</source>
        <translation>曲线集：额外字段不是有效的 JSON：%1</translation>
    </message>
    <message>
        <source>curve set: extra fields must be a JSON object</source>
        <translation>曲线集：额外字段必须是 JSON 对象</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, found &quot;%2&quot;</source>
        <translation>应为 &quot;%1&quot;，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <source>version %1 is not supported (this Kinema reads version %2)</source>
        <translation>不支持版本 %1（此版本的 Kinema 读取版本 %2）</translation>
    </message>
    <message>
        <source>a second curve for %1/%2/%3</source>
        <translation>重复的曲线：%1/%2/%3 已有一条曲线</translation>
    </message>
</context>
<context>
    <name>kinema::io::DemoGaits</name>
    <message>
        <source>the built-in demo gaits are missing: no .cset file in %1 (reinstall Kinema&apos;s resources/demos, or point KINEMA_DEMOS_DIR at them)</source>
        <translation>缺少内置示例步态：%1 中没有 .cset 文件（请重新安装 Kinema 的 resources/demos，或将 KINEMA_DEMOS_DIR 指向它们）</translation>
    </message>
    <message>
        <source>unknown demo gait &quot;%1&quot; (known: %2; kinema demo --list describes them)</source>
        <translation>未知的示例步态 &quot;%1&quot;（已知：%2；kinema demo --list 会逐一说明）</translation>
    </message>
</context>
<context>
    <name>kinema::io::GaitBandFile</name>
    <message>
        <source>missing field</source>
        <translation>缺少字段</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>应为字符串</translation>
    </message>
    <message>
        <source>expected a number or null</source>
        <translation>应为数值或 null</translation>
    </message>
    <message>
        <source>must be a positive number</source>
        <translation>必须为正数</translation>
    </message>
    <message>
        <source>expected an array of numbers</source>
        <translation>应为数值数组</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>应为数值</translation>
    </message>
    <message>
        <source>expected a finite number</source>
        <translation>应为有限数值</translation>
    </message>
    <message>
        <source>expected at least two points (0 and 100)</source>
        <translation>应至少有两个点（0 和 100）</translation>
    </message>
    <message>
        <source>the first point must be 0 (% of the cycle)</source>
        <translation>第一个点必须为 0（周期的 %）</translation>
    </message>
    <message>
        <source>the last point must be 100 (% of the cycle)</source>
        <translation>最后一个点必须为 100（周期的 %）</translation>
    </message>
    <message>
        <source>percents must increase</source>
        <translation>百分比必须递增</translation>
    </message>
    <message>
        <source>expected an object with mean and sd</source>
        <translation>应为含 mean 和 sd 的对象</translation>
    </message>
    <message>
        <source>missing field (and no &quot;percent&quot; for the band or the file)</source>
        <translation>缺少字段（范围带和文件也都没有 &quot;percent&quot;）</translation>
    </message>
    <message>
        <source>%1 values for %2 percent points</source>
        <translation>有 %1 个值，但百分比点有 %2 个</translation>
    </message>
    <message>
        <source>must not be negative</source>
        <translation>不能为负数</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>应为对象</translation>
    </message>
    <message>
        <source>expected an object of gait variables with mean and sd</source>
        <translation>应为由步态变量组成的对象（各含 mean 和 sd）</translation>
    </message>
    <message>
        <source>unknown gait variable (expected %1)</source>
        <translation>未知的步态变量（应为 %1 之一）</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;, found &quot;%2&quot;</source>
        <translation>应为 &quot;%1&quot;，实际为 &quot;%2&quot;</translation>
    </message>
    <message>
        <source>expected an integer</source>
        <translation>应为整数</translation>
    </message>
    <message>
        <source>version %1 is newer than this Kinema reads (%2)</source>
        <translation>版本 %1 比此版本的 Kinema 能读取的版本（%2）新</translation>
    </message>
    <message>
        <source>expected a non-empty array of bands</source>
        <translation>应为非空的范围带数组</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is used by another band</source>
        <translation>&quot;%1&quot; 已被另一个范围带使用</translation>
    </message>
    <message>
        <source>unknown gait band set &apos;%1&apos; (not a file; built-in sets in %2: %3)</source>
        <translation>未知的步态范围带集 &apos;%1&apos;（不是文件；%2 中的内置集：%3）</translation>
    </message>
    <message>
        <source>none</source>
        <comment>no built-in gait band set</comment>
        <translation>无</translation>
    </message>
</context>
<context>
    <name>kinema::io::GaitEventsFile</name>
    <message>
        <source>missing field</source>
        <translation>缺少字段</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>应为对象</translation>
    </message>
    <message>
        <source>expected &quot;%1&quot;</source>
        <translation>应为 &quot;%1&quot;</translation>
    </message>
    <message>
        <source>expected %1 or lower</source>
        <translation>应为 %1 或更低</translation>
    </message>
    <message>
        <source>expected the capture&apos;s file name</source>
        <translation>应为采集文件的文件名</translation>
    </message>
    <message>
        <source>expected a whole number of frames</source>
        <translation>应为整数帧数</translation>
    </message>
    <message>
        <source>expected seconds per frame (&gt; 0)</source>
        <translation>应为每帧秒数（&gt; 0）</translation>
    </message>
    <message>
        <source>expected an array</source>
        <translation>应为数组</translation>
    </message>
    <message>
        <source>expected &quot;left&quot; or &quot;right&quot;</source>
        <translation>应为 &quot;left&quot; 或 &quot;right&quot;</translation>
    </message>
    <message>
        <source>expected &quot;foot_strike&quot; or &quot;foot_off&quot;</source>
        <translation>应为 &quot;foot_strike&quot; 或 &quot;foot_off&quot;</translation>
    </message>
    <message>
        <source>expected a frame number (0-based)</source>
        <translation>应为帧号（从 0 开始）</translation>
    </message>
    <message>
        <source>frame %1 is outside the capture&apos;s %2 frames</source>
        <translation>帧 %1 超出了采集文件的 %2 帧</translation>
    </message>
    <message>
        <source>expected true or false</source>
        <translation>应为 true 或 false</translation>
    </message>
    <message>
        <source>expected a number from 0 to 1</source>
        <translation>应为 0 到 1 之间的数值</translation>
    </message>
</context>
<context>
    <name>kinema::io::GaitSession</name>
    <message>
        <source>reference frame %1 is beyond the last frame (%2 frames)</source>
        <translation>参考帧 %1 超出了最后一帧（共 %2 帧）</translation>
    </message>
    <message>
        <source>%1 was saved for %2 frames; the capture has %3</source>
        <translation>%1 是按 %2 帧保存的；采集文件有 %3 帧</translation>
    </message>
</context>
<context>
    <name>kinema::io::ImageFile</name>
    <message>
        <source>cannot write %1: the image is empty</source>
        <translation>无法写入 %1：图像为空</translation>
    </message>
    <message>
        <source>cannot write %1: %2 channels (RGB or RGBA expected)</source>
        <translation>无法写入 %1：%2 个通道（应为 RGB 或 RGBA）</translation>
    </message>
    <message>
        <source>cannot write %1: rows overlap (row stride too small)</source>
        <translation>无法写入 %1：行相互重叠（行跨度太小）</translation>
    </message>
    <message>
        <source>the encoder failed</source>
        <translation>编码器出错</translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>%1: no extension (images: %2)</source>
        <translation>%1：没有扩展名（图像：%2）</translation>
    </message>
    <message>
        <source>%1: unsupported extension %2 (images: %3)</source>
        <translation>%1：不支持的扩展名 %2（图像：%3）</translation>
    </message>
    <message>
        <source>cannot write %1: no %2 encoder (%3)</source>
        <translation>无法写入 %1：没有 %2 编码器（%3）</translation>
    </message>
    <message>
        <source>cannot write %1: the GIF encoder wrote a stream that cannot be joined</source>
        <translation>无法写入 %1：GIF 编码器写出的数据流无法拼接</translation>
    </message>
    <message>
        <source>no GIF encoder (%1)</source>
        <translation>没有 GIF 编码器（%1）</translation>
    </message>
    <message>
        <source>%1: an animation is written as GIF; the name must end in .gif</source>
        <translation>%1：动画以 GIF 格式写入；文件名必须以 .gif 结尾</translation>
    </message>
    <message>
        <source>cannot write %1: bad size %2x%3</source>
        <translation>无法写入 %1：尺寸 %2x%3 无效</translation>
    </message>
    <message>
        <source>cannot write %1: bad frame rate %2 (more than 0, at most 100 frames per second)</source>
        <translation>无法写入 %1：帧率 %2 无效（应大于 0，至多每秒 100 帧）</translation>
    </message>
    <message>
        <source>cannot write %1: no GIF encoder (%2)</source>
        <translation>无法写入 %1：没有 GIF 编码器（%2）</translation>
    </message>
    <message>
        <source>cannot write %1: this OpenImageIO&apos;s GIF output cannot write animations</source>
        <translation>无法写入 %1：此版本 OpenImageIO 的 GIF 输出无法写入动画</translation>
    </message>
    <message>
        <source>cannot write %1: frame %2 is %3x%4, the animation %5x%6</source>
        <translation>无法写入 %1：第 %2 帧为 %3x%4，而动画为 %5x%6</translation>
    </message>
    <message>
        <source>cannot write %1: no frame to write</source>
        <translation>无法写入 %1：没有可写入的帧</translation>
    </message>
</context>
<context>
    <name>kinema::io::JointMappingFile</name>
    <message>
        <source>missing field (an object role -&gt; joint name)</source>
        <translation>缺少字段（一个“角色 -&gt; 关节名称”的对象）</translation>
    </message>
    <message>
        <source>unknown role (e.g. pelvis, thorax, left_hip, right_knee)</source>
        <translation>未知的角色（例如 pelvis、thorax、left_hip、right_knee）</translation>
    </message>
    <message>
        <source>expected a joint name or null</source>
        <translation>应为关节名称或 null</translation>
    </message>
    <message>
        <source>the skeleton has no joint &apos;%1&apos;</source>
        <translation>骨架中没有关节 &apos;%1&apos;</translation>
    </message>
</context>
<context>
    <name>kinema::io::JsonText</name>
    <message>
        <source>expected a number within ±1.8e308, found %1</source>
        <translation>应为 ±1.8e308 以内的数值，实际为 %1</translation>
    </message>
    <message>
        <source>invalid JSON: %1</source>
        <translation>无效的 JSON：%1</translation>
    </message>
    <message>
        <source>nesting deeper than %1</source>
        <translation>嵌套深度超过 %1</translation>
    </message>
</context>
<context>
    <name>kinema::io::NormSetFile</name>
    <message>
        <source>missing field</source>
        <translation>缺少字段</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>应为字符串</translation>
    </message>
    <message>
        <source>expected a number (degrees)</source>
        <translation>应为数值（度）</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>应为对象</translation>
    </message>
    <message>
        <source>must not be negative</source>
        <translation>不能为负数</translation>
    </message>
    <message>
        <source>expected an object of joints</source>
        <translation>应为由关节组成的对象</translation>
    </message>
    <message>
        <source>unknown joint (expected hip, knee, ankle, shoulder or elbow)</source>
        <translation>未知的关节（应为 hip、knee、ankle、shoulder 或 elbow）</translation>
    </message>
    <message>
        <source>expected an object of DOFs</source>
        <translation>应为由自由度组成的对象</translation>
    </message>
    <message>
        <source>unknown DOF (expected %1)</source>
        <translation>未知的自由度（应为 %1 之一）</translation>
    </message>
    <message>
        <source>expected an object with min and/or max</source>
        <translation>应为含 min 和/或 max 的对象</translation>
    </message>
    <message>
        <source>missing field: min or max (leave the DOF out when the source has none)</source>
        <translation>缺少字段：min 或 max（来源中没有时请省略该自由度）</translation>
    </message>
    <message>
        <source>min %1 &gt; max %2</source>
        <translation>min %1 &gt; max %2</translation>
    </message>
    <message>
        <source>expected an array of numbers or nulls</source>
        <translation>应为由数值或 null 组成的数组</translation>
    </message>
    <message>
        <source>expected numbers or nulls</source>
        <translation>应为数值或 null</translation>
    </message>
    <message>
        <source>%1 (gait)</source>
        <comment>a gait norm&apos;s id</comment>
        <translation>%1（步态）</translation>
    </message>
    <message>
        <source>unknown norm set &apos;%1&apos; (not a file; built-in sets in %2: %3)</source>
        <translation>未知的常模集 &apos;%1&apos;（不是文件；%2 中的内置集：%3）</translation>
    </message>
    <message>
        <source>none</source>
        <comment>no built-in norm set</comment>
        <translation>无</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitAcquisition</name>
    <message>
        <source>the suit acquisition needs a way to open the device</source>
        <translation>动捕服采集需要一种打开设备的方式</translation>
    </message>
    <message>
        <source>the suit acquisition&apos;s rings need room for at least two entries</source>
        <translation>动捕服采集的环形缓冲区至少需要容纳两项</translation>
    </message>
    <message>
        <source>the suit&apos;s rate must be positive, not %1</source>
        <translation>动捕服的帧率必须为正数，而不是 %1</translation>
    </message>
    <message>
        <source>cannot open the suit: %1</source>
        <translation>无法打开动捕服：%1</translation>
    </message>
    <message>
        <source>the suit is not connected; looking for it every %1 ms</source>
        <translation>动捕服未连接；每 %1 毫秒查找一次</translation>
    </message>
    <message>
        <source>the suit %1 is not connected; looking for it every %2 ms</source>
        <translation>动捕服 %1 未连接；每 %2 毫秒查找一次</translation>
    </message>
    <message>
        <source>the suit did not answer DEVICE_INFO (%1); carrying on</source>
        <translation>动捕服未应答 DEVICE_INFO（%1）；继续进行</translation>
    </message>
    <message>
        <source>the suit&apos;s DEVICE_INFO was refused: %1; carrying on</source>
        <translation>动捕服的 DEVICE_INFO 被拒收：%1；继续进行</translation>
    </message>
    <message>
        <source>the suit refused STREAM_CONTROL start (%1); reading what it sends</source>
        <translation>动捕服拒绝了 STREAM_CONTROL start（%1）；读取它发送的数据</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <comment>two messages, one after the other</comment>
        <translation>%1；%2</translation>
    </message>
    <message>
        <source>connected to the suit at %1 Hz</source>
        <translation>已连接到动捕服，%1 Hz</translation>
    </message>
    <message>
        <source>connected to the suit: %1</source>
        <translation>已连接到动捕服：%1</translation>
    </message>
    <message>
        <source>connected to suit %1 at %2 Hz</source>
        <translation>已连接到动捕服 %1，%2 Hz</translation>
    </message>
    <message>
        <source>connected to suit %1: %2</source>
        <translation>已连接到动捕服 %1：%2</translation>
    </message>
    <message>
        <source>%1; reconnected: epoch %2 (the sequence starts again; calibrate again if the suit was switched off)</source>
        <translation>%1；已重新连接：第 %2 次连接（序号重新开始；如果动捕服曾关机，请重新校准）</translation>
    </message>
    <message>
        <source>the replayed log ended: %1</source>
        <translation>回放的日志已结束：%1</translation>
    </message>
    <message>
        <source>the suit was disconnected (%1); looking for it again every %2 ms</source>
        <translation>动捕服已断开（%1）；每 %2 毫秒重新查找一次</translation>
    </message>
    <message>
        <source>suit %1 was disconnected (%2); looking for it again every %3 ms</source>
        <translation>动捕服 %1 已断开（%2）；每 %3 毫秒重新查找一次</translation>
    </message>
    <message>
        <source>%1; stopped, but the suit refused STREAM_CONTROL stop (%2)</source>
        <translation>%1；已停止，但动捕服拒绝了 STREAM_CONTROL stop（%2）</translation>
    </message>
    <message>
        <source>the acquisition stopped on an error: %1</source>
        <translation>采集因错误而停止：%1</translation>
    </message>
    <message>
        <source>the acquisition stopped on an unknown error</source>
        <translation>采集因未知错误而停止</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitEmulatedTransport</name>
    <message>
        <source>the emulated suit %1 was unplugged</source>
        <translation>模拟动捕服 %1 已被拔出</translation>
    </message>
    <message>
        <source>the emulated suit stalled feature report %1 (Broken pipe)</source>
        <translation>模拟动捕服未接受特征报告 %1（Broken pipe）</translation>
    </message>
    <message>
        <source>the emulated suit stalled a feature report (Broken pipe)</source>
        <translation>模拟动捕服未接受一个特征报告（Broken pipe）</translation>
    </message>
    <message>
        <source>the suit has no output reports</source>
        <translation>动捕服没有输出报告</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitHid</name>
    <message>
        <source>The USB HID library (hidapi) could not be initialised.</source>
        <translation>无法初始化 USB HID 库（hidapi）。</translation>
    </message>
    <message>
        <source>unknown hidapi error</source>
        <translation>未知的 hidapi 错误</translation>
    </message>
    <message>
        <source>No suit is connected: a USB device 1209:5EED is, but none of its interfaces is on the vendor usage page 0xFF00 (usage 0x01).</source>
        <translation>未连接动捕服：已连接一个 USB 设备 1209:5EED，但它的接口都不在厂商用途页 0xFF00（用途 0x01）上。</translation>
    </message>
    <message>
        <source>No suit is connected (looked for USB HID 1209:5EED on the vendor usage page 0xFF00).</source>
        <translation>未连接动捕服（已在厂商用途页 0xFF00 上查找 USB HID 1209:5EED）。</translation>
    </message>
    <message>
        <source>No suit was found: the HID devices could not be listed (hidapi: %1).</source>
        <translation>未找到动捕服：无法列出 HID 设备（hidapi：%1）。</translation>
    </message>
    <message>
        <source>The suit %1 (%2) is gone: %3</source>
        <translation>动捕服 %1（%2）已断开：%3</translation>
    </message>
    <message>
        <source>feature report 0x%1: the buffer is empty.</source>
        <translation>特征报告 0x%1：缓冲区为空。</translation>
    </message>
    <message>
        <source>Reading feature report 0x%1 failed: %2</source>
        <translation>读取特征报告 0x%1 失败：%2</translation>
    </message>
    <message>
        <source>Sending a feature report failed: it is empty.</source>
        <translation>发送特征报告失败：报告为空。</translation>
    </message>
    <message>
        <source>Sending feature report 0x%1 failed: %2</source>
        <translation>发送特征报告 0x%1 失败：%2</translation>
    </message>
    <message>
        <source>Sending an output report failed: it is empty.</source>
        <translation>发送输出报告失败：报告为空。</translation>
    </message>
    <message>
        <source>Sending output report 0x%1 failed: %2</source>
        <translation>发送输出报告 0x%1 失败：%2</translation>
    </message>
    <message>
        <source>No suit with serial number or path &apos;%1&apos; is connected. %2</source>
        <translation>未连接序列号或路径为 &apos;%1&apos; 的动捕服。%2</translation>
    </message>
    <message>
        <source>%1 at %2</source>
        <comment>a connected suit: its serial at its path</comment>
        <translation>%1（位于 %2）</translation>
    </message>
    <message>
        <source>No suit with serial number or path &apos;%1&apos; is connected (connected:%2).</source>
        <translation>未连接序列号或路径为 &apos;%1&apos; 的动捕服（已连接：%2）。</translation>
    </message>
    <message>
        <source>The suit %1 at %2 could not be opened: %3 (without root, install resources/udev/70-kinema-suit.rules).</source>
        <translation>无法打开位于 %2 的动捕服 %1：%3（非 root 用户请安装 resources/udev/70-kinema-suit.rules）。</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitRawLog</name>
    <message>
        <source>%1: offset %2: %3</source>
        <translation>%1：偏移 %2：%3</translation>
    </message>
    <message>
        <source>not a Kinema raw suit log (it does not begin with &quot;KSUITLOG&quot; and a 24-byte header)</source>
        <translation>不是 Kinema 动捕服原始日志（它不以 &quot;KSUITLOG&quot; 和 24 字节的文件头开始）</translation>
    </message>
    <message>
        <source>raw log version %1 is not supported (this Kinema reads version %2)</source>
        <translation>不支持原始日志版本 %1（此版本的 Kinema 读取版本 %2）</translation>
    </message>
    <message>
        <source>reports of %1 bytes; the suit&apos;s are %2</source>
        <translation>报告为 %1 字节；动捕服的报告为 %2 字节</translation>
    </message>
    <message>
        <source>the last record has %1 of %2 bytes (the log was cut short, e.g. by a crash); it was dropped, %3 complete reports were read</source>
        <translation>最后一条记录只有 %1/%2 字节（日志被截断，例如因程序崩溃）；已丢弃该记录，读取了 %3 个完整的报告</translation>
    </message>
    <message>
        <source>%1: cannot create the raw suit log: %2</source>
        <translation>%1：无法创建动捕服原始日志：%2</translation>
    </message>
    <message>
        <source>%1: the raw suit log is closed</source>
        <translation>%1：动捕服原始日志已关闭</translation>
    </message>
    <message>
        <source>%1: offset %2: cannot write the raw suit log: %3</source>
        <translation>%1：偏移 %2：无法写入动捕服原始日志：%3</translation>
    </message>
    <message>
        <source>%1: cannot write the raw suit log: %2</source>
        <translation>%1：无法写入动捕服原始日志：%2</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitRecorder</name>
    <message>
        <source>%1: the recording&apos;s frame time must be positive</source>
        <translation>%1：录制的帧时长必须为正数</translation>
    </message>
    <message>
        <source>%1: the BVH writer wrote no &quot;Frames:&quot; line</source>
        <translation>%1：BVH 写入器没有写出 &quot;Frames:&quot; 行</translation>
    </message>
    <message>
        <source>%1: cannot create the recording: %2</source>
        <translation>%1：无法创建录制文件：%2</translation>
    </message>
    <message>
        <source>%1: cannot write the header: %2</source>
        <translation>%1：无法写入文件头：%2</translation>
    </message>
    <message>
        <source>%1: cannot write a frame: %2</source>
        <translation>%1：无法写入一帧：%2</translation>
    </message>
    <message>
        <source>%1: the recording is finished</source>
        <translation>%1：录制已结束</translation>
    </message>
    <message>
        <source>%1: cannot write the frames: %2</source>
        <translation>%1：无法写入各帧：%2</translation>
    </message>
    <message>
        <source>%1: cannot update the frame count: %2</source>
        <translation>%1：无法更新帧数：%2</translation>
    </message>
    <message>
        <source>%1: cannot close the recording: %2</source>
        <translation>%1：无法关闭录制文件：%2</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitReplay</name>
    <message>
        <source>%1; %2</source>
        <comment>two messages, one after the other</comment>
        <translation>%1；%2</translation>
    </message>
    <message>
        <source>%1: the log ended after %2 reports</source>
        <translation>%1：日志在 %2 个报告之后结束</translation>
    </message>
    <message>
        <source>%1: the log holds no answer to feature report %2</source>
        <translation>%1：日志中没有对特征报告 %2 的应答</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitSession</name>
    <message>
        <source>recording to %1</source>
        <translation>正在录制到 %1</translation>
    </message>
    <message>
        <source>recording to %1 once the suit is calibrated</source>
        <translation>动捕服校准后将录制到 %1</translation>
    </message>
    <message>
        <source>recorded %1 frames to %2</source>
        <translation>已录制 %1 帧到 %2</translation>
    </message>
    <message>
        <source>heading reset: forward is where the subject faces now</source>
        <translation>航向已重置：受试者当前面朝的方向即为前方</translation>
    </message>
    <message>
        <source>the heading could not be reset: %1</source>
        <translation>无法重置航向：%1</translation>
    </message>
    <message>
        <source>the suit session stopped: %1</source>
        <translation>动捕服会话已停止：%1</translation>
    </message>
</context>
<context>
    <name>kinema::io::SuitUhid</name>
    <message>
        <source>%1: cannot write: %2</source>
        <translation>%1：无法写入：%2</translation>
    </message>
    <message>
        <source>%1: cannot open: %2</source>
        <translation>%1：无法打开：%2</translation>
    </message>
</context>
<context>
    <name>kinema::ui::AboutDialog</name>
    <message>
        <source>About Kinema</source>
        <translation>关于 Kinema</translation>
    </message>
</context>
<context>
    <name>kinema::ui::AcquisitionModel</name>
    <message>
        <source>%1 (serial %2)</source>
        <translation>%1（序列号 %2）</translation>
    </message>
    <message>
        <source>Suit</source>
        <translation>动捕服</translation>
    </message>
    <message>
        <source>A suit on USB: %1, %2 %3</source>
        <translation>USB 上的惯性动作捕捉服：%1，%2 %3</translation>
    </message>
    <message>
        <source>Software suit (emulator): no suit is plugged in</source>
        <translation>软件模拟服（模拟器）：未插入动捕服</translation>
    </message>
    <message>
        <source>Software suit (emulator)</source>
        <translation>软件模拟服（模拟器）</translation>
    </message>
    <message>
        <source>Not a real suit: Kinema&apos;s software suit plays the normal demo gait through the same protocol, for trying the acquisition without hardware. Its patient stands still for 8 s (time to calibrate), then walks four gait cycles and starts over.</source>
        <translation>并非真实的动捕服：Kinema 的软件模拟服通过相同的通信协议播放正常步态示例，用于在没有硬件时试用采集功能。其中的患者先静止站立 8 秒（供校准），然后行走四个步态周期，再从头开始。</translation>
    </message>
    <message>
        <source>Could not connect to %1: %2</source>
        <translation>无法连接到 %1：%2</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>正在连接 %1…</translation>
    </message>
    <message>
        <source>Live: %1</source>
        <translation>实时：%1</translation>
    </message>
    <message>
        <source>Disconnected from %1.</source>
        <translation>已断开与 %1 的连接。</translation>
    </message>
    <message>
        <source>Recorded %1: opening it for review.</source>
        <translation>已录制 %1：正在打开以供回顾。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::AcquisitionPanel</name>
    <message>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <source>streaming: calibrate to see the figure move and to record</source>
        <translation>正在接收数据：校准后人体模型才会随之运动，并可开始录制</translation>
    </message>
    <message>
        <source>calibrating: stand still</source>
        <translation>正在校准：请保持静止</translation>
    </message>
    <message>
        <source>calibrated: ready to record</source>
        <translation>已校准：可以录制</translation>
    </message>
    <message>
        <source>recording</source>
        <translation>正在录制</translation>
    </message>
    <message>
        <source>disconnected: looking for the suit again</source>
        <translation>连接已断开：正在重新查找动捕服</translation>
    </message>
    <message>
        <source>the log has ended</source>
        <translation>日志已播放完毕</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <source>Suit</source>
        <translation>动捕服</translation>
    </message>
    <message>
        <source>The suits found on USB; the software suit (emulator) is always offered and says so.</source>
        <translation>在 USB 上找到的惯性动作捕捉服；软件模拟服（模拟器）始终在列，并注明是模拟器。</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Look for suits on USB again</source>
        <translation>重新在 USB 上查找动捕服</translation>
    </message>
    <message>
        <source> cm</source>
        <translation> 厘米</translation>
    </message>
    <message>
        <source>The patient&apos;s standing height: sizes the recorded skeleton</source>
        <translation>患者的站立身高：用于确定录制骨架的尺寸</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Battery charge (percent and volts) and the radio link, from the suit&apos;s status report</source>
        <translation>电池电量（百分比和电压）及无线链路状态，来自动捕服的状态报告</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>身高</translation>
    </message>
    <message>
        <source>State</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Battery</source>
        <translation>电池</translation>
    </message>
    <message>
        <source>Sensors</source>
        <translation>传感器</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>N-pose (arms at the sides)</source>
        <translation>N 姿势（双臂垂于体侧）</translation>
    </message>
    <message>
        <source>T-pose (arms out)</source>
        <translation>T 姿势（双臂侧平举）</translation>
    </message>
    <message>
        <source>The pose the patient stands in while the suit calibrates; it becomes the recording&apos;s zero (neutral)</source>
        <translation>动捕服校准时患者保持的姿势；它即录制数据的零位（中立位）</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>Time to get into the pose before the three seconds of standing still begin</source>
        <translation>在 3 秒静止站立开始之前摆好姿势的准备时间</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>校准</translation>
    </message>
    <message>
        <source>Stand still in the pose for three seconds; a moving patient is refused and told which sensor moved</source>
        <translation>以该姿势静止站立 3 秒；患者若有移动，校准将被拒绝，并提示是哪个传感器移动了</translation>
    </message>
    <message>
        <source>Reset heading</source>
        <translation>航向重置</translation>
    </message>
    <message>
        <source>The patient faces forward and stands still: corrects the heading (yaw drift) without a new calibration</source>
        <translation>患者面朝前方并保持静止：无需重新校准即可校正航向（偏航漂移）</translation>
    </message>
    <message>
        <source>Pose</source>
        <translation>姿势</translation>
    </message>
    <message>
        <source>Countdown</source>
        <translation>倒计时</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>录制</translation>
    </message>
    <message>
        <source>The BVH file the recording is written to; its raw report log and metadata go beside it</source>
        <translation>录制写入的 BVH 文件；原始报告日志和元数据保存在它旁边</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Record</source>
        <translation>录制</translation>
    </message>
    <message>
        <source>Start recording (the suit must be calibrated); press again to stop and open the recording for review</source>
        <translation>开始录制（动捕服须已校准）；再按一次即停止，并打开录制结果以供回顾</translation>
    </message>
    <message>
        <source>Time recorded (minutes:seconds), from the suit&apos;s own clock</source>
        <translation>已录制时长（分:秒），按动捕服自身的时钟计</translation>
    </message>
    <message>
        <source>Counters</source>
        <translation>计数</translation>
    </message>
    <message>
        <source>Frames per second arriving from the suit (by the suit&apos;s clock)</source>
        <translation>每秒从动捕服收到的帧数（按动捕服的时钟计）</translation>
    </message>
    <message>
        <source>Frames the suit sent that never arrived (sequence gaps); the recording interpolates short gaps and flags them</source>
        <translation>动捕服已发送但未收到的帧（序号缺口）；录制时对短缺口插值并加以标记</translation>
    </message>
    <message>
        <source>Reports refused because their checksum (CRC-16) was wrong</source>
        <translation>因校验和（CRC-16）错误而被拒收的报告</translation>
    </message>
    <message>
        <source>Sensor samples marked stale (not updated in their frame, or their chunk was lost)</source>
        <translation>标记为过时的传感器样本（在所属帧中未更新，或所在数据块丢失）</translation>
    </message>
    <message>
        <source>Times the suit was found again after it went away</source>
        <translation>动捕服断开后被重新找到的次数</translation>
    </message>
    <message>
        <source>From reading a report to its pose being ready for the view, 99th percentile</source>
        <translation>从读取报告到其姿态可供显示所用的时间，第 99 百分位数</translation>
    </message>
    <message>
        <source>Rate</source>
        <translation>帧率</translation>
    </message>
    <message>
        <source>Lost frames</source>
        <translation>丢帧</translation>
    </message>
    <message>
        <source>CRC errors</source>
        <translation>CRC 错误</translation>
    </message>
    <message>
        <source>Stale samples</source>
        <translation>过时样本</translation>
    </message>
    <message>
        <source>Reconnections</source>
        <translation>重新连接</translation>
    </message>
    <message>
        <source>Latency (p99)</source>
        <translation>延迟（p99）</translation>
    </message>
    <message>
        <source>Looking for suits on USB failed: %1</source>
        <translation>在 USB 上查找动捕服失败：%1</translation>
    </message>
    <message>
        <source>The folder %1 does not exist and cannot be made: choose another file.</source>
        <translation>文件夹 %1 不存在且无法创建：请选择其他文件。</translation>
    </message>
    <message>
        <source>%1 exists already: recordings never overwrite a file, choose another name.</source>
        <translation>%1 已存在：录制从不覆盖已有文件，请另选文件名。</translation>
    </message>
    <message>
        <source>Record to</source>
        <translation>录制到</translation>
    </message>
    <message>
        <source>BVH motion (*.bvh)</source>
        <translation>BVH 运动数据 (*.bvh)</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <source>Stop the session (a recording under way is finished first)</source>
        <translation>结束会话（正在进行的录制会先完成）</translation>
    </message>
    <message>
        <source>Connect to the chosen suit and show it live</source>
        <translation>连接所选动捕服并实时显示</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>calibrated (epoch %1)</source>
        <translation>已校准（第 %1 次）</translation>
    </message>
    <message>
        <source>%p %</source>
        <translation>%p%</translation>
    </message>
    <message>
        <source>%1 % (%2 V)</source>
        <translation>%1%（%2 V）</translation>
    </message>
    <message>
        <source>, charging</source>
        <translation>，正在充电</translation>
    </message>
    <message>
        <source>, low: charge the suit</source>
        <translation>，电量低：请为动捕服充电</translation>
    </message>
    <message>
        <source>; link degraded</source>
        <translation>；链路质量下降</translation>
    </message>
    <message>
        <source>; link good</source>
        <translation>；链路良好</translation>
    </message>
    <message>
        <source>no data</source>
        <translation>无数据</translation>
    </message>
    <message>
        <source>absent</source>
        <translation>缺失</translation>
    </message>
    <message>
        <source>stale</source>
        <translation>过时</translation>
    </message>
    <message>
        <source>magnetic disturbance</source>
        <translation>磁干扰</translation>
    </message>
    <message>
        <source>good (accuracy %1 of 3)</source>
        <translation>良好（精度 %1/3）</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <comment>a sensor dot&apos;s tooltip: sensor, its state</comment>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation>%1 毫秒</translation>
    </message>
</context>
<context>
    <name>kinema::ui::ChartView</name>
    <message>
        <source>Curve editing ended: the curve is no longer in the gait&apos;s curve set.</source>
        <translation>曲线编辑已结束：该曲线已不在步态曲线集中。</translation>
    </message>
    <message>
        <source>The curve could not be applied: %1</source>
        <translation>无法应用该曲线：%1</translation>
    </message>
    <message>
        <source>Curves can be edited once the analysis is there.</source>
        <translation>分析完成后才能编辑曲线。</translation>
    </message>
    <message>
        <source>Choose a joint first (click its curve, its row in the table or the joint in the 3D view).</source>
        <translation>请先选择一个关节（单击其曲线、表格中的行或三维视图中的关节）。</translation>
    </message>
    <message>
        <source>The %1 has no clinical angles in this motion.</source>
        <translation>本运动中%1没有临床角度。</translation>
    </message>
    <message>
        <source>Zoom in to at most %1 frames to edit a curve (%2 are in view).</source>
        <translation>请放大到最多 %1 帧再编辑曲线（当前可见 %2 帧）。</translation>
    </message>
    <message>
        <source>At least three frames must be in view to edit a curve.</source>
        <translation>编辑曲线时至少需要可见三帧。</translation>
    </message>
    <message>
        <source>Editing the %1 %2: %3 keys fitted within %4° (RMS %5°). Drag keys; Shift locks the axis, Ctrl moves finely, Ctrl-click adds a key, Delete removes, Esc cancels a drag.</source>
        <translation>正在编辑%1%2：拟合了 %3 个关键点，误差在 %4° 以内（均方根 %5°）。拖动关键点；Shift 锁定方向，Ctrl 精细移动，Ctrl+单击添加关键点，Delete 删除，Esc 取消拖动。</translation>
    </message>
    <message>
        <source>Could not fit keys to this curve: %1</source>
        <translation>无法为该曲线拟合关键点：%1</translation>
    </message>
    <message>
        <source>the set&apos;s curve for both sides (the right half a cycle later)</source>
        <translation>曲线集中两侧共用的曲线（右侧延后半个周期）</translation>
    </message>
    <message>
        <source>the set&apos;s curve</source>
        <translation>曲线集中的曲线</translation>
    </message>
    <message>
        <source>keys fitted to its first cycle (the set does not drive it yet)</source>
        <translation>拟合其第一个周期的关键点（曲线集尚未驱动它）</translation>
    </message>
    <message>
        <source>Editing the %1 %2 of the gait&apos;s curve set: %3, %4 keys over the cycle, shown in every cycle. Drag keys; Shift locks the axis, Ctrl moves finely, Ctrl-click adds a key, Delete removes, Esc cancels a drag.</source>
        <translation>正在编辑步态曲线集中的%1%2：%3，整个周期共 %4 个关键点，在每个周期中显示。拖动关键点；Shift 锁定方向，Ctrl 精细移动，Ctrl+单击添加关键点，Delete 删除，Esc 取消拖动。</translation>
    </message>
    <message>
        <source>A curve keeps at least two keys.</source>
        <translation>曲线至少保留两个关键点。</translation>
    </message>
    <message>
        <source>Delete keys</source>
        <translation>删除关键点</translation>
    </message>
    <message>
        <source>Both sides already share this curve (the right half a cycle later).</source>
        <translation>两侧已共用此曲线（右侧延后半个周期）。</translation>
    </message>
    <message>
        <source>Copy left to right needs a gait curve set with a curve of its own for each side.</source>
        <translation>“左侧复制到右侧”需要每侧各有自己曲线的步态曲线集。</translation>
    </message>
    <message>
        <source>Copy left to right</source>
        <translation>左侧复制到右侧</translation>
    </message>
    <message>
        <source>The curve could not be copied: %1</source>
        <translation>无法复制该曲线：%1</translation>
    </message>
    <message>
        <source>Handle type %1</source>
        <translation>控制柄类型 %1</translation>
    </message>
    <message>
        <source>Key value</source>
        <translation>关键点数值</translation>
    </message>
    <message>
        <source>Analysing…</source>
        <translation>正在分析…</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Normal range (%1)</source>
        <translation>正常范围（%1）</translation>
    </message>
    <message>
        <source>%1 borderline</source>
        <translation>%1 临界</translation>
    </message>
    <message>
        <source>%1 outside</source>
        <translation>%1 超出</translation>
    </message>
    <message>
        <source>%1 %2 (°)</source>
        <comment>a lane&apos;s title: joint, degree of freedom</comment>
        <translation>%1%2（°）</translation>
    </message>
    <message>
        <source>normal %1 … %2</source>
        <translation>正常 %1 … %2</translation>
    </message>
    <message>
        <source>left edited</source>
        <translation>左侧已编辑</translation>
    </message>
    <message>
        <source>right edited</source>
        <translation>右侧已编辑</translation>
    </message>
    <message>
        <source>L %1</source>
        <translation>左 %1</translation>
    </message>
    <message>
        <source>R %1</source>
        <translation>右 %1</translation>
    </message>
    <message>
        <source>dotted: the set&apos;s curve when editing began; RMS change %1</source>
        <translation>点线：开始编辑时曲线集中的曲线；均方根变化 %1</translation>
    </message>
    <message>
        <source>dotted: as captured; RMS change %1</source>
        <translation>点线：采集时的数据；均方根变化 %1</translation>
    </message>
    <message>
        <source>dotted: before this editing; RMS change %1</source>
        <translation>点线：本次编辑之前；均方根变化 %1</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>时间（秒）</translation>
    </message>
    <message>
        <source>Curve editing ended: an undo or redo changed the motion. Press E to edit again.</source>
        <translation>曲线编辑已结束：撤销或重做改变了运动数据。按 E 重新编辑。</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <comment>joint-side, degree of freedom: Left hip flexion</comment>
        <translation>%1%2</translation>
    </message>
    <message>
        <source>: %1 … %2, normal %3 … %4</source>
        <translation>：%1 … %2，正常 %3 … %4</translation>
    </message>
    <message>
        <source>within the normal range throughout</source>
        <translation>全程在正常范围内</translation>
    </message>
    <message>
        <source>%1 normal %2–%3 s, %4%5 at %6 s</source>
        <translation>%2–%3 秒%1正常，%6 秒时 %4%5</translation>
    </message>
    <message>
        <source>above</source>
        <translation>高于</translation>
    </message>
    <message>
        <source>below</source>
        <translation>低于</translation>
    </message>
    <message>
        <source>… and %1 more</source>
        <translation>……另有 %1 处</translation>
    </message>
    <message>
        <source>: no normal range in this norm set</source>
        <translation>：本常模集中没有正常范围</translation>
    </message>
    <message>
        <source>Add key</source>
        <translation>添加关键点</translation>
    </message>
    <message>
        <source>Key added at %1 s.</source>
        <translation>已在 %1 秒处添加关键点。</translation>
    </message>
    <message>
        <source>Move keys</source>
        <translation>移动关键点</translation>
    </message>
    <message>
        <source>Curve editing ended.</source>
        <translation>曲线编辑已结束。</translation>
    </message>
    <message>
        <source>Drag cancelled.</source>
        <translation>已取消拖动。</translation>
    </message>
    <message>
        <source>Nudge keys</source>
        <translation>微调关键点</translation>
    </message>
    <message>
        <source>Key %1: %2 s, %3 (%4)</source>
        <translation>关键点 %1：%2 秒，%3（%4）</translation>
    </message>
    <message>
        <source>Click or drag: move the current frame. Wheel: zoom in time; Ctrl+wheel: zoom the angle; Shift+wheel or middle-drag: pan. Home: all; F: the chosen range; E: edit the selected curve.</source>
        <translation>单击或拖动：移动当前帧。滚轮：缩放时间；Ctrl+滚轮：缩放角度；Shift+滚轮或中键拖动：平移。Home：全部；F：所选范围；E：编辑所选曲线。</translation>
    </message>
    <message>
        <source>L %1 %</source>
        <translation>左 %1 %</translation>
    </message>
    <message>
        <source>R %1 %</source>
        <translation>右 %1 %</translation>
    </message>
    <message>
        <source>Select keys of the edited curve to copy them.</source>
        <translation>请先选择所编辑曲线上的关键点再复制。</translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) copied. Ctrl+V pastes them at the current time.</source>
        <translation>
            <numerusform>已复制 %n 个关键点。按 Ctrl+V 粘贴到当前时间。</numerusform>
        </translation>
    </message>
    <message>
        <source>Copy keys first (select them and press Ctrl+C).</source>
        <translation>请先复制关键点（选中后按 Ctrl+C）。</translation>
    </message>
    <message>
        <source>The copied keys are of another kind of curve (seconds of a capture or % of a gait cycle): paste them onto a curve of the same kind.</source>
        <translation>复制的关键点属于另一类曲线（采集数据的秒数或步态周期的 %）：请粘贴到同类曲线上。</translation>
    </message>
    <message>
        <source>The copied keys would lie beyond the edited frames: move the current frame.</source>
        <translation>复制的关键点将落在所编辑的帧范围之外：请移动当前帧。</translation>
    </message>
    <message>
        <source>Paste keys</source>
        <translation>粘贴关键点</translation>
    </message>
    <message numerus="yes">
        <source>%n key(s) pasted at the current time.</source>
        <translation>
            <numerusform>已在当前时间粘贴 %n 个关键点。</numerusform>
        </translation>
    </message>
    <message>
        <source>The keys could not be pasted: %1</source>
        <translation>无法粘贴关键点：%1</translation>
    </message>
    <message>
        <source>Unify tangents</source>
        <translation>统一切线</translation>
    </message>
    <message>
        <source>Alt: the tangent is broken (handle type Free); Chart ▸ Unify tangents aligns it again.</source>
        <translation>Alt：切线已断开（控制柄类型“自由”）；“图表 ▸ 统一切线”可使其重新对齐。</translation>
    </message>
    <message>
        <source>Dragging a handle turns the tangent (Aligned); Alt breaks it; Esc cancels.</source>
        <translation>拖动控制柄可旋转切线（对齐）；按住 Alt 则断开切线；Esc 取消。</translation>
    </message>
    <message>
        <source>Break tangent</source>
        <translation>断开切线</translation>
    </message>
    <message>
        <source>Move handle</source>
        <translation>移动控制柄</translation>
    </message>
    <message>
        <source>Left cursor line: %1 % of the left gait cycle (the current frame). Drag it to move the frame.</source>
        <translation>左光标线：左侧步态周期的 %1 %（当前帧）。拖动它可移动当前帧。</translation>
    </message>
    <message>
        <source>Right cursor line: %1 % of the right gait cycle, locked half a cycle after the left. Drag it to move the frame; [ and ] move it.</source>
        <translation>右光标线：右侧步态周期的 %1 %，锁定在左光标线之后半个周期。拖动它可移动当前帧；[ 和 ] 可移动它。</translation>
    </message>
    <message>
        <source>Right cursor line: %1 % of the right gait cycle. Drag it, or press [ and ], to read the right side elsewhere in its cycle.</source>
        <translation>右光标线：右侧步态周期的 %1 %。拖动它或按 [ 和 ]，可读取右侧在其周期中其他位置的数值。</translation>
    </message>
    <message>
        <source>The clip holds no whole gait cycle to show in %.</source>
        <translation>该片段没有完整的步态周期可按百分比显示。</translation>
    </message>
    <message>
        <source>No gait cycle of the left foot was found: the Gait tab says why. The time axis stays in seconds.</source>
        <translation>未找到左脚的步态周期（原因见“步态”选项卡）。时间轴仍以秒显示。</translation>
    </message>
    <message>
        <source>Time axis in % of the gait cycle: the view follows the current frame&apos;s cycle. Home goes back to seconds.</source>
        <translation>时间轴以步态周期百分比显示：视图跟随当前帧所在的周期。按 Home 返回以秒显示。</translation>
    </message>
    <message>
        <source>Time axis in seconds.</source>
        <translation>时间轴以秒显示。</translation>
    </message>
    <message>
        <source>cycle</source>
        <translation>周期</translation>
    </message>
    <message>
        <source>left cycle</source>
        <translation>左侧周期</translation>
    </message>
</context>
<context>
    <name>kinema::ui::CycleView</name>
    <message>
        <source>Every gait variable over the gait cycle: thin lines are single cycles, thick lines the side&apos;s mean (left red, right blue dashed), grey the normal band (mean ± 1 SD), vertical lines toe off. Click to go to that percent of the current cycle.</source>
        <translation>步态周期中的每个步态变量：细线为单个周期，粗线为该侧均值（左侧红色，右侧蓝色虚线），灰色为正常范围带（均值 ± 1 SD），竖线为足离地。单击可跳到当前周期的相应百分比处。</translation>
    </message>
    <message>
        <source>Left red, right blue dashed · thin: each cycle, thick: the side&apos;s mean · ticks at the top: toe off</source>
        <translation>左侧红色，右侧蓝色虚线 · 细线：各周期，粗线：该侧均值 · 顶部刻度：足离地</translation>
    </message>
    <message>
        <source> · grey: %1 (mean ± 1 SD)</source>
        <translation> · 灰色：%1（均值 ± 1 SD）</translation>
    </message>
    <message>
        <source> · dotted: %1</source>
        <translation> · 点线：%1</translation>
    </message>
    <message>
        <source>Finding the gait cycles…</source>
        <translation>正在查找步态周期…</translation>
    </message>
    <message>
        <source>No gait cycles in this motion.</source>
        <translation>本运动中没有步态周期。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::DeviationPanel</name>
    <message>
        <source>Norm set:</source>
        <translation>常模集：</translation>
    </message>
    <message>
        <source>Kept to compare with the source paper. </source>
        <translation>保留用于与原始文献对照。</translation>
    </message>
    <message>
        <source>Copy</source>
        <translation>复制</translation>
    </message>
    <message>
        <source>Copy the table as tab-separated text</source>
        <translation>将表格复制为制表符分隔的文本</translation>
    </message>
    <message>
        <source>Norm sets could not be read: %1</source>
        <translation>无法读取常模集：%1</translation>
    </message>
    <message>
        <source>Copy as text</source>
        <translation>复制为文本</translation>
    </message>
    <message>
        <source>No clinical joints found in this skeleton (or no norm set).</source>
        <translation>在此骨架中未找到临床关节（或没有常模集）。</translation>
    </message>
    <message>
        <source>not found</source>
        <comment>as in the analysis&apos;s message &apos;its joints were not found&apos;</comment>
        <translation>未找到</translation>
    </message>
    <message>
        <source>&lt;br&gt;Analysis ▸ Load joint mapping… names them (docs/file-formats.md, &quot;Joint mapping JSON&quot;).</source>
        <translation>&lt;br&gt;可用“分析 ▸ 加载关节映射…”指定它们（docs/file-formats.md，“Joint mapping JSON”）。</translation>
    </message>
    <message>
        <source>Analysing the motion against the norm set; the table fills in when done.</source>
        <translation>正在按常模集分析运动；完成后表格将自动填写。</translation>
    </message>
    <message>
        <source>Map joints…</source>
        <translation>映射关节…</translation>
    </message>
    <message>
        <source>Choose the joint of each role from a list (Analysis ▸ Map joints…)</source>
        <translation>从列表中为每个角色选择关节（分析 ▸ 映射关节…）</translation>
    </message>
    <message>
        <source>&lt;b&gt;Joint roles not found:&lt;/b&gt; %1. The table leaves out the joints they carry.</source>
        <translation>&lt;b&gt;未找到关节角色：&lt;/b&gt;%1。表格中不含这些角色所对应的关节。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::DeviationTableModel</name>
    <message>
        <source>Sagittal</source>
        <translation>矢状面</translation>
    </message>
    <message>
        <source>Frontal</source>
        <translation>冠状面</translation>
    </message>
    <message>
        <source>Transverse</source>
        <translation>水平面</translation>
    </message>
    <message>
        <source>no norm</source>
        <translation>无常模</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 %2&lt;/b&gt; — %3&lt;br&gt;observed %4° (frame %5) … %6° (frame %7)&lt;br&gt;normal %8 … %9° (%10)</source>
        <translation>&lt;b&gt;%1%2&lt;/b&gt; — %3&lt;br&gt;实测 %4°（第 %5 帧）… %6°（第 %7 帧）&lt;br&gt;正常 %8 … %9°（%10）</translation>
    </message>
    <message>
        <source>&lt;br&gt;no episode outside the normal range</source>
        <translation>&lt;br&gt;没有超出正常范围的时段</translation>
    </message>
    <message numerus="yes">
        <source>&lt;br&gt;%n frame(s) outside (%1 %), </source>
        <translation>
            <numerusform>&lt;br&gt;%n 帧超出（%1 %），</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n episode(s):</source>
        <translation>
            <numerusform>%n 个时段：</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt;br&gt;&amp;nbsp;%1–%2 s: peak %3° (+%4°) at frame %5</source>
        <translation>&lt;br&gt;&amp;nbsp;%1–%2 秒：第 %5 帧达峰值 %3°（+%4°）</translation>
    </message>
    <message>
        <source>&lt;br&gt;&lt;i&gt;Click to go to the worst frame.&lt;/i&gt;</source>
        <translation>&lt;br&gt;&lt;i&gt;单击跳到最差帧。&lt;/i&gt;</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>侧别</translation>
    </message>
    <message>
        <source>%1  (min … max  [normal]  worst)</source>
        <translation>%1（最小 … 最大 [正常] 最差）</translation>
    </message>
</context>
<context>
    <name>kinema::ui::ExportAnimationReaction</name>
    <message>
        <source>Export frames / animation</source>
        <translation>导出帧序列/动画</translation>
    </message>
    <message>
        <source>All frames (1–%1, %2 s)</source>
        <translation>全部帧（1–%1，%2 秒）</translation>
    </message>
    <message>
        <source>The chosen range (frames %1–%2)</source>
        <translation>所选范围（第 %1–%2 帧）</translation>
    </message>
    <message>
        <source>Gait cycle: %1 %2 (%3–%4 s)</source>
        <translation>步态周期：%1 %2（%3–%4 秒）</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Frames:</source>
        <translation>帧：</translation>
    </message>
    <message>
        <source>Animated GIF (loops, for slides)</source>
        <translation>GIF 动画（循环播放，用于幻灯片）</translation>
    </message>
    <message>
        <source>PNG sequence (name-0001.png, …)</source>
        <translation>PNG 序列（name-0001.png，…）</translation>
    </message>
    <message>
        <source>Format:</source>
        <translation>格式：</translation>
    </message>
    <message>
        <source> frames/s</source>
        <translation> 帧/秒</translation>
    </message>
    <message>
        <source>Every frame (%1 frames/s)</source>
        <translation>每一帧（%1 帧/秒）</translation>
    </message>
    <message>
        <source>Rate:</source>
        <translation>帧率：</translation>
    </message>
    <message>
        <source>480 × 270</source>
        <translation>480 × 270</translation>
    </message>
    <message>
        <source>640 × 360</source>
        <translation>640 × 360</translation>
    </message>
    <message>
        <source>960 × 540</source>
        <translation>960 × 540</translation>
    </message>
    <message>
        <source>1280 × 720</source>
        <translation>1280 × 720</translation>
    </message>
    <message>
        <source>The view&apos;s size (%1 × %2)</source>
        <translation>视图大小（%1 × %2）</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>尺寸：</translation>
    </message>
    <message>
        <source>Animated GIF (*.gif);;PNG sequence (*.png)</source>
        <translation>GIF 动画 (*.gif);;PNG 序列 (*.png)</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>正在导出 %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Exporting %1: frame %2 of %3…</source>
        <translation>正在导出 %1：第 %2 帧，共 %3 帧…</translation>
    </message>
    <message>
        <source>Export cancelled; nothing was written.</source>
        <translation>导出已取消；未写入任何内容。</translation>
    </message>
    <message>
        <source>Could not export the animation</source>
        <translation>无法导出动画</translation>
    </message>
</context>
<context>
    <name>kinema::ui::ExportBakedMotionReaction</name>
    <message>
        <source>Export baked motion as BVH</source>
        <translation>将烘焙后的运动导出为 BVH</translation>
    </message>
    <message>
        <source>BVH motion (*.bvh)</source>
        <translation>BVH 运动数据 (*.bvh)</translation>
    </message>
    <message>
        <source>Not over the captured file</source>
        <translation>不能覆盖采集文件</translation>
    </message>
    <message>
        <source>%1 is the captured file: export the baked motion to a new file.</source>
        <translation>%1 是采集文件：请将烘焙后的运动导出到新文件。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::ExportImageReaction</name>
    <message>
        <source>Export image</source>
        <translation>导出图像</translation>
    </message>
    <message>
        <source>3D view (%1, %2 camera)</source>
        <translation>三维视图（%1，%2相机）</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Deviation table</source>
        <translation>偏差表</translation>
    </message>
    <message>
        <source>Export:</source>
        <translation>导出：</translation>
    </message>
    <message>
        <source>Twice the view (%1 × %2)</source>
        <translation>视图的两倍（%1 × %2）</translation>
    </message>
    <message>
        <source>Full HD (1920 × 1080)</source>
        <translation>全高清（1920 × 1080）</translation>
    </message>
    <message>
        <source>4K UHD (3840 × 2160)</source>
        <translation>4K 超高清（3840 × 2160）</translation>
    </message>
    <message>
        <source>Size:</source>
        <translation>尺寸：</translation>
    </message>
    <message>
        <source>PNG image (*.png);;JPEG image (*.jpg *.jpeg);;TIFF image (*.tif *.tiff)</source>
        <translation>PNG 图像 (*.png);;JPEG 图像 (*.jpg *.jpeg);;TIFF 图像 (*.tif *.tiff)</translation>
    </message>
    <message>
        <source>File:</source>
        <translation>文件：</translation>
    </message>
    <message>
        <source>The format follows the extension: .png, .jpg, .tif.</source>
        <translation>格式由扩展名决定：.png、.jpg、.tif。</translation>
    </message>
    <message>
        <source>%1, joint angles over time, %2</source>
        <translation>%1，关节角度随时间变化，%2</translation>
    </message>
    <message>
        <source>%1, deviation table against %2</source>
        <translation>%1，对照 %2 的偏差表</translation>
    </message>
    <message>
        <source>Could not export the image</source>
        <translation>无法导出图像</translation>
    </message>
</context>
<context>
    <name>kinema::ui::FileField</name>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>导出到</translation>
    </message>
</context>
<context>
    <name>kinema::ui::FileInfoPanel</name>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>built-in demo (no file)</source>
        <translation>内置示例（无文件）</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>关节</translation>
    </message>
    <message>
        <source>%1 (+%2 end sites)</source>
        <translation>%1（另有 %2 个末端点）</translation>
    </message>
    <message>
        <source>Channels</source>
        <translation>通道</translation>
    </message>
    <message>
        <source>Frames</source>
        <translation>帧数</translation>
    </message>
    <message>
        <source>%1 (file declares %2)</source>
        <translation>%1（文件声明 %2）</translation>
    </message>
    <message>
        <source>Frame rate</source>
        <translation>帧率</translation>
    </message>
    <message>
        <source>%1 fps (frame time %2 s)</source>
        <translation>%1 fps（帧时长 %2 秒）</translation>
    </message>
    <message>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 秒</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Edits</source>
        <translation>编辑</translation>
    </message>
    <message>
        <source>none (captured data as read)</source>
        <translation>无（与读取的采集数据相同）</translation>
    </message>
    <message>
        <source>Saved as</source>
        <translation>已另存为</translation>
    </message>
    <message>
        <source>Reader warnings</source>
        <translation>读取警告</translation>
    </message>
    <message>
        <source>yes, as %1</source>
        <translation>是，保存为 %1</translation>
    </message>
    <message>
        <source>no: changed since opened</source>
        <translation>否：打开后已更改</translation>
    </message>
    <message>
        <source>no: changed since saved as %1</source>
        <translation>否：保存为 %1 后已更改</translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) undone since opened</source>
        <translation>
            <numerusform>否：打开后撤销了 %n 处编辑</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) undone since saved as %1</source>
        <translation>
            <numerusform>否：保存为 %1 后撤销了 %n 处编辑</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) not saved yet</source>
        <translation>
            <numerusform>否：%n 处编辑尚未保存</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>no: %n edit(s) since saved as %1</source>
        <translation>
            <numerusform>否：保存为 %1 后又有 %n 处编辑</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 on %2</source>
        <comment>3 values on 2 frames</comment>
        <translation>%2上的 %1</translation>
    </message>
    <message numerus="yes">
        <source>%n value(s)</source>
        <translation>
            <numerusform>%n 个数值</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n 帧</numerusform>
        </translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>已保存</translation>
    </message>
</context>
<context>
    <name>kinema::ui::FileLoader</name>
    <message>
        <source>Demo: %1</source>
        <translation>示例：%1</translation>
    </message>
</context>
<context>
    <name>kinema::ui::GaitEventStrip</name>
    <message>
        <source>Gait events: bars are each foot&apos;s stance (foot strike to foot off), left red, right blue. Drag a handle to move its event; right-click to add or delete one; Delete removes the selected event. Each edit is one undo step and is saved beside the capture.</source>
        <translation>步态事件：条形为每只脚的支撑相（足触地到足离地），左侧红色，右侧蓝色。拖动控制柄可移动事件；右键单击可添加或删除事件；Delete 删除所选事件。每次编辑为一个撤销步骤，并保存在采集文件旁。</translation>
    </message>
    <message>
        <source>L</source>
        <comment>left side, one letter</comment>
        <translation>左</translation>
    </message>
    <message>
        <source>R</source>
        <comment>right side, one letter</comment>
        <translation>右</translation>
    </message>
</context>
<context>
    <name>kinema::ui::GaitModel</name>
    <message>
        <source>by construction (the curve set&apos;s: foot off at 60 % of the cycle)</source>
        <translation>按构造确定（曲线集给定：足离地在周期的 60 %）</translation>
    </message>
    <message>
        <source>detected from the motion</source>
        <translation>从运动中检测</translation>
    </message>
    <message>
        <source>from %1</source>
        <translation>来自 %1</translation>
    </message>
    <message>
        <source>The saved gait events were not used: %1</source>
        <translation>未使用已保存的步态事件：%1</translation>
    </message>
    <message>
        <source>edited, saved to %1</source>
        <translation>已编辑，保存到 %1</translation>
    </message>
    <message>
        <source>edited (not saved)</source>
        <translation>已编辑（未保存）</translation>
    </message>
    <message>
        <source>edited</source>
        <translation>已编辑</translation>
    </message>
    <message>
        <source>left foot strike</source>
        <translation>左足触地</translation>
    </message>
    <message>
        <source>right foot strike</source>
        <translation>右足触地</translation>
    </message>
    <message>
        <source>left foot off</source>
        <translation>左足离地</translation>
    </message>
    <message>
        <source>right foot off</source>
        <translation>右足离地</translation>
    </message>
    <message>
        <source>Add %1 at frame %2</source>
        <translation>在第 %2 帧添加%1</translation>
    </message>
    <message>
        <source>Delete this %1</source>
        <translation>删除此%1</translation>
    </message>
    <message>
        <source>Move %1</source>
        <translation>移动%1</translation>
    </message>
    <message>
        <source>Add %1</source>
        <translation>添加%1</translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation>删除%1</translation>
    </message>
</context>
<context>
    <name>kinema::ui::GaitPanel</name>
    <message>
        <source>The normative band the scores and the cycle view compare with: by default the band of the set whose walking speed is nearest to the patient&apos;s</source>
        <translation>评分和周期视图所对照的常模范围带：默认选用步行速度与患者最接近的那组范围带</translation>
    </message>
    <message>
        <source>Normal band:</source>
        <translation>正常范围带：</translation>
    </message>
    <message>
        <source>By walking speed (automatic)</source>
        <translation>按步行速度（自动）</translation>
    </message>
    <message>
        <source>Finding the gait cycles…</source>
        <translation>正在查找步态周期…</translation>
    </message>
    <message>
        <source>No gait analysis.</source>
        <translation>没有步态分析。</translation>
    </message>
    <message>
        <source>Left out: frames %1–%2, %3.</source>
        <translation>已排除：第 %1–%2 帧，%3。</translation>
    </message>
    <message>
        <source>Band: %1, %2.</source>
        <translation>范围带：%1，%2。</translation>
    </message>
    <message>
        <source>Compared with %1 (its values in the last columns; change = this minus that).</source>
        <translation>与 %1 比较（其数值在最后几列；变化 = 本次减对照）。</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>Right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>Both</source>
        <translation>双侧</translation>
    </message>
    <message>
        <source>Symmetry %</source>
        <translation>对称性 %</translation>
    </message>
    <message>
        <source>Other: both</source>
        <translation>对照：双侧</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>变化</translation>
    </message>
    <message>
        <source>Gait Profile Score</source>
        <translation>步态概况评分（GPS）</translation>
    </message>
    <message>
        <source>GVS %1</source>
        <translation>GVS %1</translation>
    </message>
    <message>
        <source>The change is beyond the minimal clinically important difference (%1°)</source>
        <translation>变化超过最小临床重要差异（%1°）</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 (%3 left, %4 right); events %5.</source>
        <translation>&lt;b&gt;%1&lt;/b&gt;：%2（左 %3，右 %4）；事件%5。</translation>
    </message>
    <message numerus="yes">
        <source>%n cycle(s)</source>
        <translation>
            <numerusform>%n 个周期</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ui::JointEditor</name>
    <message>
        <source>Allow beyond the norm</source>
        <translation>允许超出常模</translation>
    </message>
    <message>
        <source>Off: values are limited to the norm set&apos;s range</source>
        <translation>关闭时：数值限制在常模集的范围内</translation>
    </message>
    <message>
        <source>Click a joint in the 3D view or the table to edit it.</source>
        <translation>在三维视图或表格中单击一个关节即可编辑。</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2, clinical angles (degrees)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2，临床角度（度）</translation>
    </message>
    <message>
        <source>Normal range %1 … %2° (%3)</source>
        <translation>正常范围 %1 … %2°（%3）</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1&lt;/b&gt; — no clinical angle here: raw rotation channels (degrees, file axes)</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — 此处无临床角度：原始旋转通道（度，文件坐标轴）</translation>
    </message>
    <message>
        <source>%1rotation</source>
        <comment>a BVH rotation channel: Xrotation</comment>
        <translation>%1 旋转</translation>
    </message>
    <message>
        <source>Edit %1 %2 at frame %3</source>
        <translation>在第 %3 帧编辑 %1 %2</translation>
    </message>
    <message>
        <source>&lt;small&gt;Type a value, turn the wheel, or drag a label up/down (Shift: fine). Edits go to the edit layer (Edit ▸ Undo); captured data is never changed.&lt;/small&gt;</source>
        <translation>&lt;small&gt;输入数值、转动滚轮，或上下拖动标签（按住 Shift：精细）。编辑写入编辑层（编辑 ▸ 撤销）；采集数据永远不会被修改。&lt;/small&gt;</translation>
    </message>
    <message>
        <source>clamped to %1°, the limit of %2 %3</source>
        <translation>已限制为 %1°，即%2%3的界限</translation>
    </message>
    <message>
        <source>kept at %1°: already beyond %2°, the limit of %3 %4</source>
        <translation>保持为 %1°：已超出%3%4的界限 %2°</translation>
    </message>
    <message>
        <source>clamped to %1°, the widest angle here</source>
        <translation>已限制为 %1°，即此处的最大角度</translation>
    </message>
</context>
<context>
    <name>kinema::ui::JointMappingDialog</name>
    <message>
        <source>Map joints</source>
        <translation>映射关节</translation>
    </message>
    <message>
        <source>Choose the joint of the file that plays each role (the joint AT that anatomical joint: the hip is the joint whose child is the knee). The list starts with what the joint names say.</source>
        <translation>为每个角色选择文件中对应的关节（即位于该解剖关节处的关节：髋是其子关节为膝的那个关节）。列表初始为根据关节名称找到的结果。</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message>
        <source>Save mapping…</source>
        <translation>保存映射…</translation>
    </message>
    <message>
        <source>Write these roles as a joint mapping file (kinema analyze --mapping FILE reads it)</source>
        <translation>将这些角色写入关节映射文件（kinema analyze --mapping 文件 可读取）</translation>
    </message>
    <message>
        <source>Every role the table needs has a joint.</source>
        <translation>表格所需的每个角色都已有关节。</translation>
    </message>
    <message>
        <source>Still without a joint: %1.</source>
        <translation>仍无关节：%1。</translation>
    </message>
    <message>
        <source>Save joint mapping</source>
        <translation>保存关节映射</translation>
    </message>
    <message>
        <source>Joint mapping (*.json);;All files (*)</source>
        <translation>关节映射 (*.json);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Joint mapping not saved</source>
        <translation>关节映射未保存</translation>
    </message>
</context>
<context>
    <name>kinema::ui::LiveTraces</name>
    <message>
        <source>%1 %2</source>
        <comment>a live lane&apos;s title: joint, degree of freedom</comment>
        <translation>%1%2</translation>
    </message>
    <message>
        <source>Live joint angles of the last seconds, left red and solid, right blue and dashed, against the norm set&apos;s range (shaded). Outside the range the trace takes the table&apos;s colours.</source>
        <translation>最近几秒的实时关节角度：左侧为红色实线，右侧为蓝色虚线，与常模集的范围（阴影）对照。超出范围的部分采用偏差表的颜色。</translation>
    </message>
    <message>
        <source>Too small for the live traces</source>
        <translation>区域太小，无法显示实时曲线</translation>
    </message>
    <message>
        <source>L</source>
        <translation>左</translation>
    </message>
    <message>
        <source>R</source>
        <translation>右</translation>
    </message>
    <message>
        <source>last %1 s</source>
        <translation>最近 %1 秒</translation>
    </message>
</context>
<context>
    <name>kinema::ui::LoadBodyPartReaction</name>
    <message>
        <source>Load body part</source>
        <translation>加载身体部件</translation>
    </message>
    <message>
        <source>Meshes (*.obj *.stl *.3ds);;All files (*)</source>
        <translation>网格模型 (*.obj *.stl *.3ds);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Attached %1 to %2.</source>
        <translation>已将 %1 附加到 %2。</translation>
    </message>
    <message>
        <source>Attached %1 to %2, scaled ×%3: it was %4 times the size of the segment (other units?).</source>
        <translation>已将 %1 附加到 %2，并缩放 ×%3：它是该节段大小的 %4 倍（单位不同？）。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::MainWindow</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Deviations</source>
        <translation>偏差</translation>
    </message>
    <message>
        <source>Joint editor</source>
        <translation>关节编辑器</translation>
    </message>
    <message>
        <source>Chart</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>File info</source>
        <translation>文件信息</translation>
    </message>
    <message>
        <source>Gait</source>
        <translation>步态</translation>
    </message>
    <message>
        <source>Gait cycles</source>
        <translation>步态周期</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Chart</source>
        <translation>图表(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>分析(&amp;A)</translation>
    </message>
    <message>
        <source>&amp;Gait</source>
        <translation>步态(&amp;G)</translation>
    </message>
    <message>
        <source>&amp;Playback</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>Loading %1…</source>
        <translation>正在加载 %1…</translation>
    </message>
    <message>
        <source>Preparing the demo…</source>
        <translation>正在准备示例…</translation>
    </message>
    <message>
        <source>%1 open.</source>
        <translation>已打开 %1。</translation>
    </message>
    <message>
        <source>Could not save</source>
        <translation>无法保存</translation>
    </message>
    <message>
        <source>Edited motion saved to %1.</source>
        <translation>编辑后的运动已保存到 %1。</translation>
    </message>
    <message>
        <source>no motion</source>
        <translation>无运动数据</translation>
    </message>
    <message>
        <source>Acquisition</source>
        <translation>采集</translation>
    </message>
    <message>
        <source>&amp;Suit</source>
        <translation>动捕服(&amp;S)</translation>
    </message>
    <message>
        <source>Live from %1.</source>
        <translation>正在实时采集：%1。</translation>
    </message>
    <message>
        <source>Loading %1 cancelled; %2 stays open.</source>
        <translation>已取消加载 %1；%2 仍保持打开。</translation>
    </message>
    <message>
        <source>Loading %1 cancelled; no motion is open.</source>
        <translation>已取消加载 %1；当前没有打开的运动数据。</translation>
    </message>
    <message>
        <source>No motion is open.</source>
        <translation>当前没有打开的运动数据。</translation>
    </message>
    <message>
        <source>the demo “%1”</source>
        <translation>示例“%1”</translation>
    </message>
    <message>
        <source>Could not open %1; %2 stays open.</source>
        <translation>无法打开 %1；%2 仍保持打开。</translation>
    </message>
    <message>
        <source>Could not open %1; no motion is open.</source>
        <translation>无法打开 %1；当前没有打开的运动数据。</translation>
    </message>
    <message>
        <source>Could not open %1: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>Could not open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <source>%1 stays open.</source>
        <translation>%1 仍保持打开。</translation>
    </message>
    <message>
        <source>No motion is open: open another file, a recent one or a demo gait.</source>
        <translation>当前没有打开的运动数据：请打开其他文件、最近的文件或示例步态。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::MapChart</name>
    <message>
        <source>Movement Analysis Profile (Baker 2009): each variable&apos;s Gait Variable Score, the RMS difference from the band&apos;s mean over the cycle; the Gait Profile Score last. The dashed line is the minimal clinically important difference of the GPS (1.6°).</source>
        <translation>运动分析概况（MAP，Baker 2009）：各变量的步态变量评分（GVS），即整个周期内与范围带均值之差的均方根；最后一项为步态概况评分（GPS）。虚线为 GPS 的最小临床重要差异（1.6°）。</translation>
    </message>
    <message>
        <source>No scores: no gait cycles or no band.</source>
        <translation>无评分：没有步态周期或没有范围带。</translation>
    </message>
    <message>
        <source>Movement Analysis Profile, GVS (°) — GPS %1°</source>
        <translation>运动分析概况，GVS（°）— GPS %1°</translation>
    </message>
    <message>
        <source>GPS</source>
        <translation>GPS</translation>
    </message>
</context>
<context>
    <name>kinema::ui::MotionAnalysis</name>
    <message>
        <source>No clinical angles: %1</source>
        <translation>无临床角度：%1</translation>
    </message>
    <message>
        <source>no norm set to compare with.</source>
        <translation>没有可比较的常模集。</translation>
    </message>
    <message>
        <source>the motion has no frames.</source>
        <translation>该运动没有帧。</translation>
    </message>
    <message>
        <source>the poses were not computed from this motion.</source>
        <translation>姿态不是由该运动计算得到的。</translation>
    </message>
    <message>
        <source>no clinical joint found</source>
        <translation>未找到临床关节</translation>
    </message>
    <message>
        <source>deg</source>
        <comment>unit of the 3D caption&apos;s angles</comment>
        <translation>°</translation>
    </message>
</context>
<context>
    <name>kinema::ui::OpenFileReaction</name>
    <message>
        <source>Open motion</source>
        <translation>打开运动数据</translation>
    </message>
    <message>
        <source>Motion or gait curve set (*.bvh *.cset);;BVH motion (*.bvh);;Gait curve set (*.cset);;All files (*)</source>
        <translation>运动数据或步态曲线集 (*.bvh *.cset);;BVH 运动数据 (*.bvh);;步态曲线集 (*.cset);;所有文件 (*)</translation>
    </message>
</context>
<context>
    <name>kinema::ui::RangeStateStyle</name>
    <message>
        <source>ok</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>within the norm</source>
        <translation>在常模范围内</translation>
    </message>
    <message>
        <source>borderline (outside by at most the margin)</source>
        <translation>临界（超出不多于容差）</translation>
    </message>
    <message>
        <source>outside the norm</source>
        <translation>超出常模范围</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>未分析</translation>
    </message>
</context>
<context>
    <name>kinema::ui::ReportDialog</name>
    <message>
        <source>Export report</source>
        <translation>导出报告</translation>
    </message>
    <message>
        <source>name or ID</source>
        <translation>姓名或编号</translation>
    </message>
    <message>
        <source>date of birth or age</source>
        <translation>出生日期或年龄</translation>
    </message>
    <message>
        <source>YYYY-MM-DD</source>
        <translation>YYYY-MM-DD</translation>
    </message>
    <message>
        <source>your name</source>
        <translation>您的姓名</translation>
    </message>
    <message>
        <source>Findings, plan, anything the report should say</source>
        <translation>检查所见、治疗计划及报告中需要说明的任何内容</translation>
    </message>
    <message>
        <source>A4</source>
        <translation>A4</translation>
    </message>
    <message>
        <source>Letter</source>
        <translation>Letter（美国信纸）</translation>
    </message>
    <message>
        <source>Gait pages (parameters, scores, cycles)</source>
        <translation>步态页（参数、评分、周期）</translation>
    </message>
    <message>
        <source>3D figures at the worst frames</source>
        <translation>最差帧的三维人体图</translation>
    </message>
    <message>
        <source>Open the PDF when it is saved</source>
        <translation>保存后打开 PDF</translation>
    </message>
    <message>
        <source>&amp;Patient:</source>
        <translation>患者(&amp;P)：</translation>
    </message>
    <message>
        <source>&amp;Born / age:</source>
        <translation>出生日期/年龄(&amp;B)：</translation>
    </message>
    <message>
        <source>&amp;Session date:</source>
        <translation>检查日期(&amp;S)：</translation>
    </message>
    <message>
        <source>&amp;Clinician:</source>
        <translation>医师(&amp;C)：</translation>
    </message>
    <message>
        <source>&amp;Notes:</source>
        <translation>备注(&amp;N)：</translation>
    </message>
    <message>
        <source>P&amp;aper:</source>
        <translation>纸张(&amp;A)：</translation>
    </message>
    <message>
        <source>Page 1 as it will be saved</source>
        <translation>第 1 页（即保存后的样子）</translation>
    </message>
    <message>
        <source>&amp;Save PDF…</source>
        <translation>保存 PDF(&amp;S)…</translation>
    </message>
    <message>
        <source>1 page: %1</source>
        <translation>1 页：%1</translation>
    </message>
    <message>
        <source>%1 pages: %2</source>
        <translation>%1 页：%2</translation>
    </message>
    <message>
        <source>Writing the report…</source>
        <translation>正在生成报告…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Could not write the report</source>
        <translation>无法写入报告</translation>
    </message>
    <message>
        <source>Save the report</source>
        <translation>保存报告</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
</context>
<context>
    <name>kinema::ui::SaveGaitSetReaction</name>
    <message>
        <source>Save gait curve set as</source>
        <translation>将步态曲线集另存为</translation>
    </message>
    <message>
        <source>Gait curve set (*.cset)</source>
        <translation>步态曲线集 (*.cset)</translation>
    </message>
    <message>
        <source>Curve set saved to %1.</source>
        <translation>曲线集已保存到 %1。</translation>
    </message>
    <message>
        <source>Could not save the curve set</source>
        <translation>无法保存曲线集</translation>
    </message>
</context>
<context>
    <name>kinema::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>System language (%1)</source>
        <translation>系统语言（%1）</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>语言(&amp;L)：</translation>
    </message>
    <message>
        <source>The language applies when Kinema starts again: the windows, the reports and the command line&apos;s messages. Files are always written the same way, whatever the language.</source>
        <translation>语言将在 Kinema 下次启动时生效：包括窗口、报告和命令行消息。无论选择何种语言，文件的写入方式始终相同。</translation>
    </message>
    <message>
        <source>&amp;Restart now</source>
        <translation>立即重新启动(&amp;R)</translation>
    </message>
    <message>
        <source>Store the language and start Kinema again in it, on the file that is open</source>
        <translation>保存所选语言，并以该语言重新启动 Kinema，打开当前的文件</translation>
    </message>
</context>
<context>
    <name>kinema::ui::SettingsReaction</name>
    <message>
        <source>The new language applies when Kinema starts again.</source>
        <translation>新语言将在 Kinema 下次启动时生效。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::SizeChooser</name>
    <message>
        <source>Other size</source>
        <translation>其他尺寸</translation>
    </message>
    <message>
        <source> px</source>
        <translation> 像素</translation>
    </message>
</context>
<context>
    <name>kinema::ui::StartPage</name>
    <message>
        <source>No file opened yet.</source>
        <translation>尚未打开过文件。</translation>
    </message>
    <message>
        <source>No motion is open</source>
        <translation>没有打开的运动数据</translation>
    </message>
    <message>
        <source>Open a motion or gait curve set…</source>
        <translation>打开运动数据或步态曲线集…</translation>
    </message>
    <message>
        <source>Recent files</source>
        <translation>最近的文件</translation>
    </message>
    <message>
        <source>Demo gaits</source>
        <translation>示例步态</translation>
    </message>
    <message>
        <source>The demos are unavailable: %1</source>
        <translation>示例不可用：%1</translation>
    </message>
</context>
<context>
    <name>kinema::ui::TimelineWidget</name>
    <message>
        <source>Play / pause (Space)</source>
        <translation>播放/暂停（空格）</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <source>Playback speed</source>
        <translation>播放速度</translation>
    </message>
    <message>
        <source>frame %1 / %2   %3 s / %4 s</source>
        <translation>第 %1 / %2 帧   %3 秒 / %4 秒</translation>
    </message>
    <message>
        <source>Go to the first frame (Home)</source>
        <translation>转到第一帧 (Home)</translation>
    </message>
    <message>
        <source>Step back one frame (,)</source>
        <translation>后退一帧 (,)</translation>
    </message>
    <message>
        <source>Step forward one frame (.)</source>
        <translation>前进一帧 (.)</translation>
    </message>
    <message>
        <source>Go to the last frame (End)</source>
        <translation>转到最后一帧 (End)</translation>
    </message>
    <message>
        <source>Click to go to a frame, drag to scrub; Shift+drag selects a range of frames.
Home / End: first / last frame; PageUp / PageDown: one second back / forward.</source>
        <translation>单击转到某一帧，拖动以浏览；Shift+拖动选择帧范围。
Home / End：第一帧 / 最后一帧；PageUp / PageDown：后退 / 前进一秒。</translation>
    </message>
    <message>
        <source>Frame number (the first frame is 1): type one and press Enter</source>
        <translation>帧号（第一帧为 1）：输入后按回车</translation>
    </message>
    <message>
        <source>frame </source>
        <translation>第 </translation>
    </message>
    <message>
        <source>Time in seconds (the first frame is at 0 s): type one and press Enter</source>
        <translation>时间（秒，第一帧为 0 秒）：输入后按回车</translation>
    </message>
    <message>
        <source> s</source>
        <translation> 秒</translation>
    </message>
    <message>
        <source>The selected range starts at this frame</source>
        <translation>选定范围从此帧开始</translation>
    </message>
    <message>
        <source>In</source>
        <translation>起点</translation>
    </message>
    <message>
        <source>The selected range ends at this frame</source>
        <translation>选定范围到此帧结束</translation>
    </message>
    <message>
        <source>Out</source>
        <translation>终点</translation>
    </message>
    <message>
        <source>The selected range: playback loops in it. Shift+drag on the bar, or In / Out.</source>
        <translation>选定范围：播放在其中循环。在进度条上 Shift+拖动，或使用起点 / 终点。</translation>
    </message>
    <message>
        <source>Clear the selected range</source>
        <translation>清除选定范围</translation>
    </message>
    <message>
        <source>Start again at the first frame (of the range) after the last</source>
        <translation>播放到最后一帧后从（范围的）第一帧重新开始</translation>
    </message>
    <message>
        <source>no motion</source>
        <translation>无动作</translation>
    </message>
    <message>
        <source>/ %1 s</source>
        <translation>/ %1 秒</translation>
    </message>
    <message>
        <source>no motion open</source>
        <translation>未打开动作</translation>
    </message>
    <message>
        <source>no range</source>
        <translation>无范围</translation>
    </message>
    <message>
        <source>range %1–%2 (%3 s)</source>
        <translation>范围 %1–%2（%3 秒）</translation>
    </message>
</context>
<context>
    <name>kinema::ui::UndoRedoReaction</name>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
</context>
<context>
    <name>kinema::ui::UserGuideReaction</name>
    <message>
        <source>User guide</source>
        <translation>用户指南</translation>
    </message>
    <message>
        <source>The user guide is not installed: %1 is missing.</source>
        <translation>未安装用户指南：缺少 %1。</translation>
    </message>
</context>
<context>
    <name>kinema::ui::UserGuideWindow</name>
    <message>
        <source>Kinema user guide</source>
        <translation>Kinema 用户指南</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>返回</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>目录</translation>
    </message>
</context>
<context>
    <name>kinema::ui::Vocabulary</name>
    <message>
        <source>Hip</source>
        <translation>髋</translation>
    </message>
    <message>
        <source>Knee</source>
        <translation>膝</translation>
    </message>
    <message>
        <source>Ankle</source>
        <translation>踝</translation>
    </message>
    <message>
        <source>Shoulder</source>
        <translation>肩</translation>
    </message>
    <message>
        <source>Elbow</source>
        <translation>肘</translation>
    </message>
    <message>
        <source>hip</source>
        <translation>髋</translation>
    </message>
    <message>
        <source>knee</source>
        <translation>膝</translation>
    </message>
    <message>
        <source>ankle</source>
        <translation>踝</translation>
    </message>
    <message>
        <source>shoulder</source>
        <translation>肩</translation>
    </message>
    <message>
        <source>elbow</source>
        <translation>肘</translation>
    </message>
    <message>
        <source>left</source>
        <translation>左</translation>
    </message>
    <message>
        <source>right</source>
        <translation>右</translation>
    </message>
    <message>
        <source>left hip</source>
        <translation>左髋</translation>
    </message>
    <message>
        <source>right hip</source>
        <translation>右髋</translation>
    </message>
    <message>
        <source>left knee</source>
        <translation>左膝</translation>
    </message>
    <message>
        <source>right knee</source>
        <translation>右膝</translation>
    </message>
    <message>
        <source>left ankle</source>
        <translation>左踝</translation>
    </message>
    <message>
        <source>right ankle</source>
        <translation>右踝</translation>
    </message>
    <message>
        <source>left shoulder</source>
        <translation>左肩</translation>
    </message>
    <message>
        <source>right shoulder</source>
        <translation>右肩</translation>
    </message>
    <message>
        <source>left elbow</source>
        <translation>左肘</translation>
    </message>
    <message>
        <source>right elbow</source>
        <translation>右肘</translation>
    </message>
    <message>
        <source>flexion</source>
        <translation>屈曲</translation>
    </message>
    <message>
        <source>abduction</source>
        <translation>外展</translation>
    </message>
    <message>
        <source>internal rotation</source>
        <translation>内旋</translation>
    </message>
    <message>
        <source>dorsiflexion</source>
        <translation>背屈</translation>
    </message>
    <message>
        <source>inversion</source>
        <translation>内翻</translation>
    </message>
    <message>
        <source>pronation</source>
        <translation>旋前</translation>
    </message>
    <message>
        <source>within</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>borderline</source>
        <translation>临界</translation>
    </message>
    <message>
        <source>outside</source>
        <translation>超出</translation>
    </message>
    <message>
        <source>walking</source>
        <translation>步行</translation>
    </message>
    <message>
        <source>running</source>
        <translation>跑步</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Pelvic tilt</source>
        <translation>骨盆前后倾</translation>
    </message>
    <message>
        <source>Pelvic obliquity</source>
        <translation>骨盆侧倾</translation>
    </message>
    <message>
        <source>Pelvic rotation</source>
        <translation>骨盆旋转</translation>
    </message>
    <message>
        <source>Hip flexion</source>
        <translation>髋屈曲</translation>
    </message>
    <message>
        <source>Hip adduction</source>
        <translation>髋内收</translation>
    </message>
    <message>
        <source>Hip rotation</source>
        <translation>髋旋转</translation>
    </message>
    <message>
        <source>Knee flexion</source>
        <translation>膝屈曲</translation>
    </message>
    <message>
        <source>Knee adduction</source>
        <translation>膝内收</translation>
    </message>
    <message>
        <source>Knee rotation</source>
        <translation>膝旋转</translation>
    </message>
    <message>
        <source>Ankle dorsiflexion</source>
        <translation>踝背屈</translation>
    </message>
    <message>
        <source>Foot progression</source>
        <translation>足前进角</translation>
    </message>
    <message>
        <source>Cadence</source>
        <translation>步频</translation>
    </message>
    <message>
        <source>Stride time</source>
        <translation>跨步时间</translation>
    </message>
    <message>
        <source>Step time</source>
        <translation>步时</translation>
    </message>
    <message>
        <source>Stride length</source>
        <translation>跨步长</translation>
    </message>
    <message>
        <source>Step length</source>
        <translation>步长</translation>
    </message>
    <message>
        <source>Walking speed</source>
        <translation>步行速度</translation>
    </message>
    <message>
        <source>Stance</source>
        <translation>支撑相</translation>
    </message>
    <message>
        <source>Swing</source>
        <translation>摆动相</translation>
    </message>
    <message>
        <source>Single support</source>
        <translation>单支撑期</translation>
    </message>
    <message>
        <source>Double support</source>
        <translation>双支撑期</translation>
    </message>
    <message>
        <source>Step width</source>
        <translation>步宽</translation>
    </message>
    <message>
        <source>Foot off</source>
        <translation>足离地</translation>
    </message>
    <message>
        <source>steps/min</source>
        <translation>步/分</translation>
    </message>
    <message>
        <source>anterior</source>
        <translation>前倾</translation>
    </message>
    <message>
        <source>up</source>
        <translation>上提</translation>
    </message>
    <message>
        <source>internal</source>
        <translation>内旋</translation>
    </message>
    <message>
        <source>adduction</source>
        <translation>内收</translation>
    </message>
    <message>
        <source>autoClamped</source>
        <translation>自动限幅</translation>
    </message>
    <message>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>aligned</source>
        <translation>对齐</translation>
    </message>
    <message>
        <source>free</source>
        <translation>自由</translation>
    </message>
    <message>
        <source>vector</source>
        <translation>矢量</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>水平</translation>
    </message>
    <message>
        <source>AAOS (Norkin &amp; White)</source>
        <translation>AAOS（Norkin &amp; White）</translation>
    </message>
    <message>
        <source>Merck Manual</source>
        <translation>默克手册</translation>
    </message>
    <message>
        <source>US VA (38 CFR 4.71a)</source>
        <translation>美国退伍军人事务部（38 CFR 4.71a）</translation>
    </message>
    <message>
        <source>Zhao 2012 (source paper)</source>
        <translation>Zhao 2012（原始文献）</translation>
    </message>
    <message>
        <source>Schwartz 2008 typically developing children</source>
        <translation>Schwartz 2008 正常发育儿童</translation>
    </message>
    <message>
        <source>Schwartz 2008, very slow speed</source>
        <translation>Schwartz 2008，很慢速</translation>
    </message>
    <message>
        <source>Schwartz 2008, slow speed</source>
        <translation>Schwartz 2008，慢速</translation>
    </message>
    <message>
        <source>Schwartz 2008, free speed</source>
        <translation>Schwartz 2008，自由速度</translation>
    </message>
    <message>
        <source>Schwartz 2008, fast speed</source>
        <translation>Schwartz 2008，快速</translation>
    </message>
    <message>
        <source>Schwartz 2008, very fast speed</source>
        <translation>Schwartz 2008，很快速</translation>
    </message>
    <message>
        <source>Crouch gait</source>
        <translation>蹲伏步态</translation>
    </message>
    <message>
        <source>Foot drop (steppage gait)</source>
        <translation>足下垂（跨阈步态）</translation>
    </message>
    <message>
        <source>Limp: reduced right hip extension</source>
        <translation>跛行：右髋伸展减少</translation>
    </message>
    <message>
        <source>Normal walking</source>
        <translation>正常步行</translation>
    </message>
    <message>
        <source>Stiff-knee gait</source>
        <translation>僵膝步态</translation>
    </message>
    <message>
        <source>The knee never straightens (30-40 deg in stance, 60 deg in swing), with more hip flexion (never below 12 deg) and excessive ankle dorsiflexion in stance (26 deg, above the normal 20). Typical of cerebral palsy.</source>
        <translation>膝关节始终不能伸直（支撑相 30-40°，摆动相 60°），髋屈曲增加（始终不低于 12°），支撑相踝背屈过度（26°，高于正常的 20°）。为脑瘫的典型表现。</translation>
    </message>
    <message>
        <source>The ankle stays plantarflexed in swing (about -15 to -20 deg instead of 0), so the foot lands flat or toes first; hip and knee flex more in swing (hip 40 deg, knee 72 deg) to lift the toes clear. Seen with weak dorsiflexors (peroneal nerve palsy).</source>
        <translation>摆动相踝关节保持跖屈（约 -15 至 -20°，而非 0°），因此以全足或足尖着地；摆动相髋、膝屈曲增加（髋 40°，膝 72°）以抬起足尖离地。见于背屈肌无力（腓总神经麻痹）。</translation>
    </message>
    <message>
        <source>The right hip never extends (its least flexion is about +6 deg instead of -10 deg at late stance), as with a hip flexion contracture or a painful right hip; the left side walks normally. Compare the two hip curves.</source>
        <translation>右髋始终不能伸展（支撑末期最小屈曲约 +6°，而非 -10°），见于髋屈曲挛缩或右髋疼痛；左侧步行正常。请比较两侧髋关节曲线。</translation>
    </message>
    <message>
        <source>A healthy adult walking cycle (1.1 s, heel strike at 0 %, toe off at 60 %) after the textbook landmarks: hip 28 to -10 deg, knee 18 deg in loading response and 64 deg in swing, ankle -6/+10/-18 deg, arms swinging opposite the same-side leg. Right side = left + 50 %.</source>
        <translation>按教科书特征点构建的健康成人步行周期（1.1 秒，足跟着地在 0 %，足尖离地在 60 %）：髋 28° 至 -10°，膝在承重反应期 18°、摆动相 64°，踝 -6/+10/-18°，上肢与同侧下肢反向摆动。右侧 = 左侧 + 50 %。</translation>
    </message>
    <message>
        <source>Knee flexion in swing reduced to about 32 deg and late (normal 60-70 deg at 70-75 %), with little loading-response flexion; the hip circumducts (abducts in swing) to clear the foot. Seen after stroke or with rectus femoris overactivity.</source>
        <translation>摆动相膝屈曲减小至约 32° 且延迟（正常为 70-75 % 时 60-70°），承重反应期屈曲很少；髋关节划圈（摆动相外展）以使足离地。见于脑卒中后或股直肌过度活动。</translation>
    </message>
    <message>
        <source>pelvis</source>
        <translation>骨盆</translation>
    </message>
    <message>
        <source>sternum (T8)</source>
        <translation>胸骨（T8）</translation>
    </message>
    <message>
        <source>head</source>
        <translation>头部</translation>
    </message>
    <message>
        <source>right upper arm</source>
        <translation>右上臂</translation>
    </message>
    <message>
        <source>right forearm</source>
        <translation>右前臂</translation>
    </message>
    <message>
        <source>right hand</source>
        <translation>右手</translation>
    </message>
    <message>
        <source>left upper arm</source>
        <translation>左上臂</translation>
    </message>
    <message>
        <source>left forearm</source>
        <translation>左前臂</translation>
    </message>
    <message>
        <source>left hand</source>
        <translation>左手</translation>
    </message>
    <message>
        <source>right upper leg</source>
        <translation>右大腿</translation>
    </message>
    <message>
        <source>right lower leg</source>
        <translation>右小腿</translation>
    </message>
    <message>
        <source>right foot</source>
        <translation>右足</translation>
    </message>
    <message>
        <source>left upper leg</source>
        <translation>左大腿</translation>
    </message>
    <message>
        <source>left lower leg</source>
        <translation>左小腿</translation>
    </message>
    <message>
        <source>left foot</source>
        <translation>左足</translation>
    </message>
    <message>
        <source>vectors and rotations</source>
        <translation>向量与旋转</translation>
    </message>
    <message>
        <source>norm sets, curve sets and the other JSON files</source>
        <translation>常模集、曲线集及其他 JSON 文件</translation>
    </message>
    <message>
        <source>numbers in BVH files</source>
        <translation>解析 BVH 文件中的数值</translation>
    </message>
    <message>
        <source>PNG, JPEG, TIFF and GIF images</source>
        <translation>PNG、JPEG、TIFF 和 GIF 图像</translation>
    </message>
    <message>
        <source>reference pose</source>
        <translation>参考姿势</translation>
    </message>
    <message>
        <source>standing</source>
        <translation>站立</translation>
    </message>
    <message>
        <source>turning</source>
        <translation>转身</translation>
    </message>
    <message>
        <source>not walking</source>
        <translation>非行走</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>起步</translation>
    </message>
    <message>
        <source>stopping</source>
        <translation>停步</translation>
    </message>
    <message>
        <source>slowing down</source>
        <translation>减速</translation>
    </message>
</context>
</TS>
