<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>CalibrationPlots</name>
    <message>
        <source>Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)</source>
        <translation>Carta de prueba %1 de Skin-Screen, %2 parches, %3 x %4 mm (origen de la cama arriba a la izquierda)</translation>
    </message>
    <message>
        <source>Absorption K(λ)</source>
        <translation>Absorción K(λ)</translation>
    </message>
    <message>
        <source>Scattering S(λ)</source>
        <translation>Dispersión S(λ)</translation>
    </message>
    <message>
        <source>380–730 nm</source>
        <translation>380–730 nm</translation>
    </message>
    <message>
        <source>sheet</source>
        <translation>lámina</translation>
    </message>
    <message>
        <source>ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)</source>
        <translation>ΔE00 por parche: media %1, desv. %2, máx. %3 (%4 parches)</translation>
    </message>
</context>
<context>
    <name>ClientProof</name>
    <message>
        <source>A prediction by Skin-Screen Studio of the healed tattoo on this skin. Healed colours also depend on aftercare, sun and time; the photo&apos;s lighting is kept. %1</source>
        <translation>Una predicción de Skin-Screen Studio del tatuaje cicatrizado sobre esta piel. Los colores cicatrizados dependen también del cuidado, el sol y el tiempo; se conserva la iluminación de la foto. %1</translation>
    </message>
    <message>
        <source>Tattoo proof: %1</source>
        <translation>Prueba del tatuaje: %1</translation>
    </message>
    <message>
        <source>For %1</source>
        <translation>Para %1</translation>
    </message>
    <message>
        <source>On your skin, as it will heal (predicted)</source>
        <translation>Sobre tu piel, tal como cicatrizará (predicción)</translation>
    </message>
    <message>
        <source>As drawn</source>
        <translation>Tal como está dibujado</translation>
    </message>
    <message>
        <source>Predicted on %1</source>
        <translation>Predicción sobre %1</translation>
    </message>
    <message>
        <source>Size: %1 × %2 mm</source>
        <translation>Tamaño: %1 × %2 mm</translation>
    </message>
    <message>
        <source>Skin: %1 (L* %2, a* %3, b* %4)</source>
        <translation>Piel: %1 (L* %2, a* %3, b* %4)</translation>
    </message>
    <message>
        <source>Colour mapping: %1</source>
        <translation>Mapeo de color: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: %1</source>
        <translation>Tiempo de máquina estimado: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: not known</source>
        <translation>Tiempo de máquina estimado: desconocido</translation>
    </message>
    <message>
        <source>The colours: as drawn and as they will heal on %1</source>
        <translation>Los colores: tal como están dibujados y como cicatrizarán sobre %1</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin.</source>
        <translation>Todos los colores del diseño se ven sobre esta piel.</translation>
    </message>
    <message>
        <source>Colours that will not heal as drawn on this skin: %1 of %2. The artist can propose others that show.</source>
        <translation>Colores que no cicatrizarán como están dibujados sobre esta piel: %1 de %2. El artista puede proponer otros que se vean.</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): shows</source>
        <translation>%1 (%2 % del diseño): se ve</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): a problem hue</source>
        <translation>%1 (%2 % del diseño): un tono problemático</translation>
    </message>
    <message>
        <source>Left: the colour as drawn. Right: as it is predicted to heal on this skin.</source>
        <translation>Izquierda: el color tal como está dibujado. Derecha: como se predice que cicatrizará sobre esta piel.</translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message>
        <source>Use skin %1</source>
        <translation>Usar la piel %1</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Abrir %1</translation>
    </message>
    <message>
        <source>Use device %1</source>
        <translation>Usar el dispositivo %1</translation>
    </message>
    <message>
        <source>High-accuracy preview</source>
        <translation>Vista previa de alta precisión</translation>
    </message>
    <message>
        <source>Standard preview</source>
        <translation>Vista previa estándar</translation>
    </message>
    <message>
        <source>Use machine profile %1</source>
        <translation>Usar el perfil de máquina %1</translation>
    </message>
    <message>
        <source>Place the tattoo (%1 mm wide)</source>
        <translation>Colocar el tatuaje (%1 mm de ancho)</translation>
    </message>
    <message>
        <source>Use %1 mapping</source>
        <translation>Usar el mapeo %1</translation>
    </message>
    <message>
        <source>Change skin to %1</source>
        <translation>Cambiar la piel a %1</translation>
    </message>
    <message>
        <source>Recolour %1 → %2</source>
        <translation>Recolorear %1 → %2</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Restablecer colores</translation>
    </message>
