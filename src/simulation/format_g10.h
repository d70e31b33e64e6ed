/// @file format_g10.h
/// Fast, exact "%.10g" (std::to_chars(general, 10)) for double: the numbers of the CSV files.
//
//   char* suspsim::detail::AppendG10(char* out, double value) noexcept
//
// Writes exactly the bytes that std::to_chars(out, out + 32, value,
// std::chars_format::general, 10) writes (libstdc++; the same as printf's
// "%.10g" for finite values, and "inf", "-inf", "nan", "-nan" otherwise) and
// returns the end pointer.  `out` must have room for 32 chars: the function
// may leave scratch bytes after the returned end (never past out + 32).
// Needs only the standard library (and g++/clang's unsigned __int128).
//
// Method
// ------
// 1. Write |value| = m * 2^e with m a 64-bit normalized significand (top bit
//    set; subnormals are normalized too), so L = e + 63 = floor(log2 |value|).
//    k = floor(L * log10 2) = (L * 78913) >> 18 (exact for all L of a double,
//    checked by scripts/format_g10_table.py), so 10^k <= |value| < 2 * 10^(k+1): the decimal
//    exponent X = floor(log10 |value|) is k or k+1.
// 2. One multiplication scales to y = |value| * 10^(9-k), which lies in
//    [1e9, 2e10): the table entry for q = 9-k is 10^q ~= P * 2^B with
//    2^63 <= P < 2^64 rounded to nearest (|P - 10^q / 2^B| <= 1/2).  The
//    128-bit product W = m * P, read as fixed point with F = -(e + B)
//    fraction bits (F in [93, 97]), is y with absolute error
//    |m * (P - 10^q/2^B)| < 2^63 units of 2^-F (< 2^-30 in y).  Only the high
//    word wh = W >> 64 is kept; it has SH = F - 64 fraction bits.
// 3. Rounding to 10 significant digits: if floor(y) has 10 digits (X = k)
//    round y to an integer, if it has 11 digits (X = k+1) round y / 10.
//    With n = floor(wh / 2^SH) = d * div + r (div = 1 or 10), the discarded
//    part is rest = wh - (d * div << SH) and the half-way point is
//    tie = div/2 << SH; let delta = rest - tie (integers, units of 2^-SH).
//    The exact discarded part is rest + lo/2^64 - err, where lo/2^64 in
//    [0, 1) is the dropped low word of W and |err| < 1/2 is the table error
//    m * (P - 10^q/2^B) / 2^64.  Hence delta >= 1 proves "above the tie"
//    (round up: d + 1) and delta <= -2 proves "below" (round down: d).  The
//    error cannot change the result where it moves n across a d-bucket edge
//    or across 10^10 either: those points are >= 2^(SH-1) >= 2^28 units
//    away from every tie, and on both sides they round to the same output.
// 4. Why the result is exact: only delta in {-1, 0} is undecidable.  Then
//    |value| is within 2^-28 (in units of its 10th significant digit) of a
//    decimal tie -- this window contains every exact tie, which must be
//    rounded half-to-even -- and we call std::to_chars itself, which rounds
//    the exact binary value correctly.  For random inputs that happens for
//    roughly one value in 10^8..10^9; all others take the fast path, whose
//    result was just proven to be the correctly rounded one.
// 5. If rounding gives d == 1e10 (9.9999999995 -> 10), d = 1e9 and X + 1.
//    The layout (%g: exponent form iff X < -4 or X >= 10, trailing zeros
//    and a bare '.' removed, exponent with >= 2 digits) comes from a small
//    per-X table, so there is no data-dependent branch on the fast path.
//    The 10 digits are made two at a time from a 200-char table, assembled
//    in registers, and written with a few fixed-size stores.
//
// The power-of-ten table is generated with exact rational arithmetic by
// scripts/format_g10_table.py:
//   /usr/bin/python3 scripts/format_g10_table.py src/simulation/format_g10.h

#pragma once

#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace suspsim::detail {

static_assert(std::endian::native == std::endian::little,
              "AppendG10 assembles the output in little-endian registers");

__extension__ using G10U128 = unsigned __int128;

struct Pow10Entry {
  std::uint64_t mant;  // P, 2^63 <= P < 2^64
  std::int32_t exp2;   // B: 10^q ~= P * 2^B
};

