#include "ui/project/PropertiesPanel.h"

#include "ui/project/ProjectTreeModel.h"

#include <QHeaderView>

namespace flutter::ui {

PropertiesPanel::PropertiesPanel(QWidget* parent) : QTableWidget(0, 2, parent) {
    setObjectName("PropertiesPanel");
    setHorizontalHeaderLabels({tr("Property"), tr("Value")});
    horizontalHeader()->setStretchLastSection(true);
    verticalHeader()->setVisible(false);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
}

void PropertiesPanel::showNode(const QModelIndex& index) {
    setRowCount(0);
    if (!index.isValid()) return;
    QList<QStringList> rows{{tr("Name"), ProjectTreeModel::name(index)}};
    for (const auto& v : index.data(ProjectTreeModel::PropertiesRole).toList())
        rows << v.toStringList();
    setRowCount(rows.size());
    for (int r = 0; r < rows.size(); ++r)
        for (int c = 0; c < 2 && c < rows[r].size(); ++c)
            setItem(r, c, new QTableWidgetItem(rows[r][c]));
}

QString PropertiesPanel::valueOf(const QString& name) const {
    for (int r = 0; r < rowCount(); ++r)
        if (item(r, 0) && item(r, 0)->text() == name)
            return item(r, 1) ? item(r, 1)->text() : QString();
    return {};
}

}  // namespace flutter::ui
