#include "db/Connection.h"

#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

using namespace flutter::db;

TEST(Connection, OpensWalWithForeignKeys) {
    std::string path = "/tmp/flutterlab_conn_" + std::to_string(getpid()) + ".db";
    std::remove(path.c_str());
    {
        Connection c(path);
        sqlite3_stmt* st = nullptr;
        ASSERT_EQ(sqlite3_prepare_v2(c.handle(), "PRAGMA journal_mode", -1, &st, nullptr),
                  SQLITE_OK);
        ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
        EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(st, 0)), "wal");
        sqlite3_finalize(st);
        ASSERT_EQ(sqlite3_prepare_v2(c.handle(), "PRAGMA foreign_keys", -1, &st, nullptr),
                  SQLITE_OK);
        ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
        EXPECT_EQ(sqlite3_column_int(st, 0), 1);
        sqlite3_finalize(st);
        c.setUserVersion(3);
        EXPECT_EQ(c.userVersion(), 3);
    }
    EXPECT_THROW(Connection("/nonexistent-dir/x.db"), DbError);
    for (const char* ext : {"", "-wal", "-shm"}) std::remove((path + ext).c_str());
}
