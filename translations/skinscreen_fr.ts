<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr">
<context>
    <name>CalibrationPlots</name>
    <message>
        <source>Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)</source>
        <translation>Mire Skin-Screen %1, %2 plages, %3 x %4 mm (origine du plateau en haut à gauche)</translation>
    </message>
    <message>
        <source>Absorption K(λ)</source>
        <translation>Absorption K(λ)</translation>
    </message>
    <message>
        <source>Scattering S(λ)</source>
        <translation>Diffusion S(λ)</translation>
    </message>
    <message>
        <source>380–730 nm</source>
        <translation>380–730 nm</translation>
    </message>
    <message>
        <source>sheet</source>
        <translation>feuille</translation>
    </message>
    <message>
        <source>ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)</source>
        <translation>ΔE00 par plage : moyenne %1, écart type %2, max. %3 (%4 plages)</translation>
    </message>
</context>
<context>
    <name>ClientProof</name>
    <message>
        <source>A prediction by Skin-Screen Studio of the healed tattoo on this skin. Healed colours also depend on aftercare, sun and time; the photo&apos;s lighting is kept. %1</source>
        <translation>Une prédiction par Skin-Screen Studio du tatouage cicatrisé sur cette peau. Les couleurs cicatrisées dépendent aussi des soins, du soleil et du temps ; l&apos;éclairage de la photo est conservé. %1</translation>
    </message>
    <message>
        <source>Tattoo proof: %1</source>
        <translation>Épreuve du tatouage : %1</translation>
    </message>
    <message>
        <source>For %1</source>
        <translation>Pour %1</translation>
    </message>
    <message>
        <source>On your skin, as it will heal (predicted)</source>
        <translation>Sur votre peau, tel qu&apos;il cicatrisera (prédiction)</translation>
    </message>
    <message>
        <source>As drawn</source>
        <translation>Tel que dessiné</translation>
    </message>
    <message>
        <source>Predicted on %1</source>
        <translation>Prédiction sur %1</translation>
    </message>
    <message>
        <source>Size: %1 × %2 mm</source>
        <translation>Taille : %1 × %2 mm</translation>
    </message>
    <message>
        <source>Skin: %1 (L* %2, a* %3, b* %4)</source>
        <translation>Peau : %1 (L* %2, a* %3, b* %4)</translation>
    </message>
    <message>
        <source>Colour mapping: %1</source>
        <translation>Mappage des couleurs : %1</translation>
    </message>
    <message>
        <source>Estimated machine time: %1</source>
        <translation>Temps machine estimé : %1</translation>
    </message>
    <message>
        <source>Estimated machine time: not known</source>
        <translation>Temps machine estimé : inconnu</translation>
    </message>
    <message>
        <source>The colours: as drawn and as they will heal on %1</source>
        <translation>Les couleurs : telles que dessinées et telles qu&apos;elles cicatriseront sur %1</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin.</source>
        <translation>Chaque couleur du motif se voit sur cette peau.</translation>
    </message>
    <message>
        <source>Colours that will not heal as drawn on this skin: %1 of %2. The artist can propose others that show.</source>
        <translation>Couleurs qui ne cicatriseront pas comme dessinées sur cette peau : %1 sur %2. L&apos;artiste peut en proposer d&apos;autres qui se voient.</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): shows</source>
        <translation>%1 (%2 % du motif) : se voit</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): a problem hue</source>
        <translation>%1 (%2 % du motif) : une teinte à problème</translation>
    </message>
    <message>
        <source>Left: the colour as drawn. Right: as it is predicted to heal on this skin.</source>
        <translation>À gauche : la couleur telle que dessinée. À droite : telle qu&apos;elle devrait cicatriser sur cette peau.</translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message>
        <source>Use skin %1</source>
        <translation>Utiliser la peau %1</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Ouvrir %1</translation>
    </message>
    <message>
        <source>Use device %1</source>
        <translation>Utiliser l’appareil %1</translation>
    </message>
    <message>
        <source>High-accuracy preview</source>
        <translation>Aperçu haute précision</translation>
    </message>
    <message>
        <source>Standard preview</source>
        <translation>Aperçu standard</translation>
    </message>
    <message>
        <source>Use machine profile %1</source>
        <translation>Utiliser le profil de machine %1</translation>
    </message>
    <message>
        <source>Place the tattoo (%1 mm wide)</source>
        <translation>Placer le tatouage (%1 mm de large)</translation>
    </message>
    <message>
        <source>Use %1 mapping</source>
        <translation>Utiliser le mappage %1</translation>
    </message>
    <message>
        <source>Change skin to %1</source>
        <translation>Passer à la peau %1</translation>
    </message>
    <message>
        <source>Recolour %1 → %2</source>
        <translation>Recolorer %1 → %2</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Réinitialiser les couleurs</translation>
    </message>
</context>
<context>
    <name>DesignLoader</name>
    <message>
        <source>&apos;%1&apos; is not a valid SVG drawing.</source>
        <translation>« %1 » n’est pas un dessin SVG valide.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 64 MB.</source>
        <translation>« %1 » dépasse 64 Mo.</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>Impossible d’ouvrir « %1 » : %2</translation>
    </message>
    <message>
        <source>Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;All files (*)</source>
        <translation>Motifs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Cannot unpack the design &apos;%1&apos;: %2</source>
        <translation>Impossible de décompresser le motif « %1 » : %2</translation>
    </message>
    <message>
        <source>The linked design &apos;%1&apos; has changed since the project was saved; the project now uses the file as it is.</source>
        <translation>Le motif lié « %1 » a changé depuis l’enregistrement du projet ; le projet utilise désormais le fichier tel qu’il est.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>Impossible de lire « %1 » : %2</translation>
    </message>
    <message>
        <source>The trace &apos;%1&apos; is %2 × %3, not the design&apos;s shape (%4 × %5): draw it on the design&apos;s canvas.</source>
        <translation>La piste « %1 » fait %2 × %3, pas la forme du motif (%4 × %5) : dessinez-la sur le canevas du motif.</translation>
    </message>
    <message>
        <source>it has no colour space &apos;%1&apos;</source>
        <translation>il n’a pas d’espace colorimétrique « %1 »</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as &apos;%3&apos; of the built-in config.</source>
        <translation>La configuration OpenColorIO « %1 » est inutilisable (%2) ; le motif est lu comme « %3 » de la configuration intégrée.</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as its file says.</source>
        <translation>La configuration OpenColorIO « %1 » est inutilisable (%2) ; le motif est lu comme son fichier l’indique.</translation>
    </message>
    <message>
        <source>The built-in OpenColorIO config has no colour space &apos;%1&apos;; the design is read as its file says.</source>
        <translation>La configuration OpenColorIO intégrée n’a pas d’espace colorimétrique « %1 » ; le motif est lu comme son fichier l’indique.</translation>
    </message>
</context>
<context>
    <name>FabricationText</name>
    <message>
        <source>%1: %2 px, %3</source>
        <translation>%1 : %2 px, %3</translation>
    </message>
</context>
<context>
    <name>GamutPlot</name>
    <message>
        <source>%1 (● = bare skin)</source>
        <translation>%1 (● = peau nue)</translation>
    </message>
    <message>
        <source>dashed: sRGB</source>
        <translation>en tirets : sRGB</translation>
    </message>
    <message>
        <source>Gamut, a*b* projection</source>
        <translation>Gamut, projection a*b*</translation>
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
        <translation>Direct</translation>
    </message>
    <message>
        <source>White-point adapted</source>
        <translation>Adapté au point blanc</translation>
    </message>
    <message>
        <source>Substrate morphing</source>
        <translation>Morphing du support</translation>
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
        <translation>Aucun mappage (séparation seule)</translation>
    </message>
</context>
<context>
    <name>Preferences</name>
    <message>
        <source>A default in Preferences was skipped: %1</source>
        <translation>Une valeur par défaut des Préférences a été ignorée : %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Skin-Screen Studio: predict and fabricate colour tattoos on any skin.
For the headless tools, run &apos;skinscreen --help&apos;.</source>
        <translation>Skin-Screen Studio : prédire et réaliser des tatouages en couleur sur toute peau.
Pour les outils en ligne de commande, lancez « skinscreen --help ».</translation>
    </message>
    <message>
        <source>Skin to start on (library id).</source>
        <translation>Peau de départ (identifiant de bibliothèque).</translation>
    </message>
    <message>
        <source>Save a screenshot of the window once the preview is ready, then quit.</source>
        <translation>Enregistrer une capture de la fenêtre dès que l’aperçu est prêt, puis quitter.</translation>
    </message>
    <message>
        <source>Pick the key colour at design pixel X,Y in the Recolour panel once the preview is ready (for --screenshot).</source>
        <translation>Choisir la couleur clé au pixel X,Y du motif dans le panneau Recolorer dès que l’aperçu est prêt (pour --screenshot).</translation>
    </message>
    <message>
        <source>Plan a cover-up over this old tattoo (its design, a job file, or with --old-photo a photo of it healed).</source>
        <translation>Planifier un recouvrement de cet ancien tatouage (son motif, un fichier de travail ou, avec --old-photo, une photo du tatouage cicatrisé).</translation>
    </message>
    <message>
        <source>The --coverup file is a photo of the healed tattoo.</source>
        <translation>Le fichier --coverup est une photo du tatouage cicatrisé.</translation>
    </message>
    <message>
        <source>Design, project (.skinscreen) or tattoo job to open (optional).</source>
        <translation>Motif, projet (.skinscreen) ou travail de tatouage à ouvrir (facultatif).</translation>
    </message>
    <message>
        <source>Try the design on this photo of the client&apos;s skin (Tools ▸ Try On…).</source>
        <translation>Essayer le motif sur cette photo de la peau du client (Outils ▸ Essayer…).</translation>
    </message>
    <message>
        <source>Start in this view mode: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on or ageing.</source>
        <translation>Démarrer dans ce mode d&apos;affichage : side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on ou ageing.</translation>
    </message>