</context>
<context>
    <name>DesignLoader</name>
    <message>
        <source>&apos;%1&apos; is not a valid SVG drawing.</source>
        <translation>«%1» no es un dibujo SVG válido.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 64 MB.</source>
        <translation>«%1» ocupa más de 64 MB.</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>No se puede abrir «%1»: %2</translation>
    </message>
    <message>
        <source>Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;All files (*)</source>
        <translation>Diseños (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Cannot unpack the design &apos;%1&apos;: %2</source>
        <translation>No se puede desempaquetar el diseño «%1»: %2</translation>
    </message>
    <message>
        <source>The linked design &apos;%1&apos; has changed since the project was saved; the project now uses the file as it is.</source>
        <translation>El diseño vinculado «%1» ha cambiado desde que se guardó el proyecto; el proyecto usa ahora el archivo tal como está.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>No se puede leer «%1»: %2</translation>
    </message>
    <message>
        <source>The trace &apos;%1&apos; is %2 × %3, not the design&apos;s shape (%4 × %5): draw it on the design&apos;s canvas.</source>
        <translation>La pista «%1» mide %2 × %3, no la forma del diseño (%4 × %5): dibújela sobre el lienzo del diseño.</translation>
    </message>
    <message>
        <source>it has no colour space &apos;%1&apos;</source>
        <translation>no tiene el espacio de color «%1»</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as &apos;%3&apos; of the built-in config.</source>
        <translation>La configuración de OpenColorIO «%1» no se puede usar (%2); el diseño se lee como «%3» de la configuración integrada.</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as its file says.</source>
        <translation>La configuración de OpenColorIO «%1» no se puede usar (%2); el diseño se lee como indica su archivo.</translation>
    </message>
    <message>
        <source>The built-in OpenColorIO config has no colour space &apos;%1&apos;; the design is read as its file says.</source>
        <translation>La configuración integrada de OpenColorIO no tiene el espacio de color «%1»; el diseño se lee como indica su archivo.</translation>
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
        <translation>%1 (● = piel desnuda)</translation>
    </message>
    <message>
        <source>dashed: sRGB</source>
        <translation>discontinua: sRGB</translation>
    </message>
    <message>
        <source>Gamut, a*b* projection</source>
        <translation>Gama, proyección a*b*</translation>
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
        <translation>Directo</translation>
    </message>
    <message>
        <source>White-point adapted</source>
        <translation>Adaptado al punto blanco</translation>
    </message>
    <message>
        <source>Substrate morphing</source>
        <translation>Transformación del sustrato</translation>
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
        <translation>Sin mapeo (solo separación)</translation>
    </message>
</context>
<context>
    <name>Preferences</name>
    <message>
        <source>A default in Preferences was skipped: %1</source>
        <translation>Se omitió un valor predeterminado de Preferencias: %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Skin-Screen Studio: predict and fabricate colour tattoos on any skin.
For the headless tools, run &apos;skinscreen --help&apos;.</source>
        <translation>Skin-Screen Studio: predecir y fabricar tatuajes en color sobre cualquier piel.
Para las herramientas de línea de órdenes, ejecute «skinscreen --help».</translation>
    </message>
    <message>
        <source>Skin to start on (library id).</source>
        <translation>Piel con la que empezar (id de la biblioteca).</translation>
    </message>
    <message>
        <source>Save a screenshot of the window once the preview is ready, then quit.</source>
        <translation>Guardar una captura de la ventana cuando la vista previa esté lista y salir.</translation>
    </message>
    <message>
        <source>Pick the key colour at design pixel X,Y in the Recolour panel once the preview is ready (for --screenshot).</source>
        <translation>Elegir el color clave en el píxel X,Y del diseño en el panel Recolorear cuando la vista previa esté lista (para --screenshot).</translation>
    </message>
    <message>
        <source>Plan a cover-up over this old tattoo (its design, a job file, or with --old-photo a photo of it healed).</source>
        <translation>Planificar un tapado sobre este tatuaje antiguo (su diseño, un archivo de trabajo o, con --old-photo, una foto del tatuaje cicatrizado).</translation>
    </message>
    <message>
        <source>The --coverup file is a photo of the healed tattoo.</source>
        <translation>El archivo de --coverup es una foto del tatuaje cicatrizado.</translation>
    </message>
    <message>
        <source>Design, project (.skinscreen) or tattoo job to open (optional).</source>
        <translation>Diseño, proyecto (.skinscreen) o trabajo de tatuaje que abrir (opcional).</translation>
    </message>
    <message>
        <source>Try the design on this photo of the client&apos;s skin (Tools ▸ Try On…).</source>
        <translation>Probar el diseño en esta foto de la piel del cliente (Herramientas ▸ Probar…).</translation>
    </message>
    <message>
        <source>Start in this view mode: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on or ageing.</source>
        <translation>Empezar en este modo de vista: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on o ageing.</translation>
    </message>
</context>
<context>
    <name>skinscreen</name>
    <message>
        <source>calibration cancelled; nothing was changed</source>
        <translation>calibración cancelada; no se cambió nada</translation>
    </message>
    <message>
        <source>%1:%2: SAMPLE_ID &apos;%3&apos; is not a patch of the %4 target; is this the measurement of another target?</source>
        <translation>%1:%2: SAMPLE_ID «%3» no es un parche de la carta %4; ¿es la medición de otra carta?</translation>
    </message>
    <message>
        <source>%1: %2 patch(es) of the %3 target are not measured (%4); measure every patch, then import again</source>
        <translation>%1: %2 parche(s) de la carta %3 no están medidos (%4); mida todos los parches y vuelva a importar</translation>
    </message>
    <message>
        <source>Eq. 4 needs measurements of the primaries target</source>
        <translation>la Ec. 4 necesita mediciones de la carta de primarios</translation>
    </message>
    <message>
        <source>the target has %1 inks but the prior device %2</source>
        <translation>la carta tiene %1 tintas, pero el dispositivo anterior %2</translation>
    </message>
    <message>
        <source>Eq. 4 needs the bare substrate patch</source>
        <translation>la Ec. 4 necesita el parche del sustrato desnudo</translation>
    </message>
    <message>
        <source>Eq. 4 needs every ink alone at its strongest level</source>
        <translation>la Ec. 4 necesita cada tinta sola en su nivel más fuerte</translation>
    </message>
    <message>
        <source>too few patches for Eq. 4: %1</source>
        <translation>muy pocos parches para la Ec. 4: %1</translation>
    </message>
    <message>
        <source>the ink fit (Eq. 4) did not converge within %1 iterations from any of %2 starts (%3); the current device is unchanged. Check that the measurements belong to this target and its liftoffs, or allow more iterations</source>
        <translation>el ajuste de tintas (Ec. 4) no convergió en %1 iteraciones desde ninguno de los %2 puntos de partida (%3); el dispositivo actual no cambia. Compruebe que las mediciones corresponden a esta carta y sus liftoffs, o permita más iteraciones</translation>
    </message>
    <message>
        <source>no target</source>
        <translation>no hay carta</translation>
    </message>
    <message>
        <source>cross-validation needs at least 2 folds</source>
        <translation>la validación cruzada necesita al menos 2 particiones</translation>
    </message>
    <message>
        <source>fewer patches than folds</source>
        <translation>menos parches que particiones</translation>
    </message>
    <message>
        <source>Eq. 5 needs measurements of the ramps target</source>
        <translation>la Ec. 5 necesita mediciones de la carta de rampas</translation>
    </message>
    <message>
        <source>the ramps target and the device have different inks</source>
        <translation>la carta de rampas y el dispositivo tienen tintas distintas</translation>
    </message>
    <message>
        <source>the liftoff model of ink %1 could not be fitted: its ramp must show less ink at larger liftoffs over at least three patches; the device is unchanged</source>
        <translation>no se pudo ajustar el modelo de liftoff de la tinta %1: su rampa debe mostrar menos tinta con mayor liftoff en al menos tres parches; el dispositivo no cambia</translation>
    </message>
    <message>
        <source>Eq. 6 needs measurements of the skin target</source>
        <translation>la Ec. 6 necesita mediciones de la carta de piel</translation>
    </message>
    <message>
        <source>the skin target and the device have different inks</source>
        <translation>la carta de piel y el dispositivo tienen tintas distintas</translation>
    </message>
    <message>
        <source>the skin target has no bare patch</source>
        <translation>la carta de piel no tiene parche desnudo</translation>
    </message>
    <message>
        <source>the skin fit (Eq. 6) did not converge (%1); the library is unchanged</source>
        <translation>el ajuste de la piel (Ec. 6) no convergió (%1); la biblioteca no cambia</translation>
    </message>
    <message>
        <source>ink %1: the level concentrations do not fall with liftoff, so no liftoff model fits; measure the ramps target too</source>
        <translation>tinta %1: las concentraciones de los niveles no bajan con el liftoff, así que ningún modelo de liftoff se ajusta; mida también la carta de rampas</translation>
    </message>
    <message>
        <source>the fitted device is not usable: %1</source>
        <translation>el dispositivo ajustado no es utilizable: %1</translation>
    </message>
    <message>
        <source>the calibration needs the measurements of the primaries target</source>
        <translation>la calibración necesita las mediciones de la carta de primarios</translation>
    </message>
    <message>
        <source>%1 (the ramps measurements; remove them to calibrate from the primaries alone)</source>
        <translation>%1 (las mediciones de rampas; quítelas para calibrar solo con los primarios)</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1, línea %2: %3</translation>
    </message>
    <message>
        <source>expected three numbers L*, a*, b*</source>
        <translation>se esperaban tres números L*, a*, b*</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>«%1» no es un número</translation>
    </message>
    <message>
        <source>L* must be 0-100 and a*, b* within ±200</source>
        <translation>L* debe estar entre 0 y 100, y a*, b* dentro de ±200</translation>
    </message>
    <message>
        <source>more than 1000 targets</source>
        <translation>más de 1000 colores objetivo</translation>
    </message>
    <message>
        <source>%1: no CIELAB targets</source>
        <translation>%1: no hay colores objetivo CIELAB</translation>
    </message>
    <message>
        <source>the ink lab needs at least one target colour</source>
        <translation>el laboratorio de tintas necesita al menos un color objetivo</translation>
    </message>
    <message>
        <source>the device already has %1 inks, the most the studio handles</source>
        <translation>el dispositivo ya tiene %1 tintas, el máximo que maneja el estudio</translation>
    </message>
    <message>
        <source>the ink lab&apos;s bounds must be positive (c ≤ 1)</source>
        <translation>los límites del laboratorio de tintas deben ser positivos (c ≤ 1)</translation>
    </message>
    <message>
        <source>a target colour is not a number</source>
        <translation>un color objetivo no es un número</translation>
    </message>
    <message>
        <source>the device already has an ink &apos;%1&apos;</source>
        <translation>el dispositivo ya tiene una tinta «%1»</translation>
    </message>
    <message>
        <source>the ink lab was cancelled</source>
        <translation>se canceló el laboratorio de tintas</translation>
    </message>
    <message>
        <source>calibration target layout: patches must be 2-50 mm with gaps of 0-50 mm</source>
        <translation>disposición de la carta: los parches deben medir 2–50 mm con separaciones de 0–50 mm</translation>
    </message>
    <message>
        <source>the %1 target needs %2 x %3 mm but the bed is %4 x %5 mm; use smaller patches or gaps</source>
        <translation>la carta %1 necesita %2 x %3 mm, pero la cama mide %4 x %5 mm; use parches o separaciones más pequeños</translation>
    </message>
    <message>
        <source>the ramp step must be 0.01-1 mm</source>
        <translation>el paso de la rampa debe ser de 0,01–1 mm</translation>
    </message>
    <message>
        <source>unknown target kind</source>
        <translation>tipo de carta desconocido</translation>
    </message>
    <message>
        <source>colour to upsample is not finite</source>
        <translation>el color que se quiere convertir a espectro no es finito</translation>
    </message>
    <message>
        <source>colour to upsample needs 0 &lt; L* ≤ 100, has L* = %1</source>
        <translation>el color que se quiere convertir a espectro necesita 0 &lt; L* ≤ 100, tiene L* = %1</translation>
    </message>
    <message>
        <source>%1:%2: expected %3 columns, found %4</source>
        <translation>%1:%2: se esperaban %3 columnas, hay %4</translation>
    </message>
    <message>
        <source>%1:%2: column &apos;%3&apos;: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: columna «%3»: «%4» no es un número finito</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: el archivo está vacío</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s offset and scale must be finite, the scale positive</source>
        <translation>el desplazamiento y la escala del tatuaje antiguo deben ser finitos, la escala positiva</translation>
    </message>
    <message>
        <source>the new design is empty</source>
        <translation>el diseño nuevo está vacío</translation>
    </message>
    <message>
        <source>the old tattoo is empty</source>
        <translation>el tatuaje antiguo está vacío</translation>
    </message>
    <message>
        <source>the old tattoo is %1 x %2 pixels and the new design %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>el tatuaje antiguo mide %1 x %2 píxeles y el diseño nuevo %3 x %4: indique el desplazamiento y la escala del antiguo sobre el nuevo</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <source>the skin&apos;s mixer and the device have different inks</source>
        <translation>el mezclador de la piel y el dispositivo tienen tintas distintas</translation>
    </message>
    <message>
        <source>the old job was made for the device &apos;%1&apos; and the cover-up uses &apos;%2&apos;: choose the device the old tattoo was made with</source>
        <translation>el trabajo antiguo se hizo para el dispositivo «%1» y el tapado usa «%2»: elija el dispositivo con el que se hizo el tatuaje antiguo</translation>
    </message>
    <message>
        <source>the old job has an ink &apos;%1&apos; that the device &apos;%2&apos; does not: choose the device the old tattoo was made with</source>
        <translation>el trabajo antiguo tiene una tinta «%1» que el dispositivo «%2» no tiene: elija el dispositivo con el que se hizo el tatuaje antiguo</translation>
    </message>
    <message>
        <source>the old job is %1 x %2 machine pixels, a different shape from the new design&apos;s %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>el trabajo antiguo mide %1 x %2 píxeles de máquina, otra forma que la del diseño nuevo, %3 x %4: indique el desplazamiento y la escala del antiguo sobre el nuevo</translation>
    </message>
    <message>
        <source>the old ink is not on the new design&apos;s grid</source>
        <translation>la tinta antigua no está en la rejilla del diseño nuevo</translation>
    </message>
    <message>
        <source>the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device</source>
        <translation>el tatuaje antiguo se planificó con %1 tintas y el tapado tiene %2: ambos deben usar el mismo dispositivo</translation>
    </message>
    <message>
        <source>the cover-up plan is empty</source>
        <translation>el plan del tapado está vacío</translation>
    </message>
    <message>
        <source>the cover-up was planned for another device</source>
        <translation>el tapado se planificó para otro dispositivo</translation>
    </message>
    <message>
        <source>the cover-up adds no ink anywhere: the old tattoo already shows the new design as closely as the inks can</source>
        <translation>el tapado no añade tinta en ningún sitio: el tatuaje antiguo ya muestra el diseño nuevo tan fielmente como pueden las tintas</translation>
    </message>
    <message>
        <source>machine profile: %1</source>
        <translation>perfil de máquina: %1</translation>
    </message>
    <message>
        <source>bed_mm must be two positive sizes up to 2000 mm</source>
        <translation>bed_mm debe ser dos tamaños positivos de hasta 2000 mm</translation>
    </message>
    <message>
        <source>pixel_pitch_mm must be 0.02-5</source>
        <translation>pixel_pitch_mm debe estar entre 0,02 y 5</translation>
    </message>
    <message>
        <source>line_spacing_mm must be 0.02-5</source>
        <translation>line_spacing_mm debe estar entre 0,02 y 5</translation>
    </message>
    <message>
        <source>tattoo_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>tattoo_feed_mm_per_min debe ser positivo y no superar max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>rapid and Z feeds must be positive, Z feed not above the maximum</source>
        <translation>los avances rápido y de Z deben ser positivos, el de Z no superior al máximo</translation>
    </message>
    <message>
        <source>accelerations must be positive</source>
        <translation>las aceleraciones deben ser positivas</translation>
    </message>
    <message>
        <source>junction_deviation_mm must be 0-1 mm</source>
        <translation>junction_deviation_mm debe estar entre 0 y 1 mm</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; min &lt; max &lt; 20 mm</source>
        <translation>los límites de liftoff deben cumplir 0 &lt; mín &lt; máx &lt; 20 mm</translation>
    </message>
    <message>
        <source>safe_height_mm must be above the largest liftoff</source>
        <translation>safe_height_mm debe estar por encima del mayor liftoff</translation>
    </message>
    <message>
        <source>hover_height_mm must be at least 0.5 mm above the largest liftoff and below the safe height</source>
        <translation>hover_height_mm debe estar al menos 0,5 mm por encima del mayor liftoff y por debajo de la altura segura</translation>
    </message>
    <message>
        <source>hover_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>hover_feed_mm_per_min debe ser positivo y no superar max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>hover_max_gap_mm must be 0-1000 mm</source>
        <translation>hover_max_gap_mm debe estar entre 0 y 1000 mm</translation>
    </message>
    <message>
        <source>max_z_mm must be at least the safe height</source>
        <translation>max_z_mm debe ser al menos la altura segura</translation>
    </message>
    <message>
        <source>z_step_mm must be 0.001-0.1 mm and well below the pixel pitch</source>
        <translation>z_step_mm debe estar entre 0,001 y 0,1 mm y muy por debajo del paso de píxel</translation>
    </message>
    <message>
        <source>gun_spindle_s must be 1-100000</source>
        <translation>gun_spindle_s debe estar entre 1 y 100000</translation>
    </message>
    <message>
        <source>gun_spin_up_s must be 0-10 s</source>
        <translation>gun_spin_up_s debe estar entre 0 y 10 s</translation>
    </message>
    <message>
        <source>machine profile: cartridge Z offset of ink &apos;%1&apos; must be within +-1 mm</source>
        <translation>perfil de máquina: el desplazamiento Z del cartucho de la tinta «%1» debe estar dentro de ±1 mm</translation>
    </message>
    <message>
        <source>the design is empty</source>
        <translation>el diseño está vacío</translation>
    </message>
    <message>
        <source>the design needs a positive width in mm and a finite position</source>
        <translation>el diseño necesita un ancho positivo en mm y una posición finita</translation>
    </message>
    <message>
        <source>the design is smaller than one needle footprint; make it larger</source>
        <translation>el diseño es más pequeño que la huella de una aguja; agrándelo</translation>
    </message>
    <message>
        <source>the design (%1 x %2 mm at %3, %4 mm) does not fit on the %5 x %6 mm bed; make it smaller or move it</source>
        <translation>el diseño (%1 x %2 mm en %3, %4 mm) no cabe en la cama de %5 x %6 mm; redúzcalo o muévalo</translation>
    </message>
    <message>
        <source>the functional-ink liftoff must be within the machine&apos;s %1-%2 mm</source>
        <translation>el liftoff de la tinta funcional debe estar dentro de los %1–%2 mm de la máquina</translation>
    </message>
    <message>
        <source>%1: a height map needs at least a 2 x 2 grid of points</source>
        <translation>%1: un mapa de alturas necesita al menos una rejilla de 2 x 2 puntos</translation>
    </message>
    <message>
        <source>%1: the points are not a complete regular grid (%2 x positions, %3 y positions, %4 points)</source>
        <translation>%1: los puntos no forman una rejilla regular completa (%2 posiciones x, %3 posiciones y, %4 puntos)</translation>
    </message>
    <message>
        <source>%1: x positions are not evenly spaced</source>
        <translation>%1: las posiciones x no están espaciadas uniformemente</translation>
    </message>
    <message>
        <source>%1: y positions are not evenly spaced</source>
        <translation>%1: las posiciones y no están espaciadas uniformemente</translation>
    </message>
    <message>
        <source>%1:%2: a second point at the same x, y</source>
        <translation>%1:%2: un segundo punto en las mismas x, y</translation>
    </message>
    <message>
        <source>%1: the surface varies by %2 mm; a height map in millimetres should vary by a few mm at most</source>
        <translation>%1: la superficie varía %2 mm; un mapa de alturas en milímetros debería variar unos pocos mm como mucho</translation>
    </message>
    <message>
        <source>%1: expected columns x_mm, y_mm, z_mm</source>
        <translation>%1: se esperaban las columnas x_mm, y_mm, z_mm</translation>
    </message>
    <message>
        <source>%1:%2: x, y and z must be finite millimetres (z within +-100)</source>
        <translation>%1:%2: x, y y z deben ser milímetros finitos (z dentro de ±100)</translation>
    </message>
    <message>
        <source>%1:%2: malformed probe report</source>
        <translation>%1:%2: informe de palpado mal formado</translation>
    </message>
    <message>
        <source>%1:%2: the probe did not touch the surface there; check the probe and the grid</source>
        <translation>%1:%2: el palpador no tocó la superficie ahí; revise el palpador y la rejilla</translation>
    </message>
    <message>
        <source>nothing to tattoo: the liftoff maps are empty</source>
        <translation>nada que tatuar: los mapas de liftoff están vacíos</translation>
    </message>
    <message>
        <source>the design does not fit on the bed at its position; make it smaller or move it</source>
        <translation>el diseño no cabe en la cama en su posición; redúzcalo o muévalo</translation>
    </message>
    <message>
        <source>the safe travel height above the highest surface point exceeds the Z travel (max_z_mm)</source>
        <translation>la altura de desplazamiento segura sobre el punto más alto de la superficie supera el recorrido en Z (max_z_mm)</translation>
    </message>
    <message>
        <source>the ink order must name each ink at most once</source>
        <translation>el orden de tintas debe nombrar cada tinta como mucho una vez</translation>
    </message>
    <message>
        <source>ink %1, pixel (%2, %3): liftoff %4 mm is outside the machine&apos;s %5-%6 mm</source>
        <translation>tinta %1, píxel (%2, %3): el liftoff %4 mm está fuera de los %5–%6 mm de la máquina</translation>
    </message>
    <message>
        <source>job generation cancelled</source>
        <translation>generación del trabajo cancelada</translation>
    </message>
    <message>
        <source>longer than GRBL&apos;s 80-character line buffer</source>
        <translation>más largo que el búfer de línea de 80 caracteres de GRBL</translation>
    </message>
    <message>
        <source>a byte GRBL does not accept</source>
        <translation>un byte que GRBL no acepta</translation>
    </message>
    <message>
        <source>a comment without &apos;)&apos;</source>
        <translation>un comentario sin «)»</translation>
    </message>
    <message>
        <source>expected a letter, found &apos;%1&apos;</source>
        <translation>se esperaba una letra, se encontró «%1»</translation>
    </message>
    <message>
        <source>word %1 has no valid number</source>
        <translation>la palabra %1 no tiene un número válido</translation>
    </message>
    <message>
        <source>word %1 is not used by GRBL 1.1 here</source>
        <translation>GRBL 1.1 no usa aquí la palabra %1</translation>
    </message>
    <message>
        <source>G%1 is not a GRBL 1.1 command this program may use</source>
        <translation>G%1 no es una orden de GRBL 1.1 que este programa pueda usar</translation>
    </message>
    <message>
        <source>M%1 is not expected</source>
        <translation>no se espera M%1</translation>
    </message>
    <message>
        <source>two M words on one line</source>
        <translation>dos palabras M en una línea</translation>
    </message>
    <message>
        <source>word %1 repeated</source>
        <translation>palabra %1 repetida</translation>
    </message>
    <message>
        <source>two motion commands on one line</source>
        <translation>dos órdenes de movimiento en una línea</translation>
    </message>
    <message>
        <source>G-code line %1 &apos;%2&apos;: %3</source>
        <translation>línea de G-code %1 «%2»: %3</translation>
    </message>
    <message>
        <source>incremental mode is not used by Skin-Screen jobs</source>
        <translation>los trabajos de Skin-Screen no usan el modo incremental</translation>
    </message>
    <message>
        <source>probing belongs in a probe program, not a tattoo job</source>
        <translation>el palpado pertenece a un programa de palpado, no a un trabajo de tatuaje</translation>
    </message>
    <message>
        <source>feed above the profile&apos;s limit</source>
        <translation>avance por encima del límite del perfil</translation>
    </message>
    <message>
        <source>motion before G21 and G90</source>
        <translation>movimiento antes de G21 y G90</translation>
    </message>
    <message>
        <source>M3 without a gun speed (S)</source>
        <translation>M3 sin velocidad del dermógrafo (S)</translation>
    </message>
    <message>
        <source>the first move must raise the needle (G0 Z…) alone</source>
        <translation>el primer movimiento debe subir la aguja (G0 Z…) por sí solo</translation>
    </message>
    <message>
        <source>X outside the bed</source>
        <translation>X fuera de la cama</translation>
    </message>
    <message>
        <source>Y outside the bed</source>
        <translation>Y fuera de la cama</translation>
    </message>
    <message>
        <source>Z above the machine&apos;s travel</source>
        <translation>Z por encima del recorrido de la máquina</translation>
    </message>
    <message>
        <source>travel (G0) with the gun on</source>
        <translation>desplazamiento (G0) con el dermógrafo encendido</translation>
    </message>
    <message>
        <source>travel below the safe height</source>
        <translation>desplazamiento por debajo de la altura segura</translation>
    </message>
    <message>
        <source>the needle would go below the minimum liftoff above the surface</source>
        <translation>la aguja bajaría por debajo del liftoff mínimo sobre la superficie</translation>
    </message>
    <message>
        <source>with the gun on, the needle moves between the largest liftoff and the hover height</source>
        <translation>con el dermógrafo encendido, la aguja se mueve entre el mayor liftoff y la altura de vuelo</translation>
    </message>
    <message>
        <source>the program ends with the gun on</source>
        <translation>el programa termina con el dermógrafo encendido</translation>
    </message>
    <message>
        <source>a feed rate must be positive</source>
        <translation>un avance debe ser positivo</translation>
    </message>
    <message>
        <source>a dwell needs P seconds &gt;= 0</source>
        <translation>una pausa necesita P segundos &gt;= 0</translation>
    </message>
    <message>
        <source>motion without G0 or G1</source>
        <translation>movimiento sin G0 ni G1</translation>
    </message>
    <message>
        <source>G1 without a feed rate</source>
        <translation>G1 sin avance</translation>
    </message>
    <message>
        <source>an incremental move from an unknown position</source>
        <translation>un movimiento incremental desde una posición desconocida</translation>
    </message>
    <message>
        <source>internal safety check failed for ink %1: %2 (no job written; please report this)</source>
        <translation>falló la comprobación de seguridad interna de la tinta %1: %2 (no se escribió ningún trabajo; por favor, infórmelo)</translation>
    </message>
    <message>
        <source>the design needs no ink on this skin (everything is transparent or matches the skin)</source>
        <translation>el diseño no necesita tinta en esta piel (todo es transparente o coincide con la piel)</translation>
    </message>
    <message>
        <source>%1: not JSON (%2)</source>
        <translation>%1: no es JSON (%2)</translation>
    </message>
    <message>
        <source>%1: machine profile: a field is missing or has the wrong type (%2)</source>
        <translation>%1: perfil de máquina: falta un campo o tiene el tipo incorrecto (%2)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen machine profile (format skinscreen.machine)</source>
        <translation>%1: no es un perfil de máquina de Skin-Screen (formato skinscreen.machine)</translation>
    </message>
    <message>
        <source>the job&apos;s own machine profile %1 than the machine profile in use (&apos;%2&apos;) allows; prepare the job again for this machine</source>
        <translation>el perfil de máquina propio del trabajo %1 que el perfil de máquina en uso («%2») permite; prepare de nuevo el trabajo para esta máquina</translation>
    </message>
    <message>
        <source>ink %1, against the machine profile in use: %2</source>
        <translation>tinta %1, frente al perfil de máquina en uso: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen job file</source>
        <translation>%1: no es un archivo de trabajo de Skin-Screen</translation>
    </message>
    <message>
        <source>%1: written by a newer Skin-Screen Studio (job version %2); update the studio</source>
        <translation>%1: escrito por un Skin-Screen Studio más reciente (versión de trabajo %2); actualice el estudio</translation>
    </message>
    <message>
        <source>%1: design: a machine grid of %2 x %3 pixels is empty or far larger than any bed</source>
        <translation>%1: diseño: una rejilla de máquina de %2 x %3 píxeles está vacía o es mucho mayor que cualquier cama</translation>
    </message>
    <message>
        <source>%1: surface.height_map: z must hold nx x ny values</source>
        <translation>%1: surface.height_map: z debe contener nx x ny valores</translation>
    </message>
    <message>
        <source>%1: %2.resume_points: past the end of the G-code</source>
        <translation>%1: %2.resume_points: más allá del final del G-code</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>%1: the job has no inks</source>
        <translation>%1: el trabajo no tiene tintas</translation>
    </message>
    <message>
        <source>%1: trace.ink &apos;%2&apos; is none of the job&apos;s inks</source>
        <translation>%1: trace.ink «%2» no es ninguna de las tintas del trabajo</translation>
    </message>
    <message>
        <source>%1: field &apos;%2&apos; is missing or has the wrong type (%3)</source>
        <translation>%1: el campo «%2» falta o tiene el tipo incorrecto (%3)</translation>
    </message>
    <message>
        <source>the job&apos;s machine grid (%1 x %2) is empty or too large</source>
        <translation>la rejilla de máquina del trabajo (%1 x %2) está vacía o es demasiado grande</translation>
    </message>
    <message>
        <source>ink %1, G-code line %2: %3</source>
        <translation>tinta %1, línea de G-code %2: %3</translation>
    </message>
    <message>
        <source>a tattooing move from an unknown position</source>
        <translation>un movimiento de tatuaje desde una posición desconocida</translation>
    </message>
    <message>
        <source>the needle touches the skin on a move that does not follow a machine row</source>
        <translation>la aguja toca la piel en un movimiento que no sigue una fila de la máquina</translation>
    </message>
    <message>
        <source>a tattooing move between the job&apos;s machine rows</source>
        <translation>un movimiento de tatuaje entre las filas de máquina del trabajo</translation>
    </message>
    <message>
        <source>ink order: the device has no ink &apos;%1&apos;</source>
        <translation>orden de tintas: el dispositivo no tiene ninguna tinta «%1»</translation>
    </message>
    <message>
        <source>the trace&apos;s mask is not on the design&apos;s machine grid</source>
        <translation>la máscara de la pista no está en la rejilla de máquina del diseño</translation>
    </message>
    <message>
        <source>the trace&apos;s width must be positive, its clearance and sheet resistance not negative</source>
        <translation>el ancho de la pista debe ser positivo, su separación y su resistencia laminar no negativas</translation>
    </message>
    <message>
        <source>the trace&apos;s ink &apos;%1&apos; is also a colour ink</source>
        <translation>la tinta «%1» de la pista es también una tinta de color</translation>
    </message>
    <message>
        <source>the trace&apos;s mask has no dark, opaque pixel: nothing to tattoo</source>
        <translation>la máscara de la pista no tiene ningún píxel oscuro y opaco: nada que tatuar</translation>
    </message>
    <message>
        <source>job preparation cancelled</source>
        <translation>preparación del trabajo cancelada</translation>
    </message>
    <message>
        <source>cannot write TIFF files (%1)</source>
        <translation>no se pueden escribir archivos TIFF (%1)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>no se puede escribir «%1»: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;: %2</source>
        <translation>no se puede reemplazar «%1»: %2</translation>
    </message>
    <message>
        <source>cannot create &apos;%1&apos;: %2</source>
        <translation>no se puede crear «%1»: %2</translation>
    </message>
    <message>
        <source>the frame&apos;s feed must be positive</source>
        <translation>el avance del marco debe ser positivo</translation>
    </message>
    <message>
        <source>the job tattoos nothing: there is no outline to frame</source>
        <translation>el trabajo no tatúa nada: no hay contorno que recorrer</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>BEGIN_DATA before any BEGIN_DATA_FORMAT: the file names no fields</source>
        <translation>BEGIN_DATA antes de cualquier BEGIN_DATA_FORMAT: el archivo no nombra campos</translation>
    </message>
    <message>
        <source>expected %1 values (one per field of BEGIN_DATA_FORMAT), found %2</source>
        <translation>se esperaban %1 valores (uno por campo de BEGIN_DATA_FORMAT), hay %2</translation>
    </message>
    <message>
        <source>a second data block is not supported; split the file</source>
        <translation>no se admite un segundo bloque de datos; divida el archivo</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA_FORMAT (END_DATA_FORMAT missing)</source>
        <translation>el archivo termina dentro de BEGIN_DATA_FORMAT (falta END_DATA_FORMAT)</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA (END_DATA missing): is it truncated?</source>
        <translation>el archivo termina dentro de BEGIN_DATA (falta END_DATA): ¿está truncado?</translation>
    </message>
    <message>
        <source>%1: not a CGATS file (no BEGIN_DATA_FORMAT block)</source>
        <translation>%1: no es un archivo CGATS (no hay bloque BEGIN_DATA_FORMAT)</translation>
    </message>
    <message>
        <source>%1: NUMBER_OF_SETS says %2 but the data block has %3 rows: is the file truncated?</source>
        <translation>%1: NUMBER_OF_SETS indica %2, pero el bloque de datos tiene %3 filas: ¿está truncado el archivo?</translation>
    </message>
    <message>
        <source>%1:%2: %3 cells, but the header has %4</source>
        <translation>%1:%2: %3 celdas, pero la cabecera tiene %4</translation>
    </message>
    <message>
        <source>%1: no spectral fields found (expected e.g. SPECTRAL_NM380, nm380 or SPEC_380 in BEGIN_DATA_FORMAT); export spectral data, not Lab only</source>
        <translation>%1: no se encontraron campos espectrales (se espera, p. ej., SPECTRAL_NM380, nm380 o SPEC_380 en BEGIN_DATA_FORMAT); exporte datos espectrales, no solo Lab</translation>
    </message>
    <message>
        <source>%1: wavelength %2 nm appears in two fields</source>
        <translation>%1: la longitud de onda %2 nm aparece en dos campos</translation>
    </message>
    <message>
        <source>%1: the data block is empty</source>
        <translation>%1: el bloque de datos está vacío</translation>
    </message>
    <message>
        <source>%1: SPECTRAL_NORM &apos;%2&apos; is not a positive number</source>
        <translation>%1: SPECTRAL_NORM «%2» no es un número positivo</translation>
    </message>
    <message>
        <source>%1:%2: field %3: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: campo %3: «%4» no es un número finito</translation>
    </message>
    <message>
        <source>%1: SAMPLE_ID &apos;%2&apos; appears twice; every patch needs its own id</source>
        <translation>%1: SAMPLE_ID «%2» aparece dos veces; cada parche necesita su propio id</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5 (is the file in percent? add SPECTRAL_NORM 100)</source>
        <translation>%1: campo %2: la reflectancia %3 está fuera de 0–1,5 (¿está el archivo en porcentaje? añada SPECTRAL_NORM 100)</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5</source>
        <translation>%1: campo %2: la reflectancia %3 está fuera de 0–1,5</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>no se puede leer «%1»: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 bytes, more than the %3 allowed</source>
        <translation>«%1» ocupa %2 bytes, más de los %3 permitidos</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>no se puede abrir «%1»: %2</translation>
    </message>
    <message>
        <source>error while reading &apos;%1&apos;</source>
        <translation>error al leer «%1»</translation>
    </message>
    <message>
        <source>%1: the file says it is UTF-16 but is not valid UTF-16; save it again as UTF-8 text</source>
        <translation>%1: el archivo dice ser UTF-16 pero no es UTF-16 válido; guárdelo de nuevo como texto UTF-8</translation>
    </message>
    <message>
        <source>%1: not a text file (it holds zero bytes; UTF-16 without its byte-order mark?). Save it as UTF-8 text</source>
        <translation>%1: no es un archivo de texto (contiene bytes nulos; ¿UTF-16 sin su marca de orden de bytes?). Guárdelo como texto UTF-8</translation>
    </message>
    <message>
        <source>%1: the text is neither UTF-8 nor Windows-1252; save it as UTF-8</source>
        <translation>%1: el texto no es ni UTF-8 ni Windows-1252; guárdelo como UTF-8</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos; (disk full?)</source>
        <translation>error al escribir «%1» (¿disco lleno?)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a valid Photoshop file: %2. Save it again from your editor, or export a PNG or TIFF.</source>
        <translation>«%1» no es un archivo de Photoshop válido: %2. Guárdelo de nuevo desde su editor o exporte un PNG o un TIFF.</translation>
    </message>
    <message>
        <source>unknown version %1</source>
        <translation>versión desconocida %1</translation>
    </message>
    <message>
        <source>%1 × %2 pixels in %3 channels</source>
        <translation>%1 × %2 píxeles en %3 canales</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first.</source>
        <translation>«%1» mide %2 × %3 píxeles (%4 megapíxeles), por encima del límite de %5 megapíxeles. Reduzca antes el diseño en su editor de imágenes.</translation>
    </message>
    <message>
        <source>it ends before its %1</source>
        <translation>termina antes de su %1</translation>
    </message>
    <message>
        <source>its %1 claim %2 bytes, the file has %3 left</source>
        <translation>su %1 ocupa %2 bytes, al archivo le quedan %3</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: no such file</source>
        <translation>no se puede abrir «%1»: no existe el archivo</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos; as an image%2. Is the file damaged or in an unsupported format? Supported: PNG, JPEG, TIFF, PSD, EXR, SVG.</source>
        <translation>no se puede leer «%1» como imagen%2. ¿Está dañado el archivo o en un formato no admitido? Admitidos: PNG, JPEG, TIFF, PSD, EXR, SVG.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no pixels</source>
        <translation>«%1» no tiene píxeles</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first (the machine&apos;s 209 µm pixels need only 1435 × 952 for the whole bed).</source>
        <translation>«%1» mide %2 × %3 píxeles (%4 megapíxeles), por encima del límite de %5 megapíxeles. Reduzca antes el diseño en su editor de imágenes (los píxeles de 209 µm de la máquina solo necesitan 1435 × 952 para toda la cama).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a CMYK image; export the design as RGB (sRGB) and open that instead.</source>
        <translation>«%1» es una imagen CMYK; exporte el diseño como RGB (sRGB) y abra ese.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be decoded%2; the file may be truncated or damaged.</source>
        <translation>no se pudo decodificar «%1»%2; el archivo puede estar truncado o dañado.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be read: %2</source>
        <translation>no se pudo leer «%1»: %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: use a .png, .tif or .tiff file name</source>
        <translation>no se puede escribir «%1»: use un nombre de archivo .png, .tif o .tiff</translation>
    </message>
    <message>
        <source>bit depth must be 8 or 16</source>
        <translation>la profundidad de bits debe ser 8 o 16</translation>
    </message>
    <message>
        <source>cannot write an empty image</source>
        <translation>no se puede escribir una imagen vacía</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>se esperaba un objeto</translation>
    </message>
    <message>
        <source>required field is missing</source>
        <translation>falta un campo obligatorio</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>se esperaba una cadena</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>se esperaba un número</translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation>no es un número finito</translation>
    </message>
    <message>
        <source>expected an array of 36 numbers</source>
        <translation>se esperaba una lista de 36 números</translation>
    </message>
    <message>
        <source>expected 36 values (380–730 nm in 10 nm steps), found %1</source>
        <translation>se esperaban 36 valores (380–730 nm en pasos de 10 nm), hay %1</translation>
    </message>
    <message>
        <source>expected a number (JSON has no NaN; use a finite value)</source>
        <translation>se esperaba un número (JSON no tiene NaN; use un valor finito)</translation>
    </message>
    <message>
        <source>must be a finite number ≥ 0, is %1</source>
        <translation>debe ser un número finito ≥ 0, es %1</translation>
    </message>
    <message>
        <source>is %1, implausibly large</source>
        <translation>es %1, inverosímilmente grande</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;, expected &apos;%2&apos;</source>
        <translation>es «%1», se esperaba «%2»</translation>
    </message>
    <message>
        <source>must be a positive whole number</source>
        <translation>debe ser un número entero positivo</translation>
    </message>
    <message>
        <source>is %1; this build reads up to version %2. Update Skin-Screen Studio.</source>
        <translation>es %1; esta versión lee hasta la versión %2. Actualice Skin-Screen Studio.</translation>
    </message>
    <message>
        <source>grid is start %1 nm, step %2 nm, count %3; the studio needs 380–730 nm in 10 nm steps (36 bands). Resample the data first (skinscreen resamples measurement files on import).</source>
        <translation>la rejilla empieza en %1 nm, paso %2 nm, cantidad %3; el estudio necesita 380–730 nm en pasos de 10 nm (36 bandas). Remuestree antes los datos (skinscreen remuestrea los archivos de medición al importarlos).</translation>
    </message>
    <message>
        <source>a substrate must scatter: S must be &gt; 0 at every wavelength</source>
        <translation>un sustrato debe dispersar: S debe ser &gt; 0 en todas las longitudes de onda</translation>
    </message>
    <message>
        <source>%1: not valid JSON (byte %2): %3</source>
        <translation>%1: JSON no válido (byte %2): %3</translation>
    </message>
    <message>
        <source>%1: not valid JSON: %2</source>
        <translation>%1: JSON no válido: %2</translation>
    </message>
    <message>
        <source>needs 0 &lt; min &lt; max</source>
        <translation>necesita 0 &lt; mín &lt; máx</translation>
    </message>
    <message>
        <source>expected a non-empty array of inks</source>
        <translation>se esperaba una lista no vacía de tintas</translation>
    </message>
    <message>
        <source>has %1 inks; at most %2 are supported</source>
        <translation>tiene %1 tintas; se admiten como mucho %2</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;; only &apos;linear-clamped&apos; is known</source>
        <translation>es «%1»; solo se conoce «linear-clamped»</translation>
    </message>
    <message>
        <source>must be negative (a deeper needle deposits more ink)</source>
        <translation>debe ser negativo (una aguja más profunda deposita más tinta)</translation>
    </message>
    <message>
        <source>must be in (0, 1]</source>
        <translation>debe estar en (0, 1]</translation>
    </message>
    <message>
        <source>ink id &apos;%1&apos; is used twice</source>
        <translation>el id de tinta «%1» se usa dos veces</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has no inks; it needs at least one</source>
        <translation>el dispositivo «%1» no tiene tintas; necesita al menos una</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has %2 inks; at most %3 are supported</source>
        <translation>el dispositivo «%1» tiene %2 tintas; se admiten como mucho %3</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</source>
        <translation>los límites de liftoff deben cumplir 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: slope_per_mm must be a negative number (deeper needle, more ink)</source>
        <translation>modelo de liftoff de la tinta «%1»: slope_per_mm debe ser un número negativo (aguja más profunda, más tinta)</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: max_concentration must be in (0, 1]</source>
        <translation>modelo de liftoff de la tinta «%1»: max_concentration debe estar en (0, 1]</translation>
    </message>
    <message>
        <source>base substrate S must be positive; it is %1 at %2 nm</source>
        <translation>S del sustrato base debe ser positivo; es %1 a %2 nm</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;: not a library id and no such file. Library ids: %2</source>
        <translation>sustrato desconocido «%1»: no es un id de la biblioteca ni existe tal archivo. Ids de la biblioteca: %2</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse grid must have 9 to 65 points per axis, not %1</source>
        <translation>la rejilla inversa del perfil ICC debe tener de 9 a 65 puntos por eje, no %1</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s forward grid must have 2 to 255 points per ink, not %1</source>
        <translation>la rejilla directa del perfil ICC debe tener de 2 a 255 puntos por tinta, no %1</translation>
    </message>
    <message>
        <source>an ICC forward table of %1 points for %2 inks is too large (at most 4 million nodes)</source>
        <translation>una tabla directa ICC de %1 puntos para %2 tintas es demasiado grande (como mucho 4 millones de nodos)</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse tables are not all evaluated</source>
        <translation>no se han evaluado todas las tablas inversas del perfil ICC</translation>
    </message>
    <message>
        <source>LittleCMS could not start</source>
        <translation>LittleCMS no pudo iniciarse</translation>
    </message>
    <message>
        <source>cannot build the ICC profile (%1)%2</source>
        <translation>no se puede construir el perfil ICC (%1)%2</translation>
    </message>
    <message>
        <source>no profile</source>
        <translation>no hay perfil</translation>
    </message>
    <message>
        <source>text tags</source>
        <translation>etiquetas de texto</translation>
    </message>
    <message>
        <source>media white</source>
        <translation>blanco del medio</translation>
    </message>
    <message>
        <source>chromatic adaptation</source>
        <translation>adaptación cromática</translation>
    </message>
    <message>
        <source>tables</source>
        <translation>tablas</translation>
    </message>
    <message>
        <source>writing the tables</source>
        <translation>escritura de las tablas</translation>
    </message>
    <message>
        <source>colorant table</source>
        <translation>tabla de colorantes</translation>
    </message>
    <message>
        <source>profile ID</source>
        <translation>ID del perfil</translation>
    </message>
    <message>
        <source>size</source>
        <translation>tamaño</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>guardado</translation>
    </message>
    <message>
        <source>the ICC profile was cancelled</source>
        <translation>se canceló el perfil ICC</translation>
    </message>
    <message>
        <source>LUT size must be between 2 and 129, is %1</source>
        <translation>el tamaño de la LUT debe estar entre 2 y 129, es %1</translation>
    </message>
    <message>
        <source>LUT bake cancelled</source>
        <translation>cálculo de la LUT cancelado</translation>
    </message>
    <message>
        <source>base64 data holds a character that is not base64</source>
        <translation>los datos base64 contienen un carácter que no es base64</translation>
    </message>
    <message>
        <source>base64 data is truncated</source>
        <translation>los datos base64 están truncados</translation>
    </message>
    <message>
        <source>%1: larger than any project the studio writes</source>
        <translation>%1: mayor que cualquier proyecto que escriba el estudio</translation>
    </message>
    <message>
        <source>not a project: the JSON is malformed or truncated (%1)</source>
        <translation>no es un proyecto: el JSON está mal formado o truncado (%1)</translation>
    </message>
    <message>
        <source>not a Skin-Screen project (format skinscreen.project)</source>
        <translation>no es un proyecto de Skin-Screen (formato skinscreen.project)</translation>
    </message>
    <message>
        <source>the project has no version</source>
        <translation>el proyecto no tiene versión</translation>
    </message>
    <message>
        <source>%1: the project was written by a newer Skin-Screen Studio (format version %2); update the studio to open it</source>
        <translation>%1: el proyecto lo escribió un Skin-Screen Studio más reciente (versión de formato %2); actualice el estudio para abrirlo</translation>
    </message>
    <message>
        <source>version %1 is not a project version</source>
        <translation>la versión %1 no es una versión de proyecto</translation>
    </message>
    <message>
        <source>design.storage must be sample, embedded or linked</source>
        <translation>design.storage debe ser sample, embedded o linked</translation>
    </message>
    <message>
        <source>design.sha1 is not a SHA-1 in hex</source>
        <translation>design.sha1 no es un SHA-1 en hexadecimal</translation>
    </message>
    <message>
        <source>design.data_base64: %1</source>
        <translation>design.data_base64: %1</translation>
    </message>
    <message>
        <source>the embedded design is damaged (its SHA-1 is not the one recorded)</source>
        <translation>el diseño incrustado está dañado (su SHA-1 no es el registrado)</translation>
    </message>
    <message>
        <source>strategy &apos;%1&apos; is not one the studio knows</source>
        <translation>el estudio no conoce la estrategia «%1»</translation>
    </message>
    <message>
        <source>colour_edits[%1]: from and to must be colours like &quot;#ffd500&quot;</source>
        <translation>colour_edits[%1]: from y to deben ser colores como &quot;#ffd500&quot;</translation>
    </message>
    <message>
        <source>coverup.old_kind must be image, job or photo</source>
        <translation>coverup.old_kind debe ser image, job o photo</translation>
    </message>
    <message>
        <source>the embedded old tattoo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>el tatuaje antiguo incrustado está dañado (su SHA-1 no es el registrado)</translation>
    </message>
    <message>
        <source>coverup: the offset must be finite and the scale a positive number</source>
        <translation>coverup: el desplazamiento debe ser finito y la escala un número positivo</translation>
    </message>
    <message>
        <source>coverup.opacity must be from 0 to 1</source>
        <translation>coverup.opacity debe estar entre 0 y 1</translation>
    </message>
    <message>
        <source>a member is missing or has the wrong type (%1)</source>
        <translation>falta un miembro o tiene el tipo incorrecto (%1)</translation>
    </message>
    <message>
        <source>coverup.old_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>coverup.old_substrate «%1» no está ni en la biblioteca ni en el proyecto</translation>
    </message>
    <message>
        <source>lut_size must be 33 or 65, is %1</source>
        <translation>lut_size debe ser 33 o 65, es %1</translation>
    </message>
    <message>
        <source>placement: the width must be a positive number of mm and x, y finite</source>
        <translation>placement: el ancho debe ser un número positivo de mm y x, y finitos</translation>
    </message>
    <message>
        <source>the skin &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>la piel «%1» no está ni en la biblioteca ni en el proyecto</translation>
    </message>
    <message>
        <source>the project uses the bundled sample design</source>
        <translation>el proyecto usa el diseño de ejemplo incluido</translation>
    </message>
    <message>
        <source>the linked design &apos;%1&apos; is missing: it was at %2. Put it back, or open the design and save the project again</source>
        <translation>falta el diseño vinculado «%1»: estaba en %2. Vuelva a ponerlo, o abra el diseño y guarde de nuevo el proyecto</translation>
    </message>
    <message>
        <source>maxKeys must be 1-12</source>
        <translation>maxKeys debe estar entre 1 y 12</translation>
    </message>
    <message>
        <source>the number of key colours must be 1-12 (or 0: automatic)</source>
        <translation>el número de colores clave debe estar entre 1 y 12 (o 0: automático)</translation>
    </message>
    <message>
        <source>subdivisions must be 2-40</source>
        <translation>subdivisions debe estar entre 2 y 40</translation>
    </message>
    <message>
        <source>the design is fully transparent: there is no colour to recolour</source>
        <translation>el diseño es totalmente transparente: no hay color que recolorear</translation>
    </message>
    <message>
        <source>too many sail colours</source>
        <translation>demasiados colores de vela</translation>
    </message>
    <message>
        <source>no design</source>
        <translation>no hay diseño</translation>
    </message>
    <message>
        <source>key %1 does not exist (the design has %2 key colours, 0-%3)</source>
        <translation>el color clave %1 no existe (el diseño tiene %2 colores clave, 0–%3)</translation>
    </message>
    <message>
        <source>one report and one drawn colour per key are needed</source>
        <translation>se necesitan un informe y un color dibujado por cada color clave</translation>
    </message>
    <message>
        <source>proposals must be 1-50 and the thresholds finite, non-negative ΔE00</source>
        <translation>las propuestas deben ser 1–50 y los umbrales ΔE00 finitos y no negativos</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is %1 ΔE00 from it (the farthest is %2): lower --t-skin</source>
        <translation>ningún color que las tintas logran en esta piel está a %1 ΔE00 de ella (el más lejano, %2): baje --t-skin</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour looks like another key of the design (under %3 ΔE00 apart): lower --t-skin or --t-old</source>
        <translation>todo color que las tintas logran en esta piel y que está a %1 ΔE00 de ella y a %2 ΔE00 del color antiguo se parece a otro color clave del diseño (a menos de %3 ΔE00): baje --t-skin o --t-old</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is both %1 ΔE00 from it and %2 ΔE00 from the old colour: lower --t-old or --t-skin</source>
        <translation>ningún color que las tintas logran en esta piel está a la vez a %1 ΔE00 de ella y a %2 ΔE00 del color antiguo: baje --t-old o --t-skin</translation>
    </message>
    <message>
        <source>maxIterations must be at least 1</source>
        <translation>maxIterations debe ser al menos 1</translation>
    </message>
    <message>
        <source>costTolerance must be positive</source>
        <translation>costTolerance debe ser positivo</translation>
    </message>
    <message>
        <source>inkRegularisation must be a finite number ≥ 0</source>
        <translation>inkRegularisation debe ser un número finito ≥ 0</translation>
    </message>
    <message>
        <source>warmStartLevels must be at least 2</source>
        <translation>warmStartLevels debe ser al menos 2</translation>
    </message>
    <message>
        <source>the picked area lies outside the photo</source>
        <translation>la zona elegida está fuera de la foto</translation>
    </message>
    <message>
        <source>the picked area of the photo is transparent; pick bare skin</source>
        <translation>la zona elegida de la foto es transparente; elija piel desnuda</translation>
    </message>
    <message>
        <source>the picked skin colour is not an sRGB colour (0-1)</source>
        <translation>el color de piel elegido no es un color sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; click a white or grey card in the photo</source>
        <translation>la referencia de blanco es negra; haga clic en una tarjeta blanca o gris de la foto</translation>
    </message>
    <message>
        <source>the picked skin is black in the photo (under-exposed?); pick a lit area</source>
        <translation>la piel elegida es negra en la foto (¿subexpuesta?); elija una zona iluminada</translation>
    </message>
    <message>
        <source>the white reference is not an sRGB colour (0-1)</source>
        <translation>la referencia de blanco no es un color sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; pick a white or grey card in the photo</source>
        <translation>la referencia de blanco es negra; elija una tarjeta blanca o gris de la foto</translation>
    </message>
    <message>
        <source>the photo is empty</source>
        <translation>la foto está vacía</translation>
    </message>
    <message>
        <source>the replication was cancelled</source>
        <translation>se canceló la réplica</translation>
    </message>
    <message>
        <source>spectrum has %1 wavelengths but %2 values</source>
        <translation>el espectro tiene %1 longitudes de onda pero %2 valores</translation>
    </message>
    <message>
        <source>a spectrum needs at least 2 samples, got %1</source>
        <translation>un espectro necesita al menos 2 muestras, tiene %1</translation>
    </message>
    <message>
        <source>spectrum sample %1 (%2 nm) is not a finite number</source>
        <translation>la muestra %1 del espectro (%2 nm) no es un número finito</translation>
    </message>
    <message>
        <source>spectrum wavelengths must increase; %1 nm follows %2 nm</source>
        <translation>las longitudes de onda de un espectro deben crecer; %1 nm sigue a %2 nm</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is not a finite number</source>
        <translation>%1: el valor a %2 nm no es un número finito</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, below %4</source>
        <translation>%1: el valor a %2 nm es %3, por debajo de %4</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, above %4</source>
        <translation>%1: el valor a %2 nm es %3, por encima de %4</translation>
    </message>
    <message>
        <source>ALARM:%1 during the dry run: %2</source>
        <translation>ALARM:%1 durante la prueba en seco: %2</translation>
    </message>
    <message>
        <source>the controller reset during the dry run</source>
        <translation>el controlador se reinició durante la prueba en seco</translation>
    </message>
    <message>
        <source>the controller did not enter check mode ($C): error:%1 %2 (it must be Idle)</source>
        <translation>el controlador no entró en el modo de comprobación ($C): error:%1 %2 (debe estar en Idle)</translation>
    </message>
    <message>
        <source>an unexpected reply during the dry run</source>
        <translation>una respuesta inesperada durante la prueba en seco</translation>
    </message>
    <message>
        <source>the controller acknowledged a line that was never sent (garbage on the line, or another sender?)</source>
        <translation>el controlador confirmó una línea que nunca se envió (¿ruido en la línea u otro emisor?)</translation>
    </message>
    <message>
        <source>GRBL refused resume line %1: error:%2 (%3)</source>
        <translation>GRBL rechazó la línea de reanudación %1: error:%2 (%3)</translation>
    </message>
    <message>
        <source>GRBL refused line %1 &apos;%2&apos;: error:%3 (%4)</source>
        <translation>GRBL rechazó la línea %1 «%2»: error:%3 (%4)</translation>
    </message>
    <message>
        <source>ALARM:%1 (%2)</source>
        <translation>ALARM:%1 (%2)</translation>
    </message>
    <message>
        <source>the controller reset itself (start-up banner mid-job): power, cable or an emergency stop?</source>
        <translation>el controlador se reinició solo (mensaje de arranque en pleno trabajo): ¿corriente, cable o una parada de emergencia?</translation>
    </message>
    <message>
        <source>the controller reports Run but the needle has not moved for %1 s (a stalled motor or driver?)</source>
        <translation>el controlador indica Run pero la aguja no se ha movido en %1 s (¿un motor o un driver bloqueado?)</translation>
    </message>
    <message>
        <source>the controller is in alarm</source>
        <translation>el controlador está en alarma</translation>
    </message>
    <message>
        <source>unreadable reply from the controller (&apos;%1&apos;): the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>respuesta ilegible del controlador («%1»): la línea serie está alterada (¿cable, velocidad en baudios, otro programa en el puerto?)</translation>
    </message>
    <message>
        <source>Eq. 4 fit, start %1 of %2</source>
        <translation>ajuste de la Ec. 4, inicio %1 de %2</translation>
    </message>
    <message>
        <source>Eq. 4 fit done</source>
        <translation>ajuste de la Ec. 4 hecho</translation>
    </message>
    <message>
        <source>cross-validation fold %1 of %2: %3</source>
        <translation>validación cruzada, partición %1 de %2: %3</translation>
    </message>
    <message>
        <source>Eq. 5: concentration per ramp patch</source>
        <translation>Ec. 5: concentración por parche de rampa</translation>
    </message>
    <message>
        <source>calibration done</source>
        <translation>calibración hecha</translation>
    </message>
    <message>
        <source>the targets on the skin with the present inks</source>
        <translation>los colores objetivo sobre la piel con las tintas actuales</translation>
    </message>
    <message>
        <source>every target is already reproduced within %1 ΔE00 on this skin (mean %2): a new ink has nothing to gain</source>
        <translation>cada color objetivo ya se reproduce dentro de %1 ΔE00 en esta piel (media %2): una tinta nueva no tiene nada que ganar</translation>
    </message>
    <message>
        <source>nothing to gain</source>
        <translation>nada que ganar</translation>
    </message>
    <message>
        <source>the gamut with the new ink</source>
        <translation>la gama con la tinta nueva</translation>
    </message>
    <message>
        <source>the scattering bound S ≤ %1 is reached: lifting it may help more</source>
        <translation>se alcanza el límite de dispersión S ≤ %1: levantarlo puede ayudar más</translation>
    </message>
    <message>
        <source>done</source>
        <translation>hecho</translation>
    </message>
    <message>
        <source>invisible: %1 ΔE00 from the bare skin (under %2)</source>
        <translation>invisible: a %1 ΔE00 de la piel desnuda (menos de %2)</translation>
    </message>
    <message>
        <source>shifted: the skin moves it %1 ΔE00 (over %2)</source>
        <translation>desplazado: la piel lo mueve %1 ΔE00 (más de %2)</translation>
    </message>
    <message>
        <source>merges with key %1: %2 ΔE00 apart (under %3)</source>
        <translation>se funde con el color clave %1: a %2 ΔE00 (menos de %3)</translation>
    </message>
    <message>
        <source>the controller did not report its %1 travel ($%2); only the machine profile limits the job</source>
        <translation>el controlador no indicó su recorrido en %1 ($%2); solo el perfil de máquina limita el trabajo</translation>
    </message>
    <message>
        <source>the job moves %1 to %2 mm (machine position), beyond the controller&apos;s %3 mm travel ($%4); check the machine profile and the work zero</source>
        <translation>el trabajo mueve %1 a %2 mm (posición de máquina), más allá del recorrido de %3 mm del controlador ($%4); revise el perfil de máquina y el cero de trabajo</translation>
    </message>
    <message>
        <source>the controller did not report soft limits ($20)</source>
        <translation>el controlador no indicó los límites por software ($20)</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel; the studio checked the job&apos;s extent against $130-$132</source>
        <translation>los límites por software están desactivados ($20=0): el controlador no detendrá un movimiento fuera de su recorrido; el estudio comprobó la extensión del trabajo frente a $130–$132</translation>
    </message>
    <message>
        <source>the controller did not report $%1</source>
        <translation>el controlador no indicó $%1</translation>
    </message>
    <message>
        <source>the junction deviation $11=%1 mm is below the %2 mm the time estimate assumed: corners are slower, the job takes longer</source>
        <translation>la desviación de unión $11=%1 mm está por debajo de los %2 mm que supuso la estimación de tiempo: las esquinas son más lentas, el trabajo tarda más</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel</source>
        <translation>los límites por software están desactivados ($20=0): el controlador no detendrá un movimiento fuera de su recorrido</translation>
    </message>
    <message>
        <source>$30=%1 is below the gun&apos;s S%2: GRBL clamps the S word and the gun runs slower than calibrated</source>
        <translation>$30=%1 está por debajo del S%2 del dermógrafo: GRBL limita la palabra S y el dermógrafo gira más despacio de lo calibrado</translation>
    </message>
    <message>
        <source>laser mode is on ($32=1): GRBL switches the spindle output (the gun) by the motion; turn it off</source>
        <translation>el modo láser está activado ($32=1): GRBL conmuta la salida del husillo (el dermógrafo) con el movimiento; desactívelo</translation>
    </message>
    <message>
        <source>%1 %2=%3 steps/mm gives %4 mm steps, coarser than the %5 mm the job was planned for: positions are rounded</source>
        <translation>%1 %2=%3 pasos/mm da pasos de %4 mm, más gruesos que los %5 mm para los que se planificó el trabajo: las posiciones se redondean</translation>
    </message>
    <message>
        <source>the %1 max rate %2=%3 mm/min is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>la velocidad máxima en %1 %2=%3 mm/min está por debajo de los %4 que supuso la estimación de tiempo: el trabajo tarda más</translation>
    </message>
    <message>
        <source>the %1 acceleration %2=%3 mm/s2 is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>la aceleración en %1 %2=%3 mm/s2 está por debajo de los %4 que supuso la estimación de tiempo: el trabajo tarda más</translation>
    </message>
    <message>
        <source>the %1 travel %2=%3 mm is shorter than the profile&apos;s %4 mm: a job near the bed&apos;s far edge is refused</source>
        <translation>el recorrido en %1 %2=%3 mm es más corto que los %4 mm del perfil: se rechaza un trabajo cerca del borde lejano de la cama</translation>
    </message>
    <message>
        <source>this is not an ICC profile LittleCMS can read; the monitor stays sRGB</source>
        <translation>no es un perfil ICC que LittleCMS pueda leer; el monitor sigue en sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not an RGB profile, so it cannot describe a monitor; the monitor stays sRGB</source>
        <translation>el perfil ICC «%1» no es un perfil RGB, así que no puede describir un monitor; el monitor sigue en sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not a display profile; choose the monitor&apos;s profile (the monitor stays sRGB)</source>
        <translation>el perfil ICC «%1» no es un perfil de pantalla; elija el perfil del monitor (el monitor sigue en sRGB)</translation>
    </message>
    <message>
        <source>LittleCMS cannot convert sRGB to the ICC profile &apos;%1&apos;; the monitor stays sRGB</source>
        <translation>LittleCMS no puede convertir sRGB al perfil ICC «%1»; el monitor sigue en sRGB</translation>
    </message>
    <message>
        <source>cannot open the OpenColorIO config &apos;%1&apos;: no such file</source>
        <translation>no se puede abrir la configuración de OpenColorIO «%1»: el archivo no existe</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has neither an sRGB colour space (named sRGB, sRGB - Texture or srgb_tx) nor the aces_interchange role, so designs cannot be brought to the studio&apos;s sRGB through it; add one of them to the config</source>
        <translation>la configuración de OpenColorIO «%1» no tiene ni un espacio de color sRGB (llamado sRGB, sRGB - Texture o srgb_tx) ni el rol aces_interchange, así que no puede llevar los diseños al sRGB del estudio; añada uno de los dos a la configuración</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; cannot be used: %2</source>
        <translation>la configuración de OpenColorIO «%1» no se puede usar: %2</translation>
    </message>
    <message>
        <source>the OCIO environment variable is not set</source>
        <translation>la variable de entorno OCIO no está definida</translation>
    </message>
    <message>
        <source>the built-in OpenColorIO config has no colour space &apos;%1&apos; (it has sRGB, Linear Rec.709, Display P3, ACEScg and ACES2065-1)</source>
        <translation>la configuración integrada de OpenColorIO no tiene el espacio de color «%1» (tiene sRGB, Linear Rec.709, Display P3, ACEScg y ACES2065-1)</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has no colour space &apos;%2&apos;</source>
        <translation>la configuración de OpenColorIO «%1» no tiene el espacio de color «%2»</translation>
    </message>
    <message>
        <source>OpenColorIO cannot convert &apos;%1&apos; to sRGB: %2</source>
        <translation>OpenColorIO no puede convertir «%1» a sRGB: %2</translation>
    </message>
    <message>
        <source>there is no baked soft-proof table to export yet</source>
        <translation>todavía no hay una tabla de prueba en pantalla calculada que exportar</translation>
    </message>
    <message>
        <source>cannot create the folder &apos;%1&apos;</source>
        <translation>no se puede crear la carpeta «%1»</translation>
    </message>
    <message>
        <source>cannot make the OpenColorIO config: %1</source>
        <translation>no se puede crear la configuración de OpenColorIO: %1</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; does not validate: %2</source>
        <translation>la configuración de OpenColorIO «%1» no supera la validación: %2</translation>
    </message>
    <message>
        <source>design.input_colour_space is empty (leave it out for automatic)</source>
        <translation>design.input_colour_space está vacío (omítalo para automático)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for an ICC profile</source>
        <translation>«%1» es demasiado grande para un perfil ICC</translation>
    </message>
    <message>
        <source>cannot open the monitor profile &apos;%1&apos;: %2</source>
        <translation>no se puede abrir el perfil del monitor «%1»: %2</translation>
    </message>
    <message>
        <source>the job finished at %1: its checkpoint is spent, and resuming would tattoo it again</source>
        <translation>el trabajo terminó el %1: su punto de control está agotado, y reanudarlo lo tatuaría otra vez</translation>
    </message>
    <message>
        <source>a run from this checkpoint started at %1 and did not stop cleanly, so where the needle got to is unknown: see the job&apos;s log, and prepare what is left as a new job</source>
        <translation>una ejecución desde este punto de control empezó el %1 y no se detuvo limpiamente, así que no se sabe hasta dónde llegó la aguja: consulte el registro del trabajo y prepare lo que falta como un trabajo nuevo</translation>
    </message>
    <message>
        <source>the checkpoint belongs to another job</source>
        <translation>el punto de control pertenece a otro trabajo</translation>
    </message>
    <message>
        <source>the checkpoint names ink %1, but the job has %2</source>
        <translation>el punto de control indica la tinta %1, pero el trabajo tiene %2</translation>
    </message>
    <message>
        <source>the checkpoint is past the end of ink %1 (%2 lines)</source>
        <translation>el punto de control está más allá del final de la tinta %1 (%2 líneas)</translation>
    </message>
    <message>
        <source>the job stopped on another controller (%1; this one is %2): its work coordinates are not this machine&apos;s</source>
        <translation>el trabajo se detuvo en otro controlador (%1; este es %2): sus coordenadas de trabajo no son las de esta máquina</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s version must be 2 or 4, not %1</source>
        <translation>la versión del perfil ICC debe ser 2 o 4, no %1</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour is greyer than C*ab %3 (%4 % of the most colourful one): lower --t-skin or --t-old</source>
        <translation>todo color que las tintas dan en esta piel a %1 ΔE00 de ella y a %2 ΔE00 del color antiguo es más gris que C*ab %3 (el %4 % del más colorido): baje --t-skin o --t-old</translation>
    </message>
    <message>
        <source>a cover-up job tattoos the plan&apos;s added colour ink: functional inks and traces are jobs of their own</source>
        <translation>un trabajo de tapado tatúa la tinta de color que añade el plan: las tintas funcionales y las pistas son trabajos aparte</translation>
    </message>
    <message>
        <source>the preview was cancelled</source>
        <translation>la vista previa se canceló</translation>
    </message>
    <message>
        <source>no writer for &apos;%1&apos;</source>
        <translation>no hay escritor para «%1»</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos;: %2</source>
        <translation>error al escribir «%1»: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;</source>
        <translation>no se puede reemplazar «%1»</translation>
    </message>
    <message>
        <source>Resampling to the machine grid</source>
        <translation>Remuestreando a la rejilla de la máquina</translation>
    </message>
    <message>
        <source>Baking the separation for this skin</source>
        <translation>Calculando la separación para esta piel</translation>
    </message>
    <message>
        <source>Turning colours into liftoffs</source>
        <translation>Convirtiendo colores en liftoffs</translation>
    </message>
    <message>
        <source>Planning toolpaths and writing G-code</source>
        <translation>Planificando trayectorias y escribiendo G-code</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hecho</translation>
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
        <translation>Desconectado.</translation>
    </message>
    <message>
        <source>Unreadable bytes from the controller: the serial line is garbled.</source>
        <translation>Bytes ilegibles del controlador: la línea serie está alterada.</translation>
    </message>
    <message>
        <source>%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>%1 bytes ilegibles del controlador: la línea serie está alterada (¿cable, velocidad en baudios, otro programa en el puerto?)</translation>
    </message>
    <message>
        <source>No answer from the controller on %1 (attempt %2 of %3); resetting it again.</source>
        <translation>Sin respuesta del controlador en %1 (intento %2 de %3); se reinicia otra vez.</translation>
    </message>
    <message>
        <source>No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.</source>
        <translation>Ningún controlador GRBL respondió en %1 (sin mensaje de arranque); compruebe el puerto y la velocidad en baudios.</translation>
    </message>
    <message>
        <source>The controller sent nothing for %1 s.</source>
        <translation>El controlador no envió nada durante %1 s.</translation>
    </message>
    <message>
        <source>the port was closed during the job</source>
        <translation>el puerto se cerró durante el trabajo</translation>
    </message>
    <message>
        <source>The port was closed during the job.</source>
        <translation>El puerto se cerró durante el trabajo.</translation>
    </message>
    <message>
        <source>The port was closed during the dry run.</source>
        <translation>El puerto se cerró durante la prueba en seco.</translation>
    </message>
    <message>
        <source>ALARM:%1 — %2</source>
        <translation>ALARM:%1 — %2</translation>
    </message>
    <message>
        <source>The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) before a job, after checking that nothing is in the way.</source>
        <translation>El controlador está bloqueado en estado de alarma: llévelo al origen (Home, $H) o desbloquéelo (Unlock, $X) antes de un trabajo, tras comprobar que nada estorba.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is on ($C): it parses lines without moving.</source>
        <translation>El modo de comprobación del controlador está activado ($C): analiza las líneas sin moverse.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is off: it moves again (GRBL resets itself as it leaves it).</source>
        <translation>El modo de comprobación del controlador está desactivado: vuelve a moverse (GRBL se reinicia al salir de él).</translation>
    </message>
    <message>
        <source>The controller refused %1: error:%2 — %3</source>
        <translation>El controlador rechazó %1: error:%2 — %3</translation>
    </message>
    <message>
        <source>Written: %1</source>
        <translation>Escrito: %1</translation>
    </message>
    <message>
        <source>error:%1 — %2</source>
        <translation>error:%1 — %2</translation>
    </message>
    <message>
        <source>The controller reports its status every %1 s, not every %2 s as asked; positions and stall detection allow for it.</source>
        <translation>El controlador informa de su estado cada %1 s, no cada %2 s como se pidió; las posiciones y la detección de bloqueos lo tienen en cuenta.</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>El trabajo no se inició: %1</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Nota: %1</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Conecte primero la máquina.</translation>
    </message>
    <message>
        <source>A job is already running.</source>
        <translation>Ya hay un trabajo en marcha.</translation>
    </message>
    <message>
        <source>No frame: %1</source>
        <translation>Sin marco: %1</translation>
    </message>
    <message>
        <source>No air run: %1</source>
        <translation>Sin recorrido en vacío: %1</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle to start (unlock or home it).</source>
        <translation>La máquina está en %1; debe estar en Idle para empezar (desbloquéela o llévela al origen).</translation>
    </message>
    <message>
        <source>The job was not started: the checkpoint beside it cannot be written (%1).</source>
        <translation>El trabajo no se inició: no se puede escribir el punto de control junto a él (%1).</translation>
    </message>
    <message>
        <source>Connect to an idle machine to resume.</source>
        <translation>Conecte una máquina en Idle para reanudar.</translation>
    </message>
    <message>
        <source>Not resumed: %1. Nothing was sent.</source>
        <translation>No se reanudó: %1. No se envió nada.</translation>
    </message>
    <message>
        <source>Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.</source>
        <translation>No se reanudó: no se puede marcar el punto de control como usado (%1). No se envió nada.</translation>
    </message>
    <message>
        <source>Resuming %1 at line %2 of %3. Re-apply the ink if the gun was cleaned or changed. %4</source>
        <translation>Reanudando %1 en la línea %2 de %3. Vuelva a aplicar la tinta si la máquina se limpió o se cambió. %4</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle for a dry run (unlock or home it).</source>
        <translation>La máquina está en %1; debe estar en Idle para una prueba en seco (desbloquéela o llévela al origen).</translation>
    </message>
    <message>
        <source>ink %1, line %2 &apos;%3&apos;: error:%4 — %5</source>
        <translation>tinta %1, línea %2 «%3»: error:%4 — %5</translation>
    </message>
    <message>
        <source>Not now: a job is running or the machine is not connected.</source>
        <translation>Ahora no: hay un trabajo en marcha o la máquina no está conectada.</translation>
    </message>
    <message>
        <source>Not now: a job is running, settings are being written, or the machine is not connected.</source>
        <translation>Ahora no: hay un trabajo en marcha, se están escribiendo ajustes o la máquina no está conectada.</translation>
    </message>
    <message>
        <source>Not a setting: &apos;%1&apos; (expected $N=value)</source>
        <translation>No es un ajuste: «%1» (se esperaba $N=valor)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>detenido por el operador</translation>
    </message>
    <message>
        <source>Stopped by the operator.</source>
        <translation>Detenido por el operador.</translation>
    </message>
    <message>
        <source>Emergency stop.</source>
        <translation>Parada de emergencia.</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>parada de emergencia</translation>
    </message>
    <message>
        <source>Cannot save the checkpoint: %1</source>
        <translation>No se puede guardar el punto de control: %1</translation>
    </message>
    <message>
        <source>The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete it, so that nobody resumes the finished job.</source>
        <translation>El trabajo terminó, pero su punto de control %1 no se puede marcar como agotado (%2): bórrelo para que nadie reanude el trabajo terminado.</translation>
    </message>
    <message>
        <source>The serial port failed: %1</source>
        <translation>Falló el puerto serie: %1</translation>
    </message>
    <message>
        <source>the embedded try-on photo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>la foto de prueba incrustada está dañada (su SHA-1 no es el registrado)</translation>
    </message>
    <message>
        <source>try_on.placement.corners_px must hold four [x, y] points</source>
        <translation>try_on.placement.corners_px debe contener cuatro puntos [x, y]</translation>
    </message>
    <message>
        <source>try_on.placement.bend_axis must be height or width</source>
        <translation>try_on.placement.bend_axis debe ser height o width</translation>
    </message>
    <message>
        <source>try_on.placement.ruler needs two different ends and a positive length</source>
        <translation>try_on.placement.ruler necesita dos extremos distintos y una longitud positiva</translation>
    </message>
    <message>
        <source>try_on.placement: the corners must be finite and the sizes 0 or positive</source>
        <translation>try_on.placement: las esquinas deben ser finitas y los tamaños 0 o positivos</translation>
    </message>
    <message>
        <source>black</source>
        <translation>negro</translation>
    </message>
    <message>
        <source>white</source>
        <translation>blanco</translation>
    </message>
    <message>
        <source>dark grey</source>
        <translation>gris oscuro</translation>
    </message>
    <message>
        <source>grey</source>
        <translation>gris</translation>
    </message>
    <message>
        <source>pink</source>
        <translation>rosa</translation>
    </message>
    <message>
        <source>dark red</source>
        <translation>rojo oscuro</translation>
    </message>
    <message>
        <source>red</source>
        <translation>rojo</translation>
    </message>
    <message>
        <source>brown</source>
        <translation>marrón</translation>
    </message>
    <message>
        <source>orange</source>
        <translation>naranja</translation>
    </message>
    <message>
        <source>olive</source>
        <translation>oliva</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>amarillo</translation>
    </message>
    <message>
        <source>yellow-green</source>
        <translation>verde amarillento</translation>
    </message>
    <message>
        <source>dark green</source>
        <translation>verde oscuro</translation>
    </message>
    <message>
        <source>green</source>
        <translation>verde</translation>
    </message>
    <message>
        <source>turquoise</source>
        <translation>turquesa</translation>
    </message>
    <message>
        <source>dark blue</source>
        <translation>azul oscuro</translation>
    </message>
    <message>
        <source>blue</source>
        <translation>azul</translation>
    </message>
    <message>
        <source>violet</source>
        <translation>violeta</translation>
    </message>
    <message>
        <source>purple</source>
        <translation>morado</translation>
    </message>
    <message>
        <source>magenta</source>
        <translation>magenta</translation>
    </message>
    <message>
        <source>the bend needs the design&apos;s size: draw a ruler on the photo or give the design&apos;s width in mm</source>
        <translation>la curvatura necesita el tamaño del diseño: dibuja una regla en la foto o indica el ancho del diseño en mm</translation>
    </message>
    <message>
        <source>the design wraps more than half way round the limb at a %1 mm radius; give a larger radius</source>
        <translation>con un radio de %1 mm el diseño rodea más de medio miembro; indica un radio mayor</translation>
    </message>
    <message>
        <source>there is no design to try on</source>
        <translation>no hay ningún diseño para probar</translation>
    </message>
    <message>
        <source>there is no photo to try the design on</source>
        <translation>no hay ninguna foto en la que probar el diseño</translation>
    </message>
    <message>
        <source>the try-on was cancelled</source>
        <translation>la prueba se canceló</translation>
    </message>
    <message>
        <source>the design has no size to place</source>
        <translation>el diseño no tiene tamaño para colocarlo</translation>
    </message>
    <message>
        <source>a corner of the placement is not a number</source>
        <translation>una esquina de la colocación no es un número</translation>
    </message>
    <message>
        <source>the design&apos;s four corners do not make a quad (they cross, fold or lie on a line); drag them apart</source>
        <translation>las cuatro esquinas del diseño no forman un cuadrilátero (se cruzan, se pliegan o están en una línea); sepáralas</translation>
    </message>
    <message>
        <source>the prediction is not the design&apos;s size</source>
        <translation>la predicción no tiene el tamaño del diseño</translation>
    </message>
    <message>
        <source>the proof needs the design and its prediction</source>
        <translation>la prueba necesita el diseño y su predicción</translation>
    </message>
    <message>
        <source>predicting the design on the skin</source>
        <translation>prediciendo el diseño sobre la piel</translation>
    </message>
    <message>
        <source>putting the tattoo on the photo</source>
        <translation>poniendo el tatuaje en la foto</translation>
    </message>
    <message>
        <source>estimating the machine time</source>
        <translation>estimando el tiempo de máquina</translation>
    </message>
    <message>
        <source>the proof was cancelled</source>
        <translation>la prueba se canceló</translation>
    </message>
    <message>
        <source>writing the proof</source>
        <translation>escribiendo la prueba</translation>
    </message>
    <message>
        <source>%1.data_base64: %2</source>
        <translation>%1.data_base64: %2</translation>
    </message>
    <message>
        <source>there is no design to age</source>
        <translation>no hay ningún diseño que envejecer</translation>
    </message>
    <message>
        <source>ageing needs the design&apos;s width on the skin in mm</source>
        <translation>el envejecimiento necesita el ancho del diseño sobre la piel en mm</translation>
    </message>
    <message>
        <source>the preview&apos;s table is for another ink set</source>
        <translation>la tabla de la vista previa es de otro juego de tintas</translation>
    </message>
    <message>
        <source>the age must be from 0 to 100 years, not %1</source>
        <translation>la edad debe estar entre 0 y 100 años, no %1</translation>
    </message>
    <message>
        <source>the spread after 10 years must be from 0 to 10 mm</source>
        <translation>la difusión a los 10 años debe estar entre 0 y 10 mm</translation>
    </message>
    <message>
        <source>the ageing input is for another ink set</source>
        <translation>los datos de envejecimiento son de otro juego de tintas</translation>
    </message>
    <message>
        <source>the ageing was cancelled</source>
        <translation>el envejecimiento se canceló</translation>
    </message>
    <message>
        <source>must be a positive number of years</source>
        <translation>debe ser un número positivo de años</translation>
    </message>
    <message>
        <source>ageing.sun must be none, low or high</source>
        <translation>ageing.sun debe ser none, low o high</translation>
    </message>
    <message>
        <source>ageing.half_life_years.%1 must be a positive number of years</source>
        <translation>ageing.half_life_years.%1 debe ser un número positivo de años</translation>
    </message>
    <message>
        <source>ageing.years must be from 0 to 100</source>
        <translation>ageing.years debe estar entre 0 y 100</translation>
    </message>
    <message>
        <source>ageing.sigma10_mm must be from 0 to 10</source>
        <translation>ageing.sigma10_mm debe estar entre 0 y 10</translation>
    </message>
    <message>
        <source>the fade scale must be from 0 to 100</source>
        <translation>la escala de desvanecimiento debe estar entre 0 y 100</translation>
    </message>
    <message>
        <source>the photo of the old tattoo is not on the design&apos;s pixels</source>
        <translation>la foto del tatuaje antiguo no está en los píxeles del diseño</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s age must be more than 0 and at most 100 years</source>
        <translation>la edad del tatuaje antiguo debe ser mayor que 0 y como mucho 100 años</translation>
    </message>
    <message>
        <source>the design has no ink to compare with the photo</source>
        <translation>el diseño no tiene tinta que comparar con la foto</translation>
    </message>
    <message>
        <source>the fit was cancelled</source>
        <translation>el ajuste se canceló</translation>
    </message>
    <message>
        <source>ageing.fade_scale must be from 0 to 100</source>
        <translation>ageing.fade_scale debe estar entre 0 y 100</translation>
    </message>
    <message>
        <source>ageing.aged_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>ageing.aged_substrate &apos;%1&apos; no está ni en la biblioteca ni en el proyecto</translation>
    </message>
    <message>
        <source>there is no image to write</source>
        <translation>no hay ninguna imagen que escribir</translation>
    </message>
    <message>
        <source>the image was not written: cancelled</source>
        <translation>la imagen no se escribió: cancelado</translation>
    </message>
    <message>
        <source>the ink maps were not written: cancelled</source>
        <translation>los mapas de tinta no se escribieron: cancelado</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingPanel</name>
    <message>
        <source>How many years after healing</source>
        <translation>Cuántos años después de cicatrizar</translation>
    </message>
    <message>
        <source>no sun</source>
        <translation>sin sol</translation>
    </message>
    <message>
        <source>some sun</source>
        <translation>algo de sol</translation>
    </message>
    <message>
        <source>much sun</source>
        <translation>mucho sol</translation>
    </message>
    <message>
        <source>The sun fades inks faster: 1, 1.5 or 3 times as fast (assumptions; see the user guide)</source>
        <translation>El sol destiñe las tintas más rápido: 1, 1,5 o 3 veces más (supuestos; ver la guía del usuario)</translation>
    </message>
    <message>
        <source>Model &amp;Settings…</source>
        <translation>&amp;Ajustes del modelo…</translation>
    </message>
    <message>
        <source>The spread after 10 years, spreading and fading, and each ink&apos;s half-life</source>
        <translation>La difusión a los 10 años, difusión y desvanecimiento, y la vida media de cada tinta</translation>
    </message>
    <message>
        <source>Lines thinner and gaps narrower than the spread keeps at this age</source>
        <translation>Líneas más finas y huecos más estrechos de lo que la difusión conserva a esta edad</translation>
    </message>
    <message>
        <source>Age:</source>
        <translation>Edad:</translation>
    </message>
    <message>
        <source>Sun:</source>
        <translation>Sol:</translation>
    </message>
    <message>
        <source>Details at risk:</source>
        <translation>Detalles en riesgo:</translation>
    </message>
    <message>
        <source>line of %1, %2 mm wide (at %3, %4 mm)</source>
        <translation>línea de %1, %2 mm de ancho (en %3, %4 mm)</translation>
    </message>
    <message>
        <source>gap of %1 mm (at %2, %3 mm)</source>
        <translation>hueco de %1 mm (en %2, %3 mm)</translation>
    </message>
    <message>
        <source>In %1 years the ink has spread by σ %2 mm; %3 details at risk.</source>
        <translation>En %1 años la tinta se ha difundido σ %2 mm; %3 detalles en riesgo.</translation>
    </message>
    <message>
        <source>Change Sun Exposure</source>
        <translation>Cambiar la exposición al sol</translation>
    </message>
    <message>
        <source>Change Age</source>
        <translation>Cambiar la edad</translation>
    </message>
    <message>
        <source>%1 years</source>
        <translation>%1 años</translation>
    </message>
    <message>
        <source>Ageing Model</source>
        <translation>Modelo de envejecimiento</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How far the ink has spread after 10 years (σ of a Gaussian; 0.4 mm by default, after I. Eames 2011)</source>
        <translation>Cuánto se ha difundido la tinta a los 10 años (σ de una gaussiana; 0,4 mm por defecto, según I. Eames 2011)</translation>
    </message>
    <message>
        <source>Spreading</source>
        <translation>Difusión</translation>
    </message>
    <message>
        <source>Fading</source>
        <translation>Desvanecimiento</translation>
    </message>
    <message>
        <source>Spread after 10 years:</source>
        <translation>Difusión a los 10 años:</translation>
    </message>
    <message>
        <source> years</source>
        <translation> años</translation>
    </message>
    <message>
        <source>Out of the sun; the device file&apos;s value or an assumption from the ink&apos;s colour until you set one</source>
        <translation>Sin sol; el valor del archivo del dispositivo o un supuesto según el color de la tinta hasta que pongas uno</translation>
    </message>
    <message>
        <source>Half-life of %1:</source>
        <translation>Vida media de %1:</translation>
    </message>
    <message>
        <source>Change Ageing Model</source>
        <translation>Cambiar el modelo de envejecimiento</translation>
    </message>
    <message>
        <source>&amp;Fit to an Old Tattoo…</source>
        <translation>&amp;Ajustar a un tatuaje antiguo…</translation>
    </message>
    <message>
        <source>The spread and the fading fitted to a photo of one of the client&apos;s healed tattoos of known age, and its design</source>
        <translation>La difusión y el desvanecimiento ajustados a una foto de un tatuaje cicatrizado del cliente de edad conocida y a su diseño</translation>
    </message>
    <message>
        <source>Fit Ageing to an Old Tattoo</source>
        <translation>Ajustar el envejecimiento a un tatuaje antiguo</translation>
    </message>
    <message>
        <source>Fitted to the old tattoo: spread %1 mm after 10 years, fading ×%2 (mean %3 ΔE00 from the photo; %4 with the defaults).</source>
        <translation>Ajustado al tatuaje antiguo: difusión %1 mm a los 10 años, desvanecimiento ×%2 (media %3 ΔE00 de la foto; %4 con los valores por defecto).</translation>
    </message>
    <message>
        <source>The Old Tattoo&apos;s Design</source>
        <translation>El diseño del tatuaje antiguo</translation>
    </message>
    <message>
        <source>A Photo of the Old Tattoo Healed, Framed as Its Design</source>
        <translation>Una foto del tatuaje antiguo cicatrizado, encuadrada como su diseño</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Fit to an Old Tattoo</source>
        <translation>Ajustar a un tatuaje antiguo</translation>
    </message>
    <message>
        <source>How many years old is that tattoo?</source>
        <translation>¿Cuántos años tiene ese tatuaje?</translation>
    </message>
    <message>
        <source>The preview is not ready yet; fit when it shows.</source>
        <translation>La vista previa aún no está lista; ajusta cuando aparezca.</translation>
    </message>
    <message>
        <source>Fitting the ageing to the old tattoo…</source>
        <translation>Ajustando el envejecimiento al tatuaje antiguo…</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>sin cambios</translation>
    </message>
    <message>
        <source>The skin at that age, if it will change (a tan, a lighter skin); the ink is coloured on it</source>
        <translation>La piel a esa edad, si va a cambiar (bronceado, piel más clara); la tinta se colorea sobre ella</translation>
    </message>
    <message>
        <source>Skin then:</source>
        <translation>Piel entonces:</translation>
    </message>
    <message>
        <source>Change the Skin in Later Years</source>
        <translation>Cambiar la piel en años posteriores</translation>
    </message>
    <message>
        <source>The skin &apos;%1&apos; is not in the library.</source>
        <translation>La piel &apos;%1&apos; no está en la biblioteca.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingView</name>
    <message>
        <source>Left: the tattoo healed. Right: the same in the years the Ageing panel says, with the details at risk marked.</source>
        <translation>Izquierda: el tatuaje cicatrizado. Derecha: el mismo tras los años que indica el panel de envejecimiento, con los detalles en riesgo marcados.</translation>
    </message>
    <message>
        <source>The aged tattoo is being computed…</source>
        <translation>Se está calculando el tatuaje envejecido…</translation>
    </message>
    <message>
        <source>Healed</source>
        <translation>Cicatrizado</translation>
    </message>
    <message>
        <source>In %1 years: details at risk: %2</source>
        <translation>En %1 años: detalles en riesgo: %2</translation>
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
        <translation>Falló el guardado automático: %1</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate</source>
        <translation>Calibrar</translation>
    </message>
    <message>
        <source>Calibration target</source>
        <translation>Carta de calibración</translation>
    </message>
    <message>
        <source>Choose what to calibrate, save the target, tattoo it and measure every patch.</source>
        <translation>Elija qué calibrar, guarde la carta, tatúela y mida cada parche.</translation>
    </message>
    <message>
        <source>The machine and its inks (primaries target, plus the liftoff ramps)</source>
        <translation>La máquina y sus tintas (carta de primarios, más las rampas de liftoff)</translation>
    </message>
    <message>
        <source>A new skin sheet, with the current inks (skin set: five patches)</source>
        <translation>Una nueva lámina de piel, con las tintas actuales (juego de piel: cinco parches)</translation>
    </message>
    <message>
        <source>Save Target Files…</source>
        <translation>Guardar archivos de la carta…</translation>
    </message>
    <message>
        <source>Folder for the Target Files</source>
        <translation>Carpeta para los archivos de la carta</translation>
    </message>
    <message>
        <source>Cannot save the target</source>
        <translation>No se puede guardar la carta</translation>
    </message>
    <message>
        <source>Import measurements</source>
        <translation>Importar mediciones</translation>
    </message>
    <message>
        <source>CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID.</source>
        <translation>CGATS (i1Profiler, ArgyllCMS .ti3) o CSV, cualquier rejilla de longitudes de onda; los parches se emparejan por SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Primaries:</source>
        <translation>Primarios:</translation>
    </message>
    <message>
        <source>Ramps (optional):</source>
        <translation>Rampas (opcional):</translation>
    </message>
    <message>
        <source>Skin set:</source>
        <translation>Juego de piel:</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>no cargado</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>Open Measurements</source>
        <translation>Abrir mediciones</translation>
    </message>
    <message>
        <source>Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)</source>
        <translation>Mediciones (*.txt *.cgats *.ti3 *.csv *.tsv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurements</source>
        <translation>No se pueden importar las mediciones</translation>
    </message>
    <message>
        <source>Use Virtual Lab Measurements</source>
        <translation>Usar mediciones del laboratorio virtual</translation>
    </message>
    <message>
        <source>Simulate tattooing and measuring the target with the virtual lab&apos;s machine (realistic noise)</source>
        <translation>Simular el tatuado y la medición de la carta con la máquina del laboratorio virtual (ruido realista)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajustar</translation>
    </message>
    <message>
        <source>Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save.</source>
        <translation>Ajuste de Kubelka-Munk con Ceres (método Ec. 4–6); el dispositivo actual no se toca hasta que guarde.</translation>
    </message>
    <message>
        <source>Cancel Fit</source>
        <translation>Cancelar ajuste</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revisar</translation>
    </message>
    <message>
        <source>Patch</source>
        <translation>Parche</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Contenido</translation>
    </message>
    <message>
        <source>ΔE00</source>
        <translation>ΔE00</translation>
    </message>
    <message>
        <source>Measured L*a*b*</source>
        <translation>L*a*b* medido</translation>
    </message>
    <message>
        <source>Predicted L*a*b*</source>
        <translation>L*a*b* predicho</translation>
    </message>
    <message>
        <source>Measured | Predicted</source>
        <translation>Medido | Predicho</translation>
    </message>
    <message>
        <source>ΔE00 Histogram</source>
        <translation>Histograma de ΔE00</translation>
    </message>
    <message>
        <source>ΔE00 Table</source>
        <translation>Tabla de ΔE00</translation>
    </message>
    <message>
        <source>K and S Spectra</source>
        <translation>Espectros K y S</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <source>e.g. client-0412</source>
        <translation>p. ej., cliente-0412</translation>
    </message>
    <message>
        <source>Use it in the studio now</source>
        <translation>Usarlo ahora en el estudio</translation>
    </message>
    <message>
        <source>Save to File…</source>
        <translation>Guardar en archivo…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Guardar calibración</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>No se puede guardar</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <source>Skin id:</source>
        <translation>Id de la piel:</translation>
    </message>
    <message>
        <source>My machine</source>
        <translation>Mi máquina</translation>
    </message>
    <message>
        <source>New skin</source>
        <translation>Piel nueva</translation>
    </message>
    <message>
        <source>Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo both targets on the white sheet, measure every patch keeping its SAMPLE_ID.</source>
        <translation>Primarios: %1 parches de 6 mm (cada tinta al 25/50/75/100 % de cobertura, combinadas hasta el 100 %). Rampas: %2 parches, cada tinta sola de 0,5 a 2,4 mm. Guarde los archivos de la carta, tatúe ambas cartas en la lámina blanca y mida cada parche conservando su SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it on the new skin sheet and measure every patch.</source>
        <translation>Juego de piel: la lámina desnuda y cada tinta en su nivel más fuerte (%1 parches). Tatúelo en la nueva lámina de piel y mida cada parche.</translation>
    </message>
    <message>
        <source>%1 (%2 patches)</source>
        <translation>%1 (%2 parches)</translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>No importado: %1</translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation>Importado %1.</translation>
    </message>
    <message>
        <source>virtual lab</source>
        <translation>laboratorio virtual</translation>
    </message>
    <message>
        <source>virtual lab, Monk 5 sheet</source>
        <translation>laboratorio virtual, lámina Monk 5</translation>
    </message>
    <message>
        <source>Virtual-lab measurements with realistic noise.</source>
        <translation>Mediciones del laboratorio virtual con ruido realista.</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Ajustando…</translation>
    </message>
    <message>
        <source>Done: mean %1, max %2 ΔE00. Continue to review the fit.</source>
        <translation>Hecho: media %1, máx. %2 ΔE00. Continúe para revisar el ajuste.</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>sin resultado</translation>
    </message>
    <message>
        <source>The fit did not succeed: %1</source>
        <translation>El ajuste no tuvo éxito: %1</translation>
    </message>
    <message>
        <source>Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.</source>
        <translation>Ajuste: media %1, desv. %2, máx. %3 ΔE00 en %4 parches.</translation>
    </message>
    <message>
        <source>%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).</source>
        <translation>Validación cruzada de %1 particiones: media %2, desv. %3, máx. %4 ΔE00 (el artículo indica 2,6 / 1,1 / 5,2).</translation>
    </message>
    <message>
        <source>Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).</source>
        <translation>Ajuste de la piel: media %1, desv. %2, máx. %3 ΔE00 en los cinco parches (el artículo indica 0,84 / 0,64 / 2,22).</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>no se puede escribir «%1»: %2</translation>
    </message>
    <message>
        <source>primaries</source>
        <translation>primarios</translation>
    </message>
    <message>
        <source>ramps</source>
        <translation>rampas</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CompareView</name>
    <message>
        <source>Design</source>
        <translation>Diseño</translation>
    </message>
    <message>
        <source>Predicted on skin (healed)</source>
        <translation>Predicción sobre la piel (cicatrizado)</translation>
    </message>
    <message>
        <source>Design (click or press T to see the prediction)</source>
        <translation>Diseño (haga clic o pulse T para ver la predicción)</translation>
    </message>
    <message>
        <source>Predicted (click or press T to see the design)</source>
        <translation>Predicción (haga clic o pulse T para ver el diseño)</translation>
    </message>
    <message>
        <source>Out of gamut: hatched colours cannot show on this skin</source>
        <translation>Fuera de gama: los colores rayados no pueden verse en esta piel</translation>
    </message>
    <message>
        <source>ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10</source>
        <translation>ΔE00 deseado frente a predicho: azul 0, verde 2, amarillo 5, rojo ≥ 10</translation>
    </message>
    <message>
        <source>Design | prediction (drag the divider)</source>
        <translation>Diseño | predicción (arrastre el divisor)</translation>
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
        <translation>Sin tapado: cargue el tatuaje antiguo en el panel Tapado</translation>
    </message>
    <message>
        <source>Old tattoo on the skin</source>
        <translation>Tatuaje antiguo en la piel</translation>
    </message>
    <message>
        <source>New design over it, as planned (Eq. 10)</source>
        <translation>Diseño nuevo encima, según el plan (Ec. 10)</translation>
    </message>
    <message>
        <source>As planned (Eq. 10)</source>
        <translation>Según el plan (Ec. 10)</translation>
    </message>
    <message>
        <source>By the rule of thumb</source>
        <translation>Según la regla empírica</translation>
    </message>
    <message>
        <source>Old tattoo under the new design: drag to align it (opacity and scale in the Cover-up panel)</source>
        <translation>Tatuaje antiguo bajo el diseño nuevo: arrástrelo para alinearlo (opacidad y escala en el panel Tapado)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ControllerSettingsView</name>
    <message>
        <source>Setting</source>
        <translation>Ajuste</translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation>Significado</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <source>Machine profile</source>
        <translation>Perfil de máquina</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>Read Settings Again ($$)</source>
        <translation>Leer de nuevo los ajustes ($$)</translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation>al menos %1</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>no indicado</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>coincide</translation>
    </message>
    <message>
        <source>Write the Profile&apos;s Values…</source>
        <translation>Escribir los valores del perfil…</translation>
    </message>
    <message>
        <source>Sets soft limits, laser mode, the gun&apos;s range, junction deviation, rates and accelerations to what the machine profile and the time estimates assume. Steps per mm and travel are the machine&apos;s own and are never written.</source>
        <translation>Ajusta los límites por software, el modo láser, el rango de la máquina, la desviación en esquinas, las velocidades y aceleraciones a lo que suponen el perfil de la máquina y las estimaciones de tiempo. Los pasos por mm y el recorrido son de la máquina y nunca se escriben.</translation>
    </message>
    <message>
        <source>$%1 %2: %3 → %4</source>
        <translation>$%1 %2: %3 → %4</translation>
    </message>
    <message>
        <source>Write these settings into the controller (its EEPROM)?</source>
        <translation>¿Escribir estos ajustes en el controlador (su EEPROM)?</translation>
    </message>
    <message>
        <source>Soft limits need homing ($22=1) on the controller; without it GRBL refuses $20=1 and says so.</source>
        <translation>Los límites por software necesitan el homing ($22=1) en el controlador; sin él GRBL rechaza $20=1 y lo dice.</translation>
    </message>
    <message>
        <source>Write Controller Settings</source>
        <translation>Escribir ajustes del controlador</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupController</name>
    <message>
        <source>Reading the old tattoo</source>
        <translation>Leyendo el tatuaje antiguo</translation>
    </message>
    <message>
        <source>Reading the old job&apos;s G-code</source>
        <translation>Leyendo el G-code del trabajo antiguo</translation>
    </message>
    <message>
        <source>Separating the old ink</source>
        <translation>Separando la tinta antigua</translation>
    </message>
    <message>
        <source>Planning the new ink over the old (Eq. 10)</source>
        <translation>Planificando la tinta nueva sobre la antigua (Ec. 10)</translation>
    </message>
    <message>
        <source>Drawing the results</source>
        <translation>Dibujando los resultados</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hecho</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Cargar tatuaje antiguo</translation>
    </message>
    <message>
        <source>Align Old Tattoo</source>
        <translation>Alinear tatuaje antiguo</translation>
    </message>
    <message>
        <source>Set Old Tattoo&apos;s Skin</source>
        <translation>Fijar la piel del tatuaje antiguo</translation>
    </message>
    <message>
        <source>Old Tattoo Is a Photo</source>
        <translation>El tatuaje antiguo es una foto</translation>
    </message>
    <message>
        <source>Old Tattoo Is Its Design</source>
        <translation>El tatuaje antiguo es su diseño</translation>
    </message>
    <message>
        <source>Remove Old Tattoo</source>
        <translation>Quitar tatuaje antiguo</translation>
    </message>
    <message>
        <source>Planning the cover-up was cancelled.</source>
        <translation>Se canceló la planificación del tapado.</translation>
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
        <translation>Cargar tatuaje antiguo…</translation>
    </message>
    <message>
        <source>The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin</source>
        <translation>El tatuaje que tapar: una imagen de su diseño, un archivo de trabajo de este estudio o una foto del tatuaje cicatrizado en la piel</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <source>No cover-up: the design is tattooed on bare skin</source>
        <translation>Sin tapado: el diseño se tatúa sobre piel desnuda</translation>
    </message>
    <message>
        <source>No old tattoo: load one to plan a cover-up.</source>
        <translation>Sin tatuaje antiguo: cargue uno para planificar un tapado.</translation>
    </message>
    <message>
        <source>The old design (as it was tattooed)</source>
        <translation>El diseño antiguo (tal como se tatuó)</translation>
    </message>
    <message>
        <source>A photo of the healed tattoo</source>
        <translation>Una foto del tatuaje cicatrizado</translation>
    </message>
    <message>
        <source>A job file of this studio</source>
        <translation>Un archivo de trabajo de este estudio</translation>
    </message>
    <message>
        <source>The old image is:</source>
        <translation>La imagen antigua es:</translation>
    </message>
    <message>
        <source>The skin the old tattoo&apos;s separation was planned on (for an old design or job)</source>
        <translation>La piel sobre la que se planificó la separación del tatuaje antiguo (para un diseño o trabajo antiguo)</translation>
    </message>
    <message>
        <source>Old tattoo planned on:</source>
        <translation>Tatuaje antiguo planificado sobre:</translation>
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
        <translation>Desplazamiento (x, y):</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Escala:</translation>
    </message>
    <message>
        <source>How strongly the new design is drawn over the old tattoo, to align them</source>
        <translation>Con qué intensidad se dibuja el diseño nuevo sobre el tatuaje antiguo, para alinearlos</translation>
    </message>
    <message>
        <source>New design over old:</source>
        <translation>Diseño nuevo sobre el antiguo:</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Old on skin (new design over it)</source>
        <translation>Antiguo sobre la piel (el diseño nuevo encima)</translation>
    </message>
    <message>
        <source>New, as planned</source>
        <translation>Nuevo, según el plan</translation>
    </message>
    <message>
        <source>New, by the rule of thumb</source>
        <translation>Nuevo, según la regla práctica</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Antiguo</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nuevo</translation>
    </message>
    <message>
        <source>Pixels</source>
        <translation>Píxeles</translation>
    </message>
    <message>
        <source>Plan ΔE00</source>
        <translation>ΔE00 del plan</translation>
    </message>
    <message>
        <source>Rule ΔE00</source>
        <translation>ΔE00 de la regla</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Nota</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planificando…</translation>
    </message>
    <message>
        <source>Planning… %p%</source>
        <translation>Planificando… %p %</translation>
    </message>
    <message>
        <source>The client&apos;s skin</source>
        <translation>La piel del cliente</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Cargar tatuaje antiguo</translation>
    </message>
    <message>
        <source>Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</source>
        <translation>Tatuajes antiguos: diseños, fotos y trabajos (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</translation>
    </message>
    <message>
        <source>;;Tattoo jobs (*.json)</source>
        <translation>;;Trabajos de tatuaje (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the old tattoo</source>
        <translation>No se puede cargar el tatuaje antiguo</translation>
    </message>
    <message>
        <source>%1

Choose an image of the old design, a photo of it healed, or a job file of this studio.</source>
        <translation>%1

Elija una imagen del diseño antiguo, una foto del tatuaje cicatrizado o un archivo de trabajo de este estudio.</translation>
    </message>
    <message>
        <source>job</source>
        <translation>trabajo</translation>
    </message>
    <message>
        <source>photo</source>
        <translation>foto</translation>
    </message>
    <message>
        <source>design</source>
        <translation>diseño</translation>
    </message>
    <message>
        <source>Old tattoo: %1 (%2)</source>
        <translation>Tatuaje antiguo: %1 (%2)</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Planificado</translation>
    </message>
    <message>
        <source>Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (&gt; 5 ΔE00)</source>
        <translation>Plan (Ec. 10): media %1 ΔE00 (máx. %2) · regla práctica: media %3 (máx. %4) · %5 de %6 píxeles no se pueden alcanzar (&gt; 5 ΔE00)</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Aviso: %1</translation>
    </message>
    <message>
        <source>bare skin</source>
        <translation>piel desnuda</translation>
    </message>
    <message>
        <source>cannot be reached over the old ink</source>
        <translation>no se puede alcanzar sobre la tinta antigua</translation>
    </message>
    <message>
        <source>no ink needed</source>
        <translation>no hace falta tinta</translation>
    </message>
    <message>
        <source>ΔE00 of the plan (red ≥ 10)</source>
        <translation>ΔE00 del plan (rojo ≥ 10)</translation>
    </message>
    <message>
        <source>Show on Canvas</source>
        <translation>Mostrar en el lienzo</translation>
    </message>
    <message>
        <source>The old tattoo under the new design on the main canvas: drag it there to align it; View ▸ View Mode has the plan and the rule of thumb too</source>
        <translation>El tatuaje antiguo bajo el diseño nuevo en el lienzo principal: arrástrelo allí para alinearlo; Ver ▸ Modo de vista tiene también el plan y la regla empírica</translation>
    </message>
    <message>
        <source>The old ink: %1 pixels come out more than 5 ΔE00 worse than the same colours on bare skin; %2 of the unreachable pixels cannot be reached on bare skin either (this skin&apos;s own gamut)</source>
        <translation>La tinta antigua: %1 píxeles quedan más de 5 ΔE00 peor que los mismos colores en piel sin tinta; %2 de los píxeles inalcanzables tampoco se alcanzan en piel sin tinta (la gama propia de esta piel)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DesignColourButton</name>
    <message>
        <source>sRGB (untagged)</source>
        <translation>sRGB (sin perfil)</translation>
    </message>
    <message>
        <source>%1 (embedded profile)</source>
        <translation>%1 (perfil incrustado)</translation>
    </message>
    <message>
        <source>Linear Rec.709 (float data)</source>
        <translation>Linear Rec.709 (datos en coma flotante)</translation>
    </message>
    <message>
        <source>%1 (OpenColorIO)</source>
        <translation>%1 (OpenColorIO)</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. Click to choose its input colour space (OpenColorIO).</source>
        <translation>Los colores del diseño se leen como %1 y se convierten al sRGB del estudio. Haga clic para elegir su espacio de color de entrada (OpenColorIO).</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).</source>
        <translation>Los colores del diseño se leen como %1 y se convierten al sRGB del estudio. El espacio de color de entrada se puede elegir en diseños de coma flotante y de 16 bits (EXR, TIFF).</translation>
    </message>
    <message>
        <source>As the File Says</source>
        <translation>Como indica el archivo</translation>
    </message>
    <message>
        <source>Built-in OCIO config</source>
        <translation>Configuración OCIO integrada</translation>
    </message>
    <message>
        <source>OCIO config %1</source>
        <translation>Configuración OCIO %1</translation>
    </message>
    <message>
        <source>Cannot read the design that way</source>
        <translation>No se puede leer el diseño así</translation>
    </message>
    <message>
        <source>Open OCIO Config…</source>
        <translation>Abrir configuración OCIO…</translation>
    </message>
    <message>
        <source>Use the Built-in Config</source>
        <translation>Usar la configuración integrada</translation>
    </message>
    <message>
        <source>Use $OCIO (%1)</source>
        <translation>Usar $OCIO (%1)</translation>
    </message>
    <message>
        <source>Cannot use the OCIO config</source>
        <translation>No se puede usar la configuración OCIO</translation>
    </message>
    <message>
        <source>Open OCIO Config</source>
        <translation>Abrir configuración OCIO</translation>
    </message>
    <message>
        <source>OpenColorIO configs (*.ocio)</source>
        <translation>Configuraciones de OpenColorIO (*.ocio)</translation>
    </message>
    <message>
        <source>The sample design is sRGB.</source>
        <translation>El diseño de ejemplo es sRGB.</translation>
    </message>
    <message>
        <source>The OCIO config has no colour space &apos;%1&apos;.</source>
        <translation>La configuración OCIO no tiene el espacio de color «%1».</translation>
    </message>
    <message>
        <source>Read the Design as Its File Says</source>
        <translation>Leer el diseño como indica su archivo</translation>
    </message>
    <message>
        <source>Read the Design as %1</source>
        <translation>Leer el diseño como %1</translation>
    </message>
    <message>
        <source>Reading the design as %1…</source>
        <translation>Leyendo el diseño como %1…</translation>
    </message>
    <message>
        <source>its file says</source>
        <translation>indica su archivo</translation>
    </message>
    <message>
        <source>The design changed meanwhile; it was not read again.</source>
        <translation>El diseño cambió mientras tanto; no se volvió a leer.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DocumentManager</name>
    <message>
        <source>Skin-Screen projects (*.skinscreen)</source>
        <translation>Proyectos de Skin-Screen (*.skinscreen)</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>No se puede abrir el diseño</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>No se puede leer «%1»: %2</translation>
    </message>
    <message>
        <source>Opened %1 (%2).</source>
        <translation>Abierto %1 (%2).</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>No se puede abrir el proyecto</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Abierto el proyecto %1.</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>No se puede guardar el proyecto</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>Guardado %1.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The project &apos;%1&apos; has unsaved changes. Save them first?</source>
        <translation>El proyecto «%1» tiene cambios sin guardar. ¿Guardarlos primero?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Recuperar el trabajo sin guardar</translation>
    </message>
    <message>
        <source>Skin-Screen Studio did not close properly. Recover the unsaved work on &apos;%1&apos; (autosaved %2)?</source>
        <translation>Skin-Screen Studio no se cerró correctamente. ¿Recuperar el trabajo sin guardar en «%1» (guardado automáticamente %2)?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>No se puede recuperar</translation>
    </message>
    <message>
        <source>Recovered the unsaved work on %1.</source>
        <translation>Recuperado el trabajo sin guardar en %1.</translation>
    </message>
    <message>
        <source>Cannot load skin</source>
        <translation>No se puede cargar la piel</translation>
    </message>
    <message>
        <source>Cannot import the spectrum</source>
        <translation>No se puede importar el espectro</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has %2 samples; there is no sample %3.</source>
        <translation>«%1» tiene %2 muestras; no existe la muestra %3.</translation>
    </message>
    <message>
        <source>Sample &apos;%1&apos; of &apos;%2&apos; is not a skin reflectance (a value at %3 nm is %4).</source>
        <translation>La muestra «%1» de «%2» no es una reflectancia de piel (un valor a %3 nm es %4).</translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>Nada que exportar</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Espere a que se calcule la vista previa.</translation>
    </message>
    <message>
        <source>Export Soft-Proof LUT</source>
        <translation>Exportar LUT de prueba en pantalla</translation>
    </message>
    <message>
        <source>3D LUT (*.cube)</source>
        <translation>LUT 3D (*.cube)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>No se puede exportar</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>Exportado %1</translation>
    </message>
    <message>
        <source>Export Preview</source>
        <translation>Exportar vista previa</translation>
    </message>
    <message>
        <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
        <translation>PNG (*.png);;TIFF (*.tif *.tiff)</translation>
    </message>
    <message>
        <source>Exported %1 ink maps and their legend to %2</source>
        <translation>Exportados %1 mapas de tinta y su leyenda a %2</translation>
    </message>
    <message>
        <source>No colour of the design has been changed (Recolour panel).</source>
        <translation>No se ha cambiado ningún color del diseño (panel Recolorear).</translation>
    </message>
    <message>
        <source>Wait until the recoloured design has been rendered.</source>
        <translation>Espere a que se genere el diseño recoloreado.</translation>
    </message>
    <message>
        <source>Export Recoloured Design</source>
        <translation>Exportar diseño recoloreado</translation>
    </message>
    <message>
        <source>-recoloured.png</source>
        <translation>-recoloreado.png</translation>
    </message>
    <message>
        <source>An ICC profile is being built already.</source>
        <translation>Ya se está construyendo un perfil ICC.</translation>
    </message>
    <message>
        <source>Export ICC Profile</source>
        <translation>Exportar perfil ICC</translation>
    </message>
    <message>
        <source>Building the ICC profile for %1…</source>
        <translation>Construyendo el perfil ICC para %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>ICC profile cancelled; nothing was written.</source>
        <translation>Perfil ICC cancelado; no se escribió nada.</translation>
    </message>
    <message>
        <source>Exported %1: open it in your editor&apos;s Proof Setup (absolute colorimetric shows the skin).</source>
        <translation>Exportado %1: ábralo en la configuración de prueba de su editor (colorimétrico absoluto muestra la piel).</translation>
    </message>
    <message>
        <source>Exported %1. The inks reach colours lighter than this skin, so its media white is the skin made as light as the lightest of them.</source>
        <translation>Exportado %1. Las tintas alcanzan colores más claros que esta piel, así que su blanco del medio es la piel aclarada hasta el más claro de ellos.</translation>
    </message>
    <message>
        <source>Export OCIO Config (choose or make a folder)</source>
        <translation>Exportar configuración OCIO (elija o cree una carpeta)</translation>
    </message>
    <message>
        <source>Exported the OCIO config %1 (view &apos;%2&apos;)</source>
        <translation>Configuración OCIO %1 exportada (vista «%2»)</translation>
    </message>
    <message>
        <source>Opened with a warning</source>
        <translation>Abierto con un aviso</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Abriendo %1…</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open design stays.</source>
        <translation>Se canceló la apertura de %1; el diseño abierto se mantiene.</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open project stays.</source>
        <translation>Se canceló la apertura de %1; el proyecto abierto se mantiene.</translation>
    </message>
    <message>
        <source>The design could not be read.</source>
        <translation>No se pudo leer el diseño.</translation>
    </message>
    <message>
        <source>New project on the sample design.</source>
        <translation>Proyecto nuevo con el diseño de ejemplo.</translation>
    </message>
    <message>
        <source>ICC profiles, version 4.3 (*.icc *.icm)</source>
        <translation>Perfiles ICC, versión 4.3 (*.icc *.icm)</translation>
    </message>
    <message>
        <source>ICC profiles, version 2.4, for ArgyllCMS and older tools (*.icc *.icm)</source>
        <translation>Perfiles ICC, versión 2.4, para ArgyllCMS y herramientas más antiguas (*.icc *.icm)</translation>
    </message>
    <message>
        <source>Still reading or writing another file; try again when it is done.</source>
        <translation>Todavía se está leyendo o escribiendo otro archivo; inténtelo de nuevo cuando termine.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Exportando %1…</translation>
    </message>
    <message>
        <source>Exporting %1 was cancelled.</source>
        <translation>Se canceló la exportación de %1.</translation>
    </message>
    <message>
        <source>Exporting the ink maps…</source>
        <translation>Exportando los mapas de tinta…</translation>
    </message>
    <message>
        <source>Exporting the ink maps was cancelled.</source>
        <translation>Se canceló la exportación de los mapas de tinta.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::FabricationDialog</name>
    <message>
        <source>Prepare Tattoo</source>
        <translation>Preparar tatuaje</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>light to dark</source>
        <translation>de claro a oscuro</translation>
    </message>
    <message>
        <source>Ink ids in tattooing order, comma separated, e.g. Y,M,C,K</source>
        <translation>Ids de tinta en orden de tatuado, separados por comas, p. ej., Y,M,C,K</translation>
    </message>
    <message>
        <source>Flat surface assumed (no height map)</source>
        <translation>Se supone una superficie plana (sin mapa de alturas)</translation>
    </message>
    <message>
        <source>Load Height Map…</source>
        <translation>Cargar mapa de alturas…</translation>
    </message>
    <message>
        <source>Load Height Map</source>
        <translation>Cargar mapa de alturas</translation>
    </message>
    <message>
        <source>Height maps (*.csv *.txt *.log);;All files (*)</source>
        <translation>Mapas de alturas (*.csv *.txt *.log);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Cannot load the height map</source>
        <translation>No se puede cargar el mapa de alturas</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Ancho:</translation>
    </message>
    <message>
        <source>Left edge on the bed:</source>
        <translation>Borde izquierdo en la cama:</translation>
    </message>
    <message>
        <source>Top edge on the bed:</source>
        <translation>Borde superior en la cama:</translation>
    </message>
    <message>
        <source>Ink order:</source>
        <translation>Orden de tintas:</translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation>Superficie:</translation>
    </message>
    <message>
        <source>&amp;Prepare Job</source>
        <translation>&amp;Preparar trabajo</translation>
    </message>
    <message>
        <source>&amp;Save Job…</source>
        <translation>&amp;Guardar trabajo…</translation>
    </message>
    <message>
        <source>&amp;Export G-code…</source>
        <translation>&amp;Exportar G-code…</translation>
    </message>
    <message>
        <source>Save Tattoo Job</source>
        <translation>Guardar trabajo de tatuaje</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.job.json *.json)</source>
        <translation>Trabajos de tatuaje (*.job.json *.json)</translation>
    </message>
    <message>
        <source>Cannot save the job</source>
        <translation>No se puede guardar el trabajo</translation>
    </message>
    <message>
        <source>Export G-code</source>
        <translation>Exportar G-code</translation>
    </message>
    <message>
        <source>G-code (*.nc *.gcode)</source>
        <translation>G-code (*.nc *.gcode)</translation>
    </message>
    <message>
        <source>Cannot export the G-code</source>
        <translation>No se puede exportar el G-code</translation>
    </message>
    <message>
        <source>Height map %1: %2 x %3 points, %4 to %5 mm</source>
        <translation>Mapa de alturas %1: %2 x %3 puntos, de %4 a %5 mm</translation>
    </message>
    <message>
        <source>%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.</source>
        <translation>%1 x %2 mm. Pulse Preparar trabajo para planificar las trayectorias y ver el tiempo.</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>Preparando…</translation>
    </message>
    <message>
        <source>All inks</source>
        <translation>Todas las tintas</translation>
    </message>
    <message>
        <source>Not prepared: %1</source>
        <translation>No preparado: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimated time: %1&lt;/b&gt; (machine time; add the pauses to apply and clean each ink).&lt;br&gt;%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</source>
        <translation>&lt;b&gt;Tiempo estimado: %1&lt;/b&gt; (tiempo de máquina; añada las pausas para aplicar y limpiar cada tinta).&lt;br&gt;%2 x %3 píxeles de máquina, %4 x %5 mm en (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</translation>
    </message>
    <message>
        <source>G-code: %1 kB (%2 bytes per inked pixel).</source>
        <translation>G-code: %1 kB (%2 bytes por píxel entintado).</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>e.g. C=0.1, K=0.05</source>
        <translation>p. ej., C=0.1, K=0.05</translation>
    </message>
    <message>
        <source>How much longer each cartridge&apos;s needle is than the calibrated one (mm)</source>
        <translation>Cuánto más larga es la aguja de cada cartucho que la calibrada (mm)</translation>
    </message>
    <message>
        <source>Functional ink: tattoo the dark parts of the design with one ink at one liftoff</source>
        <translation>Tinta funcional: tatuar las partes oscuras del diseño con una tinta a un solo liftoff</translation>
    </message>
    <message>
        <source>Load Machine Profile…</source>
        <translation>Cargar perfil de máquina…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Cargar perfil de máquina</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Perfiles de máquina (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>No se puede cargar el perfil de máquina</translation>
    </message>
    <message>
        <source>Pixel pitch:</source>
        <translation>Paso de píxel:</translation>
    </message>
    <message>
        <source>Line spacing:</source>
        <translation>Separación de líneas:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <source>Cartridge offsets:</source>
        <translation>Desplazamientos de cartucho:</translation>
    </message>
    <message>
        <source>Functional ink / liftoff:</source>
        <translation>Tinta funcional / liftoff:</translation>
    </message>
    <message>
        <source>Prepare Tattoo: Cover-up</source>
        <translation>Preparar tatuaje: tapado</translation>
    </message>
    <message>
        <source>Placing the added ink on the machine grid</source>
        <translation>Colocando la tinta añadida en la rejilla de la máquina</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cover-up:&lt;/b&gt; only the ink added over the old tattoo (pixels that need none are skipped).&lt;br&gt;</source>
        <translation>&lt;b&gt;Tapado:&lt;/b&gt; solo la tinta añadida sobre el tatuaje antiguo (se omiten los píxeles que no la necesitan).&lt;br&gt;</translation>
    </message>
    <message>
        <source>Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle&apos;s own time %5 (×%6).&lt;br&gt;</source>
        <translation>Tatuado %1 · entrar y salir de la piel (Z) %2 · vuelo %3 · desplazamiento y arranque %4; el tiempo propio de la aguja %5 (×%6).&lt;br&gt;</translation>
    </message>
    <message>
        <source>%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)&lt;br&gt;</source>
        <translation>%1. %2: %3 píxeles, %4 (tatuado %5, Z %6, vuelo %7)&lt;br&gt;</translation>
    </message>
    <message>
        <source>No trace</source>
        <translation>Sin pista</translation>
    </message>
    <message>
        <source>Load Trace…</source>
        <translation>Cargar pista…</translation>
    </message>
    <message>
        <source>An SVG path or a mask image drawn on the design&apos;s canvas: a conductive ink at one liftoff, in its own pass</source>
        <translation>Un trazado SVG o una imagen de máscara dibujada sobre el lienzo del diseño: una tinta conductora a un solo liftoff, en su propia pasada</translation>
    </message>
    <message>
        <source>No Trace</source>
        <translation>Sin pista</translation>
    </message>
    <message>
        <source> Ω/□</source>
        <translation> Ω/□</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocida</translation>
    </message>
    <message>
        <source>The cured conductive ink&apos;s sheet resistance: the trace&apos;s resistance is estimated from it</source>
        <translation>La resistencia laminar de la tinta conductora curada: la resistencia de la pista se estima a partir de ella</translation>
    </message>
    <message>
        <source>No colour ink within this distance of the trace</source>
        <translation>Ninguna tinta de color a menos de esta distancia de la pista</translation>
    </message>
    <message>
        <source>Trace:</source>
        <translation>Pista:</translation>
    </message>
    <message>
        <source>Trace ink / liftoff:</source>
        <translation>Tinta / liftoff de la pista:</translation>
    </message>
    <message>
        <source>Trace width:</source>
        <translation>Ancho de la pista:</translation>
    </message>
    <message>
        <source>Sheet resistance:</source>
        <translation>Resistencia laminar:</translation>
    </message>
    <message>
        <source>Colour clearance:</source>
        <translation>Separación de los colores:</translation>
    </message>
    <message>
        <source>Load Trace</source>
        <translation>Cargar pista</translation>
    </message>
    <message>
        <source>Cannot load the trace</source>
        <translation>No se puede cargar la pista</translation>
    </message>
    <message>
        <source>&lt;b&gt;Trace&lt;/b&gt; (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares</source>
        <translation>&lt;b&gt;Pista&lt;/b&gt; (tinta %1 a %2 mm): unos %3 mm de largo, %4 mm de ancho, %5 cuadrados</translation>
    </message>
    <message>
        <source>: about %1 Ω at %2 Ω/□.&lt;br&gt;</source>
        <translation>: unos %1 Ω a %2 Ω/□.&lt;br&gt;</translation>
    </message>
    <message>
        <source> (enter the ink&apos;s sheet resistance for an estimate of its resistance).&lt;br&gt;</source>
        <translation> (introduzca la resistencia laminar de la tinta para estimar su resistencia).&lt;br&gt;</translation>
    </message>
    <message>
        <source>× %1 mm high</source>
        <translation>× %1 mm de alto</translation>
    </message>
    <message>
        <source>Toolpath</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Liftoff Maps</source>
        <translation>Mapas de liftoff</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Hecho</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 on the connected controller&lt;/b&gt; (its rates and accelerations, $110-$122); the profile says %2.&lt;br&gt;</source>
        <translation>&lt;b&gt;Unos %1 en el controlador conectado&lt;/b&gt; (sus velocidades y aceleraciones, $110-$122); el perfil dice %2.&lt;br&gt;</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GamutPanel</name>
    <message>
        <source>White sheet</source>
        <translation>Lámina blanca</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gama</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GrblWorker</name>
    <message>
        <source>Cannot write the job log %1: %2</source>
        <translation>No se puede escribir el registro del trabajo %1: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>No se puede abrir %1: %2</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::InkLabDialog</name>
    <message>
        <source>Ink Lab — a new ink for %1</source>
        <translation>Laboratorio de tintas: una tinta nueva para %1</translation>
    </message>
    <message>
        <source>Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours closest on this skin (Eq. 11), and shows how far the gamut grows.</source>
        <translation>Diseña los espectros K y S de una tinta más que, junto a las %1 tintas, acerque al máximo los colores objetivo en esta piel (Ec. 11), y muestra cuánto crece la gama.</translation>
    </message>
    <message>
        <source>The design&apos;s colours this skin misses</source>
        <translation>Los colores del diseño que esta piel no alcanza</translation>
    </message>
    <message>
        <source>The 24 ColorChecker colours</source>
        <translation>Los 24 colores del ColorChecker</translation>
    </message>
    <message>
        <source>CIELAB values from a file…</source>
        <translation>Valores CIELAB de un archivo…</translation>
    </message>
    <message>
        <source>Targets:</source>
        <translation>Objetivos:</translation>
    </message>
    <message>
        <source>Bound the new ink&apos;s scattering (S ≤ 0.1, as inkjet inks)</source>
        <translation>Limitar la dispersión de la tinta nueva (S ≤ 0,1, como las tintas de inyección)</translation>
    </message>
    <message>
        <source>Design the Ink</source>
        <translation>Diseñar la tinta</translation>
    </message>
    <message>
        <source>Use This Device</source>
        <translation>Usar este dispositivo</translation>
    </message>
    <message>
        <source>Save Device…</source>
        <translation>Guardar dispositivo…</translation>
    </message>
    <message>
        <source>Save K and S…</source>
        <translation>Guardar K y S…</translation>
    </message>
    <message>
        <source>CIELAB Targets</source>
        <translation>Objetivos CIELAB</translation>
    </message>
    <message>
        <source>Text files (*.txt *.csv);;All files (*)</source>
        <translation>Archivos de texto (*.txt *.csv);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Cannot read the targets</source>
        <translation>No se pueden leer los objetivos</translation>
    </message>
    <message>
        <source>CIELAB values from %1 (%2)</source>
        <translation>Valores CIELAB de %1 (%2)</translation>
    </message>
    <message>
        <source>Choose a file of CIELAB values first.</source>
        <translation>Elija primero un archivo de valores CIELAB.</translation>
    </message>
    <message>
        <source>There is no design; choose the ColorChecker colours or a file.</source>
        <translation>No hay diseño; elija los colores del ColorChecker o un archivo.</translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>Diseñando…</translation>
    </message>
    <message>
        <source>finding the design&apos;s colours this skin misses</source>
        <translation>buscando los colores del diseño que esta piel no alcanza</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.</source>
        <translation>Todos los colores del diseño se ven en esta piel (dentro de 5 ΔE00): una tinta nueva no tiene nada que ganar.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Cancelando…</translation>
    </message>
    <message>
        <source>Cancelled; nothing was changed.</source>
        <translation>Cancelado; no se cambió nada.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 targets&lt;/b&gt;: ΔE00 mean %2 → %3, max %4 → %5&lt;br&gt;Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13</source>
        <translation>&lt;b&gt;%1 objetivos&lt;/b&gt;: ΔE00 media %2 → %3, máx. %4 → %5&lt;br&gt;Gama en esta piel: volumen %6 → %7 ΔE³, sRGB dentro %8 % → %9 %, L* %10–%11 → %12–%13</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nothing to gain&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Nada que ganar&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;The new ink&apos;s liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).</source>
        <translation>&lt;br&gt;El modelo de liftoff de la tinta nueva es supuesto: cuando exista, mida una rampa (Herramientas ▸ Calibrar).</translation>
    </message>
    <message>
        <source>%1 inks</source>
        <translation>%1 tintas</translation>
    </message>
    <message>
        <source>with the new ink</source>
        <translation>con la tinta nueva</translation>
    </message>
    <message>
        <source>Save Device</source>
        <translation>Guardar dispositivo</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Dispositivos (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the device</source>
        <translation>No se puede guardar el dispositivo</translation>
    </message>
    <message>
        <source>Save K and S</source>
        <translation>Guardar K y S</translation>
    </message>
    <message>
        <source>CGATS (*.txt *.cgats)</source>
        <translation>CGATS (*.txt *.cgats)</translation>
    </message>
    <message>
        <source>Cannot save the spectra</source>
        <translation>No se pueden guardar los espectros</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachineConsole</name>
    <message>
        <source>Filter (text in the line)</source>
        <translation>Filtro (texto de la línea)</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Enviado</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>Recibido</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Notas</translation>
    </message>
    <message>
        <source>A command for the controller, e.g. $$, $#, $G, G0 Z10</source>
        <translation>Una orden para el controlador, p. ej., $$, $#, $G, G0 Z10</translation>
    </message>
    <message>
        <source>Send</source>
        <translation>Enviar</translation>
    </message>
    <message>
        <source>%1  — %2</source>
        <translation>%1  — %2</translation>
    </message>
    <message>
        <source>Connect, and wait for the job to end, to send a command by hand.</source>
        <translation>Conéctese y espere a que termine el trabajo para enviar una orden a mano.</translation>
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
        <translation>Actualizar la lista de puertos</translation>
    </message>
    <message>
        <source>Connect</source>
        <translation>Conectar</translation>
    </message>
    <message>
        <source>Disconnected</source>
        <translation>Desconectado</translation>
    </message>
    <message>
        <source> mm/s</source>
        <translation> mm/s</translation>
    </message>
    <message>
        <source>Jog speed:</source>
        <translation>Velocidad de desplazamiento manual:</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Origen</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Desbloquear</translation>
    </message>
    <message>
        <source>Set Work Zero</source>
        <translation>Fijar el cero de trabajo</translation>
    </message>
    <message>
        <source>Make the needle&apos;s current position X0 Y0 Z0 (touch the skin surface first)</source>
        <translation>Hacer de la posición actual de la aguja X0 Y0 Z0 (toque antes la superficie de la piel)</translation>
    </message>
    <message>
        <source>No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file.</source>
        <translation>Sin trabajo: prepare uno (Herramientas ▸ Preparar trabajo de tatuaje) o cargue un archivo de trabajo.</translation>
    </message>
    <message>
        <source>Load Job…</source>
        <translation>Cargar trabajo…</translation>
    </message>
    <message>
        <source>Tattoo…</source>
        <translation>Tatuar…</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <source>Hold, reset and raise the needle (Esc: emergency stop, reset at once)</source>
        <translation>Retener, reiniciar y subir la aguja (Esc: parada de emergencia, reinicio inmediato)</translation>
    </message>
    <message>
        <source>Load Tattoo Job</source>
        <translation>Cargar trabajo de tatuaje</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.json)</source>
        <translation>Trabajos de tatuaje (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>No se puede cargar el trabajo</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Connected: GRBL %1, %2-byte receive buffer.</source>
        <translation>Conectado: GRBL %1, búfer de recepción de %2 bytes.</translation>
    </message>
    <message>
        <source>Ink %1: %2 of %3 lines, %4 elapsed, about %5 left</source>
        <translation>Tinta %1: %2 de %3 líneas, %4 transcurrido, quedan unos %5</translation>
    </message>
    <message>
        <source>Job finished.</source>
        <translation>Trabajo terminado.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Conectando a %1…</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, about %3)</source>
        <translation>Trabajo: %1 (%2 tintas, unos %3)</translation>
    </message>
    <message>
        <source>No job.</source>
        <translation>Sin trabajo.</translation>
    </message>
    <message>
        <source>Tattoo</source>
        <translation>Tatuar</translation>
    </message>
    <message>
        <source>Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one.</source>
        <translation>Prepare primero un trabajo (Herramientas ▸ Preparar trabajo de tatuaje) o cargue uno.</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Conecte primero la máquina.</translation>
    </message>
    <message>
        <source>The checkpoint %1 cannot be read.</source>
        <translation>No se puede leer el punto de control %1.</translation>
    </message>
    <message>
        <source>Ink %1 (%2): %3</source>
        <translation>Tinta %1 (%2): %3</translation>
    </message>
    <message>
        <source>Ink %1 of %2: %3</source>
        <translation>Tinta %1 de %2: %3</translation>
    </message>
    <message>
        <source>The job stopped: %1
The gun is off and the needle raised.</source>
        <translation>El trabajo se detuvo: %1
El dermógrafo está apagado y la aguja levantada.</translation>
    </message>
    <message>
        <source>
A checkpoint was saved; fix the cause, then press Resume to continue where it stopped.</source>
        <translation>
Se guardó un punto de control; corrija la causa y pulse Reanudar para continuar donde se detuvo.</translation>
    </message>
    <message>
        <source>
Up to %1 mm of the path may be left untattooed near the stop (touch it up).</source>
        <translation>
Pueden quedar sin tatuar hasta %1 mm del recorrido cerca de la parada (repáselos).</translation>
    </message>
    <message>
        <source>Job stopped</source>
        <translation>Trabajo detenido</translation>
    </message>
    <message>
        <source>Feed Hold</source>
        <translation>Retener avance</translation>
    </message>
    <message>
        <source>Resume Feed</source>
        <translation>Reanudar avance</translation>
    </message>
    <message>
        <source>Job not started</source>
        <translation>Trabajo no iniciado</translation>
    </message>
    <message>
        <source>Active inputs: %1</source>
        <translation>Entradas activas: %1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;This job will not run:&lt;/b&gt; %1&lt;br&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;Este trabajo no se ejecutará:&lt;/b&gt; %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: not connected; its settings are checked when the job starts.&lt;br&gt;</source>
        <translation>Controlador: no conectado; sus ajustes se comprueban al iniciar el trabajo.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: its travel, rates and accelerations ($$) fit the job.&lt;br&gt;</source>
        <translation>Controlador: su recorrido, velocidades y aceleraciones ($$) encajan con el trabajo.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller notes (timing): %1&lt;br&gt;</source>
        <translation>Notas del controlador (tiempos): %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>El trabajo no se inició: %1</translation>
    </message>
    <message>
        <source>Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; %5 operator pauses (not in the time)&lt;br&gt;</source>
        <translation>Tiempo de máquina por actividad: tatuado %1, entrar y salir de la piel %2, vuelo %3, desplazamiento y arranque %4; %5 pausas del operador (no incluidas en el tiempo)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pre-flight&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Comprobación previa&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)&lt;br&gt;Ink order: %7&lt;br&gt;Estimated machine time: %8 (plus applying and cleaning each ink)&lt;br&gt;Surface: %9&lt;br&gt;Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s&lt;br&gt;&lt;br&gt;Is work zero set on the skin surface, the skin fixed, and the first ink applied?</source>
        <translation>Diseño en la cama: X %1–%2 mm, Y %3–%4 mm (cama %5 × %6 mm)&lt;br&gt;Orden de tintas: %7&lt;br&gt;Tiempo de máquina estimado: %8 (más aplicar y limpiar cada tinta)&lt;br&gt;Superficie: %9&lt;br&gt;Liftoff %10–%11 mm, altura segura %12 mm, velocidad %13 mm/s&lt;br&gt;&lt;br&gt;¿Está el cero de trabajo en la superficie de la piel, la piel sujeta y la primera tinta aplicada?</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Marco</translation>
    </message>
    <message>
        <source>Trace the outline of where the job tattoos at the safe height, gun off</source>
        <translation>Recorrer el contorno de lo que tatúa el trabajo a la altura segura, dermógrafo apagado</translation>
    </message>
    <message>
        <source>Bounding box</source>
        <translation>Rectángulo envolvente</translation>
    </message>
    <message>
        <source>Convex hull</source>
        <translation>Envolvente convexa</translation>
    </message>
    <message>
        <source>Air Run</source>
        <translation>Recorrido en vacío</translation>
    </message>
    <message>
        <source>Run the whole job at the safe height with the gun off: the route and its time</source>
        <translation>Ejecutar todo el trabajo a la altura segura con el dermógrafo apagado: el recorrido y su tiempo</translation>
    </message>
    <message>
        <source>Dry Run ($C)</source>
        <translation>Prueba en seco ($C)</translation>
    </message>
    <message>
        <source>Stream the job in GRBL&apos;s check mode: the controller parses every line, nothing moves</source>
        <translation>Enviar el trabajo en el modo de comprobación de GRBL: el controlador analiza cada línea, nada se mueve</translation>
    </message>
    <message>
        <source>Gun speed override (GRBL&apos;s spindle override)</source>
        <translation>Ajuste de velocidad del dermógrafo (override del husillo de GRBL)</translation>
    </message>
    <message>
        <source>Feed override (GRBL&apos;s feed override)</source>
        <translation>Ajuste de avance (override de avance de GRBL)</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Mensajes</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Consola</translation>
    </message>
    <message>
        <source>Controller Settings</source>
        <translation>Ajustes del controlador</translation>
    </message>
    <message>
        <source>Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4</source>
        <translation>Restante: tatuado %1, entrar y salir de la piel %2, vuelo %3, desplazamiento y arranque %4</translation>
    </message>
    <message>
        <source>Overrides: feed %1 %, gun %2 %.</source>
        <translation>Ajustes: avance %1 %, dermógrafo %2 %.</translation>
    </message>
    <message>
        <source>The dry run stopped after %1 lines: %2</source>
        <translation>La prueba en seco se detuvo tras %1 líneas: %2</translation>
    </message>
    <message>
        <source>Dry run: the controller accepted all %1 lines in check mode.</source>
        <translation>Prueba en seco: el controlador aceptó las %1 líneas en modo de comprobación.</translation>
    </message>
    <message>
        <source>Dry run: the controller refused %1 of %2 lines:
