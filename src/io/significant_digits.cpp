// %.Pg formatting with a fast exact path; see significant_digits.h for the method and error bound.

#include "bogie/io/significant_digits.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)  // every x86-64; elsewhere every number goes to std::to_chars
#include <emmintrin.h>
#endif

namespace bogie {

namespace {

char* writeSlow(char* first, char* last, double x, int digits) {
    return std::to_chars(first, last, x, std::chars_format::general, digits).ptr;
}

}  // namespace

#if !defined(__SSE2__)

char* writeSignificantDigits(char* first, char* last, double x, int digits) {
    return writeSlow(first, last, x, digits);
}

#else

namespace {

// 10^-99 .. 10^111, each the double nearest to it (exact for 0 <= k <= 22)
constexpr int kPowMin = -99;
constexpr double kPow10[] = {
    1e-99, 1e-98, 1e-97, 1e-96, 1e-95, 1e-94, 1e-93, 1e-92, 1e-91, 1e-90, 1e-89, 1e-88, 1e-87,
    1e-86, 1e-85, 1e-84, 1e-83, 1e-82, 1e-81, 1e-80, 1e-79, 1e-78, 1e-77, 1e-76, 1e-75, 1e-74,
    1e-73, 1e-72, 1e-71, 1e-70, 1e-69, 1e-68, 1e-67, 1e-66, 1e-65, 1e-64, 1e-63, 1e-62, 1e-61,
    1e-60, 1e-59, 1e-58, 1e-57, 1e-56, 1e-55, 1e-54, 1e-53, 1e-52, 1e-51, 1e-50, 1e-49, 1e-48,
    1e-47, 1e-46, 1e-45, 1e-44, 1e-43, 1e-42, 1e-41, 1e-40, 1e-39, 1e-38, 1e-37, 1e-36, 1e-35,
    1e-34, 1e-33, 1e-32, 1e-31, 1e-30, 1e-29, 1e-28, 1e-27, 1e-26, 1e-25, 1e-24, 1e-23, 1e-22,
    1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9,
    1e-8,  1e-7,  1e-6,  1e-5,  1e-4,  1e-3,  1e-2,  1e-1,  1e0,   1e1,   1e2,   1e3,   1e4,
    1e5,   1e6,   1e7,   1e8,   1e9,   1e10,  1e11,  1e12,  1e13,  1e14,  1e15,  1e16,  1e17,
    1e18,  1e19,  1e20,  1e21,  1e22,  1e23,  1e24,  1e25,  1e26,  1e27,  1e28,  1e29,  1e30,
    1e31,  1e32,  1e33,  1e34,  1e35,  1e36,  1e37,  1e38,  1e39,  1e40,  1e41,  1e42,  1e43,
    1e44,  1e45,  1e46,  1e47,  1e48,  1e49,  1e50,  1e51,  1e52,  1e53,  1e54,  1e55,  1e56,
    1e57,  1e58,  1e59,  1e60,  1e61,  1e62,  1e63,  1e64,  1e65,  1e66,  1e67,  1e68,  1e69,
    1e70,  1e71,  1e72,  1e73,  1e74,  1e75,  1e76,  1e77,  1e78,  1e79,  1e80,  1e81,  1e82,
    1e83,  1e84,  1e85,  1e86,  1e87,  1e88,  1e89,  1e90,  1e91,  1e92,  1e93,  1e94,  1e95,
    1e96,  1e97,  1e98,  1e99,  1e100, 1e101, 1e102, 1e103, 1e104, 1e105, 1e106, 1e107, 1e108,
    1e109, 1e110, 1e111};
constexpr std::uint64_t kPow10Int[] = {1,
                                       10,
                                       100,
                                       1000,
                                       10000,
                                       100000,
                                       1000000,
                                       10000000,
                                       100000000,
                                       1000000000,
                                       10000000000,
                                       100000000000,
                                       1000000000000,
                                       10000000000000,
                                       100000000000000,
                                       1000000000000000,
                                       10000000000000000};
constexpr int kFastMaxDigits = 12;
// the fast path's magnitudes, [1e-98, 1e98) (two-digit exponents), as the bits of the doubles
constexpr std::uint64_t kFastMinBits = 0x2b95df5ca28ef40dull;  // 1e-98
constexpr std::uint64_t kFastMaxBits = 0x5447688bb5394c25ull;  // 1e98
constexpr double kTieMargin = 1e-3;  // >> 2 10^12 2^-53 = 2.3e-4, the scaled value's error bound

// "e-99" .. "e+98" as little-endian 32-bit words, index exponent + 99
constexpr std::uint32_t kExponents[] = {
    0x39392d65, 0x38392d65, 0x37392d65, 0x36392d65, 0x35392d65, 0x34392d65, 0x33392d65, 0x32392d65,
    0x31392d65, 0x30392d65, 0x39382d65, 0x38382d65, 0x37382d65, 0x36382d65, 0x35382d65, 0x34382d65,
    0x33382d65, 0x32382d65, 0x31382d65, 0x30382d65, 0x39372d65, 0x38372d65, 0x37372d65, 0x36372d65,
    0x35372d65, 0x34372d65, 0x33372d65, 0x32372d65, 0x31372d65, 0x30372d65, 0x39362d65, 0x38362d65,
    0x37362d65, 0x36362d65, 0x35362d65, 0x34362d65, 0x33362d65, 0x32362d65, 0x31362d65, 0x30362d65,
    0x39352d65, 0x38352d65, 0x37352d65, 0x36352d65, 0x35352d65, 0x34352d65, 0x33352d65, 0x32352d65,
    0x31352d65, 0x30352d65, 0x39342d65, 0x38342d65, 0x37342d65, 0x36342d65, 0x35342d65, 0x34342d65,
    0x33342d65, 0x32342d65, 0x31342d65, 0x30342d65, 0x39332d65, 0x38332d65, 0x37332d65, 0x36332d65,
    0x35332d65, 0x34332d65, 0x33332d65, 0x32332d65, 0x31332d65, 0x30332d65, 0x39322d65, 0x38322d65,
    0x37322d65, 0x36322d65, 0x35322d65, 0x34322d65, 0x33322d65, 0x32322d65, 0x31322d65, 0x30322d65,
    0x39312d65, 0x38312d65, 0x37312d65, 0x36312d65, 0x35312d65, 0x34312d65, 0x33312d65, 0x32312d65,
    0x31312d65, 0x30312d65, 0x39302d65, 0x38302d65, 0x37302d65, 0x36302d65, 0x35302d65, 0x34302d65,
    0x33302d65, 0x32302d65, 0x31302d65, 0x30302b65, 0x31302b65, 0x32302b65, 0x33302b65, 0x34302b65,
    0x35302b65, 0x36302b65, 0x37302b65, 0x38302b65, 0x39302b65, 0x30312b65, 0x31312b65, 0x32312b65,
    0x33312b65, 0x34312b65, 0x35312b65, 0x36312b65, 0x37312b65, 0x38312b65, 0x39312b65, 0x30322b65,
    0x31322b65, 0x32322b65, 0x33322b65, 0x34322b65, 0x35322b65, 0x36322b65, 0x37322b65, 0x38322b65,
    0x39322b65, 0x30332b65, 0x31332b65, 0x32332b65, 0x33332b65, 0x34332b65, 0x35332b65, 0x36332b65,
    0x37332b65, 0x38332b65, 0x39332b65, 0x30342b65, 0x31342b65, 0x32342b65, 0x33342b65, 0x34342b65,
    0x35342b65, 0x36342b65, 0x37342b65, 0x38342b65, 0x39342b65, 0x30352b65, 0x31352b65, 0x32352b65,
    0x33352b65, 0x34352b65, 0x35352b65, 0x36352b65, 0x37352b65, 0x38352b65, 0x39352b65, 0x30362b65,
    0x31362b65, 0x32362b65, 0x33362b65, 0x34362b65, 0x35362b65, 0x36362b65, 0x37362b65, 0x38362b65,
    0x39362b65, 0x30372b65, 0x31372b65, 0x32372b65, 0x33372b65, 0x34372b65, 0x35372b65, 0x36372b65,
    0x37372b65, 0x38372b65, 0x39372b65, 0x30382b65, 0x31382b65, 0x32382b65, 0x33382b65, 0x34382b65,
    0x35382b65, 0x36382b65, 0x37382b65, 0x38382b65, 0x39382b65, 0x30392b65, 0x31392b65, 0x32392b65,
    0x33392b65, 0x34392b65, 0x35392b65, 0x36392b65, 0x37392b65, 0x38392b65};

// byte windows: 16 bytes loaded at 16 - L give the L first bytes set (kFirst), '.' at byte L
// (kDot); loaded at 15 - L, the L + 1 first bytes clear (kAfter)
alignas(16) constexpr unsigned char kFirst[32] = {0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff,
                                                  0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
alignas(16) constexpr unsigned char kAfter[32] = {
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff, 0xff};
alignas(16) constexpr unsigned char kDot[32] = {0, 0, 0, 0, 0, 0, 0, 0,  0,
                                                0, 0, 0, 0, 0, 0, 0, '.'};

// the 16 decimal digits of N < 10^16 as byte values, most significant first: the four 4-digit
// groups g by independent divisions, then each by 16-bit multiplies as floor(g / 10^j) minus
// 10 floor(g / 10^(j+1))
inline __m128i digits16(std::uint64_t N) {
    const std::uint64_t q4 = N / 10000;
    const std::uint64_t q8 = N / 100000000;
    const std::uint64_t q12 = N / 1000000000000;
    const std::uint64_t groups =
        q12 | ((q8 - 10000 * q12) << 16) | ((q4 - 10000 * q8) << 32) | ((N - 10000 * q4) << 48);
    const __m128i g4 = _mm_slli_epi16(_mm_cvtsi64_si128(static_cast<long long>(groups)), 2);
    const __m128i pairs = _mm_unpacklo_epi16(g4, g4);
    const __m128i a = _mm_unpacklo_epi32(pairs, pairs);  // each of the first two groups 4 times
    const __m128i b = _mm_unpackhi_epi32(pairs, pairs);
    const __m128i div = _mm_setr_epi16(8389, 5243, 13108, -32768, 8389, 5243, 13108, -32768);
    const __m128i shift =
        _mm_setr_epi16(1 << 7, 1 << 11, 1 << 13, -32768, 1 << 7, 1 << 11, 1 << 13, -32768);
    const __m128i ten = _mm_set1_epi16(10);
    const __m128i qa = _mm_mulhi_epu16(_mm_mulhi_epu16(a, div), shift);  // g / 1000, / 100, ...
    const __m128i qb = _mm_mulhi_epu16(_mm_mulhi_epu16(b, div), shift);
    const __m128i da = _mm_sub_epi16(qa, _mm_slli_epi64(_mm_mullo_epi16(qa, ten), 16));
    const __m128i db = _mm_sub_epi16(qb, _mm_slli_epi64(_mm_mullo_epi16(qb, ten), 16));
    return _mm_packus_epi16(da, db);
}

}  // namespace

char* writeSignificantDigits(char* first, char* last, double x, int digits) {
    const double ax = std::fabs(x);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &ax, sizeof bits);
    if (static_cast<unsigned>(digits - 1) >= kFastMaxDigits ||
        bits - kFastMinBits >= kFastMaxBits - kFastMinBits || last - first < 32) {
        return writeSlow(first, last, x, digits);  // also 0, subnormals, infinities and NaNs
    }
    // decimal exponent: est = floor(e2 log10 2) <= E = floor(log10 ax) <= est + 1 (ax in
    // [2^e2, 2^(e2+1)), 78913 / 2^18 ~ log10 2); E = est + 1 where ax >= 10^(est+1) (or so near
    // it that the rounding below carries into the next power of ten either way)
    const int e2 = static_cast<int>(bits >> 52) - 1023;
    const int est = (e2 * 78913) >> 18;
    const int up = ax >= kPow10[est + 1 - kPowMin] ? 1 : 0;
    int e10 = est + up;
    // s ~ ax 10^(P-1-E) in [10^(P-1), 10^P], two roundings: within 2 10^P 2^-53 of the exact
    const double s = ax * kPow10[digits - 1 - e10 - kPowMin];
    // N = s rounded to the nearest integer (s < 2^52: the low bits of s + 2^52); a near-tie goes
    // to std::to_chars
    const double shifted = s + 0x1p52;
    if (std::fabs(s - (shifted - 0x1p52)) > 0.5 - kTieMargin) {
        return writeSlow(first, last, x, digits);
    }
    std::uint64_t N = 0;
    std::memcpy(&N, &shifted, sizeof N);
    N &= (std::uint64_t{1} << 52) - 1;
    // the digits left-aligned in 16: N 10^(16-P) in [10^15, 10^16]; 10^16 (9.99..95 -> 10.0)
    // becomes 10^15 with the next exponent
    N *= kPow10Int[16 - digits];
    const int carry = N >= kPow10Int[16] ? 1 : 0;
    N = carry ? kPow10Int[15] : N;
    e10 += carry;

