#pragma once
/// @file simd_lanes.h
/// Private: two doubles in one SSE2 register (GCC/Clang vector extension), for the two channels
/// (heave, pitch) of a control step computed in lockstep. + - * / act lane by lane with exactly
/// the IEEE result of the scalar operation in each, so a lane gives the bits the scalar code
/// would. Vectors are only built from scalars ({a, b}) and read (v[i]), never written lane by
/// lane: a lane store followed by a full load stalls store forwarding.

#include <cstdint>

namespace suspsim::detail {

using Lanes = double __attribute__((vector_size(16)));
/// What a comparison of Lanes gives: all-ones (true) or zero in each lane.
using LaneMask = std::int64_t __attribute__((vector_size(16)));
/// The bits of Lanes as two unsigned 64-bit integers (logical shifts are SSE2 instructions;
/// 64-bit arithmetic shifts are not). A cast between vector types of one size keeps the bits.
using LaneBits = std::uint64_t __attribute__((vector_size(16)));

inline LaneBits BitsOf(Lanes v) noexcept { return reinterpret_cast<LaneBits>(v); }
inline Lanes LanesOf(LaneBits b) noexcept { return reinterpret_cast<Lanes>(b); }

constexpr Lanes Splat(double v) noexcept { return Lanes{v, v}; }
constexpr LaneBits SplatBits(std::uint64_t v) noexcept { return LaneBits{v, v}; }

/// Both masks true, as a bitwise and: GCC's `&` of two comparison results first turns each
/// lane into a bool and back (four scalar instructions per lane).
inline LaneMask And(LaneMask a, LaneMask b) noexcept {
  return reinterpret_cast<LaneMask>(reinterpret_cast<LaneBits>(a) & reinterpret_cast<LaneBits>(b));
}

/// Lane by lane: `when_true` where the mask is all-ones, `when_false` where it is zero.
inline Lanes Select(LaneMask mask, Lanes when_true, Lanes when_false) noexcept {
  const LaneBits m = reinterpret_cast<LaneBits>(mask);
  return LanesOf((m & BitsOf(when_true)) | (~m & BitsOf(when_false)));
}

}  // namespace suspsim::detail
