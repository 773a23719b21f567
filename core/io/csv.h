#pragma once
// Reading and writing the CSV files of the sequence format: a fixed header line, one
// record per line, errors that name the file and the line.

#include <functional>
#include <string>
#include <vector>

namespace triact {

struct CsvReadOptions {
  bool allow_comments = false;  // lines starting with '#' are skipped (labels.csv)
};

// Reads `path`, checks that its header is exactly `header` (field names, comma separated),
// and calls `row(line_number, fields)` for every non-empty record line. Every record must
// have as many fields as the header. Throws triact::Error otherwise.
void readCsv(const std::string& path, const std::vector<std::string>& header,
             const std::function<void(int line, const std::vector<std::string>& fields)>& row,
             const CsvReadOptions& options = {});

// Writes `content` to `path` atomically: a temporary file in the same folder, then a rename,
// so a crash never leaves a half-written file. With keep_backup the previous file is kept
// as `path`.bak.
void writeFileAtomic(const std::string& path, const std::string& content, bool keep_backup = false);
// The last half of that, for a file written by other means (OpenCV's gzipped FileStorage):
// renames the finished temporary file `tmp`, in the same folder, onto `path` (removing `tmp`
// when that fails).
void replaceFileAtomic(const std::string& tmp, const std::string& path, bool keep_backup = false);

// Creates folder `dir` and its parents if missing; throws triact::Error naming it otherwise.
void createDirectories(const std::string& dir);

std::string joinCsv(const std::vector<std::string>& fields);
// Shortest text that reads back as the same double ("" for NaN: an unknown field).
std::string formatNumber(double value);
// `value` rounded to 1/scale (scale 10: to 0.1), as formatNumber writes it, never "-0".
std::string formatRounded(double value, double scale);
// The number formatRounded writes, exactly as strtod reads it back.
double roundedTo(double value, double scale);

}  // namespace triact
