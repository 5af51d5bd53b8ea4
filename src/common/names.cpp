#include "bogie/common/names.h"

#include <algorithm>
#include <cctype>

namespace bogie {

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                              std::tolower(static_cast<unsigned char>(b[j - 1]));
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}
}  // namespace

std::vector<std::string> closestNames(const std::string& name,
                                      const std::vector<std::string>& known, std::size_t n) {
    // Distances in half edits: a name that lacks only its unit suffix (`speed` for `speed_mps`),
    // or has one more, counts half an edit, closer than any misspelling.
    auto unitOnly = [](const std::string& shorter, const std::string& longer) {
        return !shorter.empty() && longer.size() > shorter.size() + 1 &&
               longer.compare(0, shorter.size(), shorter) == 0 && longer[shorter.size()] == '_';
    };
    std::vector<std::pair<std::size_t, std::size_t>> d;  // distance, position in known
    for (std::size_t i = 0; i < known.size(); ++i) {
        const bool unit = unitOnly(name, known[i]) || unitOnly(known[i], name);
        d.push_back({unit ? 1 : 2 * editDistance(name, known[i]), i});
    }
    std::stable_sort(d.begin(), d.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < d.size() && i < n; ++i) out.push_back(known[d[i].second]);
    return out;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& known) {
    const auto c = closestNames(name, known);
    if (c.empty()) return "";
    std::string s = "did you mean ";
    for (std::size_t i = 0; i < c.size(); ++i)
        s += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + c[i];
    return s + "?";
}

}  // namespace bogie