</context>
<context>
    <name>skinscreen</name>
    <message>
        <source>calibration cancelled; nothing was changed</source>
        <translation>étalonnage annulé ; rien n’a été modifié</translation>
    </message>
    <message>
        <source>%1:%2: SAMPLE_ID &apos;%3&apos; is not a patch of the %4 target; is this the measurement of another target?</source>
        <translation>%1:%2 : SAMPLE_ID « %3 » n’est pas une plage de la mire %4 ; est-ce la mesure d’une autre mire ?</translation>
    </message>
    <message>
        <source>%1: %2 patch(es) of the %3 target are not measured (%4); measure every patch, then import again</source>
        <translation>%1 : %2 plage(s) de la mire %3 ne sont pas mesurées (%4) ; mesurez chaque plage puis importez à nouveau</translation>
    </message>
    <message>
        <source>Eq. 4 needs measurements of the primaries target</source>
        <translation>l’éq. 4 requiert les mesures de la mire des primaires</translation>
    </message>
    <message>
        <source>the target has %1 inks but the prior device %2</source>
        <translation>la mire a %1 encres mais l’appareil précédent %2</translation>
    </message>
    <message>
        <source>Eq. 4 needs the bare substrate patch</source>
        <translation>l’éq. 4 requiert la plage du support nu</translation>
    </message>
    <message>
        <source>Eq. 4 needs every ink alone at its strongest level</source>
        <translation>l’éq. 4 requiert chaque encre seule à son niveau le plus fort</translation>
    </message>
    <message>
        <source>too few patches for Eq. 4: %1</source>
        <translation>trop peu de plages pour l’éq. 4 : %1</translation>
    </message>
    <message>
        <source>the ink fit (Eq. 4) did not converge within %1 iterations from any of %2 starts (%3); the current device is unchanged. Check that the measurements belong to this target and its liftoffs, or allow more iterations</source>
        <translation>l’ajustement des encres (éq. 4) n’a pas convergé en %1 itérations depuis aucun des %2 points de départ (%3) ; l’appareil actuel est inchangé. Vérifiez que les mesures correspondent à cette mire et à ses liftoffs, ou autorisez plus d’itérations</translation>
    </message>
    <message>
        <source>no target</source>
        <translation>aucune mire</translation>
    </message>
    <message>
        <source>cross-validation needs at least 2 folds</source>
        <translation>la validation croisée requiert au moins 2 blocs</translation>
    </message>
    <message>
        <source>fewer patches than folds</source>
        <translation>moins de plages que de blocs</translation>
    </message>
    <message>
        <source>Eq. 5 needs measurements of the ramps target</source>
        <translation>l’éq. 5 requiert les mesures de la mire des rampes</translation>
    </message>
    <message>
        <source>the ramps target and the device have different inks</source>
        <translation>la mire des rampes et l’appareil ont des encres différentes</translation>
    </message>
    <message>
        <source>the liftoff model of ink %1 could not be fitted: its ramp must show less ink at larger liftoffs over at least three patches; the device is unchanged</source>
        <translation>le modèle de liftoff de l’encre %1 n’a pas pu être ajusté : sa rampe doit montrer moins d’encre aux liftoffs plus grands sur au moins trois plages ; l’appareil est inchangé</translation>
    </message>
    <message>
        <source>Eq. 6 needs measurements of the skin target</source>
        <translation>l’éq. 6 requiert les mesures de la mire de peau</translation>
    </message>
    <message>
        <source>the skin target and the device have different inks</source>
        <translation>la mire de peau et l’appareil ont des encres différentes</translation>
    </message>
    <message>
        <source>the skin target has no bare patch</source>
        <translation>la mire de peau n’a pas de plage nue</translation>
    </message>
    <message>
        <source>the skin fit (Eq. 6) did not converge (%1); the library is unchanged</source>
        <translation>l’ajustement de la peau (éq. 6) n’a pas convergé (%1) ; la bibliothèque est inchangée</translation>
    </message>
    <message>
        <source>ink %1: the level concentrations do not fall with liftoff, so no liftoff model fits; measure the ramps target too</source>
        <translation>encre %1 : les concentrations des niveaux ne baissent pas avec le liftoff, aucun modèle de liftoff ne convient donc ; mesurez aussi la mire des rampes</translation>
    </message>
    <message>
        <source>the fitted device is not usable: %1</source>
        <translation>l’appareil ajusté n’est pas utilisable : %1</translation>
    </message>
    <message>
        <source>the calibration needs the measurements of the primaries target</source>
        <translation>l’étalonnage requiert les mesures de la mire des primaires</translation>
    </message>
    <message>
        <source>%1 (the ramps measurements; remove them to calibrate from the primaries alone)</source>
        <translation>%1 (les mesures des rampes ; retirez-les pour étalonner à partir des seules primaires)</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1, ligne %2 : %3</translation>
    </message>
    <message>
        <source>expected three numbers L*, a*, b*</source>
        <translation>trois nombres L*, a*, b* attendus</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>« %1 » n’est pas un nombre</translation>
    </message>
    <message>
        <source>L* must be 0-100 and a*, b* within ±200</source>
        <translation>L* doit être compris entre 0 et 100, et a*, b* dans ±200</translation>
    </message>
    <message>
        <source>more than 1000 targets</source>
        <translation>plus de 1000 couleurs cibles</translation>
    </message>
    <message>
        <source>%1: no CIELAB targets</source>
        <translation>%1 : aucune couleur cible CIELAB</translation>
    </message>
    <message>
        <source>the ink lab needs at least one target colour</source>
        <translation>le laboratoire d’encres requiert au moins une couleur cible</translation>
    </message>
    <message>
        <source>the device already has %1 inks, the most the studio handles</source>
        <translation>l’appareil a déjà %1 encres, le maximum que gère le studio</translation>
    </message>
    <message>
        <source>the ink lab&apos;s bounds must be positive (c ≤ 1)</source>
        <translation>les bornes du laboratoire d’encres doivent être positives (c ≤ 1)</translation>
    </message>
    <message>
        <source>a target colour is not a number</source>
        <translation>une couleur cible n’est pas un nombre</translation>
    </message>
    <message>
        <source>the device already has an ink &apos;%1&apos;</source>
        <translation>l’appareil a déjà une encre « %1 »</translation>
    </message>
    <message>
        <source>the ink lab was cancelled</source>
        <translation>le laboratoire d’encres a été annulé</translation>
    </message>
    <message>
        <source>calibration target layout: patches must be 2-50 mm with gaps of 0-50 mm</source>
        <translation>disposition de la mire : les plages doivent mesurer 2 à 50 mm avec des espaces de 0 à 50 mm</translation>
    </message>
    <message>
        <source>the %1 target needs %2 x %3 mm but the bed is %4 x %5 mm; use smaller patches or gaps</source>
        <translation>la mire %1 requiert %2 x %3 mm mais le plateau mesure %4 x %5 mm ; utilisez des plages ou des espaces plus petits</translation>
    </message>
    <message>
        <source>the ramp step must be 0.01-1 mm</source>
        <translation>le pas de la rampe doit être de 0,01 à 1 mm</translation>
    </message>
    <message>
        <source>unknown target kind</source>
        <translation>type de mire inconnu</translation>
    </message>
    <message>
        <source>colour to upsample is not finite</source>
        <translation>la couleur à convertir en spectre n’est pas finie</translation>
    </message>
    <message>
        <source>colour to upsample needs 0 &lt; L* ≤ 100, has L* = %1</source>
        <translation>la couleur à convertir en spectre requiert 0 &lt; L* ≤ 100, elle a L* = %1</translation>
    </message>
    <message>
        <source>%1:%2: expected %3 columns, found %4</source>
        <translation>%1:%2 : %3 colonnes attendues, %4 trouvées</translation>
    </message>
    <message>
        <source>%1:%2: column &apos;%3&apos;: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2 : colonne « %3 » : « %4 » n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1 : le fichier est vide</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s offset and scale must be finite, the scale positive</source>
        <translation>le décalage et l’échelle de l’ancien tatouage doivent être finis, l’échelle positive</translation>
    </message>
    <message>
        <source>the new design is empty</source>
        <translation>le nouveau motif est vide</translation>
    </message>
    <message>
        <source>the old tattoo is empty</source>
        <translation>l’ancien tatouage est vide</translation>
    </message>
    <message>
        <source>the old tattoo is %1 x %2 pixels and the new design %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>l’ancien tatouage fait %1 x %2 pixels et le nouveau motif %3 x %4 : indiquez le décalage et l’échelle de l’ancien sur le nouveau</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulé</translation>
    </message>
    <message>
        <source>the skin&apos;s mixer and the device have different inks</source>
        <translation>le mélangeur de la peau et l’appareil ont des encres différentes</translation>
    </message>
    <message>
        <source>the old job was made for the device &apos;%1&apos; and the cover-up uses &apos;%2&apos;: choose the device the old tattoo was made with</source>
        <translation>l’ancien travail a été fait pour l’appareil « %1 » et le recouvrement utilise « %2 » : choisissez l’appareil avec lequel l’ancien tatouage a été fait</translation>
    </message>
    <message>
        <source>the old job has an ink &apos;%1&apos; that the device &apos;%2&apos; does not: choose the device the old tattoo was made with</source>
        <translation>l’ancien travail a une encre « %1 » que l’appareil « %2 » n’a pas : choisissez l’appareil avec lequel l’ancien tatouage a été fait</translation>
    </message>
    <message>
        <source>the old job is %1 x %2 machine pixels, a different shape from the new design&apos;s %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>l’ancien travail fait %1 x %2 pixels machine, une autre forme que celle du nouveau motif, %3 x %4 : indiquez le décalage et l’échelle de l’ancien sur le nouveau</translation>
    </message>
    <message>
        <source>the old ink is not on the new design&apos;s grid</source>
        <translation>l’ancienne encre n’est pas sur la grille du nouveau motif</translation>
    </message>
    <message>
        <source>the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device</source>
        <translation>l’ancien tatouage a été planifié avec %1 encres et le recouvrement en a %2 : les deux doivent utiliser le même appareil</translation>
    </message>
    <message>
        <source>the cover-up plan is empty</source>
        <translation>le plan du recouvrement est vide</translation>
    </message>
    <message>
        <source>the cover-up was planned for another device</source>
        <translation>le recouvrement a été planifié pour un autre appareil</translation>
    </message>
    <message>
        <source>the cover-up adds no ink anywhere: the old tattoo already shows the new design as closely as the inks can</source>
        <translation>le recouvrement n’ajoute d’encre nulle part : l’ancien tatouage montre déjà le nouveau motif aussi fidèlement que les encres le peuvent</translation>
    </message>
    <message>
        <source>machine profile: %1</source>
        <translation>profil de machine : %1</translation>
    </message>
    <message>
        <source>bed_mm must be two positive sizes up to 2000 mm</source>
        <translation>bed_mm doit être deux tailles positives jusqu’à 2000 mm</translation>
    </message>
    <message>
        <source>pixel_pitch_mm must be 0.02-5</source>
        <translation>pixel_pitch_mm doit être compris entre 0,02 et 5</translation>
    </message>
    <message>
        <source>line_spacing_mm must be 0.02-5</source>
        <translation>line_spacing_mm doit être compris entre 0,02 et 5</translation>
    </message>
    <message>
        <source>tattoo_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>tattoo_feed_mm_per_min doit être positif et ne pas dépasser max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>rapid and Z feeds must be positive, Z feed not above the maximum</source>
        <translation>les avances rapide et Z doivent être positives, l’avance Z pas au-dessus du maximum</translation>
    </message>
    <message>
        <source>accelerations must be positive</source>
        <translation>les accélérations doivent être positives</translation>
    </message>
    <message>
        <source>junction_deviation_mm must be 0-1 mm</source>
        <translation>junction_deviation_mm doit être compris entre 0 et 1 mm</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; min &lt; max &lt; 20 mm</source>
        <translation>les limites de liftoff doivent vérifier 0 &lt; min &lt; max &lt; 20 mm</translation>
    </message>
    <message>
        <source>safe_height_mm must be above the largest liftoff</source>
        <translation>safe_height_mm doit être au-dessus du plus grand liftoff</translation>
    </message>
    <message>
        <source>hover_height_mm must be at least 0.5 mm above the largest liftoff and below the safe height</source>
        <translation>hover_height_mm doit être au moins 0,5 mm au-dessus du plus grand liftoff et sous la hauteur de sécurité</translation>
    </message>
    <message>
        <source>hover_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>hover_feed_mm_per_min doit être positif et ne pas dépasser max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>hover_max_gap_mm must be 0-1000 mm</source>
        <translation>hover_max_gap_mm doit être compris entre 0 et 1000 mm</translation>
    </message>
    <message>
        <source>max_z_mm must be at least the safe height</source>
        <translation>max_z_mm doit valoir au moins la hauteur de sécurité</translation>
    </message>
    <message>
        <source>z_step_mm must be 0.001-0.1 mm and well below the pixel pitch</source>
        <translation>z_step_mm doit être compris entre 0,001 et 0,1 mm et bien inférieur au pas des pixels</translation>
    </message>
    <message>
        <source>gun_spindle_s must be 1-100000</source>
        <translation>gun_spindle_s doit être compris entre 1 et 100000</translation>
    </message>
    <message>
        <source>gun_spin_up_s must be 0-10 s</source>
        <translation>gun_spin_up_s doit être compris entre 0 et 10 s</translation>
    </message>
    <message>
        <source>machine profile: cartridge Z offset of ink &apos;%1&apos; must be within +-1 mm</source>
        <translation>profil de machine : le décalage Z de la cartouche de l’encre « %1 » doit rester dans ±1 mm</translation>
    </message>
    <message>
        <source>the design is empty</source>
        <translation>le motif est vide</translation>
    </message>
    <message>
        <source>the design needs a positive width in mm and a finite position</source>
        <translation>le motif requiert une largeur positive en mm et une position finie</translation>
    </message>
    <message>
        <source>the design is smaller than one needle footprint; make it larger</source>
        <translation>le motif est plus petit que l’empreinte d’une aiguille ; agrandissez-le</translation>
    </message>
    <message>
        <source>the design (%1 x %2 mm at %3, %4 mm) does not fit on the %5 x %6 mm bed; make it smaller or move it</source>
        <translation>le motif (%1 x %2 mm à %3, %4 mm) ne tient pas sur le plateau de %5 x %6 mm ; réduisez-le ou déplacez-le</translation>
    </message>
    <message>
        <source>the functional-ink liftoff must be within the machine&apos;s %1-%2 mm</source>
        <translation>le liftoff de l’encre fonctionnelle doit rester dans les %1–%2 mm de la machine</translation>
    </message>
    <message>
        <source>%1: a height map needs at least a 2 x 2 grid of points</source>
        <translation>%1 : une carte des hauteurs requiert au moins une grille de 2 x 2 points</translation>
    </message>
    <message>
        <source>%1: the points are not a complete regular grid (%2 x positions, %3 y positions, %4 points)</source>
        <translation>%1 : les points ne forment pas une grille régulière complète (%2 positions x, %3 positions y, %4 points)</translation>
    </message>
    <message>
        <source>%1: x positions are not evenly spaced</source>
        <translation>%1 : les positions x ne sont pas régulièrement espacées</translation>
    </message>
    <message>
        <source>%1: y positions are not evenly spaced</source>
        <translation>%1 : les positions y ne sont pas régulièrement espacées</translation>
    </message>
    <message>
        <source>%1:%2: a second point at the same x, y</source>
        <translation>%1:%2 : un second point aux mêmes x, y</translation>
    </message>
    <message>
        <source>%1: the surface varies by %2 mm; a height map in millimetres should vary by a few mm at most</source>
        <translation>%1 : la surface varie de %2 mm ; une carte des hauteurs en millimètres devrait varier de quelques mm au plus</translation>
    </message>
    <message>
        <source>%1: expected columns x_mm, y_mm, z_mm</source>
        <translation>%1 : colonnes x_mm, y_mm, z_mm attendues</translation>
    </message>
    <message>
        <source>%1:%2: x, y and z must be finite millimetres (z within +-100)</source>
        <translation>%1:%2 : x, y et z doivent être des millimètres finis (z dans ±100)</translation>
    </message>
    <message>
        <source>%1:%2: malformed probe report</source>
        <translation>%1:%2 : rapport de palpage mal formé</translation>
    </message>
    <message>
        <source>%1:%2: the probe did not touch the surface there; check the probe and the grid</source>
        <translation>%1:%2 : le palpeur n’a pas touché la surface à cet endroit ; vérifiez le palpeur et la grille</translation>
    </message>
    <message>
        <source>nothing to tattoo: the liftoff maps are empty</source>
        <translation>rien à tatouer : les cartes de liftoff sont vides</translation>
    </message>
    <message>
        <source>the design does not fit on the bed at its position; make it smaller or move it</source>
        <translation>le motif ne tient pas sur le plateau à sa position ; réduisez-le ou déplacez-le</translation>
    </message>
    <message>
        <source>the safe travel height above the highest surface point exceeds the Z travel (max_z_mm)</source>
        <translation>la hauteur de déplacement sûre au-dessus du point le plus haut de la surface dépasse la course en Z (max_z_mm)</translation>
    </message>
    <message>
        <source>the ink order must name each ink at most once</source>
        <translation>l’ordre des encres doit nommer chaque encre au plus une fois</translation>
    </message>
    <message>
        <source>ink %1, pixel (%2, %3): liftoff %4 mm is outside the machine&apos;s %5-%6 mm</source>
        <translation>encre %1, pixel (%2, %3) : le liftoff de %4 mm sort des %5–%6 mm de la machine</translation>
    </message>
    <message>
        <source>job generation cancelled</source>
        <translation>génération du travail annulée</translation>
    </message>
    <message>
        <source>longer than GRBL&apos;s 80-character line buffer</source>
        <translation>plus long que le tampon de ligne de 80 caractères de GRBL</translation>
    </message>
    <message>
        <source>a byte GRBL does not accept</source>
        <translation>un octet que GRBL n’accepte pas</translation>
    </message>
    <message>
        <source>a comment without &apos;)&apos;</source>
        <translation>un commentaire sans « ) »</translation>
    </message>
    <message>
        <source>expected a letter, found &apos;%1&apos;</source>
        <translation>lettre attendue, « %1 » trouvé</translation>
    </message>
    <message>
        <source>word %1 has no valid number</source>
        <translation>le mot %1 n’a pas de nombre valide</translation>
    </message>
    <message>
        <source>word %1 is not used by GRBL 1.1 here</source>
        <translation>le mot %1 n’est pas utilisé ici par GRBL 1.1</translation>
    </message>
    <message>
        <source>G%1 is not a GRBL 1.1 command this program may use</source>
        <translation>G%1 n’est pas une commande GRBL 1.1 que ce programme peut utiliser</translation>
    </message>
    <message>
        <source>M%1 is not expected</source>
        <translation>M%1 n’est pas attendu</translation>
    </message>
    <message>
        <source>two M words on one line</source>
        <translation>deux mots M sur une ligne</translation>
    </message>
    <message>
        <source>word %1 repeated</source>
        <translation>mot %1 répété</translation>
    </message>
    <message>
        <source>two motion commands on one line</source>
        <translation>deux commandes de mouvement sur une ligne</translation>
    </message>
    <message>
        <source>G-code line %1 &apos;%2&apos;: %3</source>
        <translation>ligne de G-code %1 « %2 » : %3</translation>
    </message>
    <message>
        <source>incremental mode is not used by Skin-Screen jobs</source>
        <translation>les travaux Skin-Screen n’utilisent pas le mode incrémental</translation>
    </message>
    <message>
        <source>probing belongs in a probe program, not a tattoo job</source>
        <translation>le palpage relève d’un programme de palpage, pas d’un travail de tatouage</translation>
    </message>
    <message>
        <source>feed above the profile&apos;s limit</source>
        <translation>avance au-dessus de la limite du profil</translation>
    </message>
    <message>
        <source>motion before G21 and G90</source>
        <translation>mouvement avant G21 et G90</translation>
    </message>
    <message>
        <source>M3 without a gun speed (S)</source>
        <translation>M3 sans vitesse du dermographe (S)</translation>
    </message>
    <message>
        <source>the first move must raise the needle (G0 Z…) alone</source>
        <translation>le premier mouvement doit lever l’aiguille (G0 Z…) seul</translation>
    </message>
    <message>
        <source>X outside the bed</source>
        <translation>X hors du plateau</translation>
    </message>
    <message>
        <source>Y outside the bed</source>
        <translation>Y hors du plateau</translation>
    </message>
    <message>
        <source>Z above the machine&apos;s travel</source>
        <translation>Z au-dessus de la course de la machine</translation>
    </message>
    <message>
        <source>travel (G0) with the gun on</source>
        <translation>déplacement (G0) dermographe en marche</translation>
    </message>
    <message>
        <source>travel below the safe height</source>
        <translation>déplacement sous la hauteur de sécurité</translation>
    </message>
    <message>
        <source>the needle would go below the minimum liftoff above the surface</source>
        <translation>l’aiguille descendrait sous le liftoff minimal au-dessus de la surface</translation>
    </message>
    <message>
        <source>with the gun on, the needle moves between the largest liftoff and the hover height</source>
        <translation>dermographe en marche, l’aiguille se déplace entre le plus grand liftoff et la hauteur de survol</translation>
    </message>
    <message>
        <source>the program ends with the gun on</source>
        <translation>le programme se termine dermographe en marche</translation>
    </message>
    <message>
        <source>a feed rate must be positive</source>
        <translation>une avance doit être positive</translation>
    </message>
    <message>
        <source>a dwell needs P seconds &gt;= 0</source>
        <translation>une temporisation requiert P secondes &gt;= 0</translation>
    </message>
    <message>
        <source>motion without G0 or G1</source>
        <translation>mouvement sans G0 ni G1</translation>
    </message>
    <message>
        <source>G1 without a feed rate</source>
        <translation>G1 sans avance</translation>
    </message>
    <message>
        <source>an incremental move from an unknown position</source>
        <translation>un mouvement incrémental depuis une position inconnue</translation>
    </message>
    <message>
        <source>internal safety check failed for ink %1: %2 (no job written; please report this)</source>
        <translation>échec du contrôle de sécurité interne pour l’encre %1 : %2 (aucun travail écrit ; merci de le signaler)</translation>
    </message>
    <message>
        <source>the design needs no ink on this skin (everything is transparent or matches the skin)</source>
        <translation>le motif ne requiert aucune encre sur cette peau (tout est transparent ou identique à la peau)</translation>
    </message>
    <message>
        <source>%1: not JSON (%2)</source>
        <translation>%1 : pas du JSON (%2)</translation>
    </message>
    <message>
        <source>%1: machine profile: a field is missing or has the wrong type (%2)</source>
        <translation>%1 : profil de machine : un champ manque ou a le mauvais type (%2)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1 : %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen machine profile (format skinscreen.machine)</source>
        <translation>%1 : pas un profil de machine Skin-Screen (format skinscreen.machine)</translation>
    </message>
    <message>
        <source>the job&apos;s own machine profile %1 than the machine profile in use (&apos;%2&apos;) allows; prepare the job again for this machine</source>
        <translation>le profil de machine propre au travail %1 que le profil de machine utilisé (« %2 ») ne le permet ; préparez à nouveau le travail pour cette machine</translation>
    </message>
    <message>
        <source>ink %1, against the machine profile in use: %2</source>
        <translation>encre %1, face au profil de machine utilisé : %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen job file</source>
        <translation>%1 : pas un fichier de travail Skin-Screen</translation>
    </message>
    <message>
        <source>%1: written by a newer Skin-Screen Studio (job version %2); update the studio</source>
        <translation>%1 : écrit par un Skin-Screen Studio plus récent (version de travail %2) ; mettez le studio à jour</translation>
    </message>
    <message>
        <source>%1: design: a machine grid of %2 x %3 pixels is empty or far larger than any bed</source>
        <translation>%1 : motif : une grille machine de %2 x %3 pixels est vide ou bien plus grande que tout plateau</translation>
    </message>
    <message>
        <source>%1: surface.height_map: z must hold nx x ny values</source>
        <translation>%1 : surface.height_map : z doit contenir nx x ny valeurs</translation>
    </message>
    <message>
        <source>%1: %2.resume_points: past the end of the G-code</source>
        <translation>%1 : %2.resume_points : au-delà de la fin du G-code</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1 : %2 : %3</translation>
    </message>
    <message>
        <source>%1: the job has no inks</source>
        <translation>%1 : le travail n’a pas d’encres</translation>
    </message>
    <message>
        <source>%1: trace.ink &apos;%2&apos; is none of the job&apos;s inks</source>
        <translation>%1 : trace.ink « %2 » n’est aucune des encres du travail</translation>
    </message>
    <message>
        <source>%1: field &apos;%2&apos; is missing or has the wrong type (%3)</source>
        <translation>%1 : le champ « %2 » manque ou a le mauvais type (%3)</translation>
    </message>
    <message>
        <source>the job&apos;s machine grid (%1 x %2) is empty or too large</source>
        <translation>la grille machine du travail (%1 x %2) est vide ou trop grande</translation>
    </message>
    <message>
        <source>ink %1, G-code line %2: %3</source>
        <translation>encre %1, ligne de G-code %2 : %3</translation>
    </message>
    <message>
        <source>a tattooing move from an unknown position</source>
        <translation>un mouvement de tatouage depuis une position inconnue</translation>
    </message>
    <message>
        <source>the needle touches the skin on a move that does not follow a machine row</source>
        <translation>l’aiguille touche la peau lors d’un mouvement qui ne suit pas une rangée de la machine</translation>
    </message>
    <message>
        <source>a tattooing move between the job&apos;s machine rows</source>
        <translation>un mouvement de tatouage entre les rangées machine du travail</translation>
    </message>
    <message>
        <source>ink order: the device has no ink &apos;%1&apos;</source>
        <translation>ordre des encres : l’appareil n’a pas d’encre « %1 »</translation>
    </message>
    <message>
        <source>the trace&apos;s mask is not on the design&apos;s machine grid</source>
        <translation>le masque de la piste n’est pas sur la grille machine du motif</translation>
    </message>
    <message>
        <source>the trace&apos;s width must be positive, its clearance and sheet resistance not negative</source>
        <translation>la largeur de la piste doit être positive, son dégagement et sa résistance surfacique non négatifs</translation>
    </message>
    <message>
        <source>the trace&apos;s ink &apos;%1&apos; is also a colour ink</source>
        <translation>l’encre « %1 » de la piste est aussi une encre de couleur</translation>
    </message>
    <message>
        <source>the trace&apos;s mask has no dark, opaque pixel: nothing to tattoo</source>
        <translation>le masque de la piste n’a aucun pixel sombre et opaque : rien à tatouer</translation>
    </message>
    <message>
        <source>job preparation cancelled</source>
        <translation>préparation du travail annulée</translation>
    </message>
    <message>
        <source>cannot write TIFF files (%1)</source>
        <translation>impossible d’écrire des fichiers TIFF (%1)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>impossible d’écrire « %1 » : %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;: %2</source>
        <translation>impossible de remplacer « %1 » : %2</translation>
    </message>
    <message>
        <source>cannot create &apos;%1&apos;: %2</source>
        <translation>impossible de créer « %1 » : %2</translation>
    </message>
    <message>
        <source>the frame&apos;s feed must be positive</source>
        <translation>l’avance du cadre doit être positive</translation>
    </message>
    <message>
        <source>the job tattoos nothing: there is no outline to frame</source>
        <translation>le travail ne tatoue rien : il n’y a pas de contour à parcourir</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2 : %3</translation>
    </message>
    <message>
        <source>BEGIN_DATA before any BEGIN_DATA_FORMAT: the file names no fields</source>
        <translation>BEGIN_DATA avant tout BEGIN_DATA_FORMAT : le fichier ne nomme aucun champ</translation>
    </message>
    <message>
        <source>expected %1 values (one per field of BEGIN_DATA_FORMAT), found %2</source>
        <translation>%1 valeurs attendues (une par champ de BEGIN_DATA_FORMAT), %2 trouvées</translation>
    </message>
    <message>
        <source>a second data block is not supported; split the file</source>
        <translation>un second bloc de données n’est pas pris en charge ; scindez le fichier</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA_FORMAT (END_DATA_FORMAT missing)</source>
        <translation>le fichier se termine dans BEGIN_DATA_FORMAT (END_DATA_FORMAT manquant)</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA (END_DATA missing): is it truncated?</source>
        <translation>le fichier se termine dans BEGIN_DATA (END_DATA manquant) : est-il tronqué ?</translation>
    </message>
    <message>
        <source>%1: not a CGATS file (no BEGIN_DATA_FORMAT block)</source>
        <translation>%1 : pas un fichier CGATS (pas de bloc BEGIN_DATA_FORMAT)</translation>
    </message>
    <message>
        <source>%1: NUMBER_OF_SETS says %2 but the data block has %3 rows: is the file truncated?</source>
        <translation>%1 : NUMBER_OF_SETS indique %2 mais le bloc de données a %3 lignes : le fichier est-il tronqué ?</translation>
    </message>
    <message>
        <source>%1:%2: %3 cells, but the header has %4</source>
        <translation>%1:%2 : %3 cellules, mais l’en-tête en a %4</translation>
    </message>
    <message>
        <source>%1: no spectral fields found (expected e.g. SPECTRAL_NM380, nm380 or SPEC_380 in BEGIN_DATA_FORMAT); export spectral data, not Lab only</source>
        <translation>%1 : aucun champ spectral trouvé (attendus p. ex. SPECTRAL_NM380, nm380 ou SPEC_380 dans BEGIN_DATA_FORMAT) ; exportez des données spectrales, pas seulement Lab</translation>
    </message>
    <message>
        <source>%1: wavelength %2 nm appears in two fields</source>
        <translation>%1 : la longueur d’onde %2 nm apparaît dans deux champs</translation>
    </message>
    <message>
        <source>%1: the data block is empty</source>
        <translation>%1 : le bloc de données est vide</translation>
    </message>
    <message>
        <source>%1: SPECTRAL_NORM &apos;%2&apos; is not a positive number</source>
        <translation>%1 : SPECTRAL_NORM « %2 » n’est pas un nombre positif</translation>
    </message>
    <message>
        <source>%1:%2: field %3: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2 : champ %3 : « %4 » n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>%1: SAMPLE_ID &apos;%2&apos; appears twice; every patch needs its own id</source>
        <translation>%1 : SAMPLE_ID « %2 » apparaît deux fois ; chaque plage requiert son propre identifiant</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5 (is the file in percent? add SPECTRAL_NORM 100)</source>
        <translation>%1 : champ %2 : la réflectance %3 sort de 0–1,5 (le fichier est-il en pourcentage ? ajoutez SPECTRAL_NORM 100)</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5</source>
        <translation>%1 : champ %2 : la réflectance %3 sort de 0–1,5</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>impossible de lire « %1 » : %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 bytes, more than the %3 allowed</source>
        <translation>« %1 » fait %2 octets, plus que les %3 autorisés</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>impossible d’ouvrir « %1 » : %2</translation>
    </message>
    <message>
        <source>error while reading &apos;%1&apos;</source>
        <translation>erreur lors de la lecture de « %1 »</translation>
    </message>
    <message>
        <source>%1: the file says it is UTF-16 but is not valid UTF-16; save it again as UTF-8 text</source>
        <translation>%1 : le fichier se dit UTF-16 mais n’est pas de l’UTF-16 valide ; enregistrez-le à nouveau en texte UTF-8</translation>
    </message>
    <message>
        <source>%1: not a text file (it holds zero bytes; UTF-16 without its byte-order mark?). Save it as UTF-8 text</source>
        <translation>%1 : pas un fichier texte (il contient des octets nuls ; de l’UTF-16 sans sa marque d’ordre des octets ?). Enregistrez-le en texte UTF-8</translation>
    </message>
    <message>
        <source>%1: the text is neither UTF-8 nor Windows-1252; save it as UTF-8</source>
        <translation>%1 : le texte n’est ni de l’UTF-8 ni du Windows-1252 ; enregistrez-le en UTF-8</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos; (disk full?)</source>
        <translation>erreur lors de l’écriture de « %1 » (disque plein ?)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a valid Photoshop file: %2. Save it again from your editor, or export a PNG or TIFF.</source>
        <translation>« %1 » n’est pas un fichier Photoshop valide : %2. Enregistrez-le à nouveau depuis votre éditeur, ou exportez un PNG ou un TIFF.</translation>
    </message>
    <message>
        <source>unknown version %1</source>
        <translation>version inconnue %1</translation>
    </message>
    <message>
        <source>%1 × %2 pixels in %3 channels</source>
        <translation>%1 × %2 pixels sur %3 canaux</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first.</source>
        <translation>« %1 » fait %2 × %3 pixels (%4 mégapixels), au-delà de la limite de %5 mégapixels. Réduisez d’abord le motif dans votre éditeur d’images.</translation>
    </message>
    <message>
        <source>it ends before its %1</source>
        <translation>il se termine avant ses %1</translation>
    </message>
    <message>
        <source>its %1 claim %2 bytes, the file has %3 left</source>
        <translation>ses %1 réclament %2 octets, il en reste %3 au fichier</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: no such file</source>
        <translation>impossible d’ouvrir « %1 » : fichier introuvable</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos; as an image%2. Is the file damaged or in an unsupported format? Supported: PNG, JPEG, TIFF, PSD, EXR, SVG.</source>
        <translation>impossible de lire « %1 » comme image%2. Le fichier est-il endommagé ou dans un format non pris en charge ? Pris en charge : PNG, JPEG, TIFF, PSD, EXR, SVG.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no pixels</source>
        <translation>« %1 » n’a aucun pixel</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first (the machine&apos;s 209 µm pixels need only 1435 × 952 for the whole bed).</source>
        <translation>« %1 » fait %2 × %3 pixels (%4 mégapixels), au-delà de la limite de %5 mégapixels. Réduisez d’abord le motif dans votre éditeur d’images (les pixels de 209 µm de la machine n’en demandent que 1435 × 952 pour tout le plateau).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a CMYK image; export the design as RGB (sRGB) and open that instead.</source>
        <translation>« %1 » est une image CMJN ; exportez le motif en RVB (sRGB) et ouvrez celui-ci.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be decoded%2; the file may be truncated or damaged.</source>
        <translation>« %1 » n’a pas pu être décodé%2 ; le fichier est peut-être tronqué ou endommagé.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be read: %2</source>
        <translation>« %1 » n’a pas pu être lu : %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: use a .png, .tif or .tiff file name</source>
        <translation>impossible d’écrire « %1 » : utilisez un nom de fichier en .png, .tif ou .tiff</translation>
    </message>
    <message>
        <source>bit depth must be 8 or 16</source>
        <translation>la profondeur doit être de 8 ou 16 bits</translation>
    </message>
    <message>
        <source>cannot write an empty image</source>
        <translation>impossible d’écrire une image vide</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>objet attendu</translation>
    </message>
    <message>
        <source>required field is missing</source>
        <translation>champ obligatoire manquant</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>chaîne attendue</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>nombre attendu</translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation>n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>expected an array of 36 numbers</source>
        <translation>tableau de 36 nombres attendu</translation>
    </message>
    <message>
        <source>expected 36 values (380–730 nm in 10 nm steps), found %1</source>
        <translation>36 valeurs attendues (380–730 nm par pas de 10 nm), %1 trouvées</translation>
    </message>
    <message>
        <source>expected a number (JSON has no NaN; use a finite value)</source>
        <translation>nombre attendu (JSON n’a pas de NaN ; utilisez une valeur finie)</translation>
    </message>
    <message>
        <source>must be a finite number ≥ 0, is %1</source>
        <translation>doit être un nombre fini ≥ 0, vaut %1</translation>
    </message>
    <message>
        <source>is %1, implausibly large</source>
        <translation>vaut %1, invraisemblablement grand</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;, expected &apos;%2&apos;</source>
        <translation>vaut « %1 », « %2 » attendu</translation>
    </message>
    <message>
        <source>must be a positive whole number</source>
        <translation>doit être un nombre entier positif</translation>
    </message>
    <message>
        <source>is %1; this build reads up to version %2. Update Skin-Screen Studio.</source>
        <translation>vaut %1 ; cette version lit jusqu’à la version %2. Mettez à jour Skin-Screen Studio.</translation>
    </message>
    <message>
        <source>grid is start %1 nm, step %2 nm, count %3; the studio needs 380–730 nm in 10 nm steps (36 bands). Resample the data first (skinscreen resamples measurement files on import).</source>
        <translation>la grille commence à %1 nm, pas de %2 nm, nombre %3 ; le studio requiert 380–730 nm par pas de 10 nm (36 bandes). Rééchantillonnez d’abord les données (skinscreen rééchantillonne les fichiers de mesure à l’import).</translation>
    </message>
    <message>
        <source>a substrate must scatter: S must be &gt; 0 at every wavelength</source>
        <translation>un support doit diffuser : S doit être &gt; 0 à chaque longueur d’onde</translation>
    </message>
    <message>
        <source>%1: not valid JSON (byte %2): %3</source>
        <translation>%1 : JSON non valide (octet %2) : %3</translation>
    </message>
    <message>
        <source>%1: not valid JSON: %2</source>
        <translation>%1 : JSON non valide : %2</translation>
    </message>
    <message>
        <source>needs 0 &lt; min &lt; max</source>
        <translation>requiert 0 &lt; min &lt; max</translation>
    </message>
    <message>
        <source>expected a non-empty array of inks</source>
        <translation>tableau d’encres non vide attendu</translation>
    </message>
    <message>
        <source>has %1 inks; at most %2 are supported</source>
        <translation>a %1 encres ; au plus %2 sont prises en charge</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;; only &apos;linear-clamped&apos; is known</source>
        <translation>vaut « %1 » ; seul « linear-clamped » est connu</translation>
    </message>
    <message>
        <source>must be negative (a deeper needle deposits more ink)</source>
        <translation>doit être négatif (une aiguille plus profonde dépose plus d’encre)</translation>
    </message>
    <message>
        <source>must be in (0, 1]</source>
        <translation>doit être dans (0, 1]</translation>
    </message>
    <message>
        <source>ink id &apos;%1&apos; is used twice</source>
        <translation>l’identifiant d’encre « %1 » est utilisé deux fois</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has no inks; it needs at least one</source>
        <translation>l’appareil « %1 » n’a pas d’encres ; il lui en faut au moins une</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has %2 inks; at most %3 are supported</source>
        <translation>l’appareil « %1 » a %2 encres ; au plus %3 sont prises en charge</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</source>
        <translation>les limites de liftoff doivent vérifier 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: slope_per_mm must be a negative number (deeper needle, more ink)</source>
        <translation>modèle de liftoff de l’encre « %1 » : slope_per_mm doit être un nombre négatif (aiguille plus profonde, plus d’encre)</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: max_concentration must be in (0, 1]</source>
        <translation>modèle de liftoff de l’encre « %1 » : max_concentration doit être dans (0, 1]</translation>
    </message>
    <message>
        <source>base substrate S must be positive; it is %1 at %2 nm</source>
        <translation>S du support de base doit être positif ; il vaut %1 à %2 nm</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;: not a library id and no such file. Library ids: %2</source>
        <translation>support inconnu « %1 » : ni un identifiant de bibliothèque ni un fichier existant. Identifiants de bibliothèque : %2</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse grid must have 9 to 65 points per axis, not %1</source>
        <translation>la grille inverse du profil ICC doit avoir de 9 à 65 points par axe, pas %1</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s forward grid must have 2 to 255 points per ink, not %1</source>
        <translation>la grille directe du profil ICC doit avoir de 2 à 255 points par encre, pas %1</translation>
    </message>
    <message>
        <source>an ICC forward table of %1 points for %2 inks is too large (at most 4 million nodes)</source>
        <translation>une table ICC directe de %1 points pour %2 encres est trop grande (au plus 4 millions de nœuds)</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse tables are not all evaluated</source>
        <translation>les tables inverses du profil ICC ne sont pas toutes évaluées</translation>
    </message>
    <message>
        <source>LittleCMS could not start</source>
        <translation>LittleCMS n’a pas pu démarrer</translation>
    </message>
    <message>
        <source>cannot build the ICC profile (%1)%2</source>
        <translation>impossible de construire le profil ICC (%1)%2</translation>
    </message>
    <message>
        <source>no profile</source>
        <translation>aucun profil</translation>
    </message>
    <message>
        <source>text tags</source>
        <translation>balises de texte</translation>
    </message>
    <message>
        <source>media white</source>
        <translation>blanc du support</translation>
    </message>
    <message>
        <source>chromatic adaptation</source>
        <translation>adaptation chromatique</translation>
    </message>
    <message>
        <source>tables</source>
        <translation>tables</translation>
    </message>
    <message>
        <source>writing the tables</source>
        <translation>écriture des tables</translation>
    </message>
    <message>
        <source>colorant table</source>
        <translation>table des colorants</translation>
    </message>
    <message>
        <source>profile ID</source>
        <translation>identifiant du profil</translation>
    </message>
    <message>
        <source>size</source>
        <translation>taille</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>enregistrement</translation>
    </message>
    <message>
        <source>the ICC profile was cancelled</source>
        <translation>le profil ICC a été annulé</translation>
    </message>
    <message>
        <source>LUT size must be between 2 and 129, is %1</source>
        <translation>la taille de la LUT doit être comprise entre 2 et 129, elle vaut %1</translation>
    </message>
    <message>
        <source>LUT bake cancelled</source>
        <translation>calcul de la LUT annulé</translation>
    </message>
    <message>
        <source>base64 data holds a character that is not base64</source>
        <translation>les données base64 contiennent un caractère qui n’est pas du base64</translation>
    </message>
    <message>
        <source>base64 data is truncated</source>
        <translation>les données base64 sont tronquées</translation>
    </message>
    <message>
        <source>%1: larger than any project the studio writes</source>
        <translation>%1 : plus grand que tout projet que le studio écrit</translation>
    </message>
    <message>
        <source>not a project: the JSON is malformed or truncated (%1)</source>
        <translation>pas un projet : le JSON est mal formé ou tronqué (%1)</translation>
    </message>
    <message>
        <source>not a Skin-Screen project (format skinscreen.project)</source>
        <translation>pas un projet Skin-Screen (format skinscreen.project)</translation>
    </message>
    <message>
        <source>the project has no version</source>
        <translation>le projet n’a pas de version</translation>
    </message>
    <message>
        <source>%1: the project was written by a newer Skin-Screen Studio (format version %2); update the studio to open it</source>
        <translation>%1 : le projet a été écrit par un Skin-Screen Studio plus récent (version de format %2) ; mettez le studio à jour pour l’ouvrir</translation>
    </message>
    <message>
        <source>version %1 is not a project version</source>
        <translation>la version %1 n’est pas une version de projet</translation>
    </message>
    <message>
        <source>design.storage must be sample, embedded or linked</source>
        <translation>design.storage doit valoir sample, embedded ou linked</translation>
    </message>
    <message>
        <source>design.sha1 is not a SHA-1 in hex</source>
        <translation>design.sha1 n’est pas un SHA-1 en hexadécimal</translation>
    </message>
    <message>
        <source>design.data_base64: %1</source>
        <translation>design.data_base64 : %1</translation>
    </message>
    <message>
        <source>the embedded design is damaged (its SHA-1 is not the one recorded)</source>
        <translation>le motif incorporé est endommagé (son SHA-1 n’est pas celui enregistré)</translation>
    </message>
    <message>
        <source>strategy &apos;%1&apos; is not one the studio knows</source>
        <translation>le studio ne connaît pas la stratégie « %1 »</translation>
    </message>
    <message>
        <source>colour_edits[%1]: from and to must be colours like &quot;#ffd500&quot;</source>
        <translation>colour_edits[%1] : from et to doivent être des couleurs comme &quot;#ffd500&quot;</translation>
    </message>
    <message>
        <source>coverup.old_kind must be image, job or photo</source>
        <translation>coverup.old_kind doit valoir image, job ou photo</translation>
    </message>
    <message>
        <source>the embedded old tattoo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>l’ancien tatouage incorporé est endommagé (son SHA-1 n’est pas celui enregistré)</translation>
    </message>
    <message>
        <source>coverup: the offset must be finite and the scale a positive number</source>
        <translation>coverup : le décalage doit être fini et l’échelle un nombre positif</translation>
    </message>
    <message>
        <source>coverup.opacity must be from 0 to 1</source>
        <translation>coverup.opacity doit être compris entre 0 et 1</translation>
    </message>
    <message>
        <source>a member is missing or has the wrong type (%1)</source>
        <translation>un membre manque ou a le mauvais type (%1)</translation>
    </message>
    <message>
        <source>coverup.old_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>coverup.old_substrate « %1 » n’est ni dans la bibliothèque ni dans le projet</translation>
    </message>
    <message>
        <source>lut_size must be 33 or 65, is %1</source>
        <translation>lut_size doit valoir 33 ou 65, il vaut %1</translation>
    </message>
    <message>
        <source>placement: the width must be a positive number of mm and x, y finite</source>
        <translation>placement : la largeur doit être un nombre positif de mm et x, y finis</translation>
    </message>
    <message>
        <source>the skin &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>la peau « %1 » n’est ni dans la bibliothèque ni dans le projet</translation>
    </message>
    <message>
        <source>the project uses the bundled sample design</source>
        <translation>le projet utilise le motif d’exemple fourni</translation>
    </message>
    <message>
        <source>the linked design &apos;%1&apos; is missing: it was at %2. Put it back, or open the design and save the project again</source>
        <translation>le motif lié « %1 » est introuvable : il se trouvait dans %2. Remettez-le en place, ou ouvrez le motif et enregistrez à nouveau le projet</translation>
    </message>
    <message>
        <source>maxKeys must be 1-12</source>
        <translation>maxKeys doit être compris entre 1 et 12</translation>
    </message>
    <message>
        <source>the number of key colours must be 1-12 (or 0: automatic)</source>
        <translation>le nombre de couleurs clés doit être compris entre 1 et 12 (ou 0 : automatique)</translation>
    </message>
    <message>
        <source>subdivisions must be 2-40</source>
        <translation>subdivisions doit être compris entre 2 et 40</translation>
    </message>
    <message>
        <source>the design is fully transparent: there is no colour to recolour</source>
        <translation>le motif est entièrement transparent : aucune couleur à recolorer</translation>
    </message>
    <message>
        <source>too many sail colours</source>
        <translation>trop de couleurs de voile</translation>
    </message>
    <message>
        <source>no design</source>
        <translation>aucun motif</translation>
    </message>
    <message>
        <source>key %1 does not exist (the design has %2 key colours, 0-%3)</source>
        <translation>la couleur clé %1 n’existe pas (le motif a %2 couleurs clés, 0–%3)</translation>
    </message>
    <message>
        <source>one report and one drawn colour per key are needed</source>
        <translation>un rapport et une couleur dessinée par couleur clé sont requis</translation>
    </message>
    <message>
        <source>proposals must be 1-50 and the thresholds finite, non-negative ΔE00</source>
        <translation>les propositions doivent être 1 à 50 et les seuils des ΔE00 finis et non négatifs</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is %1 ΔE00 from it (the farthest is %2): lower --t-skin</source>
        <translation>aucune couleur que les encres produisent sur cette peau n’est à %1 ΔE00 d’elle (la plus éloignée : %2) : abaissez --t-skin</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour looks like another key of the design (under %3 ΔE00 apart): lower --t-skin or --t-old</source>
        <translation>toute couleur que les encres produisent sur cette peau et qui est à %1 ΔE00 d’elle et à %2 ΔE00 de l’ancienne couleur ressemble à une autre couleur clé du motif (à moins de %3 ΔE00) : abaissez --t-skin ou --t-old</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is both %1 ΔE00 from it and %2 ΔE00 from the old colour: lower --t-old or --t-skin</source>
        <translation>aucune couleur que les encres produisent sur cette peau n’est à la fois à %1 ΔE00 d’elle et à %2 ΔE00 de l’ancienne couleur : abaissez --t-old ou --t-skin</translation>
    </message>
    <message>
        <source>maxIterations must be at least 1</source>
        <translation>maxIterations doit valoir au moins 1</translation>
    </message>
    <message>
        <source>costTolerance must be positive</source>
        <translation>costTolerance doit être positif</translation>
    </message>
    <message>
        <source>inkRegularisation must be a finite number ≥ 0</source>
        <translation>inkRegularisation doit être un nombre fini ≥ 0</translation>
    </message>
    <message>
        <source>warmStartLevels must be at least 2</source>
        <translation>warmStartLevels doit valoir au moins 2</translation>
    </message>
    <message>
        <source>the picked area lies outside the photo</source>
        <translation>la zone choisie est hors de la photo</translation>
    </message>
    <message>
        <source>the picked area of the photo is transparent; pick bare skin</source>
        <translation>la zone choisie de la photo est transparente ; choisissez de la peau nue</translation>
    </message>
    <message>
        <source>the picked skin colour is not an sRGB colour (0-1)</source>
        <translation>la couleur de peau choisie n’est pas une couleur sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; click a white or grey card in the photo</source>
        <translation>la référence de blanc est noire ; cliquez sur une carte blanche ou grise dans la photo</translation>
    </message>
    <message>
        <source>the picked skin is black in the photo (under-exposed?); pick a lit area</source>
        <translation>la peau choisie est noire sur la photo (sous-exposée ?) ; choisissez une zone éclairée</translation>
    </message>
    <message>
        <source>the white reference is not an sRGB colour (0-1)</source>
        <translation>la référence de blanc n’est pas une couleur sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; pick a white or grey card in the photo</source>
        <translation>la référence de blanc est noire ; choisissez une carte blanche ou grise dans la photo</translation>
    </message>
    <message>
        <source>the photo is empty</source>
        <translation>la photo est vide</translation>
    </message>
    <message>
        <source>the replication was cancelled</source>
        <translation>la réplication a été annulée</translation>
    </message>
    <message>
        <source>spectrum has %1 wavelengths but %2 values</source>
        <translation>le spectre a %1 longueurs d’onde mais %2 valeurs</translation>
    </message>
    <message>
        <source>a spectrum needs at least 2 samples, got %1</source>
        <translation>un spectre requiert au moins 2 échantillons, il en a %1</translation>
    </message>
    <message>
        <source>spectrum sample %1 (%2 nm) is not a finite number</source>
        <translation>l’échantillon %1 du spectre (%2 nm) n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>spectrum wavelengths must increase; %1 nm follows %2 nm</source>
        <translation>les longueurs d’onde d’un spectre doivent croître ; %1 nm suit %2 nm</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is not a finite number</source>
        <translation>%1 : la valeur à %2 nm n’est pas un nombre fini</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, below %4</source>
        <translation>%1 : la valeur à %2 nm vaut %3, sous %4</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, above %4</source>
        <translation>%1 : la valeur à %2 nm vaut %3, au-dessus de %4</translation>
    </message>
    <message>
        <source>ALARM:%1 during the dry run: %2</source>
        <translation>ALARM:%1 pendant la marche à vide : %2</translation>
    </message>
    <message>
        <source>the controller reset during the dry run</source>
        <translation>le contrôleur s’est réinitialisé pendant la marche à vide</translation>
    </message>
    <message>
        <source>the controller did not enter check mode ($C): error:%1 %2 (it must be Idle)</source>
        <translation>le contrôleur n’est pas passé en mode vérification ($C) : error:%1 %2 (il doit être Idle)</translation>
    </message>
    <message>
        <source>an unexpected reply during the dry run</source>
        <translation>une réponse inattendue pendant la marche à vide</translation>
    </message>
    <message>
        <source>the controller acknowledged a line that was never sent (garbage on the line, or another sender?)</source>
        <translation>le contrôleur a acquitté une ligne jamais envoyée (parasites sur la ligne, ou un autre émetteur ?)</translation>
    </message>
    <message>
        <source>GRBL refused resume line %1: error:%2 (%3)</source>
        <translation>GRBL a refusé la ligne de reprise %1 : error:%2 (%3)</translation>
    </message>
    <message>
        <source>GRBL refused line %1 &apos;%2&apos;: error:%3 (%4)</source>
        <translation>GRBL a refusé la ligne %1 « %2 » : error:%3 (%4)</translation>
    </message>
    <message>
        <source>ALARM:%1 (%2)</source>
        <translation>ALARM:%1 (%2)</translation>
    </message>
    <message>
        <source>the controller reset itself (start-up banner mid-job): power, cable or an emergency stop?</source>
        <translation>le contrôleur s’est réinitialisé de lui-même (message de démarrage en plein travail) : alimentation, câble ou arrêt d’urgence ?</translation>
    </message>
    <message>
        <source>the controller reports Run but the needle has not moved for %1 s (a stalled motor or driver?)</source>
        <translation>le contrôleur indique Run mais l’aiguille n’a pas bougé depuis %1 s (un moteur ou un driver bloqué ?)</translation>
    </message>
    <message>
        <source>the controller is in alarm</source>
        <translation>le contrôleur est en alarme</translation>
    </message>
    <message>
        <source>unreadable reply from the controller (&apos;%1&apos;): the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>réponse illisible du contrôleur (« %1 ») : la liaison série est brouillée (câble, débit en bauds, un autre programme sur le port ?)</translation>
    </message>
    <message>
        <source>Eq. 4 fit, start %1 of %2</source>
        <translation>ajustement de l’éq. 4, départ %1 sur %2</translation>
    </message>
    <message>
        <source>Eq. 4 fit done</source>
        <translation>ajustement de l’éq. 4 terminé</translation>
    </message>
    <message>
        <source>cross-validation fold %1 of %2: %3</source>
        <translation>validation croisée, bloc %1 sur %2 : %3</translation>
    </message>
    <message>
        <source>Eq. 5: concentration per ramp patch</source>
        <translation>éq. 5 : concentration par plage de rampe</translation>
    </message>
    <message>
        <source>calibration done</source>
        <translation>étalonnage terminé</translation>
    </message>
    <message>
        <source>the targets on the skin with the present inks</source>
        <translation>les cibles sur la peau avec les encres actuelles</translation>
    </message>
    <message>
        <source>every target is already reproduced within %1 ΔE00 on this skin (mean %2): a new ink has nothing to gain</source>
        <translation>chaque cible est déjà reproduite à %1 ΔE00 près sur cette peau (moyenne %2) : une nouvelle encre n’a rien à apporter</translation>
    </message>
    <message>
        <source>nothing to gain</source>
        <translation>rien à apporter</translation>
    </message>
    <message>
        <source>the gamut with the new ink</source>
        <translation>le gamut avec la nouvelle encre</translation>
    </message>
    <message>
        <source>the scattering bound S ≤ %1 is reached: lifting it may help more</source>
        <translation>la borne de diffusion S ≤ %1 est atteinte : la relever aiderait peut-être davantage</translation>
    </message>
    <message>
        <source>done</source>
        <translation>terminé</translation>
    </message>
    <message>
        <source>invisible: %1 ΔE00 from the bare skin (under %2)</source>
        <translation>invisible : à %1 ΔE00 de la peau nue (moins de %2)</translation>
    </message>
    <message>
        <source>shifted: the skin moves it %1 ΔE00 (over %2)</source>
        <translation>décalée : la peau la déplace de %1 ΔE00 (plus de %2)</translation>
    </message>
    <message>
        <source>merges with key %1: %2 ΔE00 apart (under %3)</source>
        <translation>se confond avec la couleur clé %1 : à %2 ΔE00 (moins de %3)</translation>
    </message>
    <message>
        <source>the controller did not report its %1 travel ($%2); only the machine profile limits the job</source>
        <translation>le contrôleur n’a pas signalé sa course en %1 ($%2) ; seul le profil de machine limite le travail</translation>
    </message>
    <message>
        <source>the job moves %1 to %2 mm (machine position), beyond the controller&apos;s %3 mm travel ($%4); check the machine profile and the work zero</source>
        <translation>le travail déplace %1 jusqu’à %2 mm (position machine), au-delà de la course de %3 mm du contrôleur ($%4) ; vérifiez le profil de machine et le zéro pièce</translation>
    </message>
    <message>
        <source>the controller did not report soft limits ($20)</source>
        <translation>le contrôleur n’a pas signalé les limites logicielles ($20)</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel; the studio checked the job&apos;s extent against $130-$132</source>
        <translation>les limites logicielles sont désactivées ($20=0) : le contrôleur n’arrêtera pas un mouvement hors de sa course ; le studio a vérifié l’étendue du travail par rapport à $130–$132</translation>
    </message>
    <message>
        <source>the controller did not report $%1</source>
        <translation>le contrôleur n’a pas signalé $%1</translation>
    </message>
    <message>
        <source>the junction deviation $11=%1 mm is below the %2 mm the time estimate assumed: corners are slower, the job takes longer</source>
        <translation>la déviation de jonction $11=%1 mm est inférieure aux %2 mm supposés par l’estimation de durée : les angles sont plus lents, le travail dure plus longtemps</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel</source>
        <translation>les limites logicielles sont désactivées ($20=0) : le contrôleur n’arrêtera pas un mouvement hors de sa course</translation>
    </message>
    <message>
        <source>$30=%1 is below the gun&apos;s S%2: GRBL clamps the S word and the gun runs slower than calibrated</source>
        <translation>$30=%1 est inférieur au S%2 du dermographe : GRBL plafonne le mot S et le dermographe tourne moins vite qu’étalonné</translation>
    </message>
    <message>
        <source>laser mode is on ($32=1): GRBL switches the spindle output (the gun) by the motion; turn it off</source>
        <translation>le mode laser est activé ($32=1) : GRBL commute la sortie de broche (le dermographe) selon le mouvement ; désactivez-le</translation>
    </message>
    <message>
        <source>%1 %2=%3 steps/mm gives %4 mm steps, coarser than the %5 mm the job was planned for: positions are rounded</source>
        <translation>%1 %2=%3 pas/mm donne des pas de %4 mm, plus grossiers que les %5 mm pour lesquels le travail a été planifié : les positions sont arrondies</translation>
    </message>
    <message>
        <source>the %1 max rate %2=%3 mm/min is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>la vitesse maximale en %1 %2=%3 mm/min est inférieure aux %4 supposés par l’estimation de durée : le travail dure plus longtemps</translation>
    </message>
    <message>
        <source>the %1 acceleration %2=%3 mm/s2 is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>l’accélération en %1 %2=%3 mm/s2 est inférieure aux %4 supposés par l’estimation de durée : le travail dure plus longtemps</translation>
    </message>
    <message>
        <source>the %1 travel %2=%3 mm is shorter than the profile&apos;s %4 mm: a job near the bed&apos;s far edge is refused</source>
        <translation>la course en %1 %2=%3 mm est plus courte que les %4 mm du profil : un travail près du bord éloigné du plateau est refusé</translation>
    </message>
    <message>
        <source>this is not an ICC profile LittleCMS can read; the monitor stays sRGB</source>
        <translation>ce n’est pas un profil ICC que LittleCMS sait lire ; l’écran reste en sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not an RGB profile, so it cannot describe a monitor; the monitor stays sRGB</source>
        <translation>le profil ICC « %1 » n’est pas un profil RVB et ne peut donc pas décrire un écran ; l’écran reste en sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not a display profile; choose the monitor&apos;s profile (the monitor stays sRGB)</source>
        <translation>le profil ICC « %1 » n’est pas un profil d’écran ; choisissez le profil de l’écran (l’écran reste en sRGB)</translation>
    </message>
    <message>
        <source>LittleCMS cannot convert sRGB to the ICC profile &apos;%1&apos;; the monitor stays sRGB</source>
        <translation>LittleCMS ne peut pas convertir le sRGB vers le profil ICC « %1 » ; l’écran reste en sRGB</translation>
    </message>
    <message>
        <source>cannot open the OpenColorIO config &apos;%1&apos;: no such file</source>
        <translation>impossible d’ouvrir la configuration OpenColorIO « %1 » : fichier introuvable</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has neither an sRGB colour space (named sRGB, sRGB - Texture or srgb_tx) nor the aces_interchange role, so designs cannot be brought to the studio&apos;s sRGB through it; add one of them to the config</source>
        <translation>la configuration OpenColorIO « %1 » n’a ni espace colorimétrique sRGB (nommé sRGB, sRGB - Texture ou srgb_tx) ni le rôle aces_interchange : elle ne peut donc pas amener les motifs au sRGB du studio ; ajoutez l’un des deux à la configuration</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; cannot be used: %2</source>
        <translation>la configuration OpenColorIO « %1 » est inutilisable : %2</translation>
    </message>
    <message>
        <source>the OCIO environment variable is not set</source>
        <translation>la variable d’environnement OCIO n’est pas définie</translation>
    </message>
    <message>
        <source>the built-in OpenColorIO config has no colour space &apos;%1&apos; (it has sRGB, Linear Rec.709, Display P3, ACEScg and ACES2065-1)</source>
        <translation>la configuration OpenColorIO intégrée n’a pas d’espace colorimétrique « %1 » (elle a sRGB, Linear Rec.709, Display P3, ACEScg et ACES2065-1)</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has no colour space &apos;%2&apos;</source>
        <translation>la configuration OpenColorIO « %1 » n’a pas d’espace colorimétrique « %2 »</translation>
    </message>
    <message>
        <source>OpenColorIO cannot convert &apos;%1&apos; to sRGB: %2</source>
        <translation>OpenColorIO ne peut pas convertir « %1 » en sRGB : %2</translation>
    </message>
    <message>
        <source>there is no baked soft-proof table to export yet</source>
        <translation>il n’y a pas encore de table d’épreuvage calculée à exporter</translation>
    </message>
    <message>
        <source>cannot create the folder &apos;%1&apos;</source>
        <translation>impossible de créer le dossier « %1 »</translation>
    </message>
    <message>
        <source>cannot make the OpenColorIO config: %1</source>
        <translation>impossible de créer la configuration OpenColorIO : %1</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; does not validate: %2</source>
        <translation>la configuration OpenColorIO « %1 » ne passe pas la validation : %2</translation>
    </message>
    <message>
        <source>design.input_colour_space is empty (leave it out for automatic)</source>
        <translation>design.input_colour_space est vide (omettez-le pour automatique)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for an ICC profile</source>
        <translation>« %1 » est trop grand pour un profil ICC</translation>
    </message>
    <message>
        <source>cannot open the monitor profile &apos;%1&apos;: %2</source>
        <translation>impossible d’ouvrir le profil d’écran « %1 » : %2</translation>
    </message>
    <message>
        <source>the job finished at %1: its checkpoint is spent, and resuming would tattoo it again</source>
        <translation>le travail s’est terminé le %1 : son point de reprise est consommé, et reprendre le tatouerait une seconde fois</translation>
    </message>
    <message>
        <source>a run from this checkpoint started at %1 and did not stop cleanly, so where the needle got to is unknown: see the job&apos;s log, and prepare what is left as a new job</source>
        <translation>une exécution depuis ce point de reprise a commencé le %1 et ne s’est pas arrêtée proprement : on ne sait pas jusqu’où l’aiguille est allée ; consultez le journal du travail et préparez ce qui reste comme un nouveau travail</translation>
    </message>
    <message>
        <source>the checkpoint belongs to another job</source>
        <translation>le point de reprise appartient à un autre travail</translation>
    </message>
    <message>
        <source>the checkpoint names ink %1, but the job has %2</source>
        <translation>le point de reprise indique l’encre %1, mais le travail en a %2</translation>
    </message>
    <message>
        <source>the checkpoint is past the end of ink %1 (%2 lines)</source>
        <translation>le point de reprise est au-delà de la fin de l’encre %1 (%2 lignes)</translation>
    </message>
    <message>
        <source>the job stopped on another controller (%1; this one is %2): its work coordinates are not this machine&apos;s</source>
        <translation>le travail s’est arrêté sur un autre contrôleur (%1 ; celui-ci est %2) : ses coordonnées de travail ne sont pas celles de cette machine</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s version must be 2 or 4, not %1</source>
        <translation>la version du profil ICC doit être 2 ou 4, pas %1</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour is greyer than C*ab %3 (%4 % of the most colourful one): lower --t-skin or --t-old</source>
        <translation>toute couleur que les encres donnent sur cette peau à %1 ΔE00 d’elle et à %2 ΔE00 de l’ancienne couleur est plus grise que C*ab %3 (%4 % de la plus colorée) : abaissez --t-skin ou --t-old</translation>
    </message>
    <message>
        <source>a cover-up job tattoos the plan&apos;s added colour ink: functional inks and traces are jobs of their own</source>
        <translation>une tâche de recouvrement tatoue l’encre de couleur ajoutée par le plan : les encres fonctionnelles et les pistes sont des tâches à part</translation>
    </message>
    <message>
        <source>the preview was cancelled</source>
        <translation>l’aperçu a été annulé</translation>
    </message>
    <message>
        <source>no writer for &apos;%1&apos;</source>
        <translation>aucun module d’écriture pour « %1 »</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos;: %2</source>
        <translation>erreur lors de l’écriture de « %1 » : %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;</source>
        <translation>impossible de remplacer « %1 »</translation>
    </message>
    <message>
        <source>Resampling to the machine grid</source>
        <translation>Rééchantillonnage sur la grille de la machine</translation>
    </message>
    <message>
        <source>Baking the separation for this skin</source>
        <translation>Calcul de la séparation pour cette peau</translation>
    </message>
    <message>
        <source>Turning colours into liftoffs</source>
        <translation>Conversion des couleurs en liftoffs</translation>
    </message>
    <message>
        <source>Planning toolpaths and writing G-code</source>
        <translation>Planification des trajectoires et écriture du G-code</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Terminé</translation>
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
        <translation>Déconnecté.</translation>
    </message>
    <message>
        <source>Unreadable bytes from the controller: the serial line is garbled.</source>
        <translation>Octets illisibles du contrôleur : la liaison série est brouillée.</translation>
    </message>
    <message>
        <source>%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>%1 octets illisibles du contrôleur : la liaison série est brouillée (câble, débit en bauds, un autre programme sur le port ?)</translation>
    </message>
    <message>
        <source>No answer from the controller on %1 (attempt %2 of %3); resetting it again.</source>
        <translation>Aucune réponse du contrôleur sur %1 (tentative %2 sur %3) ; nouvelle réinitialisation.</translation>
    </message>
    <message>
        <source>No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.</source>
        <translation>Aucun contrôleur GRBL n’a répondu sur %1 (pas de message de démarrage) ; vérifiez le port et le débit en bauds.</translation>
    </message>
    <message>
        <source>The controller sent nothing for %1 s.</source>
        <translation>Le contrôleur n’a rien envoyé pendant %1 s.</translation>
    </message>
    <message>
        <source>the port was closed during the job</source>
        <translation>le port a été fermé pendant le travail</translation>
    </message>
    <message>
        <source>The port was closed during the job.</source>
        <translation>Le port a été fermé pendant le travail.</translation>
    </message>
    <message>
        <source>The port was closed during the dry run.</source>
        <translation>Le port a été fermé pendant la marche à vide.</translation>
    </message>
    <message>
        <source>ALARM:%1 — %2</source>
        <translation>ALARM:%1 — %2</translation>
    </message>
    <message>
        <source>The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) before a job, after checking that nothing is in the way.</source>
        <translation>Le contrôleur est bloqué en état d’alarme : faites une prise d’origine (Home, $H) ou déverrouillez-le (Unlock, $X) avant un travail, après avoir vérifié que rien ne gêne.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is on ($C): it parses lines without moving.</source>
        <translation>Le mode de vérification du contrôleur est activé ($C) : il analyse les lignes sans bouger.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is off: it moves again (GRBL resets itself as it leaves it).</source>
        <translation>Le mode de vérification du contrôleur est désactivé : il bouge de nouveau (GRBL se réinitialise en le quittant).</translation>
    </message>
    <message>
        <source>The controller refused %1: error:%2 — %3</source>
        <translation>Le contrôleur a refusé %1 : error:%2 — %3</translation>
    </message>
    <message>
        <source>Written: %1</source>
        <translation>Écrit : %1</translation>
    </message>
    <message>
        <source>error:%1 — %2</source>
        <translation>error:%1 — %2</translation>
    </message>
    <message>
        <source>The controller reports its status every %1 s, not every %2 s as asked; positions and stall detection allow for it.</source>
        <translation>Le contrôleur signale son état toutes les %1 s, et non toutes les %2 s comme demandé ; les positions et la détection de blocage en tiennent compte.</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>Le travail n’a pas démarré : %1</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Remarque : %1</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Connectez d’abord la machine.</translation>
    </message>
    <message>
        <source>A job is already running.</source>
        <translation>Un travail est déjà en cours.</translation>
    </message>
    <message>
        <source>No frame: %1</source>
        <translation>Pas de cadre : %1</translation>
    </message>
    <message>
        <source>No air run: %1</source>
        <translation>Pas de passage à vide : %1</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle to start (unlock or home it).</source>
        <translation>La machine est %1 ; elle doit être Idle pour démarrer (déverrouillez-la ou faites une prise d’origine).</translation>
    </message>
    <message>
        <source>The job was not started: the checkpoint beside it cannot be written (%1).</source>
        <translation>Le travail n’a pas démarré : le point de reprise à côté de lui ne peut pas être écrit (%1).</translation>
    </message>
    <message>
        <source>Connect to an idle machine to resume.</source>
        <translation>Connectez une machine Idle pour reprendre.</translation>
    </message>
    <message>
        <source>Not resumed: %1. Nothing was sent.</source>
        <translation>Non repris : %1. Rien n’a été envoyé.</translation>
    </message>
    <message>
        <source>Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.</source>
        <translation>Non repris : le point de reprise ne peut pas être marqué comme utilisé (%1). Rien n’a été envoyé.</translation>
    </message>
    <message>
        <source>Resuming %1 at line %2 of %3. Re-apply the ink if the gun was cleaned or changed. %4</source>
        <translation>Reprise de %1 à la ligne %2 sur %3. Remettez l’encre si la machine a été nettoyée ou changée. %4</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle for a dry run (unlock or home it).</source>
        <translation>La machine est %1 ; elle doit être Idle pour une marche à vide (déverrouillez-la ou faites une prise d’origine).</translation>
    </message>
    <message>
        <source>ink %1, line %2 &apos;%3&apos;: error:%4 — %5</source>
        <translation>encre %1, ligne %2 « %3 » : error:%4 — %5</translation>
    </message>
    <message>
        <source>Not now: a job is running or the machine is not connected.</source>
        <translation>Pas maintenant : un travail est en cours ou la machine n’est pas connectée.</translation>
    </message>
    <message>
        <source>Not now: a job is running, settings are being written, or the machine is not connected.</source>
        <translation>Pas maintenant : une tâche est en cours, des réglages sont en cours d’écriture, ou la machine n’est pas connectée.</translation>
    </message>
    <message>
        <source>Not a setting: &apos;%1&apos; (expected $N=value)</source>
        <translation>Pas un réglage : « %1 » ($N=valeur attendu)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>arrêté par l’opérateur</translation>
    </message>
    <message>
        <source>Stopped by the operator.</source>
        <translation>Arrêté par l’opérateur.</translation>
    </message>
    <message>
        <source>Emergency stop.</source>
        <translation>Arrêt d’urgence.</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>arrêt d’urgence</translation>
    </message>
    <message>
        <source>Cannot save the checkpoint: %1</source>
        <translation>Impossible d’enregistrer le point de reprise : %1</translation>
    </message>
    <message>
        <source>The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete it, so that nobody resumes the finished job.</source>
        <translation>Le travail est terminé, mais son point de reprise %1 ne peut pas être marqué comme consommé (%2) : supprimez-le, pour que personne ne reprenne le travail terminé.</translation>
    </message>
    <message>
        <source>The serial port failed: %1</source>
        <translation>Le port série a échoué : %1</translation>
    </message>
    <message>
        <source>the embedded try-on photo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>la photo d&apos;essayage intégrée est endommagée (son SHA-1 n&apos;est pas celui enregistré)</translation>
    </message>
    <message>
        <source>try_on.placement.corners_px must hold four [x, y] points</source>
        <translation>try_on.placement.corners_px doit contenir quatre points [x, y]</translation>
    </message>
    <message>
        <source>try_on.placement.bend_axis must be height or width</source>
        <translation>try_on.placement.bend_axis doit valoir height ou width</translation>
    </message>
    <message>
        <source>try_on.placement.ruler needs two different ends and a positive length</source>
        <translation>try_on.placement.ruler demande deux extrémités différentes et une longueur positive</translation>
    </message>
    <message>
        <source>try_on.placement: the corners must be finite and the sizes 0 or positive</source>
        <translation>try_on.placement : les coins doivent être finis et les tailles nulles ou positives</translation>
    </message>
    <message>
        <source>black</source>
        <translation>noir</translation>
    </message>
    <message>
        <source>white</source>
        <translation>blanc</translation>
    </message>
    <message>
        <source>dark grey</source>
        <translation>gris foncé</translation>
    </message>
    <message>
        <source>grey</source>
        <translation>gris</translation>
    </message>
    <message>
        <source>pink</source>
        <translation>rose</translation>
    </message>
    <message>
        <source>dark red</source>
        <translation>rouge foncé</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rouge</translation>
    </message>
    <message>
        <source>brown</source>
        <translation>brun</translation>
    </message>
    <message>
        <source>orange</source>
        <translation>orange</translation>
    </message>
    <message>
        <source>olive</source>
        <translation>olive</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>jaune</translation>
    </message>
    <message>
        <source>yellow-green</source>
        <translation>vert-jaune</translation>
    </message>
    <message>
        <source>dark green</source>
        <translation>vert foncé</translation>
    </message>
    <message>
        <source>green</source>
        <translation>vert</translation>
    </message>
    <message>
        <source>turquoise</source>
        <translation>turquoise</translation>
    </message>
    <message>
        <source>dark blue</source>
        <translation>bleu foncé</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>bleu</translation>
    </message>
    <message>
        <source>violet</source>
        <translation>violet</translation>
    </message>
    <message>
        <source>purple</source>
        <translation>pourpre</translation>
    </message>
    <message>
        <source>magenta</source>
        <translation>magenta</translation>
    </message>
    <message>
        <source>the bend needs the design&apos;s size: draw a ruler on the photo or give the design&apos;s width in mm</source>
        <translation>la courbure a besoin de la taille du motif : tracez une règle sur la photo ou indiquez la largeur du motif en mm</translation>
    </message>
    <message>
        <source>the design wraps more than half way round the limb at a %1 mm radius; give a larger radius</source>
        <translation>avec un rayon de %1 mm le motif fait plus d&apos;un demi-tour du membre ; indiquez un rayon plus grand</translation>
    </message>
    <message>
        <source>there is no design to try on</source>
        <translation>il n&apos;y a aucun motif à essayer</translation>
    </message>
    <message>
        <source>there is no photo to try the design on</source>
        <translation>il n&apos;y a aucune photo sur laquelle essayer le motif</translation>
    </message>
    <message>
        <source>the try-on was cancelled</source>
        <translation>l&apos;essayage a été annulé</translation>
    </message>
    <message>
        <source>the design has no size to place</source>
        <translation>le motif n&apos;a pas de taille à placer</translation>
    </message>
    <message>
        <source>a corner of the placement is not a number</source>
        <translation>un coin du placement n&apos;est pas un nombre</translation>
    </message>
    <message>
        <source>the design&apos;s four corners do not make a quad (they cross, fold or lie on a line); drag them apart</source>
        <translation>les quatre coins du motif ne forment pas un quadrilatère (ils se croisent, se replient ou sont alignés) ; écartez-les</translation>
    </message>
    <message>
        <source>the prediction is not the design&apos;s size</source>
        <translation>la prédiction n&apos;a pas la taille du motif</translation>
    </message>
    <message>
        <source>the proof needs the design and its prediction</source>
        <translation>l&apos;épreuve a besoin du motif et de sa prédiction</translation>
    </message>
    <message>
        <source>predicting the design on the skin</source>
        <translation>prédiction du motif sur la peau</translation>
    </message>
    <message>
        <source>putting the tattoo on the photo</source>
        <translation>pose du tatouage sur la photo</translation>
    </message>
    <message>
        <source>estimating the machine time</source>
        <translation>estimation du temps machine</translation>
    </message>
    <message>
        <source>the proof was cancelled</source>
        <translation>l&apos;épreuve a été annulée</translation>
    </message>
    <message>
        <source>writing the proof</source>
        <translation>écriture de l&apos;épreuve</translation>
    </message>
    <message>
        <source>%1.data_base64: %2</source>
        <translation>%1.data_base64 : %2</translation>
    </message>
    <message>
        <source>there is no design to age</source>
        <translation>il n&apos;y a aucun motif à vieillir</translation>
    </message>
    <message>
        <source>ageing needs the design&apos;s width on the skin in mm</source>
        <translation>le vieillissement a besoin de la largeur du motif sur la peau en mm</translation>
    </message>
    <message>
        <source>the preview&apos;s table is for another ink set</source>
        <translation>la table de l&apos;aperçu est pour un autre jeu d&apos;encres</translation>
    </message>
    <message>
        <source>the age must be from 0 to 100 years, not %1</source>
        <translation>l&apos;âge doit être de 0 à 100 ans, pas %1</translation>
    </message>
    <message>
        <source>the spread after 10 years must be from 0 to 10 mm</source>
        <translation>la diffusion après 10 ans doit être de 0 à 10 mm</translation>
    </message>
    <message>
        <source>the ageing input is for another ink set</source>
        <translation>les données de vieillissement sont pour un autre jeu d&apos;encres</translation>
    </message>
    <message>
        <source>the ageing was cancelled</source>
        <translation>le vieillissement a été annulé</translation>
    </message>
    <message>
        <source>must be a positive number of years</source>
        <translation>doit être un nombre d&apos;années positif</translation>
    </message>
    <message>
        <source>ageing.sun must be none, low or high</source>
        <translation>ageing.sun doit valoir none, low ou high</translation>
    </message>
    <message>
        <source>ageing.half_life_years.%1 must be a positive number of years</source>
        <translation>ageing.half_life_years.%1 doit être un nombre d&apos;années positif</translation>
    </message>
    <message>
        <source>ageing.years must be from 0 to 100</source>
        <translation>ageing.years doit être de 0 à 100</translation>
    </message>
    <message>
        <source>ageing.sigma10_mm must be from 0 to 10</source>
        <translation>ageing.sigma10_mm doit être de 0 à 10</translation>
    </message>
    <message>
        <source>the fade scale must be from 0 to 100</source>
        <translation>l&apos;échelle de pâlissement doit être de 0 à 100</translation>
    </message>
    <message>
        <source>the photo of the old tattoo is not on the design&apos;s pixels</source>
        <translation>la photo de l&apos;ancien tatouage n&apos;est pas sur les pixels du motif</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s age must be more than 0 and at most 100 years</source>
        <translation>l&apos;âge de l&apos;ancien tatouage doit être de plus de 0 et d&apos;au plus 100 ans</translation>
    </message>
    <message>
        <source>the design has no ink to compare with the photo</source>
        <translation>le motif n&apos;a pas d&apos;encre à comparer à la photo</translation>
    </message>
    <message>
        <source>the fit was cancelled</source>
        <translation>l&apos;ajustement a été annulé</translation>
    </message>
    <message>
        <source>ageing.fade_scale must be from 0 to 100</source>
        <translation>ageing.fade_scale doit être de 0 à 100</translation>
    </message>
    <message>
        <source>ageing.aged_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>ageing.aged_substrate &apos;%1&apos; n&apos;est ni dans la bibliothèque ni dans le projet</translation>
    </message>
    <message>
        <source>there is no image to write</source>
        <translation>il n’y a aucune image à écrire</translation>
    </message>
    <message>
        <source>the image was not written: cancelled</source>
        <translation>l’image n’a pas été écrite : annulé</translation>
    </message>
    <message>
        <source>the ink maps were not written: cancelled</source>
        <translation>les cartes d’encre n’ont pas été écrites : annulé</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingPanel</name>
    <message>
        <source>How many years after healing</source>
        <translation>Combien d&apos;années après la cicatrisation</translation>
    </message>
    <message>
        <source>no sun</source>
        <translation>pas de soleil</translation>
    </message>
    <message>
        <source>some sun</source>
        <translation>un peu de soleil</translation>
    </message>
    <message>
        <source>much sun</source>
        <translation>beaucoup de soleil</translation>
    </message>
    <message>
        <source>The sun fades inks faster: 1, 1.5 or 3 times as fast (assumptions; see the user guide)</source>
        <translation>Le soleil fait pâlir les encres plus vite : 1, 1,5 ou 3 fois plus (hypothèses ; voir le guide de l&apos;utilisateur)</translation>
    </message>
    <message>
        <source>Model &amp;Settings…</source>
        <translation>&amp;Réglages du modèle…</translation>
    </message>
    <message>
        <source>The spread after 10 years, spreading and fading, and each ink&apos;s half-life</source>
        <translation>La diffusion après 10 ans, diffusion et pâlissement, et la demi-vie de chaque encre</translation>
    </message>
    <message>
        <source>Lines thinner and gaps narrower than the spread keeps at this age</source>
        <translation>Lignes plus fines et espaces plus étroits que ce que la diffusion garde à cet âge</translation>
    </message>
    <message>
        <source>Age:</source>
        <translation>Âge :</translation>
    </message>
    <message>
        <source>Sun:</source>
        <translation>Soleil :</translation>
    </message>
    <message>
        <source>Details at risk:</source>
        <translation>Détails menacés :</translation>
    </message>
    <message>
        <source>line of %1, %2 mm wide (at %3, %4 mm)</source>
        <translation>ligne de %1, %2 mm de large (à %3, %4 mm)</translation>
    </message>
    <message>
        <source>gap of %1 mm (at %2, %3 mm)</source>
        <translation>espace de %1 mm (à %2, %3 mm)</translation>
    </message>
    <message>
        <source>In %1 years the ink has spread by σ %2 mm; %3 details at risk.</source>
        <translation>En %1 ans l&apos;encre s&apos;est diffusée de σ %2 mm ; %3 détails menacés.</translation>
    </message>
    <message>
        <source>Change Sun Exposure</source>
        <translation>Changer l&apos;exposition au soleil</translation>
    </message>
    <message>
        <source>Change Age</source>
        <translation>Changer l&apos;âge</translation>
    </message>
    <message>
        <source>%1 years</source>
        <translation>%1 ans</translation>
    </message>
    <message>
        <source>Ageing Model</source>
        <translation>Modèle de vieillissement</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How far the ink has spread after 10 years (σ of a Gaussian; 0.4 mm by default, after I. Eames 2011)</source>
        <translation>De combien l&apos;encre s&apos;est diffusée après 10 ans (σ d&apos;une gaussienne ; 0,4 mm par défaut, d&apos;après I. Eames 2011)</translation>
    </message>
    <message>
        <source>Spreading</source>
        <translation>Diffusion</translation>
    </message>
    <message>
        <source>Fading</source>
        <translation>Pâlissement</translation>
    </message>
    <message>
        <source>Spread after 10 years:</source>
        <translation>Diffusion après 10 ans :</translation>
    </message>
    <message>
        <source> years</source>
        <translation> ans</translation>
    </message>
    <message>
        <source>Out of the sun; the device file&apos;s value or an assumption from the ink&apos;s colour until you set one</source>
        <translation>Hors soleil ; la valeur du fichier de l&apos;appareil ou une hypothèse d&apos;après la couleur de l&apos;encre tant que vous n&apos;en donnez pas</translation>
    </message>
    <message>
        <source>Half-life of %1:</source>
        <translation>Demi-vie de %1 :</translation>
    </message>
    <message>
        <source>Change Ageing Model</source>
        <translation>Changer le modèle de vieillissement</translation>
    </message>
    <message>
        <source>&amp;Fit to an Old Tattoo…</source>
        <translation>&amp;Ajuster à un ancien tatouage…</translation>
    </message>
    <message>
        <source>The spread and the fading fitted to a photo of one of the client&apos;s healed tattoos of known age, and its design</source>
        <translation>La diffusion et le pâlissement ajustés à une photo d&apos;un tatouage cicatrisé du client d&apos;âge connu, et à son motif</translation>
    </message>
    <message>
        <source>Fit Ageing to an Old Tattoo</source>
        <translation>Ajuster le vieillissement à un ancien tatouage</translation>
    </message>
    <message>
        <source>Fitted to the old tattoo: spread %1 mm after 10 years, fading ×%2 (mean %3 ΔE00 from the photo; %4 with the defaults).</source>
        <translation>Ajusté à l&apos;ancien tatouage : diffusion %1 mm après 10 ans, pâlissement ×%2 (en moyenne %3 ΔE00 de la photo ; %4 avec les valeurs par défaut).</translation>
    </message>
    <message>
        <source>The Old Tattoo&apos;s Design</source>
        <translation>Le motif de l&apos;ancien tatouage</translation>
    </message>
    <message>
        <source>A Photo of the Old Tattoo Healed, Framed as Its Design</source>
        <translation>Une photo de l&apos;ancien tatouage cicatrisé, cadrée comme son motif</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Fit to an Old Tattoo</source>
        <translation>Ajuster à un ancien tatouage</translation>
    </message>
    <message>
        <source>How many years old is that tattoo?</source>
        <translation>Quel âge a ce tatouage, en années ?</translation>
    </message>
    <message>
        <source>The preview is not ready yet; fit when it shows.</source>
        <translation>L&apos;aperçu n&apos;est pas encore prêt ; ajustez quand il s&apos;affiche.</translation>
    </message>
    <message>
        <source>Fitting the ageing to the old tattoo…</source>
        <translation>Ajustement du vieillissement à l&apos;ancien tatouage…</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>inchangée</translation>
    </message>
    <message>
        <source>The skin at that age, if it will change (a tan, a lighter skin); the ink is coloured on it</source>
        <translation>La peau à cet âge, si elle change (bronzage, peau plus claire) ; l&apos;encre est colorée sur elle</translation>
    </message>
    <message>
        <source>Skin then:</source>
        <translation>Peau alors :</translation>
    </message>
    <message>
        <source>Change the Skin in Later Years</source>
        <translation>Changer la peau des années suivantes</translation>
    </message>
    <message>
        <source>The skin &apos;%1&apos; is not in the library.</source>
        <translation>La peau &apos;%1&apos; n&apos;est pas dans la bibliothèque.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingView</name>
    <message>
        <source>Left: the tattoo healed. Right: the same in the years the Ageing panel says, with the details at risk marked.</source>
        <translation>À gauche : le tatouage cicatrisé. À droite : le même après les années indiquées par le panneau Vieillissement, les détails menacés marqués.</translation>
    </message>
    <message>
        <source>The aged tattoo is being computed…</source>
        <translation>Le tatouage vieilli est en cours de calcul…</translation>
    </message>
    <message>
        <source>Healed</source>
        <translation>Cicatrisé</translation>
    </message>
    <message>
        <source>In %1 years: details at risk: %2</source>
        <translation>Dans %1 ans : détails menacés : %2</translation>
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
        <translation>Échec de l’enregistrement automatique : %1</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate</source>
        <translation>Étalonner</translation>
    </message>
    <message>
        <source>Calibration target</source>
        <translation>Mire d’étalonnage</translation>
    </message>
    <message>
        <source>Choose what to calibrate, save the target, tattoo it and measure every patch.</source>
        <translation>Choisissez quoi étalonner, enregistrez la mire, tatouez-la et mesurez chaque plage.</translation>
    </message>
    <message>
        <source>The machine and its inks (primaries target, plus the liftoff ramps)</source>
        <translation>La machine et ses encres (mire des primaires, plus les rampes de liftoff)</translation>
    </message>
    <message>
        <source>A new skin sheet, with the current inks (skin set: five patches)</source>
        <translation>Une nouvelle feuille de peau, avec les encres actuelles (jeu de peau : cinq plages)</translation>
    </message>
    <message>
        <source>Save Target Files…</source>
        <translation>Enregistrer les fichiers de la mire…</translation>
    </message>
    <message>
        <source>Folder for the Target Files</source>
        <translation>Dossier des fichiers de la mire</translation>
    </message>
    <message>
        <source>Cannot save the target</source>
        <translation>Impossible d’enregistrer la mire</translation>
    </message>
    <message>
        <source>Import measurements</source>
        <translation>Importer les mesures</translation>
    </message>
    <message>
        <source>CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID.</source>
        <translation>CGATS (i1Profiler, ArgyllCMS .ti3) ou CSV, toute grille de longueurs d’onde ; les plages sont appariées par SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Primaries:</source>
        <translation>Primaires :</translation>
    </message>
    <message>
        <source>Ramps (optional):</source>
        <translation>Rampes (facultatif) :</translation>
    </message>
    <message>
        <source>Skin set:</source>
        <translation>Jeu de peau :</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>non chargé</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Open Measurements</source>
        <translation>Ouvrir les mesures</translation>
    </message>
    <message>
        <source>Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)</source>
        <translation>Mesures (*.txt *.cgats *.ti3 *.csv *.tsv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurements</source>
        <translation>Impossible d’importer les mesures</translation>
    </message>
    <message>
        <source>Use Virtual Lab Measurements</source>
        <translation>Utiliser les mesures du laboratoire virtuel</translation>
    </message>
    <message>
        <source>Simulate tattooing and measuring the target with the virtual lab&apos;s machine (realistic noise)</source>
        <translation>Simuler le tatouage et la mesure de la mire avec la machine du laboratoire virtuel (bruit réaliste)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajuster</translation>
    </message>
    <message>
        <source>Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save.</source>
        <translation>Ajustement de Kubelka-Munk avec Ceres (méthode éq. 4–6) ; l’appareil actuel reste intact jusqu’à l’enregistrement.</translation>
    </message>
    <message>
        <source>Cancel Fit</source>
        <translation>Annuler l’ajustement</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Examiner</translation>
    </message>
    <message>
        <source>Patch</source>
        <translation>Plage</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Contenu</translation>
    </message>
    <message>
        <source>ΔE00</source>
        <translation>ΔE00</translation>
    </message>
    <message>
        <source>Measured L*a*b*</source>
        <translation>L*a*b* mesuré</translation>
    </message>
    <message>
        <source>Predicted L*a*b*</source>
        <translation>L*a*b* prédit</translation>
    </message>
    <message>
        <source>Measured | Predicted</source>
        <translation>Mesuré | Prédit</translation>
    </message>
    <message>
        <source>ΔE00 Histogram</source>
        <translation>Histogramme des ΔE00</translation>
    </message>
    <message>
        <source>ΔE00 Table</source>
        <translation>Tableau des ΔE00</translation>
    </message>
    <message>
        <source>K and S Spectra</source>
        <translation>Spectres K et S</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Enregistrer</translation>
    </message>
    <message>
        <source>e.g. client-0412</source>
        <translation>p. ex. client-0412</translation>
    </message>
    <message>
        <source>Use it in the studio now</source>
        <translation>L’utiliser maintenant dans le studio</translation>
    </message>
    <message>
        <source>Save to File…</source>
        <translation>Enregistrer dans un fichier…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Enregistrer l’étalonnage</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Enregistrement impossible</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nom :</translation>
    </message>
    <message>
        <source>Skin id:</source>
        <translation>Identifiant de peau :</translation>
    </message>
    <message>
        <source>My machine</source>
        <translation>Ma machine</translation>
    </message>
    <message>
        <source>New skin</source>
        <translation>Nouvelle peau</translation>
    </message>
    <message>
        <source>Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo both targets on the white sheet, measure every patch keeping its SAMPLE_ID.</source>
        <translation>Primaires : %1 plages de 6 mm (chaque encre à 25/50/75/100 % de couverture, combinées jusqu’à 100 %). Rampes : %2 plages, chaque encre seule de 0,5 à 2,4 mm. Enregistrez les fichiers de la mire, tatouez les deux mires sur la feuille blanche et mesurez chaque plage en gardant son SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it on the new skin sheet and measure every patch.</source>
        <translation>Jeu de peau : la feuille nue et chaque encre à son niveau le plus fort (%1 plages). Tatouez-le sur la nouvelle feuille de peau et mesurez chaque plage.</translation>
    </message>
    <message>
        <source>%1 (%2 patches)</source>
        <translation>%1 (%2 plages)</translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>Non importé : %1</translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation>%1 importé.</translation>
    </message>
    <message>
        <source>virtual lab</source>
        <translation>laboratoire virtuel</translation>
    </message>
    <message>
        <source>virtual lab, Monk 5 sheet</source>
        <translation>laboratoire virtuel, feuille Monk 5</translation>
    </message>
    <message>
        <source>Virtual-lab measurements with realistic noise.</source>
        <translation>Mesures du laboratoire virtuel avec un bruit réaliste.</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Ajustement…</translation>
    </message>
    <message>
        <source>Done: mean %1, max %2 ΔE00. Continue to review the fit.</source>
        <translation>Terminé : moyenne %1, max. %2 ΔE00. Continuez pour examiner l’ajustement.</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>aucun résultat</translation>
    </message>
    <message>
        <source>The fit did not succeed: %1</source>
        <translation>L’ajustement a échoué : %1</translation>
    </message>
    <message>
        <source>Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.</source>
        <translation>Ajustement : moyenne %1, écart type %2, max. %3 ΔE00 sur %4 plages.</translation>
    </message>
    <message>
        <source>%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).</source>
        <translation>Validation croisée à %1 blocs : moyenne %2, écart type %3, max. %4 ΔE00 (l’article indique 2,6 / 1,1 / 5,2).</translation>
    </message>
    <message>
        <source>Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).</source>
        <translation>Ajustement de la peau : moyenne %1, écart type %2, max. %3 ΔE00 sur les cinq plages (l’article indique 0,84 / 0,64 / 2,22).</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>impossible d’écrire « %1 » : %2</translation>
    </message>
    <message>
        <source>primaries</source>
        <translation>primaires</translation>
    </message>
    <message>
        <source>ramps</source>
        <translation>rampes</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CompareView</name>
    <message>
        <source>Design</source>
        <translation>Motif</translation>
    </message>
    <message>
        <source>Predicted on skin (healed)</source>
        <translation>Prédiction sur la peau (cicatrisé)</translation>
    </message>
    <message>
        <source>Design (click or press T to see the prediction)</source>
        <translation>Motif (cliquez ou appuyez sur T pour voir la prédiction)</translation>
    </message>
    <message>
        <source>Predicted (click or press T to see the design)</source>
        <translation>Prédiction (cliquez ou appuyez sur T pour voir le motif)</translation>
    </message>
    <message>
        <source>Out of gamut: hatched colours cannot show on this skin</source>
        <translation>Hors gamut : les couleurs hachurées ne peuvent pas apparaître sur cette peau</translation>
    </message>
    <message>
        <source>ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10</source>
        <translation>ΔE00 voulu contre prédit : bleu 0, vert 2, jaune 5, rouge ≥ 10</translation>
    </message>
    <message>
        <source>Design | prediction (drag the divider)</source>
        <translation>Motif | prédiction (faites glisser le séparateur)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>in</source>
        <translation>po</translation>
    </message>
    <message>
        <source>No cover-up: load the old tattoo in the Cover-up panel</source>
        <translation>Pas de recouvrement : chargez l’ancien tatouage dans le panneau Recouvrement</translation>
    </message>
    <message>
        <source>Old tattoo on the skin</source>
        <translation>Ancien tatouage sur la peau</translation>
    </message>
    <message>
        <source>New design over it, as planned (Eq. 10)</source>
        <translation>Nouveau motif par-dessus, tel que planifié (éq. 10)</translation>
    </message>
    <message>
        <source>As planned (Eq. 10)</source>
        <translation>Tel que planifié (éq. 10)</translation>
    </message>
    <message>
        <source>By the rule of thumb</source>
        <translation>Selon la règle empirique</translation>
    </message>
    <message>
        <source>Old tattoo under the new design: drag to align it (opacity and scale in the Cover-up panel)</source>
        <translation>Ancien tatouage sous le nouveau motif : faites-le glisser pour l’aligner (opacité et échelle dans le panneau Recouvrement)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ControllerSettingsView</name>
    <message>
        <source>Setting</source>
        <translation>Réglage</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Signification</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <source>Machine profile</source>
        <translation>Profil de machine</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Remarque</translation>
    </message>
    <message>
        <source>Read Settings Again ($$)</source>
        <translation>Relire les réglages ($$)</translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation>au moins %1</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>non signalé</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>concorde</translation>
    </message>
    <message>
        <source>Write the Profile&apos;s Values…</source>
        <translation>Écrire les valeurs du profil…</translation>
    </message>
    <message>
        <source>Sets soft limits, laser mode, the gun&apos;s range, junction deviation, rates and accelerations to what the machine profile and the time estimates assume. Steps per mm and travel are the machine&apos;s own and are never written.</source>
        <translation>Règle les limites logicielles, le mode laser, la plage de la machine, la déviation aux jonctions, les vitesses et les accélérations sur ce que supposent le profil de la machine et les estimations de durée. Les pas par mm et la course sont propres à la machine et ne sont jamais écrits.</translation>
    </message>
    <message>
        <source>$%1 %2: %3 → %4</source>
        <translation>$%1 %2 : %3 → %4</translation>
    </message>
    <message>
        <source>Write these settings into the controller (its EEPROM)?</source>
        <translation>Écrire ces réglages dans le contrôleur (son EEPROM) ?</translation>
    </message>
    <message>
        <source>Soft limits need homing ($22=1) on the controller; without it GRBL refuses $20=1 and says so.</source>
        <translation>Les limites logicielles exigent la prise d’origine ($22=1) sur le contrôleur ; sans elle, GRBL refuse $20=1 et le dit.</translation>
    </message>
    <message>
        <source>Write Controller Settings</source>
        <translation>Écrire les réglages du contrôleur</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupController</name>
    <message>
        <source>Reading the old tattoo</source>
        <translation>Lecture de l’ancien tatouage</translation>
    </message>
    <message>
        <source>Reading the old job&apos;s G-code</source>
        <translation>Lecture du G-code de l’ancien travail</translation>
    </message>
    <message>
        <source>Separating the old ink</source>
        <translation>Séparation de l’ancienne encre</translation>
    </message>
    <message>
        <source>Planning the new ink over the old (Eq. 10)</source>
        <translation>Planification de la nouvelle encre sur l’ancienne (éq. 10)</translation>
    </message>
    <message>
        <source>Drawing the results</source>
        <translation>Dessin des résultats</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Terminé</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Charger l’ancien tatouage</translation>
    </message>
    <message>
        <source>Align Old Tattoo</source>
        <translation>Aligner l’ancien tatouage</translation>
    </message>
    <message>
        <source>Set Old Tattoo&apos;s Skin</source>
        <translation>Choisir la peau de l’ancien tatouage</translation>
    </message>
    <message>
        <source>Old Tattoo Is a Photo</source>
        <translation>L’ancien tatouage est une photo</translation>
    </message>
    <message>
        <source>Old Tattoo Is Its Design</source>
        <translation>L’ancien tatouage est son motif</translation>
    </message>
    <message>
        <source>Remove Old Tattoo</source>
        <translation>Retirer l’ancien tatouage</translation>
    </message>
    <message>
        <source>Planning the cover-up was cancelled.</source>
        <translation>La planification du recouvrement a été annulée.</translation>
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
        <translation>Charger l’ancien tatouage…</translation>
    </message>
    <message>
        <source>The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin</source>
        <translation>Le tatouage à recouvrir : une image de son motif, un fichier de travail de ce studio ou une photo du tatouage cicatrisé sur la peau</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Retirer</translation>
    </message>
    <message>
        <source>No cover-up: the design is tattooed on bare skin</source>
        <translation>Pas de recouvrement : le motif est tatoué sur peau nue</translation>
    </message>
    <message>
        <source>No old tattoo: load one to plan a cover-up.</source>
        <translation>Pas d’ancien tatouage : chargez-en un pour planifier un recouvrement.</translation>
    </message>
    <message>
        <source>The old design (as it was tattooed)</source>
        <translation>L’ancien motif (tel qu’il a été tatoué)</translation>
    </message>
    <message>
        <source>A photo of the healed tattoo</source>
        <translation>Une photo du tatouage cicatrisé</translation>
    </message>
    <message>
        <source>A job file of this studio</source>
        <translation>Un fichier de travail de ce studio</translation>
    </message>
    <message>
        <source>The old image is:</source>
        <translation>L’ancienne image est :</translation>
    </message>
    <message>
        <source>The skin the old tattoo&apos;s separation was planned on (for an old design or job)</source>
        <translation>La peau sur laquelle la séparation de l’ancien tatouage a été planifiée (pour un ancien motif ou travail)</translation>
    </message>
    <message>
        <source>Old tattoo planned on:</source>
        <translation>Ancien tatouage planifié sur :</translation>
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
        <translation>Décalage (x, y) :</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Échelle :</translation>
    </message>
    <message>
        <source>How strongly the new design is drawn over the old tattoo, to align them</source>
        <translation>Intensité avec laquelle le nouveau motif est dessiné sur l’ancien tatouage, pour les aligner</translation>
    </message>
    <message>
        <source>New design over old:</source>
        <translation>Nouveau motif sur l’ancien :</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Old on skin (new design over it)</source>
        <translation>Ancien sur la peau (nouveau motif par-dessus)</translation>
    </message>
    <message>
        <source>New, as planned</source>
        <translation>Nouveau, selon le plan</translation>
    </message>
    <message>
        <source>New, by the rule of thumb</source>
        <translation>Nouveau, selon la règle empirique</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Ancien</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nouveau</translation>
    </message>
    <message>
        <source>Pixels</source>
        <translation>Pixels</translation>
    </message>
    <message>
        <source>Plan ΔE00</source>
        <translation>ΔE00 du plan</translation>
    </message>
    <message>
        <source>Rule ΔE00</source>
        <translation>ΔE00 de la règle</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Remarque</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planification…</translation>
    </message>
    <message>
        <source>Planning… %p%</source>
        <translation>Planification… %p %</translation>
    </message>
    <message>
        <source>The client&apos;s skin</source>
        <translation>La peau du client</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Charger l’ancien tatouage</translation>
    </message>
    <message>
        <source>Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</source>
        <translation>Anciens tatouages : motifs, photos et travaux (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</translation>
    </message>
    <message>
        <source>;;Tattoo jobs (*.json)</source>
        <translation>;;Travaux de tatouage (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the old tattoo</source>
        <translation>Impossible de charger l’ancien tatouage</translation>
    </message>
    <message>
        <source>%1

Choose an image of the old design, a photo of it healed, or a job file of this studio.</source>
        <translation>%1

Choisissez une image de l’ancien motif, une photo du tatouage cicatrisé ou un fichier de travail de ce studio.</translation>
    </message>
    <message>
        <source>job</source>
        <translation>travail</translation>
    </message>
    <message>
        <source>photo</source>
        <translation>photo</translation>
    </message>
    <message>
        <source>design</source>
        <translation>motif</translation>
    </message>
    <message>
        <source>Old tattoo: %1 (%2)</source>
        <translation>Ancien tatouage : %1 (%2)</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Planifié</translation>
    </message>
    <message>
        <source>Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (&gt; 5 ΔE00)</source>
        <translation>Plan (éq. 10) : moyenne %1 ΔE00 (max. %2) · règle empirique : moyenne %3 (max. %4) · %5 sur %6 pixels ne peuvent être atteints (&gt; 5 ΔE00)</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Avertissement : %1</translation>
    </message>
    <message>
        <source>bare skin</source>
        <translation>peau nue</translation>
    </message>
    <message>
        <source>cannot be reached over the old ink</source>
        <translation>inatteignable sur l’ancienne encre</translation>
    </message>
    <message>
        <source>no ink needed</source>
        <translation>aucune encre nécessaire</translation>
    </message>
    <message>
        <source>ΔE00 of the plan (red ≥ 10)</source>
        <translation>ΔE00 du plan (rouge ≥ 10)</translation>
    </message>
    <message>
        <source>Show on Canvas</source>
        <translation>Afficher sur le canevas</translation>
    </message>
    <message>
        <source>The old tattoo under the new design on the main canvas: drag it there to align it; View ▸ View Mode has the plan and the rule of thumb too</source>
        <translation>L’ancien tatouage sous le nouveau motif sur le canevas principal : faites-le glisser pour l’aligner ; Affichage ▸ Mode d’affichage montre aussi le plan et la règle empirique</translation>
    </message>
    <message>
        <source>The old ink: %1 pixels come out more than 5 ΔE00 worse than the same colours on bare skin; %2 of the unreachable pixels cannot be reached on bare skin either (this skin&apos;s own gamut)</source>
        <translation>L’ancienne encre : %1 pixels sont plus de 5 ΔE00 moins bons que les mêmes couleurs sur peau nue ; %2 des pixels inatteignables ne le sont pas non plus sur peau nue (la gamme propre à cette peau)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DesignColourButton</name>
    <message>
        <source>sRGB (untagged)</source>
        <translation>sRGB (sans profil)</translation>
    </message>
    <message>
        <source>%1 (embedded profile)</source>
        <translation>%1 (profil incorporé)</translation>
    </message>
    <message>
        <source>Linear Rec.709 (float data)</source>
        <translation>Linear Rec.709 (données flottantes)</translation>
    </message>
    <message>
        <source>%1 (OpenColorIO)</source>
        <translation>%1 (OpenColorIO)</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. Click to choose its input colour space (OpenColorIO).</source>
        <translation>Les couleurs du motif sont lues comme %1 et converties dans le sRGB du studio. Cliquez pour choisir son espace colorimétrique d’entrée (OpenColorIO).</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).</source>
        <translation>Les couleurs du motif sont lues comme %1 et converties dans le sRGB du studio. L’espace colorimétrique d’entrée se choisit pour les motifs flottants et 16 bits (EXR, TIFF).</translation>
    </message>
    <message>
        <source>As the File Says</source>
        <translation>Comme l’indique le fichier</translation>
    </message>
    <message>
        <source>Built-in OCIO config</source>
        <translation>Configuration OCIO intégrée</translation>
    </message>
    <message>
        <source>OCIO config %1</source>
        <translation>Configuration OCIO %1</translation>
    </message>
    <message>
        <source>Cannot read the design that way</source>
        <translation>Impossible de lire le motif ainsi</translation>
    </message>
    <message>
        <source>Open OCIO Config…</source>
        <translation>Ouvrir une configuration OCIO…</translation>
    </message>
    <message>
        <source>Use the Built-in Config</source>
        <translation>Utiliser la configuration intégrée</translation>
    </message>
    <message>
        <source>Use $OCIO (%1)</source>
        <translation>Utiliser $OCIO (%1)</translation>
    </message>
    <message>
        <source>Cannot use the OCIO config</source>
        <translation>Configuration OCIO inutilisable</translation>
    </message>
    <message>
        <source>Open OCIO Config</source>
        <translation>Ouvrir une configuration OCIO</translation>
    </message>
    <message>
        <source>OpenColorIO configs (*.ocio)</source>
        <translation>Configurations OpenColorIO (*.ocio)</translation>
    </message>
    <message>
        <source>The sample design is sRGB.</source>
        <translation>Le motif d’exemple est en sRGB.</translation>
    </message>
    <message>
        <source>The OCIO config has no colour space &apos;%1&apos;.</source>
        <translation>La configuration OCIO n’a pas d’espace colorimétrique « %1 ».</translation>
    </message>
    <message>
        <source>Read the Design as Its File Says</source>
        <translation>Lire le motif comme l’indique son fichier</translation>
    </message>
    <message>
        <source>Read the Design as %1</source>
        <translation>Lire le motif comme %1</translation>
    </message>
    <message>
        <source>Reading the design as %1…</source>
        <translation>Lecture du motif comme %1…</translation>
    </message>
    <message>
        <source>its file says</source>
        <translation>l’indique son fichier</translation>
    </message>
    <message>
        <source>The design changed meanwhile; it was not read again.</source>
        <translation>Le motif a changé entre-temps ; il n’a pas été relu.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DocumentManager</name>
    <message>
        <source>Skin-Screen projects (*.skinscreen)</source>
        <translation>Projets Skin-Screen (*.skinscreen)</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>Impossible d’ouvrir le motif</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>Impossible de lire « %1 » : %2</translation>
    </message>
    <message>
        <source>Opened %1 (%2).</source>
        <translation>%1 ouvert (%2).</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Impossible d’ouvrir le projet</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Projet %1 ouvert.</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>Impossible d’enregistrer le projet</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 enregistré.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Modifications non enregistrées</translation>
    </message>
    <message>
        <source>The project &apos;%1&apos; has unsaved changes. Save them first?</source>
        <translation>Le projet « %1 » a des modifications non enregistrées. Les enregistrer d’abord ?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Récupérer le travail non enregistré</translation>
    </message>
    <message>
        <source>Skin-Screen Studio did not close properly. Recover the unsaved work on &apos;%1&apos; (autosaved %2)?</source>
        <translation>Skin-Screen Studio ne s’est pas fermé correctement. Récupérer le travail non enregistré sur « %1 » (enregistré automatiquement %2) ?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Récupération impossible</translation>
    </message>
    <message>
        <source>Recovered the unsaved work on %1.</source>
        <translation>Le travail non enregistré sur %1 a été récupéré.</translation>
    </message>
    <message>
        <source>Cannot load skin</source>
        <translation>Impossible de charger la peau</translation>
    </message>
    <message>
        <source>Cannot import the spectrum</source>
        <translation>Impossible d’importer le spectre</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has %2 samples; there is no sample %3.</source>
        <translation>« %1 » a %2 échantillons ; il n’y a pas d’échantillon %3.</translation>
    </message>
    <message>
        <source>Sample &apos;%1&apos; of &apos;%2&apos; is not a skin reflectance (a value at %3 nm is %4).</source>
        <translation>L’échantillon « %1 » de « %2 » n’est pas une réflectance de peau (une valeur à %3 nm vaut %4).</translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>Rien à exporter</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Attendez que l’aperçu soit calculé.</translation>
    </message>
    <message>
        <source>Export Soft-Proof LUT</source>
        <translation>Exporter la LUT d’épreuvage</translation>
    </message>
    <message>
        <source>3D LUT (*.cube)</source>
        <translation>LUT 3D (*.cube)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Exportation impossible</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exporté</translation>
    </message>
    <message>
        <source>Export Preview</source>
        <translation>Exporter l’aperçu</translation>
    </message>
    <message>
        <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
        <translation>PNG (*.png);;TIFF (*.tif *.tiff)</translation>
    </message>
    <message>
        <source>Exported %1 ink maps and their legend to %2</source>
        <translation>%1 cartes d’encre et leur légende exportées vers %2</translation>
    </message>
    <message>
        <source>No colour of the design has been changed (Recolour panel).</source>
        <translation>Aucune couleur du motif n’a été modifiée (panneau Recolorer).</translation>
    </message>
    <message>
        <source>Wait until the recoloured design has been rendered.</source>
        <translation>Attendez que le motif recoloré soit rendu.</translation>
    </message>
    <message>
        <source>Export Recoloured Design</source>
        <translation>Exporter le motif recoloré</translation>
    </message>
    <message>
        <source>-recoloured.png</source>
        <translation>-recolore.png</translation>
    </message>
    <message>
        <source>An ICC profile is being built already.</source>
        <translation>Un profil ICC est déjà en cours de construction.</translation>
    </message>
    <message>
        <source>Export ICC Profile</source>
        <translation>Exporter le profil ICC</translation>
    </message>
    <message>
        <source>Building the ICC profile for %1…</source>
        <translation>Construction du profil ICC pour %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>ICC profile cancelled; nothing was written.</source>
        <translation>Profil ICC annulé ; rien n’a été écrit.</translation>
    </message>
    <message>
        <source>Exported %1: open it in your editor&apos;s Proof Setup (absolute colorimetric shows the skin).</source>
        <translation>%1 exporté : ouvrez-le dans le format d’épreuve de votre éditeur (colorimétrie absolue montre la peau).</translation>
    </message>
    <message>
        <source>Exported %1. The inks reach colours lighter than this skin, so its media white is the skin made as light as the lightest of them.</source>
        <translation>%1 exporté. Les encres atteignent des couleurs plus claires que cette peau : son blanc du support est donc la peau éclaircie jusqu’à la plus claire d’entre elles.</translation>
    </message>
    <message>
        <source>Export OCIO Config (choose or make a folder)</source>
        <translation>Exporter une configuration OCIO (choisissez ou créez un dossier)</translation>
    </message>
    <message>
        <source>Exported the OCIO config %1 (view &apos;%2&apos;)</source>
        <translation>Configuration OCIO %1 exportée (vue « %2 »)</translation>
    </message>
    <message>
        <source>Opened with a warning</source>
        <translation>Ouvert avec un avertissement</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open design stays.</source>
        <translation>L’ouverture de %1 a été annulée ; le motif ouvert reste.</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open project stays.</source>
        <translation>L’ouverture de %1 a été annulée ; le projet ouvert reste.</translation>
    </message>
    <message>
        <source>The design could not be read.</source>
        <translation>Le motif n’a pas pu être lu.</translation>
    </message>
    <message>
        <source>New project on the sample design.</source>
        <translation>Nouveau projet sur le motif d’exemple.</translation>
    </message>
    <message>
        <source>ICC profiles, version 4.3 (*.icc *.icm)</source>
        <translation>Profils ICC, version 4.3 (*.icc *.icm)</translation>
    </message>
    <message>
        <source>ICC profiles, version 2.4, for ArgyllCMS and older tools (*.icc *.icm)</source>
        <translation>Profils ICC, version 2.4, pour ArgyllCMS et les outils plus anciens (*.icc *.icm)</translation>
    </message>
    <message>
        <source>Still reading or writing another file; try again when it is done.</source>
        <translation>Un autre fichier est encore en cours de lecture ou d’écriture ; réessayez quand ce sera fini.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Exportation de %1…</translation>
    </message>
    <message>
        <source>Exporting %1 was cancelled.</source>
        <translation>L’exportation de %1 a été annulée.</translation>
    </message>
    <message>
        <source>Exporting the ink maps…</source>
        <translation>Exportation des cartes d’encre…</translation>
    </message>
    <message>
        <source>Exporting the ink maps was cancelled.</source>
        <translation>L’exportation des cartes d’encre a été annulée.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::FabricationDialog</name>
    <message>
        <source>Prepare Tattoo</source>
        <translation>Préparer le tatouage</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>light to dark</source>
        <translation>du clair au foncé</translation>
    </message>
    <message>
        <source>Ink ids in tattooing order, comma separated, e.g. Y,M,C,K</source>
        <translation>Identifiants d’encre dans l’ordre de tatouage, séparés par des virgules, p. ex. Y,M,C,K</translation>
    </message>
    <message>
        <source>Flat surface assumed (no height map)</source>
        <translation>Surface plane supposée (pas de carte des hauteurs)</translation>
    </message>
    <message>
        <source>Load Height Map…</source>
        <translation>Charger une carte des hauteurs…</translation>
    </message>
    <message>
        <source>Load Height Map</source>
        <translation>Charger une carte des hauteurs</translation>
    </message>
    <message>
        <source>Height maps (*.csv *.txt *.log);;All files (*)</source>
        <translation>Cartes des hauteurs (*.csv *.txt *.log);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Cannot load the height map</source>
        <translation>Impossible de charger la carte des hauteurs</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Largeur :</translation>
    </message>
    <message>
        <source>Left edge on the bed:</source>
        <translation>Bord gauche sur le plateau :</translation>
    </message>
    <message>
        <source>Top edge on the bed:</source>
        <translation>Bord supérieur sur le plateau :</translation>
    </message>
    <message>
        <source>Ink order:</source>
        <translation>Ordre des encres :</translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation>Surface :</translation>
    </message>
    <message>
        <source>&amp;Prepare Job</source>
        <translation>&amp;Préparer le travail</translation>
    </message>
    <message>
        <source>&amp;Save Job…</source>
        <translation>&amp;Enregistrer le travail…</translation>
    </message>
    <message>
        <source>&amp;Export G-code…</source>
        <translation>E&amp;xporter le G-code…</translation>
    </message>
    <message>
        <source>Save Tattoo Job</source>
        <translation>Enregistrer le travail de tatouage</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.job.json *.json)</source>
        <translation>Travaux de tatouage (*.job.json *.json)</translation>
    </message>
    <message>
        <source>Cannot save the job</source>
        <translation>Impossible d’enregistrer le travail</translation>
    </message>
    <message>
        <source>Export G-code</source>
        <translation>Exporter le G-code</translation>
    </message>
    <message>
        <source>G-code (*.nc *.gcode)</source>
        <translation>G-code (*.nc *.gcode)</translation>
    </message>
    <message>
        <source>Cannot export the G-code</source>
        <translation>Impossible d’exporter le G-code</translation>
    </message>
    <message>
        <source>Height map %1: %2 x %3 points, %4 to %5 mm</source>
        <translation>Carte des hauteurs %1 : %2 x %3 points, de %4 à %5 mm</translation>
    </message>
    <message>
        <source>%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.</source>
        <translation>%1 x %2 mm. Appuyez sur Préparer le travail pour planifier les trajectoires et voir la durée.</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>Préparation…</translation>
    </message>
    <message>
        <source>All inks</source>
        <translation>Toutes les encres</translation>
    </message>
    <message>
        <source>Not prepared: %1</source>
        <translation>Non préparé : %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimated time: %1&lt;/b&gt; (machine time; add the pauses to apply and clean each ink).&lt;br&gt;%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</source>
        <translation>&lt;b&gt;Durée estimée : %1&lt;/b&gt; (temps machine ; ajoutez les pauses pour appliquer et nettoyer chaque encre).&lt;br&gt;%2 x %3 pixels machine, %4 x %5 mm à (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</translation>
    </message>
    <message>
        <source>G-code: %1 kB (%2 bytes per inked pixel).</source>
        <translation>G-code : %1 ko (%2 octets par pixel encré).</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>e.g. C=0.1, K=0.05</source>
        <translation>p. ex. C=0.1, K=0.05</translation>
    </message>
    <message>
        <source>How much longer each cartridge&apos;s needle is than the calibrated one (mm)</source>
        <translation>De combien l’aiguille de chaque cartouche est plus longue que celle étalonnée (mm)</translation>
    </message>
    <message>
        <source>Functional ink: tattoo the dark parts of the design with one ink at one liftoff</source>
        <translation>Encre fonctionnelle : tatouer les parties sombres du motif avec une encre à un seul liftoff</translation>
    </message>
    <message>
        <source>Load Machine Profile…</source>
        <translation>Charger un profil de machine…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Charger un profil de machine</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Profils de machine (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Impossible de charger le profil de machine</translation>
    </message>
    <message>
        <source>Pixel pitch:</source>
        <translation>Pas des pixels :</translation>
    </message>
    <message>
        <source>Line spacing:</source>
        <translation>Interligne :</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Vitesse :</translation>
    </message>
    <message>
        <source>Cartridge offsets:</source>
        <translation>Décalages des cartouches :</translation>
    </message>
    <message>
        <source>Functional ink / liftoff:</source>
        <translation>Encre fonctionnelle / liftoff :</translation>
    </message>
    <message>
        <source>Prepare Tattoo: Cover-up</source>
        <translation>Préparer le tatouage : recouvrement</translation>
    </message>
    <message>
        <source>Placing the added ink on the machine grid</source>
        <translation>Placement de l’encre ajoutée sur la grille de la machine</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cover-up:&lt;/b&gt; only the ink added over the old tattoo (pixels that need none are skipped).&lt;br&gt;</source>
        <translation>&lt;b&gt;Recouvrement :&lt;/b&gt; uniquement l’encre ajoutée sur l’ancien tatouage (les pixels qui n’en ont pas besoin sont ignorés).&lt;br&gt;</translation>
    </message>
    <message>
        <source>Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle&apos;s own time %5 (×%6).&lt;br&gt;</source>
        <translation>Tatouage %1 · entrée et sortie de la peau (Z) %2 · survol %3 · déplacements et démarrage %4 ; le temps propre de l’aiguille %5 (×%6).&lt;br&gt;</translation>
    </message>
    <message>
        <source>%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)&lt;br&gt;</source>
        <translation>%1. %2 : %3 pixels, %4 (tatouage %5, Z %6, survol %7)&lt;br&gt;</translation>
    </message>
    <message>
        <source>No trace</source>
        <translation>Aucune piste</translation>
    </message>
    <message>
        <source>Load Trace…</source>
        <translation>Charger une piste…</translation>
    </message>
    <message>
        <source>An SVG path or a mask image drawn on the design&apos;s canvas: a conductive ink at one liftoff, in its own pass</source>
        <translation>Un tracé SVG ou une image de masque dessinés sur le canevas du motif : une encre conductrice à un seul liftoff, dans son propre passage</translation>
    </message>
    <message>
        <source>No Trace</source>
        <translation>Aucune piste</translation>
    </message>
    <message>
        <source> Ω/□</source>
        <translation> Ω/□</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <source>The cured conductive ink&apos;s sheet resistance: the trace&apos;s resistance is estimated from it</source>
        <translation>La résistance surfacique de l’encre conductrice durcie : la résistance de la piste en est estimée</translation>
    </message>
    <message>
        <source>No colour ink within this distance of the trace</source>
        <translation>Aucune encre de couleur à moins de cette distance de la piste</translation>
    </message>
    <message>
        <source>Trace:</source>
        <translation>Piste :</translation>
    </message>
    <message>
        <source>Trace ink / liftoff:</source>
        <translation>Encre / liftoff de la piste :</translation>
    </message>
    <message>
        <source>Trace width:</source>
        <translation>Largeur de la piste :</translation>
    </message>
    <message>
        <source>Sheet resistance:</source>
        <translation>Résistance surfacique :</translation>
    </message>
    <message>
        <source>Colour clearance:</source>
        <translation>Dégagement des couleurs :</translation>
    </message>
    <message>
        <source>Load Trace</source>
        <translation>Charger une piste</translation>
    </message>
    <message>
        <source>Cannot load the trace</source>
        <translation>Impossible de charger la piste</translation>
    </message>
    <message>
        <source>&lt;b&gt;Trace&lt;/b&gt; (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares</source>
        <translation>&lt;b&gt;Piste&lt;/b&gt; (encre %1 à %2 mm) : environ %3 mm de long, %4 mm de large, %5 carrés</translation>
    </message>
    <message>
        <source>: about %1 Ω at %2 Ω/□.&lt;br&gt;</source>
        <translation> : environ %1 Ω à %2 Ω/□.&lt;br&gt;</translation>
    </message>
    <message>
        <source> (enter the ink&apos;s sheet resistance for an estimate of its resistance).&lt;br&gt;</source>
        <translation> (saisissez la résistance surfacique de l’encre pour une estimation de sa résistance).&lt;br&gt;</translation>
    </message>
    <message>
        <source>× %1 mm high</source>
        <translation>× %1 mm de haut</translation>
    </message>
    <message>
        <source>Toolpath</source>
        <translation>Trajectoire</translation>
    </message>
    <message>
        <source>Liftoff Maps</source>
        <translation>Cartes de liftoff</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Terminé</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 on the connected controller&lt;/b&gt; (its rates and accelerations, $110-$122); the profile says %2.&lt;br&gt;</source>
        <translation>&lt;b&gt;Environ %1 sur le contrôleur connecté&lt;/b&gt; (ses vitesses et accélérations, $110-$122) ; le profil indique %2.&lt;br&gt;</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GamutPanel</name>
    <message>
        <source>White sheet</source>
        <translation>Feuille blanche</translation>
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
        <translation>Impossible d’écrire le journal du travail %1 : %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Impossible d’ouvrir %1 : %2</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::InkLabDialog</name>
    <message>
        <source>Ink Lab — a new ink for %1</source>
        <translation>Laboratoire d’encres — une nouvelle encre pour %1</translation>
    </message>
    <message>
        <source>Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours closest on this skin (Eq. 11), and shows how far the gamut grows.</source>
        <translation>Conçoit les spectres K et S d’une encre de plus qui, à côté des %1 encres, rapproche le plus les couleurs cibles sur cette peau (éq. 11), et montre de combien le gamut s’agrandit.</translation>
    </message>
    <message>
        <source>The design&apos;s colours this skin misses</source>
        <translation>Les couleurs du motif que cette peau manque</translation>
    </message>
    <message>
        <source>The 24 ColorChecker colours</source>
        <translation>Les 24 couleurs du ColorChecker</translation>
    </message>
    <message>
        <source>CIELAB values from a file…</source>
        <translation>Valeurs CIELAB d’un fichier…</translation>
    </message>
    <message>
        <source>Targets:</source>
        <translation>Cibles :</translation>
    </message>
    <message>
        <source>Bound the new ink&apos;s scattering (S ≤ 0.1, as inkjet inks)</source>
        <translation>Borner la diffusion de la nouvelle encre (S ≤ 0,1, comme les encres jet d’encre)</translation>
    </message>
    <message>
        <source>Design the Ink</source>
        <translation>Concevoir l’encre</translation>
    </message>
    <message>
        <source>Use This Device</source>
        <translation>Utiliser cet appareil</translation>
    </message>
    <message>
        <source>Save Device…</source>
        <translation>Enregistrer l’appareil…</translation>
    </message>
    <message>
        <source>Save K and S…</source>
        <translation>Enregistrer K et S…</translation>
    </message>
    <message>
        <source>CIELAB Targets</source>
        <translation>Cibles CIELAB</translation>
    </message>
    <message>
        <source>Text files (*.txt *.csv);;All files (*)</source>
        <translation>Fichiers texte (*.txt *.csv);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Cannot read the targets</source>
        <translation>Impossible de lire les cibles</translation>
    </message>
    <message>
        <source>CIELAB values from %1 (%2)</source>
        <translation>Valeurs CIELAB de %1 (%2)</translation>
    </message>
    <message>
        <source>Choose a file of CIELAB values first.</source>
        <translation>Choisissez d’abord un fichier de valeurs CIELAB.</translation>
    </message>
    <message>
        <source>There is no design; choose the ColorChecker colours or a file.</source>
        <translation>Il n’y a pas de motif ; choisissez les couleurs du ColorChecker ou un fichier.</translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>Conception…</translation>
    </message>
    <message>
        <source>finding the design&apos;s colours this skin misses</source>
        <translation>recherche des couleurs du motif que cette peau manque</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.</source>
        <translation>Chaque couleur du motif apparaît sur cette peau (à moins de 5 ΔE00) : une nouvelle encre n’a rien à apporter.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Annulation…</translation>
    </message>
    <message>
        <source>Cancelled; nothing was changed.</source>
        <translation>Annulé ; rien n’a été modifié.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 targets&lt;/b&gt;: ΔE00 mean %2 → %3, max %4 → %5&lt;br&gt;Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13</source>
        <translation>&lt;b&gt;%1 cibles&lt;/b&gt; : ΔE00 moyenne %2 → %3, max. %4 → %5&lt;br&gt;Gamut sur cette peau : volume %6 → %7 ΔE³, sRGB inclus %8 % → %9 %, L* %10–%11 → %12–%13</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nothing to gain&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Rien à apporter&lt;/b&gt; : %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;The new ink&apos;s liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).</source>
        <translation>&lt;br&gt;Le modèle de liftoff de la nouvelle encre est supposé : dès qu’elle existe, mesurez une rampe (Outils ▸ Étalonner).</translation>
    </message>
    <message>
        <source>%1 inks</source>
        <translation>%1 encres</translation>
    </message>
    <message>
        <source>with the new ink</source>
        <translation>avec la nouvelle encre</translation>
    </message>
    <message>
        <source>Save Device</source>
        <translation>Enregistrer l’appareil</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Appareils (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the device</source>
        <translation>Impossible d’enregistrer l’appareil</translation>
    </message>
    <message>
        <source>Save K and S</source>
        <translation>Enregistrer K et S</translation>
    </message>
    <message>
        <source>CGATS (*.txt *.cgats)</source>
        <translation>CGATS (*.txt *.cgats)</translation>
    </message>
    <message>
        <source>Cannot save the spectra</source>
        <translation>Impossible d’enregistrer les spectres</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachineConsole</name>
    <message>
        <source>Filter (text in the line)</source>
        <translation>Filtre (texte de la ligne)</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Envoyé</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>Reçu</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Remarques</translation>
    </message>
    <message>
        <source>A command for the controller, e.g. $$, $#, $G, G0 Z10</source>
        <translation>Une commande pour le contrôleur, p. ex. $$, $#, $G, G0 Z10</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Envoyer</translation>
    </message>
    <message>
        <source>%1  — %2</source>
        <translation>%1  — %2</translation>
    </message>
    <message>
        <source>Connect, and wait for the job to end, to send a command by hand.</source>
        <translation>Connectez-vous et attendez la fin du travail pour envoyer une commande à la main.</translation>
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
        <translation>Actualiser la liste des ports</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Connecter</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Déconnecté</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>Jog speed:</source>
        <translation>Vitesse de déplacement manuel :</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Origine</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Déverrouiller</translation>
    </message>
    <message>
        <source>Set Work Zero</source>
        <translation>Définir le zéro pièce</translation>
    </message>
    <message>
        <source>Make the needle&apos;s current position X0 Y0 Z0 (touch the skin surface first)</source>
        <translation>Faire de la position actuelle de l’aiguille X0 Y0 Z0 (touchez d’abord la surface de la peau)</translation>
    </message>
    <message>
        <source>No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file.</source>
        <translation>Aucun travail : préparez-en un (Outils ▸ Préparer le travail de tatouage) ou chargez un fichier de travail.</translation>
    </message>
    <message>
        <source>Load Job…</source>
        <translation>Charger un travail…</translation>
    </message>
    <message>
        <source>Tattoo…</source>
        <translation>Tatouer…</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reprendre</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>ARRÊT</translation>
    </message>
    <message>
        <source>Hold, reset and raise the needle (Esc: emergency stop, reset at once)</source>
        <translation>Suspendre, réinitialiser et lever l’aiguille (Échap : arrêt d’urgence, réinitialisation immédiate)</translation>
    </message>
    <message>
        <source>Load Tattoo Job</source>
        <translation>Charger un travail de tatouage</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.json)</source>
        <translation>Travaux de tatouage (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Impossible de charger le travail</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Déconnecter</translation>
    </message>
    <message>
        <source>Connected: GRBL %1, %2-byte receive buffer.</source>
        <translation>Connecté : GRBL %1, tampon de réception de %2 octets.</translation>
    </message>
    <message>
        <source>Ink %1: %2 of %3 lines, %4 elapsed, about %5 left</source>
        <translation>Encre %1 : %2 sur %3 lignes, %4 écoulé, environ %5 restant</translation>
    </message>
    <message>
        <source>Job finished.</source>
        <translation>Travail terminé.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connexion à %1…</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, about %3)</source>
        <translation>Travail : %1 (%2 encres, environ %3)</translation>
    </message>
    <message>
        <source>No job.</source>
        <translation>Aucun travail.</translation>
    </message>
    <message>
        <source>Tattoo</source>
        <translation>Tatouer</translation>
    </message>
    <message>
        <source>Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one.</source>
        <translation>Préparez d’abord un travail (Outils ▸ Préparer le travail de tatouage) ou chargez-en un.</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Connectez d’abord la machine.</translation>
    </message>
    <message>
        <source>The checkpoint %1 cannot be read.</source>
        <translation>Le point de reprise %1 ne peut pas être lu.</translation>
    </message>
    <message>
        <source>Ink %1 (%2): %3</source>
        <translation>Encre %1 (%2) : %3</translation>
    </message>
    <message>
        <source>Ink %1 of %2: %3</source>
        <translation>Encre %1 sur %2 : %3</translation>
    </message>
    <message>
        <source>The job stopped: %1
The gun is off and the needle raised.</source>
        <translation>Le travail s’est arrêté : %1
Le dermographe est arrêté et l’aiguille levée.</translation>
    </message>
    <message>
        <source>
A checkpoint was saved; fix the cause, then press Resume to continue where it stopped.</source>
        <translation>
Un point de reprise a été enregistré ; corrigez la cause, puis appuyez sur Reprendre pour continuer là où il s’est arrêté.</translation>
    </message>
    <message>
        <source>
Up to %1 mm of the path may be left untattooed near the stop (touch it up).</source>
        <translation>
Jusqu’à %1 mm du trajet peuvent rester non tatoués près de l’arrêt (à retoucher).</translation>
    </message>
    <message>
        <source>Job stopped</source>
        <translation>Travail arrêté</translation>
    </message>
    <message>
        <source>Feed Hold</source>
        <translation>Suspendre l’avance</translation>
    </message>
    <message>
        <source>Resume Feed</source>
        <translation>Reprendre l’avance</translation>
    </message>
    <message>
        <source>Job not started</source>
        <translation>Travail non démarré</translation>
    </message>
    <message>
        <source>Active inputs: %1</source>
        <translation>Entrées actives : %1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;This job will not run:&lt;/b&gt; %1&lt;br&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;Ce travail ne s’exécutera pas :&lt;/b&gt; %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: not connected; its settings are checked when the job starts.&lt;br&gt;</source>
        <translation>Contrôleur : non connecté ; ses réglages sont vérifiés au démarrage du travail.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: its travel, rates and accelerations ($$) fit the job.&lt;br&gt;</source>
        <translation>Contrôleur : sa course, ses vitesses et ses accélérations ($$) conviennent au travail.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller notes (timing): %1&lt;br&gt;</source>
        <translation>Remarques du contrôleur (temporisation) : %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>Le travail n’a pas démarré : %1</translation>
    </message>
    <message>
        <source>Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; %5 operator pauses (not in the time)&lt;br&gt;</source>
        <translation>Temps machine par activité : tatouage %1, entrée et sortie de la peau %2, survol %3, déplacements et démarrage %4 ; %5 pauses de l’opérateur (non comprises)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pre-flight&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Vérification préalable&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)&lt;br&gt;Ink order: %7&lt;br&gt;Estimated machine time: %8 (plus applying and cleaning each ink)&lt;br&gt;Surface: %9&lt;br&gt;Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s&lt;br&gt;&lt;br&gt;Is work zero set on the skin surface, the skin fixed, and the first ink applied?</source>
        <translation>Motif sur le plateau : X %1–%2 mm, Y %3–%4 mm (plateau %5 × %6 mm)&lt;br&gt;Ordre des encres : %7&lt;br&gt;Temps machine estimé : %8 (plus l’application et le nettoyage de chaque encre)&lt;br&gt;Surface : %9&lt;br&gt;Liftoff %10–%11 mm, hauteur de sécurité %12 mm, vitesse %13 mm/s&lt;br&gt;&lt;br&gt;Le zéro pièce est-il défini sur la surface de la peau, la peau fixée et la première encre appliquée ?</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Cadre</translation>
    </message>
    <message>
        <source>Trace the outline of where the job tattoos at the safe height, gun off</source>
        <translation>Parcourir le contour de la zone tatouée à la hauteur de sécurité, dermographe arrêté</translation>
    </message>
    <message>
        <source>Bounding box</source>
        <translation>Rectangle englobant</translation>
    </message>
    <message>
        <source>Convex hull</source>
        <translation>Enveloppe convexe</translation>
    </message>
    <message>
        <source>Air Run</source>
        <translation>Passage à vide</translation>
    </message>
    <message>
        <source>Run the whole job at the safe height with the gun off: the route and its time</source>
        <translation>Exécuter tout le travail à la hauteur de sécurité, dermographe arrêté : le trajet et sa durée</translation>
    </message>
    <message>
        <source>Dry Run ($C)</source>
        <translation>Marche à vide ($C)</translation>
    </message>
    <message>
        <source>Stream the job in GRBL&apos;s check mode: the controller parses every line, nothing moves</source>
        <translation>Envoyer le travail en mode vérification de GRBL : le contrôleur analyse chaque ligne, rien ne bouge</translation>
    </message>
    <message>
        <source>Gun speed override (GRBL&apos;s spindle override)</source>
        <translation>Correction de vitesse du dermographe (correction de broche de GRBL)</translation>
    </message>
    <message>
        <source>Feed override (GRBL&apos;s feed override)</source>
        <translation>Correction d’avance (correction d’avance de GRBL)</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Messages</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Console</translation>
    </message>
    <message>
        <source>Controller Settings</source>
        <translation>Réglages du contrôleur</translation>
    </message>
    <message>
        <source>Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4</source>
        <translation>Restant : tatouage %1, entrée et sortie de la peau %2, survol %3, déplacements et démarrage %4</translation>
    </message>
    <message>
        <source>Overrides: feed %1 %, gun %2 %.</source>
        <translation>Corrections : avance %1 %, dermographe %2 %.</translation>
    </message>
    <message>
        <source>The dry run stopped after %1 lines: %2</source>
        <translation>La marche à vide s’est arrêtée après %1 lignes : %2</translation>
    </message>
    <message>
        <source>Dry run: the controller accepted all %1 lines in check mode.</source>
        <translation>Marche à vide : le contrôleur a accepté les %1 lignes en mode vérification.</translation>
    </message>
    <message>
        <source>Dry run: the controller refused %1 of %2 lines:
