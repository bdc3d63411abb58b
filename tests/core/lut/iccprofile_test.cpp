// The ICC output profile: LittleCMS opens it, its tags are the ones ICC.1 requires of an output
// profile, the forward tables are the model, the inverse tables invert it, and a soft proof
// through it with LittleCMS shows what the studio's preview shows.
#include <skinscreen/library/library.h>
#include <skinscreen/lut/iccprofile.h>

#include <gtest/gtest.h>
#include <lcms2.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>

using namespace skinscreen;

namespace {

constexpr Xyz kD50{96.42, 100.0, 82.49};

struct Profile {
    cmsHPROFILE h = nullptr;
    explicit Profile(const std::string& bytes)
        : h(cmsOpenProfileFromMem(bytes.data(), static_cast<cmsUInt32Number>(bytes.size()))) {}
    ~Profile() { if (h) cmsCloseProfile(h); }
};

// One pipeline and profile per (skin, strategy, device), built once: the gamut takes a second.
struct Built {
    std::unique_ptr<PreviewPipeline> pipeline;
    std::string bytes;
    bool whiteIsSkin = true;
    Xyz white;
};
const Built& built(const std::string& skin, MappingStrategy strategy = MappingStrategy::Direct,
                   const Device& device = referenceDevice(), const std::string& key = "reference") {
    static std::map<std::string, Built> cache;
    const std::string k = skin + "/" + toString(strategy) + "/" + key;
    auto it = cache.find(k);
    if (it != cache.end())
        return it->second;
    Built b;
    b.pipeline = std::make_unique<PreviewPipeline>(device, *findSubstrate(skin), strategy);
    IccProfileBuilder builder(*b.pipeline);
    EXPECT_TRUE(builder.evaluate(0, builder.nodeCount()));
    auto bytes = builder.build();
    EXPECT_TRUE(bytes.ok()) << (bytes.ok() ? "" : bytes.error().message);
    b.bytes = bytes.ok() ? *bytes : std::string();
    b.whiteIsSkin = builder.whiteIsBareSkin();
    b.white = builder.mediaWhiteD50();
    return cache.emplace(k, std::move(b)).first->second;
}

Lab lcmsLab(const cmsCIELab& l) { return Lab{l.L, l.a, l.b}; }

std::string tagText(cmsHPROFILE h, cmsTagSignature sig) {
    auto* mlu = static_cast<cmsMLU*>(cmsReadTag(h, sig));
    if (!mlu)
        return {};
    char buf[512] = {};
    cmsMLUgetASCII(mlu, "en", "US", buf, sizeof buf);
    return buf;
}

// The model's colour of device values, absolute, as CIELAB D50.
Lab modelAbsoluteD50(const PreviewPipeline& p, const double* v) {
    return xyzToLab(modelLabToAbsoluteD50(p.mixer().lab(concentrationsOfDeviceValues(p.device(), v))), kD50);
}

} // namespace

