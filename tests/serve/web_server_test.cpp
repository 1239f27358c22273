// Specifies the server's answers to good and bad requests, and that a refused request writes nothing.
#include <gtest/gtest.h>

#include <fstream>

#include "fewgrasp/dataset/check.h"
#include "fewgrasp/dataset/dataset.h"
#include "serve_fixture.h"

// After the Eigen users: httplib.h brings in <resolv.h> and its macro `_res`.
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace fewgrasp::serve_test;

namespace {

struct Served {
  fs::path data, out;
  std::unique_ptr<RunningServer> server;
  std::unique_ptr<httplib::Client> client;
};

Served serve(const std::string& name) {
  Served s;
  s.data = freshFolder(name + "/data");
  s.out = freshFolder(name + "/out");
  writeTwoBoxRecording(s.data / "rec");
  s.server = std::make_unique<RunningServer>(std::vector<fs::path>{s.data}, s.out);
  s.client = std::make_unique<httplib::Client>("127.0.0.1", s.server->port());
  return s;
}

Json grasp(double x, double y) { return {{"x", x}, {"y", y}, {"angle", 90.0}, {"width", 30.0}}; }

Json demonstration(const std::string& name, Json o1, Json o2) {
  return {{"source", {{"root", 0}, {"path", "rec"}}},
          {"name", name},
          {"targets", {{{"object", "box_a"}, {"family", "box"}}, {{"object", "box_b"}, {"family", "box"}}}},
          {"shots", {{{"stem", "s00"}, {"o1", o1}, {"o2", o2}}, {{"stem", "s01"}, {"o1", o1}, {"o2", o2}}}}};
}

std::string errorOf(const httplib::Result& r) { return r ? Json::parse(r->body, nullptr, false).value("error", "") : "no answer"; }

}  // namespace

TEST(WebServer, ASavedDemonstrationIsADatasetThatCheckAccepts) {
  Served s = serve("save");
  const auto r = s.client->Post("/api/support", demonstration("boxes", grasp(40, 60), grasp(120, 60)).dump(), "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const fewgrasp::dataset::CheckReport report = fewgrasp::dataset::check(s.out / "boxes");
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems.front().format());
  EXPECT_EQ(report.examples, 2u);
  const auto d = fewgrasp::dataset::Dataset::open(s.out / "boxes");
  const auto support = d.tasks("test1").front().supportSet(2, d.camera());
  ASSERT_EQ(support.examples.size(), 2u);
  EXPECT_NEAR(support.examples[0].targets[1]->grasp.x, 120.0, 1e-6);
  EXPECT_EQ(cv::countNonZero(support.examples[0].targets[0]->mask), 40 * 60);  // box A's top, from depth
}

TEST(WebServer, BothGraspsOnOneObjectAreRefusedAndNothingIsWritten) {
  Served s = serve("same_object");
  const auto r = s.client->Post("/api/support", demonstration("one", grasp(30, 60), grasp(50, 60)).dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(errorOf(r).find("lie on one object"), std::string::npos) << errorOf(r);
  EXPECT_EQ(entriesBelow(s.out), 0u);
}

TEST(WebServer, AnOpeningWiderThanTheGripperFailsTheCheckAndLeavesNothing) {
  Served s = serve("too_wide");
  Json wide = grasp(120, 60);
  wide["width"] = 150.0;  // 150 px at 0.55 m = 0.41 m, over the 87.5 mm limit
  const auto r = s.client->Post("/api/support", demonstration("wide", grasp(40, 60), wide).dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(errorOf(r).find("dataset check found"), std::string::npos) << errorOf(r);
  EXPECT_NE(r->body.find("wide/test1/task_000/s00_label.yaml"), std::string::npos) << r->body;
  EXPECT_EQ(entriesBelow(s.out), 0u);
}

TEST(WebServer, ANonImageUploadGetsAClearMessageAndWritesNothing) {
  Served s = serve("upload_text");
  const auto r = s.client->Post("/api/upload?folder=mine&file=s00_rgb.png", "not an image at all", "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(errorOf(r).find("not a PNG or JPEG image"), std::string::npos) << errorOf(r);
  EXPECT_EQ(entriesBelow(s.out), 0u);
}

TEST(WebServer, AnUploadedImageLandsInTheOutputFolderOnly) {
  Served s = serve("upload_png");
  std::ifstream in(s.data / "rec" / "s00_rgb.png", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const auto r = s.client->Post("/api/upload?folder=mine&file=s00_rgb.png", bytes, "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_TRUE(fs::exists(s.out / "recordings" / "mine" / "s00_rgb.png"));
  const auto escape = s.client->Post("/api/upload?folder=..&file=s00_rgb.png", bytes, "application/octet-stream");
  ASSERT_TRUE(escape);
  EXPECT_EQ(escape->status, 400);
}

TEST(WebServer, ABodyOverTheLimitIsRefusedWithAMessage) {
  Served s = serve("huge");
  const auto r = s.client->Post("/api/upload?folder=mine&file=s00_rgb.png", std::string((1 << 20) + 1, 'x'), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(errorOf(r).find("over the limit"), std::string::npos) << r->body;
  EXPECT_EQ(entriesBelow(s.out), 0u);
}

TEST(WebServer, PathsOutsideTheDataFoldersAreRefused) {
  Served s = serve("outside");
  fs::create_directory_symlink("/etc", s.data / "etc_link");
  for (const std::string path : {"../", "..%2F..%2Fetc", "%2Fetc", "etc_link"}) {
    const auto r = s.client->Get(("/api/list?root=0&path=" + path).c_str());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << path << ": " << r->body;
    EXPECT_NE(errorOf(r).find("refused"), std::string::npos) << path << ": " << r->body;
  }
  const auto file = s.client->Get("/api/file?root=0&path=etc_link/passwd");
  ASSERT_TRUE(file);
  EXPECT_EQ(file->status, 400);
}

TEST(WebServer, AFolderListingShowsARecordingsFramesAndCamera) {
  Served s = serve("list");
  const auto r = s.client->Get("/api/list?root=0&path=rec");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  ASSERT_EQ(j["recording"]["frames"].size(), 2u);
  EXPECT_EQ(j["recording"]["frames"][0]["stem"], "s00");
  EXPECT_EQ(j["recording"]["camera"]["width"], 160);
}

TEST(WebServer, AProbeGivesTheDepthAndTheWidestOpeningThere) {
  Served s = serve("probe");
  const auto r = s.client->Get("/api/probe?root=0&path=rec&stem=s00&x=40&y=60");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const Json j = Json::parse(r->body);
  EXPECT_NEAR(j["depth_m"].get<double>(), 0.55, 1e-6);
  EXPECT_NEAR(j["max_width_px"].get<double>(), 0.085 * 200 / 0.55, 1e-6);
}

TEST(WebServer, ARequestThatIsNotJsonIsRefused) {
  Served s = serve("not_json");
  const auto r = s.client->Post("/api/support", "{ nope", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(errorOf(r).find("not a JSON object"), std::string::npos);
}
