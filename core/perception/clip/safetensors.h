#ifndef VLPG_CORE_PERCEPTION_CLIP_SAFETENSORS_H_
#define VLPG_CORE_PERCEPTION_CLIP_SAFETENSORS_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vlpg {

// A failure to read a .safetensors file or to find a tensor in it; the message names the file
// (or the in-memory source) and the tensor.
class SafetensorsError : public std::runtime_error {
 public:
  enum class Reason {
    kUnreadable,         // The file cannot be opened or read.
    kTruncated,          // Fewer bytes than the header length or the header promises.
    kMalformedHeader,    // The JSON header does not parse or lacks dtype/shape/data_offsets.
    kUnsupportedDtype,   // A dtype other than F32, F16 or BF16.
    kOffsetsOutOfRange,  // data_offsets outside the data section or not matching the shape.
    kMissingTensor,      // A tensor the model needs is not in the file.
    kShapeMismatch,      // A tensor has another shape than the model needs.
  };
  SafetensorsError(Reason reason, const std::string& message);
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

// One tensor as float32, row-major (PyTorch's layout); a scalar has an empty 'shape'.
struct Tensor {
  std::vector<int64_t> shape;
  std::vector<float> values;
};

// A tensor held by a TensorMap: its shape and float32 values, which the map owns or which view
// the memory-mapped file the map keeps open.
struct TensorView {
  std::vector<int64_t> shape;
  std::span<const float> values;
};

class MappedFile;

// Named tensors from one source (a file or tensors built in memory). Copies share the values.
class TensorMap {
 public:
  explicit TensorMap(std::string source) : source_(std::move(source)) {}

  // Adds 'tensor' as 'name' (replacing one of that name); asserts that values match the shape.
  void insert(const std::string& name, Tensor tensor);
  bool contains(const std::string& name) const { return tensors_.count(name) > 0; }
  // The tensor 'name'; throws SafetensorsError(kMissingTensor) naming the source and tensor.
  const TensorView& at(const std::string& name) const;
  // The tensor 'name', checked to have 'shape'; throws kMissingTensor or kShapeMismatch.
  const TensorView& at(const std::string& name, const std::vector<int64_t>& shape) const;
  const std::map<std::string, TensorView>& tensors() const { return tensors_; }
  const std::string& source() const { return source_; }

  // Tells the map that the caller has copied tensor 'name' out: the pages of a mapped file that
  // hold it leave this process's memory (they are read back from the file if it is used again),
  // so a model built tensor by tensor never holds two copies of its weights. Owned values stay.
  void release(const std::string& name) const;
  // Reads the mapped pages of tensor 'name' in at once, before a loader copies it.
  void populate(const std::string& name) const;
  // The values of tensor 'name', kept alive (mapping or owned storage) as long as the pointer
  // is: a model can keep a tensor that it reads sparsely where the map holds it.
  std::shared_ptr<const float> share(const std::string& name) const;

 private:
  friend TensorMap read_safetensors(const std::filesystem::path& path);
  void insert_view(const std::string& name, std::vector<int64_t> shape,
                   std::span<const float> values);

  std::string source_;
  std::map<std::string, TensorView> tensors_;
  std::map<std::string, std::shared_ptr<const std::vector<float>>> owned_;  // Of insert().
  std::shared_ptr<const MappedFile> file_;  // The mapping views point into, if any.
};

// Reads the .safetensors file at 'path': an 8-byte little-endian header length, a JSON header
// mapping names to dtype/shape/data_offsets ("__metadata__" is skipped), then little-endian data.
// The file is memory-mapped: aligned F32 tensors view it (nothing is read until used), F16 and
// BF16 tensors are converted to float32. The file must not be truncated while the map lives.
// Throws SafetensorsError.
TensorMap read_safetensors(const std::filesystem::path& path);

// As read_safetensors, from the whole file content 'bytes' (copied: the map owns its values);
// 'source' names it in errors.
TensorMap parse_safetensors(std::string_view bytes, const std::string& source);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_SAFETENSORS_H_
