#pragma once
// What the gnuplot figures share: line colours and the terminal line.
#include <cstddef>
#include <string>

namespace drumdem::output {

// A colour-blind-safe cycle (Okabe–Ito), "#rrggbb".
inline const char* series_colour(std::size_t i) {
  static const char* const kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                         "#e69f00", "#56b4e9", "#000000", "#f0e442"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

inline std::string pngcairo_terminal(int width_px, int height_px) {
  return "set terminal pngcairo enhanced size " + std::to_string(width_px) + "," + std::to_string(height_px) +
         " font 'sans,12' linewidth 1.5\nset encoding utf8\n";
}

}  // namespace drumdem::output
