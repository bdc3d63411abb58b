#include <skinscreen/io/image.h>

#include <skinscreen/colormanagement/ocio.h>

#include <OpenImageIO/imageio.h>
#include "../colormanagement/lcmssupport.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#ifdef __linux__
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>
#endif
#include <memory>
#include <sstream>

namespace skinscreen {
namespace {

float encodeSrgb(float x) {
    if (!std::isfinite(x) || x <= 0)
        return 0.f;
    if (x <= 0.0031308f)
        return 12.92f * x;
    return std::min(1.f, 1.055f * std::pow(x, 1.f / 2.4f) - 0.055f);
}

std::string lowerExt(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

using namespace lcmssupport;

// Converts the RGB (or grey, replicated) channels of `img` from the embedded profile to sRGB.
// Returns false, leaving the pixels untouched, when LittleCMS cannot use the profile.
bool applyIccProfile(Image& img, const void* icc, std::size_t size, std::string& note, std::string& name) {
    ProfilePtr src(cmsOpenProfileFromMem(icc, static_cast<cmsUInt32Number>(size)));
    if (!src) {
        note = "embedded ICC profile could not be read; the image is taken as sRGB";
        return false;
    }
    if (cmsGetColorSpace(src.get()) != cmsSigRgbData) {
        note = "embedded ICC profile is not an RGB profile; the image is taken as sRGB";
        return false;
    }
    ProfilePtr dst(cmsCreate_sRGBProfile());
    TransformPtr xf(
        cmsCreateTransform(src.get(), TYPE_RGBA_FLT, dst.get(), TYPE_RGBA_FLT,
                           INTENT_RELATIVE_COLORIMETRIC, cmsFLAGS_COPY_ALPHA));
    if (!xf) {
        note = "embedded ICC profile cannot be converted; the image is taken as sRGB";
        return false;
    }
    cmsDoTransform(xf.get(), img.rgba.data(), img.rgba.data(),
                   static_cast<cmsUInt32Number>(img.pixelCount()));
    for (float& v : img.rgba)
        v = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f;
    const std::string desc = describe(src.get());
    note = "embedded ICC profile '" + desc + "' converted to sRGB";
    name = desc.empty() ? "embedded ICC profile" : desc;
    return true;
}

} // namespace

Image Image::filled(int w, int h, float r, float g, float b, float a) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    for (std::size_t i = 0; i < img.pixelCount(); ++i) {
        img.rgba[i * 4 + 0] = r;
        img.rgba[i * 4 + 1] = g;
        img.rgba[i * 4 + 2] = b;
        img.rgba[i * 4 + 3] = a;
    }
    return img;
}

namespace {

// OpenImageIO 2.4's PSD reader allocates what the file's section headers claim before anything
// else is checked: a 200-byte file claiming 3 GB of colour-mode data made it allocate 3 GB in
// ImageInput::open (found by fuzz_image). The header and the three section lengths are checked
// here first, against the pixel limit and the bytes the file really has. Hand-written because it
// must run before the library; the format is Adobe's "Photoshop File Formats Specification".
Status checkPhotoshopHeader(const std::string& path, double maxMegapixels) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[26];
    if (!in.read(reinterpret_cast<char*>(h), sizeof h) || std::string_view(reinterpret_cast<char*>(h), 4) != "8BPS")
        return {}; // not a Photoshop file: the library says what it is
    auto be = [](const unsigned char* p, int n) {
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i)
            v = v << 8 | p[i];
        return v;
    };
    const auto version = be(h + 4, 2), channels = be(h + 12, 2), height = be(h + 14, 4), width = be(h + 18, 4);
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    const auto bad = [&](const Message& why) {
        return makeError(ErrorCode::ParseError, SKS_MSG("'%1' is not a valid Photoshop file: %2. Save it again from your editor, or export a PNG or TIFF.", path, why));
    };
    if (version != 1 && version != 2)
        return bad(SKS_MSG("unknown version %1", version));
    if (channels < 1 || channels > 56 || width < 1 || height < 1)
        return bad(SKS_MSG("%1 × %2 pixels in %3 channels", width, height, channels));
    if (double(width) * double(height) / 1e6 > maxMegapixels) {
        return makeError(ErrorCode::TooLarge,
                         SKS_MSG("'%1' is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design "
                                 "down in your image editor first.",
                                 path, width, height, Message::number(double(width) * double(height) / 1e6, 3),
                                 Message::number(maxMegapixels, 3)));
    }
    std::uint64_t at = sizeof h;
    const char* names[] = {"colour-mode data", "image resources", "layer and mask information"};
    for (int section = 0; section < 3; ++section) {
        const int lengthBytes = section == 2 && version == 2 ? 8 : 4;
        unsigned char l[8];
        in.seekg(static_cast<std::streamoff>(at));
        if (!in.read(reinterpret_cast<char*>(l), lengthBytes))
            return bad(SKS_MSG("it ends before its %1", std::string(names[section])));
        const std::uint64_t length = be(l, lengthBytes);
        at += static_cast<std::uint64_t>(lengthBytes);
        if (length > size - std::min(size, at))
            return bad(SKS_MSG("its %1 claim %2 bytes, the file has %3 left", std::string(names[section]), length, size - std::min(size, at)));
        at += length;
    }
    return {};
}

} // namespace