%3</source>
        <translation>Prueba en seco: el controlador rechazó %1 de %2 líneas:
%3</translation>
    </message>
    <message>
        <source>Dry Run</source>
        <translation>Prueba en seco</translation>
    </message>
    <message>
        <source>Frame traced.</source>
        <translation>Marco recorrido.</translation>
    </message>
    <message>
        <source>Air run finished.</source>
        <translation>Recorrido en vacío terminado.</translation>
    </message>
    <message>
        <source>%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)</source>
        <translation>%1 (%2: tatuado %3, entrar y salir de la piel %4, vuelo %5)</translation>
    </message>
    <message>
        <source>Framing the job (convex hull) at the safe height, gun off…</source>
        <translation>Recorriendo el marco del trabajo (envolvente convexa) a la altura segura, dermógrafo apagado…</translation>
    </message>
    <message>
        <source>Framing the job (bounding box) at the safe height, gun off…</source>
        <translation>Recorriendo el marco del trabajo (rectángulo envolvente) a la altura segura, dermógrafo apagado…</translation>
    </message>
    <message>
        <source>Air run: the whole job at the safe height, gun off…</source>
        <translation>Recorrido en vacío: todo el trabajo a la altura segura, dermógrafo apagado…</translation>
    </message>
    <message>
        <source>Dry run in check mode ($C): nothing moves…</source>
        <translation>Prueba en seco en modo de comprobación ($C): nada se mueve…</translation>
    </message>
    <message>
        <source>Feed %1 %</source>
        <translation>Avance %1 %</translation>
    </message>
    <message>
        <source>Gun %1 %</source>
        <translation>Dermógrafo %1 %</translation>
    </message>
    <message>
        <source>The %1 stopped: %2
