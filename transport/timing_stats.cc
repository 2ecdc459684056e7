#include "transport/timing_stats.h"

#include <time.h>

#include <cmath>
#include <cstdio>

namespace augtask {

int64_t LatencyHistogram::PercentileNs(double p) const {
  if (count_ == 0) return 0;
  // Rank ceil(p · count), in integers where p is a whole number of parts per million (exact
  // for the percentiles we report; the double product can be one rank off, e.g. 0.07 · 100).
  const int64_t ppm = std::llround(p * 1e6);
  const int64_t need = (ppm * count_ + 999999) / 1000000;
  int64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[i];
    if (seen >= need && seen > 0) {
      const int64_t edge = static_cast<int64_t>(i + 1) * 1000;
      return edge < max_ns_ ? edge : max_ns_;
    }
  }
  return max_ns_;
}

int64_t LatencyHistogram::CountAbove(int64_t threshold_ns) const {
  int64_t n = 0;
  for (int i = static_cast<int>(threshold_ns / 1000); i < kBins; ++i) {
    if (i >= 0) n += bins_[i];
  }
  return n;
}

void LatencyHistogram::Clear() {
  bins_.fill(0);
  count_ = 0;
  max_ns_ = 0;
}

std::string HistogramsCsv(
    const std::vector<std::pair<std::string, const LatencyHistogram*>>& hists) {
  std::string text = "name,bin_us,count\n";
  for (const auto& [name, h] : hists) {
    for (int i = 0; i < LatencyHistogram::kBins; ++i) {
      if (h->bins()[i] != 0) {
        text += name + "," + std::to_string(i) + "," + std::to_string(h->bins()[i]) + "\n";
      }
    }
  }
  return text;
}

int64_t MonotonicNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace augtask
