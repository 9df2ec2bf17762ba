#pragma once
// A form of labelled fields, each with its validation message right under it.
// Numbers are typed in lab units (the unit is shown after the field) and read back in SI by
// the editor through core/common/Units.h. showError(InputError) puts the record's validate()
// message next to the field the error names (matched on the field's `match` words, the
// longest match wins), or in the form's general message line. Never opens a dialog. A number
// typed in a lab unit is quoted as typed, with its unit; the rule is the record's own words.
// The message is word-wrapped under its field and never cut off (the form's minimum height
// grows with it).
#include "core/common/Error.h"

#include <QMap>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>

class QFormLayout;
class QLabel;
class QPushButton;
class QVBoxLayout;

namespace flutter::ui {

class EntityForm : public QWidget {
    Q_OBJECT
public:
    explicit EntityForm(const QString& title, QWidget* parent = nullptr);

    // `match`: the words the records' InputError field ends with ("free length"); default
    // the label in lower case.
    void addText(const QString& key, const QString& label, const QString& value = {},
                 const QString& match = {});
    void addNumber(const QString& key, const QString& label, const QString& unit,
                   const QString& value = {}, const QString& match = {});
    void addChoice(const QString& key, const QString& label, const QStringList& choices,
                   const QString& match = {});
    void addCheck(const QString& key, const QString& label);
    void addLines(const QString& key, const QString& label, const QString& placeholder,
                  const QString& match = {});
    QPushButton* addButton(const QString& text);  // a row of buttons under the fields

    QString text(const QString& key) const;  // trimmed
    // A required number: InputError(label, text, "must be a number") when empty or not a number.
    double number(const QString& key) const;
    std::optional<double> optNumber(const QString& key) const;  // empty -> nullopt
    bool checked(const QString& key) const;
    void setValue(const QString& key, const QString& value);
    QWidget* field(const QString& key) const;

    void clearErrors();
    void showError(const InputError& e);
    void showGeneralError(const QString& message);
    void showInfo(const QString& message);
    QString errorText(const QString& key) const;
    QString generalError() const;
    QStringList keys() const { return order_; }

private:
    struct Field {
        QString label, match;
        QWidget* input = nullptr;
        QLabel* error = nullptr;
        QString unit;  // the lab unit a number is typed in ("mm"); empty for other fields
    };
    // The record's message with the value as the lab typed it: the record judges in SI
    // ("free length = -0.305"), the lab reads what it typed ("free length = -305 mm").
    QString typedMessage(const QString& key, const InputError& e) const;
    void addRow(const QString& key, const QString& label, QWidget* input, const QString& unit,
                const QString& match);

    QFormLayout* form_ = nullptr;
    QVBoxLayout* buttons_ = nullptr;
    QLabel* general_ = nullptr;
    QMap<QString, Field> fields_;
    QStringList order_;
};

}  // namespace flutter::ui
