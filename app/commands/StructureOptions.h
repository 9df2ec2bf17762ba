#pragma once
// Options shared by the `analyze laminate|modes|static|nodelines` commands (docs/cli/structure.md).
#include "core/structure/StructuralModel.h"

#include <QCommandLineParser>

namespace flutter::app {

// Adds --specimen, --modes, --gauss, --fairing-bending-knockdown, --fairing-torsion-knockdown.
void addModelOptions(QCommandLineParser& p);
// Builds the model of --specimen (required) from the options; cubic stiffening as given.
structure::StructuralModel modelFromOptions(const QCommandLineParser& p, bool cubic = false,
                                            const double* cubicOverride = nullptr);

}  // namespace flutter::app
