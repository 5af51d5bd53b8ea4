// writeSignificantDigits against std::to_chars(general, P), character for character.
//
// significant_digits.h promises printf's %.Pg for every double; its fast path decides the digits
// in double arithmetic and hands near-ties to std::to_chars. Tolerance: none (string equality).
// The inputs cover every magnitude the fast path takes and those it must refuse, random bit
// patterns (subnormals, infinities, NaNs), decimal ties at digit P + 1 and their neighbours, and
// the powers of ten and 9.99..95 boundaries where the exponent changes.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "bogie/io/significant_digits.h"

namespace {

struct Checker {
    long mismatches = 0;
    long checked = 0;
    void operator()(double x, int digits) {
        char a[64], b[64];
        const char* ea = bogie::writeSignificantDigits(a, a + sizeof a, x, digits);
        const char* eb = std::to_chars(b, b + sizeof b, x, std::chars_format::general, digits).ptr;
        ++checked;
        if (std::string(static_cast<const char*>(a), ea) !=
            std::string(static_cast<const char*>(b), eb)) {
            if (++mismatches <= 10)
                ADD_FAILURE() << "%." << digits << "g of " << std::hexfloat << x << ": "
                              << std::string(static_cast<const char*>(a), ea) << " instead of "
                              << std::string(static_cast<const char*>(b), eb);
        }
    }
};

TEST(SignificantDigits, MatchesToCharsOnRandomValuesOfEveryMagnitude) {
    std::mt19937_64 rng(7);
    Checker check;
    for (int i = 0; i < 200000; ++i) {
        const double m = std::uniform_real_distribution<double>(1.0, 10.0)(rng);
        const int e = std::uniform_int_distribution<int>(-40, 40)(rng);
        const double x = (rng() & 1 ? -1.0 : 1.0) * m * std::pow(10.0, e);
        for (int digits : {1, 2, 6, 10, 12, 13}) check(x, digits);
    }
    for (int i = 0; i < 300000; ++i) {  // any bit pattern
        const std::uint64_t bits = rng();
        double x = 0;
        std::memcpy(&x, &bits, sizeof x);
        check(x, 12);
        check(x, 10);
    }
    EXPECT_EQ(check.mismatches, 0) << "of " << check.checked;
}

TEST(SignificantDigits, MatchesToCharsAtDecimalTiesAndExponentBoundaries) {
    std::mt19937_64 rng(11);
    Checker check;
    for (int i = 0; i < 200000; ++i) {  // d.ddd...d5 e E: a tie at digit P + 1
        const int digits = i % 2 ? 12 : 10;
        long long n = std::uniform_int_distribution<long long>(1, 9)(rng);
        for (int k = 1; k < digits; ++k) n = n * 10 + static_cast<long long>(rng() % 10);
        char text[64];
        std::snprintf(text, sizeof text, "%lld5e%d", n,
                      std::uniform_int_distribution<int>(-15, 20)(rng));
        const double x = std::strtod(text, nullptr);
        check(x, digits);
        check(std::nextafter(x, 0.0), digits);
        check(std::nextafter(x, 1e300), digits);
    }
    for (int e = -30; e <= 30; ++e) {
        for (int digits = 1; digits <= 13; ++digits) {
            const double power = std::strtod(("1e" + std::to_string(e)).c_str(), nullptr);
            double below = power, above = power;
            for (int j = 0; j < 3; ++j) {
                check(below, digits);
                check(above, digits);
                below = std::nextafter(below, 0.0);
                above = std::nextafter(above, 1e300);
            }
            std::string nines = "9.";  // 9.99..95: rounds up to the next power of ten
            for (int k = 1; k < digits; ++k) nines += '9';
            const double x = std::strtod((nines + "5e" + std::to_string(e)).c_str(), nullptr);
            check(x, digits);
            check(std::nextafter(x, 0.0), digits);
            check(std::nextafter(x, 1e300), digits);
        }
    }
    for (double x : {0.0, -0.0, 1.0, -1.0, 0.5, 1e-5, 1e-4, 9.9999e-5, 123456789012.0,
                     1234567890123.0, 999999999999.5, 5e-324, 1.7976931348623157e308,
                     double(INFINITY), -double(INFINITY), double(NAN)}) {
        for (int digits = 1; digits <= 17; ++digits) check(x, digits);
    }
    EXPECT_EQ(check.mismatches, 0) << "of " << check.checked;
}

TEST(SignificantDigits, MatchesToCharsOnTrailingZerosIntegersAndRangeEdges) {
    // the fast path's trailing-zero count, exponent estimate (powers of two), layouts and bounds
    Checker check;
    std::mt19937_64 rng(13);
    for (long long v = 1; v <= 100000; ++v) {  // exact integers: every 4-digit group, zeros
        for (int digits : {1, 5, 10, 12}) check(static_cast<double>(v), digits);
    }
    for (int i = 0; i < 100000; ++i) {  // few significant digits: long runs of trailing zeros
        const int kept = 1 + static_cast<int>(rng() % 12);
        long long m = std::uniform_int_distribution<long long>(1, 9)(rng);
        for (int k = 1; k < kept; ++k) m = m * 10 + static_cast<long long>(rng() % 10);
        char text[64];
        std::snprintf(text, sizeof text, "%llde%d", m,
                      std::uniform_int_distribution<int>(-110, 100)(rng));
        const double x = (rng() & 1 ? -1.0 : 1.0) * std::strtod(text, nullptr);
        for (int digits = 1; digits <= 13; ++digits) check(x, digits);
    }
    for (int e2 = -340; e2 <= 340; ++e2) {  // powers of two and their neighbours
        double x = std::ldexp(1.0, e2);
        for (int j = 0; j < 2; ++j) {
            for (int digits = 1; digits <= 13; ++digits) {
                check(x, digits);
                check(std::nextafter(x, 0.0), digits);
                check(-std::nextafter(x, 1e300), digits);
            }
            x = std::ldexp(1.5, e2);
        }
    }
    for (int e = -105; e <= 105; ++e) {  // powers of ten over and past the fast range
        const double power = std::strtod(("1e" + std::to_string(e)).c_str(), nullptr);
        for (int digits = 1; digits <= 17; ++digits) {
            double below = power, above = power;
            for (int j = 0; j < 3; ++j) {
                check(below, digits);
                check(-above, digits);
                below = std::nextafter(below, 0.0);
                above = std::nextafter(above, 1e300);
            }
            for (double f : {0.5, 1.5, 2.0, 5.0, 9.5, 9.999999, 9.9999999999995}) {
                check(f * power, digits);
            }
        }
    }
    for (double x : {1e-5,
                     9.99999999995e-6,
                     9.9999999999949e-6,
                     1.00000000000001e-5,
                     1e-4,
                     9.99999999995e-5,
                     9.9999999999949e-5,
                     1.00000000001e-4,
                     0.001,
                     0.01,
                     0.1,
                     999999999.95,
                     9999999999.5,
                     99999999999.5,
                     999999999999.5,
                     1e10,
                     1e12,
                     1e-98,
                     1e98,
                     9.9999999999999e97,
                     1.0000000000001e-98,
                     123456789012345.0,
                     -0.0,
                     0.0}) {
        for (int digits = 1; digits <= 17; ++digits) {
            check(x, digits);
            check(-x, digits);
            check(std::nextafter(x, 0.0), digits);
            check(std::nextafter(x, 1e300), digits);
        }
    }
    EXPECT_EQ(check.mismatches, 0) << "of " << check.checked;
    std::printf("checked %ld values against std::to_chars\n", check.checked);
}

TEST(SignificantDigits, WritesTheOutputFilesNumbersAsPrintfDoes) {
    // the style of states.csv (12 digits) and contact.csv (10), against printf itself
    for (double x : {-0.000962151125295, 6.58109246305e-05, 1.998, 68068.56361, -236.2485338,
                     9.5113520709e-10, 130.0, 0.001}) {
        for (int digits : {10, 12}) {
            char a[64], b[64];
            const char* ea = bogie::writeSignificantDigits(a, a + sizeof a, x, digits);
            std::snprintf(b, sizeof b, "%.*g", digits, x);
            EXPECT_EQ(std::string(static_cast<const char*>(a), ea), std::string(b)) << x;
        }
    }
}

}  // namespace
