// End-to-end tests of augtask-render: offline and live runs of the binary on synthetic logs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <augtask_msgs/joint_state_t.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <thread>
#include <vector>

#include "config/scenario.h"
#include "tests/render/test_log.h"

namespace augtask {
namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(AUGTASK_SOURCE_DIR) + "/scenarios/puma7_artificial.yaml";
const std::string kPrefix = "render_test/";
// Small frames keep the suite fast on a 2-core machine; the size logic is size-independent.
const std::string kSize = " --width 160 --height 120";

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a shell command, capturing stdout and stderr.
Result RunShell(const std::string& command) {
  Result r;
  std::FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), p)) > 0) r.output.append(buffer, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Render(const std::string& args) {
  return std::string(AUGTASK_RENDER_BIN) + " --scenario " + kScenario + " --channel-prefix " +
         kPrefix + kSize + " " + args;
}

// A fresh folder for one test.
fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("augtask_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<fs::path> Frames(const fs::path& out) {
  std::vector<fs::path> frames;
  if (!fs::is_directory(out / "frames")) return frames;
  for (const auto& e : fs::directory_iterator(out / "frames")) frames.push_back(e.path());
  std::sort(frames.begin(), frames.end());
  return frames;
}

// Numbers of the summary line "frames written W, dropped D, slots S".
bool ParseSummary(const std::string& output, long* written, long* dropped, long* slots) {
  const size_t at = output.rfind("frames written ");  // the summary is the last such line
  if (at == std::string::npos) return false;
  return std::sscanf(output.c_str() + at, "frames written %ld, dropped %ld, slots %ld", written,
                     dropped, slots) == 3;
}

// No frames and no temporaries left in the output folder after a failure.
void ExpectNoOutput(const fs::path& out) {
  if (!fs::exists(out)) return;
  for (const auto& e : fs::directory_iterator(out)) {
    ADD_FAILURE() << "left behind: " << e.path();
  }
}

class RenderRunTest : public ::testing::Test {
 protected:
  void SetUp() override { scenario_ = LoadScenario(kScenario); }
  fs::path MakeLog(const fs::path& dir, double duration) {
    TestLogSpec spec;
    spec.channel_prefix = kPrefix;
    spec.duration = duration;
    const fs::path log = dir / "log.lcm";
    WriteTestLog(scenario_, spec, log.string());
    return log;
  }
  Scenario scenario_;
};

// Offline rendering depends on the log only: two runs give the same frames, byte for byte
// (llvmpipe is deterministic for the same input in our measurements; if a Mesa version were
// not, this test would have to compare pixels with a bound instead).
TEST_F(RenderRunTest, OfflineTwiceGivesIdenticalFrames) {
  const fs::path dir = TempDir("twice");
  const fs::path log = MakeLog(dir, 0.5);
  const Result a =
      RunShell(Render("--quiet --log " + log.string() + " --out " + (dir / "a").string()));
  const Result b =
      RunShell(Render("--quiet --log " + log.string() + " --out " + (dir / "b").string()));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto fa = Frames(dir / "a");
  const auto fb = Frames(dir / "b");
  ASSERT_EQ(fa.size(), 15u);  // 0.5 s x 30 fps
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i].filename(), fb[i].filename());
    EXPECT_TRUE(ReadFile(fa[i]) == ReadFile(fb[i])) << fa[i] << " differs from " << fb[i];
  }
  fs::remove_all(dir);
}

