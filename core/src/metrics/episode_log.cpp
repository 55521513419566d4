#include "mrpb/episode_log.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>

#include "../common/atomic_file.hpp"
#include "mrpb/error.hpp"

namespace mrpb {
namespace {

// The CSV's required columns: the ones MRPB's format has too.
constexpr std::size_t kMrpbColumns = 8;
// MRPB's format in its own column order, with its own clearance.
constexpr std::array<LogField, kMrpbColumns> kMrpbFields = {{{"t", &LogRow::t},
                                                             {"x", &LogRow::x},
                                                             {"y", &LogRow::y},
                                                             {"theta", &LogRow::theta},
                                                             {"v", &LogRow::v},
                                                             {"omega", &LogRow::omega},
                                                             {"d", &LogRow::d_mrpb},
                                                             {"c", &LogRow::c}}};

std::span<const LogField> fieldsOf(LogFormat format) {
  if (format == LogFormat::kMrpb) return kMrpbFields;
  return kLogFields;
}

// A row for MRPB's file: its d column falls back to ours where MRPB's was not measured.
LogRow forMrpb(LogRow row) {
  if (std::isnan(row.d_mrpb)) row.d_mrpb = row.d;
  return row;
}

void appendNumber(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

std::string encode(std::span<const LogRow> rows, LogFormat format) {
  const std::span<const LogField> fields = fieldsOf(format);
  const char sep = format == LogFormat::kMrpb ? ' ' : ',';
  std::string out;
  if (format == LogFormat::kCsv) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k > 0) out += sep;
      out += fields[k].name;
    }
    out += '\n';
  }
  for (const LogRow& given : rows) {
    const LogRow row = format == LogFormat::kMrpb ? forMrpb(given) : given;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k > 0) out += sep;
      appendNumber(out, row.*fields[k].member);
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

// Column k of a row goes to the field columns[k].
std::vector<LogField> csvColumns(const std::vector<std::string_view>& header, const LineRef& at) {
  std::vector<LogField> columns;
  std::array<bool, kLogFields.size()> seen{};
  for (const std::string_view name : header) {
    std::size_t k = 0;
    while (k < kLogFields.size() && name != kLogFields[k].name) ++k;
    if (k == kLogFields.size()) at.fail("unknown CSV column '" + std::string(name) + "'");
    if (seen[k]) at.fail("CSV column '" + std::string(name) + "' appears twice");
    seen[k] = true;
    columns.push_back(kLogFields[k]);
  }
  for (std::size_t k = 0; k < kMrpbColumns; ++k) {
    if (!seen[k]) at.fail(std::string("CSV header lacks the column '") + kLogFields[k].name + "'");
  }
  return columns;
}

LogRow parseRow(const std::vector<std::string_view>& fields, std::span<const LogField> columns,
                const LineRef& at) {
  if (fields.size() != columns.size()) {
    std::string names;
    for (const LogField& f : columns) names += std::string(names.empty() ? "" : " ") + f.name;
    at.fail("expected " + std::to_string(columns.size()) + " fields (" + names + "), found " +
            std::to_string(fields.size()));
  }
  LogRow row;
  for (std::size_t i = 0; i < fields.size(); ++i)
    row.*columns[i].member = parseNumber(fields[i], columns[i].name, at);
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
  std::vector<LogField> columns;
  if (!csv) columns.assign(kMrpbFields.begin(), kMrpbFields.end());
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
      if (!csv) rows.back().d = rows.back().d_mrpb;
    }
  }
  if (csv && columns.empty()) throw Error(path.string() + ": missing the CSV header line");
  return rows;
}

}  // namespace mrpb
