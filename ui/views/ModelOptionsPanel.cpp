#include "ui/views/ModelOptionsPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QSpinBox>
#include <algorithm>

namespace flutter::ui {

ModelOptionsPanel::ModelOptionsPanel(QWidget* parent) : QWidget(parent) {
    auto* f = new QFormLayout(this);
    modes_ = new QSpinBox();
    modes_->setRange(1, 5);
    modes_->setObjectName("modes");
    f->addRow(tr("Modes"), modes_);
    auto check = [&](const QString& text, const char* name) {
        auto* c = new QCheckBox(text);
        c->setObjectName(name);
        f->addRow(c);
        connect(c, &QCheckBox::toggled, this, [this] {
            if (!updating_) emit optionsChanged();
        });
        return c;
    };
    cubic_ = check(tr("Cubic stiffening (K22^C)"), "cubicStiffening");
    nonlinear_ = check(tr("Nonlinear aerodynamics (stall)"), "nonlinearAerodynamics");
    drop_ = check(tr("Spanwise lift drop (C-2)"), "spanwiseDrop");
    finiteSpan_ = check(tr("Finite-span reduction (C-3)"), "finiteSpanReduction");
    exact_ = check(tr("Exact angle (atan)"), "exactAngle");
    boundary_ = check(tr("Harmonic-balance flutter boundary"), "flutterBoundary");
    curves_ = new QComboBox();
    curves_->setObjectName("curveSet");
    curves_->setEditable(true);
    curves_->addItems({"appendix-c-wing", "naca0012-2d", "naca0012-mcalister-static"});
    f->addRow(tr("Curve set"), curves_);
    onera_ = new QComboBox();
    onera_->setObjectName("oneraSet");
    onera_->setEditable(true);
    onera_->addItems({"appendix-d", "appendix-d-low-re"});
    f->addRow(tr("ONERA set"), onera_);
    // The limit cycles' harmonic balance (docs/validation-aeroelastic.md): harmonics 1..7, the
    // thesis' frozen stall coefficients or the stall evaluated in time (AFT).
    harmonics_ = new QSpinBox();
    harmonics_->setRange(1, 7);
    harmonics_->setObjectName("harmonics");
    f->addRow(tr("Harmonics"), harmonics_);
    hbMethod_ = new QComboBox();
    hbMethod_->setObjectName("hbMethod");
    hbMethod_->addItem(tr("thesis (frozen stall)"), "thesis");
    hbMethod_->addItem(tr("stall in time (AFT)"), "aft");
    f->addRow(tr("Harmonic balance"), hbMethod_);
    connect(harmonics_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] {
        if (!updating_) emit optionsChanged();
    });
    connect(hbMethod_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        if (!updating_) emit optionsChanged();
    });
    connect(modes_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] {
        if (!updating_) emit optionsChanged();
    });
    for (auto* c : {curves_, onera_})
        connect(c, &QComboBox::currentTextChanged, this, [this] {
            if (!updating_) emit optionsChanged();
        });
    setOptions({});
}

void ModelOptionsPanel::setOptions(const ModelOptions& o) {
    updating_ = true;
    airDensity_ = o.airDensity;
    modes_->setValue(o.modes);
    cubic_->setChecked(o.cubicStiffening);
    nonlinear_->setChecked(o.nonlinearAerodynamics);
    drop_->setChecked(o.spanwiseDrop);
    finiteSpan_->setChecked(o.finiteSpanReduction);
    exact_->setChecked(o.exactAngle);
    boundary_->setChecked(o.flutterBoundary);
    curves_->setCurrentText(QString::fromStdString(o.curveSet));
    onera_->setCurrentText(QString::fromStdString(o.oneraSet));
    harmonics_->setValue(o.harmonics);
    hbMethod_->setCurrentIndex(
        std::max(0, hbMethod_->findData(QString::fromStdString(o.hbMethod))));
    updating_ = false;
}

ModelOptions ModelOptionsPanel::options() const {
    ModelOptions o;
    o.modes = modes_->value();
    o.cubicStiffening = cubic_->isChecked();
    o.nonlinearAerodynamics = nonlinear_->isChecked();
    o.spanwiseDrop = drop_->isChecked();
    o.finiteSpanReduction = finiteSpan_->isChecked();
    o.exactAngle = exact_->isChecked();
    o.flutterBoundary = boundary_->isChecked();
    o.curveSet = curves_->currentText().toStdString();
    o.oneraSet = onera_->currentText().toStdString();
    o.harmonics = harmonics_->value();
    o.hbMethod = hbMethod_->currentData().toString().toStdString();
    o.airDensity = airDensity_;  // not edited here: kept as the series states it
    return o;
}

}  // namespace flutter::ui
