#include "core/correlation/CorrelationNotes.h"

#include <algorithm>

namespace flutter::correlation {

void CorrelationNotes::add(const std::string& note) {
    if (note.empty() || std::find(lines_.begin(), lines_.end(), note) != lines_.end()) return;
    lines_.push_back(note);
}

namespace {
std::string describe(const std::string& name, laminate::MaterialStatus status,
                     const std::string& source) {
    const std::string what = status == laminate::MaterialStatus::Assumed
                                 ? "Assumed material: "
                                 : "Nominal material (not measured): ";
    return what + name + (source.empty() ? "" : " (" + source + ")");
}
}  // namespace

void CorrelationNotes::addMaterials(const structure::Specimen& s,
                                    const laminate::MaterialLibrary& lib) {
    if (const auto* p = lib.findPly(s.plyMaterial);
        p && p->status != laminate::MaterialStatus::Measured)
        add(describe(p->name, p->status, p->source));
    if (s.hasFairing())
        if (const auto* f = lib.findIsotropic(s.fairingMaterial);
            f && f->status != laminate::MaterialStatus::Measured)
            add(describe(f->name, f->status, f->source));
}

void CorrelationNotes::addSimulatedRuns(const std::string& series,
                                        const std::vector<lab::WindTunnelRun>& runs) {
    const auto n =
        std::count_if(runs.begin(), runs.end(), [](const auto& r) { return r.simulated; });
    if (n > 0)
        add("Simulated data: " + std::to_string(n) + " of " + std::to_string(runs.size()) +
            " runs of series '" + series + "' are simulated, not measured");
}

void CorrelationNotes::addNotConverged(const std::string& what, const std::string& reason) {
    add("Did not converge: " + what + (reason.empty() ? "" : ": " + reason));
}

}  // namespace flutter::correlation
