#include <skinscreen/io/files.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace skinscreen {

Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec)
        return makeError(ErrorCode::IoError, "cannot read '" + path + "': " + ec.message());
    if (size > maxBytes)
        return makeError(ErrorCode::TooLarge, "'" + path + "' is " + std::to_string(size) +
                                                  " bytes, more than the " +
                                                  std::to_string(maxBytes) + " allowed");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return makeError(ErrorCode::IoError,
                         "cannot open '" + path + "': " + std::strerror(errno));
    std::string data(size, '\0');
    in.read(data.data(), static_cast<std::streamsize>(size));
    if (!in)
        return makeError(ErrorCode::IoError, "error while reading '" + path + "'");
    return data;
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
            return makeError(ErrorCode::IoError, "cannot write '" + tmp.string() +
                                                     "': " + std::strerror(errno));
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
            return makeError(ErrorCode::IoError, "error while writing '" + path + "' (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(tmp, ignored);
        return makeError(ErrorCode::IoError, "cannot replace '" + path + "': " + ec.message());
    }
    return {};
}

} // namespace skinscreen
