#pragma once
// The Qt side of fabrication: the core's job builder with translated stage names for the Prepare
// Tattoo dialog, the toolpath preview drawing, and durations for people.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/common/runcontrol.h>
#include <skinscreen/fabrication/jobbuilder.h>
#include <skinscreen/lut/separationlut.h>

#include <QImage>
#include <QString>

#include <atomic>
#include <functional>
#include <optional>

namespace skinscreen::ui {

/// The core's job builder (core/fabrication/jobbuilder.h).
Result<TattooJob> buildJobBlocking(const Image& design, const JobRequest& request, const RunControl& run = {});

/// What the needle will do for one ink (or every ink, side by side, for ink < 0), replayed from
/// the job's G-code: tattooing moves shaded by depth (dark = deep), hovering (the gun running above
/// the skin) as thin orange lines, travel as thin blue ones.
QImage renderJobPreview(const TattooJob& job, int ink, QSize size);

/// "2 h 14 min" style.
QString formatDuration(double seconds);

} // namespace skinscreen::ui
