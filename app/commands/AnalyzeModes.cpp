// flutterlab analyze modes --specimen P-0290 [--modes 5]
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/StructureOptions.h"
#include "core/structure/FreeVibration.h"

#include <QTextStream>

namespace flutter::app {
namespace {

int runModes(const QStringList& args) {
    QCommandLineParser p;
    addModelOptions(p);
    if (!parseArgs(p, args, "Free vibration of a specimen's Rayleigh-Ritz model (thesis 2.6)."))
        return 0;
    const structure::StructuralModel m = modelFromOptions(p);
    const structure::VibrationModes v = structure::freeVibration(m);
    if (!v.status.converged) throw std::runtime_error("free vibration failed: " + v.status.reason);
    QJsonArray names;
    for (int i = 0; i < m.size(); ++i)
        names.append(QString::fromStdString(structure::RitzModeSet::name(m.modes.kind(i))));
    if (p.isSet("json")) {
        printJson(QJsonObject{{"specimen", QString::fromStdString(m.specimenCode)},
                              {"frequencies_hz", toJson(v.frequenciesHz)},
                              {"beta", m.beta},
                              {"torsion_g", QJsonArray{m.modes.g(1), m.modes.g(2)}},
                              {"torsion_f", QJsonArray{m.modes.f(1), m.modes.f(2)}},
                              {"K", toJson(m.K)},
                              {"M", toJson(m.M)},
                              {"ritz_modes", names},
                              {"eigenvectors", toJson(Eigen::MatrixXd(v.shapes.transpose()))},
                              {"warnings", toJson(m.warnings)}});
    } else {
        QTextStream out(stdout);
        out << m.specimenCode.c_str() << ": beta = " << m.beta << ", g = " << m.modes.g(1) << ", "
            << m.modes.g(2) << "\n";
        for (int k = 0; k < v.frequenciesHz.size(); ++k)
            out << "  mode " << k + 1 << ": " << QString::number(v.frequenciesHz(k), 'f', 2)
                << " Hz\n";
        for (const auto& w : m.warnings) out << "warning: " << w.c_str() << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"analyze", "modes", "natural frequencies and modes of a specimen", false, &runModes}};

}  // namespace
}  // namespace flutter::app
