#include <skinscreen/fabrication/jobbuilder.h>

#include <skinscreen/common/numbers.h>
#include <skinscreen/io/files.h>
#include <skinscreen/lut/separationlut.h>
#include <skinscreen/lut/previewpipeline.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace skinscreen {

Result<std::vector<int>> parseInkOrder(const std::vector<std::string>& order, const Device& device) {
    std::vector<int> idx;
    for (const std::string& id : order) {
        int found = -1;
        for (int k = 0; k < device.inkCount(); ++k)
            if (device.inks[std::size_t(k)].id == id) found = k;
        if (found < 0)
            return makeError(ErrorCode::InvalidArgument, SKS_MSG("ink order: the device has no ink '%1'", id));
        idx.push_back(found);
    }
    if (idx.empty())
        idx = lightToDarkOrder(device);
    return idx;
}

TraceFigures traceFigures(std::size_t pixels, double pitch, double spacing, double width, double sheet) {
    TraceFigures f;
    f.pixels = pixels;
    f.areaMm2 = double(pixels) * pitch * spacing;
    f.widthMm = width;
    if (width > 0) {
        // A trace of uniform width: its length is its area over its width, and its resistance
        // the sheet resistance times the squares it holds (length / width) — the thin-film rule.
        f.lengthMm = f.areaMm2 / width;
        f.squares = f.lengthMm / width;
        f.resistanceOhm = sheet > 0 ? sheet * f.squares : 0;
    }
    return f;
}

// Zhang–Suen thinning (1984, with Lü and Wang's 1986 fix that keeps diagonals) of a binary grid
// to a one-pixel skeleton, then the length of its links. Written here: thirty lines against pulling an image-processing library into the core
// for one operation (OpenImageIO has no morphological thinning).
double skeletonLengthMm(std::vector<std::uint8_t> on, int w, int h, double dx, double dy) {
    auto at = [&](int x, int y) -> int { return x < 0 || y < 0 || x >= w || y >= h ? 0 : on[std::size_t(y) * w + x]; };
    for (bool changed = true; changed;) {
        changed = false;
        for (int pass = 0; pass < 2; ++pass) {
            std::vector<std::size_t> drop;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    if (!at(x, y)) continue;
                    const int p[8] = {at(x, y - 1), at(x + 1, y - 1), at(x + 1, y), at(x + 1, y + 1),
                                      at(x, y + 1), at(x - 1, y + 1), at(x - 1, y), at(x - 1, y - 1)};
                    int b = 0, a = 0;
                    for (int k = 0; k < 8; ++k) b += p[k], a += (!p[k] && p[(k + 1) % 8]);
                    if (b < 3 || b > 6 || a != 1) continue; // b ≥ 3: Lü and Wang's fix, diagonals survive
                    if (pass == 0 ? (p[0] && p[2] && p[4]) || (p[2] && p[4] && p[6]) : (p[0] && p[2] && p[6]) || (p[0] && p[4] && p[6])) continue;
                    drop.push_back(std::size_t(y) * w + x);
                }
            for (std::size_t i : drop) on[i] = 0;
            changed |= !drop.empty();
        }
    }
    // The corners of staircases (a pixel joining an orthogonal pair that touch diagonally) go,
    // so that a slanted trace is counted along its diagonal, not around its steps.
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!at(x, y)) continue;
            const int N = at(x, y - 1), NE = at(x + 1, y - 1), E = at(x + 1, y), SE = at(x + 1, y + 1), S = at(x, y + 1),
                      SW = at(x - 1, y + 1), W = at(x - 1, y), NW = at(x - 1, y - 1);
            if (N + NE + E + SE + S + SW + W + NW > 3) continue;
            if ((N && E && !NE) || (E && S && !SE) || (S && W && !SW) || (W && N && !NW)) on[std::size_t(y) * w + x] = 0;
        }
    double L = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!at(x, y)) continue;
            if (at(x + 1, y)) L += dx;
            if (at(x, y + 1)) L += dy;
            // A diagonal link only where no straight pair already joins the two pixels.
            if (at(x + 1, y + 1) && !at(x + 1, y) && !at(x, y + 1)) L += std::hypot(dx, dy);
            if (at(x - 1, y + 1) && !at(x - 1, y) && !at(x, y + 1)) L += std::hypot(dx, dy);
        }
    return L;
}

