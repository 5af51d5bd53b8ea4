#include "bogie/analysis/spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <stdexcept>

namespace bogie {

Spectrum powerSpectrum(const std::vector<double>& x, double dt, double minFrequency_Hz) {
    Spectrum s;
    const int n = static_cast<int>(x.size());
    if (n < 8) return s;
    double mean = 0;
    for (double v : x) mean += v;
    mean /= n;
    double* in = fftw_alloc_real(static_cast<std::size_t>(n));
    fftw_complex* out = fftw_alloc_complex(static_cast<std::size_t>(n / 2 + 1));
    const fftw_plan plan = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
    double wsum = 0;
    for (int i = 0; i < n; ++i) {
        const double w = 0.5 * (1 - std::cos(2 * M_PI * i / (n - 1)));
        in[i] = (x[static_cast<std::size_t>(i)] - mean) * w;
        wsum += w * w;
    }
    fftw_execute(plan);
    const double fs = 1.0 / dt;
    for (int k = 0; k <= n / 2; ++k) {
        const double re = out[k][0], im = out[k][1];
        double p = (re * re + im * im) / (fs * wsum);
        if (k != 0 && !(n % 2 == 0 && k == n / 2)) p *= 2;
        s.frequency_Hz.push_back(k * fs / n);
        s.power.push_back(p);
    }
    fftw_destroy_plan(plan);
    fftw_free(in);
    fftw_free(out);
    std::size_t best = 0;
    for (std::size_t k = 1; k + 1 < s.power.size(); ++k) {
        if (s.frequency_Hz[k] < minFrequency_Hz) continue;
        if (best == 0 || s.power[k] > s.power[best]) best = k;
    }
    if (best > 0 && s.power[best] > 0 && s.power[best - 1] > 0 && s.power[best + 1] > 0) {
        const double a = std::log(s.power[best - 1]), b = std::log(s.power[best]),
                     c = std::log(s.power[best + 1]);
        const double den = a - 2 * b + c;
        const double delta = den != 0 ? 0.5 * (a - c) / den : 0.0;
        s.dominant_Hz = (static_cast<double>(best) + delta) * fs / n;
    } else if (best > 0) {
        s.dominant_Hz = s.frequency_Hz[best];
    }
    return s;
}

}  // namespace bogie
