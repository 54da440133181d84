#include "src/output/csv_columns.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace drumdem::output {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::vector<std::string> read_csv_header(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read CSV " + path);
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty())
    throw std::runtime_error("CSV " + path + " has no header line of column names");
  return split_csv_line(line);
}

std::size_t find_column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? std::string::npos : static_cast<std::size_t>(it - header.begin());
}

std::size_t require_column(const std::vector<std::string>& header, const std::string& name, const std::string& path) {
  const std::size_t i = find_column(header, name);
  if (i != std::string::npos) return i;
  std::string present;
  for (const auto& h : header) present += (present.empty() ? "" : ",") + h;
  throw std::runtime_error("CSV " + path + " has no column \"" + name + "\" (columns: " + present + ")");
}

}  // namespace drumdem::output