// clang-format off
// BEGIN GENERATED TABLE (scripts/format_g10_table.py): q in [-298, 333], 632 entries,
// fixed-point position F in [93, 97]
inline constexpr int kPow10MinQ = -298;
inline constexpr int kPow10MaxQ = 333;
inline constexpr Pow10Entry kPow10[] = {
    {0x85f0468293f0eb4eu, -1053},  // 1e-298
    {0xa76c582338ed2622u, -1050},  // 1e-297
    {0xd1476e2c07286faau, -1047},  // 1e-296
    {0x82cca4db847945cau, -1043},  // 1e-295
    {0xa37fce126597973du, -1040},  // 1e-294
    {0xcc5fc196fefd7d0cu, -1037},  // 1e-293
    {0xff77b1fcbebcdc4fu, -1034},  // 1e-292
    {0x9faacf3df73609b1u, -1030},  // 1e-291
    {0xc795830d75038c1eu, -1027},  // 1e-290
    {0xf97ae3d0d2446f25u, -1024},  // 1e-289
    {0x9becce62836ac577u, -1020},  // 1e-288
    {0xc2e801fb244576d5u, -1017},  // 1e-287
    {0xf3a20279ed56d48au, -1014},  // 1e-286
    {0x9845418c345644d7u, -1010},  // 1e-285
    {0xbe5691ef416bd60cu, -1007},  // 1e-284
    {0xedec366b11c6cb8fu, -1004},  // 1e-283
    {0x94b3a202eb1c3f39u, -1000},  // 1e-282
    {0xb9e08a83a5e34f08u, -997},  // 1e-281
    {0xe858ad248f5c22cau, -994},  // 1e-280
    {0x91376c36d99995beu, -990},  // 1e-279
    {0xb58547448ffffb2eu, -987},  // 1e-278
    {0xe2e69915b3fff9f9u, -984},  // 1e-277
    {0x8dd01fad907ffc3cu, -980},  // 1e-276
    {0xb1442798f49ffb4bu, -977},  // 1e-275
    {0xdd95317f31c7fa1du, -974},  // 1e-274
    {0x8a7d3eef7f1cfc52u, -970},  // 1e-273
    {0xad1c8eab5ee43b67u, -967},  // 1e-272
    {0xd863b256369d4a41u, -964},  // 1e-271
    {0x873e4f75e2224e68u, -960},  // 1e-270
    {0xa90de3535aaae202u, -957},  // 1e-269
    {0xd3515c2831559a83u, -954},  // 1e-268
    {0x8412d9991ed58092u, -950},  // 1e-267
    {0xa5178fff668ae0b6u, -947},  // 1e-266
    {0xce5d73ff402d98e4u, -944},  // 1e-265
    {0x80fa687f881c7f8eu, -940},  // 1e-264
    {0xa139029f6a239f72u, -937},  // 1e-263
    {0xc987434744ac874fu, -934},  // 1e-262
    {0xfbe9141915d7a922u, -931},  // 1e-261
    {0x9d71ac8fada6c9b5u, -927},  // 1e-260
    {0xc4ce17b399107c23u, -924},  // 1e-259
    {0xf6019da07f549b2bu, -921},  // 1e-258
    {0x99c102844f94e0fbu, -917},  // 1e-257
    {0xc0314325637a193au, -914},  // 1e-256
    {0xf03d93eebc589f88u, -911},  // 1e-255
    {0x96267c7535b763b5u, -907},  // 1e-254
    {0xbbb01b9283253ca3u, -904},  // 1e-253
    {0xea9c227723ee8bcbu, -901},  // 1e-252
    {0x92a1958a7675175fu, -897},  // 1e-251
    {0xb749faed14125d37u, -894},  // 1e-250
    {0xe51c79a85916f485u, -891},  // 1e-249
    {0x8f31cc0937ae58d3u, -887},  // 1e-248
    {0xb2fe3f0b8599ef08u, -884},  // 1e-247
    {0xdfbdcece67006ac9u, -881},  // 1e-246
    {0x8bd6a141006042beu, -877},  // 1e-245
    {0xaecc49914078536du, -874},  // 1e-244
    {0xda7f5bf590966849u, -871},  // 1e-243
    {0x888f99797a5e012du, -867},  // 1e-242
    {0xaab37fd7d8f58179u, -864},  // 1e-241
    {0xd5605fcdcf32e1d7u, -861},  // 1e-240
    {0x855c3be0a17fcd26u, -857},  // 1e-239
    {0xa6b34ad8c9dfc070u, -854},  // 1e-238
    {0xd0601d8efc57b08cu, -851},  // 1e-237
    {0x823c12795db6ce57u, -847},  // 1e-236
    {0xa2cb1717b52481edu, -844},  // 1e-235
    {0xcb7ddcdda26da269u, -841},  // 1e-234
    {0xfe5d54150b090b03u, -838},  // 1e-233
    {0x9efa548d26e5a6e2u, -834},  // 1e-232
    {0xc6b8e9b0709f109au, -831},  // 1e-231
    {0xf867241c8cc6d4c1u, -828},  // 1e-230
    {0x9b407691d7fc44f8u, -824},  // 1e-229
    {0xc21094364dfb5637u, -821},  // 1e-228
    {0xf294b943e17a2bc4u, -818},  // 1e-227
    {0x979cf3ca6cec5b5bu, -814},  // 1e-226
    {0xbd8430bd08277231u, -811},  // 1e-225
    {0xece53cec4a314ebeu, -808},  // 1e-224
    {0x940f4613ae5ed137u, -804},  // 1e-223
    {0xb913179899f68584u, -801},  // 1e-222
    {0xe757dd7ec07426e5u, -798},  // 1e-221
    {0x9096ea6f3848984fu, -794},  // 1e-220
    {0xb4bca50b065abe63u, -791},  // 1e-219
    {0xe1ebce4dc7f16dfcu, -788},  // 1e-218
    {0x8d3360f09cf6e4bdu, -784},  // 1e-217
    {0xb080392cc4349dedu, -781},  // 1e-216
    {0xdca04777f541c568u, -778},  // 1e-215
    {0x89e42caaf9491b61u, -774},  // 1e-214
    {0xac5d37d5b79b6239u, -771},  // 1e-213
    {0xd77485cb25823ac7u, -768},  // 1e-212
    {0x86a8d39ef77164bdu, -764},  // 1e-211
    {0xa8530886b54dbdecu, -761},  // 1e-210
    {0xd267caa862a12d67u, -758},  // 1e-209
    {0x8380dea93da4bc60u, -754},  // 1e-208
    {0xa46116538d0deb78u, -751},  // 1e-207
    {0xcd795be870516656u, -748},  // 1e-206
    {0x806bd9714632dff6u, -744},  // 1e-205
    {0xa086cfcd97bf97f4u, -741},  // 1e-204
    {0xc8a883c0fdaf7df0u, -738},  // 1e-203
    {0xfad2a4b13d1b5d6cu, -735},  // 1e-202
    {0x9cc3a6eec6311a64u, -731},  // 1e-201
    {0xc3f490aa77bd60fdu, -728},  // 1e-200
    {0xf4f1b4d515acb93cu, -725},  // 1e-199
    {0x991711052d8bf3c5u, -721},  // 1e-198
    {0xbf5cd54678eef0b7u, -718},  // 1e-197
    {0xef340a98172aace5u, -715},  // 1e-196
    {0x9580869f0e7aac0fu, -711},  // 1e-195
    {0xbae0a846d2195713u, -708},  // 1e-194
    {0xe998d258869facd7u, -705},  // 1e-193
    {0x91ff83775423cc06u, -701},  // 1e-192
    {0xb67f6455292cbf08u, -698},  // 1e-191
    {0xe41f3d6a7377eecau, -695},  // 1e-190
    {0x8e938662882af53eu, -691},  // 1e-189
    {0xb23867fb2a35b28eu, -688},  // 1e-188
    {0xdec681f9f4c31f31u, -685},  // 1e-187
    {0x8b3c113c38f9f37fu, -681},  // 1e-186
    {0xae0b158b4738705fu, -678},  // 1e-185
    {0xd98ddaee19068c76u, -675},  // 1e-184
    {0x87f8a8d4cfa417cau, -671},  // 1e-183
    {0xa9f6d30a038d1dbcu, -668},  // 1e-182
    {0xd47487cc8470652bu, -665},  // 1e-181
    {0x84c8d4dfd2c63f3bu, -661},  // 1e-180
    {0xa5fb0a17c777cf0au, -658},  // 1e-179
    {0xcf79cc9db955c2ccu, -655},  // 1e-178
    {0x81ac1fe293d599c0u, -651},  // 1e-177
    {0xa21727db38cb0030u, -648},  // 1e-176
    {0xca9cf1d206fdc03cu, -645},  // 1e-175
    {0xfd442e4688bd304bu, -642},  // 1e-174
    {0x9e4a9cec15763e2fu, -638},  // 1e-173
    {0xc5dd44271ad3cdbau, -635},  // 1e-172
    {0xf7549530e188c129u, -632},  // 1e-171
    {0x9a94dd3e8cf578bau, -628},  // 1e-170
    {0xc13a148e3032d6e8u, -625},  // 1e-169
    {0xf18899b1bc3f8ca2u, -622},  // 1e-168
    {0x96f5600f15a7b7e5u, -618},  // 1e-167
    {0xbcb2b812db11a5deu, -615},  // 1e-166
    {0xebdf661791d60f56u, -612},  // 1e-165
    {0x936b9fcebb25c996u, -608},  // 1e-164
    {0xb84687c269ef3bfbu, -605},  // 1e-163
    {0xe65829b3046b0afau, -602},  // 1e-162
    {0x8ff71a0fe2c2e6dcu, -598},  // 1e-161
    {0xb3f4e093db73a093u, -595},  // 1e-160
    {0xe0f218b8d25088b8u, -592},  // 1e-159
    {0x8c974f7383725573u, -588},  // 1e-158
    {0xafbd2350644eead0u, -585},  // 1e-157
    {0xdbac6c247d62a584u, -582},  // 1e-156
    {0x894bc396ce5da772u, -578},  // 1e-155
    {0xab9eb47c81f5114fu, -575},  // 1e-154
    {0xd686619ba27255a3u, -572},  // 1e-153
    {0x8613fd0145877586u, -568},  // 1e-152
    {0xa798fc4196e952e7u, -565},  // 1e-151
    {0xd17f3b51fca3a7a1u, -562},  // 1e-150
    {0x82ef85133de648c5u, -558},  // 1e-149
    {0xa3ab66580d5fdaf6u, -555},  // 1e-148
    {0xcc963fee10b7d1b3u, -552},  // 1e-147
    {0xffbbcfe994e5c620u, -549},  // 1e-146
    {0x9fd561f1fd0f9bd4u, -545},  // 1e-145
    {0xc7caba6e7c5382c9u, -542},  // 1e-144
    {0xf9bd690a1b68637bu, -539},  // 1e-143
    {0x9c1661a651213e2du, -535},  // 1e-142
    {0xc31bfa0fe5698db8u, -532},  // 1e-141
    {0xf3e2f893dec3f126u, -529},  // 1e-140
    {0x986ddb5c6b3a76b8u, -525},  // 1e-139
    {0xbe89523386091466u, -522},  // 1e-138
    {0xee2ba6c0678b597fu, -519},  // 1e-137
    {0x94db483840b717f0u, -515},  // 1e-136
    {0xba121a4650e4ddecu, -512},  // 1e-135
    {0xe896a0d7e51e1566u, -509},  // 1e-134
    {0x915e2486ef32cd60u, -505},  // 1e-133
    {0xb5b5ada8aaff80b8u, -502},  // 1e-132
    {0xe3231912d5bf60e6u, -499},  // 1e-131
    {0x8df5efabc5979c90u, -495},  // 1e-130
    {0xb1736b96b6fd83b4u, -492},  // 1e-129
    {0xddd0467c64bce4a1u, -489},  // 1e-128
    {0x8aa22c0dbef60ee4u, -485},  // 1e-127
    {0xad4ab7112eb3929eu, -482},  // 1e-126
    {0xd89d64d57a607745u, -479},  // 1e-125
    {0x87625f056c7c4a8bu, -475},  // 1e-124
    {0xa93af6c6c79b5d2eu, -472},  // 1e-123
    {0xd389b47879823479u, -469},  // 1e-122
    {0x843610cb4bf160ccu, -465},  // 1e-121
    {0xa54394fe1eedb8ffu, -462},  // 1e-120
    {0xce947a3da6a9273eu, -459},  // 1e-119
    {0x811ccc668829b887u, -455},  // 1e-118
    {0xa163ff802a3426a9u, -452},  // 1e-117
    {0xc9bcff6034c13053u, -449},  // 1e-116
    {0xfc2c3f3841f17c68u, -446},  // 1e-115
    {0x9d9ba7832936edc1u, -442},  // 1e-114
    {0xc5029163f384a931u, -439},  // 1e-113
    {0xf64335bcf065d37du, -436},  // 1e-112
    {0x99ea0196163fa42eu, -432},  // 1e-111
    {0xc06481fb9bcf8d3au, -429},  // 1e-110
    {0xf07da27a82c37088u, -426},  // 1e-109
    {0x964e858c91ba2655u, -422},  // 1e-108
    {0xbbe226efb628afebu, -419},  // 1e-107
    {0xeadab0aba3b2dbe5u, -416},  // 1e-106
    {0x92c8ae6b464fc96fu, -412},  // 1e-105
    {0xb77ada0617e3bbcbu, -409},  // 1e-104
    {0xe55990879ddcaabeu, -406},  // 1e-103
    {0x8f57fa54c2a9eab7u, -402},  // 1e-102
    {0xb32df8e9f3546564u, -399},  // 1e-101
    {0xdff9772470297ebdu, -396},  // 1e-100
    {0x8bfbea76c619ef36u, -392},  // 1e-99
    {0xaefae51477a06b04u, -389},  // 1e-98
    {0xdab99e59958885c5u, -386},  // 1e-97
    {0x88b402f7fd75539bu, -382},  // 1e-96
    {0xaae103b5fcd2a882u, -379},  // 1e-95
    {0xd59944a37c0752a2u, -376},  // 1e-94
    {0x857fcae62d8493a5u, -372},  // 1e-93
    {0xa6dfbd9fb8e5b88fu, -369},  // 1e-92
    {0xd097ad07a71f26b2u, -366},  // 1e-91
    {0x825ecc24c8737830u, -362},  // 1e-90
    {0xa2f67f2dfa90563bu, -359},  // 1e-89
    {0xcbb41ef979346bcau, -356},  // 1e-88
    {0xfea126b7d78186bdu, -353},  // 1e-87
    {0x9f24b832e6b0f436u, -349},  // 1e-86
    {0xc6ede63fa05d3144u, -346},  // 1e-85
    {0xf8a95fcf88747d94u, -343},  // 1e-84
    {0x9b69dbe1b548ce7du, -339},  // 1e-83
    {0xc24452da229b021cu, -336},  // 1e-82
    {0xf2d56790ab41c2a3u, -333},  // 1e-81
    {0x97c560ba6b0919a6u, -329},  // 1e-80
    {0xbdb6b8e905cb600fu, -326},  // 1e-79
    {0xed246723473e3813u, -323},  // 1e-78
    {0x9436c0760c86e30cu, -319},  // 1e-77
    {0xb94470938fa89bcfu, -316},  // 1e-76
    {0xe7958cb87392c2c3u, -313},  // 1e-75
    {0x90bd77f3483bb9bau, -309},  // 1e-74
    {0xb4ecd5f01a4aa828u, -306},  // 1e-73
    {0xe2280b6c20dd5232u, -303},  // 1e-72
    {0x8d590723948a535fu, -299},  // 1e-71
    {0xb0af48ec79ace837u, -296},  // 1e-70
    {0xdcdb1b2798182245u, -293},  // 1e-69
    {0x8a08f0f8bf0f156bu, -289},  // 1e-68
    {0xac8b2d36eed2dac6u, -286},  // 1e-67
    {0xd7adf884aa879177u, -283},  // 1e-66
    {0x86ccbb52ea94baebu, -279},  // 1e-65
    {0xa87fea27a539e9a5u, -276},  // 1e-64
    {0xd29fe4b18e88640fu, -273},  // 1e-63
    {0x83a3eeeef9153e89u, -269},  // 1e-62
    {0xa48ceaaab75a8e2bu, -266},  // 1e-61
    {0xcdb02555653131b6u, -263},  // 1e-60
    {0x808e17555f3ebf12u, -259},  // 1e-59
    {0xa0b19d2ab70e6ed6u, -256},  // 1e-58
    {0xc8de047564d20a8cu, -253},  // 1e-57
    {0xfb158592be068d2fu, -250},  // 1e-56
    {0x9ced737bb6c4183du, -246},  // 1e-55
    {0xc428d05aa4751e4du, -243},  // 1e-54
    {0xf53304714d9265e0u, -240},  // 1e-53
    {0x993fe2c6d07b7facu, -236},  // 1e-52
    {0xbf8fdb78849a5f97u, -233},  // 1e-51
    {0xef73d256a5c0f77du, -230},  // 1e-50
    {0x95a8637627989aaeu, -226},  // 1e-49
    {0xbb127c53b17ec159u, -223},  // 1e-48
    {0xe9d71b689dde71b0u, -220},  // 1e-47
    {0x9226712162ab070eu, -216},  // 1e-46
    {0xb6b00d69bb55c8d1u, -213},  // 1e-45
    {0xe45c10c42a2b3b06u, -210},  // 1e-44
    {0x8eb98a7a9a5b04e3u, -206},  // 1e-43
    {0xb267ed1940f1c61cu, -203},  // 1e-42
    {0xdf01e85f912e37a3u, -200},  // 1e-41
    {0x8b61313bbabce2c6u, -196},  // 1e-40
    {0xae397d8aa96c1b78u, -193},  // 1e-39
    {0xd9c7dced53c72256u, -190},  // 1e-38
    {0x881cea14545c7575u, -186},  // 1e-37
    {0xaa242499697392d3u, -183},  // 1e-36
    {0xd4ad2dbfc3d07788u, -180},  // 1e-35
    {0x84ec3c97da624ab5u, -176},  // 1e-34
    {0xa6274bbdd0fadd62u, -173},  // 1e-33
    {0xcfb11ead453994bau, -170},  // 1e-32
    {0x81ceb32c4b43fcf5u, -166},  // 1e-31
    {0xa2425ff75e14fc32u, -163},  // 1e-30
    {0xcad2f7f5359a3b3eu, -160},  // 1e-29
    {0xfd87b5f28300ca0eu, -157},  // 1e-28
    {0x9e74d1b791e07e48u, -153},  // 1e-27
    {0xc612062576589ddbu, -150},  // 1e-26
    {0xf79687aed3eec551u, -147},  // 1e-25
    {0x9abe14cd44753b53u, -143},  // 1e-24
    {0xc16d9a0095928a27u, -140},  // 1e-23
    {0xf1c90080baf72cb1u, -137},  // 1e-22
    {0x971da05074da7befu, -133},  // 1e-21
    {0xbce5086492111aebu, -130},  // 1e-20
    {0xec1e4a7db69561a5u, -127},  // 1e-19
    {0x9392ee8e921d5d07u, -123},  // 1e-18
    {0xb877aa3236a4b449u, -120},  // 1e-17
    {0xe69594bec44de15bu, -117},  // 1e-16
    {0x901d7cf73ab0acd9u, -113},  // 1e-15
    {0xb424dc35095cd80fu, -110},  // 1e-14
    {0xe12e13424bb40e13u, -107},  // 1e-13
    {0x8cbccc096f5088ccu, -103},  // 1e-12
    {0xafebff0bcb24aaffu, -100},  // 1e-11
    {0xdbe6fecebdedd5bfu, -97},  // 1e-10
    {0x89705f4136b4a597u, -93},  // 1e-9
    {0xabcc77118461cefdu, -90},  // 1e-8
    {0xd6bf94d5e57a42bcu, -87},  // 1e-7
    {0x8637bd05af6c69b6u, -83},  // 1e-6
    {0xa7c5ac471b478423u, -80},  // 1e-5
    {0xd1b71758e219652cu, -77},  // 1e-4
    {0x83126e978d4fdf3bu, -73},  // 1e-3
    {0xa3d70a3d70a3d70au, -70},  // 1e-2
    {0xcccccccccccccccdu, -67},  // 1e-1
    {0x8000000000000000u, -63},  // 1e0
    {0xa000000000000000u, -60},  // 1e1
    {0xc800000000000000u, -57},  // 1e2
    {0xfa00000000000000u, -54},  // 1e3
    {0x9c40000000000000u, -50},  // 1e4
    {0xc350000000000000u, -47},  // 1e5
    {0xf424000000000000u, -44},  // 1e6
    {0x9896800000000000u, -40},  // 1e7
    {0xbebc200000000000u, -37},  // 1e8
    {0xee6b280000000000u, -34},  // 1e9
    {0x9502f90000000000u, -30},  // 1e10
    {0xba43b74000000000u, -27},  // 1e11
    {0xe8d4a51000000000u, -24},  // 1e12
    {0x9184e72a00000000u, -20},  // 1e13
    {0xb5e620f480000000u, -17},  // 1e14
    {0xe35fa931a0000000u, -14},  // 1e15
    {0x8e1bc9bf04000000u, -10},  // 1e16
    {0xb1a2bc2ec5000000u, -7},  // 1e17
    {0xde0b6b3a76400000u, -4},  // 1e18
    {0x8ac7230489e80000u, 0},  // 1e19
    {0xad78ebc5ac620000u, 3},  // 1e20
    {0xd8d726b7177a8000u, 6},  // 1e21
    {0x878678326eac9000u, 10},  // 1e22
    {0xa968163f0a57b400u, 13},  // 1e23
    {0xd3c21bcecceda100u, 16},  // 1e24
    {0x84595161401484a0u, 20},  // 1e25
    {0xa56fa5b99019a5c8u, 23},  // 1e26
    {0xcecb8f27f4200f3au, 26},  // 1e27
    {0x813f3978f8940984u, 30},  // 1e28
    {0xa18f07d736b90be5u, 33},  // 1e29
    {0xc9f2c9cd04674edfu, 36},  // 1e30
    {0xfc6f7c4045812296u, 39},  // 1e31
    {0x9dc5ada82b70b59eu, 43},  // 1e32
    {0xc5371912364ce305u, 46},  // 1e33
    {0xf684df56c3e01bc7u, 49},  // 1e34
    {0x9a130b963a6c115cu, 53},  // 1e35
    {0xc097ce7bc90715b3u, 56},  // 1e36
    {0xf0bdc21abb48db20u, 59},  // 1e37
    {0x96769950b50d88f4u, 63},  // 1e38
    {0xbc143fa4e250eb31u, 66},  // 1e39
    {0xeb194f8e1ae525fdu, 69},  // 1e40
    {0x92efd1b8d0cf37beu, 73},  // 1e41
    {0xb7abc627050305aeu, 76},  // 1e42
    {0xe596b7b0c643c719u, 79},  // 1e43
    {0x8f7e32ce7bea5c70u, 83},  // 1e44
    {0xb35dbf821ae4f38cu, 86},  // 1e45
    {0xe0352f62a19e306fu, 89},  // 1e46
    {0x8c213d9da502de45u, 93},  // 1e47
    {0xaf298d050e4395d7u, 96},  // 1e48
    {0xdaf3f04651d47b4cu, 99},  // 1e49
    {0x88d8762bf324cd10u, 103},  // 1e50
    {0xab0e93b6efee0054u, 106},  // 1e51
    {0xd5d238a4abe98068u, 109},  // 1e52
    {0x85a36366eb71f041u, 113},  // 1e53
    {0xa70c3c40a64e6c52u, 116},  // 1e54
    {0xd0cf4b50cfe20766u, 119},  // 1e55
    {0x82818f1281ed44a0u, 123},  // 1e56
    {0xa321f2d7226895c8u, 126},  // 1e57
    {0xcbea6f8ceb02bb3au, 129},  // 1e58
    {0xfee50b7025c36a08u, 132},  // 1e59
    {0x9f4f2726179a2245u, 136},  // 1e60
    {0xc722f0ef9d80aad6u, 139},  // 1e61
    {0xf8ebad2b84e0d58cu, 142},  // 1e62
    {0x9b934c3b330c8577u, 146},  // 1e63
    {0xc2781f49ffcfa6d5u, 149},  // 1e64
    {0xf316271c7fc3908bu, 152},  // 1e65
    {0x97edd871cfda3a57u, 156},  // 1e66
    {0xbde94e8e43d0c8ecu, 159},  // 1e67
    {0xed63a231d4c4fb27u, 162},  // 1e68
    {0x945e455f24fb1cf9u, 166},  // 1e69
    {0xb975d6b6ee39e437u, 169},  // 1e70
    {0xe7d34c64a9c85d44u, 172},  // 1e71
    {0x90e40fbeea1d3a4bu, 176},  // 1e72
    {0xb51d13aea4a488ddu, 179},  // 1e73
    {0xe264589a4dcdab15u, 182},  // 1e74
    {0x8d7eb76070a08aedu, 186},  // 1e75
    {0xb0de65388cc8ada8u, 189},  // 1e76
    {0xdd15fe86affad912u, 192},  // 1e77
    {0x8a2dbf142dfcc7abu, 196},  // 1e78
    {0xacb92ed9397bf996u, 199},  // 1e79
    {0xd7e77a8f87daf7fcu, 202},  // 1e80
    {0x86f0ac99b4e8dafdu, 206},  // 1e81
    {0xa8acd7c0222311bdu, 209},  // 1e82
    {0xd2d80db02aabd62cu, 212},  // 1e83
    {0x83c7088e1aab65dbu, 216},  // 1e84
    {0xa4b8cab1a1563f52u, 219},  // 1e85
    {0xcde6fd5e09abcf27u, 222},  // 1e86
    {0x80b05e5ac60b6178u, 226},  // 1e87
    {0xa0dc75f1778e39d6u, 229},  // 1e88
    {0xc913936dd571c84cu, 232},  // 1e89
    {0xfb5878494ace3a5fu, 235},  // 1e90
    {0x9d174b2dcec0e47bu, 239},  // 1e91
    {0xc45d1df942711d9au, 242},  // 1e92
    {0xf5746577930d6501u, 245},  // 1e93
    {0x9968bf6abbe85f20u, 249},  // 1e94
    {0xbfc2ef456ae276e9u, 252},  // 1e95
    {0xefb3ab16c59b14a3u, 255},  // 1e96
    {0x95d04aee3b80ece6u, 259},  // 1e97
    {0xbb445da9ca61281fu, 262},  // 1e98
    {0xea1575143cf97227u, 265},  // 1e99
    {0x924d692ca61be758u, 269},  // 1e100
    {0xb6e0c377cfa2e12eu, 272},  // 1e101
    {0xe498f455c38b997au, 275},  // 1e102
    {0x8edf98b59a373fecu, 279},  // 1e103
    {0xb2977ee300c50fe7u, 282},  // 1e104
    {0xdf3d5e9bc0f653e1u, 285},  // 1e105
    {0x8b865b215899f46du, 289},  // 1e106
    {0xae67f1e9aec07188u, 292},  // 1e107
    {0xda01ee641a708deau, 295},  // 1e108
    {0x884134fe908658b2u, 299},  // 1e109
    {0xaa51823e34a7eedfu, 302},  // 1e110
    {0xd4e5e2cdc1d1ea96u, 305},  // 1e111
    {0x850fadc09923329eu, 309},  // 1e112
    {0xa6539930bf6bff46u, 312},  // 1e113
    {0xcfe87f7cef46ff17u, 315},  // 1e114
    {0x81f14fae158c5f6eu, 319},  // 1e115
    {0xa26da3999aef774au, 322},  // 1e116
    {0xcb090c8001ab551cu, 325},  // 1e117
    {0xfdcb4fa002162a63u, 328},  // 1e118
    {0x9e9f11c4014dda7eu, 332},  // 1e119
    {0xc646d63501a1511eu, 335},  // 1e120
    {0xf7d88bc24209a565u, 338},  // 1e121
    {0x9ae757596946075fu, 342},  // 1e122
    {0xc1a12d2fc3978937u, 345},  // 1e123
    {0xf209787bb47d6b85u, 348},  // 1e124
    {0x9745eb4d50ce6333u, 352},  // 1e125
    {0xbd176620a501fc00u, 355},  // 1e126
    {0xec5d3fa8ce427b00u, 358},  // 1e127
    {0x93ba47c980e98ce0u, 362},  // 1e128
    {0xb8a8d9bbe123f018u, 365},  // 1e129
    {0xe6d3102ad96cec1eu, 368},  // 1e130
    {0x9043ea1ac7e41393u, 372},  // 1e131
    {0xb454e4a179dd1877u, 375},  // 1e132
    {0xe16a1dc9d8545e95u, 378},  // 1e133
    {0x8ce2529e2734bb1du, 382},  // 1e134
    {0xb01ae745b101e9e4u, 385},  // 1e135
    {0xdc21a1171d42645du, 388},  // 1e136
    {0x899504ae72497ebau, 392},  // 1e137
    {0xabfa45da0edbde69u, 395},  // 1e138
    {0xd6f8d7509292d603u, 398},  // 1e139
    {0x865b86925b9bc5c2u, 402},  // 1e140
    {0xa7f26836f282b733u, 405},  // 1e141
    {0xd1ef0244af2364ffu, 408},  // 1e142
    {0x8335616aed761f1fu, 412},  // 1e143
    {0xa402b9c5a8d3a6e7u, 415},  // 1e144
    {0xcd036837130890a1u, 418},  // 1e145
    {0x802221226be55a65u, 422},  // 1e146
    {0xa02aa96b06deb0feu, 425},  // 1e147
    {0xc83553c5c8965d3du, 428},  // 1e148
    {0xfa42a8b73abbf48du, 431},  // 1e149
    {0x9c69a97284b578d8u, 435},  // 1e150
    {0xc38413cf25e2d70eu, 438},  // 1e151
    {0xf46518c2ef5b8cd1u, 441},  // 1e152
    {0x98bf2f79d5993803u, 445},  // 1e153
    {0xbeeefb584aff8604u, 448},  // 1e154
    {0xeeaaba2e5dbf6785u, 451},  // 1e155
    {0x952ab45cfa97a0b3u, 455},  // 1e156
    {0xba756174393d88e0u, 458},  // 1e157
    {0xe912b9d1478ceb17u, 461},  // 1e158
    {0x91abb422ccb812efu, 465},  // 1e159
    {0xb616a12b7fe617aau, 468},  // 1e160
    {0xe39c49765fdf9d95u, 471},  // 1e161
    {0x8e41ade9fbebc27du, 475},  // 1e162
    {0xb1d219647ae6b31cu, 478},  // 1e163
    {0xde469fbd99a05fe3u, 481},  // 1e164
    {0x8aec23d680043beeu, 485},  // 1e165
    {0xada72ccc20054aeau, 488},  // 1e166
    {0xd910f7ff28069da4u, 491},  // 1e167
    {0x87aa9aff79042287u, 495},  // 1e168
    {0xa99541bf57452b28u, 498},  // 1e169
    {0xd3fa922f2d1675f2u, 501},  // 1e170
    {0x847c9b5d7c2e09b7u, 505},  // 1e171
    {0xa59bc234db398c25u, 508},  // 1e172
    {0xcf02b2c21207ef2fu, 511},  // 1e173
    {0x8161afb94b44f57du, 515},  // 1e174
    {0xa1ba1ba79e1632dcu, 518},  // 1e175
    {0xca28a291859bbf93u, 521},  // 1e176
    {0xfcb2cb35e702af78u, 524},  // 1e177
    {0x9defbf01b061adabu, 528},  // 1e178
    {0xc56baec21c7a1916u, 531},  // 1e179
    {0xf6c69a72a3989f5cu, 534},  // 1e180
    {0x9a3c2087a63f6399u, 538},  // 1e181
    {0xc0cb28a98fcf3c80u, 541},  // 1e182
    {0xf0fdf2d3f3c30b9fu, 544},  // 1e183
    {0x969eb7c47859e744u, 548},  // 1e184
    {0xbc4665b596706115u, 551},  // 1e185
    {0xeb57ff22fc0c795au, 554},  // 1e186
    {0x9316ff75dd87cbd8u, 558},  // 1e187
    {0xb7dcbf5354e9beceu, 561},  // 1e188
    {0xe5d3ef282a242e82u, 564},  // 1e189
    {0x8fa475791a569d11u, 568},  // 1e190
    {0xb38d92d760ec4455u, 571},  // 1e191
    {0xe070f78d3927556bu, 574},  // 1e192
    {0x8c469ab843b89563u, 578},  // 1e193
    {0xaf58416654a6babbu, 581},  // 1e194
    {0xdb2e51bfe9d0696au, 584},  // 1e195
    {0x88fcf317f22241e2u, 588},  // 1e196
    {0xab3c2fddeeaad25bu, 591},  // 1e197
    {0xd60b3bd56a5586f2u, 594},  // 1e198
    {0x85c7056562757457u, 598},  // 1e199
    {0xa738c6bebb12d16du, 601},  // 1e200
    {0xd106f86e69d785c8u, 604},  // 1e201
    {0x82a45b450226b39du, 608},  // 1e202
    {0xa34d721642b06084u, 611},  // 1e203
    {0xcc20ce9bd35c78a5u, 614},  // 1e204
    {0xff290242c83396ceu, 617},  // 1e205
    {0x9f79a169bd203e41u, 621},  // 1e206
    {0xc75809c42c684dd1u, 624},  // 1e207
    {0xf92e0c3537826146u, 627},  // 1e208
    {0x9bbcc7a142b17cccu, 631},  // 1e209
    {0xc2abf989935ddbfeu, 634},  // 1e210
    {0xf356f7ebf83552feu, 637},  // 1e211
    {0x98165af37b2153dfu, 641},  // 1e212
    {0xbe1bf1b059e9a8d6u, 644},  // 1e213
    {0xeda2ee1c7064130cu, 647},  // 1e214
    {0x9485d4d1c63e8be8u, 651},  // 1e215
    {0xb9a74a0637ce2ee1u, 654},  // 1e216
    {0xe8111c87c5c1ba9au, 657},  // 1e217
    {0x910ab1d4db9914a0u, 661},  // 1e218
    {0xb54d5e4a127f59c8u, 664},  // 1e219
    {0xe2a0b5dc971f303au, 667},  // 1e220
    {0x8da471a9de737e24u, 671},  // 1e221
    {0xb10d8e1456105dadu, 674},  // 1e222
    {0xdd50f1996b947519u, 677},  // 1e223
    {0x8a5296ffe33cc930u, 681},  // 1e224
    {0xace73cbfdc0bfb7bu, 684},  // 1e225
    {0xd8210befd30efa5au, 687},  // 1e226
    {0x8714a775e3e95c78u, 691},  // 1e227
    {0xa8d9d1535ce3b396u, 694},  // 1e228
    {0xd31045a8341ca07cu, 697},  // 1e229
    {0x83ea2b892091e44eu, 701},  // 1e230
    {0xa4e4b66b68b65d61u, 704},  // 1e231
    {0xce1de40642e3f4b9u, 707},  // 1e232
    {0x80d2ae83e9ce78f4u, 711},  // 1e233
    {0xa1075a24e4421731u, 714},  // 1e234
    {0xc94930ae1d529cfdu, 717},  // 1e235
    {0xfb9b7cd9a4a7443cu, 720},  // 1e236
    {0x9d412e0806e88aa6u, 724},  // 1e237
    {0xc491798a08a2ad4fu, 727},  // 1e238
    {0xf5b5d7ec8acb58a3u, 730},  // 1e239
    {0x9991a6f3d6bf1766u, 734},  // 1e240
    {0xbff610b0cc6edd3fu, 737},  // 1e241
    {0xeff394dcff8a948fu, 740},  // 1e242
    {0x95f83d0a1fb69cd9u, 744},  // 1e243
    {0xbb764c4ca7a44410u, 747},  // 1e244
    {0xea53df5fd18d5514u, 750},  // 1e245
    {0x92746b9be2f8552cu, 754},  // 1e246
    {0xb7118682dbb66a77u, 757},  // 1e247
    {0xe4d5e82392a40515u, 760},  // 1e248
    {0x8f05b1163ba6832du, 764},  // 1e249
    {0xb2c71d5bca9023f8u, 767},  // 1e250
    {0xdf78e4b2bd342cf7u, 770},  // 1e251
    {0x8bab8eefb6409c1au, 774},  // 1e252
    {0xae9672aba3d0c321u, 777},  // 1e253
    {0xda3c0f568cc4f3e9u, 780},  // 1e254
    {0x8865899617fb1871u, 784},  // 1e255
    {0xaa7eebfb9df9de8eu, 787},  // 1e256
    {0xd51ea6fa85785631u, 790},  // 1e257
    {0x8533285c936b35dfu, 794},  // 1e258
    {0xa67ff273b8460357u, 797},  // 1e259
    {0xd01fef10a657842cu, 800},  // 1e260
    {0x8213f56a67f6b29cu, 804},  // 1e261
    {0xa298f2c501f45f43u, 807},  // 1e262
    {0xcb3f2f7642717713u, 810},  // 1e263
    {0xfe0efb53d30dd4d8u, 813},  // 1e264
    {0x9ec95d1463e8a507u, 817},  // 1e265
    {0xc67bb4597ce2ce49u, 820},  // 1e266
    {0xf81aa16fdc1b81dbu, 823},  // 1e267
    {0x9b10a4e5e9913129u, 827},  // 1e268
    {0xc1d4ce1f63f57d73u, 830},  // 1e269
    {0xf24a01a73cf2dcd0u, 833},  // 1e270
    {0x976e41088617ca02u, 837},  // 1e271
    {0xbd49d14aa79dbc82u, 840},  // 1e272
    {0xec9c459d51852ba3u, 843},  // 1e273
    {0x93e1ab8252f33b46u, 847},  // 1e274
    {0xb8da1662e7b00a17u, 850},  // 1e275
    {0xe7109bfba19c0c9du, 853},  // 1e276
    {0x906a617d450187e2u, 857},  // 1e277
    {0xb484f9dc9641e9dbu, 860},  // 1e278
    {0xe1a63853bbd26451u, 863},  // 1e279
    {0x8d07e33455637eb3u, 867},  // 1e280
    {0xb049dc016abc5e60u, 870},  // 1e281
    {0xdc5c5301c56b75f7u, 873},  // 1e282
    {0x89b9b3e11b6329bbu, 877},  // 1e283
    {0xac2820d9623bf429u, 880},  // 1e284
    {0xd732290fbacaf134u, 883},  // 1e285
    {0x867f59a9d4bed6c0u, 887},  // 1e286
    {0xa81f301449ee8c70u, 890},  // 1e287
    {0xd226fc195c6a2f8cu, 893},  // 1e288
    {0x83585d8fd9c25db8u, 897},  // 1e289
    {0xa42e74f3d032f526u, 900},  // 1e290
    {0xcd3a1230c43fb26fu, 903},  // 1e291
    {0x80444b5e7aa7cf85u, 907},  // 1e292
    {0xa0555e361951c367u, 910},  // 1e293
    {0xc86ab5c39fa63441u, 913},  // 1e294
    {0xfa856334878fc151u, 916},  // 1e295
    {0x9c935e00d4b9d8d2u, 920},  // 1e296
    {0xc3b8358109e84f07u, 923},  // 1e297
    {0xf4a642e14c6262c9u, 926},  // 1e298
    {0x98e7e9cccfbd7dbeu, 930},  // 1e299
    {0xbf21e44003acdd2du, 933},  // 1e300
    {0xeeea5d5004981478u, 936},  // 1e301
    {0x95527a5202df0ccbu, 940},  // 1e302
    {0xbaa718e68396cffeu, 943},  // 1e303
    {0xe950df20247c83fdu, 946},  // 1e304
    {0x91d28b7416cdd27eu, 950},  // 1e305
    {0xb6472e511c81471eu, 953},  // 1e306
    {0xe3d8f9e563a198e5u, 956},  // 1e307
    {0x8e679c2f5e44ff8fu, 960},  // 1e308
    {0xb201833b35d63f73u, 963},  // 1e309
    {0xde81e40a034bcf50u, 966},  // 1e310
    {0x8b112e86420f6192u, 970},  // 1e311
    {0xadd57a27d29339f6u, 973},  // 1e312
    {0xd94ad8b1c7380874u, 976},  // 1e313
    {0x87cec76f1c830549u, 980},  // 1e314
    {0xa9c2794ae3a3c69bu, 983},  // 1e315
    {0xd433179d9c8cb841u, 986},  // 1e316
    {0x849feec281d7f329u, 990},  // 1e317
    {0xa5c7ea73224deff3u, 993},  // 1e318
    {0xcf39e50feae16bf0u, 996},  // 1e319
    {0x81842f29f2cce376u, 1000},  // 1e320
    {0xa1e53af46f801c53u, 1003},  // 1e321
    {0xca5e89b18b602368u, 1006},  // 1e322
    {0xfcf62c1dee382c42u, 1009},  // 1e323
    {0x9e19db92b4e31ba9u, 1013},  // 1e324
    {0xc5a05277621be294u, 1016},  // 1e325
    {0xf70867153aa2db39u, 1019},  // 1e326
    {0x9a65406d44a5c903u, 1023},  // 1e327
    {0xc0fe908895cf3b44u, 1026},  // 1e328
    {0xf13e34aabb430a15u, 1029},  // 1e329
    {0x96c6e0eab509e64du, 1033},  // 1e330
    {0xbc789925624c5fe1u, 1036},  // 1e331
    {0xeb96bf6ebadf77d9u, 1039},  // 1e332
    {0x933e37a534cbaae8u, 1043},  // 1e333
};
// END GENERATED TABLE
// clang-format on

