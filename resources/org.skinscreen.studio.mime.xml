<?xml version="1.0" encoding="UTF-8"?>
<!-- The studio's file types (shared-mime-info), installed as
     share/mime/packages/org.skinscreen.studio.xml. Projects are named *.skinscreen; jobs
     *.job.json (what the studio's Save Tattoo Job suggests), and other JSON files are told apart
     by their "format" (the job writer puts it within the first kilobytes, after the design
     block) where the desktop sniffs a file whose name matched one type only (GLib does, Qt's
     database does not). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-skinscreen-project">
    <comment>Skin-Screen Studio project</comment>
    <comment xml:lang="de">Skin-Screen-Studio-Projekt</comment>
    <comment xml:lang="es">Proyecto de Skin-Screen Studio</comment>
    <comment xml:lang="fr">Projet Skin-Screen Studio</comment>
    <comment xml:lang="pt_BR">Projeto do Skin-Screen Studio</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.skinscreen"/>
    <magic priority="80">
      <match type="string" value="&quot;skinscreen.project&quot;" offset="0:4096"/>
    </magic>
  </mime-type>
  <mime-type type="application/x-skinscreen-job">
    <comment>Skin-Screen Studio tattoo job</comment>
    <comment xml:lang="de">Skin-Screen-Studio-Tattoo-Auftrag</comment>
    <comment xml:lang="es">Trabajo de tatuaje de Skin-Screen Studio</comment>
    <comment xml:lang="fr">Travail de tatouage Skin-Screen Studio</comment>
    <comment xml:lang="pt_BR">Trabalho de tatuagem do Skin-Screen Studio</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="x-office-document"/>
    <glob pattern="*.job.json"/>
    <magic priority="80">
      <match type="string" value="&quot;skinscreen.job&quot;" offset="0:4096"/>
    </magic>
  </mime-type>
</mime-info>
