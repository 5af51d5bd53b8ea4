// %.Pg formatting with a fast exact path; see significant_digits.h for the error bound.

#include "bogie/io/significant_digits.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace bogie {

namespace {

// 10^0 .. 10^22: every one exact in a double
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kPow10Int[] = {
    1,        10,        100,        1000,        10000,        100000,       1000000,
    10000000, 100000000, 1000000000, 10000000000, 100000000000, 1000000000000};
constexpr int kFastMaxDigits = 12;
constexpr double kTieMargin = 1e-3;  // >> 10^12 2^-53 = 1.1e-4, the scaled value's error bound

// The `digits` significant digits of ax > 0 as an integer N in [10^(digits-1), 10^digits) and its
// decimal exponent e10 (ax ~ N 10^(e10 - digits + 1)); false where the fast path cannot decide.
bool fastDigits(double ax, int digits, std::uint64_t& N, int& e10) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &ax, sizeof bits);
    const int e2 = static_cast<int>(bits >> 52) - 1023;  // ax in [2^e2, 2^(e2+1)), ax normal
    e10 = (e2 * 78913) >> 18;  // floor(e2 log10 2) <= log10(ax), 78913 / 2^18 ~ log10 2
    for (int attempt = 0; attempt < 3; ++attempt) {
        const int k = digits - 1 - e10;
        if (k > 22 || k < -22) return false;
        const double s = k >= 0 ? ax * kPow10[k] : ax / kPow10[-k];
        if (s >= kPow10[digits]) {
            ++e10;
            continue;
        }
        if (s < kPow10[digits - 1]) {
            --e10;
            continue;
        }
        const auto whole = static_cast<std::int64_t>(s);     // floor: 0 < s < 2^53
        const double frac = s - static_cast<double>(whole);  // exact
        if (std::fabs(frac - 0.5) < kTieMargin) return false;
        N = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1 : 0);
        if (N == kPow10Int[digits]) {  // 9.99..95 -> 10.0
            N = kPow10Int[digits - 1];
            ++e10;
        }
        return true;
    }
    return false;
}

// "00" .. "99"
constexpr char kPairs[] =
    "0001020304050607080910111213141516171819202122232425262728293031323334353637383940414243444546"
    "4748495051525354555657585960616263646566676869707172737475767778798081828384858687888990919293"
    "949596979899";

// the six decimal digits of v < 10^6, leading zeros included
inline void writePairs(char* out, std::uint32_t v) {
    std::memcpy(out, kPairs + 2 * (v / 10000), 2);
    std::memcpy(out + 2, kPairs + 2 * (v / 100 % 100), 2);
    std::memcpy(out + 4, kPairs + 2 * (v % 100), 2);
}

}  // namespace

char* writeSignificantDigits(char* first, char* last, double x, int digits) {
    std::uint64_t N = 0;
    int e10 = 0;
    const double ax = std::fabs(x);
    if (digits < 1 || digits > kFastMaxDigits || !(ax >= 1e-11 && ax < 1e33) || last - first < 32 ||
        !fastDigits(ax, digits, N, e10)) {
        return std::to_chars(first, last, x, std::chars_format::general, digits).ptr;
    }
    // the 12 digits of N (leading zeros where digits < 12), two at a time from a table, the six
    // low and the six high in 32-bit arithmetic with independent divisions; 16 more bytes of
    // room so that the digit runs below are copied 16 bytes at a time (the output has 32)
    char all[12 + 16];
    const auto high = static_cast<std::uint32_t>(N / 1000000);
    const auto low = static_cast<std::uint32_t>(N % 1000000);
    writePairs(all, high);
    writePairs(all + 6, low);
    std::memset(all + 12, '0', 16);
    const char* d = all + 12 - digits;
    int n = digits;  // significant digits kept: %g drops trailing zeros
    while (n > 1 && d[n - 1] == '0') --n;
    char* p = first;
    *p = '-';
    p += std::signbit(x) ? 1 : 0;
    if (e10 < -4 || e10 >= digits) {  // scientific: d.ddde+XX
        p[0] = d[0];
        p[1] = '.';
        std::memcpy(p + 2, d + 1, 16);  // n - 1 <= 11 digits, the rest overwritten or unused
        p += n > 1 ? n + 1 : 1;
        int e = e10;
        *p++ = 'e';
        *p++ = e < 0 ? '-' : '+';
        if (e < 0) e = -e;
        if (e >= 100) *p++ = static_cast<char>('0' + e / 100);
        *p++ = static_cast<char>('0' + e / 10 % 10);
        *p++ = static_cast<char>('0' + e % 10);
    } else if (e10 >= 0) {      // ddd.ddd
        std::memcpy(p, d, 16);  // the e10 + 1 digits before the point (<= 12)
        p += e10 + 1;
        if (n > e10 + 1) {
            *p = '.';
            std::memcpy(p + 1, d + e10 + 1, 16);
            p += 1 + (n - e10 - 1);
        }
    } else {  // 0.000ddd (e10 in [-4, -1])
        static constexpr char kZeros[8] = {'0', '.', '0', '0', '0', '0', '0', '0'};
        std::memcpy(p, kZeros, 8);
        p += 1 - e10;
        std::memcpy(p, d, 16);
        p += n;
    }
    return p;
}

}  // namespace bogie
