<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata for software centres; checked by tests/install with
     appstreamcli validate. -->
<component type="desktop-application">
  <id>org.kinema.Kinema</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Kinema</name>
  <summary>Edit motion capture by key poses and pose trees</summary>
  <summary xml:lang="de">Motion Capture über Schlüsselposen und Posenbäume bearbeiten</summary>
  <summary xml:lang="ja">キーポーズとポーズツリーでモーションキャプチャを編集</summary>
  <developer_name>The Kinema developers</developer_name>
  <description>
    <p>
      Kinema is a desktop suite for editing motion capture. It reads BVH, FBX,
      glTF and Collada clips and finds their key poses, the poses similar to
      each other, repeating intervals and periods.
    </p>
    <p>Its editing techniques include:</p>
    <ul>
      <li>Pose propagation: an edit on one key pose is applied to every similar one</li>
      <li>Spatial pose trees of RBF control spaces, with branches that leave the main path untouched</li>
      <li>Spatial keyframes built from a clip's own key poses</li>
    </ul>
    <p>
      A 3D timeline, a pose editor and a curve editor dock in as many windows
      as needed, with undo, project files and autosave. Edit techniques are
      plugins, and kinema-cli runs the same analysis and edits from the command line.
    </p>
  </description>
  <launchable type="desktop-id">org.kinema.Kinema.desktop</launchable>
  <icon type="stock">org.kinema.Kinema</icon>
  <categories>
    <category>Graphics</category>
    <category>3DGraphics</category>
  </categories>
  <keywords>
    <keyword>mocap</keyword>
    <keyword>motion capture</keyword>
    <keyword>animation</keyword>
    <keyword>BVH</keyword>
  </keywords>
  <provides>
    <binary>kinema</binary>
    <binary>kinema-cli</binary>
    <mediatype>application/x-kinema-project</mediatype>
    <mediatype>application/x-bvh</mediatype>
  </provides>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-18">
      <description>
        <p>The first release: the motion engine, the pose tree engine, kinema-cli and the desktop application with pose propagation.</p>
      </description>
    </release>
  </releases>
</component>
