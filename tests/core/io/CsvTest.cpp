#include "core/io/Csv.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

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
