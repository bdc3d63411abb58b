<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata (https://www.freedesktop.org/software/appstream/docs/). Checked by the
     desktop_integration test with `appstreamcli validate - -pedantic`; the newest release must be
     the project's version (CMakeLists.txt). -->
<component type="desktop-application">
  <id>org.skinscreen.studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Skin-Screen Studio</name>
  <summary>Predict, adapt and fabricate colour tattoos on any skin tone</summary>
  <description>
    <p>
      A design studio for tattoo artists. It predicts, physically, how a colour tattoo will look
      once healed on a given skin, helps adapt the design to that skin, and drives a CNC tattoo
      machine to put it there.
    </p>
    <ul>
      <li>Live, gamut-mapped preview of the healed tattoo on a measured, picked or Monk-scale skin</li>
      <li>Colours that will not show are flagged; one click proposes harmonious replacements that do</li>
      <li>Cover-ups planned with the old tattoo's ink accounted for</li>
      <li>Soft-proofing in other editors with a .cube LUT or an ICC output profile</li>
      <li>Per-ink liftoff maps and toolpaths streamed to a GRBL controller, with framing, dry runs and resume</li>
      <li>Calibration of inks and skins from a few spectrometer-measured patches</li>
    </ul>
    <p>
      Underneath sits a spectral Kubelka–Munk model with the skin treated as one more ink.
      Everything the studio computes is also available on the command line (skinscreen).
    </p>
  </description>
  <launchable type="desktop-id">org.skinscreen.studio.desktop</launchable>
  <url type="homepage">https://example.invalid/skinscreen</url>
  <url type="bugtracker">https://example.invalid/skinscreen/issues</url>
  <developer_name>Skin-Screen Studio developers</developer_name>
  <screenshots>
    <screenshot type="default">
      <caption>The predicted healed tattoo beside the design, on Monk 8</caption>
      <image>https://example.invalid/skinscreen/docs/images/studio.png</image>
    </screenshot>
  </screenshots>
  <categories>
    <category>Graphics</category>
    <category>2DGraphics</category>
  </categories>
  <keywords>
    <keyword>tattoo</keyword>
    <keyword>skin</keyword>
    <keyword>colour</keyword>
    <keyword>CNC</keyword>
    <keyword>GRBL</keyword>
  </keywords>
  <provides>
    <binary>skinscreen-studio</binary>
    <binary>skinscreen</binary>
    <mediatype>application/x-skinscreen-project</mediatype>
    <mediatype>application/x-skinscreen-job</mediatype>
  </provides>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-17">
      <description>
        <p>The first release: the preview on any skin, recolouring, cover-ups, the lab, ICC
        soft-proofing and GRBL machine control.</p>
      </description>
    </release>
  </releases>
</component>
