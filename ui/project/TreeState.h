#pragma once
// What the user made of the project tree — which nodes are open, which one is selected and
// where the view is scrolled — kept across a refill of the model (a save, undo, redo or a
// background reload rebuilds the tree from a new snapshot). Nodes are keyed by what they are,
// never by row: an entity by its kind and database id ("7:42" = run 42), a folder by its
// entity's key and its title ("3:5/Test series"), so rows added or removed above a node do not
// move the state to another one.
#include <QSet>
#include <QString>
#include <QStringList>

class QModelIndex;
class QTreeView;

namespace flutter::ui {

struct TreeState {
    QSet<QString> expanded;
    // The selected node's key, then its ancestors' (when it went away — a run whose creation
    // was undone — its nearest ancestor still there is selected instead).
    QStringList currentPath;
    int verticalScroll = 0, horizontalScroll = 0;
};

QString treeNodeKey(const QModelIndex& index);
TreeState captureTreeState(const QTreeView& tree);
// Expands, selects and scrolls as in `state`; nodes that are no longer there are skipped.
void restoreTreeState(QTreeView& tree, const TreeState& state);

}  // namespace flutter::ui