inline constexpr char kG10Digits2[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Two ASCII digits of t < 100 as a little-endian 16-bit value (first digit in the low byte).
inline std::uint64_t G10Pair(std::uint32_t t) noexcept {
  std::uint16_t r;
  std::memcpy(&r, kG10Digits2 + std::size_t{2} * t, 2);
  return r;
}

// Per decimal exponent X (index X + 324, X in [-324, 309]): where the digit
// string goes and what follows it.
struct G10Layout {
  std::uint64_t suffix;  // "e+XX" / "e-XXX" bytes (exponent form) or 0
  std::uint8_t offset;   // digits start at out + offset ("0.000" prefix for -4 <= X <= -1)
  std::uint8_t dot;      // '.' goes before digit `dot` (15: no '.' among the digits)
  std::uint8_t min_len;  // at least this many digits are printed (the integer part)
  std::uint8_t suffix_len;
};

constexpr G10Layout G10MakeLayout(int x) {
  G10Layout l{0, 0, 1, 1, 0};
  if (x >= 0 && x <= 9) {  // ddd[.ddd]
    l.dot = static_cast<std::uint8_t>(x + 1);
    l.min_len = static_cast<std::uint8_t>(x + 1);
  } else if (x >= -4 && x <= -1) {  // 0.000ddd
    l.offset = static_cast<std::uint8_t>(1 - x);
    l.dot = 15;
    l.min_len = 0;
  } else {  // d[.ddd]e+XX
    const unsigned ax = static_cast<unsigned>(x < 0 ? -x : x);
    char s[8] = {'e', x < 0 ? '-' : '+', 0, 0, 0, 0, 0, 0};
    int n = 2;
    if (ax >= 100) s[n++] = static_cast<char>('0' + ax / 100);
    s[n++] = static_cast<char>('0' + ax / 10 % 10);
    s[n++] = static_cast<char>('0' + ax % 10);
    for (int i = 7; i >= 0; --i) l.suffix = l.suffix << 8 | static_cast<unsigned char>(s[i]);
    l.suffix_len = static_cast<std::uint8_t>(n);
  }
  return l;
}

struct G10LayoutTable {
  G10Layout v[634];
};

constexpr G10LayoutTable G10MakeLayoutTable() {
  G10LayoutTable t{};
  for (int i = 0; i < 634; ++i) t.v[i] = G10MakeLayout(i - 324);
  return t;
}

inline constexpr G10LayoutTable kG10Layout = G10MakeLayoutTable();

// Inserting '.' at byte p of a 16-byte string (hi:lo): bytes < p are kept,
// '.' goes to byte p, bytes >= p move up one.
struct G10DotMask {
  std::uint64_t keep_lo, keep_hi, dot_lo, dot_hi;
};

constexpr G10DotMask G10MakeDotMask(unsigned p) {
  const G10U128 keep = (G10U128{1} << (8 * p)) - 1;
  const G10U128 dot = G10U128{'.'} << (8 * p);
  return {static_cast<std::uint64_t>(keep), static_cast<std::uint64_t>(keep >> 64),
          static_cast<std::uint64_t>(dot), static_cast<std::uint64_t>(dot >> 64)};
}

struct G10DotMaskTable {
  G10DotMask v[16];
};

constexpr G10DotMaskTable G10MakeDotMaskTable() {
  G10DotMaskTable t{};
  for (unsigned p = 0; p < 16; ++p) t.v[p] = G10MakeDotMask(p);
  return t;
}

inline constexpr G10DotMaskTable kG10DotMask = G10MakeDotMaskTable();

// Slow exact path: |value| is too close to a decimal tie for the error bound
// (or the defensive check failed).  std::to_chars rounds the exact binary
// value half-to-even.  (SUSPSIM_G10_FALLBACK_HOOK lets a test count calls.)
[[gnu::noinline, gnu::cold]] inline char* AppendG10Fallback(char* out, double abs_value) noexcept {
#ifdef SUSPSIM_G10_FALLBACK_HOOK
  SUSPSIM_G10_FALLBACK_HOOK();
#endif
  return std::to_chars(out, out + 31, abs_value, std::chars_format::general, 10).ptr;
}

inline char* AppendG10(char* out, double value) noexcept {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  *out = '-';  // to_chars prints the sign also for -0 and -nan
  out += bits >> 63;
  const std::uint64_t frac = bits & ((std::uint64_t{1} << 52) - 1);
  const unsigned bexp = static_cast<unsigned>(bits >> 52) & 0x7ffu;

  std::uint64_t m;  // normalized significand, top bit set
  int e;            // |value| = m * 2^e
  if (bexp - 1u < 0x7feu) [[likely]] {
    m = (frac | (std::uint64_t{1} << 52)) << 11;
    e = static_cast<int>(bexp) - 1075 - 11;
  } else if (bexp == 0) {
    if (frac == 0) {
      *out = '0';
      return out + 1;
    }
    const int s = std::countl_zero(frac);
    m = frac << s;
    e = -1074 - s;
  } else {
    // NOLINTNEXTLINE(bugprone-not-null-terminated-result): the text is not a C string
    std::memcpy(out, frac == 0 ? "inf" : "nan", 3);
    return out + 3;
  }

  // ---- scale: y = |value| * 10^(9-k) in [1e9, 2e10), as fixed point ----
  const int l = e + 63;             // floor(log2 |value|)
  const int k = (l * 78913) >> 18;  // floor(l * log10 2); X is k or k+1
  const Pow10Entry& pw = kPow10[9 - k - kPow10MinQ];
  const unsigned sh = static_cast<unsigned>(-(e + pw.exp2) - 64);  // fraction bits of wh
  const std::uint64_t wh = static_cast<std::uint64_t>((static_cast<G10U128>(m) * pw.mant) >> 64);
  const std::uint64_t n = wh >> sh;  // floor(y), up to the error

  // ---- round to 10 significant digits ----
  // 11-digit n: X = k+1, round n/10; 10-digit n: X = k, round y.  Selected
  // with masks: the case is random for random inputs.
  const std::uint64_t big = 0 - static_cast<std::uint64_t>(n >= 10000000000u);  // all ones or 0
  const std::uint64_t div = 1 + (9 & big);
  std::uint64_t d = n ^ ((n ^ (n / 10)) & big);
  int x = k + static_cast<int>(big & 1);
  // delta = rest - tie with rest = wh - (d * div << sh), the discarded part,
  // and tie = div/2 << sh, both in units of 2^-sh.
  const std::int64_t delta = static_cast<std::int64_t>(wh - (((2 * d + 1) * div) << (sh - 1)));
  if (static_cast<std::uint64_t>(delta + 1) <= 1u) [[unlikely]]  // delta in {-1, 0}: undecidable
    return AppendG10Fallback(out, std::bit_cast<double>(bits & ~(std::uint64_t{1} << 63)));
  d += delta > 0;
  if (d == 10000000000u) [[unlikely]] {  // rounded up to a new power of ten
    d = 1000000000u;
    ++x;
  }
  if (d < 1000000000u) [[unlikely]]  // cannot happen (y >= 1e9 - 2^-30); defensive
    return AppendG10Fallback(out, std::bit_cast<double>(bits & ~(std::uint64_t{1} << 63)));

  // ---- 10 digits, two at a time, in registers: byte i of (hi:lo) = digit i ----
  const std::uint32_t hi2 = static_cast<std::uint32_t>(d / 100000000u);  // leading pair, 10..99
  const std::uint32_t lo8 = static_cast<std::uint32_t>(d - std::uint64_t{hi2} * 100000000u);
  const std::uint32_t a4 = lo8 / 10000u, b4 = lo8 % 10000u;
  constexpr std::uint64_t kZeros = 0x3030303030303030u;  // "00000000"
  const std::uint64_t ascii8 = G10Pair(a4 / 100u) | G10Pair(a4 % 100u) << 16 |
                               G10Pair(b4 / 100u) << 32 | G10Pair(b4 % 100u) << 48;
  const std::uint64_t v = ascii8 - kZeros;  // digit values of the last 8 digits
  std::uint64_t lo = G10Pair(hi2) | ascii8 << 16;
  std::uint64_t hi = ascii8 >> 48;
  // Digits without trailing zeros: 10 - (zero bytes at the top of v), or
  // 1-2 if the last 8 digits are all zero.
  const unsigned len = v != 0 ? 10u - static_cast<unsigned>(std::countl_zero(v) >> 3)
                              : 2u - static_cast<unsigned>(hi2 % 10 == 0);

  // ---- layout, without data-dependent branches ----
  const G10Layout& lay = kG10Layout.v[x + 324];
  const G10DotMask& dm = kG10DotMask.v[lay.dot];
  const std::uint64_t up_lo = lo & ~dm.keep_lo, up_hi = hi & ~dm.keep_hi;
  lo = (lo & dm.keep_lo) | (up_lo << 8) | dm.dot_lo;
  hi = (hi & dm.keep_hi) | (up_hi << 8) | (up_lo >> 56) | dm.dot_hi;
  // prefix of 0.000ddd, overwritten in the other forms (not a C string: no terminator)
  std::memcpy(out, "0.000000", 8);  // NOLINT(bugprone-not-null-terminated-result)
  char* o = out + lay.offset;
  std::memcpy(o, &lo, 8);
  std::memcpy(o + 8, &hi, 8);
  o += (len > lay.min_len ? len : lay.min_len) + (len > lay.dot);  // '.' only if a digit follows
  std::memcpy(o, &lay.suffix, 8);
  return o + lay.suffix_len;
}

}  // namespace suspsim::detail
