#pragma once
// A LabWindow on a private copy of a demo database built once per test binary in a temporary
// folder (FLUTTERLAB_DEMO_DB points there), so the tests never touch the user's files.
#include "ui/LabWindow.h"

#include <QString>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <memory>

namespace flutter::ui {
class EntityForm;
}

namespace flutter::ui::test {

// Path of a fresh copy of the demo database (built on first use; frames when present).
QString demoDatabaseCopy(QTemporaryDir& dir);

class LabFixture : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    // Opens the window on a copy of the demo database through openInitialDatabase().
    LabWindow& window() { return *window_; }
    QTemporaryDir dir_;
    std::unique_ptr<LabWindow> window_;
};

// Sets a form field by key (line edits, combos, plain text, check boxes).
void fill(EntityForm& form, const QString& key, const QString& value);

}  // namespace flutter::ui::test
