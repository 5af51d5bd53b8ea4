#pragma once
// A one-line progress bar on stderr, shown only when stderr is a terminal (and not --quiet).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace bogie::cli {

class ProgressBar {
public:
    ProgressBar(std::string label, bool quiet)
        : m_label(std::move(label)), m_enabled(!quiet && ::isatty(2)),
          m_start(std::chrono::steady_clock::now()) {}
    ~ProgressBar() { done(); }
    void update(double fraction, double t_s) {
        if (!m_enabled) return;
        const int width = 30;
        const int filled = static_cast<int>(fraction * width + 0.5);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, "\r%s [%s] %5.1f %%  t = %.3f s  wall %.1f s", m_label.c_str(),
                     bar.c_str(), 100 * fraction, t_s, wall);
        std::fflush(stderr);
        m_dirty = true;
    }
    void done() {
        if (m_enabled && m_dirty) std::fprintf(stderr, "\n");
        m_dirty = false;
    }

private:
    std::string m_label;
    bool m_enabled;
    bool m_dirty = false;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace bogie::cli
