// libFuzzer target for the live reference (reference_t -> ReferenceStream, docs/scenario.md
// "Reference stream"): decode + checks of a received message, then the per-tick Apply(). Built by
// scripts/fuzz with clang -fsanitize=fuzzer,address,undefined. Besides no crash, no leak and no
// UB, it traps if the stream ever hands out a non-finite value, a step above max_rate · period,
// or a value further from the row's initial value than max_offset + max_rate · extrapolate.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "controller/reference_stream.h"

namespace {

constexpr double kPeriod = 0.001;
constexpr int kRows[] = {0, 2};  // two of three task rows, out of order on purpose below
constexpr int kNumTaskRows = 3;
constexpr double kInitial[kNumTaskRows] = {0.5, -1.0, 3.0};  // x0 of every run

augtask::ReferenceStreamSpec Spec() {
  augtask::ReferenceStreamSpec s;
  s.enabled = true;
  s.rows = {kRows[1], kRows[0]};
  s.publisher_id = 7;
  s.timeout = 0.2;
  s.extrapolate = 0.05;
  s.max_rate = {0.1, 2.0};
  s.max_offset = {0.2, 1.5};
  return s;
}

// One stream without a key (every check after the tag is reachable) and one with a key (the
// tag check on arbitrary bytes). Each input starts a new plant run: session 42, x0 = (0.5, -1, 3).
struct Streams {
  augtask::ReferenceSample sample;
  augtask::ReferenceStream open{Spec(), augtask::MessageAuth()};
  augtask::ReferenceStream keyed{Spec(), Key()};
  void NewRun() {
    augtask::VectorX x0(kNumTaskRows);
    x0 << kInitial[0], kInitial[1], kInitial[2];
    open.Reset(x0, 42);
    keyed.Reset(x0, 42);
    sample.value = x0;
    sample.rate = augtask::VectorX::Zero(kNumTaskRows);
  }
  static augtask::MessageAuth Key() {
    uint8_t key[augtask::kAuthKeyBytes];
    for (int i = 0; i < augtask::kAuthKeyBytes; ++i) key[i] = static_cast<uint8_t>(i + 1);
    return augtask::MessageAuth::FromKey(key);
  }
};

// Runs `ticks` ticks of Apply() and checks what the stream hands out.
void ApplyAndCheck(augtask::ReferenceStream& stream, const augtask::ReferenceStreamSpec& spec,
                   augtask::ReferenceSample& sample, int64_t* now_ns, int ticks) {
  for (int k = 0; k < ticks; ++k) {
    *now_ns += 1000000;
    const augtask::VectorX before = sample.value;
    stream.Apply(*now_ns, kPeriod, &sample);
    for (size_t r = 0; r < spec.rows.size(); ++r) {
      const int i = spec.rows[r];
      const double v = sample.value[i];
      const double reach = spec.max_offset[r] + spec.max_rate[r] * spec.extrapolate;
      if (!std::isfinite(v) || !std::isfinite(sample.rate[i])) __builtin_trap();
      if (std::abs(v - before[i]) > spec.max_rate[r] * kPeriod * (1 + 1e-9)) __builtin_trap();
      if (stream.following() && std::abs(v - kInitial[i]) > reach * (1 + 1e-9)) __builtin_trap();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Streams s;
  static const augtask::ReferenceStreamSpec spec = Spec();
  int64_t now_ns = 0;
  s.NewRun();
  const uint32_t n = static_cast<uint32_t>(size);
  // The bytes as received.
  (void)s.keyed.Offer(data, n, now_ns);
  (void)s.open.Offer(data, n, now_ns);
  // Random bytes rarely carry reference_t's fingerprint: also fill the fields from the bytes
  // and offer the encoding, so that every check after decoding sees arbitrary values.
  augtask_msgs::reference_t m{};
  size_t at = 0;
  auto take = [&](void* field, size_t bytes) {
    const size_t k = at < size ? (size - at < bytes ? size - at : bytes) : 0;
    if (k) std::memcpy(field, data + at, k);
    at += bytes;
  };
  take(&m.publisher_id, sizeof m.publisher_id);
  take(&m.session_id, sizeof m.session_id);
  take(&m.seq, sizeof m.seq);
  take(&m.num_rows, sizeof m.num_rows);
  take(&m.has_rate, sizeof m.has_rate);
  const uint8_t flags = size > 0 ? data[0] : 0;
  if (flags & 8) {  // raw doubles: NaN, ±Inf, huge, denormal
    take(m.value, 2 * sizeof(double));
    take(m.rate, 2 * sizeof(double));
  } else {  // near the bounds: ±1.25 max_offset around the initial value, ±1.25 max_rate
    for (int r = 0; r < 2; ++r) {
      int16_t v = 0, w = 0;
      take(&v, sizeof v);
      take(&w, sizeof w);
      m.value[r] = kInitial[spec.rows[r]] + 1.25 * spec.max_offset[r] * (v / 32767.0);
      m.rate[r] = 1.25 * spec.max_rate[r] * (w / 32767.0);
    }
  }
  // Half the time a well-formed source and row count, so that the value checks are reached.
  if (flags & 1) {
    m.publisher_id = (flags & 2) ? 7 : 0;
    m.session_id = (flags & 2) ? m.session_id : 42;
    m.num_rows = 2;
    m.has_rate = static_cast<int8_t>((flags >> 2) & 1);
  }
  uint8_t buf[augtask::kMaxMessageBytes];
  const int len = m.getEncodedSize();
  if (len <= static_cast<int>(sizeof buf) && m.encode(buf, 0, len) == len) {
    augtask_msgs::reference_t back{};
    if (augtask::Decode(buf, static_cast<uint32_t>(len), &back) != augtask::Reject::kNone) {
      __builtin_trap();  // a valid encoding must decode
    }
    // Accepted only if it is from the run's source, with the row count, finite and in bounds.
    if (s.open.Offer(buf, static_cast<uint32_t>(len), now_ns) == augtask::ReferenceReject::kNone) {
      if (!(m.publisher_id == spec.publisher_id || m.session_id == 42)) __builtin_trap();
      if (m.num_rows != 2 || (m.has_rate != 0 && m.has_rate != 1)) __builtin_trap();
      for (int r = 0; r < 2; ++r) {
        const double rate = m.has_rate ? m.rate[r] : 0.0;
        if (!std::isfinite(m.value[r]) || !std::isfinite(rate)) __builtin_trap();
        if (std::abs(m.value[r] - kInitial[spec.rows[r]]) > spec.max_offset[r]) __builtin_trap();
        if (std::abs(rate) > spec.max_rate[r]) __builtin_trap();
      }
    }
  }
  // A few ticks, and now and then long enough to go stale.
  const int ticks = size > 1 && (data[1] & 0x80) ? 300 : 1 + (size > 1 ? (data[1] & 15) : 0);
  ApplyAndCheck(s.open, spec, s.sample, &now_ns, ticks);
  // The same message again (an old seq unless the first was rejected), and a tick after it.
  if (len <= static_cast<int>(sizeof buf))
    (void)s.open.Offer(buf, static_cast<uint32_t>(len), now_ns);
  ApplyAndCheck(s.open, spec, s.sample, &now_ns, 1);
  return 0;
}
