#pragma once
// Whole-file reads with a size limit, and atomic writes: every file the studio writes (projects,
// jobs, devices, LUTs, checkpoints) goes through writeFileAtomically, so that a crash or a full
// disk never leaves half a file where the user's work was.

#include <skinscreen/common/result.h>

#include <string>
#include <string_view>

namespace skinscreen {

/// Reads a whole file (text or binary) into a string; the error says which file and why.
Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes = 256u << 20);

/// Reads a text file as UTF-8 whatever it was saved as: a UTF-8 byte-order mark is dropped, UTF-16
/// (with its mark, as Windows tools save "Unicode" text) and text that is not valid UTF-8 (taken
/// as Windows-1252, which i1Profiler and Excel on Windows write, a superset of Latin-1) are
/// converted. `note`, if given, says what was converted ("" when nothing was).
Result<std::string> readUtf8TextFile(const std::string& path, std::size_t maxBytes = 256u << 20,
                                     std::string* note = nullptr);
/// The same conversion of bytes already read; `source` names them in errors.
Result<std::string> toUtf8Text(std::string bytes, const std::string& source, std::string* note = nullptr);
/// Writes `contents` to `path` atomically: to a temporary file beside it, flushed to the disk
/// (fsync), then renamed over it, so a failure or a crash never leaves a half-written file.
Status writeFileAtomically(const std::string& path, std::string_view contents);

} // namespace skinscreen
