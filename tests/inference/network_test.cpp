#include "inference/network.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "inference/model_file.h"
#include "support/test_data.h"
#include "support/tiny_yolox.h"

namespace swoop {
namespace {

#define SWOOP_SKIP_WITHOUT_ONNXRUNTIME()                                                       \
  do {                                                                                         \
    const EngineAvailability ort = onnxruntime_availability();                                 \
    if (!ort.available) GTEST_SKIP() << "ONNX Runtime cannot be loaded here: " << ort.why_not; \
  } while (0)

TEST(Tensor, SharesABlobsStorageAndKeepsItsShape) {
  Tensor t = Tensor::zeros({1, 3, 4, 5});
  EXPECT_EQ(t.element_count(), 60u);
  t.data()[59] = 7.0f;
  const cv::Mat blob = t.blob();
  ASSERT_EQ(blob.dims, 4);
  EXPECT_EQ(blob.size[3], 5);
  EXPECT_EQ(blob.ptr<float>()[59], 7.0f);
  const Tensor back = Tensor::of_blob(blob);
  EXPECT_EQ(back.shape, t.shape);
  EXPECT_EQ(back.data(), t.data());
  EXPECT_EQ(shape_text(back.shape), "[1, 3, 4, 5]");
  EXPECT_EQ(Tensor::zeros({2}).element_count(), 2u);  // one dimension
  EXPECT_EQ(Tensor::zeros({}).element_count(), 1u);   // a scalar
  EXPECT_EQ(test::error_code_of([] { Tensor::zeros({2, -1}); }), ErrorCode::invalid_argument);
  EXPECT_EQ(test::error_code_of([] { Tensor::of_blob(cv::Mat(2, 2, CV_8UC1)); }), ErrorCode::invalid_argument);
}

// The tiny YOLOX: "images" [1, 3, 64, 64] -> "output" [1, 84, 85], one row set.
std::string tiny_model(const std::string& name) {
  const std::string path = (test::temp_dir(name) / "tiny.onnx").string();
  test::write_tiny_yolox(path, 64, {test::TinyYoloxRow{16, 1, 1, 0.5f, 0.25f, 2.0f, 1.5f, 0.9f, 39, 0.95f}});
  return path;
}

NetworkOptions on(Engine engine) {
  NetworkOptions o;
  o.engine = engine;
  return o;
}

std::vector<Tensor> run_tiny(Network& net) {
  Tensor input = Tensor::zeros({1, 3, 64, 64});
  return net.run({{"images", &input}}, {"output"});
}

class BothEngines : public ::testing::TestWithParam<Engine> {
 protected:
  void SetUp() override {
    if (GetParam() == Engine::onnxruntime) SWOOP_SKIP_WITHOUT_ONNXRUNTIME();
  }
};

TEST_P(BothEngines, RunsTheModelByNameAndByPosition) {
  const auto net = load_network(tiny_model("net_run"), on(GetParam()));
  EXPECT_EQ(net->engine(), GetParam());
  EXPECT_EQ(net->compute(), "cpu");
  EXPECT_TRUE(net->note().empty());
  const std::vector<Tensor> named = run_tiny(*net);
  ASSERT_EQ(named.size(), 1u);
  EXPECT_EQ(named[0].shape, (std::vector<std::int64_t>{1, 84, 85}));
  // Row 64 + 4 + 1 (stride 16, cell (1, 1)): tx 0.5, ty 0.25, log sizes, objectness 0.9, bottle 0.95.
  const float* row = named[0].data() + 69 * 85;
  EXPECT_FLOAT_EQ(row[0], 0.5f);
  EXPECT_FLOAT_EQ(row[1], 0.25f);
  EXPECT_NEAR(row[2], std::log(2.0f), 1e-6);
  EXPECT_FLOAT_EQ(row[4], 0.9f);
  EXPECT_FLOAT_EQ(row[5 + 39], 0.95f);
  Tensor input = Tensor::zeros({1, 3, 64, 64});
  const std::vector<Tensor> first = net->run({{"", &input}}, {});  // the first input, every output
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(cv::norm(first[0].values, named[0].values, cv::NORM_INF), 0.0);
}

TEST_P(BothEngines, MissingAndCorruptModelsAndBadInputsAreNamedErrors) {
  EXPECT_EQ(test::error_code_of([] { load_network("/nonexistent/model.onnx", on(GetParam())); }),
            ErrorCode::file_not_found);
  const std::string junk = (test::temp_dir("net_junk") / "junk.onnx").string();
  std::ofstream(junk) << "not a model";
  EXPECT_EQ(test::error_code_of([&] { load_network(junk, on(GetParam())); }), ErrorCode::unsupported_format);
  NetworkOptions bad = on(GetParam());
  bad.compute = "tpu";
  EXPECT_EQ(test::error_code_of([&] { load_network(tiny_model("net_tpu"), bad); }), ErrorCode::invalid_config);
  bad = on(GetParam());
  bad.threads = -1;
  EXPECT_EQ(test::error_code_of([&] { load_network(tiny_model("net_threads"), bad); }), ErrorCode::invalid_config);
  const auto net = load_network(tiny_model("net_shape"), on(GetParam()));
  Tensor wrong = Tensor::zeros({1, 3, 32, 32});  // the Reshape's constant no longer fits
  EXPECT_EQ(test::error_code_of([&] { net->run({{"images", &wrong}}, {"output"}); }), ErrorCode::corrupt_payload);
  Tensor right = Tensor::zeros({1, 3, 64, 64});
  EXPECT_EQ(test::error_code_of([&] {
              net->run({{"images", &right}}, {"no_such_output"});
            }),
            ErrorCode::corrupt_payload);
  EXPECT_EQ(run_tiny(*net).size(), 1u);  // still serves after the refusals
}

INSTANTIATE_TEST_SUITE_P(Engines, BothEngines, ::testing::Values(Engine::opencv, Engine::onnxruntime),
                         [](const auto& p) { return std::string(kEngineNames.name(p.param)); });

TEST(OnnxRuntime, DeclaresTheInputShapesOfTheFile) {
  SWOOP_SKIP_WITHOUT_ONNXRUNTIME();
  const auto net = load_network(tiny_model("ort_shape"), on(Engine::onnxruntime));
  EXPECT_EQ(net->input_shape("images"), (std::vector<std::int64_t>{1, 3, 64, 64}));
  EXPECT_EQ(net->input_shape(""), (std::vector<std::int64_t>{1, 3, 64, 64}));
  EXPECT_TRUE(net->input_shape("nothing").empty());
  EXPECT_EQ(net->engine_version(), "onnxruntime " + onnxruntime_availability().version);
}

// The CPU build installed by scripts/setup.sh has no CUDA provider: the network runs on the CPU and says why.
TEST(OnnxRuntime, CudaWithoutItsProviderRunsOnTheCpuAndSaysSo) {
  SWOOP_SKIP_WITHOUT_ONNXRUNTIME();
  NetworkOptions cuda = on(Engine::onnxruntime);
  cuda.compute = "cuda";
  const auto net = load_network(tiny_model("ort_cuda"), cuda);
  if (net->compute() == "cuda") GTEST_SKIP() << "this ONNX Runtime has a working CUDA provider";
  EXPECT_EQ(net->compute(), "cpu");
  EXPECT_NE(net->note().find("CUDA"), std::string::npos) << net->note();
  EXPECT_EQ(run_tiny(*net).size(), 1u);
  NetworkOptions opencl = on(Engine::onnxruntime);
  opencl.compute = "opencl";  // OpenCV's alone
  EXPECT_EQ(test::error_code_of([&] { load_network(tiny_model("ort_opencl"), opencl); }), ErrorCode::invalid_config);
}

// A library that is not there, or not ONNX Runtime: engine onnxruntime is a named error, auto runs on OpenCV DNN
// and says why.
TEST(OnnxRuntime, AnUnloadableLibraryIsANamedErrorAndAutoFallsBackToOpenCv) {
  for (const std::string library : {"/nonexistent/libonnxruntime.so.1", "libz.so.1"}) {
    NetworkOptions o = on(Engine::onnxruntime);
    o.onnxruntime_library = library;
    try {
      load_network(tiny_model("ort_missing"), o);
      ADD_FAILURE() << library << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::invalid_config);
      EXPECT_NE(std::string(e.what()).find(library), std::string::npos) << e.what();
    }
    const EngineAvailability a = onnxruntime_availability(library);
    EXPECT_FALSE(a.available);
    EXPECT_NE(a.why_not.find(library), std::string::npos) << a.why_not;
    o.engine = Engine::automatic;
    const auto net = load_network(tiny_model("ort_auto"), o);
    EXPECT_EQ(net->engine(), Engine::opencv);
    EXPECT_NE(net->note().find("OpenCV DNN"), std::string::npos) << net->note();
    EXPECT_EQ(run_tiny(*net).size(), 1u);
  }
}

TEST(Network, AutoIsOnnxRuntimeWhereItLoadsAndOpenCvForOpenCl) {
  const auto net = load_network(tiny_model("auto"), on(Engine::automatic));
  EXPECT_EQ(net->engine(), onnxruntime_availability().available ? Engine::onnxruntime : Engine::opencv);
  NetworkOptions opencl = on(Engine::automatic);
  opencl.compute = "opencl";
  try {
    EXPECT_EQ(load_network(tiny_model("auto_opencl"), opencl)->engine(), Engine::opencv);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_config) << e.what();  // an OpenCV build without OpenCL
  }
}

TEST(ModelFile, TheModelFolderIsTheEnvironmentsOrTheBuilds) {
  const char* before = std::getenv("SWOOP_MODEL_DIR");
  const std::string saved = before ? before : "";
  ::setenv("SWOOP_MODEL_DIR", "/opt/models", 1);
  EXPECT_EQ(default_model_dir(), "/opt/models");
  ::unsetenv("SWOOP_MODEL_DIR");
  EXPECT_NE(default_model_dir(), "/opt/models");
  if (before) ::setenv("SWOOP_MODEL_DIR", saved.c_str(), 1);
  EXPECT_EQ(test::error_code_of([] { read_model_file("/nonexistent"); }), ErrorCode::file_not_found);
  EXPECT_EQ(test::error_code_of([] { read_model_file("/tmp"); }), ErrorCode::file_not_found);  // a folder
}

}  // namespace
}  // namespace swoop
