#include <skinscreen/library/library.h>

#include <skinscreen/common/embedded.h>
#include <skinscreen/io/materialio.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace skinscreen {
namespace {

[[noreturn]] void corrupt(const std::string& what) {
    std::fprintf(stderr, "skinscreen: embedded library is corrupt: %s\n", what.c_str());
    std::abort();
}

const char* const kSubstrateFiles[] = {
    "substrates/white-silicone.json", "substrates/cie-tcs13.json", "substrates/cie-tcs15.json",
    "substrates/monk-01.json",        "substrates/monk-02.json",   "substrates/monk-03.json",
    "substrates/monk-04.json",        "substrates/monk-05.json",   "substrates/monk-06.json",
    "substrates/monk-07.json",        "substrates/monk-08.json",   "substrates/monk-09.json",
    "substrates/monk-10.json"};

} // namespace

const Device& referenceDevice() {
    static const Device device = [] {
        const char* path = "devices/reference-cmyk.json";
        auto text = embeddedResource(path);
        if (!text)
            corrupt(std::string(path) + " missing");
        auto d = parseDeviceJson(*text, path);
        if (!d)
            corrupt(d.error().message);
        return std::move(d).value();
    }();
    return device;
}

const std::vector<Substrate>& substrateLibrary() {
    static const std::vector<Substrate> lib = [] {
        std::vector<Substrate> out;
        for (const char* path : kSubstrateFiles) {
            auto text = embeddedResource(path);
            if (!text)
                corrupt(std::string(path) + " missing");
            auto s = parseSubstrateJson(*text, path);
            if (!s)
                corrupt(s.error().message);
            out.push_back(std::move(s).value());
        }
        return out;
    }();
    return lib;
}

const Substrate* findSubstrate(const std::string& id) {
    for (const Substrate& s : substrateLibrary())
        if (s.id == id)
            return &s;
    return nullptr;
}

Result<Substrate> resolveSubstrate(const std::string& idOrPath) {
    if (const Substrate* s = findSubstrate(idOrPath))
        return *s;
    std::error_code ec;
    if (std::filesystem::exists(idOrPath, ec))
        return loadSubstrateFile(idOrPath);
    std::string ids;
    for (const Substrate& s : substrateLibrary())
        ids += (ids.empty() ? "" : ", ") + s.id;
    return makeError(ErrorCode::InvalidArgument, SKS_MSG("unknown substrate '%1': not a library id and no such file. Library ids: %2", idOrPath, ids));
}

Result<Device> resolveDevice(const std::string& pathOrEmpty) {
    if (pathOrEmpty.empty())
        return referenceDevice();
    return loadDeviceFile(pathOrEmpty);
}

} // namespace skinscreen
