<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="pt_BR">
<context>
    <name>CalibrationPlots</name>
    <message>
        <source>Skin-Screen %1 target, %2 patches, %3 x %4 mm (bed origin top left)</source>
        <translation>Cartela de teste %1 do Skin-Screen, %2 amostras, %3 x %4 mm (origem da mesa no canto superior esquerdo)</translation>
    </message>
    <message>
        <source>Absorption K(λ)</source>
        <translation>Absorção K(λ)</translation>
    </message>
    <message>
        <source>Scattering S(λ)</source>
        <translation>Espalhamento S(λ)</translation>
    </message>
    <message>
        <source>380–730 nm</source>
        <translation>380–730 nm</translation>
    </message>
    <message>
        <source>sheet</source>
        <translation>folha</translation>
    </message>
    <message>
        <source>ΔE00 per patch: mean %1, std %2, max %3 (%4 patches)</source>
        <translation>ΔE00 por amostra: média %1, desvio %2, máx. %3 (%4 amostras)</translation>
    </message>
</context>
<context>
    <name>ClientProof</name>
    <message>
        <source>A prediction by Skin-Screen Studio of the healed tattoo on this skin. Healed colours also depend on aftercare, sun and time; the photo&apos;s lighting is kept. %1</source>
        <translation>Uma previsão do Skin-Screen Studio da tatuagem cicatrizada nesta pele. As cores cicatrizadas também dependem dos cuidados, do sol e do tempo; a iluminação da foto é mantida. %1</translation>
    </message>
    <message>
        <source>Tattoo proof: %1</source>
        <translation>Prova da tatuagem: %1</translation>
    </message>
    <message>
        <source>For %1</source>
        <translation>Para %1</translation>
    </message>
    <message>
        <source>On your skin, as it will heal (predicted)</source>
        <translation>Na sua pele, como vai cicatrizar (previsão)</translation>
    </message>
    <message>
        <source>As drawn</source>
        <translation>Como desenhado</translation>
    </message>
    <message>
        <source>Predicted on %1</source>
        <translation>Previsão em %1</translation>
    </message>
    <message>
        <source>Size: %1 × %2 mm</source>
        <translation>Tamanho: %1 × %2 mm</translation>
    </message>
    <message>
        <source>Skin: %1 (L* %2, a* %3, b* %4)</source>
        <translation>Pele: %1 (L* %2, a* %3, b* %4)</translation>
    </message>
    <message>
        <source>Colour mapping: %1</source>
        <translation>Mapeamento de cor: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: %1</source>
        <translation>Tempo de máquina estimado: %1</translation>
    </message>
    <message>
        <source>Estimated machine time: not known</source>
        <translation>Tempo de máquina estimado: desconhecido</translation>
    </message>
    <message>
        <source>The colours: as drawn and as they will heal on %1</source>
        <translation>As cores: como desenhadas e como vão cicatrizar em %1</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin.</source>
        <translation>Todas as cores do desenho aparecem nesta pele.</translation>
    </message>
    <message>
        <source>Colours that will not heal as drawn on this skin: %1 of %2. The artist can propose others that show.</source>
        <translation>Cores que não vão cicatrizar como desenhadas nesta pele: %1 de %2. O artista pode propor outras que aparecem.</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): shows</source>
        <translation>%1 (%2 % do desenho): aparece</translation>
    </message>
    <message>
        <source>%1 (%2 % of the design): a problem hue</source>
        <translation>%1 (%2 % do desenho): um tom problemático</translation>
    </message>
    <message>
        <source>Left: the colour as drawn. Right: as it is predicted to heal on this skin.</source>
        <translation>Esquerda: a cor como desenhada. Direita: como se prevê que cicatrize nesta pele.</translation>
    </message>
</context>
<context>
    <name>Commands</name>
    <message>
        <source>Use skin %1</source>
        <translation>Usar a pele %1</translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation>Abrir %1</translation>
    </message>
    <message>
        <source>Use device %1</source>
        <translation>Usar o dispositivo %1</translation>
    </message>
    <message>
        <source>High-accuracy preview</source>
        <translation>Pré-visualização de alta precisão</translation>
    </message>
    <message>
        <source>Standard preview</source>
        <translation>Pré-visualização padrão</translation>
    </message>
    <message>
        <source>Use machine profile %1</source>
        <translation>Usar o perfil de máquina %1</translation>
    </message>
    <message>
        <source>Place the tattoo (%1 mm wide)</source>
        <translation>Posicionar a tatuagem (%1 mm de largura)</translation>
    </message>
    <message>
        <source>Use %1 mapping</source>
        <translation>Usar o mapeamento %1</translation>
    </message>
    <message>
        <source>Change skin to %1</source>
        <translation>Trocar a pele para %1</translation>
    </message>
    <message>
        <source>Recolour %1 → %2</source>
        <translation>Recolorir %1 → %2</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Redefinir cores</translation>
    </message>