TEST(IccProfile, OpensWithEveryTagAnOutputProfileNeeds) {
    const Built& b = built("monk-05");
    Profile prof(b.bytes);
    ASSERT_NE(prof.h, nullptr);
    EXPECT_EQ(cmsGetDeviceClass(prof.h), cmsSigOutputClass);
    EXPECT_EQ(cmsGetColorSpace(prof.h), cmsSigCmykData);
    EXPECT_EQ(cmsGetPCS(prof.h), cmsSigLabData);
    EXPECT_NEAR(cmsGetProfileVersion(prof.h), 4.3, 1e-6);
    // ICC.1:2022 §9.2 (output profiles): desc, cprt, wtpt, A2B0–2, B2A0–2, gamt; chad as the
    // measurement was not under D50; clrt for the inks' names.
    for (cmsTagSignature sig : {cmsSigProfileDescriptionTag, cmsSigCopyrightTag, cmsSigMediaWhitePointTag,
                                cmsSigChromaticAdaptationTag, cmsSigAToB0Tag, cmsSigAToB1Tag, cmsSigAToB2Tag,
                                cmsSigBToA0Tag, cmsSigBToA1Tag, cmsSigBToA2Tag, cmsSigGamutTag,
                                cmsSigColorantTableTag, cmsSigDeviceMfgDescTag, cmsSigDeviceModelDescTag}) {
        EXPECT_TRUE(cmsIsTag(prof.h, sig)) << std::hex << sig;
        EXPECT_NE(cmsReadTag(prof.h, sig), nullptr) << std::hex << sig;
    }
    for (int intent : {INTENT_PERCEPTUAL, INTENT_RELATIVE_COLORIMETRIC, INTENT_SATURATION, INTENT_ABSOLUTE_COLORIMETRIC}) {
        EXPECT_TRUE(cmsIsIntentSupported(prof.h, intent, LCMS_USED_AS_INPUT)) << intent;
        EXPECT_TRUE(cmsIsIntentSupported(prof.h, intent, LCMS_USED_AS_OUTPUT)) << intent;
    }
    const std::string desc = tagText(prof.h, cmsSigProfileDescriptionTag);
    EXPECT_NE(desc.find(referenceDevice().name), std::string::npos) << desc;
    EXPECT_NE(desc.find("Monk 5"), std::string::npos) << desc;
    EXPECT_NE(desc.find("direct"), std::string::npos) << desc;
    EXPECT_FALSE(tagText(prof.h, cmsSigCopyrightTag).empty());
    // The colorant table names the inks in order.
    auto* clrt = static_cast<cmsNAMEDCOLORLIST*>(cmsReadTag(prof.h, cmsSigColorantTableTag));
    ASSERT_EQ(cmsNamedColorCount(clrt), 4u);
    for (int p = 0; p < 4; ++p) {
        char name[256] = {};
        cmsNamedColorInfo(clrt, static_cast<cmsUInt32Number>(p), name, nullptr, nullptr, nullptr, nullptr);
        EXPECT_EQ(std::string(name), referenceDevice().inks[static_cast<std::size_t>(p)].name);
    }
    // The profile ID is the MD5 of the profile (ICC.1 §7.2.18): recomputing it gives the same.
    cmsUInt8Number id[16], again[16];
    cmsGetHeaderProfileID(prof.h, id);
    EXPECT_TRUE(std::any_of(id, id + 16, [](cmsUInt8Number x) { return x != 0; }));
    ASSERT_TRUE(cmsMD5computeID(prof.h));
    cmsGetHeaderProfileID(prof.h, again);
    EXPECT_TRUE(std::equal(id, id + 16, again));
    // On a light skin the media white is the bare skin, adapted to D50.
    EXPECT_TRUE(b.whiteIsSkin);
    const auto* wtpt = static_cast<const cmsCIEXYZ*>(cmsReadTag(prof.h, cmsSigMediaWhitePointTag));
    const Xyz skin = modelLabToAbsoluteD50(b.pipeline->substrateLab());
    EXPECT_NEAR(wtpt->X * 100, skin.X, 0.01);
    EXPECT_NEAR(wtpt->Y * 100, skin.Y, 0.01);
    EXPECT_NEAR(wtpt->Z * 100, skin.Z, 0.01);
}

