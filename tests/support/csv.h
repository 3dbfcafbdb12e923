#pragma once
// The CSV files the processes write, read back as rows of named cells.

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.h"

namespace swoop::test {

using CsvRow = std::map<std::string, std::string>;

// Splits on commas outside double quotes; quotes are dropped.
inline std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

// Whole lines only: a process may be writing the last one.
inline std::vector<CsvRow> read_csv(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  std::vector<CsvRow> rows;
  std::vector<std::string> header;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1) {
    const auto cells = csv_cells(text.substr(start, end - start));
    if (header.empty()) {
      header = cells;
      continue;
    }
    CsvRow row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

inline std::size_t count_rows(const std::vector<CsvRow>& rows, const std::string& column, const std::string& value) {
  std::size_t n = 0;
  for (const CsvRow& r : rows) n += r.count(column) && r.at(column) == value;
  return n;
}

}  // namespace swoop::test
