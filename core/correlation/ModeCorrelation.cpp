#include "core/correlation/ModeCorrelation.h"

#include "core/common/Error.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/ModeShape.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace flutter::correlation {

using Kind = structure::RitzModeSet::Kind;

std::string shortModeLabel(Kind k) {
    switch (k) {
    case Kind::FirstBending: return "1B";
    case Kind::FirstTorsion: return "1T";
    case Kind::SecondBending: return "2B";
    case Kind::SecondTorsion: return "2T";
    case Kind::Chordwise: return "1C";
    }
    return "?";
}

std::vector<PredictedMode> predictedModes(const structure::StructuralModel& model) {
    const auto vib = structure::freeVibration(model);
    std::vector<PredictedMode> out;
    if (!vib.status.converged) return out;
    for (int k = 0; k < vib.shapes.cols(); ++k) {
        int best = 0;
        double bestShare = -1;
        for (int i = 0; i < vib.shapes.rows(); ++i) {
            const double share = std::abs(vib.shapes(i, k)) * std::sqrt(model.M(i, i));
            if (share > bestShare) bestShare = share, best = i;
        }
        const Kind kind = model.modes.kind(best);
        out.push_back({shortModeLabel(kind), structure::RitzModeSet::name(kind),
                       vib.frequenciesHz(k), vib.shapes.col(k)});
    }
    return out;
}

Eigen::VectorXd sampleAtPoints(const structure::StructuralModel& model, const Eigen::VectorXd& q,
                               const std::vector<lab::ModeShapePoint>& points) {
    if (q.size() != model.size())
        throw InputError("modal amplitudes", std::to_string(q.size()) + " values",
                         "must have one per mode");
    Eigen::VectorXd w(static_cast<Eigen::Index>(points.size()));
    for (size_t k = 0; k < points.size(); ++k)
        w(static_cast<Eigen::Index>(k)) =
            model.deflection(q, points[k].x, model.chord / 2 - points[k].y);
    return w;
}

double shapeMac(const structure::StructuralModel& model, const Eigen::VectorXd& q,
                const std::vector<lab::ModeShapePoint>& points) {
    if (points.empty())
        throw InputError("measured mode shape", "0 points", "must have at least one point");
    Eigen::VectorXd a(static_cast<Eigen::Index>(points.size()));
    for (size_t k = 0; k < points.size(); ++k) {
        if (!std::isfinite(points[k].amplitude) || !std::isfinite(points[k].x) ||
            !std::isfinite(points[k].y))
            throw InputError("measured mode shape point " + std::to_string(k + 1), "non-finite",
                             "must be finite");
        a(static_cast<Eigen::Index>(k)) = points[k].amplitude;
    }
    if (a.squaredNorm() == 0)
        throw InputError("measured mode shape", "all amplitudes zero", "must not vanish");
    const Eigen::VectorXd b = sampleAtPoints(model, q, points);
    if (b.squaredNorm() == 0) return 0;  // the predicted mode has a node at every point
    return structure::mac(a, b);
}

namespace {
// Why a measured shape cannot give a MAC ("" when it can): shapeMac's refusals, as text.
std::string shapeProblem(const std::vector<lab::ModeShapePoint>& points) {
    if (points.empty()) return "no shape points";
    double norm = 0;
    for (const auto& p : points) {
        if (!std::isfinite(p.amplitude) || !std::isfinite(p.x) || !std::isfinite(p.y))
            return "a non-finite shape point";
        norm += p.amplitude * p.amplitude;
    }
    return norm == 0 ? "all shape amplitudes zero" : "";
}
}  // namespace

std::vector<ModeComparison>
correlateModes(const structure::StructuralModel& model, const lab::VibrationTest& test,
               const std::map<std::string, Eigen::VectorXd>& measuredShapes) {
    const auto pred = predictedModes(model);
    std::vector<bool> used(pred.size(), false);
    std::vector<int> pairedWith(test.modes.size(), -1);
    // 0) measured modes with shape points: by the best MAC, largest first
    std::map<std::pair<size_t, size_t>, double> macs;
    for (size_t m = 0; m < test.modes.size(); ++m)
        if (shapeProblem(test.modes[m].shapePoints).empty())
            for (size_t p = 0; p < pred.size(); ++p)
                macs[{m, p}] = shapeMac(model, pred[p].shape, test.modes[m].shapePoints);
    std::vector<bool> byMac(test.modes.size(), false);
    for (;;) {
        double best = -1;
        std::pair<size_t, size_t> at{0, 0};
        for (const auto& [mp, v] : macs)
            if (pairedWith[mp.first] < 0 && !used[mp.second] && v > best) best = v, at = mp;
        if (best < 0) break;
        pairedWith[at.first] = static_cast<int>(at.second);
        used[at.second] = true;
        byMac[at.first] = true;
    }
    // 1) by label
    for (size_t m = 0; m < test.modes.size(); ++m)
        for (size_t p = 0; p < pred.size(); ++p)
            if (pairedWith[m] < 0 && !used[p] && pred[p].label == test.modes[m].label) {
                pairedWith[m] = static_cast<int>(p);
                used[p] = true;
                break;
            }
    // 2) the rest in ascending frequency
    std::vector<size_t> rest;
    for (size_t m = 0; m < test.modes.size(); ++m)
        if (pairedWith[m] < 0) rest.push_back(m);
    std::stable_sort(rest.begin(), rest.end(), [&](size_t a, size_t b) {
        return test.modes[a].frequency < test.modes[b].frequency;
    });
    size_t p = 0;
    for (size_t m : rest) {
        while (p < pred.size() && used[p]) ++p;
        if (p == pred.size()) break;
        pairedWith[m] = static_cast<int>(p);
        used[p] = true;
    }
    std::vector<ModeComparison> rows;
    for (size_t m = 0; m < test.modes.size(); ++m) {
        ModeComparison c;
        c.label = test.modes[m].label;
        c.measuredHz = test.modes[m].frequency;
        if (pairedWith[m] < 0) {
            c.missingReason = pred.empty() ? "free vibration did not converge"
                                           : "no predicted mode left to pair with";
        } else {
            const auto& pm = pred[static_cast<size_t>(pairedWith[m])];
            c.predictedMode = pm.name;
            c.predictedHz = pm.frequencyHz;
            c.pairedByMac = byMac[m];
            const auto it = measuredShapes.find(c.label);
            if (byMac[m])
                c.mac = macs.at({m, static_cast<size_t>(pairedWith[m])});
            else if (!test.modes[m].shapePoints.empty()) {
                if (const std::string why = shapeProblem(test.modes[m].shapePoints); why.empty())
                    c.mac = shapeMac(model, pm.shape, test.modes[m].shapePoints);
                else
                    c.missingReason =
                        "measured mode shape unusable: " + why;  // the other modes go on
            } else if (it != measuredShapes.end() && it->second.size() == pm.shape.size())
                c.mac = structure::mac(pm.shape, it->second);
            else
                c.missingReason = "no measured mode shape";
        }
        rows.push_back(std::move(c));
    }
    return rows;
}

}  // namespace flutter::correlation
