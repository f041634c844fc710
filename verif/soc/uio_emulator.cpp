#include "uio_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace elas::soc {
namespace {

// Cycles the clock thread runs per turn: short, so that a register access
// waits little for the model.
constexpr std::uint64_t kBatch = 64;

int open_or_throw(const std::string& file, int flags) {
  const int fd = ::open(file.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw driver::PlatformError("uio emulator: cannot open " + file + " (" + std::strerror(errno) + ")");
  return fd;
}

}  // namespace

struct UioEmulator::Node {
  std::string node, device;
  int fd = -1, irq_fd = -1, unmask_fd = -1;
  std::uint8_t* map = nullptr;
  std::size_t map_bytes = 0;
  std::uint8_t* regs = nullptr;  // the window inside the mapping
  std::size_t size = 0;
  bool has_irq = false, enabled = true;  // uio_pdrv_genirq enables the line at probe
  std::uint32_t count = 0;
  ~Node() {
    if (map) ::munmap(map, map_bytes);
    for (int f : {fd, irq_fd, unmask_fd})
      if (f >= 0) ::close(f);
  }
  volatile std::uint32_t* word(std::uint32_t offset) const {
    if (offset % 4 != 0 || offset + 4 > size)
      throw driver::PlatformError("uio emulator: " + device + " offset " + std::to_string(offset) + " outside its map");
    return reinterpret_cast<volatile std::uint32_t*>(regs + offset);
  }
};

UioEmulator::UioEmulator(elas::testing::FakeUioTree& tree, SimConfig cfg) : soc_(cfg) {
  const std::vector<std::string> irq_devices = soc_.irq_devices();
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  for (const std::string& n : tree.nodes()) {
    const elas::testing::FakeUio& u = tree.uio(n);
    try {
      soc_.window(u.name);
    } catch (const driver::PlatformError&) {
      continue;  // not a device of the SoC
    }
    auto nd = std::make_unique<Node>();
    nd->node = n;
    nd->device = u.name;
    nd->fd = open_or_throw(tree.file("/dev/" + n), O_RDWR);
    const std::size_t start = static_cast<std::size_t>(u.map) * page;
    nd->map_bytes = (u.offset + u.size + page - 1) / page * page;
    void* p = ::mmap(nullptr, nd->map_bytes, PROT_READ | PROT_WRITE, MAP_SHARED, nd->fd, static_cast<off_t>(start));
    if (p == MAP_FAILED) throw driver::PlatformError("uio emulator: mmap of /dev/" + n + " failed");
    nd->map = static_cast<std::uint8_t*>(p);
    nd->regs = nd->map + u.offset;
    nd->size = u.size;
    for (const auto& d : irq_devices) nd->has_irq = nd->has_irq || d == u.name;
    if (nd->has_irq) {
      nd->irq_fd = open_or_throw(tree.file("/dev/" + n + ".irq"), O_RDWR | O_NONBLOCK);
      nd->unmask_fd = open_or_throw(tree.file("/dev/" + n + ".unmask"), O_RDWR | O_NONBLOCK);
    }
    by_name_[n] = nd.get();
    nodes_.push_back(std::move(nd));
  }
  for (const auto& b : tree.udmabufs()) {
    const int fd = open_or_throw(tree.file("/dev/" + b.name), O_RDWR);
    void* p = ::mmap(nullptr, b.size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    ::close(fd);
    if (p == MAP_FAILED) throw driver::PlatformError("uio emulator: mmap of /dev/" + b.name + " failed");
    buffers_.push_back({static_cast<std::uint8_t*>(p), b.size});
    soc_.memory().map_external(b.phys, static_cast<std::uint8_t*>(p), b.size);
  }
  clock_ = std::thread([this] { run(); });
}

UioEmulator::~UioEmulator() {
  stop();
  for (const auto& [p, n] : buffers_) ::munmap(p, n);
}

void UioEmulator::stop() {
  stop_ = true;
  if (clock_.joinable()) clock_.join();
}

UioEmulator::Node& UioEmulator::node(const std::string& name) {
  const auto it = by_name_.find(name);
  if (it == by_name_.end()) throw driver::PlatformError("uio emulator: " + name + " is no device of the SoC");
  return *it->second;
}

void UioEmulator::check_clock() const {
  if (failed_) std::rethrow_exception(failed_);
}

void UioEmulator::before_read(const std::string& name, std::uint32_t offset) {
  Node& n = node(name);
  ++bus_waiting_;
  std::lock_guard<std::mutex> l(mu_);
  --bus_waiting_;
  check_clock();
  *n.word(offset) = soc_.window(n.device).read32(offset);
}

void UioEmulator::after_write(const std::string& name, std::uint32_t offset) {
  Node& n = node(name);
  ++bus_waiting_;
  std::lock_guard<std::mutex> l(mu_);
  --bus_waiting_;
  check_clock();
  const std::uint32_t v = *n.word(offset);
  soc_.window(n.device).write32(offset, v);
  // What the register reads back is the model's business: the word keeps
  // the written value only until the next read refreshes it.
}

void UioEmulator::deliver() {
  for (auto& n : nodes_) {
    if (!n->has_irq) continue;
    std::uint32_t w = 0;
    while (::read(n->unmask_fd, &w, 4) == 4) n->enabled = w != 0;
    if (!n->enabled || !soc_.irq_asserted(n->device)) continue;
    // uio_pdrv_genirq: the handler masks the line and counts the event.
    n->enabled = false;
    ++n->count;
    if (::write(n->irq_fd, &n->count, 4) != 4)
      throw driver::PlatformError("uio emulator: writing the event count of " + n->node + " failed");
    ++interrupts_;
  }
}

void UioEmulator::run() {
  std::vector<pollfd> unmask;
  for (auto& n : nodes_)
    if (n->has_irq) unmask.push_back({n->unmask_fd, POLLIN, 0});
  while (!stop_) {
    bool busy = false;
    {
      std::lock_guard<std::mutex> l(mu_);
      try {
        deliver();
        busy = soc_.busy();
        if (busy) soc_.advance(kBatch);
      } catch (...) {
        // The next register access reports it; no interrupt comes.
        failed_ = std::current_exception();
        return;
      }
    }
    if (!busy) {
      // Every clock group gated: nothing changes before a register access
      // or an unmask.
      ::poll(unmask.data(), unmask.size(), 1);
    }
    // Register accesses first: the driver thread must not starve.
    while (bus_waiting_.load() > 0 && !stop_) std::this_thread::yield();
  }
}

}  // namespace elas::soc
