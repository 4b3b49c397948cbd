<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>PosePropagation</name>
    <message numerus="yes">
        <source>Rotate %1 %2 at %n key pose(s)</source>
        <translation>
            <numerusform>Rotate %1 %2 at %n key pose</numerusform>
            <numerusform>Rotate %1 %2 at %n key poses</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ClipList</name>
    <message numerus="yes">
        <source>%1
%n frames at %2 fps, %3 joints</source>
        <translation>
            <numerusform>%1
%n frame at %2 fps, %3 joints</numerusform>
            <numerusform>%1
%n frames at %2 fps, %3 joints</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::DocumentController</name>
    <message numerus="yes">
        <source>Saved the edit script %1 (%n operations)</source>
        <translation>
            <numerusform>Saved the edit script %1 (%n operation)</numerusform>
            <numerusform>Saved the edit script %1 (%n operations)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>“%1” ends after %n of %2 frames. Import the %n complete frames?</source>
        <translation>
            <numerusform>“%1” ends after %n of %2 frames. Import the %n complete frame?</numerusform>
            <numerusform>“%1” ends after %n of %2 frames. Import the %n complete frames?</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::EmbedClipDialog</name>
    <message numerus="yes">
        <source>%n frame(s) as the node&apos;s targets, played in time by its cursor path.</source>
        <translation>
            <numerusform>%n frame as the node&apos;s target, played in time by its cursor path.</numerusform>
            <numerusform>%n frames as the node&apos;s targets, played in time by its cursor path.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::PluginDialog</name>
    <message numerus="yes">
        <source>Loaded (%n)</source>
        <translation>
            <numerusform>Loaded (%n)</numerusform>
            <numerusform>Loaded (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Refused (%n)</source>
        <translation>
            <numerusform>Refused (%n)</numerusform>
            <numerusform>Refused (%n)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeGraphView</name>
    <message numerus="yes">
        <source>%1D · %n target(s)</source>
        <translation>
            <numerusform>%1D · %n target</numerusform>
            <numerusform>%1D · %n targets</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Delete %n Node(s)</source>
        <translation>
            <numerusform>Delete %n Node</numerusform>
            <numerusform>Delete %n Nodes</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::TimelineView</name>
    <message numerus="yes">
        <source>%1 · %n key poses · %2 fps</source>
        <translation>
            <numerusform>%1 · %n key pose · %2 fps</numerusform>
            <numerusform>%1 · %n key poses · %2 fps</numerusform>
        </translation>
    </message>
</context>
</TS>
