#include "elas/driver/uio_platform.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <sstream>

namespace elas::driver {
namespace {

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%llX", static_cast<unsigned long long>(v));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string errno_text() { return std::strerror(errno); }

// A sysfs attribute: its first line, trimmed. Throws naming the file.
std::string read_attr(const std::string& file) {
  std::ifstream f(file);
  if (!f) throw PlatformError(file + ": cannot read (" + errno_text() + ")");
  std::string line;
  std::getline(f, line);
  return trim(line);
}

// A number as sysfs prints it: "0x43c00000", "4096".
std::uint64_t read_number(const std::string& file) {
  const std::string s = read_attr(file);
  if (s.empty()) throw PlatformError(file + ": empty, expected a number");
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 0);
  if (errno != 0 || end == s.c_str() || *end != '\0')
    throw PlatformError(file + ": '" + s + "' is not a number");
  return v;
}

void write_attr(const std::string& file, const std::string& value) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);  // as the shell's echo 1 > attr
  if (fd < 0) throw PlatformError(file + ": cannot open for writing (" + errno_text() + ")");
  const ssize_t n = ::write(fd, value.data(), value.size());
  const int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(value.size()))
    throw PlatformError(file + ": writing '" + value + "' failed (" + std::strerror(err) + ")");
}

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Fd& operator=(Fd&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_ = -1;
};

Fd open_file(const std::string& file, int flags, const std::string& what) {
  const int fd = ::open(file.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw PlatformError(what + ": cannot open " + file + " (" + errno_text() + ")");
  return Fd(fd);
}

// mmap of [offset, offset + bytes) of a file; unmapped on destruction.
class Mapping {
 public:
  Mapping() = default;
  Mapping(int fd, std::size_t bytes, off_t offset, const std::string& what) : bytes_(bytes) {
    void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);
    if (p == MAP_FAILED)
      throw PlatformError(what + ": mmap of " + std::to_string(bytes) + " bytes at offset " +
                          hex(static_cast<std::uint64_t>(offset)) + " failed (" + errno_text() + ")");
    base_ = static_cast<std::uint8_t*>(p);
  }
  Mapping(Mapping&& o) noexcept : base_(o.base_), bytes_(o.bytes_) { o.base_ = nullptr; }
  Mapping& operator=(Mapping&& o) noexcept {
    std::swap(base_, o.base_);
    std::swap(bytes_, o.bytes_);
    return *this;
  }
  ~Mapping() {
    if (base_) ::munmap(base_, bytes_);
  }
  std::uint8_t* base() const { return base_; }

 private:
  std::uint8_t* base_ = nullptr;
  std::size_t bytes_ = 0;
};

std::size_t page_size() { return static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)); }

std::size_t round_up(std::size_t v, std::size_t a) { return (v + a - 1) / a * a; }

constexpr std::size_t kBufferAlign = 4096;
// Cache maintenance works on whole lines (the A9's L1/L2 lines are 32
// bytes); 64 keeps a range off its neighbours' lines on any ARMv7.
constexpr std::size_t kCacheLine = 64;

}  // namespace

// ---- configuration ---------------------------------------------------------------------

UioConfig UioConfig::parse(const std::string& text, const std::string& origin) {
  UioConfig c;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = origin + ":" + std::to_string(n) + ": ";
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw PlatformError(where + "expected 'key = value', got '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    if (value.empty()) throw PlatformError(where + "'" + key + "' has no value");
    std::istringstream kw(key);
    std::string word, arg, extra;
    kw >> word >> arg >> extra;
    if (!extra.empty()) throw PlatformError(where + "unexpected '" + extra + "' in '" + key + "'");
    if (word == "root" && arg.empty()) {
      c.root = value;
    } else if (word == "sync" && arg.empty()) {
      if (value == "sysfs") c.sync = Sync::kSysfs;
      else if (value == "o_sync") c.sync = Sync::kOSync;
      else throw PlatformError(where + "sync is 'sysfs' or 'o_sync', not '" + value + "'");
    } else if (word == "uio" && !arg.empty()) {
      const auto colon = value.find(':');
      c.uio_names[arg] = value.substr(0, colon);
      if (colon != std::string::npos) {
        const std::string m = value.substr(colon + 1);
        char* end = nullptr;
        const long idx = std::strtol(m.c_str(), &end, 10);
        if (m.empty() || *end != '\0' || idx < 0 || idx > 4)
          throw PlatformError(where + "map index '" + m + "' is not 0..4");
        c.uio_maps[arg] = static_cast<int>(idx);
      }
    } else if (word == "udmabuf" && !arg.empty()) {
      c.udmabuf_names[arg] = value;
    } else {
      throw PlatformError(where + "unknown setting '" + key + "' (root, sync, uio <device>, udmabuf <pool>)");
    }
  }
  return c;
}

