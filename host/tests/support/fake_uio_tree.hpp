// A fake /sys + /dev tree for UioPlatform tests: regular files stand for
// the UIO device nodes (mapped by the real code) and u-dma-buf devices,
// sysfs attributes are regular files, and each UIO node's interrupt comes
// through two FIFOs (UioConfig::fifo_interrupts). The directory is removed
// with the object.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace elas::testing {

struct FakeUio {
  std::string name;           // /sys/class/uio/uioN/name
  std::uint64_t addr = 0;     // maps/mapM/addr (physical)
  std::size_t size = 0x1000;  // maps/mapM/size
  std::size_t offset = 0;     // maps/mapM/offset: the registers' start inside the first page
  int map = 0;                // the map index (maps 0..map-1 get placeholder pages)
};

struct FakeUdmabuf {
  std::string name;
  std::uint64_t phys = 0;
  std::size_t size = 0;
};

class FakeUioTree {
 public:
  FakeUioTree();
  ~FakeUioTree();
  FakeUioTree(const FakeUioTree&) = delete;
  FakeUioTree& operator=(const FakeUioTree&) = delete;

  const std::string& root() const { return root_; }
  std::string file(const std::string& rel) const { return root_ + rel; }

  // Adds the next uioN; returns "uioN".
  std::string add_uio(const FakeUio& u);
  // /dev/<name> of `size` bytes and /sys/class/u-dma-buf/<name>/{phys_addr,size,sync_*}.
  void add_udmabuf(const std::string& name, std::uint64_t phys, std::size_t size);
  // The five devices of accelerator pair k at the board contract's window
  // sizes (cores 4 KiB, DMAs 64 KiB), with the cores' read-only registers
  // (ID, VERSION, MAX_WIDTH, ...) as a D = `num_disp` build shows them.
  void add_pair(int k, int num_disp = 128, int max_width = 2048, int max_height = 2047);

  // A register of a node's window as the device shows it (file offset
  // M * page + offset + reg), bypassing any mapping.
  void poke(const std::string& node, std::uint32_t reg, std::uint32_t value);
  std::uint32_t peek(const std::string& node, std::uint32_t reg) const;
  // The file offset of a node's register.
  std::size_t reg_file_offset(const std::string& node, std::uint32_t reg) const;
  const FakeUio& uio(const std::string& node) const;
  std::vector<std::string> nodes() const;
  const std::vector<FakeUdmabuf>& udmabufs() const { return udmabufs_; }

  std::string read(const std::string& rel) const;
  void write(const std::string& rel, const std::string& text) const;

 private:
  std::string root_;
  std::vector<FakeUio> uios_;
  std::vector<FakeUdmabuf> udmabufs_;
};

}  // namespace elas::testing
