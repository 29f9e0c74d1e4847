// The command-line tool as a user runs it: encode/decode round trips, --json fields, error
// messages that name the file, non-zero exits, and output files left untouched on failure.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "codec/stream_decoder.h"
#include "common/file_io.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_test_util.h"
#include "support/test_support.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: the release and the sanitizer trees may run the same
    // test at once.
    dir_ =
        fs::temp_directory_path() /
        ("sww-cli-" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) +
         "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `swingwrapper ARGS`, capturing stdout and stderr.
  CliRun run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = (sww::test::bin_dir() / "swingwrapper").string() + " " + args +
                                " >" + out.string() + " 2>" + err.string();
    CliRun r;
    const int status = std::system(command.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
  }

  std::string tmp(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::string asset(const std::string& name) {
  return (sww::test::assets_dir() / name).string();
}

TEST_F(Cli, SwingWrapperRoundTrip) {
  const std::string in = asset("torus_g1.obj");
  CliRun enc = run("encode " + in + " -o " + tmp("t.swg") + " --length 0.1");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  CliRun dec = run("decode " + tmp("t.swg") + " -o " + tmp("t.obj"));
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  EXPECT_TRUE(fs::exists(tmp("t.obj")));
  CliRun info = run("info " + tmp("t.swg") + " --decode");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("swingwrapper"), std::string::npos);
}

TEST_F(Cli, LosslessRoundTripOnTheBunny) {
  SWW_REQUIRE_MODEL(path, "glmark2-bunny.obj");
  CliRun enc = run("encode " + path.string() + " -o " + tmp("b.swg") + " --lossless --qbits 11");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  CliRun dec = run("decode " + tmp("b.swg") + " -o " + tmp("b.ply") + " --json");
  ASSERT_EQ(dec.exit_code, 0) << dec.err;
  const nlohmann::json j = nlohmann::json::parse(dec.out);
  EXPECT_EQ(j["triangles"].get<size_t>(), 69666u);
  EXPECT_EQ(j["mode"], "lossless");
}