UioConfig UioConfig::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw PlatformError(path + ": cannot read the UIO configuration (" + errno_text() + ")");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), path);
}

// ---- devices ---------------------------------------------------------------------------

struct UioPlatform::Device {
  std::string name, node, uio_name;
  Fd fd;            // /dev/uioN: map and (on the board) interrupts
  Fd irq_in, irq_out;  // stand-in FIFOs, or -1
  Mapping map;
  std::size_t size = 0;
  std::unique_ptr<Window> window;
  std::uint32_t count = 0;  // last event count seen
  UioIrqCounters counters;
  int in_fd() const { return irq_in.get() >= 0 ? irq_in.get() : fd.get(); }
  int out_fd() const { return irq_out.get() >= 0 ? irq_out.get() : fd.get(); }
};

class UioPlatform::Window : public RegisterWindow {
 public:
  Window(const Device& d, std::uint8_t* regs, UioBusMonitor* monitor)
      : name_(d.name), node_(d.node), size_(d.size), regs_(regs), monitor_(monitor) {}
  std::uint32_t read32(std::uint32_t offset) override {
    volatile std::uint32_t* r = reg(offset);
    if (monitor_) monitor_->before_read(node_, offset);
    return *r;
  }
  void write32(std::uint32_t offset, std::uint32_t value) override {
    volatile std::uint32_t* r = reg(offset);
    *r = value;
    if (monitor_) monitor_->after_write(node_, offset);
  }
  const std::string& name() const override { return name_; }

 private:
  volatile std::uint32_t* reg(std::uint32_t offset) const {
    if (offset % 4 != 0 || static_cast<std::size_t>(offset) + 4 > size_)
      throw PlatformError(name_ + ": register offset " + hex(offset) + " outside its " + hex(size_) +
                          "-byte UIO map (" + node_ + ") or not word aligned");
    return reinterpret_cast<volatile std::uint32_t*>(regs_ + offset);
  }
  std::string name_, node_;
  std::size_t size_;
  std::uint8_t* regs_;
  UioBusMonitor* monitor_;
};

UioPlatform::UioPlatform(UioConfig cfg) : cfg_(std::move(cfg)) {
  const std::string dir = path("/sys/class/uio");
  DIR* d = ::opendir(dir.c_str());
  if (!d)
    throw PlatformError(dir + ": cannot list UIO devices (" + errno_text() +
                        "); the kernel needs CONFIG_UIO_PDRV_GENIRQ and bootargs uio_pdrv_genirq.of_id=generic-uio");
  for (;;) {
    errno = 0;
    const dirent* e = ::readdir(d);
    if (!e) break;
    const std::string n = e->d_name;
    if (n.rfind("uio", 0) != 0) continue;
    nodes_.push_back({n, read_attr(dir + "/" + n + "/name")});
  }
  const int err = errno;  // 0 at the end of the directory
  ::closedir(d);
  if (err != 0) throw PlatformError(dir + ": listing UIO devices failed (" + std::strerror(err) + ")");
  std::sort(nodes_.begin(), nodes_.end(), [](const UioNode& a, const UioNode& b) {
    return a.node.size() != b.node.size() ? a.node.size() < b.node.size() : a.node < b.node;
  });
}

UioPlatform::~UioPlatform() = default;

std::string UioPlatform::path(const std::string& p) const {
  if (cfg_.root.empty() || cfg_.root == "/") return p;
  return (cfg_.root.back() == '/' ? cfg_.root.substr(0, cfg_.root.size() - 1) : cfg_.root) + p;
}

