#pragma once
// Skin replication (method §9, the medical / prosthetic application): a photographed skin region
// (a birthmark, a scar's surroundings, areola or vitiligo camouflage) reproduced on a skin-toned
// sheet or on the client's skin. The photo, white-balanced on a reference in it, is the target;
// every pixel is separated colorimetrically (HPMINDE: reachable colours are kept, the others go
// to the nearest reachable colour of their hue plane), and the prediction is compared with the
// photo pixel by pixel in ΔE00. Pixels darker than the gamut's L*min are shadows the inks cannot
// reach (the paper: 3.32 / 4.6 / 22 overall, 0.68 / 1.34 / 5 outside them): they are counted
// apart.

#include <skinscreen/colorimetry/color.h>
#include <skinscreen/common/result.h>
#include <skinscreen/common/runcontrol.h>
#include <skinscreen/io/image.h>
#include <skinscreen/km/device.h>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace skinscreen {

/// The photo with its white point adapted to D65 by Bradford: the reference's chromaticity
/// becomes neutral at its own luminance (as pick-from-photo does for one colour).
Result<Image> whiteBalanced(const Image& photo, const Rgb& whiteReference);

struct ReplicationStats {
    std::size_t pixels = 0;       ///< opaque pixels compared
    double mean = 0, std = 0, max = 0;
    /// The same over the pixels at or above the gamut's L*min (the reachable ones).
    double meanReachable = 0, stdReachable = 0, maxReachable = 0;
    double unreachableShare = 0;  ///< share of the pixels below L*min
    double lightnessMin = 0;      ///< the gamut's L*min on the substrate
};

struct Replication {
    Image target;                 ///< the photo as replicated (white-balanced)
    Image predicted;              ///< what the healed tattoo shows, per pixel
    std::vector<float> deltaE00;  ///< per pixel: predicted against the target (0 for transparent pixels)
    std::vector<std::uint8_t> unreachable; ///< per pixel: 1 where the target is below L*min
    ReplicationStats stats;
};

struct ReplicationOptions {
    std::optional<Rgb> whiteReference; ///< the photo's colour of a white or grey card
    int threads = 0;                   ///< 0: one per core
    RunControl run; ///< cancels the replication and hears the share of the colours separated
};

/// Replicates a photo on a substrate. Each distinct 8-bit colour is separated once (exactly,
/// through the preview pipeline with HPMINDE; a skin photo has far fewer colours than pixels).
Result<Replication> replicateSkin(const Image& photo, const Device& device, const Substrate& substrate,
                                  const ReplicationOptions& options = {});

/// The statistics of a ΔE00 map against its target (exposed for the studio and the tests).
ReplicationStats replicationStats(const Image& target, const std::vector<float>& deltaE00, double lightnessMin,
                                  std::vector<std::uint8_t>* unreachable = nullptr);

} // namespace skinscreen
