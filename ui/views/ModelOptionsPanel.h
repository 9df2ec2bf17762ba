#pragma once
// The model options of one test series (docs/ui/application.md, Analyses): edits a ModelOptions and
// emits optionsChanged() after each change (the series view stores them and recomputes).
#include "ui/analysis/ModelOptions.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace flutter::ui {

class ModelOptionsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ModelOptionsPanel(QWidget* parent = nullptr);
    void setOptions(const ModelOptions& o);  // no signal
    ModelOptions options() const;

signals:
    void optionsChanged();

private:
    QSpinBox* modes_;
    QCheckBox *cubic_, *nonlinear_, *drop_, *finiteSpan_, *exact_, *boundary_;
    QComboBox *curves_, *onera_;
    QSpinBox* harmonics_;
    QComboBox* hbMethod_;
    std::optional<double> airDensity_;  // the series' own, when it states one
    bool updating_ = false;
};

}  // namespace flutter::ui
