#include "ui/plots/PlotSpec.h"

#include "core/common/Units.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace flutter::ui {

QString runDescription(const PointRun& run) {
    const QString series = run.series.isEmpty() ? QString() : QString(" (%1)").arg(run.series);
    return QString("Run %1%2: U = %3 m/s, root angle %4°, %5, %6")
        .arg(run.number)
        .arg(series)
        .arg(run.velocity, 0, 'f', 2)
        .arg(units::radToDeg(run.rootAngle), 0, 'f', 2)
        .arg(run.status.isEmpty() ? QStringLiteral("status not recorded") : run.status)
        .arg(run.simulated ? QStringLiteral("simulated") : QStringLiteral("measured"));
}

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

QColor velocityColor(double velocity) {
    // Anchors of the "plasma" scale between 0 and 0.85 (the yellow end is too light on white).
    static const std::array<QColor, 5> anchors = {QColor(13, 8, 135), QColor(106, 0, 168),
                                                  QColor(177, 42, 144), QColor(225, 100, 98),
                                                  QColor(240, 150, 50)};
    const double t = std::clamp(velocity / 50.0, 0.0, 1.0) * (anchors.size() - 1);
    const std::size_t i = std::min(anchors.size() - 2, static_cast<std::size_t>(t));
    const double f = t - static_cast<double>(i);
    const QColor &a = anchors[i], &b = anchors[i + 1];
    auto mix = [f](int x, int y) { return static_cast<int>(std::lround(x + f * (y - x))); };
    return QColor(mix(a.red(), b.red()), mix(a.green(), b.green()), mix(a.blue(), b.blue()));
}

QColor paletteColor(int index) {
    static const std::array<QColor, 7> colours = {
        QColor(0, 114, 178), QColor(213, 94, 0),   QColor(0, 158, 115), QColor(204, 121, 167),
        QColor(230, 159, 0), QColor(86, 180, 233), QColor(0, 0, 0)};
    const int n = static_cast<int>(colours.size());
    return colours[static_cast<std::size_t>(((index % n) + n) % n)];
}

}  // namespace flutter::ui