The gun is off and the needle raised.</source>
        <translation>El %1 se detuvo: %2
El dermógrafo está apagado y la aguja levantada.</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>marco</translation>
    </message>
    <message>
        <source>air run</source>
        <translation>recorrido en vacío</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Detenido</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6&lt;br&gt;</source>
        <translation>Pista: tinta %1 a %2 mm, unos %3 mm de largo y %4 mm de ancho (%5 cuadrados)%6&lt;br&gt;</translation>
    </message>
    <message>
        <source>, about %1 Ω when cured</source>
        <translation>, unos %1 Ω una vez curada</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>mapa de alturas %1</translation>
    </message>
    <message>
        <source>flat, no height map</source>
        <translation>plana, sin mapa de alturas</translation>
    </message>
    <message>
        <source>Resume…</source>
        <translation>Reanudar…</translation>
    </message>
    <message>
        <source>There is no stopped job to resume.</source>
        <translation>No hay ningún trabajo detenido que reanudar.</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>Hay una ejecución en curso.</translation>
    </message>
    <message>
        <source>The job finished (%1): its checkpoint is spent, and resuming would tattoo it again.</source>
        <translation>El trabajo terminó (%1): su punto de control está agotado, y reanudarlo lo tatuaría otra vez.</translation>
    </message>
    <message>
        <source>time unknown</source>
        <translation>hora desconocida</translation>
    </message>
    <message>
        <source>Cannot resume: %1.</source>
        <translation>No se puede reanudar: %1.</translation>
    </message>
    <message>
        <source>Connect to the machine the job stopped on to resume it.</source>
        <translation>Conéctese a la máquina en la que se detuvo el trabajo para reanudarlo.</translation>
    </message>
    <message>
        <source>Continue the stopped job where it stopped</source>
        <translation>Continuar el trabajo detenido donde se detuvo</translation>
    </message>
    <message>
        <source>Resume ink %1 of %2 (%3) at line %4 of %5?

