<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types Kinema opens that shared-mime-info does not define (it
     has glTF as model/gltf-binary and model/gltf+json, and neither BVH,
     Collada nor FBX). FBX has no registered or customary type, so it is not
     claimed here. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-kinema-project">
    <comment>Kinema project</comment>
    <comment xml:lang="de">Kinema-Projekt</comment>
    <comment xml:lang="ja">Kinema プロジェクト</comment>
    <generic-icon name="x-office-document"/>
    <!-- modules/document/projectfile.cpp writes one CBOR map whose first
         entry is "format": "kinema-project": after the map's one-byte head
         come text(6) "format" and text(14) "kinema-project". -->
    <magic priority="80">
      <match type="string" offset="1" value="\x66format\x6ekinema-project"/>
    </magic>
    <glob pattern="*.kinema"/>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>BVH motion capture</comment>
    <comment xml:lang="de">BVH-Motion-Capture</comment>
    <comment xml:lang="ja">BVH モーションキャプチャ</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>Biovision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <magic priority="50">
      <match type="string" offset="0" value="HIERARCHY"/>
    </magic>
    <glob pattern="*.bvh"/>
  </mime-type>
  <mime-type type="model/vnd.collada+xml">
    <comment>COLLADA 3D model</comment>
    <comment xml:lang="de">COLLADA-3D-Modell</comment>
    <comment xml:lang="ja">COLLADA 3D モデル</comment>
    <acronym>COLLADA</acronym>
    <expanded-acronym>Collaborative Design Activity</expanded-acronym>
    <sub-class-of type="application/xml"/>
    <root-XML namespaceURI="http://www.collada.org/2005/11/COLLADASchema" localName="COLLADA"/>
    <root-XML namespaceURI="http://www.collada.org/2008/03/COLLADASchema" localName="COLLADA"/>
    <glob pattern="*.dae"/>
  </mime-type>
</mime-info>
