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

/// Writes `contents` to `path` atomically: to a temporary file beside it, flushed to the disk
/// (fsync), then renamed over it, so a failure or a crash never leaves a half-written file.
Status writeFileAtomically(const std::string& path, std::string_view contents);

} // namespace skinscreen
