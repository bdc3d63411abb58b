<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>CalibrationPlots</name>
    <message>
        <source>Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Absorption K(λ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scattering S(λ)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>380–730 nm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message>
        <source>Use skin %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use device %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>High-accuracy preview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard preview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use machine profile %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Place the tattoo (%1 mm wide)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use %1 mapping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change skin to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recolour %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>DesignLoader</name>
    <message>
        <source>&apos;%1&apos; is not a valid SVG drawing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 64 MB.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot unpack the design &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The linked design &apos;%1&apos; has changed since the project was saved; the project now uses the file as it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The trace &apos;%1&apos; is %2 × %3, not the design&apos;s shape (%4 × %5): draw it on the design&apos;s canvas.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>FabricationText</name>
    <message>
        <source>Resampling to the machine grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Baking the separation for this skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Turning colours into liftoffs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning toolpaths and writing G-code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 px, %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GamutPlot</name>
    <message>
        <source>%1 (● = bare skin)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>dashed: sRGB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gamut, a*b* projection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>L* = %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Direct</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>White-point adapted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Substrate morphing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SGCK (CIE 156)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>HPMINDE (CIE 156)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No mapping (separation only)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Preferences</name>
    <message>
        <source>A default in Preferences was skipped: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Skin-Screen Studio: predict and fabricate colour tattoos on any skin.
For the headless tools, run &apos;skinscreen --help&apos;.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin to start on (library id).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save a screenshot of the window once the preview is ready, then quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick the key colour at design pixel X,Y in the Recolour panel once the preview is ready (for --screenshot).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan a cover-up over this old tattoo (its design, a job file, or with --old-photo a photo of it healed).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The --coverup file is a photo of the healed tattoo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design, project (.skinscreen) or tattoo job to open (optional).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::Autosave</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibration target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose what to calibrate, save the target, tattoo it and measure every patch.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The machine and its inks (primaries target, plus the liftoff ramps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new skin sheet, with the current inks (skin set: five patches)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Target Files…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Folder for the Target Files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Primaries:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ramps (optional):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin set:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import the measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use Virtual Lab Measurements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate tattooing and measuring the target with the virtual lab&apos;s machine (realistic noise)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Review</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Contents</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured L*a*b*</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted L*a*b*</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measured | Predicted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 Histogram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 Table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>K and S Spectra</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. client-0412</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use it in the studio now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save to File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin id:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>My machine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo both targets on the white sheet, measure every patch keeping its SAMPLE_ID.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it on the new skin sheet and measure every patch.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2 patches)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>virtual lab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>virtual lab, Monk 5 sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Virtual-lab measurements with realistic noise.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done: mean %1, max %2 ΔE00. Continue to review the fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fit did not succeed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>primaries</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ramps</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CompareView</name>
    <message>
        <source>Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted on skin (healed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design (click or press T to see the prediction)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted (click or press T to see the design)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Out of gamut: hatched colours cannot show on this skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design | prediction (drag the divider)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ControllerSettingsView</name>
    <message>
        <source>Setting</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read Settings Again ($$)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>agrees</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupController</name>
    <message>
        <source>Reading the old tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reading the old job&apos;s G-code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Separating the old ink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning the new ink over the old (Eq. 10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Drawing the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Align Old Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set Old Tattoo&apos;s Skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old Tattoo Is a Photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old Tattoo Is Its Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove Old Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning the cover-up was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupPane</name>
    <message>
        <source>—</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupPanel</name>
    <message>
        <source>Load Old Tattoo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No cover-up: the design is tattooed on bare skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No old tattoo: load one to plan a cover-up.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The old design (as it was tattooed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A photo of the healed tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A job file of this studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The old image is:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The skin the old tattoo&apos;s separation was planned on (for an old design or job)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old tattoo planned on:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> px</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> ×</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Offset (x, y):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How strongly the new design is drawn over the old tattoo, to align them</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New design over old:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old on skin (new design over it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New, as planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New, by the rule of thumb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan ΔE00</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rule ΔE00</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning… %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The client&apos;s skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>;;Tattoo jobs (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the old tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1

Choose an image of the old design, a photo of it healed, or a job file of this studio.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Old tattoo: %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planned</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (&gt; 5 ΔE00)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>bare skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be reached over the old ink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no ink needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 of the plan (red ≥ 10)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DocumentManager</name>
    <message>
        <source>Skin-Screen projects (*.skinscreen)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1 (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The design has changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The project &apos;%1&apos; has unsaved changes. Save them first?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin-Screen Studio did not close properly. Recover the unsaved work on &apos;%1&apos; (autosaved %2)?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recovered the unsaved work on %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot import the spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; has %2 samples; there is no sample %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample &apos;%1&apos; of &apos;%2&apos; is not a skin reflectance (a value at %3 nm is %4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Soft-Proof LUT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>3D LUT (*.cube)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Preview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1 ink maps and their legend to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No colour of the design has been changed (Recolour panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait until the recoloured design has been rendered.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Recoloured Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>-recoloured.png</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An ICC profile is being built already.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export ICC Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ICC profiles (*.icc *.icm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Building the ICC profile for %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ICC profile cancelled; nothing was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1: open it in your editor&apos;s Proof Setup (absolute colorimetric shows the skin).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Exported %1. The inks reach colours lighter than this skin, so its media white is the skin made as light as the lightest of them.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::FabricationDialog</name>
    <message>
        <source>Prepare Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>light to dark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ink ids in tattooing order, comma separated, e.g. Y,M,C,K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Flat surface assumed (no height map)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Height Map…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Height Map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height maps (*.csv *.txt *.log);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the height map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Width:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left edge on the bed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Top edge on the bed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ink order:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Prepare Job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save Job…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export G-code…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Tattoo Job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattoo jobs (*.job.json *.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export G-code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>G-code (*.nc *.gcode)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot export the G-code</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height map %1: %2 x %3 points, %4 to %5 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All inks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not prepared: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimated time: %1&lt;/b&gt; (machine time; add the pauses to apply and clean each ink).&lt;br&gt;%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>G-code: %1 kB (%2 bytes per inked pixel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>e.g. C=0.1, K=0.05</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How much longer each cartridge&apos;s needle is than the calibrated one (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Functional ink: tattoo the dark parts of the design with one ink at one liftoff</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Machine Profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pixel pitch:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Line spacing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cartridge offsets:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Functional ink / liftoff:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prepare Tattoo: Cover-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Placing the added ink on the machine grid</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Cover-up:&lt;/b&gt; only the ink added over the old tattoo (pixels that need none are skipped).&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle&apos;s own time %5 (×%6).&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Trace…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An SVG path or a mask image drawn on the design&apos;s canvas: a conductive ink at one liftoff, in its own pass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Ω/□</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cured conductive ink&apos;s sheet resistance: the trace&apos;s resistance is estimated from it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No colour ink within this distance of the trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace ink / liftoff:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace width:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sheet resistance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour clearance:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Trace&lt;/b&gt; (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>: about %1 Ω at %2 Ω/□.&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (enter the ink&apos;s sheet resistance for an estimate of its resistance).&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GamutPanel</name>
    <message>
        <source>White sheet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GrblWorker</name>
    <message>
        <source>Cannot write the job log %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The serial port failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1 unreadable bytes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The controller sent nothing for %1 s.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ALARM:%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error:%1 — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A job is already running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle to start (unlock or home it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect to an idle machine to resume.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This checkpoint belongs to another job; nothing was sent.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped by the operator.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Emergency stop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the checkpoint: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not now: a job is running or the machine is not connected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(%1 bytes before the reset, dropped)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No answer from the controller on %1 (attempt %2 of %3); resetting it again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) before a job, after checking that nothing is in the way.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The controller reports its status every %1 s, not every %2 s as asked; positions and stall detection allow for it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The port was closed during the dry run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unreadable bytes from the controller: the serial line is garbled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No frame: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No air run: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle for a dry run (unlock or home it).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ink %1, line %2 &apos;%3&apos;: error:%4 — %5</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::InkLabDialog</name>
    <message>
        <source>Ink Lab — a new ink for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours closest on this skin (Eq. 11), and shows how far the gamut grows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The design&apos;s colours this skin misses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 24 ColorChecker colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CIELAB values from a file…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Targets:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bound the new ink&apos;s scattering (S ≤ 0.1, as inkjet inks)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design the Ink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use This Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Device…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save K and S…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CIELAB Targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Text files (*.txt *.csv);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read the targets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CIELAB values from %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a file of CIELAB values first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no design; choose the ColorChecker colours or a file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>finding the design&apos;s colours this skin misses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled; nothing was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 targets&lt;/b&gt;: ΔE00 mean %2 → %3, max %4 → %5&lt;br&gt;Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Nothing to gain&lt;/b&gt;: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;br&gt;The new ink&apos;s liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 inks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>with the new ink</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save K and S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>CGATS (*.txt *.cgats)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot save the spectra</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachineConsole</name>
    <message>
        <source>Filter (text in the line)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Received</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A command for the controller, e.g. $$, $#, $G, G0 Z10</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Send</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1  — %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect, and wait for the job to end, to send a command by hand.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachinePanel</name>
    <message>
        <source>↻</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh the port list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Jog speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Home</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set Work Zero</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the needle&apos;s current position X0 Y0 Z0 (touch the skin surface first)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Job…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattoo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>STOP</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hold, reset and raise the needle (Esc: emergency stop, reset at once)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Tattoo Job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattoo jobs (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connected: GRBL %1, %2-byte receive buffer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ink %1: %2 of %3 lines, %4 elapsed, about %5 left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Job finished.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, about %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No job.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattoo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The checkpoint %1 cannot be read.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ink %1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ink %1 of %2: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The job stopped: %1
The gun is off and the needle raised.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
A checkpoint was saved; fix the cause, then press Resume to continue where it stopped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>
Up to %1 mm of the path may be left untattooed near the stop (touch it up).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Job stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feed Hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Resume Feed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Job not started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active inputs: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;This job will not run:&lt;/b&gt; %1&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller: not connected; its settings are checked when the job starts.&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller: its travel, rates and accelerations ($$) fit the job.&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller notes (timing): %1&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; %5 operator pauses (not in the time)&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Pre-flight&lt;/b&gt;&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)&lt;br&gt;Ink order: %7&lt;br&gt;Estimated machine time: %8 (plus applying and cleaning each ink)&lt;br&gt;Surface: %9&lt;br&gt;Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s&lt;br&gt;&lt;br&gt;Is work zero set on the skin surface, the skin fixed, and the first ink applied?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace the outline of where the job tattoos at the safe height, gun off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bounding box</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Convex hull</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Air Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the whole job at the safe height with the gun off: the route and its time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dry Run ($C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stream the job in GRBL&apos;s check mode: the controller parses every line, nothing moves</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gun speed override (GRBL&apos;s spindle override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feed override (GRBL&apos;s feed override)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Messages</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Console</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Controller Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Overrides: feed %1 %, gun %2 %.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The dry run stopped after %1 lines: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dry run: the controller accepted all %1 lines in check mode.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dry run: the controller refused %1 of %2 lines:
%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dry Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Frame traced.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Air run finished.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Framing the job (convex hull) at the safe height, gun off…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Framing the job (bounding box) at the safe height, gun off…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Air run: the whole job at the safe height, gun off…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Dry run in check mode ($C): nothing moves…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Feed %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gun %1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 stopped: %2
The gun is off and the needle raised.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>air run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6&lt;br&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, about %1 Ω when cured</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MainWindow</name>
    <message>
        <source>The client&apos;s skin (substrate)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop computing the preview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load &amp;Skin File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Skin (Substrate) File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Substrates (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load &amp;Device File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Device File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Skin-Screen Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Skin-Screen Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predicts how a colour tattoo will look on a given skin (Kubelka–Munk with the skin as one more ink) and prepares it for a CNC tattoo machine.&lt;/p&gt;&lt;p&gt;The bundled device is a virtual reference until you calibrate your own machine.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sample design. Open your own with File ▸ Open or drop it here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How colours the skin cannot show are brought into its gamut</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Split</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Toggle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Out of gamut</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 heat map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> Mapping: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> View: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;High-Accuracy Preview (65³ LUT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Calibrate the machine and inks, or add a skin, from measured patches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prepare &amp;Tattoo Job…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+T</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Size and place the design on the bed, plan the toolpaths and see the time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The job could not be saved for the machine: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Job ready in the Machine panel (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Design or Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a design to start a new project, or a saved project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Soft-Proof &amp;LUT (.cube)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load &amp;Machine Profile…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine profiles (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] on %2 — Skin-Screen Studio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Measured Skin Spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Measured &amp;Spectrum…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Prediction (16-bit PNG/TIFF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Ink Maps (concentration and liftoff, 16-bit TIFF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Ink Maps into</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tattoo &amp;Job…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prepare the job, then save it or export plain G-code from the dialog</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+=</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit in Window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (1:1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;Ruler (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A ruler in mm at the tattoo&apos;s size on the bed (Prepare Tattoo Job sets the size)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences saved; they apply to new projects (the language after a restart).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recolour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Recoloured Design (PNG/TIFF)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The design with the colours changed in the Recolour panel, at its size, with its transparency</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cover-up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan a C&amp;over-up…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot prepare the cover-up job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The cover-up has not been planned.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Replicate Skin…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Ink Lab…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot use the image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use %1 as the design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>I&amp;CC Profile for Soft-Proofing…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity soft-proof with it in their Proof Setup</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Loaded the job %1 into the Machine panel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PhotoPickView</name>
    <message>
        <source>Open a photo of the client&apos;s skin</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreferencesDialog</name>
    <message>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the bundled reference device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the default machine profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default &amp;device:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default Device</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default &amp;machine profile:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default Machine Profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Default &amp;mapping:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Standard (33³ LUT)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>High accuracy (65³ LUT, slower)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Preview:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Millimetres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Inches</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ruler &amp;units:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>System language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new language applies when the studio is restarted. Devices, profiles, mapping and preview apply to new projects.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreviewController</name>
    <message>
        <source>Preparing %1 on %2…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Preview cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area cannot show</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourController</name>
    <message numerus="yes">
        <source>%n key colour(s) in %1 triad(s); %2 % of the pixels farther than 10 ΔE00 from their sail</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Pick an inked pixel of the design.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourPanel</name>
    <message>
        <source>will not show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shifted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>merges with another key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fitting the design&apos;s key colours…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Share</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>On this skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each key colour of the design: left half as drawn, right half as it will look healed on this skin. Click one, or click the design, to get replacements.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> ΔE00</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How different from the old colour a replacement must be</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How far from the bare skin a replacement must be to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Differ from the old colour by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stand out from the skin by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick Colour…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a colour by hand; it is taken to the nearest colour the inks make on this skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the design&apos;s own colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(waiting for the preview)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shows (%1 ΔE00 from the skin)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n key colour(s) will not look right on this skin (hatched on the canvas). Click one to get replacements.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Every key colour shows on this skin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a key colour, here or on the design, for replacements.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No replacement: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replacements for %1 (hover to preview, click to use):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Paint %1; it shows as L* %2 a* %3 b* %4.
Score %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys.
%7 ΔE00 from the old colour, %8 ΔE00 from the skin.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a key colour first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Colour for %1 (the nearest the inks make on this skin is used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ReplicateDialog</name>
    <message>
        <source>Replicate Skin on %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance the photo (optional).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photo (white-balanced)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicted on the skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Photo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use as Design</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Photo of the Skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot open the photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>White reference at %1, %2. Click elsewhere to move it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Replicating…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;b&gt;ΔE00 of the prediction against the photo&lt;/b&gt;: mean %1, std %2, max %3 over %4 pixels.&lt;br&gt;Outside the shadows below the gamut&apos;s L* %5 (%6 % of the pixels, which no ink reaches): mean %7, std %8, max %9.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinFromPhotoDialog</name>
    <message>
        <source>Pick the Skin from a Photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Photo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Photo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick &amp;bare skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick a &amp;white or grey reference (optional)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click or drag over bare skin in the photo.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Client skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name of this skin in the studio and in the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use This Skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, white-balanced on the reference</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinPanel</name>
    <message>
        <source>The client&apos;s skin as the studio predicts on it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search skins (Monk, TCS, your own)…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click a swatch to predict on that skin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Click bare skin in a photo of the client (optionally a white card for white balance)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import &amp;Spectrum…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A spectrometer&apos;s measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::StudioDocument</name>
    <message>
        <source>Sample: fish</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
