#pragma once
/// @file controller_style.h
/// One colour (the Okabe-Ito palette, readable with colour-blindness) and one dash pattern per
/// controller, shared by the gnuplot figures and the HTML report, so that a controller looks the
/// same everywhere.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace suspsim {

struct ControllerLineStyle {
  std::string_view colour;  ///< "#RRGGBB"
  std::string_view dash;    ///< gnuplot dashtype: "solid" or "(on,off,...)" in its dash units
  double width;             ///< gnuplot line width
};

/// The style of `controllers[index]`: the paper's controllers have their own; the others take
/// the remaining styles in turn, in the order they appear in `controllers`.
ControllerLineStyle StyleOfController(const std::vector<std::string>& controllers,
                                      std::size_t index);

/// The distinct names of `controllers` in drawing order: the paper's controllers in their order
/// (passive, backstepping, back-ppf, afppf-printed, afppf), then the others alphabetically.
std::vector<std::string> DrawingOrder(const std::vector<std::string>& controllers);

/// The dash pattern as numbers ("(7,4)" -> {7, 4}; "solid" -> {}), scaled by `unit`.
std::vector<double> DashPattern(std::string_view dash, double unit = 1.0);

}  // namespace suspsim
