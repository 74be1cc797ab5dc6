<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.handcode.Handcode</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Handcode</name>
  <summary>Learn and author ASL handshapes on a 3D hand posed by letter codes</summary>
  <developer_name>The Handcode developers</developer_name>
  <description>
    <p>
      Handcode is courseware for American Sign Language handshapes and hand gestures. A 3D hand
      with 26 degrees of freedom is posed from the keyboard: each letter moves one joint one
      step. The keystrokes reduce to a short compact code that can be keyframed into
      animations, stored in a library and shared as text.
    </p>
    <ul>
      <li>A library of the manual alphabet, numbers, common handshapes and gestures, searchable by name, tag and note</li>
      <li>Keyboard authoring with undo, a joint panel, bookmarks and a keyframe timeline</li>
      <li>Fingerspelling of any word at an adjustable speed</li>
      <li>A student mode with lessons, quizzes, a review queue and progress charts</li>
      <li>Lessons written by teachers in a sandboxed scripting language</li>
      <li>A command-line tool to convert codes, manage the library, run lessons and render pictures</li>
    </ul>
  </description>
  <launchable type="desktop-id">io.github.handcode.Handcode.desktop</launchable>
  <url type="homepage">https://github.com/handcode/handcode</url>
  <url type="bugtracker">https://github.com/handcode/handcode/issues</url>
  <screenshots>
    <screenshot type="default">
      <caption>A pose being authored from the keyboard, with the joint panel</caption>
      <image type="source" width="1275" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/workbench.png</image>
    </screenshot>
    <screenshot>
      <caption>Named bookmarks and the keyframe timeline</caption>
      <image type="source" width="1275" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/workbench-bookmarks.png</image>
    </screenshot>
    <screenshot>
      <caption>A word being fingerspelled in student mode, named nowhere</caption>
      <image type="source" width="1366" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/student-lesson.png</image>
    </screenshot>
    <screenshot>
      <caption>The feedback after a wrong answer: the word named and replayed</caption>
      <image type="source" width="1366" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/student-wrong.png</image>
    </screenshot>
    <screenshot>
      <caption>A lesson in student mode</caption>
      <image type="source" width="1366" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/student-question.png</image>
    </screenshot>
    <screenshot>
      <caption>A student's progress</caption>
      <image type="source" width="1366" height="768">https://raw.githubusercontent.com/handcode/handcode/main/docs/screenshots/student-progress.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Education</category>
    <category>Languages</category>
  </categories>
  <keywords>
    <keyword>ASL</keyword>
    <keyword>sign language</keyword>
    <keyword>fingerspelling</keyword>
    <keyword>handshape</keyword>
  </keywords>
  <provides>
    <binary>handcode</binary>
    <binary>handcode-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-24">
      <description>
        <p>The first release: the library, keyboard authoring, fingerspelling, student mode with the shipped lessons, and handcode-cli.</p>
      </description>
    </release>
  </releases>
</component>
