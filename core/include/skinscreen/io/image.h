#pragma once
// Design images: loading through OpenImageIO (PNG, JPEG, TIFF, PSD, EXR, … in 8/16-bit and
// float, grey/RGB with or without alpha), colour-managed to sRGB with LittleCMS 2 when the file
// embeds an ICC profile, and writing PNG/TIFF in 8 or 16 bits. (SVG is rasterised by the Qt
// layer, ui/document/designloader.h, and handed over as an Image.)

#include <skinscreen/common/result.h>

#include <cstdint>
#include <optional>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace skinscreen {

class OcioConfig; // colormanagement/ocio.h

/// An RGBA image in encoded sRGB (0–1), straight (not premultiplied) alpha, rows top to bottom.
/// Alpha 0 means "no ink here".
/// An allocator whose resize leaves new floats unwritten: whoever sizes an image writes every
/// pixel right after, and zero-filling 768 MB (48 MP) first cost a second of page faults on the
/// 2-core VM before the first row of a design was decoded.
template <typename T> struct UninitialisedAllocator : std::allocator<T> {
    template <typename U> struct rebind {
        using other = UninitialisedAllocator<U>;
    };
    UninitialisedAllocator() = default;
    template <typename U> UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
    template <typename U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <typename U, typename... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
using PixelBuffer = std::vector<float, UninitialisedAllocator<float>>;

struct Image {
    int width = 0;
    int height = 0;
    PixelBuffer rgba; ///< width × height × 4 (every pixel written by whoever sizes it)

    float* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
    const float* pixel(int x, int y) const {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
    std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
    bool empty() const { return width <= 0 || height <= 0; }

    static Image filled(int width, int height, float r, float g, float b, float a = 1.f);
};

/// What loadImage() found, for the UI and the CLI to show.
struct ImageInfo {
    std::string format;        ///< OpenImageIO's format name, e.g. "png"
    int sourceChannels = 0;
    int sourceBitsPerChannel = 0; ///< 8, 16, 32 (float) …
    bool hadAlpha = false;
    std::string colourNote;    ///< e.g. "embedded ICC profile 'Adobe RGB (1998)' converted to sRGB"
    /// Where the pixels' colour space came from.
    enum class ColourSource {
        Untagged, ///< no profile: taken as sRGB
        Embedded, ///< the file's ICC profile (colourSpace is its description)
        Linear,   ///< float data without a profile: taken as linear Rec.709
        Ocio,     ///< the input colour space chosen, through OpenColorIO
    };
    ColourSource colourSource = ColourSource::Untagged;
    /// What the pixels were taken as: "sRGB", the embedded profile's name, "Linear Rec.709" or
    /// the OCIO colour space.
    std::string colourSpace = "sRGB";
    /// Float or 16-bit data, the kind a colour-managed pipeline writes: its input colour space
    /// can be chosen (ImageLoadOptions::inputColourSpace).
    bool sceneData = false;

    /// Whether the file's embedded ICC profile was applied.
    bool iccProfileApplied() const { return colourSource == ColourSource::Embedded; }
};

struct ImageLoadOptions {
    /// Larger images are refused (TooLarge) before any pixel is decoded.
    double maxMegapixels = 100.0;
    /// When set, the pixels are read as stored (no embedded profile, no curve) and converted from
    /// this colour space of `ocio` to encoded sRGB through OpenColorIO. Empty: automatic (the
    /// embedded ICC profile, else sRGB; float data as linear Rec.709).
    std::string inputColourSpace;
    /// The config `inputColourSpace` is in; the built-in one when not set. (Held by pointer, so
    /// that image I/O's header needs nothing of OpenColorIO.)
    std::shared_ptr<const OcioConfig> ocio;
    /// While it decodes, after each band of rows: `rowsDecoded(image, rowsDone)`, rows
    /// [0, rowsDone) of `image` final (on the loading thread; `image` is not to be kept). A large
    /// design is shown as it decodes this way. Not called when the whole image is converted after
    /// its last row (an embedded ICC profile, an OpenColorIO input space).
    std::function<void(const Image& image, int rowsDone)> rowsDecoded;
};

/// Loads a raster image; untagged images are taken as sRGB, linear float formats (EXR, HDR)
/// are encoded with the sRGB curve. Corrupt, truncated, CMYK or oversized files fail with a
/// message that says what was wrong and what to do.
Result<Image> loadImage(const std::string& path, ImageInfo* info = nullptr,
                        const ImageLoadOptions& options = {});

/// Empties `image`, handing its memory back to the system a few megabytes at a time first (on
/// Linux, madvise(MADV_DONTNEED) in 16 MB pieces): freeing a 48 MP design's 768 MB of floats in
/// one munmap held the process's memory map for tens of milliseconds, and the GUI thread's page
/// faults waited for it (a 45-52 ms stall as a large design's open ended).
void releaseImage(Image& image);

/// Area-averages a straight-alpha image onto `columns` × `rows` pixels, premultiplied so that
/// transparent edges do not darken; non-finite values count as transparent black. Hand-written:
/// the result must be exact area coverage (the machine grid is one needle footprint a pixel), and
/// OpenImageIO's resize filters need premultiplied input and blur beyond one output pixel.
Image resampleArea(const Image& image, int columns, int rows);
/// The same scaled so that its long side is at most `longSide` (a copy when it already is): the
/// studio's view-sized proxy of a large design.
Image downscaleToFit(const Image& image, int longSide);

/// Writes PNG or TIFF (chosen by the extension) with 8 or 16 bits per channel, RGBA.
/// Written to a temporary file and renamed, so a failure leaves no half-written file.
Status saveImage(const std::string& path, const Image& image, int bitsPerChannel = 8);

/// What saveImage writes, a band of rows at a time, so that a large result need never be held
/// whole (`skinscreen preview` of a 48 MP design): the same bytes, to the same temporary file,
/// renamed over the target by commit(). Destroyed uncommitted (an error, a cancel), it leaves
/// nothing behind.
class ImageWriter {
public:
    static Result<std::unique_ptr<ImageWriter>> open(const std::string& path, int width, int height, int bitsPerChannel = 8);
    ~ImageWriter();
    ImageWriter(const ImageWriter&) = delete;
    ImageWriter& operator=(const ImageWriter&) = delete;
    /// The next rows, top to bottom: `rows` is the image's width wide.
    Status writeRows(const Image& rows);
    /// After the last row: closes the file and renames it over the target.
    Status commit();
    int rowsWritten() const { return m_next; }

private:
    ImageWriter() = default;
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    std::string m_path, m_tmp;
    int m_width = 0, m_height = 0, m_next = 0;
    bool m_committed = false;
};

} // namespace skinscreen
