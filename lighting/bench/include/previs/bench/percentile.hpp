// How every `previs bench` reports a distribution: the value at a fraction of the sorted values.
#pragma once

#include <algorithm>
#include <cassert>
#include <span>
#include <vector>

namespace previs::bench {

// Of `sorted` (ascending, not empty), the value at fraction p: 0.5 the median, 0.95 the p95.
inline double percentile(std::span<const double> sorted, double p) {
    assert(!sorted.empty());
    return sorted[std::min(sorted.size() - 1, std::size_t(p * double(sorted.size() - 1) + 0.5))];
}

// The median of `values`, in any order (not empty).
inline double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return percentile(values, 0.5);
}

}  // namespace previs::bench
