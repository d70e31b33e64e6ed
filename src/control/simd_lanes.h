#pragma once
/// @file simd_lanes.h
/// Private: two doubles in one SSE2 register (GCC/Clang vector extension), for the two channels
/// (heave, pitch) of a control step computed in lockstep. + - * / act lane by lane with exactly
/// the IEEE result of the scalar operation in each, so a lane gives the bits the scalar code
/// would (the x86-64 baseline this is built for has no FMA to contract into). Vectors are only
/// built from scalars ({a, b}) and read (v[i]), never written lane by lane: a lane store
/// followed by a full load stalls store forwarding.

namespace suspsim::detail {

using Lanes = double __attribute__((vector_size(16)));

}  // namespace suspsim::detail