std::string UioPlatform::node_of(const std::string& device) const {
  const auto it = cfg_.uio_names.find(device);
  const std::string want = it == cfg_.uio_names.end() ? device : it->second;
  std::vector<std::string> hits;
  for (const auto& n : nodes_)
    if (n.name == want) hits.push_back(n.node);
  const std::string label = want == device ? device : device + " (UIO name " + want + ")";
  if (hits.size() > 1) {
    std::string list;
    for (const auto& h : hits) list += (list.empty() ? "" : ", ") + h;
    throw PlatformError(label + ": " + std::to_string(hits.size()) + " UIO devices carry this name (" + list +
                        "); the device tree must name each node once");
  }
  if (hits.empty()) {
    std::string found;
    for (const auto& n : nodes_) found += (found.empty() ? "" : ", ") + n.name + " (" + n.node + ")";
    throw PlatformError(label + ": no UIO device of this name in " + path("/sys/class/uio") + " (found: " +
                        (found.empty() ? "none" : found) +
                        "); is the bitstream loaded and the device tree's generic-uio node present?");
  }
  return hits.front();
}

UioPlatform::Device& UioPlatform::device(const std::string& name) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = devices_.find(name);
  if (it != devices_.end()) return *it->second;

  auto d = std::make_unique<Device>();
  d->name = name;
  d->node = node_of(name);
  const auto mi = cfg_.uio_maps.find(name);
  const int map = mi == cfg_.uio_maps.end() ? 0 : mi->second;
  const std::string sys = path("/sys/class/uio/" + d->node);
  const std::string mdir = sys + "/maps/map" + std::to_string(map);
  const std::string label = name + " (" + d->node + " map" + std::to_string(map) + ")";
  const std::uint64_t addr = read_number(mdir + "/addr");
  d->size = read_number(mdir + "/size");
  // `offset`: where the registers start inside the first mapped page (a
  // reg that is not page aligned); older kernels do not have it.
  std::uint64_t in_page = 0;
  if (std::ifstream(mdir + "/offset").good()) in_page = read_number(mdir + "/offset");
  else in_page = addr % page_size();
  if (d->size < 4) throw PlatformError(label + ": map size " + hex(d->size) + " holds no register");
  const std::size_t span = round_up(in_page + d->size, page_size());
  d->fd = open_file(path("/dev/" + d->node), O_RDWR | O_SYNC, label);
  d->map = Mapping(d->fd.get(), span, static_cast<off_t>(map) * static_cast<off_t>(page_size()), label);
  d->window = std::make_unique<Window>(*d, d->map.base() + in_page, cfg_.monitor);
  if (cfg_.fifo_interrupts) {
    d->irq_in = open_file(path("/dev/" + d->node + ".irq"), O_RDWR | O_NONBLOCK, label + " interrupt stand-in");
    d->irq_out = open_file(path("/dev/" + d->node + ".unmask"), O_RDWR | O_NONBLOCK, label + " interrupt stand-in");
  }
  // The count so far, so that the first event is checked like the others.
  const std::string ev = sys + "/event";
  if (std::ifstream(ev).good()) d->count = static_cast<std::uint32_t>(read_number(ev));
  Device& ref = *d;
  devices_[name] = std::move(d);
  return ref;
}

RegisterWindow& UioPlatform::window(const std::string& device_name) { return *device(device_name).window; }

UioIrqCounters UioPlatform::irq_counters(const std::string& device_name) {
  Device& d = device(device_name);
  std::lock_guard<std::mutex> lock(mu_);
  return d.counters;
}

// ---- interrupts ------------------------------------------------------------------------

namespace {

// Reads one 32-bit event count; false if none is pending (non-blocking fd).
bool read_count(int fd, std::uint32_t& count, const std::string& what) {
  for (;;) {
    const ssize_t n = ::read(fd, &count, sizeof count);
    if (n == static_cast<ssize_t>(sizeof count)) return true;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return false;
    throw PlatformError(what + ": reading the interrupt count returned " + std::to_string(n) + " (" +
                        (n < 0 ? errno_text() : std::string("expected 4 bytes")) + ")");
  }
}

bool readable_now(int fd) {
  pollfd p{fd, POLLIN, 0};
  for (;;) {
    const int r = ::poll(&p, 1, 0);
    if (r >= 0) return r > 0 && (p.revents & POLLIN);
    if (errno != EINTR) return false;
  }
}

}  // namespace

