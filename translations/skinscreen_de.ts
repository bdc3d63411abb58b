<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>CalibrationPlots</name>
    <message>
        <source>Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)</source>
        <translation>Skin-Screen-Testtafel %1, %2 Felder, %3 x %4 mm (Bettursprung oben links)</translation>
    </message>
    <message>
        <source>Absorption K(λ)</source>
        <translation>Absorption K(λ)</translation>
    </message>
    <message>
        <source>Scattering S(λ)</source>
        <translation>Streuung S(λ)</translation>
    </message>
    <message>
        <source>380–730 nm</source>
        <translation>380–730 nm</translation>
    </message>
    <message>
        <source>sheet</source>
        <translation>Bogen</translation>
    </message>
    <message>
        <source>ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)</source>
        <translation>ΔE00 je Feld: Mittel %1, Std.-abw. %2, max. %3 (%4 Felder)</translation>
    </message>
</context>
<context>
    <name>ClientProof</name>
    <message>
        <source>A prediction by Skin-Screen Studio of the healed tattoo on this skin. Healed colours also depend on aftercare, sun and time; the photo&apos;s lighting is kept. %1</source>
        <translation>Eine Vorhersage des abgeheilten Tattoos auf dieser Haut durch Skin-Screen Studio. Die abgeheilten Farben hängen auch von Pflege, Sonne und Zeit ab; die Beleuchtung des Fotos bleibt erhalten. %1</translation>
    </message>
    <message>
        <source>Tattoo proof: %1</source>
        <translation>Tattoo-Entwurf: %1</translation>
    </message>
    <message>
        <source>For %1</source>
        <translation>Für %1</translation>
    </message>
    <message>
        <source>On your skin, as it will heal (predicted)</source>
        <translation>Auf Ihrer Haut, wie es abheilen wird (Vorhersage)</translation>
    </message>
    <message>
        <source>As drawn</source>
        <translation>Wie gezeichnet</translation>
    </message>
    <message>
        <source>Predicted on %1</source>
        <translation>Vorhersage auf %1</translation>
    </message>
    <message>
        <source>Size: %1 × %2 mm</source>
        <translation>Größe: %1 × %2 mm</translation>
    </message>
    <message>
        <source>Skin: %1 (L* %2, a* %3, b* %4)</source>
        <translation>Haut: %1 (L* %2, a* %3, b* %4)</translation>
    </message>
    <message>
        <source>Colour mapping: %1</source>
        <translation>Farbabbildung: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: %1</source>
        <translation>Geschätzte Maschinenzeit: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: not known</source>
        <translation>Geschätzte Maschinenzeit: unbekannt</translation>
    </message>
    <message>
        <source>The colours: as drawn and as they will heal on %1</source>
        <translation>Die Farben: wie gezeichnet und wie sie auf %1 abheilen werden</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin.</source>
        <translation>Jede Farbe des Motivs ist auf dieser Haut sichtbar.</translation>
    </message>
    <message>
        <source>Colours that will not heal as drawn on this skin: %1 of %2. The artist can propose others that show.</source>
        <translation>Farben, die auf dieser Haut nicht wie gezeichnet abheilen: %1 von %2. Der Künstler kann andere vorschlagen, die sichtbar sind.</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): shows</source>
        <translation>%1 (%2 % des Motivs): sichtbar</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): a problem hue</source>
        <translation>%1 (%2 % des Motivs): ein Problemfarbton</translation>
    </message>
    <message>
        <source>Left: the colour as drawn. Right: as it is predicted to heal on this skin.</source>
        <translation>Links: die Farbe wie gezeichnet. Rechts: wie sie auf dieser Haut voraussichtlich abheilt.</translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message>
        <source>Use skin %1</source>
        <translation>Haut %1 verwenden</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>%1 öffnen</translation>
    </message>
    <message>
        <source>Use device %1</source>
        <translation>Gerät %1 verwenden</translation>
    </message>
    <message>
        <source>High-accuracy preview</source>
        <translation>Genaue Vorschau</translation>
    </message>
    <message>
        <source>Standard preview</source>
        <translation>Standardvorschau</translation>
    </message>
    <message>
        <source>Use machine profile %1</source>
        <translation>Maschinenprofil %1 verwenden</translation>
    </message>
    <message>
        <source>Place the tattoo (%1 mm wide)</source>
        <translation>Tattoo platzieren (%1 mm breit)</translation>
    </message>
    <message>
        <source>Use %1 mapping</source>
        <translation>Abbildung %1 verwenden</translation>
    </message>
    <message>
        <source>Change skin to %1</source>
        <translation>Haut zu %1 wechseln</translation>
    </message>
    <message>
        <source>Recolour %1 → %2</source>
        <translation>%1 → %2 umfärben</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Farben zurücksetzen</translation>
    </message>
