#include "core/perception/clip/safetensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace vlpg {
namespace {

using Reason = SafetensorsError::Reason;

// A safetensors file: the 8-byte little-endian length of 'header', 'header', then 'data'.
std::string file_bytes(const std::string& header, const std::string& data) {
  std::string bytes(8, '\0');
  uint64_t size = header.size();
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((size >> (8 * i)) & 0xFF);
  return bytes + header + data;
}

std::string float_bytes(const std::vector<float>& values) {
  std::string data(values.size() * 4, '\0');
  std::memcpy(data.data(), values.data(), data.size());  // x86-64 is little-endian.
  return data;
}

std::vector<float> values_of(const TensorView& tensor) {
  return {tensor.values.begin(), tensor.values.end()};
}

// This process's resident memory in KiB (VmRSS of /proc/self/status).
long resident_kib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> value;
      return value;
    }
    status.ignore(1 << 16, '\n');
  }
  return -1;
}

class SafetensorsTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& bytes) {
    const std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) /
        (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
         ".safetensors");
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  Reason reason_of(const std::string& bytes) {
    try {
      read_safetensors(write(bytes));
    } catch (const SafetensorsError& e) {
      return e.reason();
    }
    ADD_FAILURE() << "no SafetensorsError";
    return Reason::kUnreadable;
  }

  const std::string good_header_ = R"({"__metadata__":{"format":"pt","nested":[1,{"a":null}]},)"
                                   R"("w":{"dtype":"F32","shape":[2,3],"data_offsets":[0,24]},)"
                                   R"( "s" : {"shape":[],"dtype":"F32","data_offsets":[24,28]},)"
                                   R"("h":{"dtype":"F16","shape":[3],"data_offsets":[28,34]},)"
                                   R"("b":{"dtype":"BF16","shape":[1],"data_offsets":[34,36]}})";
  const std::string good_data_ = float_bytes({1, 2, 3, 4, 5, -6, 4.605170f}) +
                                 std::string("\x00\x3c\x00\xc0\x01\x00", 6) +  // F16 1, -2, 2^-24.
                                 std::string("\xc0\x3f", 2);                   // BF16 1.5.
};

TEST_F(SafetensorsTest, ReadsAGoodFile) {
  const TensorMap map = read_safetensors(write(file_bytes(good_header_, good_data_)));
  EXPECT_EQ(map.tensors().size(), 4u);
  EXPECT_EQ(map.at("w").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(values_of(map.at("w")), (std::vector<float>{1, 2, 3, 4, 5, -6}));
  EXPECT_TRUE(map.at("s").shape.empty());
  EXPECT_FLOAT_EQ(map.at("s", {}).values[0], 4.605170f);
  EXPECT_EQ(values_of(map.at("h")), (std::vector<float>{1.0f, -2.0f, std::ldexp(1.0f, -24)}));
  EXPECT_EQ(values_of(map.at("b")), (std::vector<float>{1.5f}));
  EXPECT_FALSE(map.contains("__metadata__"));
}

TEST_F(SafetensorsTest, ReadsTheTinyModel) {
  const TensorMap map =
      read_safetensors(std::string(VLPG_SHARED_DIR) + "/clip/tiny/vit.safetensors");
  EXPECT_EQ(map.at("visual.conv1.weight").shape, (std::vector<int64_t>{64, 3, 8, 8}));
  EXPECT_EQ(map.at("token_embedding.weight").values.size(), 49408u * 32u);
}

TEST_F(SafetensorsTest, ParsingBytesAndMappingTheFileAgree) {
  const std::string bytes = file_bytes(good_header_, good_data_);
  const TensorMap mapped = read_safetensors(write(bytes));
  const TensorMap parsed = parse_safetensors(bytes, "bytes");
  for (const auto& [name, tensor] : parsed.tensors()) {
    EXPECT_EQ(mapped.at(name).shape, tensor.shape) << name;
    EXPECT_EQ(values_of(mapped.at(name)), values_of(tensor)) << name;
  }
}

TEST_F(SafetensorsTest, ReadsFloatsThatTheHeaderLeftUnaligned) {
  // A 61-byte header puts the data at byte 69: no float32 view can point there, so it is copied.
  std::string header = R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,12]}})";
  header += std::string(61 - header.size(), ' ');
  const TensorMap map = read_safetensors(write(file_bytes(header, float_bytes({1.5f, -2, 3}))));
  EXPECT_EQ(values_of(map.at("w")), (std::vector<float>{1.5f, -2, 3}));
}

TEST_F(SafetensorsTest, MappedValuesOutliveCopiesAndSurviveRelease) {
  std::optional<TensorMap> map = read_safetensors(write(file_bytes(good_header_, good_data_)));
  const TensorMap copy = *map;
  map.reset();  // The copy keeps the mapping open.
  copy.release("w");
  EXPECT_EQ(values_of(copy.at("w")), (std::vector<float>{1, 2, 3, 4, 5, -6}));
}

