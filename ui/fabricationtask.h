#pragma once
// A design becomes a tattoo job (fabrication): bake the preview LUT for the (device, skin,
// strategy), resample the design to the machine grid, turn its colours into per-ink liftoff maps,
// plan the toolpaths and write the G-code. Runs off the GUI thread; shared by the studio's
// Prepare Tattoo dialog and `skinscreen gcode`. Also draws the toolpath preview.

#include <skinscreen/fabrication/job.h>
#include <skinscreen/lut/previewlut.h>

#include <QImage>
#include <QString>

#include <atomic>
#include <functional>
#include <optional>

namespace skinscreen::ui {

struct JobRequest {
    Device device;
    Substrate substrate;
    MappingStrategy strategy = MappingStrategy::Direct;
    MachineProfile profile;
    Placement placement;
    std::vector<std::string> inkOrder;   ///< ink ids; empty: light to dark
    std::optional<HeightMap> heightMap;
    /// Functional-ink mode: the design is a mask tattooed with this ink at this liftoff.
    std::optional<std::pair<std::string, double>> functionalInk;
    QString designSource;
    int lutSize = 33;
};

/// Blocks (the LUT bake uses Qt's pool); `progress` gets 0–1 and a stage name.
Result<TattooJob> buildJobBlocking(const Image& design, const JobRequest& request,
                                   const std::atomic<bool>* cancel = nullptr,
                                   const std::function<void(double, const QString&)>& progress = {});

/// Parses "Y,M,C,K" against a device's ink ids into indices (empty text: light to dark).
Result<std::vector<int>> parseInkOrder(const std::vector<std::string>& order, const Device& device);

/// What the needle will do for one ink (or every ink, side by side, for ink < 0), replayed from
/// the job's G-code: tattooing moves shaded by depth (dark = deep), travel as thin lines.
QImage renderJobPreview(const TattooJob& job, int ink, QSize size);

/// "2 h 14 min" style.
QString formatDuration(double seconds);

} // namespace skinscreen::ui
