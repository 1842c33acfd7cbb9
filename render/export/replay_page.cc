#include "render/export/replay_page.h"

#include <filesystem>

#include "core/data_dir.h"
#include "core/html_escape.h"
#include "core/input_file.h"

namespace rotorlab {
namespace {

constexpr std::uintmax_t kMaxAssetBytes = 16u << 20;  // the bundled script is about 700 kB

// A script inlined in <script> must not close it early.
std::string script_safe(std::string script) {
  for (size_t at = script.find("</script"); at != std::string::npos; at = script.find("</script", at + 2)) {
    script.replace(at, 2, "<\\/");
  }
  return script;
}

void fill(std::string& page, const std::string& slot, const std::string& text) {
  const size_t at = page.find(slot);
  if (at != std::string::npos) page.replace(at, slot.size(), text);
}

}  // namespace

bool load_replay_assets(ReplayAssets& assets, std::string& why) {
  const std::filesystem::path folder = std::filesystem::path(data_dir()) / "replay";
  const std::filesystem::path page = folder / "replay.html", script = folder / "replay.js";
  if (!std::filesystem::is_regular_file(page) || !std::filesystem::is_regular_file(script)) {
    why = "no replay page in " + folder.string() + " (rotorlab was built without npm; docs/replays.md)";
    return false;
  }
  assets.page = read_input_file(page.string(), "the replay page", kMaxAssetBytes);
  assets.script = read_input_file(script.string(), "the replay script", kMaxAssetBytes);
  return true;
}

std::string replay_page_html(const ReplayAssets& assets, const std::string& glb, const std::string& title) {
  std::string page = assets.page;
  fill(page, "{{TITLE}}", html_escape(title));
  fill(page, "{{FLIGHT_GLB_BASE64}}", base64(glb));
  fill(page, "{{SCRIPT}}", script_safe(assets.script));  // last: the script's text is not searched for slots
  return page;
}

std::string base64(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t v = 0;
    for (size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? uint8_t(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

}  // namespace rotorlab
