#pragma once
/// @file
/// Power spectrum of a uniformly sampled signal (FFTW, real-to-complex): the mean is removed, a
/// Hann window applied, and the one-sided periodogram P(f_k) = 2 |X_k|^2 / (fs * sum w^2) returned
/// for f_k = k fs / n [Hz], in (signal unit)^2 per Hz. The dominant frequency is the largest peak
/// above `minFrequency_Hz`, refined by a parabola through the peak and its neighbours (log power).

#include <vector>

namespace bogie {

struct Spectrum {
    std::vector<double> frequency_Hz;
    std::vector<double> power;  ///< one-sided PSD [unit^2/Hz]
    double dominant_Hz = 0;
};

/// @param x   samples; @param dt_s sampling interval [s]
Spectrum powerSpectrum(const std::vector<double>& x, double dt_s, double minFrequency_Hz = 0.2);

}  // namespace bogie