// Offline, every slot of sim time is rendered: frames = duration x fps (+-1), none dropped.
TEST_F(RenderRunTest, OfflineFrameCountIsDurationTimesFps) {
  const fs::path dir = TempDir("count");
  const double duration = 1.2;
  const int fps = 25;
  const fs::path log = MakeLog(dir, duration);
  const Result r = RunShell(Render("--fps " + std::to_string(fps) + " --log " + log.string() +
                                   " --out " + (dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  long written = 0, dropped = 0, slots = 0;
  ASSERT_TRUE(ParseSummary(r.output, &written, &dropped, &slots)) << r.output;
  EXPECT_NEAR(static_cast<double>(written), duration * fps, 1.0);
  EXPECT_EQ(dropped, 0);
  EXPECT_EQ(written, slots);
  EXPECT_EQ(static_cast<long>(Frames(dir / "out").size()), written);
  EXPECT_NE(r.output.find("frame "), std::string::npos) << "no progress line";
  fs::remove_all(dir);
}

// The video has one frame per PNG, the requested size and rate (ffprobe counts decoded frames).
TEST_F(RenderRunTest, VideoHasFrameCountSizeAndRate) {
  const fs::path dir = TempDir("video");
  const fs::path log = MakeLog(dir, 1.0);
  const fs::path out = dir / "out";
  const Result r =
      RunShell(Render("--quiet --video --fps 20 --log " + log.string() + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "video.mp4")) << r.output;
  const Result probe = RunShell(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=nb_read_frames,width,height,r_frame_rate -of "
      "default=noprint_wrappers=1 " +
      (out / "video.mp4").string());
  ASSERT_EQ(probe.exit_code, 0) << probe.output;
  EXPECT_NE(probe.output.find("width=160"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("height=120"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("r_frame_rate=20/1"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("nb_read_frames=20"), std::string::npos) << probe.output;
  EXPECT_EQ(Frames(out).size(), 20u);
  fs::remove_all(dir);
}

// Live, with a renderer slower than the frame rate (--render-delay-ms 150 against 33 ms
// slots), frames are dropped and counted: written + dropped = slots of the received span.
TEST_F(RenderRunTest, LiveUnderLoadDropsAndCountsFrames) {
  const fs::path dir = TempDir("live");
  const std::string url = "udpm://239.255.76.67:7811?ttl=0";
  const double until = 1.5;
  const std::string command =
      Render("--lcm-url '" + url + "' --render-delay-ms 150 --until " + std::to_string(until) +
             " --idle-timeout 2 --wait-timeout 20 --out " + (dir / "out").string()) +
      " 2>&1";
  std::FILE* p = popen(command.c_str(), "r");
  ASSERT_NE(p, nullptr);
  // Wait until the renderer listens, then publish states at 1 kHz of wall time.
  std::string output;
  char line[1024];
  while (std::fgets(line, sizeof(line), p) != nullptr) {
    output += line;
    if (output.find("listening") != std::string::npos) break;
  }
  ASSERT_NE(output.find("listening"), std::string::npos) << output;
  lcm::LCM lcm(url);
  ASSERT_TRUE(lcm.good());
  const int n = static_cast<int>(scenario_.initial_q.size());
  TestLogSpec spec;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i <= static_cast<int>(until * 1000) + 20; ++i) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(i));
    augtask_msgs::joint_state_t s{};
    s.utime_sim = static_cast<int64_t>(i) * 1000;
    s.seq = i;
    s.num_joints = n;
    const std::vector<double> q = TestLogQ(scenario_, spec, 1e-3 * i);
    for (int j = 0; j < n; ++j) s.position[j] = q[j];
    lcm.publish(kPrefix + "state", &s);
  }
  while (std::fgets(line, sizeof(line), p) != nullptr) output += line;
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  long written = 0, dropped = 0, slots = 0;
  ASSERT_TRUE(ParseSummary(output, &written, &dropped, &slots)) << output;
  EXPECT_GT(dropped, 0) << output;
  EXPECT_GT(written, 0) << output;
  EXPECT_EQ(written + dropped, slots) << output;
  // The span is [first received, until]: close to until x 30 slots (UDP loss aside).
  EXPECT_GE(slots, static_cast<long>(0.8 * until * 30)) << output;
  EXPECT_LE(slots, static_cast<long>(until * 30) + 2) << output;
  EXPECT_EQ(static_cast<long>(Frames(dir / "out").size()), written);
  fs::remove_all(dir);
}

// Offline, frame k goes to worker k mod N: 1, 2 and 3 workers give the same frames, byte for
// byte, the same singular-moment still and frames table, and the video the same frame count.
TEST_F(RenderRunTest, OfflineOneOrManyWorkersGiveIdenticalFrames) {
  const fs::path dir = TempDir("workers");
  const fs::path log = MakeLog(dir, 0.7);
  std::vector<std::vector<fs::path>> frames;
  for (int workers : {1, 2, 3}) {
    const fs::path out = dir / ("w" + std::to_string(workers));
    const Result r = RunShell(Render("--quiet --video --workers " + std::to_string(workers) +
                                     " --log " + log.string() + " --out " + out.string()));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    long written = 0, dropped = 0, slots = 0;
    ASSERT_TRUE(ParseSummary(r.output, &written, &dropped, &slots)) << r.output;
    EXPECT_EQ(written, slots);
    EXPECT_EQ(dropped, 0);
    frames.push_back(Frames(out));
    ASSERT_EQ(frames.back().size(), 21u);  // 0.7 s x 30 fps
    ASSERT_TRUE(fs::exists(out / "singular_moment.png"));
    const Result probe = RunShell(
        "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
        "stream=nb_read_frames -of default=noprint_wrappers=1 " +
        (out / "video.mp4").string());
    EXPECT_NE(probe.output.find("nb_read_frames=21"), std::string::npos) << probe.output;
  }
  for (size_t w = 1; w < frames.size(); ++w) {
    for (size_t i = 0; i < frames[0].size(); ++i) {
      EXPECT_EQ(frames[0][i].filename(), frames[w][i].filename());
      EXPECT_TRUE(ReadFile(frames[0][i]) == ReadFile(frames[w][i]))
          << frames[w][i] << " differs from " << frames[0][i];
    }
    const fs::path a = frames[0][0].parent_path().parent_path();
    const fs::path b = frames[w][0].parent_path().parent_path();
    EXPECT_TRUE(ReadFile(a / "singular_moment.png") == ReadFile(b / "singular_moment.png"));
    EXPECT_TRUE(ReadFile(a / "frames.csv") == ReadFile(b / "frames.csv"));
  }
  // Different frames do differ (the comparison above can fail).
  EXPECT_FALSE(ReadFile(frames[0][0]) == ReadFile(frames[0][10]));
  fs::remove_all(dir);
}

// Splits a CSV line at commas.
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

// The singular-moment still shows the first tick whose sigma-hat < epsilon after one with
// sigma-hat >= epsilon, found independently in the run's CSV (augtask-log2csv of the log), with
// that tick's own sigma-hat, lambda and w; each frame's row shows the status of its own tick.
TEST_F(RenderRunTest, SingularMomentStillIsTheFirstTickBelowEpsilonOfTheRunCsv) {
  const fs::path dir = TempDir("singular");
  const fs::path log = MakeLog(dir, 1.0);  // sigma-hat = 0.05 + 0.04 cos(2 pi t) dips below 0.03
  const fs::path out = dir / "out";
  const Result r = RunShell(Render("--quiet --log " + log.string() + " --out " + out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Result csv = RunShell(std::string(AUGTASK_LOG2CSV_BIN) + " --scenario " + kScenario +
                              " --channel-prefix " + kPrefix + " --log " + log.string() +
                              " --csv " + (dir / "run.csv").string());
  ASSERT_EQ(csv.exit_code, 0) << csv.output;

  // The run CSV: t and sigma_hat, lambda, w of every tick.
  std::ifstream run(dir / "run.csv");
  std::string line;
  ASSERT_TRUE(std::getline(run, line));
  const std::vector<std::string> header = SplitCsv(line);
  auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t t_col = column("t"), s_col = column("sigma_hat"), l_col = column("lambda"),
               w_col = column("w");
  ASSERT_LT(w_col, header.size());
  const double epsilon = scenario_.solver.schedule.epsilon;
  std::vector<std::vector<double>> ticks;  // t, sigma_hat, lambda, w
  while (std::getline(run, line)) {
    const std::vector<std::string> c = SplitCsv(line);
    ticks.push_back(
        {std::stod(c[t_col]), std::stod(c[s_col]), std::stod(c[l_col]), std::stod(c[w_col])});
  }
  size_t first = 0;
  for (size_t i = 1; i < ticks.size() && first == 0; ++i) {
    if (ticks[i][1] < epsilon && ticks[i - 1][1] >= epsilon) first = i;
  }
  ASSERT_GT(first, 0u) << "the synthetic run never enters sigma-hat < epsilon";

  // frames.csv: the "singular" row, and the rows of the frames.
  std::ifstream table(out / "frames.csv");
  ASSERT_TRUE(std::getline(table, line));
  EXPECT_EQ(line, "frame,t,utime_status,sigma_hat,epsilon,lambda,w,status");
  bool found = false;
  long frames = 0;
  while (std::getline(table, line)) {
    const std::vector<std::string> c = SplitCsv(line);
    ASSERT_EQ(c.size(), 8u) << line;
    const double t = std::stod(c[1]);
    if (c[0] != "singular") {
      ++frames;
      // Each frame shows the status of the tick of its state.
      EXPECT_EQ(std::stoll(c[2]), std::llround(t * 1e6)) << line;
      continue;
    }
    found = true;
    EXPECT_NEAR(t, ticks[first][0], 1e-9) << line;
    EXPECT_NEAR(std::stod(c[3]), ticks[first][1], 1e-9) << line;
    EXPECT_NEAR(std::stod(c[4]), epsilon, 1e-12) << line;
    EXPECT_NEAR(std::stod(c[5]), ticks[first][2], 1e-9) << line;
    EXPECT_NEAR(std::stod(c[6]), ticks[first][3], 1e-9) << line;
    EXPECT_LT(std::stod(c[3]), epsilon);
  }
  EXPECT_TRUE(found) << "no singular row in frames.csv";
  EXPECT_EQ(frames, 30);
  EXPECT_TRUE(fs::exists(out / "singular_moment.png"));
  fs::remove_all(dir);
}

TEST_F(RenderRunTest, MissingLogFailsNamingIt) {
  const fs::path dir = TempDir("missing");
  const Result r =
      RunShell(Render("--log " + (dir / "nope.lcm").string() + " --out " + (dir / "out").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("nope.lcm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  ExpectNoOutput(dir / "out");
  fs::remove_all(dir);
}

TEST_F(RenderRunTest, TruncatedLogFailsAndLeavesNoFrames) {
  const fs::path dir = TempDir("truncated");
  const fs::path log = MakeLog(dir, 0.3);
  fs::resize_file(log, fs::file_size(log) - 7);  // cut into the last event
  const Result r = RunShell(Render("--log " + log.string() + " --out " + (dir / "out").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(log.string()), std::string::npos) << r.output;
  ExpectNoOutput(dir / "out");
  fs::remove_all(dir);
}

TEST_F(RenderRunTest, LogWithoutStatesFails) {
  const fs::path dir = TempDir("nostates");
  const fs::path log = MakeLog(dir, 0.1);
  const Result r = RunShell(std::string(AUGTASK_RENDER_BIN) + " --scenario " + kScenario +
                            " --channel-prefix other/ --log " + log.string() + " --out " +
                            (dir / "out").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("other/state"), std::string::npos) << r.output;
  ExpectNoOutput(dir / "out");
  fs::remove_all(dir);
}

TEST_F(RenderRunTest, UnwritableOutputFolderFailsNamingIt) {
  const fs::path dir = TempDir("unwritable");
  const fs::path log = MakeLog(dir, 0.1);
  std::ofstream(dir / "a_file") << "x";
  // A folder below a regular file cannot be created, even by root.
  const fs::path out = dir / "a_file" / "out";
  const Result r = RunShell(Render("--log " + log.string() + " --out " + out.string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// puma7 with one visual mesh on base_link; `mesh_bytes` (if not empty) is written as the mesh
// file beside the URDF. Returns the scenario path.
fs::path ScenarioWithMesh(const fs::path& dir, const std::string& mesh_bytes) {
  std::string urdf = ReadFile(std::string(AUGTASK_SOURCE_DIR) + "/models/puma7.urdf");
  const std::string anchor = "<link name=\"base_link\">";
  EXPECT_NE(urdf.find(anchor), std::string::npos);
  urdf.insert(urdf.find(anchor) + anchor.size(),
              "<visual><geometry><mesh filename=\"missing_mesh.stl\"/></geometry></visual>");
  const fs::path bad_urdf = dir / "bad.urdf";
  std::ofstream(bad_urdf) << urdf;
  if (!mesh_bytes.empty()) std::ofstream(dir / "missing_mesh.stl", std::ios::binary) << mesh_bytes;
  std::string yaml = ReadFile(kScenario);
  const std::string key = "urdf: ../models/puma7.urdf";
  EXPECT_NE(yaml.find(key), std::string::npos);
  yaml.replace(yaml.find(key), key.size(), "urdf: " + bad_urdf.string());
  const fs::path scenario = dir / "bad.yaml";
  std::ofstream(scenario) << yaml;
  return scenario;
}

TEST_F(RenderRunTest, UrdfMissingMeshIsDrawnAsCapsulesWithOneWarning) {
  const fs::path dir = TempDir("missingmesh");
  const fs::path scenario = ScenarioWithMesh(dir, "");
  const fs::path log = MakeLog(dir, 0.1);
  const Result r = RunShell(std::string(AUGTASK_RENDER_BIN) + " --scenario " + scenario.string() +
                            " --channel-prefix " + kPrefix + " --log " + log.string() + " --out " +
                            (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("bad.urdf: 1 mesh(es) missing or unreadable"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing_mesh.stl"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "frames" / "frame_000000.png"));
  fs::remove_all(dir);
}

TEST_F(RenderRunTest, UrdfMujocoRejectsFailsNamingIt) {
  const fs::path dir = TempDir("badurdf");
  // The mesh file is there but is no STL MuJoCo reads (a binary STL with zero faces).
  const fs::path scenario = ScenarioWithMesh(dir, std::string(84, '\0'));
  const fs::path log = MakeLog(dir, 0.1);

  const Result r = RunShell(std::string(AUGTASK_RENDER_BIN) + " --scenario " + scenario.string() +
                            " --channel-prefix " + kPrefix + " --log " + log.string() + " --out " +
                            (dir / "out").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.urdf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("MuJoCo"), std::string::npos) << r.output;
  ExpectNoOutput(dir / "out");
  fs::remove_all(dir);
}

TEST(RenderBinary, HelpAndMissingScenario) {
  const Result help = RunShell(std::string(AUGTASK_RENDER_BIN) + " --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--scenario"), std::string::npos);
  EXPECT_NE(help.output.find("--log"), std::string::npos);
  const Result none = RunShell(AUGTASK_RENDER_BIN);
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("scenario"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace augtask
