#include "render/offline_plan.h"

#include "core/output_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace augtask {

bool SingularMomentFinder::Feed(double sigma_hat) {
  const bool below = sigma_hat < epsilon_;
  bool chosen = false;
  if (below && !entered_) {
    if (have_previous_ && previous_above_) {
      entered_ = found_ = chosen = true;
    } else if (!found_) {
      found_ = chosen = true;  // the fallback: inside from the start
    }
  }
  have_previous_ = true;
  previous_above_ = !below;
  return chosen;
}

namespace {

void WriteRow(std::FILE* f, const std::string& label, const PlannedFrame& frame, double epsilon) {
  const FrameInput& in = frame.input;
  if (in.has_status) {
    std::fprintf(f, "%s,%.6f,%lld,%.9g,%.9g,%.9g,%.9g,%d\n", label.c_str(), in.t,
                 static_cast<long long>(frame.status_utime), in.sigma_hat, epsilon, in.lambda, in.w,
                 in.status);
  } else {
    std::fprintf(f, "%s,%.6f,-,-,%.9g,-,-,-\n", label.c_str(), in.t, epsilon);
  }
}

}  // namespace

void WriteFramesCsv(const OfflinePlan& plan, const std::string& path) {
  OutputFile file(path);  // temporary name, checked, renamed
  std::FILE* f = file.get();
  std::fprintf(f, "frame,t,utime_status,sigma_hat,epsilon,lambda,w,status\n");
  for (size_t k = 0; k < plan.frames.size(); ++k)
    WriteRow(f, std::to_string(k), plan.frames[k], plan.epsilon);
  if (plan.has_singular) WriteRow(f, "singular", plan.singular, plan.epsilon);
  file.Commit();
}

}  // namespace augtask
