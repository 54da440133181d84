// Older timeseries.csv rows under today's columns (timeseries_columns.hpp).
#include "src/drum/timeseries_columns.hpp"

#include <map>
#include <sstream>
#include <vector>

#include "src/error.hpp"

namespace drumdem::drum {
namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::string in_todays_columns(const std::string& csv, const std::string& header_line, const std::string& origin) {
  const std::size_t eol = csv.find('\n');
  const std::string old_header = csv.substr(0, eol);
  if (old_header == header_line) return csv;
  const std::vector<std::string> old_names = fields(old_header), names = fields(header_line);
  std::map<std::string, std::size_t> old_index;
  for (std::size_t k = 0; k < old_names.size(); ++k) old_index.emplace(old_names[k], k);
  std::string out = header_line + "\n";
  std::istringstream rows(eol == std::string::npos ? std::string() : csv.substr(eol + 1));
  std::size_t line_no = 1;
  for (std::string row; std::getline(rows, row);) {
    ++line_no;
    const std::vector<std::string> f = fields(row);
    if (f.size() != old_names.size())
      throw InputError(origin + " line " + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                       " fields under a header of " + std::to_string(old_names.size()) +
                       "; allowed: the timeseries.csv the checkpoint's run wrote");
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto it = old_index.find(names[k]);
      out += (k ? "," : "") + (it == old_index.end() ? std::string("nan") : f[it->second]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace drumdem::drum