%3</source>
        <translation>Marche à vide : le contrôleur a refusé %1 lignes sur %2 :
%3</translation>
    </message>
    <message>
        <source>Dry Run</source>
        <translation>Marche à vide</translation>
    </message>
    <message>
        <source>Frame traced.</source>
        <translation>Cadre parcouru.</translation>
    </message>
    <message>
        <source>Air run finished.</source>
        <translation>Passage à vide terminé.</translation>
    </message>
    <message>
        <source>%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)</source>
        <translation>%1 (%2 : tatouage %3, entrée et sortie de la peau %4, survol %5)</translation>
    </message>
    <message>
        <source>Framing the job (convex hull) at the safe height, gun off…</source>
        <translation>Parcours du cadre du travail (enveloppe convexe) à la hauteur de sécurité, dermographe arrêté…</translation>
    </message>
    <message>
        <source>Framing the job (bounding box) at the safe height, gun off…</source>
        <translation>Parcours du cadre du travail (rectangle englobant) à la hauteur de sécurité, dermographe arrêté…</translation>
    </message>
    <message>
        <source>Air run: the whole job at the safe height, gun off…</source>
        <translation>Passage à vide : tout le travail à la hauteur de sécurité, dermographe arrêté…</translation>
    </message>
    <message>
        <source>Dry run in check mode ($C): nothing moves…</source>
        <translation>Marche à vide en mode vérification ($C) : rien ne bouge…</translation>
    </message>
    <message>
        <source>Feed %1 %</source>
        <translation>Avance %1 %</translation>
    </message>
    <message>
        <source>Gun %1 %</source>
        <translation>Dermographe %1 %</translation>
    </message>
    <message>
        <source>The %1 stopped: %2