</context>
<context>
    <name>DesignLoader</name>
    <message>
        <source>&apos;%1&apos; is not a valid SVG drawing.</source>
        <translation>„%1“ ist keine gültige SVG-Zeichnung.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 64 MB.</source>
        <translation>„%1“ ist größer als 64 MB.</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;All files (*)</source>
        <translation>Motive (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot unpack the design &apos;%1&apos;: %2</source>
        <translation>Das Motiv „%1“ kann nicht entpackt werden: %2</translation>
    </message>
    <message>
        <source>The linked design &apos;%1&apos; has changed since the project was saved; the project now uses the file as it is.</source>
        <translation>Das verknüpfte Motiv „%1“ wurde seit dem Speichern des Projekts geändert; das Projekt verwendet die Datei jetzt, wie sie ist.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>The trace &apos;%1&apos; is %2 × %3, not the design&apos;s shape (%4 × %5): draw it on the design&apos;s canvas.</source>
        <translation>Die Leiterbahn „%1“ ist %2 × %3, nicht im Format des Motivs (%4 × %5): Zeichnen Sie sie auf der Leinwand des Motivs.</translation>
    </message>
    <message>
        <source>it has no colour space &apos;%1&apos;</source>
        <translation>er hat keinen Farbraum „%1“</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as &apos;%3&apos; of the built-in config.</source>
        <translation>Die OpenColorIO-Konfiguration „%1“ ist nicht verwendbar (%2); das Motiv wird als „%3“ der eingebauten Konfiguration gelesen.</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as its file says.</source>
        <translation>Die OpenColorIO-Konfiguration „%1“ ist nicht verwendbar (%2); das Motiv wird so gelesen, wie seine Datei es angibt.</translation>
    </message>
    <message>
        <source>The built-in OpenColorIO config has no colour space &apos;%1&apos;; the design is read as its file says.</source>
        <translation>Die eingebaute OpenColorIO-Konfiguration hat keinen Farbraum „%1“; das Motiv wird so gelesen, wie seine Datei es angibt.</translation>
    </message>
</context>
<context>
    <name>FabricationText</name>
    <message>
        <source>%1: %2 px, %3</source>
        <translation>%1: %2 px, %3</translation>
    </message>
</context>
<context>
    <name>GamutPlot</name>
    <message>
        <source>%1 (● = bare skin)</source>
        <translation>%1 (● = bloße Haut)</translation>
    </message>
    <message>
        <source>dashed: sRGB</source>
        <translation>gestrichelt: sRGB</translation>
    </message>
    <message>
        <source>Gamut, a*b* projection</source>
        <translation>Gamut, a*b*-Projektion</translation>
    </message>
    <message>
        <source>L* = %1</source>
        <translation>L* = %1</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Direct</source>
        <translation>Direkt</translation>
    </message>
    <message>
        <source>White-point adapted</source>
        <translation>Weißpunktangepasst</translation>
    </message>
    <message>
        <source>Substrate morphing</source>
        <translation>Substrat-Morphing</translation>
    </message>
    <message>
        <source>SGCK (CIE 156)</source>
        <translation>SGCK (CIE 156)</translation>
    </message>
    <message>
        <source>HPMINDE (CIE 156)</source>
        <translation>HPMINDE (CIE 156)</translation>
    </message>
    <message>
        <source>No mapping (separation only)</source>
        <translation>Keine Abbildung (nur Separation)</translation>
    </message>
</context>
<context>
    <name>Preferences</name>
    <message>
        <source>A default in Preferences was skipped: %1</source>
        <translation>Eine Voreinstellung wurde übersprungen: %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Skin-Screen Studio: predict and fabricate colour tattoos on any skin.
For the headless tools, run &apos;skinscreen --help&apos;.</source>
        <translation>Skin-Screen Studio: Farbtattoos auf jeder Haut vorhersagen und fertigen.
Für die Kommandozeilenwerkzeuge: „skinscreen --help“.</translation>
    </message>
    <message>
        <source>Skin to start on (library id).</source>
        <translation>Haut für den Start (Bibliotheks-ID).</translation>
    </message>
    <message>
        <source>Save a screenshot of the window once the preview is ready, then quit.</source>
        <translation>Ein Bildschirmfoto des Fensters speichern, sobald die Vorschau fertig ist, dann beenden.</translation>
    </message>
    <message>
        <source>Pick the key colour at design pixel X,Y in the Recolour panel once the preview is ready (for --screenshot).</source>
        <translation>Die Hauptfarbe am Motivpixel X,Y im Umfärben-Bereich wählen, sobald die Vorschau fertig ist (für --screenshot).</translation>
    </message>
    <message>
        <source>Plan a cover-up over this old tattoo (its design, a job file, or with --old-photo a photo of it healed).</source>
        <translation>Ein Cover-up über diesem alten Tattoo planen (sein Motiv, eine Auftragsdatei oder mit --old-photo ein Foto des verheilten Tattoos).</translation>
    </message>
    <message>
        <source>The --coverup file is a photo of the healed tattoo.</source>
        <translation>Die --coverup-Datei ist ein Foto des verheilten Tattoos.</translation>
    </message>
    <message>
        <source>Design, project (.skinscreen) or tattoo job to open (optional).</source>
        <translation>Zu öffnendes Motiv, Projekt (.skinscreen) oder Tattoo-Auftrag (optional).</translation>
    </message>
    <message>
        <source>Try the design on this photo of the client&apos;s skin (Tools ▸ Try On…).</source>
        <translation>Das Motiv auf diesem Foto der Haut des Kunden anprobieren (Werkzeuge ▸ Anprobe…).</translation>
    </message>
    <message>
        <source>Start in this view mode: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on or ageing.</source>
        <translation>In diesem Ansichtsmodus starten: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on oder ageing.</translation>
    </message>
</context>
<context>
    <name>skinscreen</name>
    <message>
        <source>calibration cancelled; nothing was changed</source>
        <translation>Kalibrierung abgebrochen; nichts wurde geändert</translation>
    </message>
    <message>
        <source>%1:%2: SAMPLE_ID &apos;%3&apos; is not a patch of the %4 target; is this the measurement of another target?</source>
        <translation>%1:%2: SAMPLE_ID „%3“ ist kein Feld der Testtafel %4; ist das die Messung einer anderen Testtafel?</translation>
    </message>
    <message>
        <source>%1: %2 patch(es) of the %3 target are not measured (%4); measure every patch, then import again</source>
        <translation>%1: %2 Feld(er) der Testtafel %3 sind nicht gemessen (%4); messen Sie jedes Feld und importieren Sie erneut</translation>
    </message>
    <message>
        <source>Eq. 4 needs measurements of the primaries target</source>
        <translation>Gl. 4 braucht Messungen der Primärfarben-Testtafel</translation>
    </message>
    <message>
        <source>the target has %1 inks but the prior device %2</source>
        <translation>die Testtafel hat %1 Farben, das bisherige Gerät aber %2</translation>
    </message>
    <message>
        <source>Eq. 4 needs the bare substrate patch</source>
        <translation>Gl. 4 braucht das Feld des bloßen Substrats</translation>
    </message>
    <message>
        <source>Eq. 4 needs every ink alone at its strongest level</source>
        <translation>Gl. 4 braucht jede Farbe allein in ihrer stärksten Stufe</translation>
    </message>
    <message>
        <source>too few patches for Eq. 4: %1</source>
        <translation>zu wenige Felder für Gl. 4: %1</translation>
    </message>
    <message>
        <source>the ink fit (Eq. 4) did not converge within %1 iterations from any of %2 starts (%3); the current device is unchanged. Check that the measurements belong to this target and its liftoffs, or allow more iterations</source>
        <translation>die Farbanpassung (Gl. 4) konvergierte nicht in %1 Iterationen aus keinem von %2 Startpunkten (%3); das aktuelle Gerät bleibt unverändert. Prüfen Sie, ob die Messungen zu dieser Testtafel und ihren Liftoffs gehören, oder erlauben Sie mehr Iterationen</translation>
    </message>
    <message>
        <source>no target</source>
        <translation>keine Testtafel</translation>
    </message>
    <message>
        <source>cross-validation needs at least 2 folds</source>
        <translation>Kreuzvalidierung braucht mindestens 2 Teilmengen</translation>
    </message>
    <message>
        <source>fewer patches than folds</source>
        <translation>weniger Felder als Teilmengen</translation>
    </message>
    <message>
        <source>Eq. 5 needs measurements of the ramps target</source>
        <translation>Gl. 5 braucht Messungen der Rampen-Testtafel</translation>
    </message>
    <message>
        <source>the ramps target and the device have different inks</source>
        <translation>Rampen-Testtafel und Gerät haben verschiedene Farben</translation>
    </message>
    <message>
        <source>the liftoff model of ink %1 could not be fitted: its ramp must show less ink at larger liftoffs over at least three patches; the device is unchanged</source>
        <translation>das Liftoff-Modell der Farbe %1 ließ sich nicht anpassen: ihre Rampe muss über mindestens drei Felder bei größerem Liftoff weniger Farbe zeigen; das Gerät bleibt unverändert</translation>
    </message>
    <message>
        <source>Eq. 6 needs measurements of the skin target</source>
        <translation>Gl. 6 braucht Messungen der Haut-Testtafel</translation>
    </message>
    <message>
        <source>the skin target and the device have different inks</source>
        <translation>Haut-Testtafel und Gerät haben verschiedene Farben</translation>
    </message>
    <message>
        <source>the skin target has no bare patch</source>
        <translation>die Haut-Testtafel hat kein bloßes Feld</translation>
    </message>
    <message>
        <source>the skin fit (Eq. 6) did not converge (%1); the library is unchanged</source>
        <translation>die Hautanpassung (Gl. 6) konvergierte nicht (%1); die Bibliothek bleibt unverändert</translation>
    </message>
    <message>
        <source>ink %1: the level concentrations do not fall with liftoff, so no liftoff model fits; measure the ramps target too</source>
        <translation>Farbe %1: die Konzentrationen der Stufen sinken nicht mit dem Liftoff, daher passt kein Liftoff-Modell; messen Sie auch die Rampen-Testtafel</translation>
    </message>
    <message>
        <source>the fitted device is not usable: %1</source>
        <translation>das angepasste Gerät ist nicht verwendbar: %1</translation>
    </message>
    <message>
        <source>the calibration needs the measurements of the primaries target</source>
        <translation>die Kalibrierung braucht die Messungen der Primärfarben-Testtafel</translation>
    </message>
    <message>
        <source>%1 (the ramps measurements; remove them to calibrate from the primaries alone)</source>
        <translation>%1 (die Rampenmessungen; entfernen Sie sie, um nur aus den Primärfarben zu kalibrieren)</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1, Zeile %2: %3</translation>
    </message>
    <message>
        <source>expected three numbers L*, a*, b*</source>
        <translation>drei Zahlen L*, a*, b* erwartet</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>„%1“ ist keine Zahl</translation>
    </message>
    <message>
        <source>L* must be 0-100 and a*, b* within ±200</source>
        <translation>L* muss 0–100 sein und a*, b* innerhalb ±200</translation>
    </message>
    <message>
        <source>more than 1000 targets</source>
        <translation>mehr als 1000 Zielfarben</translation>
    </message>
    <message>
        <source>%1: no CIELAB targets</source>
        <translation>%1: keine CIELAB-Zielfarben</translation>
    </message>
    <message>
        <source>the ink lab needs at least one target colour</source>
        <translation>das Farblabor braucht mindestens eine Zielfarbe</translation>
    </message>
    <message>
        <source>the device already has %1 inks, the most the studio handles</source>
        <translation>das Gerät hat bereits %1 Farben, so viele wie das Studio höchstens verarbeitet</translation>
    </message>
    <message>
        <source>the ink lab&apos;s bounds must be positive (c ≤ 1)</source>
        <translation>die Grenzen des Farblabors müssen positiv sein (c ≤ 1)</translation>
    </message>
    <message>
        <source>a target colour is not a number</source>
        <translation>eine Zielfarbe ist keine Zahl</translation>
    </message>
    <message>
        <source>the device already has an ink &apos;%1&apos;</source>
        <translation>das Gerät hat bereits eine Farbe „%1“</translation>
    </message>
    <message>
        <source>the ink lab was cancelled</source>
        <translation>das Farblabor wurde abgebrochen</translation>
    </message>
    <message>
        <source>calibration target layout: patches must be 2-50 mm with gaps of 0-50 mm</source>
        <translation>Anordnung der Testtafel: Felder müssen 2–50 mm groß sein, mit Abständen von 0–50 mm</translation>
    </message>
    <message>
        <source>the %1 target needs %2 x %3 mm but the bed is %4 x %5 mm; use smaller patches or gaps</source>
        <translation>die Testtafel %1 braucht %2 x %3 mm, das Bett misst aber %4 x %5 mm; verwenden Sie kleinere Felder oder Abstände</translation>
    </message>
    <message>
        <source>the ramp step must be 0.01-1 mm</source>
        <translation>der Rampenschritt muss 0,01–1 mm betragen</translation>
    </message>
    <message>
        <source>unknown target kind</source>
        <translation>unbekannte Art von Testtafel</translation>
    </message>
    <message>
        <source>colour to upsample is not finite</source>
        <translation>die hochzurechnende Farbe ist nicht endlich</translation>
    </message>
    <message>
        <source>colour to upsample needs 0 &lt; L* ≤ 100, has L* = %1</source>
        <translation>die hochzurechnende Farbe braucht 0 &lt; L* ≤ 100, hat L* = %1</translation>
    </message>
    <message>
        <source>%1:%2: expected %3 columns, found %4</source>
        <translation>%1:%2: %3 Spalten erwartet, %4 gefunden</translation>
    </message>
    <message>
        <source>%1:%2: column &apos;%3&apos;: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: Spalte „%3“: „%4“ ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: die Datei ist leer</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s offset and scale must be finite, the scale positive</source>
        <translation>Versatz und Maßstab des alten Tattoos müssen endlich sein, der Maßstab positiv</translation>
    </message>
    <message>
        <source>the new design is empty</source>
        <translation>das neue Motiv ist leer</translation>
    </message>
    <message>
        <source>the old tattoo is empty</source>
        <translation>das alte Tattoo ist leer</translation>
    </message>
    <message>
        <source>the old tattoo is %1 x %2 pixels and the new design %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>das alte Tattoo hat %1 x %2 Pixel und das neue Motiv %3 x %4: geben Sie Versatz und Maßstab des alten auf dem neuen an</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>the skin&apos;s mixer and the device have different inks</source>
        <translation>der Mischer der Haut und das Gerät haben verschiedene Farben</translation>
    </message>
    <message>
        <source>the old job was made for the device &apos;%1&apos; and the cover-up uses &apos;%2&apos;: choose the device the old tattoo was made with</source>
        <translation>der alte Auftrag wurde für das Gerät „%1“ erstellt, das Cover-up verwendet „%2“: wählen Sie das Gerät, mit dem das alte Tattoo gestochen wurde</translation>
    </message>
    <message>
        <source>the old job has an ink &apos;%1&apos; that the device &apos;%2&apos; does not: choose the device the old tattoo was made with</source>
        <translation>der alte Auftrag hat eine Farbe „%1“, die das Gerät „%2“ nicht hat: wählen Sie das Gerät, mit dem das alte Tattoo gestochen wurde</translation>
    </message>
    <message>
        <source>the old job is %1 x %2 machine pixels, a different shape from the new design&apos;s %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>der alte Auftrag hat %1 x %2 Maschinenpixel, eine andere Form als das neue Motiv mit %3 x %4: geben Sie Versatz und Maßstab des alten auf dem neuen an</translation>
    </message>
    <message>
        <source>the old ink is not on the new design&apos;s grid</source>
        <translation>die alte Farbe liegt nicht auf dem Raster des neuen Motivs</translation>
    </message>
    <message>
        <source>the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device</source>
        <translation>das alte Tattoo wurde mit %1 Farben geplant und das Cover-up hat %2: beide müssen dasselbe Gerät verwenden</translation>
    </message>
    <message>
        <source>the cover-up plan is empty</source>
        <translation>der Cover-up-Plan ist leer</translation>
    </message>
    <message>
        <source>the cover-up was planned for another device</source>
        <translation>das Cover-up wurde für ein anderes Gerät geplant</translation>
    </message>
    <message>
        <source>the cover-up adds no ink anywhere: the old tattoo already shows the new design as closely as the inks can</source>
        <translation>das Cover-up fügt nirgends Farbe hinzu: das alte Tattoo zeigt das neue Motiv bereits so genau, wie die Farben es können</translation>
    </message>
    <message>
        <source>machine profile: %1</source>
        <translation>Maschinenprofil: %1</translation>
    </message>
    <message>
        <source>bed_mm must be two positive sizes up to 2000 mm</source>
        <translation>bed_mm müssen zwei positive Maße bis 2000 mm sein</translation>
    </message>
    <message>
        <source>pixel_pitch_mm must be 0.02-5</source>
        <translation>pixel_pitch_mm muss 0,02–5 sein</translation>
    </message>
    <message>
        <source>line_spacing_mm must be 0.02-5</source>
        <translation>line_spacing_mm muss 0,02–5 sein</translation>
    </message>
    <message>
        <source>tattoo_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>tattoo_feed_mm_per_min muss positiv sein und darf max_feed_mm_per_min nicht übersteigen</translation>
    </message>
    <message>
        <source>rapid and Z feeds must be positive, Z feed not above the maximum</source>
        <translation>Eilgang- und Z-Vorschub müssen positiv sein, der Z-Vorschub nicht über dem Maximum</translation>
    </message>
    <message>
        <source>accelerations must be positive</source>
        <translation>Beschleunigungen müssen positiv sein</translation>
    </message>
    <message>
        <source>junction_deviation_mm must be 0-1 mm</source>
        <translation>junction_deviation_mm muss 0–1 mm sein</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; min &lt; max &lt; 20 mm</source>
        <translation>die Liftoff-Grenzen müssen 0 &lt; min &lt; max &lt; 20 mm erfüllen</translation>
    </message>
    <message>
        <source>safe_height_mm must be above the largest liftoff</source>
        <translation>safe_height_mm muss über dem größten Liftoff liegen</translation>
    </message>
    <message>
        <source>hover_height_mm must be at least 0.5 mm above the largest liftoff and below the safe height</source>
        <translation>hover_height_mm muss mindestens 0,5 mm über dem größten Liftoff und unter der Sicherheitshöhe liegen</translation>
    </message>
    <message>
        <source>hover_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>hover_feed_mm_per_min muss positiv sein und darf max_feed_mm_per_min nicht übersteigen</translation>
    </message>
    <message>
        <source>hover_max_gap_mm must be 0-1000 mm</source>
        <translation>hover_max_gap_mm muss 0–1000 mm sein</translation>
    </message>
    <message>
        <source>max_z_mm must be at least the safe height</source>
        <translation>max_z_mm muss mindestens die Sicherheitshöhe sein</translation>
    </message>
    <message>
        <source>z_step_mm must be 0.001-0.1 mm and well below the pixel pitch</source>
        <translation>z_step_mm muss 0,001–0,1 mm sein und deutlich unter dem Pixelabstand liegen</translation>
    </message>
    <message>
        <source>gun_spindle_s must be 1-100000</source>
        <translation>gun_spindle_s muss 1–100000 sein</translation>
    </message>
    <message>
        <source>gun_spin_up_s must be 0-10 s</source>
        <translation>gun_spin_up_s muss 0–10 s sein</translation>
    </message>
    <message>
        <source>machine profile: cartridge Z offset of ink &apos;%1&apos; must be within +-1 mm</source>
        <translation>Maschinenprofil: der Z-Versatz der Kartusche für Farbe „%1“ muss innerhalb ±1 mm liegen</translation>
    </message>
    <message>
        <source>the design is empty</source>
        <translation>das Motiv ist leer</translation>
    </message>
    <message>
        <source>the design needs a positive width in mm and a finite position</source>
        <translation>das Motiv braucht eine positive Breite in mm und eine endliche Position</translation>
    </message>
    <message>
        <source>the design is smaller than one needle footprint; make it larger</source>
        <translation>das Motiv ist kleiner als ein Nadelabdruck; vergrößern Sie es</translation>
    </message>
    <message>
        <source>the design (%1 x %2 mm at %3, %4 mm) does not fit on the %5 x %6 mm bed; make it smaller or move it</source>
        <translation>das Motiv (%1 x %2 mm bei %3, %4 mm) passt nicht auf das Bett von %5 x %6 mm; verkleinern oder verschieben Sie es</translation>
    </message>
    <message>
        <source>the functional-ink liftoff must be within the machine&apos;s %1-%2 mm</source>
        <translation>der Liftoff der Funktionsfarbe muss innerhalb der %1–%2 mm der Maschine liegen</translation>
    </message>
    <message>
        <source>%1: a height map needs at least a 2 x 2 grid of points</source>
        <translation>%1: eine Höhenkarte braucht mindestens ein Raster von 2 x 2 Punkten</translation>
    </message>
    <message>
        <source>%1: the points are not a complete regular grid (%2 x positions, %3 y positions, %4 points)</source>
        <translation>%1: die Punkte bilden kein vollständiges regelmäßiges Raster (%2 x-Positionen, %3 y-Positionen, %4 Punkte)</translation>
    </message>
    <message>
        <source>%1: x positions are not evenly spaced</source>
        <translation>%1: die x-Positionen sind nicht gleichmäßig verteilt</translation>
    </message>
    <message>
        <source>%1: y positions are not evenly spaced</source>
        <translation>%1: die y-Positionen sind nicht gleichmäßig verteilt</translation>
    </message>
    <message>
        <source>%1:%2: a second point at the same x, y</source>
        <translation>%1:%2: ein zweiter Punkt an derselben Stelle x, y</translation>
    </message>
    <message>
        <source>%1: the surface varies by %2 mm; a height map in millimetres should vary by a few mm at most</source>
        <translation>%1: die Oberfläche schwankt um %2 mm; eine Höhenkarte in Millimetern sollte höchstens um wenige mm schwanken</translation>
    </message>
    <message>
        <source>%1: expected columns x_mm, y_mm, z_mm</source>
        <translation>%1: Spalten x_mm, y_mm, z_mm erwartet</translation>
    </message>
    <message>
        <source>%1:%2: x, y and z must be finite millimetres (z within +-100)</source>
        <translation>%1:%2: x, y und z müssen endliche Millimeter sein (z innerhalb ±100)</translation>
    </message>
    <message>
        <source>%1:%2: malformed probe report</source>
        <translation>%1:%2: fehlerhafte Antastmeldung</translation>
    </message>
    <message>
        <source>%1:%2: the probe did not touch the surface there; check the probe and the grid</source>
        <translation>%1:%2: der Taster hat die Oberfläche dort nicht berührt; prüfen Sie Taster und Raster</translation>
    </message>
    <message>
        <source>nothing to tattoo: the liftoff maps are empty</source>
        <translation>nichts zu tätowieren: die Liftoff-Karten sind leer</translation>
    </message>
    <message>
        <source>the design does not fit on the bed at its position; make it smaller or move it</source>
        <translation>das Motiv passt an seiner Position nicht auf das Bett; verkleinern oder verschieben Sie es</translation>
    </message>
    <message>
        <source>the safe travel height above the highest surface point exceeds the Z travel (max_z_mm)</source>
        <translation>die sichere Fahrhöhe über dem höchsten Oberflächenpunkt übersteigt den Z-Verfahrweg (max_z_mm)</translation>
    </message>
    <message>
        <source>the ink order must name each ink at most once</source>
        <translation>die Farbreihenfolge darf jede Farbe höchstens einmal nennen</translation>
    </message>
    <message>
        <source>ink %1, pixel (%2, %3): liftoff %4 mm is outside the machine&apos;s %5-%6 mm</source>
        <translation>Farbe %1, Pixel (%2, %3): Liftoff %4 mm liegt außerhalb der %5–%6 mm der Maschine</translation>
    </message>
    <message>
        <source>job generation cancelled</source>
        <translation>Auftragserstellung abgebrochen</translation>
    </message>
    <message>
        <source>longer than GRBL&apos;s 80-character line buffer</source>
        <translation>länger als der 80-Zeichen-Zeilenpuffer von GRBL</translation>
    </message>
    <message>
        <source>a byte GRBL does not accept</source>
        <translation>ein Byte, das GRBL nicht annimmt</translation>
    </message>
    <message>
        <source>a comment without &apos;)&apos;</source>
        <translation>ein Kommentar ohne „)“</translation>
    </message>
    <message>
        <source>expected a letter, found &apos;%1&apos;</source>
        <translation>Buchstabe erwartet, „%1“ gefunden</translation>
    </message>
    <message>
        <source>word %1 has no valid number</source>
        <translation>Wort %1 hat keine gültige Zahl</translation>
    </message>
    <message>
        <source>word %1 is not used by GRBL 1.1 here</source>
        <translation>Wort %1 wird hier von GRBL 1.1 nicht verwendet</translation>
    </message>
    <message>
        <source>G%1 is not a GRBL 1.1 command this program may use</source>
        <translation>G%1 ist kein GRBL-1.1-Befehl, den dieses Programm verwenden darf</translation>
    </message>
    <message>
        <source>M%1 is not expected</source>
        <translation>M%1 ist nicht erwartet</translation>
    </message>
    <message>
        <source>two M words on one line</source>
        <translation>zwei M-Wörter in einer Zeile</translation>
    </message>
    <message>
        <source>word %1 repeated</source>
        <translation>Wort %1 wiederholt</translation>
    </message>
    <message>
        <source>two motion commands on one line</source>
        <translation>zwei Bewegungsbefehle in einer Zeile</translation>
    </message>
    <message>
        <source>G-code line %1 &apos;%2&apos;: %3</source>
        <translation>G-Code-Zeile %1 „%2“: %3</translation>
    </message>
    <message>
        <source>incremental mode is not used by Skin-Screen jobs</source>
        <translation>der Inkrementalmodus wird in Skin-Screen-Aufträgen nicht verwendet</translation>
    </message>
    <message>
        <source>probing belongs in a probe program, not a tattoo job</source>
        <translation>Antasten gehört in ein Antastprogramm, nicht in einen Tattoo-Auftrag</translation>
    </message>
    <message>
        <source>feed above the profile&apos;s limit</source>
        <translation>Vorschub über der Grenze des Profils</translation>
    </message>
    <message>
        <source>motion before G21 and G90</source>
        <translation>Bewegung vor G21 und G90</translation>
    </message>
    <message>
        <source>M3 without a gun speed (S)</source>
        <translation>M3 ohne Drehzahl des Tätowiergeräts (S)</translation>
    </message>
    <message>
        <source>the first move must raise the needle (G0 Z…) alone</source>
        <translation>die erste Bewegung muss die Nadel allein anheben (G0 Z…)</translation>
    </message>
    <message>
        <source>X outside the bed</source>
        <translation>X außerhalb des Betts</translation>
    </message>
    <message>
        <source>Y outside the bed</source>
        <translation>Y außerhalb des Betts</translation>
    </message>
    <message>
        <source>Z above the machine&apos;s travel</source>
        <translation>Z über dem Verfahrweg der Maschine</translation>
    </message>
    <message>
        <source>travel (G0) with the gun on</source>
        <translation>Eilgang (G0) mit laufendem Tätowiergerät</translation>
    </message>
    <message>
        <source>travel below the safe height</source>
        <translation>Eilgang unter der Sicherheitshöhe</translation>
    </message>
    <message>
        <source>the needle would go below the minimum liftoff above the surface</source>
        <translation>die Nadel würde unter den kleinsten Liftoff über der Oberfläche gehen</translation>
    </message>
    <message>
        <source>with the gun on, the needle moves between the largest liftoff and the hover height</source>
        <translation>bei laufendem Tätowiergerät bewegt sich die Nadel zwischen dem größten Liftoff und der Schwebehöhe</translation>
    </message>
    <message>
        <source>the program ends with the gun on</source>
        <translation>das Programm endet mit laufendem Tätowiergerät</translation>
    </message>
    <message>
        <source>a feed rate must be positive</source>
        <translation>ein Vorschub muss positiv sein</translation>
    </message>
    <message>
        <source>a dwell needs P seconds &gt;= 0</source>
        <translation>eine Verweilzeit braucht P Sekunden &gt;= 0</translation>
    </message>
    <message>
        <source>motion without G0 or G1</source>
        <translation>Bewegung ohne G0 oder G1</translation>
    </message>
    <message>
        <source>G1 without a feed rate</source>
        <translation>G1 ohne Vorschub</translation>
    </message>
    <message>
        <source>an incremental move from an unknown position</source>
        <translation>eine Inkrementalbewegung von unbekannter Position</translation>
    </message>
    <message>
        <source>internal safety check failed for ink %1: %2 (no job written; please report this)</source>
        <translation>interne Sicherheitsprüfung für Farbe %1 fehlgeschlagen: %2 (kein Auftrag geschrieben; bitte melden Sie das)</translation>
    </message>
    <message>
        <source>the design needs no ink on this skin (everything is transparent or matches the skin)</source>
        <translation>das Motiv braucht auf dieser Haut keine Farbe (alles ist transparent oder entspricht der Haut)</translation>
    </message>
    <message>
        <source>%1: not JSON (%2)</source>
        <translation>%1: kein JSON (%2)</translation>
    </message>
    <message>
        <source>%1: machine profile: a field is missing or has the wrong type (%2)</source>
        <translation>%1: Maschinenprofil: ein Feld fehlt oder hat den falschen Typ (%2)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen machine profile (format skinscreen.machine)</source>
        <translation>%1: kein Skin-Screen-Maschinenprofil (Format skinscreen.machine)</translation>
    </message>
    <message>
        <source>the job&apos;s own machine profile %1 than the machine profile in use (&apos;%2&apos;) allows; prepare the job again for this machine</source>
        <translation>das eigene Maschinenprofil des Auftrags %1 als das verwendete Maschinenprofil („%2“) erlaubt; bereiten Sie den Auftrag für diese Maschine neu vor</translation>
    </message>
    <message>
        <source>ink %1, against the machine profile in use: %2</source>
        <translation>Farbe %1, gegenüber dem verwendeten Maschinenprofil: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen job file</source>
        <translation>%1: keine Skin-Screen-Auftragsdatei</translation>
    </message>
    <message>
        <source>%1: written by a newer Skin-Screen Studio (job version %2); update the studio</source>
        <translation>%1: von einem neueren Skin-Screen Studio geschrieben (Auftragsversion %2); aktualisieren Sie das Studio</translation>
    </message>
    <message>
        <source>%1: design: a machine grid of %2 x %3 pixels is empty or far larger than any bed</source>
        <translation>%1: Motiv: ein Maschinenraster von %2 x %3 Pixeln ist leer oder weit größer als jedes Bett</translation>
    </message>
    <message>
        <source>%1: surface.height_map: z must hold nx x ny values</source>
        <translation>%1: surface.height_map: z muss nx x ny Werte enthalten</translation>
    </message>
    <message>
        <source>%1: %2.resume_points: past the end of the G-code</source>
        <translation>%1: %2.resume_points: hinter dem Ende des G-Codes</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>%1: the job has no inks</source>
        <translation>%1: der Auftrag hat keine Farben</translation>
    </message>
    <message>
        <source>%1: trace.ink &apos;%2&apos; is none of the job&apos;s inks</source>
        <translation>%1: trace.ink „%2“ ist keine der Farben des Auftrags</translation>
    </message>
    <message>
        <source>%1: field &apos;%2&apos; is missing or has the wrong type (%3)</source>
        <translation>%1: Feld „%2“ fehlt oder hat den falschen Typ (%3)</translation>
    </message>
    <message>
        <source>the job&apos;s machine grid (%1 x %2) is empty or too large</source>
        <translation>das Maschinenraster des Auftrags (%1 x %2) ist leer oder zu groß</translation>
    </message>
    <message>
        <source>ink %1, G-code line %2: %3</source>
        <translation>Farbe %1, G-Code-Zeile %2: %3</translation>
    </message>
    <message>
        <source>a tattooing move from an unknown position</source>
        <translation>eine Tätowierbewegung von unbekannter Position</translation>
    </message>
    <message>
        <source>the needle touches the skin on a move that does not follow a machine row</source>
        <translation>die Nadel berührt die Haut bei einer Bewegung, die keiner Maschinenzeile folgt</translation>
    </message>
    <message>
        <source>a tattooing move between the job&apos;s machine rows</source>
        <translation>eine Tätowierbewegung zwischen den Maschinenzeilen des Auftrags</translation>
    </message>
    <message>
        <source>ink order: the device has no ink &apos;%1&apos;</source>
        <translation>Farbreihenfolge: das Gerät hat keine Farbe „%1“</translation>
    </message>
    <message>
        <source>the trace&apos;s mask is not on the design&apos;s machine grid</source>
        <translation>die Maske der Leiterbahn liegt nicht auf dem Maschinenraster des Motivs</translation>
    </message>
    <message>
        <source>the trace&apos;s width must be positive, its clearance and sheet resistance not negative</source>
        <translation>die Breite der Leiterbahn muss positiv sein, Abstand und Flächenwiderstand nicht negativ</translation>
    </message>
    <message>
        <source>the trace&apos;s ink &apos;%1&apos; is also a colour ink</source>
        <translation>die Farbe „%1“ der Leiterbahn ist auch eine Farbtinte</translation>
    </message>
    <message>
        <source>the trace&apos;s mask has no dark, opaque pixel: nothing to tattoo</source>
        <translation>die Maske der Leiterbahn hat kein dunkles, deckendes Pixel: nichts zu tätowieren</translation>
    </message>
    <message>
        <source>job preparation cancelled</source>
        <translation>Auftragsvorbereitung abgebrochen</translation>
    </message>
    <message>
        <source>cannot write TIFF files (%1)</source>
        <translation>TIFF-Dateien können nicht geschrieben werden (%1)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht ersetzt werden: %2</translation>
    </message>
    <message>
        <source>cannot create &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht angelegt werden: %2</translation>
    </message>
    <message>
        <source>the frame&apos;s feed must be positive</source>
        <translation>der Vorschub des Rahmens muss positiv sein</translation>
    </message>
    <message>
        <source>the job tattoos nothing: there is no outline to frame</source>
        <translation>der Auftrag tätowiert nichts: es gibt keinen Umriss zum Abfahren</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>BEGIN_DATA before any BEGIN_DATA_FORMAT: the file names no fields</source>
        <translation>BEGIN_DATA vor jedem BEGIN_DATA_FORMAT: die Datei nennt keine Felder</translation>
    </message>
    <message>
        <source>expected %1 values (one per field of BEGIN_DATA_FORMAT), found %2</source>
        <translation>%1 Werte erwartet (einer je Feld von BEGIN_DATA_FORMAT), %2 gefunden</translation>
    </message>
    <message>
        <source>a second data block is not supported; split the file</source>
        <translation>ein zweiter Datenblock wird nicht unterstützt; teilen Sie die Datei</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA_FORMAT (END_DATA_FORMAT missing)</source>
        <translation>die Datei endet innerhalb von BEGIN_DATA_FORMAT (END_DATA_FORMAT fehlt)</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA (END_DATA missing): is it truncated?</source>
        <translation>die Datei endet innerhalb von BEGIN_DATA (END_DATA fehlt): ist sie abgeschnitten?</translation>
    </message>
    <message>
        <source>%1: not a CGATS file (no BEGIN_DATA_FORMAT block)</source>
        <translation>%1: keine CGATS-Datei (kein BEGIN_DATA_FORMAT-Block)</translation>
    </message>
    <message>
        <source>%1: NUMBER_OF_SETS says %2 but the data block has %3 rows: is the file truncated?</source>
        <translation>%1: NUMBER_OF_SETS nennt %2, der Datenblock hat aber %3 Zeilen: ist die Datei abgeschnitten?</translation>
    </message>
    <message>
        <source>%1:%2: %3 cells, but the header has %4</source>
        <translation>%1:%2: %3 Zellen, der Kopf hat aber %4</translation>
    </message>
    <message>
        <source>%1: no spectral fields found (expected e.g. SPECTRAL_NM380, nm380 or SPEC_380 in BEGIN_DATA_FORMAT); export spectral data, not Lab only</source>
        <translation>%1: keine spektralen Felder gefunden (erwartet z. B. SPECTRAL_NM380, nm380 oder SPEC_380 in BEGIN_DATA_FORMAT); exportieren Sie Spektraldaten, nicht nur Lab</translation>
    </message>
    <message>
        <source>%1: wavelength %2 nm appears in two fields</source>
        <translation>%1: die Wellenlänge %2 nm kommt in zwei Feldern vor</translation>
    </message>
    <message>
        <source>%1: the data block is empty</source>
        <translation>%1: der Datenblock ist leer</translation>
    </message>
    <message>
        <source>%1: SPECTRAL_NORM &apos;%2&apos; is not a positive number</source>
        <translation>%1: SPECTRAL_NORM „%2“ ist keine positive Zahl</translation>
    </message>
    <message>
        <source>%1:%2: field %3: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: Feld %3: „%4“ ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>%1: SAMPLE_ID &apos;%2&apos; appears twice; every patch needs its own id</source>
        <translation>%1: SAMPLE_ID „%2“ kommt zweimal vor; jedes Feld braucht eine eigene ID</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5 (is the file in percent? add SPECTRAL_NORM 100)</source>
        <translation>%1: Feld %2: Reflexion %3 liegt außerhalb 0–1,5 (ist die Datei in Prozent? Ergänzen Sie SPECTRAL_NORM 100)</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5</source>
        <translation>%1: Feld %2: Reflexion %3 liegt außerhalb 0–1,5</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 bytes, more than the %3 allowed</source>
        <translation>„%1“ hat %2 Bytes, mehr als die erlaubten %3</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht geöffnet werden: %2</translation>
    </message>
    <message>
        <source>error while reading &apos;%1&apos;</source>
        <translation>Fehler beim Lesen von „%1“</translation>
    </message>
    <message>
        <source>%1: the file says it is UTF-16 but is not valid UTF-16; save it again as UTF-8 text</source>
        <translation>%1: die Datei gibt UTF-16 an, ist aber kein gültiges UTF-16; speichern Sie sie erneut als UTF-8-Text</translation>
    </message>
    <message>
        <source>%1: not a text file (it holds zero bytes; UTF-16 without its byte-order mark?). Save it as UTF-8 text</source>
        <translation>%1: keine Textdatei (sie enthält Null-Bytes; UTF-16 ohne Byte-Order-Mark?). Speichern Sie sie als UTF-8-Text</translation>
    </message>
    <message>
        <source>%1: the text is neither UTF-8 nor Windows-1252; save it as UTF-8</source>
        <translation>%1: der Text ist weder UTF-8 noch Windows-1252; speichern Sie ihn als UTF-8</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos; (disk full?)</source>
        <translation>Fehler beim Schreiben von „%1“ (Datenträger voll?)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a valid Photoshop file: %2. Save it again from your editor, or export a PNG or TIFF.</source>
        <translation>„%1“ ist keine gültige Photoshop-Datei: %2. Speichern Sie sie erneut aus Ihrem Programm oder exportieren Sie ein PNG oder TIFF.</translation>
    </message>
    <message>
        <source>unknown version %1</source>
        <translation>unbekannte Version %1</translation>
    </message>
    <message>
        <source>%1 × %2 pixels in %3 channels</source>
        <translation>%1 × %2 Pixel in %3 Kanälen</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first.</source>
        <translation>„%1“ hat %2 × %3 Pixel (%4 Megapixel), über der Grenze von %5 Megapixeln. Verkleinern Sie das Motiv zuerst in Ihrem Bildprogramm.</translation>
    </message>
    <message>
        <source>it ends before its %1</source>
        <translation>sie endet vor ihren %1</translation>
    </message>
    <message>
        <source>its %1 claim %2 bytes, the file has %3 left</source>
        <translation>ihre %1 beanspruchen %2 Bytes, die Datei hat noch %3</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: no such file</source>
        <translation>„%1“ kann nicht geöffnet werden: Datei nicht vorhanden</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos; as an image%2. Is the file damaged or in an unsupported format? Supported: PNG, JPEG, TIFF, PSD, EXR, SVG.</source>
        <translation>„%1“ kann nicht als Bild gelesen werden%2. Ist die Datei beschädigt oder in einem nicht unterstützten Format? Unterstützt: PNG, JPEG, TIFF, PSD, EXR, SVG.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no pixels</source>
        <translation>„%1“ hat keine Pixel</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first (the machine&apos;s 209 µm pixels need only 1435 × 952 for the whole bed).</source>
        <translation>„%1“ hat %2 × %3 Pixel (%4 Megapixel), über der Grenze von %5 Megapixeln. Verkleinern Sie das Motiv zuerst in Ihrem Bildprogramm (die 209-µm-Pixel der Maschine brauchen für das ganze Bett nur 1435 × 952).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a CMYK image; export the design as RGB (sRGB) and open that instead.</source>
        <translation>„%1“ ist ein CMYK-Bild; exportieren Sie das Motiv als RGB (sRGB) und öffnen Sie dieses.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be decoded%2; the file may be truncated or damaged.</source>
        <translation>„%1“ konnte nicht dekodiert werden%2; die Datei ist vielleicht abgeschnitten oder beschädigt.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be read: %2</source>
        <translation>„%1“ konnte nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: use a .png, .tif or .tiff file name</source>
        <translation>„%1“ kann nicht geschrieben werden: verwenden Sie einen Dateinamen auf .png, .tif oder .tiff</translation>
    </message>
    <message>
        <source>bit depth must be 8 or 16</source>
        <translation>die Bittiefe muss 8 oder 16 sein</translation>
    </message>
    <message>
        <source>cannot write an empty image</source>
        <translation>ein leeres Bild kann nicht geschrieben werden</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>Objekt erwartet</translation>
    </message>
    <message>
        <source>required field is missing</source>
        <translation>Pflichtfeld fehlt</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>Zeichenkette erwartet</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>Zahl erwartet</translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation>ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>expected an array of 36 numbers</source>
        <translation>Feld von 36 Zahlen erwartet</translation>
    </message>
    <message>
        <source>expected 36 values (380–730 nm in 10 nm steps), found %1</source>
        <translation>36 Werte erwartet (380–730 nm in 10-nm-Schritten), %1 gefunden</translation>
    </message>
    <message>
        <source>expected a number (JSON has no NaN; use a finite value)</source>
        <translation>Zahl erwartet (JSON kennt kein NaN; verwenden Sie einen endlichen Wert)</translation>
    </message>
    <message>
        <source>must be a finite number ≥ 0, is %1</source>
        <translation>muss eine endliche Zahl ≥ 0 sein, ist %1</translation>
    </message>
    <message>
        <source>is %1, implausibly large</source>
        <translation>ist %1, unplausibel groß</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;, expected &apos;%2&apos;</source>
        <translation>ist „%1“, erwartet „%2“</translation>
    </message>
    <message>
        <source>must be a positive whole number</source>
        <translation>muss eine positive ganze Zahl sein</translation>
    </message>
    <message>
        <source>is %1; this build reads up to version %2. Update Skin-Screen Studio.</source>
        <translation>ist %1; dieses Programm liest bis Version %2. Aktualisieren Sie Skin-Screen Studio.</translation>
    </message>
    <message>
        <source>grid is start %1 nm, step %2 nm, count %3; the studio needs 380–730 nm in 10 nm steps (36 bands). Resample the data first (skinscreen resamples measurement files on import).</source>
        <translation>das Raster beginnt bei %1 nm, Schritt %2 nm, Anzahl %3; das Studio braucht 380–730 nm in 10-nm-Schritten (36 Bänder). Rechnen Sie die Daten zuerst um (skinscreen rechnet Messdateien beim Import um).</translation>
    </message>
    <message>
        <source>a substrate must scatter: S must be &gt; 0 at every wavelength</source>
        <translation>ein Substrat muss streuen: S muss bei jeder Wellenlänge &gt; 0 sein</translation>
    </message>
    <message>
        <source>%1: not valid JSON (byte %2): %3</source>
        <translation>%1: kein gültiges JSON (Byte %2): %3</translation>
    </message>
    <message>
        <source>%1: not valid JSON: %2</source>
        <translation>%1: kein gültiges JSON: %2</translation>
    </message>
    <message>
        <source>needs 0 &lt; min &lt; max</source>
        <translation>braucht 0 &lt; min &lt; max</translation>
    </message>
    <message>
        <source>expected a non-empty array of inks</source>
        <translation>nichtleeres Feld von Farben erwartet</translation>
    </message>
    <message>
        <source>has %1 inks; at most %2 are supported</source>
        <translation>hat %1 Farben; höchstens %2 werden unterstützt</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;; only &apos;linear-clamped&apos; is known</source>
        <translation>ist „%1“; nur „linear-clamped“ ist bekannt</translation>
    </message>
    <message>
        <source>must be negative (a deeper needle deposits more ink)</source>
        <translation>muss negativ sein (eine tiefere Nadel bringt mehr Farbe ein)</translation>
    </message>
    <message>
        <source>must be in (0, 1]</source>
        <translation>muss in (0, 1] liegen</translation>
    </message>
    <message>
        <source>ink id &apos;%1&apos; is used twice</source>
        <translation>Farb-ID „%1“ wird zweimal verwendet</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has no inks; it needs at least one</source>
        <translation>Gerät „%1“ hat keine Farben; es braucht mindestens eine</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has %2 inks; at most %3 are supported</source>
        <translation>Gerät „%1“ hat %2 Farben; höchstens %3 werden unterstützt</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</source>
        <translation>die Liftoff-Grenzen müssen 0 &lt; liftoff_min_mm &lt; liftoff_max_mm erfüllen</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: slope_per_mm must be a negative number (deeper needle, more ink)</source>
        <translation>Liftoff-Modell der Farbe „%1“: slope_per_mm muss eine negative Zahl sein (tiefere Nadel, mehr Farbe)</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: max_concentration must be in (0, 1]</source>
        <translation>Liftoff-Modell der Farbe „%1“: max_concentration muss in (0, 1] liegen</translation>
    </message>
    <message>
        <source>base substrate S must be positive; it is %1 at %2 nm</source>
        <translation>S des Basissubstrats muss positiv sein; es ist %1 bei %2 nm</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;: not a library id and no such file. Library ids: %2</source>
        <translation>unbekanntes Substrat „%1“: keine Bibliotheks-ID und keine solche Datei. Bibliotheks-IDs: %2</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse grid must have 9 to 65 points per axis, not %1</source>
        <translation>das inverse Raster des ICC-Profils muss 9 bis 65 Punkte je Achse haben, nicht %1</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s forward grid must have 2 to 255 points per ink, not %1</source>
        <translation>das Vorwärtsraster des ICC-Profils muss 2 bis 255 Punkte je Farbe haben, nicht %1</translation>
    </message>
    <message>
        <source>an ICC forward table of %1 points for %2 inks is too large (at most 4 million nodes)</source>
        <translation>eine ICC-Vorwärtstabelle mit %1 Punkten für %2 Farben ist zu groß (höchstens 4 Millionen Knoten)</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse tables are not all evaluated</source>
        <translation>die inversen Tabellen des ICC-Profils sind nicht alle berechnet</translation>
    </message>
    <message>
        <source>LittleCMS could not start</source>
        <translation>LittleCMS konnte nicht starten</translation>
    </message>
    <message>
        <source>cannot build the ICC profile (%1)%2</source>
        <translation>das ICC-Profil kann nicht erstellt werden (%1)%2</translation>
    </message>
    <message>
        <source>no profile</source>
        <translation>kein Profil</translation>
    </message>
    <message>
        <source>text tags</source>
        <translation>Text-Tags</translation>
    </message>
    <message>
        <source>media white</source>
        <translation>Medienweiß</translation>
    </message>
    <message>
        <source>chromatic adaptation</source>
        <translation>chromatische Adaption</translation>
    </message>
    <message>
        <source>tables</source>
        <translation>Tabellen</translation>
    </message>
    <message>
        <source>writing the tables</source>
        <translation>Schreiben der Tabellen</translation>
    </message>
    <message>
        <source>colorant table</source>
        <translation>Farbmitteltabelle</translation>
    </message>
    <message>
        <source>profile ID</source>
        <translation>Profil-ID</translation>
    </message>
    <message>
        <source>size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>the ICC profile was cancelled</source>
        <translation>das ICC-Profil wurde abgebrochen</translation>
    </message>
    <message>
        <source>LUT size must be between 2 and 129, is %1</source>
        <translation>die LUT-Größe muss zwischen 2 und 129 liegen, ist %1</translation>
    </message>
    <message>
        <source>LUT bake cancelled</source>
        <translation>LUT-Berechnung abgebrochen</translation>
    </message>
    <message>
        <source>base64 data holds a character that is not base64</source>
        <translation>die Base64-Daten enthalten ein Zeichen, das kein Base64 ist</translation>
    </message>
    <message>
        <source>base64 data is truncated</source>
        <translation>die Base64-Daten sind abgeschnitten</translation>
    </message>
    <message>
        <source>%1: larger than any project the studio writes</source>
        <translation>%1: größer als jedes Projekt, das das Studio schreibt</translation>
    </message>
    <message>
        <source>not a project: the JSON is malformed or truncated (%1)</source>
        <translation>kein Projekt: das JSON ist fehlerhaft oder abgeschnitten (%1)</translation>
    </message>
    <message>
        <source>not a Skin-Screen project (format skinscreen.project)</source>
        <translation>kein Skin-Screen-Projekt (Format skinscreen.project)</translation>
    </message>
    <message>
        <source>the project has no version</source>
        <translation>das Projekt hat keine Version</translation>
    </message>
    <message>
        <source>%1: the project was written by a newer Skin-Screen Studio (format version %2); update the studio to open it</source>
        <translation>%1: das Projekt wurde von einem neueren Skin-Screen Studio geschrieben (Formatversion %2); aktualisieren Sie das Studio, um es zu öffnen</translation>
    </message>
    <message>
        <source>version %1 is not a project version</source>
        <translation>Version %1 ist keine Projektversion</translation>
    </message>
    <message>
        <source>design.storage must be sample, embedded or linked</source>
        <translation>design.storage muss sample, embedded oder linked sein</translation>
    </message>
    <message>
        <source>design.sha1 is not a SHA-1 in hex</source>
        <translation>design.sha1 ist kein SHA-1 in Hex</translation>
    </message>
    <message>
        <source>design.data_base64: %1</source>
        <translation>design.data_base64: %1</translation>
    </message>
    <message>
        <source>the embedded design is damaged (its SHA-1 is not the one recorded)</source>
        <translation>das eingebettete Motiv ist beschädigt (sein SHA-1 ist nicht das gespeicherte)</translation>
    </message>
    <message>
        <source>strategy &apos;%1&apos; is not one the studio knows</source>
        <translation>die Strategie „%1“ kennt das Studio nicht</translation>
    </message>
    <message>
        <source>colour_edits[%1]: from and to must be colours like &quot;#ffd500&quot;</source>
        <translation>colour_edits[%1]: from und to müssen Farben wie &quot;#ffd500&quot; sein</translation>
    </message>
    <message>
        <source>coverup.old_kind must be image, job or photo</source>
        <translation>coverup.old_kind muss image, job oder photo sein</translation>
    </message>
    <message>
        <source>the embedded old tattoo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>das eingebettete alte Tattoo ist beschädigt (sein SHA-1 ist nicht das gespeicherte)</translation>
    </message>
    <message>
        <source>coverup: the offset must be finite and the scale a positive number</source>
        <translation>coverup: der Versatz muss endlich und der Maßstab eine positive Zahl sein</translation>
    </message>
    <message>
        <source>coverup.opacity must be from 0 to 1</source>
        <translation>coverup.opacity muss von 0 bis 1 reichen</translation>
    </message>
    <message>
        <source>a member is missing or has the wrong type (%1)</source>
        <translation>ein Element fehlt oder hat den falschen Typ (%1)</translation>
    </message>
    <message>
        <source>coverup.old_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>coverup.old_substrate „%1“ ist weder in der Bibliothek noch im Projekt</translation>
    </message>
    <message>
        <source>lut_size must be 33 or 65, is %1</source>
        <translation>lut_size muss 33 oder 65 sein, ist %1</translation>
    </message>
    <message>
        <source>placement: the width must be a positive number of mm and x, y finite</source>
        <translation>placement: die Breite muss eine positive Zahl in mm sein und x, y endlich</translation>
    </message>
    <message>
        <source>the skin &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>die Haut „%1“ ist weder in der Bibliothek noch im Projekt</translation>
    </message>
    <message>
        <source>the project uses the bundled sample design</source>
        <translation>das Projekt verwendet das mitgelieferte Beispielmotiv</translation>
    </message>
    <message>
        <source>the linked design &apos;%1&apos; is missing: it was at %2. Put it back, or open the design and save the project again</source>
        <translation>das verknüpfte Motiv „%1“ fehlt: es lag unter %2. Legen Sie es zurück oder öffnen Sie das Motiv und speichern Sie das Projekt erneut</translation>
    </message>
    <message>
        <source>maxKeys must be 1-12</source>
        <translation>maxKeys muss 1–12 sein</translation>
    </message>
    <message>
        <source>the number of key colours must be 1-12 (or 0: automatic)</source>
        <translation>die Anzahl der Hauptfarben muss 1–12 sein (oder 0: automatisch)</translation>
    </message>
    <message>
        <source>subdivisions must be 2-40</source>
        <translation>subdivisions muss 2–40 sein</translation>
    </message>
    <message>
        <source>the design is fully transparent: there is no colour to recolour</source>
        <translation>das Motiv ist vollständig transparent: es gibt keine Farbe zum Umfärben</translation>
    </message>
    <message>
        <source>too many sail colours</source>
        <translation>zu viele Segelfarben</translation>
    </message>
    <message>
        <source>no design</source>
        <translation>kein Motiv</translation>
    </message>
    <message>
        <source>key %1 does not exist (the design has %2 key colours, 0-%3)</source>
        <translation>Hauptfarbe %1 gibt es nicht (das Motiv hat %2 Hauptfarben, 0–%3)</translation>
    </message>
    <message>
        <source>one report and one drawn colour per key are needed</source>
        <translation>je Hauptfarbe werden ein Bericht und eine gezeichnete Farbe gebraucht</translation>
    </message>
    <message>
        <source>proposals must be 1-50 and the thresholds finite, non-negative ΔE00</source>
        <translation>Vorschläge müssen 1–50 sein und die Schwellen endliche, nicht negative ΔE00</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is %1 ΔE00 from it (the farthest is %2): lower --t-skin</source>
        <translation>keine Farbe, die die Farben auf dieser Haut ergeben, ist %1 ΔE00 von ihr entfernt (die fernste %2): senken Sie --t-skin</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour looks like another key of the design (under %3 ΔE00 apart): lower --t-skin or --t-old</source>
        <translation>jede Farbe, die die Farben auf dieser Haut ergeben und die %1 ΔE00 von ihr und %2 ΔE00 von der alten Farbe entfernt ist, gleicht einer anderen Hauptfarbe des Motivs (unter %3 ΔE00 Abstand): senken Sie --t-skin oder --t-old</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is both %1 ΔE00 from it and %2 ΔE00 from the old colour: lower --t-old or --t-skin</source>
        <translation>keine Farbe, die die Farben auf dieser Haut ergeben, ist zugleich %1 ΔE00 von ihr und %2 ΔE00 von der alten Farbe entfernt: senken Sie --t-old oder --t-skin</translation>
    </message>
    <message>
        <source>maxIterations must be at least 1</source>
        <translation>maxIterations muss mindestens 1 sein</translation>
    </message>
    <message>
        <source>costTolerance must be positive</source>
        <translation>costTolerance muss positiv sein</translation>
    </message>
    <message>
        <source>inkRegularisation must be a finite number ≥ 0</source>
        <translation>inkRegularisation muss eine endliche Zahl ≥ 0 sein</translation>
    </message>
    <message>
        <source>warmStartLevels must be at least 2</source>
        <translation>warmStartLevels muss mindestens 2 sein</translation>
    </message>
    <message>
        <source>the picked area lies outside the photo</source>
        <translation>der gewählte Bereich liegt außerhalb des Fotos</translation>
    </message>
    <message>
        <source>the picked area of the photo is transparent; pick bare skin</source>
        <translation>der gewählte Bereich des Fotos ist transparent; wählen Sie bloße Haut</translation>
    </message>
    <message>
        <source>the picked skin colour is not an sRGB colour (0-1)</source>
        <translation>die gewählte Hautfarbe ist keine sRGB-Farbe (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; click a white or grey card in the photo</source>
        <translation>die Weißreferenz ist schwarz; klicken Sie auf eine weiße oder graue Karte im Foto</translation>
    </message>
    <message>
        <source>the picked skin is black in the photo (under-exposed?); pick a lit area</source>
        <translation>die gewählte Haut ist im Foto schwarz (unterbelichtet?); wählen Sie einen beleuchteten Bereich</translation>
    </message>
    <message>
        <source>the white reference is not an sRGB colour (0-1)</source>
        <translation>die Weißreferenz ist keine sRGB-Farbe (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; pick a white or grey card in the photo</source>
        <translation>die Weißreferenz ist schwarz; wählen Sie eine weiße oder graue Karte im Foto</translation>
    </message>
    <message>
        <source>the photo is empty</source>
        <translation>das Foto ist leer</translation>
    </message>
    <message>
        <source>the replication was cancelled</source>
        <translation>die Nachbildung wurde abgebrochen</translation>
    </message>
    <message>
        <source>spectrum has %1 wavelengths but %2 values</source>
        <translation>das Spektrum hat %1 Wellenlängen, aber %2 Werte</translation>
    </message>
    <message>
        <source>a spectrum needs at least 2 samples, got %1</source>
        <translation>ein Spektrum braucht mindestens 2 Stützstellen, hat %1</translation>
    </message>
    <message>
        <source>spectrum sample %1 (%2 nm) is not a finite number</source>
        <translation>Spektrumstelle %1 (%2 nm) ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>spectrum wavelengths must increase; %1 nm follows %2 nm</source>
        <translation>die Wellenlängen eines Spektrums müssen steigen; %1 nm folgt auf %2 nm</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is not a finite number</source>
        <translation>%1: der Wert bei %2 nm ist keine endliche Zahl</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, below %4</source>
        <translation>%1: der Wert bei %2 nm ist %3, unter %4</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, above %4</source>
        <translation>%1: der Wert bei %2 nm ist %3, über %4</translation>
    </message>
    <message>
        <source>ALARM:%1 during the dry run: %2</source>
        <translation>ALARM:%1 während des Trockenlaufs: %2</translation>
    </message>
    <message>
        <source>the controller reset during the dry run</source>
        <translation>die Steuerung wurde während des Trockenlaufs zurückgesetzt</translation>
    </message>
    <message>
        <source>the controller did not enter check mode ($C): error:%1 %2 (it must be Idle)</source>
        <translation>die Steuerung ging nicht in den Prüfmodus ($C): error:%1 %2 (sie muss Idle sein)</translation>
    </message>
    <message>
        <source>an unexpected reply during the dry run</source>
        <translation>eine unerwartete Antwort während des Trockenlaufs</translation>
    </message>
    <message>
        <source>the controller acknowledged a line that was never sent (garbage on the line, or another sender?)</source>
        <translation>die Steuerung hat eine Zeile bestätigt, die nie gesendet wurde (Störungen auf der Leitung oder ein anderer Sender?)</translation>
    </message>
    <message>
        <source>GRBL refused resume line %1: error:%2 (%3)</source>
        <translation>GRBL hat die Fortsetzungszeile %1 abgelehnt: error:%2 (%3)</translation>
    </message>
    <message>
        <source>GRBL refused line %1 &apos;%2&apos;: error:%3 (%4)</source>
        <translation>GRBL hat Zeile %1 „%2“ abgelehnt: error:%3 (%4)</translation>
    </message>
    <message>
        <source>ALARM:%1 (%2)</source>
        <translation>ALARM:%1 (%2)</translation>
    </message>
    <message>
        <source>the controller reset itself (start-up banner mid-job): power, cable or an emergency stop?</source>
        <translation>die Steuerung hat sich selbst zurückgesetzt (Startmeldung mitten im Auftrag): Strom, Kabel oder ein Not-Aus?</translation>
    </message>
    <message>
        <source>the controller reports Run but the needle has not moved for %1 s (a stalled motor or driver?)</source>
        <translation>die Steuerung meldet Run, aber die Nadel hat sich seit %1 s nicht bewegt (ein blockierter Motor oder Treiber?)</translation>
    </message>
    <message>
        <source>the controller is in alarm</source>
        <translation>die Steuerung ist im Alarmzustand</translation>
    </message>
    <message>
        <source>unreadable reply from the controller (&apos;%1&apos;): the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>unlesbare Antwort der Steuerung („%1“): die serielle Leitung ist gestört (Kabel, Baudrate, ein anderes Programm am Port?)</translation>
    </message>
    <message>
        <source>Eq. 4 fit, start %1 of %2</source>
        <translation>Anpassung nach Gl. 4, Start %1 von %2</translation>
    </message>
    <message>
        <source>Eq. 4 fit done</source>
        <translation>Anpassung nach Gl. 4 fertig</translation>
    </message>
    <message>
        <source>cross-validation fold %1 of %2: %3</source>
        <translation>Kreuzvalidierung, Teilmenge %1 von %2: %3</translation>
    </message>
    <message>
        <source>Eq. 5: concentration per ramp patch</source>
        <translation>Gl. 5: Konzentration je Rampenfeld</translation>
    </message>
    <message>
        <source>calibration done</source>
        <translation>Kalibrierung fertig</translation>
    </message>
    <message>
        <source>the targets on the skin with the present inks</source>
        <translation>die Zielfarben auf der Haut mit den vorhandenen Farben</translation>
    </message>
    <message>
        <source>every target is already reproduced within %1 ΔE00 on this skin (mean %2): a new ink has nothing to gain</source>
        <translation>jede Zielfarbe wird auf dieser Haut bereits innerhalb %1 ΔE00 wiedergegeben (Mittel %2): eine neue Farbe hat nichts zu gewinnen</translation>
    </message>
    <message>
        <source>nothing to gain</source>
        <translation>nichts zu gewinnen</translation>
    </message>
    <message>
        <source>the gamut with the new ink</source>
        <translation>der Gamut mit der neuen Farbe</translation>
    </message>
    <message>
        <source>the scattering bound S ≤ %1 is reached: lifting it may help more</source>
        <translation>die Streuungsgrenze S ≤ %1 ist erreicht: sie anzuheben hilft vielleicht mehr</translation>
    </message>
    <message>
        <source>done</source>
        <translation>fertig</translation>
    </message>
    <message>
        <source>invisible: %1 ΔE00 from the bare skin (under %2)</source>
        <translation>unsichtbar: %1 ΔE00 von der bloßen Haut (unter %2)</translation>
    </message>
    <message>
        <source>shifted: the skin moves it %1 ΔE00 (over %2)</source>
        <translation>verschoben: die Haut verschiebt sie um %1 ΔE00 (über %2)</translation>
    </message>
    <message>
        <source>merges with key %1: %2 ΔE00 apart (under %3)</source>
        <translation>verschmilzt mit Hauptfarbe %1: %2 ΔE00 Abstand (unter %3)</translation>
    </message>
    <message>
        <source>the controller did not report its %1 travel ($%2); only the machine profile limits the job</source>
        <translation>die Steuerung hat ihren %1-Verfahrweg ($%2) nicht gemeldet; nur das Maschinenprofil begrenzt den Auftrag</translation>
    </message>
    <message>
        <source>the job moves %1 to %2 mm (machine position), beyond the controller&apos;s %3 mm travel ($%4); check the machine profile and the work zero</source>
        <translation>der Auftrag fährt %1 auf %2 mm (Maschinenposition), über den Verfahrweg der Steuerung von %3 mm ($%4) hinaus; prüfen Sie Maschinenprofil und Werkstücknullpunkt</translation>
    </message>
    <message>
        <source>the controller did not report soft limits ($20)</source>
        <translation>die Steuerung hat die Software-Endschalter ($20) nicht gemeldet</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel; the studio checked the job&apos;s extent against $130-$132</source>
        <translation>die Software-Endschalter sind aus ($20=0): die Steuerung hält eine Bewegung außerhalb ihres Verfahrwegs nicht an; das Studio hat die Ausdehnung des Auftrags gegen $130–$132 geprüft</translation>
    </message>
    <message>
        <source>the controller did not report $%1</source>
        <translation>die Steuerung hat $%1 nicht gemeldet</translation>
    </message>
    <message>
        <source>the junction deviation $11=%1 mm is below the %2 mm the time estimate assumed: corners are slower, the job takes longer</source>
        <translation>die Bahnabweichung $11=%1 mm liegt unter den %2 mm, die die Zeitschätzung annahm: Ecken sind langsamer, der Auftrag dauert länger</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel</source>
        <translation>die Software-Endschalter sind aus ($20=0): die Steuerung hält eine Bewegung außerhalb ihres Verfahrwegs nicht an</translation>
    </message>
    <message>
        <source>$30=%1 is below the gun&apos;s S%2: GRBL clamps the S word and the gun runs slower than calibrated</source>
        <translation>$30=%1 liegt unter dem S%2 des Tätowiergeräts: GRBL begrenzt das S-Wort und das Gerät läuft langsamer als kalibriert</translation>
    </message>
    <message>
        <source>laser mode is on ($32=1): GRBL switches the spindle output (the gun) by the motion; turn it off</source>
        <translation>der Lasermodus ist an ($32=1): GRBL schaltet den Spindelausgang (das Tätowiergerät) mit der Bewegung; schalten Sie ihn aus</translation>
    </message>
    <message>
        <source>%1 %2=%3 steps/mm gives %4 mm steps, coarser than the %5 mm the job was planned for: positions are rounded</source>
        <translation>%1 %2=%3 Schritte/mm ergibt Schritte von %4 mm, gröber als die %5 mm, für die der Auftrag geplant wurde: Positionen werden gerundet</translation>
    </message>
    <message>
        <source>the %1 max rate %2=%3 mm/min is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>die Höchstgeschwindigkeit %1 %2=%3 mm/min liegt unter den %4, die die Zeitschätzung annahm: der Auftrag dauert länger</translation>
    </message>
    <message>
        <source>the %1 acceleration %2=%3 mm/s2 is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>die Beschleunigung %1 %2=%3 mm/s2 liegt unter den %4, die die Zeitschätzung annahm: der Auftrag dauert länger</translation>
    </message>
    <message>
        <source>the %1 travel %2=%3 mm is shorter than the profile&apos;s %4 mm: a job near the bed&apos;s far edge is refused</source>
        <translation>der Verfahrweg %1 %2=%3 mm ist kürzer als die %4 mm des Profils: ein Auftrag nahe dem fernen Rand des Betts wird abgelehnt</translation>
    </message>
    <message>
        <source>this is not an ICC profile LittleCMS can read; the monitor stays sRGB</source>
        <translation>das ist kein ICC-Profil, das LittleCMS lesen kann; der Monitor bleibt sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not an RGB profile, so it cannot describe a monitor; the monitor stays sRGB</source>
        <translation>das ICC-Profil „%1“ ist kein RGB-Profil und kann daher keinen Monitor beschreiben; der Monitor bleibt sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not a display profile; choose the monitor&apos;s profile (the monitor stays sRGB)</source>
        <translation>das ICC-Profil „%1“ ist kein Monitorprofil; wählen Sie das Profil des Monitors (der Monitor bleibt sRGB)</translation>
    </message>
    <message>
        <source>LittleCMS cannot convert sRGB to the ICC profile &apos;%1&apos;; the monitor stays sRGB</source>
        <translation>LittleCMS kann sRGB nicht in das ICC-Profil „%1“ umrechnen; der Monitor bleibt sRGB</translation>
    </message>
    <message>
        <source>cannot open the OpenColorIO config &apos;%1&apos;: no such file</source>
        <translation>die OpenColorIO-Konfiguration „%1“ lässt sich nicht öffnen: keine solche Datei</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has neither an sRGB colour space (named sRGB, sRGB - Texture or srgb_tx) nor the aces_interchange role, so designs cannot be brought to the studio&apos;s sRGB through it; add one of them to the config</source>
        <translation>die OpenColorIO-Konfiguration „%1“ hat weder einen sRGB-Farbraum (namens sRGB, sRGB - Texture oder srgb_tx) noch die Rolle aces_interchange, also lassen sich Motive über sie nicht in das sRGB des Studios bringen; ergänzen Sie eines davon in der Konfiguration</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; cannot be used: %2</source>
        <translation>die OpenColorIO-Konfiguration „%1“ ist nicht verwendbar: %2</translation>
    </message>
    <message>
        <source>the OCIO environment variable is not set</source>
        <translation>die Umgebungsvariable OCIO ist nicht gesetzt</translation>
    </message>
    <message>
        <source>the built-in OpenColorIO config has no colour space &apos;%1&apos; (it has sRGB, Linear Rec.709, Display P3, ACEScg and ACES2065-1)</source>
        <translation>die eingebaute OpenColorIO-Konfiguration hat keinen Farbraum „%1“ (sie hat sRGB, Linear Rec.709, Display P3, ACEScg und ACES2065-1)</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has no colour space &apos;%2&apos;</source>
        <translation>die OpenColorIO-Konfiguration „%1“ hat keinen Farbraum „%2“</translation>
    </message>
    <message>
        <source>OpenColorIO cannot convert &apos;%1&apos; to sRGB: %2</source>
        <translation>OpenColorIO kann „%1“ nicht in sRGB umrechnen: %2</translation>
    </message>
    <message>
        <source>there is no baked soft-proof table to export yet</source>
        <translation>es gibt noch keine berechnete Softproof-Tabelle zum Exportieren</translation>
    </message>
    <message>
        <source>cannot create the folder &apos;%1&apos;</source>
        <translation>der Ordner „%1“ lässt sich nicht anlegen</translation>
    </message>
    <message>
        <source>cannot make the OpenColorIO config: %1</source>
        <translation>die OpenColorIO-Konfiguration lässt sich nicht erstellen: %1</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; does not validate: %2</source>
        <translation>die OpenColorIO-Konfiguration „%1“ besteht die Prüfung nicht: %2</translation>
    </message>
    <message>
        <source>design.input_colour_space is empty (leave it out for automatic)</source>
        <translation>design.input_colour_space ist leer (für automatisch weglassen)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for an ICC profile</source>
        <translation>„%1“ ist zu groß für ein ICC-Profil</translation>
    </message>
    <message>
        <source>cannot open the monitor profile &apos;%1&apos;: %2</source>
        <translation>das Monitorprofil „%1“ lässt sich nicht öffnen: %2</translation>
    </message>
    <message>
        <source>the job finished at %1: its checkpoint is spent, and resuming would tattoo it again</source>
        <translation>der Auftrag wurde am %1 beendet: sein Checkpoint ist verbraucht, und ein Fortsetzen würde ihn noch einmal tätowieren</translation>
    </message>
    <message>
        <source>a run from this checkpoint started at %1 and did not stop cleanly, so where the needle got to is unknown: see the job&apos;s log, and prepare what is left as a new job</source>
        <translation>ein Lauf ab diesem Checkpoint begann am %1 und endete nicht sauber, daher ist unbekannt, wie weit die Nadel kam: sehen Sie im Protokoll des Auftrags nach und bereiten Sie den Rest als neuen Auftrag vor</translation>
    </message>
    <message>
        <source>the checkpoint belongs to another job</source>
        <translation>der Checkpoint gehört zu einem anderen Auftrag</translation>
    </message>
    <message>
        <source>the checkpoint names ink %1, but the job has %2</source>
        <translation>der Checkpoint nennt Farbe %1, aber der Auftrag hat %2</translation>
    </message>
    <message>
        <source>the checkpoint is past the end of ink %1 (%2 lines)</source>
        <translation>der Checkpoint liegt hinter dem Ende von Farbe %1 (%2 Zeilen)</translation>
    </message>
    <message>
        <source>the job stopped on another controller (%1; this one is %2): its work coordinates are not this machine&apos;s</source>
        <translation>der Auftrag hielt an einer anderen Steuerung an (%1; diese ist %2): seine Werkstückkoordinaten sind nicht die dieser Maschine</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s version must be 2 or 4, not %1</source>
        <translation>die Version des ICC-Profils muss 2 oder 4 sein, nicht %1</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour is greyer than C*ab %3 (%4 % of the most colourful one): lower --t-skin or --t-old</source>
        <translation>jede Farbe, die die Tinten auf dieser Haut ergeben und die %1 ΔE00 von ihr und %2 ΔE00 von der alten Farbe entfernt ist, ist grauer als C*ab %3 (%4 % der farbigsten): senken Sie --t-skin oder --t-old</translation>
    </message>
    <message>
        <source>a cover-up job tattoos the plan&apos;s added colour ink: functional inks and traces are jobs of their own</source>
        <translation>ein Cover-up-Auftrag tätowiert die im Plan hinzugefügte Farbtinte: funktionelle Tinten und Leiterbahnen sind eigene Aufträge</translation>
    </message>
    <message>
        <source>the preview was cancelled</source>
        <translation>die Vorschau wurde abgebrochen</translation>
    </message>
    <message>
        <source>no writer for &apos;%1&apos;</source>
        <translation>kein Schreiber für „%1“</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos;: %2</source>
        <translation>Fehler beim Schreiben von „%1“: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;</source>
        <translation>„%1“ kann nicht ersetzt werden</translation>
    </message>
    <message>
        <source>Resampling to the machine grid</source>
        <translation>Umrechnen auf das Maschinenraster</translation>
    </message>
    <message>
        <source>Baking the separation for this skin</source>
        <translation>Separation für diese Haut berechnen</translation>
    </message>
    <message>
        <source>Turning colours into liftoffs</source>
        <translation>Farben in Liftoffs umwandeln</translation>
    </message>
    <message>
        <source>Planning toolpaths and writing G-code</source>
        <translation>Werkzeugwege planen und G-Code schreiben</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <source>%1 min</source>
        <translation>%1 min</translation>
    </message>
    <message>
        <source>%1 h %2 min</source>
        <translation>%1 h %2 min</translation>
    </message>
    <message>
        <source>Disconnected.</source>
        <translation>Getrennt.</translation>
    </message>
    <message>
        <source>Unreadable bytes from the controller: the serial line is garbled.</source>
        <translation>Unlesbare Bytes von der Steuerung: die serielle Leitung ist gestört.</translation>
    </message>
    <message>
        <source>%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>%1 unlesbare Bytes von der Steuerung: die serielle Leitung ist gestört (Kabel, Baudrate, ein anderes Programm am Port?)</translation>
    </message>
    <message>
        <source>No answer from the controller on %1 (attempt %2 of %3); resetting it again.</source>
        <translation>Keine Antwort der Steuerung auf %1 (Versuch %2 von %3); sie wird erneut zurückgesetzt.</translation>
    </message>
    <message>
        <source>No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.</source>
        <translation>Keine GRBL-Steuerung hat auf %1 geantwortet (keine Startmeldung); prüfen Sie Port und Baudrate.</translation>
    </message>
    <message>
        <source>The controller sent nothing for %1 s.</source>
        <translation>Die Steuerung hat %1 s lang nichts gesendet.</translation>
    </message>
    <message>
        <source>the port was closed during the job</source>
        <translation>der Port wurde während des Auftrags geschlossen</translation>
    </message>
    <message>
        <source>The port was closed during the job.</source>
        <translation>Der Port wurde während des Auftrags geschlossen.</translation>
    </message>
    <message>
        <source>The port was closed during the dry run.</source>
        <translation>Der Port wurde während des Trockenlaufs geschlossen.</translation>
    </message>
    <message>
        <source>ALARM:%1 — %2</source>
        <translation>ALARM:%1 — %2</translation>
    </message>
    <message>
        <source>The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) before a job, after checking that nothing is in the way.</source>
        <translation>Die Steuerung ist im Alarmzustand gesperrt: referenzieren (Home, $H) oder entsperren (Unlock, $X) Sie sie vor einem Auftrag, nachdem Sie geprüft haben, dass nichts im Weg ist.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is on ($C): it parses lines without moving.</source>
        <translation>Der Prüfmodus der Steuerung ist an ($C): sie liest Zeilen, ohne sich zu bewegen.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is off: it moves again (GRBL resets itself as it leaves it).</source>
        <translation>Der Prüfmodus der Steuerung ist aus: sie bewegt sich wieder (GRBL setzt sich beim Verlassen zurück).</translation>
    </message>
    <message>
        <source>The controller refused %1: error:%2 — %3</source>
        <translation>Die Steuerung hat %1 abgelehnt: error:%2 — %3</translation>
    </message>
    <message>
        <source>Written: %1</source>
        <translation>Geschrieben: %1</translation>
    </message>
    <message>
        <source>error:%1 — %2</source>
        <translation>error:%1 — %2</translation>
    </message>
    <message>
        <source>The controller reports its status every %1 s, not every %2 s as asked; positions and stall detection allow for it.</source>
        <translation>Die Steuerung meldet ihren Zustand alle %1 s, nicht wie verlangt alle %2 s; Positionen und Stillstandserkennung berücksichtigen das.</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>Der Auftrag wurde nicht gestartet: %1</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Hinweis: %1</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Verbinden Sie zuerst die Maschine.</translation>
    </message>
    <message>
        <source>A job is already running.</source>
        <translation>Es läuft bereits ein Auftrag.</translation>
    </message>
    <message>
        <source>No frame: %1</source>
        <translation>Kein Rahmen: %1</translation>
    </message>
    <message>
        <source>No air run: %1</source>
        <translation>Kein Luftlauf: %1</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle to start (unlock or home it).</source>
        <translation>Die Maschine ist %1; sie muss zum Starten Idle sein (entsperren oder referenzieren).</translation>
    </message>
    <message>
        <source>The job was not started: the checkpoint beside it cannot be written (%1).</source>
        <translation>Der Auftrag wurde nicht gestartet: Der Checkpoint daneben kann nicht geschrieben werden (%1).</translation>
    </message>
    <message>
        <source>Connect to an idle machine to resume.</source>
        <translation>Verbinden Sie eine Maschine im Zustand Idle, um fortzusetzen.</translation>
    </message>
    <message>
        <source>Not resumed: %1. Nothing was sent.</source>
        <translation>Nicht fortgesetzt: %1. Es wurde nichts gesendet.</translation>
    </message>
    <message>
        <source>Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.</source>
        <translation>Nicht fortgesetzt: Der Checkpoint kann nicht als benutzt markiert werden (%1). Es wurde nichts gesendet.</translation>
    </message>
    <message>
        <source>Resuming %1 at line %2 of %3. Re-apply the ink if the gun was cleaned or changed. %4</source>
        <translation>%1 wird ab Zeile %2 von %3 fortgesetzt. Tragen Sie die Farbe erneut auf, falls die Maschine gereinigt oder gewechselt wurde. %4</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle for a dry run (unlock or home it).</source>
        <translation>Die Maschine ist %1; sie muss für einen Trockenlauf Idle sein (entsperren oder referenzieren).</translation>
    </message>
    <message>
        <source>ink %1, line %2 &apos;%3&apos;: error:%4 — %5</source>
        <translation>Farbe %1, Zeile %2 „%3“: error:%4 — %5</translation>
    </message>
    <message>
        <source>Not now: a job is running or the machine is not connected.</source>
        <translation>Nicht jetzt: ein Auftrag läuft oder die Maschine ist nicht verbunden.</translation>
    </message>
    <message>
        <source>Not now: a job is running, settings are being written, or the machine is not connected.</source>
        <translation>Jetzt nicht: Ein Auftrag läuft, Einstellungen werden geschrieben, oder die Maschine ist nicht verbunden.</translation>
    </message>
    <message>
        <source>Not a setting: &apos;%1&apos; (expected $N=value)</source>
        <translation>Keine Einstellung: „%1“ (erwartet $N=Wert)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>vom Bediener angehalten</translation>
    </message>
    <message>
        <source>Stopped by the operator.</source>
        <translation>Vom Bediener angehalten.</translation>
    </message>
    <message>
        <source>Emergency stop.</source>
        <translation>Not-Aus.</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>Not-Halt</translation>
    </message>
    <message>
        <source>Cannot save the checkpoint: %1</source>
        <translation>Der Prüfpunkt kann nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <source>The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete it, so that nobody resumes the finished job.</source>
        <translation>Der Auftrag ist beendet, aber sein Checkpoint %1 kann nicht als verbraucht markiert werden (%2): Löschen Sie ihn, damit niemand den beendeten Auftrag fortsetzt.</translation>
    </message>
    <message>
        <source>The serial port failed: %1</source>
        <translation>Der serielle Port ist ausgefallen: %1</translation>
    </message>
    <message>
        <source>the embedded try-on photo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>das eingebettete Anprobe-Foto ist beschädigt (sein SHA-1 ist nicht das gespeicherte)</translation>
    </message>
    <message>
        <source>try_on.placement.corners_px must hold four [x, y] points</source>
        <translation>try_on.placement.corners_px muss vier [x, y]-Punkte enthalten</translation>
    </message>
    <message>
        <source>try_on.placement.bend_axis must be height or width</source>
        <translation>try_on.placement.bend_axis muss height oder width sein</translation>
    </message>
    <message>
        <source>try_on.placement.ruler needs two different ends and a positive length</source>
        <translation>try_on.placement.ruler braucht zwei verschiedene Enden und eine positive Länge</translation>
    </message>
    <message>
        <source>try_on.placement: the corners must be finite and the sizes 0 or positive</source>
        <translation>try_on.placement: die Ecken müssen endlich und die Größen 0 oder positiv sein</translation>
    </message>
    <message>
        <source>black</source>
        <translation>schwarz</translation>
    </message>
    <message>
        <source>white</source>
        <translation>weiß</translation>
    </message>
    <message>
        <source>dark grey</source>
        <translation>dunkelgrau</translation>
    </message>
    <message>
        <source>grey</source>
        <translation>grau</translation>
    </message>
    <message>
        <source>pink</source>
        <translation>rosa</translation>
    </message>
    <message>
        <source>dark red</source>
        <translation>dunkelrot</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rot</translation>
    </message>
    <message>
        <source>brown</source>
        <translation>braun</translation>
    </message>
    <message>
        <source>orange</source>
        <translation>orange</translation>
    </message>
    <message>
        <source>olive</source>
        <translation>oliv</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>gelb</translation>
    </message>
    <message>
        <source>yellow-green</source>
        <translation>gelbgrün</translation>
    </message>
    <message>
        <source>dark green</source>
        <translation>dunkelgrün</translation>
    </message>
    <message>
        <source>green</source>
        <translation>grün</translation>
    </message>
    <message>
        <source>turquoise</source>
        <translation>türkis</translation>
    </message>
    <message>
        <source>dark blue</source>
        <translation>dunkelblau</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>blau</translation>
    </message>
    <message>
        <source>violet</source>
        <translation>violett</translation>
    </message>
    <message>
        <source>purple</source>
        <translation>lila</translation>
    </message>
    <message>
        <source>magenta</source>
        <translation>magenta</translation>
    </message>
    <message>
        <source>the bend needs the design&apos;s size: draw a ruler on the photo or give the design&apos;s width in mm</source>
        <translation>die Biegung braucht die Größe des Motivs: zeichnen Sie ein Lineal auf das Foto oder geben Sie die Breite des Motivs in mm an</translation>
    </message>
    <message>
        <source>the design wraps more than half way round the limb at a %1 mm radius; give a larger radius</source>
        <translation>bei %1 mm Radius reicht das Motiv mehr als halb um das Glied; geben Sie einen größeren Radius an</translation>
    </message>
    <message>
        <source>there is no design to try on</source>
        <translation>es gibt kein Motiv zum Anprobieren</translation>
    </message>
    <message>
        <source>there is no photo to try the design on</source>
        <translation>es gibt kein Foto, auf dem das Motiv anprobiert werden kann</translation>
    </message>
    <message>
        <source>the try-on was cancelled</source>
        <translation>die Anprobe wurde abgebrochen</translation>
    </message>
    <message>
        <source>the design has no size to place</source>
        <translation>das Motiv hat keine Größe zum Platzieren</translation>
    </message>
    <message>
        <source>a corner of the placement is not a number</source>
        <translation>eine Ecke der Platzierung ist keine Zahl</translation>
    </message>
    <message>
        <source>the design&apos;s four corners do not make a quad (they cross, fold or lie on a line); drag them apart</source>
        <translation>die vier Ecken des Motivs bilden kein Viereck (sie kreuzen sich, falten sich oder liegen auf einer Linie); ziehen Sie sie auseinander</translation>
    </message>
    <message>
        <source>the prediction is not the design&apos;s size</source>
        <translation>die Vorhersage hat nicht die Größe des Motivs</translation>
    </message>
    <message>
        <source>the proof needs the design and its prediction</source>
        <translation>der Entwurf braucht das Motiv und seine Vorhersage</translation>
    </message>
    <message>
        <source>predicting the design on the skin</source>
        <translation>Motiv auf der Haut vorhersagen</translation>
    </message>
    <message>
        <source>putting the tattoo on the photo</source>
        <translation>Tattoo auf das Foto setzen</translation>
    </message>
    <message>
        <source>estimating the machine time</source>
        <translation>Maschinenzeit schätzen</translation>
    </message>
    <message>
        <source>the proof was cancelled</source>
        <translation>der Entwurf wurde abgebrochen</translation>
    </message>
    <message>
        <source>writing the proof</source>
        <translation>Entwurf schreiben</translation>
    </message>
    <message>
        <source>%1.data_base64: %2</source>
        <translation>%1.data_base64: %2</translation>
    </message>
    <message>
        <source>there is no design to age</source>
        <translation>es gibt kein Motiv zum Altern</translation>
    </message>
    <message>
        <source>ageing needs the design&apos;s width on the skin in mm</source>
        <translation>die Alterung braucht die Breite des Motivs auf der Haut in mm</translation>
    </message>
    <message>
        <source>the preview&apos;s table is for another ink set</source>
        <translation>die Tabelle der Vorschau gehört zu einem anderen Farbsatz</translation>
    </message>
    <message>
        <source>the age must be from 0 to 100 years, not %1</source>
        <translation>das Alter muss zwischen 0 und 100 Jahren liegen, nicht %1</translation>
    </message>
    <message>
        <source>the spread after 10 years must be from 0 to 10 mm</source>
        <translation>die Ausbreitung nach 10 Jahren muss zwischen 0 und 10 mm liegen</translation>
    </message>
    <message>
        <source>the ageing input is for another ink set</source>
        <translation>die Alterungsdaten gehören zu einem anderen Farbsatz</translation>
    </message>
    <message>
        <source>the ageing was cancelled</source>
        <translation>die Alterung wurde abgebrochen</translation>
    </message>
    <message>
        <source>must be a positive number of years</source>
        <translation>muss eine positive Zahl von Jahren sein</translation>
    </message>
    <message>
        <source>ageing.sun must be none, low or high</source>
        <translation>ageing.sun muss none, low oder high sein</translation>
    </message>
    <message>
        <source>ageing.half_life_years.%1 must be a positive number of years</source>
        <translation>ageing.half_life_years.%1 muss eine positive Zahl von Jahren sein</translation>
    </message>
    <message>
        <source>ageing.years must be from 0 to 100</source>
        <translation>ageing.years muss zwischen 0 und 100 liegen</translation>
    </message>
    <message>
        <source>ageing.sigma10_mm must be from 0 to 10</source>
        <translation>ageing.sigma10_mm muss zwischen 0 und 10 liegen</translation>
    </message>
    <message>
        <source>the fade scale must be from 0 to 100</source>
        <translation>der Verblassungsfaktor muss zwischen 0 und 100 liegen</translation>
    </message>
    <message>
        <source>the photo of the old tattoo is not on the design&apos;s pixels</source>
        <translation>das Foto des alten Tattoos liegt nicht auf den Pixeln des Motivs</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s age must be more than 0 and at most 100 years</source>
        <translation>das Alter des alten Tattoos muss über 0 und höchstens 100 Jahre sein</translation>
    </message>
    <message>
        <source>the design has no ink to compare with the photo</source>
        <translation>das Motiv hat keine Farbe, die mit dem Foto verglichen werden kann</translation>
    </message>
    <message>
        <source>the fit was cancelled</source>
        <translation>die Anpassung wurde abgebrochen</translation>
    </message>
    <message>
        <source>ageing.fade_scale must be from 0 to 100</source>
        <translation>ageing.fade_scale muss zwischen 0 und 100 liegen</translation>
    </message>
    <message>
        <source>ageing.aged_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>ageing.aged_substrate &apos;%1&apos; ist weder in der Bibliothek noch im Projekt</translation>
    </message>
    <message>
        <source>there is no image to write</source>
        <translation>es gibt kein Bild zum Schreiben</translation>
    </message>
    <message>
        <source>the image was not written: cancelled</source>
        <translation>das Bild wurde nicht geschrieben: abgebrochen</translation>
    </message>
    <message>
        <source>the ink maps were not written: cancelled</source>
        <translation>die Farbkarten wurden nicht geschrieben: abgebrochen</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingPanel</name>
    <message>
        <source>How many years after healing</source>
        <translation>Wie viele Jahre nach dem Abheilen</translation>
    </message>
    <message>
        <source>no sun</source>
        <translation>keine Sonne</translation>
    </message>
    <message>
        <source>some sun</source>
        <translation>etwas Sonne</translation>
    </message>
    <message>
        <source>much sun</source>
        <translation>viel Sonne</translation>
    </message>
    <message>
        <source>The sun fades inks faster: 1, 1.5 or 3 times as fast (assumptions; see the user guide)</source>
        <translation>Die Sonne bleicht die Farben schneller: 1-, 1,5- oder 3-mal so schnell (Annahmen; siehe Benutzerhandbuch)</translation>
    </message>
    <message>
        <source>Model &amp;Settings…</source>
        <translation>Modell&amp;einstellungen…</translation>
    </message>
    <message>
        <source>The spread after 10 years, spreading and fading, and each ink&apos;s half-life</source>
        <translation>Die Ausbreitung nach 10 Jahren, Ausbreiten und Verblassen und die Halbwertszeit jeder Farbe</translation>
    </message>
    <message>
        <source>Lines thinner and gaps narrower than the spread keeps at this age</source>
        <translation>Linien, die dünner, und Lücken, die schmaler sind, als die Ausbreitung in diesem Alter erhält</translation>
    </message>
    <message>
        <source>Age:</source>
        <translation>Alter:</translation>
    </message>
    <message>
        <source>Sun:</source>
        <translation>Sonne:</translation>
    </message>
    <message>
        <source>Details at risk:</source>
        <translation>Gefährdete Details:</translation>
    </message>
    <message>
        <source>line of %1, %2 mm wide (at %3, %4 mm)</source>
        <translation>Linie aus %1, %2 mm breit (bei %3, %4 mm)</translation>
    </message>
    <message>
        <source>gap of %1 mm (at %2, %3 mm)</source>
        <translation>Lücke von %1 mm (bei %2, %3 mm)</translation>
    </message>
    <message>
        <source>In %1 years the ink has spread by σ %2 mm; %3 details at risk.</source>
        <translation>In %1 Jahren hat sich die Farbe um σ %2 mm ausgebreitet; %3 Details sind gefährdet.</translation>
    </message>
    <message>
        <source>Change Sun Exposure</source>
        <translation>Sonneneinstrahlung ändern</translation>
    </message>
    <message>
        <source>Change Age</source>
        <translation>Alter ändern</translation>
    </message>
    <message>
        <source>%1 years</source>
        <translation>%1 Jahre</translation>
    </message>
    <message>
        <source>Ageing Model</source>
        <translation>Alterungsmodell</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How far the ink has spread after 10 years (σ of a Gaussian; 0.4 mm by default, after I. Eames 2011)</source>
        <translation>Wie weit sich die Farbe nach 10 Jahren ausgebreitet hat (σ einer Gauß-Verteilung; standardmäßig 0,4 mm, nach I. Eames 2011)</translation>
    </message>
    <message>
        <source>Spreading</source>
        <translation>Ausbreiten</translation>
    </message>
    <message>
        <source>Fading</source>
        <translation>Verblassen</translation>
    </message>
    <message>
        <source>Spread after 10 years:</source>
        <translation>Ausbreitung nach 10 Jahren:</translation>
    </message>
    <message>
        <source> years</source>
        <translation> Jahre</translation>
    </message>
    <message>
        <source>Out of the sun; the device file&apos;s value or an assumption from the ink&apos;s colour until you set one</source>
        <translation>Ohne Sonne; der Wert aus der Gerätedatei oder eine Annahme nach der Farbe der Tinte, bis Sie einen setzen</translation>
    </message>
    <message>
        <source>Half-life of %1:</source>
        <translation>Halbwertszeit von %1:</translation>
    </message>
    <message>
        <source>Change Ageing Model</source>
        <translation>Alterungsmodell ändern</translation>
    </message>
    <message>
        <source>&amp;Fit to an Old Tattoo…</source>
        <translation>An ein altes &amp;Tattoo anpassen…</translation>
    </message>
    <message>
        <source>The spread and the fading fitted to a photo of one of the client&apos;s healed tattoos of known age, and its design</source>
        <translation>Ausbreitung und Verblassen an ein Foto eines abgeheilten Tattoos des Kunden bekannten Alters und sein Motiv angepasst</translation>
    </message>
    <message>
        <source>Fit Ageing to an Old Tattoo</source>
        <translation>Alterung an ein altes Tattoo anpassen</translation>
    </message>
    <message>
        <source>Fitted to the old tattoo: spread %1 mm after 10 years, fading ×%2 (mean %3 ΔE00 from the photo; %4 with the defaults).</source>
        <translation>An das alte Tattoo angepasst: Ausbreitung %1 mm nach 10 Jahren, Verblassen ×%2 (im Mittel %3 ΔE00 vom Foto; %4 mit den Standardwerten).</translation>
    </message>
    <message>
        <source>The Old Tattoo&apos;s Design</source>
        <translation>Das Motiv des alten Tattoos</translation>
    </message>
    <message>
        <source>A Photo of the Old Tattoo Healed, Framed as Its Design</source>
        <translation>Ein Foto des abgeheilten alten Tattoos, wie sein Motiv gerahmt</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Fit to an Old Tattoo</source>
        <translation>An ein altes Tattoo anpassen</translation>
    </message>
    <message>
        <source>How many years old is that tattoo?</source>
        <translation>Wie viele Jahre alt ist dieses Tattoo?</translation>
    </message>
    <message>
        <source>The preview is not ready yet; fit when it shows.</source>
        <translation>Die Vorschau ist noch nicht fertig; passen Sie an, sobald sie erscheint.</translation>
    </message>
    <message>
        <source>Fitting the ageing to the old tattoo…</source>
        <translation>Die Alterung wird an das alte Tattoo angepasst…</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>unverändert</translation>
    </message>
    <message>
        <source>The skin at that age, if it will change (a tan, a lighter skin); the ink is coloured on it</source>
        <translation>Die Haut in diesem Alter, falls sie sich ändert (Bräune, hellere Haut); die Farbe wird auf ihr berechnet</translation>
    </message>
    <message>
        <source>Skin then:</source>
        <translation>Haut dann:</translation>
    </message>
    <message>
        <source>Change the Skin in Later Years</source>
        <translation>Haut in späteren Jahren ändern</translation>
    </message>
    <message>
        <source>The skin &apos;%1&apos; is not in the library.</source>
        <translation>Die Haut &apos;%1&apos; ist nicht in der Bibliothek.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingView</name>
    <message>
        <source>Left: the tattoo healed. Right: the same in the years the Ageing panel says, with the details at risk marked.</source>
        <translation>Links: das abgeheilte Tattoo. Rechts: dasselbe nach den Jahren, die das Alterungsfeld angibt, mit den gefährdeten Details markiert.</translation>
    </message>
    <message>
        <source>The aged tattoo is being computed…</source>
        <translation>Das gealterte Tattoo wird berechnet…</translation>
    </message>
    <message>
        <source>Healed</source>
        <translation>Abgeheilt</translation>
    </message>
    <message>
        <source>In %1 years: details at risk: %2</source>
        <translation>In %1 Jahren: gefährdete Details: %2</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::Autosave</name>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Automatisches Speichern fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Calibration target</source>
        <translation>Testtafel</translation>
    </message>
    <message>
        <source>Choose what to calibrate, save the target, tattoo it and measure every patch.</source>
        <translation>Wählen Sie, was kalibriert werden soll, speichern Sie die Testtafel, tätowieren Sie sie und messen Sie jedes Feld.</translation>
    </message>
    <message>
        <source>The machine and its inks (primaries target, plus the liftoff ramps)</source>
        <translation>Die Maschine und ihre Farben (Primärfarben-Testtafel, dazu die Liftoff-Rampen)</translation>
    </message>
    <message>
        <source>A new skin sheet, with the current inks (skin set: five patches)</source>
        <translation>Ein neuer Hautbogen mit den aktuellen Farben (Hautsatz: fünf Felder)</translation>
    </message>
    <message>
        <source>Save Target Files…</source>
        <translation>Testtafel-Dateien speichern…</translation>
    </message>
    <message>
        <source>Folder for the Target Files</source>
        <translation>Ordner für die Testtafel-Dateien</translation>
    </message>
    <message>
        <source>Cannot save the target</source>
        <translation>Die Testtafel kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Import measurements</source>
        <translation>Messungen importieren</translation>
    </message>
    <message>
        <source>CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID.</source>
        <translation>CGATS (i1Profiler, ArgyllCMS .ti3) oder CSV, beliebiges Wellenlängenraster; Felder werden über SAMPLE_ID zugeordnet.</translation>
    </message>
    <message>
        <source>Primaries:</source>
        <translation>Primärfarben:</translation>
    </message>
    <message>
        <source>Ramps (optional):</source>
        <translation>Rampen (optional):</translation>
    </message>
    <message>
        <source>Skin set:</source>
        <translation>Hautsatz:</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>nicht geladen</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Open Measurements</source>
        <translation>Messungen öffnen</translation>
    </message>
    <message>
        <source>Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)</source>
        <translation>Messungen (*.txt *.cgats *.ti3 *.csv *.tsv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurements</source>
        <translation>Die Messungen können nicht importiert werden</translation>
    </message>
    <message>
        <source>Use Virtual Lab Measurements</source>
        <translation>Messungen des virtuellen Labors verwenden</translation>
    </message>
    <message>
        <source>Simulate tattooing and measuring the target with the virtual lab&apos;s machine (realistic noise)</source>
        <translation>Tätowieren und Messen der Testtafel mit der Maschine des virtuellen Labors simulieren (realistisches Rauschen)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Anpassen</translation>
    </message>
    <message>
        <source>Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save.</source>
        <translation>Kubelka-Munk-Anpassung mit Ceres (Methode Gl. 4–6); das aktuelle Gerät bleibt unberührt, bis Sie speichern.</translation>
    </message>
    <message>
        <source>Cancel Fit</source>
        <translation>Anpassung abbrechen</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfen</translation>
    </message>
    <message>
        <source>Patch</source>
        <translation>Feld</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Inhalt</translation>
    </message>
    <message>
        <source>ΔE00</source>
        <translation>ΔE00</translation>
    </message>
    <message>
        <source>Measured L*a*b*</source>
        <translation>Gemessenes L*a*b*</translation>
    </message>
    <message>
        <source>Predicted L*a*b*</source>
        <translation>Vorhergesagtes L*a*b*</translation>
    </message>
    <message>
        <source>Measured | Predicted</source>
        <translation>Gemessen | Vorhergesagt</translation>
    </message>
    <message>
        <source>ΔE00 Histogram</source>
        <translation>ΔE00-Histogramm</translation>
    </message>
    <message>
        <source>ΔE00 Table</source>
        <translation>ΔE00-Tabelle</translation>
    </message>
    <message>
        <source>K and S Spectra</source>
        <translation>K- und S-Spektren</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>e.g. client-0412</source>
        <translation>z. B. kundin-0412</translation>
    </message>
    <message>
        <source>Use it in the studio now</source>
        <translation>Jetzt im Studio verwenden</translation>
    </message>
    <message>
        <source>Save to File…</source>
        <translation>In Datei speichern…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Kalibrierung speichern</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Speichern nicht möglich</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Skin id:</source>
        <translation>Haut-ID:</translation>
    </message>
    <message>
        <source>My machine</source>
        <translation>Meine Maschine</translation>
    </message>
    <message>
        <source>New skin</source>
        <translation>Neue Haut</translation>
    </message>
    <message>
        <source>Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo both targets on the white sheet, measure every patch keeping its SAMPLE_ID.</source>
        <translation>Primärfarben: %1 Felder zu 6 mm (jede Farbe mit 25/50/75/100 % Deckung, kombiniert bis 100 %). Rampen: %2 Felder, jede Farbe allein von 0,5 bis 2,4 mm. Speichern Sie die Testtafel-Dateien, tätowieren Sie beide Testtafeln auf den weißen Bogen und messen Sie jedes Feld mit seiner SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it on the new skin sheet and measure every patch.</source>
        <translation>Hautsatz: der bloße Bogen und jede Farbe in ihrer stärksten Stufe (%1 Felder). Tätowieren Sie ihn auf den neuen Hautbogen und messen Sie jedes Feld.</translation>
    </message>
    <message>
        <source>%1 (%2 patches)</source>
        <translation>%1 (%2 Felder)</translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>Nicht importiert: %1</translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation>%1 importiert.</translation>
    </message>
    <message>
        <source>virtual lab</source>
        <translation>virtuelles Labor</translation>
    </message>
    <message>
        <source>virtual lab, Monk 5 sheet</source>
        <translation>virtuelles Labor, Bogen Monk 5</translation>
    </message>
    <message>
        <source>Virtual-lab measurements with realistic noise.</source>
        <translation>Messungen des virtuellen Labors mit realistischem Rauschen.</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Anpassen…</translation>
    </message>
    <message>
        <source>Done: mean %1, max %2 ΔE00. Continue to review the fit.</source>
        <translation>Fertig: Mittel %1, max. %2 ΔE00. Weiter zur Prüfung der Anpassung.</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>kein Ergebnis</translation>
    </message>
    <message>
        <source>The fit did not succeed: %1</source>
        <translation>Die Anpassung ist nicht gelungen: %1</translation>
    </message>
    <message>
        <source>Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.</source>
        <translation>Anpassung: Mittel %1, Std.-abw. %2, max. %3 ΔE00 über %4 Felder.</translation>
    </message>
    <message>
        <source>%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).</source>
        <translation>%1-fache Kreuzvalidierung: Mittel %2, Std.-abw. %3, max. %4 ΔE00 (die Veröffentlichung nennt 2,6 / 1,1 / 5,2).</translation>
    </message>
    <message>
        <source>Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).</source>
        <translation>Hautanpassung: Mittel %1, Std.-abw. %2, max. %3 ΔE00 über die fünf Felder (die Veröffentlichung nennt 0,84 / 0,64 / 2,22).</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>primaries</source>
        <translation>Primärfarben</translation>
    </message>
    <message>
        <source>ramps</source>
        <translation>Rampen</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CompareView</name>
    <message>
        <source>Design</source>
        <translation>Motiv</translation>
    </message>
    <message>
        <source>Predicted on skin (healed)</source>
        <translation>Vorhersage auf der Haut (verheilt)</translation>
    </message>
    <message>
        <source>Design (click or press T to see the prediction)</source>
        <translation>Motiv (klicken oder T drücken für die Vorhersage)</translation>
    </message>
    <message>
        <source>Predicted (click or press T to see the design)</source>
        <translation>Vorhersage (klicken oder T drücken für das Motiv)</translation>
    </message>
    <message>
        <source>Out of gamut: hatched colours cannot show on this skin</source>
        <translation>Außerhalb des Gamuts: schraffierte Farben können auf dieser Haut nicht erscheinen</translation>
    </message>
    <message>
        <source>ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10</source>
        <translation>ΔE00 gewollt gegen vorhergesagt: blau 0, grün 2, gelb 5, rot ≥ 10</translation>
    </message>
    <message>
        <source>Design | prediction (drag the divider)</source>
        <translation>Motiv | Vorhersage (Trennlinie ziehen)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>in</source>
        <translation>in</translation>
    </message>
    <message>
        <source>No cover-up: load the old tattoo in the Cover-up panel</source>
        <translation>Kein Cover-up: Laden Sie das alte Tattoo im Cover-up-Bereich</translation>
    </message>
    <message>
        <source>Old tattoo on the skin</source>
        <translation>Altes Tattoo auf der Haut</translation>
    </message>
    <message>
        <source>New design over it, as planned (Eq. 10)</source>
        <translation>Neues Motiv darüber, wie geplant (Gl. 10)</translation>
    </message>
    <message>
        <source>As planned (Eq. 10)</source>
        <translation>Wie geplant (Gl. 10)</translation>
    </message>
    <message>
        <source>By the rule of thumb</source>
        <translation>Nach der Faustregel</translation>
    </message>
    <message>
        <source>Old tattoo under the new design: drag to align it (opacity and scale in the Cover-up panel)</source>
        <translation>Altes Tattoo unter dem neuen Motiv: ziehen, um es auszurichten (Deckkraft und Maßstab im Cover-up-Bereich)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ControllerSettingsView</name>
    <message>
        <source>Setting</source>
        <translation>Einstellung</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Bedeutung</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Steuerung</translation>
    </message>
    <message>
        <source>Machine profile</source>
        <translation>Maschinenprofil</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>Read Settings Again ($$)</source>
        <translation>Einstellungen erneut lesen ($$)</translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation>mindestens %1</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>nicht gemeldet</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>stimmt</translation>
    </message>
    <message>
        <source>Write the Profile&apos;s Values…</source>
        <translation>Werte des Profils schreiben…</translation>
    </message>
    <message>
        <source>Sets soft limits, laser mode, the gun&apos;s range, junction deviation, rates and accelerations to what the machine profile and the time estimates assume. Steps per mm and travel are the machine&apos;s own and are never written.</source>
        <translation>Setzt Software-Endschalter, Lasermodus, den Bereich der Maschine, Kurvenabweichung, Geschwindigkeiten und Beschleunigungen auf das, was das Maschinenprofil und die Zeitschätzungen annehmen. Schritte pro mm und Verfahrwege gehören zur Maschine und werden nie geschrieben.</translation>
    </message>
    <message>
        <source>$%1 %2: %3 → %4</source>
        <translation>$%1 %2: %3 → %4</translation>
    </message>
    <message>
        <source>Write these settings into the controller (its EEPROM)?</source>
        <translation>Diese Einstellungen in die Steuerung (ihr EEPROM) schreiben?</translation>
    </message>
    <message>
        <source>Soft limits need homing ($22=1) on the controller; without it GRBL refuses $20=1 and says so.</source>
        <translation>Software-Endschalter brauchen die Referenzfahrt ($22=1) auf der Steuerung; ohne sie lehnt GRBL $20=1 ab und sagt es.</translation>
    </message>
    <message>
        <source>Write Controller Settings</source>
        <translation>Steuerungseinstellungen schreiben</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupController</name>
    <message>
        <source>Reading the old tattoo</source>
        <translation>Das alte Tattoo lesen</translation>
    </message>
    <message>
        <source>Reading the old job&apos;s G-code</source>
        <translation>Den G-Code des alten Auftrags lesen</translation>
    </message>
    <message>
        <source>Separating the old ink</source>
        <translation>Die alte Farbe separieren</translation>
    </message>
    <message>
        <source>Planning the new ink over the old (Eq. 10)</source>
        <translation>Die neue Farbe über der alten planen (Gl. 10)</translation>
    </message>
    <message>
        <source>Drawing the results</source>
        <translation>Die Ergebnisse zeichnen</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Altes Tattoo laden</translation>
    </message>
    <message>
        <source>Align Old Tattoo</source>
        <translation>Altes Tattoo ausrichten</translation>
    </message>
    <message>
        <source>Set Old Tattoo&apos;s Skin</source>
        <translation>Haut des alten Tattoos festlegen</translation>
    </message>
    <message>
        <source>Old Tattoo Is a Photo</source>
        <translation>Altes Tattoo ist ein Foto</translation>
    </message>
    <message>
        <source>Old Tattoo Is Its Design</source>
        <translation>Altes Tattoo ist sein Motiv</translation>
    </message>
    <message>
        <source>Remove Old Tattoo</source>
        <translation>Altes Tattoo entfernen</translation>
    </message>
    <message>
        <source>Planning the cover-up was cancelled.</source>
        <translation>Die Planung des Cover-ups wurde abgebrochen.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupPane</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupPanel</name>
    <message>
        <source>Load Old Tattoo…</source>
        <translation>Altes Tattoo laden…</translation>
    </message>
    <message>
        <source>The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin</source>
        <translation>Das zu überdeckende Tattoo: ein Bild seines Motivs, eine Auftragsdatei dieses Studios oder ein Foto des verheilten Tattoos auf der Haut</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <source>No cover-up: the design is tattooed on bare skin</source>
        <translation>Kein Cover-up: das Motiv wird auf bloße Haut tätowiert</translation>
    </message>
    <message>
        <source>No old tattoo: load one to plan a cover-up.</source>
        <translation>Kein altes Tattoo: laden Sie eines, um ein Cover-up zu planen.</translation>
    </message>
    <message>
        <source>The old design (as it was tattooed)</source>
        <translation>Das alte Motiv (wie es tätowiert wurde)</translation>
    </message>
    <message>
        <source>A photo of the healed tattoo</source>
        <translation>Ein Foto des verheilten Tattoos</translation>
    </message>
    <message>
        <source>A job file of this studio</source>
        <translation>Eine Auftragsdatei dieses Studios</translation>
    </message>
    <message>
        <source>The old image is:</source>
        <translation>Das alte Bild ist:</translation>
    </message>
    <message>
        <source>The skin the old tattoo&apos;s separation was planned on (for an old design or job)</source>
        <translation>Die Haut, auf der die Separation des alten Tattoos geplant wurde (für ein altes Motiv oder einen Auftrag)</translation>
    </message>
    <message>
        <source>Old tattoo planned on:</source>
        <translation>Altes Tattoo geplant auf:</translation>
    </message>
    <message>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <source> ×</source>
        <translation> ×</translation>
    </message>
    <message>
        <source>Offset (x, y):</source>
        <translation>Versatz (x, y):</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Maßstab:</translation>
    </message>
    <message>
        <source>How strongly the new design is drawn over the old tattoo, to align them</source>
        <translation>Wie stark das neue Motiv über dem alten Tattoo gezeichnet wird, um beide auszurichten</translation>
    </message>
    <message>
        <source>New design over old:</source>
        <translation>Neues Motiv über altem:</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Old on skin (new design over it)</source>
        <translation>Alt auf der Haut (neues Motiv darüber)</translation>
    </message>
    <message>
        <source>New, as planned</source>
        <translation>Neu, wie geplant</translation>
    </message>
    <message>
        <source>New, by the rule of thumb</source>
        <translation>Neu, nach Faustregel</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Alt</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Neu</translation>
    </message>
    <message>
        <source>Pixels</source>
        <translation>Pixel</translation>
    </message>
    <message>
        <source>Plan ΔE00</source>
        <translation>Plan ΔE00</translation>
    </message>
    <message>
        <source>Rule ΔE00</source>
        <translation>Regel ΔE00</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Hinweis</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planen…</translation>
    </message>
    <message>
        <source>Planning… %p%</source>
        <translation>Planen… %p %</translation>
    </message>
    <message>
        <source>The client&apos;s skin</source>
        <translation>Die Haut der Kundin oder des Kunden</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Altes Tattoo laden</translation>
    </message>
    <message>
        <source>Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</source>
        <translation>Alte Tattoos: Motive, Fotos und Aufträge (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</translation>
    </message>
    <message>
        <source>;;Tattoo jobs (*.json)</source>
        <translation>;;Tattoo-Aufträge (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the old tattoo</source>
        <translation>Das alte Tattoo kann nicht geladen werden</translation>
    </message>
    <message>
        <source>%1

Choose an image of the old design, a photo of it healed, or a job file of this studio.</source>
        <translation>%1

Wählen Sie ein Bild des alten Motivs, ein Foto des verheilten Tattoos oder eine Auftragsdatei dieses Studios.</translation>
    </message>
    <message>
        <source>job</source>
        <translation>Auftrag</translation>
    </message>
    <message>
        <source>photo</source>
        <translation>Foto</translation>
    </message>
    <message>
        <source>design</source>
        <translation>Motiv</translation>
    </message>
    <message>
        <source>Old tattoo: %1 (%2)</source>
        <translation>Altes Tattoo: %1 (%2)</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Geplant</translation>
    </message>
    <message>
        <source>Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (&gt; 5 ΔE00)</source>
        <translation>Plan (Gl. 10): Mittel %1 ΔE00 (max. %2) · Faustregel: Mittel %3 (max. %4) · %5 von %6 Pixeln sind nicht erreichbar (&gt; 5 ΔE00)</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <source>bare skin</source>
        <translation>bloße Haut</translation>
    </message>
    <message>
        <source>cannot be reached over the old ink</source>
        <translation>über der alten Farbe nicht erreichbar</translation>
    </message>
    <message>
        <source>no ink needed</source>
        <translation>keine Farbe nötig</translation>
    </message>
    <message>
        <source>ΔE00 of the plan (red ≥ 10)</source>
        <translation>ΔE00 des Plans (rot ≥ 10)</translation>
    </message>
    <message>
        <source>Show on Canvas</source>
        <translation>Auf der Arbeitsfläche zeigen</translation>
    </message>
    <message>
        <source>The old tattoo under the new design on the main canvas: drag it there to align it; View ▸ View Mode has the plan and the rule of thumb too</source>
        <translation>Das alte Tattoo unter dem neuen Motiv auf der Arbeitsfläche: dort ziehen, um es auszurichten; Ansicht ▸ Ansichtsmodus zeigt auch den Plan und die Faustregel</translation>
    </message>
    <message>
        <source>The old ink: %1 pixels come out more than 5 ΔE00 worse than the same colours on bare skin; %2 of the unreachable pixels cannot be reached on bare skin either (this skin&apos;s own gamut)</source>
        <translation>Die alte Tinte: %1 Pixel werden mehr als 5 ΔE00 schlechter als dieselben Farben auf unbehandelter Haut; %2 der unerreichbaren Pixel sind auch auf unbehandelter Haut nicht erreichbar (der eigene Farbumfang dieser Haut)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DesignColourButton</name>
    <message>
        <source>sRGB (untagged)</source>
        <translation>sRGB (ohne Profil)</translation>
    </message>
    <message>
        <source>%1 (embedded profile)</source>
        <translation>%1 (eingebettetes Profil)</translation>
    </message>
    <message>
        <source>Linear Rec.709 (float data)</source>
        <translation>Linear Rec.709 (Gleitkommadaten)</translation>
    </message>
    <message>
        <source>%1 (OpenColorIO)</source>
        <translation>%1 (OpenColorIO)</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. Click to choose its input colour space (OpenColorIO).</source>
        <translation>Die Farben des Motivs werden als %1 gelesen und in das sRGB des Studios umgerechnet. Klicken, um seinen Eingangsfarbraum zu wählen (OpenColorIO).</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).</source>
        <translation>Die Farben des Motivs werden als %1 gelesen und in das sRGB des Studios umgerechnet. Der Eingangsfarbraum lässt sich für Gleitkomma- und 16-Bit-Motive (EXR, TIFF) wählen.</translation>
    </message>
    <message>
        <source>As the File Says</source>
        <translation>Wie die Datei es angibt</translation>
    </message>
    <message>
        <source>Built-in OCIO config</source>
        <translation>Eingebaute OCIO-Konfiguration</translation>
    </message>
    <message>
        <source>OCIO config %1</source>
        <translation>OCIO-Konfiguration %1</translation>
    </message>
    <message>
        <source>Cannot read the design that way</source>
        <translation>Das Motiv lässt sich so nicht lesen</translation>
    </message>
    <message>
        <source>Open OCIO Config…</source>
        <translation>OCIO-Konfiguration öffnen…</translation>
    </message>
    <message>
        <source>Use the Built-in Config</source>
        <translation>Eingebaute Konfiguration verwenden</translation>
    </message>
    <message>
        <source>Use $OCIO (%1)</source>
        <translation>$OCIO verwenden (%1)</translation>
    </message>
    <message>
        <source>Cannot use the OCIO config</source>
        <translation>Die OCIO-Konfiguration ist nicht verwendbar</translation>
    </message>
    <message>
        <source>Open OCIO Config</source>
        <translation>OCIO-Konfiguration öffnen</translation>
    </message>
    <message>
        <source>OpenColorIO configs (*.ocio)</source>
        <translation>OpenColorIO-Konfigurationen (*.ocio)</translation>
    </message>
    <message>
        <source>The sample design is sRGB.</source>
        <translation>Das Beispielmotiv ist sRGB.</translation>
    </message>
    <message>
        <source>The OCIO config has no colour space &apos;%1&apos;.</source>
        <translation>Die OCIO-Konfiguration hat keinen Farbraum „%1“.</translation>
    </message>
    <message>
        <source>Read the Design as Its File Says</source>
        <translation>Motiv lesen, wie die Datei es angibt</translation>
    </message>
    <message>
        <source>Read the Design as %1</source>
        <translation>Motiv als %1 lesen</translation>
    </message>
    <message>
        <source>Reading the design as %1…</source>
        <translation>Motiv wird als %1 gelesen…</translation>
    </message>
    <message>
        <source>its file says</source>
        <translation>seine Datei angibt</translation>
    </message>
    <message>
        <source>The design changed meanwhile; it was not read again.</source>
        <translation>Das Motiv hat sich inzwischen geändert; es wurde nicht neu gelesen.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DocumentManager</name>
    <message>
        <source>Skin-Screen projects (*.skinscreen)</source>
        <translation>Skin-Screen-Projekte (*.skinscreen)</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>Das Motiv kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>„%1“ kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>Opened %1 (%2).</source>
        <translation>%1 geöffnet (%2).</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Das Projekt kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Projekt %1 geöffnet.</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>Das Projekt kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 gespeichert.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The project &apos;%1&apos; has unsaved changes. Save them first?</source>
        <translation>Das Projekt „%1“ hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Ungespeicherte Arbeit wiederherstellen</translation>
    </message>
    <message>
        <source>Skin-Screen Studio did not close properly. Recover the unsaved work on &apos;%1&apos; (autosaved %2)?</source>
        <translation>Skin-Screen Studio wurde nicht ordnungsgemäß beendet. Die ungespeicherte Arbeit an „%1“ wiederherstellen (automatisch gespeichert %2)?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Wiederherstellen nicht möglich</translation>
    </message>
    <message>
        <source>Recovered the unsaved work on %1.</source>
        <translation>Die ungespeicherte Arbeit an %1 wurde wiederhergestellt.</translation>
    </message>
    <message>
        <source>Cannot load skin</source>
        <translation>Die Haut kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Cannot import the spectrum</source>
        <translation>Das Spektrum kann nicht importiert werden</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has %2 samples; there is no sample %3.</source>
        <translation>„%1“ hat %2 Proben; eine Probe %3 gibt es nicht.</translation>
    </message>
    <message>
        <source>Sample &apos;%1&apos; of &apos;%2&apos; is not a skin reflectance (a value at %3 nm is %4).</source>
        <translation>Probe „%1“ von „%2“ ist keine Hautreflexion (ein Wert bei %3 nm ist %4).</translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>Nichts zu exportieren</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Warten Sie, bis die Vorschau berechnet ist.</translation>
    </message>
    <message>
        <source>Export Soft-Proof LUT</source>
        <translation>Softproof-LUT exportieren</translation>
    </message>
    <message>
        <source>3D LUT (*.cube)</source>
        <translation>3D-LUT (*.cube)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Exportieren nicht möglich</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Export Preview</source>
        <translation>Vorschau exportieren</translation>
    </message>
    <message>
        <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
        <translation>PNG (*.png);;TIFF (*.tif *.tiff)</translation>
    </message>
    <message>
        <source>Exported %1 ink maps and their legend to %2</source>
        <translation>%1 Farbkarten und ihre Legende nach %2 exportiert</translation>
    </message>
    <message>
        <source>No colour of the design has been changed (Recolour panel).</source>
        <translation>Keine Farbe des Motivs wurde geändert (Umfärben-Bereich).</translation>
    </message>
    <message>
        <source>Wait until the recoloured design has been rendered.</source>
        <translation>Warten Sie, bis das umgefärbte Motiv berechnet ist.</translation>
    </message>
    <message>
        <source>Export Recoloured Design</source>
        <translation>Umgefärbtes Motiv exportieren</translation>
    </message>
    <message>
        <source>-recoloured.png</source>
        <translation>-umgefaerbt.png</translation>
    </message>
    <message>
        <source>An ICC profile is being built already.</source>
        <translation>Ein ICC-Profil wird bereits erstellt.</translation>
    </message>
    <message>
        <source>Export ICC Profile</source>
        <translation>ICC-Profil exportieren</translation>
    </message>
    <message>
        <source>Building the ICC profile for %1…</source>
        <translation>ICC-Profil für %1 wird erstellt…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>ICC profile cancelled; nothing was written.</source>
        <translation>ICC-Profil abgebrochen; nichts wurde geschrieben.</translation>
    </message>
    <message>
        <source>Exported %1: open it in your editor&apos;s Proof Setup (absolute colorimetric shows the skin).</source>
        <translation>%1 exportiert: öffnen Sie es im Proof-Setup Ihres Programms (absolut farbmetrisch zeigt die Haut).</translation>
    </message>
    <message>
        <source>Exported %1. The inks reach colours lighter than this skin, so its media white is the skin made as light as the lightest of them.</source>
        <translation>%1 exportiert. Die Farben erreichen hellere Farben als diese Haut, daher ist ihr Medienweiß die Haut, so hell gemacht wie die hellste von ihnen.</translation>
    </message>
    <message>
        <source>Export OCIO Config (choose or make a folder)</source>
        <translation>OCIO-Konfiguration exportieren (Ordner wählen oder anlegen)</translation>
    </message>
    <message>
        <source>Exported the OCIO config %1 (view &apos;%2&apos;)</source>
        <translation>OCIO-Konfiguration %1 exportiert (Ansicht „%2“)</translation>
    </message>
    <message>
        <source>Opened with a warning</source>
        <translation>Mit einem Hinweis geöffnet</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>%1 wird geöffnet…</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open design stays.</source>
        <translation>Das Öffnen von %1 wurde abgebrochen; das offene Motiv bleibt.</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open project stays.</source>
        <translation>Das Öffnen von %1 wurde abgebrochen; das offene Projekt bleibt.</translation>
    </message>
    <message>
        <source>The design could not be read.</source>
        <translation>Das Motiv konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <source>New project on the sample design.</source>
        <translation>Neues Projekt mit dem Beispielmotiv.</translation>
    </message>
    <message>
        <source>ICC profiles, version 4.3 (*.icc *.icm)</source>
        <translation>ICC-Profile, Version 4.3 (*.icc *.icm)</translation>
    </message>
    <message>
        <source>ICC profiles, version 2.4, for ArgyllCMS and older tools (*.icc *.icm)</source>
        <translation>ICC-Profile, Version 2.4, für ArgyllCMS und ältere Programme (*.icc *.icm)</translation>
    </message>
    <message>
        <source>Still reading or writing another file; try again when it is done.</source>
        <translation>Eine andere Datei wird noch gelesen oder geschrieben; versuchen Sie es erneut, wenn das erledigt ist.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>%1 wird exportiert…</translation>
    </message>
    <message>
        <source>Exporting %1 was cancelled.</source>
        <translation>Der Export von %1 wurde abgebrochen.</translation>
    </message>
    <message>
        <source>Exporting the ink maps…</source>
        <translation>Die Farbkarten werden exportiert…</translation>
    </message>
    <message>
        <source>Exporting the ink maps was cancelled.</source>
        <translation>Der Export der Farbkarten wurde abgebrochen.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::FabricationDialog</name>
    <message>
        <source>Prepare Tattoo</source>
        <translation>Tattoo vorbereiten</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>light to dark</source>
        <translation>von hell nach dunkel</translation>
    </message>
    <message>
        <source>Ink ids in tattooing order, comma separated, e.g. Y,M,C,K</source>
        <translation>Farb-IDs in Tätowierreihenfolge, durch Kommas getrennt, z. B. Y,M,C,K</translation>
    </message>
    <message>
        <source>Flat surface assumed (no height map)</source>
        <translation>Ebene Oberfläche angenommen (keine Höhenkarte)</translation>
    </message>
    <message>
        <source>Load Height Map…</source>
        <translation>Höhenkarte laden…</translation>
    </message>
    <message>
        <source>Load Height Map</source>
        <translation>Höhenkarte laden</translation>
    </message>
    <message>
        <source>Height maps (*.csv *.txt *.log);;All files (*)</source>
        <translation>Höhenkarten (*.csv *.txt *.log);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot load the height map</source>
        <translation>Die Höhenkarte kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <source>Left edge on the bed:</source>
        <translation>Linker Rand auf dem Bett:</translation>
    </message>
    <message>
        <source>Top edge on the bed:</source>
        <translation>Oberer Rand auf dem Bett:</translation>
    </message>
    <message>
        <source>Ink order:</source>
        <translation>Farbreihenfolge:</translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation>Oberfläche:</translation>
    </message>
    <message>
        <source>&amp;Prepare Job</source>
        <translation>Auftrag &amp;vorbereiten</translation>
    </message>
    <message>
        <source>&amp;Save Job…</source>
        <translation>Auftrag &amp;speichern…</translation>
    </message>
    <message>
        <source>&amp;Export G-code…</source>
        <translation>G-Code &amp;exportieren…</translation>
    </message>
    <message>
        <source>Save Tattoo Job</source>
        <translation>Tattoo-Auftrag speichern</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.job.json *.json)</source>
        <translation>Tattoo-Aufträge (*.job.json *.json)</translation>
    </message>
    <message>
        <source>Cannot save the job</source>
        <translation>Der Auftrag kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Export G-code</source>
        <translation>G-Code exportieren</translation>
    </message>
    <message>
        <source>G-code (*.nc *.gcode)</source>
        <translation>G-Code (*.nc *.gcode)</translation>
    </message>
    <message>
        <source>Cannot export the G-code</source>
        <translation>Der G-Code kann nicht exportiert werden</translation>
    </message>
    <message>
        <source>Height map %1: %2 x %3 points, %4 to %5 mm</source>
        <translation>Höhenkarte %1: %2 x %3 Punkte, %4 bis %5 mm</translation>
    </message>
    <message>
        <source>%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.</source>
        <translation>%1 x %2 mm. Drücken Sie „Auftrag vorbereiten“, um die Werkzeugwege zu planen und die Zeit zu sehen.</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>Vorbereiten…</translation>
    </message>
    <message>
        <source>All inks</source>
        <translation>Alle Farben</translation>
    </message>
    <message>
        <source>Not prepared: %1</source>
        <translation>Nicht vorbereitet: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimated time: %1&lt;/b&gt; (machine time; add the pauses to apply and clean each ink).&lt;br&gt;%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</source>
        <translation>&lt;b&gt;Geschätzte Zeit: %1&lt;/b&gt; (Maschinenzeit; dazu die Pausen zum Auftragen und Reinigen jeder Farbe).&lt;br&gt;%2 x %3 Maschinenpixel, %4 x %5 mm bei (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</translation>
    </message>
    <message>
        <source>G-code: %1 kB (%2 bytes per inked pixel).</source>
        <translation>G-Code: %1 kB (%2 Bytes je eingefärbtem Pixel).</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>e.g. C=0.1, K=0.05</source>
        <translation>z. B. C=0.1, K=0.05</translation>
    </message>
    <message>
        <source>How much longer each cartridge&apos;s needle is than the calibrated one (mm)</source>
        <translation>Wie viel länger die Nadel jeder Kartusche ist als die kalibrierte (mm)</translation>
    </message>
    <message>
        <source>Functional ink: tattoo the dark parts of the design with one ink at one liftoff</source>
        <translation>Funktionsfarbe: die dunklen Teile des Motivs mit einer Farbe bei einem Liftoff tätowieren</translation>
    </message>
    <message>
        <source>Load Machine Profile…</source>
        <translation>Maschinenprofil laden…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Maschinenprofil laden</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Maschinenprofile (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Das Maschinenprofil kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Pixel pitch:</source>
        <translation>Pixelabstand:</translation>
    </message>
    <message>
        <source>Line spacing:</source>
        <translation>Zeilenabstand:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Geschwindigkeit:</translation>
    </message>
    <message>
        <source>Cartridge offsets:</source>
        <translation>Kartuschenversätze:</translation>
    </message>
    <message>
        <source>Functional ink / liftoff:</source>
        <translation>Funktionsfarbe / Liftoff:</translation>
    </message>
    <message>
        <source>Prepare Tattoo: Cover-up</source>
        <translation>Tattoo vorbereiten: Cover-up</translation>
    </message>
    <message>
        <source>Placing the added ink on the machine grid</source>
        <translation>Die zusätzliche Farbe auf das Maschinenraster legen</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cover-up:&lt;/b&gt; only the ink added over the old tattoo (pixels that need none are skipped).&lt;br&gt;</source>
        <translation>&lt;b&gt;Cover-up:&lt;/b&gt; nur die über dem alten Tattoo hinzugefügte Farbe (Pixel, die keine brauchen, werden übersprungen).&lt;br&gt;</translation>
    </message>
    <message>
        <source>Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle&apos;s own time %5 (×%6).&lt;br&gt;</source>
        <translation>Tätowieren %1 · auf die Haut und von ihr (Z) %2 · Schweben %3 · Fahren und Anlaufen %4; die eigene Zeit der Nadel %5 (×%6).&lt;br&gt;</translation>
    </message>
    <message>
        <source>%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)&lt;br&gt;</source>
        <translation>%1. %2: %3 Pixel, %4 (Tätowieren %5, Z %6, Schweben %7)&lt;br&gt;</translation>
    </message>
    <message>
        <source>No trace</source>
        <translation>Keine Leiterbahn</translation>
    </message>
    <message>
        <source>Load Trace…</source>
        <translation>Leiterbahn laden…</translation>
    </message>
    <message>
        <source>An SVG path or a mask image drawn on the design&apos;s canvas: a conductive ink at one liftoff, in its own pass</source>
        <translation>Ein SVG-Pfad oder ein Maskenbild, auf der Leinwand des Motivs gezeichnet: eine leitfähige Farbe bei einem Liftoff, in einem eigenen Durchgang</translation>
    </message>
    <message>
        <source>No Trace</source>
        <translation>Keine Leiterbahn</translation>
    </message>
    <message>
        <source> Ω/□</source>
        <translation> Ω/□</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>The cured conductive ink&apos;s sheet resistance: the trace&apos;s resistance is estimated from it</source>
        <translation>Der Flächenwiderstand der ausgehärteten leitfähigen Farbe: der Widerstand der Leiterbahn wird daraus geschätzt</translation>
    </message>
    <message>
        <source>No colour ink within this distance of the trace</source>
        <translation>Keine Farbtinte in diesem Abstand zur Leiterbahn</translation>
    </message>
    <message>
        <source>Trace:</source>
        <translation>Leiterbahn:</translation>
    </message>
    <message>
        <source>Trace ink / liftoff:</source>
        <translation>Farbe / Liftoff der Leiterbahn:</translation>
    </message>
    <message>
        <source>Trace width:</source>
        <translation>Breite der Leiterbahn:</translation>
    </message>
    <message>
        <source>Sheet resistance:</source>
        <translation>Flächenwiderstand:</translation>
    </message>
    <message>
        <source>Colour clearance:</source>
        <translation>Abstand zu Farben:</translation>
    </message>
    <message>
        <source>Load Trace</source>
        <translation>Leiterbahn laden</translation>
    </message>
    <message>
        <source>Cannot load the trace</source>
        <translation>Die Leiterbahn kann nicht geladen werden</translation>
    </message>
    <message>
        <source>&lt;b&gt;Trace&lt;/b&gt; (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares</source>
        <translation>&lt;b&gt;Leiterbahn&lt;/b&gt; (Farbe %1 bei %2 mm): etwa %3 mm lang, %4 mm breit, %5 Quadrate</translation>
    </message>
    <message>
        <source>: about %1 Ω at %2 Ω/□.&lt;br&gt;</source>
        <translation>: etwa %1 Ω bei %2 Ω/□.&lt;br&gt;</translation>
    </message>
    <message>
        <source> (enter the ink&apos;s sheet resistance for an estimate of its resistance).&lt;br&gt;</source>
        <translation> (geben Sie den Flächenwiderstand der Farbe ein, um ihren Widerstand zu schätzen).&lt;br&gt;</translation>
    </message>
    <message>
        <source>× %1 mm high</source>
        <translation>× %1 mm hoch</translation>
    </message>
    <message>
        <source>Toolpath</source>
        <translation>Werkzeugweg</translation>
    </message>
    <message>
        <source>Liftoff Maps</source>
        <translation>Liftoff-Karten</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Fertig</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 on the connected controller&lt;/b&gt; (its rates and accelerations, $110-$122); the profile says %2.&lt;br&gt;</source>
        <translation>&lt;b&gt;Etwa %1 an der verbundenen Steuerung&lt;/b&gt; (ihre Geschwindigkeiten und Beschleunigungen, $110-$122); das Profil sagt %2.&lt;br&gt;</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GamutPanel</name>
    <message>
        <source>White sheet</source>
        <translation>Weißer Bogen</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gamut</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GrblWorker</name>
    <message>
        <source>Cannot write the job log %1: %2</source>
        <translation>Das Auftragsprotokoll %1 kann nicht geschrieben werden: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>%1 kann nicht geöffnet werden: %2</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::InkLabDialog</name>
    <message>
        <source>Ink Lab — a new ink for %1</source>
        <translation>Farblabor – eine neue Farbe für %1</translation>
    </message>
    <message>
        <source>Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours closest on this skin (Eq. 11), and shows how far the gamut grows.</source>
        <translation>Entwirft die K- und S-Spektren einer weiteren Farbe, die neben den %1 Farben die Zielfarben auf dieser Haut am nächsten bringt (Gl. 11), und zeigt, wie weit der Gamut wächst.</translation>
    </message>
    <message>
        <source>The design&apos;s colours this skin misses</source>
        <translation>Die Farben des Motivs, die diese Haut verfehlt</translation>
    </message>
    <message>
        <source>The 24 ColorChecker colours</source>
        <translation>Die 24 ColorChecker-Farben</translation>
    </message>
    <message>
        <source>CIELAB values from a file…</source>
        <translation>CIELAB-Werte aus einer Datei…</translation>
    </message>
    <message>
        <source>Targets:</source>
        <translation>Zielfarben:</translation>
    </message>
    <message>
        <source>Bound the new ink&apos;s scattering (S ≤ 0.1, as inkjet inks)</source>
        <translation>Die Streuung der neuen Farbe begrenzen (S ≤ 0,1, wie Inkjet-Tinten)</translation>
    </message>
    <message>
        <source>Design the Ink</source>
        <translation>Farbe entwerfen</translation>
    </message>
    <message>
        <source>Use This Device</source>
        <translation>Dieses Gerät verwenden</translation>
    </message>
    <message>
        <source>Save Device…</source>
        <translation>Gerät speichern…</translation>
    </message>
    <message>
        <source>Save K and S…</source>
        <translation>K und S speichern…</translation>
    </message>
    <message>
        <source>CIELAB Targets</source>
        <translation>CIELAB-Zielfarben</translation>
    </message>
    <message>
        <source>Text files (*.txt *.csv);;All files (*)</source>
        <translation>Textdateien (*.txt *.csv);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot read the targets</source>
        <translation>Die Zielfarben können nicht gelesen werden</translation>
    </message>
    <message>
        <source>CIELAB values from %1 (%2)</source>
        <translation>CIELAB-Werte aus %1 (%2)</translation>
    </message>
    <message>
        <source>Choose a file of CIELAB values first.</source>
        <translation>Wählen Sie zuerst eine Datei mit CIELAB-Werten.</translation>
    </message>
    <message>
        <source>There is no design; choose the ColorChecker colours or a file.</source>
        <translation>Es gibt kein Motiv; wählen Sie die ColorChecker-Farben oder eine Datei.</translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>Entwerfen…</translation>
    </message>
    <message>
        <source>finding the design&apos;s colours this skin misses</source>
        <translation>die Farben des Motivs suchen, die diese Haut verfehlt</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.</source>
        <translation>Jede Farbe des Motivs erscheint auf dieser Haut (innerhalb 5 ΔE00): eine neue Farbe hat nichts zu gewinnen.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Abbrechen…</translation>
    </message>
    <message>
        <source>Cancelled; nothing was changed.</source>
        <translation>Abgebrochen; nichts wurde geändert.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 targets&lt;/b&gt;: ΔE00 mean %2 → %3, max %4 → %5&lt;br&gt;Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13</source>
        <translation>&lt;b&gt;%1 Zielfarben&lt;/b&gt;: ΔE00 Mittel %2 → %3, max. %4 → %5&lt;br&gt;Gamut auf dieser Haut: Volumen %6 → %7 ΔE³, sRGB innerhalb %8 % → %9 %, L* %10–%11 → %12–%13</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nothing to gain&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Nichts zu gewinnen&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;The new ink&apos;s liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).</source>
        <translation>&lt;br&gt;Das Liftoff-Modell der neuen Farbe ist angenommen: sobald es sie gibt, messen Sie eine Rampe (Werkzeuge ▸ Kalibrieren).</translation>
    </message>
    <message>
        <source>%1 inks</source>
        <translation>%1 Farben</translation>
    </message>
    <message>
        <source>with the new ink</source>
        <translation>mit der neuen Farbe</translation>
    </message>
    <message>
        <source>Save Device</source>
        <translation>Gerät speichern</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Geräte (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the device</source>
        <translation>Das Gerät kann nicht gespeichert werden</translation>
    </message>
    <message>
        <source>Save K and S</source>
        <translation>K und S speichern</translation>
    </message>
    <message>
        <source>CGATS (*.txt *.cgats)</source>
        <translation>CGATS (*.txt *.cgats)</translation>
    </message>
    <message>
        <source>Cannot save the spectra</source>
        <translation>Die Spektren können nicht gespeichert werden</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachineConsole</name>
    <message>
        <source>Filter (text in the line)</source>
        <translation>Filter (Text in der Zeile)</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Gesendet</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>Empfangen</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Hinweise</translation>
    </message>
    <message>
        <source>A command for the controller, e.g. $$, $#, $G, G0 Z10</source>
        <translation>Ein Befehl für die Steuerung, z. B. $$, $#, $G, G0 Z10</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Senden</translation>
    </message>
    <message>
        <source>%1  — %2</source>
        <translation>%1  — %2</translation>
    </message>
    <message>
        <source>Connect, and wait for the job to end, to send a command by hand.</source>
        <translation>Verbinden Sie und warten Sie das Ende des Auftrags ab, um einen Befehl von Hand zu senden.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachinePanel</name>
    <message>
        <source>↻</source>
        <translation>↻</translation>
    </message>
    <message>
        <source>Refresh the port list</source>
        <translation>Portliste aktualisieren</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Getrennt</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>Jog speed:</source>
        <translation>Tippgeschwindigkeit:</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Referenzfahrt</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Entsperren</translation>
    </message>
    <message>
        <source>Set Work Zero</source>
        <translation>Werkstücknullpunkt setzen</translation>
    </message>
    <message>
        <source>Make the needle&apos;s current position X0 Y0 Z0 (touch the skin surface first)</source>
        <translation>Die aktuelle Position der Nadel zu X0 Y0 Z0 machen (zuerst die Hautoberfläche berühren)</translation>
    </message>
    <message>
        <source>No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file.</source>
        <translation>Kein Auftrag: bereiten Sie einen vor (Werkzeuge ▸ Tattoo-Auftrag vorbereiten) oder laden Sie eine Auftragsdatei.</translation>
    </message>
    <message>
        <source>Load Job…</source>
        <translation>Auftrag laden…</translation>
    </message>
    <message>
        <source>Tattoo…</source>
        <translation>Tätowieren…</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <source>Hold, reset and raise the needle (Esc: emergency stop, reset at once)</source>
        <translation>Anhalten, zurücksetzen und die Nadel anheben (Esc: Not-Aus, sofort zurücksetzen)</translation>
    </message>
    <message>
        <source>Load Tattoo Job</source>
        <translation>Tattoo-Auftrag laden</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.json)</source>
        <translation>Tattoo-Aufträge (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Der Auftrag kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Trennen</translation>
    </message>
    <message>
        <source>Connected: GRBL %1, %2-byte receive buffer.</source>
        <translation>Verbunden: GRBL %1, %2-Byte-Empfangspuffer.</translation>
    </message>
    <message>
        <source>Ink %1: %2 of %3 lines, %4 elapsed, about %5 left</source>
        <translation>Farbe %1: %2 von %3 Zeilen, %4 vergangen, noch etwa %5</translation>
    </message>
    <message>
        <source>Job finished.</source>
        <translation>Auftrag beendet.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Verbinde mit %1…</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, about %3)</source>
        <translation>Auftrag: %1 (%2 Farben, etwa %3)</translation>
    </message>
    <message>
        <source>No job.</source>
        <translation>Kein Auftrag.</translation>
    </message>
    <message>
        <source>Tattoo</source>
        <translation>Tätowieren</translation>
    </message>
    <message>
        <source>Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one.</source>
        <translation>Bereiten Sie zuerst einen Auftrag vor (Werkzeuge ▸ Tattoo-Auftrag vorbereiten) oder laden Sie einen.</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Verbinden Sie zuerst die Maschine.</translation>
    </message>
    <message>
        <source>The checkpoint %1 cannot be read.</source>
        <translation>Der Prüfpunkt %1 kann nicht gelesen werden.</translation>
    </message>
    <message>
        <source>Ink %1 (%2): %3</source>
        <translation>Farbe %1 (%2): %3</translation>
    </message>
    <message>
        <source>Ink %1 of %2: %3</source>
        <translation>Farbe %1 von %2: %3</translation>
    </message>
    <message>
        <source>The job stopped: %1
The gun is off and the needle raised.</source>
        <translation>Der Auftrag wurde angehalten: %1
Das Tätowiergerät ist aus und die Nadel angehoben.</translation>
    </message>
    <message>
        <source>
A checkpoint was saved; fix the cause, then press Resume to continue where it stopped.</source>
        <translation>
Ein Prüfpunkt wurde gespeichert; beheben Sie die Ursache und drücken Sie dann „Fortsetzen“, um dort weiterzumachen, wo er anhielt.</translation>
    </message>
    <message>
        <source>
Up to %1 mm of the path may be left untattooed near the stop (touch it up).</source>
        <translation>
Bis zu %1 mm des Wegs nahe dem Halt sind vielleicht nicht tätowiert (nacharbeiten).</translation>
    </message>
    <message>
        <source>Job stopped</source>
        <translation>Auftrag angehalten</translation>
    </message>
    <message>
        <source>Feed Hold</source>
        <translation>Vorschub anhalten</translation>
    </message>
    <message>
        <source>Resume Feed</source>
        <translation>Vorschub fortsetzen</translation>
    </message>
    <message>
        <source>Job not started</source>
        <translation>Auftrag nicht gestartet</translation>
    </message>
    <message>
        <source>Active inputs: %1</source>
        <translation>Aktive Eingänge: %1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;This job will not run:&lt;/b&gt; %1&lt;br&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;Dieser Auftrag wird nicht laufen:&lt;/b&gt; %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: not connected; its settings are checked when the job starts.&lt;br&gt;</source>
        <translation>Steuerung: nicht verbunden; ihre Einstellungen werden beim Start des Auftrags geprüft.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: its travel, rates and accelerations ($$) fit the job.&lt;br&gt;</source>
        <translation>Steuerung: ihr Verfahrweg, ihre Geschwindigkeiten und Beschleunigungen ($$) passen zum Auftrag.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller notes (timing): %1&lt;br&gt;</source>
        <translation>Hinweise der Steuerung (Zeitverhalten): %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>Der Auftrag wurde nicht gestartet: %1</translation>
    </message>
    <message>
        <source>Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; %5 operator pauses (not in the time)&lt;br&gt;</source>
        <translation>Maschinenzeit nach Tätigkeit: Tätowieren %1, auf die Haut und von ihr %2, Schweben %3, Fahren und Anlaufen %4; %5 Pausen für den Bediener (nicht in der Zeit)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pre-flight&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Vorabprüfung&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)&lt;br&gt;Ink order: %7&lt;br&gt;Estimated machine time: %8 (plus applying and cleaning each ink)&lt;br&gt;Surface: %9&lt;br&gt;Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s&lt;br&gt;&lt;br&gt;Is work zero set on the skin surface, the skin fixed, and the first ink applied?</source>
        <translation>Motiv auf dem Bett: X %1–%2 mm, Y %3–%4 mm (Bett %5 × %6 mm)&lt;br&gt;Farbreihenfolge: %7&lt;br&gt;Geschätzte Maschinenzeit: %8 (dazu Auftragen und Reinigen jeder Farbe)&lt;br&gt;Oberfläche: %9&lt;br&gt;Liftoff %10–%11 mm, Sicherheitshöhe %12 mm, Geschwindigkeit %13 mm/s&lt;br&gt;&lt;br&gt;Ist der Werkstücknullpunkt auf der Hautoberfläche gesetzt, die Haut fixiert und die erste Farbe aufgetragen?</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Rahmen</translation>
    </message>
    <message>
        <source>Trace the outline of where the job tattoos at the safe height, gun off</source>
        <translation>Den Umriss des tätowierten Bereichs in Sicherheitshöhe abfahren, Tätowiergerät aus</translation>
    </message>
    <message>
        <source>Bounding box</source>
        <translation>Begrenzungsrechteck</translation>
    </message>
    <message>
        <source>Convex hull</source>
        <translation>Konvexe Hülle</translation>
    </message>
    <message>
        <source>Air Run</source>
        <translation>Luftlauf</translation>
    </message>
    <message>
        <source>Run the whole job at the safe height with the gun off: the route and its time</source>
        <translation>Den ganzen Auftrag in Sicherheitshöhe mit ausgeschaltetem Tätowiergerät fahren: der Weg und seine Zeit</translation>
    </message>
    <message>
        <source>Dry Run ($C)</source>
        <translation>Trockenlauf ($C)</translation>
    </message>
    <message>
        <source>Stream the job in GRBL&apos;s check mode: the controller parses every line, nothing moves</source>
        <translation>Den Auftrag im Prüfmodus von GRBL senden: die Steuerung prüft jede Zeile, nichts bewegt sich</translation>
    </message>
    <message>
        <source>Gun speed override (GRBL&apos;s spindle override)</source>
        <translation>Drehzahl-Override des Tätowiergeräts (Spindel-Override von GRBL)</translation>
    </message>
    <message>
        <source>Feed override (GRBL&apos;s feed override)</source>
        <translation>Vorschub-Override (Vorschub-Override von GRBL)</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Meldungen</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Konsole</translation>
    </message>
    <message>
        <source>Controller Settings</source>
        <translation>Steuerungseinstellungen</translation>
    </message>
    <message>
        <source>Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4</source>
        <translation>Verbleibend: Tätowieren %1, auf die Haut und von ihr %2, Schweben %3, Fahren und Anlaufen %4</translation>
    </message>
    <message>
        <source>Overrides: feed %1 %, gun %2 %.</source>
        <translation>Overrides: Vorschub %1 %, Tätowiergerät %2 %.</translation>
    </message>
    <message>
        <source>The dry run stopped after %1 lines: %2</source>
        <translation>Der Trockenlauf hielt nach %1 Zeilen an: %2</translation>
    </message>
    <message>
        <source>Dry run: the controller accepted all %1 lines in check mode.</source>
        <translation>Trockenlauf: die Steuerung hat alle %1 Zeilen im Prüfmodus angenommen.</translation>
    </message>
    <message>
        <source>Dry run: the controller refused %1 of %2 lines:
