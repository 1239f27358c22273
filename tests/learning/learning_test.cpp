// Torch utilities shared by the learned policies: input tensors, checkpoints, loss curves.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <torch/serialize.h>

#include "fewgrasp/core/error.h"
#include "fewgrasp/learning/checkpoint.h"
#include "fewgrasp/learning/lr_schedule.h"
#include "fewgrasp/learning/loss_curve.h"
#include "fewgrasp/learning/tensor.h"
#include "fewgrasp/learning/training_guard.h"
#include "fewgrasp/learning/weight_average.h"

namespace fs = std::filesystem;
using namespace fewgrasp;
using namespace fewgrasp::learning;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(FEWGRASP_BINARY_DIR) / "test_scratch" / "learning";
  fs::create_directories(dir);
  return dir / name;
}

RgbdImage tinyImage() {
  RgbdImage im;
  im.rgb = cv::Mat(2, 3, CV_8UC3, cv::Scalar(0, 0, 0));
  im.rgb.at<cv::Vec3b>(1, 2) = cv::Vec3b(255, 51, 0);
  im.depth = cv::Mat(2, 3, CV_32FC1, cv::Scalar(0.7f));
  im.depth.at<float>(0, 1) = 0.35f;
  PinholeIntrinsics k{100, 100, 1.5, 1, 3, 2};
  im.camera = CameraModel(k, Eigen::Isometry3d::Identity());
  return im;
}

std::string expectThrowMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected InputError";
  return "";
}

}  // namespace

TEST(ImageToTensor, ScalesRgbBy255AndDepthMillimetresBy700InRgbdOrder) {
  const torch::Tensor t = imageToTensor(tinyImage(), InputChannels::Rgbd);
  ASSERT_EQ(t.sizes(), (std::vector<int64_t>{4, 2, 3}));
  EXPECT_FLOAT_EQ(t[0][1][2].item<float>(), 1.0f);
  EXPECT_FLOAT_EQ(t[1][1][2].item<float>(), 0.2f);
  EXPECT_FLOAT_EQ(t[2][1][2].item<float>(), 0.0f);
  EXPECT_NEAR(t[3][0][0].item<float>(), 1.0f, 1e-6);   // 700 mm
  EXPECT_NEAR(t[3][0][1].item<float>(), 0.5f, 1e-6);   // 350 mm
  EXPECT_EQ(imageToTensor(tinyImage(), InputChannels::Rgb).size(0), 3);
}

TEST(ImageToTensor, RejectsUnknownChannelNames) {
  EXPECT_THAT(expectThrowMessage([] { parseInputChannels("bgr"); }), HasSubstr("'bgr'"));
}

TEST(Checkpoint, RoundTripKeepsTensorsNamesAndMetadata) {
  Checkpoint c;
  c.metadata = {{"backbone", "compact"}, {"config", "a: 1\nb: [2, 3]\n"}};
  c.tensors = {{"head.conv1.weight", torch::arange(6, torch::kFloat32).reshape({2, 3})},
               {"b.conv1.bias", torch::tensor({-1.5f})}};
  const fs::path file = scratch("round_trip.pt");
  saveCheckpoint(file, c);
  const Checkpoint r = loadCheckpoint(file);
  EXPECT_EQ(r.metadata, c.metadata);
  ASSERT_EQ(r.tensors.size(), 2u);
  EXPECT_EQ(r.tensors[0].first, "head.conv1.weight");
  EXPECT_TRUE(torch::equal(r.tensors[0].second, c.tensors[0].second));
  EXPECT_TRUE(torch::equal(r.tensor("b.conv1.bias"), c.tensors[1].second));
  for (const auto& e : fs::directory_iterator(file.parent_path()))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(".tmp"))) << "temporary file left behind";
}