It stopped because: %6

The needle travels at the safe height to where it stopped; you will be asked to re-apply %3 before it tattoos again.</source>
        <translation>¿Reanudar la tinta %1 de %2 (%3) en la línea %4 de %5?

Se detuvo por: %6

La aguja se desplaza a la altura segura hasta donde se detuvo; se le pedirá que vuelva a aplicar %3 antes de tatuar de nuevo.</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconocido</translation>
    </message>
    <message>
        <source>Dry run: %1 of %2 lines checked, %3 elapsed</source>
        <translation>Prueba en seco: %1 de %2 líneas comprobadas, %3 transcurrido</translation>
    </message>
    <message>
        <source>Frame: %1 of %2 lines, %3 elapsed</source>
        <translation>Marco: %1 de %2 líneas, %3 transcurrido</translation>
    </message>
    <message>
        <source>Air run: %1 of %2 lines, %3 elapsed, about %4 left</source>
        <translation>Recorrido en vacío: %1 de %2 líneas, %3 transcurrido, quedan unos %4</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Iniciando…</translation>
    </message>
    <message>
        <source>Work zero set where the needle is: X, Y and Z read 0 from here (G10 L20 P1); the job&apos;s placement on the bed is measured from this point.</source>
        <translation>Cero de trabajo fijado donde está la aguja: X, Y y Z valen 0 desde aquí (G10 L20 P1); la colocación del trabajo en la cama se mide desde este punto.</translation>
    </message>
    <message>
        <source>Hold to jog %1; release to stop</source>
        <translation>Mantenga pulsado para mover %1; suelte para parar</translation>
    </message>
    <message>
        <source>Writing %1 into the controller.</source>
        <translation>Escribiendo %1 en el controlador.</translation>
    </message>
    <message>
        <source>This job stopped part-way and can be resumed (Resume). Tattoo starts it again from its first line, and its checkpoint is then spent.</source>
        <translation>Este trabajo se detuvo a medias y se puede reanudar (Reanudar). Tatuar lo empieza de nuevo desde su primera línea, y su punto de control queda gastado.</translation>
    </message>
    <message>
        <source>This job was tattooed before (%1). Tattoo starts it again from its first line, over what it tattooed.</source>
        <translation>Este trabajo ya se tatuó (%1). Tatuar lo empieza de nuevo desde su primera línea, sobre lo que ya tatuó.</translation>
    </message>
    <message>
        <source>this job</source>
        <translation>este trabajo</translation>
    </message>
    <message>
        <source>about %1 on this controller; the profile says %2</source>
        <translation>unos %1 en este controlador; el perfil dice %2</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, %3)</source>
        <translation>Trabajo: %1 (%2 tintas, %3)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MainWindow</name>
    <message>
        <source>The client&apos;s skin (substrate)</source>
        <translation>La piel del cliente (sustrato)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Stop computing the preview</source>
        <translation>Dejar de calcular la vista previa</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Dispositivo: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;recientes</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Load &amp;Skin File…</source>
        <translation>Cargar archivo de &amp;piel…</translation>
    </message>
    <message>
        <source>Load Skin (Substrate) File</source>
        <translation>Cargar archivo de piel (sustrato)</translation>
    </message>
    <message>
        <source>Substrates (*.json);;All files (*)</source>
        <translation>Sustratos (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Load &amp;Device File…</source>
        <translation>Cargar archivo de &amp;dispositivo…</translation>
    </message>
    <message>
        <source>Load Device File</source>
        <translation>Cargar archivo de dispositivo</translation>
    </message>
    <message>
        <source>Devices (*.json);;All files (*)</source>
        <translation>Dispositivos (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <source>&amp;About Skin-Screen Studio</source>
        <translation>&amp;Acerca de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>About Skin-Screen Studio</source>
        <translation>Acerca de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predicts how a colour tattoo will look on a given skin (Kubelka–Munk with the skin as one more ink) and prepares it for a CNC tattoo machine.&lt;/p&gt;&lt;p&gt;The bundled device is a virtual reference until you calibrate your own machine.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predice cómo se verá un tatuaje en color sobre una piel dada (Kubelka-Munk con la piel como una tinta más) y lo prepara para una máquina de tatuar CNC.&lt;/p&gt;&lt;p&gt;El dispositivo incluido es una referencia virtual hasta que calibre su propia máquina.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Skin: </source>
        <translation>Piel: </translation>
    </message>
    <message>
        <source>Cannot load device</source>
        <translation>No se puede cargar el dispositivo</translation>
    </message>
    <message>
        <source>Sample design. Open your own with File ▸ Open or drop it here.</source>
        <translation>Diseño de ejemplo. Abra el suyo con Archivo ▸ Abrir o suéltelo aquí.</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gama</translation>
    </message>
    <message>
        <source>How colours the skin cannot show are brought into its gamut</source>
        <translation>Cómo se llevan a la gama de la piel los colores que ella no puede mostrar</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>Lado a lado</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Dividido</translation>
    </message>
    <message>
        <source>Toggle</source>
        <translation>Alternar</translation>
    </message>
    <message>
        <source>Out of gamut</source>
        <translation>Fuera de gama</translation>
    </message>
    <message>
        <source>ΔE00 heat map</source>
        <translation>Mapa de calor de ΔE00</translation>
    </message>
    <message>
        <source> Mapping: </source>
        <translation> Mapeo: </translation>
    </message>
    <message>
        <source> View: </source>
        <translation> Vista: </translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;High-Accuracy Preview (65³ LUT)</source>
        <translation>Vista previa de &amp;alta precisión (LUT 65³)</translation>
    </message>
    <message>
        <source>Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction</source>
        <translation>Calcular la vista previa en una rejilla de 65³: más lenta de preparar, más cercana a la predicción exacta</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Herramientas</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;Calibrar…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+K</source>
        <translation>Ctrl+Shift+K</translation>
    </message>
    <message>
        <source>Calibrate the machine and inks, or add a skin, from measured patches</source>
        <translation>Calibrar la máquina y las tintas, o añadir una piel, a partir de parches medidos</translation>
    </message>
    <message>
        <source>Prepare &amp;Tattoo Job…</source>
        <translation>Preparar trabajo de &amp;tatuaje…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <source>Size and place the design on the bed, plan the toolpaths and see the time</source>
        <translation>Dimensionar y colocar el diseño en la cama, planificar las trayectorias y ver el tiempo</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Máquina</translation>
    </message>
    <message>
        <source>The job could not be saved for the machine: %1</source>
        <translation>No se pudo guardar el trabajo para la máquina: %1</translation>
    </message>
    <message>
        <source>Job ready in the Machine panel (%1).</source>
        <translation>Trabajo listo en el panel Máquina (%1).</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>Open Design or Project</source>
        <translation>Abrir diseño o proyecto</translation>
    </message>
    <message>
        <source>Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</source>
        <translation>Diseños y proyectos (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</translation>
    </message>
    <message>
        <source>Open a design to start a new project, or a saved project</source>
        <translation>Abrir un diseño para empezar un proyecto nuevo, o un proyecto guardado</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>&amp;Guardar proyecto</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Guardar proyecto &amp;como…</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportar</translation>
    </message>
    <message>
        <source>Soft-Proof &amp;LUT (.cube)…</source>
        <translation>&amp;LUT de prueba en pantalla (.cube)…</translation>
    </message>
    <message>
        <source>Load &amp;Machine Profile…</source>
        <translation>Cargar perfil de &amp;máquina…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Cargar perfil de máquina</translation>
    </message>
    <message>
        <source>Machine profiles (*.json);;All files (*)</source>
        <translation>Perfiles de máquina (*.json);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>No se puede cargar el perfil de máquina</translation>
    </message>
    <message>
        <source>%1[*] on %2 — Skin-Screen Studio</source>
        <translation>%1[*] sobre %2 — Skin-Screen Studio</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Piel</translation>
    </message>
    <message>
        <source>Import Measured Skin Spectrum</source>
        <translation>Importar espectro de piel medido</translation>
    </message>
    <message>
        <source>Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)</source>
        <translation>Mediciones espectrales (*.txt *.cgats *.ti3 *.it8);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>&amp;Skin</source>
        <translation>&amp;Piel</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Elegir de una &amp;foto…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <source>Import Measured &amp;Spectrum…</source>
        <translation>Importar &amp;espectro medido…</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Cargar archivo de &amp;piel…</translation>
    </message>
    <message>
        <source>&amp;Prediction (16-bit PNG/TIFF)…</source>
        <translation>&amp;Predicción (PNG/TIFF de 16 bits)…</translation>
    </message>
    <message>
        <source>&amp;Ink Maps (concentration and liftoff, 16-bit TIFF)…</source>
        <translation>&amp;Mapas de tinta (concentración y liftoff, TIFF de 16 bits)…</translation>
    </message>
    <message>
        <source>Export Ink Maps into</source>
        <translation>Exportar mapas de tinta a</translation>
    </message>
    <message>
        <source>Tattoo &amp;Job…</source>
        <translation>&amp;Trabajo de tatuaje…</translation>
    </message>
    <message>
        <source>Prepare the job, then save it or export plain G-code from the dialog</source>
        <translation>Preparar el trabajo y luego guardarlo o exportar G-code simple desde el diálogo</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Acercar</translation>
    </message>
    <message>
        <source>Ctrl+=</source>
        <translation>Ctrl+=</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>A&amp;lejar</translation>
    </message>
    <message>
        <source>&amp;Fit in Window</source>
        <translation>A&amp;justar a la ventana</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (1:1)</source>
        <translation>Píxeles &amp;reales (1:1)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>Show &amp;Ruler (mm)</source>
        <translation>Mostrar &amp;regla (mm)</translation>
    </message>
    <message>
        <source>A ruler in mm at the tattoo&apos;s size on the bed (Prepare Tattoo Job sets the size)</source>
        <translation>Una regla en mm al tamaño del tatuaje en la cama (Preparar trabajo de tatuaje fija el tamaño)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferencias…</translation>
    </message>
    <message>
        <source>Preferences saved; they apply to new projects (the language after a restart).</source>
        <translation>Preferencias guardadas; se aplican a los proyectos nuevos (el idioma, tras reiniciar).</translation>
    </message>
    <message>
        <source>Recolour</source>
        <translation>Recolorear</translation>
    </message>
    <message>
        <source>&amp;Recoloured Design (PNG/TIFF)…</source>
        <translation>Diseño &amp;recoloreado (PNG/TIFF)…</translation>
    </message>
    <message>
        <source>The design with the colours changed in the Recolour panel, at its size, with its transparency</source>
        <translation>El diseño con los colores cambiados en el panel Recolorear, a su tamaño, con su transparencia</translation>
    </message>
    <message>
        <source>Cover-up</source>
        <translation>Tapado</translation>
    </message>
    <message>
        <source>Plan a C&amp;over-up…</source>
        <translation>Planificar un &amp;tapado…</translation>
    </message>
    <message>
        <source>Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old</source>
        <translation>Cargar el tatuaje antiguo sobre el que va este diseño (su diseño, un archivo de trabajo o una foto) y planificar la tinta nueva sobre la antigua</translation>
    </message>
    <message>
        <source>The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures.</source>
        <translation>El tapado aún se está planificando; prepare el trabajo cuando el panel Tapado muestre sus cifras.</translation>
    </message>
    <message>
        <source>Cannot prepare the cover-up job</source>
        <translation>No se puede preparar el trabajo del tapado</translation>
    </message>
    <message>
        <source>The cover-up has not been planned.</source>
        <translation>El tapado no se ha planificado.</translation>
    </message>
    <message>
        <source>&amp;Replicate Skin…</source>
        <translation>&amp;Replicar piel…</translation>
    </message>
    <message>
        <source>Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin</source>
        <translation>Reproducir una zona de piel fotografiada (lunar, cicatriz, areola, vitíligo) sobre esta piel</translation>
    </message>
    <message>
        <source>&amp;Ink Lab…</source>
        <translation>&amp;Laboratorio de tintas…</translation>
    </message>
    <message>
        <source>Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows</source>
        <translation>Diseñar una tinta nueva que ayude al máximo en esta piel (Ec. 11) y ver cuánto crece la gama</translation>
    </message>
    <message>
        <source>Cannot use the image</source>
        <translation>No se puede usar la imagen</translation>
    </message>
    <message>
        <source>Use %1 as the design</source>
        <translation>Usar %1 como diseño</translation>
    </message>
    <message>
        <source>I&amp;CC Profile for Soft-Proofing…</source>
        <translation>Perfil I&amp;CC para prueba en pantalla…</translation>
    </message>
    <message>
        <source>The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity soft-proof with it in their Proof Setup</source>
        <translation>El tatuaje sobre esta piel como perfil ICC de salida: Krita, Photoshop, GIMP y Affinity hacen con él la prueba en pantalla en su configuración de prueba</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>No se puede cargar el trabajo</translation>
    </message>
    <message>
        <source>Loaded the job %1 into the Machine panel</source>
        <translation>Cargado el trabajo %1 en el panel Máquina</translation>
    </message>
    <message>
        <source>&amp;OCIO Config (Krita, Blender)…</source>
        <translation>Configuración &amp;OCIO (Krita, Blender)…</translation>
    </message>
    <message>
        <source>Monitor profile</source>
        <translation>Perfil del monitor</translation>
    </message>
    <message>
        <source>The monitor profile cannot be used: %1</source>
        <translation>No se puede usar el perfil del monitor: %1</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Paneles</translation>
    </message>
    <message>
        <source>View &amp;Mode</source>
        <translation>&amp;Modo de vista</translation>
    </message>
    <message>
        <source>Alt+%1</source>
        <translation>Alt+%1</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Guía del usuario</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Atajos de teclado</translation>
    </message>
    <message>
        <source>Ctrl+/</source>
        <translation>Ctrl+/</translation>
    </message>
    <message>
        <source>Canvas: pan</source>
        <translation>Lienzo: desplazar</translation>
    </message>
    <message>
        <source>Arrow keys, Space+drag</source>
        <translation>Flechas, Espacio+arrastrar</translation>
    </message>
    <message>
        <source>Toggle view: original / prediction</source>
        <translation>Vista alterna: original / predicción</translation>
    </message>
    <message>
        <source>Machine: jog X/Y, Z</source>
        <translation>Máquina: mover X/Y, Z</translation>
    </message>
    <message>
        <source>Arrow keys, Page Up/Down (held)</source>
        <translation>Flechas, Re Pág/Av Pág (mantenidas)</translation>
    </message>
    <message>
        <source>Machine: emergency stop</source>
        <translation>Máquina: parada de emergencia</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Atajos de teclado</translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation>Guía del usuario</translation>
    </message>
    <message>
        <source>The user guide is missing from this build.</source>
        <translation>Esta compilación no incluye la guía del usuario.</translation>
    </message>
    <message>
        <source>Skin-Screen Studio User Guide</source>
        <translation>Guía del usuario de Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>Proyecto &amp;nuevo</translation>
    </message>
    <message>
        <source>Start again on the sample design with the preferences&apos; settings (asks to save changes)</source>
        <translation>Empezar de nuevo con el diseño de ejemplo y los ajustes de las preferencias (pregunta si guardar los cambios)</translation>
    </message>
    <message>
        <source>&amp;Close Window</source>
        <translation>&amp;Cerrar ventana</translation>
    </message>
    <message>
        <source>Show &amp;Problem Marks</source>
        <translation>Mostrar marcas de &amp;problemas</translation>
    </message>
    <message>
        <source>Ctrl+Shift+H</source>
        <translation>Ctrl+Shift+H</translation>
    </message>
    <message>
        <source>Hatch the key colours that will not look right on this skin (Recolour panel)</source>
        <translation>Rayar los colores clave que no se verán bien en esta piel (panel Recolorear)</translation>
    </message>
    <message>
        <source>Cover-up: align</source>
        <translation>Tapado: alinear</translation>
    </message>
    <message>
        <source>Cover-up: plan</source>
        <translation>Tapado: plan</translation>
    </message>
    <message>
        <source>Cover-up: plan vs rule of thumb</source>
        <translation>Tapado: plan frente a regla empírica</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Un PDF para el cliente: la prueba, el diseño, sus colores predichos, el tamaño y el tiempo de máquina</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>See the predicted tattoo on a photo of the client&apos;s own skin, and send them a proof</source>
        <translation>Ver el tatuaje predicho en una foto de la propia piel del cliente y enviarle una prueba</translation>
    </message>
    <message>
        <source>Clie&amp;nt Proof (PDF)…</source>
        <translation>Prueba para el &amp;cliente (PDF)…</translation>
    </message>
    <message>
        <source>Tr&amp;y On…</source>
        <translation>Pr&amp;obar…</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Probar</translation>
    </message>
    <message>
        <source>Try on: the client&apos;s photo</source>
        <translation>Probar: la foto del cliente</translation>
    </message>
    <message>
        <source>Ageing</source>
        <translation>Envejecimiento</translation>
    </message>
    <message>
        <source>Ageing: in years</source>
        <translation>Envejecimiento: en años</translation>
    </message>
    <message>
        <source>&amp;Ageing…</source>
        <translation>&amp;Envejecimiento…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Y</source>
        <translation>Ctrl+Shift+Y</translation>
    </message>
    <message>
        <source>See how the tattoo will look in 5, 10 or 20 years, and which details will not last</source>
        <translation>Ver cómo se verá el tatuaje en 5, 10 o 20 años y qué detalles no durarán</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PhotoPickView</name>
    <message>
        <source>Open a photo of the client&apos;s skin</source>
        <translation>Abrir una foto de la piel del cliente</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreferencesDialog</name>
    <message>
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation>Incluido</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Preferencias</translation>
    </message>
    <message>
        <source>the bundled reference device</source>
        <translation>el dispositivo de referencia incluido</translation>
    </message>
    <message>
        <source>the default machine profile</source>
        <translation>el perfil de máquina predeterminado</translation>
    </message>
    <message>
        <source>Default &amp;device:</source>
        <translation>&amp;Dispositivo predeterminado:</translation>
    </message>
    <message>
        <source>Default Device</source>
        <translation>Dispositivo predeterminado</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Dispositivos (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;machine profile:</source>
        <translation>Perfil de &amp;máquina predeterminado:</translation>
    </message>
    <message>
        <source>Default Machine Profile</source>
        <translation>Perfil de máquina predeterminado</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Perfiles de máquina (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;mapping:</source>
        <translation>Ma&amp;peo predeterminado:</translation>
    </message>
    <message>
        <source>Standard (33³ LUT)</source>
        <translation>Estándar (LUT 33³)</translation>
    </message>
    <message>
        <source>High accuracy (65³ LUT, slower)</source>
        <translation>Alta precisión (LUT 65³, más lenta)</translation>
    </message>
    <message>
        <source>&amp;Preview:</source>
        <translation>&amp;Vista previa:</translation>
    </message>
    <message>
        <source>Millimetres</source>
        <translation>Milímetros</translation>
    </message>
    <message>
        <source>Inches</source>
        <translation>Pulgadas</translation>
    </message>
    <message>
        <source>Ruler &amp;units:</source>
        <translation>&amp;Unidades de la regla:</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Idioma del sistema</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <source>A new language applies when the studio is restarted. Devices, profiles, mapping and preview apply to new projects.</source>
        <translation>Un idioma nuevo se aplica al reiniciar el estudio. Dispositivos, perfiles, mapeo y vista previa se aplican a los proyectos nuevos.</translation>
    </message>
    <message>
        <source>System (sRGB when the system reports none)</source>
        <translation>Sistema (sRGB si el sistema no indica ninguno)</translation>
    </message>
    <message>
        <source>ICC profile file…</source>
        <translation>Archivo de perfil ICC…</translation>
    </message>
    <message>
        <source>Monitor Profile</source>
        <translation>Perfil del monitor</translation>
    </message>
    <message>
        <source>ICC profiles (*.icc *.icm)</source>
        <translation>Perfiles ICC (*.icc *.icm)</translation>
    </message>
    <message>
        <source>The colour space of your monitor: the design and the prediction are converted to it before they are shown, so that a wide-gamut or calibrated display shows them right.</source>
        <translation>El espacio de color de su monitor: el diseño y la predicción se convierten a él antes de mostrarse, para que una pantalla de gama amplia o calibrada los muestre bien.</translation>
    </message>
    <message>
        <source>M&amp;onitor profile:</source>
        <translation>Perfil del m&amp;onitor:</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreflightDialog</name>
    <message>
        <source>Before Tattooing: %1</source>
        <translation>Antes de tatuar: %1</translation>
    </message>
    <message>
        <source>This job will not run:</source>
        <translation>Este trabajo no se ejecutará:</translation>
    </message>
    <message>
        <source>Not connected: its settings are checked when the job starts.</source>
        <translation>No conectado: sus ajustes se comprueban al empezar el trabajo.</translation>
    </message>
    <message>
        <source>Its travel, rates and accelerations ($$) fit the job.</source>
        <translation>Su recorrido, velocidades y aceleraciones ($$) se ajustan al trabajo.</translation>
    </message>
    <message>
        <source>Notes on the timing:</source>
        <translation>Notas sobre el tiempo:</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <source>On the bed</source>
        <translation>En la cama</translation>
    </message>
    <message>
        <source>The design covers X %1–%2 mm and Y %3–%4 mm of the %5 × %6 mm bed (%7 × %8 mm).</source>
        <translation>El diseño ocupa X %1–%2 mm e Y %3–%4 mm de la cama de %5 × %6 mm (%7 × %8 mm).</translation>
    </message>
    <message>
        <source>Ink</source>
        <translation>Tinta</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Tiempo</translation>
    </message>
    <message>
        <source>Tattooing</source>
        <translation>Tatuando</translation>
    </message>
    <message>
        <source>Onto and off the skin</source>
        <translation>Hacia la piel y fuera de ella</translation>
    </message>
    <message>
        <source>Hovering</source>
        <translation>Sobrevolando</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 of machine time&lt;/b&gt; (travel and spin-up %2), plus applying and cleaning each ink: %3 pauses.</source>
        <translation>&lt;b&gt;Unos %1 de tiempo de máquina&lt;/b&gt; (desplazamientos y arranque %2), más aplicar y limpiar cada tinta: %3 pausas.</translation>
    </message>
    <message>
        <source>Inks, in order</source>
        <translation>Tintas, en orden</translation>
    </message>
    <message>
        <source>Surface: %1.</source>
        <translation>Superficie: %1.</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>mapa de alturas %1</translation>
    </message>
    <message>
        <source>flat, no height map: work zero is the skin surface</source>
        <translation>plana, sin mapa de alturas: el cero de trabajo es la superficie de la piel</translation>
    </message>
    <message>
        <source>Liftoff %1–%2 mm, safe height %3 mm, tattooing at %4 mm/s.</source>
        <translation>Liftoff %1–%2 mm, altura segura %3 mm, tatuando a %4 mm/s.</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long.</source>
        <translation>Pista: tinta %1 a %2 mm, de unos %3 mm.</translation>
    </message>
    <message>
        <source>Needle and surface</source>
        <translation>Aguja y superficie</translation>
    </message>
    <message>
        <source>This job before</source>
        <translation>Este trabajo antes</translation>
    </message>
    <message>
        <source>Checklist</source>
        <translation>Lista de comprobación</translation>
    </message>
    <message>
        <source>Work zero is set on the skin surface at the design&apos;s origin</source>
        <translation>El cero de trabajo está en la superficie de la piel, en el origen del diseño</translation>
    </message>
    <message>
        <source>The skin is fixed and cannot move</source>
        <translation>La piel está fijada y no puede moverse</translation>
    </message>
    <message>
        <source>The first ink (%1) is in the cartridge</source>
        <translation>La primera tinta (%1) está en el cartucho</translation>
    </message>
    <message>
        <source>&amp;Start Tattooing</source>
        <translation>&amp;Empezar a tatuar</translation>
    </message>
    <message>
        <source>The controller refuses this job (see above)</source>
        <translation>El controlador rechaza este trabajo (véase arriba)</translation>
    </message>
    <message>
        <source>Tick every item of the checklist first</source>
        <translation>Marque primero cada punto de la lista</translation>
    </message>
    <message>
        <source>On the connected controller: %1.</source>
        <translation>En el controlador conectado: %1.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreviewController</name>
    <message>
        <source>Preparing %1 on %2…</source>
        <translation>Preparando %1 sobre %2…</translation>
    </message>
    <message>
        <source>Preview cancelled.</source>
        <translation>Vista previa cancelada.</translation>
    </message>
    <message>
        <source>%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin&apos;s gamut</source>
        <translation>%1 sobre %2: ΔE00 media %3, desv. %4, máx. %5; el %6 % del área entintada está fuera de la gama de esta piel</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ProgressRow</name>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourController</name>
    <message numerus="yes">
        <source>%n key colour(s) in %1 triad(s); %2 % of the pixels farther than 10 ΔE00 from their sail</source>
        <translation>
            <numerusform>%n color clave en %1 tríada(s); el %2 % de los píxeles a más de 10 ΔE00 de su vela</numerusform>
            <numerusform>%n colores clave en %1 tríada(s); el %2 % de los píxeles a más de 10 ΔE00 de su vela</numerusform>
        </translation>
    </message>
    <message>
        <source>Pick an inked pixel of the design.</source>
        <translation>Elija un píxel entintado del diseño.</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Espere a que se calcule la vista previa.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourPanel</name>
    <message>
        <source>will not show</source>
        <translation>no se verá</translation>
    </message>
    <message>
        <source>shifted</source>
        <translation>desplazado</translation>
    </message>
    <message>
        <source>merges with another key</source>
        <translation>se funde con otro color clave</translation>
    </message>
    <message>
        <source>Fitting the design&apos;s key colours…</source>
        <translation>Ajustando los colores clave del diseño…</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Clave</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>Proporción</translation>
    </message>
    <message>
        <source>On this skin</source>
        <translation>En esta piel</translation>
    </message>
    <message>
        <source>Each key colour of the design: left half as drawn, right half as it will look healed on this skin. Click one, or click the design, to get replacements.</source>
        <translation>Cada color clave del diseño: mitad izquierda tal como se dibujó, mitad derecha tal como se verá cicatrizado en esta piel. Haga clic en uno, o en el diseño, para obtener sustitutos.</translation>
    </message>
    <message>
        <source> ΔE00</source>
        <translation> ΔE00</translation>
    </message>
    <message>
        <source>How different from the old colour a replacement must be</source>
        <translation>Cuánto debe diferir un sustituto del color antiguo</translation>
    </message>
    <message>
        <source>How far from the bare skin a replacement must be to show</source>
        <translation>A qué distancia de la piel desnuda debe estar un sustituto para verse</translation>
    </message>
    <message>
        <source>Differ from the old colour by:</source>
        <translation>Diferir del color antiguo en:</translation>
    </message>
    <message>
        <source>Stand out from the skin by:</source>
        <translation>Destacar sobre la piel en:</translation>
    </message>
    <message>
        <source>Pick Colour…</source>
        <translation>Elegir color…</translation>
    </message>
    <message>
        <source>Choose a colour by hand; it is taken to the nearest colour the inks make on this skin</source>
        <translation>Elegir un color a mano; se toma el color más cercano que las tintas logran en esta piel</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Restablecer colores</translation>
    </message>
    <message>
        <source>Back to the design&apos;s own colours</source>
        <translation>Volver a los colores propios del diseño</translation>
    </message>
    <message>
        <source>(waiting for the preview)</source>
        <translation>(esperando la vista previa)</translation>
    </message>
    <message>
        <source>shows (%1 ΔE00 from the skin)</source>
        <translation>se ve (%1 ΔE00 de la piel)</translation>
    </message>
    <message numerus="yes">
        <source>%n key colour(s) will not look right on this skin (hatched on the canvas). Click one to get replacements.</source>
        <translation>
            <numerusform>%n color clave no se verá bien en esta piel (rayado en el lienzo). Haga clic en él para obtener sustitutos.</numerusform>
            <numerusform>%n colores clave no se verán bien en esta piel (rayados en el lienzo). Haga clic en uno para obtener sustitutos.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click a key colour, here or on the design, for replacements.</source>
        <translation>Haga clic en un color clave, aquí o en el diseño, para obtener sustitutos.</translation>
    </message>
    <message>
        <source>No replacement: %1</source>
        <translation>Sin sustituto: %1</translation>
    </message>
    <message>
        <source>Replacements for %1 (hover to preview, click to use):</source>
        <translation>Sustitutos para %1 (pase el ratón para verlos, haga clic para usarlos):</translation>
    </message>
    <message>
        <source>Click a key colour first.</source>
        <translation>Haga clic primero en un color clave.</translation>
    </message>
    <message>
        <source>Colour for %1 (the nearest the inks make on this skin is used)</source>
        <translation>Color para %1 (se usa el más cercano que las tintas logran en esta piel)</translation>
    </message>
    <message>
        <source>Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).</source>
        <translation>Pintado %1: el más cercano al color elegido que muestra esta piel (a %2 ΔE00 de él).</translation>
    </message>
    <message>
        <source>Every key colour shows on this skin: as the preview maps it into what the inks make here, none is lost on the skin or merges with another, and none moves more than %1 ΔE00 (the largest move is %2 ΔE00).</source>
        <translation>Todos los colores clave se ven en esta piel: tal como la vista previa los lleva a lo que las tintas logran aquí, ninguno se pierde en la piel ni se confunde con otro, y ninguno se desplaza más de %1 ΔE00 (el mayor desplazamiento es %2 ΔE00).</translation>
    </message>
    <message>
        <source>%1 (Σ %2)</source>
        <translation>%1 (Σ %2)</translation>
    </message>
    <message>
        <source>Paint %1; it shows as L* %2 a* %3 b* %4.
Score %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys; equal scores are ranked by the sum of the harmonies (%9).
%7 ΔE00 from the old colour, %8 ΔE00 from the skin.</source>
        <translation>Pinte %1; se ve como L* %2 a* %3 b* %4.
Puntuación %5 (Ec. 9): %6 pares armónicos con la piel y los otros colores clave; a igual puntuación decide la suma de las armonías (%9).
%7 ΔE00 del color antiguo, %8 ΔE00 de la piel.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ReplicateDialog</name>
    <message>
        <source>Replicate Skin on %1</source>
        <translation>Replicar piel sobre %1</translation>
    </message>
    <message>
        <source>Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance the photo (optional).</source>
        <translation>Cargue una foto de la zona de piel que reproducir. Haga clic en una tarjeta blanca o gris de la foto para equilibrar su blanco (opcional).</translation>
    </message>
    <message>
        <source>Photo (white-balanced)</source>
        <translation>Foto (con balance de blancos)</translation>
    </message>
    <message>
        <source>Predicted on the skin</source>
        <translation>Predicción sobre la piel</translation>
    </message>
    <message>
        <source>ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)</source>
        <translation>ΔE00 (azul 0, verde 2, amarillo 5, rojo ≥ 10)</translation>
    </message>
    <message>
        <source>Load Photo…</source>
        <translation>Cargar foto…</translation>
    </message>
    <message>
        <source>Replicate</source>
        <translation>Replicar</translation>
    </message>
    <message>
        <source>Use as Design</source>
        <translation>Usar como diseño</translation>
    </message>
    <message>
        <source>Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it</source>
        <translation>Hacer de la foto con balance de blancos el diseño; Preparar tatuaje escribe entonces el trabajo que la tatúa</translation>
    </message>
    <message>
        <source>Photo of the Skin</source>
        <translation>Foto de la piel</translation>
    </message>
    <message>
        <source>Cannot open the photo</source>
        <translation>No se puede abrir la foto</translation>
    </message>
    <message>
        <source>White reference at %1, %2. Click elsewhere to move it.</source>
        <translation>Referencia de blanco en %1, %2. Haga clic en otro sitio para moverla.</translation>
    </message>
    <message>
        <source>Replicating…</source>
        <translation>Replicando…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>&lt;b&gt;ΔE00 of the prediction against the photo&lt;/b&gt;: mean %1, std %2, max %3 over %4 pixels.&lt;br&gt;Outside the shadows below the gamut&apos;s L* %5 (%6 % of the pixels, which no ink reaches): mean %7, std %8, max %9.</source>
        <translation>&lt;b&gt;ΔE00 de la predicción frente a la foto&lt;/b&gt;: media %1, desv. %2, máx. %3 en %4 píxeles.&lt;br&gt;Fuera de las sombras por debajo del L* %5 de la gama (%6 % de los píxeles, que ninguna tinta alcanza): media %7, desv. %8, máx. %9.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinFromPhotoDialog</name>
    <message>
        <source>Pick the Skin from a Photo</source>
        <translation>Elegir la piel de una foto</translation>
    </message>
    <message>
        <source>Open Photo…</source>
        <translation>Abrir foto…</translation>
    </message>
    <message>
        <source>Open Photo</source>
        <translation>Abrir foto</translation>
    </message>
    <message>
        <source>Pick &amp;bare skin</source>
        <translation>Elegir piel &amp;desnuda</translation>
    </message>
    <message>
        <source>Pick a &amp;white or grey reference (optional)</source>
        <translation>Elegir una referencia &amp;blanca o gris (opcional)</translation>
    </message>
    <message>
        <source>No Reference</source>
        <translation>Sin referencia</translation>
    </message>
    <message>
        <source>Click or drag over bare skin in the photo.</source>
        <translation>Haga clic o arrastre sobre piel desnuda en la foto.</translation>
    </message>
    <message>
        <source>Client skin</source>
        <translation>Piel del cliente</translation>
    </message>
    <message>
        <source>The name of this skin in the studio and in the project</source>
        <translation>El nombre de esta piel en el estudio y en el proyecto</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nombre:</translation>
    </message>
    <message>
        <source>Use This Skin</source>
        <translation>Usar esta piel</translation>
    </message>
    <message>
        <source>Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).</source>
        <translation>Piel L* %1, a* %2, b* %3%4 (ajuste espectral dentro de %5 ΔE00).</translation>
    </message>
    <message>
        <source>, white-balanced on the reference</source>
        <translation>, con balance de blancos según la referencia</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinPanel</name>
    <message>
        <source>The client&apos;s skin as the studio predicts on it</source>
        <translation>La piel del cliente, sobre la que predice el estudio</translation>
    </message>
    <message>
        <source>Search skins (Monk, TCS, your own)…</source>
        <translation>Buscar pieles (Monk, TCS, las suyas)…</translation>
    </message>
    <message>
        <source>Click a swatch to predict on that skin</source>
        <translation>Haga clic en una muestra para predecir sobre esa piel</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Elegir de una &amp;foto…</translation>
    </message>
    <message>
        <source>Click bare skin in a photo of the client (optionally a white card for white balance)</source>
        <translation>Haga clic en piel desnuda en una foto del cliente (opcionalmente en una tarjeta blanca para el balance de blancos)</translation>
    </message>
    <message>
        <source>Import &amp;Spectrum…</source>
        <translation>Importar &amp;espectro…</translation>
    </message>
    <message>
        <source>A spectrometer&apos;s measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)</source>
        <translation>Una medición con espectrómetro de la piel desnuda (CGATS, i1Profiler, ArgyllCMS .ti3)</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Cargar archivo de &amp;piel…</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::StudioDocument</name>
    <message>
        <source>Sample: fish</source>
        <translation>Ejemplo: pez</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ToolpathView</name>
    <message>
        <source>The job on the bed: tattooing in the ink&apos;s colour, hovering dashed, travel grey; the red cross is the machine now, the ring where the needle will be at the scrubbed time</source>
        <translation>El trabajo en la cama: tatuado en el color de la tinta, vuelo discontinuo, desplazamiento gris; la cruz roja es la máquina ahora, el anillo donde estará la aguja en el momento elegido</translation>
    </message>
    <message>
        <source>Scrub through the shown ink&apos;s run</source>
        <translation>Recorrer la pasada de la tinta mostrada</translation>
    </message>
    <message>
        <source>No job</source>
        <translation>Sin trabajo</translation>
    </message>
    <message>
        <source>%1 at %2 of %3</source>
        <translation>%1 en %2 de %3</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnPanel</name>
    <message>
        <source>Open &amp;Photo…</source>
        <translation>Abrir &amp;foto…</translation>
    </message>
    <message>
        <source>Draw &amp;Ruler</source>
        <translation>Dibujar &amp;regla</translation>
    </message>
    <message>
        <source>Click both ends of something of known length on the photo (a ruler held to the skin).</source>
        <translation>Haz clic en los dos extremos de algo de longitud conocida en la foto (una regla sobre la piel).</translation>
    </message>
    <message>
        <source>&amp;As drawn</source>
        <translation>T&amp;al como está dibujado</translation>
    </message>
    <message>
        <source>The design&apos;s own colours instead of the prediction, to compare.</source>
        <translation>Los colores propios del diseño en lugar de la predicción, para comparar.</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>from the ruler</source>
        <translation>según la regla</translation>
    </message>
    <message>
        <source>The design&apos;s width on the skin (the ruler gives it when one is drawn).</source>
        <translation>El ancho del diseño sobre la piel (la regla lo da si se ha dibujado una).</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>plano</translation>
    </message>
    <message>
        <source>The limb&apos;s radius: the design wraps round it.</source>
        <translation>El radio del miembro: el diseño lo rodea.</translation>
    </message>
    <message>
        <source>limb along the design&apos;s height</source>
        <translation>miembro a lo largo del alto del diseño</translation>
    </message>
    <message>
        <source>limb along the design&apos;s width</source>
        <translation>miembro a lo largo del ancho del diseño</translation>
    </message>
    <message>
        <source>Export Client &amp;Proof…</source>
        <translation>Exportar &amp;prueba para el cliente…</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Un PDF para el cliente: la prueba, el diseño, sus colores predichos, el tamaño y el tiempo de máquina</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Ancho:</translation>
    </message>
    <message>
        <source>Bend:</source>
        <translation>Curvatura:</translation>
    </message>
    <message>
        <source>Client proof written: %1</source>
        <translation>Prueba para el cliente escrita: %1</translation>
    </message>
    <message>
        <source>Ruler</source>
        <translation>Regla</translation>
    </message>
    <message>
        <source>The length of the line you drew, in mm:</source>
        <translation>La longitud de la línea que dibujaste, en mm:</translation>
    </message>
    <message>
        <source>Show Design as Drawn</source>
        <translation>Mostrar el diseño tal como está dibujado</translation>
    </message>
    <message>
        <source>Show Predicted Tattoo</source>
        <translation>Mostrar el tatuaje predicho</translation>
    </message>
    <message>
        <source>Open Photo of the Client&apos;s Skin</source>
        <translation>Abrir foto de la piel del cliente</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Todos los archivos (*)</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Probar</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 no se puede leer: %2</translation>
    </message>
    <message>
        <source>%1 is not a photo the studio can read: %2</source>
        <translation>%1 no es una foto que el estudio pueda leer: %2</translation>
    </message>
    <message>
        <source>Open Try-On Photo</source>
        <translation>Abrir foto de prueba</translation>
    </message>
    <message>
        <source>Place Design on Photo</source>
        <translation>Colocar el diseño en la foto</translation>
    </message>
    <message>
        <source>Open a photo of the body part where the tattoo goes.</source>
        <translation>Abre una foto de la parte del cuerpo donde irá el tatuaje.</translation>
    </message>
    <message>
        <source>%1 on %2: %3 × %4 mm</source>
        <translation>%1 sobre %2: %3 × %4 mm</translation>
    </message>
    <message>
        <source>%1 on %2: give the design&apos;s width or draw a ruler for its size</source>
        <translation>%1 sobre %2: indica el ancho del diseño o dibuja una regla para su tamaño</translation>
    </message>
    <message>
        <source>The preview is not ready yet; export the proof when it shows.</source>
        <translation>La vista previa aún no está lista; exporta la prueba cuando aparezca.</translation>
    </message>
    <message>
        <source>Export Client Proof</source>
        <translation>Exportar prueba para el cliente</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;PNG image (*.png)</source>
        <translation>PDF (*.pdf);;Imagen PNG (*.png)</translation>
    </message>
    <message>
        <source>Pick &amp;Skin from This Photo…</source>
        <translation>Tomar la &amp;piel de esta foto…</translation>
    </message>
    <message>
        <source>The client&apos;s skin from the photo, under the design (with a white card in the photo for the white balance).</source>
        <translation>La piel del cliente tomada de la foto, bajo el diseño (con una tarjeta blanca en la foto para el balance de blancos).</translation>
    </message>
    <message>
        <source>Open the client&apos;s photo first.</source>
        <translation>Abre primero la foto del cliente.</translation>
    </message>
    <message>
        <source>%1 is larger than 32 MB; save the photo smaller.</source>
        <translation>%1 ocupa más de 64 MB; guarda la foto más pequeña. {1 ?} {32 ?}</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnView</name>
    <message>
        <source>Drag a corner to fit the design to the body, drag inside it to move it; the wheel scales it, Shift+wheel turns it.</source>
        <translation>Arrastra una esquina para ajustar el diseño al cuerpo, arrastra dentro para moverlo; la rueda lo escala, Mayús+rueda lo gira.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Open a photo of the client&apos;s skin, or drop it here.</source>
        <translation>Abre una foto de la piel del cliente o suéltala aquí.</translation>
    </message>
</context>
</TS>