bool UioPlatform::wait_irq(const std::string& device_name, std::chrono::microseconds timeout) {
  return wait_any({device_name}, timeout) == 0;
}

int UioPlatform::wait_any(const std::vector<std::string>& names, std::chrono::microseconds timeout) {
  if (names.empty()) throw PlatformError("wait_any: no device to wait for");
  std::vector<Device*> devs;
  for (const auto& n : names) devs.push_back(&device(n));
  const std::uint64_t deadline = now_ns() + static_cast<std::uint64_t>(timeout.count()) * 1000;

  // Each line is level-triggered and the kernel masks it after every event,
  // so an event that arrived while nobody waited (a late one after a
  // timeout, or one that fired during another device's wait) is drained and
  // the line re-enabled: if it is still asserted it fires again at once,
  // if it was cleared meanwhile (a recovered device) nothing stale remains.
  for (Device* d : devs) {
    std::uint32_t c = 0;
    if (readable_now(d->in_fd()) && read_count(d->in_fd(), c, d->name)) {
      d->counters.drained += c - d->count;
      d->count = c;
    }
    const std::uint32_t one = 1;
    if (::write(d->out_fd(), &one, sizeof one) != static_cast<ssize_t>(sizeof one))
      throw PlatformError(d->name + " (" + d->node + "): enabling the interrupt failed (" + errno_text() + ")");
  }

  std::vector<pollfd> fds;
  for (Device* d : devs) fds.push_back({d->in_fd(), POLLIN, 0});
  for (;;) {
    // The time left, recomputed for every call (an interrupted or
    // duplicate-event poll must not restart the full timeout).
    const std::uint64_t now = now_ns();
    const std::uint64_t left_ns = now >= deadline ? 0 : deadline - now;
    const int ms = static_cast<int>(std::min<std::uint64_t>((left_ns + 999999) / 1000000, 1u << 30));
    for (auto& f : fds) f.revents = 0;
    const int r = ::poll(fds.data(), fds.size(), ms);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw PlatformError(devs.front()->name + ": poll failed (" + errno_text() + ")");
    }
    // The first device with a new count is the answer; the others stay
    // unread (the next wait drains them and re-enables their lines, which
    // fire again if still asserted), so every event is taken once.
    for (std::size_t i = 0; i < devs.size(); ++i) {
      if (!(fds[i].revents & POLLIN)) {
        if (fds[i].revents & (POLLERR | POLLHUP | POLLNVAL))
          throw PlatformError(devs[i]->name + " (" + devs[i]->node + "): interrupt node reports an error");
        continue;
      }
      Device& d = *devs[i];
      std::uint32_t c = 0;
      if (!read_count(d.in_fd(), c, d.name)) continue;
      const std::uint32_t delta = c - d.count;
      d.count = c;
      if (delta == 0) {
        ++d.counters.duplicates;  // the same count again is no new interrupt
        continue;
      }
      d.counters.missed += delta - 1;
      ++d.counters.waits;
      return static_cast<int>(i);
    }
    if (now_ns() >= deadline) {
      for (Device* d : devs) ++d->counters.timeouts;
      return -1;
    }
  }
}

std::uint64_t UioPlatform::now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
          .count());
}

// ---- DMA buffers -----------------------------------------------------------------------

struct UioPlatform::Pool {
  std::string name, device, sysdir;
  Fd fd;
  Mapping map;
  std::uint64_t phys = 0;
  std::size_t size = 0, next = 0;
  std::vector<DmaBuffer> buffers;
  std::mutex sync_mu;
};

UioPlatform::Pool& UioPlatform::pool(const std::string& pool_name) {
  // The caller holds mu_.
  auto it = pools_.find(pool_name);
  if (it != pools_.end()) return *it->second;
  auto p = std::make_unique<Pool>();
  p->name = pool_name;
  const auto ni = cfg_.udmabuf_names.find(pool_name);
  p->device = ni == cfg_.udmabuf_names.end() ? pool_name : ni->second;
  p->sysdir = path("/sys/class/u-dma-buf/" + p->device);
  const std::string label = "u-dma-buf " + p->device;
  if (!std::ifstream(p->sysdir + "/phys_addr").good())
    throw PlatformError(label + ": " + p->sysdir +
                        "/phys_addr not found; the device tree needs a u-dma-buf node with device-name = \"" +
                        p->device + "\" (docs/board.md)");
  p->phys = read_number(p->sysdir + "/phys_addr");
  p->size = read_number(p->sysdir + "/size");
  if (p->size == 0) throw PlatformError(label + ": size is 0");
  const int flags = O_RDWR | (cfg_.sync == UioConfig::Sync::kOSync ? O_SYNC : 0);
  p->fd = open_file(path("/dev/" + p->device), flags, label);
  p->map = Mapping(p->fd.get(), p->size, 0, label);
  Pool& ref = *p;
  pools_[pool_name] = std::move(p);
  return ref;
}

