#include "ui/editors/EntityForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

namespace flutter::ui {

EntityForm::EntityForm(const QString& title, QWidget* parent) : QWidget(parent) {
    auto* outer = new QVBoxLayout(this);
    auto* heading = new QLabel(QString("<b>%1</b>").arg(title.toHtmlEscaped()));
    outer->addWidget(heading);
    form_ = new QFormLayout();
    outer->addLayout(form_);
    general_ = new QLabel();
    general_->setObjectName("GeneralMessage");
    general_->setWordWrap(true);
    general_->setStyleSheet("color: #b00020");
    outer->addWidget(general_);
    auto* row = new QHBoxLayout();
    buttons_ = new QVBoxLayout();
    row->addLayout(buttons_);
    row->addStretch();
    outer->addLayout(row);
    outer->addStretch();
}

void EntityForm::addRow(const QString& key, const QString& label, QWidget* input,
                        const QString& unit, const QString& match) {
    input->setObjectName(key);
    auto* box = new QWidget();
    auto* v = new QVBoxLayout(box);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(1);
    auto* h = new QHBoxLayout();
    h->addWidget(input, 1);
    if (!unit.isEmpty()) h->addWidget(new QLabel(unit));
    v->addLayout(h);
    auto* error = new QLabel();
    error->setObjectName(key + "_error");
    error->setStyleSheet("color: #b00020");
    error->setWordWrap(true);
    error->hide();
    v->addWidget(error);
    form_->addRow(label, box);
    fields_[key] =
        Field{label, match.isEmpty() ? label.toLower() : match.toLower(), input, error, {}};
    order_ << key;
}

void EntityForm::addText(const QString& key, const QString& label, const QString& value,
                         const QString& match) {
    addRow(key, label, new QLineEdit(value), {}, match);
}

void EntityForm::addNumber(const QString& key, const QString& label, const QString& unit,
                           const QString& value, const QString& match) {
    auto* e = new QLineEdit(value);
    e->setAlignment(Qt::AlignRight);
    addRow(key, label, e, unit, match);
    fields_[key].unit = unit;
}

void EntityForm::addChoice(const QString& key, const QString& label, const QStringList& choices,
                           const QString& match) {
    auto* c = new QComboBox();
    c->addItems(choices);
    addRow(key, label, c, {}, match);
}

void EntityForm::addCheck(const QString& key, const QString& label) {
    addRow(key, label, new QCheckBox(), {}, {});
}

void EntityForm::addLines(const QString& key, const QString& label, const QString& placeholder,
                          const QString& match) {
    auto* e = new QPlainTextEdit();
    e->setPlaceholderText(placeholder);
    e->setTabChangesFocus(true);
    e->setMaximumHeight(110);
    addRow(key, label, e, {}, match);
}

QPushButton* EntityForm::addButton(const QString& text) {
    auto* b = new QPushButton(text);
    buttons_->addWidget(b);
    return b;
}

QWidget* EntityForm::field(const QString& key) const { return fields_.value(key).input; }

QString EntityForm::text(const QString& key) const {
    QWidget* w = field(key);
    if (auto* e = qobject_cast<QLineEdit*>(w)) return e->text().trimmed();
    if (auto* c = qobject_cast<QComboBox*>(w)) return c->currentText();
    if (auto* p = qobject_cast<QPlainTextEdit*>(w)) return p->toPlainText().trimmed();
    return {};
}

double EntityForm::number(const QString& key) const {
    const auto v = optNumber(key);
    if (!v) throw InputError(fields_.value(key).match.toStdString(), "", "is required");
    return *v;
}

std::optional<double> EntityForm::optNumber(const QString& key) const {
    const QString t = text(key);
    if (t.isEmpty()) return std::nullopt;
    bool ok = false;
    const double v = QString(t).replace(',', '.').toDouble(&ok);
    if (!ok || !std::isfinite(v))
        throw InputError(fields_.value(key).match.toStdString(), t.toStdString(),
                         "must be a number");
    return v;
}

bool EntityForm::checked(const QString& key) const {
    auto* c = qobject_cast<QCheckBox*>(field(key));
    return c && c->isChecked();
}

void EntityForm::setValue(const QString& key, const QString& value) {
    QWidget* w = field(key);
    if (auto* e = qobject_cast<QLineEdit*>(w))
        e->setText(value);
    else if (auto* c = qobject_cast<QComboBox*>(w))
        c->setCurrentText(value);
    else if (auto* p = qobject_cast<QPlainTextEdit*>(w))
        p->setPlainText(value);
    else if (auto* b = qobject_cast<QCheckBox*>(w))
        b->setChecked(value == "1" || value == "true" || value == "yes");
}

void EntityForm::clearErrors() {
    for (auto& f : fields_) {
        f.error->clear();
        f.error->hide();
    }
    general_->clear();
    general_->setStyleSheet("color: #b00020");
}

void EntityForm::showError(const InputError& e) {
    const QString where = QString::fromStdString(e.field()).toLower();
    QString best;
    int bestLen = 0;
    for (auto it = fields_.cbegin(); it != fields_.cend(); ++it)
        if (where.endsWith(it->match) && it->match.size() > bestLen)
            best = it.key(), bestLen = int(it->match.size());
    if (best.isEmpty())  // the field named inside the message ("point 2 load")
        for (auto it = fields_.cbegin(); it != fields_.cend(); ++it)
            if (where.contains(it->match) && it->match.size() > bestLen)
                best = it.key(), bestLen = int(it->match.size());
    if (best.isEmpty()) return showGeneralError(QString::fromStdString(e.what()));
    fields_[best].error->setText(typedMessage(best, e));
    fields_[best].error->show();
    general_->setText(tr("Not saved: %1").arg(fields_[best].label));
}

QString EntityForm::typedMessage(const QString& key, const InputError& e) const {
    const QString message = QString::fromStdString(e.what());
    const Field f = fields_.value(key);
    const QString typed = text(key);
    if (f.unit.isEmpty() || typed.isEmpty() || e.value().empty()) return message;
    bool isNumber = false;
    QString(typed).replace(',', '.').toDouble(&isNumber);
    if (!isNumber) return message;  // "abc" is quoted as it stands, without a unit
    return QString("%1 = %2 %3: %4")
        .arg(QString::fromStdString(e.field()), typed, f.unit, QString::fromStdString(e.rule()));
}

void EntityForm::showGeneralError(const QString& message) {
    general_->setStyleSheet("color: #b00020");
    general_->setText(message);
}

void EntityForm::showInfo(const QString& message) {
    general_->setStyleSheet("color: #006400");
    general_->setText(message);
}

QString EntityForm::errorText(const QString& key) const {
    const auto f = fields_.value(key);
    return f.error ? f.error->text() : QString();
}

QString EntityForm::generalError() const { return general_->text(); }

}  // namespace flutter::ui