TEST(Checkpoint, MetadataMismatchNamesFileKeyAndBothValues) {
  Checkpoint c;
  c.metadata = {{"backbone", "compact"}};
  const std::string msg = expectThrowMessage(
      [&] { requireMetadata(c, "model.pt", {{"backbone", "resnet50_40"}, {"input", "rgbd"}}); });
  EXPECT_THAT(msg, HasSubstr("model.pt"));
  EXPECT_THAT(msg, HasSubstr("backbone = 'compact'"));
  EXPECT_THAT(msg, HasSubstr("'resnet50_40'"));
  EXPECT_THAT(msg, HasSubstr("no 'input'"));
}

TEST(Checkpoint, ShapeMismatchNamesTensorAndShapes) {
  Checkpoint c;
  c.tensors = {{"w", torch::zeros({3, 4})}};
  NamedTensors into = {{"w", torch::zeros({3, 5})}};
  const std::string msg = expectThrowMessage([&] { copyTensorsInto(c, "m.pt", into); });
  EXPECT_THAT(msg, HasSubstr("'w'"));
  EXPECT_THAT(msg, HasSubstr("[3, 4]"));
  EXPECT_THAT(msg, HasSubstr("[3, 5]"));
}

TEST(Checkpoint, MissingAndUnexpectedTensorsAreListed) {
  Checkpoint c;
  c.tensors = {{"a", torch::zeros({1})}, {"adam.m.0", torch::zeros({1})}, {"extra", torch::zeros({1})}};
  NamedTensors into = {{"a", torch::ones({1})}, {"b", torch::ones({1})}};
  const std::string msg = expectThrowMessage([&] { copyTensorsInto(c, "m.pt", into, {"adam."}); });
  EXPECT_THAT(msg, HasSubstr("missing tensors: b"));
  EXPECT_THAT(msg, HasSubstr("unexpected tensors: extra"));
}

TEST(Checkpoint, CopyWritesValuesInPlace) {
  Checkpoint c;
  c.tensors = {{"a", torch::full({2}, 3.0f)}};
  torch::Tensor target = torch::zeros({2});
  NamedTensors into = {{"a", target}};
  copyTensorsInto(c, "m.pt", into);
  EXPECT_TRUE(torch::equal(target, torch::full({2}, 3.0f)));
}

TEST(Checkpoint, NonCheckpointFileIsAnInputErrorNamingTheFile) {
  const fs::path file = scratch("not_a_checkpoint.pt");
  { std::ofstream(file) << "hello"; }
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }), HasSubstr(file.string()));
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(scratch("absent.pt")); }), HasSubstr("does not exist"));
}

namespace {
std::string bytesOf(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeBytes(const fs::path& f, const std::string& b) { std::ofstream(f, std::ios::binary) << b; }
}  // namespace

// A flipped bit in the tensor data once loaded silently; the checksum catches it.
TEST(Checkpoint, FlippedBitInTensorDataIsRefusedNamingTheFile) {
  Checkpoint c;
  c.metadata = {{"backbone", "compact"}};
  c.tensors = {{"w", torch::full({64}, 1234.5f)}};
  const fs::path file = scratch("bit_flip.pt");
  saveCheckpoint(file, c);
  EXPECT_TRUE(hasContentChecksum(file));
  std::string bytes = bytesOf(file);
  const float v = 1234.5f;
  const std::string pattern(reinterpret_cast<const char*>(&v), sizeof v);
  const auto at = bytes.find(pattern + pattern);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 4 * 10] ^= 0x01;  // the lowest mantissa bit of element 10: still finite
  writeBytes(file, bytes);
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }),
              AllOf(HasSubstr(file.string()), HasSubstr("does not match its checksum"), HasSubstr("damaged")));
}

TEST(Checkpoint, NonFiniteWeightsAreRefusedNamingFileAndTensor) {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    Checkpoint c;
    torch::Tensor w = torch::zeros({3, 3});
    w[1][2] = bad;
    c.tensors = {{"ok", torch::ones({2})}, {"head.weight", w}};
    const fs::path file = scratch("non_finite.pt");
    saveCheckpoint(file, c);
    EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }),
                AllOf(HasSubstr(file.string()), HasSubstr("tensor 'head.weight' holds 1 NaN or infinite value of 9")));
  }
}