</context>
<context>
    <name>DesignLoader</name>
    <message>
        <source>&apos;%1&apos; is not a valid SVG drawing.</source>
        <translation>“%1” não é um desenho SVG válido.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is larger than 64 MB.</source>
        <translation>“%1” tem mais de 64 MB.</translation>
    </message>
    <message>
        <source>Cannot open &apos;%1&apos;: %2</source>
        <translation>Não é possível abrir “%1”: %2</translation>
    </message>
    <message>
        <source>Designs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;All files (*)</source>
        <translation>Desenhos (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot unpack the design &apos;%1&apos;: %2</source>
        <translation>Não é possível descompactar o desenho “%1”: %2</translation>
    </message>
    <message>
        <source>The linked design &apos;%1&apos; has changed since the project was saved; the project now uses the file as it is.</source>
        <translation>O desenho vinculado “%1” mudou desde que o projeto foi salvo; o projeto agora usa o arquivo como ele está.</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>Não é possível ler “%1”: %2</translation>
    </message>
    <message>
        <source>The trace &apos;%1&apos; is %2 × %3, not the design&apos;s shape (%4 × %5): draw it on the design&apos;s canvas.</source>
        <translation>A trilha “%1” tem %2 × %3, não o formato do desenho (%4 × %5): desenhe-a na tela do desenho.</translation>
    </message>
    <message>
        <source>it has no colour space &apos;%1&apos;</source>
        <translation>ela não tem o espaço de cor “%1”</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as &apos;%3&apos; of the built-in config.</source>
        <translation>A configuração OpenColorIO “%1” não pode ser usada (%2); o desenho é lido como “%3” da configuração embutida.</translation>
    </message>
    <message>
        <source>The OpenColorIO config &apos;%1&apos; cannot be used (%2); the design is read as its file says.</source>
        <translation>A configuração OpenColorIO “%1” não pode ser usada (%2); o desenho é lido como o arquivo indica.</translation>
    </message>
    <message>
        <source>The built-in OpenColorIO config has no colour space &apos;%1&apos;; the design is read as its file says.</source>
        <translation>A configuração OpenColorIO embutida não tem o espaço de cor “%1”; o desenho é lido como o arquivo indica.</translation>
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
        <translation>%1 (● = pele nua)</translation>
    </message>
    <message>
        <source>dashed: sRGB</source>
        <translation>tracejado: sRGB</translation>
    </message>
    <message>
        <source>Gamut, a*b* projection</source>
        <translation>Gama, projeção a*b*</translation>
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
        <translation>Direto</translation>
    </message>
    <message>
        <source>White-point adapted</source>
        <translation>Adaptado ao ponto branco</translation>
    </message>
    <message>
        <source>Substrate morphing</source>
        <translation>Transformação do substrato</translation>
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
        <translation>Sem mapeamento (só separação)</translation>
    </message>
</context>
<context>
    <name>Preferences</name>
    <message>
        <source>A default in Preferences was skipped: %1</source>
        <translation>Um padrão das Preferências foi ignorado: %1</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Skin-Screen Studio: predict and fabricate colour tattoos on any skin.
For the headless tools, run &apos;skinscreen --help&apos;.</source>
        <translation>Skin-Screen Studio: prever e fabricar tatuagens coloridas em qualquer pele.
Para as ferramentas de linha de comando, execute “skinscreen --help”.</translation>
    </message>
    <message>
        <source>Skin to start on (library id).</source>
        <translation>Pele para começar (id da biblioteca).</translation>
    </message>
    <message>
        <source>Save a screenshot of the window once the preview is ready, then quit.</source>
        <translation>Salvar uma captura da janela quando a pré-visualização estiver pronta e sair.</translation>
    </message>
    <message>
        <source>Pick the key colour at design pixel X,Y in the Recolour panel once the preview is ready (for --screenshot).</source>
        <translation>Escolher a cor-chave no pixel X,Y do desenho no painel Recolorir quando a pré-visualização estiver pronta (para --screenshot).</translation>
    </message>
    <message>
        <source>Plan a cover-up over this old tattoo (its design, a job file, or with --old-photo a photo of it healed).</source>
        <translation>Planejar uma cobertura sobre esta tatuagem antiga (seu desenho, um arquivo de trabalho ou, com --old-photo, uma foto dela cicatrizada).</translation>
    </message>
    <message>
        <source>The --coverup file is a photo of the healed tattoo.</source>
        <translation>O arquivo de --coverup é uma foto da tatuagem cicatrizada.</translation>
    </message>
    <message>
        <source>Design, project (.skinscreen) or tattoo job to open (optional).</source>
        <translation>Desenho, projeto (.skinscreen) ou trabalho de tatuagem a abrir (opcional).</translation>
    </message>
    <message>
        <source>Try the design on this photo of the client&apos;s skin (Tools ▸ Try On…).</source>
        <translation>Provar o desenho nesta foto da pele do cliente (Ferramentas ▸ Provar…).</translation>
    </message>
    <message>
        <source>Start in this view mode: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on or ageing.</source>
        <translation>Iniciar neste modo de visualização: side-by-side, split, toggle, out-of-gamut, heat-map, coverup-align, coverup-plan, coverup-rule, try-on ou ageing.</translation>
    </message>
</context>
<context>
    <name>skinscreen</name>
    <message>
        <source>calibration cancelled; nothing was changed</source>
        <translation>calibração cancelada; nada foi alterado</translation>
    </message>
    <message>
        <source>%1:%2: SAMPLE_ID &apos;%3&apos; is not a patch of the %4 target; is this the measurement of another target?</source>
        <translation>%1:%2: SAMPLE_ID “%3” não é uma amostra da cartela %4; esta é a medição de outra cartela?</translation>
    </message>
    <message>
        <source>%1: %2 patch(es) of the %3 target are not measured (%4); measure every patch, then import again</source>
        <translation>%1: %2 amostra(s) da cartela %3 não foram medidas (%4); meça todas as amostras e importe de novo</translation>
    </message>
    <message>
        <source>Eq. 4 needs measurements of the primaries target</source>
        <translation>a Eq. 4 precisa de medições da cartela de primárias</translation>
    </message>
    <message>
        <source>the target has %1 inks but the prior device %2</source>
        <translation>a cartela tem %1 tintas, mas o dispositivo anterior %2</translation>
    </message>
    <message>
        <source>Eq. 4 needs the bare substrate patch</source>
        <translation>a Eq. 4 precisa da amostra do substrato nu</translation>
    </message>
    <message>
        <source>Eq. 4 needs every ink alone at its strongest level</source>
        <translation>a Eq. 4 precisa de cada tinta sozinha no seu nível mais forte</translation>
    </message>
    <message>
        <source>too few patches for Eq. 4: %1</source>
        <translation>amostras insuficientes para a Eq. 4: %1</translation>
    </message>
    <message>
        <source>the ink fit (Eq. 4) did not converge within %1 iterations from any of %2 starts (%3); the current device is unchanged. Check that the measurements belong to this target and its liftoffs, or allow more iterations</source>
        <translation>o ajuste das tintas (Eq. 4) não convergiu em %1 iterações a partir de nenhum dos %2 pontos de partida (%3); o dispositivo atual não foi alterado. Verifique se as medições pertencem a esta cartela e a seus liftoffs, ou permita mais iterações</translation>
    </message>
    <message>
        <source>no target</source>
        <translation>nenhuma cartela</translation>
    </message>
    <message>
        <source>cross-validation needs at least 2 folds</source>
        <translation>a validação cruzada precisa de pelo menos 2 partições</translation>
    </message>
    <message>
        <source>fewer patches than folds</source>
        <translation>menos amostras que partições</translation>
    </message>
    <message>
        <source>Eq. 5 needs measurements of the ramps target</source>
        <translation>a Eq. 5 precisa de medições da cartela de rampas</translation>
    </message>
    <message>
        <source>the ramps target and the device have different inks</source>
        <translation>a cartela de rampas e o dispositivo têm tintas diferentes</translation>
    </message>
    <message>
        <source>the liftoff model of ink %1 could not be fitted: its ramp must show less ink at larger liftoffs over at least three patches; the device is unchanged</source>
        <translation>não foi possível ajustar o modelo de liftoff da tinta %1: sua rampa deve mostrar menos tinta em liftoffs maiores em pelo menos três amostras; o dispositivo não foi alterado</translation>
    </message>
    <message>
        <source>Eq. 6 needs measurements of the skin target</source>
        <translation>a Eq. 6 precisa de medições da cartela de pele</translation>
    </message>
    <message>
        <source>the skin target and the device have different inks</source>
        <translation>a cartela de pele e o dispositivo têm tintas diferentes</translation>
    </message>
    <message>
        <source>the skin target has no bare patch</source>
        <translation>a cartela de pele não tem amostra nua</translation>
    </message>
    <message>
        <source>the skin fit (Eq. 6) did not converge (%1); the library is unchanged</source>
        <translation>o ajuste da pele (Eq. 6) não convergiu (%1); a biblioteca não foi alterada</translation>
    </message>
    <message>
        <source>ink %1: the level concentrations do not fall with liftoff, so no liftoff model fits; measure the ramps target too</source>
        <translation>tinta %1: as concentrações dos níveis não caem com o liftoff, então nenhum modelo de liftoff se ajusta; meça também a cartela de rampas</translation>
    </message>
    <message>
        <source>the fitted device is not usable: %1</source>
        <translation>o dispositivo ajustado não é utilizável: %1</translation>
    </message>
    <message>
        <source>the calibration needs the measurements of the primaries target</source>
        <translation>a calibração precisa das medições da cartela de primárias</translation>
    </message>
    <message>
        <source>%1 (the ramps measurements; remove them to calibrate from the primaries alone)</source>
        <translation>%1 (as medições de rampas; remova-as para calibrar só com as primárias)</translation>
    </message>
    <message>
        <source>%1, line %2: %3</source>
        <translation>%1, linha %2: %3</translation>
    </message>
    <message>
        <source>expected three numbers L*, a*, b*</source>
        <translation>esperados três números L*, a*, b*</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a number</source>
        <translation>“%1” não é um número</translation>
    </message>
    <message>
        <source>L* must be 0-100 and a*, b* within ±200</source>
        <translation>L* deve estar entre 0 e 100, e a*, b* dentro de ±200</translation>
    </message>
    <message>
        <source>more than 1000 targets</source>
        <translation>mais de 1000 cores-alvo</translation>
    </message>
    <message>
        <source>%1: no CIELAB targets</source>
        <translation>%1: nenhuma cor-alvo CIELAB</translation>
    </message>
    <message>
        <source>the ink lab needs at least one target colour</source>
        <translation>o laboratório de tintas precisa de pelo menos uma cor-alvo</translation>
    </message>
    <message>
        <source>the device already has %1 inks, the most the studio handles</source>
        <translation>o dispositivo já tem %1 tintas, o máximo que o estúdio suporta</translation>
    </message>
    <message>
        <source>the ink lab&apos;s bounds must be positive (c ≤ 1)</source>
        <translation>os limites do laboratório de tintas devem ser positivos (c ≤ 1)</translation>
    </message>
    <message>
        <source>a target colour is not a number</source>
        <translation>uma cor-alvo não é um número</translation>
    </message>
    <message>
        <source>the device already has an ink &apos;%1&apos;</source>
        <translation>o dispositivo já tem uma tinta “%1”</translation>
    </message>
    <message>
        <source>the ink lab was cancelled</source>
        <translation>o laboratório de tintas foi cancelado</translation>
    </message>
    <message>
        <source>calibration target layout: patches must be 2-50 mm with gaps of 0-50 mm</source>
        <translation>layout da cartela: as amostras devem ter 2–50 mm com espaçamentos de 0–50 mm</translation>
    </message>
    <message>
        <source>the %1 target needs %2 x %3 mm but the bed is %4 x %5 mm; use smaller patches or gaps</source>
        <translation>a cartela %1 precisa de %2 x %3 mm, mas a mesa tem %4 x %5 mm; use amostras ou espaçamentos menores</translation>
    </message>
    <message>
        <source>the ramp step must be 0.01-1 mm</source>
        <translation>o passo da rampa deve ser de 0,01–1 mm</translation>
    </message>
    <message>
        <source>unknown target kind</source>
        <translation>tipo de cartela desconhecido</translation>
    </message>
    <message>
        <source>colour to upsample is not finite</source>
        <translation>a cor a converter em espectro não é finita</translation>
    </message>
    <message>
        <source>colour to upsample needs 0 &lt; L* ≤ 100, has L* = %1</source>
        <translation>a cor a converter em espectro precisa de 0 &lt; L* ≤ 100, tem L* = %1</translation>
    </message>
    <message>
        <source>%1:%2: expected %3 columns, found %4</source>
        <translation>%1:%2: esperadas %3 colunas, encontradas %4</translation>
    </message>
    <message>
        <source>%1:%2: column &apos;%3&apos;: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: coluna “%3”: “%4” não é um número finito</translation>
    </message>
    <message>
        <source>%1: the file is empty</source>
        <translation>%1: o arquivo está vazio</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s offset and scale must be finite, the scale positive</source>
        <translation>o deslocamento e a escala da tatuagem antiga devem ser finitos, a escala positiva</translation>
    </message>
    <message>
        <source>the new design is empty</source>
        <translation>o desenho novo está vazio</translation>
    </message>
    <message>
        <source>the old tattoo is empty</source>
        <translation>a tatuagem antiga está vazia</translation>
    </message>
    <message>
        <source>the old tattoo is %1 x %2 pixels and the new design %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>a tatuagem antiga tem %1 x %2 pixels e o desenho novo %3 x %4: informe o deslocamento e a escala da antiga sobre o novo</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelado</translation>
    </message>
    <message>
        <source>the skin&apos;s mixer and the device have different inks</source>
        <translation>o misturador da pele e o dispositivo têm tintas diferentes</translation>
    </message>
    <message>
        <source>the old job was made for the device &apos;%1&apos; and the cover-up uses &apos;%2&apos;: choose the device the old tattoo was made with</source>
        <translation>o trabalho antigo foi feito para o dispositivo “%1” e a cobertura usa “%2”: escolha o dispositivo com que a tatuagem antiga foi feita</translation>
    </message>
    <message>
        <source>the old job has an ink &apos;%1&apos; that the device &apos;%2&apos; does not: choose the device the old tattoo was made with</source>
        <translation>o trabalho antigo tem uma tinta “%1” que o dispositivo “%2” não tem: escolha o dispositivo com que a tatuagem antiga foi feita</translation>
    </message>
    <message>
        <source>the old job is %1 x %2 machine pixels, a different shape from the new design&apos;s %3 x %4: give the old one&apos;s offset and scale on the new one</source>
        <translation>o trabalho antigo tem %1 x %2 pixels de máquina, um formato diferente do desenho novo, %3 x %4: informe o deslocamento e a escala do antigo sobre o novo</translation>
    </message>
    <message>
        <source>the old ink is not on the new design&apos;s grid</source>
        <translation>a tinta antiga não está na grade do desenho novo</translation>
    </message>
    <message>
        <source>the old tattoo was planned with %1 inks and the cover-up has %2: both must use the same device</source>
        <translation>a tatuagem antiga foi planejada com %1 tintas e a cobertura tem %2: ambas devem usar o mesmo dispositivo</translation>
    </message>
    <message>
        <source>the cover-up plan is empty</source>
        <translation>o plano da cobertura está vazio</translation>
    </message>
    <message>
        <source>the cover-up was planned for another device</source>
        <translation>a cobertura foi planejada para outro dispositivo</translation>
    </message>
    <message>
        <source>the cover-up adds no ink anywhere: the old tattoo already shows the new design as closely as the inks can</source>
        <translation>a cobertura não acrescenta tinta em lugar nenhum: a tatuagem antiga já mostra o desenho novo tão fielmente quanto as tintas conseguem</translation>
    </message>
    <message>
        <source>machine profile: %1</source>
        <translation>perfil de máquina: %1</translation>
    </message>
    <message>
        <source>bed_mm must be two positive sizes up to 2000 mm</source>
        <translation>bed_mm deve ser dois tamanhos positivos de até 2000 mm</translation>
    </message>
    <message>
        <source>pixel_pitch_mm must be 0.02-5</source>
        <translation>pixel_pitch_mm deve estar entre 0,02 e 5</translation>
    </message>
    <message>
        <source>line_spacing_mm must be 0.02-5</source>
        <translation>line_spacing_mm deve estar entre 0,02 e 5</translation>
    </message>
    <message>
        <source>tattoo_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>tattoo_feed_mm_per_min deve ser positivo e não passar de max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>rapid and Z feeds must be positive, Z feed not above the maximum</source>
        <translation>os avanços rápido e de Z devem ser positivos, o de Z não acima do máximo</translation>
    </message>
    <message>
        <source>accelerations must be positive</source>
        <translation>as acelerações devem ser positivas</translation>
    </message>
    <message>
        <source>junction_deviation_mm must be 0-1 mm</source>
        <translation>junction_deviation_mm deve estar entre 0 e 1 mm</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; min &lt; max &lt; 20 mm</source>
        <translation>os limites de liftoff devem satisfazer 0 &lt; mín &lt; máx &lt; 20 mm</translation>
    </message>
    <message>
        <source>safe_height_mm must be above the largest liftoff</source>
        <translation>safe_height_mm deve ficar acima do maior liftoff</translation>
    </message>
    <message>
        <source>hover_height_mm must be at least 0.5 mm above the largest liftoff and below the safe height</source>
        <translation>hover_height_mm deve ficar pelo menos 0,5 mm acima do maior liftoff e abaixo da altura segura</translation>
    </message>
    <message>
        <source>hover_feed_mm_per_min must be positive and not above max_feed_mm_per_min</source>
        <translation>hover_feed_mm_per_min deve ser positivo e não passar de max_feed_mm_per_min</translation>
    </message>
    <message>
        <source>hover_max_gap_mm must be 0-1000 mm</source>
        <translation>hover_max_gap_mm deve estar entre 0 e 1000 mm</translation>
    </message>
    <message>
        <source>max_z_mm must be at least the safe height</source>
        <translation>max_z_mm deve ser pelo menos a altura segura</translation>
    </message>
    <message>
        <source>z_step_mm must be 0.001-0.1 mm and well below the pixel pitch</source>
        <translation>z_step_mm deve estar entre 0,001 e 0,1 mm e bem abaixo do passo de pixel</translation>
    </message>
    <message>
        <source>gun_spindle_s must be 1-100000</source>
        <translation>gun_spindle_s deve estar entre 1 e 100000</translation>
    </message>
    <message>
        <source>gun_spin_up_s must be 0-10 s</source>
        <translation>gun_spin_up_s deve estar entre 0 e 10 s</translation>
    </message>
    <message>
        <source>machine profile: cartridge Z offset of ink &apos;%1&apos; must be within +-1 mm</source>
        <translation>perfil de máquina: o deslocamento Z do cartucho da tinta “%1” deve ficar dentro de ±1 mm</translation>
    </message>
    <message>
        <source>the design is empty</source>
        <translation>o desenho está vazio</translation>
    </message>
    <message>
        <source>the design needs a positive width in mm and a finite position</source>
        <translation>o desenho precisa de uma largura positiva em mm e de uma posição finita</translation>
    </message>
    <message>
        <source>the design is smaller than one needle footprint; make it larger</source>
        <translation>o desenho é menor que a marca de uma agulha; aumente-o</translation>
    </message>
    <message>
        <source>the design (%1 x %2 mm at %3, %4 mm) does not fit on the %5 x %6 mm bed; make it smaller or move it</source>
        <translation>o desenho (%1 x %2 mm em %3, %4 mm) não cabe na mesa de %5 x %6 mm; diminua-o ou mova-o</translation>
    </message>
    <message>
        <source>the functional-ink liftoff must be within the machine&apos;s %1-%2 mm</source>
        <translation>o liftoff da tinta funcional deve ficar dentro dos %1–%2 mm da máquina</translation>
    </message>
    <message>
        <source>%1: a height map needs at least a 2 x 2 grid of points</source>
        <translation>%1: um mapa de alturas precisa de pelo menos uma grade de 2 x 2 pontos</translation>
    </message>
    <message>
        <source>%1: the points are not a complete regular grid (%2 x positions, %3 y positions, %4 points)</source>
        <translation>%1: os pontos não formam uma grade regular completa (%2 posições x, %3 posições y, %4 pontos)</translation>
    </message>
    <message>
        <source>%1: x positions are not evenly spaced</source>
        <translation>%1: as posições x não estão igualmente espaçadas</translation>
    </message>
    <message>
        <source>%1: y positions are not evenly spaced</source>
        <translation>%1: as posições y não estão igualmente espaçadas</translation>
    </message>
    <message>
        <source>%1:%2: a second point at the same x, y</source>
        <translation>%1:%2: um segundo ponto nos mesmos x, y</translation>
    </message>
    <message>
        <source>%1: the surface varies by %2 mm; a height map in millimetres should vary by a few mm at most</source>
        <translation>%1: a superfície varia %2 mm; um mapa de alturas em milímetros deveria variar no máximo alguns mm</translation>
    </message>
    <message>
        <source>%1: expected columns x_mm, y_mm, z_mm</source>
        <translation>%1: esperadas as colunas x_mm, y_mm, z_mm</translation>
    </message>
    <message>
        <source>%1:%2: x, y and z must be finite millimetres (z within +-100)</source>
        <translation>%1:%2: x, y e z devem ser milímetros finitos (z dentro de ±100)</translation>
    </message>
    <message>
        <source>%1:%2: malformed probe report</source>
        <translation>%1:%2: relatório de sondagem malformado</translation>
    </message>
    <message>
        <source>%1:%2: the probe did not touch the surface there; check the probe and the grid</source>
        <translation>%1:%2: a sonda não tocou a superfície ali; verifique a sonda e a grade</translation>
    </message>
    <message>
        <source>nothing to tattoo: the liftoff maps are empty</source>
        <translation>nada a tatuar: os mapas de liftoff estão vazios</translation>
    </message>
    <message>
        <source>the design does not fit on the bed at its position; make it smaller or move it</source>
        <translation>o desenho não cabe na mesa na sua posição; diminua-o ou mova-o</translation>
    </message>
    <message>
        <source>the safe travel height above the highest surface point exceeds the Z travel (max_z_mm)</source>
        <translation>a altura segura de deslocamento acima do ponto mais alto da superfície excede o curso em Z (max_z_mm)</translation>
    </message>
    <message>
        <source>the ink order must name each ink at most once</source>
        <translation>a ordem das tintas deve citar cada tinta no máximo uma vez</translation>
    </message>
    <message>
        <source>ink %1, pixel (%2, %3): liftoff %4 mm is outside the machine&apos;s %5-%6 mm</source>
        <translation>tinta %1, pixel (%2, %3): o liftoff de %4 mm está fora dos %5–%6 mm da máquina</translation>
    </message>
    <message>
        <source>job generation cancelled</source>
        <translation>geração do trabalho cancelada</translation>
    </message>
    <message>
        <source>longer than GRBL&apos;s 80-character line buffer</source>
        <translation>mais longa que o buffer de linha de 80 caracteres do GRBL</translation>
    </message>
    <message>
        <source>a byte GRBL does not accept</source>
        <translation>um byte que o GRBL não aceita</translation>
    </message>
    <message>
        <source>a comment without &apos;)&apos;</source>
        <translation>um comentário sem “)”</translation>
    </message>
    <message>
        <source>expected a letter, found &apos;%1&apos;</source>
        <translation>esperada uma letra, encontrado “%1”</translation>
    </message>
    <message>
        <source>word %1 has no valid number</source>
        <translation>a palavra %1 não tem um número válido</translation>
    </message>
    <message>
        <source>word %1 is not used by GRBL 1.1 here</source>
        <translation>a palavra %1 não é usada aqui pelo GRBL 1.1</translation>
    </message>
    <message>
        <source>G%1 is not a GRBL 1.1 command this program may use</source>
        <translation>G%1 não é um comando do GRBL 1.1 que este programa possa usar</translation>
    </message>
    <message>
        <source>M%1 is not expected</source>
        <translation>M%1 não é esperado</translation>
    </message>
    <message>
        <source>two M words on one line</source>
        <translation>duas palavras M numa linha</translation>
    </message>
    <message>
        <source>word %1 repeated</source>
        <translation>palavra %1 repetida</translation>
    </message>
    <message>
        <source>two motion commands on one line</source>
        <translation>dois comandos de movimento numa linha</translation>
    </message>
    <message>
        <source>G-code line %1 &apos;%2&apos;: %3</source>
        <translation>linha de G-code %1 “%2”: %3</translation>
    </message>
    <message>
        <source>incremental mode is not used by Skin-Screen jobs</source>
        <translation>os trabalhos do Skin-Screen não usam o modo incremental</translation>
    </message>
    <message>
        <source>probing belongs in a probe program, not a tattoo job</source>
        <translation>a sondagem pertence a um programa de sondagem, não a um trabalho de tatuagem</translation>
    </message>
    <message>
        <source>feed above the profile&apos;s limit</source>
        <translation>avanço acima do limite do perfil</translation>
    </message>
    <message>
        <source>motion before G21 and G90</source>
        <translation>movimento antes de G21 e G90</translation>
    </message>
    <message>
        <source>M3 without a gun speed (S)</source>
        <translation>M3 sem velocidade do dermógrafo (S)</translation>
    </message>
    <message>
        <source>the first move must raise the needle (G0 Z…) alone</source>
        <translation>o primeiro movimento deve levantar a agulha (G0 Z…) sozinho</translation>
    </message>
    <message>
        <source>X outside the bed</source>
        <translation>X fora da mesa</translation>
    </message>
    <message>
        <source>Y outside the bed</source>
        <translation>Y fora da mesa</translation>
    </message>
    <message>
        <source>Z above the machine&apos;s travel</source>
        <translation>Z acima do curso da máquina</translation>
    </message>
    <message>
        <source>travel (G0) with the gun on</source>
        <translation>deslocamento (G0) com o dermógrafo ligado</translation>
    </message>
    <message>
        <source>travel below the safe height</source>
        <translation>deslocamento abaixo da altura segura</translation>
    </message>
    <message>
        <source>the needle would go below the minimum liftoff above the surface</source>
        <translation>a agulha desceria abaixo do liftoff mínimo sobre a superfície</translation>
    </message>
    <message>
        <source>with the gun on, the needle moves between the largest liftoff and the hover height</source>
        <translation>com o dermógrafo ligado, a agulha se move entre o maior liftoff e a altura de voo</translation>
    </message>
    <message>
        <source>the program ends with the gun on</source>
        <translation>o programa termina com o dermógrafo ligado</translation>
    </message>
    <message>
        <source>a feed rate must be positive</source>
        <translation>um avanço deve ser positivo</translation>
    </message>
    <message>
        <source>a dwell needs P seconds &gt;= 0</source>
        <translation>uma pausa precisa de P segundos &gt;= 0</translation>
    </message>
    <message>
        <source>motion without G0 or G1</source>
        <translation>movimento sem G0 nem G1</translation>
    </message>
    <message>
        <source>G1 without a feed rate</source>
        <translation>G1 sem avanço</translation>
    </message>
    <message>
        <source>an incremental move from an unknown position</source>
        <translation>um movimento incremental a partir de uma posição desconhecida</translation>
    </message>
    <message>
        <source>internal safety check failed for ink %1: %2 (no job written; please report this)</source>
        <translation>falhou a verificação de segurança interna da tinta %1: %2 (nenhum trabalho escrito; por favor, relate isto)</translation>
    </message>
    <message>
        <source>the design needs no ink on this skin (everything is transparent or matches the skin)</source>
        <translation>o desenho não precisa de tinta nesta pele (tudo é transparente ou igual à pele)</translation>
    </message>
    <message>
        <source>%1: not JSON (%2)</source>
        <translation>%1: não é JSON (%2)</translation>
    </message>
    <message>
        <source>%1: machine profile: a field is missing or has the wrong type (%2)</source>
        <translation>%1: perfil de máquina: um campo está faltando ou tem o tipo errado (%2)</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen machine profile (format skinscreen.machine)</source>
        <translation>%1: não é um perfil de máquina do Skin-Screen (formato skinscreen.machine)</translation>
    </message>
    <message>
        <source>the job&apos;s own machine profile %1 than the machine profile in use (&apos;%2&apos;) allows; prepare the job again for this machine</source>
        <translation>o perfil de máquina do próprio trabalho %1 do que o perfil de máquina em uso (“%2”) permite; prepare o trabalho de novo para esta máquina</translation>
    </message>
    <message>
        <source>ink %1, against the machine profile in use: %2</source>
        <translation>tinta %1, em relação ao perfil de máquina em uso: %2</translation>
    </message>
    <message>
        <source>%1: not a Skin-Screen job file</source>
        <translation>%1: não é um arquivo de trabalho do Skin-Screen</translation>
    </message>
    <message>
        <source>%1: written by a newer Skin-Screen Studio (job version %2); update the studio</source>
        <translation>%1: escrito por um Skin-Screen Studio mais novo (versão de trabalho %2); atualize o estúdio</translation>
    </message>
    <message>
        <source>%1: design: a machine grid of %2 x %3 pixels is empty or far larger than any bed</source>
        <translation>%1: desenho: uma grade de máquina de %2 x %3 pixels está vazia ou é muito maior que qualquer mesa</translation>
    </message>
    <message>
        <source>%1: surface.height_map: z must hold nx x ny values</source>
        <translation>%1: surface.height_map: z deve conter nx x ny valores</translation>
    </message>
    <message>
        <source>%1: %2.resume_points: past the end of the G-code</source>
        <translation>%1: %2.resume_points: além do fim do G-code</translation>
    </message>
    <message>
        <source>%1: %2: %3</source>
        <translation>%1: %2: %3</translation>
    </message>
    <message>
        <source>%1: the job has no inks</source>
        <translation>%1: o trabalho não tem tintas</translation>
    </message>
    <message>
        <source>%1: trace.ink &apos;%2&apos; is none of the job&apos;s inks</source>
        <translation>%1: trace.ink “%2” não é nenhuma das tintas do trabalho</translation>
    </message>
    <message>
        <source>%1: field &apos;%2&apos; is missing or has the wrong type (%3)</source>
        <translation>%1: o campo “%2” está faltando ou tem o tipo errado (%3)</translation>
    </message>
    <message>
        <source>the job&apos;s machine grid (%1 x %2) is empty or too large</source>
        <translation>a grade de máquina do trabalho (%1 x %2) está vazia ou é grande demais</translation>
    </message>
    <message>
        <source>ink %1, G-code line %2: %3</source>
        <translation>tinta %1, linha de G-code %2: %3</translation>
    </message>
    <message>
        <source>a tattooing move from an unknown position</source>
        <translation>um movimento de tatuagem a partir de uma posição desconhecida</translation>
    </message>
    <message>
        <source>the needle touches the skin on a move that does not follow a machine row</source>
        <translation>a agulha toca a pele num movimento que não segue uma linha da máquina</translation>
    </message>
    <message>
        <source>a tattooing move between the job&apos;s machine rows</source>
        <translation>um movimento de tatuagem entre as linhas de máquina do trabalho</translation>
    </message>
    <message>
        <source>ink order: the device has no ink &apos;%1&apos;</source>
        <translation>ordem das tintas: o dispositivo não tem a tinta “%1”</translation>
    </message>
    <message>
        <source>the trace&apos;s mask is not on the design&apos;s machine grid</source>
        <translation>a máscara da trilha não está na grade de máquina do desenho</translation>
    </message>
    <message>
        <source>the trace&apos;s width must be positive, its clearance and sheet resistance not negative</source>
        <translation>a largura da trilha deve ser positiva, seu afastamento e sua resistência de folha não negativos</translation>
    </message>
    <message>
        <source>the trace&apos;s ink &apos;%1&apos; is also a colour ink</source>
        <translation>a tinta “%1” da trilha também é uma tinta de cor</translation>
    </message>
    <message>
        <source>the trace&apos;s mask has no dark, opaque pixel: nothing to tattoo</source>
        <translation>a máscara da trilha não tem nenhum pixel escuro e opaco: nada a tatuar</translation>
    </message>
    <message>
        <source>job preparation cancelled</source>
        <translation>preparação do trabalho cancelada</translation>
    </message>
    <message>
        <source>cannot write TIFF files (%1)</source>
        <translation>não é possível escrever arquivos TIFF (%1)</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>não é possível escrever “%1”: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;: %2</source>
        <translation>não é possível substituir “%1”: %2</translation>
    </message>
    <message>
        <source>cannot create &apos;%1&apos;: %2</source>
        <translation>não é possível criar “%1”: %2</translation>
    </message>
    <message>
        <source>the frame&apos;s feed must be positive</source>
        <translation>o avanço do contorno deve ser positivo</translation>
    </message>
    <message>
        <source>the job tattoos nothing: there is no outline to frame</source>
        <translation>o trabalho não tatua nada: não há contorno a percorrer</translation>
    </message>
    <message>
        <source>%1:%2: %3</source>
        <translation>%1:%2: %3</translation>
    </message>
    <message>
        <source>BEGIN_DATA before any BEGIN_DATA_FORMAT: the file names no fields</source>
        <translation>BEGIN_DATA antes de qualquer BEGIN_DATA_FORMAT: o arquivo não nomeia campos</translation>
    </message>
    <message>
        <source>expected %1 values (one per field of BEGIN_DATA_FORMAT), found %2</source>
        <translation>esperados %1 valores (um por campo de BEGIN_DATA_FORMAT), encontrados %2</translation>
    </message>
    <message>
        <source>a second data block is not supported; split the file</source>
        <translation>um segundo bloco de dados não é suportado; divida o arquivo</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA_FORMAT (END_DATA_FORMAT missing)</source>
        <translation>o arquivo termina dentro de BEGIN_DATA_FORMAT (falta END_DATA_FORMAT)</translation>
    </message>
    <message>
        <source>file ends inside BEGIN_DATA (END_DATA missing): is it truncated?</source>
        <translation>o arquivo termina dentro de BEGIN_DATA (falta END_DATA): ele está truncado?</translation>
    </message>
    <message>
        <source>%1: not a CGATS file (no BEGIN_DATA_FORMAT block)</source>
        <translation>%1: não é um arquivo CGATS (sem bloco BEGIN_DATA_FORMAT)</translation>
    </message>
    <message>
        <source>%1: NUMBER_OF_SETS says %2 but the data block has %3 rows: is the file truncated?</source>
        <translation>%1: NUMBER_OF_SETS diz %2, mas o bloco de dados tem %3 linhas: o arquivo está truncado?</translation>
    </message>
    <message>
        <source>%1:%2: %3 cells, but the header has %4</source>
        <translation>%1:%2: %3 células, mas o cabeçalho tem %4</translation>
    </message>
    <message>
        <source>%1: no spectral fields found (expected e.g. SPECTRAL_NM380, nm380 or SPEC_380 in BEGIN_DATA_FORMAT); export spectral data, not Lab only</source>
        <translation>%1: nenhum campo espectral encontrado (esperado, p. ex., SPECTRAL_NM380, nm380 ou SPEC_380 em BEGIN_DATA_FORMAT); exporte dados espectrais, não só Lab</translation>
    </message>
    <message>
        <source>%1: wavelength %2 nm appears in two fields</source>
        <translation>%1: o comprimento de onda %2 nm aparece em dois campos</translation>
    </message>
    <message>
        <source>%1: the data block is empty</source>
        <translation>%1: o bloco de dados está vazio</translation>
    </message>
    <message>
        <source>%1: SPECTRAL_NORM &apos;%2&apos; is not a positive number</source>
        <translation>%1: SPECTRAL_NORM “%2” não é um número positivo</translation>
    </message>
    <message>
        <source>%1:%2: field %3: &apos;%4&apos; is not a finite number</source>
        <translation>%1:%2: campo %3: “%4” não é um número finito</translation>
    </message>
    <message>
        <source>%1: SAMPLE_ID &apos;%2&apos; appears twice; every patch needs its own id</source>
        <translation>%1: SAMPLE_ID “%2” aparece duas vezes; cada amostra precisa do seu próprio id</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5 (is the file in percent? add SPECTRAL_NORM 100)</source>
        <translation>%1: campo %2: a refletância %3 está fora de 0–1,5 (o arquivo está em porcentagem? acrescente SPECTRAL_NORM 100)</translation>
    </message>
    <message>
        <source>%1: field %2: reflectance %3 is outside 0–1.5</source>
        <translation>%1: campo %2: a refletância %3 está fora de 0–1,5</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos;: %2</source>
        <translation>não é possível ler “%1”: %2</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 bytes, more than the %3 allowed</source>
        <translation>“%1” tem %2 bytes, mais que os %3 permitidos</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: %2</source>
        <translation>não é possível abrir “%1”: %2</translation>
    </message>
    <message>
        <source>error while reading &apos;%1&apos;</source>
        <translation>erro ao ler “%1”</translation>
    </message>
    <message>
        <source>%1: the file says it is UTF-16 but is not valid UTF-16; save it again as UTF-8 text</source>
        <translation>%1: o arquivo diz ser UTF-16, mas não é UTF-16 válido; salve-o de novo como texto UTF-8</translation>
    </message>
    <message>
        <source>%1: not a text file (it holds zero bytes; UTF-16 without its byte-order mark?). Save it as UTF-8 text</source>
        <translation>%1: não é um arquivo de texto (contém bytes nulos; UTF-16 sem a marca de ordem de bytes?). Salve-o como texto UTF-8</translation>
    </message>
    <message>
        <source>%1: the text is neither UTF-8 nor Windows-1252; save it as UTF-8</source>
        <translation>%1: o texto não é UTF-8 nem Windows-1252; salve-o como UTF-8</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos; (disk full?)</source>
        <translation>erro ao escrever “%1” (disco cheio?)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a valid Photoshop file: %2. Save it again from your editor, or export a PNG or TIFF.</source>
        <translation>“%1” não é um arquivo do Photoshop válido: %2. Salve-o de novo no seu editor, ou exporte um PNG ou TIFF.</translation>
    </message>
    <message>
        <source>unknown version %1</source>
        <translation>versão desconhecida %1</translation>
    </message>
    <message>
        <source>%1 × %2 pixels in %3 channels</source>
        <translation>%1 × %2 pixels em %3 canais</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first.</source>
        <translation>“%1” tem %2 × %3 pixels (%4 megapixels), acima do limite de %5 megapixels. Reduza antes o desenho no seu editor de imagens.</translation>
    </message>
    <message>
        <source>it ends before its %1</source>
        <translation>termina antes de seu %1</translation>
    </message>
    <message>
        <source>its %1 claim %2 bytes, the file has %3 left</source>
        <translation>seu %1 ocupa %2 bytes, restam %3 no arquivo</translation>
    </message>
    <message>
        <source>cannot open &apos;%1&apos;: no such file</source>
        <translation>não é possível abrir “%1”: o arquivo não existe</translation>
    </message>
    <message>
        <source>cannot read &apos;%1&apos; as an image%2. Is the file damaged or in an unsupported format? Supported: PNG, JPEG, TIFF, PSD, EXR, SVG.</source>
        <translation>não é possível ler “%1” como imagem%2. O arquivo está danificado ou num formato não suportado? Suportados: PNG, JPEG, TIFF, PSD, EXR, SVG.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has no pixels</source>
        <translation>“%1” não tem pixels</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design down in your image editor first (the machine&apos;s 209 µm pixels need only 1435 × 952 for the whole bed).</source>
        <translation>“%1” tem %2 × %3 pixels (%4 megapixels), acima do limite de %5 megapixels. Reduza antes o desenho no seu editor de imagens (os pixels de 209 µm da máquina só precisam de 1435 × 952 para a mesa inteira).</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is a CMYK image; export the design as RGB (sRGB) and open that instead.</source>
        <translation>“%1” é uma imagem CMYK; exporte o desenho como RGB (sRGB) e abra esse.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be decoded%2; the file may be truncated or damaged.</source>
        <translation>não foi possível decodificar “%1”%2; o arquivo pode estar truncado ou danificado.</translation>
    </message>
    <message>
        <source>&apos;%1&apos; could not be read: %2</source>
        <translation>não foi possível ler “%1”: %2</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: use a .png, .tif or .tiff file name</source>
        <translation>não é possível escrever “%1”: use um nome de arquivo .png, .tif ou .tiff</translation>
    </message>
    <message>
        <source>bit depth must be 8 or 16</source>
        <translation>a profundidade de bits deve ser 8 ou 16</translation>
    </message>
    <message>
        <source>cannot write an empty image</source>
        <translation>não é possível escrever uma imagem vazia</translation>
    </message>
    <message>
        <source>expected an object</source>
        <translation>esperado um objeto</translation>
    </message>
    <message>
        <source>required field is missing</source>
        <translation>falta um campo obrigatório</translation>
    </message>
    <message>
        <source>expected a string</source>
        <translation>esperada uma cadeia de texto</translation>
    </message>
    <message>
        <source>expected a number</source>
        <translation>esperado um número</translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation>não é um número finito</translation>
    </message>
    <message>
        <source>expected an array of 36 numbers</source>
        <translation>esperada uma lista de 36 números</translation>
    </message>
    <message>
        <source>expected 36 values (380–730 nm in 10 nm steps), found %1</source>
        <translation>esperados 36 valores (380–730 nm em passos de 10 nm), encontrados %1</translation>
    </message>
    <message>
        <source>expected a number (JSON has no NaN; use a finite value)</source>
        <translation>esperado um número (o JSON não tem NaN; use um valor finito)</translation>
    </message>
    <message>
        <source>must be a finite number ≥ 0, is %1</source>
        <translation>deve ser um número finito ≥ 0, é %1</translation>
    </message>
    <message>
        <source>is %1, implausibly large</source>
        <translation>é %1, implausivelmente grande</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;, expected &apos;%2&apos;</source>
        <translation>é “%1”, esperado “%2”</translation>
    </message>
    <message>
        <source>must be a positive whole number</source>
        <translation>deve ser um número inteiro positivo</translation>
    </message>
    <message>
        <source>is %1; this build reads up to version %2. Update Skin-Screen Studio.</source>
        <translation>é %1; esta versão lê até a versão %2. Atualize o Skin-Screen Studio.</translation>
    </message>
    <message>
        <source>grid is start %1 nm, step %2 nm, count %3; the studio needs 380–730 nm in 10 nm steps (36 bands). Resample the data first (skinscreen resamples measurement files on import).</source>
        <translation>a grade começa em %1 nm, passo %2 nm, quantidade %3; o estúdio precisa de 380–730 nm em passos de 10 nm (36 bandas). Reamostre antes os dados (o skinscreen reamostra arquivos de medição ao importar).</translation>
    </message>
    <message>
        <source>a substrate must scatter: S must be &gt; 0 at every wavelength</source>
        <translation>um substrato deve espalhar: S deve ser &gt; 0 em todos os comprimentos de onda</translation>
    </message>
    <message>
        <source>%1: not valid JSON (byte %2): %3</source>
        <translation>%1: JSON inválido (byte %2): %3</translation>
    </message>
    <message>
        <source>%1: not valid JSON: %2</source>
        <translation>%1: JSON inválido: %2</translation>
    </message>
    <message>
        <source>needs 0 &lt; min &lt; max</source>
        <translation>precisa de 0 &lt; mín &lt; máx</translation>
    </message>
    <message>
        <source>expected a non-empty array of inks</source>
        <translation>esperada uma lista não vazia de tintas</translation>
    </message>
    <message>
        <source>has %1 inks; at most %2 are supported</source>
        <translation>tem %1 tintas; são suportadas no máximo %2</translation>
    </message>
    <message>
        <source>is &apos;%1&apos;; only &apos;linear-clamped&apos; is known</source>
        <translation>é “%1”; só “linear-clamped” é conhecido</translation>
    </message>
    <message>
        <source>must be negative (a deeper needle deposits more ink)</source>
        <translation>deve ser negativo (uma agulha mais funda deposita mais tinta)</translation>
    </message>
    <message>
        <source>must be in (0, 1]</source>
        <translation>deve estar em (0, 1]</translation>
    </message>
    <message>
        <source>ink id &apos;%1&apos; is used twice</source>
        <translation>o id de tinta “%1” é usado duas vezes</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has no inks; it needs at least one</source>
        <translation>o dispositivo “%1” não tem tintas; precisa de pelo menos uma</translation>
    </message>
    <message>
        <source>device &apos;%1&apos; has %2 inks; at most %3 are supported</source>
        <translation>o dispositivo “%1” tem %2 tintas; são suportadas no máximo %3</translation>
    </message>
    <message>
        <source>liftoff limits must satisfy 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</source>
        <translation>os limites de liftoff devem satisfazer 0 &lt; liftoff_min_mm &lt; liftoff_max_mm</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: slope_per_mm must be a negative number (deeper needle, more ink)</source>
        <translation>modelo de liftoff da tinta “%1”: slope_per_mm deve ser um número negativo (agulha mais funda, mais tinta)</translation>
    </message>
    <message>
        <source>ink &apos;%1&apos; liftoff model: max_concentration must be in (0, 1]</source>
        <translation>modelo de liftoff da tinta “%1”: max_concentration deve estar em (0, 1]</translation>
    </message>
    <message>
        <source>base substrate S must be positive; it is %1 at %2 nm</source>
        <translation>S do substrato base deve ser positivo; é %1 em %2 nm</translation>
    </message>
    <message>
        <source>unknown substrate &apos;%1&apos;: not a library id and no such file. Library ids: %2</source>
        <translation>substrato desconhecido “%1”: não é um id da biblioteca nem um arquivo existente. Ids da biblioteca: %2</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse grid must have 9 to 65 points per axis, not %1</source>
        <translation>a grade inversa do perfil ICC deve ter de 9 a 65 pontos por eixo, não %1</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s forward grid must have 2 to 255 points per ink, not %1</source>
        <translation>a grade direta do perfil ICC deve ter de 2 a 255 pontos por tinta, não %1</translation>
    </message>
    <message>
        <source>an ICC forward table of %1 points for %2 inks is too large (at most 4 million nodes)</source>
        <translation>uma tabela direta ICC de %1 pontos para %2 tintas é grande demais (no máximo 4 milhões de nós)</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s inverse tables are not all evaluated</source>
        <translation>nem todas as tabelas inversas do perfil ICC foram avaliadas</translation>
    </message>
    <message>
        <source>LittleCMS could not start</source>
        <translation>o LittleCMS não pôde iniciar</translation>
    </message>
    <message>
        <source>cannot build the ICC profile (%1)%2</source>
        <translation>não é possível construir o perfil ICC (%1)%2</translation>
    </message>
    <message>
        <source>no profile</source>
        <translation>nenhum perfil</translation>
    </message>
    <message>
        <source>text tags</source>
        <translation>tags de texto</translation>
    </message>
    <message>
        <source>media white</source>
        <translation>branco da mídia</translation>
    </message>
    <message>
        <source>chromatic adaptation</source>
        <translation>adaptação cromática</translation>
    </message>
    <message>
        <source>tables</source>
        <translation>tabelas</translation>
    </message>
    <message>
        <source>writing the tables</source>
        <translation>escrita das tabelas</translation>
    </message>
    <message>
        <source>colorant table</source>
        <translation>tabela de colorantes</translation>
    </message>
    <message>
        <source>profile ID</source>
        <translation>ID do perfil</translation>
    </message>
    <message>
        <source>size</source>
        <translation>tamanho</translation>
    </message>
    <message>
        <source>saving</source>
        <translation>gravação</translation>
    </message>
    <message>
        <source>the ICC profile was cancelled</source>
        <translation>o perfil ICC foi cancelado</translation>
    </message>
    <message>
        <source>LUT size must be between 2 and 129, is %1</source>
        <translation>o tamanho da LUT deve estar entre 2 e 129, é %1</translation>
    </message>
    <message>
        <source>LUT bake cancelled</source>
        <translation>cálculo da LUT cancelado</translation>
    </message>
    <message>
        <source>base64 data holds a character that is not base64</source>
        <translation>os dados base64 contêm um caractere que não é base64</translation>
    </message>
    <message>
        <source>base64 data is truncated</source>
        <translation>os dados base64 estão truncados</translation>
    </message>
    <message>
        <source>%1: larger than any project the studio writes</source>
        <translation>%1: maior que qualquer projeto que o estúdio escreve</translation>
    </message>
    <message>
        <source>not a project: the JSON is malformed or truncated (%1)</source>
        <translation>não é um projeto: o JSON está malformado ou truncado (%1)</translation>
    </message>
    <message>
        <source>not a Skin-Screen project (format skinscreen.project)</source>
        <translation>não é um projeto do Skin-Screen (formato skinscreen.project)</translation>
    </message>
    <message>
        <source>the project has no version</source>
        <translation>o projeto não tem versão</translation>
    </message>
    <message>
        <source>%1: the project was written by a newer Skin-Screen Studio (format version %2); update the studio to open it</source>
        <translation>%1: o projeto foi escrito por um Skin-Screen Studio mais novo (versão de formato %2); atualize o estúdio para abri-lo</translation>
    </message>
    <message>
        <source>version %1 is not a project version</source>
        <translation>a versão %1 não é uma versão de projeto</translation>
    </message>
    <message>
        <source>design.storage must be sample, embedded or linked</source>
        <translation>design.storage deve ser sample, embedded ou linked</translation>
    </message>
    <message>
        <source>design.sha1 is not a SHA-1 in hex</source>
        <translation>design.sha1 não é um SHA-1 em hexadecimal</translation>
    </message>
    <message>
        <source>design.data_base64: %1</source>
        <translation>design.data_base64: %1</translation>
    </message>
    <message>
        <source>the embedded design is damaged (its SHA-1 is not the one recorded)</source>
        <translation>o desenho incorporado está danificado (seu SHA-1 não é o registrado)</translation>
    </message>
    <message>
        <source>strategy &apos;%1&apos; is not one the studio knows</source>
        <translation>o estúdio não conhece a estratégia “%1”</translation>
    </message>
    <message>
        <source>colour_edits[%1]: from and to must be colours like &quot;#ffd500&quot;</source>
        <translation>colour_edits[%1]: from e to devem ser cores como &quot;#ffd500&quot;</translation>
    </message>
    <message>
        <source>coverup.old_kind must be image, job or photo</source>
        <translation>coverup.old_kind deve ser image, job ou photo</translation>
    </message>
    <message>
        <source>the embedded old tattoo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>a tatuagem antiga incorporada está danificada (seu SHA-1 não é o registrado)</translation>
    </message>
    <message>
        <source>coverup: the offset must be finite and the scale a positive number</source>
        <translation>coverup: o deslocamento deve ser finito e a escala um número positivo</translation>
    </message>
    <message>
        <source>coverup.opacity must be from 0 to 1</source>
        <translation>coverup.opacity deve ir de 0 a 1</translation>
    </message>
    <message>
        <source>a member is missing or has the wrong type (%1)</source>
        <translation>um membro está faltando ou tem o tipo errado (%1)</translation>
    </message>
    <message>
        <source>coverup.old_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>coverup.old_substrate “%1” não está nem na biblioteca nem no projeto</translation>
    </message>
    <message>
        <source>lut_size must be 33 or 65, is %1</source>
        <translation>lut_size deve ser 33 ou 65, é %1</translation>
    </message>
    <message>
        <source>placement: the width must be a positive number of mm and x, y finite</source>
        <translation>placement: a largura deve ser um número positivo de mm e x, y finitos</translation>
    </message>
    <message>
        <source>the skin &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>a pele “%1” não está nem na biblioteca nem no projeto</translation>
    </message>
    <message>
        <source>the project uses the bundled sample design</source>
        <translation>o projeto usa o desenho de exemplo incluído</translation>
    </message>
    <message>
        <source>the linked design &apos;%1&apos; is missing: it was at %2. Put it back, or open the design and save the project again</source>
        <translation>o desenho vinculado “%1” está faltando: estava em %2. Coloque-o de volta, ou abra o desenho e salve o projeto de novo</translation>
    </message>
    <message>
        <source>maxKeys must be 1-12</source>
        <translation>maxKeys deve estar entre 1 e 12</translation>
    </message>
    <message>
        <source>the number of key colours must be 1-12 (or 0: automatic)</source>
        <translation>o número de cores-chave deve estar entre 1 e 12 (ou 0: automático)</translation>
    </message>
    <message>
        <source>subdivisions must be 2-40</source>
        <translation>subdivisions deve estar entre 2 e 40</translation>
    </message>
    <message>
        <source>the design is fully transparent: there is no colour to recolour</source>
        <translation>o desenho é totalmente transparente: não há cor a recolorir</translation>
    </message>
    <message>
        <source>too many sail colours</source>
        <translation>cores de vela demais</translation>
    </message>
    <message>
        <source>no design</source>
        <translation>nenhum desenho</translation>
    </message>
    <message>
        <source>key %1 does not exist (the design has %2 key colours, 0-%3)</source>
        <translation>a cor-chave %1 não existe (o desenho tem %2 cores-chave, 0–%3)</translation>
    </message>
    <message>
        <source>one report and one drawn colour per key are needed</source>
        <translation>são necessários um relatório e uma cor desenhada por cor-chave</translation>
    </message>
    <message>
        <source>proposals must be 1-50 and the thresholds finite, non-negative ΔE00</source>
        <translation>as propostas devem ser 1–50 e os limiares ΔE00 finitos e não negativos</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is %1 ΔE00 from it (the farthest is %2): lower --t-skin</source>
        <translation>nenhuma cor que as tintas produzem nesta pele está a %1 ΔE00 dela (a mais distante, %2): reduza --t-skin</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour looks like another key of the design (under %3 ΔE00 apart): lower --t-skin or --t-old</source>
        <translation>toda cor que as tintas produzem nesta pele e que está a %1 ΔE00 dela e a %2 ΔE00 da cor antiga se parece com outra cor-chave do desenho (a menos de %3 ΔE00): reduza --t-skin ou --t-old</translation>
    </message>
    <message>
        <source>no colour the inks make on this skin is both %1 ΔE00 from it and %2 ΔE00 from the old colour: lower --t-old or --t-skin</source>
        <translation>nenhuma cor que as tintas produzem nesta pele está ao mesmo tempo a %1 ΔE00 dela e a %2 ΔE00 da cor antiga: reduza --t-old ou --t-skin</translation>
    </message>
    <message>
        <source>maxIterations must be at least 1</source>
        <translation>maxIterations deve ser pelo menos 1</translation>
    </message>
    <message>
        <source>costTolerance must be positive</source>
        <translation>costTolerance deve ser positivo</translation>
    </message>
    <message>
        <source>inkRegularisation must be a finite number ≥ 0</source>
        <translation>inkRegularisation deve ser um número finito ≥ 0</translation>
    </message>
    <message>
        <source>warmStartLevels must be at least 2</source>
        <translation>warmStartLevels deve ser pelo menos 2</translation>
    </message>
    <message>
        <source>the picked area lies outside the photo</source>
        <translation>a área escolhida fica fora da foto</translation>
    </message>
    <message>
        <source>the picked area of the photo is transparent; pick bare skin</source>
        <translation>a área escolhida da foto é transparente; escolha pele nua</translation>
    </message>
    <message>
        <source>the picked skin colour is not an sRGB colour (0-1)</source>
        <translation>a cor de pele escolhida não é uma cor sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; click a white or grey card in the photo</source>
        <translation>a referência de branco é preta; clique num cartão branco ou cinza na foto</translation>
    </message>
    <message>
        <source>the picked skin is black in the photo (under-exposed?); pick a lit area</source>
        <translation>a pele escolhida está preta na foto (subexposta?); escolha uma área iluminada</translation>
    </message>
    <message>
        <source>the white reference is not an sRGB colour (0-1)</source>
        <translation>a referência de branco não é uma cor sRGB (0–1)</translation>
    </message>
    <message>
        <source>the white reference is black; pick a white or grey card in the photo</source>
        <translation>a referência de branco é preta; escolha um cartão branco ou cinza na foto</translation>
    </message>
    <message>
        <source>the photo is empty</source>
        <translation>a foto está vazia</translation>
    </message>
    <message>
        <source>the replication was cancelled</source>
        <translation>a réplica foi cancelada</translation>
    </message>
    <message>
        <source>spectrum has %1 wavelengths but %2 values</source>
        <translation>o espectro tem %1 comprimentos de onda, mas %2 valores</translation>
    </message>
    <message>
        <source>a spectrum needs at least 2 samples, got %1</source>
        <translation>um espectro precisa de pelo menos 2 amostras, tem %1</translation>
    </message>
    <message>
        <source>spectrum sample %1 (%2 nm) is not a finite number</source>
        <translation>a amostra %1 do espectro (%2 nm) não é um número finito</translation>
    </message>
    <message>
        <source>spectrum wavelengths must increase; %1 nm follows %2 nm</source>
        <translation>os comprimentos de onda de um espectro devem crescer; %1 nm vem depois de %2 nm</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is not a finite number</source>
        <translation>%1: o valor em %2 nm não é um número finito</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, below %4</source>
        <translation>%1: o valor em %2 nm é %3, abaixo de %4</translation>
    </message>
    <message>
        <source>%1: value at %2 nm is %3, above %4</source>
        <translation>%1: o valor em %2 nm é %3, acima de %4</translation>
    </message>
    <message>
        <source>ALARM:%1 during the dry run: %2</source>
        <translation>ALARM:%1 durante o teste a seco: %2</translation>
    </message>
    <message>
        <source>the controller reset during the dry run</source>
        <translation>o controlador foi reiniciado durante o teste a seco</translation>
    </message>
    <message>
        <source>the controller did not enter check mode ($C): error:%1 %2 (it must be Idle)</source>
        <translation>o controlador não entrou no modo de verificação ($C): error:%1 %2 (ele deve estar Idle)</translation>
    </message>
    <message>
        <source>an unexpected reply during the dry run</source>
        <translation>uma resposta inesperada durante o teste a seco</translation>
    </message>
    <message>
        <source>the controller acknowledged a line that was never sent (garbage on the line, or another sender?)</source>
        <translation>o controlador confirmou uma linha que nunca foi enviada (ruído na linha ou outro emissor?)</translation>
    </message>
    <message>
        <source>GRBL refused resume line %1: error:%2 (%3)</source>
        <translation>o GRBL recusou a linha de retomada %1: error:%2 (%3)</translation>
    </message>
    <message>
        <source>GRBL refused line %1 &apos;%2&apos;: error:%3 (%4)</source>
        <translation>o GRBL recusou a linha %1 “%2”: error:%3 (%4)</translation>
    </message>
    <message>
        <source>ALARM:%1 (%2)</source>
        <translation>ALARM:%1 (%2)</translation>
    </message>
    <message>
        <source>the controller reset itself (start-up banner mid-job): power, cable or an emergency stop?</source>
        <translation>o controlador reiniciou sozinho (mensagem de partida no meio do trabalho): energia, cabo ou parada de emergência?</translation>
    </message>
    <message>
        <source>the controller reports Run but the needle has not moved for %1 s (a stalled motor or driver?)</source>
        <translation>o controlador informa Run, mas a agulha não se move há %1 s (um motor ou driver travado?)</translation>
    </message>
    <message>
        <source>the controller is in alarm</source>
        <translation>o controlador está em alarme</translation>
    </message>
    <message>
        <source>unreadable reply from the controller (&apos;%1&apos;): the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>resposta ilegível do controlador (“%1”): a linha serial está corrompida (cabo, taxa de transmissão, outro programa na porta?)</translation>
    </message>
    <message>
        <source>Eq. 4 fit, start %1 of %2</source>
        <translation>ajuste da Eq. 4, início %1 de %2</translation>
    </message>
    <message>
        <source>Eq. 4 fit done</source>
        <translation>ajuste da Eq. 4 concluído</translation>
    </message>
    <message>
        <source>cross-validation fold %1 of %2: %3</source>
        <translation>validação cruzada, partição %1 de %2: %3</translation>
    </message>
    <message>
        <source>Eq. 5: concentration per ramp patch</source>
        <translation>Eq. 5: concentração por amostra de rampa</translation>
    </message>
    <message>
        <source>calibration done</source>
        <translation>calibração concluída</translation>
    </message>
    <message>
        <source>the targets on the skin with the present inks</source>
        <translation>as cores-alvo na pele com as tintas atuais</translation>
    </message>
    <message>
        <source>every target is already reproduced within %1 ΔE00 on this skin (mean %2): a new ink has nothing to gain</source>
        <translation>toda cor-alvo já é reproduzida dentro de %1 ΔE00 nesta pele (média %2): uma tinta nova não tem nada a ganhar</translation>
    </message>
    <message>
        <source>nothing to gain</source>
        <translation>nada a ganhar</translation>
    </message>
    <message>
        <source>the gamut with the new ink</source>
        <translation>a gama com a tinta nova</translation>
    </message>
    <message>
        <source>the scattering bound S ≤ %1 is reached: lifting it may help more</source>
        <translation>o limite de espalhamento S ≤ %1 foi atingido: aumentá-lo pode ajudar mais</translation>
    </message>
    <message>
        <source>done</source>
        <translation>concluído</translation>
    </message>
    <message>
        <source>invisible: %1 ΔE00 from the bare skin (under %2)</source>
        <translation>invisível: a %1 ΔE00 da pele nua (menos de %2)</translation>
    </message>
    <message>
        <source>shifted: the skin moves it %1 ΔE00 (over %2)</source>
        <translation>deslocada: a pele a desloca %1 ΔE00 (mais de %2)</translation>
    </message>
    <message>
        <source>merges with key %1: %2 ΔE00 apart (under %3)</source>
        <translation>se confunde com a cor-chave %1: a %2 ΔE00 (menos de %3)</translation>
    </message>
    <message>
        <source>the controller did not report its %1 travel ($%2); only the machine profile limits the job</source>
        <translation>o controlador não informou seu curso em %1 ($%2); só o perfil de máquina limita o trabalho</translation>
    </message>
    <message>
        <source>the job moves %1 to %2 mm (machine position), beyond the controller&apos;s %3 mm travel ($%4); check the machine profile and the work zero</source>
        <translation>o trabalho move %1 até %2 mm (posição de máquina), além do curso de %3 mm do controlador ($%4); verifique o perfil de máquina e o zero da peça</translation>
    </message>
    <message>
        <source>the controller did not report soft limits ($20)</source>
        <translation>o controlador não informou os limites por software ($20)</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel; the studio checked the job&apos;s extent against $130-$132</source>
        <translation>os limites por software estão desligados ($20=0): o controlador não vai parar um movimento fora do seu curso; o estúdio verificou a extensão do trabalho contra $130–$132</translation>
    </message>
    <message>
        <source>the controller did not report $%1</source>
        <translation>o controlador não informou $%1</translation>
    </message>
    <message>
        <source>the junction deviation $11=%1 mm is below the %2 mm the time estimate assumed: corners are slower, the job takes longer</source>
        <translation>o desvio de junção $11=%1 mm está abaixo dos %2 mm que a estimativa de tempo supôs: as curvas são mais lentas, o trabalho demora mais</translation>
    </message>
    <message>
        <source>soft limits are off ($20=0): the controller will not stop a move outside its travel</source>
        <translation>os limites por software estão desligados ($20=0): o controlador não vai parar um movimento fora do seu curso</translation>
    </message>
    <message>
        <source>$30=%1 is below the gun&apos;s S%2: GRBL clamps the S word and the gun runs slower than calibrated</source>
        <translation>$30=%1 está abaixo do S%2 do dermógrafo: o GRBL limita a palavra S e o dermógrafo gira mais devagar que o calibrado</translation>
    </message>
    <message>
        <source>laser mode is on ($32=1): GRBL switches the spindle output (the gun) by the motion; turn it off</source>
        <translation>o modo laser está ligado ($32=1): o GRBL chaveia a saída do spindle (o dermógrafo) conforme o movimento; desligue-o</translation>
    </message>
    <message>
        <source>%1 %2=%3 steps/mm gives %4 mm steps, coarser than the %5 mm the job was planned for: positions are rounded</source>
        <translation>%1 %2=%3 passos/mm dá passos de %4 mm, mais grossos que os %5 mm para os quais o trabalho foi planejado: as posições são arredondadas</translation>
    </message>
    <message>
        <source>the %1 max rate %2=%3 mm/min is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>a velocidade máxima em %1 %2=%3 mm/min está abaixo dos %4 que a estimativa de tempo supôs: o trabalho demora mais</translation>
    </message>
    <message>
        <source>the %1 acceleration %2=%3 mm/s2 is below the %4 the time estimate assumed: the job takes longer</source>
        <translation>a aceleração em %1 %2=%3 mm/s2 está abaixo dos %4 que a estimativa de tempo supôs: o trabalho demora mais</translation>
    </message>
    <message>
        <source>the %1 travel %2=%3 mm is shorter than the profile&apos;s %4 mm: a job near the bed&apos;s far edge is refused</source>
        <translation>o curso em %1 %2=%3 mm é mais curto que os %4 mm do perfil: um trabalho perto da borda distante da mesa é recusado</translation>
    </message>
    <message>
        <source>this is not an ICC profile LittleCMS can read; the monitor stays sRGB</source>
        <translation>este não é um perfil ICC que o LittleCMS consiga ler; o monitor continua sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not an RGB profile, so it cannot describe a monitor; the monitor stays sRGB</source>
        <translation>o perfil ICC “%1” não é um perfil RGB, então não pode descrever um monitor; o monitor continua sRGB</translation>
    </message>
    <message>
        <source>the ICC profile &apos;%1&apos; is not a display profile; choose the monitor&apos;s profile (the monitor stays sRGB)</source>
        <translation>o perfil ICC “%1” não é um perfil de tela; escolha o perfil do monitor (o monitor continua sRGB)</translation>
    </message>
    <message>
        <source>LittleCMS cannot convert sRGB to the ICC profile &apos;%1&apos;; the monitor stays sRGB</source>
        <translation>o LittleCMS não consegue converter sRGB para o perfil ICC “%1”; o monitor continua sRGB</translation>
    </message>
    <message>
        <source>cannot open the OpenColorIO config &apos;%1&apos;: no such file</source>
        <translation>não é possível abrir a configuração OpenColorIO “%1”: o arquivo não existe</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has neither an sRGB colour space (named sRGB, sRGB - Texture or srgb_tx) nor the aces_interchange role, so designs cannot be brought to the studio&apos;s sRGB through it; add one of them to the config</source>
        <translation>a configuração OpenColorIO “%1” não tem nem um espaço de cor sRGB (chamado sRGB, sRGB - Texture ou srgb_tx) nem o papel aces_interchange, então não leva os desenhos ao sRGB do estúdio; acrescente um deles à configuração</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; cannot be used: %2</source>
        <translation>a configuração OpenColorIO “%1” não pode ser usada: %2</translation>
    </message>
    <message>
        <source>the OCIO environment variable is not set</source>
        <translation>a variável de ambiente OCIO não está definida</translation>
    </message>
    <message>
        <source>the built-in OpenColorIO config has no colour space &apos;%1&apos; (it has sRGB, Linear Rec.709, Display P3, ACEScg and ACES2065-1)</source>
        <translation>a configuração OpenColorIO embutida não tem o espaço de cor “%1” (ela tem sRGB, Linear Rec.709, Display P3, ACEScg e ACES2065-1)</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; has no colour space &apos;%2&apos;</source>
        <translation>a configuração OpenColorIO “%1” não tem o espaço de cor “%2”</translation>
    </message>
    <message>
        <source>OpenColorIO cannot convert &apos;%1&apos; to sRGB: %2</source>
        <translation>o OpenColorIO não consegue converter “%1” para sRGB: %2</translation>
    </message>
    <message>
        <source>there is no baked soft-proof table to export yet</source>
        <translation>ainda não há uma tabela de prova na tela calculada para exportar</translation>
    </message>
    <message>
        <source>cannot create the folder &apos;%1&apos;</source>
        <translation>não é possível criar a pasta “%1”</translation>
    </message>
    <message>
        <source>cannot make the OpenColorIO config: %1</source>
        <translation>não é possível criar a configuração OpenColorIO: %1</translation>
    </message>
    <message>
        <source>the OpenColorIO config &apos;%1&apos; does not validate: %2</source>
        <translation>a configuração OpenColorIO “%1” não passa na validação: %2</translation>
    </message>
    <message>
        <source>design.input_colour_space is empty (leave it out for automatic)</source>
        <translation>design.input_colour_space está vazio (omita-o para automático)</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is too large for an ICC profile</source>
        <translation>“%1” é grande demais para um perfil ICC</translation>
    </message>
    <message>
        <source>cannot open the monitor profile &apos;%1&apos;: %2</source>
        <translation>não é possível abrir o perfil do monitor “%1”: %2</translation>
    </message>
    <message>
        <source>the job finished at %1: its checkpoint is spent, and resuming would tattoo it again</source>
        <translation>o trabalho terminou em %1: seu ponto de retomada já foi usado, e retomá-lo tatuaria tudo de novo</translation>
    </message>
    <message>
        <source>a run from this checkpoint started at %1 and did not stop cleanly, so where the needle got to is unknown: see the job&apos;s log, and prepare what is left as a new job</source>
        <translation>uma execução a partir deste ponto de retomada começou em %1 e não parou de forma limpa, então não se sabe até onde a agulha chegou: veja o registro do trabalho e prepare o que falta como um novo trabalho</translation>
    </message>
    <message>
        <source>the checkpoint belongs to another job</source>
        <translation>o ponto de retomada pertence a outro trabalho</translation>
    </message>
    <message>
        <source>the checkpoint names ink %1, but the job has %2</source>
        <translation>o ponto de retomada indica a tinta %1, mas o trabalho tem %2</translation>
    </message>
    <message>
        <source>the checkpoint is past the end of ink %1 (%2 lines)</source>
        <translation>o ponto de retomada está além do fim da tinta %1 (%2 linhas)</translation>
    </message>
    <message>
        <source>the job stopped on another controller (%1; this one is %2): its work coordinates are not this machine&apos;s</source>
        <translation>o trabalho parou em outro controlador (%1; este é %2): suas coordenadas de trabalho não são as desta máquina</translation>
    </message>
    <message>
        <source>the ICC profile&apos;s version must be 2 or 4, not %1</source>
        <translation>a versão do perfil ICC deve ser 2 ou 4, não %1</translation>
    </message>
    <message>
        <source>every colour the inks make on this skin that is %1 ΔE00 from it and %2 ΔE00 from the old colour is greyer than C*ab %3 (%4 % of the most colourful one): lower --t-skin or --t-old</source>
        <translation>toda cor que as tintas fazem nesta pele a %1 ΔE00 dela e a %2 ΔE00 da cor antiga é mais cinza que C*ab %3 (%4 % da mais colorida): reduza --t-skin ou --t-old</translation>
    </message>
    <message>
        <source>a cover-up job tattoos the plan&apos;s added colour ink: functional inks and traces are jobs of their own</source>
        <translation>um trabalho de cobertura tatua a tinta colorida que o plano adiciona: tintas funcionais e trilhas são trabalhos à parte</translation>
    </message>
    <message>
        <source>the preview was cancelled</source>
        <translation>a pré-visualização foi cancelada</translation>
    </message>
    <message>
        <source>no writer for &apos;%1&apos;</source>
        <translation>não há gravador para “%1”</translation>
    </message>
    <message>
        <source>error while writing &apos;%1&apos;: %2</source>
        <translation>erro ao escrever “%1”: %2</translation>
    </message>
    <message>
        <source>cannot replace &apos;%1&apos;</source>
        <translation>não é possível substituir “%1”</translation>
    </message>
    <message>
        <source>Resampling to the machine grid</source>
        <translation>Reamostrando para a grade da máquina</translation>
    </message>
    <message>
        <source>Baking the separation for this skin</source>
        <translation>Calculando a separação para esta pele</translation>
    </message>
    <message>
        <source>Turning colours into liftoffs</source>
        <translation>Convertendo cores em liftoffs</translation>
    </message>
    <message>
        <source>Planning toolpaths and writing G-code</source>
        <translation>Planejando trajetórias e escrevendo o G-code</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Concluído</translation>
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
        <translation>Bytes ilegíveis do controlador: a linha serial está corrompida.</translation>
    </message>
    <message>
        <source>%1 unreadable bytes from the controller: the serial line is garbled (cable, baud rate, another program on the port?)</source>
        <translation>%1 bytes ilegíveis do controlador: a linha serial está corrompida (cabo, taxa de transmissão, outro programa na porta?)</translation>
    </message>
    <message>
        <source>No answer from the controller on %1 (attempt %2 of %3); resetting it again.</source>
        <translation>Sem resposta do controlador em %1 (tentativa %2 de %3); reiniciando-o de novo.</translation>
    </message>
    <message>
        <source>No GRBL controller answered on %1 (no start-up banner); check the port and the baud rate.</source>
        <translation>Nenhum controlador GRBL respondeu em %1 (sem mensagem de partida); verifique a porta e a taxa de transmissão.</translation>
    </message>
    <message>
        <source>The controller sent nothing for %1 s.</source>
        <translation>O controlador não enviou nada por %1 s.</translation>
    </message>
    <message>
        <source>the port was closed during the job</source>
        <translation>a porta foi fechada durante o trabalho</translation>
    </message>
    <message>
        <source>The port was closed during the job.</source>
        <translation>A porta foi fechada durante o trabalho.</translation>
    </message>
    <message>
        <source>The port was closed during the dry run.</source>
        <translation>A porta foi fechada durante o teste a seco.</translation>
    </message>
    <message>
        <source>ALARM:%1 — %2</source>
        <translation>ALARM:%1 — %2</translation>
    </message>
    <message>
        <source>The controller is locked in an alarm state: home it (Home, $H) or unlock it (Unlock, $X) before a job, after checking that nothing is in the way.</source>
        <translation>O controlador está travado em estado de alarme: leve-o à origem (Home, $H) ou desbloqueie-o (Unlock, $X) antes de um trabalho, depois de verificar que nada está no caminho.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is on ($C): it parses lines without moving.</source>
        <translation>O modo de verificação do controlador está ligado ($C): ele analisa as linhas sem se mover.</translation>
    </message>
    <message>
        <source>The controller&apos;s check mode is off: it moves again (GRBL resets itself as it leaves it).</source>
        <translation>O modo de verificação do controlador está desligado: ele volta a se mover (o GRBL se reinicia ao sair dele).</translation>
    </message>
    <message>
        <source>The controller refused %1: error:%2 — %3</source>
        <translation>O controlador recusou %1: error:%2 — %3</translation>
    </message>
    <message>
        <source>Written: %1</source>
        <translation>Gravado: %1</translation>
    </message>
    <message>
        <source>error:%1 — %2</source>
        <translation>error:%1 — %2</translation>
    </message>
    <message>
        <source>The controller reports its status every %1 s, not every %2 s as asked; positions and stall detection allow for it.</source>
        <translation>O controlador informa seu estado a cada %1 s, não a cada %2 s como pedido; as posições e a detecção de travamento levam isso em conta.</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>O trabalho não foi iniciado: %1</translation>
    </message>
    <message>
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Observação: %1</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Conecte a máquina primeiro.</translation>
    </message>
    <message>
        <source>A job is already running.</source>
        <translation>Um trabalho já está em execução.</translation>
    </message>
    <message>
        <source>No frame: %1</source>
        <translation>Sem contorno: %1</translation>
    </message>
    <message>
        <source>No air run: %1</source>
        <translation>Sem percurso no ar: %1</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle to start (unlock or home it).</source>
        <translation>A máquina está %1; ela deve estar Idle para começar (desbloqueie-a ou leve-a à origem).</translation>
    </message>
    <message>
        <source>The job was not started: the checkpoint beside it cannot be written (%1).</source>
        <translation>O trabalho não foi iniciado: o ponto de retomada ao lado dele não pode ser gravado (%1).</translation>
    </message>
    <message>
        <source>Connect to an idle machine to resume.</source>
        <translation>Conecte uma máquina Idle para retomar.</translation>
    </message>
    <message>
        <source>Not resumed: %1. Nothing was sent.</source>
        <translation>Não retomado: %1. Nada foi enviado.</translation>
    </message>
    <message>
        <source>Not resumed: the checkpoint cannot be marked as used (%1). Nothing was sent.</source>
        <translation>Não retomado: o ponto de retomada não pode ser marcado como usado (%1). Nada foi enviado.</translation>
    </message>
    <message>
        <source>Resuming %1 at line %2 of %3. Re-apply the ink if the gun was cleaned or changed. %4</source>
        <translation>Retomando %1 na linha %2 de %3. Reaplique a tinta se a máquina foi limpa ou trocada. %4</translation>
    </message>
    <message>
        <source>The machine is %1; it must be Idle for a dry run (unlock or home it).</source>
        <translation>A máquina está %1; ela deve estar Idle para um teste a seco (desbloqueie-a ou leve-a à origem).</translation>
    </message>
    <message>
        <source>ink %1, line %2 &apos;%3&apos;: error:%4 — %5</source>
        <translation>tinta %1, linha %2 “%3”: error:%4 — %5</translation>
    </message>
    <message>
        <source>Not now: a job is running or the machine is not connected.</source>
        <translation>Agora não: um trabalho está em execução ou a máquina não está conectada.</translation>
    </message>
    <message>
        <source>Not now: a job is running, settings are being written, or the machine is not connected.</source>
        <translation>Agora não: um trabalho está em andamento, configurações estão sendo gravadas ou a máquina não está conectada.</translation>
    </message>
    <message>
        <source>Not a setting: &apos;%1&apos; (expected $N=value)</source>
        <translation>Não é uma configuração: &apos;%1&apos; (esperado $N=valor)</translation>
    </message>
    <message>
        <source>stopped by the operator</source>
        <translation>parado pelo operador</translation>
    </message>
    <message>
        <source>Stopped by the operator.</source>
        <translation>Parado pelo operador.</translation>
    </message>
    <message>
        <source>Emergency stop.</source>
        <translation>Parada de emergência.</translation>
    </message>
    <message>
        <source>emergency stop</source>
        <translation>parada de emergência</translation>
    </message>
    <message>
        <source>Cannot save the checkpoint: %1</source>
        <translation>Não é possível salvar o ponto de controle: %1</translation>
    </message>
    <message>
        <source>The job finished, but its checkpoint %1 cannot be marked as spent (%2): delete it, so that nobody resumes the finished job.</source>
        <translation>O trabalho terminou, mas seu ponto de retomada %1 não pode ser marcado como usado (%2): apague-o, para que ninguém retome o trabalho terminado.</translation>
    </message>
    <message>
        <source>The serial port failed: %1</source>
        <translation>A porta serial falhou: %1</translation>
    </message>
    <message>
        <source>the embedded try-on photo is damaged (its SHA-1 is not the one recorded)</source>
        <translation>a foto de prova incorporada está danificada (seu SHA-1 não é o registrado)</translation>
    </message>
    <message>
        <source>try_on.placement.corners_px must hold four [x, y] points</source>
        <translation>try_on.placement.corners_px deve conter quatro pontos [x, y]</translation>
    </message>
    <message>
        <source>try_on.placement.bend_axis must be height or width</source>
        <translation>try_on.placement.bend_axis deve ser height ou width</translation>
    </message>
    <message>
        <source>try_on.placement.ruler needs two different ends and a positive length</source>
        <translation>try_on.placement.ruler precisa de duas pontas diferentes e um comprimento positivo</translation>
    </message>
    <message>
        <source>try_on.placement: the corners must be finite and the sizes 0 or positive</source>
        <translation>try_on.placement: os cantos devem ser finitos e os tamanhos 0 ou positivos</translation>
    </message>
    <message>
        <source>black</source>
        <translation>preto</translation>
    </message>
    <message>
        <source>white</source>
        <translation>branco</translation>
    </message>
    <message>
        <source>dark grey</source>
        <translation>cinza-escuro</translation>
    </message>
    <message>
        <source>grey</source>
        <translation>cinza</translation>
    </message>
    <message>
        <source>pink</source>
        <translation>rosa</translation>
    </message>
    <message>
        <source>dark red</source>
        <translation>vermelho-escuro</translation>
    </message>
    <message>
        <source>red</source>
        <translation>vermelho</translation>
    </message>
    <message>
        <source>brown</source>
        <translation>marrom</translation>
    </message>
    <message>
        <source>orange</source>
        <translation>laranja</translation>
    </message>
    <message>
        <source>olive</source>
        <translation>oliva</translation>
    </message>
    <message>
        <source>yellow</source>
        <translation>amarelo</translation>
    </message>
    <message>
        <source>yellow-green</source>
        <translation>verde-amarelado</translation>
    </message>
    <message>
        <source>dark green</source>
        <translation>verde-escuro</translation>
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
        <translation>azul-escuro</translation>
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
        <translation>roxo</translation>
    </message>
    <message>
        <source>magenta</source>
        <translation>magenta</translation>
    </message>
    <message>
        <source>the bend needs the design&apos;s size: draw a ruler on the photo or give the design&apos;s width in mm</source>
        <translation>a curvatura precisa do tamanho do desenho: desenhe uma régua na foto ou informe a largura do desenho em mm</translation>
    </message>
    <message>
        <source>the design wraps more than half way round the limb at a %1 mm radius; give a larger radius</source>
        <translation>com raio de %1 mm o desenho envolve mais da metade do membro; informe um raio maior</translation>
    </message>
    <message>
        <source>there is no design to try on</source>
        <translation>não há desenho para provar</translation>
    </message>
    <message>
        <source>there is no photo to try the design on</source>
        <translation>não há foto para provar o desenho</translation>
    </message>
    <message>
        <source>the try-on was cancelled</source>
        <translation>a prova foi cancelada</translation>
    </message>
    <message>
        <source>the design has no size to place</source>
        <translation>o desenho não tem tamanho para posicionar</translation>
    </message>
    <message>
        <source>a corner of the placement is not a number</source>
        <translation>um canto do posicionamento não é um número</translation>
    </message>
    <message>
        <source>the design&apos;s four corners do not make a quad (they cross, fold or lie on a line); drag them apart</source>
        <translation>os quatro cantos do desenho não formam um quadrilátero (cruzam-se, dobram-se ou estão em linha); afaste-os</translation>
    </message>
    <message>
        <source>the prediction is not the design&apos;s size</source>
        <translation>a previsão não tem o tamanho do desenho</translation>
    </message>
    <message>
        <source>the proof needs the design and its prediction</source>
        <translation>a prova precisa do desenho e da sua previsão</translation>
    </message>
    <message>
        <source>predicting the design on the skin</source>
        <translation>prevendo o desenho na pele</translation>
    </message>
    <message>
        <source>putting the tattoo on the photo</source>
        <translation>colocando a tatuagem na foto</translation>
    </message>
    <message>
        <source>estimating the machine time</source>
        <translation>estimando o tempo de máquina</translation>
    </message>
    <message>
        <source>the proof was cancelled</source>
        <translation>a prova foi cancelada</translation>
    </message>
    <message>
        <source>writing the proof</source>
        <translation>gravando a prova</translation>
    </message>
    <message>
        <source>%1.data_base64: %2</source>
        <translation>%1.data_base64: %2</translation>
    </message>
    <message>
        <source>there is no design to age</source>
        <translation>não há desenho para envelhecer</translation>
    </message>
    <message>
        <source>ageing needs the design&apos;s width on the skin in mm</source>
        <translation>o envelhecimento precisa da largura do desenho na pele em mm</translation>
    </message>
    <message>
        <source>the preview&apos;s table is for another ink set</source>
        <translation>a tabela da pré-visualização é de outro conjunto de tintas</translation>
    </message>
    <message>
        <source>the age must be from 0 to 100 years, not %1</source>
        <translation>a idade deve ser de 0 a 100 anos, não %1</translation>
    </message>
    <message>
        <source>the spread after 10 years must be from 0 to 10 mm</source>
        <translation>a difusão após 10 anos deve ser de 0 a 10 mm</translation>
    </message>
    <message>
        <source>the ageing input is for another ink set</source>
        <translation>os dados de envelhecimento são de outro conjunto de tintas</translation>
    </message>
    <message>
        <source>the ageing was cancelled</source>
        <translation>o envelhecimento foi cancelado</translation>
    </message>
    <message>
        <source>must be a positive number of years</source>
        <translation>deve ser um número positivo de anos</translation>
    </message>
    <message>
        <source>ageing.sun must be none, low or high</source>
        <translation>ageing.sun deve ser none, low ou high</translation>
    </message>
    <message>
        <source>ageing.half_life_years.%1 must be a positive number of years</source>
        <translation>ageing.half_life_years.%1 deve ser um número positivo de anos</translation>
    </message>
    <message>
        <source>ageing.years must be from 0 to 100</source>
        <translation>ageing.years deve ser de 0 a 100</translation>
    </message>
    <message>
        <source>ageing.sigma10_mm must be from 0 to 10</source>
        <translation>ageing.sigma10_mm deve ser de 0 a 10</translation>
    </message>
    <message>
        <source>the fade scale must be from 0 to 100</source>
        <translation>a escala de desbotamento deve ser de 0 a 100</translation>
    </message>
    <message>
        <source>the photo of the old tattoo is not on the design&apos;s pixels</source>
        <translation>a foto da tatuagem antiga não está nos pixels do desenho</translation>
    </message>
    <message>
        <source>the old tattoo&apos;s age must be more than 0 and at most 100 years</source>
        <translation>a idade da tatuagem antiga deve ser maior que 0 e no máximo 100 anos</translation>
    </message>
    <message>
        <source>the design has no ink to compare with the photo</source>
        <translation>o desenho não tem tinta para comparar com a foto</translation>
    </message>
    <message>
        <source>the fit was cancelled</source>
        <translation>o ajuste foi cancelado</translation>
    </message>
    <message>
        <source>ageing.fade_scale must be from 0 to 100</source>
        <translation>ageing.fade_scale deve ser de 0 a 100</translation>
    </message>
    <message>
        <source>ageing.aged_substrate &apos;%1&apos; is neither in the library nor in the project</source>
        <translation>ageing.aged_substrate &apos;%1&apos; não está na biblioteca nem no projeto</translation>
    </message>
    <message>
        <source>there is no image to write</source>
        <translation>não há imagem para gravar</translation>
    </message>
    <message>
        <source>the image was not written: cancelled</source>
        <translation>a imagem não foi gravada: cancelado</translation>
    </message>
    <message>
        <source>the ink maps were not written: cancelled</source>
        <translation>os mapas de tinta não foram gravados: cancelado</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingPanel</name>
    <message>
        <source>How many years after healing</source>
        <translation>Quantos anos depois da cicatrização</translation>
    </message>
    <message>
        <source>no sun</source>
        <translation>sem sol</translation>
    </message>
    <message>
        <source>some sun</source>
        <translation>algum sol</translation>
    </message>
    <message>
        <source>much sun</source>
        <translation>muito sol</translation>
    </message>
    <message>
        <source>The sun fades inks faster: 1, 1.5 or 3 times as fast (assumptions; see the user guide)</source>
        <translation>O sol desbota as tintas mais rápido: 1, 1,5 ou 3 vezes mais (suposições; veja o guia do usuário)</translation>
    </message>
    <message>
        <source>Model &amp;Settings…</source>
        <translation>&amp;Configurações do modelo…</translation>
    </message>
    <message>
        <source>The spread after 10 years, spreading and fading, and each ink&apos;s half-life</source>
        <translation>A difusão após 10 anos, difusão e desbotamento, e a meia-vida de cada tinta</translation>
    </message>
    <message>
        <source>Lines thinner and gaps narrower than the spread keeps at this age</source>
        <translation>Linhas mais finas e espaços mais estreitos do que a difusão mantém nesta idade</translation>
    </message>
    <message>
        <source>Age:</source>
        <translation>Idade:</translation>
    </message>
    <message>
        <source>Sun:</source>
        <translation>Sol:</translation>
    </message>
    <message>
        <source>Details at risk:</source>
        <translation>Detalhes em risco:</translation>
    </message>
    <message>
        <source>line of %1, %2 mm wide (at %3, %4 mm)</source>
        <translation>linha de %1, %2 mm de largura (em %3, %4 mm)</translation>
    </message>
    <message>
        <source>gap of %1 mm (at %2, %3 mm)</source>
        <translation>espaço de %1 mm (em %2, %3 mm)</translation>
    </message>
    <message>
        <source>In %1 years the ink has spread by σ %2 mm; %3 details at risk.</source>
        <translation>Em %1 anos a tinta se difundiu σ %2 mm; %3 detalhes em risco.</translation>
    </message>
    <message>
        <source>Change Sun Exposure</source>
        <translation>Alterar a exposição ao sol</translation>
    </message>
    <message>
        <source>Change Age</source>
        <translation>Alterar a idade</translation>
    </message>
    <message>
        <source>%1 years</source>
        <translation>%1 anos</translation>
    </message>
    <message>
        <source>Ageing Model</source>
        <translation>Modelo de envelhecimento</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>How far the ink has spread after 10 years (σ of a Gaussian; 0.4 mm by default, after I. Eames 2011)</source>
        <translation>Quanto a tinta se difundiu após 10 anos (σ de uma gaussiana; 0,4 mm por padrão, segundo I. Eames 2011)</translation>
    </message>
    <message>
        <source>Spreading</source>
        <translation>Difusão</translation>
    </message>
    <message>
        <source>Fading</source>
        <translation>Desbotamento</translation>
    </message>
    <message>
        <source>Spread after 10 years:</source>
        <translation>Difusão após 10 anos:</translation>
    </message>
    <message>
        <source> years</source>
        <translation> anos</translation>
    </message>
    <message>
        <source>Out of the sun; the device file&apos;s value or an assumption from the ink&apos;s colour until you set one</source>
        <translation>Sem sol; o valor do arquivo do dispositivo ou uma suposição pela cor da tinta até você definir um</translation>
    </message>
    <message>
        <source>Half-life of %1:</source>
        <translation>Meia-vida de %1:</translation>
    </message>
    <message>
        <source>Change Ageing Model</source>
        <translation>Alterar o modelo de envelhecimento</translation>
    </message>
    <message>
        <source>&amp;Fit to an Old Tattoo…</source>
        <translation>&amp;Ajustar a uma tatuagem antiga…</translation>
    </message>
    <message>
        <source>The spread and the fading fitted to a photo of one of the client&apos;s healed tattoos of known age, and its design</source>
        <translation>A difusão e o desbotamento ajustados a uma foto de uma tatuagem cicatrizada do cliente de idade conhecida e ao seu desenho</translation>
    </message>
    <message>
        <source>Fit Ageing to an Old Tattoo</source>
        <translation>Ajustar o envelhecimento a uma tatuagem antiga</translation>
    </message>
    <message>
        <source>Fitted to the old tattoo: spread %1 mm after 10 years, fading ×%2 (mean %3 ΔE00 from the photo; %4 with the defaults).</source>
        <translation>Ajustado à tatuagem antiga: difusão %1 mm após 10 anos, desbotamento ×%2 (média %3 ΔE00 da foto; %4 com os padrões).</translation>
    </message>
    <message>
        <source>The Old Tattoo&apos;s Design</source>
        <translation>O desenho da tatuagem antiga</translation>
    </message>
    <message>
        <source>A Photo of the Old Tattoo Healed, Framed as Its Design</source>
        <translation>Uma foto da tatuagem antiga cicatrizada, enquadrada como seu desenho</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Fit to an Old Tattoo</source>
        <translation>Ajustar a uma tatuagem antiga</translation>
    </message>
    <message>
        <source>How many years old is that tattoo?</source>
        <translation>Quantos anos tem essa tatuagem?</translation>
    </message>
    <message>
        <source>The preview is not ready yet; fit when it shows.</source>
        <translation>A pré-visualização ainda não está pronta; ajuste quando ela aparecer.</translation>
    </message>
    <message>
        <source>Fitting the ageing to the old tattoo…</source>
        <translation>Ajustando o envelhecimento à tatuagem antiga…</translation>
    </message>
    <message>
        <source>unchanged</source>
        <translation>inalterada</translation>
    </message>
    <message>
        <source>The skin at that age, if it will change (a tan, a lighter skin); the ink is coloured on it</source>
        <translation>A pele nessa idade, se for mudar (bronzeado, pele mais clara); a tinta é colorida sobre ela</translation>
    </message>
    <message>
        <source>Skin then:</source>
        <translation>Pele então:</translation>
    </message>
    <message>
        <source>Change the Skin in Later Years</source>
        <translation>Alterar a pele nos anos seguintes</translation>
    </message>
    <message>
        <source>The skin &apos;%1&apos; is not in the library.</source>
        <translation>A pele &apos;%1&apos; não está na biblioteca.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::AgeingView</name>
    <message>
        <source>Left: the tattoo healed. Right: the same in the years the Ageing panel says, with the details at risk marked.</source>
        <translation>Esquerda: a tatuagem cicatrizada. Direita: a mesma após os anos que o painel Envelhecimento indica, com os detalhes em risco marcados.</translation>
    </message>
    <message>
        <source>The aged tattoo is being computed…</source>
        <translation>A tatuagem envelhecida está sendo calculada…</translation>
    </message>
    <message>
        <source>Healed</source>
        <translation>Cicatrizada</translation>
    </message>
    <message>
        <source>In %1 years: details at risk: %2</source>
        <translation>Em %1 anos: detalhes em risco: %2</translation>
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
        <translation>Falha no salvamento automático: %1</translation>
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
        <translation>Cartela de calibração</translation>
    </message>
    <message>
        <source>Choose what to calibrate, save the target, tattoo it and measure every patch.</source>
        <translation>Escolha o que calibrar, salve a cartela, tatue-a e meça cada amostra.</translation>
    </message>
    <message>
        <source>The machine and its inks (primaries target, plus the liftoff ramps)</source>
        <translation>A máquina e suas tintas (cartela de primárias, mais as rampas de liftoff)</translation>
    </message>
    <message>
        <source>A new skin sheet, with the current inks (skin set: five patches)</source>
        <translation>Uma nova folha de pele, com as tintas atuais (conjunto de pele: cinco amostras)</translation>
    </message>
    <message>
        <source>Save Target Files…</source>
        <translation>Salvar arquivos da cartela…</translation>
    </message>
    <message>
        <source>Folder for the Target Files</source>
        <translation>Pasta para os arquivos da cartela</translation>
    </message>
    <message>
        <source>Cannot save the target</source>
        <translation>Não é possível salvar a cartela</translation>
    </message>
    <message>
        <source>Import measurements</source>
        <translation>Importar medições</translation>
    </message>
    <message>
        <source>CGATS (i1Profiler, ArgyllCMS .ti3) or CSV, any wavelength grid; patches are matched by SAMPLE_ID.</source>
        <translation>CGATS (i1Profiler, ArgyllCMS .ti3) ou CSV, qualquer grade de comprimentos de onda; as amostras são pareadas pelo SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Primaries:</source>
        <translation>Primárias:</translation>
    </message>
    <message>
        <source>Ramps (optional):</source>
        <translation>Rampas (opcional):</translation>
    </message>
    <message>
        <source>Skin set:</source>
        <translation>Conjunto de pele:</translation>
    </message>
    <message>
        <source>not loaded</source>
        <translation>não carregado</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>Procurar…</translation>
    </message>
    <message>
        <source>Open Measurements</source>
        <translation>Abrir medições</translation>
    </message>
    <message>
        <source>Measurements (*.txt *.cgats *.ti3 *.csv *.tsv);;All files (*)</source>
        <translation>Medições (*.txt *.cgats *.ti3 *.csv *.tsv);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot import the measurements</source>
        <translation>Não é possível importar as medições</translation>
    </message>
    <message>
        <source>Use Virtual Lab Measurements</source>
        <translation>Usar medições do laboratório virtual</translation>
    </message>
    <message>
        <source>Simulate tattooing and measuring the target with the virtual lab&apos;s machine (realistic noise)</source>
        <translation>Simular a tatuagem e a medição da cartela com a máquina do laboratório virtual (ruído realista)</translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>Ajustar</translation>
    </message>
    <message>
        <source>Kubelka–Munk fit with Ceres (method Eq. 4–6); the current device stays untouched until you save.</source>
        <translation>Ajuste de Kubelka-Munk com o Ceres (método Eq. 4–6); o dispositivo atual fica intocado até você salvar.</translation>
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
        <translation>Amostra</translation>
    </message>
    <message>
        <source>Contents</source>
        <translation>Conteúdo</translation>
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
        <translation>L*a*b* previsto</translation>
    </message>
    <message>
        <source>Measured | Predicted</source>
        <translation>Medido | Previsto</translation>
    </message>
    <message>
        <source>ΔE00 Histogram</source>
        <translation>Histograma de ΔE00</translation>
    </message>
    <message>
        <source>ΔE00 Table</source>
        <translation>Tabela de ΔE00</translation>
    </message>
    <message>
        <source>K and S Spectra</source>
        <translation>Espectros K e S</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Salvar</translation>
    </message>
    <message>
        <source>e.g. client-0412</source>
        <translation>p. ex. cliente-0412</translation>
    </message>
    <message>
        <source>Use it in the studio now</source>
        <translation>Usar agora no estúdio</translation>
    </message>
    <message>
        <source>Save to File…</source>
        <translation>Salvar em arquivo…</translation>
    </message>
    <message>
        <source>Save Calibration</source>
        <translation>Salvar calibração</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Cannot save</source>
        <translation>Não é possível salvar</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nome:</translation>
    </message>
    <message>
        <source>Skin id:</source>
        <translation>Id da pele:</translation>
    </message>
    <message>
        <source>My machine</source>
        <translation>Minha máquina</translation>
    </message>
    <message>
        <source>New skin</source>
        <translation>Pele nova</translation>
    </message>
    <message>
        <source>Primaries: %1 patches of 6 mm (each ink at 25/50/75/100 % coverage, combined up to 100 %). Ramps: %2 patches, each ink alone from 0.5 to 2.4 mm. Save the target files, tattoo both targets on the white sheet, measure every patch keeping its SAMPLE_ID.</source>
        <translation>Primárias: %1 amostras de 6 mm (cada tinta com 25/50/75/100 % de cobertura, combinadas até 100 %). Rampas: %2 amostras, cada tinta sozinha de 0,5 a 2,4 mm. Salve os arquivos da cartela, tatue as duas cartelas na folha branca e meça cada amostra mantendo seu SAMPLE_ID.</translation>
    </message>
    <message>
        <source>Skin set: the bare sheet and each ink at its strongest level (%1 patches). Tattoo it on the new skin sheet and measure every patch.</source>
        <translation>Conjunto de pele: a folha nua e cada tinta no seu nível mais forte (%1 amostras). Tatue-o na nova folha de pele e meça cada amostra.</translation>
    </message>
    <message>
        <source>%1 (%2 patches)</source>
        <translation>%1 (%2 amostras)</translation>
    </message>
    <message>
        <source>Not imported: %1</source>
        <translation>Não importado: %1</translation>
    </message>
    <message>
        <source>Imported %1.</source>
        <translation>%1 importado.</translation>
    </message>
    <message>
        <source>virtual lab</source>
        <translation>laboratório virtual</translation>
    </message>
    <message>
        <source>virtual lab, Monk 5 sheet</source>
        <translation>laboratório virtual, folha Monk 5</translation>
    </message>
    <message>
        <source>Virtual-lab measurements with realistic noise.</source>
        <translation>Medições do laboratório virtual com ruído realista.</translation>
    </message>
    <message>
        <source>Fitting…</source>
        <translation>Ajustando…</translation>
    </message>
    <message>
        <source>Done: mean %1, max %2 ΔE00. Continue to review the fit.</source>
        <translation>Concluído: média %1, máx. %2 ΔE00. Continue para revisar o ajuste.</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>sem resultado</translation>
    </message>
    <message>
        <source>The fit did not succeed: %1</source>
        <translation>O ajuste não deu certo: %1</translation>
    </message>
    <message>
        <source>Fit: mean %1, std %2, max %3 ΔE00 over %4 patches.</source>
        <translation>Ajuste: média %1, desvio %2, máx. %3 ΔE00 em %4 amostras.</translation>
    </message>
    <message>
        <source>%1-fold cross-validation: mean %2, std %3, max %4 ΔE00 (the paper reports 2.6 / 1.1 / 5.2).</source>
        <translation>Validação cruzada com %1 partições: média %2, desvio %3, máx. %4 ΔE00 (o artigo relata 2,6 / 1,1 / 5,2).</translation>
    </message>
    <message>
        <source>Skin fit: mean %1, std %2, max %3 ΔE00 over the five patches (the paper reports 0.84 / 0.64 / 2.22).</source>
        <translation>Ajuste da pele: média %1, desvio %2, máx. %3 ΔE00 nas cinco amostras (o artigo relata 0,84 / 0,64 / 2,22).</translation>
    </message>
    <message>
        <source>cannot write &apos;%1&apos;: %2</source>
        <translation>não é possível escrever “%1”: %2</translation>
    </message>
    <message>
        <source>primaries</source>
        <translation>primárias</translation>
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
        <translation>Desenho</translation>
    </message>
    <message>
        <source>Predicted on skin (healed)</source>
        <translation>Previsão na pele (cicatrizada)</translation>
    </message>
    <message>
        <source>Design (click or press T to see the prediction)</source>
        <translation>Desenho (clique ou pressione T para ver a previsão)</translation>
    </message>
    <message>
        <source>Predicted (click or press T to see the design)</source>
        <translation>Previsão (clique ou pressione T para ver o desenho)</translation>
    </message>
    <message>
        <source>Out of gamut: hatched colours cannot show on this skin</source>
        <translation>Fora da gama: as cores hachuradas não aparecem nesta pele</translation>
    </message>
    <message>
        <source>ΔE00 intended vs predicted: blue 0, green 2, yellow 5, red ≥ 10</source>
        <translation>ΔE00 pretendido versus previsto: azul 0, verde 2, amarelo 5, vermelho ≥ 10</translation>
    </message>
    <message>
        <source>Design | prediction (drag the divider)</source>
        <translation>Desenho | previsão (arraste o divisor)</translation>
    </message>
    <message>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <source>in</source>
        <translation>pol</translation>
    </message>
    <message>
        <source>No cover-up: load the old tattoo in the Cover-up panel</source>
        <translation>Sem cobertura: carregue a tatuagem antiga no painel Cobertura</translation>
    </message>
    <message>
        <source>Old tattoo on the skin</source>
        <translation>Tatuagem antiga na pele</translation>
    </message>
    <message>
        <source>New design over it, as planned (Eq. 10)</source>
        <translation>Novo desenho por cima, como planejado (Eq. 10)</translation>
    </message>
    <message>
        <source>As planned (Eq. 10)</source>
        <translation>Como planejado (Eq. 10)</translation>
    </message>
    <message>
        <source>By the rule of thumb</source>
        <translation>Pela regra prática</translation>
    </message>
    <message>
        <source>Old tattoo under the new design: drag to align it (opacity and scale in the Cover-up panel)</source>
        <translation>Tatuagem antiga sob o novo desenho: arraste para alinhá-la (opacidade e escala no painel Cobertura)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ControllerSettingsView</name>
    <message>
        <source>Setting</source>
        <translation>Configuração</translation>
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
        <translation>Observação</translation>
    </message>
    <message>
        <source>Read Settings Again ($$)</source>
        <translation>Ler as configurações de novo ($$)</translation>
    </message>
    <message>
        <source>at least %1</source>
        <translation>pelo menos %1</translation>
    </message>
    <message>
        <source>not reported</source>
        <translation>não informado</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>agrees</source>
        <translation>confere</translation>
    </message>
    <message>
        <source>Write the Profile&apos;s Values…</source>
        <translation>Gravar os valores do perfil…</translation>
    </message>
    <message>
        <source>Sets soft limits, laser mode, the gun&apos;s range, junction deviation, rates and accelerations to what the machine profile and the time estimates assume. Steps per mm and travel are the machine&apos;s own and are never written.</source>
        <translation>Ajusta os limites por software, o modo laser, a faixa da máquina, o desvio nas junções, as velocidades e as acelerações ao que o perfil da máquina e as estimativas de tempo supõem. Passos por mm e curso são da própria máquina e nunca são gravados.</translation>
    </message>
    <message>
        <source>$%1 %2: %3 → %4</source>
        <translation>$%1 %2: %3 → %4</translation>
    </message>
    <message>
        <source>Write these settings into the controller (its EEPROM)?</source>
        <translation>Gravar estas configurações no controlador (na EEPROM dele)?</translation>
    </message>
    <message>
        <source>Soft limits need homing ($22=1) on the controller; without it GRBL refuses $20=1 and says so.</source>
        <translation>Os limites por software exigem o homing ($22=1) no controlador; sem ele o GRBL recusa $20=1 e avisa.</translation>
    </message>
    <message>
        <source>Write Controller Settings</source>
        <translation>Gravar configurações do controlador</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::CoverupController</name>
    <message>
        <source>Reading the old tattoo</source>
        <translation>Lendo a tatuagem antiga</translation>
    </message>
    <message>
        <source>Reading the old job&apos;s G-code</source>
        <translation>Lendo o G-code do trabalho antigo</translation>
    </message>
    <message>
        <source>Separating the old ink</source>
        <translation>Separando a tinta antiga</translation>
    </message>
    <message>
        <source>Planning the new ink over the old (Eq. 10)</source>
        <translation>Planejando a tinta nova sobre a antiga (Eq. 10)</translation>
    </message>
    <message>
        <source>Drawing the results</source>
        <translation>Desenhando os resultados</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Concluído</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Carregar tatuagem antiga</translation>
    </message>
    <message>
        <source>Align Old Tattoo</source>
        <translation>Alinhar tatuagem antiga</translation>
    </message>
    <message>
        <source>Set Old Tattoo&apos;s Skin</source>
        <translation>Definir a pele da tatuagem antiga</translation>
    </message>
    <message>
        <source>Old Tattoo Is a Photo</source>
        <translation>A tatuagem antiga é uma foto</translation>
    </message>
    <message>
        <source>Old Tattoo Is Its Design</source>
        <translation>A tatuagem antiga é o seu desenho</translation>
    </message>
    <message>
        <source>Remove Old Tattoo</source>
        <translation>Remover tatuagem antiga</translation>
    </message>
    <message>
        <source>Planning the cover-up was cancelled.</source>
        <translation>O planejamento da cobertura foi cancelado.</translation>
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
        <translation>Carregar tatuagem antiga…</translation>
    </message>
    <message>
        <source>The tattoo to cover: an image of its design, a job file of this studio, or a photo of it healed on the skin</source>
        <translation>A tatuagem a cobrir: uma imagem do seu desenho, um arquivo de trabalho deste estúdio ou uma foto dela cicatrizada na pele</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Remover</translation>
    </message>
    <message>
        <source>No cover-up: the design is tattooed on bare skin</source>
        <translation>Sem cobertura: o desenho é tatuado em pele nua</translation>
    </message>
    <message>
        <source>No old tattoo: load one to plan a cover-up.</source>
        <translation>Sem tatuagem antiga: carregue uma para planejar uma cobertura.</translation>
    </message>
    <message>
        <source>The old design (as it was tattooed)</source>
        <translation>O desenho antigo (como foi tatuado)</translation>
    </message>
    <message>
        <source>A photo of the healed tattoo</source>
        <translation>Uma foto da tatuagem cicatrizada</translation>
    </message>
    <message>
        <source>A job file of this studio</source>
        <translation>Um arquivo de trabalho deste estúdio</translation>
    </message>
    <message>
        <source>The old image is:</source>
        <translation>A imagem antiga é:</translation>
    </message>
    <message>
        <source>The skin the old tattoo&apos;s separation was planned on (for an old design or job)</source>
        <translation>A pele sobre a qual a separação da tatuagem antiga foi planejada (para um desenho ou trabalho antigo)</translation>
    </message>
    <message>
        <source>Old tattoo planned on:</source>
        <translation>Tatuagem antiga planejada sobre:</translation>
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
        <translation>Deslocamento (x, y):</translation>
    </message>
    <message>
        <source>Scale:</source>
        <translation>Escala:</translation>
    </message>
    <message>
        <source>How strongly the new design is drawn over the old tattoo, to align them</source>
        <translation>Com que intensidade o desenho novo é desenhado sobre a tatuagem antiga, para alinhá-los</translation>
    </message>
    <message>
        <source>New design over old:</source>
        <translation>Desenho novo sobre o antigo:</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Old on skin (new design over it)</source>
        <translation>Antiga na pele (desenho novo por cima)</translation>
    </message>
    <message>
        <source>New, as planned</source>
        <translation>Nova, conforme o plano</translation>
    </message>
    <message>
        <source>New, by the rule of thumb</source>
        <translation>Nova, pela regra prática</translation>
    </message>
    <message>
        <source>Old</source>
        <translation>Antiga</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nova</translation>
    </message>
    <message>
        <source>Pixels</source>
        <translation>Pixels</translation>
    </message>
    <message>
        <source>Plan ΔE00</source>
        <translation>ΔE00 do plano</translation>
    </message>
    <message>
        <source>Rule ΔE00</source>
        <translation>ΔE00 da regra</translation>
    </message>
    <message>
        <source>Note</source>
        <translation>Observação</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planejando…</translation>
    </message>
    <message>
        <source>Planning… %p%</source>
        <translation>Planejando… %p %</translation>
    </message>
    <message>
        <source>The client&apos;s skin</source>
        <translation>A pele do cliente</translation>
    </message>
    <message>
        <source>Load Old Tattoo</source>
        <translation>Carregar tatuagem antiga</translation>
    </message>
    <message>
        <source>Old tattoos: designs, photos and jobs (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</source>
        <translation>Tatuagens antigas: desenhos, fotos e trabalhos (*.png *.jpg *.jpeg *.tif *.tiff *.psd *.svg *.webp *.json);;</translation>
    </message>
    <message>
        <source>;;Tattoo jobs (*.json)</source>
        <translation>;;Trabalhos de tatuagem (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the old tattoo</source>
        <translation>Não é possível carregar a tatuagem antiga</translation>
    </message>
    <message>
        <source>%1

Choose an image of the old design, a photo of it healed, or a job file of this studio.</source>
        <translation>%1

Escolha uma imagem do desenho antigo, uma foto dele cicatrizado ou um arquivo de trabalho deste estúdio.</translation>
    </message>
    <message>
        <source>job</source>
        <translation>trabalho</translation>
    </message>
    <message>
        <source>photo</source>
        <translation>foto</translation>
    </message>
    <message>
        <source>design</source>
        <translation>desenho</translation>
    </message>
    <message>
        <source>Old tattoo: %1 (%2)</source>
        <translation>Tatuagem antiga: %1 (%2)</translation>
    </message>
    <message>
        <source>Planned</source>
        <translation>Planejado</translation>
    </message>
    <message>
        <source>Plan (Eq. 10): mean %1 ΔE00 (max %2) · rule of thumb: mean %3 (max %4) · %5 of %6 pixels cannot be reached (&gt; 5 ΔE00)</source>
        <translation>Plano (Eq. 10): média %1 ΔE00 (máx. %2) · regra prática: média %3 (máx. %4) · %5 de %6 pixels não podem ser alcançados (&gt; 5 ΔE00)</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>Aviso: %1</translation>
    </message>
    <message>
        <source>bare skin</source>
        <translation>pele nua</translation>
    </message>
    <message>
        <source>cannot be reached over the old ink</source>
        <translation>não alcançável sobre a tinta antiga</translation>
    </message>
    <message>
        <source>no ink needed</source>
        <translation>nenhuma tinta necessária</translation>
    </message>
    <message>
        <source>ΔE00 of the plan (red ≥ 10)</source>
        <translation>ΔE00 do plano (vermelho ≥ 10)</translation>
    </message>
    <message>
        <source>Show on Canvas</source>
        <translation>Mostrar na tela</translation>
    </message>
    <message>
        <source>The old tattoo under the new design on the main canvas: drag it there to align it; View ▸ View Mode has the plan and the rule of thumb too</source>
        <translation>A tatuagem antiga sob o novo desenho na tela principal: arraste-a ali para alinhá-la; Exibir ▸ Modo de exibição também mostra o plano e a regra prática</translation>
    </message>
    <message>
        <source>The old ink: %1 pixels come out more than 5 ΔE00 worse than the same colours on bare skin; %2 of the unreachable pixels cannot be reached on bare skin either (this skin&apos;s own gamut)</source>
        <translation>A tinta antiga: %1 pixels ficam mais de 5 ΔE00 piores que as mesmas cores na pele nua; %2 dos pixels inalcançáveis também não são alcançados na pele nua (a gama da própria pele)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DesignColourButton</name>
    <message>
        <source>sRGB (untagged)</source>
        <translation>sRGB (sem perfil)</translation>
    </message>
    <message>
        <source>%1 (embedded profile)</source>
        <translation>%1 (perfil incorporado)</translation>
    </message>
    <message>
        <source>Linear Rec.709 (float data)</source>
        <translation>Linear Rec.709 (dados em ponto flutuante)</translation>
    </message>
    <message>
        <source>%1 (OpenColorIO)</source>
        <translation>%1 (OpenColorIO)</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. Click to choose its input colour space (OpenColorIO).</source>
        <translation>As cores do desenho são lidas como %1 e convertidas para o sRGB do estúdio. Clique para escolher o espaço de cor de entrada (OpenColorIO).</translation>
    </message>
    <message>
        <source>The design&apos;s colours are read as %1 and converted to the studio&apos;s sRGB. The input colour space can be chosen for float and 16-bit designs (EXR, TIFF).</source>
        <translation>As cores do desenho são lidas como %1 e convertidas para o sRGB do estúdio. O espaço de cor de entrada pode ser escolhido em desenhos de ponto flutuante e 16 bits (EXR, TIFF).</translation>
    </message>
    <message>
        <source>As the File Says</source>
        <translation>Como o arquivo indica</translation>
    </message>
    <message>
        <source>Built-in OCIO config</source>
        <translation>Configuração OCIO embutida</translation>
    </message>
    <message>
        <source>OCIO config %1</source>
        <translation>Configuração OCIO %1</translation>
    </message>
    <message>
        <source>Cannot read the design that way</source>
        <translation>Não é possível ler o desenho assim</translation>
    </message>
    <message>
        <source>Open OCIO Config…</source>
        <translation>Abrir configuração OCIO…</translation>
    </message>
    <message>
        <source>Use the Built-in Config</source>
        <translation>Usar a configuração embutida</translation>
    </message>
    <message>
        <source>Use $OCIO (%1)</source>
        <translation>Usar $OCIO (%1)</translation>
    </message>
    <message>
        <source>Cannot use the OCIO config</source>
        <translation>Não é possível usar a configuração OCIO</translation>
    </message>
    <message>
        <source>Open OCIO Config</source>
        <translation>Abrir configuração OCIO</translation>
    </message>
    <message>
        <source>OpenColorIO configs (*.ocio)</source>
        <translation>Configurações OpenColorIO (*.ocio)</translation>
    </message>
    <message>
        <source>The sample design is sRGB.</source>
        <translation>O desenho de exemplo é sRGB.</translation>
    </message>
    <message>
        <source>The OCIO config has no colour space &apos;%1&apos;.</source>
        <translation>A configuração OCIO não tem o espaço de cor “%1”.</translation>
    </message>
    <message>
        <source>Read the Design as Its File Says</source>
        <translation>Ler o desenho como o arquivo indica</translation>
    </message>
    <message>
        <source>Read the Design as %1</source>
        <translation>Ler o desenho como %1</translation>
    </message>
    <message>
        <source>Reading the design as %1…</source>
        <translation>Lendo o desenho como %1…</translation>
    </message>
    <message>
        <source>its file says</source>
        <translation>o arquivo indica</translation>
    </message>
    <message>
        <source>The design changed meanwhile; it was not read again.</source>
        <translation>O desenho mudou nesse meio-tempo; não foi lido de novo.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::DocumentManager</name>
    <message>
        <source>Skin-Screen projects (*.skinscreen)</source>
        <translation>Projetos do Skin-Screen (*.skinscreen)</translation>
    </message>
    <message>
        <source>Cannot open design</source>
        <translation>Não é possível abrir o desenho</translation>
    </message>
    <message>
        <source>Cannot read &apos;%1&apos;: %2</source>
        <translation>Não é possível ler “%1”: %2</translation>
    </message>
    <message>
        <source>Opened %1 (%2).</source>
        <translation>%1 aberto (%2).</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation>Não é possível abrir o projeto</translation>
    </message>
    <message>
        <source>Opened project %1.</source>
        <translation>Projeto %1 aberto.</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Salvar projeto</translation>
    </message>
    <message>
        <source>Cannot save the project</source>
        <translation>Não é possível salvar o projeto</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 salvo.</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Alterações não salvas</translation>
    </message>
    <message>
        <source>The project &apos;%1&apos; has unsaved changes. Save them first?</source>
        <translation>O projeto “%1” tem alterações não salvas. Salvá-las primeiro?</translation>
    </message>
    <message>
        <source>Recover unsaved work</source>
        <translation>Recuperar trabalho não salvo</translation>
    </message>
    <message>
        <source>Skin-Screen Studio did not close properly. Recover the unsaved work on &apos;%1&apos; (autosaved %2)?</source>
        <translation>O Skin-Screen Studio não foi fechado corretamente. Recuperar o trabalho não salvo em “%1” (salvo automaticamente %2)?</translation>
    </message>
    <message>
        <source>Cannot recover</source>
        <translation>Não é possível recuperar</translation>
    </message>
    <message>
        <source>Recovered the unsaved work on %1.</source>
        <translation>O trabalho não salvo em %1 foi recuperado.</translation>
    </message>
    <message>
        <source>Cannot load skin</source>
        <translation>Não é possível carregar a pele</translation>
    </message>
    <message>
        <source>Cannot import the spectrum</source>
        <translation>Não é possível importar o espectro</translation>
    </message>
    <message>
        <source>&apos;%1&apos; has %2 samples; there is no sample %3.</source>
        <translation>“%1” tem %2 amostras; não existe a amostra %3.</translation>
    </message>
    <message>
        <source>Sample &apos;%1&apos; of &apos;%2&apos; is not a skin reflectance (a value at %3 nm is %4).</source>
        <translation>A amostra “%1” de “%2” não é uma refletância de pele (um valor em %3 nm é %4).</translation>
    </message>
    <message>
        <source>Nothing to export</source>
        <translation>Nada a exportar</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Aguarde até a pré-visualização ser calculada.</translation>
    </message>
    <message>
        <source>Export Soft-Proof LUT</source>
        <translation>Exportar LUT de prova na tela</translation>
    </message>
    <message>
        <source>3D LUT (*.cube)</source>
        <translation>LUT 3D (*.cube)</translation>
    </message>
    <message>
        <source>Cannot export</source>
        <translation>Não é possível exportar</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportado</translation>
    </message>
    <message>
        <source>Export Preview</source>
        <translation>Exportar pré-visualização</translation>
    </message>
    <message>
        <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
        <translation>PNG (*.png);;TIFF (*.tif *.tiff)</translation>
    </message>
    <message>
        <source>Exported %1 ink maps and their legend to %2</source>
        <translation>%1 mapas de tinta e sua legenda exportados para %2</translation>
    </message>
    <message>
        <source>No colour of the design has been changed (Recolour panel).</source>
        <translation>Nenhuma cor do desenho foi alterada (painel Recolorir).</translation>
    </message>
    <message>
        <source>Wait until the recoloured design has been rendered.</source>
        <translation>Aguarde até o desenho recolorido ser renderizado.</translation>
    </message>
    <message>
        <source>Export Recoloured Design</source>
        <translation>Exportar desenho recolorido</translation>
    </message>
    <message>
        <source>-recoloured.png</source>
        <translation>-recolorido.png</translation>
    </message>
    <message>
        <source>An ICC profile is being built already.</source>
        <translation>Já há um perfil ICC sendo construído.</translation>
    </message>
    <message>
        <source>Export ICC Profile</source>
        <translation>Exportar perfil ICC</translation>
    </message>
    <message>
        <source>Building the ICC profile for %1…</source>
        <translation>Construindo o perfil ICC para %1…</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>ICC profile cancelled; nothing was written.</source>
        <translation>Perfil ICC cancelado; nada foi escrito.</translation>
    </message>
    <message>
        <source>Exported %1: open it in your editor&apos;s Proof Setup (absolute colorimetric shows the skin).</source>
        <translation>%1 exportado: abra-o na configuração de prova do seu editor (colorimétrico absoluto mostra a pele).</translation>
    </message>
    <message>
        <source>Exported %1. The inks reach colours lighter than this skin, so its media white is the skin made as light as the lightest of them.</source>
        <translation>%1 exportado. As tintas alcançam cores mais claras que esta pele, então seu branco da mídia é a pele clareada até a mais clara delas.</translation>
    </message>
    <message>
        <source>Export OCIO Config (choose or make a folder)</source>
        <translation>Exportar configuração OCIO (escolha ou crie uma pasta)</translation>
    </message>
    <message>
        <source>Exported the OCIO config %1 (view &apos;%2&apos;)</source>
        <translation>Configuração OCIO %1 exportada (visualização “%2”)</translation>
    </message>
    <message>
        <source>Opened with a warning</source>
        <translation>Aberto com um aviso</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Abrindo %1…</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open design stays.</source>
        <translation>A abertura de %1 foi cancelada; o desenho aberto continua.</translation>
    </message>
    <message>
        <source>Opening %1 was cancelled; the open project stays.</source>
        <translation>A abertura de %1 foi cancelada; o projeto aberto continua.</translation>
    </message>
    <message>
        <source>The design could not be read.</source>
        <translation>Não foi possível ler o desenho.</translation>
    </message>
    <message>
        <source>New project on the sample design.</source>
        <translation>Novo projeto com o desenho de exemplo.</translation>
    </message>
    <message>
        <source>ICC profiles, version 4.3 (*.icc *.icm)</source>
        <translation>Perfis ICC, versão 4.3 (*.icc *.icm)</translation>
    </message>
    <message>
        <source>ICC profiles, version 2.4, for ArgyllCMS and older tools (*.icc *.icm)</source>
        <translation>Perfis ICC, versão 2.4, para ArgyllCMS e ferramentas mais antigas (*.icc *.icm)</translation>
    </message>
    <message>
        <source>Still reading or writing another file; try again when it is done.</source>
        <translation>Outro arquivo ainda está sendo lido ou gravado; tente de novo quando terminar.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Exportando %1…</translation>
    </message>
    <message>
        <source>Exporting %1 was cancelled.</source>
        <translation>A exportação de %1 foi cancelada.</translation>
    </message>
    <message>
        <source>Exporting the ink maps…</source>
        <translation>Exportando os mapas de tinta…</translation>
    </message>
    <message>
        <source>Exporting the ink maps was cancelled.</source>
        <translation>A exportação dos mapas de tinta foi cancelada.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::FabricationDialog</name>
    <message>
        <source>Prepare Tattoo</source>
        <translation>Preparar tatuagem</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>light to dark</source>
        <translation>do claro ao escuro</translation>
    </message>
    <message>
        <source>Ink ids in tattooing order, comma separated, e.g. Y,M,C,K</source>
        <translation>Ids de tinta na ordem de tatuagem, separados por vírgulas, p. ex. Y,M,C,K</translation>
    </message>
    <message>
        <source>Flat surface assumed (no height map)</source>
        <translation>Superfície plana presumida (sem mapa de alturas)</translation>
    </message>
    <message>
        <source>Load Height Map…</source>
        <translation>Carregar mapa de alturas…</translation>
    </message>
    <message>
        <source>Load Height Map</source>
        <translation>Carregar mapa de alturas</translation>
    </message>
    <message>
        <source>Height maps (*.csv *.txt *.log);;All files (*)</source>
        <translation>Mapas de alturas (*.csv *.txt *.log);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot load the height map</source>
        <translation>Não é possível carregar o mapa de alturas</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Largura:</translation>
    </message>
    <message>
        <source>Left edge on the bed:</source>
        <translation>Borda esquerda na mesa:</translation>
    </message>
    <message>
        <source>Top edge on the bed:</source>
        <translation>Borda superior na mesa:</translation>
    </message>
    <message>
        <source>Ink order:</source>
        <translation>Ordem das tintas:</translation>
    </message>
    <message>
        <source>Surface:</source>
        <translation>Superfície:</translation>
    </message>
    <message>
        <source>&amp;Prepare Job</source>
        <translation>&amp;Preparar trabalho</translation>
    </message>
    <message>
        <source>&amp;Save Job…</source>
        <translation>&amp;Salvar trabalho…</translation>
    </message>
    <message>
        <source>&amp;Export G-code…</source>
        <translation>&amp;Exportar G-code…</translation>
    </message>
    <message>
        <source>Save Tattoo Job</source>
        <translation>Salvar trabalho de tatuagem</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.job.json *.json)</source>
        <translation>Trabalhos de tatuagem (*.job.json *.json)</translation>
    </message>
    <message>
        <source>Cannot save the job</source>
        <translation>Não é possível salvar o trabalho</translation>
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
        <translation>Não é possível exportar o G-code</translation>
    </message>
    <message>
        <source>Height map %1: %2 x %3 points, %4 to %5 mm</source>
        <translation>Mapa de alturas %1: %2 x %3 pontos, de %4 a %5 mm</translation>
    </message>
    <message>
        <source>%1 x %2 mm. Press Prepare Job to plan the toolpaths and see the time.</source>
        <translation>%1 x %2 mm. Pressione Preparar trabalho para planejar as trajetórias e ver o tempo.</translation>
    </message>
    <message>
        <source>Preparing…</source>
        <translation>Preparando…</translation>
    </message>
    <message>
        <source>All inks</source>
        <translation>Todas as tintas</translation>
    </message>
    <message>
        <source>Not prepared: %1</source>
        <translation>Não preparado: %1</translation>
    </message>
    <message>
        <source>&lt;b&gt;Estimated time: %1&lt;/b&gt; (machine time; add the pauses to apply and clean each ink).&lt;br&gt;%2 x %3 machine pixels, %4 x %5 mm at (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</source>
        <translation>&lt;b&gt;Tempo estimado: %1&lt;/b&gt; (tempo de máquina; acrescente as pausas para aplicar e limpar cada tinta).&lt;br&gt;%2 x %3 pixels de máquina, %4 x %5 mm em (%6, %7) mm.&lt;br&gt;%8.&lt;br&gt;</translation>
    </message>
    <message>
        <source>G-code: %1 kB (%2 bytes per inked pixel).</source>
        <translation>G-code: %1 kB (%2 bytes por pixel com tinta).</translation>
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
        <translation>Quanto a agulha de cada cartucho é mais longa que a calibrada (mm)</translation>
    </message>
    <message>
        <source>Functional ink: tattoo the dark parts of the design with one ink at one liftoff</source>
        <translation>Tinta funcional: tatuar as partes escuras do desenho com uma tinta num único liftoff</translation>
    </message>
    <message>
        <source>Load Machine Profile…</source>
        <translation>Carregar perfil de máquina…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Carregar perfil de máquina</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Perfis de máquina (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Não é possível carregar o perfil de máquina</translation>
    </message>
    <message>
        <source>Pixel pitch:</source>
        <translation>Passo de pixel:</translation>
    </message>
    <message>
        <source>Line spacing:</source>
        <translation>Espaçamento de linhas:</translation>
    </message>
    <message>
        <source>Speed:</source>
        <translation>Velocidade:</translation>
    </message>
    <message>
        <source>Cartridge offsets:</source>
        <translation>Deslocamentos dos cartuchos:</translation>
    </message>
    <message>
        <source>Functional ink / liftoff:</source>
        <translation>Tinta funcional / liftoff:</translation>
    </message>
    <message>
        <source>Prepare Tattoo: Cover-up</source>
        <translation>Preparar tatuagem: cobertura</translation>
    </message>
    <message>
        <source>Placing the added ink on the machine grid</source>
        <translation>Posicionando a tinta acrescentada na grade da máquina</translation>
    </message>
    <message>
        <source>&lt;b&gt;Cover-up:&lt;/b&gt; only the ink added over the old tattoo (pixels that need none are skipped).&lt;br&gt;</source>
        <translation>&lt;b&gt;Cobertura:&lt;/b&gt; só a tinta acrescentada sobre a tatuagem antiga (os pixels que não precisam de nenhuma são pulados).&lt;br&gt;</translation>
    </message>
    <message>
        <source>Tattooing %1 · onto and off the skin (Z) %2 · hovering %3 · travel and spin-up %4; the needle&apos;s own time %5 (×%6).&lt;br&gt;</source>
        <translation>Tatuagem %1 · entrar e sair da pele (Z) %2 · voo %3 · deslocamento e partida %4; o tempo próprio da agulha %5 (×%6).&lt;br&gt;</translation>
    </message>
    <message>
        <source>%1. %2: %3 pixels, %4 (tattooing %5, Z %6, hovering %7)&lt;br&gt;</source>
        <translation>%1. %2: %3 pixels, %4 (tatuagem %5, Z %6, voo %7)&lt;br&gt;</translation>
    </message>
    <message>
        <source>No trace</source>
        <translation>Sem trilha</translation>
    </message>
    <message>
        <source>Load Trace…</source>
        <translation>Carregar trilha…</translation>
    </message>
    <message>
        <source>An SVG path or a mask image drawn on the design&apos;s canvas: a conductive ink at one liftoff, in its own pass</source>
        <translation>Um caminho SVG ou uma imagem de máscara desenhados na tela do desenho: uma tinta condutora num único liftoff, na sua própria passada</translation>
    </message>
    <message>
        <source>No Trace</source>
        <translation>Sem trilha</translation>
    </message>
    <message>
        <source> Ω/□</source>
        <translation> Ω/□</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconhecida</translation>
    </message>
    <message>
        <source>The cured conductive ink&apos;s sheet resistance: the trace&apos;s resistance is estimated from it</source>
        <translation>A resistência de folha da tinta condutora curada: a resistência da trilha é estimada a partir dela</translation>
    </message>
    <message>
        <source>No colour ink within this distance of the trace</source>
        <translation>Nenhuma tinta de cor a menos desta distância da trilha</translation>
    </message>
    <message>
        <source>Trace:</source>
        <translation>Trilha:</translation>
    </message>
    <message>
        <source>Trace ink / liftoff:</source>
        <translation>Tinta / liftoff da trilha:</translation>
    </message>
    <message>
        <source>Trace width:</source>
        <translation>Largura da trilha:</translation>
    </message>
    <message>
        <source>Sheet resistance:</source>
        <translation>Resistência de folha:</translation>
    </message>
    <message>
        <source>Colour clearance:</source>
        <translation>Afastamento das cores:</translation>
    </message>
    <message>
        <source>Load Trace</source>
        <translation>Carregar trilha</translation>
    </message>
    <message>
        <source>Cannot load the trace</source>
        <translation>Não é possível carregar a trilha</translation>
    </message>
    <message>
        <source>&lt;b&gt;Trace&lt;/b&gt; (ink %1 at %2 mm): about %3 mm long, %4 mm wide, %5 squares</source>
        <translation>&lt;b&gt;Trilha&lt;/b&gt; (tinta %1 a %2 mm): cerca de %3 mm de comprimento, %4 mm de largura, %5 quadrados</translation>
    </message>
    <message>
        <source>: about %1 Ω at %2 Ω/□.&lt;br&gt;</source>
        <translation>: cerca de %1 Ω a %2 Ω/□.&lt;br&gt;</translation>
    </message>
    <message>
        <source> (enter the ink&apos;s sheet resistance for an estimate of its resistance).&lt;br&gt;</source>
        <translation> (informe a resistência de folha da tinta para uma estimativa da sua resistência).&lt;br&gt;</translation>
    </message>
    <message>
        <source>× %1 mm high</source>
        <translation>× %1 mm de altura</translation>
    </message>
    <message>
        <source>Toolpath</source>
        <translation>Trajetória</translation>
    </message>
    <message>
        <source>Liftoff Maps</source>
        <translation>Mapas de liftoff</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Concluído</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 on the connected controller&lt;/b&gt; (its rates and accelerations, $110-$122); the profile says %2.&lt;br&gt;</source>
        <translation>&lt;b&gt;Cerca de %1 no controlador conectado&lt;/b&gt; (suas velocidades e acelerações, $110-$122); o perfil diz %2.&lt;br&gt;</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::GamutPanel</name>
    <message>
        <source>White sheet</source>
        <translation>Folha branca</translation>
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
        <translation>Não é possível escrever o registro do trabalho %1: %2</translation>
    </message>
    <message>
        <source>Cannot open %1: %2</source>
        <translation>Não é possível abrir %1: %2</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::InkLabDialog</name>
    <message>
        <source>Ink Lab — a new ink for %1</source>
        <translation>Laboratório de tintas — uma tinta nova para %1</translation>
    </message>
    <message>
        <source>Designs the K and S spectra of one more ink that, beside the %1 inks, brings the target colours closest on this skin (Eq. 11), and shows how far the gamut grows.</source>
        <translation>Projeta os espectros K e S de mais uma tinta que, ao lado das %1 tintas, aproxima ao máximo as cores-alvo nesta pele (Eq. 11), e mostra quanto a gama cresce.</translation>
    </message>
    <message>
        <source>The design&apos;s colours this skin misses</source>
        <translation>As cores do desenho que esta pele não alcança</translation>
    </message>
    <message>
        <source>The 24 ColorChecker colours</source>
        <translation>As 24 cores do ColorChecker</translation>
    </message>
    <message>
        <source>CIELAB values from a file…</source>
        <translation>Valores CIELAB de um arquivo…</translation>
    </message>
    <message>
        <source>Targets:</source>
        <translation>Alvos:</translation>
    </message>
    <message>
        <source>Bound the new ink&apos;s scattering (S ≤ 0.1, as inkjet inks)</source>
        <translation>Limitar o espalhamento da tinta nova (S ≤ 0,1, como tintas de jato de tinta)</translation>
    </message>
    <message>
        <source>Design the Ink</source>
        <translation>Projetar a tinta</translation>
    </message>
    <message>
        <source>Use This Device</source>
        <translation>Usar este dispositivo</translation>
    </message>
    <message>
        <source>Save Device…</source>
        <translation>Salvar dispositivo…</translation>
    </message>
    <message>
        <source>Save K and S…</source>
        <translation>Salvar K e S…</translation>
    </message>
    <message>
        <source>CIELAB Targets</source>
        <translation>Alvos CIELAB</translation>
    </message>
    <message>
        <source>Text files (*.txt *.csv);;All files (*)</source>
        <translation>Arquivos de texto (*.txt *.csv);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot read the targets</source>
        <translation>Não é possível ler os alvos</translation>
    </message>
    <message>
        <source>CIELAB values from %1 (%2)</source>
        <translation>Valores CIELAB de %1 (%2)</translation>
    </message>
    <message>
        <source>Choose a file of CIELAB values first.</source>
        <translation>Escolha primeiro um arquivo de valores CIELAB.</translation>
    </message>
    <message>
        <source>There is no design; choose the ColorChecker colours or a file.</source>
        <translation>Não há desenho; escolha as cores do ColorChecker ou um arquivo.</translation>
    </message>
    <message>
        <source>Designing…</source>
        <translation>Projetando…</translation>
    </message>
    <message>
        <source>finding the design&apos;s colours this skin misses</source>
        <translation>procurando as cores do desenho que esta pele não alcança</translation>
    </message>
    <message>
        <source>Every colour of the design shows on this skin (within 5 ΔE00): a new ink has nothing to gain.</source>
        <translation>Todas as cores do desenho aparecem nesta pele (dentro de 5 ΔE00): uma tinta nova não tem nada a ganhar.</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>Cancelando…</translation>
    </message>
    <message>
        <source>Cancelled; nothing was changed.</source>
        <translation>Cancelado; nada foi alterado.</translation>
    </message>
    <message>
        <source>&lt;b&gt;%1 targets&lt;/b&gt;: ΔE00 mean %2 → %3, max %4 → %5&lt;br&gt;Gamut on this skin: volume %6 → %7 ΔE³, sRGB inside %8 % → %9 %, L* %10–%11 → %12–%13</source>
        <translation>&lt;b&gt;%1 alvos&lt;/b&gt;: ΔE00 média %2 → %3, máx. %4 → %5&lt;br&gt;Gama nesta pele: volume %6 → %7 ΔE³, sRGB dentro %8 % → %9 %, L* %10–%11 → %12–%13</translation>
    </message>
    <message>
        <source>&lt;b&gt;Nothing to gain&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Nada a ganhar&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <source>&lt;br&gt;The new ink&apos;s liftoff model is assumed: once it exists, measure a ramp (Tools ▸ Calibrate).</source>
        <translation>&lt;br&gt;O modelo de liftoff da tinta nova é presumido: assim que ela existir, meça uma rampa (Ferramentas ▸ Calibrar).</translation>
    </message>
    <message>
        <source>%1 inks</source>
        <translation>%1 tintas</translation>
    </message>
    <message>
        <source>with the new ink</source>
        <translation>com a tinta nova</translation>
    </message>
    <message>
        <source>Save Device</source>
        <translation>Salvar dispositivo</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Dispositivos (*.json)</translation>
    </message>
    <message>
        <source>Cannot save the device</source>
        <translation>Não é possível salvar o dispositivo</translation>
    </message>
    <message>
        <source>Save K and S</source>
        <translation>Salvar K e S</translation>
    </message>
    <message>
        <source>CGATS (*.txt *.cgats)</source>
        <translation>CGATS (*.txt *.cgats)</translation>
    </message>
    <message>
        <source>Cannot save the spectra</source>
        <translation>Não é possível salvar os espectros</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MachineConsole</name>
    <message>
        <source>Filter (text in the line)</source>
        <translation>Filtro (texto na linha)</translation>
    </message>
    <message>
        <source>Sent</source>
        <translation>Enviado</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>Recebido</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>Observações</translation>
    </message>
    <message>
        <source>A command for the controller, e.g. $$, $#, $G, G0 Z10</source>
        <translation>Um comando para o controlador, p. ex. $$, $#, $G, G0 Z10</translation>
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
        <translation>Conecte e aguarde o fim do trabalho para enviar um comando à mão.</translation>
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
        <translation>Atualizar a lista de portas</translation>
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
        <translation>Velocidade de movimento manual:</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>Origem</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>Desbloquear</translation>
    </message>
    <message>
        <source>Set Work Zero</source>
        <translation>Definir zero da peça</translation>
    </message>
    <message>
        <source>Make the needle&apos;s current position X0 Y0 Z0 (touch the skin surface first)</source>
        <translation>Tornar a posição atual da agulha X0 Y0 Z0 (toque a superfície da pele primeiro)</translation>
    </message>
    <message>
        <source>No job: prepare one (Tools ▸ Prepare Tattoo Job) or load a job file.</source>
        <translation>Sem trabalho: prepare um (Ferramentas ▸ Preparar trabalho de tatuagem) ou carregue um arquivo de trabalho.</translation>
    </message>
    <message>
        <source>Load Job…</source>
        <translation>Carregar trabalho…</translation>
    </message>
    <message>
        <source>Tattoo…</source>
        <translation>Tatuar…</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Retomar</translation>
    </message>
    <message>
        <source>STOP</source>
        <translation>PARAR</translation>
    </message>
    <message>
        <source>Hold, reset and raise the needle (Esc: emergency stop, reset at once)</source>
        <translation>Pausar, reiniciar e levantar a agulha (Esc: parada de emergência, reinicia na hora)</translation>
    </message>
    <message>
        <source>Load Tattoo Job</source>
        <translation>Carregar trabalho de tatuagem</translation>
    </message>
    <message>
        <source>Tattoo jobs (*.json)</source>
        <translation>Trabalhos de tatuagem (*.json)</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Não é possível carregar o trabalho</translation>
    </message>
    <message>
        <source>Disconnect</source>
        <translation>Desconectar</translation>
    </message>
    <message>
        <source>Connected: GRBL %1, %2-byte receive buffer.</source>
        <translation>Conectado: GRBL %1, buffer de recepção de %2 bytes.</translation>
    </message>
    <message>
        <source>Ink %1: %2 of %3 lines, %4 elapsed, about %5 left</source>
        <translation>Tinta %1: %2 de %3 linhas, %4 decorridos, faltam cerca de %5</translation>
    </message>
    <message>
        <source>Job finished.</source>
        <translation>Trabalho concluído.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Conectando a %1…</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, about %3)</source>
        <translation>Trabalho: %1 (%2 tintas, cerca de %3)</translation>
    </message>
    <message>
        <source>No job.</source>
        <translation>Sem trabalho.</translation>
    </message>
    <message>
        <source>Tattoo</source>
        <translation>Tatuar</translation>
    </message>
    <message>
        <source>Prepare a job first (Tools ▸ Prepare Tattoo Job) or load one.</source>
        <translation>Prepare primeiro um trabalho (Ferramentas ▸ Preparar trabalho de tatuagem) ou carregue um.</translation>
    </message>
    <message>
        <source>Connect to the machine first.</source>
        <translation>Conecte a máquina primeiro.</translation>
    </message>
    <message>
        <source>The checkpoint %1 cannot be read.</source>
        <translation>O ponto de controle %1 não pode ser lido.</translation>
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
        <translation>O trabalho parou: %1
O dermógrafo está desligado e a agulha levantada.</translation>
    </message>
    <message>
        <source>
A checkpoint was saved; fix the cause, then press Resume to continue where it stopped.</source>
        <translation>
Um ponto de controle foi salvo; corrija a causa e pressione Retomar para continuar de onde parou.</translation>
    </message>
    <message>
        <source>
Up to %1 mm of the path may be left untattooed near the stop (touch it up).</source>
        <translation>
Até %1 mm do percurso perto da parada podem ter ficado sem tatuar (retoque-os).</translation>
    </message>
    <message>
        <source>Job stopped</source>
        <translation>Trabalho parado</translation>
    </message>
    <message>
        <source>Feed Hold</source>
        <translation>Pausar avanço</translation>
    </message>
    <message>
        <source>Resume Feed</source>
        <translation>Retomar avanço</translation>
    </message>
    <message>
        <source>Job not started</source>
        <translation>Trabalho não iniciado</translation>
    </message>
    <message>
        <source>Active inputs: %1</source>
        <translation>Entradas ativas: %1</translation>
    </message>
    <message>
        <source>&lt;b style=&apos;color:#c62828&apos;&gt;This job will not run:&lt;/b&gt; %1&lt;br&gt;</source>
        <translation>&lt;b style=&apos;color:#c62828&apos;&gt;Este trabalho não vai rodar:&lt;/b&gt; %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: not connected; its settings are checked when the job starts.&lt;br&gt;</source>
        <translation>Controlador: não conectado; suas configurações são verificadas quando o trabalho começa.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller: its travel, rates and accelerations ($$) fit the job.&lt;br&gt;</source>
        <translation>Controlador: seu curso, velocidades e acelerações ($$) servem para o trabalho.&lt;br&gt;</translation>
    </message>
    <message>
        <source>Controller notes (timing): %1&lt;br&gt;</source>
        <translation>Observações do controlador (temporização): %1&lt;br&gt;</translation>
    </message>
    <message>
        <source>The job was not started: %1</source>
        <translation>O trabalho não foi iniciado: %1</translation>
    </message>
    <message>
        <source>Machine time by what it does: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4; %5 operator pauses (not in the time)&lt;br&gt;</source>
        <translation>Tempo de máquina por atividade: tatuagem %1, entrar e sair da pele %2, voo %3, deslocamento e partida %4; %5 pausas do operador (fora do tempo)&lt;br&gt;</translation>
    </message>
    <message>
        <source>&lt;b&gt;Pre-flight&lt;/b&gt;&lt;br&gt;</source>
        <translation>&lt;b&gt;Verificação prévia&lt;/b&gt;&lt;br&gt;</translation>
    </message>
    <message>
        <source>Design on the bed: X %1–%2 mm, Y %3–%4 mm (bed %5 × %6 mm)&lt;br&gt;Ink order: %7&lt;br&gt;Estimated machine time: %8 (plus applying and cleaning each ink)&lt;br&gt;Surface: %9&lt;br&gt;Liftoff %10–%11 mm, safe height %12 mm, speed %13 mm/s&lt;br&gt;&lt;br&gt;Is work zero set on the skin surface, the skin fixed, and the first ink applied?</source>
        <translation>Desenho na mesa: X %1–%2 mm, Y %3–%4 mm (mesa %5 × %6 mm)&lt;br&gt;Ordem das tintas: %7&lt;br&gt;Tempo de máquina estimado: %8 (mais aplicar e limpar cada tinta)&lt;br&gt;Superfície: %9&lt;br&gt;Liftoff %10–%11 mm, altura segura %12 mm, velocidade %13 mm/s&lt;br&gt;&lt;br&gt;O zero da peça está na superfície da pele, a pele fixada e a primeira tinta aplicada?</translation>
    </message>
    <message>
        <source>Frame</source>
        <translation>Contorno</translation>
    </message>
    <message>
        <source>Trace the outline of where the job tattoos at the safe height, gun off</source>
        <translation>Percorrer o contorno do que o trabalho tatua na altura segura, dermógrafo desligado</translation>
    </message>
    <message>
        <source>Bounding box</source>
        <translation>Retângulo envolvente</translation>
    </message>
    <message>
        <source>Convex hull</source>
        <translation>Envoltória convexa</translation>
    </message>
    <message>
        <source>Air Run</source>
        <translation>Percurso no ar</translation>
    </message>
    <message>
        <source>Run the whole job at the safe height with the gun off: the route and its time</source>
        <translation>Rodar o trabalho inteiro na altura segura com o dermógrafo desligado: o percurso e o seu tempo</translation>
    </message>
    <message>
        <source>Dry Run ($C)</source>
        <translation>Teste a seco ($C)</translation>
    </message>
    <message>
        <source>Stream the job in GRBL&apos;s check mode: the controller parses every line, nothing moves</source>
        <translation>Enviar o trabalho no modo de verificação do GRBL: o controlador analisa cada linha, nada se move</translation>
    </message>
    <message>
        <source>Gun speed override (GRBL&apos;s spindle override)</source>
        <translation>Ajuste de velocidade do dermógrafo (override do spindle do GRBL)</translation>
    </message>
    <message>
        <source>Feed override (GRBL&apos;s feed override)</source>
        <translation>Ajuste de avanço (override de avanço do GRBL)</translation>
    </message>
    <message>
        <source>Messages</source>
        <translation>Mensagens</translation>
    </message>
    <message>
        <source>Console</source>
        <translation>Console</translation>
    </message>
    <message>
        <source>Controller Settings</source>
        <translation>Configurações do controlador</translation>
    </message>
    <message>
        <source>Left: tattooing %1, onto and off the skin %2, hovering %3, travel and spin-up %4</source>
        <translation>Restante: tatuagem %1, entrar e sair da pele %2, voo %3, deslocamento e partida %4</translation>
    </message>
    <message>
        <source>Overrides: feed %1 %, gun %2 %.</source>
        <translation>Ajustes: avanço %1 %, dermógrafo %2 %.</translation>
    </message>
    <message>
        <source>The dry run stopped after %1 lines: %2</source>
        <translation>O teste a seco parou depois de %1 linhas: %2</translation>
    </message>
    <message>
        <source>Dry run: the controller accepted all %1 lines in check mode.</source>
        <translation>Teste a seco: o controlador aceitou todas as %1 linhas no modo de verificação.</translation>
    </message>
    <message>
        <source>Dry run: the controller refused %1 of %2 lines:
%3</source>
        <translation>Teste a seco: o controlador recusou %1 de %2 linhas:
%3</translation>
    </message>
    <message>
        <source>Dry Run</source>
        <translation>Teste a seco</translation>
    </message>
    <message>
        <source>Frame traced.</source>
        <translation>Contorno percorrido.</translation>
    </message>
    <message>
        <source>Air run finished.</source>
        <translation>Percurso no ar concluído.</translation>
    </message>
    <message>
        <source>%1 (%2: tattooing %3, onto and off the skin %4, hovering %5)</source>
        <translation>%1 (%2: tatuagem %3, entrar e sair da pele %4, voo %5)</translation>
    </message>
    <message>
        <source>Framing the job (convex hull) at the safe height, gun off…</source>
        <translation>Percorrendo o contorno do trabalho (envoltória convexa) na altura segura, dermógrafo desligado…</translation>
    </message>
    <message>
        <source>Framing the job (bounding box) at the safe height, gun off…</source>
        <translation>Percorrendo o contorno do trabalho (retângulo envolvente) na altura segura, dermógrafo desligado…</translation>
    </message>
    <message>
        <source>Air run: the whole job at the safe height, gun off…</source>
        <translation>Percurso no ar: o trabalho inteiro na altura segura, dermógrafo desligado…</translation>
    </message>
    <message>
        <source>Dry run in check mode ($C): nothing moves…</source>
        <translation>Teste a seco no modo de verificação ($C): nada se move…</translation>
    </message>
    <message>
        <source>Feed %1 %</source>
        <translation>Avanço %1 %</translation>
    </message>
    <message>
        <source>Gun %1 %</source>
        <translation>Dermógrafo %1 %</translation>
    </message>
    <message>
        <source>The %1 stopped: %2
The gun is off and the needle raised.</source>
        <translation>O %1 parou: %2
O dermógrafo está desligado e a agulha levantada.</translation>
    </message>
    <message>
        <source>frame</source>
        <translation>contorno</translation>
    </message>
    <message>
        <source>air run</source>
        <translation>percurso no ar</translation>
    </message>
    <message>
        <source>Stopped</source>
        <translation>Parado</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long and %4 mm wide (%5 squares)%6&lt;br&gt;</source>
        <translation>Trilha: tinta %1 a %2 mm, cerca de %3 mm de comprimento e %4 mm de largura (%5 quadrados)%6&lt;br&gt;</translation>
    </message>
    <message>
        <source>, about %1 Ω when cured</source>
        <translation>, cerca de %1 Ω depois de curada</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>mapa de alturas %1</translation>
    </message>
    <message>
        <source>flat, no height map</source>
        <translation>plana, sem mapa de alturas</translation>
    </message>
    <message>
        <source>Resume…</source>
        <translation>Retomar…</translation>
    </message>
    <message>
        <source>There is no stopped job to resume.</source>
        <translation>Não há trabalho parado para retomar.</translation>
    </message>
    <message>
        <source>A run is in progress.</source>
        <translation>Há uma execução em andamento.</translation>
    </message>
    <message>
        <source>The job finished (%1): its checkpoint is spent, and resuming would tattoo it again.</source>
        <translation>O trabalho terminou (%1): seu ponto de retomada já foi usado, e retomá-lo tatuaria tudo de novo.</translation>
    </message>
    <message>
        <source>time unknown</source>
        <translation>hora desconhecida</translation>
    </message>
    <message>
        <source>Cannot resume: %1.</source>
        <translation>Não é possível retomar: %1.</translation>
    </message>
    <message>
        <source>Connect to the machine the job stopped on to resume it.</source>
        <translation>Conecte-se à máquina em que o trabalho parou para retomá-lo.</translation>
    </message>
    <message>
        <source>Continue the stopped job where it stopped</source>
        <translation>Continuar o trabalho parado de onde parou</translation>
    </message>
    <message>
        <source>Resume ink %1 of %2 (%3) at line %4 of %5?

It stopped because: %6

The needle travels at the safe height to where it stopped; you will be asked to re-apply %3 before it tattoos again.</source>
        <translation>Retomar a tinta %1 de %2 (%3) na linha %4 de %5?

Parou por: %6

A agulha se desloca na altura segura até onde parou; você deverá reaplicar %3 antes de tatuar de novo.</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>desconhecido</translation>
    </message>
    <message>
        <source>Dry run: %1 of %2 lines checked, %3 elapsed</source>
        <translation>Teste a seco: %1 de %2 linhas verificadas, %3 decorrido</translation>
    </message>
    <message>
        <source>Frame: %1 of %2 lines, %3 elapsed</source>
        <translation>Contorno: %1 de %2 linhas, %3 decorrido</translation>
    </message>
    <message>
        <source>Air run: %1 of %2 lines, %3 elapsed, about %4 left</source>
        <translation>Percurso no ar: %1 de %2 linhas, %3 decorrido, faltam cerca de %4</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>Iniciando…</translation>
    </message>
    <message>
        <source>Work zero set where the needle is: X, Y and Z read 0 from here (G10 L20 P1); the job&apos;s placement on the bed is measured from this point.</source>
        <translation>Zero de trabalho definido onde a agulha está: X, Y e Z valem 0 a partir daqui (G10 L20 P1); a posição do trabalho na mesa é medida a partir deste ponto.</translation>
    </message>
    <message>
        <source>Hold to jog %1; release to stop</source>
        <translation>Segure para mover %1; solte para parar</translation>
    </message>
    <message>
        <source>Writing %1 into the controller.</source>
        <translation>Gravando %1 no controlador.</translation>
    </message>
    <message>
        <source>This job stopped part-way and can be resumed (Resume). Tattoo starts it again from its first line, and its checkpoint is then spent.</source>
        <translation>Este trabalho parou no meio e pode ser retomado (Retomar). Tatuar o recomeça da primeira linha, e o ponto de controle dele é então consumido.</translation>
    </message>
    <message>
        <source>This job was tattooed before (%1). Tattoo starts it again from its first line, over what it tattooed.</source>
        <translation>Este trabalho já foi tatuado (%1). Tatuar o recomeça da primeira linha, sobre o que já tatuou.</translation>
    </message>
    <message>
        <source>this job</source>
        <translation>este trabalho</translation>
    </message>
    <message>
        <source>about %1 on this controller; the profile says %2</source>
        <translation>cerca de %1 neste controlador; o perfil diz %2</translation>
    </message>
    <message>
        <source>Job: %1 (%2 inks, %3)</source>
        <translation>Trabalho: %1 (%2 tintas, %3)</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::MainWindow</name>
    <message>
        <source>The client&apos;s skin (substrate)</source>
        <translation>A pele do cliente (substrato)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Stop computing the preview</source>
        <translation>Parar de calcular a pré-visualização</translation>
    </message>
    <message>
        <source>Device: %1</source>
        <translation>Dispositivo: %1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Arquivo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;recentes</translation>
    </message>
    <message>
        <source>Ctrl+E</source>
        <translation>Ctrl+E</translation>
    </message>
    <message>
        <source>Load &amp;Skin File…</source>
        <translation>Carregar arquivo de &amp;pele…</translation>
    </message>
    <message>
        <source>Load Skin (Substrate) File</source>
        <translation>Carregar arquivo de pele (substrato)</translation>
    </message>
    <message>
        <source>Substrates (*.json);;All files (*)</source>
        <translation>Substratos (*.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Load &amp;Device File…</source>
        <translation>Carregar arquivo de &amp;dispositivo…</translation>
    </message>
    <message>
        <source>Load Device File</source>
        <translation>Carregar arquivo de dispositivo</translation>
    </message>
    <message>
        <source>Devices (*.json);;All files (*)</source>
        <translation>Dispositivos (*.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Sair</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Desfazer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Refazer</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>A&amp;juda</translation>
    </message>
    <message>
        <source>&amp;About Skin-Screen Studio</source>
        <translation>&amp;Sobre o Skin-Screen Studio</translation>
    </message>
    <message>
        <source>About Skin-Screen Studio</source>
        <translation>Sobre o Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Predicts how a colour tattoo will look on a given skin (Kubelka–Munk with the skin as one more ink) and prepares it for a CNC tattoo machine.&lt;/p&gt;&lt;p&gt;The bundled device is a virtual reference until you calibrate your own machine.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Skin-Screen Studio %1&lt;/b&gt;&lt;p&gt;Prevê como uma tatuagem colorida vai ficar numa pele dada (Kubelka-Munk com a pele como mais uma tinta) e a prepara para uma máquina de tatuar CNC.&lt;/p&gt;&lt;p&gt;O dispositivo incluído é uma referência virtual até você calibrar sua própria máquina.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Skin: </source>
        <translation>Pele: </translation>
    </message>
    <message>
        <source>Cannot load device</source>
        <translation>Não é possível carregar o dispositivo</translation>
    </message>
    <message>
        <source>Sample design. Open your own with File ▸ Open or drop it here.</source>
        <translation>Desenho de exemplo. Abra o seu com Arquivo ▸ Abrir ou solte-o aqui.</translation>
    </message>
    <message>
        <source>Gamut</source>
        <translation>Gama</translation>
    </message>
    <message>
        <source>How colours the skin cannot show are brought into its gamut</source>
        <translation>Como as cores que a pele não consegue mostrar são trazidas para a sua gama</translation>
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
        <translation>Fora da gama</translation>
    </message>
    <message>
        <source>ΔE00 heat map</source>
        <translation>Mapa de calor de ΔE00</translation>
    </message>
    <message>
        <source> Mapping: </source>
        <translation> Mapeamento: </translation>
    </message>
    <message>
        <source> View: </source>
        <translation> Visualização: </translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Exibir</translation>
    </message>
    <message>
        <source>&amp;High-Accuracy Preview (65³ LUT)</source>
        <translation>Pré-visualização de &amp;alta precisão (LUT 65³)</translation>
    </message>
    <message>
        <source>Bake the preview on a 65³ grid: slower to prepare, closer to the exact prediction</source>
        <translation>Calcular a pré-visualização numa grade 65³: mais lenta de preparar, mais próxima da previsão exata</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Ferramentas</translation>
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
        <translation>Calibrar a máquina e as tintas, ou acrescentar uma pele, a partir de amostras medidas</translation>
    </message>
    <message>
        <source>Prepare &amp;Tattoo Job…</source>
        <translation>Preparar trabalho de &amp;tatuagem…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <source>Size and place the design on the bed, plan the toolpaths and see the time</source>
        <translation>Dimensionar e posicionar o desenho na mesa, planejar as trajetórias e ver o tempo</translation>
    </message>
    <message>
        <source>Machine</source>
        <translation>Máquina</translation>
    </message>
    <message>
        <source>The job could not be saved for the machine: %1</source>
        <translation>Não foi possível salvar o trabalho para a máquina: %1</translation>
    </message>
    <message>
        <source>Job ready in the Machine panel (%1).</source>
        <translation>Trabalho pronto no painel Máquina (%1).</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>Open Design or Project</source>
        <translation>Abrir desenho ou projeto</translation>
    </message>
    <message>
        <source>Designs and projects (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</source>
        <translation>Desenhos e projetos (*.skinscreen *.png *.jpg *.jpeg *.tif *.tiff *.psd *.exr *.svg *.svgz *.bmp *.tga *.webp);;</translation>
    </message>
    <message>
        <source>Open a design to start a new project, or a saved project</source>
        <translation>Abrir um desenho para começar um projeto novo, ou um projeto salvo</translation>
    </message>
    <message>
        <source>&amp;Save Project</source>
        <translation>&amp;Salvar projeto</translation>
    </message>
    <message>
        <source>Save Project &amp;As…</source>
        <translation>Salvar projeto &amp;como…</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Salvar projeto</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Exportar</translation>
    </message>
    <message>
        <source>Soft-Proof &amp;LUT (.cube)…</source>
        <translation>&amp;LUT de prova na tela (.cube)…</translation>
    </message>
    <message>
        <source>Load &amp;Machine Profile…</source>
        <translation>Carregar perfil de &amp;máquina…</translation>
    </message>
    <message>
        <source>Load Machine Profile</source>
        <translation>Carregar perfil de máquina</translation>
    </message>
    <message>
        <source>Machine profiles (*.json);;All files (*)</source>
        <translation>Perfis de máquina (*.json);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Cannot load the machine profile</source>
        <translation>Não é possível carregar o perfil de máquina</translation>
    </message>
    <message>
        <source>%1[*] on %2 — Skin-Screen Studio</source>
        <translation>%1[*] em %2 — Skin-Screen Studio</translation>
    </message>
    <message>
        <source>Skin</source>
        <translation>Pele</translation>
    </message>
    <message>
        <source>Import Measured Skin Spectrum</source>
        <translation>Importar espectro de pele medido</translation>
    </message>
    <message>
        <source>Spectral measurements (*.txt *.cgats *.ti3 *.it8);;All files (*)</source>
        <translation>Medições espectrais (*.txt *.cgats *.ti3 *.it8);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>&amp;Skin</source>
        <translation>&amp;Pele</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Escolher de uma &amp;foto…</translation>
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
        <translation>Carregar arquivo de &amp;pele…</translation>
    </message>
    <message>
        <source>&amp;Prediction (16-bit PNG/TIFF)…</source>
        <translation>&amp;Previsão (PNG/TIFF de 16 bits)…</translation>
    </message>
    <message>
        <source>&amp;Ink Maps (concentration and liftoff, 16-bit TIFF)…</source>
        <translation>&amp;Mapas de tinta (concentração e liftoff, TIFF de 16 bits)…</translation>
    </message>
    <message>
        <source>Export Ink Maps into</source>
        <translation>Exportar mapas de tinta para</translation>
    </message>
    <message>
        <source>Tattoo &amp;Job…</source>
        <translation>&amp;Trabalho de tatuagem…</translation>
    </message>
    <message>
        <source>Prepare the job, then save it or export plain G-code from the dialog</source>
        <translation>Preparar o trabalho e depois salvá-lo ou exportar G-code simples pela caixa de diálogo</translation>
    </message>
    <message>
        <source>Zoom &amp;In</source>
        <translation>&amp;Aumentar zoom</translation>
    </message>
    <message>
        <source>Ctrl+=</source>
        <translation>Ctrl+=</translation>
    </message>
    <message>
        <source>Zoom &amp;Out</source>
        <translation>&amp;Diminuir zoom</translation>
    </message>
    <message>
        <source>&amp;Fit in Window</source>
        <translation>&amp;Ajustar à janela</translation>
    </message>
    <message>
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <source>&amp;Actual Pixels (1:1)</source>
        <translation>Pixels &amp;reais (1:1)</translation>
    </message>
    <message>
        <source>Ctrl+1</source>
        <translation>Ctrl+1</translation>
    </message>
    <message>
        <source>Show &amp;Ruler (mm)</source>
        <translation>Mostrar &amp;régua (mm)</translation>
    </message>
    <message>
        <source>A ruler in mm at the tattoo&apos;s size on the bed (Prepare Tattoo Job sets the size)</source>
        <translation>Uma régua em mm no tamanho da tatuagem na mesa (Preparar trabalho de tatuagem define o tamanho)</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>&amp;Preferências…</translation>
    </message>
    <message>
        <source>Preferences saved; they apply to new projects (the language after a restart).</source>
        <translation>Preferências salvas; elas valem para projetos novos (o idioma, depois de reiniciar).</translation>
    </message>
    <message>
        <source>Recolour</source>
        <translation>Recolorir</translation>
    </message>
    <message>
        <source>&amp;Recoloured Design (PNG/TIFF)…</source>
        <translation>Desenho &amp;recolorido (PNG/TIFF)…</translation>
    </message>
    <message>
        <source>The design with the colours changed in the Recolour panel, at its size, with its transparency</source>
        <translation>O desenho com as cores alteradas no painel Recolorir, no seu tamanho, com sua transparência</translation>
    </message>
    <message>
        <source>Cover-up</source>
        <translation>Cobertura</translation>
    </message>
    <message>
        <source>Plan a C&amp;over-up…</source>
        <translation>Planejar uma c&amp;obertura…</translation>
    </message>
    <message>
        <source>Load the old tattoo this design goes over (its design, a job file or a photo) and plan the new ink over the old</source>
        <translation>Carregar a tatuagem antiga sobre a qual este desenho vai (seu desenho, um arquivo de trabalho ou uma foto) e planejar a tinta nova sobre a antiga</translation>
    </message>
    <message>
        <source>The cover-up is still being planned; prepare the job when the Cover-up panel shows its figures.</source>
        <translation>A cobertura ainda está sendo planejada; prepare o trabalho quando o painel Cobertura mostrar seus números.</translation>
    </message>
    <message>
        <source>Cannot prepare the cover-up job</source>
        <translation>Não é possível preparar o trabalho da cobertura</translation>
    </message>
    <message>
        <source>The cover-up has not been planned.</source>
        <translation>A cobertura não foi planejada.</translation>
    </message>
    <message>
        <source>&amp;Replicate Skin…</source>
        <translation>&amp;Replicar pele…</translation>
    </message>
    <message>
        <source>Reproduce a photographed skin region (birthmark, scar, areola, vitiligo) on this skin</source>
        <translation>Reproduzir uma região de pele fotografada (pinta, cicatriz, aréola, vitiligo) nesta pele</translation>
    </message>
    <message>
        <source>&amp;Ink Lab…</source>
        <translation>&amp;Laboratório de tintas…</translation>
    </message>
    <message>
        <source>Design a new ink that helps most on this skin (Eq. 11) and see how far the gamut grows</source>
        <translation>Projetar uma tinta nova que mais ajude nesta pele (Eq. 11) e ver quanto a gama cresce</translation>
    </message>
    <message>
        <source>Cannot use the image</source>
        <translation>Não é possível usar a imagem</translation>
    </message>
    <message>
        <source>Use %1 as the design</source>
        <translation>Usar %1 como desenho</translation>
    </message>
    <message>
        <source>I&amp;CC Profile for Soft-Proofing…</source>
        <translation>Perfil I&amp;CC para prova na tela…</translation>
    </message>
    <message>
        <source>The tattoo on this skin as an ICC output profile: Krita, Photoshop, GIMP and Affinity soft-proof with it in their Proof Setup</source>
        <translation>A tatuagem nesta pele como perfil ICC de saída: Krita, Photoshop, GIMP e Affinity fazem a prova na tela com ele na sua configuração de prova</translation>
    </message>
    <message>
        <source>Cannot load the job</source>
        <translation>Não é possível carregar o trabalho</translation>
    </message>
    <message>
        <source>Loaded the job %1 into the Machine panel</source>
        <translation>O trabalho %1 foi carregado no painel Máquina</translation>
    </message>
    <message>
        <source>&amp;OCIO Config (Krita, Blender)…</source>
        <translation>Configuração &amp;OCIO (Krita, Blender)…</translation>
    </message>
    <message>
        <source>Monitor profile</source>
        <translation>Perfil do monitor</translation>
    </message>
    <message>
        <source>The monitor profile cannot be used: %1</source>
        <translation>O perfil do monitor não pode ser usado: %1</translation>
    </message>
    <message>
        <source>&amp;Panels</source>
        <translation>&amp;Painéis</translation>
    </message>
    <message>
        <source>View &amp;Mode</source>
        <translation>&amp;Modo de exibição</translation>
    </message>
    <message>
        <source>Alt+%1</source>
        <translation>Alt+%1</translation>
    </message>
    <message>
        <source>&amp;User Guide</source>
        <translation>&amp;Guia do usuário</translation>
    </message>
    <message>
        <source>&amp;Keyboard Shortcuts</source>
        <translation>&amp;Atalhos de teclado</translation>
    </message>
    <message>
        <source>Ctrl+/</source>
        <translation>Ctrl+/</translation>
    </message>
    <message>
        <source>Canvas: pan</source>
        <translation>Tela: mover</translation>
    </message>
    <message>
        <source>Arrow keys, Space+drag</source>
        <translation>Setas, Espaço+arrastar</translation>
    </message>
    <message>
        <source>Toggle view: original / prediction</source>
        <translation>Vista alternada: original / previsão</translation>
    </message>
    <message>
        <source>Machine: jog X/Y, Z</source>
        <translation>Máquina: mover X/Y, Z</translation>
    </message>
    <message>
        <source>Arrow keys, Page Up/Down (held)</source>
        <translation>Setas, Page Up/Down (pressionadas)</translation>
    </message>
    <message>
        <source>Machine: emergency stop</source>
        <translation>Máquina: parada de emergência</translation>
    </message>
    <message>
        <source>Keyboard Shortcuts</source>
        <translation>Atalhos de teclado</translation>
    </message>
    <message>
        <source>User Guide</source>
        <translation>Guia do usuário</translation>
    </message>
    <message>
        <source>The user guide is missing from this build.</source>
        <translation>Esta compilação não inclui o guia do usuário.</translation>
    </message>
    <message>
        <source>Skin-Screen Studio User Guide</source>
        <translation>Guia do usuário do Skin-Screen Studio</translation>
    </message>
    <message>
        <source>&amp;New Project</source>
        <translation>&amp;Novo projeto</translation>
    </message>
    <message>
        <source>Start again on the sample design with the preferences&apos; settings (asks to save changes)</source>
        <translation>Recomeçar com o desenho de exemplo e as configurações das preferências (pergunta se deve salvar as alterações)</translation>
    </message>
    <message>
        <source>&amp;Close Window</source>
        <translation>&amp;Fechar janela</translation>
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
        <translation>Hachurar as cores-chave que não ficarão bem nesta pele (painel Recolorir)</translation>
    </message>
    <message>
        <source>Cover-up: align</source>
        <translation>Cobertura: alinhar</translation>
    </message>
    <message>
        <source>Cover-up: plan</source>
        <translation>Cobertura: plano</translation>
    </message>
    <message>
        <source>Cover-up: plan vs rule of thumb</source>
        <translation>Cobertura: plano x regra prática</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Um PDF para o cliente: a prova, o desenho, as cores previstas, o tamanho e o tempo de máquina</translation>
    </message>
    <message>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <source>See the predicted tattoo on a photo of the client&apos;s own skin, and send them a proof</source>
        <translation>Ver a tatuagem prevista numa foto da pele do próprio cliente e enviar-lhe uma prova</translation>
    </message>
    <message>
        <source>Clie&amp;nt Proof (PDF)…</source>
        <translation>Prova para o &amp;cliente (PDF)…</translation>
    </message>
    <message>
        <source>Tr&amp;y On…</source>
        <translation>Pr&amp;ovar…</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Provar</translation>
    </message>
    <message>
        <source>Try on: the client&apos;s photo</source>
        <translation>Provar: a foto do cliente</translation>
    </message>
    <message>
        <source>Ageing</source>
        <translation>Envelhecimento</translation>
    </message>
    <message>
        <source>Ageing: in years</source>
        <translation>Envelhecimento: em anos</translation>
    </message>
    <message>
        <source>&amp;Ageing…</source>
        <translation>&amp;Envelhecimento…</translation>
    </message>
    <message>
        <source>Ctrl+Shift+Y</source>
        <translation>Ctrl+Shift+Y</translation>
    </message>
    <message>
        <source>See how the tattoo will look in 5, 10 or 20 years, and which details will not last</source>
        <translation>Ver como a tatuagem vai ficar em 5, 10 ou 20 anos e quais detalhes não vão durar</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PhotoPickView</name>
    <message>
        <source>Open a photo of the client&apos;s skin</source>
        <translation>Abrir uma foto da pele do cliente</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreferencesDialog</name>
    <message>
        <source>Browse…</source>
        <translation>Procurar…</translation>
    </message>
    <message>
        <source>Bundled</source>
        <translation>Incluído</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>Preferências</translation>
    </message>
    <message>
        <source>the bundled reference device</source>
        <translation>o dispositivo de referência incluído</translation>
    </message>
    <message>
        <source>the default machine profile</source>
        <translation>o perfil de máquina padrão</translation>
    </message>
    <message>
        <source>Default &amp;device:</source>
        <translation>&amp;Dispositivo padrão:</translation>
    </message>
    <message>
        <source>Default Device</source>
        <translation>Dispositivo padrão</translation>
    </message>
    <message>
        <source>Devices (*.json)</source>
        <translation>Dispositivos (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;machine profile:</source>
        <translation>Perfil de &amp;máquina padrão:</translation>
    </message>
    <message>
        <source>Default Machine Profile</source>
        <translation>Perfil de máquina padrão</translation>
    </message>
    <message>
        <source>Machine profiles (*.json)</source>
        <translation>Perfis de máquina (*.json)</translation>
    </message>
    <message>
        <source>Default &amp;mapping:</source>
        <translation>Ma&amp;peamento padrão:</translation>
    </message>
    <message>
        <source>Standard (33³ LUT)</source>
        <translation>Padrão (LUT 33³)</translation>
    </message>
    <message>
        <source>High accuracy (65³ LUT, slower)</source>
        <translation>Alta precisão (LUT 65³, mais lenta)</translation>
    </message>
    <message>
        <source>&amp;Preview:</source>
        <translation>&amp;Pré-visualização:</translation>
    </message>
    <message>
        <source>Millimetres</source>
        <translation>Milímetros</translation>
    </message>
    <message>
        <source>Inches</source>
        <translation>Polegadas</translation>
    </message>
    <message>
        <source>Ruler &amp;units:</source>
        <translation>&amp;Unidades da régua:</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Idioma do sistema</translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation>&amp;Idioma:</translation>
    </message>
    <message>
        <source>A new language applies when the studio is restarted. Devices, profiles, mapping and preview apply to new projects.</source>
        <translation>Um idioma novo vale depois de reiniciar o estúdio. Dispositivos, perfis, mapeamento e pré-visualização valem para projetos novos.</translation>
    </message>
    <message>
        <source>System (sRGB when the system reports none)</source>
        <translation>Sistema (sRGB quando o sistema não informa nenhum)</translation>
    </message>
    <message>
        <source>ICC profile file…</source>
        <translation>Arquivo de perfil ICC…</translation>
    </message>
    <message>
        <source>Monitor Profile</source>
        <translation>Perfil do monitor</translation>
    </message>
    <message>
        <source>ICC profiles (*.icc *.icm)</source>
        <translation>Perfis ICC (*.icc *.icm)</translation>
    </message>
    <message>
        <source>The colour space of your monitor: the design and the prediction are converted to it before they are shown, so that a wide-gamut or calibrated display shows them right.</source>
        <translation>O espaço de cor do seu monitor: o desenho e a previsão são convertidos para ele antes de serem mostrados, para que uma tela de gama ampla ou calibrada os mostre certo.</translation>
    </message>
    <message>
        <source>M&amp;onitor profile:</source>
        <translation>Perfil do m&amp;onitor:</translation>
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
        <translation>Este trabalho não será executado:</translation>
    </message>
    <message>
        <source>Not connected: its settings are checked when the job starts.</source>
        <translation>Não conectado: as configurações dele são verificadas quando o trabalho começa.</translation>
    </message>
    <message>
        <source>Its travel, rates and accelerations ($$) fit the job.</source>
        <translation>O curso, as velocidades e as acelerações dele ($$) servem ao trabalho.</translation>
    </message>
    <message>
        <source>Notes on the timing:</source>
        <translation>Notas sobre o tempo:</translation>
    </message>
    <message>
        <source>Controller</source>
        <translation>Controlador</translation>
    </message>
    <message>
        <source>On the bed</source>
        <translation>Na mesa</translation>
    </message>
    <message>
        <source>The design covers X %1–%2 mm and Y %3–%4 mm of the %5 × %6 mm bed (%7 × %8 mm).</source>
        <translation>O desenho ocupa X %1–%2 mm e Y %3–%4 mm da mesa de %5 × %6 mm (%7 × %8 mm).</translation>
    </message>
    <message>
        <source>Ink</source>
        <translation>Tinta</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <source>Tattooing</source>
        <translation>Tatuando</translation>
    </message>
    <message>
        <source>Onto and off the skin</source>
        <translation>Até a pele e de volta</translation>
    </message>
    <message>
        <source>Hovering</source>
        <translation>Pairando</translation>
    </message>
    <message>
        <source>&lt;b&gt;About %1 of machine time&lt;/b&gt; (travel and spin-up %2), plus applying and cleaning each ink: %3 pauses.</source>
        <translation>&lt;b&gt;Cerca de %1 de tempo de máquina&lt;/b&gt; (deslocamentos e partida %2), mais aplicar e limpar cada tinta: %3 pausas.</translation>
    </message>
    <message>
        <source>Inks, in order</source>
        <translation>Tintas, em ordem</translation>
    </message>
    <message>
        <source>Surface: %1.</source>
        <translation>Superfície: %1.</translation>
    </message>
    <message>
        <source>height map %1</source>
        <translation>mapa de alturas %1</translation>
    </message>
    <message>
        <source>flat, no height map: work zero is the skin surface</source>
        <translation>plana, sem mapa de alturas: o zero de trabalho é a superfície da pele</translation>
    </message>
    <message>
        <source>Liftoff %1–%2 mm, safe height %3 mm, tattooing at %4 mm/s.</source>
        <translation>Liftoff %1–%2 mm, altura segura %3 mm, tatuando a %4 mm/s.</translation>
    </message>
    <message>
        <source>Trace: ink %1 at %2 mm, about %3 mm long.</source>
        <translation>Trilha: tinta %1 a %2 mm, com cerca de %3 mm.</translation>
    </message>
    <message>
        <source>Needle and surface</source>
        <translation>Agulha e superfície</translation>
    </message>
    <message>
        <source>This job before</source>
        <translation>Este trabalho antes</translation>
    </message>
    <message>
        <source>Checklist</source>
        <translation>Lista de verificação</translation>
    </message>
    <message>
        <source>Work zero is set on the skin surface at the design&apos;s origin</source>
        <translation>O zero de trabalho está na superfície da pele, na origem do desenho</translation>
    </message>
    <message>
        <source>The skin is fixed and cannot move</source>
        <translation>A pele está fixada e não pode se mover</translation>
    </message>
    <message>
        <source>The first ink (%1) is in the cartridge</source>
        <translation>A primeira tinta (%1) está no cartucho</translation>
    </message>
    <message>
        <source>&amp;Start Tattooing</source>
        <translation>&amp;Começar a tatuar</translation>
    </message>
    <message>
        <source>The controller refuses this job (see above)</source>
        <translation>O controlador recusa este trabalho (veja acima)</translation>
    </message>
    <message>
        <source>Tick every item of the checklist first</source>
        <translation>Marque primeiro cada item da lista</translation>
    </message>
    <message>
        <source>On the connected controller: %1.</source>
        <translation>No controlador conectado: %1.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::PreviewController</name>
    <message>
        <source>Preparing %1 on %2…</source>
        <translation>Preparando %1 em %2…</translation>
    </message>
    <message>
        <source>Preview cancelled.</source>
        <translation>Pré-visualização cancelada.</translation>
    </message>
    <message>
        <source>%1 on %2: ΔE00 mean %3, std %4, max %5; %6 % of the inked area is outside this skin&apos;s gamut</source>
        <translation>%1 em %2: ΔE00 média %3, desvio %4, máx. %5; %6 % da área com tinta está fora da gama desta pele</translation>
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
            <numerusform>%n cor-chave em %1 tríade(s); %2 % dos pixels a mais de 10 ΔE00 da sua vela</numerusform>
            <numerusform>%n cores-chave em %1 tríade(s); %2 % dos pixels a mais de 10 ΔE00 da sua vela</numerusform>
        </translation>
    </message>
    <message>
        <source>Pick an inked pixel of the design.</source>
        <translation>Escolha um pixel com tinta do desenho.</translation>
    </message>
    <message>
        <source>Wait until the preview has been computed.</source>
        <translation>Aguarde até a pré-visualização ser calculada.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::RecolourPanel</name>
    <message>
        <source>will not show</source>
        <translation>não vai aparecer</translation>
    </message>
    <message>
        <source>shifted</source>
        <translation>deslocada</translation>
    </message>
    <message>
        <source>merges with another key</source>
        <translation>se confunde com outra cor-chave</translation>
    </message>
    <message>
        <source>Fitting the design&apos;s key colours…</source>
        <translation>Ajustando as cores-chave do desenho…</translation>
    </message>
    <message>
        <source>Key</source>
        <translation>Chave</translation>
    </message>
    <message>
        <source>Share</source>
        <translation>Parcela</translation>
    </message>
    <message>
        <source>On this skin</source>
        <translation>Nesta pele</translation>
    </message>
    <message>
        <source>Each key colour of the design: left half as drawn, right half as it will look healed on this skin. Click one, or click the design, to get replacements.</source>
        <translation>Cada cor-chave do desenho: metade esquerda como foi desenhada, metade direita como vai ficar cicatrizada nesta pele. Clique numa, ou no desenho, para obter substitutas.</translation>
    </message>
    <message>
        <source> ΔE00</source>
        <translation> ΔE00</translation>
    </message>
    <message>
        <source>How different from the old colour a replacement must be</source>
        <translation>Quanto uma substituta deve diferir da cor antiga</translation>
    </message>
    <message>
        <source>How far from the bare skin a replacement must be to show</source>
        <translation>A que distância da pele nua uma substituta deve estar para aparecer</translation>
    </message>
    <message>
        <source>Differ from the old colour by:</source>
        <translation>Diferir da cor antiga em:</translation>
    </message>
    <message>
        <source>Stand out from the skin by:</source>
        <translation>Destacar-se da pele em:</translation>
    </message>
    <message>
        <source>Pick Colour…</source>
        <translation>Escolher cor…</translation>
    </message>
    <message>
        <source>Choose a colour by hand; it is taken to the nearest colour the inks make on this skin</source>
        <translation>Escolher uma cor à mão; é usada a cor mais próxima que as tintas produzem nesta pele</translation>
    </message>
    <message>
        <source>Reset Colours</source>
        <translation>Redefinir cores</translation>
    </message>
    <message>
        <source>Back to the design&apos;s own colours</source>
        <translation>Voltar às cores próprias do desenho</translation>
    </message>
    <message>
        <source>(waiting for the preview)</source>
        <translation>(aguardando a pré-visualização)</translation>
    </message>
    <message>
        <source>shows (%1 ΔE00 from the skin)</source>
        <translation>aparece (%1 ΔE00 da pele)</translation>
    </message>
    <message numerus="yes">
        <source>%n key colour(s) will not look right on this skin (hatched on the canvas). Click one to get replacements.</source>
        <translation>
            <numerusform>%n cor-chave não vai ficar boa nesta pele (hachurada na tela). Clique nela para obter substitutas.</numerusform>
            <numerusform>%n cores-chave não vão ficar boas nesta pele (hachuradas na tela). Clique numa para obter substitutas.</numerusform>
        </translation>
    </message>
    <message>
        <source>Click a key colour, here or on the design, for replacements.</source>
        <translation>Clique numa cor-chave, aqui ou no desenho, para obter substitutas.</translation>
    </message>
    <message>
        <source>No replacement: %1</source>
        <translation>Sem substituta: %1</translation>
    </message>
    <message>
        <source>Replacements for %1 (hover to preview, click to use):</source>
        <translation>Substitutas para %1 (passe o mouse para ver, clique para usar):</translation>
    </message>
    <message>
        <source>Click a key colour first.</source>
        <translation>Clique numa cor-chave primeiro.</translation>
    </message>
    <message>
        <source>Colour for %1 (the nearest the inks make on this skin is used)</source>
        <translation>Cor para %1 (é usada a mais próxima que as tintas produzem nesta pele)</translation>
    </message>
    <message>
        <source>Painted %1: the nearest to the chosen colour this skin shows (%2 ΔE00 from it).</source>
        <translation>%1 pintada: a mais próxima da cor escolhida que esta pele mostra (a %2 ΔE00 dela).</translation>
    </message>
    <message>
        <source>Every key colour shows on this skin: as the preview maps it into what the inks make here, none is lost on the skin or merges with another, and none moves more than %1 ΔE00 (the largest move is %2 ΔE00).</source>
        <translation>Todas as cores-chave aparecem nesta pele: como a prévia as leva ao que as tintas fazem aqui, nenhuma se perde na pele nem se funde com outra, e nenhuma se desloca mais de %1 ΔE00 (o maior deslocamento é %2 ΔE00).</translation>
    </message>
    <message>
        <source>%1 (Σ %2)</source>
        <translation>%1 (Σ %2)</translation>
    </message>
    <message>
        <source>Paint %1; it shows as L* %2 a* %3 b* %4.
Score %5 (Eq. 9): %6 harmonious pairs with the skin and the other keys; equal scores are ranked by the sum of the harmonies (%9).
%7 ΔE00 from the old colour, %8 ΔE00 from the skin.</source>
        <translation>Pinte %1; ela aparece como L* %2 a* %3 b* %4.
Pontuação %5 (Eq. 9): %6 pares harmoniosos com a pele e as outras cores-chave; com pontuação igual, decide a soma das harmonias (%9).
%7 ΔE00 da cor antiga, %8 ΔE00 da pele.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ReplicateDialog</name>
    <message>
        <source>Replicate Skin on %1</source>
        <translation>Replicar pele em %1</translation>
    </message>
    <message>
        <source>Load a photo of the skin region to reproduce. Click a white or grey card in it to white-balance the photo (optional).</source>
        <translation>Carregue uma foto da região de pele a reproduzir. Clique num cartão branco ou cinza nela para o balanço de branco da foto (opcional).</translation>
    </message>
    <message>
        <source>Photo (white-balanced)</source>
        <translation>Foto (com balanço de branco)</translation>
    </message>
    <message>
        <source>Predicted on the skin</source>
        <translation>Previsão na pele</translation>
    </message>
    <message>
        <source>ΔE00 (blue 0, green 2, yellow 5, red ≥ 10)</source>
        <translation>ΔE00 (azul 0, verde 2, amarelo 5, vermelho ≥ 10)</translation>
    </message>
    <message>
        <source>Load Photo…</source>
        <translation>Carregar foto…</translation>
    </message>
    <message>
        <source>Replicate</source>
        <translation>Replicar</translation>
    </message>
    <message>
        <source>Use as Design</source>
        <translation>Usar como desenho</translation>
    </message>
    <message>
        <source>Make the white-balanced photo the design; Prepare Tattoo then writes the job that tattoos it</source>
        <translation>Tornar a foto com balanço de branco o desenho; Preparar tatuagem então escreve o trabalho que a tatua</translation>
    </message>
    <message>
        <source>Photo of the Skin</source>
        <translation>Foto da pele</translation>
    </message>
    <message>
        <source>Cannot open the photo</source>
        <translation>Não é possível abrir a foto</translation>
    </message>
    <message>
        <source>White reference at %1, %2. Click elsewhere to move it.</source>
        <translation>Referência de branco em %1, %2. Clique em outro lugar para movê-la.</translation>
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
        <translation>&lt;b&gt;ΔE00 da previsão em relação à foto&lt;/b&gt;: média %1, desvio %2, máx. %3 em %4 pixels.&lt;br&gt;Fora das sombras abaixo do L* %5 da gama (%6 % dos pixels, que nenhuma tinta alcança): média %7, desvio %8, máx. %9.</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinFromPhotoDialog</name>
    <message>
        <source>Pick the Skin from a Photo</source>
        <translation>Escolher a pele de uma foto</translation>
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
        <translation>Escolher pele &amp;nua</translation>
    </message>
    <message>
        <source>Pick a &amp;white or grey reference (optional)</source>
        <translation>Escolher uma referência &amp;branca ou cinza (opcional)</translation>
    </message>
    <message>
        <source>No Reference</source>
        <translation>Sem referência</translation>
    </message>
    <message>
        <source>Click or drag over bare skin in the photo.</source>
        <translation>Clique ou arraste sobre pele nua na foto.</translation>
    </message>
    <message>
        <source>Client skin</source>
        <translation>Pele do cliente</translation>
    </message>
    <message>
        <source>The name of this skin in the studio and in the project</source>
        <translation>O nome desta pele no estúdio e no projeto</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>Nome:</translation>
    </message>
    <message>
        <source>Use This Skin</source>
        <translation>Usar esta pele</translation>
    </message>
    <message>
        <source>Skin L* %1, a* %2, b* %3%4 (spectral fit within %5 ΔE00).</source>
        <translation>Pele L* %1, a* %2, b* %3%4 (ajuste espectral dentro de %5 ΔE00).</translation>
    </message>
    <message>
        <source>, white-balanced on the reference</source>
        <translation>, com balanço de branco pela referência</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::SkinPanel</name>
    <message>
        <source>The client&apos;s skin as the studio predicts on it</source>
        <translation>A pele do cliente, sobre a qual o estúdio faz a previsão</translation>
    </message>
    <message>
        <source>Search skins (Monk, TCS, your own)…</source>
        <translation>Buscar peles (Monk, TCS, as suas)…</translation>
    </message>
    <message>
        <source>Click a swatch to predict on that skin</source>
        <translation>Clique numa amostra de cor para prever nessa pele</translation>
    </message>
    <message>
        <source>Pick from &amp;Photo…</source>
        <translation>Escolher de uma &amp;foto…</translation>
    </message>
    <message>
        <source>Click bare skin in a photo of the client (optionally a white card for white balance)</source>
        <translation>Clique na pele nua numa foto do cliente (opcionalmente num cartão branco para o balanço de branco)</translation>
    </message>
    <message>
        <source>Import &amp;Spectrum…</source>
        <translation>Importar &amp;espectro…</translation>
    </message>
    <message>
        <source>A spectrometer&apos;s measurement of the bare skin (CGATS, i1Profiler, ArgyllCMS .ti3)</source>
        <translation>Uma medição com espectrômetro da pele nua (CGATS, i1Profiler, ArgyllCMS .ti3)</translation>
    </message>
    <message>
        <source>Load Skin &amp;File…</source>
        <translation>Carregar arquivo de &amp;pele…</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::StudioDocument</name>
    <message>
        <source>Sample: fish</source>
        <translation>Exemplo: peixe</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::ToolpathView</name>
    <message>
        <source>The job on the bed: tattooing in the ink&apos;s colour, hovering dashed, travel grey; the red cross is the machine now, the ring where the needle will be at the scrubbed time</source>
        <translation>O trabalho na mesa: tatuagem na cor da tinta, pairar tracejado, deslocamento cinza; a cruz vermelha é a máquina agora, o anel onde a agulha estará no momento escolhido</translation>
    </message>
    <message>
        <source>Scrub through the shown ink&apos;s run</source>
        <translation>Percorrer a passada da tinta mostrada</translation>
    </message>
    <message>
        <source>No job</source>
        <translation>Sem trabalho</translation>
    </message>
    <message>
        <source>%1 at %2 of %3</source>
        <translation>%1 em %2 de %3</translation>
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
        <translation>Desenhar &amp;régua</translation>
    </message>
    <message>
        <source>Click both ends of something of known length on the photo (a ruler held to the skin).</source>
        <translation>Clique nas duas pontas de algo de comprimento conhecido na foto (uma régua encostada à pele).</translation>
    </message>
    <message>
        <source>&amp;As drawn</source>
        <translation>Como &amp;desenhado</translation>
    </message>
    <message>
        <source>The design&apos;s own colours instead of the prediction, to compare.</source>
        <translation>As cores do próprio desenho em vez da previsão, para comparar.</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>from the ruler</source>
        <translation>pela régua</translation>
    </message>
    <message>
        <source>The design&apos;s width on the skin (the ruler gives it when one is drawn).</source>
        <translation>A largura do desenho na pele (a régua a fornece quando desenhada).</translation>
    </message>
    <message>
        <source>flat</source>
        <translation>plano</translation>
    </message>
    <message>
        <source>The limb&apos;s radius: the design wraps round it.</source>
        <translation>O raio do membro: o desenho o envolve.</translation>
    </message>
    <message>
        <source>limb along the design&apos;s height</source>
        <translation>membro ao longo da altura do desenho</translation>
    </message>
    <message>
        <source>limb along the design&apos;s width</source>
        <translation>membro ao longo da largura do desenho</translation>
    </message>
    <message>
        <source>Export Client &amp;Proof…</source>
        <translation>Exportar &amp;prova para o cliente…</translation>
    </message>
    <message>
        <source>A PDF for the client: the try-on, the design, its predicted colours, the size and the machine time</source>
        <translation>Um PDF para o cliente: a prova, o desenho, as cores previstas, o tamanho e o tempo de máquina</translation>
    </message>
    <message>
        <source>Width:</source>
        <translation>Largura:</translation>
    </message>
    <message>
        <source>Bend:</source>
        <translation>Curvatura:</translation>
    </message>
    <message>
        <source>Client proof written: %1</source>
        <translation>Prova para o cliente gravada: %1</translation>
    </message>
    <message>
        <source>Ruler</source>
        <translation>Régua</translation>
    </message>
    <message>
        <source>The length of the line you drew, in mm:</source>
        <translation>O comprimento da linha que você desenhou, em mm:</translation>
    </message>
    <message>
        <source>Show Design as Drawn</source>
        <translation>Mostrar o desenho como desenhado</translation>
    </message>
    <message>
        <source>Show Predicted Tattoo</source>
        <translation>Mostrar a tatuagem prevista</translation>
    </message>
    <message>
        <source>Open Photo of the Client&apos;s Skin</source>
        <translation>Abrir foto da pele do cliente</translation>
    </message>
    <message>
        <source>Photos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;All files (*)</source>
        <translation>Fotos (*.jpg *.jpeg *.png *.tif *.tiff *.heic *.heif *.webp);;Todos os arquivos (*)</translation>
    </message>
    <message>
        <source>Try On</source>
        <translation>Provar</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>%1 não pode ser lido: %2</translation>
    </message>
    <message>
        <source>%1 is not a photo the studio can read: %2</source>
        <translation>%1 não é uma foto que o estúdio consegue ler: %2</translation>
    </message>
    <message>
        <source>Open Try-On Photo</source>
        <translation>Abrir foto de prova</translation>
    </message>
    <message>
        <source>Place Design on Photo</source>
        <translation>Posicionar o desenho na foto</translation>
    </message>
    <message>
        <source>Open a photo of the body part where the tattoo goes.</source>
        <translation>Abra uma foto da parte do corpo onde vai a tatuagem.</translation>
    </message>
    <message>
        <source>%1 on %2: %3 × %4 mm</source>
        <translation>%1 em %2: %3 × %4 mm</translation>
    </message>
    <message>
        <source>%1 on %2: give the design&apos;s width or draw a ruler for its size</source>
        <translation>%1 em %2: informe a largura do desenho ou desenhe uma régua para o tamanho</translation>
    </message>
    <message>
        <source>The preview is not ready yet; export the proof when it shows.</source>
        <translation>A pré-visualização ainda não está pronta; exporte a prova quando ela aparecer.</translation>
    </message>
    <message>
        <source>Export Client Proof</source>
        <translation>Exportar prova para o cliente</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;PNG image (*.png)</source>
        <translation>PDF (*.pdf);;Imagem PNG (*.png)</translation>
    </message>
    <message>
        <source>Pick &amp;Skin from This Photo…</source>
        <translation>Pegar a &amp;pele desta foto…</translation>
    </message>
    <message>
        <source>The client&apos;s skin from the photo, under the design (with a white card in the photo for the white balance).</source>
        <translation>A pele do cliente tirada da foto, sob o desenho (com um cartão branco na foto para o balanço de branco).</translation>
    </message>
    <message>
        <source>Open the client&apos;s photo first.</source>
        <translation>Abra primeiro a foto do cliente.</translation>
    </message>
    <message>
        <source>%1 is larger than 32 MB; save the photo smaller.</source>
        <translation>%1 tem mais de 64 MB; salve a foto menor. {1 ?} {32 ?}</translation>
    </message>
</context>
<context>
    <name>skinscreen::ui::TryOnView</name>
    <message>
        <source>Drag a corner to fit the design to the body, drag inside it to move it; the wheel scales it, Shift+wheel turns it.</source>
        <translation>Arraste um canto para ajustar o desenho ao corpo, arraste por dentro para movê-lo; a roda o redimensiona, Shift+roda o gira.</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>Open a photo of the client&apos;s skin, or drop it here.</source>
        <translation>Abra uma foto da pele do cliente ou solte-a aqui.</translation>
    </message>
</context>
</TS>
