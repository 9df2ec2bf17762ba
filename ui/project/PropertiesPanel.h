#pragma once
// The properties dock's content: name/value pairs of the selected project-tree node.
#include <QTableWidget>

namespace flutter::ui {

class PropertiesPanel : public QTableWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(QWidget* parent = nullptr);
    void showNode(const QModelIndex& index);     // invalid index clears the panel
    QString valueOf(const QString& name) const;  // "" when absent
};

}  // namespace flutter::ui
