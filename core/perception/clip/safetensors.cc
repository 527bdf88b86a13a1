#include "core/perception/clip/safetensors.h"

#include <bit>
#include <cassert>
#include <cstring>
#include <set>
#include <sstream>
#include <utility>

#include "core/perception/clip/mapped_file.h"

namespace vlpg {
namespace {

using Reason = SafetensorsError::Reason;

// F32 values are copied, or viewed in place, as the host's floats.
static_assert(std::endian::native == std::endian::little, "safetensors data is little-endian");

constexpr int kMaxJsonDepth = 64;  // Nesting allowed inside "__metadata__".

// One header entry as written: dtype, shape and [begin, end) in the data section.
struct HeaderEntry {
  std::string dtype;
  std::vector<int64_t> shape;
  std::vector<int64_t> offsets;
};

// A strict reader of the safetensors JSON header: an object of name -> {dtype, shape,
// data_offsets}, plus an optional "__metadata__" value that is skipped.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  std::vector<std::pair<std::string, HeaderEntry>> parse() {
    std::vector<std::pair<std::string, HeaderEntry>> entries;
    expect('{');
    if (!consume('}')) {
      do {
        std::string name = parse_string();
        expect(':');
        if (name == "__metadata__") {
          skip_value(0);
        } else {
          entries.emplace_back(name, parse_entry(name));
        }
      } while (consume(','));
      expect('}');
    }
    skip_space();
    if (pos_ != text_.size()) fail("trailing bytes after the header object");
    return entries;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw SafetensorsError(
        Reason::kMalformedHeader,
        source_ + ": malformed safetensors header at byte " + std::to_string(pos_) + ": " + what);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::strchr(" \t\r\n", text_[pos_]) != nullptr) ++pos_;
  }
  bool consume(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }

  HeaderEntry parse_entry(const std::string& name) {
    HeaderEntry entry;
    bool has_dtype = false, has_shape = false, has_offsets = false;
    expect('{');
    do {
      const std::string key = parse_string();
      expect(':');
      if (key == "dtype" && !has_dtype) {
        entry.dtype = parse_string();
        has_dtype = true;
      } else if (key == "shape" && !has_shape) {
        entry.shape = parse_int_array();
        has_shape = true;
      } else if (key == "data_offsets" && !has_offsets) {
        entry.offsets = parse_int_array();
        has_offsets = true;
      } else {
        fail("unexpected or repeated key '" + key + "' in tensor '" + name + "'");
      }
    } while (consume(','));
    expect('}');
    if (!has_dtype || !has_shape || !has_offsets || entry.offsets.size() != 2) {
      fail("tensor '" + name + "' needs dtype, shape and two data_offsets");
    }
    return entry;
  }

  std::vector<int64_t> parse_int_array() {
    std::vector<int64_t> values;
    expect('[');
    if (consume(']')) return values;
    do {
      skip_space();
      const size_t start = pos_;
      int64_t value = 0;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
        if (value > (int64_t{1} << 52)) fail("integer too large");
        value = value * 10 + (text_[pos_++] - '0');
      }
      if (pos_ == start) fail("expected a non-negative integer");
      values.push_back(value);
    } while (consume(','));
    expect(']');
    return values;
  }

  std::string parse_string() {
    expect('"');
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) fail("unterminated escape");
      const char e = text_[pos_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u':
          append_utf8(parse_hex4(), out);
          break;
        default:
          fail(std::string("bad escape '\\") + e + "'");
      }
    }
  }
  unsigned parse_hex4() {
    if (pos_ + 4 > text_.size()) fail("short \\u escape");
    unsigned value = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = text_[pos_++];
      value <<= 4;
      if (h >= '0' && h <= '9')
        value |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f')
        value |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F')
        value |= static_cast<unsigned>(h - 'A' + 10);
      else
        fail("bad hex digit in \\u escape");
    }
    return value;
  }
  static void append_utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // Skips any JSON value (used for "__metadata__" only).
  void skip_value(int depth) {
    if (depth > kMaxJsonDepth) fail("nesting too deep");
    skip_space();
    if (pos_ >= text_.size()) fail("expected a value");
    const char c = text_[pos_];
    if (c == '"') {
      parse_string();
    } else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++pos_;
      if (consume(close)) return;
      do {
        if (c == '{') {
          parse_string();
          expect(':');
        }
        skip_value(depth + 1);
      } while (consume(','));
      expect(close);
    } else {
      const size_t start = pos_;
      while (pos_ < text_.size() &&
             std::strchr("-+.eE0123456789truefalsn", text_[pos_]) != nullptr) {
        ++pos_;
      }
      if (pos_ == start) fail("expected a value");
    }
  }

  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
};

