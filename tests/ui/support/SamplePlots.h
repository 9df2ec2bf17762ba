#pragma once
// Synthetic inputs for every plot kind (plausible magnitudes for a 305 mm x 76 mm plate; not
// measured data): used by the plot, export and screenshot tests.
#include "ui/plots/PlotKinds.h"

#include <utility>
#include <vector>

namespace flutter::ui::test {

// (file-name stem, spec) for each correlation plot kind of PlotKinds.h.
std::vector<std::pair<QString, PlotSpec>> samplePlotKinds();

// A load-deflection plot with measured points, a linear and a cubic-stiffening prediction.
PlotSpec sampleLoadDeflection();

}  // namespace flutter::ui::test
