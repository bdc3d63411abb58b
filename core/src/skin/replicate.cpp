#include <skinscreen/skin/replicate.h>

#include <skinscreen/gamut/gamutdescriptor.h>
#include <skinscreen/km/mixing.h>
#include <skinscreen/lut/previewpipeline.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <unordered_map>

namespace skinscreen {

Result<Image> whiteBalanced(const Image& photo, const Rgb& ref) {
    for (double v : {ref.r, ref.g, ref.b})
        if (!std::isfinite(v) || v < 0 || v > 1) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the white reference is not an sRGB colour (0-1)"));
    const Xyz r = linearSrgbToXyz(srgbDecode(ref));
    if (!(r.Y > 1.0)) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the white reference is black; pick a white or grey card in the photo"));
    const Xyz source{r.X / r.Y * 100.0, 100.0, r.Z / r.Y * 100.0};
    Image out = photo;
    for (std::size_t i = 0; i < out.pixelCount(); ++i) {
        float* p = out.rgba.data() + 4 * i;
        const Xyz x = bradfordAdapt(linearSrgbToXyz(srgbDecode(Rgb{p[0], p[1], p[2]})), source, kD65WhiteSrgb);
        const Rgb e = srgbEncode(xyzToLinearSrgb(x));
        p[0] = float(std::clamp(e.r, 0.0, 1.0)), p[1] = float(std::clamp(e.g, 0.0, 1.0)), p[2] = float(std::clamp(e.b, 0.0, 1.0));
    }
    return out;
}

ReplicationStats replicationStats(const Image& target, const std::vector<float>& dE, double lMin, std::vector<std::uint8_t>* unreachable) {
    ReplicationStats s;
    s.lightnessMin = lMin;
    if (unreachable) unreachable->assign(target.pixelCount(), 0);
    double sum = 0, sum2 = 0, sumR = 0, sum2R = 0;
    std::size_t reach = 0;
    for (std::size_t i = 0; i < target.pixelCount() && i < dE.size(); ++i) {
        const float* p = target.rgba.data() + 4 * i;
        if (!(p[3] > 0.5f)) continue;
        const double d = dE[i];
        ++s.pixels, sum += d, sum2 += d * d, s.max = std::max(s.max, d);
        if (srgbToLab({p[0], p[1], p[2]}).L < lMin) {
            if (unreachable) (*unreachable)[i] = 1;
            continue;
        }
        ++reach, sumR += d, sum2R += d * d, s.maxReachable = std::max(s.maxReachable, d);
    }
    if (s.pixels) {
        s.mean = sum / double(s.pixels);
        s.std = std::sqrt(std::max(0.0, sum2 / double(s.pixels) - s.mean * s.mean));
        s.unreachableShare = double(s.pixels - reach) / double(s.pixels);
    }
    if (reach) {
        s.meanReachable = sumR / double(reach);
        s.stdReachable = std::sqrt(std::max(0.0, sum2R / double(reach) - s.meanReachable * s.meanReachable));
    }
    return s;
}

Result<Replication> replicateSkin(const Image& photo, const Device& device, const Substrate& substrate, const ReplicationOptions& o) {
    if (photo.empty() || photo.rgba.size() != photo.pixelCount() * 4) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the photo is empty"));
    Replication r;
    if (o.whiteReference) {
        auto wb = whiteBalanced(photo, *o.whiteReference);
        if (!wb) return wb.error();
        r.target = std::move(*wb);
    } else {
        r.target = photo;
    }
    // Colorimetric: reachable colours are kept (HPMINDE), so a skin that can be matched is. The
    // gamut descriptor first, cancellably (it is most of the pipeline's construction).
    auto gamut = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(device, substrate, o.run.cancelFlag()));
    if (o.run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the replication was cancelled"));
    const PreviewPipeline pipe(device, substrate, MappingStrategy::Hpminde, {}, gamut);
    const double lMin = pipe.gamut().lightnessMin();
    // The distinct 8-bit colours, each separated once.
    auto key = [](const float* p) {
        auto q = [](float v) { return std::uint32_t(std::lround(std::clamp(v, 0.f, 1.f) * 255)); };
        return q(p[0]) << 16 | q(p[1]) << 8 | q(p[2]);
    };
    std::unordered_map<std::uint32_t, std::uint32_t> index;
    std::vector<std::uint32_t> colours;
    std::vector<std::uint32_t> pixelColour(r.target.pixelCount(), UINT32_MAX);
    for (std::size_t i = 0; i < r.target.pixelCount(); ++i) {
        const float* p = r.target.rgba.data() + 4 * i;
        if (!(p[3] > 0.5f)) continue;
        const std::uint32_t k = key(p);
        auto [it, added] = index.emplace(k, std::uint32_t(colours.size()));
        if (added) colours.push_back(k);
        pixelColour[i] = it->second;
    }
    std::vector<Lab> predicted(colours.size());
    std::vector<float> dE(colours.size());
    const unsigned threads = o.threads > 0 ? unsigned(o.threads) : std::max(1u, std::thread::hardware_concurrency());
    std::atomic<std::size_t> next{0}, done{0};
    auto chunk = [&](std::size_t c) {
        for (std::size_t j = c; j < std::min(colours.size(), c + 64); ++j) {
            const std::uint32_t k = colours[j];
            const Lab target = srgbToLab({(k >> 16 & 255) / 255.0, (k >> 8 & 255) / 255.0, (k & 255) / 255.0});
            const PipelineColour pc = pipe.evaluate(target);
            predicted[j] = pc.predicted;
            dE[j] = float(deltaE2000(pc.predicted, target));
        }
        done += 64;
    };
    auto work = [&](bool report) {
        for (std::size_t c; (c = next.fetch_add(64)) < colours.size();) {
            if (o.run.cancelled()) return;
            chunk(c);
            if (report)
                o.run.report(std::min(1.0, double(done.load()) / double(std::max<std::size_t>(1, colours.size()))));
        }
    };
    {
        // Plain threads over chunks of colours (the core has no Qt pool); the calling thread
        // works too and reports the progress.
        std::vector<std::thread> pool;
        for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, false);
        work(true);
        for (std::thread& t : pool) t.join();
    }
    if (o.run.cancelled()) return makeError(ErrorCode::Cancelled, SKS_MSG("the replication was cancelled"));
    r.predicted = r.target;
    r.deltaE00.assign(r.target.pixelCount(), 0.f);
    const Rgb skin = labToSrgb(Mixer(device, substrate, Colorimeter()).substrateLab());
    for (std::size_t i = 0; i < r.target.pixelCount(); ++i) {
        float* q = r.predicted.rgba.data() + 4 * i;
        if (pixelColour[i] == UINT32_MAX) { // transparent: the bare skin
            q[0] = float(skin.r), q[1] = float(skin.g), q[2] = float(skin.b), q[3] = 1;
            continue;
        }
        const Rgb e = labToSrgb(predicted[pixelColour[i]]);
        q[0] = float(std::clamp(e.r, 0.0, 1.0)), q[1] = float(std::clamp(e.g, 0.0, 1.0)), q[2] = float(std::clamp(e.b, 0.0, 1.0)), q[3] = 1;
        r.deltaE00[i] = dE[pixelColour[i]];
    }
    r.stats = replicationStats(r.target, r.deltaE00, lMin, &r.unreachable);
    return r;
}

} // namespace skinscreen