TEST_F(SafetensorsTest, ReleaseDropsTheMappedPagesFromResidentMemory) {
  constexpr int kValues = 8 << 20;  // 32 MiB of float32.
  std::string header = R"({"w":{"dtype":"F32","shape":[)" + std::to_string(kValues) +
                       R"(],"data_offsets":[0,)" + std::to_string(4 * kValues) + "]}}";
  header += std::string(-header.size() % 8, ' ');  // Aligned data, so the tensor is a view.
  const std::filesystem::path path =
      write(file_bytes(header, float_bytes(std::vector<float>(kValues, 0.5f))));
  const TensorMap map = read_safetensors(path);
  const long before = resident_kib();
  double sum = 0.0;
  for (const float v : map.at("w").values) sum += v;  // Touches every page.
  EXPECT_EQ(sum, 0.5 * kValues);
  const long touched = resident_kib();
  map.release("w");
  const long released = resident_kib();
  std::cout << "VmRSS KiB: " << before << " mapped, " << touched << " read, " << released
            << " released\n";
  EXPECT_GT(touched - before, 24 << 10);    // The pages became resident as they were read...
  EXPECT_GT(touched - released, 24 << 10);  // ... and left with release().
  EXPECT_EQ(map.at("w").values[kValues - 1], 0.5f);  // And are read back when used again.
}

TEST_F(SafetensorsTest, RejectsTruncatedFiles) {
  const std::string bytes = file_bytes(good_header_, good_data_);
  EXPECT_EQ(reason_of(bytes.substr(0, 5)), Reason::kTruncated);
  EXPECT_EQ(reason_of(bytes.substr(0, 8 + good_header_.size() / 2)), Reason::kTruncated);
  // The header is whole but the data section ends early: the last tensor's offsets do not fit.
  EXPECT_EQ(reason_of(bytes.substr(0, bytes.size() - 1)), Reason::kOffsetsOutOfRange);
}

TEST_F(SafetensorsTest, RejectsOffsetsOutOfRange) {
  const std::string data = float_bytes({1, 2});
  EXPECT_EQ(
      reason_of(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}})", data)),
      Reason::kOffsetsOutOfRange);
  EXPECT_EQ(
      reason_of(file_bytes(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[8,0]}})", data)),
      Reason::kOffsetsOutOfRange);
  // Offsets inside the data but not matching the shape.
  EXPECT_EQ(
      reason_of(file_bytes(R"({"w":{"dtype":"F32","shape":[3],"data_offsets":[0,8]}})", data)),
      Reason::kOffsetsOutOfRange);
}

TEST_F(SafetensorsTest, RejectsUnsupportedDtypes) {
  try {
    read_safetensors(write(file_bytes(R"({"ids":{"dtype":"I64","shape":[1],"data_offsets":[0,8]}})",
                                      std::string(8, '\0'))));
    FAIL() << "no SafetensorsError";
  } catch (const SafetensorsError& e) {
    EXPECT_EQ(e.reason(), Reason::kUnsupportedDtype);
    EXPECT_NE(std::string(e.what()).find("'ids'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("I64"), std::string::npos) << e.what();
  }
}

TEST_F(SafetensorsTest, RejectsMalformedHeaders) {
  for (const std::string header :
       {R"({"w":{"dtype":"F32","shape":[1]}})",
        R"({"w":{"dtype":"F32","shape":[1],)"
        R"("data_offsets":[0,4],"extra":1}})",
        R"({"w":{"dtype":"F32","shape":[-1],"data_offsets":[0,4]}})", R"([])",
        R"({"w":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}} x)"}) {
    EXPECT_EQ(reason_of(file_bytes(header, std::string(4, '\0'))), Reason::kMalformedHeader)
        << header;
  }
}

TEST_F(SafetensorsTest, NamesTheFileAndTensorWhenOneIsMissing) {
  const std::filesystem::path path = write(file_bytes(good_header_, good_data_));
  const TensorMap map = read_safetensors(path);
  try {
    map.at("visual.proj");
    FAIL() << "no SafetensorsError";
  } catch (const SafetensorsError& e) {
    EXPECT_EQ(e.reason(), Reason::kMissingTensor);
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'visual.proj'"), std::string::npos) << e.what();
  }
  try {
    map.at("w", {3, 2});
    FAIL() << "no SafetensorsError";
  } catch (const SafetensorsError& e) {
    EXPECT_EQ(e.reason(), Reason::kShapeMismatch);
  }
}

TEST_F(SafetensorsTest, RejectsAMissingFile) {
  try {
    read_safetensors(std::filesystem::path(::testing::TempDir()) / "absent.safetensors");
    FAIL() << "no SafetensorsError";
  } catch (const SafetensorsError& e) {
    EXPECT_EQ(e.reason(), Reason::kUnreadable);
  }
}

}  // namespace
}  // namespace vlpg
