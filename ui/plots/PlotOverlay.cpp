#include "ui/plots/PlotOverlay.h"

#include "core/common/Error.h"

#include <iterator>

namespace flutter::ui {
namespace {

std::string s(const QString& q) { return q.toStdString(); }

void requireSameAxis(const PlotAxis& first, const PlotAxis& a, const char* which,
                     const QString& label) {
    if (a.title == first.title && a.unit == first.unit && a.logarithmic == first.logarithmic)
        return;
    throw InputError(std::string("overlay ") + which + " axis of '" + s(label) + "'",
                     s(a.label()) + (a.logarithmic ? " (log)" : ""),
                     "must be " + s(first.label()) + (first.logarithmic ? " (log)" : "") +
                         " like the first plot's: only plots of one quantity overlay");
}

constexpr SymbolShape kShapes[] = {SymbolShape::Circle, SymbolShape::Square, SymbolShape::Triangle,
                                   SymbolShape::Diamond, SymbolShape::Cross};

}  // namespace

PlotSpec overlayPlot(const std::vector<OverlayPart>& parts, const QString& title) {
    if (parts.empty()) throw InputError("overlay plots", "none", "need at least one plot");
    const PlotSpec& first = parts.front().spec;
    PlotSpec out;
    out.title = title.isEmpty() ? first.title : title;
    out.x = first.x;
    out.y = first.y;
    out.x.min = out.x.max = out.y.min = out.y.max = std::nullopt;  // the union's range
    out.emptyText = first.emptyText;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const auto& [label, spec] = parts[k];
        requireSameAxis(first.x, spec.x, "x", label);
        requireSameAxis(first.y, spec.y, "y", label);
        const QColor colour = paletteColor(static_cast<int>(k));
        const SymbolShape shape = kShapes[k % std::size(kShapes)];
        for (ExperimentSeries e : spec.experiments) {
            e.name = label + ": " + e.name;
            e.color = colour;
            e.shape = shape;
            for (auto& p : e.points)
                if (p.run && p.run->series.isEmpty()) p.run->series = label;
            out.experiments.push_back(std::move(e));
        }
        for (PredictionSeries p : spec.predictions) {
            p.name = label + ": " + p.name;
            p.color = colour;
            out.predictions.push_back(std::move(p));
        }
    }
    // A badge every part has is said once; one part's own badge names the part.
    for (const auto& [label, spec] : parts)
        for (const auto& b : spec.badges) {
            bool everywhere = true;
            for (const auto& other : parts)
                everywhere = everywhere && other.spec.badges.contains(b);
            const QString shown = everywhere ? b : label + ": " + b;
            if (!out.badges.contains(shown)) out.badges << shown;
        }
    return out;
}

}  // namespace flutter::ui
