<?xml version="1.0" encoding="UTF-8"?>
<!-- The file types Kinema opens (shared-mime-info): motion captures in BVH and Kinema's curve sets.
     Installed as share/mime/packages/io.github.kinema.Kinema.xml; the .desktop file names both types. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="text/x-bvh">
    <comment>BVH motion capture</comment>
    <comment xml:lang="zh_CN">BVH 动作捕捉</comment>
    <acronym>BVH</acronym>
    <expanded-acronym>Biovision Hierarchy</expanded-acronym>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <magic priority="50">
      <match type="string" value="HIERARCHY" offset="0"/>
    </magic>
    <glob pattern="*.bvh"/>
  </mime-type>
  <mime-type type="application/x-kinema-curve-set">
    <comment>Kinema curve set</comment>
    <comment xml:lang="zh_CN">Kinema 曲线集</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.cset"/>
  </mime-type>
</mime-info>
