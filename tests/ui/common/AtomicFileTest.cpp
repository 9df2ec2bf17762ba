#include "ui/common/AtomicFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using flutter::ui::writeFileAtomically;

TEST(AtomicFile, ReplacesTheWholeFileAndLeavesNoTemporary) {
    QTemporaryDir dir;
    const QString path = dir.filePath("out.csv");
    ASSERT_TRUE(writeFileAtomically(path, QByteArray(1000, 'a')));
    ASSERT_TRUE(writeFileAtomically(path, "short\r\n"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("short\r\n"));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{"out.csv"});
}

TEST(AtomicFile, FailureNamesThePathAndKeepsTheOldFile) {
    QTemporaryDir dir;
    const QString blocker = dir.filePath("file");
    ASSERT_TRUE(writeFileAtomically(blocker, "old"));
    QString error;
    EXPECT_FALSE(writeFileAtomically(blocker + "/inside.pdf", "new", &error));  // parent is a file
    EXPECT_TRUE(error.contains(blocker + "/inside.pdf")) << error.toStdString();
    QFile f(blocker);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("old"));
}