// Files written before the checksum (the shipped models among them) still load; their weights
// are still checked for NaN and infinity.
TEST(Checkpoint, LegacyFileWithoutChecksumLoadsAndIsStillCheckedForNan) {
  auto writeLegacy = [](const fs::path& file, const torch::Tensor& w) {
    torch::serialize::OutputArchive a;
    a.write("fewgrasp_checkpoint", c10::IValue(std::int64_t(1)));
    a.write("t0", w);
    c10::List<std::string> names({"w"}), keys({"backbone"}), values({"compact"});
    a.write("tensor_names", c10::IValue(names));
    a.write("meta_keys", c10::IValue(keys));
    a.write("meta_values", c10::IValue(values));
    a.save_to(file.string());
  };
  const fs::path file = scratch("legacy.pt");
  writeLegacy(file, torch::ones({4}));
  EXPECT_FALSE(hasContentChecksum(file));
  EXPECT_EQ(loadCheckpoint(file).meta("backbone"), "compact");
  writeLegacy(file, torch::full({4}, std::numeric_limits<float>::quiet_NaN()));
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }), HasSubstr("NaN or infinite"));
  for (const char* shipped : {"plugins/policy/igml/models/igml_p.pt", "plugins/policy/igml/models/igml_pn.pt",
                              "plugins/policy/grconvnet/models/grconvnet.pt"})
    EXPECT_NO_THROW(loadCheckpoint(fs::path(FEWGRASP_SOURCE_DIR) / shipped)) << shipped;
}

// A readable archive with the magic entry but damaged contents failed inside torch with a
// message that did not name the file.
TEST(Checkpoint, DamagedEntriesAreAnInputErrorNamingTheFile) {
  const fs::path file = scratch("no_names.pt");
  {
    torch::serialize::OutputArchive a;
    a.write("fewgrasp_checkpoint", c10::IValue(std::int64_t(1)));
    a.save_to(file.string());
  }
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }), AllOf(HasSubstr(file.string()), HasSubstr("damaged checkpoint")));
  {
    torch::serialize::OutputArchive a;
    a.write("fewgrasp_checkpoint", c10::IValue(std::int64_t(1)));
    a.write("tensor_names", c10::IValue(std::int64_t(3)));  // not a list
    a.write("meta_keys", c10::IValue(c10::List<std::string>()));
    a.write("meta_values", c10::IValue(c10::List<std::string>()));
    a.save_to(file.string());
  }
  EXPECT_THAT(expectThrowMessage([&] { loadCheckpoint(file); }), AllOf(HasSubstr(file.string()), HasSubstr("damaged checkpoint")));
}

TEST(TrainingGuard, NonFiniteLossOrGradientStopsNamingStepAndLastCheckpoint) {
  EXPECT_NO_THROW(requireFiniteLoss(0.5, "the meta loss", 3, "out/last.pt", 2));
  try {
    requireFiniteLoss(std::nan(""), "the meta loss", 17, "out/last.pt", 15);
    FAIL() << "expected TrainingDiverged";
  } catch (const TrainingDiverged& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("training diverged at step 17: the meta loss is nan"),
                                HasSubstr("Last finite checkpoint: out/last.pt (step 15)")));
  }
  std::vector<torch::Tensor> grads = {torch::ones({2}), torch::Tensor(), torch::full({2}, INFINITY)};
  try {
    requireFiniteGradients(grads, 4, {}, 0);
    FAIL() << "expected TrainingDiverged";
  } catch (const TrainingDiverged& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("at step 4: the gradient of parameter 2"), HasSubstr("No checkpoint was written")));
  }
}