The gun is off and the needle raised.</source>
        <translation>Le %1 s’est arrêté : %2
Le dermographe est arrêté et l’aiguille levée.</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>cadre</translation>
    </message>
    <message>
        <source>air run</source>
        <translation>passage à vide</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Arrêté</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6&lt;br&gt;</source>
        <translation>Piste : encre %1 à %2 mm, environ %3 mm de long et %4 mm de large (%5 carrés)%6&lt;br&gt;</translation>
    </message>
    <message>
        <source>, about %1 Ω when cured</source>
        <translation>, environ %1 Ω une fois durcie</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>carte des hauteurs %1</translation>
    </message>
    <message>
        <source>flat, no height map</source>
        <translation>plane, sans carte des hauteurs</translation>
    </message>
    <message>
        <source>Resume…</source>
        <translation>Reprendre…</translation>
    </message>
    <message>
        <source>There is no stopped job to resume.</source>
        <translation>Il n’y a aucun travail arrêté à reprendre.</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>Une exécution est en cours.</translation>
    </message>
    <message>
        <source>The job finished (%1): its checkpoint is spent, and resuming would tattoo it again.</source>
        <translation>Le travail est terminé (%1) : son point de reprise est consommé, et reprendre le tatouerait une seconde fois.</translation>
    </message>
    <message>
        <source>time unknown</source>
        <translation>heure inconnue</translation>
    </message>
    <message>
        <source>Cannot resume: %1.</source>
        <translation>Reprise impossible : %1.</translation>
    </message>
    <message>
        <source>Connect to the machine the job stopped on to resume it.</source>
        <translation>Connectez-vous à la machine sur laquelle le travail s’est arrêté pour le reprendre.</translation>
    </message>
    <message>
        <source>Continue the stopped job where it stopped</source>
        <translation>Continuer le travail arrêté là où il s’est arrêté</translation>
    </message>
    <message>
        <source>Resume ink %1 of %2 (%3) at line %4 of %5?