TEST(IccProfile, AbsoluteColorimetricGivesTheModelsColours) {
    // Random device values the machine can deposit (Σ c ≤ 1: the ink limit), through the A2B
    // table (LittleCMS, absolute colorimetric) against the model itself (Eq. 1–3). Beyond the
    // limit the table continues the model (no values to agree with) and stays finite.
    for (const std::string skin : {"monk-02", "monk-05", "monk-09"}) {
        const Built& b = built(skin);
        Profile prof(b.bytes);
        ASSERT_NE(prof.h, nullptr);
        cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
        cmsHTRANSFORM t = cmsCreateTransform(prof.h, TYPE_CMYK_16, lab, TYPE_Lab_DBL, INTENT_ABSOLUTE_COLORIMETRIC,
                                             cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        ASSERT_NE(t, nullptr);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0, 1);
        double worst = 0, sum = 0;
        const int n = 600;
        int beyond = 0;
        for (int i = 0; i < n;) {
            double v[4];
            cmsUInt16Number in[4];
            double inks = 0;
            for (int p = 0; p < 4; ++p) {
                in[p] = static_cast<cmsUInt16Number>(std::lround(u(rng) * 65535));
                v[p] = in[p] / 65535.0;
                inks += v[p] * referenceDevice().maxConcentration(p);
            }
            cmsCIELab got;
            cmsDoTransform(t, in, &got, 1);
            if (inks > 1.0) {
                EXPECT_TRUE(std::isfinite(got.L) && std::isfinite(got.a) && std::isfinite(got.b));
                ++beyond;
                continue;
            }
            ++i;
            const double d = deltaE2000(lcmsLab(got), modelAbsoluteD50(*b.pipeline, v));
            worst = std::max(worst, d);
            sum += d;
        }
        EXPECT_LT(worst, 0.5) << skin;
        EXPECT_GT(beyond, 100); // the cube beyond the limit was sampled too
        RecordProperty(skin + "_a2b_worst_dE00", std::to_string(worst));
        std::printf("%s: A2B vs model mean %.3f, worst %.3f dE00 (%s media white)\n", skin.c_str(), sum / n, worst,
                    b.whiteIsSkin ? "skin" : "lightest ink");
        cmsDeleteTransform(t);
        cmsCloseProfile(lab);
    }
}

TEST(IccProfile, OnADarkSkinTheLightestInkIsTheMediaWhiteSoNothingIsClipped) {
    // On Monk 9 yellow ink is lighter than the skin: with the skin as media white those colours
    // would need L* > 100 in the PCS. The media white is the skin's colour made as light as the
    // lightest ink colour, and absolute colorimetric colours stay the model's (the test above,
    // monk-09).
    const Built& b = built("monk-09");
    EXPECT_FALSE(b.whiteIsSkin);
    const Xyz skin = modelLabToAbsoluteD50(b.pipeline->substrateLab());
    EXPECT_GT(b.white.Y, skin.Y * 1.5);
    EXPECT_NEAR(b.white.X / b.white.Y, skin.X / skin.Y, 1e-9); // the skin's chromaticity
    EXPECT_NEAR(b.white.Z / b.white.Y, skin.Z / skin.Y, 1e-9);
    Profile prof(b.bytes);
    EXPECT_NE(tagText(prof.h, cmsSigDeviceModelDescTag).find("lightest ink colour"), std::string::npos);
}

