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

// One frame on its way through the accelerators in steps (pass start,
// completion, host stages), so that the pipelined runner
// (frame_pipeline.hpp) can interleave the steps of several frames. The
// buffer set of a pass is chosen by its caller: a support pass and a dense
// pass in flight at once must use different sets.
struct FrameJob {
  PipelineResult res;  // fills as the steps run (as run_frame returns it)
  FrameStats stats;
  int support_set = 0, dense_set = 0;
  std::uint64_t support_t0 = 0, dense_t0 = 0;  // platform time each pass was armed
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

  // Hands a finished frame's storage back (its frame buffer, record
  // stream, F4 and H2 points, triangles and grid masks): a later
  // start_support fills them again instead of allocating, so a stream of
  // frames touches no fresh memory (on this machine's VM a first touch
  // costs ~10-40 us per 4 KiB page, tens of ms per KITTI-size frame). Keeps
  // at most kMaxSpareFrames.
  void recycle(DriverResult&& done);

  // Resets every DMA (DMACR.Reset), then soft-resets both cores
  // (CTRL.SOFT_RESET).
  void recover();

  // ---- run_frame in steps (each throws like run_frame, without recover())
  // Asks the platform for `sets` buffer sets of a width x height frame
  // (set 0: elas_buf{k}/frame, /records, /grid, /disp; set 1: frame.1,
  // ...), so that a pool too small is reported before any pass starts.
  // Every page of a new buffer is touched once here, so that a frame does
  // not take its page faults.
  void reserve(int width, int height, int sets);
  // The CPU side of the same: allocates and writes the vectors of
  // min(frames, kMaxSpareFrames) frames of width x height (frame buffer
  // words, record stream, F4 and H2 points, triangles, grid masks; taken by
  // the next start_support calls, which the host stages then write into;
  // see recycle) and runs prepare_host_thread, so that the first
  // frames run as the later ones do. About 4 MB per KITTI-size frame,
  // tens of MB for a 2048x2047 one: call it for the frame size in use, not
  // the cores' maxima.
  void prepare_host(int width, int height, int frames);
  // Grows the calling thread's host-stage scratch (H1's grid copies, H3's
  // workspace, H4's edge tables; kept per thread from frame to frame) for
  // the most points H2 can give on a width x height frame and writes its
  // pages.
  // FramePipeline runs it on each host thread before its first frame.
  void prepare_host_thread(int width, int height) const;
  // Frames whose CPU-side storage prepare_host and recycle keep ready: a
  // pipeline of two pairs and two host threads has at most seven frames in
  // flight, four on one pair.
  static constexpr int kMaxSpareFrames = 8;
  // Checks the frame, builds its frame buffer and starts the support pass
  // in buffer set `set`.
  FrameJob start_support(const ImageU8& left, const ImageU8& right, int set);
  // Waits for the support pass's completion interrupt; throws the timeout
  // diagnosis (channels, core STATUS) when it does not come.
  void wait_support(FrameJob& job);
  // After its interrupt: checks the pass, copies the record stream out.
  // The set is free again afterwards.
  void finish_support(FrameJob& job);
  // F4 unpacking and H1..H4 on the CPU: touches no hardware and no driver
  // state, so frames' host stages may run on other threads.
  static void host_stages(FrameJob& job, const PipelineInputs& in, const PipelineParams& p);
  void start_dense(FrameJob& job, int set);
  void wait_dense(FrameJob& job);
  void finish_dense(FrameJob& job);
  // The timeout diagnosis of a pass whose interrupt did not come in time.
  [[noreturn]] void pass_timed_out(bool support_pass);
  // The interrupt lines of the two passes.
  const std::string& support_irq() const { return dev_.dma_support; }
  const std::string& dense_irq() const { return dev_.dma_dense; }
  const PairDevices& devices() const { return dev_; }
  const DriverOptions& options() const { return options_; }
  const PipelineParams& params() const;
  Platform& platform() { return platform_; }

 private:
  struct Buffers {
    int width = 0, height = 0;
    DmaBuffer frame, records, grid, disp;
  };
  // A frame's CPU-side vectors kept for reuse (recycle).
  struct Storage {
    std::vector<std::uint32_t> frame_words, records;
    std::vector<SupportPoint> kept, used;
    std::vector<Triangle> triangles;
    std::vector<std::uint64_t> grid;  // GridMasks::beats
  };
  CoreInfo read_info(const std::string& device, std::uint32_t expected_id);
  void check_frame(int width, int height) const;
  Buffers& ensure_buffers(int set, int width, int height);
  void write_registers(RegisterWindow& core, const std::vector<RegWrite>& regs);
  void start_core(RegisterWindow& core, const char* pass);
  [[noreturn]] void diagnose_timeout(const std::string& irq_device, RegisterWindow& core, const char* pass,
                                     std::initializer_list<std::pair<AxiDma*, DmaChannel>> channels);
  void check_core_status(RegisterWindow& core, const char* pass);
  void wait_mm2s_done(AxiDma& dma, const char* pass);
  PassStats read_counters(RegisterWindow& core);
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
  Buffers buf_[2];
  std::vector<Storage> spare_;  // at most kMaxSpareFrames
};

}  // namespace elas::driver
