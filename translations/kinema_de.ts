<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>ClipImporter</name>
    <message>
        <location filename="../app/kinema/clipimporter.cpp" line="+78"/>
        <source>Motion files (%1)</source>
        <translation>Bewegungsdateien (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>BVH (*.bvh)</source>
        <translation>BVH (*.bvh)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FBX (*.fbx)</source>
        <translation>FBX (*.fbx)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>glTF (*.gltf *.glb)</source>
        <translation>glTF (*.gltf *.glb)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Collada (*.dae)</source>
        <translation>Collada (*.dae)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All files (*)</source>
        <translation>Alle Dateien (*)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>“%1” does not exist or is not a file.</source>
        <translation>„%1“ existiert nicht oder ist keine Datei.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Kinema cannot import “%1”: the file is not BVH, FBX, glTF, GLB or Collada.</source>
        <translation>Kinema kann „%1“ nicht importieren: Die Datei ist weder BVH noch FBX, glTF, GLB oder Collada.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot import “%1”: the importer kinema-cli was not found next to kinema (or where the KINEMA_CLI environment variable points).</source>
        <translation>„%1“ kann nicht importiert werden: Das Importprogramm kinema-cli wurde weder neben kinema noch dort gefunden, wohin die Umgebungsvariable KINEMA_CLI zeigt.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot import “%1”: no temporary folder could be made (%2).</source>
        <translation>„%1“ kann nicht importiert werden: Es ließ sich kein temporärer Ordner anlegen (%2).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Importing “%1”…</source>
        <translation>„%1“ wird importiert …</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Cannot import “%1”: the importer %2 did not start (%3).</source>
        <translation>„%1“ kann nicht importiert werden: Das Importprogramm %2 ließ sich nicht starten (%3).</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The importer crashed while reading “%1”. Your session is not affected.</source>
        <translation>Das Importprogramm ist beim Lesen von „%1“ abgestürzt. Ihre Sitzung ist davon nicht betroffen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Importer output:</source>
        <translation>Ausgabe des Importprogramms:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The importer could not read “%1” (exit code %2).</source>
        <translation>Das Importprogramm konnte „%1“ nicht lesen (Exit-Code %2).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The importer finished without writing a clip for “%1”.</source>
        <translation>Das Importprogramm wurde beendet, ohne einen Clip für „%1“ zu schreiben.</translation>
    </message>
    <message>
        <location line="-123"/>
        <source>“%1”, line %2: %3</source>
        <translation>„%1“, Zeile %2: %3</translation>
    </message>
    <message>
        <location line="+153"/>
        <location line="+8"/>
        <source>Cannot import “%1”: %2</source>
        <translation>„%1“ kann nicht importiert werden: %2</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Cannot import “%1”: not enough memory.</source>
        <translation>„%1“ kann nicht importiert werden: Nicht genug Arbeitsspeicher.</translation>
    </message>
    <message>
        <location line="-157"/>
        <source>“%1”: %2</source>
        <translation>„%1“: %2</translation>
    </message>
    <message>
        <location line="+151"/>
        <source>Cannot import “%1”, line %2: %3</source>
        <translation>„%1“, Zeile %2, kann nicht importiert werden: %3</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../app/kinema/commandline.cpp" line="+11"/>
        <source>Kinema, a motion capture editor.</source>
        <translation>Kinema, ein Editor für Motion-Capture-Daten.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Use the language CODE (de, ja, en) instead of the system&apos;s.</source>
        <translation>Die Sprache CODE (de, ja, en) statt der Systemsprache verwenden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CODE</source>
        <translation>CODE</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>file</source>
        <translation>datei</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A Kinema project (.kinema) to open or a clip (BVH, FBX, glTF, Collada) to import.</source>
        <translation>Ein Kinema-Projekt (.kinema) zum Öffnen oder ein Clip (BVH, FBX, glTF, Collada) zum Importieren.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>[file]</source>
        <translation>[datei]</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Only one file can be opened at start.</source>
        <translation>Beim Start kann nur eine Datei geöffnet werden.</translation>
    </message>
</context>
<context>
    <name>PosePropagation</name>
    <message>
        <location filename="../plugins/pose-propagation/intern/propagationparameters.cpp" line="+136"/>
        <source>&quot;keyPoses&quot; is empty</source>
        <translation>„keyPoses“ ist leer</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>clip &quot;%1&quot; has no key poses; extract them or give &quot;keyPoses&quot;</source>
        <translation>Clip „%1“ hat keine Schlüsselposen; extrahieren Sie sie oder geben Sie „keyPoses“ an</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;keyFrame&quot; (the key pose being edited) is missing</source>
        <translation>„keyFrame“ (die bearbeitete Schlüsselpose) fehlt</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&quot;keyFrame&quot; %1 is not a key pose (nearest key poses: %2)</source>
        <translation>„keyFrame“ %1 ist keine Schlüsselpose (nächste Schlüsselposen: %2)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&quot;select&quot; must be &quot;auto&quot; or an array of key frames</source>
        <translation>„select“ muss „auto“ oder ein Array von Schlüsselbildern sein</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;select&quot; names frame %1, which is not a key pose</source>
        <translation>„select“ nennt Bild %1, das keine Schlüsselpose ist</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>the interval bar of key pose %1 does not contain it (before %2, after %3; both must be 0 or more)</source>
        <translation>der Intervallbalken der Schlüsselpose %1 enthält sie nicht (davor %2, danach %3; beide müssen 0 oder größer sein)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>the interval bar of key pose %1 (%2 to %3) does not contain it</source>
        <translation>der Intervallbalken der Schlüsselpose %1 (%2 bis %3) enthält sie nicht</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;interval&quot; has an unknown entry &quot;%1&quot; (it takes &quot;before&quot; and &quot;after&quot;)</source>
        <translation>„interval“ hat einen unbekannten Eintrag „%1“ (erlaubt sind „before“ und „after“)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;interval&quot; needs both &quot;before&quot; and &quot;after&quot; (frames on each side of a key pose)</source>
        <translation>„interval“ braucht „before“ und „after“ (Bilder auf beiden Seiten einer Schlüsselpose)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 must be an object {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;}</source>
        <translation>%1 muss ein Objekt {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;} sein</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 needs &quot;frame&quot;, &quot;before&quot; and &quot;after&quot;</source>
        <translation>%1 braucht „frame“, „before“ und „after“</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is for frame %2, which is not a selected key pose</source>
        <translation>%1 gilt für Bild %2, das keine ausgewählte Schlüsselpose ist</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;interval&quot; gives key pose %1 twice</source>
        <translation>„interval“ nennt die Schlüsselpose %1 zweimal</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;interval&quot; has no bar for the selected key pose %1</source>
        <translation>„interval“ hat keinen Balken für die ausgewählte Schlüsselpose %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;interval&quot; must be &quot;auto&quot;, {&quot;before&quot;: B, &quot;after&quot;: A} or an array of {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;}</source>
        <translation>„interval“ muss „auto“, {&quot;before&quot;: B, &quot;after&quot;: A} oder ein Array von {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;} sein</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the name of the joint to rotate</source>
        <translation>der Name des zu drehenden Gelenks</translation>
    </message>
    <message>
        <location filename="../plugins/pose-propagation/posepropagation.cpp" line="+124"/>
        <source>by %1°</source>
        <translation>um %1°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1° about %2</source>
        <translation>%1° um %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1° about (%2, %3, %4)</source>
        <translation>%1° um (%2, %3, %4)</translation>
    </message>
    <message numerus="yes">
        <location line="+99"/>
        <source>Rotate %1 %2 at %n key pose(s)</source>
        <translation>
            <numerusform>%1 an %n Schlüsselpose %2 drehen</numerusform>
            <numerusform>%1 an %n Schlüsselposen %2 drehen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+15"/>
        <source>There is no clip to edit.</source>
        <translation>Es gibt keinen Clip zum Bearbeiten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a key pose to edit first.</source>
        <translation>Wählen Sie zuerst eine Schlüsselpose zum Bearbeiten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick a joint to rotate first.</source>
        <translation>Wählen Sie zuerst ein Gelenk zum Drehen.</translation>
    </message>
</context>
<context>
    <name>ProgressTask</name>
    <message>
        <location filename="../app/kinema/progresstask.cpp" line="+27"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Kinema</source>
        <translation>Kinema</translation>
    </message>
</context>
<context>
    <name>ViewDocks</name>
    <message>
        <location filename="../app/kinema/viewdocks.cpp" line="+66"/>
        <source>3D Timeline</source>
        <translation>3D-Zeitleiste</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pose Editor</source>
        <translation>Pose-Editor</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Curve Editor</source>
        <translation>Kurveneditor</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pose Tree</source>
        <translation>Posenbaum</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Control Space</source>
        <translation>Steuerraum</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Clips</source>
        <translation>Clips</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;Opened&gt;</source>
        <translation>&lt;Geöffnet&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo History</source>
        <translation>Bearbeitungsverlauf</translation>
    </message>
</context>
<context>
    <name>kinema::AddClipCommand</name>
    <message>
        <location filename="../modules/document/documentcommand.cpp" line="+147"/>
        <source>Add Clip &quot;%1&quot;</source>
        <translation>Clip „%1“ hinzufügen</translation>
    </message>
</context>
<context>
    <name>kinema::AddTreeCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="+15"/>
        <source>Add Pose Tree &quot;%1&quot;</source>
        <translation>Posenbaum „%1“ hinzufügen</translation>
    </message>
</context>
<context>
    <name>kinema::Application</name>
    <message>
        <location filename="../app/kinema/application.cpp" line="+52"/>
        <source>Autosave failed: %1</source>
        <translation>Automatische Sicherung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+195"/>
        <source>an untitled document</source>
        <translation>ein unbenanntes Dokument</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1”</source>
        <translation>„%1“</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+28"/>
        <source>Recover Unsaved Work</source>
        <translation>Nicht gespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Kinema did not close properly last time. An autosave of %1 from %2 can be recovered.</source>
        <translation>Kinema wurde beim letzten Mal nicht ordnungsgemäß beendet. Eine automatische Sicherung von %1 vom %2 kann wiederhergestellt werden.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recover it now? A discarded autosave cannot be brought back; one left for later is offered again at the next start.</source>
        <translation>Jetzt wiederherstellen? Eine verworfene Sicherung ist endgültig verloren; eine zurückgestellte wird beim nächsten Start erneut angeboten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Recover</source>
        <translation>&amp;Wiederherstellen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Discard</source>
        <translation>&amp;Verwerfen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Later</source>
        <translation>&amp;Später</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The autosave could not be read; it was kept in %1.</source>
        <translation>Die automatische Sicherung konnte nicht gelesen werden; sie bleibt unter %1 erhalten.</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Recovered the autosave of %1</source>
        <translation>Automatische Sicherung von %1 wiederhergestellt</translation>
    </message>
</context>
<context>
    <name>kinema::Autosave</name>
    <message>
        <location filename="../modules/document/autosave.cpp" line="+149"/>
        <source>Could not create the autosave folder %1.</source>
        <translation>Der Ordner für automatische Sicherungen %1 konnte nicht angelegt werden.</translation>
    </message>
</context>
<context>
    <name>kinema::ClipList</name>
    <message numerus="yes">
        <location filename="../app/kinema/cliplist.cpp" line="+34"/>
        <source>%1
%n frames at %2 fps, %3 joints</source>
        <translation>
            <numerusform>%1
%n Bild, %2 Bilder/s, %3 Gelenke</numerusform>
            <numerusform>%1
%n Bilder, %2 Bilder/s, %3 Gelenke</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ControlSpaceView</name>
    <message>
        <location filename="../modules/views/controlspaceview.cpp" line="+78"/>
        <source>Select a node of a pose tree to see its control space.</source>
        <translation>Wählen Sie einen Knoten eines Posenbaums, um seinen Steuerraum zu sehen.</translation>
    </message>
    <message>
        <location line="+398"/>
        <source>1 target</source>
        <translation>1 Ziel</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 targets</source>
        <translation>%1 Ziele</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; · %2D · %3</source>
        <translation>„%1“ · %2D · %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · free cursor at %1 s</source>
        <translation> · freier Cursor bei %1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 s</source>
        <translation> · %1 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · recording: drag to record the cursor path</source>
        <translation> · Aufnahme: Ziehen zeichnet den Cursorpfad auf</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspaceactions.cpp" line="+48"/>
        <source>Play</source>
        <translation>Abspielen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Play the node&apos;s cursor path at the tree&apos;s frame rate (Space)</source>
        <translation>Den Cursorpfad des Knotens mit der Bildrate des Baums abspielen (Leertaste)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record</source>
        <translation>Aufnehmen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>While on, dragging the cursor records it; on release it becomes the node&apos;s cursor path</source>
        <translation>Solange aktiv, zeichnet Ziehen den Cursor auf; beim Loslassen wird daraus der Cursorpfad des Knotens</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LAMP</source>
        <translation>LAMP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>While on, dragging a marker moves the others as LAMP maps them (Spatial keyframes with mocap, §III.B)</source>
        <translation>Solange aktiv, verschiebt das Ziehen einer Markierung die anderen so, wie LAMP sie abbildet (Spatial keyframes with mocap, §III.B)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show every target&apos;s pose on its marker (off: on hover)</source>
        <translation>Die Pose jedes Ziels an seiner Markierung zeigen (aus: beim Darüberfahren)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Target</source>
        <translation>Ziel hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor with the current frame of the selected clip</source>
        <translation>Ein Ziel am Cursor mit dem aktuellen Bild des ausgewählten Clips</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add Key Pose</source>
        <translation>Schlüsselpose hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor with the key pose the pose editor shows (chosen on the timeline)</source>
        <translation>Ein Ziel am Cursor mit der Schlüsselpose, die der Pose-Editor zeigt (auf der Zeitleiste gewählt)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Child</source>
        <translation>Kindknoten hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor fed by a child node that feeds none yet</source>
        <translation>Ein Ziel am Cursor, gespeist von einem Kindknoten, der noch keines speist</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Suggest</source>
        <translation>Vorschlagen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where the current frame&apos;s pose changes the space least (shown as a ghost marker)</source>
        <translation>Wo die Pose des aktuellen Bilds den Raum am wenigsten verändert (als Geistermarkierung gezeigt)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Accept</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add the current frame&apos;s pose at the ghost marker</source>
        <translation>Die Pose des aktuellen Bilds an der Geistermarkierung hinzufügen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Best View</source>
        <translation>Beste Ansicht</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rearrange a 3D node&apos;s targets so this view shows as much of their spread as possible (Spatial pose trees, §3.3); the cursor paths stay</source>
        <translation>Die Ziele eines 3D-Knotens so neu anordnen, dass diese Ansicht möglichst viel von ihrer Streuung zeigt (Spatial pose trees, §3.3); die Cursorpfade bleiben</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frame All</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show every marker and path (F)</source>
        <translation>Alle Markierungen und Pfade zeigen (F)</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>Add Target from Child</source>
        <translation>Ziel aus Kindknoten hinzufügen</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Select a clip: the new target takes its current frame.</source>
        <translation>Wählen Sie einen Clip: Das neue Ziel übernimmt sein aktuelles Bild.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Clip &quot;%1&quot; has %2 joints; the tree&apos;s skeleton has %3.</source>
        <translation>Clip „%1“ hat %2 Gelenke; das Skelett des Baums hat %3.</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>Suggested location (%1, %2%3): the pose&apos;s distance there is %4% of the height</source>
        <translation>Vorgeschlagene Stelle (%1, %2%3): Der Abstand der Pose beträgt dort %4 % der Höhe</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Best view: %1</source>
        <translation>Beste Ansicht: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Best View of &quot;%1&quot;</source>
        <translation>Beste Ansicht von „%1“</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspaceinput.cpp" line="+342"/>
        <source>Record Cursor Path of &quot;%1&quot;</source>
        <translation>Cursorpfad von „%1“ aufzeichnen</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspacebranches.cpp" line="+71"/>
        <source>The path that plays: Play, scrubbing, Edit Motion and Bake to Clip follow it</source>
        <translation>Der abgespielte Pfad: Ihm folgen Abspielen, Scrubben, „Bewegung bearbeiten“ und „In Clip backen“</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Edit Motion…</source>
        <translation>Bewegung bearbeiten …</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Blend Branches…</source>
        <translation>Zweige überblenden …</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delete Branch</source>
        <translation>Zweig löschen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bake to Clip</source>
        <translation>In Clip backen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Motion</source>
        <translation>Bewegung</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit, blend, delete or bake the path that plays (Spatial pose trees, §4.2)</source>
        <translation>Den abgespielten Pfad bearbeiten, überblenden, löschen oder backen (Spatial pose trees, §4.2)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Select a node of a pose tree first</source>
        <translation>Wählen Sie zuerst einen Knoten eines Posenbaums</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The node has no motion: embed a clip in it or record a cursor path first</source>
        <translation>Der Knoten hat keine Bewegung: Betten Sie zuerst einen Clip in ihn ein oder zeichnen Sie einen Cursorpfad auf</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shift + drag along the path to select the frames to edit</source>
        <translation>Umschalt + Ziehen entlang des Pfads wählt die zu bearbeitenden Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a clip: its current frame is the edited pose</source>
        <translation>Wählen Sie einen Clip: Sein aktuelles Bild ist die Pose der Bearbeitung</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Branch &quot;%1&quot; is a blend: choose one of its sources or the main path to edit</source>
        <translation>Zweig „%1“ ist eine Überblendung: Wählen Sie zum Bearbeiten eine ihrer Quellen oder den Hauptpfad</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch &quot;%1&quot; is blended into &quot;%2&quot;: delete that blend to edit it further</source>
        <translation>Zweig „%1“ geht in die Überblendung „%2“ ein: Löschen Sie diese, um ihn weiter zu bearbeiten</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Edit the selected frames of branch &quot;%1&quot; further with the selected clip&apos;s current frame</source>
        <translation>Die ausgewählten Bilder von Zweig „%1“ mit dem aktuellen Bild des ausgewählten Clips weiter bearbeiten</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new branch: the selected frames blend into the selected clip&apos;s current frame at the edited frame</source>
        <translation>Ein neuer Zweig: Die ausgewählten Bilder gehen am bearbeiteten Bild in das aktuelle Bild des ausgewählten Clips über</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Blending needs a branch: make one with Edit Motion</source>
        <translation>Zum Überblenden braucht es einen Zweig: Erstellen Sie einen mit „Bewegung bearbeiten“</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A new branch between two paths of the node</source>
        <translation>Ein neuer Zweig zwischen zwei Pfaden des Knotens</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a branch in the path chooser: the main path cannot be deleted</source>
        <translation>Wählen Sie in der Pfadauswahl einen Zweig: Der Hauptpfad kann nicht gelöscht werden</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch &quot;%1&quot; is blended into &quot;%2&quot;: delete that blend first</source>
        <translation>Zweig „%1“ geht in die Überblendung „%2“ ein: Löschen Sie zuerst diese</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete branch &quot;%1&quot; and its targets</source>
        <translation>Zweig „%1“ und seine Ziele löschen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Play branch &quot;%1&quot; into a new clip of the document</source>
        <translation>Zweig „%1“ in einen neuen Clip des Dokuments abspielen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play the main path into a new clip of the document</source>
        <translation>Den Hauptpfad in einen neuen Clip des Dokuments abspielen</translation>
    </message>
    <message>
        <location line="+63"/>
        <location line="+335"/>
        <source>Main path</source>
        <translation>Hauptpfad</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Edit Motion: the new branch needs a name.</source>
        <translation>Bewegung bearbeiten: Der neue Zweig braucht einen Namen.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Select a clip: its current frame is the edited pose.</source>
        <translation>Wählen Sie einen Clip: Sein aktuelles Bild ist die Pose der Bearbeitung.</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Edit Motion</source>
        <translation>Bewegung bearbeiten</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames %1 to %2; the selected clip&apos;s current frame goes to frame %3.</source>
        <translation>Bilder %1 bis %2; das aktuelle Bild des ausgewählten Clips kommt an Bild %3.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Interpolate: the pose becomes a target, the path bends through it</source>
        <translation>Interpolieren: Die Pose wird ein Ziel, der Pfad biegt sich durch sie hindurch</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Displace: the frames around take the pose&apos;s difference</source>
        <translation>Versetzen: Die Bilder ringsum übernehmen den Unterschied der Pose</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mode:</source>
        <translation>Modus:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Where the pose fits the space best (§3.1)</source>
        <translation>Wo die Pose am besten in den Raum passt (§3.1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At the cursor</source>
        <translation>Am Cursor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place:</source>
        <translation>Platzierung:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>edit %1</source>
        <translation>Bearbeitung %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+54"/>
        <source>New branch:</source>
        <translation>Neuer Zweig:</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Branch &quot;%1&quot; is edited further.</source>
        <translation>Zweig „%1“ wird weiter bearbeitet.</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Blend Branches</source>
        <translation>Zweige überblenden</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>blend %1</source>
        <translation>Überblendung %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First:</source>
        <translation>Erster:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Second:</source>
        <translation>Zweiter:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the second:</source>
        <translation>Gewicht des zweiten:</translation>
    </message>
</context>
<context>
    <name>kinema::CurveEditorView</name>
    <message>
        <location filename="../modules/views/curveeditorview.cpp" line="+497"/>
        <location line="+68"/>
        <source>Rotation editing needs the pose propagation plugin, which is not loaded.</source>
        <translation>Zum Bearbeiten von Rotationen wird das Plugin „Posenübertragung“ benötigt, das nicht geladen ist.</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 at key frame %2: drag to change it (shift: finely)</source>
        <translation>%1 am Schlüsselbild %2: zum Ändern ziehen (Umschalt: fein)</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditorpaint.cpp" line="+30"/>
        <source>No clip to show.
Import a clip or open a project.</source>
        <translation>Kein Clip zum Anzeigen.
Importieren Sie einen Clip oder öffnen Sie ein Projekt.</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>Rotation (degrees)</source>
        <translation>Rotation (Grad)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Translation</source>
        <translation>Verschiebung</translation>
    </message>
    <message>
        <location line="+208"/>
        <source>Cursor timing of &quot;%1&quot;</source>
        <translation>Cursor-Timing von „%1“</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditorstyle.h" line="+71"/>
        <source>Rot X</source>
        <translation>Rot X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rot Y</source>
        <translation>Rot Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rot Z</source>
        <translation>Rot Z</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pos X</source>
        <translation>Pos X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pos Y</source>
        <translation>Pos Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pos Z</source>
        <translation>Pos Z</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditortiming.cpp" line="+166"/>
        <source>Cursor key %1 (path frame %2) at play frame %3: drag along time to re-time it (shift: off the frame grid)</source>
        <translation>Cursor-Schlüsselpunkt %1 (Pfadbild %2) bei Wiedergabebild %3: entlang der Zeit ziehen, um seinen Zeitpunkt zu ändern (Umschalt: abseits des Bildrasters)</translation>
    </message>
    <message>
        <location line="+103"/>
        <source>Path time (frames)</source>
        <translation>Pfadzeit (Bilder)</translation>
    </message>
</context>
<context>
    <name>kinema::DocumentController</name>
    <message>
        <location filename="../app/kinema/documentcontroller.cpp" line="+35"/>
        <source>Kinema projects (*.kinema)</source>
        <translation>Kinema-Projekte (*.kinema)</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+156"/>
        <location line="+4"/>
        <source>Kinema</source>
        <translation>Kinema</translation>
    </message>
    <message>
        <location line="-160"/>
        <source>“%1” has unsaved changes.</source>
        <translation>„%1“ enthält nicht gespeicherte Änderungen.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Do you want to save them before closing the document?</source>
        <translation>Möchten Sie sie speichern, bevor das Dokument geschlossen wird?</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>Open Project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Open Recent</source>
        <translation>Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1” is no longer there; it was removed from the recent files.</source>
        <translation>„%1“ ist nicht mehr vorhanden und wurde aus der Liste der zuletzt geöffneten Dateien entfernt.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Opening “%1”…</source>
        <translation>„%1“ wird geöffnet …</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not open “%1”.</source>
        <translation>„%1“ konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <location line="-43"/>
        <location line="+52"/>
        <location line="+18"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location line="-85"/>
        <source>Projects, pose trees and motion files (%1)</source>
        <translation>Projekte, Posenbäume und Bewegungsdateien (%1)</translation>
    </message>
    <message>
        <location line="+125"/>
        <source>The sample clip walk.bvh was not found in Kinema&apos;s installation.</source>
        <translation>Der Beispielclip walk.bvh wurde in der Kinema-Installation nicht gefunden.</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+16"/>
        <source>Import Clip</source>
        <translation>Clip importieren</translation>
    </message>
    <message>
        <location line="-4"/>
        <location line="+12"/>
        <source>Imported %1</source>
        <translation>%1 importiert</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Save Project As</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The file on disk was left as it was.</source>
        <translation>Die Datei auf dem Datenträger blieb unverändert.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Nothing was written.</source>
        <translation>Es wurde nichts geschrieben.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+91"/>
        <source>Could not save “%1”.</source>
        <translation>„%1“ konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <location line="-84"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+3"/>
        <location line="+34"/>
        <source>Export Clip</source>
        <translation>Clip exportieren</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>There is no clip to export.</source>
        <translation>Es gibt keinen Clip zum Exportieren.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>BVH (*.bvh)</source>
        <translation>BVH (*.bvh)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>glTF binary (*.glb)</source>
        <translation>glTF binär (*.glb)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>glTF (*.gltf)</source>
        <translation>glTF (*.gltf)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Kinema exports BVH (.bvh), glTF binary (.glb) and glTF (.gltf) files.</source>
        <translation>Kinema exportiert BVH- (.bvh), binäre glTF- (.glb) und glTF-Dateien (.gltf).</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not export “%1” to “%2”.</source>
        <translation>„%1“ konnte nicht nach „%2“ exportiert werden.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+7"/>
        <location line="+12"/>
        <source>Save Edit Script</source>
        <translation>Bearbeitungsskript speichern</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>There are no edits to record yet. Edits that undo has taken back are not recorded.</source>
        <translation>Es gibt noch keine Bearbeitungen zum Aufzeichnen. Rückgängig gemachte Bearbeitungen werden nicht aufgezeichnet.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Edit scripts (*.json)</source>
        <translation>Bearbeitungsskripte (*.json)</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Saved the edit script %1 (%n operations)</source>
        <translation>
            <numerusform>Bearbeitungsskript %1 gespeichert (%n Operation)</numerusform>
            <numerusform>Bearbeitungsskript %1 gespeichert (%n Operationen)</numerusform>
        </translation>
    </message>
    <message>
        <location line="-302"/>
        <location line="+71"/>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>“%1” ends after %n of %2 frames. Import the %n complete frames?</source>
        <translation>
            <numerusform>„%1“ endet nach %n von %2 Bildern. Das %n vollständige Bild importieren?</numerusform>
            <numerusform>„%1“ endet nach %n von %2 Bildern. Die %n vollständigen Bilder importieren?</numerusform>
        </translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1. Warning: %2</source>
        <translation>%1. Warnung: %2</translation>
    </message>
</context>
<context>
    <name>kinema::EditScript</name>
    <message>
        <location filename="../modules/editing/editscript.cpp" line="+85"/>
        <source>an invisible byte order mark (U+FEFF) inside the text, which a name or value would not keep when the script is saved; remove it</source>
        <translation>eine unsichtbare Bytereihenfolge-Markierung (U+FEFF) im Text, die ein Name oder Wert beim Speichern des Skripts nicht behielte; entfernen Sie sie</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>it is empty (expected JSON)</source>
        <translation>sie ist leer (JSON erwartet)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>operation %1 of %2</source>
        <translation>Operation %1 von %2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the operation</source>
        <translation>die Operation</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is not a JSON object</source>
        <translation>%1 ist kein JSON-Objekt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 has no &quot;technique&quot; (a non-empty string naming the technique to run)</source>
        <translation>%1 hat kein „technique“ (eine nicht leere Zeichenkette, die die auszuführende Technik nennt)</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>it is not a regular file (a pipe, a device or a folder), which is never read as an edit script</source>
        <translation>sie ist keine reguläre Datei (eine Pipe, ein Gerät oder ein Ordner) und wird nie als Bearbeitungsskript gelesen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 bytes is too large for an edit script (at most %2)</source>
        <translation>%1 Bytes sind zu groß für ein Bearbeitungsskript (höchstens %2)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>not a Kinema edit script: it has no &quot;format&quot;: &quot;%1&quot;</source>
        <translation>kein Kinema-Bearbeitungsskript: „format“: „%1“ fehlt</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a &quot;%1&quot; file is not a Kinema edit script (&quot;%2&quot;)</source>
        <translation>eine „%1“-Datei ist kein Kinema-Bearbeitungsskript („%2“)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>its &quot;version&quot; must be a whole number from 1 (this Kinema writes %1)</source>
        <translation>seine „version“ muss eine ganze Zahl ab 1 sein (dieses Kinema schreibt %1)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>it was written by a newer Kinema (edit script version %1; this one reads up to %2)</source>
        <translation>es wurde von einem neueren Kinema geschrieben (Bearbeitungsskript-Version %1; dieses liest bis Version %2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>it has no &quot;operations&quot; array</source>
        <translation>es hat kein Array „operations“</translation>
    </message>
</context>
<context>
    <name>kinema::EmbedClipDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="+173"/>
        <source>Embed Clip in Tree</source>
        <translation>Clip in Baum einbetten</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Frames:</source>
        <translation>B&amp;ilder:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PCA of the poses, 2D</source>
        <translation>PCA der Posen, 2D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PCA of the poses, 3D</source>
        <translation>PCA der Posen, 3D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path of a joint, 3D</source>
        <translation>Pfad eines Gelenks, 3D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layout:</source>
        <translation>&amp;Anordnung:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Joint:</source>
        <translation>&amp;Gelenk:</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Embed</source>
        <translation>&amp;Einbetten</translation>
    </message>
    <message numerus="yes">
        <location line="+20"/>
        <source>%n frame(s) as the node&apos;s targets, played in time by its cursor path.</source>
        <translation>
            <numerusform>%n Bild als Ziel des Knotens, zeitlich gesteuert von seinem Cursorpfad.</numerusform>
            <numerusform>%n Bilder als Ziele des Knotens, zeitlich gesteuert von seinem Cursorpfad.</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Embedding “%1”…</source>
        <translation>„%1“ wird eingebettet …</translation>
    </message>
</context>
<context>
    <name>kinema::Gesture</name>
    <message>
        <location filename="../modules/editing/gesture.cpp" line="+31"/>
        <source>&quot;gesture&quot; must be one of %1</source>
        <translation>„gesture“ muss eines von %1 sein</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&quot;cursor&quot; must be [x, y, z]</source>
        <translation>„cursor“ muss [x, y, z] sein</translation>
    </message>
</context>
<context>
    <name>kinema::IntervalBarTechnique</name>
    <message>
        <location filename="../modules/editing/builtintechniques.cpp" line="+22"/>
        <source>Drag an end of a key pose&apos;s interval bar.</source>
        <translation>Ziehen Sie ein Ende des Intervallbalkens einer Schlüsselpose.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>the key pose whose bar moves</source>
        <translation>die Schlüsselpose, deren Balken sich bewegt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;keyFrame&quot; %1 is not a key pose</source>
        <translation>„keyFrame“ %1 ist keine Schlüsselpose</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Move Interval Bar</source>
        <translation>Intervallbalken verschieben</translation>
    </message>
</context>
<context>
    <name>kinema::JointLimitsEditor</name>
    <message>
        <location filename="../modules/views/jointlimitseditor.cpp" line="+162"/>
        <source>Minimum above maximum: the range wraps through ±180°.</source>
        <translation>Minimum über Maximum: Der Bereich läuft über ±180° hinweg.</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Limit this joint</source>
        <translation>Dieses Gelenk begrenzen</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Pick a joint to see and edit its limits.</source>
        <translation>Wählen Sie ein Gelenk, um seine Grenzen zu sehen und zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Edits cannot turn this joint beyond these angles</source>
        <translation>Bearbeitungen können dieses Gelenk nicht über diese Winkel hinaus drehen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Min</source>
        <translation>Min</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max</source>
        <translation>Max</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Z</source>
        <translation>Z</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Reset to Captured Range</source>
        <translation>Auf aufgezeichneten Bereich zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The range the clip visits, widened by the margin for this joint&apos;s role</source>
        <translation>Der Bereich, den der Clip durchläuft, erweitert um den Spielraum für die Rolle dieses Gelenks</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Euler angles in %1 order</source>
        <translation>Euler-Winkel in %1-Reihenfolge</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Role: %1 · Euler angles in %2 order</source>
        <translation>Rolle: %1 · Euler-Winkel in %2-Reihenfolge</translation>
    </message>
</context>
<context>
    <name>kinema::JointLimitsTechnique</name>
    <message>
        <location filename="../modules/editing/builtintechniques.cpp" line="+21"/>
        <source>the joint whose limits change</source>
        <translation>das Gelenk, dessen Grenzen sich ändern</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;reset&quot; must be true or false</source>
        <translation>„reset“ muss true oder false sein</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;reset&quot; takes the capture&apos;s defaults; give no &quot;enabled&quot;, &quot;x&quot;, &quot;y&quot; or &quot;z&quot; with it</source>
        <translation>„reset“ übernimmt die Vorgaben der Aufnahme; geben Sie dazu kein „enabled“, „x“, „y“ oder „z“ an</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;enabled&quot; must be true or false</source>
        <translation>„enabled“ muss true oder false sein</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be [min, max] in degrees</source>
        <translation>„%1“ muss [min, max] in Grad sein</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot;[%2] = %3 is outside -180 to 180 degrees</source>
        <translation>„%1“[%2] = %3 liegt außerhalb von -180 bis 180 Grad</translation>
    </message>
</context>
<context>
    <name>kinema::JointTree</name>
    <message>
        <location filename="../modules/views/jointtree.cpp" line="+18"/>
        <source>Filter joints</source>
        <translation>Gelenke filtern</translation>
    </message>
</context>
<context>
    <name>kinema::MainMenus</name>
    <message>
        <location filename="../app/kinema/mainmenus.cpp" line="+45"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen …</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Import Clip…</source>
        <translation>Clip &amp;importieren …</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Import &amp;Pose Tree…</source>
        <translation>&amp;Posenbaum importieren …</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>New Pose &amp;Tree</source>
        <translation>Neuer P&amp;osenbaum</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;As…</source>
        <translation>Speichern &amp;unter …</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export Clip…</source>
        <translation>Clip &amp;exportieren …</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+8"/>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+8"/>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>&amp;Undo %1</source>
        <translation>&amp;Rückgängig: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo %1</source>
        <translation>&amp;Wiederholen: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Save Edit &amp;Script…</source>
        <translation>Bearbeitungs&amp;skript speichern …</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Pose &amp;Tree</source>
        <translation>&amp;Posenbaum</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Embed Clip in Tree…</source>
        <translation>Clip in Baum &amp;einbetten …</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Build &amp;Spatial Keyframes…</source>
        <translation>&amp;Räumliche Schlüsselbilder erstellen …</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Open or import a clip first: the node is built from its file.</source>
        <translation>Öffnen oder importieren Sie zuerst einen Clip: Der Knoten wird aus seiner Datei erstellt.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Reset Layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Window</source>
        <translation>&amp;Fenster</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;New Window</source>
        <translation>&amp;Neues Fenster</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+N</source>
        <translation>Ctrl+Shift+N</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Close Window</source>
        <translation>Fenster &amp;schließen</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Plugins…</source>
        <translation>&amp;Plugins …</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;About Kinema</source>
        <translation>&amp;Über Kinema</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No Recent Files</source>
        <translation>Keine zuletzt geöffneten Dateien</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Clear List</source>
        <translation>Liste &amp;leeren</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>About Kinema</source>
        <translation>Über Kinema</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;Kinema %1&lt;/h3&gt;&lt;p&gt;A suite for editing motion capture: key poses on a 3D timeline, edits that propagate to similar poses, and curves for every joint.&lt;/p&gt;&lt;p&gt;Built with Qt %2 and OpenSceneGraph.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kinema %1&lt;/h3&gt;&lt;p&gt;Eine Suite zur Bearbeitung von Motion-Capture-Daten: Schlüsselposen auf einer 3D-Zeitleiste, Bearbeitungen, die sich auf ähnliche Posen übertragen, und Kurven für jedes Gelenk.&lt;/p&gt;&lt;p&gt;Erstellt mit Qt %2 und OpenSceneGraph.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>kinema::MainWindow</name>
    <message>
        <location filename="../app/kinema/mainwindow.cpp" line="+151"/>
        <source>Untitled</source>
        <translation>Unbenannt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1[*] (window %2)</source>
        <translation>%1[*] (Fenster %2)</translation>
    </message>
</context>
<context>
    <name>kinema::MoveTargetCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="+196"/>
        <source>Move Target %1 of &quot;%2&quot;</source>
        <translation>Ziel %1 von „%2“ verschieben</translation>
    </message>
</context>
<context>
    <name>kinema::ParameterReader</name>
    <message>
        <location filename="../modules/editing/parameterreader.cpp" line="+60"/>
        <source>there is no clip %1 in the document</source>
        <translation>im Dokument gibt es keinen Clip %1</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>unknown parameter &quot;%1&quot; (did you mean %2? known: %3)</source>
        <translation>unbekannter Parameter „%1“ (meinten Sie %2? bekannt: %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>unknown parameter &quot;%1&quot; (known: %2)</source>
        <translation>unbekannter Parameter „%1“ (bekannt: %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;technique&quot; is &quot;%1&quot;, not &quot;%2&quot;</source>
        <translation>„technique“ ist „%1“, nicht „%2“</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>clip &quot;%1&quot; has no frames</source>
        <translation>Clip „%1“ hat keine Bilder</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>&quot;%1&quot; is missing</source>
        <translation>„%1“ fehlt</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&quot;%1&quot; (%2) is missing</source>
        <translation>„%1“ (%2) fehlt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 must be a number</source>
        <translation>%1 muss eine Zahl sein</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 must be a finite number</source>
        <translation>%1 muss eine endliche Zahl sein</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 must be a whole frame number, not %2</source>
        <translation>%1 muss eine ganze Bildnummer sein, nicht %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is frame %2, outside the clip (frames 0 to %3)</source>
        <translation>%1 ist Bild %2 und liegt außerhalb des Clips (Bilder 0 bis %3)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 must be an array of frame numbers</source>
        <translation>%1 muss ein Array von Bildnummern sein</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1[%2]</source>
        <translation>%1[%2]</translation>
    </message>
    <message>
        <location line="+20"/>
        <location line="+219"/>
        <source>&quot;%1&quot; %2 is outside %3 to %4</source>
        <translation>„%1“ %2 liegt außerhalb von %3 bis %4</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>&quot;%1&quot; %2 is not a correlation (it must lie in -1 to 1)</source>
        <translation>„%1“ %2 ist keine Korrelation (muss zwischen -1 und 1 liegen)</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>the first and last frame, [first, last]</source>
        <translation>das erste und letzte Bild, [first, last]</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;%1&quot; must be [first, last] or {&quot;first&quot;: F, &quot;last&quot;: L}</source>
        <translation>„%1“ muss [first, last] oder {&quot;first&quot;: F, &quot;last&quot;: L} sein</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot; first</source>
        <translation>„%1“ first</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; last</source>
        <translation>„%1“ last</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; ends at frame %2, before it begins (%3)</source>
        <translation>„%1“ endet bei Bild %2, bevor es beginnt (%3)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>a joint name</source>
        <translation>ein Gelenkname</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot; must be a joint name</source>
        <translation>„%1“ muss ein Gelenkname sein</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot;: this operation acts on no clip, so it has no joints</source>
        <translation>„%1“: Diese Operation wirkt auf keinen Clip und hat daher keine Gelenke</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unknown joint &quot;%1&quot; (did you mean %2?)</source>
        <translation>unbekanntes Gelenk „%1“ (meinten Sie %2?)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>unknown joint &quot;%1&quot; (this skeleton&apos;s joints: %2)</source>
        <translation>unbekanntes Gelenk „%1“ (Gelenke dieses Skeletts: %2)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>a body part</source>
        <translation>ein Körperteil</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; must be the name of a body part</source>
        <translation>„%1“ muss der Name eines Körperteils sein</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>unknown body part &quot;%1&quot; (the parts: %2)</source>
        <translation>unbekannter Körperteil „%1“ (die Teile: %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown body part &quot;%1&quot; (did you mean %2?)</source>
        <translation>unbekannter Körperteil „%1“ (meinten Sie %2?)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>give either &quot;%1&quot; or &quot;%2&quot;, not both</source>
        <translation>geben Sie entweder „%1“ oder „%2“ an, nicht beides</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the offset is missing: give &quot;%1&quot; [x, y, z] in degrees or &quot;%2&quot; [w, x, y, z]</source>
        <translation>der Versatz fehlt: Geben Sie „%1“ [x, y, z] in Grad oder „%2“ [w, x, y, z] an</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; belongs to &quot;%2&quot;; a &quot;%3&quot; has none</source>
        <translation>„%1“ gehört zu „%2“; ein „%3“ hat keine</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be an array of 3 angles in degrees [x, y, z]</source>
        <translation>„%1“ muss ein Array aus 3 Winkeln in Grad sein [x, y, z]</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be an array of 4 numbers [w, x, y, z]</source>
        <translation>„%1“ muss ein Array aus 4 Zahlen sein [w, x, y, z]</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot; must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX</source>
        <translation>„%1“ muss XYZ, XZY, YXZ, YZX, ZXY oder ZYX sein</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;%1&quot;[%2] = %3 degrees is not a sensible angle</source>
        <translation>„%1“[%2] = %3 Grad ist kein sinnvoller Winkel</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&quot;%1&quot; must have a length other than 0</source>
        <translation>„%1“ muss eine Länge ungleich 0 haben</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>a clip&apos;s id, file or name</source>
        <translation>die Nummer, Datei oder der Name eines Clips</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;%1&quot; is %2, which is not a clip of the document (its clips: %3)</source>
        <translation>„%1“ ist %2, kein Clip des Dokuments (seine Clips: %3)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be a clip&apos;s id, file or name</source>
        <translation>„%1“ muss die Nummer, Datei oder der Name eines Clips sein</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>no clip of the document is &quot;%1&quot; (its clips: %2)</source>
        <translation>kein Clip des Dokuments ist „%1“ (seine Clips: %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no clip of the document is &quot;%1&quot; (did you mean %2?)</source>
        <translation>kein Clip des Dokuments ist „%1“ (meinten Sie %2?)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&quot;%1&quot; must be a whole number from 0 to 2^53</source>
        <translation>„%1“ muss eine ganze Zahl von 0 bis 2^53 sein</translation>
    </message>
</context>
<context>
    <name>kinema::PluginDialog</name>
    <message>
        <location filename="../app/kinema/plugindialog.cpp" line="+33"/>
        <source>Plugins</source>
        <translation>Plugins</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Category</source>
        <translation>Kategorie</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>File</source>
        <translation>Datei</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Loaded (%n)</source>
        <translation>
            <numerusform>Geladen (%n)</numerusform>
            <numerusform>Geladen (%n)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Loaded</source>
        <translation>Geladen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>built in</source>
        <translation>eingebaut</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Id: %1, interface version %2</source>
        <translation>ID: %1, Schnittstellenversion %2</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Refused (%n)</source>
        <translation>
            <numerusform>Abgelehnt (%n)</numerusform>
            <numerusform>Abgelehnt (%n)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refused: %1</source>
        <translation>Abgelehnt: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Kinema looks for plugins in its own plugin folder, in the folders listed in KINEMA_PLUGIN_PATH and in the plugins folder of your data folder.</source>
        <translation>Kinema sucht Plugins im eigenen Plugin-Ordner, in den Ordnern aus KINEMA_PLUGIN_PATH und im Ordner „plugins“ Ihres Datenordners.</translation>
    </message>
</context>
<context>
    <name>kinema::PoseEditorView</name>
    <message>
        <location filename="../modules/views/intern/poseeditorpanel.cpp" line="+59"/>
        <source>Frame</source>
        <translation>Einpassen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the figure in the view (F); the view follows the figure again</source>
        <translation>Die Figur in die Ansicht einpassen (F); die Ansicht folgt der Figur wieder</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reset View</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the three-quarter front view, framed</source>
        <translation>Zurück zur Dreiviertel-Vorderansicht, eingepasst</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Rotation</source>
        <translation>Rotation</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Joint Limits</source>
        <translation>Gelenkgrenzen</translation>
    </message>
    <message>
        <location filename="../modules/views/poseeditorview.cpp" line="+97"/>
        <source>The pose tree blends this pose from the node&apos;s targets: move or re-pose them in the Control Space. Choose a clip, key pose or joint to edit a clip again.</source>
        <translation>Der Posenbaum blendet diese Pose aus den Zielen des Knotens: Verschieben Sie sie im Steuerraum oder ersetzen Sie dort ihre Posen. Wählen Sie einen Clip, eine Schlüsselpose oder ein Gelenk, um wieder einen Clip zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No clip to edit.</source>
        <translation>Kein Clip zum Bearbeiten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rotating joints needs the pose propagation plugin, which is not loaded.</source>
        <translation>Zum Drehen von Gelenken wird das Plugin „Posenübertragung“ benötigt, das nicht geladen ist.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>This is the current frame, read-only: choose a key pose on the timeline to edit it.</source>
        <translation>Dies ist das aktuelle Bild, schreibgeschützt: Wählen Sie auf der Zeitleiste eine Schlüsselpose, um sie zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click a joint of the figure to edit it.</source>
        <translation>Klicken Sie auf ein Gelenk der Figur, um es zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>No clip</source>
        <translation>Kein Clip</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Key pose at frame %1</source>
        <translation>Schlüsselpose bei Bild %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame %1 (read-only)</source>
        <translation>Bild %1 (schreibgeschützt)</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/poseeditornode.cpp" line="+226"/>
        <source>Pose of node “%1” (read-only): the pose tree blends it; edit its targets in the Control Space</source>
        <translation>Pose von Knoten „%1“ (schreibgeschützt): Der Posenbaum blendet sie; bearbeiten Sie ihre Ziele im Steuerraum</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../modules/views/poseeditorview.cpp" line="+4"/>
        <source>Joint: %1 (%2 order)</source>
        <translation>Gelenk: %1 (%2-Reihenfolge)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../modules/views/poseeditorview.cpp" line="+4"/>
        <source>No joint picked</source>
        <translation>Kein Gelenk ausgewählt</translation>
    </message>
    <message>
        <location filename="../modules/views/poseeditorview.cpp" line="+167"/>
        <source>Limit of the %1 angle</source>
        <translation>Grenze des %1-Winkels</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no limit</source>
        <translation>keine Grenze</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This joint has no rotation limit</source>
        <translation>Dieses Gelenk hat keine Rotationsgrenze</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Local Euler angle; type a value to turn the joint</source>
        <translation>Lokaler Euler-Winkel; geben Sie einen Wert ein, um das Gelenk zu drehen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Drag a ring to turn the joint about its axis; shaded arcs lie beyond its limits. Left drag orbits, middle drag pans, the wheel zooms, F frames.</source>
        <translation>Ziehen Sie an einem Ring, um das Gelenk um dessen Achse zu drehen; schattierte Bögen liegen jenseits seiner Grenzen. Linke Maustaste: kreisen, mittlere Maustaste: verschieben, Mausrad: zoomen, F: einpassen.</translation>
    </message>
</context>
<context>
    <name>kinema::PosePropagationPanel</name>
    <message>
        <location filename="../plugins/pose-propagation/posepropagationpanel.cpp" line="+37"/>
        <source>Chosen key pose:</source>
        <translation>Gewählte Schlüsselpose:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Joint:</source>
        <translation>Gelenk:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Key poses whose pose features correlate with the chosen one at least this much are selected with it</source>
        <translation>Schlüsselposen, deren Posenmerkmale mindestens so stark mit der gewählten korrelieren, werden mit ihr ausgewählt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Similarity threshold:</source>
        <translation>Ähnlichkeitsschwelle:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Edits propagate to these key poses:</source>
        <translation>Bearbeitungen werden auf diese Schlüsselposen übertragen:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>A key pose to add to the set</source>
        <translation>Eine Schlüsselpose, die zur Auswahl hinzugefügt wird</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add</source>
        <translation>Hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Open or import a clip to edit its poses.</source>
        <translation>Öffnen oder importieren Sie einen Clip, um seine Posen zu bearbeiten.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No key pose chosen. Click a key pose on the timeline; similar key poses are selected with it, and rotating a joint in the pose editor changes them all.</source>
        <translation>Keine Schlüsselpose gewählt. Klicken Sie auf der Zeitleiste auf eine Schlüsselpose; ähnliche Schlüsselposen werden mit ausgewählt, und das Drehen eines Gelenks im Pose-Editor ändert sie alle.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pick a joint in the pose editor to rotate it.</source>
        <translation>Wählen Sie im Pose-Editor ein Gelenk, um es zu drehen.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rotate the joint in the pose editor: the offset applies at every key pose listed below.</source>
        <translation>Drehen Sie das Gelenk im Pose-Editor: Der Versatz gilt für jede unten aufgeführte Schlüsselpose.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>frame %1</source>
        <translation>Bild %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <comment>no key pose chosen</comment>
        <translation>keine</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <comment>no joint picked</comment>
        <translation>keines</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Frame %1 (chosen)</source>
        <translation>Bild %1 (gewählt)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+15"/>
        <source>Frame %1</source>
        <translation>Bild %1</translation>
    </message>
</context>
<context>
    <name>kinema::PosePropagationPlugin</name>
    <message>
        <location filename="../plugins/pose-propagation/posepropagationplugin.cpp" line="+9"/>
        <source>Pose Propagation</source>
        <translation>Posenübertragung</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeFiles</name>
    <message>
        <location filename="../app/kinema/treefiles.cpp" line="+73"/>
        <source>Pose Tree Changed on Disk</source>
        <translation>Posenbaum auf dem Datenträger geändert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1” was changed by someone else. Reload the subtree “%2” from it?</source>
        <translation>„%1“ wurde von jemand anderem geändert. Den Teilbaum „%2“ daraus neu laden?</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Your unsaved edits elsewhere in the tree are kept; reloading can be undone.</source>
        <translation>Ihre nicht gespeicherten Bearbeitungen an anderen Stellen des Baums bleiben erhalten; das Neuladen lässt sich rückgängig machen.</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+18"/>
        <source>Reload Subtree</source>
        <translation>Teilbaum neu laden</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>Could not read “%1”.</source>
        <translation>„%1“ konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tree was left as it was.</source>
        <translation>Der Baum blieb unverändert.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Reload “%1”</source>
        <translation>„%1“ neu laden</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Pose trees (*.kptree.json)</source>
        <translation>Posenbäume (*.kptree.json)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Reading “%1”…</source>
        <translation>„%1“ wird gelesen …</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Open Pose Tree</source>
        <translation>Posenbaum öffnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not open “%1”.</source>
        <translation>„%1“ konnte nicht geöffnet werden.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Import Pose Tree “%1”</source>
        <translation>Posenbaum „%1“ importieren</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Import Pose Tree</source>
        <translation>Posenbaum importieren</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>New Pose Tree</source>
        <translation>Neuer Posenbaum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A pose tree takes its skeleton from a clip; open or import one first.</source>
        <translation>Ein Posenbaum übernimmt sein Skelett von einem Clip; öffnen oder importieren Sie zuerst einen.</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%1 poses</source>
        <translation>Posen von %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>root</source>
        <translation>Wurzel</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Save Pose Tree As</source>
        <translation>Posenbaum speichern unter</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Save Pose Tree</source>
        <translation>Posenbaum speichern</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save “%1”.</source>
        <translation>„%1“ konnte nicht gespeichert werden.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>None of the tree&apos;s files were changed.</source>
        <translation>Keine Datei des Baums wurde geändert.</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeGraphView</name>
    <message numerus="yes">
        <location filename="../modules/views/intern/posetreegraphitems.cpp" line="+106"/>
        <source>%1D · %n target(s)</source>
        <translation>
            <numerusform>%1D · %n Ziel</numerusform>
            <numerusform>%1D · %n Ziele</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>embedded clip</source>
        <translation>eingebetteter Clip</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>read-only</source>
        <translation>schreibgeschützt</translation>
    </message>
    <message>
        <location filename="../modules/views/posetreegraphview.cpp" line="+366"/>
        <source>node %1</source>
        <translation>Knoten %1</translation>
    </message>
    <message numerus="yes">
        <location line="+22"/>
        <source>Delete %n Node(s)</source>
        <translation>
            <numerusform>%n Knoten löschen</numerusform>
            <numerusform>%n Knoten löschen</numerusform>
        </translation>
    </message>
    <message>
        <location line="+265"/>
        <source>Add 2D Child</source>
        <translation>2D-Kindknoten hinzufügen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add 2D Root</source>
        <translation>2D-Wurzel hinzufügen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add 3D Child</source>
        <translation>3D-Kindknoten hinzufügen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add 3D Root</source>
        <translation>3D-Wurzel hinzufügen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rename</source>
        <translation>Umbenennen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Split by Similar Poses…</source>
        <translation>Nach ähnlichen Posen teilen …</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Split Node</source>
        <translation>Knoten teilen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Child nodes:</source>
        <translation>Kindknoten:</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Expand</source>
        <translation>Aufklappen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Collapse</source>
        <translation>Zuklappen</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete with Subtree</source>
        <translation>Mit Teilbaum löschen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Auto Layout</source>
        <translation>Automatisch anordnen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame All</source>
        <translation>Alles einpassen</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeTechnique</name>
    <message>
        <location filename="../modules/editing/intern/treeactions.cpp" line="+35"/>
        <source>&quot;parent&quot; is missing: the tree has a root (node %1) already</source>
        <translation>„parent“ fehlt: Der Baum hat bereits eine Wurzel (Knoten %1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Node &quot;%1&quot;</source>
        <translation>Knoten „%1“ hinzufügen</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Delete Node &quot;%1&quot;</source>
        <translation>Knoten „%1“ löschen</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Rename Node &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>Knoten „%1“ in „%2“ umbenennen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Move Node &quot;%1&quot; under &quot;%2&quot;</source>
        <translation>Knoten „%1“ unter „%2“ verschieben</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Make Node &quot;%1&quot; %2D</source>
        <translation>Knoten „%1“ auf %2D umstellen</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;joints&quot; must be an array of joint names (empty: every joint)</source>
        <translation>„joints“ muss ein Array von Gelenknamen sein (leer: alle Gelenke)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;joints&quot;: unknown joint &quot;%1&quot;</source>
        <translation>„joints“: unbekanntes Gelenk „%1“</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;joints&quot;: unknown joint &quot;%1&quot; (did you mean %2?)</source>
        <translation>„joints“: unbekanntes Gelenk „%1“ (meinten Sie %2?)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Set Joints of &quot;%1&quot;</source>
        <translation>Gelenke von „%1“ festlegen</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>a target has either &quot;pose&quot; or &quot;child&quot;, not both</source>
        <translation>ein Ziel hat entweder „pose“ oder „child“, nicht beides</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Add Target to &quot;%1&quot;</source>
        <translation>Ziel zu „%1“ hinzufügen</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Re-pose Target %1 of &quot;%2&quot;</source>
        <translation>Pose von Ziel %1 in „%2“ ersetzen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Delete Target %1 of &quot;%2&quot;</source>
        <translation>Ziel %1 von „%2“ löschen</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&quot;others&quot; must be &quot;fixed&quot; or &quot;lamp&quot;, not &quot;%1&quot;</source>
        <translation>„others“ muss „fixed“ oder „lamp“ sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Move Target %1 of &quot;%2&quot; (LAMP)</source>
        <translation>Ziel %1 von „%2“ verschieben (LAMP)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Split &quot;%1&quot; in %2</source>
        <translation>„%1“ in %2 teilen</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Cursor Key at %1 s in &quot;%2&quot;</source>
        <translation>Cursor-Schlüsselpunkt bei %1 s in „%2“ setzen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;time&quot;: node %1&apos;s cursor has no key at %2 s</source>
        <translation>„time“: Der Cursor von Knoten %1 hat bei %2 s keinen Schlüsselpunkt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Delete Cursor Key at %1 s in &quot;%2&quot;</source>
        <translation>Cursor-Schlüsselpunkt bei %1 s in „%2“ löschen</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&quot;%1&quot; must be an array of rows of %2 numbers</source>
        <translation>„%1“ muss ein Array von Zeilen aus je %2 Zahlen sein</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot;[%2] must be an array of %3 numbers</source>
        <translation>„%1“[%2] muss ein Array aus %3 Zahlen sein</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot;[%2][%3] %4 is outside -%5 to %5</source>
        <translation>„%1“[%2][%3] %4 liegt außerhalb von -%5 bis %5</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;[%2]: times must increase</source>
        <translation>„%1“[%2]: Die Zeiten müssen ansteigen</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&quot;keys&quot;: times must not be negative</source>
        <translation>„keys“: Die Zeiten dürfen nicht negativ sein</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Record Cursor Path of &quot;%1&quot;</source>
        <translation>Cursorpfad von „%1“ aufzeichnen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&quot;timing&quot;: both play and path times must increase</source>
        <translation>„timing“: Sowohl die Wiedergabe- als auch die Pfadzeiten müssen ansteigen</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Re-time Cursor of &quot;%1&quot;</source>
        <translation>Cursor-Timing von „%1“ ändern</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&quot;layout&quot;: the clip has no joint &quot;%1&quot;</source>
        <translation>„layout“: Der Clip hat kein Gelenk „%1“</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;layout&quot; must be pca2, pca3 or joint:NAME, not &quot;%1&quot;</source>
        <translation>„layout“ muss pca2, pca3 oder joint:NAME sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Embed Clip</source>
        <translation>Clip einbetten</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&quot;keys&quot; must be simplify, features or cluster, not &quot;%1&quot;</source>
        <translation>„keys“ muss simplify, features oder cluster sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;layout&quot; must be spiral, projection or line, not &quot;%1&quot;</source>
        <translation>„layout“ muss spiral, projection oder line sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;projection&quot; must be force, mds, lamp or pca, not &quot;%1&quot;</source>
        <translation>„projection“ muss force, mds, lamp oder pca sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;projection&quot; places the keys of the projection layout only, not of &quot;%1&quot;</source>
        <translation>„projection“ platziert nur die Schlüssel der Anordnung projection, nicht die von „%1“</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;metric&quot; must be positional or rotational, not &quot;%1&quot;</source>
        <translation>„metric“ muss positional oder rotational sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&quot;inBetween&quot; must be fitted, segment or lamp, not &quot;%1&quot;</source>
        <translation>„inBetween“ muss fitted, segment oder lamp sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Build Spatial Keyframes</source>
        <translation>Räumliche Schlüsselbilder erstellen</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;mode&quot; must be interpolate or displace, not &quot;%1&quot;</source>
        <translation>„mode“ muss interpolate oder displace sein, nicht „%1“</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;from&quot; &lt; &quot;to&quot; and &quot;frame&quot; between them, not %1, %2, %3</source>
        <translation>„from“ &lt; „to“ und „frame“ dazwischen, nicht %1, %2, %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Edit Motion of &quot;%1&quot; (branch &quot;%2&quot;)</source>
        <translation>Bewegung von „%1“ bearbeiten (Zweig „%2“)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Blend Branches of &quot;%1&quot;</source>
        <translation>Zweige von „%1“ überblenden</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Delete Branch &quot;%1&quot; of &quot;%2&quot;</source>
        <translation>Zweig „%1“ von „%2“ löschen</translation>
    </message>
    <message>
        <location filename="../modules/editing/posetreetechnique.cpp" line="+50"/>
        <source>&quot;%1&quot; (a node id or name) is missing</source>
        <translation>„%1“ (eine Knotennummer oder ein Knotenname) fehlt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot;: the tree has no node %2</source>
        <translation>„%1“: Der Baum hat keinen Knoten %2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&quot;%1&quot;: the tree has no node named &quot;%2&quot;</source>
        <translation>„%1“: Der Baum hat keinen Knoten namens „%2“</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot;: the tree has no node named &quot;%2&quot; (did you mean %3?)</source>
        <translation>„%1“: Der Baum hat keinen Knoten namens „%2“ (meinten Sie %3?)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;: %2 nodes are named &quot;%3&quot; (ids %4); name it by its id</source>
        <translation>„%1“: %2 Knoten heißen „%3“ (Nummern %4); geben Sie den Knoten mit seiner Nummer an</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot; must be a node id (a number) or a node name (a string)</source>
        <translation>„%1“ muss eine Knotennummer (eine Zahl) oder ein Knotenname (eine Zeichenkette) sein</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>node %1 (&quot;%2&quot;) lives in %3, which cannot be written (a subtree someone else owns); its edits are refused</source>
        <translation>Knoten %1 („%2“) liegt in %3, das nicht geschrieben werden kann (ein Teilbaum, der jemand anderem gehört); seine Bearbeitungen werden abgelehnt</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&quot;%1&quot;: node %2 has no targets</source>
        <translation>„%1“: Knoten %2 hat keine Ziele</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+57"/>
        <source>&quot;%1&quot; is missing</source>
        <translation>„%1“ fehlt</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>&quot;%1&quot; must be a whole number from %2 to %3, not %4</source>
        <translation>„%1“ muss eine ganze Zahl von %2 bis %3 sein, nicht %4</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a position) is missing</source>
        <translation>„%1“ (eine Position) fehlt</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; must be an array of %2 numbers, this node&apos;s %2D position</source>
        <translation>„%1“ muss ein Array aus %2 Zahlen sein, die %2D-Position dieses Knotens</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;[%2] %3 is beyond the %4 a pose tree&apos;s positions may reach</source>
        <translation>„%1“[%2] %3 überschreitet %4, den Betrag, den die Positionen eines Posenbaums höchstens erreichen dürfen</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&quot;%1&quot; must be a string</source>
        <translation>„%1“ muss eine Zeichenkette sein</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a time in seconds) is missing</source>
        <translation>„%1“ (eine Zeit in Sekunden) fehlt</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot; must be a time from 0 to %2 seconds, not %3</source>
        <translation>„%1“ muss eine Zeit von 0 bis %2 Sekunden sein, nicht %3</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a clip file) is missing</source>
        <translation>„%1“ (eine Clipdatei) fehlt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be the path of a clip file</source>
        <translation>„%1“ muss der Pfad einer Clipdatei sein</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot;: there is no clip file %2</source>
        <translation>„%1“: Es gibt keine Clipdatei %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot;: %2 is not a regular file (a pipe, a device or a folder)</source>
        <translation>„%1“: %2 ist keine reguläre Datei (eine Pipe, ein Gerät oder ein Ordner)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+26"/>
        <location line="+9"/>
        <source>&quot;%1&quot;: %2</source>
        <translation>„%1“: %2</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>&quot;%1&quot; (a pose) is missing</source>
        <translation>„%1“ (eine Pose) fehlt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be {&quot;clip&quot;: PATH, &quot;frame&quot;: F} or {&quot;rotations&quot;: [...], &quot;translations&quot;: [...]}</source>
        <translation>„%1“ muss {&quot;clip&quot;: PATH, &quot;frame&quot;: F} oder {&quot;rotations&quot;: [...], &quot;translations&quot;: [...]} sein</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>&quot;%1&quot;: unknown key &quot;%2&quot; (a pose is {&quot;clip&quot;, &quot;frame&quot;} or {&quot;rotations&quot;, &quot;translations&quot;})</source>
        <translation>„%1“: unbekannter Schlüssel „%2“ (eine Pose ist {&quot;clip&quot;, &quot;frame&quot;} oder {&quot;rotations&quot;, &quot;translations&quot;})</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot; must hold %2 rotations and %3 translations, this tree&apos;s joint layout, not %4 and %5</source>
        <translation>„%1“ muss %2 Rotationen und %3 Verschiebungen enthalten, wie es der Gelenkaufbau dieses Baums vorgibt, nicht %4 und %5</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 must be an array of %2 numbers</source>
        <translation>%1 muss ein Array aus %2 Zahlen sein</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1[%2] %3 is outside -%4 to %4</source>
        <translation>%1[%2] %3 liegt außerhalb von -%4 bis %4</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot;.rotations[%2] must have a length other than 0</source>
        <translation>„%1“.rotations[%2] muss eine Länge ungleich 0 haben</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>&quot;action&quot; (one of %1) is missing</source>
        <translation>„action“ (eine von %1) fehlt</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>unknown action &quot;%1&quot; (the actions: %2)</source>
        <translation>unbekannte Aktion „%1“ (die Aktionen: %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown action &quot;%1&quot; (did you mean %2?)</source>
        <translation>unbekannte Aktion „%1“ (meinten Sie %2?)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>the document holds no pose tree</source>
        <translation>das Dokument enthält keinen Posenbaum</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the document holds %1 pose trees; &quot;tree&quot; names one (by id or name)</source>
        <translation>das Dokument enthält %1 Posenbäume; „tree“ wählt einen aus (über Nummer oder Name)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;tree&quot;: the document has no pose tree %1</source>
        <translation>„tree“: Das Dokument hat keinen Posenbaum %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the edit changed nothing</source>
        <translation>die Bearbeitung hat nichts geändert</translation>
    </message>
    <message>
        <location filename="../modules/editing/intern/treebake.cpp" line="+26"/>
        <source>&quot;branch&quot;: node &quot;%1&quot; has no branch &quot;%2&quot;</source>
        <translation>„branch“: Knoten „%1“ hat keinen Zweig „%2“</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;branch&quot;: node &quot;%1&quot; has no branch &quot;%2&quot; (did you mean %3?)</source>
        <translation>„branch“: Knoten „%1“ hat keinen Zweig „%2“ (meinten Sie %3?)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;name&quot; must not be empty</source>
        <translation>„name“ darf nicht leer sein</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>node &quot;%1&quot; has no cursor path to bake: record or embed one first</source>
        <translation>Knoten „%1“ hat keinen Cursorpfad zum Backen: Zeichnen Sie zuerst einen auf oder betten Sie einen ein</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>branch &quot;%1&quot; of node &quot;%2&quot; has no path to bake</source>
        <translation>Zweig „%1“ von Knoten „%2“ hat keinen Pfad zum Backen</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the path of node &quot;%1&quot; spans more than %2 frames at %3 s per frame</source>
        <translation>der Pfad von Knoten „%1“ umfasst bei %3 s pro Bild mehr als %2 Bilder</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Bake &quot;%1&quot; to Clip &quot;%2&quot;</source>
        <translation>„%1“ in Clip „%2“ backen</translation>
    </message>
</context>
<context>
    <name>kinema::ProjectFile</name>
    <message>
        <location filename="../modules/document/projectfile.cpp" line="+64"/>
        <source>expected three numbers</source>
        <translation>drei Zahlen erwartet</translation>
    </message>
    <message>
        <location line="+154"/>
        <source>more than six channels</source>
        <translation>mehr als sechs Kanäle</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown channel &quot;%1&quot;</source>
        <translation>unbekannter Kanal „%1“</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>unknown rotation order &quot;%1&quot;</source>
        <translation>unbekannte Rotationsreihenfolge „%1“</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 does not match the channels</source>
        <translation>%1 passt nicht zu den Kanälen</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>unknown joint role</source>
        <translation>unbekannte Gelenkrolle</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>unknown key pose method &quot;%1&quot;</source>
        <translation>unbekannte Methode für Schlüsselposen „%1“</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>unknown key pose target &quot;%1&quot;</source>
        <translation>unbekanntes Ziel für Schlüsselposen „%1“</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>more key frames than frames</source>
        <translation>mehr Schlüsselbilder als Bilder</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>key frames are not sorted and unique</source>
        <translation>die Schlüsselbilder sind nicht sortiert und eindeutig</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>expected [frame, before, after]</source>
        <translation>[Bild, davor, danach] erwartet</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>a second interval bar for frame %1</source>
        <translation>ein zweiter Intervallbalken für Bild %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 joint limits for %2 joints</source>
        <translation>%1 Gelenkgrenzen für %2 Gelenke</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected [enabled, min x, max x, min y, max y, min z, max z]</source>
        <translation>[aktiv, min x, max x, min y, max y, min z, max z] erwartet</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>must be positive</source>
        <translation>muss positiv sein</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>frames without joints</source>
        <translation>Bilder ohne Gelenke</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bytes, but %2 frames of %3 joints need %4</source>
        <translation>%1 Bytes, aber %2 Bilder mit %3 Gelenken brauchen %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 bytes, but %2 frames of %3 translated joints need %4</source>
        <translation>%1 Bytes, aber %2 Bilder mit %3 verschobenen Gelenken brauchen %4</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>frame %1, joint %2: not a unit quaternion (length %3)</source>
        <translation>Bild %1, Gelenk %2: kein Einheitsquaternion (Länge %3)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>frame %1: not a finite translation</source>
        <translation>Bild %1: keine endliche Verschiebung</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>must be 1 or -1</source>
        <translation>muss 1 oder -1 sein</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>expected [path, text]</source>
        <translation>[Pfad, Text] erwartet</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>the project</source>
        <translation>das Projekt</translation>
    </message>
    <message>
        <location line="+43"/>
        <location line="+4"/>
        <location line="+5"/>
        <source>Could not write %1: %2</source>
        <translation>%1 konnte nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 is not a Kinema project or is damaged: %2 (at byte %3)</source>
        <translation>%1 ist kein Kinema-Projekt oder beschädigt: %2 (bei Byte %3)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is damaged: unexpected data after byte %2.</source>
        <translation>%1 ist beschädigt: unerwartete Daten nach Byte %2.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is not a Kinema project.</source>
        <translation>%1 ist kein Kinema-Projekt.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is damaged: its format version is missing or invalid.</source>
        <translation>%1 ist beschädigt: Die Formatversion fehlt oder ist ungültig.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 was written by a newer Kinema (project format version %2); this version reads version %3 and older.</source>
        <translation>%1 wurde von einem neueren Kinema geschrieben (Projektformat-Version %2); diese Version liest Version %3 und älter.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 is damaged: %2: %3</source>
        <translation>%1 ist beschädigt: %2: %3</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Could not open %1: %2</source>
        <translation>%1 konnte nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is too large to be a Kinema project.</source>
        <translation>%1 ist zu groß für ein Kinema-Projekt.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Could not read %1: %2</source>
        <translation>%1 konnte nicht gelesen werden: %2</translation>
    </message>
    <message>
        <location filename="../modules/document/intern/cborfields.h" line="+44"/>
        <source>missing</source>
        <translation>fehlt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a map</source>
        <translation>Map erwartet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected an array</source>
        <translation>Array erwartet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a byte string</source>
        <translation>Byte-String erwartet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a text string</source>
        <translation>Textstring erwartet</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected true or false</source>
        <translation>true oder false erwartet</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>expected a number</source>
        <translation>Zahl erwartet</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not a finite number</source>
        <translation>keine endliche Zahl</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected an integer</source>
        <translation>ganze Zahl erwartet</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is out of range [%2, %3]</source>
        <translation>%1 liegt außerhalb des Bereichs [%2, %3]</translation>
    </message>
</context>
<context>
    <name>kinema::RecentFiles</name>
    <message>
        <location filename="../app/kinema/recentfiles.cpp" line="+99"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
</context>
<context>
    <name>kinema::RemoveClipCommand</name>
    <message>
        <location filename="../modules/document/documentcommand.cpp" line="+32"/>
        <source>Remove Clip &quot;%1&quot;</source>
        <translation>Clip „%1“ entfernen</translation>
    </message>
</context>
<context>
    <name>kinema::RemoveTreeCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="-175"/>
        <source>Remove Pose Tree &quot;%1&quot;</source>
        <translation>Posenbaum „%1“ entfernen</translation>
    </message>
</context>
<context>
    <name>kinema::SetJointLimitsCommand</name>
    <message>
        <location filename="../modules/document/documentcommand.cpp" line="+54"/>
        <source>Edit Joint Limits</source>
        <translation>Gelenkgrenzen bearbeiten</translation>
    </message>
</context>
<context>
    <name>kinema::SpatialKeyframesDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="+11"/>
        <source>Build Spatial Keyframes</source>
        <translation>Räumliche Schlüsselbilder erstellen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simplify (least rebuild error)</source>
        <translation>Vereinfachen (geringster Rekonstruktionsfehler)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Features (turning points of the pose)</source>
        <translation>Merkmale (Wendepunkte der Pose)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cluster (a key per group of like poses)</source>
        <translation>Cluster (ein Schlüssel je Gruppe ähnlicher Posen)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Key poses:</source>
        <translation>&amp;Schlüsselposen:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> % of the frames</source>
        <translation> % der Bilder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Ratio:</source>
        <translation>An&amp;teil:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Spiral (capture order, neighbours in time stay close)</source>
        <translation>Spirale (Aufnahmereihenfolge, zeitliche Nachbarn bleiben nah beieinander)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projection of the key poses</source>
        <translation>Projektion der Schlüsselposen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time line</source>
        <translation>Zeitachse</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layout:</source>
        <translation>&amp;Anordnung:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Force-directed</source>
        <translation>Kräftebasiert</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MDS</source>
        <translation>MDS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LAMP</source>
        <translation>LAMP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PCA</source>
        <translation>PCA</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pro&amp;jection:</source>
        <translation>&amp;Projektion:</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Build</source>
        <translation>&amp;Erstellen</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 key poses of %2 frames</source>
        <translation>%1 Schlüsselposen von %2 Bildern</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Building spatial keyframes of “%1”…</source>
        <translation>Räumliche Schlüsselbilder von „%1“ werden erstellt …</translation>
    </message>
</context>
<context>
    <name>kinema::Technique</name>
    <message>
        <location filename="../modules/editing/technique.cpp" line="+59"/>
        <source>the technique made no edit</source>
        <translation>die Technik hat keine Bearbeitung erzeugt</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>technique &quot;%1&quot; takes no %2 gesture</source>
        <translation>Technik „%1“ nimmt keine %2-Geste an</translation>
    </message>
</context>
<context>
    <name>kinema::TechniqueRegistry</name>
    <message>
        <location filename="../modules/editing/techniqueregistry.cpp" line="+135"/>
        <source>its compatVersion &quot;%1&quot; is not of the form MAJOR.MINOR</source>
        <translation>seine compatVersion „%1“ hat nicht die Form MAJOR.MINOR</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it needs plugin interface %1 but this Kinema provides %2</source>
        <translation>es braucht die Plugin-Schnittstelle %1, dieses Kinema bietet aber %2</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>it %1</source>
        <translation>es %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not a Kinema plugin: %1</source>
        <translation>kein Kinema-Plugin: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>it implements the interface &quot;%1&quot;, not Kinema&apos;s &quot;%2&quot;</source>
        <translation>es implementiert die Schnittstelle „%1“, nicht Kinemas „%2“</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>its plugin.json lacks %1 (each a non-empty string)</source>
        <translation>seiner plugin.json fehlt %1 (jeweils eine nicht leere Zeichenkette)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>its id &quot;%1&quot; is taken by a built-in technique</source>
        <translation>seine Kennung „%1“ gehört schon einer eingebauten Technik</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>its id &quot;%1&quot; is taken by %2</source>
        <translation>seine ID „%1“ ist bereits durch %2 belegt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a built-in technique</source>
        <translation>eine eingebaute Technik</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>it could not be loaded: %1</source>
        <translation>es konnte nicht geladen werden: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>it did not create its plugin object: %1</source>
        <translation>es hat sein Plugin-Objekt nicht erzeugt: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>its plugin object (%1) is not an EditTechnique</source>
        <translation>sein Plugin-Objekt (%1) ist keine EditTechnique</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>its technique calls itself &quot;%1&quot; but its plugin.json says &quot;%2&quot;</source>
        <translation>seine Technik nennt sich „%1“, seine plugin.json aber „%2“</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>its initialize() failed</source>
        <translation>sein initialize() ist fehlgeschlagen</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>its initialize() failed: %1</source>
        <translation>sein initialize() ist fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>unknown technique &quot;%1&quot;</source>
        <translation>unbekannte Technik „%1“</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (its plugin %1 was refused: %2)</source>
        <translation> (ihr Plugin %1 wurde abgelehnt: %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; no techniques are loaded</source>
        <translation>; es sind keine Techniken geladen</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; the loaded techniques are: %1</source>
        <translation>; geladene Techniken: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>the document has no clip %1</source>
        <translation>das Dokument hat keinen Clip %1</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>the operation has no &quot;technique&quot; (a string naming the technique to run)</source>
        <translation>die Operation hat kein „technique“ (eine Zeichenkette, die die auszuführende Technik nennt)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>technique &quot;%1&quot; refused the operation</source>
        <translation>die Technik „%1“ hat die Operation abgelehnt</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+102"/>
        <source>technique &quot;%1&quot; failed: %2</source>
        <translation>die Technik „%1“ ist fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location line="-86"/>
        <source>gesture %1</source>
        <translation>Geste %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>operation %1 of %2 is not a JSON object</source>
        <translation>Operation %1 von %2 ist kein JSON-Objekt</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>operation %1 of %2: %3</source>
        <translation>Operation %1 von %2: %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>operation %1 of %2 (%3): %4</source>
        <translation>Operation %1 von %2 (%3): %4</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>no technique takes %1 gestures</source>
        <translation>keine Technik nimmt %1-Gesten an</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is no clip to edit.</source>
        <translation>Es gibt keinen Clip zum Bearbeiten.</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>technique &quot;%1&quot; refused the gesture</source>
        <translation>Technik „%1“ hat die Geste abgelehnt</translation>
    </message>
</context>
<context>
    <name>kinema::TimelineOverview</name>
    <message>
        <location filename="../modules/views/timelineoverview.cpp" line="+30"/>
        <source>The whole clip: the bright window is what the timeline shows; click or drag to go there</source>
        <translation>Der ganze Clip: Das helle Fenster ist der Ausschnitt, den die Zeitleiste zeigt; klicken oder ziehen, um dorthin zu gehen</translation>
    </message>
</context>
<context>
    <name>kinema::TimelineView</name>
    <message>
        <location filename="../modules/views/timelineview.cpp" line="+62"/>
        <source>Previous frame (Left)</source>
        <translation>Vorheriges Bild (Links)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Play / pause at the clip&apos;s frame rate (Space)</source>
        <translation>Wiedergabe / Pause mit der Bildrate des Clips (Leertaste)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Next frame (Right)</source>
        <translation>Nächstes Bild (Rechts)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Previous key pose (Page Up)</source>
        <translation>Vorherige Schlüsselpose (Bild aufwärts)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Next key pose (Page Down)</source>
        <translation>Nächste Schlüsselpose (Bild abwärts)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frame</source>
        <translation>Bild</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current frame (Home / End: first / last)</source>
        <translation>Aktuelles Bild (Pos1 / Ende: erstes / letztes)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Frame All</source>
        <translation>Alles einpassen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole clip (F)</source>
        <translation>Den ganzen Clip zeigen (F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reset View</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The default angle, showing the key poses around the playhead (R)</source>
        <translation>Der Standardblickwinkel, mit den Schlüsselposen um den Abspielkopf (R)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Click an icon to choose a key pose (similar ones are selected too), shift-click to add or remove one; drag a bar&apos;s red end to change its interval</source>
        <translation>Klicken Sie auf ein Symbol, um eine Schlüsselpose zu wählen (ähnliche werden mit ausgewählt), Umschalt-Klick fügt eine hinzu oder entfernt sie; ziehen Sie das rote Ende eines Balkens, um sein Intervall zu ändern</translation>
    </message>
    <message>
        <location line="+161"/>
        <source>/ %1</source>
        <translation>/ %1</translation>
    </message>
    <message numerus="yes">
        <location line="+3"/>
        <source>%1 · %n key poses · %2 fps</source>
        <translation>
            <numerusform>%1 · %n Schlüsselpose · %2 fps</numerusform>
            <numerusform>%1 · %n Schlüsselposen · %2 fps</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No clip</source>
        <translation>Kein Clip</translation>
    </message>
</context>
<context>
    <name>kinema::TreeBuild</name>
    <message>
        <location filename="../app/kinema/treebuild.cpp" line="+75"/>
        <source>Choose a clip.</source>
        <translation>Wählen Sie einen Clip.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>“%1” has fewer than two frames.</source>
        <translation>„%1“ hat weniger als zwei Bilder.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>“%1” has no file: a pose tree takes its clips from their files. Export the clip, then import that file.</source>
        <translation>„%1“ hat keine Datei: Ein Posenbaum nimmt seine Clips aus deren Dateien. Exportieren Sie den Clip und importieren Sie dann diese Datei.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose a pose tree.</source>
        <translation>Wählen Sie einen Posenbaum.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>“%1” has another skeleton than tree “%2” (%3 joints, the tree&apos;s %4).</source>
        <translation>„%1“ hat ein anderes Skelett als Baum „%2“ (%3 Gelenke, der Baum %4).</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Cancelled: nothing was added.</source>
        <translation>Abgebrochen: Es wurde nichts hinzugefügt.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The document changed while the node was being built; nothing was added. Try again.</source>
        <translation>Das Dokument hat sich geändert, während der Knoten erstellt wurde; es wurde nichts hinzugefügt. Versuchen Sie es erneut.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The build made no node.</source>
        <translation>Beim Erstellen ist kein Knoten entstanden.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>“%1” has edits its file %2 does not hold, and a pose tree takes its clips from their files. Export the clip, then build from that file.</source>
        <translation>„%1“ hat Bearbeitungen, die seine Datei %2 nicht enthält, und ein Posenbaum nimmt seine Clips aus deren Dateien. Exportieren Sie den Clip und erstellen Sie dann aus dieser Datei.</translation>
    </message>
</context>
<context>
    <name>kinema::TreeBuildDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="-253"/>
        <source>&amp;Clip:</source>
        <translation>&amp;Clip:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Tree:</source>
        <translation>&amp;Baum:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Parent node:</source>
        <translation>Eltern&amp;knoten:</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 (tree %2)</source>
        <translation>%1 (Baum %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>New tree of the clip&apos;s skeleton</source>
        <translation>Neuer Baum mit dem Skelett des Clips</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>None: the node becomes the tree&apos;s root</source>
        <translation>Keiner: Der Knoten wird die Wurzel des Baums</translation>
    </message>
</context>
</TS>