    const __m128i d = digits16(N);
    // %g drops trailing zeros: n = one past the last nonzero digit (the first is nonzero)
    const unsigned zero =
        static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(d, _mm_setzero_si128())));
    const int n = 32 - __builtin_clz(~zero & 0xffffu);
    const __m128i chars = _mm_add_epi8(d, _mm_set1_epi8('0'));

    // one layout for the three forms: the digit characters with '.' inserted after the first L,
    // written after z characters of "0.0000", then the exponent in scientific form:
    //   d.ddde+XX: L 1;  ddd.ddd: L e10 + 1;  0.000ddd (e10 < 0): z 1 - e10, L n ('.' past the end)
    int L = 1;  // d.ddde+XX
    int z = 0;
    const int sci = static_cast<unsigned>(e10 + 4) >= static_cast<unsigned>(digits + 4) ? 1 : 0;
    if (!sci) {
        if (e10 >= 0) {
            L = e10 + 1;  // ddd.ddd
        } else {
            L = n;  // 0.000ddd
            z = 1 - e10;
        }
    }
    const int body = n > L ? n + 1 : L;  // characters after the z
    const __m128i keep = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kFirst + 16 - L));
    const __m128i after = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kAfter + 15 - L));
    const __m128i dot = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kDot + 16 - L));
    const __m128i out = _mm_or_si128(_mm_or_si128(_mm_and_si128(chars, keep), dot),
                                     _mm_and_si128(_mm_slli_si128(chars, 1), after));
    char* p = first;
    *p = '-';
    p += std::signbit(x) ? 1 : 0;
    std::memcpy(p, "0.000000", 8);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + z), out);
    p += z + body;
    std::memcpy(p, &kExponents[e10 + 99], 4);
    return p + 4 * sci;
}

#endif  // __SSE2__

}  // namespace bogie
