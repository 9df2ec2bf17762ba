#pragma once
// Several test series (or specimens, or days) in one plot: the same kind of plot of each, e.g.
// the flutter boundaries of P-0290 and P+1520, each with its own measured points and its own
// prediction. A PlotSpec factory like the others, so screen, exports and reports draw it alike.
//
// Each part keeps its points, curves and line styles; its label prefixes every legend entry
// ("P+1520: first instability"); the colour tells the part (palette colour k for part k, its
// points and its curves alike) and the symbol shape tells it too for colour-blind reading
// (circle, square, triangle, diamond, cross in part order).
#include "ui/plots/PlotSpec.h"

#include <vector>

namespace flutter::ui {

struct OverlayPart {
    QString label;  // e.g. the series name, "P+1520 root 2 deg"
    PlotSpec spec;  // one of the plot kinds (PlotKinds.h), with its prediction
};

// The parts in one plot. InputError when there is no part or when a part's axes (title, unit,
// log scale) differ from the first part's: plots of different quantities do not overlay.
// title empty: the first part's title.
PlotSpec overlayPlot(const std::vector<OverlayPart>& parts, const QString& title = {});

}  // namespace flutter::ui