TEST_F(Cli, JsonHasTheNamedFields) {
  const std::string in = asset("torus_g1.obj");
  CliRun enc = run("encode " + in + " -o " + tmp("t.swg") + " --length 0.1 --json");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const nlohmann::json e = nlohmann::json::parse(enc.out);
  for (const char* key : {"bytes", "triangles", "vertices", "length", "angle_bits", "labels",
                          "valence6_fraction", "bits_per_triangle", "timings"}) {
    EXPECT_TRUE(e.contains(key)) << key;
  }
  EXPECT_TRUE(e["bits_per_triangle"].contains("connectivity"));
  EXPECT_TRUE(e["bits_per_triangle"].contains("geometry"));
  EXPECT_TRUE(e["timings"].contains("encode_seconds"));
  EXPECT_TRUE(e["timings"].contains("load_seconds"));
  // The process's peak resident set: at least the 1 MB any run of the program takes.
  EXPECT_GT(e["memory"]["peak_rss_bytes"].get<int64_t>(), 1 << 20);
  EXPECT_EQ(e["bytes"].get<size_t>(), fs::file_size(tmp("t.swg")));
  CliRun info = run("info " + tmp("t.swg") + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json i = nlohmann::json::parse(info.out);
  EXPECT_EQ(i["mode"], "swingwrapper");
  EXPECT_EQ(i["triangles"], e["triangles"]);
  EXPECT_EQ(i["vertices"], e["vertices"]);
  EXPECT_TRUE(i.contains("bits_per_triangle"));
  CliRun lossless = run("encode " + in + " -o " + tmp("l.swg") + " --lossless --json");
  ASSERT_EQ(lossless.exit_code, 0) << lossless.err;
  const nlohmann::json l = nlohmann::json::parse(lossless.out);
  EXPECT_TRUE(l["bits_per_triangle"].contains("connectivity"));
  EXPECT_TRUE(l["bits_per_triangle"].contains("geometry"));
}

// --corners off keeps the paper's snap rule alone: a valid retiling, fewer vertices of valence 6.
TEST_F(Cli, CornerClosingCanBeTurnedOff) {
  const std::string in = asset("torus_g1.obj");
  double valence6[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    CliRun r = run("retile " + in + " -o " + tmp("t.obj") + " --triangles 2000 --json --corners " +
                   (on ? "on" : "off"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["close_corners"].get<bool>(), on == 1);
    valence6[on] = j["valence6_fraction"].get<double>();
  }
  EXPECT_GT(valence6[1], valence6[0] + 0.05);
  CliRun bad = run("retile " + in + " -o " + tmp("t.obj") + " --triangles 2000 --corners maybe");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--corners"), std::string::npos) << bad.err;
}

// --adapt-signal names the field's source in encode's and info's --json, and each file decodes.
TEST_F(Cli, AdaptSignalIsReported) {
  const std::string in = asset("torus_g2.obj");
  for (const char* signal : {"derived", "codes", "steps"}) {
    CliRun r = run("encode " + in + " -o " + tmp("a.swg") + " --size 1500 --json --adapt 1 " +
                   "--adapt-signal " + signal);
    ASSERT_EQ(r.exit_code, 0) << signal << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["adapt"]["signal"].get<std::string>(), signal);
    CliRun info = run("info " + tmp("a.swg") + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const nlohmann::json i = nlohmann::json::parse(info.out);
    EXPECT_EQ(i["adapt"]["signal"].get<std::string>(), signal);
    EXPECT_EQ(i["adapt"]["angles"].get<std::string>(), "fixed");
    CliRun d = run("decode " + tmp("a.swg") + " -o " + tmp("a.obj"));
    EXPECT_EQ(d.exit_code, 0) << signal << ": " << d.err;
  }
  // An unknown name, and the retired combined field.
  for (const char* signal : {"both", "combined"}) {
    CliRun bad = run("retile " + in + " -o " + tmp("a.obj") + " --triangles 900 --adapt 1 " +
                     "--adapt-signal " + signal);
    EXPECT_NE(bad.exit_code, 0) << signal;
    EXPECT_NE(bad.err.find("--adapt-signal"), std::string::npos) << bad.err;
  }
  // A file written with it (a committed fuzz seed) is refused, naming the signal.
  const std::string combined = (sww::test::assets_dir().parent_path() / "tests" / "fuzz_corpus" /
                                "fuzz_decode_swg" / "ellipsoid_L02_combined_matched.swg")
                                   .string();
  for (const std::string& command :
       {"info " + combined, "decode " + combined + " -o " + tmp("c.obj")}) {
    CliRun r = run(command);
    EXPECT_NE(r.exit_code, 0) << command;
    EXPECT_NE(r.err.find("sizing signal 'combined' (2) is no longer supported"), std::string::npos)
        << r.err;
  }
}

// A --largest search that finds no workable L stops at a bounded finest L (not at L / 1024,
// which took minutes here) and reports the last failure, in --json and on stderr.
TEST_F(Cli, LargestSearchThatFailsReportsItsLastFailure) {
  // A tetrahedron 1e-7 across before a unit one: no L down to the search's floor fits the first
  // component, so every trial fails and the search reports the last one.
  const std::string in = tmp("two.obj");
  std::ofstream(in) << "v 0 0 0\nv 1e-7 0 0\nv 0 1e-7 0\nv 0 0 1e-7\n"
                       "v 2 0 0\nv 3 0 0\nv 2 1 0\nv 2 0 1\n"
                       "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\nf 5 7 6\nf 5 6 8\nf 5 8 7\nf 6 7 8\n";
  CliRun r = run("retile " + in + " -o " + tmp("p.obj") + " --triangles 500 --largest --json");
  ASSERT_NE(r.exit_code, 0) << r.out;
  EXPECT_NE(r.err.find("no edge length down to"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("triangles) retiles the mesh: retiling stopped at step 0 (start)"),
            std::string::npos)
      << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& f = j["failure"];
  EXPECT_EQ(f["stage"].get<std::string>(), "start");
  EXPECT_NE(f["reason"].get<std::string>().find("L is too large"), std::string::npos);
  EXPECT_EQ(f["step"].get<int64_t>(), 0);
  EXPECT_NE(r.err.find(f["reason"].get<std::string>()), std::string::npos);
  EXPECT_TRUE(f.contains("thickness"));
  EXPECT_GT(f["edge_length"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("predicted_largest_length"));
  EXPECT_FALSE(fs::exists(tmp("p.obj")));
}

// A failure where the part is thinner than the circle: the report carries M's thickness there
// and the L, in --json and in the message.
TEST_F(Cli, FailureReportsTheThickness) {
  // A torus whose tube is 0.1 across (96 x 16 quads), retiled at L = 0.5.
  const std::string in = tmp("thin.obj");
  {
    std::ofstream obj(in);
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < 96; ++i) {
      for (int k = 0; k < 16; ++k) {
        const double u = 2 * pi * i / 96, v = 2 * pi * k / 16;
        obj << "v " << (1 + 0.05 * std::cos(v)) * std::cos(u) << " "
            << (1 + 0.05 * std::cos(v)) * std::sin(u) << " " << 0.05 * std::sin(v) << "\n";
      }
    }
    auto id = [](int i, int k) { return (i % 96) * 16 + (k % 16) + 1; };
    for (int i = 0; i < 96; ++i) {
      for (int k = 0; k < 16; ++k) {
        obj << "f " << id(i, k) << " " << id(i + 1, k) << " " << id(i + 1, k + 1) << "\n";
        obj << "f " << id(i, k) << " " << id(i + 1, k + 1) << " " << id(i, k + 1) << "\n";
      }
    }
  }
  CliRun r = run("retile " + in + " -o " + tmp("t.obj") + " --length 0.5 --json");
  ASSERT_NE(r.exit_code, 0) << r.out;
  const nlohmann::json f = nlohmann::json::parse(r.out)["failure"];
  EXPECT_NEAR(f["thickness"].get<double>(), 0.1, 0.01);
  EXPECT_DOUBLE_EQ(f["edge_length"].get<double>(), 0.5);
  EXPECT_NE(f["message"].get<std::string>().find(" thick here, L = 0.5"), std::string::npos);
  EXPECT_NE(r.err.find(" thick here, L = 0.5"), std::string::npos) << r.err;
}

// --largest reports the largest L it found beside the one the thickness map predicts.
TEST_F(Cli, LargestReportsThePredictedLength) {
  const std::string in = asset("torus_g1.obj");
  CliRun r = run("retile " + in + " -o " + tmp("l.obj") + " --triangles 1000 --largest --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const double found = j["length"].get<double>();
  const double predicted = j["predicted_largest_length"].get<double>();
  EXPECT_NEAR(predicted / found, 1.0, 0.25) << "predicted " << predicted << ", found " << found;
  CliRun text = run("retile " + in + " -o " + tmp("l.obj") + " --triangles 1000 --largest");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("largest L: "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" predicted from thickness and size"), std::string::npos) << text.out;
}

TEST_F(Cli, TargetSize) {
  SWW_REQUIRE_MODEL(path, "spot.obj");
  CliRun enc = run("encode " + path.string() + " -o " + tmp("s.swg") + " --size 1500 --json");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const nlohmann::json e = nlohmann::json::parse(enc.out);
  EXPECT_EQ(e["requested_bytes"].get<size_t>(), 1500u);
  EXPECT_TRUE(e.contains("trials"));
  if (e["within_tolerance"].get<bool>()) {
    EXPECT_NEAR(e["bytes"].get<double>(), 1500.0, 45.0);
  } else {
    EXPECT_FALSE(e["note"].get<std::string>().empty());
  }
}

// --mode: auto picks per part and says why; simplify and retile force one; the choice is in
// --json and the file's mode in info; --mode needs --size.
TEST_F(Cli, ModeIsChosenAndReported) {
  const std::string cad = asset("cad/plate_g22.obj");
  CliRun a = run("encode " + cad + " -o " + tmp("a.swg") + " --size 1400 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const nlohmann::json j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["encode_mode"], "auto");
  ASSERT_EQ(j["parts"].size(), 1u);
  const nlohmann::json& part = j["parts"][0];
  EXPECT_EQ(part["mode"], "simplify") << part.dump();
  EXPECT_TRUE(part["simplify"]["ok"].get<bool>());
  EXPECT_FALSE(part["reason"].get<std::string>().empty());
  EXPECT_EQ(j["bytes"].get<size_t>(), fs::file_size(tmp("a.swg")));
  EXPECT_LE(j["bytes"].get<double>(), 1400 * 1.03);
  CliRun info = run("info " + tmp("a.swg") + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["mode"], "lossless");
  // The simplification's file has the compact grid (format version 4); --lossless keeps doubles.
  EXPECT_EQ(nlohmann::json::parse(info.out)["grid"], "float") << info.out;
  EXPECT_EQ(nlohmann::json::parse(info.out)["version"], 4) << info.out;
  CliRun l = run("encode " + cad + " -o " + tmp("l.swg") + " --lossless");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  CliRun linfo = run("info " + tmp("l.swg") + " --json");
  ASSERT_EQ(linfo.exit_code, 0) << linfo.err;
  EXPECT_EQ(nlohmann::json::parse(linfo.out)["grid"], "double") << linfo.out;
  // Forced modes.
  CliRun s = run("encode " + cad + " -o " + tmp("s.swg") + " --size 1400 --mode simplify");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(read_text(tmp("s.swg")), read_text(tmp("a.swg")));
  const std::string torus = asset("torus_g1.obj");
  CliRun r = run("encode " + torus + " -o " + tmp("r.swg") + " --size 900 --mode retile --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["mode"], "swingwrapper");
  CliRun refused = run("encode " + torus + " -o " + tmp("x.swg") + " --length 0.1 --mode simplify");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("--mode requires --size"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(tmp("x.swg")));
}

// --lift: fitted by default, off, or a given strength; info reports it; bad values are named.
TEST_F(Cli, LiftStrength) {
  const std::string in = asset("torus_g1.obj");
  const std::pair<const char*, double> cases[] = {{"off", 0.0}, {"0.25", 0.25}, {"auto", -1}};
  for (const auto& [value, expected] : cases) {
    CliRun enc =
        run("encode " + in + " -o " + tmp("t.swg") + " --length 0.1 --json --lift " + value);
    ASSERT_EQ(enc.exit_code, 0) << enc.err;
    const double lift = nlohmann::json::parse(enc.out)["lift"].get<double>();
    if (expected >= 0) {
      EXPECT_EQ(lift, expected) << value;
    } else {
      EXPECT_GT(lift, 0.05) << "a torus is curved everywhere: the fitted lift is not zero";
      EXPECT_LT(lift, 0.6);
    }
    CliRun info = run("info " + tmp("t.swg") + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    EXPECT_EQ(nlohmann::json::parse(info.out)["lift"].get<double>(), lift);
  }
  CliRun bad = run("encode " + in + " -o " + tmp("t.swg") + " --length 0.1 --lift 1.5");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--lift"), std::string::npos) << bad.err;
}

// --sharpen: the encoder flags it on a part with creases, info names its threshold and passes,
// decode --sharpen off gives the unsharpened mesh.
TEST_F(Cli, SharpeningIsReportedAndCanBeTurnedOff) {
  CliRun enc = run("encode " + asset("cad/chamfered_box.obj") + " -o " + tmp("t.swg") +
                   " --length 0.3 --json");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  ASSERT_TRUE(nlohmann::json::parse(enc.out)["sharpen"]["applied"].get<bool>()) << enc.out;
  CliRun info = run("info " + tmp("t.swg") + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const nlohmann::json i = nlohmann::json::parse(info.out);
  EXPECT_GT(i["sharpen_degrees"].get<double>(), 5.0);
  EXPECT_LT(i["sharpen_degrees"].get<double>(), 60.0);
  EXPECT_FALSE(i["sharpen_passes"].get<std::string>().empty());
  CliRun text = run("info " + tmp("t.swg"));
  EXPECT_NE(text.out.find("sharpen_passes"), std::string::npos) << text.out;
  CliRun on = run("decode " + tmp("t.swg") + " -o " + tmp("on.obj") + " --json");
  CliRun off = run("decode " + tmp("t.swg") + " -o " + tmp("off.obj") + " --sharpen off --json");
  ASSERT_EQ(on.exit_code, 0) << on.err;
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_GT(nlohmann::json::parse(on.out)["triangles"].get<size_t>(),
            nlohmann::json::parse(off.out)["triangles"].get<size_t>())
      << "the sharpener cuts faces";
}

// Progress goes to a terminal only: with stderr redirected to a file there is none, and the
// trials' file is the same on one thread or two.
TEST_F(Cli, TargetSizeQuietOffATerminalAndSameOnAnyThreads) {
  SWW_REQUIRE_MODEL(path, "spot.obj");
  CliRun one =
      run("encode " + path.string() + " -o " + tmp("one.swg") + " --size 1500 --threads 1");
  CliRun two =
      run("encode " + path.string() + " -o " + tmp("two.swg") + " --size 1500 --threads 2");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.err.find("trial"), std::string::npos) << one.err;
  EXPECT_EQ(one.err.find("retiling"), std::string::npos) << one.err;
  EXPECT_EQ(read_text(tmp("one.swg")), read_text(tmp("two.swg")));
}

// On a terminal (util-linux script(1) gives one): the trials as they end; with --json nothing
// but the JSON object, on stdout and stderr together.
TEST_F(Cli, TargetSizeProgressOnATerminal) {
  SWW_REQUIRE_MODEL(path, "spot.obj");
  if (std::system("script --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  auto on_terminal = [&](const std::string& args) {
    const fs::path typescript = fs::path(tmp("typescript.txt"));
    const std::string command = "script -qec \"" +
                                (sww::test::bin_dir() / "swingwrapper").string() + " " + args +
                                "\" /dev/null > " + typescript.string() + " 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::string text = read_text(typescript);
    text.erase(std::remove(text.begin(), text.end(), '\r'), text.end());
    return text;
  };
  const std::string shown =
      on_terminal("encode " + path.string() + " -o " + tmp("t.swg") + " --size 1500");
  EXPECT_NE(shown.find("trial 1: L = "), std::string::npos) << shown;
  EXPECT_NE(shown.find(" B ("), std::string::npos) << shown;
  const std::string json =
      on_terminal("encode " + path.string() + " -o " + tmp("t.swg") + " --size 1500 --json");
  EXPECT_EQ(json.find("trial 1"), std::string::npos) << json;
  EXPECT_TRUE(nlohmann::json::accept(json)) << json;
}

void expect_error_naming(const CliRun& r, const std::string& file) {
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("swingwrapper: error: " + file), std::string::npos) << r.err;
}

// decode -o .glb / .gltf: a binary glTF and a JSON glTF with its buffer embedded, both holding
// the decoded triangles; retile writes glTF too.
TEST_F(Cli, DecodeWritesGltf) {
  CliRun enc = run("encode " + asset("torus_g1.obj") + " -o " + tmp("t.swg") + " --length 0.1");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string out = tmp(std::string("t") + ext);
    CliRun dec = run("decode " + tmp("t.swg") + " -o " + out + " --json");
    ASSERT_EQ(dec.exit_code, 0) << dec.err;
    const size_t triangles = nlohmann::json::parse(dec.out)["triangles"].get<size_t>();
    const std::string bytes = read_text(out);
    nlohmann::json gltf;
    if (std::string(ext) == ".glb") {
      ASSERT_GT(bytes.size(), 20u);
      EXPECT_EQ(bytes.substr(0, 4), "glTF");
      uint32_t json_length = 0;
      std::memcpy(&json_length, bytes.data() + 12, 4);
      ASSERT_LE(20u + json_length, bytes.size());
      gltf = nlohmann::json::parse(bytes.substr(20, json_length));
    } else {
      gltf = nlohmann::json::parse(bytes);
      EXPECT_EQ(gltf["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u);
    }
    EXPECT_EQ(gltf["asset"]["version"], "2.0");
    EXPECT_EQ(gltf["asset"]["generator"], "SwingWrapper");
    const int indices = gltf["meshes"][0]["primitives"][0]["indices"].get<int>();
    EXPECT_EQ(gltf["accessors"][indices]["count"].get<size_t>(), 3 * triangles) << ext;
  }
  CliRun retiled =
      run("retile " + asset("torus_g1.obj") + " -o " + tmp("r.gltf") + " --triangles 2000");
  ASSERT_EQ(retiled.exit_code, 0) << retiled.err;
  EXPECT_TRUE(fs::exists(tmp("r.gltf")));
  // The files read back as input.
  CliRun again = run("encode " + tmp("t.glb") + " -o " + tmp("again.swg") + " --lossless");
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

TEST_F(Cli, FailedGltfWriteLeavesNoFile) {
  CliRun enc = run("encode " + asset("torus_g1.obj") + " -o " + tmp("t.swg") + " --length 0.1");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  for (const char* ext : {".glb", ".gltf"}) {
    const std::string out = tmp(std::string("missing/t") + ext);
    expect_error_naming(run("decode " + tmp("t.swg") + " -o " + out), out);
    EXPECT_FALSE(fs::exists(out));
  }
  EXPECT_FALSE(fs::exists(tmp("missing")));
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 3u);  // t.swg, stdout.txt, stderr.txt
}

TEST_F(Cli, HelpExitsZero) {
  for (const char* cmd : {"encode", "decode", "info", "compare"}) {
    CliRun r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--json"), std::string::npos) << cmd;
  }
}

TEST_F(Cli, MissingInput) {
  const std::string missing = tmp("nothing.obj");
  expect_error_naming(run("encode " + missing + " -o " + tmp("x.swg") + " --lossless"), missing);
  const std::string missing_swg = tmp("nothing.swg");
  expect_error_naming(run("decode " + missing_swg + " -o " + tmp("x.obj")), missing_swg);
  expect_error_naming(run("info " + missing_swg), missing_swg);
  EXPECT_FALSE(fs::exists(tmp("x.swg")));
  EXPECT_FALSE(fs::exists(tmp("x.obj")));
}

TEST_F(Cli, NonManifoldInput) {
  const std::string broken = asset("broken/nonmanifold_edge.obj");
  expect_error_naming(run("encode " + broken + " -o " + tmp("x.swg") + " --lossless"), broken);
  expect_error_naming(run("encode " + broken + " -o " + tmp("x.swg") + " --length 0.1"), broken);
  EXPECT_FALSE(fs::exists(tmp("x.swg")));
}

TEST_F(Cli, TruncatedSwg) {
  CliRun enc = run("encode " + asset("torus_g1.obj") + " -o " + tmp("t.swg") + " --length 0.1");
  ASSERT_EQ(enc.exit_code, 0) << enc.err;
  const std::string bytes = read_text(tmp("t.swg"));
  for (size_t keep : {size_t{5}, size_t{20}, bytes.size() / 2, bytes.size() - 1}) {
    const std::string cut = tmp("cut.swg");
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    expect_error_naming(run("decode " + cut + " -o " + tmp("c.obj")), cut);
    expect_error_naming(run("info " + cut), cut);
    EXPECT_FALSE(fs::exists(tmp("c.obj")));
  }
}

TEST_F(Cli, ExistingOutputIsLeftUntouched) {
  const std::string keep = tmp("keep.swg"), keep_obj = tmp("keep.obj");
  std::ofstream(keep, std::ios::binary) << "previous contents";
  std::ofstream(keep_obj, std::ios::binary) << "previous mesh";
  const std::string broken = asset("broken/nonmanifold_edge.obj");
  EXPECT_NE(run("encode " + broken + " -o " + keep + " --lossless").exit_code, 0);
  EXPECT_EQ(read_text(keep), "previous contents");
  // A size no retiling can reach fails without writing.
  EXPECT_NE(run("encode " + broken + " -o " + keep + " --size 10").exit_code, 0);
  EXPECT_EQ(read_text(keep), "previous contents");
  // A damaged .swg leaves the decode target alone.
  const std::string bad = tmp("bad.swg");
  std::ofstream(bad, std::ios::binary) << "SWG\x1a not really";
  EXPECT_NE(run("decode " + bad + " -o " + keep_obj).exit_code, 0);
  EXPECT_EQ(read_text(keep_obj), "previous mesh");
  // No temporary files left beside the outputs.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 5u);  // keep.swg, keep.obj, bad.swg, stdout.txt, stderr.txt
}

// A textured UV sphere as exporters write it (a UV seam and a vertex per pole column) is welded
// into one closed surface and retiles at 2,000 bytes; --no-weld keeps the open sheet (which the
// retiler cannot wrap). --lossless keeps the file's vertices unless given --weld.
TEST_F(Cli, SeamedSphereIsWeldedAndRetiles) {
  const std::string in = tmp("sphere.obj");
  ASSERT_TRUE(sww::save_mesh(in, sww::test::seamed_uv_sphere(32, 64)).is_ok());
  CliRun sized = run("encode " + in + " -o " + tmp("a.swg") + " --size 2000 --json");
  ASSERT_EQ(sized.exit_code, 0) << sized.err;
  const nlohmann::json a = nlohmann::json::parse(sized.out);
  ASSERT_TRUE(a.contains("load_notes")) << sized.out;
  EXPECT_EQ(a["load_notes"][0], "welded 157 seam vertices");
  CliRun retiled = run("encode " + in + " -o " + tmp("r.swg") + " --size 2000 --mode retile");
  ASSERT_EQ(retiled.exit_code, 0) << retiled.err;
  EXPECT_NE(retiled.err.find("warning: " + in + ": welded 157 seam vertices"), std::string::npos)
      << retiled.err;
  CliRun unwelded =
      run("encode " + in + " -o " + tmp("u.swg") + " --size 2000 --mode simplify --no-weld --json");
  ASSERT_EQ(unwelded.exit_code, 0) << unwelded.err;
  EXPECT_EQ(nlohmann::json::parse(unwelded.out)["load_notes"][0],
            "159 vertices share the position of another vertex; kept as separate vertices");
  CliRun lossless = run("encode " + in + " -o " + tmp("l.swg") + " --lossless --json");
  ASSERT_EQ(lossless.exit_code, 0) << lossless.err;
  EXPECT_EQ(nlohmann::json::parse(lossless.out)["vertices"].get<size_t>(), 33u * 65u - 2u);
  CliRun lossless_welded =
      run("encode " + in + " -o " + tmp("w.swg") + " --lossless --weld --json");
  ASSERT_EQ(lossless_welded.exit_code, 0) << lossless_welded.err;
  EXPECT_EQ(nlohmann::json::parse(lossless_welded.out)["vertices"].get<size_t>(), 31u * 64u + 2u);
  EXPECT_NE(run("encode " + in + " -o " + tmp("x.swg") + " --weld --no-weld --lossless").exit_code,
            0);
}

// The needle (a quad 1 wide and 100,000 long) at 2,000 B: a file in every mode, the whole mesh
// at 16 bits (fewer would flatten it), decoded with both faces of positive area; --lossless
// raises its bits to 16 and says so, and refuses --qbits 12. One triangle and a cube: the
// whole mesh in every mode. A retiling at a given L stops at --max-triangles with the report.
TEST_F(Cli, NeedleAndTinyInputsAtALargeBudget) {
  sww::IndexedMesh needle;
  needle.positions = {{0, 0, 0}, {1, 0, 0}, {1, 100000, 0}, {0, 100000, 0}};
  needle.triangles = {{0, 1, 2}, {0, 2, 3}};
  sww::IndexedMesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  const std::string in = tmp("needle.obj"), one = tmp("one.obj");
  ASSERT_TRUE(sww::save_mesh(in, needle).is_ok());
  ASSERT_TRUE(sww::save_mesh(one, triangle).is_ok());
  for (const char* mode : {"auto", "retile", "simplify"}) {
    SCOPED_TRACE(mode);
    for (const std::string& input : {in, one}) {
      CliRun r = run("encode " + input + " -o " + tmp("n.swg") + " --size 2000 --mode " + mode);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_NE(r.out.find("the whole mesh fits losslessly at "), std::string::npos) << r.out;
    }
    sww::Result<sww::IndexedMesh> decoded = sww::decode_swg(*sww::read_file(tmp("n.swg")));
    ASSERT_TRUE(decoded.is_ok());
    EXPECT_EQ(decoded->num_triangles(), 1u);
  }
  CliRun lossless = run("encode " + in + " -o " + tmp("l.swg") + " --lossless --json");
  ASSERT_EQ(lossless.exit_code, 0) << lossless.err;
  EXPECT_EQ(nlohmann::json::parse(lossless.out)["quantization_bits"].get<int>(), 16);
  sww::Result<sww::IndexedMesh> flat = sww::decode_swg(*sww::read_file(tmp("l.swg")));
  ASSERT_TRUE(flat.is_ok());
  for (const sww::Triangle& t : flat->triangles) {
    EXPECT_GT(glm::length(glm::cross(flat->positions[t[1]] - flat->positions[t[0]],
                                     flat->positions[t[2]] - flat->positions[t[0]])),
              1e5);
  }
  CliRun refused = run("encode " + in + " -o " + tmp("q.swg") + " --lossless --qbits 12");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.err.find("16 bits keep every face"), std::string::npos) << refused.err;
  const std::string ball = tmp("ball.obj");
  ASSERT_TRUE(sww::save_mesh(ball, sww::test::seamed_uv_sphere(8, 16)).is_ok());
  CliRun ceiling =
      run("retile " + ball + " -o " + tmp("c.obj") + " --length 0.02 --max-triangles 3000");
  EXPECT_NE(ceiling.exit_code, 0);
  EXPECT_NE(ceiling.err.find("(ceiling): M' passed 3000 triangles"), std::string::npos)
      << ceiling.err;
}

}  // namespace
