// The elas-soc driver: one frame through the accelerators the way the board
// runs it — frame buffer to the support core by DMA, its records back, the
// host stages H1..H4 (the reference model's own code), then frame buffer,
// prior and grid masks to the dense core and its disparities back.
//
// It talks to the hardware only through a Platform (platform.hpp): named
// register windows, DMA buffers, interrupt lines, a clock. The same code
// runs against the simulated SoC (verif/soc) and against UIO on the board.
#pragma once

#include <chrono>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "elas/driver/axi_dma.hpp"
#include "elas/driver/platform.hpp"
#include "elas/pipeline.hpp"
#include "elas/regs.hpp"

namespace elas::driver {

// A core reported an error bit, a pass timed out, or the hardware does not
// match what the pipeline needs. The message names the device, the pass or
// the register.
class HardwareError : public PlatformError {
 public:
  using PlatformError::PlatformError;
};

// The devices of one accelerator pair (names as in the device tree; see
// docs/driver.md).
struct PairDevices {
  std::string support, dense;                   // the cores' register windows and interrupts
  std::string dma_support, dma_dense, dma_grid; // their AXI DMAs
  std::string buffer_pool;                      // prefix of the pair's DMA buffer names
  static PairDevices of(int pair);
};

// What a core reports about itself (read-only registers).
struct CoreInfo {
  std::string device;
  std::uint32_t id = 0, version = 0, max_width = 0, max_height = 0, num_disp = 0, window = 0;
  std::uint32_t param_a = 0, param_b = 0;
};

// The counters of one accelerator pass.
struct PassStats {
  std::string core;
  std::uint32_t cycles = 0, in_stalls = 0, out_stalls = 0, frames = 0, points = 0;
  double ms = 0;  // platform time from arming the DMAs to the completion interrupt
};

// One DMA transfer of a frame.
struct DmaTransfer {
  std::string channel;  // "<device> MM2S" / "<device> S2MM"
  std::uint64_t bytes = 0;
};

struct FrameStats {
  PassStats support, dense;
  std::vector<DmaTransfer> dma;
  std::uint64_t dma_bytes() const;
};

struct DriverResult {
  PipelineResult pipeline;  // as the reference model returns it (minus the maps internal to the cores)
  FrameStats stats;
};

struct DriverOptions {
  int pair = 0;
  // Longest wait for a pass's completion interrupt, on the platform's clock.
  std::chrono::microseconds timeout = std::chrono::milliseconds(500);
};

class ElasDriver {
 public:
  explicit ElasDriver(Platform& platform, DriverOptions options = {});

  // Reads both cores' ID, VERSION and synthesis parameters and refuses a
  // core that is not what the driver drives (HardwareError naming the
  // register and both values).
  void open();
  const CoreInfo& support_info() const { return support_info_; }
  const CoreInfo& dense_info() const { return dense_info_; }
  // The pipeline parameters with the synthesis part taken from the cores
  // (D, MaxWidth, MaxHeight, INCON_WIN, ...), the run-time part as given.
  PipelineParams adopt_hardware(PipelineParams p) const;

  // Checks the parameters against the cores (windows, D, INCON_WIN, the
  // maxima of the run-time registers) and keeps them for run_frame, which
  // writes them through elas/regs.hpp at the next frame.
  void configure(const PipelineParams& p);

  // One frame. Throws HardwareError / DmaError on any error or timeout,
  // after resetting the cores and DMAs (recover()) so the next frame runs
  // clean. `in.left`, `in.right` and `in.triangulate` as for run_pipeline.
  DriverResult run_frame(const PipelineInputs& in);

  // Resets every DMA (DMACR.Reset), then soft-resets both cores
  // (CTRL.SOFT_RESET).
  void recover();

 private:
  struct Buffers {
    int width = 0, height = 0;
    DmaBuffer frame, records, grid, disp;
  };
  CoreInfo read_info(const std::string& device, std::uint32_t expected_id);
  void check_frame(int width, int height) const;
  void ensure_buffers(int width, int height);
  void write_registers(RegisterWindow& core, const std::vector<RegWrite>& regs);
  void start_core(RegisterWindow& core, const char* pass);
  void wait_pass(const std::string& irq_device, RegisterWindow& core, const char* pass,
                 std::initializer_list<std::pair<AxiDma*, DmaChannel>> channels);
  void check_core_status(RegisterWindow& core, const char* pass);
  void wait_mm2s_done(AxiDma& dma, const char* pass);
  PassStats read_counters(RegisterWindow& core);
  std::vector<std::uint32_t> support_pass(const PipelineResult& r, FrameStats& st);
  void dense_pass(PipelineResult& r, FrameStats& st);
  void soft_reset(RegisterWindow& core);

  Platform& platform_;
  DriverOptions options_;
  PairDevices dev_;
  RegisterWindow& support_;
  RegisterWindow& dense_;
  AxiDma dma_support_, dma_dense_, dma_grid_;
  CoreInfo support_info_, dense_info_;
  bool opened_ = false;
  std::optional<PipelineParams> params_;
  Buffers buf_;
};

}  // namespace elas::driver
