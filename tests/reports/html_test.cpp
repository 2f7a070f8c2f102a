// HTML escaping, the script-safe JSON, base64 (RFC 4648 test vectors),
// template filling and atomic writing.
#include "reports/html.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace tensegrity::reports;

TEST(Html, EscapesEveryMarkupCharacter) {
  EXPECT_EQ(escape_html("<a href=\"x\">Tom & 'Jerry'</a>"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
  EXPECT_EQ(escape_html("plain text 123"), "plain text 123");
}

TEST(Html, ScriptJsonHasNoAngleBracketAndParsesBack) {
  nlohmann::json v = {{"name", "</script><script>alert(1)</script>"}, {"c", "<!-- x -->"}, {"n", 1.5}};
  std::string text = json_for_script(v);
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(text), v);
}

TEST(Html, ScriptJsonReplacesInvalidUtf8InsteadOfThrowing) {
  nlohmann::json v = std::string("bad \xff byte");
  std::string text;
  ASSERT_NO_THROW(text = json_for_script(v));
  EXPECT_NE(text.find("bad"), std::string::npos);
}

TEST(Html, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(Html, FixedFormatsAndMarksMissing) {
  EXPECT_EQ(fixed(1.23456, 2), "1.23");
  EXPECT_EQ(fixed(-0.001, 2), "0.00");
  EXPECT_EQ(fixed(std::nan(""), 2), "-");
}

TEST(Html, TemplateFillsOncePassAndRejectsUnknownNames) {
  std::map<std::string, std::string> v{{"A", "{{B}}"}, {"B", "b"}};
  EXPECT_EQ(fill_template("x{{A}}y{{B}}", v, "t"), "x{{B}}yb");  // substituted text not rescanned
  EXPECT_THROW(fill_template("{{C}}", v, "t"), std::runtime_error);
}

TEST(Html, AtomicWriteLeavesNoTemporaryFile) {
  tensegrity::testing::ScratchDir dir;
  auto path = (dir / "sub/report.html").string();
  write_file_atomically(path, "hello");
  EXPECT_EQ(read_text_file(path), "hello");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  write_file_atomically(path, "again");
  EXPECT_EQ(read_text_file(path), "again");
}

TEST(Html, ReadingAMissingFileNamesIt) {
  try {
    read_text_file("/nonexistent/x.txt");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.txt"), std::string::npos);
  }
}