float half_to_float(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000u) << 16;
  uint32_t exponent = (h >> 10) & 0x1Fu;
  uint32_t mantissa = h & 0x3FFu;
  uint32_t bits = 0;
  if (exponent == 0x1F) {
    bits = sign | 0x7F800000u | (mantissa << 13);
  } else if (exponent != 0) {
    bits = sign | ((exponent + 112) << 23) | (mantissa << 13);
  } else if (mantissa != 0) {  // Subnormal: normalise.
    exponent = 113;
    while ((mantissa & 0x400u) == 0) {
      mantissa <<= 1;
      --exponent;
    }
    bits = sign | (exponent << 23) | ((mantissa & 0x3FFu) << 13);
  } else {
    bits = sign;
  }
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

// Decodes 'count' little-endian elements of 'dtype' at 'data' into float32.
std::vector<float> decode(const std::string& dtype, const char* data, int64_t count) {
  std::vector<float> values(static_cast<size_t>(count));
  if (count == 0) return values;  // An empty tensor: no bytes to read (memcpy of null is UB).
  if (dtype == "F32") {
    std::memcpy(values.data(), data, values.size() * sizeof(float));  // Little-endian host.
    return values;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  const bool bf16 = dtype == "BF16";  // BF16 is the upper half of a float32.
  for (int64_t i = 0; i < count; ++i) {
    const auto half = static_cast<uint16_t>(bytes[2 * i] | bytes[2 * i + 1] << 8);
    if (bf16) {
      const uint32_t bits = uint32_t{half} << 16;
      std::memcpy(&values[i], &bits, sizeof(float));
    } else {
      values[i] = half_to_float(half);
    }
  }
  return values;
}

int64_t dtype_size(const std::string& dtype, const std::string& source, const std::string& name) {
  if (dtype == "F32") return 4;
  if (dtype == "F16" || dtype == "BF16") return 2;
  throw SafetensorsError(Reason::kUnsupportedDtype, source + ": tensor '" + name + "' has dtype " +
                                                        dtype + "; only F32, F16 and BF16 load");
}

std::string shape_string(const std::vector<int64_t>& shape) {
  std::ostringstream out;
  out << '[';
  for (size_t i = 0; i < shape.size(); ++i) out << (i ? ", " : "") << shape[i];
  out << ']';
  return out.str();
}

int64_t element_count(const std::vector<int64_t>& shape) {
  int64_t count = 1;
  for (const int64_t d : shape) count *= d;
  return count;
}

// A validated tensor of the file: its dtype, shape and bytes.
struct FileTensor {
  std::string name;
  std::string dtype;
  std::vector<int64_t> shape;
  const char* data;
  int64_t count;
};

// The tensors of the safetensors content 'bytes', each checked to fit the data section.
std::vector<FileTensor> parse_tensors(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 8) {
    throw SafetensorsError(Reason::kTruncated, source + ": " + std::to_string(bytes.size()) +
                                                   " bytes, fewer than the 8-byte header length");
  }
  uint64_t header_size = 0;
  for (int i = 7; i >= 0; --i)
    header_size = header_size << 8 | static_cast<unsigned char>(bytes[i]);
  if (header_size > bytes.size() - 8) {
    throw SafetensorsError(Reason::kTruncated,
                           source + ": header length " + std::to_string(header_size) +
                               " exceeds the " + std::to_string(bytes.size() - 8) + " bytes left");
  }
  const std::string_view header = bytes.substr(8, header_size);
  const std::string_view data = bytes.substr(8 + header_size);
  std::vector<FileTensor> tensors;
  std::set<std::string> names;
  for (auto& [name, entry] : HeaderParser(header, source).parse()) {
    const int64_t size = dtype_size(entry.dtype, source, name);
    const int64_t count = element_count(entry.shape);
    const int64_t begin = entry.offsets[0], end = entry.offsets[1];
    if (begin > end || end > static_cast<int64_t>(data.size()) || end - begin != count * size) {
      throw SafetensorsError(Reason::kOffsetsOutOfRange,
                             source + ": tensor '" + name + "' data_offsets [" +
                                 std::to_string(begin) + ", " + std::to_string(end) + ") with " +
                                 entry.dtype + " shape " + shape_string(entry.shape) +
                                 " do not fit " + std::to_string(data.size()) + " data bytes");
    }
    if (!names.insert(name).second) {
      throw SafetensorsError(Reason::kMalformedHeader, source + ": tensor '" + name + "' repeated");
    }
    tensors.push_back({name, entry.dtype, entry.shape, data.data() + begin, count});
  }
  return tensors;
}

}  // namespace

