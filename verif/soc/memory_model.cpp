#include "memory_model.hpp"

namespace elas::soc {

MemoryModel::MemoryModel(std::uint64_t base, std::size_t size)
    // calloc: large blocks come zeroed from the kernel, pages only touched
    // when used, so a roomy window costs nothing.
    : base_(base), size_(size), mem_(static_cast<std::uint8_t*>(std::calloc(size, 1))) {
  if (!mem_) throw driver::PlatformError("memory model: cannot allocate " + std::to_string(size) + " bytes");
}

AxiResp MemoryModel::access(std::uint64_t addr, std::size_t bytes) const {
  if (addr < base_ || addr + bytes > base_ + size_ || addr + bytes < addr) return AxiResp::kDecErr;
  for (const auto& [a, n] : faulty_)
    if (addr < a + n && a < addr + bytes) return AxiResp::kSlvErr;
  return AxiResp::kOkay;
}

driver::DmaBuffer MemoryModel::buffer(const std::string& name, std::size_t bytes) {
  for (auto& b : buffers_)
    if (b.name == name && b.size >= bytes) return b;
  const std::size_t size = (bytes + 4095) / 4096 * 4096;
  if (next_ + size > size_)
    throw driver::PlatformError("memory model: buffer " + name + " of " + std::to_string(size) + " bytes does not fit (" +
                                std::to_string(size_ - next_) + " of " + std::to_string(size_) + " bytes left)");
  driver::DmaBuffer b{name, mem_.get() + next_, base_ + next_, size};
  next_ += size;
  ++allocations_;
  for (auto& old : buffers_)
    if (old.name == name) {
      old = b;
      return b;
    }
  buffers_.push_back(b);
  return b;
}

}  // namespace elas::soc