%3</source>
        <translation>Trockenlauf: die Steuerung hat %1 von %2 Zeilen abgelehnt:
%3</translation>
    </message>
    <message>
        <source>Dry Run</source>
        <translation>Trockenlauf</translation>
    </message>
    <message>
        <source>Frame traced.</source>
        <translation>Rahmen abgefahren.</translation>
    </message>
    <message>
        <source>Air run finished.</source>
        <translation>Luftlauf beendet.</translation>
    </message>
    <message>
        <source>%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)</source>
        <translation>%1 (%2: Tätowieren %3, auf die Haut und von ihr %4, Schweben %5)</translation>
    </message>
    <message>
        <source>Framing the job (convex hull) at the safe height, gun off…</source>
        <translation>Umriss des Auftrags (konvexe Hülle) in Sicherheitshöhe abfahren, Tätowiergerät aus…</translation>
    </message>
    <message>
        <source>Framing the job (bounding box) at the safe height, gun off…</source>
        <translation>Umriss des Auftrags (Begrenzungsrechteck) in Sicherheitshöhe abfahren, Tätowiergerät aus…</translation>
    </message>
    <message>
        <source>Air run: the whole job at the safe height, gun off…</source>
        <translation>Luftlauf: der ganze Auftrag in Sicherheitshöhe, Tätowiergerät aus…</translation>
    </message>
    <message>
        <source>Dry run in check mode ($C): nothing moves…</source>
        <translation>Trockenlauf im Prüfmodus ($C): nichts bewegt sich…</translation>
    </message>
    <message>
        <source>Feed %1 %</source>
        <translation>Vorschub %1 %</translation>
    </message>
    <message>
        <source>Gun %1 %</source>
        <translation>Tätowiergerät %1 %</translation>
    </message>
    <message>
        <source>The %1 stopped: %2
