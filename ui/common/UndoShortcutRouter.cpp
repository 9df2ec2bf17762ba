#include "ui/common/UndoShortcutRouter.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextDocument>
#include <QTextEdit>

namespace flutter::ui {

void markTextSaved(QWidget& form) {
    for (auto* e : form.findChildren<QLineEdit*>()) e->setModified(false);
    for (auto* e : form.findChildren<QPlainTextEdit*>()) e->document()->setModified(false);
    for (auto* e : form.findChildren<QTextEdit*>()) e->document()->setModified(false);
}

UndoShortcutRouter::UndoShortcutRouter(QWidget& window, QObject* parent)
    : QObject(parent), window_(window) {
    qApp->installEventFilter(this);
}

UndoShortcutRouter::~UndoShortcutRouter() {
    if (qApp) qApp->removeEventFilter(this);
}

bool UndoShortcutRouter::inWindow(const QWidget* w) const {
    for (; w; w = w->parentWidget())  // across floating docks, which are windows of their own
        if (w == &window_) return true;
    return false;
}

bool UndoShortcutRouter::routesToStack(const QWidget* focus, bool redo) {
    for (const QWidget* w = focus; w; w = w->parentWidget()) {
        // A spin box's or combo box's text is its value: undo means the last command.
        if (qobject_cast<const QAbstractSpinBox*>(w) || qobject_cast<const QComboBox*>(w))
            return true;
        if (w->isWindow()) break;
    }
    // Typing not yet saved (the forms mark their fields unmodified on save) with a history.
    if (const auto* e = qobject_cast<const QLineEdit*>(focus))
        return !(e->isModified() && (redo ? e->isRedoAvailable() : e->isUndoAvailable()));
    const QTextDocument* doc = nullptr;
    if (const auto* e = qobject_cast<const QPlainTextEdit*>(focus)) doc = e->document();
    if (const auto* e = qobject_cast<const QTextEdit*>(focus)) doc = e->document();
    if (doc)
        return !(doc->isModified() && (redo ? doc->isRedoAvailable() : doc->isUndoAvailable()));
    return true;  // other widgets do not take the keys: the window's shortcuts get them anyway
}

bool UndoShortcutRouter::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ShortcutOverride) return false;
    auto* w = qobject_cast<QWidget*>(watched);
    if (!w || !inWindow(w)) return false;
    auto* key = static_cast<QKeyEvent*>(event);
    const bool undo = key->matches(QKeySequence::Undo);
    const bool redo =
        key->matches(QKeySequence::Redo) ||
        (key->key() == Qt::Key_Z && key->modifiers() == (Qt::ControlModifier | Qt::ShiftModifier));
    if (!undo && !redo) return false;
    if (!routesToStack(w, redo && !undo)) return false;
    // Not delivered and not accepted: the widget does not claim the key, so the shortcut map
    // triggers the Edit menu's Undo / Redo action of the window.
    event->ignore();
    return true;
}

}  // namespace flutter::ui
