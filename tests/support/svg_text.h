#pragma once
// The text of an SVG written by PLplot's svg driver: its <tspan> contents with the numeric character
// references (&#x30; ...) it writes every character as decoded to UTF-8, joined by " | ".
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace rotorlab {
namespace testing {

inline std::string utf8(unsigned long code) {
  std::string out;
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
  return out;
}

inline std::string read_text_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

inline std::string svg_text(const std::string& path) {
  const std::string svg = read_text_file(path);
  std::string text;
  const std::regex tspan("<tspan[^>]*>([^<]*)</tspan>"), ref("&#x([0-9a-fA-F]+);");
  for (std::sregex_iterator it(svg.begin(), svg.end(), tspan), end; it != end; ++it) {
    const std::string raw = (*it)[1];
    std::string decoded;
    size_t last = 0;
    for (std::sregex_iterator r(raw.begin(), raw.end(), ref), rend; r != rend; ++r) {
      decoded += raw.substr(last, static_cast<size_t>(r->position()) - last) + utf8(std::stoul((*r)[1], nullptr, 16));
      last = static_cast<size_t>(r->position() + r->length());
    }
    text += (text.empty() ? "" : " | ") + decoded + raw.substr(last);
  }
  return text;
}

inline size_t count_of(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace testing
}  // namespace rotorlab
