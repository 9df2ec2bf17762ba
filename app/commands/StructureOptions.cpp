#include "app/commands/StructureOptions.h"

#include "app/CliOptions.h"
#include "app/SpecimenLookup.h"

namespace flutter::app {

void addModelOptions(QCommandLineParser& p) {
    p.addOption({"specimen", "Specimen code, e.g. P-0290.", "CODE"});
    p.addOption({"db", "Lab database (default: the demo database, built on first use).", "FILE"});
    p.addOption({"modes", "Number of Ritz modes 1..5 (default 5).", "N"});
    p.addOption({"gauss", "Gauss points per direction and span segment (default 12).", "N"});
    p.addOption({"fairing-bending-knockdown", "Factor on the foam's D11, D12 (default 1).", "F"});
    p.addOption({"fairing-torsion-knockdown", "Factor on the foam's D66 (default 1).", "F"});
}

structure::StructuralModel modelFromOptions(const QCommandLineParser& p, bool cubic,
                                            const double* cubicOverride) {
    if (!p.isSet("specimen")) throw UsageError("--specimen is required");
    const SpecimenSource src = lookupSpecimen(p.value("specimen"), p.value("db"));
    structure::StructuralOptions o;
    o.modes = optionalInt(p, "modes", o.modes);
    o.gaussPoints = optionalInt(p, "gauss", o.gaussPoints);
    o.fairingBendingKnockdown = optionalDouble(p, "fairing-bending-knockdown", 1.0);
    o.fairingTorsionKnockdown = optionalDouble(p, "fairing-torsion-knockdown", 1.0);
    o.cubicStiffening = cubic;
    if (cubicOverride) o.cubicTorsion = *cubicOverride;
    return structure::buildStructuralModel(src.specimen, *src.materials, o);
}

}  // namespace flutter::app
