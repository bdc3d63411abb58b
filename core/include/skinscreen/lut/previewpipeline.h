#pragma once
// The whole "design colour → healed colour on this skin" pipeline for one (device, substrate,
// strategy): gamut mapping (method §7), separation (Eq. 8), liftoffs (§4) and prediction
// (Eq. 1–3). Exact per colour; SeparationLut bakes it over the RGB cube.

#include <skinscreen/gamut/gamutmapper.h>
#include <skinscreen/separation/separator.h>

#include <memory>
#include <optional>
#include <vector>

namespace skinscreen {

struct PipelineColour {
    Lab intended;   ///< the design's colour
    Lab mapped;     ///< after gamut mapping (for Morph: on the white sheet)
    Lab predicted;  ///< what the healed tattoo shows on the substrate
    Concentrations concentrations;           ///< on the substrate
    std::vector<std::optional<double>> liftoffsMm; ///< per ink; nullopt = ink off
    bool intendedInGamut = false;
    double deltaE00 = 0; ///< intended vs predicted
};

class PreviewPipeline {
public:
    /// `gamut` / `whiteGamut`, if given, are the descriptors of this substrate and of the
    /// device's white sheet, built before (they take most of the construction time); otherwise
    /// they are built here.
    PreviewPipeline(const Device& device, const Substrate& substrate, MappingStrategy strategy,
                    MappingOptions options = {}, std::shared_ptr<const GamutDescriptor> gamut = nullptr,
                    std::shared_ptr<const GamutDescriptor> whiteGamut = nullptr);

    PipelineColour evaluate(const Lab& intended) const;

    const Device& device() const { return m_device; }
    const Substrate& substrate() const { return m_substrate; }
    MappingStrategy strategy() const { return m_strategy; }
    const GamutDescriptor& gamut() const { return *m_gamut; }
    std::shared_ptr<const GamutDescriptor> sharedGamut() const { return m_gamut; }
    /// The white sheet's descriptor (built only for Morph, or when passed in).
    std::shared_ptr<const GamutDescriptor> sharedWhiteGamut() const { return m_whiteGamut; }
    const Mixer& mixer() const { return *m_mixer; }
    Lab substrateLab() const { return m_mixer->substrateLab(); }

private:
    Device m_device;
    Substrate m_substrate;
    MappingStrategy m_strategy;
    std::unique_ptr<Mixer> m_mixer;
    std::unique_ptr<Separator> m_separator;
    std::shared_ptr<const GamutDescriptor> m_gamut;
    // Morph only: the white sheet the design is mapped and separated on.
    std::unique_ptr<Mixer> m_whiteMixer;
    std::unique_ptr<Separator> m_whiteSeparator;
    std::shared_ptr<const GamutDescriptor> m_whiteGamut;
    std::unique_ptr<GamutMapper> m_mapper;
};

} // namespace skinscreen
