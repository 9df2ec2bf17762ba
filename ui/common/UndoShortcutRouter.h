#pragma once
// Ctrl+Z / Ctrl+Shift+Z (and the platform's other undo/redo keys) reach the window's undo stack
// wherever the keyboard focus is in the window (docs/ui/application.md "Editors and undo").
// Spin boxes, combo boxes and line edits accept those keys as a ShortcutOverride for their own
// text undo, so the Edit menu's shortcuts never fired from them. The rule:
//   * spin boxes, combo boxes, check boxes, buttons, views, ...: the window's stack;
//   * a line edit or text edit with typing not yet saved (modified since the form showed or
//     saved it: markTextSaved) and an undo (redo) history of its own undoes (redoes)
//     that typing first; once it has none, or after a save, the window's stack.
// Installed on the application; it only looks at widgets inside `window` (floating docks too).
#include <QObject>

class QUndoStack;
class QWidget;

namespace flutter::ui {

// After a form's save: its text fields' typing is saved, so Ctrl+Z in them goes to the window's
// stack (their modified flags are cleared; their text stays).
void markTextSaved(QWidget& form);

class UndoShortcutRouter : public QObject {
    Q_OBJECT
public:
    UndoShortcutRouter(QWidget& window, QObject* parent = nullptr);
    ~UndoShortcutRouter() override;

    // True when the undo (redo) key pressed in `focus` goes to the window's stack.
    static bool routesToStack(const QWidget* focus, bool redo);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool inWindow(const QWidget* w) const;
    QWidget& window_;
};

}  // namespace flutter::ui
