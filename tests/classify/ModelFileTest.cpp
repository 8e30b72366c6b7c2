#include "classify/ModelFile.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "classify/Svm.hpp"
#include "core/Error.hpp"
#include "core/Version.hpp"
#include "support/TestSupport.hpp"

using namespace heatcover;
using namespace heatcover::classify;

namespace {
ClassifierModel trained_model(cv::Mat& probe, double forest_weight = 0.0, bool pair_weights = false) {
  std::mt19937_64 rng(5);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  cv::Mat x(90, 6, CV_32F);
  std::vector<int> y;
  for (int i = 0; i < 90; ++i) {
    for (int d = 0; d < 6; ++d) x.at<float>(i, d) = noise(rng) + (d == i % 3 ? 2.0f : 0.0f);
    y.push_back(i % 3);
  }
  ClassifierModel m;
  m.layout.bands = 4;
  m.layout.roles.red = 0;
  m.layout.roles.green = 1;
  m.layout.roles.blue = 2;
  m.layout.roles.nir = 3;
  m.data_type = "Byte";
  m.profile = "fire";
  m.class_names = {"building", "tree", "water"};
  m.standardiser = Standardiser::fit(x);
  SvmOptions o;
  o.c_values = {3};
  o.gamma_factors = {1};
  const cv::Mat xs = m.standardiser.apply(x);
  const TrainedSvm t = train_svm(xs, y, 3, o, nullptr);
  ForestOptions fo;
  fo.weight = forest_weight;
  fo.trees = 20;
  m.pairwise = train_calibrated(xs, y, 3, t.c, t.gamma, true, t.fold, t.folds, nullptr, fo, nullptr, pair_weights);
  m.novelty = fit_novelty(xs, t.fold, 5, 0.99, fisher_weights(xs, y, 3));
  m.c = t.c;
  m.gamma = t.gamma;
  probe = cv::Mat(200, 6, CV_32F);
  cv::randn(probe, 0.0, 2.0);
  return m;
}

// Saves m to path and returns the file's text.
std::string saved_text(const ClassifierModel& m, const std::string& path) {
  save_model(m, path, path);
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Saves m to path and returns the file's lines.
std::vector<std::string> saved_lines(const ClassifierModel& m, const std::string& path) {
  save_model(m, path, path);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The first line that contains key (lines.size() if none).
size_t line_with(const std::vector<std::string>& lines, const std::string& key) {
  size_t at = 0;
  while (at < lines.size() && lines[at].find(key) == std::string::npos) ++at;
  return at;
}

ExitCode code_of(const std::function<void()>& f, std::string* what = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (what) *what = e.what();
    return e.code();
  }
  return ExitCode::Ok;
}
// load_model refuses the file as invalid data, with one line that names it.
::testing::AssertionResult refused_as_damaged(const std::string& path) {
  std::string what;
  const ExitCode code = code_of([&] { load_model(path); }, &what);
  if (code != ExitCode::Data) return ::testing::AssertionFailure() << "exit code " << int(code) << ": " << what;
  const std::string name = path.substr(path.find_last_of('/') + 1);
  if (what.find(name) == std::string::npos) return ::testing::AssertionFailure() << "no file name: " << what;
  if (what.find('\n') != std::string::npos) return ::testing::AssertionFailure() << "more than one line: " << what;
  return ::testing::AssertionSuccess();
}
}  // namespace

class ModelFileFormats : public ::testing::TestWithParam<std::string> {};

TEST_P(ModelFileFormats, SavedAndLoadedModelPredictsIdentically) {
  cv::Mat probe;
  ClassifierModel m = trained_model(probe);
  m.features.max_pixels_per_cell = 24;
  m.pairwise.confidence_map.x = {0.4, 0.7, 0.95};
  m.pairwise.confidence_map.y = {0.3, 0.75, 0.97};
  const std::string path = test::temp_dir("model") + "/model." + GetParam();
  save_model(m, path, path);
  // The heatcover that trained it is named in the file (not read back).
  const std::string text = test::read_file(path);
  const size_t key = text.find("heatcover_version");
  ASSERT_NE(key, std::string::npos) << text.substr(0, 300);
  const std::string line = text.substr(key, text.find('\n', key) - key);
  EXPECT_NE(line.find(version_string()), std::string::npos) << line;
  const ClassifierModel back = load_model(path);
  EXPECT_EQ(back.class_names, m.class_names);
  // The features are computed the same way when the model is applied.
  EXPECT_EQ(back.features.max_pixels_per_cell, 24);
  EXPECT_TRUE(back.features.invariants);
  EXPECT_TRUE(back.features.orientation_shape);
  EXPECT_EQ(back.layout.bands, 4);
  EXPECT_EQ(back.layout.roles.nir, 3);
  EXPECT_DOUBLE_EQ(back.c, m.c);
  EXPECT_DOUBLE_EQ(back.gamma, m.gamma);
  EXPECT_EQ(cv::norm(back.standardiser.mean, m.standardiser.mean, cv::NORM_INF), 0.0);
  // The decision values, the sigmoids and so the probabilities survive the round trip.
  const cv::Mat da = m.pairwise.decisions(m.standardiser.apply(probe));
  const cv::Mat db = back.pairwise.decisions(back.standardiser.apply(probe));
  EXPECT_EQ(cv::norm(da, db, cv::NORM_INF), 0.0);
  const cv::Mat pa = m.pairwise.probabilities(m.standardiser.apply(probe));
  const cv::Mat pb = back.pairwise.probabilities(back.standardiser.apply(probe));
  EXPECT_LT(cv::norm(pa, pb, cv::NORM_INF), 1e-6);
  // The recalibration map with them.
  ASSERT_EQ(back.pairwise.confidence_map.x.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(back.pairwise.confidence_map.x[k], m.pairwise.confidence_map.x[k], 1e-12);
    EXPECT_NEAR(back.pairwise.confidence_map.y[k], m.pairwise.confidence_map.y[k], 1e-12);
  }
  // The novelty reference and threshold too.
  EXPECT_EQ(back.novelty.k, m.novelty.k);
  EXPECT_NEAR(back.novelty.threshold, m.novelty.threshold, 1e-9 * m.novelty.threshold);
  ASSERT_EQ(m.novelty.weights.size(), 6u);
  EXPECT_EQ(back.novelty.weights, m.novelty.weights);
  EXPECT_EQ(back.novelty.distance(probe), m.novelty.distance(probe));
}

TEST(ModelFile, DamagedNoveltyWeightsAreRefusedWithOneLine) {
  cv::Mat probe;
  const ClassifierModel m = trained_model(probe);
  const std::string dir = test::temp_dir("model_bad_weights");
  const std::vector<std::string> lines = saved_lines(m, dir + "/m.yml");
  const size_t at = line_with(lines, "novelty_weights:");
  ASSERT_LT(at, lines.size());
  // Two ways a file goes bad: one weight too few (rows 5 of 6 features), a negative weight.
  for (const std::string& data : {std::string("[ 1., 1., 1., 1., 1. ]"), std::string("[ 1., 1., -1., 1., 1., 1. ]")}) {
    std::ofstream out(dir + "/bad.yml");
    const bool short_rows = data.find('-') == std::string::npos;
    for (size_t i = 0; i < lines.size(); ++i) {
      if (i > at && i <= at + 5 && lines[i].find("rows:") != std::string::npos && short_rows) {
        out << "   rows: 5\n";
      } else if (i > at && i <= at + 5 && lines[i].find("data:") != std::string::npos) {
        out << "   data: " << data << "\n";
        while (i + 1 < lines.size() && lines[i + 1].rfind("   ", 0) == 0 && lines[i + 1].find(':') == std::string::npos) ++i;
      } else {
        out << lines[i] << "\n";
      }
    }
    out.close();
    EXPECT_TRUE(refused_as_damaged(dir + "/bad.yml")) << data;
  }
}

TEST(ModelFile, ModelsWithoutNoveltyWeightsMeasureUnweightedDistances) {
  // Models saved before the weighted novelty distance have no novelty_weights key (the
  // writer leaves it out when there are none): their distances stay unweighted.
  cv::Mat probe;
  ClassifierModel m = trained_model(probe);
  const std::vector<int> fold = [] {
    std::vector<int> f;
    for (int i = 0; i < 90; ++i) f.push_back(i % 5);
    return f;
  }();
  const cv::Mat ref = m.novelty.reference;  // weighted rows
  m.novelty = fit_novelty(m.standardiser.apply(probe.rowRange(0, 90)), fold);
  ASSERT_TRUE(m.novelty.weights.empty());
  const std::string dir = test::temp_dir("model_unweighted");
  save_model(m, dir + "/m.yml", dir + "/m.yml");
  std::ifstream in(dir + "/m.yml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("novelty_weights"), std::string::npos);
  const ClassifierModel back = load_model(dir + "/m.yml");
  EXPECT_TRUE(back.novelty.weights.empty());
  EXPECT_EQ(back.novelty.distance(probe), m.novelty.distance(probe));
  EXPECT_FALSE(ref.empty());
}

INSTANTIATE_TEST_SUITE_P(Yaml, ModelFileFormats, ::testing::Values("yml", "json"));

TEST_P(ModelFileFormats, TheForestSurvivesTheRoundTripOlderFilesHaveNone) {
  cv::Mat probe;
  ClassifierModel m = trained_model(probe, 0.5);
  ASSERT_TRUE(m.pairwise.forest);
  m.pairwise.neighbour_weight = 0.3;
  const std::string dir = test::temp_dir("model_forest");
  const std::string path = dir + "/model." + GetParam();
  save_model(m, path, path);
  const ClassifierModel back = load_model(path);
  ASSERT_TRUE(back.pairwise.forest);
  EXPECT_DOUBLE_EQ(back.pairwise.forest_weight, 0.5);
  EXPECT_DOUBLE_EQ(back.pairwise.neighbour_weight, 0.3);
  const cv::Mat xs = m.standardiser.apply(probe);
  EXPECT_EQ(cv::norm(forest_probabilities(*m.pairwise.forest, xs, 3), forest_probabilities(*back.pairwise.forest, xs, 3),
                     cv::NORM_INF),
            0.0);
  EXPECT_LT(cv::norm(m.pairwise.probabilities(xs), back.pairwise.probabilities(xs), cv::NORM_INF), 1e-6);
  // A model saved before the forest existed (no forest keys): the SVMs alone, as then.
  const ClassifierModel plain = trained_model(probe);
  const std::string text = saved_text(plain, dir + "/plain." + GetParam());
  EXPECT_EQ(text.find("forest"), std::string::npos);
  EXPECT_EQ(text.find("neighbour_weight"), std::string::npos);
  const ClassifierModel old = load_model(dir + "/plain." + GetParam());
  EXPECT_FALSE(old.pairwise.forest);
  EXPECT_DOUBLE_EQ(old.pairwise.neighbour_weight, 0.0);
  EXPECT_EQ(cv::norm(old.pairwise.probabilities(xs), plain.pairwise.probabilities(xs), cv::NORM_INF), 0.0);
}

TEST_P(ModelFileFormats, PairWeightsSurviveTheRoundTripOlderFilesHaveNone) {
  cv::Mat probe;
  const ClassifierModel m = trained_model(probe, 0.0, true);
  ASSERT_EQ(m.pairwise.pair_weights.size(), 3u);
  const std::string dir = test::temp_dir("model_pair_weights");
  const std::string path = dir + "/model." + GetParam();
  save_model(m, path, path);
  const ClassifierModel back = load_model(path);
  ASSERT_EQ(back.pairwise.pair_weights.size(), 3u);
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(back.pairwise.pair_weights[k], m.pairwise.pair_weights[k]);
  const cv::Mat xs = m.standardiser.apply(probe);
  EXPECT_EQ(cv::norm(m.pairwise.decisions(xs), back.pairwise.decisions(xs), cv::NORM_INF), 0.0);
  // The decision values are those of the weighted features: dropping the weights changes them.
  ClassifierModel stripped = back;
  stripped.pairwise.pair_weights.clear();
  EXPECT_GT(cv::norm(stripped.pairwise.decisions(xs), back.pairwise.decisions(xs), cv::NORM_INF), 1e-6);
  // A model saved before the pair weights (no feature_weights key): unweighted, as then.
  const ClassifierModel plain = trained_model(probe);
  const std::string text = saved_text(plain, dir + "/plain." + GetParam());
  EXPECT_EQ(text.find("feature_weights"), std::string::npos);
  const ClassifierModel old = load_model(dir + "/plain." + GetParam());
  EXPECT_TRUE(old.pairwise.pair_weights.empty());
  EXPECT_EQ(cv::norm(old.pairwise.decisions(xs), plain.pairwise.decisions(xs), cv::NORM_INF), 0.0);
}

TEST(ModelFile, DamagedPairWeightsAreRefusedWithOneLine) {
  cv::Mat probe;
  const ClassifierModel m = trained_model(probe, 0.0, true);
  const std::string dir = test::temp_dir("model_bad_pair_weights");
  const std::vector<std::string> lines = saved_lines(m, dir + "/m.yml");
  const size_t at = line_with(lines, "feature_weights:");
  ASSERT_LT(at, lines.size());
  // Two ways a file goes bad: a negative weight, one weight too few for the 6 features.
  for (const bool negative : {true, false}) {
    std::ofstream out(dir + "/bad.yml");
    for (size_t i = 0; i < lines.size(); ++i) {
      std::string line = lines[i];
      if (i > at && i <= at + 5) {
        const size_t data = line.find("data: [");
        if (negative && data != std::string::npos) line.insert(data + 7, " -");
        const size_t rows = line.find("rows: 6");
        if (!negative && rows != std::string::npos) line.replace(rows, 7, "rows: 5");
      }
      out << line << "\n";
    }
    out.close();
    EXPECT_TRUE(refused_as_damaged(dir + "/bad.yml")) << negative;
  }
}

TEST(ModelFile, ModelsWithoutAFeatureGroupsKeyAreReadWithoutIt) {
  // A model saved before the colour invariants (or the orientation histogram's shape)
  // existed was trained without them: it must be applied to features computed without
  // them, or its feature count does not match.
  cv::Mat probe;
  ClassifierModel m = trained_model(probe);
  const std::string dir = test::temp_dir("model_old");
  save_model(m, dir + "/new.yml", dir + "/new.yml");
  EXPECT_TRUE(load_model(dir + "/new.yml").features.invariants);
  EXPECT_TRUE(load_model(dir + "/new.yml").features.orientation_shape);
  for (const std::string key : {"invariants:", "orientation_shape:"}) {
    std::ifstream in(dir + "/new.yml");
    const std::string old = dir + "/old_" + key.substr(0, key.size() - 1) + ".yml";
    std::ofstream out(old);
    int dropped = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.find(key) != std::string::npos) {
        ++dropped;
        continue;
      }
      out << line << "\n";
    }
    out.close();
    ASSERT_EQ(dropped, 1) << key;
    const ClassifierModel back = load_model(old);
    EXPECT_EQ(back.features.invariants, key != "invariants:") << key;
    EXPECT_EQ(back.features.orientation_shape, key != "orientation_shape:") << key;
  }
}

