<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>GradeWords</name>
    <message>
        <location filename="../ui/practice/grade_words.cpp" line="+17"/>
        <source>further to the left</source>
        <translation>再靠左一些</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>further to the right</source>
        <translation>再靠右一些</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>higher</source>
        <translation>再高一些</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>lower</source>
        <translation>再低一些</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 and %2</source>
        <extracomment>Where to start or end a stroke: %1 across (&quot;further to the left&quot;), %2 up or down.</extracomment>
        <translation>%1、%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Written backwards: start at the left end.</source>
        <translation>写反了：从左端起笔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Written backwards: start at the right end.</source>
        <translation>写反了：从右端起笔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Written backwards: start at the top end.</source>
        <translation>写反了：从上端起笔。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Written backwards: start at the bottom end.</source>
        <translation>写反了：从下端起笔。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the stroke</source>
        <translation>该笔画</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>stroke %1</source>
        <translation>第 %1 笔</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>stroke %1 (%2)</source>
        <extracomment>A stroke of a character: %1 its number, %2 its type (横).</extracomment>
        <translation>第 %1 笔（%2）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>not a stroke</source>
        <translation>不是笔画</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Good: the right stroke, written the right way.</source>
        <translation>很好：笔画对，方向也对。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scribbled: write the stroke in one smooth movement, without going back and forth.</source>
        <translation>涂画了：请一笔流畅地写成，不要来回涂抹。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The stroke loops round: write it in one smooth movement, without a loop.</source>
        <translation>笔画绕了圈：请一笔流畅地写成，不要打圈。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This is a later stroke, %1: write %2 first.</source>
        <extracomment>%1 the later stroke written (&quot;stroke 4 (横)&quot;), %2 the one asked for.</extracomment>
        <translation>这是后面的笔画，%1：请先写%2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Two strokes joined: lift the brush at the end of %1.</source>
        <translation>两笔连在一起了：写完%1后请提笔。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The hook at the end is missing: flick the brush out at the end.</source>
        <translation>末端少了钩：收笔时向外出钩。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The turn at the end is missing: turn the brush at the end.</source>
        <translation>末端少了转折：收笔时转笔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Too short: carry the stroke on to its end.</source>
        <translation>太短了：请把笔画写到尽头。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Too long: stop where the stroke ends.</source>
        <translation>太长了：写到笔画的终点就停笔。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Start %1.</source>
        <extracomment>%1 where to move the start: &quot;further to the left&quot;, &quot;higher and further to the right&quot;.</extracomment>
        <translation>起笔%1。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>End %1.</source>
        <translation>收笔%1。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The shape differs from the stroke&apos;s: follow its line from start to end.</source>
        <translation>形状与该笔画不同：请从起笔到收笔沿着它的走向写。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This reads as %1, not %2.</source>
        <extracomment>%1 what the classifier reads the stroke as (横折), %2 the stroke asked for (横折钩).</extracomment>
        <translation>这看起来是%1，不是%2。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This does not read as one stroke: write a single clear stroke.</source>
        <translation>这看起来不像一个笔画：请清楚地写一笔。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The brushwork scores below real strokes of its type: follow the stroke&apos;s line steadily, press into it evenly and lift the brush at its end.</source>
        <translation>笔墨得分低于同类的真实笔画：请沿着笔画的走向稳稳地写，均匀用力，并在末端提笔。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>✓ Accepted</source>
        <translation>✓ 通过</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>✗ Not yet</source>
        <translation>✗ 还不对</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+3"/>
        <location line="+2"/>
        <source>reads as %1</source>
        <translation>看起来是%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>does not read as %1</source>
        <translation>看起来不是%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>backwards</source>
        <translation>写反了</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the right way</source>
        <translation>方向正确</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 · %2</source>
        <extracomment>The verdict&apos;s reading: %1 &quot;reads as 横&quot;, %2 &quot;the right way&quot; or &quot;backwards&quot;.</extracomment>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no evaluator of this type: train one to score the brushwork</source>
        <translation>没有这种笔画的评估器：训练一个即可给笔墨评分</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>score %1</source>
        <translation>评分 %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> (better than %1 % of real %2 strokes)</source>
        <extracomment>%1 the percentile (0–100) of the score among real strokes of type %2 (their medians written with the robot&apos;s brush, as the student&apos;s stroke is).</extracomment>
        <translation>（优于 %1% 的真实%2笔画）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> (%1 %)</source>
        <translation>（%1%）</translation>
    </message>
    <message>
        <location line="-2"/>
        <source> · the robot %1</source>
        <translation> · 机器人 %1</translation>
    </message>
</context>
<context>
    <name>Split</name>
    <message>
        <location filename="../ui/dataset/display_names.cpp" line="+84"/>
        <source>Train</source>
        <extracomment>The training split of the dataset.</extracomment>
        <translation>训练集</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Test</source>
        <extracomment>The held-out test split of the dataset (by character).</extracomment>
        <translation>测试集</translation>
    </message>
</context>
<context>
    <name>Stroke</name>
    <message>
        <location line="+7"/>
        <source>%1 · stroke %2 of %3</source>
        <extracomment>%1 the source character, %2 the stroke&apos;s number in writing order, %3 its stroke count.</extracomment>
        <translation>%1 · 第 %2 笔（共 %3 笔）</translation>
    </message>