The gun is off and the needle raised.</source>
        <translation>Der %1 wurde angehalten: %2
Das Tätowiergerät ist aus und die Nadel angehoben.</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>Rahmen</translation>
    </message>
    <message>
        <source>air run</source>
        <translation>Luftlauf</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Angehalten</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6&lt;br&gt;</source>
        <translation>Leiterbahn: Farbe %1 bei %2 mm, etwa %3 mm lang und %4 mm breit (%5 Quadrate)%6&lt;br&gt;</translation>
    </message>
    <message>
        <source>, about %1 Ω when cured</source>
        <translation>, etwa %1 Ω nach dem Aushärten</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>Höhenkarte %1</translation>
    </message>
    <message>
        <source>flat, no height map</source>
        <translation>eben, keine Höhenkarte</translation>
    </message>
    <message>
        <source>Resume…</source>
        <translation>Fortsetzen…</translation>
    </message>
    <message>
        <source>There is no stopped job to resume.</source>
        <translation>Es gibt keinen angehaltenen Auftrag zum Fortsetzen.</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>Ein Lauf ist im Gange.</translation>
    </message>
    <message>
        <source>The job finished (%1): its checkpoint is spent, and resuming would tattoo it again.</source>
        <translation>Der Auftrag ist beendet (%1): Sein Checkpoint ist verbraucht, und ein Fortsetzen würde ihn noch einmal tätowieren.</translation>
    </message>
    <message>
        <source>time unknown</source>
        <translation>Zeit unbekannt</translation>
    </message>
    <message>
        <source>Cannot resume: %1.</source>
        <translation>Fortsetzen nicht möglich: %1.</translation>
    </message>
    <message>
        <source>Connect to the machine the job stopped on to resume it.</source>
        <translation>Verbinden Sie sich mit der Maschine, an der der Auftrag anhielt, um ihn fortzusetzen.</translation>
    </message>
    <message>
        <source>Continue the stopped job where it stopped</source>
        <translation>Den angehaltenen Auftrag dort fortsetzen, wo er anhielt</translation>
    </message>
    <message>
        <source>Resume ink %1 of %2 (%3) at line %4 of %5?