TEST(ModelFile, BandMismatchIsRefused) {
  cv::Mat probe;
  const ClassifierModel m = trained_model(probe);
  BandLayout grey;
  grey.bands = 1;
  grey.roles.gray = 0;
  std::string what;
  EXPECT_EQ(code_of([&] { check_compatible(m, grey, "m.yml", "pan.tif"); }, &what), ExitCode::Data);
  EXPECT_NE(what.find("1 band"), std::string::npos) << what;
  EXPECT_NE(what.find("4 bands (R,G,B,NIR)"), std::string::npos) << what;
  BandLayout rgb;
  rgb.bands = 3;
  rgb.roles.red = 0;
  rgb.roles.green = 1;
  rgb.roles.blue = 2;
  EXPECT_EQ(code_of([&] { check_compatible(m, rgb, "m.yml", "rgb.tif"); }), ExitCode::Data);
  EXPECT_EQ(code_of([&] { check_compatible(m, m.layout, "m.yml", "same.tif"); }), ExitCode::Ok);
}

TEST(ModelFile, WrongFilesAndVersionsAreRefused) {
  const std::string dir = test::temp_dir("model-bad");
  std::ofstream(dir + "/other.yml") << "%YAML:1.0\n---\nformat: something-else\n";
  EXPECT_EQ(code_of([&] { load_model(dir + "/other.yml"); }), ExitCode::Data);
  std::ofstream(dir + "/future.yml") << "%YAML:1.0\n---\nformat: heatcover-classifier\nversion: 99\n";
  std::string what;
  EXPECT_EQ(code_of([&] { load_model(dir + "/future.yml"); }, &what), ExitCode::Data);
  EXPECT_NE(what.find("version 99"), std::string::npos) << what;
  std::ofstream(dir + "/old.yml") << "%YAML:1.0\n---\nformat: heatcover-classifier\nversion: 1\n";
  EXPECT_EQ(code_of([&] { load_model(dir + "/old.yml"); }, &what), ExitCode::Data);
  EXPECT_NE(what.find("retrain"), std::string::npos) << what;
  EXPECT_EQ(code_of([&] { load_model(dir + "/missing.yml"); }), ExitCode::Input);
}

TEST_P(ModelFileFormats, VhrAndChangeFeaturesSurviveTheRoundTripOthersHaveNoKey) {
  cv::Mat probe;
  ClassifierModel m = trained_model(probe);
  m.features.vhr = true;
  m.features.change = true;
  m.features.before = "/not/stored.tif";
  const std::string dir = test::temp_dir("model_vhr_change");
  const std::string path = dir + "/model." + GetParam();
  save_model(m, path, path);
  const ClassifierModel back = load_model(path);
  EXPECT_TRUE(back.features.vhr);
  EXPECT_TRUE(back.features.change);
  EXPECT_TRUE(back.features.before.empty());  // the image is given again with --before
  const std::string text = saved_text(trained_model(probe), dir + "/plain." + GetParam());
  EXPECT_EQ(text.find("vhr"), std::string::npos);
  EXPECT_EQ(text.find("change"), std::string::npos);
  const ClassifierModel old = load_model(dir + "/plain." + GetParam());
  EXPECT_FALSE(old.features.vhr);
  EXPECT_FALSE(old.features.change);
}
