#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace augtask {

/// Fixed-size histogram of non-negative durations with 1 µs bins up to 100 ms (larger values
/// go to the last bin, and the exact maximum is kept). Add() is noexcept, lock-free and
/// allocation-free; percentiles are exact to the bin (1 µs).
class LatencyHistogram {
 public:
  static constexpr int kBins = 100000;

  /// Records one sample (ns; negative values count as 0).
  void Add(int64_t ns) noexcept {
    const int64_t us = ns < 0 ? 0 : ns / 1000;
    ++bins_[us >= kBins ? kBins - 1 : static_cast<int>(us)];
    ++count_;
    if (ns > max_ns_) max_ns_ = ns;
  }
  int64_t count() const { return count_; }
  int64_t max_ns() const { return max_ns_; }
  /// Smallest bin upper edge (ns) with at least fraction p of the samples at or below it;
  /// 0 when empty. p in [0, 1].
  int64_t PercentileNs(double p) const;
  /// Samples above `threshold_ns` (bin resolution).
  int64_t CountAbove(int64_t threshold_ns) const;
  const std::array<int64_t, kBins>& bins() const { return bins_; }
  void Clear();

 private:
  std::array<int64_t, kBins> bins_{};
  int64_t count_ = 0;
  int64_t max_ns_ = 0;
};

/// Histograms as CSV, one row per non-empty bin: name,bin_us,count (bin_us = lower edge in µs;
/// the last bin holds everything ≥ 100 ms). Not for the real-time path. The processes write it
/// with WriteWholeFile (core/output_file.h: temporary name, checked, renamed).
std::string HistogramsCsv(const std::vector<std::pair<std::string, const LatencyHistogram*>>& hists);

/// CLOCK_MONOTONIC now, in ns and µs.
int64_t MonotonicNs() noexcept;
inline int64_t MonotonicUs() noexcept { return MonotonicNs() / 1000; }

}  // namespace augtask
