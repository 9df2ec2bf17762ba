#include "core/io/Csv.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <sstream>

using namespace flutter;

TEST(Csv, QuotesCommasNewlinesAndCommentsRoundTrip) {
    const std::vector<std::string> fields = {"plain",      "a,b",      "say \"hi\"",
                                             "two\nlines", "<script>", "Dugundji — ü"};
    const std::string text = "# comment one\nh1,h2,h3,h4,h5,h6\n" + csv::joinRow(fields) + "\r\n";
    csv::Table t = csv::parse(text);
    ASSERT_EQ(t.comments.size(), 1u);
    EXPECT_EQ(t.comments[0], " comment one");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0], fields);
    EXPECT_EQ(t.rowLines[0], 3);
    EXPECT_EQ(t.column("h3"), 2);
    EXPECT_EQ(t.column("nope"), -1);
}

TEST(Csv, EmptyTrailingFieldIsKept) {
    csv::Table t = csv::parse("a,b,c\n1,,\n");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0].size(), 3u);
}

TEST(Csv, UnterminatedQuoteNamesTheLine) {
    try {
        csv::parse("a,b\n1,2\n3,\"oops\n");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
}

TEST(Csv, StrictNumbers) {
    EXPECT_DOUBLE_EQ(csv::toDouble(" 98.0e9 ", "E"), 98.0e9);
    EXPECT_THROW(csv::toDouble("12abc", "E"), InputError);
    EXPECT_THROW(csv::toDouble("", "E"), InputError);
    EXPECT_THROW(csv::toDouble("nan", "E"), InputError);
    EXPECT_THROW(csv::toDouble("1e999", "E"), InputError);
}

// The streaming reader reads what parse() reads (the same records and lines), from a stream in
// blocks or from text in memory; a UTF-8 byte-order mark in front is not part of the header.
TEST(Csv, ReaderStreamsTheRecordsParseReads) {
    std::string text = "\xEF\xBB\xBF# made by a spreadsheet\r\nname,notes\r\n\r\n";
    for (int i = 0; i < 20000; ++i)  // well past one 64 KiB block
        text += "r" + std::to_string(i) + ",\"two\r\nlines, \"\"quoted\"\"\"\r\n";
    text += "last,";
    const csv::Table t = csv::parse(text);
    ASSERT_EQ(t.header, (std::vector<std::string>{"name", "notes"}));
    ASSERT_EQ(t.rows.size(), 20001u);
    EXPECT_EQ(t.comments, (std::vector<std::string>{" made by a spreadsheet"}));
    EXPECT_EQ(t.rows[7][1], "two\r\nlines, \"quoted\"");
    EXPECT_EQ(t.rowLines[1], 6);  // line 4 holds r0 and its quoted line break
    EXPECT_EQ(t.rows.back(), (std::vector<std::string>{"last", ""}));
    std::istringstream in(text);
    csv::Reader r(in);
    std::vector<std::string> rec;
    ASSERT_TRUE(r.next(rec));
    EXPECT_EQ(rec, t.header);
    for (size_t i = 0; i < t.rows.size(); ++i) {
        ASSERT_TRUE(r.next(rec)) << i;
        EXPECT_EQ(rec, t.rows[i]) << i;
        EXPECT_EQ(r.line(), t.rowLines[i]) << i;
    }
    EXPECT_FALSE(r.next(rec));
    // A byte-order mark anywhere else is data, and a lone mark is an empty text.
    EXPECT_EQ(csv::parse("a\n\xEF\xBB\xBF"
                         "b\n")
                  .rows.at(0)
                  .at(0),
              "\xEF\xBB\xBF"
              "b");
    EXPECT_TRUE(csv::parse("\xEF\xBB\xBF").header.empty());
}
