<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>Split</name>
    <message>
        <location filename="../ui/dataset/display_names.cpp" line="+61"/>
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
        <location line="-57"/>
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
        <location line="+31"/>
        <source>%1  %2</source>
        <extracomment>A stroke class in a list: %1 its Chinese name (笔画), %2 its description.</extracomment>
        <translation>%1&#x3000;%2</translation>
    </message>
</context>
<context>
    <name>StudioApp</name>
    <message>
        <location filename="../ui/studio_app.cpp" line="+27"/>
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
</context>
<context>
    <name>calligraphy::ui::DatasetBrowser</name>
    <message>
        <location filename="../ui/dataset/dataset_browser.cpp" line="+66"/>
        <source>All classes</source>
        <translation>全部类别</translation>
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
        <source>&amp;Class:</source>
        <translation>类别(&amp;C)：</translation>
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
    <name>calligraphy::ui::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="+32"/>
        <source>Calligraphy Studio</source>
        <translation>书法工作室</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dataset browser</source>
        <translation>数据集浏览器</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stroke details</source>
        <translation>笔画详情</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 characters · %2 strokes loaded</source>
        <extracomment>Status bar: %1 characters and %2 strokes (all, classified or not) in the dataset.</extracomment>
        <translation>已加载 %1 个汉字 · %2 个笔画</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+4"/>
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
        <location line="+33"/>
        <source>About Calligraphy Studio</source>
        <translation>关于书法工作室</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;Calligraphy Studio&lt;/h3&gt;&lt;p&gt;A studio in which a simulated robot arm learns to write Chinese brush strokes: a convolutional auto-encoder per stroke class judges how well a stroke is written, and differential evolution improves the robot&apos;s trajectories, after Gao et al., &lt;i&gt;A data-driven robotic Chinese calligraphy system using convolutional auto-encoder and differential evolution&lt;/i&gt; (Knowledge-Based Systems, 2019).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Data.&lt;/b&gt; Stroke outlines and medians come from &lt;i&gt;hanzi-writer-data&lt;/i&gt; (via Make Me a Hanzi, extracted from fonts by Arphic Technology), distributed under the &lt;b&gt;Arphic Public License&lt;/b&gt;. Stroke names come from &lt;i&gt;cnchar&lt;/i&gt; and &lt;i&gt;cnchar-order&lt;/i&gt;, under the &lt;b&gt;MIT License&lt;/b&gt;. Both licence texts ship with the studio&apos;s dataset.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;书法工作室&lt;/h3&gt;&lt;p&gt;在这个工作室里，一台模拟的机器人手臂学习书写汉字的毛笔笔画：每一类笔画由一个卷积自编码器评判写得好坏，差分进化算法则不断改进机器人的运笔轨迹。方法依据 Gao 等人的论文 &lt;i&gt;A data-driven robotic Chinese calligraphy system using convolutional auto-encoder and differential evolution&lt;/i&gt;（Knowledge-Based Systems，2019）。&lt;/p&gt;&lt;p&gt;&lt;b&gt;数据。&lt;/b&gt;笔画轮廓与中线来自 &lt;i&gt;hanzi-writer-data&lt;/i&gt;（经由 Make Me a Hanzi 项目，提取自文鼎科技的字体），按 &lt;b&gt;Arphic Public License（文鼎公众授权书）&lt;/b&gt;发布。笔画名称来自 &lt;i&gt;cnchar&lt;/i&gt; 与 &lt;i&gt;cnchar-order&lt;/i&gt;，采用 &lt;b&gt;MIT 许可证&lt;/b&gt;。两份许可证全文随工作室的数据集一同提供。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StrokeDetailPanel</name>
    <message>
        <location filename="../ui/dataset/stroke_detail_panel.cpp" line="+33"/>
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
        <extracomment>The stroke is in none of the nine classes (e.g. a dot or a plain vertical).</extracomment>
        <translation>（未分类）</translation>
    </message>
</context>
<context>
    <name>calligraphy::ui::StrokeListModel</name>
    <message>
        <location filename="../ui/dataset/stroke_list_model.cpp" line="+97"/>
        <source>%1
%2 (%3)
%4</source>
        <extracomment>Tooltip of a thumbnail: %1 &quot;永 · stroke 2 of 5&quot;, %2 笔画, %3 description, %4 split.</extracomment>
        <translation>%1
%2（%3）
%4</translation>
    </message>
</context>
</TS>
