#pragma once
// Pictures of the calibration workflow, shared by the wizard and the CLI: the target's layout on
// the bed, and the review plots (fitted K and S per ink, measured against predicted swatches,
// the ΔE00 histogram).

#include <skinscreen/calibration/fit.h>

#include <QImage>

namespace skinscreen::ui {

/// The target as it sits on the bed: every patch in the colour the prior device predicts on its
/// base sheet, with its SAMPLE_ID and contents below. `pxPerMm` sets the resolution.
QImage renderTargetPicture(const CalibrationTarget& target, const Device& prior, double pxPerMm = 8.0);

/// K(λ) and S(λ) of each ink and the base sheet.
QImage renderSpectraPlot(const Device& device, QSize size);

/// Measured (left half) against predicted (right half) swatches, one per patch, with ΔE00.
QImage renderSwatches(const std::vector<PatchError>& errors, QSize size);

/// Histogram of ΔE00 with the mean, std and max.
QImage renderErrorHistogram(const std::vector<PatchError>& errors, QSize size);

} // namespace skinscreen::ui
