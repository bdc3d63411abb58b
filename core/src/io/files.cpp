#include <skinscreen/io/files.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <iconv.h>
#include <unistd.h>

namespace skinscreen {

Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        return makeError(ErrorCode::IoError, SKS_MSG("cannot read '%1': %2", path, ec.message()));
    if (size > maxBytes)
        return makeError(ErrorCode::TooLarge, SKS_MSG("'%1' is %2 bytes, more than the %3 allowed", path, size, maxBytes));
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return makeError(ErrorCode::IoError, SKS_MSG("cannot open '%1': %2", path, std::strerror(errno)));
    std::string data(size, '\0');
    in.read(data.data(), static_cast<std::streamsize>(size));
    if (!in)
        return makeError(ErrorCode::IoError, SKS_MSG("error while reading '%1'", path));
    return data;
}

namespace {

// One conversion through iconv (glibc's, part of every Linux): false if the input is not valid
// in `from`.
bool convert(const char* from, std::string_view in, std::string& out) {
    iconv_t cd = iconv_open("UTF-8", from);
    if (cd == reinterpret_cast<iconv_t>(-1))
        return false;
    out.assign(in.size() * 3 + 16, '\0');
    char* src = const_cast<char*>(in.data());
    std::size_t srcLeft = in.size();
    char* dst = out.data();
    std::size_t dstLeft = out.size();
    const std::size_t r = iconv(cd, &src, &srcLeft, &dst, &dstLeft);
    iconv_close(cd);
    if (r == static_cast<std::size_t>(-1) || srcLeft != 0)
        return false;
    out.resize(out.size() - dstLeft);
    return true;
}

} // namespace

Result<std::string> toUtf8Text(std::string bytes, const std::string& source, std::string* note) {
    if (note)
        note->clear();
    auto starts = [&](std::string_view mark) { return bytes.size() >= mark.size() && std::string_view(bytes).substr(0, mark.size()) == mark; };
    std::string out;
    if (starts("\xEF\xBB\xBF"))
        bytes.erase(0, 3);
    else if (starts("\xFF\xFE") || starts("\xFE\xFF")) {
        const bool little = bytes[0] == '\xFF';
        if (!convert(little ? "UTF-16LE" : "UTF-16BE", std::string_view(bytes).substr(2), out))
            return makeError(ErrorCode::ParseError, SKS_MSG("%1: the file says it is UTF-16 but is not valid UTF-16; save it again as UTF-8 text", source));
        if (note)
            *note = "converted from UTF-16";
        return out;
    }
    if (bytes.find('\0') != std::string::npos)
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: not a text file (it holds zero bytes; UTF-16 without its byte-order mark?). Save it as UTF-8 text", source));
    if (convert("UTF-8", bytes, out))
        return bytes;
    if (!convert("WINDOWS-1252", bytes, out) && !convert("ISO-8859-1", bytes, out))
        return makeError(ErrorCode::ParseError, SKS_MSG("%1: the text is neither UTF-8 nor Windows-1252; save it as UTF-8", source));
    if (note)
        *note = "converted from Windows-1252";
    return out;
}

Result<std::string> readUtf8TextFile(const std::string& path, std::size_t maxBytes, std::string* note) {
    auto bytes = readTextFile(path, maxBytes);
    if (!bytes)
        return bytes.error();
    return toUtf8Text(std::move(*bytes), path, note);
}

Status writeFileAtomically(const std::string& path, std::string_view contents) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    fs::path tmp = target;
    tmp += ".part";
    {
        // POSIX calls rather than an ofstream: only a file descriptor can be fsync'ed, and
        // without it a crash right after the rename can leave an empty file on ext4.
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (fd < 0)
            return makeError(ErrorCode::IoError, SKS_MSG("cannot write '%1': %2", tmp.string(), std::strerror(errno)));
        const char* p = contents.data();
        std::size_t left = contents.size();
        bool ok = true;
        while (ok && left > 0) {
            const ssize_t n = ::write(fd, p, left);
            if (n < 0 && errno == EINTR) continue;
            ok = n > 0;
            if (ok) {
                p += n;
                left -= std::size_t(n);
            }
        }
        ok = ok && ::fsync(fd) == 0;
        ok = ::close(fd) == 0 && ok;
        if (!ok) {
            std::error_code ignored;
            fs::remove(tmp, ignored);
            return makeError(ErrorCode::IoError, SKS_MSG("error while writing '%1' (disk full?)", path));
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return makeError(ErrorCode::IoError, SKS_MSG("cannot replace '%1': %2", path, ec.message()));
    }
    return {};
}

} // namespace skinscreen
