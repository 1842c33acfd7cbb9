#pragma once
// The schema file written beside a trajectory CSV (DIR/NAME.csv -> DIR/NAME.schema.json): what the
// simulator declared for each column, so readers of the CSV (plot, analyze, render, compare, other tools)
// take units and kinds from the writer instead of guessing them. docs/trajectory-schema.md is the user's
// description; in short:
//   {"format": "rotorlab trajectory schema", "version": 1,
//    "columns": [{"name": "t", "unit": "s", "kind": "time", "group": "time", "description": "time"}, ...]}
// one entry per CSV column, in the header's order; name, unit and kind required, group and description
// optional when read (rotorlab always writes all five). JSON through nlohmann/json, both ways.
#include <string>
#include <vector>

#include "trajectory/trajectory_schema.h"

namespace rotorlab {

constexpr const char* kSchemaFormat = "rotorlab trajectory schema";
constexpr int kSchemaVersion = 1;

// DIR/NAME.schema.json for DIR/NAME.csv (the last extension replaced; a name without one gains it).
std::string schema_path_for(const std::string& csv_path);

// The file's text: one line per column, so diffs and greps of it read like the CSV's header.
std::string schema_json(const TrajectorySchema& schema);

// The schema in `text` (read from `path`, the name errors give) for a CSV whose header row (as the file
// spells it, before aliases) is `header`, read from `csv_path`. Throws InputError naming the file and the
// field or column: text that is not JSON ("PATH:LINE:COLUMN: ..."), a missing or unknown key, a kind that
// does not exist or whose unit is not the one given, a contract column declared differently from the
// contract, and any column listed that the header lacks, or the header has and the list lacks, or out of
// the header's order.
TrajectorySchema parse_schema_json(const std::string& text, const std::string& path,
                                   const std::vector<std::string>& header, const std::string& csv_path);
// parse_schema_json of the file at `path` (InputError if it cannot be read).
TrajectorySchema read_schema_file(const std::string& path, const std::vector<std::string>& header,
                                  const std::string& csv_path);

}  // namespace rotorlab