It stopped because: %6

The needle travels at the safe height to where it stopped; you will be asked to re-apply %3 before it tattoos again.</source>
        <translation>Farbe %1 von %2 (%3) ab Zeile %4 von %5 fortsetzen?

Angehalten wegen: %6

Die Nadel fährt in sicherer Höhe dorthin, wo sie anhielt; Sie werden gebeten, %3 erneut aufzutragen, bevor wieder tätowiert wird.</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <source>Dry run: %1 of %2 lines checked, %3 elapsed</source>
        <translation>Trockenlauf: %1 von %2 Zeilen geprüft, %3 vergangen</translation>
    </message>
    <message>
        <source>Frame: %1 of %2 lines, %3 elapsed</source>
        <translation>Rahmen: %1 von %2 Zeilen, %3 vergangen</translation>
    </message>
    <message>
        <source>Air run: %1 of %2 lines, %3 elapsed, about %4 left</source>
        <translation>Luftlauf: %1 von %2 Zeilen, %3 vergangen, noch etwa %4</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Startet…</translation>
    </message>
    <message>
        <source>Work zero set where the needle is: X, Y and Z read 0 from here (G10 L20 P1); the job&apos;s placement on the bed is measured from this point.</source>
        <translation>Werkstücknullpunkt dort gesetzt, wo die Nadel steht: X, Y und Z lesen von hier an 0 (G10 L20 P1); die Lage des Auftrags auf dem Bett wird von diesem Punkt aus gemessen.</translation>
    </message>
    <message>
        <source>Hold to jog %1; release to stop</source>
        <translation>Halten, um %1 zu verfahren; loslassen zum Anhalten</translation>
    </message>
    <message>
        <source>Writing %1 into the controller.</source>
        <translation>Schreibe %1 in die Steuerung.</translation>
    </message>
    <message>
        <source>This job stopped part-way and can be resumed (Resume). Tattoo starts it again from its first line, and its checkpoint is then spent.</source>
        <translation>Dieser Auftrag wurde mittendrin angehalten und kann fortgesetzt werden (Fortsetzen). Tätowieren beginnt ihn wieder ab der ersten Zeile, und sein Prüfpunkt ist dann verbraucht.</translation>
    </message>
    <message>
        <source>This job was tattooed before (%1). Tattoo starts it again from its first line, over what it tattooed.</source>
        <translation>Dieser Auftrag wurde schon tätowiert (%1). Tätowieren beginnt ihn wieder ab der ersten Zeile, über dem, was er tätowiert hat.</translation>
    </message>
    <message>
        <source>this job</source>
        <translation>dieser Auftrag</translation>
    </message>
    <message>
        <source>about %1 on this controller; the profile says %2</source>
        <translation>etwa %1 auf dieser Steuerung; das Profil sagt %2</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, %3)</source>
        <translation>Auftrag: %1 (%2 Farben, %3)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MainWindow</name>
    <message>
        <source>The client&apos;s skin (substrate)</source>
        <translation>Die Haut der Kundin oder des Kunden (Substrat)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Stop computing the preview</source>
        <translation>Berechnung der Vorschau abbrechen</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Gerät: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Load &amp;Skin File…</source>
        <translation>&amp;Hautdatei laden…</translation>
    </message>
    <message>
        <source>Load Skin (Substrate) File</source>
        <translation>Haut-(Substrat-)Datei laden</translation>
    </message>
    <message>
        <source>Substrates (*.json);;All files (*)</source>
        <translation>Substrate (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Load &amp;Device File…</source>
        <translation>&amp;Gerätedatei laden…</translation>
    </message>
    <message>
        <source>Load Device File</source>
        <translation>Gerätedatei laden</translation>
    </message>
    <message>
        <source>Devices (*.json);;All files (*)</source>
        <translation>Geräte (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;About Skin-Screen Studio</source>
        <translation>Ü&amp;ber Skin-Screen Studio</translation>
    </message>
    <message>
        <source>About Skin-Screen Studio</source>
        <translation>Über Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predicts how a colour tattoo will look on a given skin (Kubelka–Munk with the skin as one more ink) and prepares it for a CNC tattoo machine.&lt;/p&gt;&lt;p&gt;The bundled device is a virtual reference until you calibrate your own machine.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Sagt voraus, wie ein Farbtattoo auf einer gegebenen Haut aussehen wird (Kubelka-Munk mit der Haut als weiterer Farbe), und bereitet es für eine CNC-Tätowiermaschine vor.&lt;/p&gt;&lt;p&gt;Das mitgelieferte Gerät ist eine virtuelle Referenz, bis Sie Ihre eigene Maschine kalibrieren.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Haupt</translation>
    </message>
    <message>
        <source>Skin: </source>
        <translation>Haut: </translation>
    </message>
    <message>
        <source>Cannot load device</source>
        <translation>Das Gerät kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Sample design. Open your own with File ▸ Open or drop it here.</source>
        <translation>Beispielmotiv. Öffnen Sie Ihr eigenes mit Datei ▸ Öffnen oder ziehen Sie es hierher.</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gamut</translation>
    </message>
    <message>
        <source>How colours the skin cannot show are brought into its gamut</source>
        <translation>Wie Farben, die die Haut nicht zeigen kann, in ihren Gamut gebracht werden</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Nebeneinander</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Geteilt</translation>
    </message>
    <message>
        <source>Toggle</source>
        <translation>Umschalten</translation>
    </message>
    <message>
        <source>Out of gamut</source>
        <translation>Außerhalb des Gamuts</translation>
    </message>
    <message>
        <source>ΔE00 heat map</source>
        <translation>ΔE00-Wärmebild</translation>
    </message>
    <message>
        <source> Mapping: </source>
        <translation> Abbildung: </translation>
    </message>
    <message>
        <source> View: </source>
        <translation> Ansicht: </translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>&amp;High-Accuracy Preview (65³ LUT)</source>
        <translation>&amp;Genaue Vorschau (65³-LUT)</translation>
    </message>
    <message>
        <source>Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction</source>
        <translation>Die Vorschau auf einem 65³-Raster berechnen: langsamer vorzubereiten, näher an der exakten Vorhersage</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;Kalibrieren…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Calibrate the machine and inks, or add a skin, from measured patches</source>
        <translation>Maschine und Farben kalibrieren oder eine Haut hinzufügen, aus gemessenen Feldern</translation>
    </message>
    <message>
        <source>Prepare &amp;Tattoo Job…</source>
        <translation>&amp;Tattoo-Auftrag vorbereiten…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <source>Size and place the design on the bed, plan the toolpaths and see the time</source>
        <translation>Motiv auf dem Bett bemessen und platzieren, Werkzeugwege planen und die Zeit sehen</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Maschine</translation>
    </message>
    <message>
        <source>The job could not be saved for the machine: %1</source>
        <translation>Der Auftrag konnte nicht für die Maschine gespeichert werden: %1</translation>
    </message>
    <message>
        <source>Job ready in the Machine panel (%1).</source>
        <translation>Auftrag bereit im Maschinenbereich (%1).</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>Open Design or Project</source>
        <translation>Motiv oder Projekt öffnen</translation>
    </message>
    <message>
        <source>Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</source>
        <translation>Motive und Projekte (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</translation>
    </message>
    <message>
        <source>Open a design to start a new project, or a saved project</source>
        <translation>Ein Motiv öffnen, um ein neues Projekt zu beginnen, oder ein gespeichertes Projekt</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>Projekt &amp;speichern</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Projekt speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportieren</translation>
    </message>
    <message>
        <source>Soft-Proof &amp;LUT (.cube)…</source>
        <translation>Softproof-&amp;LUT (.cube)…</translation>
    </message>
    <message>
        <source>Load &amp;Machine Profile…</source>
        <translation>&amp;Maschinenprofil laden…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Maschinenprofil laden</translation>
    </message>
    <message>
        <source>Machine profiles (*.json);;All files (*)</source>
        <translation>Maschinenprofile (*.json);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Das Maschinenprofil kann nicht geladen werden</translation>
    </message>
    <message>
        <source>%1[*] on %2 — Skin-Screen Studio</source>
        <translation>%1[*] auf %2 — Skin-Screen Studio</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Haut</translation>
    </message>
    <message>
        <source>Import Measured Skin Spectrum</source>
        <translation>Gemessenes Hautspektrum importieren</translation>
    </message>
    <message>
        <source>Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)</source>
        <translation>Spektralmessungen (*.txt *.cgats *.ti3 *.it8);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>&amp;Skin</source>
        <translation>&amp;Haut</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Aus &amp;Foto wählen…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Import Measured &amp;Spectrum…</source>
        <translation>Gemessenes &amp;Spektrum importieren…</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Haut&amp;datei laden…</translation>
    </message>
    <message>
        <source>&amp;Prediction (16-bit PNG/TIFF)…</source>
        <translation>&amp;Vorhersage (16-Bit-PNG/TIFF)…</translation>
    </message>
    <message>
        <source>&amp;Ink Maps (concentration and liftoff, 16-bit TIFF)…</source>
        <translation>&amp;Farbkarten (Konzentration und Liftoff, 16-Bit-TIFF)…</translation>
    </message>
    <message>
        <source>Export Ink Maps into</source>
        <translation>Farbkarten exportieren nach</translation>
    </message>
    <message>
        <source>Tattoo &amp;Job…</source>
        <translation>Tattoo-&amp;Auftrag…</translation>
    </message>
    <message>
        <source>Prepare the job, then save it or export plain G-code from the dialog</source>
        <translation>Den Auftrag vorbereiten, dann im Dialog speichern oder reinen G-Code exportieren</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Ctrl+=</source>
        <translation>Ctrl+=</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Fit in Window</source>
        <translation>&amp;In Fenster einpassen</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (1:1)</source>
        <translation>&amp;Originalgröße (1:1)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>Show &amp;Ruler (mm)</source>
        <translation>&amp;Lineal anzeigen (mm)</translation>
    </message>
    <message>
        <source>A ruler in mm at the tattoo&apos;s size on the bed (Prepare Tattoo Job sets the size)</source>
        <translation>Ein Lineal in mm in der Größe des Tattoos auf dem Bett (Tattoo-Auftrag vorbereiten legt die Größe fest)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Einstellungen…</translation>
    </message>
    <message>
        <source>Preferences saved; they apply to new projects (the language after a restart).</source>
        <translation>Einstellungen gespeichert; sie gelten für neue Projekte (die Sprache nach einem Neustart).</translation>
    </message>
    <message>
        <source>Recolour</source>
        <translation>Umfärben</translation>
    </message>
    <message>
        <source>&amp;Recoloured Design (PNG/TIFF)…</source>
        <translation>&amp;Umgefärbtes Motiv (PNG/TIFF)…</translation>
    </message>
    <message>
        <source>The design with the colours changed in the Recolour panel, at its size, with its transparency</source>
        <translation>Das Motiv mit den im Umfärben-Bereich geänderten Farben, in seiner Größe, mit seiner Transparenz</translation>
    </message>
    <message>
        <source>Cover-up</source>
        <translation>Cover-up</translation>
    </message>
    <message>
        <source>Plan a C&amp;over-up…</source>
        <translation>C&amp;over-up planen…</translation>
    </message>
    <message>
        <source>Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old</source>
        <translation>Das alte Tattoo laden, über das dieses Motiv kommt (sein Motiv, eine Auftragsdatei oder ein Foto), und die neue Farbe über der alten planen</translation>
    </message>
    <message>
        <source>The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures.</source>
        <translation>Das Cover-up wird noch geplant; bereiten Sie den Auftrag vor, wenn der Cover-up-Bereich seine Zahlen zeigt.</translation>
    </message>
    <message>
        <source>Cannot prepare the cover-up job</source>
        <translation>Der Cover-up-Auftrag kann nicht vorbereitet werden</translation>
    </message>
    <message>
        <source>The cover-up has not been planned.</source>
        <translation>Das Cover-up wurde nicht geplant.</translation>
    </message>
    <message>
        <source>&amp;Replicate Skin…</source>
        <translation>Haut &amp;nachbilden…</translation>
    </message>
    <message>
        <source>Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin</source>
        <translation>Einen fotografierten Hautbereich (Muttermal, Narbe, Areola, Vitiligo) auf dieser Haut nachbilden</translation>
    </message>
    <message>
        <source>&amp;Ink Lab…</source>
        <translation>&amp;Farblabor…</translation>
    </message>
    <message>
        <source>Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows</source>
        <translation>Eine neue Farbe entwerfen, die auf dieser Haut am meisten hilft (Gl. 11), und sehen, wie weit der Gamut wächst</translation>
    </message>
    <message>
        <source>Cannot use the image</source>
        <translation>Das Bild kann nicht verwendet werden</translation>
    </message>
    <message>
        <source>Use %1 as the design</source>
        <translation>%1 als Motiv verwenden</translation>
    </message>
    <message>
        <source>I&amp;CC Profile for Soft-Proofing…</source>
        <translation>I&amp;CC-Profil für Softproof…</translation>
    </message>
    <message>
        <source>The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity soft-proof with it in their Proof Setup</source>
        <translation>Das Tattoo auf dieser Haut als ICC-Ausgabeprofil: Krita, Photoshop, GIMP und Affinity führen damit in ihrem Proof-Setup einen Softproof durch</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Der Auftrag kann nicht geladen werden</translation>
    </message>
    <message>
        <source>Loaded the job %1 into the Machine panel</source>
        <translation>Den Auftrag %1 in den Maschinenbereich geladen</translation>
    </message>
    <message>
        <source>&amp;OCIO Config (Krita, Blender)…</source>
        <translation>&amp;OCIO-Konfiguration (Krita, Blender)…</translation>
    </message>
    <message>
        <source>Monitor profile</source>
        <translation>Monitorprofil</translation>
    </message>
    <message>
        <source>The monitor profile cannot be used: %1</source>
        <translation>Das Monitorprofil ist nicht verwendbar: %1</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Bedienfelder</translation>
    </message>
    <message>
        <source>View &amp;Mode</source>
        <translation>Ansichts&amp;modus</translation>
    </message>
    <message>
        <source>Alt+%1</source>
        <translation>Alt+%1</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>Ctrl+/</source>
        <translation>Ctrl+/</translation>
    </message>
    <message>
        <source>Canvas: pan</source>
        <translation>Zeichenfläche: verschieben</translation>
    </message>
    <message>
        <source>Arrow keys, Space+drag</source>
        <translation>Pfeiltasten, Leertaste+Ziehen</translation>
    </message>
    <message>
        <source>Toggle view: original / prediction</source>
        <translation>Umschaltansicht: Original / Vorhersage</translation>
    </message>
    <message>
        <source>Machine: jog X/Y, Z</source>
        <translation>Maschine: X/Y, Z verfahren</translation>
    </message>
    <message>
        <source>Arrow keys, Page Up/Down (held)</source>
        <translation>Pfeiltasten, Bild auf/ab (gedrückt halten)</translation>
    </message>
    <message>
        <source>Machine: emergency stop</source>
        <translation>Maschine: Not-Halt</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation>Benutzerhandbuch</translation>
    </message>
    <message>
        <source>The user guide is missing from this build.</source>
        <translation>Diesem Build fehlt das Benutzerhandbuch.</translation>
    </message>
    <message>
        <source>Skin-Screen Studio User Guide</source>
        <translation>Skin-Screen Studio – Benutzerhandbuch</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Neues Projekt</translation>
    </message>
    <message>
        <source>Start again on the sample design with the preferences&apos; settings (asks to save changes)</source>
        <translation>Neu beginnen mit dem Beispielmotiv und den Einstellungen der Voreinstellungen (fragt, ob Änderungen gespeichert werden sollen)</translation>
    </message>
    <message>
        <source>&amp;Close Window</source>
        <translation>Fenster &amp;schließen</translation>
    </message>
    <message>
        <source>Show &amp;Problem Marks</source>
        <translation>&amp;Problemmarkierungen anzeigen</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>Hatch the key colours that will not look right on this skin (Recolour panel)</source>
        <translation>Die Hauptfarben schraffieren, die auf dieser Haut nicht richtig aussehen werden (Umfärben-Bereich)</translation>
    </message>
    <message>
        <source>Cover-up: align</source>
        <translation>Cover-up: ausrichten</translation>
    </message>
    <message>
        <source>Cover-up: plan</source>
        <translation>Cover-up: Plan</translation>
    </message>
    <message>
        <source>Cover-up: plan vs rule of thumb</source>
        <translation>Cover-up: Plan gegen Faustregel</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Ein PDF für den Kunden: die Anprobe, das Motiv, seine vorhergesagten Farben, die Größe und die Maschinenzeit</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>See the predicted tattoo on a photo of the client&apos;s own skin, and send them a proof</source>
        <translation>Das vorhergesagte Tattoo auf einem Foto der Haut des Kunden sehen und ihm einen Entwurf schicken</translation>
    </message>
    <message>
        <source>Clie&amp;nt Proof (PDF)…</source>
        <translation>&amp;Kundenentwurf (PDF)…</translation>
    </message>
    <message>
        <source>Tr&amp;y On…</source>
        <translation>&amp;Anprobe…</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Anprobe</translation>
    </message>
    <message>
        <source>Try on: the client&apos;s photo</source>
        <translation>Anprobe: das Foto des Kunden</translation>
    </message>
    <message>
        <source>Ageing</source>
        <translation>Alterung</translation>
    </message>
    <message>
        <source>Ageing: in years</source>
        <translation>Alterung: in Jahren</translation>
    </message>
    <message>
        <source>&amp;Ageing…</source>
        <translation>&amp;Alterung…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Y</source>
        <translation>Ctrl+Shift+Y</translation>
    </message>
    <message>
        <source>See how the tattoo will look in 5, 10 or 20 years, and which details will not last</source>
        <translation>Sehen, wie das Tattoo in 5, 10 oder 20 Jahren aussehen wird und welche Details nicht halten</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PhotoPickView</name>
    <message>
        <source>Open a photo of the client&apos;s skin</source>
        <translation>Ein Foto der Haut der Kundin oder des Kunden öffnen</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreferencesDialog</name>
    <message>
        <source>Browse…</source>
        <translation>Durchsuchen…</translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation>Mitgeliefert</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>the bundled reference device</source>
        <translation>das mitgelieferte Referenzgerät</translation>
    </message>
    <message>
        <source>the default machine profile</source>
        <translation>das Standard-Maschinenprofil</translation>
    </message>
    <message>
        <source>Default &amp;device:</source>
        <translation>Standard-&amp;Gerät:</translation>
    </message>
    <message>
        <source>Default Device</source>
        <translation>Standardgerät</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Geräte (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;machine profile:</source>
        <translation>Standard-&amp;Maschinenprofil:</translation>
    </message>
    <message>
        <source>Default Machine Profile</source>
        <translation>Standard-Maschinenprofil</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Maschinenprofile (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;mapping:</source>
        <translation>Standard-&amp;Abbildung:</translation>
    </message>
    <message>
        <source>Standard (33³ LUT)</source>
        <translation>Standard (33³-LUT)</translation>
    </message>
    <message>
        <source>High accuracy (65³ LUT, slower)</source>
        <translation>Hohe Genauigkeit (65³-LUT, langsamer)</translation>
    </message>
    <message>
        <source>&amp;Preview:</source>
        <translation>&amp;Vorschau:</translation>
    </message>
    <message>
        <source>Millimetres</source>
        <translation>Millimeter</translation>
    </message>
    <message>
        <source>Inches</source>
        <translation>Zoll</translation>
    </message>
    <message>
        <source>Ruler &amp;units:</source>
        <translation>&amp;Einheiten des Lineals:</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <source>A new language applies when the studio is restarted. Devices, profiles, mapping and preview apply to new projects.</source>
        <translation>Eine neue Sprache gilt nach einem Neustart des Studios. Geräte, Profile, Abbildung und Vorschau gelten für neue Projekte.</translation>
    </message>
    <message>
        <source>System (sRGB when the system reports none)</source>
        <translation>System (sRGB, wenn das System keines meldet)</translation>
    </message>
    <message>
        <source>ICC profile file…</source>
        <translation>ICC-Profildatei…</translation>
    </message>
    <message>
        <source>Monitor Profile</source>
        <translation>Monitorprofil</translation>
    </message>
    <message>
        <source>ICC profiles (*.icc *.icm)</source>
        <translation>ICC-Profile (*.icc *.icm)</translation>
    </message>
    <message>
        <source>The colour space of your monitor: the design and the prediction are converted to it before they are shown, so that a wide-gamut or calibrated display shows them right.</source>
        <translation>Der Farbraum Ihres Monitors: Motiv und Vorhersage werden vor der Anzeige in ihn umgerechnet, damit ein Wide-Gamut- oder kalibrierter Bildschirm sie richtig zeigt.</translation>
    </message>
    <message>
        <source>M&amp;onitor profile:</source>
        <translation>M&amp;onitorprofil:</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreflightDialog</name>
    <message>
        <source>Before Tattooing: %1</source>
        <translation>Vor dem Tätowieren: %1</translation>
    </message>
    <message>
        <source>This job will not run:</source>
        <translation>Dieser Auftrag läuft nicht:</translation>
    </message>
    <message>
        <source>Not connected: its settings are checked when the job starts.</source>
        <translation>Nicht verbunden: Ihre Einstellungen werden beim Start des Auftrags geprüft.</translation>
    </message>
    <message>
        <source>Its travel, rates and accelerations ($$) fit the job.</source>
        <translation>Ihre Verfahrwege, Geschwindigkeiten und Beschleunigungen ($$) passen zum Auftrag.</translation>
    </message>
    <message>
        <source>Notes on the timing:</source>
        <translation>Hinweise zur Zeit:</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Steuerung</translation>
    </message>
    <message>
        <source>On the bed</source>
        <translation>Auf dem Tisch</translation>
    </message>
    <message>
        <source>The design covers X %1–%2 mm and Y %3–%4 mm of the %5 × %6 mm bed (%7 × %8 mm).</source>
        <translation>Das Motiv belegt X %1–%2 mm und Y %3–%4 mm des %5 × %6 mm großen Tisches (%7 × %8 mm).</translation>
    </message>
    <message>
        <source>Ink</source>
        <translation>Tinte</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <source>Tattooing</source>
        <translation>Tätowieren</translation>
    </message>
    <message>
        <source>Onto and off the skin</source>
        <translation>Auf die Haut und zurück</translation>
    </message>
    <message>
        <source>Hovering</source>
        <translation>Schweben</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 of machine time&lt;/b&gt; (travel and spin-up %2), plus applying and cleaning each ink: %3 pauses.</source>
        <translation>&lt;b&gt;Etwa %1 Maschinenzeit&lt;/b&gt; (Verfahren und Anlauf %2), dazu Auftragen und Reinigen jeder Tinte: %3 Pausen.</translation>
    </message>
    <message>
        <source>Inks, in order</source>
        <translation>Tinten, der Reihe nach</translation>
    </message>
    <message>
        <source>Surface: %1.</source>
        <translation>Oberfläche: %1.</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>Höhenkarte %1</translation>
    </message>
    <message>
        <source>flat, no height map: work zero is the skin surface</source>
        <translation>flach, keine Höhenkarte: der Werkstücknullpunkt ist die Hautoberfläche</translation>
    </message>
    <message>
        <source>Liftoff %1–%2 mm, safe height %3 mm, tattooing at %4 mm/s.</source>
        <translation>Liftoff %1–%2 mm, sichere Höhe %3 mm, Tätowieren mit %4 mm/s.</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long.</source>
        <translation>Leiterbahn: Tinte %1 bei %2 mm, etwa %3 mm lang.</translation>
    </message>
    <message>
        <source>Needle and surface</source>
        <translation>Nadel und Oberfläche</translation>
    </message>
    <message>
        <source>This job before</source>
        <translation>Dieser Auftrag zuvor</translation>
    </message>
    <message>
        <source>Checklist</source>
        <translation>Checkliste</translation>
    </message>
    <message>
        <source>Work zero is set on the skin surface at the design&apos;s origin</source>
        <translation>Der Werkstücknullpunkt ist auf der Hautoberfläche am Ursprung des Motivs gesetzt</translation>
    </message>
    <message>
        <source>The skin is fixed and cannot move</source>
        <translation>Die Haut ist fixiert und kann sich nicht bewegen</translation>
    </message>
    <message>
        <source>The first ink (%1) is in the cartridge</source>
        <translation>Die erste Tinte (%1) ist in der Kartusche</translation>
    </message>
    <message>
        <source>&amp;Start Tattooing</source>
        <translation>Tätowieren &amp;starten</translation>
    </message>
    <message>
        <source>The controller refuses this job (see above)</source>
        <translation>Die Steuerung lehnt diesen Auftrag ab (siehe oben)</translation>
    </message>
    <message>
        <source>Tick every item of the checklist first</source>
        <translation>Haken Sie zuerst jeden Punkt der Checkliste ab</translation>
    </message>
    <message>
        <source>On the connected controller: %1.</source>
        <translation>Auf der verbundenen Steuerung: %1.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreviewController</name>
    <message>
        <source>Preparing %1 on %2…</source>
        <translation>%1 auf %2 wird vorbereitet…</translation>
    </message>
    <message>
        <source>Preview cancelled.</source>
        <translation>Vorschau abgebrochen.</translation>
    </message>
    <message>
        <source>%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin&apos;s gamut</source>
        <translation>%1 auf %2: ΔE00 Mittel %3, Std.-abw. %4, max. %5; %6 % der eingefärbten Fläche liegt außerhalb des Gamuts dieser Haut</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ProgressRow</name>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourController</name>
    <message numerus="yes">
        <source>%n key colour(s) in %1 triad(s); %2 % of the pixels farther than 10 ΔE00 from their sail</source>
        <translation>
            <numerusform>%n Hauptfarbe in %1 Triade(n); %2 % der Pixel weiter als 10 ΔE00 von ihrem Segel</numerusform>
            <numerusform>%n Hauptfarben in %1 Triade(n); %2 % der Pixel weiter als 10 ΔE00 von ihrem Segel</numerusform>
        </translation>
    </message>
    <message>
        <source>Pick an inked pixel of the design.</source>
        <translation>Wählen Sie ein eingefärbtes Pixel des Motivs.</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Warten Sie, bis die Vorschau berechnet ist.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourPanel</name>
    <message>
        <source>will not show</source>
        <translation>wird nicht erscheinen</translation>
    </message>
    <message>
        <source>shifted</source>
        <translation>verschoben</translation>
    </message>
    <message>
        <source>merges with another key</source>
        <translation>verschmilzt mit einer anderen Hauptfarbe</translation>
    </message>
    <message>
        <source>Fitting the design&apos;s key colours…</source>
        <translation>Die Hauptfarben des Motivs werden angepasst…</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Hauptfarbe</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>Anteil</translation>
    </message>
    <message>
        <source>On this skin</source>
        <translation>Auf dieser Haut</translation>
    </message>
    <message>
        <source>Each key colour of the design: left half as drawn, right half as it will look healed on this skin. Click one, or click the design, to get replacements.</source>
        <translation>Jede Hauptfarbe des Motivs: linke Hälfte wie gezeichnet, rechte Hälfte wie sie verheilt auf dieser Haut aussehen wird. Klicken Sie auf eine oder auf das Motiv, um Ersatzfarben zu erhalten.</translation>
    </message>
    <message>
        <source> ΔE00</source>
        <translation> ΔE00</translation>
    </message>
    <message>
        <source>How different from the old colour a replacement must be</source>
        <translation>Wie sehr sich ein Ersatz von der alten Farbe unterscheiden muss</translation>
    </message>
    <message>
        <source>How far from the bare skin a replacement must be to show</source>
        <translation>Wie weit ein Ersatz von der bloßen Haut entfernt sein muss, um zu erscheinen</translation>
    </message>
    <message>
        <source>Differ from the old colour by:</source>
        <translation>Von der alten Farbe abweichen um:</translation>
    </message>
    <message>
        <source>Stand out from the skin by:</source>
        <translation>Von der Haut abheben um:</translation>
    </message>
    <message>
        <source>Pick Colour…</source>
        <translation>Farbe wählen…</translation>
    </message>
    <message>
        <source>Choose a colour by hand; it is taken to the nearest colour the inks make on this skin</source>
        <translation>Eine Farbe von Hand wählen; es wird die nächste Farbe genommen, die die Farben auf dieser Haut ergeben</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Farben zurücksetzen</translation>
    </message>
    <message>
        <source>Back to the design&apos;s own colours</source>
        <translation>Zurück zu den eigenen Farben des Motivs</translation>
    </message>
    <message>
        <source>(waiting for the preview)</source>
        <translation>(warte auf die Vorschau)</translation>
    </message>
    <message>
        <source>shows (%1 ΔE00 from the skin)</source>
        <translation>erscheint (%1 ΔE00 von der Haut)</translation>
    </message>
    <message numerus="yes">
        <source>%n key colour(s) will not look right on this skin (hatched on the canvas). Click one to get replacements.</source>
        <translation>
            <numerusform>%n Hauptfarbe wird auf dieser Haut nicht richtig aussehen (auf der Leinwand schraffiert). Klicken Sie darauf, um Ersatzfarben zu erhalten.</numerusform>
            <numerusform>%n Hauptfarben werden auf dieser Haut nicht richtig aussehen (auf der Leinwand schraffiert). Klicken Sie auf eine, um Ersatzfarben zu erhalten.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click a key colour, here or on the design, for replacements.</source>
        <translation>Klicken Sie auf eine Hauptfarbe, hier oder im Motiv, um Ersatzfarben zu erhalten.</translation>
    </message>
    <message>
        <source>No replacement: %1</source>
        <translation>Kein Ersatz: %1</translation>
    </message>
    <message>
        <source>Replacements for %1 (hover to preview, click to use):</source>
        <translation>Ersatzfarben für %1 (zeigen für eine Vorschau, klicken zum Verwenden):</translation>
    </message>
    <message>
        <source>Click a key colour first.</source>
        <translation>Klicken Sie zuerst auf eine Hauptfarbe.</translation>
    </message>
    <message>
        <source>Colour for %1 (the nearest the inks make on this skin is used)</source>
        <translation>Farbe für %1 (die nächste, die die Farben auf dieser Haut ergeben, wird verwendet)</translation>
    </message>
    <message>
        <source>Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).</source>
        <translation>%1 gemalt: die Farbe, die diese Haut der gewählten am nächsten zeigt (%2 ΔE00 von ihr).</translation>
    </message>
    <message>
        <source>Every key colour shows on this skin: as the preview maps it into what the inks make here, none is lost on the skin or merges with another, and none moves more than %1 ΔE00 (the largest move is %2 ΔE00).</source>
        <translation>Jede Hauptfarbe erscheint auf dieser Haut: so, wie die Vorschau sie in das abbildet, was die Farben hier ergeben, geht keine auf der Haut verloren oder verschmilzt mit einer anderen, und keine verschiebt sich um mehr als %1 ΔE00 (die größte Verschiebung ist %2 ΔE00).</translation>
    </message>
    <message>
        <source>%1 (Σ %2)</source>
        <translation>%1 (Σ %2)</translation>
    </message>
    <message>
        <source>Paint %1; it shows as L* %2 a* %3 b* %4.
Score %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys; equal scores are ranked by the sum of the harmonies (%9).
%7 ΔE00 from the old colour, %8 ΔE00 from the skin.</source>
        <translation>Malen Sie %1; es erscheint als L* %2 a* %3 b* %4.
Bewertung %5 (Gl. 9): %6 harmonische Paare mit der Haut und den anderen Hauptfarben; bei gleicher Bewertung entscheidet die Summe der Harmonien (%9).
%7 ΔE00 von der alten Farbe, %8 ΔE00 von der Haut.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ReplicateDialog</name>
    <message>
        <source>Replicate Skin on %1</source>
        <translation>Haut auf %1 nachbilden</translation>
    </message>
    <message>
        <source>Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance the photo (optional).</source>
        <translation>Laden Sie ein Foto des nachzubildenden Hautbereichs. Klicken Sie darin auf eine weiße oder graue Karte für den Weißabgleich (optional).</translation>
    </message>
    <message>
        <source>Photo (white-balanced)</source>
        <translation>Foto (weißabgeglichen)</translation>
    </message>
    <message>
        <source>Predicted on the skin</source>
        <translation>Vorhersage auf der Haut</translation>
    </message>
    <message>
        <source>ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)</source>
        <translation>ΔE00 (blau 0, grün 2, gelb 5, rot ≥ 10)</translation>
    </message>
    <message>
        <source>Load Photo…</source>
        <translation>Foto laden…</translation>
    </message>
    <message>
        <source>Replicate</source>
        <translation>Nachbilden</translation>
    </message>
    <message>
        <source>Use as Design</source>
        <translation>Als Motiv verwenden</translation>
    </message>
    <message>
        <source>Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it</source>
        <translation>Das weißabgeglichene Foto zum Motiv machen; „Tattoo vorbereiten“ schreibt dann den Auftrag, der es tätowiert</translation>
    </message>
    <message>
        <source>Photo of the Skin</source>
        <translation>Foto der Haut</translation>
    </message>
    <message>
        <source>Cannot open the photo</source>
        <translation>Das Foto kann nicht geöffnet werden</translation>
    </message>
    <message>
        <source>White reference at %1, %2. Click elsewhere to move it.</source>
        <translation>Weißreferenz bei %1, %2. Klicken Sie woanders, um sie zu verschieben.</translation>
    </message>
    <message>
        <source>Replicating…</source>
        <translation>Nachbilden…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Abgebrochen.</translation>
    </message>
    <message>
        <source>&lt;b&gt;ΔE00 of the prediction against the photo&lt;/b&gt;: mean %1, std %2, max %3 over %4 pixels.&lt;br&gt;Outside the shadows below the gamut&apos;s L* %5 (%6 % of the pixels, which no ink reaches): mean %7, std %8, max %9.</source>
        <translation>&lt;b&gt;ΔE00 der Vorhersage gegenüber dem Foto&lt;/b&gt;: Mittel %1, Std.-abw. %2, max. %3 über %4 Pixel.&lt;br&gt;Außerhalb der Schatten unter dem L* %5 des Gamuts (%6 % der Pixel, die keine Farbe erreicht): Mittel %7, Std.-abw. %8, max. %9.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinFromPhotoDialog</name>
    <message>
        <source>Pick the Skin from a Photo</source>
        <translation>Die Haut aus einem Foto wählen</translation>
    </message>
    <message>
        <source>Open Photo…</source>
        <translation>Foto öffnen…</translation>
    </message>
    <message>
        <source>Open Photo</source>
        <translation>Foto öffnen</translation>
    </message>
    <message>
        <source>Pick &amp;bare skin</source>
        <translation>&amp;Bloße Haut wählen</translation>
    </message>
    <message>
        <source>Pick a &amp;white or grey reference (optional)</source>
        <translation>Eine &amp;weiße oder graue Referenz wählen (optional)</translation>
    </message>
    <message>
        <source>No Reference</source>
        <translation>Keine Referenz</translation>
    </message>
    <message>
        <source>Click or drag over bare skin in the photo.</source>
        <translation>Klicken oder ziehen Sie über bloße Haut im Foto.</translation>
    </message>
    <message>
        <source>Client skin</source>
        <translation>Haut der Kundschaft</translation>
    </message>
    <message>
        <source>The name of this skin in the studio and in the project</source>
        <translation>Der Name dieser Haut im Studio und im Projekt</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Name:</translation>
    </message>
    <message>
        <source>Use This Skin</source>
        <translation>Diese Haut verwenden</translation>
    </message>
    <message>
        <source>Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).</source>
        <translation>Haut L* %1, a* %2, b* %3%4 (Spektralanpassung innerhalb %5 ΔE00).</translation>
    </message>
    <message>
        <source>, white-balanced on the reference</source>
        <translation>, weißabgeglichen an der Referenz</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinPanel</name>
    <message>
        <source>The client&apos;s skin as the studio predicts on it</source>
        <translation>Die Haut der Kundin oder des Kunden, auf der das Studio vorhersagt</translation>
    </message>
    <message>
        <source>Search skins (Monk, TCS, your own)…</source>
        <translation>Häute suchen (Monk, TCS, Ihre eigenen)…</translation>
    </message>
    <message>
        <source>Click a swatch to predict on that skin</source>
        <translation>Klicken Sie auf ein Farbfeld, um auf dieser Haut vorherzusagen</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Aus &amp;Foto wählen…</translation>
    </message>
    <message>
        <source>Click bare skin in a photo of the client (optionally a white card for white balance)</source>
        <translation>Klicken Sie auf bloße Haut in einem Foto der Kundschaft (optional eine weiße Karte für den Weißabgleich)</translation>
    </message>
    <message>
        <source>Import &amp;Spectrum…</source>
        <translation>&amp;Spektrum importieren…</translation>
    </message>
    <message>
        <source>A spectrometer&apos;s measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)</source>
        <translation>Eine Spektrometermessung der bloßen Haut (CGATS, i1Profiler, ArgyllCMS .ti3)</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Haut&amp;datei laden…</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::StudioDocument</name>
    <message>
        <source>Sample: fish</source>
        <translation>Beispiel: Fisch</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ToolpathView</name>
    <message>
        <source>The job on the bed: tattooing in the ink&apos;s colour, hovering dashed, travel grey; the red cross is the machine now, the ring where the needle will be at the scrubbed time</source>
        <translation>Der Auftrag auf dem Bett: Tätowieren in der Farbe der Tinte, Schweben gestrichelt, Verfahren grau; das rote Kreuz ist die Maschine jetzt, der Ring, wo die Nadel zur gewählten Zeit sein wird</translation>
    </message>
    <message>
        <source>Scrub through the shown ink&apos;s run</source>
        <translation>Durch den Lauf der gezeigten Tinte blättern</translation>
    </message>
    <message>
        <source>No job</source>
        <translation>Kein Auftrag</translation>
    </message>
    <message>
        <source>%1 at %2 of %3</source>
        <translation>%1 bei %2 von %3</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnPanel</name>
    <message>
        <source>Open &amp;Photo…</source>
        <translation>&amp;Foto öffnen…</translation>
    </message>
    <message>
        <source>Draw &amp;Ruler</source>
        <translation>&amp;Lineal zeichnen</translation>
    </message>
    <message>
        <source>Click both ends of something of known length on the photo (a ruler held to the skin).</source>
        <translation>Klicken Sie beide Enden von etwas bekannter Länge auf dem Foto an (ein an die Haut gehaltenes Lineal).</translation>
    </message>
    <message>
        <source>&amp;As drawn</source>
        <translation>&amp;Wie gezeichnet</translation>
    </message>
    <message>
        <source>The design&apos;s own colours instead of the prediction, to compare.</source>
        <translation>Die eigenen Farben des Motivs statt der Vorhersage, zum Vergleich.</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>from the ruler</source>
        <translation>vom Lineal</translation>
    </message>
    <message>
        <source>The design&apos;s width on the skin (the ruler gives it when one is drawn).</source>
        <translation>Die Breite des Motivs auf der Haut (das Lineal gibt sie an, wenn eines gezeichnet ist).</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>flach</translation>
    </message>
    <message>
        <source>The limb&apos;s radius: the design wraps round it.</source>
        <translation>Der Radius des Glieds: das Motiv legt sich darum.</translation>
    </message>
    <message>
        <source>limb along the design&apos;s height</source>
        <translation>Glied entlang der Höhe des Motivs</translation>
    </message>
    <message>
        <source>limb along the design&apos;s width</source>
        <translation>Glied entlang der Breite des Motivs</translation>
    </message>
    <message>
        <source>Export Client &amp;Proof…</source>
        <translation>Kunden&amp;entwurf exportieren…</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Ein PDF für den Kunden: die Anprobe, das Motiv, seine vorhergesagten Farben, die Größe und die Maschinenzeit</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Breite:</translation>
    </message>
    <message>
        <source>Bend:</source>
        <translation>Biegung:</translation>
    </message>
    <message>
        <source>Client proof written: %1</source>
        <translation>Kundenentwurf geschrieben: %1</translation>
    </message>
    <message>
        <source>Ruler</source>
        <translation>Lineal</translation>
    </message>
    <message>
        <source>The length of the line you drew, in mm:</source>
        <translation>Die Länge der gezeichneten Linie in mm:</translation>
    </message>
    <message>
        <source>Show Design as Drawn</source>
        <translation>Motiv wie gezeichnet zeigen</translation>
    </message>
    <message>
        <source>Show Predicted Tattoo</source>
        <translation>Vorhergesagtes Tattoo zeigen</translation>
    </message>
    <message>
        <source>Open Photo of the Client&apos;s Skin</source>
        <translation>Foto der Haut des Kunden öffnen</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Alle Dateien (*)</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Anprobe</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 kann nicht gelesen werden: %2</translation>
    </message>
    <message>
        <source>%1 is not a photo the studio can read: %2</source>
        <translation>%1 ist kein Foto, das das Studio lesen kann: %2</translation>
    </message>
    <message>
        <source>Open Try-On Photo</source>
        <translation>Anprobe-Foto öffnen</translation>
    </message>
    <message>
        <source>Place Design on Photo</source>
        <translation>Motiv auf dem Foto platzieren</translation>
    </message>
    <message>
        <source>Open a photo of the body part where the tattoo goes.</source>
        <translation>Öffnen Sie ein Foto der Körperstelle, an die das Tattoo kommt.</translation>
    </message>
    <message>
        <source>%1 on %2: %3 × %4 mm</source>
        <translation>%1 auf %2: %3 × %4 mm</translation>
    </message>
    <message>
        <source>%1 on %2: give the design&apos;s width or draw a ruler for its size</source>
        <translation>%1 auf %2: geben Sie die Breite des Motivs an oder zeichnen Sie ein Lineal für seine Größe</translation>
    </message>
    <message>
        <source>The preview is not ready yet; export the proof when it shows.</source>
        <translation>Die Vorschau ist noch nicht fertig; exportieren Sie den Entwurf, sobald sie erscheint.</translation>
    </message>
    <message>
        <source>Export Client Proof</source>
        <translation>Kundenentwurf exportieren</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;PNG image (*.png)</source>
        <translation>PDF (*.pdf);;PNG-Bild (*.png)</translation>
    </message>
    <message>
        <source>Pick &amp;Skin from This Photo…</source>
        <translation>&amp;Haut aus diesem Foto wählen…</translation>
    </message>
    <message>
        <source>The client&apos;s skin from the photo, under the design (with a white card in the photo for the white balance).</source>
        <translation>Die Haut des Kunden aus dem Foto, unter dem Motiv (mit einer weißen Karte im Foto für den Weißabgleich).</translation>
    </message>
    <message>
        <source>Open the client&apos;s photo first.</source>
        <translation>Öffnen Sie zuerst das Foto des Kunden.</translation>
    </message>
    <message>
        <source>%1 is larger than 32 MB; save the photo smaller.</source>
        <translation>%1 ist größer als 64 MB; speichern Sie das Foto kleiner. {1 ?} {32 ?}</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnView</name>
    <message>
        <source>Drag a corner to fit the design to the body, drag inside it to move it; the wheel scales it, Shift+wheel turns it.</source>
        <translation>Ziehen Sie eine Ecke, um das Motiv an den Körper anzupassen, ziehen Sie darin, um es zu verschieben; das Mausrad skaliert es, Umschalt+Mausrad dreht es.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Open a photo of the client&apos;s skin, or drop it here.</source>
        <translation>Öffnen Sie ein Foto der Haut des Kunden oder legen Sie es hier ab.</translation>
    </message>
</context>
</TS>
