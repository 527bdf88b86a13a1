#include "core/perception/clip/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "core/perception/clip/safetensors.h"

namespace vlpg {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw SafetensorsError(SafetensorsError::Reason::kUnreadable,
                         path.string() + ": " + what + ": " + std::strerror(errno));
}

// MADV_POPULATE_READ (Linux 5.14); older kernels answer EINVAL and the pages fault in as read.
#ifdef MADV_POPULATE_READ
constexpr int kMadvisePopulateRead = MADV_POPULATE_READ;
#else
constexpr int kMadvisePopulateRead = 22;
#endif

// Closes the descriptor when the constructor leaves (the mapping outlives it).
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) {
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) fail(path, "cannot open for reading");
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) fail(path, "cannot stat");
  size_ = static_cast<std::size_t>(info.st_size);
  if (size_ == 0) return;  // mmap refuses an empty length; an empty view needs no mapping.
  void* mapped = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, file.fd, 0);
  if (mapped == MAP_FAILED) fail(path, "cannot map");
  data_ = static_cast<const char*>(mapped);
  // The loaders read each tensor once, front to back.
  ::madvise(mapped, size_, MADV_SEQUENTIAL);
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), size_);
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

MappedFile& MappedFile::operator=(MappedFile&& other) noexcept {
  std::swap(data_, other.data_);
  std::swap(size_, other.size_);
  return *this;
}

bool MappedFile::clip(const void* data, std::size_t size, bool outward, std::uintptr_t& begin,
                      std::uintptr_t& end) const {
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto base = reinterpret_cast<std::uintptr_t>(data_);
  begin = reinterpret_cast<std::uintptr_t>(data);
  end = begin + size;
  if (data_ == nullptr || end <= base || begin >= base + size_) return false;
  begin = std::max(begin, base);
  end = std::min(end, base + size_);
  if (outward) {
    begin = begin / page * page;
    end = std::min((end + page - 1) / page * page, (base + size_ + page - 1) / page * page);
  } else {
    begin = (begin + page - 1) / page * page;
    end = end / page * page;
  }
  return begin < end;
}

void MappedFile::populate(const void* data, std::size_t size) const {
  std::uintptr_t begin = 0, end = 0;
  if (clip(data, size, true, begin, end)) {
    ::madvise(reinterpret_cast<void*>(begin), end - begin, kMadvisePopulateRead);
  }
}

void MappedFile::release(const void* data, std::size_t size) const {
  std::uintptr_t begin = 0, end = 0;
  // Whole pages inside the range only: a neighbour's bytes on a shared page stay resident.
  if (clip(data, size, false, begin, end)) {
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
  }
}

}  // namespace vlpg