</context>
<context>
    <name>StrokeClass</name>
    <message>
        <location line="-79"/>
        <source>horizontal</source>
        <translation>自左向右的平画</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>short left-falling</source>
        <translation>向左下撇出的短笔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>long left-falling</source>
        <translation>向左下撇出的长笔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>right-falling</source>
        <translation>向右下捺出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and left-falling</source>
        <translation>先横后折，向左下撇出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical and turn-right hook</source>
        <translation>先竖后右弯，末端向上钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal, fold and hook</source>
        <translation>先横后折竖，末端向左钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical, fold and curved hook</source>
        <translation>先竖后两折，末端弯钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and curved hook</source>
        <translation>先横后斜弯向右下，末端向上钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical</source>
        <translation>自上而下的直画</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left-falling, medium (250–450 units)</source>
        <translation>向左下撇出，长短居中（250–450 单位）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dot</source>
        <translation>短小的点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and fold</source>
        <translation>先横后折向下</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>rising</source>
        <translation>自左下向右上挑出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and hook</source>
        <translation>先横，末端向左下钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical and hook</source>
        <translation>先竖，末端向左钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left dot</source>
        <translation>向左下的点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left-falling and fold</source>
        <translation>先撇后折向右</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical and rising</source>
        <translation>先竖，末端向右上提</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical and bend</source>
        <translation>先竖后向右弯</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>slanting hook</source>
        <translation>向右下斜弯，末端向上钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lying hook</source>
        <translation>横卧的弯，末端向左上钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>left-falling and dot</source>
        <translation>先撇后点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal, three folds and hook</source>
        <translation>先横，三次转折，末端钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal, left-falling, bend and hook</source>
        <translation>先横后撇，再弯，末端钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal, two folds and left-falling</source>
        <translation>先横，两次转折，末端撇</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal, fold and rising</source>
        <translation>先横后折竖，末端提</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>curved hook</source>
        <translation>弯竖，末端向左钩</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and two folds, or fold and bend</source>
        <translation>先横，两次转折（或折后弯）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>vertical, fold and left-falling, or two folds</source>
        <translation>先竖，折后撇（或两次转折）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>horizontal and three folds</source>
        <translation>先横，三次转折</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1  %2</source>
        <extracomment>A stroke class in a list: %1 its Chinese name (笔画), %2 its description.</extracomment>
        <translation>%1&#x3000;%2</translation>
    </message>
</context>
<context>
    <name>StudioApp</name>
    <message>
        <location filename="../ui/studio_app.cpp" line="+71"/>
        <source>Calligraphy Studio</source>
        <translation>书法工作室</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The stroke dataset could not be loaded:
%1</source>
        <translation>无法加载笔画数据集：
