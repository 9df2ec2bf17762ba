// flutterlab analyze laminate --layup "[+15_2/0]s" [--material NAME] [--ply-thickness M]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/SpecimenLookup.h"
#include "core/common/Units.h"
#include "core/laminate/LaminateStiffness.h"

#include <QTextStream>

namespace flutter::app {
namespace {

int runLaminate(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"layup", "Layup in lab notation, e.g. \"[+15_2/0]s\".", "LAYUP"});
    p.addOption({"material", "Ply material name (default \"AS4/3501-6 (flexural)\").", "NAME",
                 "AS4/3501-6 (flexural)"});
    p.addOption({"ply-thickness", "Ply thickness [m] overriding the material's.", "M"});
    p.addOption(
        {"db", "Take the material from this lab database (default: the bundled library).", "FILE"});
    if (!parseArgs(p, args, "Laminate stiffness A, B, D (thesis (2-1)-(2-4)).")) return 0;
    if (!p.isSet("layup")) throw UsageError("--layup is required");
    const laminate::Layup layup = laminate::parseLayup(p.value("layup").toStdString());
    const laminate::PlyMaterial& ply =
        lookupMaterials(p.value("db")).ply(p.value("material").toStdString());
    const double tp = optionalDouble(p, "ply-thickness", 0.0);
    if (p.isSet("ply-thickness")) requirePositive("ply thickness", tp);
    const laminate::LaminateStiffness L = laminate::laminateStiffness(layup, ply, tp);
    if (p.isSet("json")) {
        QJsonObject o{{"D", toJson(Eigen::MatrixXd(L.D))},
                      {"A", toJson(Eigen::MatrixXd(L.A))},
                      {"B", toJson(Eigen::MatrixXd(L.B))},
                      {"thickness_m", L.thickness},
                      {"mass_per_area_kg_m2", L.massPerArea},
                      {"plies_deg", toJson(layup.angles)},
                      {"unsymmetric", L.unsymmetric},
                      {"material", QString::fromStdString(ply.name)},
                      {"material_status", QString::fromStdString(laminate::toString(ply.status))},
                      {"warnings", toJson(L.unsymmetric ? std::vector<std::string>{L.warning}
                                                        : std::vector<std::string>{})}};
        printJson(o);
    } else {
        QTextStream out(stdout);
        out << "layup " << p.value("layup") << " (" << layup.plies() << " plies), "
            << QString::fromStdString(ply.name) << "\nthickness " << units::mToMm(L.thickness)
            << " mm\nD [N m]:\n";
        for (int i = 0; i < 3; ++i)
            out << "  " << L.D(i, 0) << "  " << L.D(i, 1) << "  " << L.D(i, 2) << "\n";
        if (L.unsymmetric) out << "warning: " << QString::fromStdString(L.warning) << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"analyze", "laminate", "laminate stiffness A, B, D of a layup", false, &runLaminate}};

}  // namespace
}  // namespace flutter::app
