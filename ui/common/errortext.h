#pragma once
// The one place that turns a core error into words for the artist: its English template is
// translated (context "skinscreen", see core/include/skinscreen/common/message.h), its
// numbers are written the desktop's way (0,5 in German) and nested errors are translated too.
// Files, G-code and the CLI keep the English (Error::message).

#include "skinscreen/common/result.h"

#include <QString>

namespace skinscreen::ui {

/// The message in the studio's language.
QString translated(const Message& message);

/// The error's words in the studio's language (a library's own words stay as they came).
QString errorText(const Error& error);

} // namespace skinscreen::ui
