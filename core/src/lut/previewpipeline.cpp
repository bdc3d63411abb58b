#include <skinscreen/lut/previewpipeline.h>

namespace skinscreen {

PreviewPipeline::PreviewPipeline(const Device& device, const Substrate& substrate,
                                 MappingStrategy strategy, MappingOptions options,
                                 std::shared_ptr<const GamutDescriptor> gamut,
                                 std::shared_ptr<const GamutDescriptor> whiteGamut)
    : m_device(device), m_substrate(substrate), m_strategy(strategy), m_gamut(std::move(gamut)),
      m_whiteGamut(std::move(whiteGamut)) {
    m_mixer = std::make_unique<Mixer>(m_device, m_substrate, Colorimeter());
    const SeparationOptions sep = SeparationOptions::preview();
    m_separator = std::make_unique<Separator>(*m_mixer, m_device, sep);
    if (!m_gamut)
        m_gamut = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(m_device, m_substrate));
    const GamutDescriptor* target = m_gamut.get();
    if (strategy == MappingStrategy::Morph) {
        m_whiteMixer = std::make_unique<Mixer>(m_device, m_device.base, Colorimeter());
        m_whiteSeparator = std::make_unique<Separator>(*m_whiteMixer, m_device, sep);
        if (!m_whiteGamut)
            m_whiteGamut = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(m_device, m_device.base));
        target = m_whiteGamut.get();
    }
    m_mapper = std::make_unique<GamutMapper>(strategy, *target, m_mixer->substrateLab(), options);
}

PipelineColour PreviewPipeline::evaluate(const Lab& intended) const {
    PipelineColour out;
    out.intended = intended;
    out.mapped = m_mapper->map(intended);
    if (m_strategy == MappingStrategy::Morph) {
        // Liftoffs are substrate-independent (method §7, substrate morphing): separate on the
        // white sheet; the same liftoffs deposit the same concentrations on this skin. The
        // prediction uses them unrounded, like every other strategy; the liftoffs below are what
        // the machine will be asked for.
        const Separation onWhite = m_whiteSeparator->separate(out.mapped);
        out.concentrations = onWhite.concentrations;
        out.predicted = m_mixer->lab(out.concentrations);
        std::vector<double> c(onWhite.concentrations.data(), onWhite.concentrations.data() + onWhite.concentrations.size());
        out.liftoffsMm = m_device.liftoffsFor(c);
    } else {
        const Separation s = m_separator->separate(out.mapped);
        out.concentrations = s.concentrations;
        out.predicted = s.predicted;
        std::vector<double> c(s.concentrations.data(), s.concentrations.data() + s.concentrations.size());
        out.liftoffsMm = m_device.liftoffsFor(c);
    }
    out.intendedInGamut = m_gamut->contains(intended);
    out.deltaE00 = deltaE2000(intended, out.predicted);
    return out;
}

} // namespace skinscreen
