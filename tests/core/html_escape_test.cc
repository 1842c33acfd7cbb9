// The one HTML escape of the gallery and the replay page: each special character becomes the entity the
// HTML standard names for it (or its code point, for braces), every other byte stays, and decoding the
// result as a browser does gives back the text.
#include "core/html_escape.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace rotorlab {
namespace {

// A browser's decoding of the entities html_escape may write, done independently of it.
std::string decoded(const std::string& html) {
  const std::map<std::string, char> named = {{"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}};
  std::string out;
  for (size_t i = 0; i < html.size(); ++i) {
    const size_t semi = html.find(';', i);
    if (html[i] != '&' || semi == std::string::npos) {
      out += html[i];
      continue;
    }
    const std::string entity = html.substr(i + 1, semi - i - 1);
    out += entity[0] == '#' ? static_cast<char>(std::stoi(entity.substr(1))) : named.at(entity);
    i = semi;
  }
  return out;
}

TEST(HtmlEscape, EachSpecialCharacterBecomesItsEntity) {
  EXPECT_EQ(html_escape("a < b && c > \"d\" 'e'"), "a &lt; b &amp;&amp; c &gt; &quot;d&quot; &#39;e&#39;");
  EXPECT_EQ(html_escape("{{TITLE}}"), "&#123;&#123;TITLE&#125;&#125;");
  EXPECT_EQ(html_escape("plain text, ünïcode 3.5 m/s"), "plain text, ünïcode 3.5 m/s");
  EXPECT_EQ(html_escape(""), "");
}

// Whatever the text, nothing in the result can open a tag, end an attribute or form a slot, and a
// browser reads the text back unchanged.
TEST(HtmlEscape, NoByteCanEscapeItsPlaceAndTheTextComesBack) {
  std::string every;
  for (int c = 1; c < 256; ++c) every += static_cast<char>(c);
  const std::string html = html_escape(every + "&amp;");
  for (char special : std::string("<>\"'{}")) EXPECT_EQ(html.find(special), std::string::npos) << special;
  EXPECT_EQ(decoded(html), every + "&amp;");
}

}  // namespace
}  // namespace rotorlab
