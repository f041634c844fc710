// What the hardware offers the driver, and nothing more: named register
// windows, DMA-able buffers, interrupt lines and a clock. The driver is
// written against this interface only; the simulated SoC (verif/soc) and
// the board's UIO + u-dma-buf backend implement it, so the driver cannot
// tell which one it runs on.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace elas::driver {

// Anything the platform or the hardware behind it refuses or fails at.
class PlatformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A device's register window: 32-bit accesses at byte offsets.
class RegisterWindow {
 public:
  virtual ~RegisterWindow() = default;
  virtual std::uint32_t read32(std::uint32_t offset) = 0;
  virtual void write32(std::uint32_t offset, std::uint32_t value) = 0;
  virtual const std::string& name() const = 0;
};

// Memory a DMA can reach: a CPU mapping and the bus address the DMA uses.
// The platform owns the memory; the handle stays valid as long as the
// platform does.
struct DmaBuffer {
  std::string name;
  std::uint8_t* cpu = nullptr;
  std::uint64_t phys = 0;
  std::size_t size = 0;
};

class Platform {
 public:
  virtual ~Platform() = default;

  // The register window of a device by name; throws PlatformError naming
  // the device when there is none.
  virtual RegisterWindow& window(const std::string& device) = 0;

  // A DMA buffer of at least `bytes` bytes, aligned to 64 bytes, reserved
  // for `name`. Asking again for the same name returns the same buffer if it
  // is large enough (and throws PlatformError otherwise, naming the buffer
  // and both sizes).
  virtual DmaBuffer buffer(const std::string& name, std::size_t bytes) = 0;
  // Cache maintenance: before a DMA reads [offset, offset + bytes) and
  // after a DMA wrote it.
  virtual void sync_for_device(const DmaBuffer& b, std::size_t offset, std::size_t bytes) = 0;
  virtual void sync_for_cpu(const DmaBuffer& b, std::size_t offset, std::size_t bytes) = 0;

  // Waits until the device's interrupt line is asserted (level; returns at
  // once if it already is) or `timeout` has passed on the platform's clock.
  // True if the line was asserted. The device's status must be cleared by
  // the caller before waiting for the next event.
  virtual bool wait_irq(const std::string& device, std::chrono::microseconds timeout) = 0;

  // The platform's time: nanoseconds since an arbitrary origin.
  virtual std::uint64_t now_ns() = 0;
};

}  // namespace elas::driver
