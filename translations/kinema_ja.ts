<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ja">
<context>
    <name>ClipImporter</name>
    <message>
        <location filename="../app/kinema/clipimporter.cpp" line="+78"/>
        <source>Motion files (%1)</source>
        <translation>モーションファイル (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>BVH (*.bvh)</source>
        <translation>BVH ファイル (*.bvh)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FBX (*.fbx)</source>
        <translation>FBX ファイル (*.fbx)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>glTF (*.gltf *.glb)</source>
        <translation>glTF ファイル (*.gltf *.glb)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Collada (*.dae)</source>
        <translation>Collada ファイル (*.dae)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>All files (*)</source>
        <translation>すべてのファイル (*)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>“%1” does not exist or is not a file.</source>
        <translation>「%1」は存在しないか、ファイルではありません。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Kinema cannot import “%1”: the file is not BVH, FBX, glTF, GLB or Collada.</source>
        <translation>「%1」をインポートできません: BVH、FBX、glTF、GLB、Collada のいずれの形式でもありません。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Cannot import “%1”: the importer kinema-cli was not found next to kinema (or where the KINEMA_CLI environment variable points).</source>
        <translation>「%1」をインポートできません: インポーター kinema-cli が kinema と同じ場所にも、環境変数 KINEMA_CLI が指す場所にも見つかりません。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cannot import “%1”: no temporary folder could be made (%2).</source>
        <translation>「%1」をインポートできません: 一時フォルダーを作成できませんでした (%2)。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Importing “%1”…</source>
        <translation>「%1」をインポートしています…</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Cannot import “%1”: the importer %2 did not start (%3).</source>
        <translation>「%1」をインポートできません: インポーター %2 を起動できませんでした (%3)。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The importer crashed while reading “%1”. Your session is not affected.</source>
        <translation>「%1」の読み込み中にインポーターがクラッシュしました。現在のセッションには影響ありません。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Importer output:</source>
        <translation>インポーターの出力:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The importer could not read “%1” (exit code %2).</source>
        <translation>インポーターは「%1」を読み込めませんでした (終了コード %2)。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The importer finished without writing a clip for “%1”.</source>
        <translation>インポーターは「%1」のクリップを書き出さずに終了しました。</translation>
    </message>
    <message>
        <location line="-123"/>
        <source>“%1”, line %2: %3</source>
        <translation>「%1」の %2 行目: %3</translation>
    </message>
    <message>
        <location line="+153"/>
        <location line="+8"/>
        <source>Cannot import “%1”: %2</source>
        <translation>「%1」をインポートできません: %2</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>Cannot import “%1”: not enough memory.</source>
        <translation>「%1」をインポートできません: メモリが不足しています。</translation>
    </message>
    <message>
        <location line="-157"/>
        <source>“%1”: %2</source>
        <translation>「%1」: %2</translation>
    </message>
    <message>
        <location line="+151"/>
        <source>Cannot import “%1”, line %2: %3</source>
        <translation>「%1」をインポートできません（%2 行目）: %3</translation>
    </message>
</context>
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../app/kinema/commandline.cpp" line="+11"/>
        <source>Kinema, a motion capture editor.</source>
        <translation>Kinema - モーションキャプチャ編集ツール</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Use the language CODE (de, ja, en) instead of the system&apos;s.</source>
        <translation>システムの言語の代わりに言語 CODE (de, ja, en) を使用します。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CODE</source>
        <translation>CODE</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>file</source>
        <translation>ファイル</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A Kinema project (.kinema) to open or a clip (BVH, FBX, glTF, Collada) to import.</source>
        <translation>開く Kinema プロジェクト (.kinema)、またはインポートするクリップ (BVH, FBX, glTF, Collada)。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>[file]</source>
        <translation>[ファイル]</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Only one file can be opened at start.</source>
        <translation>起動時に開けるファイルは 1 つだけです。</translation>
    </message>
</context>
<context>
    <name>PosePropagation</name>
    <message>
        <location filename="../plugins/pose-propagation/intern/propagationparameters.cpp" line="+136"/>
        <source>&quot;keyPoses&quot; is empty</source>
        <translation>&quot;keyPoses&quot; が空です</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>clip &quot;%1&quot; has no key poses; extract them or give &quot;keyPoses&quot;</source>
        <translation>クリップ「%1」にキーポーズがありません。抽出するか、&quot;keyPoses&quot; を指定してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;keyFrame&quot; (the key pose being edited) is missing</source>
        <translation>&quot;keyFrame&quot; (編集するキーポーズ) がありません</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&quot;keyFrame&quot; %1 is not a key pose (nearest key poses: %2)</source>
        <translation>&quot;keyFrame&quot; %1 はキーポーズではありません (近いキーポーズ: %2)</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&quot;select&quot; must be &quot;auto&quot; or an array of key frames</source>
        <translation>&quot;select&quot; には &quot;auto&quot; またはキーフレームの配列を指定してください</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;select&quot; names frame %1, which is not a key pose</source>
        <translation>&quot;select&quot; のフレーム %1 はキーポーズではありません</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>the interval bar of key pose %1 does not contain it (before %2, after %3; both must be 0 or more)</source>
        <translation>キーポーズ %1 の区間バーがキーポーズ自体を含んでいません (前 %2、後 %3。どちらも 0 以上が必要です)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>the interval bar of key pose %1 (%2 to %3) does not contain it</source>
        <translation>キーポーズ %1 の区間バー (%2～%3) がキーポーズ自体を含んでいません</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;interval&quot; has an unknown entry &quot;%1&quot; (it takes &quot;before&quot; and &quot;after&quot;)</source>
        <translation>&quot;interval&quot; に不明な項目 &quot;%1&quot; があります (指定できるのは &quot;before&quot; と &quot;after&quot; です)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;interval&quot; needs both &quot;before&quot; and &quot;after&quot; (frames on each side of a key pose)</source>
        <translation>&quot;interval&quot; には &quot;before&quot; と &quot;after&quot; (キーポーズの前後のフレーム数) の両方が必要です</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>%1 must be an object {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;}</source>
        <translation>%1 にはオブジェクト {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;} を指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 needs &quot;frame&quot;, &quot;before&quot; and &quot;after&quot;</source>
        <translation>%1 には &quot;frame&quot;、&quot;before&quot;、&quot;after&quot; が必要です</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is for frame %2, which is not a selected key pose</source>
        <translation>%1 はフレーム %2 用ですが、そのフレームは選択されたキーポーズではありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;interval&quot; gives key pose %1 twice</source>
        <translation>&quot;interval&quot; でキーポーズ %1 が 2 回指定されています</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;interval&quot; has no bar for the selected key pose %1</source>
        <translation>&quot;interval&quot; に選択されたキーポーズ %1 のバーがありません</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;interval&quot; must be &quot;auto&quot;, {&quot;before&quot;: B, &quot;after&quot;: A} or an array of {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;}</source>
        <translation>&quot;interval&quot; には &quot;auto&quot;、{&quot;before&quot;: B, &quot;after&quot;: A}、または {&quot;frame&quot;, &quot;before&quot;, &quot;after&quot;} の配列を指定してください</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>the name of the joint to rotate</source>
        <translation>回転するジョイントの名前</translation>
    </message>
    <message>
        <location filename="../plugins/pose-propagation/posepropagation.cpp" line="+124"/>
        <source>by %1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1° about %2</source>
        <translation>%2 軸まわりに %1°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1° about (%2, %3, %4)</source>
        <translation>軸 (%2, %3, %4) まわりに %1°</translation>
    </message>
    <message numerus="yes">
        <location line="+99"/>
        <source>Rotate %1 %2 at %n key pose(s)</source>
        <translation>
            <numerusform>%n 個のキーポーズで %1 を %2 回転</numerusform>
        </translation>
    </message>
    <message>
        <location line="+15"/>
        <source>There is no clip to edit.</source>
        <translation>編集するクリップがありません。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a key pose to edit first.</source>
        <translation>先に編集するキーポーズを選んでください。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pick a joint to rotate first.</source>
        <translation>先に回転するジョイントを選んでください。</translation>
    </message>
</context>
<context>
    <name>ProgressTask</name>
    <message>
        <location filename="../app/kinema/progresstask.cpp" line="+27"/>
        <source>Cancel</source>
        <translation>キャンセル</translation>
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
        <translation>3D タイムライン</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pose Editor</source>
        <translation>ポーズエディタ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Curve Editor</source>
        <translation>カーブエディタ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pose Tree</source>
        <translation>ポーズツリー</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Control Space</source>
        <translation>コントロールスペース</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Clips</source>
        <translation>クリップ</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&lt;Opened&gt;</source>
        <translation>&lt;開いた時点&gt;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo History</source>
        <translation>操作履歴</translation>
    </message>
</context>
<context>
    <name>kinema::AddClipCommand</name>
    <message>
        <location filename="../modules/document/documentcommand.cpp" line="+147"/>
        <source>Add Clip &quot;%1&quot;</source>
        <translation>クリップ「%1」の追加</translation>
    </message>
</context>
<context>
    <name>kinema::AddTreeCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="+15"/>
        <source>Add Pose Tree &quot;%1&quot;</source>
        <translation>ポーズツリー「%1」の追加</translation>
    </message>
</context>
<context>
    <name>kinema::Application</name>
    <message>
        <location filename="../app/kinema/application.cpp" line="+52"/>
        <source>Autosave failed: %1</source>
        <translation>自動保存に失敗しました: %1</translation>
    </message>
    <message>
        <location line="+195"/>
        <source>an untitled document</source>
        <translation>無題のドキュメント</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1”</source>
        <translation>「%1」</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+28"/>
        <source>Recover Unsaved Work</source>
        <translation>未保存の作業の復元</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>Kinema did not close properly last time. An autosave of %1 from %2 can be recovered.</source>
        <translation>前回 Kinema は正常に終了しませんでした。%2 に自動保存された %1 を復元できます。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Recover it now? A discarded autosave cannot be brought back; one left for later is offered again at the next start.</source>
        <translation>今すぐ復元しますか? 破棄した自動保存は元に戻せません。後回しにした場合は、次回の起動時にもう一度確認します。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Recover</source>
        <translation>復元(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Discard</source>
        <translation>破棄(&amp;D)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Later</source>
        <translation>後で(&amp;L)</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>The autosave could not be read; it was kept in %1.</source>
        <translation>自動保存を読み込めませんでした。ファイルは %1 に残してあります。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Recovered the autosave of %1</source>
        <translation>%1 の自動保存を復元しました</translation>
    </message>
</context>
<context>
    <name>kinema::Autosave</name>
    <message>
        <location filename="../modules/document/autosave.cpp" line="+149"/>
        <source>Could not create the autosave folder %1.</source>
        <translation>自動保存フォルダー %1 を作成できませんでした。</translation>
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
%n フレーム (%2 fps)、ジョイント %3 個</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>kinema::ControlSpaceView</name>
    <message>
        <location filename="../modules/views/controlspaceview.cpp" line="+78"/>
        <source>Select a node of a pose tree to see its control space.</source>
        <translation>ポーズツリーのノードを選択すると、そのコントロールスペースが表示されます。</translation>
    </message>
    <message>
        <location line="+398"/>
        <source>1 target</source>
        <translation>ターゲット 1 個</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1 targets</source>
        <translation>ターゲット %1 個</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; · %2D · %3</source>
        <translation>「%1」 · %2D · %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · free cursor at %1 s</source>
        <translation> · フリーカーソル %1 秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> · %1 s</source>
        <translation> · %1 秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> · recording: drag to record the cursor path</source>
        <translation> · 記録中: ドラッグしてカーソルパスを記録</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspaceactions.cpp" line="+48"/>
        <source>Play</source>
        <translation>再生</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Play the node&apos;s cursor path at the tree&apos;s frame rate (Space)</source>
        <translation>ノードのカーソルパスをツリーのフレームレートで再生 (Space)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Record</source>
        <translation>記録</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>While on, dragging the cursor records it; on release it becomes the node&apos;s cursor path</source>
        <translation>オンの間はカーソルのドラッグを記録し、離すとそれがノードのカーソルパスになります</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>LAMP</source>
        <translation>LAMP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>While on, dragging a marker moves the others as LAMP maps them (Spatial keyframes with mocap, §III.B)</source>
        <translation>オンの間は、マーカーをドラッグすると他のマーカーも LAMP の写像に従って動きます (Spatial keyframes with mocap, §III.B)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Poses</source>
        <translation>ポーズ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show every target&apos;s pose on its marker (off: on hover)</source>
        <translation>各ターゲットのポーズをマーカー上に表示 (オフ: ホバー時のみ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Target</source>
        <translation>ターゲットを追加</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor with the current frame of the selected clip</source>
        <translation>カーソル位置に、選択したクリップの現在のフレームのターゲットを追加</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add Key Pose</source>
        <translation>キーポーズを追加</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor with the key pose the pose editor shows (chosen on the timeline)</source>
        <translation>ポーズエディタに表示されているキーポーズ (タイムラインで選択) でカーソル位置にターゲットを追加</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Child</source>
        <translation>子ノードを追加</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A target at the cursor fed by a child node that feeds none yet</source>
        <translation>カーソル位置に、まだどのターゲットにもつながっていない子ノードのターゲットを追加</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Suggest</source>
        <translation>提案</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Where the current frame&apos;s pose changes the space least (shown as a ghost marker)</source>
        <translation>現在のフレームのポーズが空間を最も変えない位置 (ゴーストマーカーで表示)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Accept</source>
        <translation>採用</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add the current frame&apos;s pose at the ghost marker</source>
        <translation>現在のフレームのポーズをゴーストマーカーの位置に追加</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Best View</source>
        <translation>最適な表示</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rearrange a 3D node&apos;s targets so this view shows as much of their spread as possible (Spatial pose trees, §3.3); the cursor paths stay</source>
        <translation>3D ノードのターゲットを、このビューでその広がりができるだけ大きく見えるように並べ替えます (Spatial pose trees, §3.3)。カーソルパスはそのままです</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frame All</source>
        <translation>全体を表示</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Show every marker and path (F)</source>
        <translation>すべてのマーカーとパスを表示 (F)</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>Add Target from Child</source>
        <translation>子ノードからターゲットを追加</translation>
    </message>
    <message>
        <location line="+53"/>
        <source>Select a clip: the new target takes its current frame.</source>
        <translation>クリップを選択してください。新しいターゲットにはその現在のフレームが使われます。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Clip &quot;%1&quot; has %2 joints; the tree&apos;s skeleton has %3.</source>
        <translation>クリップ「%1」のジョイントは %2 個ですが、ツリーのスケルトンは %3 個です。</translation>
    </message>
    <message>
        <location line="+60"/>
        <source>Suggested location (%1, %2%3): the pose&apos;s distance there is %4% of the height</source>
        <translation>提案位置 (%1, %2%3): この位置でのポーズの距離は高さの %4% です</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Best view: %1</source>
        <translation>最適な表示: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Best View of &quot;%1&quot;</source>
        <translation>「%1」の最適な表示</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspaceinput.cpp" line="+342"/>
        <source>Record Cursor Path of &quot;%1&quot;</source>
        <translation>「%1」のカーソルパスの記録</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/controlspacebranches.cpp" line="+71"/>
        <source>The path that plays: Play, scrubbing, Edit Motion and Bake to Clip follow it</source>
        <translation>再生するパス: 再生、スクラブ、「モーションを編集」、「クリップにベイク」はこのパスに従います</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Edit Motion…</source>
        <translation>モーションを編集…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Blend Branches…</source>
        <translation>ブランチをブレンド…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Delete Branch</source>
        <translation>ブランチを削除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bake to Clip</source>
        <translation>クリップにベイク</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Motion</source>
        <translation>モーション</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit, blend, delete or bake the path that plays (Spatial pose trees, §4.2)</source>
        <translation>再生するパスを編集、ブレンド、削除、またはベイクします (Spatial pose trees, §4.2)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Select a node of a pose tree first</source>
        <translation>先にポーズツリーのノードを選択してください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The node has no motion: embed a clip in it or record a cursor path first</source>
        <translation>このノードにはモーションがありません。先にクリップを埋め込むか、カーソルパスを記録してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Shift + drag along the path to select the frames to edit</source>
        <translation>Shift を押しながらパスに沿ってドラッグし、編集するフレームを選択してください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Select a clip: its current frame is the edited pose</source>
        <translation>クリップを選択してください。その現在のフレームが編集に使うポーズになります</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Branch &quot;%1&quot; is a blend: choose one of its sources or the main path to edit</source>
        <translation>ブランチ「%1」はブレンドです。編集するには、そのソースのいずれかかメインパスを選んでください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch &quot;%1&quot; is blended into &quot;%2&quot;: delete that blend to edit it further</source>
        <translation>ブランチ「%1」は「%2」にブレンドされています。さらに編集するには、そのブレンドを削除してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Edit the selected frames of branch &quot;%1&quot; further with the selected clip&apos;s current frame</source>
        <translation>ブランチ「%1」の選択したフレームを、選択したクリップの現在のフレームでさらに編集</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A new branch: the selected frames blend into the selected clip&apos;s current frame at the edited frame</source>
        <translation>新しいブランチ: 選択したフレームが、編集するフレームで選択したクリップの現在のフレームへとブレンドされます</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Blending needs a branch: make one with Edit Motion</source>
        <translation>ブレンドにはブランチが必要です。「モーションを編集」で作成してください</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A new branch between two paths of the node</source>
        <translation>ノードの 2 つのパスの間の新しいブランチ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a branch in the path chooser: the main path cannot be deleted</source>
        <translation>パスの選択欄でブランチを選んでください。メインパスは削除できません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Branch &quot;%1&quot; is blended into &quot;%2&quot;: delete that blend first</source>
        <translation>ブランチ「%1」は「%2」にブレンドされています。先にそのブレンドを削除してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete branch &quot;%1&quot; and its targets</source>
        <translation>ブランチ「%1」とそのターゲットを削除</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Play branch &quot;%1&quot; into a new clip of the document</source>
        <translation>ブランチ「%1」を再生してドキュメントの新しいクリップにします</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Play the main path into a new clip of the document</source>
        <translation>メインパスを再生してドキュメントの新しいクリップにします</translation>
    </message>
    <message>
        <location line="+63"/>
        <location line="+335"/>
        <source>Main path</source>
        <translation>メインパス</translation>
    </message>
    <message>
        <location line="-145"/>
        <source>Edit Motion: the new branch needs a name.</source>
        <translation>モーションの編集: 新しいブランチには名前が必要です。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Select a clip: its current frame is the edited pose.</source>
        <translation>クリップを選択してください。その現在のフレームが編集に使うポーズになります。</translation>
    </message>
    <message>
        <location line="+86"/>
        <source>Edit Motion</source>
        <translation>モーションの編集</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frames %1 to %2; the selected clip&apos;s current frame goes to frame %3.</source>
        <translation>フレーム %1～%2。選択したクリップの現在のフレームをフレーム %3 に置きます。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Interpolate: the pose becomes a target, the path bends through it</source>
        <translation>補間: ポーズがターゲットになり、パスがそこを通るように曲がります</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Displace: the frames around take the pose&apos;s difference</source>
        <translation>変位: 周囲のフレームがポーズとの差分を受け取ります</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mode:</source>
        <translation>モード:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Where the pose fits the space best (§3.1)</source>
        <translation>ポーズが空間に最もよく合う位置 (§3.1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>At the cursor</source>
        <translation>カーソル位置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Place:</source>
        <translation>配置:</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>edit %1</source>
        <translation>編集 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+54"/>
        <source>New branch:</source>
        <translation>新しいブランチ:</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Branch &quot;%1&quot; is edited further.</source>
        <translation>ブランチ「%1」をさらに編集します。</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Blend Branches</source>
        <translation>ブランチのブレンド</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>blend %1</source>
        <translation>ブレンド %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>First:</source>
        <translation>1 つ目:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Second:</source>
        <translation>2 つ目:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Weight of the second:</source>
        <translation>2 つ目の重み:</translation>
    </message>
</context>
<context>
    <name>kinema::CurveEditorView</name>
    <message>
        <location filename="../modules/views/curveeditorview.cpp" line="+497"/>
        <location line="+68"/>
        <source>Rotation editing needs the pose propagation plugin, which is not loaded.</source>
        <translation>回転を編集するにはポーズ伝播プラグインが必要ですが、読み込まれていません。</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>%1 at key frame %2: drag to change it (shift: finely)</source>
        <translation>キーフレーム %2 の %1: ドラッグで変更 (Shift: 微調整)</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditorpaint.cpp" line="+30"/>
        <source>No clip to show.
Import a clip or open a project.</source>
        <translation>表示するクリップがありません。
クリップをインポートするか、プロジェクトを開いてください。</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>Frame</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <location line="+74"/>
        <source>Rotation (degrees)</source>
        <translation>回転 (度)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Translation</source>
        <translation>移動</translation>
    </message>
    <message>
        <location line="+208"/>
        <source>Cursor timing of &quot;%1&quot;</source>
        <translation>「%1」のカーソルのタイミング</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditorstyle.h" line="+71"/>
        <source>Rot X</source>
        <translation>回転 X</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Rot Y</source>
        <translation>回転 Y</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rot Z</source>
        <translation>回転 Z</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pos X</source>
        <translation>位置 X</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Pos Y</source>
        <translation>位置 Y</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pos Z</source>
        <translation>位置 Z</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/curveeditortiming.cpp" line="+166"/>
        <source>Cursor key %1 (path frame %2) at play frame %3: drag along time to re-time it (shift: off the frame grid)</source>
        <translation>カーソルのキー %1 (パスのフレーム %2)、再生フレーム %3: 時間方向にドラッグしてタイミングを変更 (Shift: フレームのグリッドに合わせない)</translation>
    </message>
    <message>
        <location line="+103"/>
        <source>Path time (frames)</source>
        <translation>パス時刻 (フレーム)</translation>
    </message>
</context>
<context>
    <name>kinema::DocumentController</name>
    <message>
        <location filename="../app/kinema/documentcontroller.cpp" line="+35"/>
        <source>Kinema projects (*.kinema)</source>
        <translation>Kinema プロジェクト (*.kinema)</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Untitled</source>
        <translation>無題</translation>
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
        <translation>「%1」には保存されていない変更があります。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Do you want to save them before closing the document?</source>
        <translation>ドキュメントを閉じる前に保存しますか?</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>Open Project</source>
        <translation>プロジェクトを開く</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>Open Recent</source>
        <translation>最近使ったファイル</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1” is no longer there; it was removed from the recent files.</source>
        <translation>「%1」が見つからないため、最近使ったファイルの一覧から削除しました。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Opening “%1”…</source>
        <translation>「%1」を開いています…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Could not open “%1”.</source>
        <translation>「%1」を開けませんでした。</translation>
    </message>
    <message>
        <location line="-43"/>
        <location line="+52"/>
        <location line="+18"/>
        <source>Opened %1</source>
        <translation>%1 を開きました</translation>
    </message>
    <message>
        <location line="-85"/>
        <source>Projects, pose trees and motion files (%1)</source>
        <translation>プロジェクト、ポーズツリー、モーションファイル (%1)</translation>
    </message>
    <message>
        <location line="+125"/>
        <source>The sample clip walk.bvh was not found in Kinema&apos;s installation.</source>
        <translation>サンプルクリップ walk.bvh が Kinema のインストール先に見つかりません。</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+16"/>
        <source>Import Clip</source>
        <translation>クリップのインポート</translation>
    </message>
    <message>
        <location line="-4"/>
        <location line="+12"/>
        <source>Imported %1</source>
        <translation>%1 をインポートしました</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Save Project As</source>
        <translation>名前を付けてプロジェクトを保存</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The file on disk was left as it was.</source>
        <translation>ディスク上のファイルは変更されていません。</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Nothing was written.</source>
        <translation>何も書き込まれていません。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save Project</source>
        <translation>プロジェクトの保存</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+91"/>
        <source>Could not save “%1”.</source>
        <translation>「%1」を保存できませんでした。</translation>
    </message>
    <message>
        <location line="-84"/>
        <source>Saved %1</source>
        <translation>%1 を保存しました</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+3"/>
        <location line="+34"/>
        <source>Export Clip</source>
        <translation>クリップのエクスポート</translation>
    </message>
    <message>
        <location line="-37"/>
        <source>There is no clip to export.</source>
        <translation>エクスポートするクリップがありません。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>BVH (*.bvh)</source>
        <translation>BVH ファイル (*.bvh)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>glTF binary (*.glb)</source>
        <translation>glTF バイナリ (*.glb)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>glTF (*.gltf)</source>
        <translation>glTF ファイル (*.gltf)</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>Kinema exports BVH (.bvh), glTF binary (.glb) and glTF (.gltf) files.</source>
        <translation>Kinema がエクスポートできる形式は BVH (.bvh)、glTF バイナリ (.glb)、glTF (.gltf) です。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Could not export “%1” to “%2”.</source>
        <translation>「%1」を「%2」にエクスポートできませんでした。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Exported %1</source>
        <translation>%1 をエクスポートしました</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+7"/>
        <location line="+12"/>
        <source>Save Edit Script</source>
        <translation>編集スクリプトの保存</translation>
    </message>
    <message>
        <location line="-18"/>
        <source>There are no edits to record yet. Edits that undo has taken back are not recorded.</source>
        <translation>記録する編集がまだありません。元に戻した編集は記録されません。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Edit scripts (*.json)</source>
        <translation>編集スクリプト (*.json)</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Saved the edit script %1 (%n operations)</source>
        <translation>
            <numerusform>編集スクリプト %1 を保存しました (操作 %n 件)</numerusform>
        </translation>
    </message>
    <message>
        <location line="-302"/>
        <location line="+71"/>
        <source>Open</source>
        <translation>開く</translation>
    </message>
    <message numerus="yes">
        <location line="+23"/>
        <source>“%1” ends after %n of %2 frames. Import the %n complete frames?</source>
        <translation>
            <numerusform>「%1」は %2 フレーム中 %n フレームで終わっています。完全な %n フレームをインポートしますか?</numerusform>
        </translation>
    </message>
    <message>
        <location line="+21"/>
        <source>%1. Warning: %2</source>
        <translation>%1。警告: %2</translation>
    </message>
</context>
<context>
    <name>kinema::EditScript</name>
    <message>
        <location filename="../modules/editing/editscript.cpp" line="+85"/>
        <source>an invisible byte order mark (U+FEFF) inside the text, which a name or value would not keep when the script is saved; remove it</source>
        <translation>テキスト内に見えないバイトオーダーマーク (U+FEFF) があります。スクリプトを保存すると名前や値から失われるため、削除してください</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>it is empty (expected JSON)</source>
        <translation>内容が空です (JSON が必要です)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>operation %1 of %2</source>
        <translation>操作 %1/%2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>the operation</source>
        <translation>操作</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is not a JSON object</source>
        <translation>%1 は JSON オブジェクトではありません</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 has no &quot;technique&quot; (a non-empty string naming the technique to run)</source>
        <translation>%1 に &quot;technique&quot; (実行するテクニックの名前を表す空でない文字列) がありません</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>it is not a regular file (a pipe, a device or a folder), which is never read as an edit script</source>
        <translation>通常のファイルではありません (パイプ、デバイス、またはフォルダー)。このようなファイルは編集スクリプトとして読み込みません</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 bytes is too large for an edit script (at most %2)</source>
        <translation>%1 バイトは編集スクリプトとしては大きすぎます (上限 %2)</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>not a Kinema edit script: it has no &quot;format&quot;: &quot;%1&quot;</source>
        <translation>Kinema の編集スクリプトではありません: &quot;format&quot;: &quot;%1&quot; がありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>a &quot;%1&quot; file is not a Kinema edit script (&quot;%2&quot;)</source>
        <translation>&quot;%1&quot; ファイルは Kinema の編集スクリプトではありません (&quot;%2&quot;)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>its &quot;version&quot; must be a whole number from 1 (this Kinema writes %1)</source>
        <translation>&quot;version&quot; は 1 以上の整数でなければなりません (この Kinema が書き出すのは %1)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>it was written by a newer Kinema (edit script version %1; this one reads up to %2)</source>
        <translation>新しい Kinema で書き出されています (編集スクリプトのバージョン %1。このバージョンで読み込めるのは %2 まで)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>it has no &quot;operations&quot; array</source>
        <translation>&quot;operations&quot; 配列がありません</translation>
    </message>
</context>
<context>
    <name>kinema::EmbedClipDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="+173"/>
        <source>Embed Clip in Tree</source>
        <translation>クリップをツリーに埋め込む</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>to</source>
        <translation>～</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Frames:</source>
        <translation>フレーム(&amp;F):</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PCA of the poses, 2D</source>
        <translation>ポーズの PCA、2D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PCA of the poses, 3D</source>
        <translation>ポーズの PCA、3D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Path of a joint, 3D</source>
        <translation>ジョイントのパス、3D</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layout:</source>
        <translation>レイアウト(&amp;L):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Joint:</source>
        <translation>ジョイント(&amp;J):</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Embed</source>
        <translation>埋め込む(&amp;E)</translation>
    </message>
    <message numerus="yes">
        <location line="+20"/>
        <source>%n frame(s) as the node&apos;s targets, played in time by its cursor path.</source>
        <translation>
            <numerusform>%n フレームをノードのターゲットにし、カーソルパスのタイミングで再生します。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Embedding “%1”…</source>
        <translation>「%1」を埋め込んでいます…</translation>
    </message>
</context>
<context>
    <name>kinema::Gesture</name>
    <message>
        <location filename="../modules/editing/gesture.cpp" line="+31"/>
        <source>&quot;gesture&quot; must be one of %1</source>
        <translation>&quot;gesture&quot; には %1 のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>&quot;cursor&quot; must be [x, y, z]</source>
        <translation>&quot;cursor&quot; には [x, y, z] を指定してください</translation>
    </message>
</context>
<context>
    <name>kinema::IntervalBarTechnique</name>
    <message>
        <location filename="../modules/editing/builtintechniques.cpp" line="+22"/>
        <source>Drag an end of a key pose&apos;s interval bar.</source>
        <translation>キーポーズの区間バーの端をドラッグしてください。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>the key pose whose bar moves</source>
        <translation>バーを動かすキーポーズ</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;keyFrame&quot; %1 is not a key pose</source>
        <translation>&quot;keyFrame&quot; %1 はキーポーズではありません</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Move Interval Bar</source>
        <translation>区間バーを移動</translation>
    </message>
</context>
<context>
    <name>kinema::JointLimitsEditor</name>
    <message>
        <location filename="../modules/views/jointlimitseditor.cpp" line="+162"/>
        <source>Minimum above maximum: the range wraps through ±180°.</source>
        <translation>最小値が最大値より大きい範囲は ±180° をまたぎます。</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Limit this joint</source>
        <translation>このジョイントを制限</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Pick a joint to see and edit its limits.</source>
        <translation>ジョイントを選ぶと、その制限を表示・編集できます。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Edits cannot turn this joint beyond these angles</source>
        <translation>編集でこのジョイントをこの角度の範囲外に回転させることはできません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Min</source>
        <translation>最小</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Max</source>
        <translation>最大</translation>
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
        <translation>キャプチャの可動域に戻す</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The range the clip visits, widened by the margin for this joint&apos;s role</source>
        <translation>クリップ内で動く範囲に、このジョイントの役割に応じた余裕を加えた範囲</translation>
    </message>
    <message>
        <location line="+58"/>
        <source>Euler angles in %1 order</source>
        <translation>%1 順のオイラー角</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Role: %1 · Euler angles in %2 order</source>
        <translation>役割: %1 · %2 順のオイラー角</translation>
    </message>
</context>
<context>
    <name>kinema::JointLimitsTechnique</name>
    <message>
        <location filename="../modules/editing/builtintechniques.cpp" line="+21"/>
        <source>the joint whose limits change</source>
        <translation>制限を変更するジョイント</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;reset&quot; must be true or false</source>
        <translation>&quot;reset&quot; には true または false を指定してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&quot;reset&quot; takes the capture&apos;s defaults; give no &quot;enabled&quot;, &quot;x&quot;, &quot;y&quot; or &quot;z&quot; with it</source>
        <translation>&quot;reset&quot; はキャプチャの既定値を使います。&quot;enabled&quot;、&quot;x&quot;、&quot;y&quot;、&quot;z&quot; は一緒に指定しないでください</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;enabled&quot; must be true or false</source>
        <translation>&quot;enabled&quot; には true または false を指定してください</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be [min, max] in degrees</source>
        <translation>&quot;%1&quot; には [最小, 最大] (度) を指定してください</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot;[%2] = %3 is outside -180 to 180 degrees</source>
        <translation>&quot;%1&quot;[%2] = %3 は -180～180 度の範囲外です</translation>
    </message>
</context>
<context>
    <name>kinema::JointTree</name>
    <message>
        <location filename="../modules/views/jointtree.cpp" line="+18"/>
        <source>Filter joints</source>
        <translation>ジョイントを絞り込み</translation>
    </message>
</context>
<context>
    <name>kinema::MainMenus</name>
    <message>
        <location filename="../app/kinema/mainmenus.cpp" line="+45"/>
        <source>&amp;File</source>
        <translation>ファイル(&amp;F)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;New</source>
        <translation>新規(&amp;N)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open…</source>
        <translation>開く(&amp;O)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;Recent</source>
        <translation>最近使ったファイル(&amp;R)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Import Clip…</source>
        <translation>クリップのインポート(&amp;I)…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+I</source>
        <translation>Ctrl+I</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Import &amp;Pose Tree…</source>
        <translation>ポーズツリーのインポート(&amp;P)…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>New Pose &amp;Tree</source>
        <translation>ポーズツリーの新規作成(&amp;T)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Save</source>
        <translation>保存(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save &amp;As…</source>
        <translation>名前を付けて保存(&amp;A)…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export Clip…</source>
        <translation>クリップのエクスポート(&amp;E)…</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Quit</source>
        <translation>終了(&amp;Q)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Edit</source>
        <translation>編集(&amp;E)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+8"/>
        <source>&amp;Undo</source>
        <translation>元に戻す(&amp;U)</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+8"/>
        <source>&amp;Redo</source>
        <translation>やり直す(&amp;R)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>&amp;Undo %1</source>
        <translation>元に戻す: %1(&amp;U)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Redo %1</source>
        <translation>やり直す: %1(&amp;R)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Save Edit &amp;Script…</source>
        <translation>編集スクリプトの保存(&amp;S)…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Pose &amp;Tree</source>
        <translation>ポーズツリー(&amp;T)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Embed Clip in Tree…</source>
        <translation>クリップをツリーに埋め込む(&amp;E)…</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Build &amp;Spatial Keyframes…</source>
        <translation>空間キーフレームを構築(&amp;S)…</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Open or import a clip first: the node is built from its file.</source>
        <translation>先にクリップを開くかインポートしてください。ノードはそのファイルから構築されます。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&amp;View</source>
        <translation>表示(&amp;V)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;Reset Layout</source>
        <translation>レイアウトをリセット(&amp;R)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Window</source>
        <translation>ウィンドウ(&amp;W)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;New Window</source>
        <translation>新しいウィンドウ(&amp;N)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+N</source>
        <translation>Ctrl+Shift+N</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Close Window</source>
        <translation>ウィンドウを閉じる(&amp;C)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&amp;Help</source>
        <translation>ヘルプ(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Plugins…</source>
        <translation>プラグイン(&amp;P)…</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;About Kinema</source>
        <translation>Kinema について(&amp;A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>About &amp;Qt</source>
        <translation>Qt について(&amp;Q)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&amp;%1 %2</source>
        <translation>&amp;%1 %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>No Recent Files</source>
        <translation>最近使ったファイルはありません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Clear List</source>
        <translation>一覧をクリア(&amp;C)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>About Kinema</source>
        <translation>Kinema について</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;h3&gt;Kinema %1&lt;/h3&gt;&lt;p&gt;A suite for editing motion capture: key poses on a 3D timeline, edits that propagate to similar poses, and curves for every joint.&lt;/p&gt;&lt;p&gt;Built with Qt %2 and OpenSceneGraph.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Kinema %1&lt;/h3&gt;&lt;p&gt;モーションキャプチャを編集するためのツール群です。3D タイムライン上のキーポーズ、類似したポーズへ伝播する編集、すべてのジョイントのカーブを備えています。&lt;/p&gt;&lt;p&gt;Qt %2 と OpenSceneGraph で構築されています。&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>kinema::MainWindow</name>
    <message>
        <location filename="../app/kinema/mainwindow.cpp" line="+151"/>
        <source>Untitled</source>
        <translation>無題</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1[*] (window %2)</source>
        <translation>%1[*] (ウィンドウ %2)</translation>
    </message>
</context>
<context>
    <name>kinema::MoveTargetCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="+196"/>
        <source>Move Target %1 of &quot;%2&quot;</source>
        <translation>「%2」のターゲット %1 の移動</translation>
    </message>
</context>
<context>
    <name>kinema::ParameterReader</name>
    <message>
        <location filename="../modules/editing/parameterreader.cpp" line="+60"/>
        <source>there is no clip %1 in the document</source>
        <translation>ドキュメントにクリップ %1 がありません</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>unknown parameter &quot;%1&quot; (did you mean %2? known: %3)</source>
        <translation>不明なパラメーター &quot;%1&quot; (%2 のことですか? 使用できるもの: %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>unknown parameter &quot;%1&quot; (known: %2)</source>
        <translation>不明なパラメーター &quot;%1&quot; (使用できるもの: %2)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;technique&quot; is &quot;%1&quot;, not &quot;%2&quot;</source>
        <translation>&quot;technique&quot; が &quot;%2&quot; ではなく &quot;%1&quot; です</translation>
    </message>
    <message>
        <location line="-28"/>
        <source>clip &quot;%1&quot; has no frames</source>
        <translation>クリップ「%1」にフレームがありません</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>&quot;%1&quot; is missing</source>
        <translation>&quot;%1&quot; がありません</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>&quot;%1&quot; (%2) is missing</source>
        <translation>&quot;%1&quot; (%2) がありません</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 must be a number</source>
        <translation>%1 には数値を指定してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 must be a finite number</source>
        <translation>%1 には有限の数値を指定してください</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 must be a whole frame number, not %2</source>
        <translation>%1 には %2 ではなく整数のフレーム番号を指定してください</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 is frame %2, outside the clip (frames 0 to %3)</source>
        <translation>%1 のフレーム %2 はクリップの範囲 (フレーム 0～%3) 外です</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 must be an array of frame numbers</source>
        <translation>%1 にはフレーム番号の配列を指定してください</translation>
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
        <translation>&quot;%1&quot; %2 は %3～%4 の範囲外です</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>&quot;%1&quot; %2 is not a correlation (it must lie in -1 to 1)</source>
        <translation>&quot;%1&quot; %2 は相関係数ではありません (-1～1 の範囲で指定してください)</translation>
    </message>
    <message>
        <location line="+51"/>
        <source>the first and last frame, [first, last]</source>
        <translation>最初と最後のフレーム [first, last]</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;%1&quot; must be [first, last] or {&quot;first&quot;: F, &quot;last&quot;: L}</source>
        <translation>&quot;%1&quot; には [first, last] または {&quot;first&quot;: F, &quot;last&quot;: L} を指定してください</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot; first</source>
        <translation>&quot;%1&quot; first</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; last</source>
        <translation>&quot;%1&quot; last</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; ends at frame %2, before it begins (%3)</source>
        <translation>&quot;%1&quot; は開始 (%3) より前のフレーム %2 で終わっています</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>a joint name</source>
        <translation>ジョイント名</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot; must be a joint name</source>
        <translation>&quot;%1&quot; にはジョイント名を指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot;: this operation acts on no clip, so it has no joints</source>
        <translation>&quot;%1&quot;: この操作はクリップを対象としないため、ジョイントがありません</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>unknown joint &quot;%1&quot; (did you mean %2?)</source>
        <translation>不明なジョイント &quot;%1&quot; (%2 のことですか?)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>unknown joint &quot;%1&quot; (this skeleton&apos;s joints: %2)</source>
        <translation>不明なジョイント &quot;%1&quot; (このスケルトンのジョイント: %2)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>a body part</source>
        <translation>体の部位</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;%1&quot; must be the name of a body part</source>
        <translation>&quot;%1&quot; には体の部位の名前を指定してください</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>unknown body part &quot;%1&quot; (the parts: %2)</source>
        <translation>不明な体の部位 &quot;%1&quot; (部位: %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown body part &quot;%1&quot; (did you mean %2?)</source>
        <translation>不明な体の部位 &quot;%1&quot; (%2 のことですか?)</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>give either &quot;%1&quot; or &quot;%2&quot;, not both</source>
        <translation>&quot;%1&quot; と &quot;%2&quot; はどちらか一方だけを指定してください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the offset is missing: give &quot;%1&quot; [x, y, z] in degrees or &quot;%2&quot; [w, x, y, z]</source>
        <translation>オフセットがありません。&quot;%1&quot; [x, y, z] (度) または &quot;%2&quot; [w, x, y, z] を指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; belongs to &quot;%2&quot;; a &quot;%3&quot; has none</source>
        <translation>&quot;%1&quot; は &quot;%2&quot; 用です。&quot;%3&quot; には指定できません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be an array of 3 angles in degrees [x, y, z]</source>
        <translation>&quot;%1&quot; には 3 つの角度 (度) の配列 [x, y, z] を指定してください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be an array of 4 numbers [w, x, y, z]</source>
        <translation>&quot;%1&quot; には 4 つの数値の配列 [w, x, y, z] を指定してください</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot; must be one of XYZ, XZY, YXZ, YZX, ZXY, ZYX</source>
        <translation>&quot;%1&quot; には XYZ、XZY、YXZ、YZX、ZXY、ZYX のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;%1&quot;[%2] = %3 degrees is not a sensible angle</source>
        <translation>&quot;%1&quot;[%2] = %3 度は妥当な角度ではありません</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&quot;%1&quot; must have a length other than 0</source>
        <translation>&quot;%1&quot; の長さは 0 以外でなければなりません</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>a clip&apos;s id, file or name</source>
        <translation>クリップの ID、ファイル、または名前</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&quot;%1&quot; is %2, which is not a clip of the document (its clips: %3)</source>
        <translation>&quot;%1&quot; の %2 はドキュメントのクリップではありません (クリップ: %3)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot; must be a clip&apos;s id, file or name</source>
        <translation>&quot;%1&quot; にはクリップの ID、ファイル、または名前を指定してください</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>no clip of the document is &quot;%1&quot; (its clips: %2)</source>
        <translation>ドキュメントに &quot;%1&quot; というクリップはありません (クリップ: %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no clip of the document is &quot;%1&quot; (did you mean %2?)</source>
        <translation>ドキュメントに &quot;%1&quot; というクリップはありません (%2 のことですか?)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&quot;%1&quot; must be a whole number from 0 to 2^53</source>
        <translation>&quot;%1&quot; には 0～2^53 の整数を指定してください</translation>
    </message>
</context>
<context>
    <name>kinema::PluginDialog</name>
    <message>
        <location filename="../app/kinema/plugindialog.cpp" line="+33"/>
        <source>Plugins</source>
        <translation>プラグイン</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Name</source>
        <translation>名前</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Version</source>
        <translation>バージョン</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Category</source>
        <translation>カテゴリ</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Status</source>
        <translation>状態</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>File</source>
        <translation>ファイル</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>Loaded (%n)</source>
        <translation>
            <numerusform>読み込み済み (%n)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Loaded</source>
        <translation>読み込み済み</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>built in</source>
        <translation>組み込み</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Id: %1, interface version %2</source>
        <translation>ID: %1、インターフェースのバージョン %2</translation>
    </message>
    <message numerus="yes">
        <location line="+10"/>
        <source>Refused (%n)</source>
        <translation>
            <numerusform>拒否 (%n)</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Refused: %1</source>
        <translation>拒否: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Kinema looks for plugins in its own plugin folder, in the folders listed in KINEMA_PLUGIN_PATH and in the plugins folder of your data folder.</source>
        <translation>Kinema は、自身のプラグインフォルダー、KINEMA_PLUGIN_PATH に列挙されたフォルダー、およびデータフォルダー内の plugins フォルダーからプラグインを探します。</translation>
    </message>
</context>
<context>
    <name>kinema::PoseEditorView</name>
    <message>
        <location filename="../modules/views/intern/poseeditorpanel.cpp" line="+59"/>
        <source>Frame</source>
        <translation>全体表示</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit the figure in the view (F); the view follows the figure again</source>
        <translation>フィギュアをビューに収めます (F)。ビューは再びフィギュアを追従します</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reset View</source>
        <translation>ビューをリセット</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back to the three-quarter front view, framed</source>
        <translation>斜め前からの既定のビューに戻し、全体を収めます</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>Rotation</source>
        <translation>回転</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Joint Limits</source>
        <translation>ジョイント制限</translation>
    </message>
    <message>
        <location filename="../modules/views/poseeditorview.cpp" line="+97"/>
        <source>The pose tree blends this pose from the node&apos;s targets: move or re-pose them in the Control Space. Choose a clip, key pose or joint to edit a clip again.</source>
        <translation>このポーズはポーズツリーがノードのターゲットからブレンドしたものです。ターゲットの移動やポーズの変更はコントロールスペースで行ってください。クリップを再び編集するには、クリップ、キーポーズ、またはジョイントを選んでください。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No clip to edit.</source>
        <translation>編集するクリップがありません。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rotating joints needs the pose propagation plugin, which is not loaded.</source>
        <translation>ジョイントを回転するにはポーズ伝播プラグインが必要ですが、読み込まれていません。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>This is the current frame, read-only: choose a key pose on the timeline to edit it.</source>
        <translation>現在のフレーム (読み取り専用) です。編集するにはタイムラインでキーポーズを選んでください。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Click a joint of the figure to edit it.</source>
        <translation>編集するジョイントをフィギュア上でクリックしてください。</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>No clip</source>
        <translation>クリップなし</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Key pose at frame %1</source>
        <translation>フレーム %1 のキーポーズ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Frame %1 (read-only)</source>
        <translation>フレーム %1 (読み取り専用)</translation>
    </message>
    <message>
        <location filename="../modules/views/intern/poseeditornode.cpp" line="+226"/>
        <source>Pose of node “%1” (read-only): the pose tree blends it; edit its targets in the Control Space</source>
        <translation>ノード「%1」のポーズ (読み取り専用): ポーズツリーがブレンドしたポーズです。ターゲットはコントロールスペースで編集してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../modules/views/poseeditorview.cpp" line="+4"/>
        <source>Joint: %1 (%2 order)</source>
        <translation>ジョイント: %1 (%2 順)</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../modules/views/poseeditorview.cpp" line="+4"/>
        <source>No joint picked</source>
        <translation>ジョイント未選択</translation>
    </message>
    <message>
        <location filename="../modules/views/poseeditorview.cpp" line="+167"/>
        <source>Limit of the %1 angle</source>
        <translation>%1 角度の制限</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>no limit</source>
        <translation>制限なし</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This joint has no rotation limit</source>
        <translation>このジョイントには回転の制限がありません</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Local Euler angle; type a value to turn the joint</source>
        <translation>ローカルのオイラー角。値を入力するとジョイントが回転します</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Drag a ring to turn the joint about its axis; shaded arcs lie beyond its limits. Left drag orbits, middle drag pans, the wheel zooms, F frames.</source>
        <translation>リングをドラッグすると、ジョイントがその軸の周りに回転します。網掛けの弧は制限の範囲外です。左ドラッグで回転、中ドラッグでパン、ホイールでズーム、F で全体表示。</translation>
    </message>
</context>
<context>
    <name>kinema::PosePropagationPanel</name>
    <message>
        <location filename="../plugins/pose-propagation/posepropagationpanel.cpp" line="+37"/>
        <source>Chosen key pose:</source>
        <translation>選択中のキーポーズ:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Joint:</source>
        <translation>ジョイント:</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Key poses whose pose features correlate with the chosen one at least this much are selected with it</source>
        <translation>選択したキーポーズとのポーズ特徴量の相関がこの値以上のキーポーズが、一緒に選択されます</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Similarity threshold:</source>
        <translation>類似度のしきい値:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Edits propagate to these key poses:</source>
        <translation>編集が伝播するキーポーズ:</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>A key pose to add to the set</source>
        <translation>セットに追加するキーポーズ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add</source>
        <translation>追加</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove</source>
        <translation>削除</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>Open or import a clip to edit its poses.</source>
        <translation>ポーズを編集するには、クリップを開くかインポートしてください。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No key pose chosen. Click a key pose on the timeline; similar key poses are selected with it, and rotating a joint in the pose editor changes them all.</source>
        <translation>キーポーズが選択されていません。タイムラインでキーポーズをクリックすると類似したキーポーズも一緒に選択され、ポーズエディタでジョイントを回転するとそのすべてが変更されます。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pick a joint in the pose editor to rotate it.</source>
        <translation>回転するジョイントをポーズエディタで選んでください。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Rotate the joint in the pose editor: the offset applies at every key pose listed below.</source>
        <translation>ポーズエディタでジョイントを回転してください。そのオフセットが下に挙げたすべてのキーポーズに適用されます。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>frame %1</source>
        <translation>フレーム %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>none</source>
        <comment>no key pose chosen</comment>
        <translation>なし</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none</source>
        <comment>no joint picked</comment>
        <translation>なし</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Frame %1 (chosen)</source>
        <translation>フレーム %1 (選択中)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+15"/>
        <source>Frame %1</source>
        <translation>フレーム %1</translation>
    </message>
</context>
<context>
    <name>kinema::PosePropagationPlugin</name>
    <message>
        <location filename="../plugins/pose-propagation/posepropagationplugin.cpp" line="+9"/>
        <source>Pose Propagation</source>
        <translation>ポーズ伝播</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeFiles</name>
    <message>
        <location filename="../app/kinema/treefiles.cpp" line="+73"/>
        <source>Pose Tree Changed on Disk</source>
        <translation>ディスク上のポーズツリーが変更されました</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>“%1” was changed by someone else. Reload the subtree “%2” from it?</source>
        <translation>「%1」が他の人によって変更されました。サブツリー「%2」をこのファイルから再読み込みしますか?</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Your unsaved edits elsewhere in the tree are kept; reloading can be undone.</source>
        <translation>ツリーの他の部分の保存されていない編集は保持されます。再読み込みは元に戻せます。</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+18"/>
        <source>Reload Subtree</source>
        <translation>サブツリーの再読み込み</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>Could not read “%1”.</source>
        <translation>「%1」を読み込めませんでした。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The tree was left as it was.</source>
        <translation>ツリーは変更されていません。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Reload “%1”</source>
        <translation>「%1」の再読み込み</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Pose trees (*.kptree.json)</source>
        <translation>ポーズツリー (*.kptree.json)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Reading “%1”…</source>
        <translation>「%1」を読み込んでいます…</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Open Pose Tree</source>
        <translation>ポーズツリーを開く</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not open “%1”.</source>
        <translation>「%1」を開けませんでした。</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Import Pose Tree “%1”</source>
        <translation>ポーズツリー「%1」のインポート</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Import Pose Tree</source>
        <translation>ポーズツリーのインポート</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>New Pose Tree</source>
        <translation>新しいポーズツリー</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A pose tree takes its skeleton from a clip; open or import one first.</source>
        <translation>ポーズツリーはスケルトンをクリップから取得します。先にクリップを開くかインポートしてください。</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>%1 poses</source>
        <translation>%1 のポーズ</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>root</source>
        <translation>ルート</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Save Pose Tree As</source>
        <translation>名前を付けてポーズツリーを保存</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Save Pose Tree</source>
        <translation>ポーズツリーの保存</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Could not save “%1”.</source>
        <translation>「%1」を保存できませんでした。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>None of the tree&apos;s files were changed.</source>
        <translation>ツリーのファイルは 1 つも変更されていません。</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeGraphView</name>
    <message numerus="yes">
        <location filename="../modules/views/intern/posetreegraphitems.cpp" line="+106"/>
        <source>%1D · %n target(s)</source>
        <translation>
            <numerusform>%1D · ターゲット %n 個</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>embedded clip</source>
        <translation>埋め込みクリップ</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>read-only</source>
        <translation>読み取り専用</translation>
    </message>
    <message>
        <location filename="../modules/views/posetreegraphview.cpp" line="+366"/>
        <source>node %1</source>
        <translation>ノード %1</translation>
    </message>
    <message numerus="yes">
        <location line="+22"/>
        <source>Delete %n Node(s)</source>
        <translation>
            <numerusform>%n 個のノードの削除</numerusform>
        </translation>
    </message>
    <message>
        <location line="+265"/>
        <source>Add 2D Child</source>
        <translation>2D の子ノードを追加</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add 2D Root</source>
        <translation>2D のルートを追加</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add 3D Child</source>
        <translation>3D の子ノードを追加</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Add 3D Root</source>
        <translation>3D のルートを追加</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rename</source>
        <translation>名前を変更</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Split by Similar Poses…</source>
        <translation>類似したポーズで分割…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Split Node</source>
        <translation>ノードの分割</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Child nodes:</source>
        <translation>子ノードの数:</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Expand</source>
        <translation>展開</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Collapse</source>
        <translation>折りたたむ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Delete with Subtree</source>
        <translation>サブツリーごと削除</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Auto Layout</source>
        <translation>自動レイアウト</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frame All</source>
        <translation>全体を表示</translation>
    </message>
</context>
<context>
    <name>kinema::PoseTreeTechnique</name>
    <message>
        <location filename="../modules/editing/intern/treeactions.cpp" line="+35"/>
        <source>&quot;parent&quot; is missing: the tree has a root (node %1) already</source>
        <translation>&quot;parent&quot; がありません。ツリーにはすでにルート (ノード %1) があります</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add Node &quot;%1&quot;</source>
        <translation>ノード「%1」の追加</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Delete Node &quot;%1&quot;</source>
        <translation>ノード「%1」の削除</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Rename Node &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>ノード「%1」の名前を「%2」に変更</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Move Node &quot;%1&quot; under &quot;%2&quot;</source>
        <translation>ノード「%1」を「%2」の下へ移動</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Make Node &quot;%1&quot; %2D</source>
        <translation>ノード「%1」を %2D に変更</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;joints&quot; must be an array of joint names (empty: every joint)</source>
        <translation>&quot;joints&quot; にはジョイント名の配列を指定してください (空の場合はすべてのジョイント)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;joints&quot;: unknown joint &quot;%1&quot;</source>
        <translation>&quot;joints&quot;: 不明なジョイント &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;joints&quot;: unknown joint &quot;%1&quot; (did you mean %2?)</source>
        <translation>&quot;joints&quot;: 不明なジョイント &quot;%1&quot; (%2 のことですか?)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Set Joints of &quot;%1&quot;</source>
        <translation>「%1」のジョイントの設定</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>a target has either &quot;pose&quot; or &quot;child&quot;, not both</source>
        <translation>ターゲットには &quot;pose&quot; と &quot;child&quot; のどちらか一方だけを指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Add Target to &quot;%1&quot;</source>
        <translation>「%1」へのターゲットの追加</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Re-pose Target %1 of &quot;%2&quot;</source>
        <translation>「%2」のターゲット %1 のポーズの変更</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Delete Target %1 of &quot;%2&quot;</source>
        <translation>「%2」のターゲット %1 の削除</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>&quot;others&quot; must be &quot;fixed&quot; or &quot;lamp&quot;, not &quot;%1&quot;</source>
        <translation>&quot;others&quot; には &quot;%1&quot; ではなく &quot;fixed&quot; または &quot;lamp&quot; を指定してください</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Move Target %1 of &quot;%2&quot; (LAMP)</source>
        <translation>「%2」のターゲット %1 の移動 (LAMP)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Split &quot;%1&quot; in %2</source>
        <translation>「%1」を %2 個に分割</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Cursor Key at %1 s in &quot;%2&quot;</source>
        <translation>「%2」の %1 秒にカーソルのキーを設定</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;time&quot;: node %1&apos;s cursor has no key at %2 s</source>
        <translation>&quot;time&quot;: ノード %1 のカーソルには %2 秒のキーがありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Delete Cursor Key at %1 s in &quot;%2&quot;</source>
        <translation>「%2」の %1 秒のカーソルのキーを削除</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&quot;%1&quot; must be an array of rows of %2 numbers</source>
        <translation>&quot;%1&quot; には %2 個の数値からなる行の配列を指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot;[%2] must be an array of %3 numbers</source>
        <translation>&quot;%1&quot;[%2] には %3 個の数値の配列を指定してください</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot;[%2][%3] %4 is outside -%5 to %5</source>
        <translation>&quot;%1&quot;[%2][%3] %4 は -%5～%5 の範囲外です</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;[%2]: times must increase</source>
        <translation>&quot;%1&quot;[%2]: 時刻は昇順でなければなりません</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>&quot;keys&quot;: times must not be negative</source>
        <translation>&quot;keys&quot;: 時刻に負の値は指定できません</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Record Cursor Path of &quot;%1&quot;</source>
        <translation>「%1」のカーソルパスの記録</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>&quot;timing&quot;: both play and path times must increase</source>
        <translation>&quot;timing&quot;: 再生時刻とパス時刻はどちらも昇順でなければなりません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Re-time Cursor of &quot;%1&quot;</source>
        <translation>「%1」のカーソルのタイミング変更</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&quot;layout&quot;: the clip has no joint &quot;%1&quot;</source>
        <translation>&quot;layout&quot;: クリップにジョイント &quot;%1&quot; がありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;layout&quot; must be pca2, pca3 or joint:NAME, not &quot;%1&quot;</source>
        <translation>&quot;layout&quot; には &quot;%1&quot; ではなく pca2、pca3、joint:NAME のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Embed Clip</source>
        <translation>クリップの埋め込み</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&quot;keys&quot; must be simplify, features or cluster, not &quot;%1&quot;</source>
        <translation>&quot;keys&quot; には &quot;%1&quot; ではなく simplify、features、cluster のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;layout&quot; must be spiral, projection or line, not &quot;%1&quot;</source>
        <translation>&quot;layout&quot; には &quot;%1&quot; ではなく spiral、projection、line のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;projection&quot; must be force, mds, lamp or pca, not &quot;%1&quot;</source>
        <translation>&quot;projection&quot; には &quot;%1&quot; ではなく force、mds、lamp、pca のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&quot;projection&quot; places the keys of the projection layout only, not of &quot;%1&quot;</source>
        <translation>&quot;projection&quot; が配置するのは projection レイアウトのキーだけで、&quot;%1&quot; のキーは配置しません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;metric&quot; must be positional or rotational, not &quot;%1&quot;</source>
        <translation>&quot;metric&quot; には &quot;%1&quot; ではなく positional または rotational を指定してください</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&quot;inBetween&quot; must be fitted, segment or lamp, not &quot;%1&quot;</source>
        <translation>&quot;inBetween&quot; には &quot;%1&quot; ではなく fitted、segment、lamp のいずれかを指定してください</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Build Spatial Keyframes</source>
        <translation>空間キーフレームの構築</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;mode&quot; must be interpolate or displace, not &quot;%1&quot;</source>
        <translation>&quot;mode&quot; には &quot;%1&quot; ではなく interpolate または displace を指定してください</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>&quot;from&quot; &lt; &quot;to&quot; and &quot;frame&quot; between them, not %1, %2, %3</source>
        <translation>&quot;from&quot; &lt; &quot;to&quot; かつ &quot;frame&quot; がその間でなければなりません (指定値: %1、%2、%3)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Edit Motion of &quot;%1&quot; (branch &quot;%2&quot;)</source>
        <translation>「%1」のモーションの編集 (ブランチ「%2」)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Blend Branches of &quot;%1&quot;</source>
        <translation>「%1」のブランチのブレンド</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Delete Branch &quot;%1&quot; of &quot;%2&quot;</source>
        <translation>「%2」のブランチ「%1」の削除</translation>
    </message>
    <message>
        <location filename="../modules/editing/posetreetechnique.cpp" line="+50"/>
        <source>&quot;%1&quot; (a node id or name) is missing</source>
        <translation>&quot;%1&quot; (ノードの ID または名前) がありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;%1&quot;: the tree has no node %2</source>
        <translation>&quot;%1&quot;: ツリーにノード %2 がありません</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>&quot;%1&quot;: the tree has no node named &quot;%2&quot;</source>
        <translation>&quot;%1&quot;: ツリーに &quot;%2&quot; という名前のノードがありません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot;: the tree has no node named &quot;%2&quot; (did you mean %3?)</source>
        <translation>&quot;%1&quot;: ツリーに &quot;%2&quot; という名前のノードがありません (%3 のことですか?)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;: %2 nodes are named &quot;%3&quot; (ids %4); name it by its id</source>
        <translation>&quot;%1&quot;: &quot;%3&quot; という名前のノードが %2 個あります (ID %4)。ID で指定してください</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot; must be a node id (a number) or a node name (a string)</source>
        <translation>&quot;%1&quot; にはノードの ID (数値) またはノード名 (文字列) を指定してください</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>node %1 (&quot;%2&quot;) lives in %3, which cannot be written (a subtree someone else owns); its edits are refused</source>
        <translation>ノード %1 (&quot;%2&quot;) は書き込みできない %3 (他の人が所有するサブツリー) にあるため、その編集は拒否されます</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&quot;%1&quot;: node %2 has no targets</source>
        <translation>&quot;%1&quot;: ノード %2 にはターゲットがありません</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+57"/>
        <source>&quot;%1&quot; is missing</source>
        <translation>&quot;%1&quot; がありません</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>&quot;%1&quot; must be a whole number from %2 to %3, not %4</source>
        <translation>&quot;%1&quot; には %4 ではなく %2～%3 の整数を指定してください</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a position) is missing</source>
        <translation>&quot;%1&quot; (位置) がありません</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&quot;%1&quot; must be an array of %2 numbers, this node&apos;s %2D position</source>
        <translation>&quot;%1&quot; には %2 個の数値の配列 (このノードの %2D 位置) を指定してください</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;%1&quot;[%2] %3 is beyond the %4 a pose tree&apos;s positions may reach</source>
        <translation>&quot;%1&quot;[%2] %3 はポーズツリーの位置の上限 %4 を超えています</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>&quot;%1&quot; must be a string</source>
        <translation>&quot;%1&quot; には文字列を指定してください</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a time in seconds) is missing</source>
        <translation>&quot;%1&quot; (秒単位の時刻) がありません</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot; must be a time from 0 to %2 seconds, not %3</source>
        <translation>&quot;%1&quot; には %3 ではなく 0～%2 秒の時刻を指定してください</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>&quot;%1&quot; (a clip file) is missing</source>
        <translation>&quot;%1&quot; (クリップファイル) がありません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be the path of a clip file</source>
        <translation>&quot;%1&quot; にはクリップファイルのパスを指定してください</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot;: there is no clip file %2</source>
        <translation>&quot;%1&quot;: クリップファイル %2 がありません</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&quot;%1&quot;: %2 is not a regular file (a pipe, a device or a folder)</source>
        <translation>&quot;%1&quot;: %2 は通常のファイルではありません (パイプ、デバイス、またはフォルダー)</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+26"/>
        <location line="+9"/>
        <source>&quot;%1&quot;: %2</source>
        <translation>&quot;%1&quot;: %2</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>&quot;%1&quot; (a pose) is missing</source>
        <translation>&quot;%1&quot; (ポーズ) がありません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;%1&quot; must be {&quot;clip&quot;: PATH, &quot;frame&quot;: F} or {&quot;rotations&quot;: [...], &quot;translations&quot;: [...]}</source>
        <translation>&quot;%1&quot; には {&quot;clip&quot;: PATH, &quot;frame&quot;: F} または {&quot;rotations&quot;: [...], &quot;translations&quot;: [...]} を指定してください</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>&quot;%1&quot;: unknown key &quot;%2&quot; (a pose is {&quot;clip&quot;, &quot;frame&quot;} or {&quot;rotations&quot;, &quot;translations&quot;})</source>
        <translation>&quot;%1&quot;: 不明なキー &quot;%2&quot; (ポーズは {&quot;clip&quot;, &quot;frame&quot;} または {&quot;rotations&quot;, &quot;translations&quot;} で指定します)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>&quot;%1&quot; must hold %2 rotations and %3 translations, this tree&apos;s joint layout, not %4 and %5</source>
        <translation>&quot;%1&quot; にはこのツリーのジョイント構成に合わせて %2 個の回転と %3 個の移動が必要です (指定値: %4 個と %5 個)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 must be an array of %2 numbers</source>
        <translation>%1 には %2 個の数値の配列を指定してください</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1[%2] %3 is outside -%4 to %4</source>
        <translation>%1[%2] %3 は -%4～%4 の範囲外です</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>&quot;%1&quot;.rotations[%2] must have a length other than 0</source>
        <translation>&quot;%1&quot;.rotations[%2] の長さは 0 以外でなければなりません</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>&quot;action&quot; (one of %1) is missing</source>
        <translation>&quot;action&quot; (%1 のいずれか) がありません</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>unknown action &quot;%1&quot; (the actions: %2)</source>
        <translation>不明なアクション &quot;%1&quot; (アクション: %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>unknown action &quot;%1&quot; (did you mean %2?)</source>
        <translation>不明なアクション &quot;%1&quot; (%2 のことですか?)</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>the document holds no pose tree</source>
        <translation>ドキュメントにポーズツリーがありません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the document holds %1 pose trees; &quot;tree&quot; names one (by id or name)</source>
        <translation>ドキュメントには %1 個のポーズツリーがあります。&quot;tree&quot; で 1 つを (ID または名前で) 指定してください</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;tree&quot;: the document has no pose tree %1</source>
        <translation>&quot;tree&quot;: ドキュメントにポーズツリー %1 がありません</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the edit changed nothing</source>
        <translation>編集によって何も変更されませんでした</translation>
    </message>
    <message>
        <location filename="../modules/editing/intern/treebake.cpp" line="+26"/>
        <source>&quot;branch&quot;: node &quot;%1&quot; has no branch &quot;%2&quot;</source>
        <translation>&quot;branch&quot;: ノード &quot;%1&quot; にブランチ &quot;%2&quot; がありません</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&quot;branch&quot;: node &quot;%1&quot; has no branch &quot;%2&quot; (did you mean %3?)</source>
        <translation>&quot;branch&quot;: ノード &quot;%1&quot; にブランチ &quot;%2&quot; がありません (%3 のことですか?)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&quot;name&quot; must not be empty</source>
        <translation>&quot;name&quot; を空にすることはできません</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>node &quot;%1&quot; has no cursor path to bake: record or embed one first</source>
        <translation>ノード &quot;%1&quot; にはベイクするカーソルパスがありません。先に記録するか埋め込んでください</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>branch &quot;%1&quot; of node &quot;%2&quot; has no path to bake</source>
        <translation>ノード &quot;%2&quot; のブランチ &quot;%1&quot; にはベイクするパスがありません</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the path of node &quot;%1&quot; spans more than %2 frames at %3 s per frame</source>
        <translation>ノード &quot;%1&quot; のパスは、1 フレームあたり %3 秒で %2 フレームを超えます</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Bake &quot;%1&quot; to Clip &quot;%2&quot;</source>
        <translation>「%1」をクリップ「%2」にベイク</translation>
    </message>
</context>
<context>
    <name>kinema::ProjectFile</name>
    <message>
        <location filename="../modules/document/projectfile.cpp" line="+64"/>
        <source>expected three numbers</source>
        <translation>3 つの数値が必要です</translation>
    </message>
    <message>
        <location line="+154"/>
        <source>more than six channels</source>
        <translation>チャンネルが 6 個を超えています</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>unknown channel &quot;%1&quot;</source>
        <translation>不明なチャンネル &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>unknown rotation order &quot;%1&quot;</source>
        <translation>不明な回転順序 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 does not match the channels</source>
        <translation>%1 がチャンネルと一致しません</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>unknown joint role</source>
        <translation>不明なジョイントの役割</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>unknown key pose method &quot;%1&quot;</source>
        <translation>不明なキーポーズの抽出方法 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>unknown key pose target &quot;%1&quot;</source>
        <translation>不明なキーポーズの目標 &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>more key frames than frames</source>
        <translation>キーフレームの数がフレーム数を超えています</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>key frames are not sorted and unique</source>
        <translation>キーフレームが昇順に並んでいないか、重複しています</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>expected [frame, before, after]</source>
        <translation>[フレーム, 前, 後] が必要です</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>a second interval bar for frame %1</source>
        <translation>フレーム %1 に 2 つ目の区間バーがあります</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 joint limits for %2 joints</source>
        <translation>ジョイント %2 個に対してジョイント制限が %1 個あります</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>expected [enabled, min x, max x, min y, max y, min z, max z]</source>
        <translation>[有効, 最小 x, 最大 x, 最小 y, 最大 y, 最小 z, 最大 z] が必要です</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>must be positive</source>
        <translation>正の値でなければなりません</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>frames without joints</source>
        <translation>ジョイントのないフレームがあります</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bytes, but %2 frames of %3 joints need %4</source>
        <translation>%1 バイトですが、ジョイント %3 個 × %2 フレームには %4 バイトが必要です</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 bytes, but %2 frames of %3 translated joints need %4</source>
        <translation>%1 バイトですが、移動するジョイント %3 個 × %2 フレームには %4 バイトが必要です</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>frame %1, joint %2: not a unit quaternion (length %3)</source>
        <translation>フレーム %1、ジョイント %2: 単位クォータニオンではありません (長さ %3)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>frame %1: not a finite translation</source>
        <translation>フレーム %1: 移動量が有限の値ではありません</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>must be 1 or -1</source>
        <translation>1 または -1 でなければなりません</translation>
    </message>
    <message>
        <location line="+88"/>
        <source>expected [path, text]</source>
        <translation>[パス, テキスト] が必要です</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>the project</source>
        <translation>プロジェクト</translation>
    </message>
    <message>
        <location line="+43"/>
        <location line="+4"/>
        <location line="+5"/>
        <source>Could not write %1: %2</source>
        <translation>%1 に書き込めませんでした: %2</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 is not a Kinema project or is damaged: %2 (at byte %3)</source>
        <translation>%1 は Kinema プロジェクトではないか、破損しています: %2 (%3 バイト目)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 is damaged: unexpected data after byte %2.</source>
        <translation>%1 は破損しています: %2 バイト目以降に余分なデータがあります。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is not a Kinema project.</source>
        <translation>%1 は Kinema プロジェクトではありません。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is damaged: its format version is missing or invalid.</source>
        <translation>%1 は破損しています: 形式のバージョンがないか、無効です。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 was written by a newer Kinema (project format version %2); this version reads version %3 and older.</source>
        <translation>%1 は新しい Kinema で保存されています (プロジェクト形式のバージョン %2)。このバージョンで読み込めるのはバージョン %3 以前です。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>%1 is damaged: %2: %3</source>
        <translation>%1 は破損しています: %2: %3</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Could not open %1: %2</source>
        <translation>%1 を開けませんでした: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1 is too large to be a Kinema project.</source>
        <translation>%1 は Kinema プロジェクトとしては大きすぎます。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Could not read %1: %2</source>
        <translation>%1 を読み込めませんでした: %2</translation>
    </message>
    <message>
        <location filename="../modules/document/intern/cborfields.h" line="+44"/>
        <source>missing</source>
        <translation>ありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a map</source>
        <translation>マップが必要です</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected an array</source>
        <translation>配列が必要です</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a byte string</source>
        <translation>バイト列が必要です</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected a text string</source>
        <translation>文字列が必要です</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected true or false</source>
        <translation>true または false が必要です</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>expected a number</source>
        <translation>数値が必要です</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>not a finite number</source>
        <translation>有限の数値ではありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>expected an integer</source>
        <translation>整数が必要です</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 is out of range [%2, %3]</source>
        <translation>%1 が範囲 [%2, %3] の外にあります</translation>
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
        <translation>クリップ「%1」の削除</translation>
    </message>
</context>
<context>
    <name>kinema::RemoveTreeCommand</name>
    <message>
        <location filename="../modules/document/treecommands.cpp" line="-175"/>
        <source>Remove Pose Tree &quot;%1&quot;</source>
        <translation>ポーズツリー「%1」の削除</translation>
    </message>
</context>
<context>
    <name>kinema::SetJointLimitsCommand</name>
    <message>
        <location filename="../modules/document/documentcommand.cpp" line="+54"/>
        <source>Edit Joint Limits</source>
        <translation>ジョイント制限の編集</translation>
    </message>
</context>
<context>
    <name>kinema::SpatialKeyframesDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="+11"/>
        <source>Build Spatial Keyframes</source>
        <translation>空間キーフレームの構築</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simplify (least rebuild error)</source>
        <translation>簡略化 (再構成誤差が最小)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Features (turning points of the pose)</source>
        <translation>特徴 (ポーズの転換点)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cluster (a key per group of like poses)</source>
        <translation>クラスタ (類似したポーズのグループごとにキー 1 つ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Key poses:</source>
        <translation>キーポーズ(&amp;K):</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> % of the frames</source>
        <translation> % (全フレーム中)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Ratio:</source>
        <translation>比率(&amp;R):</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Spiral (capture order, neighbours in time stay close)</source>
        <translation>らせん (キャプチャ順、時間的に隣り合うポーズは近くに置かれる)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Projection of the key poses</source>
        <translation>キーポーズの投影</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time line</source>
        <translation>時間軸</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Layout:</source>
        <translation>レイアウト(&amp;L):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Force-directed</source>
        <translation>力学モデル</translation>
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
        <translation>投影(&amp;O):</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Build</source>
        <translation>構築(&amp;B)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 key poses of %2 frames</source>
        <translation>%2 フレーム中 %1 個のキーポーズ</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Building spatial keyframes of “%1”…</source>
        <translation>「%1」の空間キーフレームを構築しています…</translation>
    </message>
</context>
<context>
    <name>kinema::Technique</name>
    <message>
        <location filename="../modules/editing/technique.cpp" line="+59"/>
        <source>the technique made no edit</source>
        <translation>テクニックは編集を行いませんでした</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>technique &quot;%1&quot; takes no %2 gesture</source>
        <translation>テクニック &quot;%1&quot; は %2 ジェスチャーを受け付けません</translation>
    </message>
</context>
<context>
    <name>kinema::TechniqueRegistry</name>
    <message>
        <location filename="../modules/editing/techniqueregistry.cpp" line="+135"/>
        <source>its compatVersion &quot;%1&quot; is not of the form MAJOR.MINOR</source>
        <translation>compatVersion &quot;%1&quot; が MAJOR.MINOR の形式ではありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>it needs plugin interface %1 but this Kinema provides %2</source>
        <translation>プラグインインターフェース %1 が必要ですが、この Kinema が提供するのは %2 です</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>it %1</source>
        <translation>%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not a Kinema plugin: %1</source>
        <translation>Kinema のプラグインではありません: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>it implements the interface &quot;%1&quot;, not Kinema&apos;s &quot;%2&quot;</source>
        <translation>実装しているインターフェースが Kinema の &quot;%2&quot; ではなく &quot;%1&quot; です</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>its plugin.json lacks %1 (each a non-empty string)</source>
        <translation>plugin.json に %1 (それぞれ空でない文字列) がありません</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>its id &quot;%1&quot; is taken by a built-in technique</source>
        <translation>ID &quot;%1&quot; は組み込みのテクニックが使っています</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>its id &quot;%1&quot; is taken by %2</source>
        <translation>ID &quot;%1&quot; は %2 がすでに使用しています</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>a built-in technique</source>
        <translation>組み込みのテクニック</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>it could not be loaded: %1</source>
        <translation>読み込めませんでした: %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>it did not create its plugin object: %1</source>
        <translation>プラグインオブジェクトが作成されませんでした: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>its plugin object (%1) is not an EditTechnique</source>
        <translation>プラグインオブジェクト (%1) が EditTechnique ではありません</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>its technique calls itself &quot;%1&quot; but its plugin.json says &quot;%2&quot;</source>
        <translation>テクニックの名前は &quot;%1&quot; ですが、plugin.json では &quot;%2&quot; となっています</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>its initialize() failed</source>
        <translation>initialize() が失敗しました</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>its initialize() failed: %1</source>
        <translation>initialize() が失敗しました: %1</translation>
    </message>
    <message>
        <location line="+72"/>
        <source>unknown technique &quot;%1&quot;</source>
        <translation>不明なテクニック &quot;%1&quot;</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (its plugin %1 was refused: %2)</source>
        <translation> (プラグイン %1 は拒否されました: %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; no techniques are loaded</source>
        <translation>。読み込まれているテクニックはありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>; the loaded techniques are: %1</source>
        <translation>。読み込まれているテクニック: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>the document has no clip %1</source>
        <translation>ドキュメントにクリップ %1 がありません</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>the operation has no &quot;technique&quot; (a string naming the technique to run)</source>
        <translation>操作に &quot;technique&quot; (実行するテクニックの名前を表す文字列) がありません</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>technique &quot;%1&quot; refused the operation</source>
        <translation>テクニック &quot;%1&quot; が操作を拒否しました</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+102"/>
        <source>technique &quot;%1&quot; failed: %2</source>
        <translation>テクニック &quot;%1&quot; が失敗しました: %2</translation>
    </message>
    <message>
        <location line="-86"/>
        <source>gesture %1</source>
        <translation>ジェスチャー %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>operation %1 of %2 is not a JSON object</source>
        <translation>操作 %1/%2 が JSON オブジェクトではありません</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>operation %1 of %2: %3</source>
        <translation>操作 %1/%2: %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>operation %1 of %2 (%3): %4</source>
        <translation>操作 %1/%2 (%3): %4</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>no technique takes %1 gestures</source>
        <translation>%1 ジェスチャーを受け付けるテクニックがありません</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is no clip to edit.</source>
        <translation>編集するクリップがありません。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>technique &quot;%1&quot; refused the gesture</source>
        <translation>テクニック &quot;%1&quot; がジェスチャーを拒否しました</translation>
    </message>
</context>
<context>
    <name>kinema::TimelineOverview</name>
    <message>
        <location filename="../modules/views/timelineoverview.cpp" line="+30"/>
        <source>The whole clip: the bright window is what the timeline shows; click or drag to go there</source>
        <translation>クリップ全体: 明るい枠がタイムラインに表示中の範囲です。クリックまたはドラッグで移動します</translation>
    </message>
</context>
<context>
    <name>kinema::TimelineView</name>
    <message>
        <location filename="../modules/views/timelineview.cpp" line="+62"/>
        <source>Previous frame (Left)</source>
        <translation>前のフレーム (←)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Play / pause at the clip&apos;s frame rate (Space)</source>
        <translation>クリップのフレームレートで再生 / 一時停止 (Space)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Next frame (Right)</source>
        <translation>次のフレーム (→)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Previous key pose (Page Up)</source>
        <translation>前のキーポーズ (Page Up)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Next key pose (Page Down)</source>
        <translation>次のキーポーズ (Page Down)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Frame</source>
        <translation>フレーム</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Current frame (Home / End: first / last)</source>
        <translation>現在のフレーム (Home / End: 最初 / 最後)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Frame All</source>
        <translation>全体を表示</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the whole clip (F)</source>
        <translation>クリップ全体を表示 (F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Reset View</source>
        <translation>ビューをリセット</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The default angle, showing the key poses around the playhead (R)</source>
        <translation>既定の角度で、再生ヘッド付近のキーポーズを表示 (R)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Click an icon to choose a key pose (similar ones are selected too), shift-click to add or remove one; drag a bar&apos;s red end to change its interval</source>
        <translation>アイコンをクリックするとキーポーズを選択します (類似したものも選択されます)。Shift+クリックで追加または解除、バーの赤い端をドラッグすると区間を変更します</translation>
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
            <numerusform>%1 · キーポーズ %n 個 · %2 fps</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No clip</source>
        <translation>クリップなし</translation>
    </message>
</context>
<context>
    <name>kinema::TreeBuild</name>
    <message>
        <location filename="../app/kinema/treebuild.cpp" line="+75"/>
        <source>Choose a clip.</source>
        <translation>クリップを選んでください。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>“%1” has fewer than two frames.</source>
        <translation>「%1」のフレームが 2 つ未満です。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>“%1” has no file: a pose tree takes its clips from their files. Export the clip, then import that file.</source>
        <translation>「%1」にはファイルがありません。ポーズツリーはクリップをそのファイルから読み込みます。クリップをエクスポートしてから、そのファイルをインポートしてください。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose a pose tree.</source>
        <translation>ポーズツリーを選んでください。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>“%1” has another skeleton than tree “%2” (%3 joints, the tree&apos;s %4).</source>
        <translation>「%1」のスケルトンはツリー「%2」と異なります (ジョイント %3 個、ツリーは %4 個)。</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Cancelled: nothing was added.</source>
        <translation>キャンセルしました。何も追加されていません。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The document changed while the node was being built; nothing was added. Try again.</source>
        <translation>ノードの構築中にドキュメントが変更されたため、何も追加されていません。もう一度お試しください。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The build made no node.</source>
        <translation>構築によってノードは作成されませんでした。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>“%1” has edits its file %2 does not hold, and a pose tree takes its clips from their files. Export the clip, then build from that file.</source>
        <translation>「%1」にはファイル %2 に含まれていない編集があり、ポーズツリーはクリップをそのファイルから読み込みます。クリップをエクスポートしてから、そのファイルから構築してください。</translation>
    </message>
</context>
<context>
    <name>kinema::TreeBuildDialog</name>
    <message>
        <location filename="../app/kinema/treedialogs.cpp" line="-253"/>
        <source>&amp;Clip:</source>
        <translation>クリップ(&amp;C):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Tree:</source>
        <translation>ツリー(&amp;T):</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Parent node:</source>
        <translation>親ノード(&amp;P):</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 (tree %2)</source>
        <translation>%1 (ツリー %2)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>New tree of the clip&apos;s skeleton</source>
        <translation>クリップのスケルトンによる新しいツリー</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>None: the node becomes the tree&apos;s root</source>
        <translation>なし: ノードがツリーのルートになります</translation>
    </message>
</context>
</TS>
