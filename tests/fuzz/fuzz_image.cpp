// Fuzz target: the design loader (OpenImageIO: PNG, JPEG, TIFF, PSD, EXR, BMP, TGA…) on a file
// of the input's bytes, named by the first byte's choice of suffix (OpenImageIO picks its
// reader by the name first). The pixel limit keeps each run small, as it keeps the studio's.
#include <skinscreen/io/image.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    static const char* suffixes[] = {".png", ".jpg", ".tif", ".psd", ".exr", ".bmp", ".tga", ".hdr"};
    static const std::string base = "/tmp/skinscreen-fuzz-image-" + std::to_string(getpid());
    const std::string path = base + suffixes[data[0] % 8];
    if (FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data + 1, 1, size - 1, f);
        std::fclose(f);
    }
    skinscreen::ImageLoadOptions options;
    options.maxMegapixels = 4; // a fuzzer's pixels, not an artist's
    (void)skinscreen::loadImage(path, nullptr, options);
    std::remove(path.c_str());
    return 0;
}