DmaBuffer UioPlatform::buffer(const std::string& name, std::size_t bytes) {
  const auto slash = name.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == name.size())
    throw PlatformError(name + ": a buffer name is <u-dma-buf pool>/<part>");
  std::lock_guard<std::mutex> lock(mu_);
  Pool& p = pool(name.substr(0, slash));
  for (const auto& b : p.buffers)
    if (b.name == name && b.size >= bytes) return b;
  // A buffer that must grow gets new space after everything carved so far:
  // the old space may still be in a DMA's hands (the pipelined driver
  // works on two buffer sets), so nothing moves.
  const std::size_t size = round_up(std::max<std::size_t>(bytes, 1), kBufferAlign);
  if (p.next + size > p.size) {
    std::string carved;
    for (const auto& b : p.buffers)
      carved += (carved.empty() ? "" : ", ") + b.name.substr(slash + 1) + " " + std::to_string(b.size);
    throw PlatformError(name + ": needs " + std::to_string(size) + " bytes, but u-dma-buf " + p.device + " has " +
                        std::to_string(p.size) + " bytes with " + std::to_string(p.size - p.next) + " left (carved: " +
                        (carved.empty() ? "nothing" : carved) +
                        "); size the u-dma-buf for MaxWidth x MaxHeight as docs/board.md says");
  }
  DmaBuffer b{name, p.map.base() + p.next, p.phys + p.next, size};
  p.next += size;
  auto old = std::find_if(p.buffers.begin(), p.buffers.end(), [&](const DmaBuffer& x) { return x.name == name; });
  if (old != p.buffers.end()) *old = b;
  else p.buffers.push_back(b);
  return b;
}

void UioPlatform::sync(const DmaBuffer& b, std::size_t offset, std::size_t bytes, bool for_device) {
  if (cfg_.sync == UioConfig::Sync::kOSync || bytes == 0) return;
  const auto slash = b.name.find('/');
  Pool* p = nullptr;
  {
    std::lock_guard<std::mutex> lock(mu_);
    const auto it = pools_.find(b.name.substr(0, slash == std::string::npos ? 0 : slash));
    if (it == pools_.end()) throw PlatformError(b.name + ": not a buffer of this platform");
    p = it->second.get();
  }
  if (b.cpu < p->map.base() || b.cpu + b.size > p->map.base() + p->size || offset + bytes > b.size)
    throw PlatformError(b.name + ": sync range " + std::to_string(offset) + "+" + std::to_string(bytes) +
                        " outside the buffer");
  const std::size_t start = static_cast<std::size_t>(b.cpu - p->map.base()) + offset;
  const std::size_t lo = start / kCacheLine * kCacheLine;
  const std::size_t hi = std::min(p->size, round_up(start + bytes, kCacheLine));
  std::lock_guard<std::mutex> lock(p->sync_mu);  // the four writes are one request
  write_attr(p->sysdir + "/sync_offset", std::to_string(lo));
  write_attr(p->sysdir + "/sync_size", std::to_string(hi - lo));
  // DMA_TO_DEVICE = 1, DMA_FROM_DEVICE = 2
  write_attr(p->sysdir + "/sync_direction", for_device ? "1" : "2");
  write_attr(p->sysdir + (for_device ? "/sync_for_device" : "/sync_for_cpu"), "1");
}

void UioPlatform::sync_for_device(const DmaBuffer& b, std::size_t offset, std::size_t bytes) {
  sync(b, offset, bytes, true);
}

void UioPlatform::sync_for_cpu(const DmaBuffer& b, std::size_t offset, std::size_t bytes) {
  sync(b, offset, bytes, false);
}

}  // namespace elas::driver
