<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata (https://www.freedesktop.org/software/appstream/docs/): what software
     centres show. Installed to share/metainfo/; validated by tools/test-deb.sh with
     appstreamcli validate (offline). -->
<component type="desktop-application">
  <id>io.github.calligraphystudio.CalligraphyStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <!-- The program is Apache-2.0 (LICENSE); the stroke data compiled into it keep their own
       licences: Arphic Public License (outlines, medians) and MIT (stroke names). -->
  <project_license>Apache-2.0 AND Arphic-1999 AND MIT</project_license>
  <name>Calligraphy Studio</name>
  <name xml:lang="zh-CN">书法工作室</name>
  <summary>Watch a simulated robot arm learn Chinese brush strokes</summary>
  <summary xml:lang="zh-CN">观看模拟机械臂学习汉字笔画</summary>
  <description>
    <p>
      A simulated calligraphy robot learns the nine basic strokes of Chinese characters, after
      Gao et al., “A data-driven robotic Chinese calligraphy system using convolutional
      auto-encoder and differential evolution” (Knowledge-Based Systems, 2019). A convolutional
      auto-encoder trained on real stroke images scores each stroke the arm writes, and
      differential evolution searches for trajectories that score well.
    </p>
    <p>Features:</p>
    <ul>
      <li>Browse the stroke dataset of 6,807 characters and train one stroke evaluator per class</li>
      <li>Watch strokes evolve generation by generation, written by a kinematic or a physically simulated arm</li>
      <li>See the arm write in 3D, and export galleries, trajectories and machine programs</li>
      <li>Calibrate a real brush from a photo of a test sheet</li>
      <li>Run everything headless from the command line with --batch</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.calligraphystudio.CalligraphyStudio.desktop</launchable>
  <icon type="stock">io.github.calligraphystudio.CalligraphyStudio</icon>
  <categories>
    <category>Education</category>
    <category>ArtificialIntelligence</category>
    <category>Robotics</category>
  </categories>
  <keywords>
    <keyword>calligraphy</keyword>
    <keyword>robot</keyword>
    <keyword>brush</keyword>
    <keyword>differential evolution</keyword>
  </keywords>
  <provides>
    <binary>calligraphy-studio</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16"/>
  </releases>
</component>