Result<TraceFigures> addTrace(LiftoffMaps& maps, const Image& gridMask, const TraceRequest& t, const MachineProfile& profile) {
    if (gridMask.width != maps.width || gridMask.height != maps.height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the trace's mask is not on the design's machine grid"));
    if (!(t.lineWidthMm > 0) || !(t.clearanceMm >= 0) || !(t.sheetResistanceOhmPerSquare >= 0))
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("the trace's width must be positive, its clearance and sheet resistance not negative"));
    for (const std::string& id : maps.inkIds)
        if (id == t.inkId) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the trace's ink '%1' is also a colour ink", t.inkId));
    auto f = functionalInkMap(gridMask, t.inkId, t.liftoffMm, profile);
    if (!f) return f.error();
    const std::vector<float>& trace = f->liftoffMm[0];
    std::size_t pixels = 0;
    for (float v : trace) pixels += std::isfinite(v) ? 1 : 0;
    if (!pixels) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the trace's mask has no dark, opaque pixel: nothing to tattoo"));
    TraceFigures fig = traceFigures(pixels, profile.pixelPitchMm, profile.lineSpacingMm, t.lineWidthMm, t.sheetResistanceOhmPerSquare);
    // The length along the trace's centre line (area / width undercounts when the machine grid
    // rounds the width to whole rows): its skeleton, each link between skeleton pixels counted
    // with its length on the grid.
    {
        std::vector<std::uint8_t> on(trace.size());
        for (std::size_t i = 0; i < trace.size(); ++i) on[i] = std::isfinite(trace[i]) ? 1 : 0;
        const double L = skeletonLengthMm(on, maps.width, maps.height, profile.pixelPitchMm, profile.lineSpacingMm);
        if (L > 0) {
            fig.lengthMm = L;
            fig.squares = L / t.lineWidthMm;
            fig.resistanceOhm = t.sheetResistanceOhmPerSquare > 0 ? t.sheetResistanceOhmPerSquare * fig.squares : 0;
        }
    }
    // The colour inks off the trace and its clearance.
    const int rx = int(std::ceil(t.clearanceMm / profile.pixelPitchMm)), ry = int(std::ceil(t.clearanceMm / profile.lineSpacingMm));
    std::vector<std::uint8_t> keepOff(trace.size(), 0);
    for (int y = 0; y < maps.height; ++y)
        for (int x = 0; x < maps.width; ++x) {
            if (!std::isfinite(trace[std::size_t(y) * maps.width + x])) continue;
            for (int dy = -ry; dy <= ry; ++dy)
                for (int dx = -rx; dx <= rx; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= maps.width || v >= maps.height) continue;
                    const double ex = dx * profile.pixelPitchMm, ey = dy * profile.lineSpacingMm;
                    if (ex * ex + ey * ey <= t.clearanceMm * t.clearanceMm + 1e-12) keepOff[std::size_t(v) * maps.width + u] = 1;
                }
        }
    for (auto& ink : maps.liftoffMm)
        for (std::size_t i = 0; i < ink.size(); ++i)
            if (keepOff[i] && std::isfinite(ink[i])) {
                ink[i] = std::numeric_limits<float>::quiet_NaN();
                ++fig.colourPixelsCleared;
            }
    maps.inkIds.push_back(t.inkId);
    maps.inkNames.push_back(t.inkName);
    maps.liftoffMm.push_back(trace);
    return fig;
}

DesignSeparation separateDesign(const Image& g, const SeparationLut& lut, const Device& device, const std::atomic<bool>* cancel) {
    DesignSeparation s;
    s.grid = g;
    s.liftoffs = liftoffMapsFromDesign(g, lut, device, cancel, &s.concentrations); // one LUT pass for both
    return s;
}