%1</translation>
    </message>
    <message>
        <location line="-41"/>
        <source>Opening %1</source>
        <translation>正在打开 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>There is no such file or folder.</source>
        <translation>没有这个文件或文件夹。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The studio opens a project folder (or the project.json in it), a --batch run folder or a --batch learn folder.</source>
        <translation>工作室可以打开项目文件夹（或其中的 project.json）、--batch run 运行文件夹或 --batch learn 学习文件夹。</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::ArmPanel</name>
    <message>
        <location filename="../ui/arm/arm_panel.cpp" line="+31"/>
        <location line="+142"/>
        <source>&amp;Play</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <location line="-139"/>
        <source>Play or pause the arm writing the stroke (Ctrl+Space)</source>
        <translation>播放或暂停机械臂书写笔画（Ctrl+空格）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The learning run whose learned stroke (its best model&apos;s means) is written</source>
        <translation>书写哪次学习学到的笔画（其最好模型的均值）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1×</source>
        <extracomment>Playback speed, e.g. &quot;0.25×&quot;.</extracomment>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Playback speed (1× is the arm&apos;s real speed)</source>
        <translation>播放速度（1× 为机械臂的实际速度）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Drag to any moment of the writing</source>
        <translation>拖动到书写过程中的任意时刻</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>What the camera above the board sees (the image the simulated writer rectifies and scores)</source>
        <translation>书写板上方相机看到的画面（仿真书写时校正并评分的图像）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Run</source>
        <translation>学习记录</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The camera&apos;s view</source>
        <translation>相机视图</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>No OpenGL 3.3 context can be made on this display, so the 3D view is not shown; the camera&apos;s view beside it still follows the writing.</source>
        <translation>此显示环境无法创建 OpenGL 3.3 上下文，因此不显示三维视图；旁边的相机视图仍会跟随书写过程。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Planning the arm&apos;s motion</source>
        <translation>规划机械臂的运动</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1 / %2 s</source>
        <extracomment>Time in the writing motion: %1 now, %2 its duration, in seconds.</extracomment>
        <translation>%1 / %2 秒</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::ArmView</name>
    <message>
        <location filename="../ui/arm/arm_view.cpp" line="+34"/>
        <source>Drag to turn the view, scroll to zoom</source>
        <translation>拖动以旋转视角，滚动以缩放</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The 3D view cannot be drawn here: %1</source>
        <translation>无法在此绘制三维视图：%1</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::CharactersPanel</name>
    <message>
        <location filename="../ui/character_writing/characters_panel.cpp" line="+31"/>
        <source>%1  %2</source>
        <extracomment>A stroke type: %1 its Chinese name (笔画), %2 its pinyin.</extracomment>
        <translation>%1  %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Characters to write, e.g. 永和九年</source>
        <translation>要书写的字，例如 永和九年</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Any of the dataset&apos;s characters; spaces are skipped</source>
        <translation>数据集中的任意汉字；空格会被跳过</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Neat (each model&apos;s mean)</source>
        <translation>工整（各模型的均值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Varied (a sample of each model)</source>
        <translation>多变（各模型的一个样本）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Refine against the glyph</source>
        <translation>对照字形精修</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bend each placed stroke towards the font&apos;s own stroke (differential evolution over its points and pressures; a second or two a character)</source>
        <translation>把每个放好的笔画向字体自身的笔画调整（对其各点与压力做差分进化；每个字一两秒）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This session&apos;s runs</source>
        <translation>本次会话的运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+100"/>
        <source>A run folder…</source>
        <translation>运行文件夹…</translation>
    </message>
    <message>
        <location line="-99"/>
        <source>Whose learnt stroke models write the characters</source>
        <translation>用哪些已学的笔画模型来书写</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Write</source>
        <translation>书写(&amp;W)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Watch the arm write it</source>
        <translation>观看机械臂书写</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Play the arm&apos;s whole movement for this character in the 3D arm panel</source>
        <translation>在三维机械臂面板中播放书写此字的完整动作</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Teach it stroke by stroke</source>
        <translation>逐笔教学</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Teaching mode: the arm writes this character stroke after stroke, each stroke named</source>
        <translation>教学模式：机械臂一笔一笔地书写此字，并说出每一笔的名称</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Type characters and press Write.</source>
        <translation>输入汉字，然后按“书写”。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stroke type</source>
        <translation>笔画类型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Written by</source>
        <translation>书写所用模型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>IoU with its outline</source>
        <translation>与其轮廓的 IoU</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Models</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>A run folder with learnt models (learn --out RUN, or DIR/run of run --out DIR)</source>
        <translation>含有已学模型的运行文件夹（learn --out RUN，或 run --out DIR 的 DIR/run）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Writing and refining…</source>
        <translation>正在书写并精修…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Writing…</source>
        <translation>正在书写…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1  IoU %2</source>
        <extracomment>A written character in the list: %1 the character, %2 its IoU with the glyph.</extracomment>
        <translation>%1  IoU %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Characters written: %1%2; mean IoU with the glyphs %3.</source>
        <extracomment>%1 how many characters were written, %2 &quot;, refined&quot; or nothing, %3 their mean IoU.</extracomment>
        <translation>已书写 %1 个字%2；与字形的平均 IoU 为 %3。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>, refined</source>
        <translation>，已精修</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Left the arm&apos;s ink, right the font&apos;s glyph. IoU %1 with the glyph, Chamfer %2 font units, XOR %3 px (a round pen along the medians: IoU %4).</source>
        <translation>左为机械臂的墨迹，右为字体的字形。与字形的 IoU 为 %1，Chamfer 距离 %2 字体单位，XOR %3 像素（沿中线的圆笔：IoU %4）。</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>its own model</source>
        <translation>其自身的模型</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::DatasetBrowser</name>
    <message>
        <location filename="../ui/dataset/dataset_browser.cpp" line="+68"/>
        <source>All types</source>
        <extracomment>Every stroke type: the nine classes and the others (竖, 点, …).</extracomment>
        <translation>全部笔画</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>All splits</source>
        <extracomment>Both the training and the test split.</extracomment>
        <translation>全部</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Source character, e.g. 永</source>
        <translation>输入汉字，例如 永</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shows only the strokes of the characters typed here (one or several).</source>
        <translation>只显示此处输入的汉字（一个或多个）的笔画。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Type:</source>
        <translation>笔画(&amp;T)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>S&amp;plit:</source>
        <translation>划分(&amp;P)：</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>C&amp;haracter:</source>
        <translation>汉字(&amp;H)：</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>%1 of %2 strokes</source>
        <extracomment>%1 strokes shown of %2 classified strokes in the dataset.</extracomment>
        <translation>显示 %1 笔，共 %2 笔</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::EnvelopeView</name>
    <message>
        <location filename="../ui/gallery/envelope_view.cpp" line="+66"/>
        <source>no model</source>
        <translation>无模型</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::EvaluatorPanel</name>
    <message>
        <location filename="../ui/evaluator/evaluator_panel.cpp" line="+65"/>
        <source>poor</source>
        <translation>差</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>acceptable</source>
        <translation>尚可</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>good</source>
        <translation>好</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Train evaluators</source>
        <translation>训练评估器(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Train the auto-encoder of each checked class (Ctrl+T)</source>
        <translation>为每个勾选的笔画类别训练自编码器（Ctrl+T）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop &amp;training</source>
        <translation>停止训练(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop training; a class stopped mid-way keeps its best epoch so far</source>
        <translation>停止训练；中途停止的类别保留迄今最好一轮的权重</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Verify on graded strokes</source>
        <translation>用分级笔画验证(&amp;V)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score good, acceptable and poor test strokes with every trained evaluator: the paper&apos;s Fig. 6 (Ctrl+Shift+V)</source>
        <translation>用每个已训练的评估器为好、尚可、差三级测试笔画打分：即论文的图 6（Ctrl+Shift+V）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Score an &amp;image…</source>
        <translation>为图片打分(&amp;I)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Score a photo or scan of a stroke against the chosen class; you can also drop an image file on this panel (Ctrl+I)</source>
        <translation>按所选类别为笔画的照片或扫描件打分；也可以把图片文件拖放到此面板上（Ctrl+I）</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Score an image</source>
        <translation>为图片打分</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Scores by grade (Fig. 6)</source>
        <translation>按等级的评分（图 6）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No evaluator trained yet — tick the classes and Train evaluators, or File ▸ Open run folder… to load the evaluators a --batch run trained.</source>
        <translation>尚未训练评估器——勾选笔画类别后点击“训练评估器”，或用“文件 ▸ 打开运行文件夹…”载入 --batch run 训练好的评估器。</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Training %1: epoch %2, batch %3 of %4</source>
        <extracomment>%1 class, %2 epoch (1-based), %3/%4 batch of batches.</extracomment>
        <translation>正在训练 %1：第 %2 轮，第 %3/%4 批</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Training stopped.</source>
        <translation>训练已停止。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Training finished.</source>
        <translation>训练完成。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Training</source>
        <translation>训练</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>At most this many epochs; training stops earlier when the held-out loss stops improving</source>
        <translation>最多训练这么多轮；留出集损失不再下降时提前停止</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Training images per class (the paper: 500)</source>
        <translation>每类训练图像数（论文：500）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>training loss</source>
        <translation>训练损失</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>held-out loss</source>
        <translation>留出集损失</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>epoch</source>
        <translation>轮次</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>loss (Eq. 3)</source>
        <translation>损失（式 3）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Epochs</source>
        <translation>轮数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Images per class</source>
        <translation>每类图像数</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Test strokes and their reconstructions</source>
        <translation>测试笔画及其重建</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A class with a trained evaluator</source>
        <translation>已有训练好的评估器的类别</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Each test stroke, its reconstruction by the auto-encoder, and their difference with the Eq. 10 score under it</source>
        <translation>每个测试笔画、自编码器对它的重建，以及两者的差异，下方是式 10 的评分</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no evaluator</source>
        <translation>无评估器</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Score your own stroke</source>
        <translation>为你自己的笔画打分</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The class whose evaluator scores the picture</source>
        <translation>用哪个类别的评估器为图片打分</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>drop an image here</source>
        <translation>把图片拖到这里</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Drop a PNG or JPEG of a stroke (any size, dark on light or light on dark) onto this panel.</source>
        <translation>把一张笔画的 PNG 或 JPEG 图片（任意尺寸，浅底深色或深底浅色均可）拖放到此面板上。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Score against</source>
        <translation>评分类别</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>input</source>
        <extracomment>Under the difference map: the Eq. 10 score of the input.</extracomment>
        <translation>输入</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>output</source>
        <translation>输出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>score %1</source>
        <translation>评分 %1</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>reconstruction</source>
        <translation>重建</translation>
    </message>
    <message>
        <location line="-53"/>
        <source>Verify to see how the scores follow the grade</source>
        <translation>进行验证，查看评分是否随等级变化</translation>
    </message>
    <message>
        <location line="-310"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pbm *.pgm *.ppm)</source>
        <translation>图片 (*.png *.jpg *.jpeg *.bmp *.tif *.tiff *.pbm *.pgm *.ppm)</translation>
    </message>
    <message>
        <location line="+79"/>
        <source>The classes and stroke types to train an evaluator for (every type with enough real strokes to learn from)</source>
        <translation>要训练评估器的笔画类别与笔画类型（凡真实笔画足以学习的类型）</translation>
    </message>
    <message>
        <location line="+232"/>
        <source>Eq. 10 score of graded test strokes</source>
        <translation>分级测试笔画的式 10 评分</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>score</source>
        <translation>评分</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Train an evaluator first: there is no class to score against.</source>
        <translation>请先训练一个评估器：目前没有可用于评分的类别。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Scoring %1…</source>
        <translation>正在为 %1 打分…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>as scored</source>
        <translation>评分所用图像</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>difference</source>
        <translation>差异</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 against %2: score %3</source>
        <extracomment>%1 file name, %2 class, %3 score.</extracomment>
        <translation>%1 按 %2 评分：%3</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::EvolutionPanel</name>
    <message>
        <location filename="../ui/evolution/evolution_panel.cpp" line="+40"/>
        <source>%1 · %2</source>
        <extracomment>Under a stroke of the Evolution panel: %1 which individual, %2 its fitness.</extracomment>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Start learning</source>
        <translation>开始学习(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start a new learning run of the chosen class with these settings (F5)</source>
        <translation>用这些设置开始所选类别的新一轮学习（F5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+13"/>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Pause the run after the current generation; press again to resume (F6)</source>
        <translation>在当前代结束后暂停；再按一次继续（F6）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>S&amp;top</source>
        <translation>停止(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the run; it keeps its state and can be continued (Shift+F5)</source>
        <translation>停止本次学习；其状态会保留，之后可以继续（Shift+F5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Continue run</source>
        <translation>继续学习(&amp;C)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Continue the shown run where it stopped (F7)</source>
        <translation>从停止处继续当前显示的学习（F7）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Resume</source>
        <translation>继续(&amp;R)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>not started</source>
        <translation>尚未开始</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>One sample each of the best, the median and the worst individual of the current generation, as the robot writes it</source>
        <translation>当前代中最好、中位和最差个体各一个样本，由机器人书写</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The best model so far, sampled afresh a few times a second</source>
        <translation>迄今最好的模型，每秒重新采样几次</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The 15 learning stages (the paper&apos;s Fig. 7): the best model&apos;s stroke at every fifteenth of the run</source>
        <translation>15 个学习阶段（论文图 7）：每过十五分之一的学习进程时最好模型写出的笔画</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>This generation</source>
        <translation>本代</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Best so far, resampled</source>
        <translation>迄今最好（重新采样）</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Learning stages</source>
        <translation>学习阶段</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No learning run yet — train an evaluator in the Evaluator panel, then Start learning; or File ▸ Open run folder… to see and continue a --batch run.</source>
        <translation>尚无学习运行——先在“评估器”面板训练评估器，再点击“开始学习”；或用“文件 ▸ 打开运行文件夹…”查看并继续 --batch run 的运行。</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>T: points of the trajectory (the paper: 6)</source>
        <translation>T：轨迹的点数（论文：6）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Np: population size (the paper: 60)</source>
        <translation>Np：种群规模（论文：60）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Islands: populations of Np learning side by side, the best of each migrating to the next every 10 generations (the paper: 1; each island adds Np models a generation)</source>
        <translation>岛屿：并行进化的多个规模为 Np 的种群，每 10 代各岛最优个体沿环迁移到下一个岛（论文：1；每多一个岛，每代多 Np 个模型）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>G: generations (the paper: 2000)</source>
        <translation>G：代数（论文：2000）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>l: strokes sampled per model and generation (Eq. 14)</source>
        <translation>l：每个模型每代采样的笔画数（式 14）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The run&apos;s seed: the same seed gives the same run</source>
        <translation>本次学习的随机种子：相同的种子得到相同的结果</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>F: the scale factor of the mutation, Eq. 7 (the paper: 0.9)</source>
        <translation>F：变异的缩放因子，式 7（论文：0.9）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cr: the crossover rate, Eq. 8 (the paper: 0.6)</source>
        <translation>Cr：交叉率，式 8（论文：0.6）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>kinematic (fast)</source>
        <translation>运动学（快速）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simulated arm (Bullet)</source>
        <translation>仿真机械臂（Bullet）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Who writes each sampled stroke: the exact kinematic brush, or the simulated arm photographed by the camera</source>
        <translation>由谁书写每个采样笔画：精确的运动学毛笔，或由相机拍摄的仿真机械臂</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>as given</source>
        <translation>按给定顺序</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sorted by x, y (the paper&apos;s)</source>
        <translation>按 x、y 排序（论文的做法）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The order the arm visits the points in</source>
        <translation>机械臂经过各点的顺序</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>class (classifier, true size, motion)</source>
        <translation>类别适应度（分类器、真实尺寸、运笔）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the paper&apos;s Eq. 14</source>
        <translation>论文的公式 14</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What a model is rewarded for: the class fitness also asks the stroke-type classifier whether each sample is this class, and checks its true size and that it is written once, in the class&apos;s direction (it trains the classifier once, about 20 s); the paper&apos;s is the evaluator&apos;s score alone</source>
        <translation>模型因何得分：类别适应度还会请笔画类型分类器判断每个样本是否属于该类，并检查其真实尺寸，以及是否按该类的方向一笔写成（首次会训练分类器，约 20 秒）；论文的适应度只看评估器的分数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Class</source>
        <translation>类别</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Points T</source>
        <translation>点数 T</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Population Np</source>
        <translation>种群 Np</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Islands</source>
        <translation>岛屿数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Generations G</source>
        <translation>代数 G</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>F</source>
        <translation>F</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cr</source>
        <translation>Cr</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples l</source>
        <translation>样本数 l</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Writer</source>
        <translation>书写方式</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Point order</source>
        <translation>点的顺序</translation>
    </message>
    <message>
        <location line="-94"/>
        <location line="+155"/>
        <location line="+27"/>
        <source>best %1</source>
        <translation>最好 %1</translation>
    </message>
    <message>
        <location line="-135"/>
        <source>The stroke class or type to learn; it needs a trained evaluator</source>
        <translation>要学习的笔画类别或类型；需要已训练好的评估器</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Fitness</source>
        <translation>适应度</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>best</source>
        <translation>最好</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>median</source>
        <translation>中位</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>worst</source>
        <translation>最差</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Run %1 · %2: starting</source>
        <translation>第 %1 次学习 · %2：正在开始</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Run %1 · %2 · generation %3 of %4 · mean %5 · best %6</source>
        <extracomment>%1 run number, %2 class, %3/%4 generation of G, %5 mean fitness, %6 best so far.</extracomment>
        <translation>第 %1 次学习 · %2 · 第 %3/%4 代 · 平均 %5 · 最好 %6</translation>
    </message>
    <message>
        <location line="+10"/>
        <source> · paused</source>
        <translation> · 已暂停</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::FitnessChart</name>
    <message>
        <location filename="../ui/evolution/fitness_chart.cpp" line="+23"/>
        <source>min–max</source>
        <translation>最小–最大</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>mean</source>
        <translation>平均</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>best so far</source>
        <translation>迄今最好</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>generation</source>
        <translation>代</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>fitness</source>
        <translation>适应度</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::GalleryPanel</name>
    <message>
        <location filename="../ui/gallery/gallery_panel.cpp" line="+64"/>
        <source>&amp;Resample gallery</source>
        <translation>重新采样作品集(&amp;R)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Write 25 fresh samples of the best model with the next seed (Ctrl+R)</source>
        <translation>用下一个种子重新书写最好模型的 25 个样本（Ctrl+R）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The learning run whose best model is shown</source>
        <translation>显示其最好模型的学习记录</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A second run to show beside the first</source>
        <translation>与第一次并排显示的另一次学习</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare with</source>
        <translation>对比</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The seed the samples are drawn with</source>
        <translation>抽取样本所用的种子</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Run</source>
        <translation>学习记录</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>种子</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Export</source>
        <translation>导出(&amp;E)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the gallery as a sheet, or its trajectories and joint angles</source>
        <translation>把作品集保存为一页图表，或导出其轨迹和关节角</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Gallery sheet (PNG, SVG or PDF)…</source>
        <translation>作品集图表（PNG、SVG 或 PDF）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sheets (*.png *.svg *.pdf)</source>
        <translation>图表 (*.png *.svg *.pdf)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Trajectories (CSV)…</source>
        <translation>轨迹（CSV）…</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+2"/>
        <location line="+6"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Trajectories (JSON)…</source>
        <translation>轨迹（JSON）…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Joint angles (CSV)…</source>
        <translation>关节角（CSV）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Machine program of the mean stroke (GRBL G-code)…</source>
        <translation>平均笔画的机器程序（GRBL G 代码）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+2"/>
        <source>G-code (*.gcode *.nc)</source>
        <translation>G 代码 (*.gcode *.nc)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Machine program of the mean stroke (uArm Swift Pro G-code)…</source>
        <translation>平均笔画的机器程序（uArm Swift Pro G 代码）…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Machine program of the mean stroke (Dobot Magician point list)…</source>
        <translation>平均笔画的机器程序（Dobot Magician 点列表）…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Video of the arm writing the mean stroke (MP4)…</source>
        <translation>机械臂书写平均笔画的视频（MP4）…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Videos (*.mp4 *.avi)</source>
        <translation>视频 (*.mp4 *.avi)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>no run</source>
        <translation>无学习记录</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>The samples split into two style variants (k-means on the written images); each shown as the mean of its samples</source>
        <translation>样本被分成两种风格变体（对书写图像做 k 均值聚类）；每种以其样本的平均图像显示</translation>
    </message>
    <message>
        <location line="-52"/>
        <source>The model&apos;s mean path (width: pressure), the 2σ spread of each point, and the paths of the samples</source>
        <translation>模型的平均路径（线宽表示压力）、每个点的 2σ 分布范围，以及各样本的路径</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>25 samples of the best model</source>
        <translation>最好模型的 25 个样本</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Compared run</source>
        <translation>对比的学习记录</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Spread</source>
        <translation>分布范围</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Style variants</source>
        <translation>风格变体</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>No learnt model yet — learn a stroke in the Evolution panel, or File ▸ Open run folder… to see a --batch run&apos;s galleries.</source>
        <translation>尚无学得的模型——在“进化”面板学习一个笔画，或用“文件 ▸ 打开运行文件夹…”查看 --batch run 的作品集。</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Run %1 · %2 · %3/%4 generations · best %5</source>
        <extracomment>A learning run in a list: %1 its number, %2 class, %3/%4 generations run of G, %5 best.</extracomment>
        <translation>第 %1 次学习 · %2 · %3/%4 代 · 最好 %5</translation>
    </message>
    <message>
        <location line="+82"/>
        <source>%1 · %2</source>
        <extracomment>Under a gallery stroke: %1 its style variant (A or B), %2 its score.</extracomment>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 · mean score %2</source>
        <extracomment>%1 run label, %2 mean score of the samples.</extracomment>
        <translation>%1 · 平均评分 %2</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 · %2 mm · %3 mm · %4°</source>
        <extracomment>A learnt style: %1 its number (1 = the learnt model), %2 its length (mm), %3 its mean brush width (mm), %4 the heading of its chord (degrees).</extracomment>
        <translation>%1 · %2 毫米 · %3 毫米 · %4°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The learnt model (1) and the style variants the learner found: the best models of other lengths, widths and slants it met, within 15 % of the model&apos;s fitness; one sample of each, with its length and mean brush width at true scale and the heading of its chord</source>
        <translation>学到的模型（1）以及学习器找到的风格变体：它在搜索中遇到的其他长度、宽度和倾斜度的最佳模型，适应度与该模型相差不超过 15 %；每种一个样本，标出其真实尺寸下的长度、平均笔宽以及首尾连线的方向</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 · %2 samples</source>
        <extracomment>A style variant: %1 its letter (A, B), %2 how many of the samples are in it.</extracomment>
        <translation>%1 · %2 个样本</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+52"/>
        <location line="+259"/>
        <source>Calligraphy Studio</source>
        <translation>书法工作室</translation>
    </message>
    <message>
        <location line="-250"/>
        <source>Project saved to %1</source>
        <translation>项目已保存到 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exporting %1…</source>
        <translation>正在导出 %1…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Project %1 opened</source>
        <translation>已打开项目 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Calligraphy Studio — %1</source>
        <translation>书法工作室 — %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Dataset browser</source>
        <translation>数据集浏览器</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stroke details</source>
        <translation>笔画详情</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Evaluator</source>
        <translation>评估器</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Evolution</source>
        <translation>进化</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gallery</source>
        <translation>作品集</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>3D arm</source>
        <translation>三维机械臂</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Characters</source>
        <translation>汉字</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Practice</source>
        <translation>练习</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 characters · %2 strokes loaded</source>
        <extracomment>Status bar: %1 characters and %2 strokes (all, classified or not) in the dataset.</extracomment>
        <translation>已加载 %1 个汉字 · %2 个笔画</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Open project…</source>
        <translation>打开项目(&amp;O)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;run folder…</source>
        <translation>打开运行文件夹(&amp;R)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Load what `--batch run` or `--batch learn` wrote: evaluators, every class&apos;s history, gallery and checkpoint</source>
        <translation>载入 `--batch run` 或 `--batch learn` 写出的内容：评估器，以及每个笔画类别的历史、作品集和检查点</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Save project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Save project &amp;as…</source>
        <translation>项目另存为(&amp;A)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Evaluators</source>
        <translation>评估器(&amp;E)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Learning</source>
        <translation>学习(&amp;L)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Teaching mode</source>
        <translation>教学模式(&amp;T)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The learned stroke full screen, written slowly on a practice grid, for a class (F11; Esc leaves)</source>
        <translation>全屏显示学到的笔画，在练字格上慢慢书写，供课堂使用（F11；Esc 退出）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>System language</source>
        <translation>系统语言</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The studio will speak %1 from its next start.</source>
        <translation>下次启动时，工作室将使用%1。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;About Calligraphy Studio</source>
        <translation>关于书法工作室(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>关于 &amp;Qt</translation>
    </message>
    <message>
        <location line="+68"/>
        <source>Open a run folder (--batch run --out DIR, or --batch learn --out RUN)</source>
        <translation>打开运行文件夹（--batch run --out DIR 或 --batch learn --out RUN）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+33"/>
        <source>Save project to a folder</source>
        <translation>把项目保存到文件夹</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>Save the trained evaluators and learning runs as a project before closing?</source>
        <translation>关闭前是否把训练好的评估器和学习记录保存为项目？</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>About Calligraphy Studio</source>
        <translation>关于书法工作室</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h3&gt;Calligraphy Studio&lt;/h3&gt;&lt;p&gt;A studio in which a simulated robot arm learns to write Chinese brush strokes: a convolutional auto-encoder per stroke class judges how well a stroke is written, and differential evolution improves the robot&apos;s trajectories, after Gao et al., &lt;i&gt;A data-driven robotic Chinese calligraphy system using convolutional auto-encoder and differential evolution&lt;/i&gt; (Knowledge-Based Systems, 2019).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Data.&lt;/b&gt; Stroke outlines and medians come from &lt;i&gt;hanzi-writer-data&lt;/i&gt; (via Make Me a Hanzi, extracted from fonts by Arphic Technology), distributed under the &lt;b&gt;Arphic Public License&lt;/b&gt;. Stroke names come from &lt;i&gt;cnchar&lt;/i&gt; and &lt;i&gt;cnchar-order&lt;/i&gt;, under the &lt;b&gt;MIT License&lt;/b&gt;. Both licence texts ship with the studio&apos;s dataset.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Licence.&lt;/b&gt; Calligraphy Studio itself is free software under the &lt;b&gt;Apache License 2.0&lt;/b&gt;; the data above keep their own licences. The licence texts are under Show Details.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;书法工作室&lt;/h3&gt;&lt;p&gt;在这个工作室里，一台模拟的机器人手臂学习书写汉字的毛笔笔画：每一类笔画由一个卷积自编码器评判写得好坏，差分进化算法则不断改进机器人的运笔轨迹。方法依据 Gao 等人的论文 &lt;i&gt;A data-driven robotic Chinese calligraphy system using convolutional auto-encoder and differential evolution&lt;/i&gt;（Knowledge-Based Systems，2019）。&lt;/p&gt;&lt;p&gt;&lt;b&gt;数据。&lt;/b&gt;笔画轮廓与中线来自 &lt;i&gt;hanzi-writer-data&lt;/i&gt;（经由 Make Me a Hanzi 项目，提取自文鼎科技的字体），按 &lt;b&gt;Arphic Public License（文鼎公众授权书）&lt;/b&gt;发布。笔画名称来自 &lt;i&gt;cnchar&lt;/i&gt; 与 &lt;i&gt;cnchar-order&lt;/i&gt;，采用 &lt;b&gt;MIT 许可证&lt;/b&gt;。两份许可证全文随工作室的数据集一同提供。&lt;/p&gt;&lt;p&gt;&lt;b&gt;许可证。&lt;/b&gt;书法工作室本身是自由软件，采用 &lt;b&gt;Apache 许可证 2.0&lt;/b&gt;；上述数据保留各自的许可证。许可证全文见“显示详细信息”。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::PracticeBoard</name>
    <message>
        <location filename="../ui/practice/practice_board.cpp" line="+67"/>
        <source>S&amp;kip this stroke</source>
        <translation>跳过这一笔(&amp;K)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Give this stroke up and go on to the next</source>
        <translation>放弃这一笔，去写下一笔</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start &amp;again</source>
        <translation>重新开始(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The same character from its first stroke, on a clean sheet</source>
        <translation>在干净的纸上从第一笔起重写这个字</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Choose a character or a stroke type, then write on the sheet.</source>
        <translation>选择一个字或一种笔画，然后在纸上书写。</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Done: %1</source>
        <translation>完成：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the next stroke</source>
        <translation>下一笔</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Write %1 as in %2</source>
        <extracomment>Practising one stroke type: %1 its name (&quot;横 (héng)&quot;), %2 the character it is from.</extracomment>
        <translation>书写%1（取自“%2”）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Stroke %1 of %2 of %3: write %4</source>
        <extracomment>The character quiz: %1 the stroke&apos;s number, %2 the count, %3 the character, %4 name.</extracomment>
        <translation>“%3”的第 %1 笔（共 %2 笔）：写%4</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>No ink: press the pen down as you write.</source>
        <translation>没有墨迹：书写时请把笔压下去。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Grading…</source>
        <translation>评分中…</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>The robot shows the stroke in red: now write it.</source>
        <translation>机器人用红色示范了这一笔：现在请你来写。</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+6"/>
        <source>%1 %2</source>
        <extracomment>A hint, then what the quiz does next (Chinese joins sentences without a space).</extracomment>
        <translation>%1%2</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>(missed %1 of %2 before the robot shows it)</source>
        <extracomment>%1 misses so far of %2 before the robot shows the stroke.</extracomment>
        <translation>（已错 %1 次，错满 %2 次机器人示范）</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>✓</source>
        <translation>✓</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>✗</source>
        <translation>✗</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>robot&apos;s hint</source>
        <translation>机器人示范</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 s</source>
        <extracomment>The time a quiz took: %1 minutes, %2 seconds (under a minute: &quot;%1 s&quot; alone).</extracomment>
        <translation>%1 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 min %2 s</source>
        <translation>%1 分 %2 秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Result: %1</source>
        <translation>结果：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stroke</source>
        <translation>笔画</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>type</source>
        <translation>类型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>score</source>
        <translation>评分</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>percentile</source>
        <translation>百分位</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>accepted %1/%2 · attempts %3 · mean score %4 · mean percentile %5 · time %6</source>
        <extracomment>The result card&apos;s total: %1 accepted strokes of %2, %3 attempts, %4 mean score, %5 the mean percentile, %6 the time taken.</extracomment>
        <translation>通过 %1/%2 · 书写 %3 次 · 平均评分 %4 · 平均百分位 %5 · 用时 %6</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::PracticeHistoryChart</name>
    <message>
        <location filename="../ui/practice/practice_history_chart.cpp" line="+41"/>
        <source>No scored attempts of this type yet.</source>
        <translation>这种笔画还没有评过分的书写。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>attempts, oldest first (score, Eq. 10)</source>
        <translation>历次书写，从早到晚（评分，式 10）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the robot</source>
        <translation>机器人</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::PracticePanel</name>
    <message>
        <location filename="../ui/practice/practice_panel.cpp" line="+35"/>
        <source>Student&apos;s name</source>
        <translation>学生姓名</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Character quiz</source>
        <translation>汉字测验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One stroke type</source>
        <translation>单一笔画</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Any character of the dataset</source>
        <translation>数据集中的任何一个字</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Write it</source>
        <translation>开始书写(&amp;W)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A clean sheet: write the character stroke by stroke, or the stroke</source>
        <translation>一张干净的纸：逐笔书写这个字，或书写这一笔画</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>米字格 grid</source>
        <translation>米字格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>田字格 grid</source>
        <translation>田字格</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The pressure a mouse or a finger writes with (a pen tablet uses the pen&apos;s own): 0.5 writes the stroke as wide as the font&apos;s</source>
        <translation>鼠标或手指书写时的压力（数位板使用笔本身的压力）：0.5 写出的笔画与字体一样宽</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Trace over the character</source>
        <translation>描红</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A faint outline of the character under the sheet&apos;s ink</source>
        <translation>在墨迹下面淡淡地显示这个字的轮廓</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Misses of one stroke before the robot writes it as a hint</source>
        <translation>同一笔错几次后，机器人示范这一笔</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Export CSV…</source>
        <translation>导出 CSV(&amp;E)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Every attempt of every sitting, with its grade, as a CSV file</source>
        <translation>每次练习的每一笔及其评分，导出为 CSV 文件</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Student</source>
        <translation>学生</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Practise</source>
        <translation>练习</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Mouse pressure</source>
        <translation>鼠标压力</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sheet</source>
        <translation>格子</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Misses before a hint</source>
        <translation>示范前可错次数</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>History of</source>
        <translation>历史记录：</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>“%1” is not one character of the dataset.</source>
        <translation>“%1”不是数据集中的一个字。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The dataset has no stroke of this type to practise.</source>
        <translation>数据集中没有这种笔画可供练习。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Exported %1</source>
        <translation>已导出 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Exporting the practice</source>
        <translation>导出练习记录</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export the practice as CSV</source>
        <translation>将练习记录导出为 CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::RunSelector</name>
    <message>
        <location filename="../ui/widgets/run_selector.cpp" line="+22"/>
        <source>Run %1 · %2</source>
        <extracomment>A learning run in a run selector: %1 its number, %2 the class.</extracomment>
        <translation>第 %1 次学习 · %2</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StrokeDetailPanel</name>
    <message>
        <location filename="../ui/dataset/stroke_detail_panel.cpp" line="+34"/>
        <source>Select a stroke in the dataset browser.</source>
        <translation>请在数据集浏览器中选择一个笔画。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>As the evaluator sees it (28 × 28)</source>
        <translation>评估器看到的图像（28 × 28）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>In its source character</source>
        <translation>在源汉字中的位置</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Class:</source>
        <translation>类别：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Pinyin:</source>
        <translation>拼音：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>English:</source>
        <translation>英文名：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Character:</source>
        <translation>汉字：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>cnchar name:</source>
        <translation>cnchar 名称：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Split:</source>
        <translation>划分：</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>(unclassified)</source>
        <extracomment>The stroke&apos;s cnchar name is none the studio knows (a dataset built from other data).</extracomment>
        <translation>（未分类）</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StrokeListModel</name>
    <message>
        <location filename="../ui/dataset/stroke_list_model.cpp" line="+98"/>
        <source>%1
%2 (%3)
%4</source>
        <extracomment>Tooltip of a thumbnail: %1 &quot;永 · stroke 2 of 5&quot;, %2 笔画, %3 description, %4 split.</extracomment>
        <translation>%1
%2（%3）
%4</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StrokeReadout</name>
    <message>
        <location filename="../ui/widgets/stroke_readout_text.cpp" line="+14"/>
        <source> · recognised %1/%2 · diversity %3 (real %4)</source>
        <extracomment>The stroke-type classifier&apos;s reading of a run&apos;s strokes: %1 of %2 read as the run&apos;s class, their diversity %3 beside real strokes&apos; %4.</extracomment>
        <translation> · 识别为该类 %1/%2 · 多样性 %3（真实笔画 %4）</translation>
    </message>
    <message>
        <location filename="../ui/widgets/stroke_readout_text.cpp" line="+14"/>
        <source> · shape %1 (round pen %2) · blobs %3</source>
        <extracomment>The brushwork of a gallery: %1 its mean shape fidelity (overlap with the nearest real stroke), %2 the same of a round pen tracing real strokes&apos; medians, %3 blobs among them.</extracomment>
        <translation> · 形似度 %1（圆笔 %2）· 墨团 %3</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StudioSession</name>
    <message>
        <location filename="../ui/session/studio_session.cpp" line="+154"/>
        <source>Training the evaluators</source>
        <translation>训练评估器</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Training is already running.</source>
        <translation>训练已在进行中。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Choose at least one stroke class.</source>
        <translation>请至少选择一个笔画类别。</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>Inspecting the evaluator</source>
        <translation>查看评估器</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Verifying the evaluator</source>
        <translation>验证评估器</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Scoring %1</source>
        <translation>为 %1 打分</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Starting the learning run</source>
        <translation>开始学习</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+22"/>
        <source>A learning run is already going; stop it first.</source>
        <translation>已有学习在进行；请先停止它。</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Continuing the learning run</source>
        <translation>继续学习</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+260"/>
        <source>There is no run %1.</source>
        <translation>没有第 %1 次学习。</translation>
    </message>
    <message>
        <location line="-255"/>
        <source>This run has already run all its generations.</source>
        <translation>这次学习已经跑完了全部代数。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Learning</source>
        <translation>学习</translation>
    </message>
    <message>
        <location line="+169"/>
        <source>Sampling the gallery</source>
        <translation>采样作品集</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>That run has no learned model yet.</source>
        <translation>这次学习还没有学到的模型。</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Exporting %1</source>
        <translation>正在导出 %1</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Saving the project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>Opening the project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+19"/>
        <location line="+41"/>
        <source>Stop the training or learning first.</source>
        <translation>请先停止训练或学习。</translation>
    </message>
    <message>
        <location line="-43"/>
        <source>Opening the run folder</source>
        <translation>正在打开运行文件夹</translation>
    </message>
    <message>
        <location filename="../ui/character_writing/characters_panel.cpp" line="-103"/>
        <location filename="../ui/session/studio_session_characters.cpp" line="+33"/>
        <source>Writing characters</source>
        <translation>书写汉字</translation>
    </message>
    <message>
        <location filename="../ui/session/studio_session_practice.cpp" line="+31"/>
        <source>Grading the stroke</source>
        <translation>评判笔画</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is no character %1 in the dataset.</source>
        <translation>数据集中没有第 %1 个字。</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::TeachingWindow</name>
    <message>
        <location filename="../ui/teaching/teaching_window.cpp" line="+56"/>
        <source>Teaching mode</source>
        <translation>教学模式</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+246"/>
        <source>&amp;Play</source>
        <translation>播放(&amp;P)</translation>
    </message>
    <message>
        <location line="-243"/>
        <source>Write the stroke (Space)</source>
        <translation>书写笔画（空格）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>S&amp;tep</source>
        <translation>单步(&amp;T)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Move the brush one twentieth of the stroke on (→)</source>
        <translation>让毛笔前进笔画的二十分之一（→）</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+218"/>
        <source>&amp;Your turn</source>
        <translation>轮到你了(&amp;Y)</translation>
    </message>
    <message>
        <location line="-214"/>
        <source>A student writes it on the sheet, and the studio grades each stroke (Y; again to watch the robot)</source>
        <translation>由学生在纸上书写，工作室逐笔评分（Y；再按一次观看机器人书写）</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>米字格 grid</source>
        <translation>米字格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>田字格 grid</source>
        <translation>田字格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The practice grid</source>
        <translation>练字格</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Writing speed (1× is the arm&apos;s real speed)</source>
        <translation>书写速度（1× 为机械臂的实际速度）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Loop</source>
        <translation>循环</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the stroke again and again</source>
        <translation>反复书写笔画</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>What the robot learned: ten strokes of its best model</source>
        <translation>机器人学到的：其最好模型写出的十个笔画</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>in %1</source>
        <extracomment>Under the example character: %1 the character.</extracomment>
        <translation>出自「%1」</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Planning the arm&apos;s motion</source>
        <translation>规划机械臂的运动</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>stroke %1 of %2 · %3</source>
        <extracomment>Teaching a character: %1 the stroke&apos;s number, %2 how many strokes, %3 its English name.</extracomment>
        <translation>第 %1 笔，共 %2 笔 · %3</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>&amp;Watch the robot</source>
        <translation>观看机器人(&amp;W)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Pause</source>
        <translation>暂停(&amp;P)</translation>
    </message>
</context>
</TS>