TEST(TrainingGuard, ResumeWithAChangedSettingNamesItUnlessAllowed) {
  plugin::Params p({{"meta_lr", 0.0015}, {"steps", std::int64_t(100)}, {"progress_seconds", std::int64_t(10)}});
  Checkpoint c;
  c.metadata = settingsMetadata(p, 1, {"progress_seconds"});
  EXPECT_EQ(c.metadata.count("setting.progress_seconds"), 0u);
  EXPECT_NO_THROW(requireUnchangedSettings(c, "out/last.pt", settingsMetadata(p, 1, {"progress_seconds"}), false));
  p.set("meta_lr", 0.5);
  p.set("progress_seconds", std::int64_t(1));  // ignored: changes only the log
  const auto now = settingsMetadata(p, 2, {"progress_seconds"});
  EXPECT_THAT(expectThrowMessage([&] { requireUnchangedSettings(c, "out/last.pt", now, false); }),
              AllOf(HasSubstr("out/last.pt: resuming would change training settings"),
                    HasSubstr("setting.meta_lr = 0.5, last.pt has 0.0015"), HasSubstr("setting.seed = 2, last.pt has 1"),
                    HasSubstr("--allow-changes"), ::testing::Not(HasSubstr("progress_seconds"))));
  EXPECT_NO_THROW(requireUnchangedSettings(c, "out/last.pt", now, true));
  // An older checkpoint without recorded settings is not compared.
  EXPECT_NO_THROW(requireUnchangedSettings(Checkpoint{}, "out/last.pt", now, false));
}

TEST(LossCurve, CsvRoundTripKeepsUnmeasuredValuesEmpty) {
  LossCurve curve({"meta", "val"});
  curve.add(10, {0.5, std::numeric_limits<double>::quiet_NaN()});
  curve.add(20, {0.25, 0.75});
  EXPECT_EQ(curve.toCsv(), "step,meta,val\n10,0.5,\n20,0.25,0.75\n");
  const fs::path file = scratch("curve.csv");
  curve.writeCsv(file);
  const LossCurve r = LossCurve::readCsv(file);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_TRUE(std::isnan(r.value(0, 1)));
  EXPECT_DOUBLE_EQ(r.value(1, 1), 0.75);
  LossCurve t = r;
  t.truncateAfter(15);
  EXPECT_EQ(t.size(), 1u);
}

TEST(LossCurve, MalformedCsvNamesFileAndLine) {
  const fs::path file = scratch("bad_curve.csv");
  { std::ofstream(file) << "step,meta\n1,0.5\n2,abc\n"; }
  EXPECT_THAT(expectThrowMessage([&] { LossCurve::readCsv(file); }), HasSubstr("bad_curve.csv:3"));
}

TEST(MultiStepSchedule, RateDropsByGammaAtEachMilestone) {
  MultiStepSchedule s;
  s.base = 1e-3;
  s.milestones = {100, 150};
  s.gamma = 0.5;
  s.validate("training.meta_lr_milestones");
  EXPECT_DOUBLE_EQ(s.at(0), 1e-3);
  EXPECT_DOUBLE_EQ(s.at(99), 1e-3);
  EXPECT_DOUBLE_EQ(s.at(100), 5e-4);
  EXPECT_DOUBLE_EQ(s.at(149), 5e-4);
  EXPECT_DOUBLE_EQ(s.at(150), 2.5e-4);
  EXPECT_DOUBLE_EQ(s.at(100000), 2.5e-4);
  EXPECT_DOUBLE_EQ(MultiStepSchedule{}.at(5000), 1e-3);  // no milestones: constant
}

TEST(MultiStepSchedule, MilestonesOutOfOrderAreAnInputErrorNamingTheKey) {
  MultiStepSchedule s;
  s.milestones = {200, 200};
  EXPECT_THAT(expectThrowMessage([&] { s.validate("training.meta_lr_milestones"); }),
              AllOf(HasSubstr("training.meta_lr_milestones"), HasSubstr("200 follows 200"), HasSubstr("ascending")));
}

TEST(LossCurve, AxisTicksAreRoundValuesInsideTheRange) {
  EXPECT_EQ(axisTicks(1, 900, false), (std::vector<double>{200, 400, 600, 800}));
  EXPECT_EQ(axisTicks(0, 1700, false), (std::vector<double>{0, 500, 1000, 1500}));
  const std::vector<double> small = axisTicks(0.0113, 0.0142, false);
  ASSERT_GE(small.size(), 3u);
  for (double v : small) {
    EXPECT_GE(v, 0.0113);
    EXPECT_LE(v, 0.0142);
  }
  EXPECT_NEAR(small[1] - small[0], 0.0005, 1e-12);
  // Log: 1-2-5 per decade; only powers of ten once those would be too many.
  const std::vector<double> log = axisTicks(0.0143, 2.55, true);
  ASSERT_EQ(log.size(), 7u);
  EXPECT_DOUBLE_EQ(log.front(), 0.02);
  EXPECT_DOUBLE_EQ(log.back(), 2.0);
  EXPECT_EQ(axisTicks(1e-5, 10, true).size(), 7u);
  EXPECT_TRUE(axisTicks(5, 5, false).empty());
}

