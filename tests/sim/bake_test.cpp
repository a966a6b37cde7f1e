// Bake I/O: NPY and EXR files read back (NPY header parsed here, EXR through
// tinyexr) equal the fields; bake() writes every frame and a JSON sidecar;
// bad directories and parameters give clear errors and write nothing.
#include <gtest/gtest.h>
#include <tinyexr.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "marea/bake.hpp"
#include "marea/ocean.hpp"

namespace {

namespace fs = std::filesystem;

std::string out_dir(const std::string& name) {
  const fs::path p = fs::path(MAREA_TEST_OUTPUT_DIR) / name;
  fs::remove_all(p);
  return p.string();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A minimal NPY 1.0 reader, independent of src/sim/npy.cpp.
struct Npy {
  std::string dict;
  std::vector<size_t> shape;
  std::vector<float> data;
  size_t header_total = 0;
};
Npy read_npy(const std::string& path) {
  const std::string bytes = slurp(path);
  Npy r;
  EXPECT_GE(bytes.size(), 10u);
  if (bytes.size() < 10) return r;
  EXPECT_EQ(bytes.substr(0, 6), std::string("\x93NUMPY"));
  EXPECT_EQ(bytes[6], 1);
  EXPECT_EQ(bytes[7], 0);
  const size_t len =
      static_cast<unsigned char>(bytes[8]) | (static_cast<size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  r.header_total = 10 + len;
  r.dict = bytes.substr(10, len);
  const size_t open = r.dict.find("'shape': (") + 10, close = r.dict.find(')', open);
  std::stringstream dims(r.dict.substr(open, close - open));
  std::string tok;
  while (std::getline(dims, tok, ','))
    if (tok.find_first_not_of(' ') != std::string::npos) r.shape.push_back(std::stoul(tok));
  size_t count = 1;
  for (size_t d : r.shape) count *= d;
  EXPECT_EQ(bytes.size(), r.header_total + 4 * count);
  r.data.resize(count);
  if (bytes.size() == r.header_total + 4 * count) std::memcpy(r.data.data(), bytes.data() + r.header_total, 4 * count);
  return r;
}

// Channels of a float EXR by name, via tinyexr's channel-level API.
std::vector<std::pair<std::string, std::vector<float>>> read_exr(const std::string& path, int& w, int& h) {
  std::vector<std::pair<std::string, std::vector<float>>> out;
  EXRVersion version;
  EXPECT_EQ(ParseEXRVersionFromFile(&version, path.c_str()), TINYEXR_SUCCESS) << path;
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    ADD_FAILURE() << path << ": " << (err ? err : "?");
    if (err) FreeEXRErrorMessage(err);
    return out;
  }
  EXRImage image;
  InitEXRImage(&image);
  if (LoadEXRImageFromFile(&image, &header, path.c_str(), &err) != TINYEXR_SUCCESS) {
    ADD_FAILURE() << path << ": " << (err ? err : "?");
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);
    return out;
  }
  w = image.width;
  h = image.height;
  for (int c = 0; c < header.num_channels; ++c) {
    EXPECT_EQ(header.pixel_types[c], TINYEXR_PIXELTYPE_FLOAT);
    const auto* p = reinterpret_cast<const float*>(image.images[c]);
    out.emplace_back(header.channels[c].name,
                     std::vector<float>(p, p + static_cast<size_t>(w) * static_cast<size_t>(h)));
  }
  FreeEXRImage(&image);
  FreeEXRHeader(&header);
  return out;
}

const std::vector<float>* channel(const std::vector<std::pair<std::string, std::vector<float>>>& chans,
                                  const std::string& name) {
  for (const auto& [n, v] : chans)
    if (n == name) return &v;
  return nullptr;
}

TEST(BakeNpy, HeaderIsNpy10AndDataReadBackExactly) {
  const std::string dir = out_dir("bake_npy");
  fs::create_directories(dir);
  std::vector<float> data(2 * 3 * 5);
  for (size_t i = 0; i < data.size(); ++i) data[i] = 0.25f * static_cast<float>(i) - 3.0f;
  const size_t shape[] = {2, 3, 5};
  const std::string path = dir + "/a.npy";
  ASSERT_TRUE(marea::write_npy(path, data.data(), shape).ok());
  const Npy r = read_npy(path);
  EXPECT_EQ(r.header_total % 64, 0u) << "data must start on a 64-byte boundary";
  EXPECT_NE(r.dict.find("'descr': '<f4'"), std::string::npos) << r.dict;
  EXPECT_NE(r.dict.find("'fortran_order': False"), std::string::npos) << r.dict;
  EXPECT_EQ(r.dict.back(), '\n');
  EXPECT_EQ(r.shape, (std::vector<size_t>{2, 3, 5}));
  EXPECT_EQ(r.data, data);
  // 1-D shapes are written as a one-element tuple "(7,)".
  const size_t one[] = {7};
  ASSERT_TRUE(marea::write_npy(dir + "/b.npy", data.data(), one).ok());
  EXPECT_NE(read_npy(dir + "/b.npy").dict.find("(7,)"), std::string::npos);
  // Bad shapes and unwritable paths are errors with ids.
  const size_t zero[] = {0, 3};
  auto bad = marea::write_npy(dir + "/c.npy", data.data(), zero);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().id, "bake.bad_shape");
  // Missing parent directories are made; a parent that is a file is an error.
  ASSERT_TRUE(marea::write_npy(dir + "/new/sub/d.npy", data.data(), shape).ok());
  auto nowhere = marea::write_npy(dir + "/a.npy/d.npy", data.data(), shape);
  ASSERT_FALSE(nowhere.ok());
  EXPECT_EQ(nowhere.error().id, "output.bad_path");
  EXPECT_NE(nowhere.error().message.find("a.npy/d.npy"), std::string::npos) << nowhere.error().message;
}