TEST(IccProfile, ColorimetricRoundTripReturnsInGamutColours) {
    // In-gamut colours (random mixtures within the machine's limits), media-relative Lab →
    // device (B2A1) → Lab (A2B1), with LittleCMS at relative colorimetric.
    for (const std::string skin : {"monk-02", "monk-05", "monk-09"}) {
        const Built& b = built(skin);
        Profile prof(b.bytes);
        cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
        cmsHTRANSFORM toDevice = cmsCreateTransform(lab, TYPE_Lab_DBL, prof.h, TYPE_CMYK_16,
                                                    INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        cmsHTRANSFORM toLab = cmsCreateTransform(prof.h, TYPE_CMYK_16, lab, TYPE_Lab_DBL, INTENT_RELATIVE_COLORIMETRIC,
                                                 cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        ASSERT_NE(toDevice, nullptr);
        ASSERT_NE(toLab, nullptr);
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::vector<double> errors;
        while (errors.size() < 400) {
            double v[4];
            for (double& x : v)
                x = u(rng);
            const Concentrations c = concentrationsOfDeviceValues(b.pipeline->device(), v);
            if (c.sum() > 0.95)
                continue; // at the ink limit the colour is on the gamut's boundary
            const Lab rel = relativePcsLab(modelLabToAbsoluteD50(b.pipeline->mixer().lab(c)), b.white);
            const cmsCIELab in{rel.L, rel.a, rel.b};
            cmsUInt16Number dev[4];
            cmsCIELab back;
            cmsDoTransform(toDevice, &in, dev, 1);
            cmsDoTransform(toLab, dev, &back, 1);
            errors.push_back(deltaE2000(rel, lcmsLab(back)));
        }
        std::sort(errors.begin(), errors.end());
        const double p95 = errors[errors.size() * 95 / 100], worst = errors.back();
        std::printf("%s: colorimetric round trip median %.3f, p95 %.3f, worst %.3f dE00\n", skin.c_str(),
                    errors[errors.size() / 2], p95, worst);
        EXPECT_LT(p95, 0.5) << skin;
        EXPECT_LT(worst, 1.0) << skin;
        cmsDeleteTransform(toDevice);
        cmsDeleteTransform(toLab);
        cmsCloseProfile(lab);
    }
}

TEST(IccProfile, PerceptualSoftProofShowsWhatTheStudiosPreviewShows) {
    // What Krita or GIMP do with Proof Setup: sRGB → the profile (perceptual) → display, the
    // proof absolute colorimetric. Against the studio's own pipeline for the same colour.
    for (MappingStrategy strategy : {MappingStrategy::Direct, MappingStrategy::Sgck}) {
        const Built& b = built("monk-05", strategy);
        Profile prof(b.bytes);
        cmsHPROFILE srgb = cmsCreate_sRGBProfile();
        cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
        cmsHTRANSFORM proof = cmsCreateProofingTransform(srgb, TYPE_RGB_DBL, lab, TYPE_Lab_DBL, prof.h, INTENT_PERCEPTUAL,
                                                         INTENT_ABSOLUTE_COLORIMETRIC,
                                                         cmsFLAGS_SOFTPROOFING | cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        ASSERT_NE(proof, nullptr);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> u(0, 1);
        std::vector<double> errors;
        for (int i = 0; i < 300; ++i) {
            const double rgb[3] = {u(rng), u(rng), u(rng)};
            cmsCIELab got;
            cmsDoTransform(proof, rgb, &got, 1);
            const Lab studio = xyzToLab(modelLabToAbsoluteD50(b.pipeline->evaluate(srgbToLab(Rgb{rgb[0], rgb[1], rgb[2]})).predicted), kD50);
            errors.push_back(deltaE2000(lcmsLab(got), studio));
        }
        std::sort(errors.begin(), errors.end());
        const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
        std::printf("%s: soft proof vs preview median %.3f, p95 %.3f, worst %.3f dE00\n", toString(strategy).c_str(),
                    median, p95, errors.back());
        EXPECT_LT(median, 0.5) << toString(strategy);
        EXPECT_LT(p95, 1.5) << toString(strategy);
        cmsDeleteTransform(proof);
        cmsCloseProfile(srgb);
        cmsCloseProfile(lab);
    }
}

TEST(IccProfile, TheGamutTagSaysWhichColoursCannotShow) {
    const Built& b = built("monk-05");
    Profile prof(b.bytes);
    auto* gamt = static_cast<cmsPipeline*>(cmsReadTag(prof.h, cmsSigGamutTag));
    ASSERT_NE(gamt, nullptr);
    auto outside = [&](const Lab& relative) {
        const cmsCIELab l{relative.L, relative.a, relative.b};
        cmsUInt16Number in[3], out[1];
        cmsFloat2LabEncoded(in, &l);
        cmsPipelineEval16(in, out, gamt);
        return out[0];
    };
    // An ink mixture is inside; a vivid sRGB blue is far outside any skin's gamut.
    const double v[4] = {0.5, 0.3, 0.2, 0.1};
    const Lab inside = relativePcsLab(modelLabToAbsoluteD50(b.pipeline->mixer().lab(concentrationsOfDeviceValues(referenceDevice(), v))), b.white);
    EXPECT_EQ(outside(inside), 0);
    const Lab blue = relativePcsLab(modelLabToAbsoluteD50(srgbToLab(Rgb{0.1, 0.2, 1.0})), b.white);
    EXPECT_GT(outside(blue), 30000);
}

TEST(IccProfile, AnNColourDeviceGivesAnNColourProfile) {
    // Five inks (the reference set and a second magenta): 5CLR, five colorants, A2B still the model.
    Device five = referenceDevice();
    Ink extra = five.inks[1];
    extra.id = "R";
    extra.name = "Rose";
    five.inks.push_back(extra);
    const Built& b = built("monk-05", MappingStrategy::Direct, five, "five");
    Profile prof(b.bytes);
    ASSERT_NE(prof.h, nullptr);
    EXPECT_EQ(cmsGetColorSpace(prof.h), cmsSig5colorData);
    auto* clrt = static_cast<cmsNAMEDCOLORLIST*>(cmsReadTag(prof.h, cmsSigColorantTableTag));
    EXPECT_EQ(cmsNamedColorCount(clrt), 5u);
    auto* a2b = static_cast<cmsPipeline*>(cmsReadTag(prof.h, cmsSigAToB1Tag));
    ASSERT_NE(a2b, nullptr);
    EXPECT_EQ(cmsPipelineInputChannels(a2b), 5u);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    double worst = 0;
    for (int i = 0; i < 300;) {
        double v[5], inks = 0;
        cmsUInt16Number in[5], out[3];
        for (int p = 0; p < 5; ++p) {
            in[p] = static_cast<cmsUInt16Number>(std::lround(u(rng) * 65535));
            v[p] = in[p] / 65535.0;
            inks += v[p] * five.maxConcentration(p);
        }
        if (inks > 1.0)
            continue; // beyond the ink limit
        ++i;
        cmsPipelineEval16(in, out, a2b);
        cmsCIELab rel;
        cmsLabEncoded2Float(&rel, out);
        const Xyz abs = absoluteFromRelativePcs(lcmsLab(rel), b.white);
        worst = std::max(worst, deltaE2000(xyzToLab(abs, kD50), modelAbsoluteD50(*b.pipeline, v)));
    }
    std::printf("five inks: A2B vs model worst %.3f dE00\n", worst);
    EXPECT_LT(worst, 0.75);
}

TEST(IccProfile, RefusesGridsItCannotWrite) {
    const Built& b = built("monk-05");
    IccProfileOptions tiny;
    tiny.inverseGridPoints = 4;
    EXPECT_FALSE(buildIccProfile(*b.pipeline, tiny).ok());
    IccProfileOptions huge;
    huge.forwardGridPoints = 255;
    const auto r = buildIccProfile(*b.pipeline, huge);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::TooLarge);
    std::atomic<bool> cancel{true};
    const auto c = buildIccProfile(*b.pipeline, {}, &cancel);
    ASSERT_FALSE(c.ok());
    EXPECT_EQ(c.error().code, ErrorCode::Cancelled);
}

TEST(IccProfile, TheFileIsValidByteForByteAgainstIcc1) {
    // A check of the file's structure written from ICC.1:2022 itself, not through LittleCMS's
    // reader: header fields, the tag table, each tag's type, alignment and extent.
    const Built& b = built("monk-05");
    const std::string& f = b.bytes;
    ASSERT_GE(f.size(), 132u);
    auto u8 = [&](std::size_t at) { return static_cast<std::uint32_t>(static_cast<unsigned char>(f[at])); };
    auto be32 = [&](std::size_t at) { return u8(at) << 24 | u8(at + 1) << 16 | u8(at + 2) << 8 | u8(at + 3); };
    auto sig = [&](std::size_t at) { return f.substr(at, 4); };
    auto s15 = [&](std::size_t at) { return static_cast<std::int32_t>(be32(at)) / 65536.0; };
    EXPECT_EQ(be32(0), f.size()) << "profile size";
    EXPECT_EQ(f.size() % 4, 0u) << "padded to 4 bytes";
    EXPECT_EQ(be32(8), 0x04300000u) << "version 4.3";
    EXPECT_EQ(sig(12), "prtr");
    EXPECT_EQ(sig(16), "CMYK");
    EXPECT_EQ(sig(20), "Lab ");
    EXPECT_EQ(sig(36), "acsp");
    EXPECT_EQ(be32(64), 0u) << "rendering intent: perceptual";
    EXPECT_NEAR(s15(68), 0.9642, 1e-4);
    EXPECT_NEAR(s15(72), 1.0, 1e-4);
    EXPECT_NEAR(s15(76), 0.8249, 1e-4);
    for (std::size_t i = 100; i < 128; ++i)
        EXPECT_EQ(f[i], 0) << "reserved header byte " << i;
    const std::uint32_t count = be32(128);
    ASSERT_GT(count, 0u);
    ASSERT_LE(128 + 4 + 12 * std::size_t(count), f.size());
    std::map<std::string, std::pair<std::uint32_t, std::uint32_t>> tags;
    for (std::uint32_t t = 0; t < count; ++t) {
        const std::size_t e = 132 + 12 * std::size_t(t);
        const std::string name = sig(e);
        const std::uint32_t offset = be32(e + 4), size = be32(e + 8);
        EXPECT_EQ(offset % 4, 0u) << name << " starts on a 4-byte boundary";
        EXPECT_GE(offset, 132 + 12 * count) << name << " after the tag table";
        EXPECT_LE(std::size_t(offset) + size, f.size()) << name << " inside the file";
        EXPECT_TRUE(tags.emplace(name, std::make_pair(offset, size)).second) << name << " once";
        if (std::size_t(offset) + 8 <= f.size())
            EXPECT_EQ(be32(offset + 4), 0u) << name << ": reserved bytes after the type";
    }
    // Tags may share their data (links) but otherwise must not overlap.
    for (const auto& [a, ra] : tags)
        for (const auto& [c, rc] : tags)
            if (a < c && ra != rc)
                EXPECT_TRUE(ra.first + ra.second <= rc.first || rc.first + rc.second <= ra.first) << a << " overlaps " << c;
    const std::map<std::string, std::string> typeOf = {
        {"desc", "mluc"}, {"cprt", "mluc"}, {"dmnd", "mluc"}, {"dmdd", "mluc"}, {"wtpt", "XYZ "}, {"chad", "sf32"},
        {"A2B0", "mAB "}, {"A2B1", "mAB "}, {"A2B2", "mAB "}, {"B2A0", "mBA "}, {"B2A1", "mBA "}, {"B2A2", "mBA "},
        {"gamt", "mBA "}, {"clrt", "clrt"}};
    for (const auto& [name, type] : typeOf) {
        ASSERT_TRUE(tags.count(name)) << "required tag " << name;
        EXPECT_EQ(sig(tags[name].first), type) << name;
    }
    // The forward tables are one table linked thrice, the saturation table the perceptual one.
    EXPECT_EQ(tags["A2B1"], tags["A2B0"]);
    EXPECT_EQ(tags["A2B2"], tags["A2B0"]);
    EXPECT_EQ(tags["B2A2"], tags["B2A0"]);
    EXPECT_NE(tags["B2A1"], tags["B2A0"]);
    // mAB: 4 inputs, 3 outputs; mBA: 3 inputs, 4 outputs (1 for the gamut tag).
    EXPECT_EQ(u8(tags["A2B0"].first + 8), 4u);
    EXPECT_EQ(u8(tags["A2B0"].first + 9), 3u);
    EXPECT_EQ(u8(tags["B2A1"].first + 8), 3u);
    EXPECT_EQ(u8(tags["B2A1"].first + 9), 4u);
    EXPECT_EQ(u8(tags["gamt"].first + 9), 1u);
    // chad is Bradford from D65 to D50: it takes the sRGB D65 white to D50.
    const std::size_t c = tags["chad"].first + 8;
    double m[9];
    for (int i = 0; i < 9; ++i)
        m[i] = s15(c + 4 * std::size_t(i));
    const double w[3] = {kD65WhiteSrgb.X / 100, kD65WhiteSrgb.Y / 100, kD65WhiteSrgb.Z / 100};
    EXPECT_NEAR(m[0] * w[0] + m[1] * w[1] + m[2] * w[2], 0.9642, 2e-4);
    EXPECT_NEAR(m[3] * w[0] + m[4] * w[1] + m[5] * w[2], 1.0, 2e-4);
    EXPECT_NEAR(m[6] * w[0] + m[7] * w[1] + m[8] * w[2], 0.8249, 2e-4);
}

TEST(IccProfile, TheShaperIsMonotoneAndInvertsItself) {
    for (const auto& [lo, hi] : {std::pair{0.0, 1.0}, std::pair{0.0, 0.4}, std::pair{0.45, 1.0}, std::pair{0.4, 0.62}}) {
        const PcsShaper s = PcsShaper::spanning(lo, hi, 33);
        double last = -1;
        for (int i = 0; i <= 1000; ++i) {
            const double x = i / 1000.0, t = s.forward(x);
            EXPECT_GE(t, last) << lo << " " << hi << " at " << x;
            EXPECT_NEAR(s.inverse(t), x, 1e-12) << lo << " " << hi << " at " << x;
            last = t;
        }
        EXPECT_DOUBLE_EQ(s.forward(0), 0);
        EXPECT_DOUBLE_EQ(s.forward(1), 1);
        // All but two nodes at each end inside [lo, hi].
        if (lo > 0)
            EXPECT_NEAR(s.inverse(2.0 / 32), lo, 1e-12);
        if (hi < 1)
            EXPECT_NEAR(s.inverse(30.0 / 32), hi, 1e-12);
    }
}

TEST(IccProfile, NamesOutsideAsciiReachTheTextTagsIntact) {
    // The description is UTF-8 in the studio and wchar_t in LittleCMS (iconv between them).
    Device device = referenceDevice();
    device.name = "Encres spéciales Ω — Größe 5";
    const Built& b = built("monk-05", MappingStrategy::Direct, device, "non-ascii");
    Profile prof(b.bytes);
    ASSERT_NE(prof.h, nullptr);
    auto* mlu = static_cast<cmsMLU*>(cmsReadTag(prof.h, cmsSigProfileDescriptionTag));
    ASSERT_NE(mlu, nullptr);
    wchar_t buf[512] = {};
    cmsMLUgetWide(mlu, "en", "US", buf, sizeof buf);
    EXPECT_NE(std::wstring(buf).find(L"Encres sp\u00e9ciales \u03a9 \u2014 Gr\u00f6\u00dfe 5"), std::wstring::npos);
}

// Issue 31, item 14: ArgyllCMS's icclib and other version 2 tools refuse a version 4 profile.
// The version 2.4 profile holds the same tables as lut16Type in the version 2 PCS encoding:
// LittleCMS reads it back with the version 4 profile's colours, forward and inverse.
TEST(IccProfile, AVersion2ProfileHasTheSameColoursAsVersion4InLut16Tables) {
    const Built& b = built("monk-05");
    IccProfileOptions o2;
    o2.version = 2;
    auto v2bytes = buildIccProfile(*b.pipeline, o2);
    ASSERT_TRUE(v2bytes.ok()) << v2bytes.error().message;
    Profile v4(b.bytes), v2(*v2bytes);
    ASSERT_NE(v2.h, nullptr);
    EXPECT_NEAR(cmsGetProfileVersion(v4.h), 4.3, 1e-9);
    EXPECT_NEAR(cmsGetProfileVersion(v2.h), 2.4, 1e-9);
    EXPECT_EQ(static_cast<unsigned char>((*v2bytes)[8]), 2) << "the header's major version byte";
    auto tagType = [](cmsHPROFILE h, cmsTagSignature sig) {
        char raw[4] = {};
        if (cmsReadRawTag(h, sig, raw, 4) < 4) return std::string();
        return std::string(raw, 4);
    };
    for (cmsTagSignature sig : {cmsSigAToB0Tag, cmsSigAToB1Tag, cmsSigAToB2Tag, cmsSigBToA0Tag, cmsSigBToA1Tag,
                                cmsSigBToA2Tag, cmsSigGamutTag})
        EXPECT_EQ(tagType(v2.h, sig), "mft2") << std::hex << sig;
    EXPECT_EQ(tagType(v4.h, cmsSigAToB0Tag), "mAB ");
    EXPECT_EQ(tagType(v2.h, cmsSigProfileDescriptionTag), "desc") << "textDescriptionType";
    EXPECT_EQ(tagType(v2.h, cmsSigCopyrightTag), "text");
    EXPECT_FALSE(cmsIsTag(v2.h, cmsSigColorantTableTag)) << "a version 4 tag";
    EXPECT_EQ(tagText(v2.h, cmsSigProfileDescriptionTag), tagText(v4.h, cmsSigProfileDescriptionTag));

    cmsHPROFILE lab = cmsCreateLab4Profile(nullptr);
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> forward, proof, inverse, againstStudio;
    for (int intent : {INTENT_ABSOLUTE_COLORIMETRIC, INTENT_RELATIVE_COLORIMETRIC}) {
        cmsHTRANSFORM a = cmsCreateTransform(v4.h, TYPE_CMYK_DBL, lab, TYPE_Lab_DBL, cmsUInt32Number(intent), cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        cmsHTRANSFORM c = cmsCreateTransform(v2.h, TYPE_CMYK_DBL, lab, TYPE_Lab_DBL, cmsUInt32Number(intent), cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        ASSERT_NE(a, nullptr);
        ASSERT_NE(c, nullptr);
        for (int i = 0; i < 300; ++i) {
            const double dev[4] = {100 * u(rng), 100 * u(rng), 100 * u(rng), 100 * u(rng)}; // LittleCMS's CMYK_DBL is 0–100
            cmsCIELab x, y;
            cmsDoTransform(a, dev, &x, 1);
            cmsDoTransform(c, dev, &y, 1);
            forward.push_back(deltaE2000(lcmsLab(x), lcmsLab(y)));
        }
        cmsDeleteTransform(a);
        cmsDeleteTransform(c);
    }
    for (int intent : {INTENT_PERCEPTUAL, INTENT_RELATIVE_COLORIMETRIC}) {
        auto proofOf = [&](cmsHPROFILE h) {
            return cmsCreateProofingTransform(srgb, TYPE_RGB_DBL, lab, TYPE_Lab_DBL, h, cmsUInt32Number(intent), INTENT_ABSOLUTE_COLORIMETRIC,
                                              cmsFLAGS_SOFTPROOFING | cmsFLAGS_NOCACHE | cmsFLAGS_NOOPTIMIZE);
        };
        cmsHTRANSFORM a = proofOf(v4.h), c = proofOf(v2.h);
        ASSERT_NE(a, nullptr);
        ASSERT_NE(c, nullptr);
        auto& into = intent == INTENT_PERCEPTUAL ? proof : inverse;
        for (int i = 0; i < 300; ++i) {
            const double rgb[3] = {u(rng), u(rng), u(rng)};
            cmsCIELab x, y;
            cmsDoTransform(a, rgb, &x, 1);
            cmsDoTransform(c, rgb, &y, 1);
            into.push_back(deltaE2000(lcmsLab(x), lcmsLab(y)));
            if (intent == INTENT_PERCEPTUAL) {
                const Lab studio = xyzToLab(modelLabToAbsoluteD50(b.pipeline->evaluate(srgbToLab(Rgb{rgb[0], rgb[1], rgb[2]})).predicted), kD50);
                againstStudio.push_back(deltaE2000(lcmsLab(y), studio));
            }
        }
        cmsDeleteTransform(a);
        cmsDeleteTransform(c);
    }
    cmsCloseProfile(lab);
    cmsCloseProfile(srgb);
    for (auto* e : {&forward, &proof, &inverse, &againstStudio}) std::sort(e->begin(), e->end());
    std::printf("v2 against v4: forward worst %.3f, perceptual proof median %.3f, p95 %.3f, worst %.3f, colorimetric proof worst %.3f dE00\n",
                forward.back(), proof[proof.size() / 2], proof[proof.size() * 95 / 100], proof.back(), inverse.back());
    EXPECT_LE(forward.back(), 0.5) << "A2B";
    // The perceptual table spans the whole PCS in 33³ cells, and LittleCMS interpolates a
    // version 2 table of Lab input otherwise than a version 4 one: single colours differ by up to
    // 1.2 ΔE00 where the mapping bends, 95 % within 0.4.
    EXPECT_LE(proof[proof.size() * 95 / 100], 0.5) << "B2A0 then A2B";
    EXPECT_LE(proof.back(), 1.5) << "B2A0 then A2B";
    EXPECT_LE(inverse.back(), 0.5) << "B2A1 then A2B";
    // And its soft proof shows what the studio shows as closely as version 4's does.
    EXPECT_LT(againstStudio[againstStudio.size() / 2], 0.5);
    EXPECT_LT(againstStudio[againstStudio.size() * 95 / 100], 1.5);

    IccProfileOptions three;
    three.version = 3;
    EXPECT_FALSE(buildIccProfile(*b.pipeline, three).ok()) << "only 2 and 4";
}
