#include "elas/driver/platform.hpp"

#include <algorithm>

namespace elas::driver {

int Platform::wait_any(const std::vector<std::string>& devices, std::chrono::microseconds timeout) {
  if (devices.empty()) throw PlatformError("wait_any: no device to wait for");
  // Slices short against a pass, long against a register access.
  constexpr std::chrono::microseconds kSlice(200);
  const std::uint64_t deadline = now_ns() + static_cast<std::uint64_t>(timeout.count()) * 1000;
  for (;;) {
    for (std::size_t i = 0; i < devices.size(); ++i)
      if (wait_irq(devices[i], std::chrono::microseconds(0))) return static_cast<int>(i);
    const std::uint64_t now = now_ns();
    if (now >= deadline) return -1;
    const auto left = std::chrono::microseconds((deadline - now + 999) / 1000);
    if (wait_irq(devices.front(), std::min(kSlice, left))) return 0;
  }
}

}  // namespace elas::driver
