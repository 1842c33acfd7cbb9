#include "app/batch/batch_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/batch/csv_rows.h"
#include "core/atomic_file.h"
#include "core/format_number.h"
#include "core/html_escape.h"

namespace rotorlab {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> metric_names(const std::vector<EntryResult>& results) {
  std::vector<std::string> names;
  for (const EntryResult& r : results) {
    for (const auto& m : r.metrics) {
      if (std::find(names.begin(), names.end(), m.first) == names.end()) names.push_back(m.first);
    }
  }
  return names;
}

std::string metric_of(const EntryResult& r, const std::string& name) {
  for (const auto& m : r.metrics) {
    if (m.first == name) return m.second;
  }
  return "";
}

constexpr const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:1em;background:#f4f4f4;color:#222}
header{display:flex;gap:1em;align-items:baseline;flex-wrap:wrap}
#cards{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}
.card{background:#fff;border-radius:6px;box-shadow:0 1px 3px #0003;padding:8px;width:340px}
.card h2{font-size:1.05em;margin:0 0 4px 0;overflow-wrap:anywhere}
.card video,.card img{width:100%;display:block;margin:4px 0;background:#000}
.card img{background:#fff}
.card a.replay{display:inline-block;margin:0 0 4px 8px;padding:2px 10px;border-radius:4px;background:#1d2630;color:#fff;text-decoration:none;font-weight:bold}
.status{font-size:.8em;padding:1px 6px;border-radius:3px;background:#2a2;color:#fff;margin-left:6px;white-space:nowrap;display:inline-block}
.card.bad .status{background:#c22}
.card.bad{border-left:5px solid #c22}
.card.warn .status{background:#d80}
.card.warn{border-left:5px solid #d80}
.card.warn .message{color:#850}
.message{font-family:monospace;font-size:.8em;white-space:pre-wrap;word-break:break-word;color:#a00}
table{font-size:.8em;border-collapse:collapse}td{padding:0 6px 0 0}
.length{font-size:.8em;color:#555}
</style>
)";

// Sorting: failures always first, then warnings, then by the chosen key (a data-* attribute; numbers compared as numbers);
// index.html#sort=KEY opens the page sorted so (and the address follows the choice, to share it).
// The video length is written into the card once the browser read the MP4's header.
constexpr const char* kScript = R"(<script>
function sortCards(){
  var key=document.getElementById('sort').value, box=document.getElementById('cards');
  var cards=Array.prototype.slice.call(box.children);
  cards.sort(function(a,b){
    var rank=function(c){return c.classList.contains('bad')?0:c.classList.contains('warn')?1:2;};
    var fa=rank(a), fb=rank(b);
    if(fa!==fb) return fa-fb;
    var x=a.getAttribute('data-'+key)||'', y=b.getAttribute('data-'+key)||'';
    var nx=parseFloat(x), ny=parseFloat(y);
    if(key!=='id'&&!isNaN(nx)&&!isNaN(ny)) return nx-ny;
    if(key!=='id'&&isNaN(nx)!==isNaN(ny)) return isNaN(nx)?1:-1;
    return x<y?-1:x>y?1:0;
  });
  cards.forEach(function(c){box.appendChild(c);});
}
document.querySelectorAll('video').forEach(function(v){
  function show(){var s=v.parentNode.querySelector('.video-length'); if(s&&isFinite(v.duration)) s.textContent='video '+v.duration.toFixed(2)+' s';}
  if(v.readyState>=1) show(); else v.addEventListener('loadedmetadata',show);
});
var sel=document.getElementById('sort'), m=/^#sort=(\w+)$/.exec(location.hash);
if(m&&sel.querySelector('option[value="'+m[1]+'"]')) sel.value=m[1];
sel.addEventListener('change',function(){history.replaceState(null,'','#sort='+sel.value);sortCards();});
sortCards();
</script>
)";

std::string card(const EntryResult& r, const std::vector<std::string>& metrics) {
  const std::string id = html_escape(r.id);
  const std::string kind = finished(r) ? (r.status == "warning" ? " warn" : "") : " bad";
  std::string h = "<div class=\"card" + kind + "\" data-id=\"" + id + "\" data-duration=\"" +
                  format_number(r.duration_s, "%.2f") + "\"";
  for (size_t i = 0; i < metrics.size(); ++i) {
    h += " data-m" + std::to_string(i) + "=\"" + html_escape(metric_of(r, metrics[i])) + "\"";
  }
  h += ">\n<h2>" + html_escape(r.title.empty() ? r.id : r.title) + "<span class=\"status\">" + html_escape(r.status) +
       "</span></h2>\n";
  h += "<div class=\"length\">run " + format_number(r.duration_s, "%.1f") + " s, exit " + std::to_string(r.exit_code) + "</div>\n";
  if (!r.message.empty()) h += "<div class=\"message\">" + html_escape(r.message) + "</div>\n";
  if (r.has_video) {
    h += "<video controls preload=\"metadata\" poster=\"" + id + "/poster.png\" src=\"" + id + "/video.mp4\"></video>\n";
    h += "<span class=\"length video-length\"></span>\n";
    if (r.has_replay) h += "<a class=\"replay\" href=\"" + id + "/replay.html\" title=\"turn the flight around in 3D\">3D</a>\n";
    h += "<a href=\"" + id + "/plots/overview.png\"><img loading=\"lazy\" alt=\"overview plot of " + id + "\" src=\"" + id +
         "/plots/overview.png\"></a>\n";
  }
  if (!r.metrics.empty()) {
    h += "<table>\n";
    for (const auto& m : r.metrics) h += "<tr><td>" + html_escape(m.first) + "</td><td>" + html_escape(m.second) + "</td></tr>\n";
    h += "</table>\n";
  }
  return h + "</div>\n";
}

}  // namespace

std::string batch_summary_csv(const std::vector<EntryResult>& results) {
  const std::vector<std::string> metrics = metric_names(results);
  CsvRow header = {"id", "status", "exit_code", "message", "duration_s"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  std::string text = csv_line(header);
  for (const EntryResult& r : results) {
    CsvRow row = {r.id, r.status, std::to_string(r.exit_code), r.message, format_number(r.duration_s, "%.2f")};
    for (const std::string& m : metrics) row.push_back(metric_of(r, m));
    text += csv_line(row);
  }
  return text;
}

std::string batch_gallery_html(const std::string& title, const std::vector<EntryResult>& results) {
  const std::vector<std::string> metrics = metric_names(results);
  const auto failed = std::count_if(results.begin(), results.end(), [](const EntryResult& r) { return !finished(r); });
  const auto warned = std::count_if(results.begin(), results.end(), [](const EntryResult& r) { return r.status == "warning"; });
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title) +
                  "</title>\n" + kStyle + "</head>\n<body>\n<header>\n<h1>" + html_escape(title) + "</h1>\n<p>" +
                  std::to_string(results.size()) + " entries, " + std::to_string(failed) + " failed, " +
                  std::to_string(warned) + " with warnings (listed first)</p>\n<label>sort by <select id=\"sort\">\n"
                  "<option value=\"id\">id</option>\n<option value=\"duration\">run time</option>\n";
  for (size_t i = 0; i < metrics.size(); ++i) {
    h += "<option value=\"m" + std::to_string(i) + "\">" + html_escape(metrics[i]) + "</option>\n";
  }
  h += "</select></label>\n<a href=\"summary.csv\">summary.csv</a>\n</header>\n<div id=\"cards\">\n";
  for (const EntryResult& r : results) h += card(r, metrics);
  return h + "</div>\n" + kScript + "</body>\n</html>\n";
}

std::vector<std::string> write_batch_report(const std::string& out_dir, const std::string& title,
                                            const std::vector<EntryResult>& results) {
  const std::string summary = (fs::path(out_dir) / "summary.csv").string();
  const std::string index = (fs::path(out_dir) / "index.html").string();
  write_file_atomically(summary, batch_summary_csv(results));
  write_file_atomically(index, batch_gallery_html(title, results));
  return {summary, index};
}

}  // namespace rotorlab
