#include "core/io/csv.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/util/error.h"
#include "core/util/strings.h"

namespace triact {

void readCsv(const std::string& path, const std::vector<std::string>& header,
             const std::function<void(int, const std::vector<std::string>&)>& row,
             const CsvReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, "cannot be opened for reading");
  const std::string expected_header = joinCsv(header);
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string trimmed = trim(line);
    if (trimmed.empty()) continue;
    if (options.allow_comments && trimmed[0] == '#') continue;
    const std::vector<std::string> fields = splitCsvLine(trimmed);
    if (!have_header) {
      if (fields != header)
        throw lineError(path, line_number, "expected the header '" + expected_header + "', found '" + trimmed + "'");
      have_header = true;
      continue;
    }
    if (fields.size() != header.size())
      throw lineError(path, line_number,
                      "expected " + std::to_string(header.size()) + " fields (" + expected_header + "), found " +
                          std::to_string(fields.size()));
    row(line_number, fields);
  }
  if (!have_header) throw fileError(path, "is empty; expected the header '" + expected_header + "'");
}

void writeFileAtomic(const std::string& path, const std::string& content, bool keep_backup) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path tmp = target.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw fileError(tmp.string(), "cannot be opened for writing");
    out << content;
    out.flush();
    if (!out) throw fileError(tmp.string(), "write failed (disk full?)");
  }
  replaceFileAtomic(tmp.string(), path, keep_backup);
}

void replaceFileAtomic(const std::string& tmp, const std::string& path, bool keep_backup) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (keep_backup && fs::exists(target)) {
    fs::copy_file(target, target.string() + ".bak", fs::copy_options::overwrite_existing, ec);
    if (ec) throw fileError(path, "cannot keep a backup: " + ec.message());
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp);
    throw fileError(path, "cannot be replaced: " + ec.message());
  }
}

std::string joinCsv(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += fields[i];
  }
  return out;
}

void createDirectories(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw fileError(dir, "cannot be created: " + ec.message());
}

double roundedTo(double value, double scale) { return std::round(value * scale) / scale + 0.0; }

std::string formatRounded(double value, double scale) { return formatNumber(roundedTo(value, scale)); }

std::string formatNumber(double value) {
  if (std::isnan(value)) return "";
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

}  // namespace triact
