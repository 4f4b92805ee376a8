// Replay of run directories (experiments/replay.h, experiments/run_dir.h): broken directories give clear
// errors naming the file; a real short run renders in sumo-gui under Xvfb and
// the screenshots show the (magenta) ego near the centre of the tracked view.
#include "experiments/replay.h"

#include <unistd.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bridge/session.h"

namespace autonovi::experiments {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kData = AUTONOVI_DATA_DIR;
const std::string kNet = kData + "/networks/highway/highway.net.xml";

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("autonovi_replay_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string Config(const std::string& net = kNet) {
  return "{\"session\": {\"net_file\": \"" + net + "\", \"step_s\": 0.05, \"route_files\": []},"
         " \"ego\": {\"id\": \"ego\", \"vehicle\": {\"length_m\": 4.2, \"width_m\": 1.8}}}";
}

std::string Fcd(int steps, bool closed) {
  std::string s = "<?xml version=\"1.0\"?>\n<fcd-export>\n";
  for (int i = 0; i < steps; ++i) {
    s += "    <timestep time=\"" + std::to_string(i * 0.05) + "\">\n";
    s += "        <vehicle id=\"ego\" x=\"" + std::to_string(50 + i) +
         "\" y=\"0.00\" angle=\"90.00\" type=\"ego_t\" speed=\"20.00\" pos=\"50\" lane=\"hw0_1\" slope=\"0\"/>\n";
    s += "        <person id=\"p\" x=\"10\" y=\"8\" angle=\"0\" speed=\"1\" pos=\"1\" edge=\"hw0\" slope=\"0\"/>\n";
    s += "    </timestep>\n";
  }
  if (closed) s += "</fcd-export>\n";
  return s;
}

std::string ErrorOf(const std::string& dir, const LoadOptions& o = {}) {
  try {
    LoadRunRecording(dir, o);
  } catch (const ReplayError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayLoad, MissingDirectoryNamesIt) {
  EXPECT_THAT(ErrorOf("/nonexistent/run"), HasSubstr("/nonexistent/run: no such run directory"));
}

TEST(ReplayLoad, MissingOrBrokenConfigNamesIt) {
  const fs::path d = FreshDir("config");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr((d / "config.json").string() + ": missing"));
  Write(d / "config.json", "{\"session\": {\"net_file\": ");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("config.json: not valid JSON"));
  Write(d / "config.json", Config("/nowhere/x.net.xml"));
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("network '/nowhere/x.net.xml' does not exist"));
}

// Fuzz findings: config.json values of the wrong type escaped as JSON library
// exceptions (no file named) instead of ReplayError.
TEST(ReplayLoad, WrongTypesInConfigNameFileAndKey) {
  const fs::path d = FreshDir("config_types");
  Write(d / "fcd.xml", Fcd(2, true));
  const std::string cfg = (d / "config.json").string();
  auto error_with = [&](const std::string& text) {
    Write(d / "config.json", text);
    return ErrorOf(d.string());
  };
  EXPECT_THAT(error_with("[1]"), HasSubstr(cfg + ": expected an object, got array"));
  EXPECT_THAT(error_with(R"({"session": [1]})"), HasSubstr(cfg + ": session: expected an object, got array"));
  EXPECT_THAT(error_with(R"({"session": {"net_file": 3}})"),
              HasSubstr(cfg + ": session.net_file: expected a string, got number"));
  EXPECT_THAT(error_with(R"({"sumo_args": ["-n", 7]})"), HasSubstr(cfg + ": sumo_args[1]: expected a string"));
  const std::string net = "\"net_file\": \"" + kNet + "\"";
  EXPECT_THAT(error_with("{\"session\": {" + net + ", \"step_s\": \"fast\"}}"),
              HasSubstr(cfg + ": session.step_s: expected a finite number"));
  EXPECT_THAT(error_with("{\"session\": {" + net + ", \"route_files\": \"a.rou.xml\"}}"),
              HasSubstr(cfg + ": session.route_files: expected an array of file names"));
  EXPECT_THAT(error_with("{\"session\": {" + net + "}, \"ego\": {\"id\": 1}}"),
              HasSubstr(cfg + ": ego.id: expected a string"));
  EXPECT_THAT(error_with("{\"session\": {" + net + "}, \"ego\": {\"vehicle\": 2}}"),
              HasSubstr(cfg + ": ego.vehicle: expected an object"));
  EXPECT_THAT(error_with("{\"session\": {\"net_file\": \"" + d.string() + "\"}}"),
              HasSubstr("does not exist"));  // a directory is not a network
  EXPECT_THAT(error_with("{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
              HasSubstr(cfg + ": values nested deeper than 32 levels"));
}

TEST(ReplayLoad, MissingEmptyOrForeignFcdNamesIt) {
  const fs::path d = FreshDir("fcd");
  Write(d / "config.json", Config());
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr((d / "fcd.xml").string() + ": missing"));
  Write(d / "fcd.xml", "");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("fcd.xml: empty file"));
  Write(d / "fcd.xml", "<routes/>");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("fcd.xml: not an FCD file"));
  Write(d / "fcd.xml", "<fcd-export>\n<timestep time=\"0\"><vehicle id=\"a\" x=\"1\"/></timestep></fcd-export>");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("fcd.xml:2: <vehicle> without 'y'"));
}