SafetensorsError::SafetensorsError(Reason reason, const std::string& message)
    : std::runtime_error(message), reason_(reason) {}

void TensorMap::insert(const std::string& name, Tensor tensor) {
  assert(element_count(tensor.shape) == static_cast<int64_t>(tensor.values.size()));
  auto values = std::make_shared<const std::vector<float>>(std::move(tensor.values));
  tensors_[name] = TensorView{std::move(tensor.shape), std::span<const float>(*values)};
  owned_[name] = std::move(values);
}

void TensorMap::insert_view(const std::string& name, std::vector<int64_t> shape,
                            std::span<const float> values) {
  tensors_[name] = TensorView{std::move(shape), values};
  owned_.erase(name);
}

std::shared_ptr<const float> TensorMap::share(const std::string& name) const {
  const float* values = at(name).values.data();
  const auto owned = owned_.find(name);
  if (owned != owned_.end()) return std::shared_ptr<const float>(owned->second, values);
  return std::shared_ptr<const float>(file_, values);
}

const TensorView& TensorMap::at(const std::string& name) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) {
    throw SafetensorsError(Reason::kMissingTensor, source_ + ": no tensor '" + name + "'");
  }
  return it->second;
}

const TensorView& TensorMap::at(const std::string& name, const std::vector<int64_t>& shape) const {
  const TensorView& tensor = at(name);
  if (tensor.shape != shape) {
    throw SafetensorsError(Reason::kShapeMismatch, source_ + ": tensor '" + name + "' has shape " +
                                                       shape_string(tensor.shape) + ", expected " +
                                                       shape_string(shape));
  }
  return tensor;
}

void TensorMap::release(const std::string& name) const {
  if (!file_) return;
  const std::span<const float> values = at(name).values;
  file_->release(values.data(), values.size_bytes());
}

void TensorMap::populate(const std::string& name) const {
  if (!file_) return;
  const std::span<const float> values = at(name).values;
  file_->populate(values.data(), values.size_bytes());
}

TensorMap parse_safetensors(std::string_view bytes, const std::string& source) {
  TensorMap map(source);
  for (FileTensor& t : parse_tensors(bytes, source)) {
    map.insert(t.name, Tensor{std::move(t.shape), decode(t.dtype, t.data, t.count)});
  }
  return map;
}

TensorMap read_safetensors(const std::filesystem::path& path) {
  auto file = std::make_shared<const MappedFile>(path);
  TensorMap map(path.string());
  for (FileTensor& t : parse_tensors(file->bytes(), path.string())) {
    if (t.dtype == "F32" && reinterpret_cast<uintptr_t>(t.data) % alignof(float) == 0) {
      map.insert_view(t.name, std::move(t.shape),
                      {reinterpret_cast<const float*>(t.data), static_cast<size_t>(t.count)});
    } else {  // Converted, or copied to an aligned place (a writer that did not pad the header).
      map.insert(t.name, Tensor{std::move(t.shape), decode(t.dtype, t.data, t.count)});
    }
  }
  map.file_ = std::move(file);
  return map;
}

}  // namespace vlpg