TEST(LossCurve, PngIsAPlotWithDrawnCurves) {
  LossCurve curve({"meta"});
  for (int i = 1; i <= 50; ++i) curve.add(i, {1.0 / i});
  const fs::path file = scratch("curve.png");
  curve.writePng(file, "test");
  const cv::Mat img = cv::imread(file.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  // The curve colour (31, 119, 180 in RGB = 180, 119, 31 in OpenCV's BGR) appears.
  int coloured = 0;
  for (int v = 0; v < img.rows; ++v)
    for (int u = 0; u < img.cols; ++u) {
      const auto p = img.at<cv::Vec3b>(v, u);
      coloured += (std::abs(p[0] - 180) < 30 && std::abs(p[1] - 119) < 30 && std::abs(p[2] - 31) < 30);
    }
  EXPECT_GT(coloured, 100);
}

TEST(LossCurve, DrawsAZeroSuccessRateOnItsOwnAxis) {
  // A validation success of 0 has no logarithm: on the loss axis it would vanish. It must be
  // drawn at the bottom of the plot, on the linear rate axis.
  LossCurve curve({"meta_loss", "validation_success"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 1; i <= 50; ++i) curve.add(i, {1.0 / i, i % 10 == 0 ? 0.0 : nan});
  const fs::path file = scratch("rate.png");
  curve.writePng(file, "test");
  const cv::Mat img = cv::imread(file.string());
  ASSERT_FALSE(img.empty());
  // Second palette colour (255, 127, 14 RGB) inside the plot (x 80..670), near its bottom edge (y 460).
  int near_bottom = 0;
  for (int v = 440; v <= 462; ++v)
    for (int u = 81; u < 670; ++u) {
      const auto p = img.at<cv::Vec3b>(v, u);
      near_bottom += (std::abs(p[0] - 14) < 40 && std::abs(p[1] - 127) < 40 && std::abs(p[2] - 255) < 40);
    }
  EXPECT_GT(near_bottom, 20);
}

TEST(WeightAverage, TakesEveryKthStepFromTheFirstAndNothingWhenOff) {
  WeightAverageOptions o;
  EXPECT_FALSE(o.takes(0)) << "from = -1 is off";
  EXPECT_FALSE(o.takes(100));
  o.from = 30;
  o.every = 10;
  EXPECT_FALSE(o.takes(29));
  EXPECT_TRUE(o.takes(30));
  EXPECT_FALSE(o.takes(35));
  EXPECT_TRUE(o.takes(40));
}

TEST(WeightAverage, MeanOfSnapshotsAndShapeChangeIsAnError) {
  WeightAverage a;
  EXPECT_TRUE(a.mean().empty());
  torch::Tensor w = torch::tensor({1.0f, -2.0f}), b = torch::tensor({3.0f});
  a.add({w, b});
  w.add_(2.0f);  // the mean holds copies: changing the weights afterwards must not move it
  a.add({w, b * 4});
  a.add({w * 0, b * 0});
  EXPECT_EQ(a.count(), 3);
  EXPECT_TRUE(torch::allclose(a.mean()[0], torch::tensor({(1.0f + 3.0f + 0.0f) / 3, (-2.0f + 0.0f + 0.0f) / 3})));
  EXPECT_TRUE(torch::allclose(a.mean()[1], torch::tensor({(3.0f + 12.0f) / 3})));
  EXPECT_THROW(a.add({w}), std::invalid_argument);
  EXPECT_THROW(a.add({w, torch::zeros({2})}), std::invalid_argument);
}