Result<DesignSeparation> separateDesign(const Image& design, const JobRequest& r, const RunControl& run) {
    const std::atomic<bool>* cancel = run.cancelFlag();
    if (design.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the design is empty"));
    auto grid = machineGrid(design.width, design.height, r.placement, r.profile);
    if (!grid) return grid.error();
    run.report(0.05, SKS_MSG("Resampling to the machine grid"));
    const Image g = resampleArea(design, grid->columns, grid->rows);
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("job preparation cancelled"));
    run.report(0.1, SKS_MSG("Baking the separation for this skin"));
    // On the calling thread: the studio runs this inside a pool task itself. The gamut
    // descriptors first, cancellably (they are most of the pipeline's construction).
    auto gamut = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(r.device, r.substrate, cancel));
    std::shared_ptr<const GamutDescriptor> white;
    if (r.strategy == MappingStrategy::Morph && !(cancel && cancel->load()))
        white = std::make_shared<const GamutDescriptor>(GamutDescriptor::fromDevice(r.device, r.device.base, cancel));
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("job preparation cancelled"));
    const PreviewPipeline pipeline(r.device, r.substrate, r.strategy, {}, gamut, white);
    // Refined where this design's colours are, as the studio's preview is.
    const LutFocus focus = LutFocus::ofImage(g, r.lutSize);
    auto lut = bakeLut(pipeline, r.lutSize, cancel, &focus);
    if (!lut) return lut.error();
    run.report(0.5, SKS_MSG("Turning colours into liftoffs"));
    DesignSeparation s = separateDesign(g, *lut, r.device, cancel);
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("job preparation cancelled"));
    return s;
}

Result<TattooJob> buildJobFromDesign(const Image& design, const JobRequest& r, const RunControl& run, DesignSeparation* separation) {
    const std::atomic<bool>* cancel = run.cancelFlag();
    JobOptions o;
    o.designSource = r.designSource;
    o.designSha1 = designHash(design);
    o.deviceName = r.device.name;
    o.substrateId = r.substrate.id;
    o.heightMap = r.heightMap ? &*r.heightMap : nullptr;
    LiftoffMaps maps;
    if (r.functionalInk) {
        if (design.empty()) return makeError(ErrorCode::InvalidArgument, SKS_MSG("the design is empty"));
        auto grid = machineGrid(design.width, design.height, r.placement, r.profile);
        if (!grid) return grid.error();
        run.report(0.05, SKS_MSG("Resampling to the machine grid"));
        const Image g = resampleArea(design, grid->columns, grid->rows);
        auto f = functionalInkMap(g, r.functionalInk->first, r.functionalInk->second, r.profile);
        if (!f) return f.error();
        maps = std::move(*f);
        o.strategy = "functional";
    } else {
        auto order = parseInkOrder(r.inkOrder, r.device);
        if (!order) return order.error();
        auto s = separateDesign(design, r, run.part(0, 0.6));
        if (!s) return s.error();
        s->merge = mergeLiftoffsForMachine(s->liftoffs, r.device, r.substrate, r.profile, r.merge, &s->concentrations);
        maps = s->liftoffs;
        if (separation) *separation = std::move(s).value();
        o.inkOrder = *order;
        o.strategy = toString(r.strategy);
    }
    std::optional<TraceFigures> trace;
    if (r.trace && !r.functionalInk) {
        // The trace's mask on the same grid as the design, tattooed last in its own pass.
        const Image gm = resampleArea(r.trace->mask, maps.width, maps.height);
        auto f = addTrace(maps, gm, *r.trace, r.profile);
        if (!f) return f.error();
        trace = *f;
        if (!o.inkOrder.empty()) o.inkOrder.push_back(int(maps.inkIds.size()) - 1);
    }
    if (cancel && cancel->load()) return makeError(ErrorCode::Cancelled, SKS_MSG("job preparation cancelled"));
    run.report(0.6, SKS_MSG("Planning toolpaths and writing G-code"));
    auto job = buildJob(maps, r.profile, r.placement, o, cancel);
    if (job && trace) {
        JobTrace jt;
        jt.inkId = r.trace->inkId;
        jt.liftoffMm = r.trace->liftoffMm;
        jt.widthMm = trace->widthMm;
        jt.lengthMm = trace->lengthMm;
        jt.squares = trace->squares;
        jt.sheetResistanceOhmPerSquare = r.trace->sheetResistanceOhmPerSquare;
        jt.resistanceOhm = trace->resistanceOhm;
        jt.clearanceMm = r.trace->clearanceMm;
        job->trace = jt;
    }
    run.report(1.0, SKS_MSG("Done"));
    return job;
}

