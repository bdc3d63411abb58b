#pragma once
// G-code in GRBL 1.1's dialect for the toolpaths, a validator of what GRBL 1.1 accepts, and the
// safety check every job passes (generator and tests alike).

#include <skinscreen/fabrication/fabrication.h>

#include <string>
#include <vector>

namespace skinscreen {

/// Millimetres as the job's G-code writes them: at most three decimals (1 µm, a tenth of the
/// machine's 10 µm step), trailing zeros dropped.
std::string formatMm(double mm);
/// A dwell in seconds, two decimals (`G4 P0.50`).
std::string formatSeconds(double seconds);

/// Text as G-code comment lines "(…)" of at most `maxLine` characters (GRBL's 80-character line
/// buffer less the newline), wrapped between words (a word longer than a line is split); the
/// characters a comment cannot hold ("(", ")", control and non-ASCII bytes) become spaces, and a
/// ";" (a comment's start to some readers) a comma.
std::vector<std::string> gcodeCommentLines(std::string_view text, std::size_t maxLine = 79);

struct InkProgram {
    std::vector<std::string> lines;
    /// Lines where a row segment begins with the needle at safe height and the gun off: where a
    /// resumed job may restart without repeating a tattooing move.
    std::vector<std::size_t> resumePoints;
    std::string operatorMessage; ///< what to do before this ink (cleaning, covering)
};

/// The G-code of one ink: units and mode, the pause with the operator's message, the moves
/// (modal words left out where they do not change), and a safe end (gun off, needle up).
/// `previousInk` (or empty) names the ink to clean off first.
InkProgram gcodeForInk(const InkToolpath& path, const MachineProfile& profile, const HeightMap* heightMap,
                       const std::string& previousInk);

/// What a line asks GRBL 1.1 to do, or why GRBL would refuse it.
struct GcodeLine {
    bool empty = true;  ///< blank or comment only
    std::vector<std::pair<char, double>> words;
    std::string message; ///< a (MSG, …) comment
};
Result<GcodeLine> parseGrblLine(std::string_view line);

/// Interprets a program and checks the invariants: no tattooing (gun on, XY motion) below the
/// minimum liftoff above the surface, no position outside the bed or above Z max, the gun off on
/// every G0 travel, no feed above the profile's limit, every line accepted by GRBL 1.1 (words,
/// numbers, 80-character line buffer). The message names the line.
Status checkProgram(const std::vector<std::string>& lines, const MachineProfile& profile,
                    const HeightMap* heightMap, double cartridgeOffsetMm);

} // namespace skinscreen