Result<Image> loadImage(const std::string& path, ImageInfo* infoOut, const ImageLoadOptions& opt) {
    using namespace OIIO;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return makeError(ErrorCode::IoError, SKS_MSG("cannot open '%1': no such file", path));
    if (Status s = checkPhotoshopHeader(path, opt.maxMegapixels); !s)
        return s.error();
    // Exceptions from OpenImageIO end here, at the adapter (style.md).
    try {
        auto in = ImageInput::open(path);
        if (!in) {
            std::string err = OIIO::geterror();
            return makeError(ErrorCode::Unsupported, SKS_MSG("cannot read '%1' as an image%2. Is the file damaged or in an unsupported format? Supported: PNG, JPEG, TIFF, PSD, EXR, SVG.", path, (err.empty() ? "" : " (" + err + ")")));
        }
        const ImageSpec& spec = in->spec();
        const double mp = double(spec.width) * double(spec.height) / 1e6;
        if (spec.width <= 0 || spec.height <= 0)
            return makeError(ErrorCode::ParseError, SKS_MSG("'%1' has no pixels", path));
        if (mp > opt.maxMegapixels) {
            return makeError(ErrorCode::TooLarge,
                             SKS_MSG("'%1' is %2 × %3 pixels (%4 megapixels), above the limit of %5 megapixels. Scale the design "
                                     "down in your image editor first (the machine's 209 µm pixels need only 1435 × 952 for the "
                                     "whole bed).",
                                     path, spec.width, spec.height, Message::number(mp, 3), Message::number(opt.maxMegapixels, 3)));
        }
        const int nch = spec.nchannels;
        const std::string cs = spec.get_string_attribute("oiio:ColorSpace");
        const bool cmyk = nch >= 4 && spec.channelnames.size() >= 4 &&
                          (spec.channelnames[0] == "C" || spec.get_string_attribute("photometric") == "separated");
        if (cmyk)
            return makeError(ErrorCode::Unsupported, SKS_MSG("'%1' is a CMYK image; export the design as RGB (sRGB) and open that instead.", path));
        ImageInfo info;
        info.format = in->format_name();
        info.sourceChannels = nch;
        info.sourceBitsPerChannel = static_cast<int>(spec.format.size() * 8);
        const int alphaCh = spec.alpha_channel >= 0 ? spec.alpha_channel : (nch == 2 ? 1 : (nch >= 4 ? 3 : -1));
        info.hadAlpha = alphaCh >= 0;
        info.sceneData = spec.format.is_floating_point() || spec.format.size() >= 2;
        const bool throughOcio = !opt.inputColourSpace.empty();
        const bool linear = !throughOcio && spec.format.is_floating_point() &&
                            (cs.empty() || cs == "Linear" || cs == "linear" || cs == "lin_srgb" ||
                             lowerExt(path) == ".exr" || lowerExt(path) == ".hdr");
        Image img;
        img.width = spec.width;
        img.height = spec.height;
        img.rgba.resize(img.pixelCount() * 4);
        // Decoded a band of rows at a time (the same conversion to float as a whole-image read):
        // the file's own channels are never held whole beside the RGBA image (768 MB more for a
        // 48 MP design). A tiled file is read whole, as its reader wants.
        const int band = spec.tile_width > 0 ? spec.height : std::clamp(int((std::size_t(16) << 20) / (std::size_t(spec.width) * nch * sizeof(float) + 1)), 1, spec.height);
        std::vector<float> buf(static_cast<std::size_t>(spec.width) * std::size_t(band) * nch);
        const ParamValue* icc = spec.find_attribute("ICCProfile");
        const bool rowsFinal = !throughOcio && !(icc && !linear && icc->type().size() > 0) && spec.tile_width <= 0;
        for (int y0 = 0; y0 < spec.height; y0 += band) {
            const int y1 = std::min(spec.height, y0 + band);
            const bool read = spec.tile_width > 0 ? in->read_image(0, 0, 0, nch, TypeDesc::FLOAT, buf.data())
                                                  : in->read_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, nch, TypeDesc::FLOAT, buf.data());
            if (!read) {
                std::string err = in->geterror();
                return makeError(ErrorCode::ParseError, SKS_MSG("'%1' could not be decoded%2; the file may be truncated or damaged.", path, (err.empty() ? "" : " (" + err + ")")));
            }
            const std::size_t first = std::size_t(y0) * std::size_t(spec.width), count = std::size_t(y1 - y0) * std::size_t(spec.width);
            for (std::size_t j = 0; j < count; ++j) {
                const std::size_t i = first + j;
                const float* s = buf.data() + j * nch;
                float r, g, b;
                if (nch <= 2) {
                    r = g = b = s[0];
                } else {
                    r = s[0];
                    g = s[1];
                    b = s[2];
                }
                float a = alphaCh >= 0 ? s[alphaCh] : 1.f;
                if (throughOcio) {
                    // Kept as stored (scene-linear values above 1 too); OCIO converts them below.
                    img.rgba[i * 4 + 0] = std::isfinite(r) ? r : 0.f;
                    img.rgba[i * 4 + 1] = std::isfinite(g) ? g : 0.f;
                    img.rgba[i * 4 + 2] = std::isfinite(b) ? b : 0.f;
                    img.rgba[i * 4 + 3] = std::isfinite(a) ? std::clamp(a, 0.f, 1.f) : 0.f;
                    continue;
                }
                if (linear) {
                    r = encodeSrgb(r);
                    g = encodeSrgb(g);
                    b = encodeSrgb(b);
                }
                auto clean = [](float v) { return std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f; };
                img.rgba[i * 4 + 0] = clean(r);
                img.rgba[i * 4 + 1] = clean(g);
                img.rgba[i * 4 + 2] = clean(b);
                img.rgba[i * 4 + 3] = clean(a);
            }
            if (rowsFinal && opt.rowsDecoded) opt.rowsDecoded(img, y1);
        }
        buf = {};
        info.colourNote = linear ? "linear float data encoded as sRGB" : "taken as sRGB (untagged)";
        info.colourSource = linear ? ImageInfo::ColourSource::Linear : ImageInfo::ColourSource::Untagged;
        info.colourSpace = linear ? "Linear Rec.709" : "sRGB";
        if (throughOcio) {
            const OcioConfig config = opt.ocio ? *opt.ocio : OcioConfig::builtin();
            if (Status s = config.toWorkingSpace(img.rgba.data(), img.pixelCount(), opt.inputColourSpace); !s)
                return s.error();
            for (float& v : img.rgba)
                v = std::isfinite(v) ? std::clamp(v, 0.f, 1.f) : 0.f;
            info.colourSource = ImageInfo::ColourSource::Ocio;
            info.colourSpace = opt.inputColourSpace;
            info.colourNote = "'" + opt.inputColourSpace + "' converted to sRGB through OpenColorIO (" +
                              (config.isBuiltin() ? std::string("built-in config") : config.path()) + ")";
        } else if (const ParamValue* p = spec.find_attribute("ICCProfile"); p && !linear) {
            const auto bytes = p->type().size();
            if (bytes > 0)
                if (applyIccProfile(img, p->data(), bytes, info.colourNote, info.colourSpace))
                    info.colourSource = ImageInfo::ColourSource::Embedded;
        }
        in->close();
        if (infoOut)
            *infoOut = info;
        return img;
    } catch (const std::exception& e) {
        return makeError(ErrorCode::ParseError, SKS_MSG("'%1' could not be read: %2", path, e.what()));
    }
}