namespace {

// One 16-bit grey TIFF, written beside its target and renamed (never half a file).
Status writeGrey16Tiff(const std::string& path, int w, int h, const std::vector<std::uint16_t>& px, const std::string& description) {
    const std::string tmp = path + ".part.tif";
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) return makeError(ErrorCode::IoError, SKS_MSG("cannot write TIFF files (%1)", OIIO::geterror()));
    OIIO::ImageSpec spec(w, h, 1, OIIO::TypeDesc::UINT16);
    spec.attribute("ImageDescription", description);
    spec.attribute("Software", "Skin-Screen Studio");
    spec.attribute("compression", "zip");
    if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::UINT16, px.data()) || !out->close()) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        return makeError(ErrorCode::IoError, SKS_MSG("cannot write '%1': %2", path, out->geterror()));
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return makeError(ErrorCode::IoError, SKS_MSG("cannot replace '%1': %2", path, ec.message()));
    return {};
}

} // namespace

Result<std::vector<std::string>> writeInkMaps(const DesignSeparation& s, const std::string& dir, const std::string& base,
                                              const std::string& about) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError(ErrorCode::IoError, SKS_MSG("cannot create '%1': %2", dir, ec.message()));
    const int w = s.grid.width, h = s.grid.height;
    std::vector<std::string> written;
    std::string legend = "Skin-Screen Studio ink maps: " + about + "\n" + std::to_string(w) + " x " + std::to_string(h) +
                         " machine pixels (one needle footprint each), rows top to bottom.\n\n"
                         "*-concentration.tif  16-bit grey: ink concentration = value / 65535 (0 = no ink)\n"
                         "*-liftoff.tif        16-bit grey: needle liftoff in mm = value / 10000 (0 = no ink)\n\n";
    for (std::size_t k = 0; k < s.liftoffs.inkIds.size(); ++k) {
        const std::string ink = s.liftoffs.inkIds[k];
        std::vector<std::uint16_t> conc(s.grid.pixelCount()), lift(s.grid.pixelCount());
        std::size_t inked = 0;
        for (std::size_t i = 0; i < conc.size(); ++i) {
            const float l = s.liftoffs.liftoffMm[k][i];
            const float c = s.concentrations[k][i];
            const bool on = std::isfinite(l);
            inked += on;
            lift[i] = on ? std::uint16_t(std::clamp(std::lround(double(l) * 10000.0), 1L, 65535L)) : 0;
            conc[i] = on && std::isfinite(c) ? std::uint16_t(std::clamp(std::lround(double(c) * 65535.0), 0L, 65535L)) : 0;
        }
        const std::string cPath = (fs::path(dir) / (base + "-" + ink + "-concentration.tif")).string();
        const std::string lPath = (fs::path(dir) / (base + "-" + ink + "-liftoff.tif")).string();
        if (Status st = writeGrey16Tiff(cPath, w, h, conc, "ink " + ink + " concentration = value / 65535"); !st) return st.error();
        if (Status st = writeGrey16Tiff(lPath, w, h, lift, "ink " + ink + " liftoff mm = value / 10000, 0 = no ink"); !st) return st.error();
        written.push_back(cPath);
        written.push_back(lPath);
        legend += ink + " (" + s.liftoffs.inkNames[k] + "): " + std::to_string(inked) + " inked pixels\n";
    }
    const std::string lg = (fs::path(dir) / (base + "-legend.txt")).string();
    if (Status st = writeFileAtomically(lg, legend); !st) return st.error();
    written.push_back(lg);
    return written;
}

} // namespace skinscreen
