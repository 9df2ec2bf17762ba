#pragma once
// The notes section of a correlation report (docs/cli/report.md, "What a report contains"):
// assumed data, simulated data and analyses that did not converge, each said once, in the order
// first met.
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <string>
#include <vector>

namespace flutter::correlation {

class CorrelationNotes {
public:
    void add(const std::string& note);  // ignored when already present or empty
    // "Assumed material: NAME (SOURCE)" for every material of the specimen whose status is
    // assumed, "Nominal material: ..." for nominal ones (literature values, not measured).
    void addMaterials(const structure::Specimen& specimen,
                      const laminate::MaterialLibrary& library);
    // "Simulated data: N of M runs of series 'S' are simulated, not measured" when N > 0.
    void addSimulatedRuns(const std::string& series, const std::vector<lab::WindTunnelRun>& runs);
    // "Did not converge: WHAT: REASON".
    void addNotConverged(const std::string& what, const std::string& reason);
    const std::vector<std::string>& lines() const { return lines_; }

private:
    std::vector<std::string> lines_;
};

}  // namespace flutter::correlation
