#include "mrpb/episode_log.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <string>
#include <string_view>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"

namespace mrpb {
namespace {

constexpr std::size_t kMrpbColumns = 8;
constexpr std::array<const char*, 10> kFieldNames = {"t",     "x", "y", "theta",    "v",
                                                     "omega", "d", "c", "person_d", "ttc"};
constexpr std::array<double LogRow::*, 10> kFields = {
    &LogRow::t,     &LogRow::x, &LogRow::y, &LogRow::theta,    &LogRow::v,
    &LogRow::omega, &LogRow::d, &LogRow::c, &LogRow::person_d, &LogRow::ttc};

void appendNumber(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

std::string encode(std::span<const LogRow> rows, LogFormat format) {
  const std::size_t columns = format == LogFormat::kMrpb ? kMrpbColumns : kFields.size();
  const char sep = format == LogFormat::kMrpb ? ' ' : ',';
  std::string out;
  if (format == LogFormat::kCsv) {
    for (std::size_t k = 0; k < columns; ++k) {
      if (k > 0) out += sep;
      out += kFieldNames[k];
    }
    out += '\n';
  }
  for (const LogRow& row : rows) {
    for (std::size_t k = 0; k < columns; ++k) {
      if (k > 0) out += sep;
      appendNumber(out, row.*kFields[k]);
    }
    out += '\n';
  }
  return out;
}

// One line of the file being read, for messages of the form "file:line: what".
struct LineRef {
  const std::filesystem::path& path;
  std::size_t number;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(path.string() + ":" + std::to_string(number) + ": " + what);
  }
};

std::vector<std::string_view> split(std::string_view line, bool csv) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while (pos <= line.size()) {
    if (!csv) {
      pos = line.find_first_not_of(" \t", pos);
      if (pos == std::string_view::npos) break;
    }
    const std::size_t end = line.find_first_of(csv ? "," : " \t", pos);
    fields.push_back(line.substr(pos, end == std::string_view::npos ? end : end - pos));
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return fields;
}

double parseNumber(std::string_view text, const char* field, const LineRef& at) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  if (text.empty() || res.ec != std::errc() || res.ptr != end) {
    at.fail(std::string("field '") + field + "': expected a number, found '" + std::string(text) +
            "'");
  }
  return v;
}

// Column k of a row goes to LogRow field columns[k].
std::vector<std::size_t> csvColumns(const std::vector<std::string_view>& header,
                                    const LineRef& at) {
  std::vector<std::size_t> columns;
  std::array<bool, kFields.size()> seen{};
  for (const std::string_view name : header) {
    std::size_t k = 0;
    while (k < kFieldNames.size() && name != kFieldNames[k]) ++k;
    if (k == kFieldNames.size()) at.fail("unknown CSV column '" + std::string(name) + "'");
    if (seen[k]) at.fail("CSV column '" + std::string(name) + "' appears twice");
    seen[k] = true;
    columns.push_back(k);
  }
  for (std::size_t k = 0; k < kMrpbColumns; ++k) {
    if (!seen[k]) at.fail(std::string("CSV header lacks the column '") + kFieldNames[k] + "'");
  }
  return columns;
}

LogRow parseRow(const std::vector<std::string_view>& fields,
                const std::vector<std::size_t>& columns, const LineRef& at) {
  if (fields.size() != columns.size()) {
    std::string names;
    for (const std::size_t k : columns)
      names += std::string(names.empty() ? "" : " ") + kFieldNames[k];
    at.fail("expected " + std::to_string(columns.size()) + " fields (" + names + "), found " +
            std::to_string(fields.size()));
  }
  LogRow row;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    row.*kFields[columns[i]] = parseNumber(fields[i], kFieldNames[columns[i]], at);
  }
  return row;
}

}  // namespace

void writeEpisodeLog(const std::filesystem::path& path, std::span<const LogRow> rows,
                     LogFormat format) {
  writeFileAtomically(path, encode(rows, format));
}

std::vector<LogRow> readEpisodeLog(const std::filesystem::path& path, LogFormat format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the episode log");
  const bool csv = format == LogFormat::kCsv;
  std::vector<std::size_t> columns;
  if (!csv) {
    for (std::size_t k = 0; k < kMrpbColumns; ++k) columns.push_back(k);
  }
  std::vector<LogRow> rows;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!csv && line[line.find_first_not_of(" \t")] == '#') continue;
    const LineRef at{path, number};
    const std::vector<std::string_view> fields = split(line, csv);
    if (columns.empty()) {
      columns = csvColumns(fields, at);
    } else {
      rows.push_back(parseRow(fields, columns, at));
    }
  }
  if (csv && columns.empty()) throw Error(path.string() + ": missing the CSV header line");
  return rows;
}

}  // namespace mrpb