TEST(ReplayLoad, TruncatedFcdIsAnErrorUnlessAllowed) {
  const fs::path d = FreshDir("trunc");
  Write(d / "config.json", Config());
  std::string fcd = Fcd(10, true);
  fcd = fcd.substr(0, fcd.size() * 3 / 4);  // cut mid-way, inside a timestep
  Write(d / "fcd.xml", fcd);
  const std::string err = ErrorOf(d.string());
  EXPECT_THAT(err, HasSubstr((d / "fcd.xml").string() + ": truncated"));
  EXPECT_THAT(err, HasSubstr("--allow-truncated"));
  LoadOptions o;
  o.allow_truncated = true;
  const RunRecording rec = LoadRunRecording(d.string(), o);
  EXPECT_GE(rec.fcd.frames.size(), 6u);
  EXPECT_LT(rec.fcd.frames.size(), 10u);
  EXPECT_TRUE(rec.fcd.truncated);
  EXPECT_EQ(rec.fcd.frames[0].actors.size(), 2u);
  EXPECT_EQ(rec.fcd.frames[0].actors[1].kind, FcdKind::kPerson);
  EXPECT_EQ(rec.fcd.frames[0].actors[1].edge, "hw0");
}

TEST(ReplayLoad, MissingOverlayIsAWarningAndTimeRangeFilters) {
  const fs::path d = FreshDir("overlay");
  Write(d / "config.json", Config());
  Write(d / "fcd.xml", Fcd(20, true));
  LoadOptions o;
  o.from_s = 0.2;
  o.to_s = 0.5;
  const RunRecording rec = LoadRunRecording(d.string(), o);
  ASSERT_EQ(rec.fcd.frames.size(), 7u);  // 0.20 ... 0.50
  EXPECT_NEAR(rec.fcd.frames.front().time_s, 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(rec.ego_length_m, 4.2);
  bool warned = false;
  for (const auto& w : rec.warnings) warned = warned || w.find("plan_overlay.csv: missing") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(ReplayLoad, MalformedOverlayRowNamesFileAndLine) {
  const fs::path d = FreshDir("badoverlay");
  Write(d / "config.json", Config());
  Write(d / "fcd.xml", Fcd(3, true));
  Write(d / "plan_overlay.csv",
        "time_s,behavior,guide_points,trajectory_points\n0.0,KEEP_LANE,1 2;3 4,5 6;7 8\n0.05,KEEP_LANE,1 x,5 6\n");
  EXPECT_THAT(ErrorOf(d.string()), HasSubstr("plan_overlay.csv:3: bad point '1 x'"));
  // A last row cut by a crash is dropped with a warning, the rest is kept.
  Write(d / "plan_overlay.csv", "time_s,behavior,guide_points,trajectory_points\n0.0,KEEP_LANE,1 2;3 4,5 6;7 8\n0.05,KEE");
  const RunRecording rec = LoadRunRecording(d.string());
  ASSERT_EQ(rec.overlay.size(), 1u);
  EXPECT_EQ(rec.overlay[0].guide.size(), 2u);
  EXPECT_EQ(rec.overlay[0].trajectory[1], Vec2(7, 8));
}

TEST(ReplayPlay, UnknownGuiBinaryIsAClearError) {
  const fs::path d = FreshDir("nobinary");
  Write(d / "config.json", Config());
  Write(d / "fcd.xml", Fcd(3, true));
  const RunRecording rec = LoadRunRecording(d.string());
  ReplayOptions o;
  o.binary = "no-such-sumo-gui";
  o.headless = true;
  o.speed = 0;
  try {
    Replay(rec, o);
    FAIL() << "expected a ReplayError";
  } catch (const ReplayError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot start 'no-such-sumo-gui'"));
  }
}

// ---- real run + rendering ----

// Minimal PNG reader (8-bit RGB / RGBA, non-interlaced: what sumo-gui writes).
struct Image {
  int w = 0, h = 0, channels = 0;
  std::vector<uint8_t> px;  // row-major, `channels` bytes per pixel
};

uint32_t Be32(const uint8_t* p) { return (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | p[3]; }

Image ReadPng(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<uint8_t> d((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  Image img;
  if (d.size() < 8 || d[1] != 'P' || d[2] != 'N' || d[3] != 'G') return img;
  std::vector<uint8_t> idat;
  int depth = 0, type = 0, interlace = 0;
  for (size_t p = 8; p + 8 <= d.size();) {
    const uint32_t len = Be32(&d[p]);
    const std::string kind(reinterpret_cast<const char*>(&d[p + 4]), 4);
    const uint8_t* body = &d[p + 8];
    if (kind == "IHDR") {
      img.w = static_cast<int>(Be32(body));
      img.h = static_cast<int>(Be32(body + 4));
      depth = body[8];
      type = body[9];
      interlace = body[12];
    } else if (kind == "IDAT") {
      idat.insert(idat.end(), body, body + len);
    }
    p += 12 + len;
  }
  if (depth != 8 || (type != 2 && type != 6) || interlace != 0) return Image{};
  img.channels = type == 6 ? 4 : 3;
  const size_t stride = static_cast<size_t>(img.w) * static_cast<size_t>(img.channels);
  std::vector<uint8_t> raw((stride + 1) * static_cast<size_t>(img.h));
  uLongf raw_len = raw.size();
  if (uncompress(raw.data(), &raw_len, idat.data(), idat.size()) != Z_OK) return Image{};
  img.px.assign(stride * static_cast<size_t>(img.h), 0);
  const int bpp = img.channels;
  for (int y = 0; y < img.h; ++y) {
    const uint8_t filter = raw[static_cast<size_t>(y) * (stride + 1)];
    const uint8_t* in = &raw[static_cast<size_t>(y) * (stride + 1) + 1];
    uint8_t* out = &img.px[static_cast<size_t>(y) * stride];
    const uint8_t* up = y > 0 ? out - stride : nullptr;
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<size_t>(bpp) ? out[x - static_cast<size_t>(bpp)] : 0;
      const int b = up ? up[x] : 0;
      const int c = (up && x >= static_cast<size_t>(bpp)) ? up[x - static_cast<size_t>(bpp)] : 0;
      int v = in[x];
      if (filter == 1) v += a;
      if (filter == 2) v += b;
      if (filter == 3) v += (a + b) / 2;
      if (filter == 4) {
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        v += (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      out[x] = static_cast<uint8_t>(v & 0xff);
    }
  }
  return img;
}

// Pixels of the ego colour within the central box (fraction `half` of the size each side).
int EgoPixelsNearCentre(const Image& img, double half) {
  int n = 0;
  for (int y = static_cast<int>(img.h * (0.5 - half)); y < static_cast<int>(img.h * (0.5 + half)); ++y) {
    for (int x = static_cast<int>(img.w * (0.5 - half)); x < static_cast<int>(img.w * (0.5 + half)); ++x) {
      const uint8_t* p = &img.px[(static_cast<size_t>(y) * static_cast<size_t>(img.w) + static_cast<size_t>(x)) *
                                 static_cast<size_t>(img.channels)];
      if (p[0] > 200 && p[1] < 80 && p[2] > 200) ++n;
    }
  }
  return n;
}

int DistinctColours(const Image& img) {
  std::vector<uint32_t> seen;
  for (size_t i = 0; i + 2 < img.px.size() && seen.size() < 64; i += static_cast<size_t>(img.channels) * 7) {
    const uint32_t c = (uint32_t(img.px[i]) << 16) | (uint32_t(img.px[i + 1]) << 8) | img.px[i + 2];
    if (std::find(seen.begin(), seen.end(), c) == seen.end()) seen.push_back(c);
  }
  return static_cast<int>(seen.size());
}

// A real 2 s run on the highway: the ego drives straight at 20 m/s behind
// SUMO's lead car; plan_overlay.csv holds a guiding line and a trajectory.
fs::path MakeRealRun() {
  const fs::path d = FreshDir("real");
  bridge::SessionConfig c;
  c.net_file = kNet;
  c.route_files = {kData + "/routes/highway_lead.rou.xml"};
  c.run_dir = d.string();
  bridge::Session s(c);
  bridge::EgoSpec e;
  e.route = {"hw0", "hw1"};
  e.center = Vec2(40, 0);
  e.speed_mps = 20;
  s.AddEgo(e);
  std::ofstream ov(d / "plan_overlay.csv");
  ov << "time_s,behavior,guide_points,trajectory_points\n";
  Vec2 p = e.center;
  for (int i = 0; i < 40; ++i) {
    p.x() += 20 * 0.05;
    s.SetEgoPose({p, 0.0, 20.0, 0.0});
    s.Step();
    s.LogEgo({0.0, "KEEP_LANE", 0.1, {}});
    ov << s.time_s() << ",KEEP_LANE," << p.x() << " 0;" << p.x() + 30 << " 0," << p.x() << " 0;" << p.x() + 15
       << " 0.5\n";
  }
  s.Close();
  return d;
}

TEST(ReplayView, FramesAreNamedBySimTimeInTimeOrder) {
  EXPECT_EQ(ReplayFrameName(12.35), "frame_000012.350s.png");
  EXPECT_EQ(ReplayFrameName(0.0), "frame_000000.000s.png");
  // Lexicographic order is time order (what a video tool globs).
  EXPECT_LT(ReplayFrameName(9.95), ReplayFrameName(10.0));
  EXPECT_LT(ReplayFrameName(99.95), ReplayFrameName(100.0));
}

TEST(ReplayView, ZoomShowsTheSpanAroundTheEgoAndNeverLessThanTheNetwork) {
  // A 2 km network seen 80 m across: 2000 / 80 = 25 x the whole-network view.
  EXPECT_DOUBLE_EQ(ReplayZoom(2000.0, 500.0, 80.0), 2500.0);
  EXPECT_DOUBLE_EQ(ReplayZoom(300.0, 900.0, 90.0), 1000.0);  // the larger side sets the first view
  // A network smaller than the span: the whole network (100 %), never further out.
  EXPECT_DOUBLE_EQ(ReplayZoom(50.0, 20.0, 80.0), 100.0);
  EXPECT_THROW(ReplayZoom(100.0, 100.0, 0.0), std::invalid_argument);
}

TEST(ReplayView, TheLabelShowsTheSimTime) {
  EXPECT_EQ(ReplayLabel("lane_follow", 12.345), "lane_follow  t = 12.35 s");
  EXPECT_EQ(ReplayLabel("", 3.0), "t = 3.00 s");  // SUMO's driver: no behavior recorded
}

TEST(ReplayPlay, RendersFramesShowingTheEgo) {
  const fs::path run = MakeRealRun();
  const RunRecording rec = LoadRunRecording(run.string());
  ASSERT_GE(rec.fcd.frames.size(), 40u);
  ASSERT_EQ(rec.overlay.size(), 40u);
  ReplayOptions o;
  o.screenshot_dir = (run / "frames").string();
  o.screenshot_every = 10;
  o.width_px = 640;
  o.height_px = 480;
  // The default view: 80 m around the ego, whatever the network's size.
  o.headless = true;  // private Xvfb: no display needed
  o.speed = 0;
  const ReplayResult r = Replay(rec, o);
  EXPECT_EQ(r.frames, static_cast<int>(rec.fcd.frames.size()));
  ASSERT_GE(r.screenshots.size(), 4u);
  // Named by sim time: frame k is the recording's k-th step.
  EXPECT_EQ(fs::path(r.screenshots[1]).filename().string(), ReplayFrameName(rec.fcd.frames[10].time_s));
  for (size_t i = 1; i < r.screenshots.size(); ++i) {  // frame 0: the view is not tracking yet
    SCOPED_TRACE(r.screenshots[i]);
    ASSERT_TRUE(fs::exists(r.screenshots[i]));
    EXPECT_GT(fs::file_size(r.screenshots[i]), 2000u);
    const Image img = ReadPng(r.screenshots[i]);
    ASSERT_EQ(img.w, 640);
    ASSERT_EQ(img.h, 480);
    EXPECT_GE(DistinctColours(img), 3);  // road, background, ego at least
    EXPECT_GT(EgoPixelsNearCentre(img, 0.1), 30) << "no magenta ego near the centre of the tracked view";
  }
}

}  // namespace
}  // namespace autonovi::experiments
