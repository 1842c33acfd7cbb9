#pragma once
// What a batch writes once its entries ran (locally, or by the job that follows a Slurm array):
// DIR/summary.csv, one row per entry in manifest order, and DIR/index.html, the gallery page.
#include <string>
#include <vector>

#include "app/batch/batch_entry.h"

namespace rotorlab {

// Columns id,status,exit_code,message,duration_s, then every step-response number any entry has
// (channel_metric, in first-seen order; empty where an entry has none).
std::string batch_summary_csv(const std::vector<EntryResult>& results);

// One card per entry (poster frame, <video>, overview plot, step numbers, message), failures first, sortable
// by id, duration or a metric. Plain HTML + CSS + JS that works from file://; every user string escaped.
std::string batch_gallery_html(const std::string& title, const std::vector<EntryResult>& results);

// Writes both under their final names (AtomicFile). Returns the paths.
std::vector<std::string> write_batch_report(const std::string& out_dir, const std::string& title,
                                            const std::vector<EntryResult>& results);

}  // namespace rotorlab
