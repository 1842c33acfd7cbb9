#pragma once
// Text made safe for an HTML page, as element text or inside a quoted attribute: & < > " ' become entities,
// and so do { and }, so that a user's string can never form a {{SLOT}} of a page template (the replay page
// fills its slots by name) or be read as one. A browser shows every one of them as the character itself.
#include <string>

namespace rotorlab {

std::string html_escape(const std::string& text);

}  // namespace rotorlab
