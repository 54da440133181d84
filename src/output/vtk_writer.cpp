#include "src/output/vtk_writer.hpp"

#include <charconv>
#include <cstdio>
#include <span>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "src/output/atomic_output.hpp"
#include "src/output/frame_check.hpp"

namespace drumdem::output {
namespace {

// Shortest text that reads back to the same double.
std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// <DataArray ...>values</DataArray>, one tuple per line.
template <class Tuple>
void data_array(std::ostream& os, const char* type, const char* name, int components, std::size_t n, Tuple&& tuple) {
  os << "        <DataArray type=\"" << type << "\"";
  if (name) os << " Name=\"" << name << "\"";
  os << " NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) os << "          " << tuple(i) << "\n";
  os << "        </DataArray>\n";
}

void field_data(std::ostream& os, const Frame& f) {
  const auto scalar = [&](const char* name, double v) {
    os << "      <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfTuples=\"1\" format=\"ascii\">" << num(v)
       << "</DataArray>\n";
  };
  os << "    <FieldData>\n";
  scalar("TimeValue", f.t_s);
  scalar("rotations", f.rotations);
  scalar("drum_angle_rad", f.drum_angle_rad);
  scalar("drum_radius_m", f.drum_radius_m);
  os << "      <DataArray type=\"Float64\" Name=\"drum_centre_m\" NumberOfComponents=\"3\" NumberOfTuples=\"1\" "
        "format=\"ascii\">"
     << num(f.drum_cx_m) << " " << num(f.drum_cy_m) << " 0</DataArray>\n";
  os << "    </FieldData>\n";
}

void point_data(std::ostream& os, const Frame& f, std::size_t n) {
  os << "      <PointData Scalars=\"species\" Vectors=\"velocity\">\n";
  data_array(os, "Float64", "radius", 1, n, [&](std::size_t i) { return num(f.radius_m[i]); });
  data_array(os, "Int32", "species", 1, n, [&](std::size_t i) { return std::to_string(f.species[i]); });
  data_array(os, "Float64", "velocity", 3, n,
             [&](std::size_t i) { return num(f.vx_m_s[i]) + " " + num(f.vy_m_s[i]) + " 0"; });
  data_array(os, "Float64", "spin", 1, n, [&](std::size_t i) { return num(f.spin_rad_s[i]); });
  os << "      </PointData>\n";
}

void points_and_cells(std::ostream& os, const Frame& f, std::size_t n) {
  os << "      <Points>\n";
  data_array(os, "Float64", "centre", 3, n, [&](std::size_t i) { return num(f.x_m[i]) + " " + num(f.y_m[i]) + " 0"; });
  os << "      </Points>\n      <Cells>\n";
  data_array(os, "Int64", "connectivity", 1, n, [](std::size_t i) { return std::to_string(i); });
  data_array(os, "Int64", "offsets", 1, n, [](std::size_t i) { return std::to_string(i + 1); });
  constexpr int kVtkVertex = 1;
  data_array(os, "UInt8", "types", 1, n, [](std::size_t) { return std::to_string(kVtkVertex); });
  os << "      </Cells>\n";
}

}  // namespace

void write_vtu(const std::string& path, const Frame& f) {
  const std::size_t n = check_frame_complete(f);
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
     << "  <UnstructuredGrid>\n";
  field_data(os, f);
  os << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n";
  point_data(os, f, n);
  points_and_cells(os, f, n);
  os << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_text_atomically(path, os.str());
}

std::string vtu_frame_name(std::size_t index, const std::string& prefix) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06zu", index);
  return prefix + digits + ".vtu";
}

PvdIndex::PvdIndex(std::string path) : path_(std::move(path)) { rewrite(); }

void PvdIndex::add(double t_s, const std::string& vtu_relative_name) {
  entries_.push_back({t_s, vtu_relative_name});
  rewrite();
}

void PvdIndex::rewrite() const {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries_)
    os << "    <DataSet timestep=\"" << num(e.t_s) << "\" group=\"\" part=\"0\" file=\"" << xml_escaped(e.file)
       << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path_, os.str());
}

}  // namespace drumdem::output
