#include "ui/project/TreeState.h"

#include "ui/project/ProjectTreeModel.h"

#include <QHash>
#include <QItemSelectionModel>
#include <QScrollBar>
#include <QTreeView>

namespace flutter::ui {
namespace {

// Every node of the model under `parent` by its key.
void indexNodes(const QAbstractItemModel& m, const QModelIndex& parent,
                QHash<QString, QModelIndex>& out) {
    for (int r = 0; r < m.rowCount(parent); ++r) {
        const QModelIndex i = m.index(r, 0, parent);
        out.insert(treeNodeKey(i), i);
        indexNodes(m, i, out);
    }
}

void collectExpanded(const QTreeView& tree, const QModelIndex& parent, QSet<QString>& out) {
    const QAbstractItemModel* m = tree.model();
    for (int r = 0; r < m->rowCount(parent); ++r) {
        const QModelIndex i = m->index(r, 0, parent);
        if (!tree.isExpanded(i)) continue;  // a closed node's children are not shown either
        out.insert(treeNodeKey(i));
        collectExpanded(tree, i, out);
    }
}

}  // namespace

QString treeNodeKey(const QModelIndex& index) {
    if (!index.isValid()) return {};
    const NodeKind kind = ProjectTreeModel::kind(index);
    if (kind != NodeKind::Group)
        return QString("%1:%2").arg(static_cast<int>(kind)).arg(ProjectTreeModel::id(index));
    return treeNodeKey(index.parent()) + "/" + ProjectTreeModel::name(index);
}

TreeState captureTreeState(const QTreeView& tree) {
    TreeState s;
    if (!tree.model()) return s;
    collectExpanded(tree, QModelIndex(), s.expanded);
    for (QModelIndex i = tree.currentIndex(); i.isValid(); i = i.parent())
        s.currentPath << treeNodeKey(i);
    s.verticalScroll = tree.verticalScrollBar()->value();
    s.horizontalScroll = tree.horizontalScrollBar()->value();
    return s;
}

void restoreTreeState(QTreeView& tree, const TreeState& s) {
    if (!tree.model()) return;
    QHash<QString, QModelIndex> nodes;
    indexNodes(*tree.model(), QModelIndex(), nodes);
    tree.collapseAll();
    for (const QString& key : s.expanded)
        if (const auto it = nodes.constFind(key); it != nodes.constEnd()) tree.expand(*it);
    for (const QString& key : s.currentPath)
        if (const auto it = nodes.constFind(key); it != nodes.constEnd()) {
            // Selecting does not scroll here: the scroll position below is the user's.
            tree.selectionModel()->setCurrentIndex(*it, QItemSelectionModel::ClearAndSelect);
            break;
        }
    tree.doItemsLayout();  // the scroll bars' ranges for the rows now shown
    tree.verticalScrollBar()->setValue(s.verticalScroll);
    tree.horizontalScrollBar()->setValue(s.horizontalScroll);
}

}  // namespace flutter::ui
