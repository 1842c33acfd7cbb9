#include "core/html_escape.h"

namespace rotorlab {

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '{': out += "&#123;"; break;
      case '}': out += "&#125;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace rotorlab
