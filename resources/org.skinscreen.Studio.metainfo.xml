<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.skinscreen.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Skin-Screen Studio</name>
  <summary>Predict, adapt and fabricate colour tattoos on any skin tone</summary>
  <description>
    <p>A design studio for tattoo artists: it predicts physically (Kubelka–Munk) how a colour
    tattoo will look on a given skin, flags colours that will not show, and drives a CNC tattoo
    machine.</p>
  </description>
  <launchable type="desktop-id">skinscreen-studio.desktop</launchable>
</component>
