#include "fuzzyforce/io/json.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "fuzzyforce/view/json.hpp"

namespace fuzzyforce {
namespace {

using namespace std::string_literals;

TEST(JsonString, EscapesQuotesBackslashesAndEveryControlCharacter) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", R"("")"},
      {"plain", R"("plain")"},
      {R"(say "hi")", R"("say \"hi\"")"},
      {R"(C:\dir\)", R"("C:\\dir\\")"},
      {R"(\")", R"("\\\"")"},
      {"a\nb\rc\td", R"("a\nb\rc\td")"},
      {"\b\f", R"("\b\f")"},
      {"\x01\x1f", R"("\u0001\u001f")"},
      {"nul\0end"s, R"("nul\u0000end")"},
      {"\x1b[31m", R"("\u001b[31m")"},
      {"\x7f", "\"\x7f\""},                           // DEL is no control character in JSON
      {"f\xc3\xa9 \xe2\x86\x92 \xf0\x9f\x98\x80", "\"f\xc3\xa9 \xe2\x86\x92 \xf0\x9f\x98\x80\""},
      {"</script> & <b>", R"("</script> & <b>")"},
      {"fuzzy_unidirectional", R"("fuzzy_unidirectional")"},
  };
  for (const auto& [in, out] : cases) {
    EXPECT_EQ(json_literal(in), out) << in;
    std::string appended = "x:";
    append_json_literal(appended, in);
    EXPECT_EQ(appended, "x:" + out) << in;
  }
}

TEST(JsonString, ScriptTargetAlsoEscapesTheHtmlCharacters) {
  EXPECT_EQ(json_literal("</script> & <b>", JsonTarget::kHtmlScript),
            R"("\u003c/script\u003e \u0026 \u003cb\u003e")");
  EXPECT_EQ(json_literal("a\n\"\\\x02", JsonTarget::kHtmlScript), R"("a\n\"\\\u0002")");
  EXPECT_EQ(view::json_string("<"), R"("\u003c")");
}

TEST(JsonString, EveryByteRoundTripsThroughTheParser) {
  std::string all;
  for (int c = 0; c < 256; ++c) all += static_cast<char>(c);
  for (const JsonTarget target : {JsonTarget::kFile, JsonTarget::kHtmlScript}) {
    const std::string lit = json_literal(all, target);
    for (const char c : lit) EXPECT_GE(static_cast<unsigned char>(c), 0x20);
    const view::JsonValue v = view::parse_json(lit, "test");
    ASSERT_EQ(v.kind, view::JsonValue::Kind::kString);
    EXPECT_EQ(v.string, all);
  }
}

}  // namespace
}  // namespace fuzzyforce
