#pragma once
// Click-to-recolour (method §9, Eq. 9): which key colours will not show on a skin, and
// harmonious replacements that will, searched in what the inks make on that skin.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/recolour/colouredit.h>
#include <skinscreen/recolour/palette.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace skinscreen {

/// The preview's answer for one design colour: the healed colour it shows on the skin. Built on
/// the preview's own table (sampleLut), so that a colour proposed here previews as proposed.
Lab predictedLab(const SeparationLut& lut, const Rgb& design);

/// A key is a problem when
///  - invisible: its prediction is within `invisible` of the bare skin, though the colour as
///    drawn is not (a design colour that is the skin's own, white on the white sheet, is meant
///    not to show);
///  - shifted: the prediction is more than `shifted` from the colour as drawn, after black point
///    compensation to the darkest colour the inks make on this skin (Adobe's BPC, as LittleCMS
///    and Krita's soft proof apply it: a black that becomes the darkest tattoo black still looks
///    like itself);
///  - merges: its prediction is within `merges` of another key's.
struct ProblemThresholds {
    double invisible = 10; ///< ΔE00 to the bare skin below this: it will not show
    double shifted = 15;   ///< ΔE00 from the (compensated) design colour above this: not itself
    double merges = 5;     ///< ΔE00 to another key's prediction below this: the two merge
};

struct KeyReport {
    Lab predicted;
    double toSkin = 0;      ///< ΔE00 predicted vs bare skin
    double shift = 0;       ///< ΔE00 design (black point compensated) vs predicted
    int mergesWith = -1;    ///< the nearest other key's prediction, if within `merges`
    double toNearest = 0;   ///< ΔE00 to the nearest other key's prediction
    std::vector<std::string> reasons; ///< "invisible", "shifted", "merges"
    bool problem() const { return !reasons.empty(); }
    /// The reasons with their figures, for people ("invisible: 4.2 ΔE00 from the skin (< 10)").
    std::string explanation(const ProblemThresholds& t) const; ///< the reasons in English, "; " between
    std::vector<Message> reasonMessages(const ProblemThresholds& t) const; ///< each reason with its figures, to translate
};

/// A colour's everyday name ("yellow", "dark blue", "brown", "grey"), for the artist and the
/// client proof: the CIELAB hue in eleven sectors, with lightness and chroma for black, white,
/// grey, brown, pink and olive. Hand-written: nothing in the stack names colours, and these
/// few names are what an artist says to a client (not the 267 ISCC-NBS categories).
Message colourName(const Lab& lab);

/// Each key's prediction and the rules it breaks. `keyColours` (one per key) are the colours
/// the keys have now (after earlier edits).
std::vector<KeyReport> reviewKeys(const std::vector<Rgb>& keyColours, const SeparationLut& lut, const Lab& skin,
                                  const ProblemThresholds& thresholds = {});

/// The key to fix first: the largest invisible one, else one that merges, else one shifted
/// (keys come largest first); −1 when none is a problem.
int firstProblem(const std::vector<KeyReport>& reports);

/// The colours the inks make on the skin as the preview maps them: a grid of design colours
/// (8-bit values, `levels` per channel) and what each previews as.
struct SkinGamutSamples {
    std::vector<Rgb> design;
    std::vector<Lab> predicted;
};
SkinGamutSamples sampleGamut(const SeparationLut& lut, int levels = 33);

struct ProposalOptions {
    int count = 5;              ///< N best
    double tOld = 15;           ///< ΔE00 at least this from the old colour as drawn
    double tSkin = 20;          ///< ΔE00 at least this from the bare skin
    double minSeparation = 10;  ///< ΔE00 between proposals
    /// ΔE00 at least this from every other key's prediction: a replacement keeps the design's
    /// contrasts (it must not merge into the body it sits on, the "merges" rule's 5 doubled).
    double minKeyContrast = 10;
    /// A key drawn in colour (C*ab at least `chromaticKey`) is replaced by a colour: a proposal's
    /// chroma must be at least this share of the most chromatic colour the inks make on the skin
    /// (among those `tSkin` from it). Without it, on a dark skin greys win Eq. 9 (a grey is
    /// harmonious with almost anything) and a yellow's replacements show as dull grey; the
    /// paper's own example is a magenta replacing an invisible yellow. 0 turns it off.
    double minChromaShare = 2.0 / 3.0;
    double chromaticKey = 20;   ///< C*ab of the colour as drawn from which a key counts as chromatic
    double wNrm = 0.054;        ///< Eq. 9's weight for each threshold met
};

struct Proposal {
    Rgb design;                 ///< the colour to paint (8-bit values)
    Lab predicted;              ///< what it shows on the skin
    double score = 0;           ///< Eq. 9
    int harmoniousPairs = 0;    ///< CH > 0 with the skin and the other keys
    double harmonySum = 0;      ///< Σ CH, the tie-break
    double harmonySkin = 0;     ///< CH with the bare skin
    std::vector<double> harmony; ///< per key (the picked key's entry is NaN)
    double deltaEOld = 0, deltaESkin = 0;
};

/// Eq. 9 for key `picked`: maximise the harmonious pairs (Ou–Luo CH > 0) with every other key's
/// prediction and the skin, plus wNrm for each of ΔE00 ≥ tOld to the old colour and ΔE00 ≥ tSkin
/// to the skin, ties by Σ CH; both distances are also required of every proposal (a colour that
/// shows is the point), minKeyContrast from every other key's prediction, and minSeparation
/// from what the picked key shows now (`reports[picked].predicted`: never the colour it has),
/// and, for a chromatic key, minChromaShare of the gamut's chroma. The best `count`, at least
/// minSeparation apart. Fails with a message when
/// the key is out of range or no colour of the gamut meets the thresholds.
Result<std::vector<Proposal>> proposeReplacements(const std::vector<Rgb>& keyColours, const std::vector<Lab>& keyDesignLab,
                                                  const std::vector<KeyReport>& reports, int picked,
                                                  const SkinGamutSamples& gamut, const Lab& skin,
                                                  const ProposalOptions& options = {});

/// The keys' colours with a project's edits applied (each edit's `from` matched to the key drawn
/// in that colour, within 3 ΔE00); the edits that match no key are listed in `unmatched`.
std::vector<Rgb> coloursWithEdits(const DesignPalette& palette, const std::vector<ColourEdit>& edits,
                                  std::vector<std::string>* unmatched = nullptr);
/// The design with the edits applied (fits the palette; the design itself when there are none).
Result<Image> applyColourEdits(std::shared_ptr<const Image> design, const std::vector<ColourEdit>& edits,
                               std::vector<std::string>* unmatched = nullptr);

} // namespace skinscreen