struct ImageWriter::Impl {
    std::unique_ptr<OIIO::ImageOutput> out;
};

Result<std::unique_ptr<ImageWriter>> ImageWriter::open(const std::string& path, int width, int height, int bits) {
    using namespace OIIO;
    const std::string ext = lowerExt(path);
    if (ext != ".png" && ext != ".tif" && ext != ".tiff")
        return makeError(ErrorCode::Unsupported, SKS_MSG_IN("skinscreen", "cannot write '%1': use a .png, .tif or .tiff file name").with(path));
    if (bits != 8 && bits != 16)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "bit depth must be 8 or 16"));
    if (width <= 0 || height <= 0)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "cannot write an empty image"));
    namespace fs = std::filesystem;
    const fs::path target(path);
    std::unique_ptr<ImageWriter> w(new ImageWriter);
    w->m_impl = std::make_unique<Impl>();
    w->m_path = path;
    w->m_tmp = (target.parent_path() / (target.stem().string() + ".part" + ext)).string();
    w->m_width = width;
    w->m_height = height;
    try {
        w->m_impl->out = ImageOutput::create(w->m_tmp);
        if (!w->m_impl->out)
            return makeError(ErrorCode::Unsupported, SKS_MSG_IN("skinscreen", "no writer for '%1'").with(path));
        ImageSpec spec(width, height, 4, bits == 8 ? TypeDesc::UINT8 : TypeDesc::UINT16);
        spec.alpha_channel = 3;
        spec.attribute("oiio:ColorSpace", "sRGB");
        if (!w->m_impl->out->open(w->m_tmp, spec)) {
            const std::string e = w->m_impl->out->geterror();
            w->m_impl->out.reset();
            std::error_code ignored;
            fs::remove(w->m_tmp, ignored);
            return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "cannot write '%1': %2").with(path, e));
        }
    } catch (const std::exception& e) {
        return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(path, e.what()));
    }
    return w;
}

