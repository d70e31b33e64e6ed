#include "c_api_convert.h"

#include <array>
#include <bit>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "suspsim/scenario/field_list.h"

namespace suspsim::c_api {
namespace {

// The C structs mirror aggregates of doubles; a field added on one side only changes the size.
static_assert(sizeof(suspsim_half_car_params) == sizeof(HalfCarParams));
static_assert(sizeof(suspsim_envelope) == sizeof(PerformanceEnvelope));
static_assert(sizeof(suspsim_backstepping_gains) == sizeof(BacksteppingGains));
static_assert(sizeof(suspsim_back_ppf_gains) == sizeof(BacksteppingPpfGains));
static_assert(sizeof(suspsim_afppf_gains) == sizeof(AdaptiveFuzzyPpfGains));
static_assert(sizeof(suspsim_afppf_ftc_gains) == sizeof(AfppfFtcGains));

/// A field-list visitor (field_list.h) that copies every number of a parameter or gains struct
/// to (kToCpp) or from a flat array of the doubles of its C struct. The C structs declare their
/// fields in field-list order, under the field-list keys, sub-tables (the envelopes) in place:
/// tests/unit/c_api_layout_test.cc holds controller_c.h to that.
template <std::size_t N, bool kToCpp>
class FlatCopy {
 public:
  static constexpr bool kLoading = false;

  explicit FlatCopy(std::array<double, N>& slots) : slots_(slots) {}

  void Number(std::string_view, double& value, FieldNeed = FieldNeed::kOptional) {
    double& slot = slots_[next_++];
    if constexpr (kToCpp) {
      value = slot;
    } else {
      slot = value;
    }
  }

  template <class T>
  void Table(std::string_view, T& fields) {
    VisitFields(fields, *this);
  }

 private:
  std::array<double, N>& slots_;
  std::size_t next_{0};
};

template <class C>
inline constexpr std::size_t kNumSlots = sizeof(C) / sizeof(double);
template <class C>
using Slots = std::array<double, kNumSlots<C>>;

template <class Cpp, class C>
Cpp FromC(const C& c) noexcept {
  static_assert(sizeof(C) == sizeof(Cpp) && sizeof(C) % sizeof(double) == 0);
  Slots<C> slots = std::bit_cast<Slots<C>>(c);
  Cpp out;
  FlatCopy<kNumSlots<C>, true> copy(slots);
  VisitFields(out, copy);
  return out;
}

template <class C, class Cpp>
C IntoC(const Cpp& value) noexcept {
  static_assert(sizeof(C) == sizeof(Cpp) && sizeof(C) % sizeof(double) == 0);
  Slots<C> slots{};
  Cpp source = value;  // the field lists take non-const references
  FlatCopy<kNumSlots<C>, false> copy(slots);
  VisitFields(source, copy);
  return std::bit_cast<C>(slots);
}

}  // namespace

HalfCarParams ToCpp(const suspsim_half_car_params& p) noexcept { return FromC<HalfCarParams>(p); }

suspsim_half_car_params ToC(const HalfCarParams& p) noexcept {
  return IntoC<suspsim_half_car_params>(p);
}

ControllerConfig ToCpp(const suspsim_controller_config& c) {
  // Read the C enum as its integer: a C caller may pass any int, and loading an out-of-range
  // value through the C++ enum type would be undefined behaviour (UBSan flags it).
  int kind = 0;
  static_assert(sizeof(kind) == sizeof(c.kind));
  std::memcpy(&kind, &c.kind, sizeof(kind));
  if (kind < 0 || kind > static_cast<int>(ControllerKind::kAfppfFtc)) {
    throw std::invalid_argument("controller kind = " + std::to_string(kind) +
                                ": unknown; allowed: 0 (passive) .. 5 (afppf-ftc)");
  }
  ControllerConfig out;
  out.kind = static_cast<ControllerKind>(kind);
  out.backstepping = FromC<BacksteppingGains>(c.backstepping);
  out.backstepping_ppf = FromC<BacksteppingPpfGains>(c.back_ppf);
  out.afppf = FromC<AdaptiveFuzzyPpfGains>(c.afppf);
  out.afppf_ftc = FromC<AfppfFtcGains>(c.afppf_ftc);
  return out;
}

suspsim_controller_config ToC(const ControllerConfig& c) noexcept {
  suspsim_controller_config out{};
  out.kind = static_cast<suspsim_controller_kind>(static_cast<int>(c.kind));
  out.backstepping = IntoC<suspsim_backstepping_gains>(c.backstepping);
  out.back_ppf = IntoC<suspsim_back_ppf_gains>(c.backstepping_ppf);
  out.afppf = IntoC<suspsim_afppf_gains>(c.afppf);
  out.afppf_ftc = IntoC<suspsim_afppf_ftc_gains>(c.afppf_ftc);
  return out;
}

}  // namespace suspsim::c_api