TEST(BakeExr, MultiChannelFloatReadBackExactly) {
  const std::string dir = out_dir("bake_exr");
  fs::create_directories(dir);
  const int w = 24, h = 16;
  std::vector<float> r(w * h), g(w * h), b(w * h);
  for (int i = 0; i < w * h; ++i) {
    r[static_cast<size_t>(i)] = 1e-3f * static_cast<float>(i * i) - 7.0f;
    g[static_cast<size_t>(i)] = -0.5f * static_cast<float>(i);
    b[static_cast<size_t>(i)] = 3.14159f / static_cast<float>(i + 1);
  }
  // Given out of order on purpose: the writer sorts them.
  const marea::ExrChannel chans[] = {{"R", r.data()}, {"G", g.data()}, {"B", b.data()}};
  const std::string path = dir + "/rgb.exr";
  ASSERT_TRUE(marea::write_exr(path, w, h, chans).ok());
  int rw = 0, rh = 0;
  const auto back = read_exr(path, rw, rh);
  EXPECT_EQ(rw, w);
  EXPECT_EQ(rh, h);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].first, "B");
  ASSERT_TRUE(channel(back, "R") && channel(back, "G") && channel(back, "B"));
  EXPECT_EQ(*channel(back, "R"), r);
  EXPECT_EQ(*channel(back, "G"), g);
  EXPECT_EQ(*channel(back, "B"), b);
  // The deprecated RGBA loader that DCC-style code uses agrees too.
  float* rgba = nullptr;
  const char* err = nullptr;
  ASSERT_EQ(LoadEXR(&rgba, &rw, &rh, path.c_str(), &err), TINYEXR_SUCCESS);
  EXPECT_EQ(rgba[4 * 5 + 0], r[5]);
  EXPECT_EQ(rgba[4 * 5 + 1], g[5]);
  EXPECT_EQ(rgba[4 * 5 + 2], b[5]);
  std::free(rgba);
  auto bad = marea::write_exr(dir + "/x.exr", 0, h, chans);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().id, "bake.bad_shape");
}

marea::BakeDesc small_bake(const std::string& dir) {
  return marea::BakeDesc{
      .ocean = {.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100},
                .resolution = 32,
                .cascade_count = 1,
                .patch_sizes_m = {150.0},
                .seed = 3},
      .frames = 3,
      .dt_s = 0.25,
      .start_s = 2.0,
      .out_dir = dir};
}

