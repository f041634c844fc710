#include "fake_uio_tree.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "elas/regmap_generated.hpp"

namespace elas::testing {
namespace fs = std::filesystem;
namespace {

std::size_t page() { return static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)); }
std::size_t round_up(std::size_t v, std::size_t a) { return (v + a - 1) / a * a; }

std::string hex(std::uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%08llx", static_cast<unsigned long long>(v));
  return s;
}

void must(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("fake uio tree: " + what);
}

}  // namespace

FakeUioTree::FakeUioTree() {
  const char* tmp = std::getenv("TMPDIR");
  std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/elas-fake-uio-XXXXXX";
  must(::mkdtemp(tmpl.data()) != nullptr, "mkdtemp " + tmpl);
  root_ = tmpl;
  fs::create_directories(root_ + "/sys/class/uio");
  fs::create_directories(root_ + "/sys/class/u-dma-buf");
  fs::create_directories(root_ + "/dev");
}

FakeUioTree::~FakeUioTree() {
  std::error_code ec;
  fs::remove_all(root_, ec);
}

void FakeUioTree::write(const std::string& rel, const std::string& text) const {
  std::ofstream f(file(rel), std::ios::trunc);
  f << text;
  must(static_cast<bool>(f), "write " + rel);
}

std::string FakeUioTree::read(const std::string& rel) const {
  std::ifstream f(file(rel));
  must(static_cast<bool>(f), "read " + rel);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string FakeUioTree::add_uio(const FakeUio& u) {
  const std::string node = "uio" + std::to_string(uios_.size());
  const std::string sys = "/sys/class/uio/" + node;
  fs::create_directories(file(sys + "/maps/map" + std::to_string(u.map)));
  write(sys + "/name", u.name + "\n");
  write(sys + "/event", "0\n");
  const std::string m = sys + "/maps/map" + std::to_string(u.map);
  write(m + "/addr", hex(u.addr) + "\n");
  write(m + "/size", hex(u.size) + "\n");
  write(m + "/offset", hex(u.offset) + "\n");
  // The node: maps 0..map, each whole pages; map M starts at M * page.
  const std::size_t bytes = static_cast<std::size_t>(u.map) * page() + round_up(u.offset + u.size, page());
  {
    std::ofstream f(file("/dev/" + node), std::ios::binary | std::ios::trunc);
    must(static_cast<bool>(f), "create /dev/" + node);
  }
  fs::resize_file(file("/dev/" + node), bytes);
  for (const char* fifo : {".irq", ".unmask"})
    must(::mkfifo(file("/dev/" + node + fifo).c_str(), 0600) == 0, "mkfifo /dev/" + node + fifo);
  uios_.push_back(u);
  return node;
}

void FakeUioTree::add_udmabuf(const std::string& name, std::uint64_t phys, std::size_t size) {
  const std::string sys = "/sys/class/u-dma-buf/" + name;
  fs::create_directories(file(sys));
  write(sys + "/phys_addr", hex(phys) + "\n");
  write(sys + "/size", std::to_string(size) + "\n");
  for (const char* a : {"sync_offset", "sync_size", "sync_direction", "sync_for_cpu", "sync_for_device"})
    write(sys + "/" + a, "0\n");
  write(sys + "/dma_coherent", "0\n");
  {
    std::ofstream f(file("/dev/" + name), std::ios::binary | std::ios::trunc);
    must(static_cast<bool>(f), "create /dev/" + name);
  }
  fs::resize_file(file("/dev/" + name), size);
  udmabufs_.push_back({name, phys, size});
}

const FakeUio& FakeUioTree::uio(const std::string& node) const {
  const int n = std::stoi(node.substr(3));
  must(node.rfind("uio", 0) == 0 && n >= 0 && n < static_cast<int>(uios_.size()), "no node " + node);
  return uios_[static_cast<std::size_t>(n)];
}

std::vector<std::string> FakeUioTree::nodes() const {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < uios_.size(); ++i) v.push_back("uio" + std::to_string(i));
  return v;
}

std::size_t FakeUioTree::reg_file_offset(const std::string& node, std::uint32_t reg) const {
  const FakeUio& u = uio(node);
  return static_cast<std::size_t>(u.map) * page() + u.offset + reg;
}

void FakeUioTree::poke(const std::string& node, std::uint32_t reg, std::uint32_t value) {
  const int fd = ::open(file("/dev/" + node).c_str(), O_RDWR);
  must(fd >= 0, "open /dev/" + node);
  const ssize_t n = ::pwrite(fd, &value, 4, static_cast<off_t>(reg_file_offset(node, reg)));
  ::close(fd);
  must(n == 4, "poke " + node);
}

std::uint32_t FakeUioTree::peek(const std::string& node, std::uint32_t reg) const {
  const int fd = ::open(file("/dev/" + node).c_str(), O_RDONLY);
  must(fd >= 0, "open /dev/" + node);
  std::uint32_t v = 0;
  const ssize_t n = ::pread(fd, &v, 4, static_cast<off_t>(reg_file_offset(node, reg)));
  ::close(fd);
  must(n == 4, "peek " + node);
  return v;
}

void FakeUioTree::add_pair(int k, int num_disp, int max_width, int max_height) {
  namespace r = elas::regmap;
  const std::string s = std::to_string(k);
  const std::uint64_t base = 0x43C00000ull + 0x100000ull * static_cast<unsigned>(k);
  const std::string sup = add_uio({"elas_support" + s, base, 0x1000});
  const std::string den = add_uio({"elas_dense" + s, base + 0x10000, 0x1000});
  add_uio({"elas_dma_support" + s, 0x40400000ull + 0x100000ull * static_cast<unsigned>(k), 0x10000});
  add_uio({"elas_dma_dense" + s, 0x40410000ull + 0x100000ull * static_cast<unsigned>(k), 0x10000});
  add_uio({"elas_dma_grid" + s, 0x40420000ull + 0x100000ull * static_cast<unsigned>(k), 0x10000});
  const auto mw = static_cast<std::uint32_t>(max_width), mh = static_cast<std::uint32_t>(max_height);
  const auto d = static_cast<std::uint32_t>(num_disp);
  for (const auto& [reg, v] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {r::REG_ID, r::ID_SUPPORT}, {r::REG_VERSION, r::VERSION}, {r::REG_MAX_WIDTH, mw},
           {r::REG_MAX_HEIGHT, mh}, {r::REG_NUM_DISP, d}, {r::REG_WINDOW, 9}, {r::REG_PARAM_A, 4},
           {r::REG_PARAM_B, 8}})
    poke(sup, reg, v);
  for (const auto& [reg, v] : std::vector<std::pair<std::uint32_t, std::uint32_t>>{
           {r::REG_ID, r::ID_DENSE}, {r::REG_VERSION, r::VERSION}, {r::REG_MAX_WIDTH, mw},
           {r::REG_MAX_HEIGHT, mh}, {r::REG_NUM_DISP, d}, {r::REG_WINDOW, 5}, {r::REG_PARAM_A, mw / 4},
           {r::REG_PARAM_B, 7}})
    poke(den, reg, v);
}

}  // namespace elas::testing
