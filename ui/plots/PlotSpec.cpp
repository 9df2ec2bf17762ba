#include "ui/plots/PlotSpec.h"

#include <array>

namespace flutter::ui {

bool PlotSpec::hasSimulatedPoints() const {
    for (const auto& s : experiments)
        for (const auto& p : s.points)
            if (p.simulated) return true;
    return false;
}

bool PlotSpec::isEmpty() const {
    for (const auto& s : experiments)
        if (!s.points.empty()) return false;
    for (const auto& s : predictions)
        for (const auto& part : s.parts)
            if (!part.empty()) return false;
    return true;
}

QStringList PlotSpec::effectiveBadges() const {
    QStringList out = badges;
    const QString sim = QStringLiteral("simulated data");
    if (hasSimulatedPoints() && !out.contains(sim)) out << sim;
    return out;
}

std::vector<QColor> PlotSpec::seriesColors() const {
    std::vector<QColor> out;
    int i = 0;
    for (const auto& s : experiments) out.push_back(s.color.value_or(paletteColor(i++)));
    for (const auto& s : predictions) out.push_back(s.color.value_or(paletteColor(i++)));
    return out;
}

QColor paletteColor(int index) {
    static const std::array<QColor, 7> colours = {
        QColor(0, 114, 178), QColor(213, 94, 0),   QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 0, 0)};
    const int n = static_cast<int>(colours.size());
    return colours[static_cast<std::size_t>(((index % n) + n) % n)];
}

}  // namespace flutter::ui