ImageWriter::~ImageWriter() {
    if (m_committed) return;
    try {
        if (m_impl && m_impl->out) m_impl->out->close();
    } catch (const std::exception&) {
    }
    std::error_code ignored;
    if (!m_tmp.empty()) std::filesystem::remove(m_tmp, ignored);
}

Status ImageWriter::writeRows(const Image& rows) {
    if (!m_impl || !m_impl->out || m_committed)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, "the file is closed"));
    if (rows.width != m_width || rows.height <= 0 || m_next + rows.height > m_height || rows.rgba.size() != rows.pixelCount() * 4)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, "rows of the wrong size"));
    try {
        if (!m_impl->out->write_scanlines(m_next, m_next + rows.height, 0, OIIO::TypeDesc::FLOAT, rows.rgba.data()))
            return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, m_impl->out->geterror()));
    } catch (const std::exception& e) {
        return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, e.what()));
    }
    m_next += rows.height;
    return {};
}

Status ImageWriter::commit() {
    namespace fs = std::filesystem;
    if (!m_impl || !m_impl->out || m_committed)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, "the file is closed"));
    if (m_next != m_height)
        return makeError(ErrorCode::InvalidArgument, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, "not every row was written"));
    bool closed = false;
    std::string why;
    try {
        closed = m_impl->out->close();
        if (!closed) why = m_impl->out->geterror();
    } catch (const std::exception& e) {
        why = e.what();
    }
    m_impl->out.reset();
    if (!closed) return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "error while writing '%1': %2").with(m_path, why));
    std::error_code ec;
    fs::rename(m_tmp, m_path, ec);
    if (ec) return makeError(ErrorCode::IoError, SKS_MSG_IN("skinscreen", "cannot replace '%1'").with(m_path));
    m_committed = true;
    return {};
}