TEST(Bake, WritesEveryFrameAndTheFilesEqualTheFields) {
  const std::string dir = out_dir("bake_run");
  const auto desc = small_bake(dir);
  std::vector<std::string> ids;
  const marea::Logger log{[&](const marea::LogMessage& m) { ids.emplace_back(m.id); }};
  auto summary = marea::bake(desc, log);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_EQ(summary->frames_written, 3);
  EXPECT_EQ(summary->files.size(), 3u * 8u + 1u);
  for (const auto& f : summary->files) EXPECT_TRUE(fs::exists(f)) << f;

  // Frame 2 equals a fresh ocean at t = start + 2 dt.
  auto ocean = marea::Ocean::create(desc.ocean);
  ASSERT_TRUE(ocean.ok());
  ocean->update(2.0 + 2 * 0.25);
  const auto& f = ocean->fields(0);
  const Npy h = read_npy(dir + "/height.c0.0002.npy");
  EXPECT_EQ(h.shape, (std::vector<size_t>{32, 32}));
  EXPECT_EQ(h.data, f.height);
  const Npy d = read_npy(dir + "/displacement.c0.0002.npy");
  ASSERT_EQ(d.shape, (std::vector<size_t>{32, 32, 3}));
  for (size_t i = 0; i < f.height.size(); i += 37) {
    EXPECT_EQ(d.data[3 * i], f.displacement_x[i]);
    EXPECT_EQ(d.data[3 * i + 1], f.height[i]);
    EXPECT_EQ(d.data[3 * i + 2], f.displacement_z[i]);
  }
  EXPECT_EQ(read_npy(dir + "/jacobian.c0.0002.npy").data, f.jacobian);
  int w = 0, hh = 0;
  const auto disp = read_exr(dir + "/displacement.c0.0002.exr", w, hh);
  ASSERT_TRUE(channel(disp, "R") && channel(disp, "G") && channel(disp, "B"));
  EXPECT_EQ(*channel(disp, "R"), f.displacement_x);
  EXPECT_EQ(*channel(disp, "G"), f.height);
  EXPECT_EQ(*channel(disp, "B"), f.displacement_z);
  const auto slope = read_exr(dir + "/slope.c0.0002.exr", w, hh);
  ASSERT_TRUE(channel(slope, "R") && channel(slope, "G"));
  EXPECT_EQ(*channel(slope, "R"), f.slope_x);
  EXPECT_EQ(*channel(slope, "G"), f.slope_z);
  const auto jac = read_exr(dir + "/jacobian.c0.0002.exr", w, hh);
  ASSERT_TRUE(channel(jac, "Y"));
  EXPECT_EQ(*channel(jac, "Y"), f.jacobian);

  // The sidecar names the parameters and both sea states.
  const std::string json = slurp(dir + "/bake.json");
  for (const char* key :
       {"\"wind_speed_mps\": 12", "\"type\": \"jonswap\"", "\"resolution\": 32", "\"frames\": 3", "\"sea_state\"",
        "\"peak_period_s\"", "\"mean_square_slope\"", "\"measured\"", "\"hs_per_frame_m\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << " missing in\n" << json;
  EXPECT_GT(summary->hs_measured_m, 0.0);
  EXPECT_GT(summary->sea_state.hs_m, 0.0);
  // The 150 m patch misses part of a 12 m/s sea's long waves, but the
  // measured Hs is in the same range as the spectrum's band-limited one.
  EXPECT_GT(summary->hs_measured_m, 0.2 * summary->sea_state.hs_m);
  EXPECT_LT(summary->hs_measured_m, 1.5 * summary->sea_state.hs_m);
}

TEST(Bake, BadDirectoryAndParametersAreClearErrorsAndWriteNothing) {
  const std::string base = out_dir("bake_bad");
  fs::create_directories(base);
  {
    std::ofstream(base + "/file") << "x";
    auto desc = small_bake(base + "/file/sub");  // a directory under a regular file
    auto r = marea::bake(desc);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().id, "bake.output_dir");
    EXPECT_NE(r.error().message.find("file/sub"), std::string::npos) << r.error().message;
  }
  auto expect_bad = [&](marea::BakeDesc d, const char* id) {
    d.out_dir = base + "/never";
    auto r = marea::bake(d);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().id, id) << r.error().message;
    EXPECT_FALSE(fs::exists(base + "/never")) << "nothing may be written on bad input";
  };
  auto d = small_bake("");
  d.frames = 0;
  expect_bad(d, "bake.bad_parameter");
  d = small_bake("");
  d.dt_s = std::numeric_limits<double>::quiet_NaN();
  expect_bad(d, "bake.bad_parameter");
  d = small_bake("");
  d.dt_s = -0.1;
  expect_bad(d, "bake.bad_parameter");
  d = small_bake("");
  d.ocean.resolution = 48;
  expect_bad(d, "ocean.bad_parameter");
  d = small_bake("");
  d.ocean.spectrum.fetch_km = -5;
  expect_bad(d, "spectrum.bad_parameter");
  d = small_bake("");
  d.write_exr = d.write_npy = false;
  expect_bad(d, "bake.bad_parameter");
}

}  // namespace
