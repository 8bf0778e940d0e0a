#include "mapper/zero_pages.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <vector>

namespace odolab::mapper {
namespace {

std::size_t PageSize() {
  static const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  return page;
}

bool AllZero(const unsigned char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] != 0) return false;
  }
  return true;
}

}  // namespace

ZeroPageBytes::ZeroPageBytes(std::size_t bytes, Storage storage) : storage_(storage) {
  if (bytes == 0) return;
  const std::size_t page = PageSize();
  if (bytes > static_cast<std::size_t>(-1) - page) throw std::bad_alloc();
  const std::size_t mapped = (bytes + page - 1) / page * page;
  void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = p;
  bytes_ = bytes;
  mapped_ = mapped;
  if (storage_ == Storage::kDense) std::memset(data_, 0, bytes_);
}

ZeroPageBytes::~ZeroPageBytes() { Release(); }

void ZeroPageBytes::Release() {
  if (data_ != nullptr) munmap(data_, mapped_);
  data_ = nullptr;
  bytes_ = mapped_ = 0;
}

ZeroPageBytes::ZeroPageBytes(const ZeroPageBytes& other)
    : ZeroPageBytes(other.bytes_, other.storage_) {
  if (bytes_ == 0) return;
  const std::size_t page = PageSize();
  const std::size_t pages = mapped_ / page;
  // Pages never touched are not resident: skipped without reading them.
  std::vector<unsigned char> resident(pages, 1);
  if (mincore(other.data_, other.mapped_, resident.data()) != 0) {
    std::fill(resident.begin(), resident.end(), 1);
  }
  const auto* from = static_cast<const unsigned char*>(other.data_);
  auto* to = static_cast<unsigned char*>(data_);
  for (std::size_t k = 0; k < pages; ++k) {
    if ((resident[k] & 1) == 0) continue;
    const std::size_t begin = k * page;
    const std::size_t n = std::min(page, bytes_ - begin);
    if (!AllZero(from + begin, n)) std::memcpy(to + begin, from + begin, n);
  }
}

ZeroPageBytes& ZeroPageBytes::operator=(const ZeroPageBytes& other) {
  if (this != &other) *this = ZeroPageBytes(other);
  return *this;
}

ZeroPageBytes::ZeroPageBytes(ZeroPageBytes&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      bytes_(std::exchange(other.bytes_, 0)),
      mapped_(std::exchange(other.mapped_, 0)),
      storage_(other.storage_) {}

ZeroPageBytes& ZeroPageBytes::operator=(ZeroPageBytes&& other) noexcept {
  if (this != &other) {
    Release();
    data_ = std::exchange(other.data_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
    mapped_ = std::exchange(other.mapped_, 0);
    storage_ = other.storage_;
  }
  return *this;
}

void ZeroPageBytes::Zero() {
  if (data_ == nullptr) return;
  // A private anonymous mapping reads as zero again after MADV_DONTNEED.
  if (storage_ == Storage::kDense || madvise(data_, mapped_, MADV_DONTNEED) != 0) {
    std::memset(data_, 0, bytes_);
  }
}

std::size_t ZeroPageBytes::ResidentBytes() const {
  if (data_ == nullptr) return 0;
  const std::size_t page = PageSize();
  std::vector<unsigned char> resident(mapped_ / page);
  if (mincore(data_, mapped_, resident.data()) != 0) return mapped_;
  std::size_t n = 0;
  for (const unsigned char r : resident) n += r & 1;
  return n * page;
}

}  // namespace odolab::mapper