Status saveImage(const std::string& path, const Image& image, int bits) {
    if (image.empty() || image.rgba.size() != image.pixelCount() * 4) {
        const std::string ext = lowerExt(path);
        if (ext != ".png" && ext != ".tif" && ext != ".tiff")
            return makeError(ErrorCode::Unsupported, SKS_MSG("cannot write '%1': use a .png, .tif or .tiff file name", path));
        if (bits != 8 && bits != 16) return makeError(ErrorCode::InvalidArgument, SKS_MSG("bit depth must be 8 or 16"));
        return makeError(ErrorCode::InvalidArgument, SKS_MSG("cannot write an empty image"));
    }
    auto w = ImageWriter::open(path, image.width, image.height, bits);
    if (!w) return w.error();
    if (Status s = (*w)->writeRows(image); !s) return s;
    return (*w)->commit();
}

Image resampleArea(const Image& src, int columns, int rows) {
    Image out = Image::filled(columns, rows, 0, 0, 0, 0);
    const double sx = double(src.width) / columns, sy = double(src.height) / rows;
    for (int y = 0; y < rows; ++y) {
        const double y0 = y * sy, y1 = (y + 1) * sy;
        for (int x = 0; x < columns; ++x) {
            const double x0 = x * sx, x1 = (x + 1) * sx;
            double acc[4] = {0, 0, 0, 0}, area = 0;
            for (int j = int(std::floor(y0)); j < int(std::ceil(y1)) && j < src.height; ++j) {
                const double wy = std::min(y1, j + 1.0) - std::max(y0, double(j));
                for (int i = int(std::floor(x0)); i < int(std::ceil(x1)) && i < src.width; ++i) {
                    const double w = wy * (std::min(x1, i + 1.0) - std::max(x0, double(i)));
                    const float* p = src.pixel(i, j);
                    const double a = std::isfinite(p[3]) ? std::clamp(p[3], 0.f, 1.f) : 0.0;
                    for (int c = 0; c < 3; ++c)
                        acc[c] += w * a * (std::isfinite(p[c]) ? std::clamp(p[c], 0.f, 1.f) : 0.f);
                    acc[3] += w * a;
                    area += w;
                }
            }
            float* o = out.pixel(x, y);
            const double alpha = area > 0 ? acc[3] / area : 0;
            for (int c = 0; c < 3; ++c)
                o[c] = acc[3] > 0 ? float(acc[c] / acc[3]) : 0.f;
            o[3] = float(alpha);
        }
    }
    return out;
}

void releaseImage(Image& image) {
#ifdef __linux__
    const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = image.rgba.size() * sizeof(float);
    if (bytes >= (std::size_t(64) << 20)) {
        auto* begin = reinterpret_cast<std::uint8_t*>(image.rgba.data());
        std::uint8_t* first = reinterpret_cast<std::uint8_t*>((reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page);
        std::uint8_t* end = begin + bytes;
        constexpr std::size_t kPiece = std::size_t(16) << 20;
        for (std::uint8_t* p = first; p + page <= end; p += kPiece) {
            const std::size_t n = std::min<std::size_t>(kPiece, std::size_t(end - p) / page * page);
            madvise(p, n, MADV_DONTNEED); // the pages go; the mapping stays (read-locked, not write-locked)
            sched_yield();
        }
    }
#endif
    image = Image{};
}

Image downscaleToFit(const Image& src, int longSide) {
    const int maxSide = std::max(src.width, src.height);
    if (maxSide <= longSide || longSide < 1) return src;
    const double s = double(longSide) / maxSide;
    return resampleArea(src, std::max(1, int(std::lround(src.width * s))), std::max(1, int(std::lround(src.height * s))));
}

} // namespace skinscreen
