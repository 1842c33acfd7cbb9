#pragma once
// Text tables as CSV (RFC 4180: a field with a comma, quote or newline is quoted, quotes doubled), for the
// batch's per-entry result and summary, whose message column holds whatever a command printed.
#include <string>
#include <vector>

namespace rotorlab {

using CsvRow = std::vector<std::string>;

std::string csv_line(const CsvRow& fields);  // ends with '\n'
// Every row of `text` (quoted fields may span lines). Throws std::runtime_error on an unterminated quote.
std::vector<CsvRow> parse_csv(const std::string& text);

}  // namespace rotorlab