It stopped because: %6

The needle travels at the safe height to where it stopped; you will be asked to re-apply %3 before it tattoos again.</source>
        <translation>Reprendre l’encre %1 sur %2 (%3) à la ligne %4 sur %5 ?

Arrêt dû à : %6

L’aiguille se déplace à la hauteur de sécurité jusqu’à l’endroit de l’arrêt ; il vous sera demandé de remettre %3 avant de tatouer à nouveau.</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <source>Dry run: %1 of %2 lines checked, %3 elapsed</source>
        <translation>Marche à vide : %1 lignes sur %2 vérifiées, %3 écoulé</translation>
    </message>
    <message>
        <source>Frame: %1 of %2 lines, %3 elapsed</source>
        <translation>Cadre : %1 lignes sur %2, %3 écoulé</translation>
    </message>
    <message>
        <source>Air run: %1 of %2 lines, %3 elapsed, about %4 left</source>
        <translation>Passage à vide : %1 lignes sur %2, %3 écoulé, environ %4 restant</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Démarrage…</translation>
    </message>
    <message>
        <source>Work zero set where the needle is: X, Y and Z read 0 from here (G10 L20 P1); the job&apos;s placement on the bed is measured from this point.</source>
        <translation>Zéro pièce fixé là où se trouve l’aiguille : X, Y et Z valent 0 à partir d’ici (G10 L20 P1) ; la place du travail sur le plateau se mesure depuis ce point.</translation>
    </message>
    <message>
        <source>Hold to jog %1; release to stop</source>
        <translation>Maintenez pour déplacer en %1 ; relâchez pour arrêter</translation>
    </message>
    <message>
        <source>Writing %1 into the controller.</source>
        <translation>Écriture de %1 dans le contrôleur.</translation>
    </message>
    <message>
        <source>This job stopped part-way and can be resumed (Resume). Tattoo starts it again from its first line, and its checkpoint is then spent.</source>
        <translation>Cette tâche s’est arrêtée en cours de route et peut être reprise (Reprendre). Tatouer la recommence à sa première ligne, et son point de reprise est alors consommé.</translation>
    </message>
    <message>
        <source>This job was tattooed before (%1). Tattoo starts it again from its first line, over what it tattooed.</source>
        <translation>Cette tâche a déjà été tatouée (%1). Tatouer la recommence à sa première ligne, par-dessus ce qu’elle a tatoué.</translation>
    </message>
    <message>
        <source>this job</source>
        <translation>cette tâche</translation>
    </message>
    <message>
        <source>about %1 on this controller; the profile says %2</source>
        <translation>environ %1 sur ce contrôleur ; le profil indique %2</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, %3)</source>
        <translation>Travail : %1 (%2 encres, %3)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MainWindow</name>
    <message>
        <source>The client&apos;s skin (substrate)</source>
        <translation>La peau du client (support)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
    <message>
        <source>Stop computing the preview</source>
        <translation>Arrêter le calcul de l’aperçu</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Appareil : %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Fichiers &amp;récents</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Load &amp;Skin File…</source>
        <translation>Charger un fichier de &amp;peau…</translation>
    </message>
    <message>
        <source>Load Skin (Substrate) File</source>
        <translation>Charger un fichier de peau (support)</translation>
    </message>
    <message>
        <source>Substrates (*.json);;All files (*)</source>
        <translation>Supports (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Load &amp;Device File…</source>
        <translation>Charger un fichier d’&amp;appareil…</translation>
    </message>
    <message>
        <source>Load Device File</source>
        <translation>Charger un fichier d’appareil</translation>
    </message>
    <message>
        <source>Devices (*.json);;All files (*)</source>
        <translation>Appareils (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Édition</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Aide</translation>
    </message>
    <message>
        <source>&amp;About Skin-Screen Studio</source>
        <translation>À &amp;propos de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>About Skin-Screen Studio</source>
        <translation>À propos de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predicts how a colour tattoo will look on a given skin (Kubelka–Munk with the skin as one more ink) and prepares it for a CNC tattoo machine.&lt;/p&gt;&lt;p&gt;The bundled device is a virtual reference until you calibrate your own machine.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Prédit l’aspect d’un tatouage en couleur sur une peau donnée (Kubelka-Munk, la peau étant une encre de plus) et le prépare pour une machine à tatouer CNC.&lt;/p&gt;&lt;p&gt;L’appareil fourni est une référence virtuelle jusqu’à ce que vous étalonniez votre propre machine.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Skin: </source>
        <translation>Peau : </translation>
    </message>
    <message>
        <source>Cannot load device</source>
        <translation>Impossible de charger l’appareil</translation>
    </message>
    <message>
        <source>Sample design. Open your own with File ▸ Open or drop it here.</source>
        <translation>Motif d’exemple. Ouvrez le vôtre avec Fichier ▸ Ouvrir ou déposez-le ici.</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gamut</translation>
    </message>
    <message>
        <source>How colours the skin cannot show are brought into its gamut</source>
        <translation>Comment les couleurs que la peau ne peut pas montrer sont ramenées dans son gamut</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Côte à côte</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Partagé</translation>
    </message>
    <message>
        <source>Toggle</source>
        <translation>Bascule</translation>
    </message>
    <message>
        <source>Out of gamut</source>
        <translation>Hors gamut</translation>
    </message>
    <message>
        <source>ΔE00 heat map</source>
        <translation>Carte thermique des ΔE00</translation>
    </message>
    <message>
        <source> Mapping: </source>
        <translation> Mappage : </translation>
    </message>
    <message>
        <source> View: </source>
        <translation> Vue : </translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;High-Accuracy Preview (65³ LUT)</source>
        <translation>Aperçu &amp;haute précision (LUT 65³)</translation>
    </message>
    <message>
        <source>Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction</source>
        <translation>Calculer l’aperçu sur une grille 65³ : plus lent à préparer, plus proche de la prédiction exacte</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Outils</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>É&amp;talonner…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Calibrate the machine and inks, or add a skin, from measured patches</source>
        <translation>Étalonner la machine et les encres, ou ajouter une peau, à partir de plages mesurées</translation>
    </message>
    <message>
        <source>Prepare &amp;Tattoo Job…</source>
        <translation>Préparer le travail de &amp;tatouage…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <source>Size and place the design on the bed, plan the toolpaths and see the time</source>
        <translation>Dimensionner et placer le motif sur le plateau, planifier les trajectoires et voir la durée</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Machine</translation>
    </message>
    <message>
        <source>The job could not be saved for the machine: %1</source>
        <translation>Le travail n’a pas pu être enregistré pour la machine : %1</translation>
    </message>
    <message>
        <source>Job ready in the Machine panel (%1).</source>
        <translation>Travail prêt dans le panneau Machine (%1).</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Ouvrir…</translation>
    </message>
    <message>
        <source>Open Design or Project</source>
        <translation>Ouvrir un motif ou un projet</translation>
    </message>
    <message>
        <source>Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</source>
        <translation>Motifs et projets (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</translation>
    </message>
    <message>
        <source>Open a design to start a new project, or a saved project</source>
        <translation>Ouvrir un motif pour commencer un nouveau projet, ou un projet enregistré</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>&amp;Enregistrer le projet</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Enregistrer le projet &amp;sous…</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Enregistrer le projet</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>E&amp;xporter</translation>
    </message>
    <message>
        <source>Soft-Proof &amp;LUT (.cube)…</source>
        <translation>&amp;LUT d’épreuvage (.cube)…</translation>
    </message>
    <message>
        <source>Load &amp;Machine Profile…</source>
        <translation>Charger un profil de &amp;machine…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Charger un profil de machine</translation>
    </message>
    <message>
        <source>Machine profiles (*.json);;All files (*)</source>
        <translation>Profils de machine (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Impossible de charger le profil de machine</translation>
    </message>
    <message>
        <source>%1[*] on %2 — Skin-Screen Studio</source>
        <translation>%1[*] sur %2 — Skin-Screen Studio</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Peau</translation>
    </message>
    <message>
        <source>Import Measured Skin Spectrum</source>
        <translation>Importer un spectre de peau mesuré</translation>
    </message>
    <message>
        <source>Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)</source>
        <translation>Mesures spectrales (*.txt *.cgats *.ti3 *.it8);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>&amp;Skin</source>
        <translation>&amp;Peau</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Choisir d’après une &amp;photo…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Import Measured &amp;Spectrum…</source>
        <translation>Importer un &amp;spectre mesuré…</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Charger un &amp;fichier de peau…</translation>
    </message>
    <message>
        <source>&amp;Prediction (16-bit PNG/TIFF)…</source>
        <translation>&amp;Prédiction (PNG/TIFF 16 bits)…</translation>
    </message>
    <message>
        <source>&amp;Ink Maps (concentration and liftoff, 16-bit TIFF)…</source>
        <translation>&amp;Cartes d’encre (concentration et liftoff, TIFF 16 bits)…</translation>
    </message>
    <message>
        <source>Export Ink Maps into</source>
        <translation>Exporter les cartes d’encre dans</translation>
    </message>
    <message>
        <source>Tattoo &amp;Job…</source>
        <translation>&amp;Travail de tatouage…</translation>
    </message>
    <message>
        <source>Prepare the job, then save it or export plain G-code from the dialog</source>
        <translation>Préparer le travail, puis l’enregistrer ou exporter du G-code brut depuis la boîte de dialogue</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>Zoom &amp;avant</translation>
    </message>
    <message>
        <source>Ctrl+=</source>
        <translation>Ctrl+=</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>Zoom a&amp;rrière</translation>
    </message>
    <message>
        <source>&amp;Fit in Window</source>
        <translation>&amp;Ajuster à la fenêtre</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (1:1)</source>
        <translation>Pixels &amp;réels (1:1)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>Show &amp;Ruler (mm)</source>
        <translation>Afficher la &amp;règle (mm)</translation>
    </message>
    <message>
        <source>A ruler in mm at the tattoo&apos;s size on the bed (Prepare Tattoo Job sets the size)</source>
        <translation>Une règle en mm à la taille du tatouage sur le plateau (Préparer le travail de tatouage fixe la taille)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Préférences…</translation>
    </message>
    <message>
        <source>Preferences saved; they apply to new projects (the language after a restart).</source>
        <translation>Préférences enregistrées ; elles s’appliquent aux nouveaux projets (la langue après un redémarrage).</translation>
    </message>
    <message>
        <source>Recolour</source>
        <translation>Recolorer</translation>
    </message>
    <message>
        <source>&amp;Recoloured Design (PNG/TIFF)…</source>
        <translation>Motif &amp;recoloré (PNG/TIFF)…</translation>
    </message>
    <message>
        <source>The design with the colours changed in the Recolour panel, at its size, with its transparency</source>
        <translation>Le motif avec les couleurs modifiées dans le panneau Recolorer, à sa taille, avec sa transparence</translation>
    </message>
    <message>
        <source>Cover-up</source>
        <translation>Recouvrement</translation>
    </message>
    <message>
        <source>Plan a C&amp;over-up…</source>
        <translation>Planifier un rec&amp;ouvrement…</translation>
    </message>
    <message>
        <source>Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old</source>
        <translation>Charger l’ancien tatouage que ce motif recouvre (son motif, un fichier de travail ou une photo) et planifier la nouvelle encre sur l’ancienne</translation>
    </message>
    <message>
        <source>The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures.</source>
        <translation>Le recouvrement est encore en cours de planification ; préparez le travail quand le panneau Recouvrement affiche ses chiffres.</translation>
    </message>
    <message>
        <source>Cannot prepare the cover-up job</source>
        <translation>Impossible de préparer le travail de recouvrement</translation>
    </message>
    <message>
        <source>The cover-up has not been planned.</source>
        <translation>Le recouvrement n’a pas été planifié.</translation>
    </message>
    <message>
        <source>&amp;Replicate Skin…</source>
        <translation>&amp;Répliquer une peau…</translation>
    </message>
    <message>
        <source>Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin</source>
        <translation>Reproduire une zone de peau photographiée (grain de beauté, cicatrice, aréole, vitiligo) sur cette peau</translation>
    </message>
    <message>
        <source>&amp;Ink Lab…</source>
        <translation>Laboratoire d’&amp;encres…</translation>
    </message>
    <message>
        <source>Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows</source>
        <translation>Concevoir une nouvelle encre qui aide le plus sur cette peau (éq. 11) et voir de combien le gamut s’agrandit</translation>
    </message>
    <message>
        <source>Cannot use the image</source>
        <translation>Impossible d’utiliser l’image</translation>
    </message>
    <message>
        <source>Use %1 as the design</source>
        <translation>Utiliser %1 comme motif</translation>
    </message>
    <message>
        <source>I&amp;CC Profile for Soft-Proofing…</source>
        <translation>Profil I&amp;CC pour l’épreuvage…</translation>
    </message>
    <message>
        <source>The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity soft-proof with it in their Proof Setup</source>
        <translation>Le tatouage sur cette peau comme profil ICC de sortie : Krita, Photoshop, GIMP et Affinity font l’épreuvage écran avec lui dans leur format d’épreuve</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Impossible de charger le travail</translation>
    </message>
    <message>
        <source>Loaded the job %1 into the Machine panel</source>
        <translation>Travail %1 chargé dans le panneau Machine</translation>
    </message>
    <message>
        <source>&amp;OCIO Config (Krita, Blender)…</source>
        <translation>Configuration &amp;OCIO (Krita, Blender)…</translation>
    </message>
    <message>
        <source>Monitor profile</source>
        <translation>Profil d’écran</translation>
    </message>
    <message>
        <source>The monitor profile cannot be used: %1</source>
        <translation>Le profil d’écran est inutilisable : %1</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Panneaux</translation>
    </message>
    <message>
        <source>View &amp;Mode</source>
        <translation>&amp;Mode d’affichage</translation>
    </message>
    <message>
        <source>Alt+%1</source>
        <translation>Alt+%1</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Guide de l’utilisateur</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Raccourcis clavier</translation>
    </message>
    <message>
        <source>Ctrl+/</source>
        <translation>Ctrl+/</translation>
    </message>
    <message>
        <source>Canvas: pan</source>
        <translation>Canevas : déplacer</translation>
    </message>
    <message>
        <source>Arrow keys, Space+drag</source>
        <translation>Flèches, Espace+glisser</translation>
    </message>
    <message>
        <source>Toggle view: original / prediction</source>
        <translation>Vue alternée : original / prédiction</translation>
    </message>
    <message>
        <source>Machine: jog X/Y, Z</source>
        <translation>Machine : déplacer X/Y, Z</translation>
    </message>
    <message>
        <source>Arrow keys, Page Up/Down (held)</source>
        <translation>Flèches, Page préc./suiv. (maintenues)</translation>
    </message>
    <message>
        <source>Machine: emergency stop</source>
        <translation>Machine : arrêt d’urgence</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Raccourcis clavier</translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation>Guide de l’utilisateur</translation>
    </message>
    <message>
        <source>The user guide is missing from this build.</source>
        <translation>Le guide de l’utilisateur manque dans cette version.</translation>
    </message>
    <message>
        <source>Skin-Screen Studio User Guide</source>
        <translation>Guide de l’utilisateur de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Nouveau projet</translation>
    </message>
    <message>
        <source>Start again on the sample design with the preferences&apos; settings (asks to save changes)</source>
        <translation>Recommencer sur le motif d’exemple avec les réglages des préférences (demande s’il faut enregistrer les modifications)</translation>
    </message>
    <message>
        <source>&amp;Close Window</source>
        <translation>&amp;Fermer la fenêtre</translation>
    </message>
    <message>
        <source>Show &amp;Problem Marks</source>
        <translation>Afficher les marques de &amp;problèmes</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>Hatch the key colours that will not look right on this skin (Recolour panel)</source>
        <translation>Hachurer les couleurs clés qui ne rendront pas bien sur cette peau (panneau Recolorer)</translation>
    </message>
    <message>
        <source>Cover-up: align</source>
        <translation>Recouvrement : aligner</translation>
    </message>
    <message>
        <source>Cover-up: plan</source>
        <translation>Recouvrement : plan</translation>
    </message>
    <message>
        <source>Cover-up: plan vs rule of thumb</source>
        <translation>Recouvrement : plan contre règle empirique</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Un PDF pour le client : l&apos;essayage, le motif, ses couleurs prédites, la taille et le temps machine</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>See the predicted tattoo on a photo of the client&apos;s own skin, and send them a proof</source>
        <translation>Voir le tatouage prédit sur une photo de la peau du client et lui envoyer une épreuve</translation>
    </message>
    <message>
        <source>Clie&amp;nt Proof (PDF)…</source>
        <translation>Épreuve &amp;client (PDF)…</translation>
    </message>
    <message>
        <source>Tr&amp;y On…</source>
        <translation>&amp;Essayer…</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Essayer</translation>
    </message>
    <message>
        <source>Try on: the client&apos;s photo</source>
        <translation>Essayage : la photo du client</translation>
    </message>
    <message>
        <source>Ageing</source>
        <translation>Vieillissement</translation>
    </message>
    <message>
        <source>Ageing: in years</source>
        <translation>Vieillissement : dans des années</translation>
    </message>
    <message>
        <source>&amp;Ageing…</source>
        <translation>&amp;Vieillissement…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Y</source>
        <translation>Ctrl+Shift+Y</translation>
    </message>
    <message>
        <source>See how the tattoo will look in 5, 10 or 20 years, and which details will not last</source>
        <translation>Voir à quoi ressemblera le tatouage dans 5, 10 ou 20 ans, et quels détails ne tiendront pas</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PhotoPickView</name>
    <message>
        <source>Open a photo of the client&apos;s skin</source>
        <translation>Ouvrir une photo de la peau du client</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreferencesDialog</name>
    <message>
        <source>Browse…</source>
        <translation>Parcourir…</translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation>Fourni</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Préférences</translation>
    </message>
    <message>
        <source>the bundled reference device</source>
        <translation>l’appareil de référence fourni</translation>
    </message>
    <message>
        <source>the default machine profile</source>
        <translation>le profil de machine par défaut</translation>
    </message>
    <message>
        <source>Default &amp;device:</source>
        <translation>&amp;Appareil par défaut :</translation>
    </message>
    <message>
        <source>Default Device</source>
        <translation>Appareil par défaut</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Appareils (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;machine profile:</source>
        <translation>Profil de &amp;machine par défaut :</translation>
    </message>
    <message>
        <source>Default Machine Profile</source>
        <translation>Profil de machine par défaut</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Profils de machine (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;mapping:</source>
        <translation>Ma&amp;ppage par défaut :</translation>
    </message>
    <message>
        <source>Standard (33³ LUT)</source>
        <translation>Standard (LUT 33³)</translation>
    </message>
    <message>
        <source>High accuracy (65³ LUT, slower)</source>
        <translation>Haute précision (LUT 65³, plus lent)</translation>
    </message>
    <message>
        <source>&amp;Preview:</source>
        <translation>A&amp;perçu :</translation>
    </message>
    <message>
        <source>Millimetres</source>
        <translation>Millimètres</translation>
    </message>
    <message>
        <source>Inches</source>
        <translation>Pouces</translation>
    </message>
    <message>
        <source>Ruler &amp;units:</source>
        <translation>&amp;Unités de la règle :</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Langue du système</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Langue :</translation>
    </message>
    <message>
        <source>A new language applies when the studio is restarted. Devices, profiles, mapping and preview apply to new projects.</source>
        <translation>Une nouvelle langue s’applique au redémarrage du studio. Appareils, profils, mappage et aperçu s’appliquent aux nouveaux projets.</translation>
    </message>
    <message>
        <source>System (sRGB when the system reports none)</source>
        <translation>Système (sRGB si le système n’en indique aucun)</translation>
    </message>
    <message>
        <source>ICC profile file…</source>
        <translation>Fichier de profil ICC…</translation>
    </message>
    <message>
        <source>Monitor Profile</source>
        <translation>Profil d’écran</translation>
    </message>
    <message>
        <source>ICC profiles (*.icc *.icm)</source>
        <translation>Profils ICC (*.icc *.icm)</translation>
    </message>
    <message>
        <source>The colour space of your monitor: the design and the prediction are converted to it before they are shown, so that a wide-gamut or calibrated display shows them right.</source>
        <translation>L’espace colorimétrique de votre écran : le motif et la prédiction y sont convertis avant l’affichage, pour qu’un écran à large gamut ou étalonné les montre justes.</translation>
    </message>
    <message>
        <source>M&amp;onitor profile:</source>
        <translation>Profil d’éc&amp;ran :</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreflightDialog</name>
    <message>
        <source>Before Tattooing: %1</source>
        <translation>Avant de tatouer : %1</translation>
    </message>
    <message>
        <source>This job will not run:</source>
        <translation>Cette tâche ne s’exécutera pas :</translation>
    </message>
    <message>
        <source>Not connected: its settings are checked when the job starts.</source>
        <translation>Non connecté : ses réglages sont vérifiés au démarrage de la tâche.</translation>
    </message>
    <message>
        <source>Its travel, rates and accelerations ($$) fit the job.</source>
        <translation>Sa course, ses vitesses et ses accélérations ($$) conviennent à la tâche.</translation>
    </message>
    <message>
        <source>Notes on the timing:</source>
        <translation>Remarques sur la durée :</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Contrôleur</translation>
    </message>
    <message>
        <source>On the bed</source>
        <translation>Sur le plateau</translation>
    </message>
    <message>
        <source>The design covers X %1–%2 mm and Y %3–%4 mm of the %5 × %6 mm bed (%7 × %8 mm).</source>
        <translation>Le motif couvre X %1–%2 mm et Y %3–%4 mm du plateau de %5 × %6 mm (%7 × %8 mm).</translation>
    </message>
    <message>
        <source>Ink</source>
        <translation>Encre</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Durée</translation>
    </message>
    <message>
        <source>Tattooing</source>
        <translation>Tatouage</translation>
    </message>
    <message>
        <source>Onto and off the skin</source>
        <translation>Vers la peau et retour</translation>
    </message>
    <message>
        <source>Hovering</source>
        <translation>En survol</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 of machine time&lt;/b&gt; (travel and spin-up %2), plus applying and cleaning each ink: %3 pauses.</source>
        <translation>&lt;b&gt;Environ %1 de temps machine&lt;/b&gt; (déplacements et démarrage %2), plus l’application et le nettoyage de chaque encre : %3 pauses.</translation>
    </message>
    <message>
        <source>Inks, in order</source>
        <translation>Encres, dans l’ordre</translation>
    </message>
    <message>
        <source>Surface: %1.</source>
        <translation>Surface : %1.</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>carte des hauteurs %1</translation>
    </message>
    <message>
        <source>flat, no height map: work zero is the skin surface</source>
        <translation>plane, sans carte des hauteurs : le zéro pièce est la surface de la peau</translation>
    </message>
    <message>
        <source>Liftoff %1–%2 mm, safe height %3 mm, tattooing at %4 mm/s.</source>
        <translation>Liftoff %1–%2 mm, hauteur de sécurité %3 mm, tatouage à %4 mm/s.</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long.</source>
        <translation>Piste : encre %1 à %2 mm, environ %3 mm de long.</translation>
    </message>
    <message>
        <source>Needle and surface</source>
        <translation>Aiguille et surface</translation>
    </message>
    <message>
        <source>This job before</source>
        <translation>Cette tâche auparavant</translation>
    </message>
    <message>
        <source>Checklist</source>
        <translation>Liste de contrôle</translation>
    </message>
    <message>
        <source>Work zero is set on the skin surface at the design&apos;s origin</source>
        <translation>Le zéro pièce est réglé sur la surface de la peau, à l’origine du motif</translation>
    </message>
    <message>
        <source>The skin is fixed and cannot move</source>
        <translation>La peau est fixée et ne peut pas bouger</translation>
    </message>
    <message>
        <source>The first ink (%1) is in the cartridge</source>
        <translation>La première encre (%1) est dans la cartouche</translation>
    </message>
    <message>
        <source>&amp;Start Tattooing</source>
        <translation>&amp;Commencer le tatouage</translation>
    </message>
    <message>
        <source>The controller refuses this job (see above)</source>
        <translation>Le contrôleur refuse cette tâche (voir ci-dessus)</translation>
    </message>
    <message>
        <source>Tick every item of the checklist first</source>
        <translation>Cochez d’abord chaque point de la liste</translation>
    </message>
    <message>
        <source>On the connected controller: %1.</source>
        <translation>Sur le contrôleur connecté : %1.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreviewController</name>
    <message>
        <source>Preparing %1 on %2…</source>
        <translation>Préparation de %1 sur %2…</translation>
    </message>
    <message>
        <source>Preview cancelled.</source>
        <translation>Aperçu annulé.</translation>
    </message>
    <message>
        <source>%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin&apos;s gamut</source>
        <translation>%1 sur %2 : ΔE00 moyenne %3, écart type %4, max. %5 ; %6 % de la surface encrée est hors du gamut de cette peau</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ProgressRow</name>
    <message>
        <source>Cancel</source>
        <translation>Annuler</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourController</name>
    <message numerus="yes">
        <source>%n key colour(s) in %1 triad(s); %2 % of the pixels farther than 10 ΔE00 from their sail</source>
        <translation>
            <numerusform>%n couleur clé dans %1 triade(s) ; %2 % des pixels à plus de 10 ΔE00 de leur voile</numerusform>
            <numerusform>%n couleurs clés dans %1 triade(s) ; %2 % des pixels à plus de 10 ΔE00 de leur voile</numerusform>
        </translation>
    </message>
    <message>
        <source>Pick an inked pixel of the design.</source>
        <translation>Choisissez un pixel encré du motif.</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Attendez que l’aperçu soit calculé.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourPanel</name>
    <message>
        <source>will not show</source>
        <translation>n’apparaîtra pas</translation>
    </message>
    <message>
        <source>shifted</source>
        <translation>décalée</translation>
    </message>
    <message>
        <source>merges with another key</source>
        <translation>se confond avec une autre couleur clé</translation>
    </message>
    <message>
        <source>Fitting the design&apos;s key colours…</source>
        <translation>Ajustement des couleurs clés du motif…</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Clé</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>Part</translation>
    </message>
    <message>
        <source>On this skin</source>
        <translation>Sur cette peau</translation>
    </message>
    <message>
        <source>Each key colour of the design: left half as drawn, right half as it will look healed on this skin. Click one, or click the design, to get replacements.</source>
        <translation>Chaque couleur clé du motif : moitié gauche telle que dessinée, moitié droite telle qu’elle apparaîtra cicatrisée sur cette peau. Cliquez sur l’une d’elles, ou sur le motif, pour obtenir des remplacements.</translation>
    </message>
    <message>
        <source> ΔE00</source>
        <translation> ΔE00</translation>
    </message>
    <message>
        <source>How different from the old colour a replacement must be</source>
        <translation>De combien un remplacement doit différer de l’ancienne couleur</translation>
    </message>
    <message>
        <source>How far from the bare skin a replacement must be to show</source>
        <translation>À quelle distance de la peau nue un remplacement doit être pour apparaître</translation>
    </message>
    <message>
        <source>Differ from the old colour by:</source>
        <translation>Différer de l’ancienne couleur de :</translation>
    </message>
    <message>
        <source>Stand out from the skin by:</source>
        <translation>Se détacher de la peau de :</translation>
    </message>
    <message>
        <source>Pick Colour…</source>
        <translation>Choisir une couleur…</translation>
    </message>
    <message>
        <source>Choose a colour by hand; it is taken to the nearest colour the inks make on this skin</source>
        <translation>Choisir une couleur à la main ; la couleur la plus proche que les encres produisent sur cette peau est retenue</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Réinitialiser les couleurs</translation>
    </message>
    <message>
        <source>Back to the design&apos;s own colours</source>
        <translation>Revenir aux couleurs d’origine du motif</translation>
    </message>
    <message>
        <source>(waiting for the preview)</source>
        <translation>(en attente de l’aperçu)</translation>
    </message>
    <message>
        <source>shows (%1 ΔE00 from the skin)</source>
        <translation>apparaît (%1 ΔE00 de la peau)</translation>
    </message>
    <message numerus="yes">
        <source>%n key colour(s) will not look right on this skin (hatched on the canvas). Click one to get replacements.</source>
        <translation>
            <numerusform>%n couleur clé n’aura pas le bon aspect sur cette peau (hachurée sur le canevas). Cliquez dessus pour obtenir des remplacements.</numerusform>
            <numerusform>%n couleurs clés n’auront pas le bon aspect sur cette peau (hachurées sur le canevas). Cliquez sur l’une d’elles pour obtenir des remplacements.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click a key colour, here or on the design, for replacements.</source>
        <translation>Cliquez sur une couleur clé, ici ou sur le motif, pour obtenir des remplacements.</translation>
    </message>
    <message>
        <source>No replacement: %1</source>
        <translation>Aucun remplacement : %1</translation>
    </message>
    <message>
        <source>Replacements for %1 (hover to preview, click to use):</source>
        <translation>Remplacements pour %1 (survolez pour prévisualiser, cliquez pour utiliser) :</translation>
    </message>
    <message>
        <source>Click a key colour first.</source>
        <translation>Cliquez d’abord sur une couleur clé.</translation>
    </message>
    <message>
        <source>Colour for %1 (the nearest the inks make on this skin is used)</source>
        <translation>Couleur pour %1 (la plus proche que les encres produisent sur cette peau est utilisée)</translation>
    </message>
    <message>
        <source>Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).</source>
        <translation>%1 peint : la couleur la plus proche du choix que cette peau montre (à %2 ΔE00 de lui).</translation>
    </message>
    <message>
        <source>Every key colour shows on this skin: as the preview maps it into what the inks make here, none is lost on the skin or merges with another, and none moves more than %1 ΔE00 (the largest move is %2 ΔE00).</source>
        <translation>Chaque couleur clé apparaît sur cette peau : telle que l’aperçu la ramène à ce que les encres donnent ici, aucune ne se perd sur la peau ni ne se confond avec une autre, et aucune ne se déplace de plus de %1 ΔE00 (le plus grand déplacement est de %2 ΔE00).</translation>
    </message>
    <message>
        <source>%1 (Σ %2)</source>
        <translation>%1 (Σ %2)</translation>
    </message>
    <message>
        <source>Paint %1; it shows as L* %2 a* %3 b* %4.
Score %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys; equal scores are ranked by the sum of the harmonies (%9).
%7 ΔE00 from the old colour, %8 ΔE00 from the skin.</source>
        <translation>Peignez %1 ; il apparaît comme L* %2 a* %3 b* %4.
Score %5 (éq. 9) : %6 paires harmonieuses avec la peau et les autres couleurs clés ; à score égal, la somme des harmonies départage (%9).
%7 ΔE00 de l’ancienne couleur, %8 ΔE00 de la peau.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ReplicateDialog</name>
    <message>
        <source>Replicate Skin on %1</source>
        <translation>Répliquer une peau sur %1</translation>
    </message>
    <message>
        <source>Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance the photo (optional).</source>
        <translation>Chargez une photo de la zone de peau à reproduire. Cliquez sur une carte blanche ou grise de la photo pour équilibrer ses blancs (facultatif).</translation>
    </message>
    <message>
        <source>Photo (white-balanced)</source>
        <translation>Photo (balance des blancs faite)</translation>
    </message>
    <message>
        <source>Predicted on the skin</source>
        <translation>Prédiction sur la peau</translation>
    </message>
    <message>
        <source>ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)</source>
        <translation>ΔE00 (bleu 0, vert 2, jaune 5, rouge ≥ 10)</translation>
    </message>
    <message>
        <source>Load Photo…</source>
        <translation>Charger une photo…</translation>
    </message>
    <message>
        <source>Replicate</source>
        <translation>Répliquer</translation>
    </message>
    <message>
        <source>Use as Design</source>
        <translation>Utiliser comme motif</translation>
    </message>
    <message>
        <source>Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it</source>
        <translation>Faire de la photo équilibrée le motif ; Préparer le tatouage écrit alors le travail qui la tatoue</translation>
    </message>
    <message>
        <source>Photo of the Skin</source>
        <translation>Photo de la peau</translation>
    </message>
    <message>
        <source>Cannot open the photo</source>
        <translation>Impossible d’ouvrir la photo</translation>
    </message>
    <message>
        <source>White reference at %1, %2. Click elsewhere to move it.</source>
        <translation>Référence de blanc en %1, %2. Cliquez ailleurs pour la déplacer.</translation>
    </message>
    <message>
        <source>Replicating…</source>
        <translation>Réplication…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Annulé.</translation>
    </message>
    <message>
        <source>&lt;b&gt;ΔE00 of the prediction against the photo&lt;/b&gt;: mean %1, std %2, max %3 over %4 pixels.&lt;br&gt;Outside the shadows below the gamut&apos;s L* %5 (%6 % of the pixels, which no ink reaches): mean %7, std %8, max %9.</source>
        <translation>&lt;b&gt;ΔE00 de la prédiction par rapport à la photo&lt;/b&gt; : moyenne %1, écart type %2, max. %3 sur %4 pixels.&lt;br&gt;Hors des ombres sous le L* %5 du gamut (%6 % des pixels, qu’aucune encre n’atteint) : moyenne %7, écart type %8, max. %9.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinFromPhotoDialog</name>
    <message>
        <source>Pick the Skin from a Photo</source>
        <translation>Choisir la peau d’après une photo</translation>
    </message>
    <message>
        <source>Open Photo…</source>
        <translation>Ouvrir une photo…</translation>
    </message>
    <message>
        <source>Open Photo</source>
        <translation>Ouvrir une photo</translation>
    </message>
    <message>
        <source>Pick &amp;bare skin</source>
        <translation>Choisir la peau &amp;nue</translation>
    </message>
    <message>
        <source>Pick a &amp;white or grey reference (optional)</source>
        <translation>Choisir une référence &amp;blanche ou grise (facultatif)</translation>
    </message>
    <message>
        <source>No Reference</source>
        <translation>Aucune référence</translation>
    </message>
    <message>
        <source>Click or drag over bare skin in the photo.</source>
        <translation>Cliquez ou faites glisser sur de la peau nue dans la photo.</translation>
    </message>
    <message>
        <source>Client skin</source>
        <translation>Peau du client</translation>
    </message>
    <message>
        <source>The name of this skin in the studio and in the project</source>
        <translation>Le nom de cette peau dans le studio et dans le projet</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nom :</translation>
    </message>
    <message>
        <source>Use This Skin</source>
        <translation>Utiliser cette peau</translation>
    </message>
    <message>
        <source>Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).</source>
        <translation>Peau L* %1, a* %2, b* %3%4 (ajustement spectral à %5 ΔE00 près).</translation>
    </message>
    <message>
        <source>, white-balanced on the reference</source>
        <translation>, balance des blancs sur la référence</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinPanel</name>
    <message>
        <source>The client&apos;s skin as the studio predicts on it</source>
        <translation>La peau du client, sur laquelle le studio prédit</translation>
    </message>
    <message>
        <source>Search skins (Monk, TCS, your own)…</source>
        <translation>Rechercher des peaux (Monk, TCS, les vôtres)…</translation>
    </message>
    <message>
        <source>Click a swatch to predict on that skin</source>
        <translation>Cliquez sur une pastille pour prédire sur cette peau</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Choisir d’après une &amp;photo…</translation>
    </message>
    <message>
        <source>Click bare skin in a photo of the client (optionally a white card for white balance)</source>
        <translation>Cliquez sur de la peau nue dans une photo du client (éventuellement une carte blanche pour la balance des blancs)</translation>
    </message>
    <message>
        <source>Import &amp;Spectrum…</source>
        <translation>Importer un &amp;spectre…</translation>
    </message>
    <message>
        <source>A spectrometer&apos;s measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)</source>
        <translation>Une mesure au spectromètre de la peau nue (CGATS, i1Profiler, ArgyllCMS .ti3)</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Charger un &amp;fichier de peau…</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::StudioDocument</name>
    <message>
        <source>Sample: fish</source>
        <translation>Exemple : poisson</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ToolpathView</name>
    <message>
        <source>The job on the bed: tattooing in the ink&apos;s colour, hovering dashed, travel grey; the red cross is the machine now, the ring where the needle will be at the scrubbed time</source>
        <translation>Le travail sur le plateau : le tatouage dans la couleur de l’encre, le survol en tirets, les déplacements en gris ; la croix rouge est la machine maintenant, l’anneau où sera l’aiguille au moment choisi</translation>
    </message>
    <message>
        <source>Scrub through the shown ink&apos;s run</source>
        <translation>Parcourir le passage de l’encre affichée</translation>
    </message>
    <message>
        <source>No job</source>
        <translation>Aucun travail</translation>
    </message>
    <message>
        <source>%1 at %2 of %3</source>
        <translation>%1 à %2 sur %3</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnPanel</name>
    <message>
        <source>Open &amp;Photo…</source>
        <translation>Ouvrir une &amp;photo…</translation>
    </message>
    <message>
        <source>Draw &amp;Ruler</source>
        <translation>Tracer une &amp;règle</translation>
    </message>
    <message>
        <source>Click both ends of something of known length on the photo (a ruler held to the skin).</source>
        <translation>Cliquez les deux extrémités d&apos;un objet de longueur connue sur la photo (une règle tenue contre la peau).</translation>
    </message>
    <message>
        <source>&amp;As drawn</source>
        <translation>&amp;Tel que dessiné</translation>
    </message>
    <message>
        <source>The design&apos;s own colours instead of the prediction, to compare.</source>
        <translation>Les couleurs du motif lui-même au lieu de la prédiction, pour comparer.</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>from the ruler</source>
        <translation>d&apos;après la règle</translation>
    </message>
    <message>
        <source>The design&apos;s width on the skin (the ruler gives it when one is drawn).</source>
        <translation>La largeur du motif sur la peau (la règle la donne quand elle est tracée).</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>plat</translation>
    </message>
    <message>
        <source>The limb&apos;s radius: the design wraps round it.</source>
        <translation>Le rayon du membre : le motif s&apos;enroule autour.</translation>
    </message>
    <message>
        <source>limb along the design&apos;s height</source>
        <translation>membre le long de la hauteur du motif</translation>
    </message>
    <message>
        <source>limb along the design&apos;s width</source>
        <translation>membre le long de la largeur du motif</translation>
    </message>
    <message>
        <source>Export Client &amp;Proof…</source>
        <translation>Exporter l&apos;é&amp;preuve client…</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Un PDF pour le client : l&apos;essayage, le motif, ses couleurs prédites, la taille et le temps machine</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Largeur :</translation>
    </message>
    <message>
        <source>Bend:</source>
        <translation>Courbure :</translation>
    </message>
    <message>
        <source>Client proof written: %1</source>
        <translation>Épreuve client écrite : %1</translation>
    </message>
    <message>
        <source>Ruler</source>
        <translation>Règle</translation>
    </message>
    <message>
        <source>The length of the line you drew, in mm:</source>
        <translation>La longueur de la ligne tracée, en mm :</translation>
    </message>
    <message>
        <source>Show Design as Drawn</source>
        <translation>Montrer le motif tel que dessiné</translation>
    </message>
    <message>
        <source>Show Predicted Tattoo</source>
        <translation>Montrer le tatouage prédit</translation>
    </message>
    <message>
        <source>Open Photo of the Client&apos;s Skin</source>
        <translation>Ouvrir une photo de la peau du client</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Tous les fichiers (*)</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Essayer</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 ne peut pas être lu : %2</translation>
    </message>
    <message>
        <source>%1 is not a photo the studio can read: %2</source>
        <translation>%1 n&apos;est pas une photo que le studio sait lire : %2</translation>
    </message>
    <message>
        <source>Open Try-On Photo</source>
        <translation>Ouvrir la photo d&apos;essayage</translation>
    </message>
    <message>
        <source>Place Design on Photo</source>
        <translation>Placer le motif sur la photo</translation>
    </message>
    <message>
        <source>Open a photo of the body part where the tattoo goes.</source>
        <translation>Ouvrez une photo de la partie du corps où ira le tatouage.</translation>
    </message>
    <message>
        <source>%1 on %2: %3 × %4 mm</source>
        <translation>%1 sur %2 : %3 × %4 mm</translation>
    </message>
    <message>
        <source>%1 on %2: give the design&apos;s width or draw a ruler for its size</source>
        <translation>%1 sur %2 : indiquez la largeur du motif ou tracez une règle pour sa taille</translation>
    </message>
    <message>
        <source>The preview is not ready yet; export the proof when it shows.</source>
        <translation>L&apos;aperçu n&apos;est pas encore prêt ; exportez l&apos;épreuve quand il s&apos;affiche.</translation>
    </message>
    <message>
        <source>Export Client Proof</source>
        <translation>Exporter l&apos;épreuve client</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;PNG image (*.png)</source>
        <translation>PDF (*.pdf);;Image PNG (*.png)</translation>
    </message>
    <message>
        <source>Pick &amp;Skin from This Photo…</source>
        <translation>Prélever la &amp;peau sur cette photo…</translation>
    </message>
    <message>
        <source>The client&apos;s skin from the photo, under the design (with a white card in the photo for the white balance).</source>
        <translation>La peau du client prélevée sur la photo, sous le motif (avec une carte blanche dans la photo pour la balance des blancs).</translation>
    </message>
    <message>
        <source>Open the client&apos;s photo first.</source>
        <translation>Ouvrez d&apos;abord la photo du client.</translation>
    </message>
    <message>
        <source>%1 is larger than 32 MB; save the photo smaller.</source>
        <translation>%1 dépasse 64 Mo ; enregistrez la photo plus petite. {1 ?} {32 ?}</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnView</name>
    <message>
        <source>Drag a corner to fit the design to the body, drag inside it to move it; the wheel scales it, Shift+wheel turns it.</source>
        <translation>Faites glisser un coin pour ajuster le motif au corps, glissez à l&apos;intérieur pour le déplacer ; la molette le met à l&apos;échelle, Maj+molette le tourne.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Open a photo of the client&apos;s skin, or drop it here.</source>
        <translation>Ouvrez une photo de la peau du client ou déposez-la ici.</translation>
    </message>
</context>
</TS>
