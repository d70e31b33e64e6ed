#include "suspsim/report/controller_style.h"

#include <algorithm>
#include <charconv>
#include <iterator>

namespace suspsim {
namespace {

struct NamedStyle {
  std::string_view controller;
  ControllerLineStyle style;
};

constexpr NamedStyle kControllerStyles[] = {
    {"passive", {"#000000", "(3,3)", 1.5}},   {"backstepping", {"#E69F00", "(7,4)", 1.8}},
    {"back-ppf", {"#0072B2", "(18,6)", 1.8}}, {"afppf-printed", {"#009E73", "(12,3,3,3)", 1.8}},
    {"afppf", {"#D55E00", "solid", 1.8}},
};

// For controllers the paper does not have, in the order they come.
constexpr ControllerLineStyle kOtherStyles[] = {{"#CC79A7", "(8,3,2,3,2,3)", 1.8},
                                                {"#56B4E9", "(6,6)", 1.8},
                                                {"#882255", "(3,6)", 1.8},
                                                {"#999933", "(16,4,4,4)", 1.8}};

const ControllerLineStyle* OwnStyle(std::string_view controller) {
  for (const NamedStyle& s : kControllerStyles) {
    if (s.controller == controller) return &s.style;
  }
  return nullptr;
}

}  // namespace

ControllerLineStyle StyleOfController(const std::vector<std::string>& controllers,
                                      std::size_t index) {
  if (const ControllerLineStyle* own = OwnStyle(controllers.at(index))) return *own;
  std::size_t rank = 0;  // among the controllers before index without a style of their own
  for (std::size_t k = 0; k < index; ++k) rank += OwnStyle(controllers[k]) == nullptr ? 1 : 0;
  return kOtherStyles[rank % std::size(kOtherStyles)];
}

std::vector<std::string> DrawingOrder(const std::vector<std::string>& controllers) {
  std::vector<std::string> known, others;
  for (const NamedStyle& s : kControllerStyles) {
    if (std::find(controllers.begin(), controllers.end(), s.controller) != controllers.end()) {
      known.emplace_back(s.controller);
    }
  }
  for (const std::string& c : controllers) {
    if (OwnStyle(c) == nullptr && std::find(others.begin(), others.end(), c) == others.end()) {
      others.push_back(c);
    }
  }
  std::sort(others.begin(), others.end());
  known.insert(known.end(), others.begin(), others.end());
  return known;
}

std::vector<double> DashPattern(std::string_view dash, double unit) {
  std::vector<double> pattern;
  const char* p = dash.data();
  const char* const end = p + dash.size();
  while (p < end) {
    if (*p < '0' || *p > '9') {
      ++p;
      continue;
    }
    int value = 0;
    p = std::from_chars(p, end, value).ptr;
    pattern.push_back(unit * value);
  }
  return pattern;
}

}  // namespace suspsim
