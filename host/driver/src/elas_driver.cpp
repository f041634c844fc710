#include "elas/driver/elas_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "elas/delaunay.hpp"
#include "elas/frame.hpp"
#include "elas/grid.hpp"
#include "elas/prior.hpp"
#include "elas/records.hpp"
#include "elas/regmap_generated.hpp"
#include "elas/regs.hpp"

namespace elas::driver {
namespace r = elas::regmap;
namespace {

constexpr std::uint32_t kStatusEvents = r::STATUS_W1C_MASK;  // DONE and every ERR_*
constexpr std::uint32_t kStatusErrors = r::STATUS_W1C_MASK & ~r::STATUS_DONE;
// Polls of a core's BUSY after a soft reset (a core is idle right after it;
// the bound catches one that is not) and of an MM2S channel that must
// already have finished.
constexpr int kBusyPolls = 10000;
constexpr int kMm2sPolls = 1000;
constexpr std::size_t kBufferAlign = 4096;
constexpr std::size_t kMaxSpare = ElasDriver::kMaxSpareFrames;

// Writes one byte per page, so that a frame's first access to the buffer
// does not take the page faults (a u-dma-buf mapping has its pages
// already; the simulated SoC's memory is allocated lazily).
void touch_pages(const DmaBuffer& b) {
  volatile std::uint8_t* p = b.cpu;
  for (std::size_t off = 0; off < b.size; off += kBufferAlign) p[off] = 0;
}

// A vector with room for n elements whose pages have been written.
template <typename T>
std::vector<T> touched_vector(std::size_t n) {
  std::vector<T> v(n);
  v.clear();
  return v;
}

// What H2 can give on a frame of `records` F4 points: at most `points`
// points (the four corners included), written into a vector that asks for
// up to `room` (every_kth's and the block selector's reserve).
struct H2Sizes {
  std::size_t points, room;
};
H2Sizes h2_sizes(std::size_t records, const HostParams& hp) {
  const std::size_t k = static_cast<std::size_t>(hp.subsample), n = static_cast<std::size_t>(std::max(hp.support_max_points, 0));
  const std::size_t points = (n > 0 ? n : (records + k - 1) / k) + 4;
  const std::size_t room = std::max(records / k + 1, n > 0 ? std::min(records, 2 * n) : 0) + 4;
  return {points, std::max(points, room)};
}

std::string hex(std::uint32_t v) {
  char s[16];
  std::snprintf(s, sizeof s, "0x%08X", v);
  return s;
}

std::string status_names(std::uint32_t st) {
  std::string s;
  auto add = [&](std::uint32_t bit, const char* n) {
    if (st & bit) s += s.empty() ? n : std::string(" ") + n;
  };
  add(r::STATUS_BUSY, "BUSY");
  add(r::STATUS_DONE, "DONE");
  add(r::STATUS_ERR_CONFIG, "ERR_CONFIG");
  add(r::STATUS_ERR_SHORT, "ERR_SHORT");
  add(r::STATUS_ERR_LONG, "ERR_LONG");
  add(r::STATUS_ERR_SHORT_GRID, "ERR_SHORT_GRID");
  add(r::STATUS_ERR_LONG_GRID, "ERR_LONG_GRID");
  return s.empty() ? "none" : s;
}

std::string error_meaning(std::uint32_t st) {
  if (st & r::STATUS_ERR_CONFIG) return "the core refused its configuration at START";
  if (st & r::STATUS_ERR_SHORT) return "the pixel stream ended before W*H beats";
  if (st & r::STATUS_ERR_LONG) return "the pixel stream had no TLAST on its last beat";
  if (st & r::STATUS_ERR_SHORT_GRID) return "the grid stream ended early";
  if (st & r::STATUS_ERR_LONG_GRID) return "the grid stream had no TLAST on its last beat";
  return "";
}

std::size_t round_up(std::size_t v, std::size_t a) { return (v + a - 1) / a * a; }

std::uint32_t u32(std::size_t v) { return static_cast<std::uint32_t>(v); }

double ms_between(std::uint64_t t0, std::uint64_t t1) { return static_cast<double>(t1 - t0) / 1e6; }

}  // namespace

PairDevices PairDevices::of(int pair) {
  const std::string k = std::to_string(pair);
  return {"elas_support" + k, "elas_dense" + k, "elas_dma_support" + k, "elas_dma_dense" + k, "elas_dma_grid" + k,
          "elas_buf" + k};
}

std::uint64_t FrameStats::dma_bytes() const {
  std::uint64_t b = 0;
  for (const auto& t : dma) b += t.bytes;
  return b;
}

ElasDriver::ElasDriver(Platform& platform, DriverOptions options)
    : platform_(platform),
      options_(options),
      dev_(PairDevices::of(options.pair)),
      support_(platform.window(dev_.support)),
      dense_(platform.window(dev_.dense)),
      dma_support_(platform, dev_.dma_support),
      dma_dense_(platform, dev_.dma_dense),
      dma_grid_(platform, dev_.dma_grid) {}

CoreInfo ElasDriver::read_info(const std::string& device, std::uint32_t expected_id) {
  RegisterWindow& w = platform_.window(device);
  CoreInfo c;
  c.device = device;
  c.id = w.read32(r::REG_ID);
  if (c.id != expected_id)
    throw HardwareError(device + ": ID is " + hex(c.id) + ", expected " + hex(expected_id) +
                        " (is the bitstream loaded and the device tree right?)");
  c.version = w.read32(r::REG_VERSION);
  if ((c.version >> 16) != (r::VERSION >> 16))
    throw HardwareError(device + ": VERSION is " + hex(c.version) + ", this driver needs major version " +
                        std::to_string(r::VERSION >> 16) + " (" + hex(r::VERSION) + ")");
  c.max_width = w.read32(r::REG_MAX_WIDTH);
  c.max_height = w.read32(r::REG_MAX_HEIGHT);
  c.num_disp = w.read32(r::REG_NUM_DISP);
  c.window = w.read32(r::REG_WINDOW);
  c.param_a = w.read32(r::REG_PARAM_A);
  c.param_b = w.read32(r::REG_PARAM_B);
  return c;
}

void ElasDriver::open() {
  support_info_ = read_info(dev_.support, r::ID_SUPPORT);
  dense_info_ = read_info(dev_.dense, r::ID_DENSE);
  if (support_info_.num_disp != dense_info_.num_disp)
    throw HardwareError(dev_.support + ": NUM_DISP is " + std::to_string(support_info_.num_disp) + " but " +
                        dev_.dense + ": NUM_DISP is " + std::to_string(dense_info_.num_disp) +
                        "; a pair needs one D");
  recover();
  opened_ = true;
}

PipelineParams ElasDriver::adopt_hardware(PipelineParams p) const {
  if (!opened_) throw HardwareError("driver: adopt_hardware before open");
  p.synth.num_disp = static_cast<int>(support_info_.num_disp);
  p.synth.max_width = static_cast<int>(std::min(support_info_.max_width, dense_info_.max_width));
  p.synth.max_height = static_cast<int>(std::min(support_info_.max_height, dense_info_.max_height));
  p.synth.incon_win = static_cast<int>(support_info_.param_a);
  p.synth.redun_dist_max = static_cast<int>(support_info_.param_b);
  p.synth.max_plane_radius = static_cast<int>(dense_info_.param_b);
  return p;
}

void ElasDriver::configure(const PipelineParams& p) {
  if (!opened_) throw HardwareError("driver: configure before open");
  auto need = [](const CoreInfo& c, const char* reg, std::uint32_t have, long long want, const char* what) {
    throw HardwareError(c.device + ": " + reg + " is " + std::to_string(have) + ", " + what + " " +
                        std::to_string(want));
  };
  const CoreInfo& s = support_info_;
  const CoreInfo& d = dense_info_;
  if (s.window != static_cast<std::uint32_t>(p.support.window))
    need(s, "WINDOW", s.window, p.support.window, "the pipeline's support window is");
  if (d.window != static_cast<std::uint32_t>(p.dense.window))
    need(d, "WINDOW", d.window, p.dense.window, "the pipeline's dense window is");
  if (s.num_disp != static_cast<std::uint32_t>(p.synth.num_disp))
    need(s, "NUM_DISP", s.num_disp, p.synth.num_disp, "the pipeline is set up for D =");
  if (s.num_disp < static_cast<std::uint32_t>(p.support.disp_num))
    need(s, "NUM_DISP", s.num_disp, p.support.disp_num, "too small for DISP_NUM");
  if (d.num_disp < static_cast<std::uint32_t>(p.dense.disp_num))
    need(d, "NUM_DISP", d.num_disp, p.dense.disp_num, "too small for DISP_NUM");
  if (s.param_a != static_cast<std::uint32_t>(p.synth.incon_win))
    need(s, "PARAM_A (INCON_WIN)", s.param_a, p.synth.incon_win, "the pipeline's INCON_WIN is");
  if (s.param_b < static_cast<std::uint32_t>(p.support.redun_dist))
    need(s, "PARAM_B (RedunDistMax)", s.param_b, p.support.redun_dist, "too small for REDUN_DIST");
  if (d.param_b < static_cast<std::uint32_t>(p.dense.plane_radius))
    need(d, "PARAM_B (MaxPlaneRadius)", d.param_b, p.dense.plane_radius, "too small for PLANE_RADIUS");
  // The hardware's limits first (their messages name the register), then
  // every other rule of the parameters.
  validate(p);
  params_ = p;
}

void ElasDriver::check_frame(int width, int height) const {
  auto check = [](const CoreInfo& c, const char* reg, std::uint32_t max, int v, const char* what) {
    if (static_cast<std::uint32_t>(v) > max)
      throw HardwareError(c.device + ": " + reg + " is " + std::to_string(max) + ", the frame's " + what + " is " +
                          std::to_string(v));
  };
  for (const CoreInfo* c : {&support_info_, &dense_info_}) {
    check(*c, "MAX_WIDTH", c->max_width, width, "width");
    check(*c, "MAX_HEIGHT", c->max_height, height, "height");
  }
  const int cols = ceil_div(width, params_->dense.grid_size);
  if (static_cast<std::uint32_t>(cols) > dense_info_.param_a)
    throw HardwareError(dev_.dense + ": PARAM_A (MaxGridCols) is " + std::to_string(dense_info_.param_a) +
                        ", a " + std::to_string(width) + "-pixel row at GRID_SIZE " +
                        std::to_string(params_->dense.grid_size) + " has " + std::to_string(cols) + " cells");
}

ElasDriver::Buffers& ElasDriver::ensure_buffers(int set, int width, int height) {
  if (set < 0 || set > 1) throw HardwareError("driver: buffer set " + std::to_string(set) + " (0 or 1)");
  Buffers& buf = buf_[set];
  if (buf.width == width && buf.height == height) return buf;
  const PipelineParams& p = *params_;
  const std::size_t px = static_cast<std::size_t>(width) * height;
  const std::size_t cells = static_cast<std::size_t>(ceil_div(width, p.dense.grid_size)) *
                            static_cast<std::size_t>(ceil_div(height, p.dense.grid_size));
  const std::string& pool = dev_.buffer_pool;
  const std::string sfx = set == 0 ? "" : "." + std::to_string(set);
  // A buffer the platform hands out anew (not the one this set had) is
  // touched once here rather than by the frame.
  auto get = [&](DmaBuffer& b, const std::string& name, std::size_t bytes) {
    DmaBuffer nb = platform_.buffer(name, bytes);
    if (nb.cpu != b.cpu || nb.size != b.size) touch_pages(nb);
    b = nb;
  };
  get(buf.frame, pool + "/frame" + sfx, round_up(4 * px, kBufferAlign));
  get(buf.records, pool + "/records" + sfx,
      round_up(4 * max_record_words(width, height, p.support.window), kBufferAlign));
  // The grid buffer is sized for the smallest G (4) so that a change of
  // GRID_SIZE never needs a new buffer.
  const std::size_t max_cells = static_cast<std::size_t>(ceil_div(width, 4)) * ceil_div(height, 4);
  get(buf.grid, pool + "/grid" + sfx,
      round_up(8 * std::max(cells, max_cells) * grid_words(p.synth.num_disp), kBufferAlign));
  get(buf.disp, pool + "/disp" + sfx, round_up(2 * px, kBufferAlign));
  buf.width = width;
  buf.height = height;
  return buf;
}

void ElasDriver::reserve(int width, int height, int sets) {
  if (!params_) throw HardwareError("driver: reserve before configure");
  for (int s = 0; s < sets; ++s) ensure_buffers(s, width, height);
}

void ElasDriver::prepare_host(int width, int height, int frames) {
  if (!params_) throw HardwareError("driver: prepare_host before configure");
  const PipelineParams& p = *params_;
  const std::size_t words = max_record_words(width, height, p.support.window);
  const std::size_t px = static_cast<std::size_t>(width) * height;
  const H2Sizes h2 = h2_sizes(words - 1, p.host);
  const std::size_t grid = static_cast<std::size_t>(ceil_div(width, p.dense.grid_size)) *
                           ceil_div(height, p.dense.grid_size) * grid_words(p.synth.num_disp);
  for (std::size_t s = 0; s < static_cast<std::size_t>(std::max(frames, 0)); ++s) {
    if (s >= kMaxSpare) break;
    if (s >= spare_.size()) spare_.emplace_back();
    Storage& st = spare_[s];
    if (st.frame_words.capacity() < px) st.frame_words = touched_vector<std::uint32_t>(px);
    if (st.records.capacity() < words) st.records = touched_vector<std::uint32_t>(words);
    if (st.kept.capacity() < words) st.kept = touched_vector<SupportPoint>(words);
    if (st.used.capacity() < h2.room) st.used = touched_vector<SupportPoint>(h2.room);
    if (st.triangles.capacity() < 2 * h2.points) st.triangles = touched_vector<Triangle>(2 * h2.points);
    if (st.grid.capacity() < grid) st.grid = touched_vector<std::uint64_t>(grid);
  }
  prepare_host_thread(width, height);
}

void ElasDriver::prepare_host_thread(int width, int height) const {
  if (!params_) throw HardwareError("driver: prepare_host_thread before configure");
  const HostParams& hp = params_->host;
  const std::size_t points = h2_sizes(max_record_words(width, height, params_->support.window) - 1, hp).points;
  delaunay_reserve(points, width, height);
  prior_reserve(height, 2 * points);
  grid_reserve(width, height, params_->dense.grid_size, params_->synth.num_disp);
}

void ElasDriver::recycle(DriverResult&& done) {
  if (spare_.size() >= kMaxSpare) return;
  PipelineResult& r = done.pipeline;
  spare_.push_back({std::move(r.frame.words), std::move(r.records), std::move(r.kept), std::move(r.used),
                    std::move(r.triangles), std::move(r.grid.beats())});
}

const PipelineParams& ElasDriver::params() const {
  if (!params_) throw HardwareError("driver: not configured");
  return *params_;
}

void ElasDriver::write_registers(RegisterWindow& core, const std::vector<RegWrite>& regs) {
  for (const RegWrite& w : regs) core.write32(w.offset, w.value);
}

void ElasDriver::start_core(RegisterWindow& core, const char* pass) {
  core.write32(r::REG_STATUS, kStatusEvents);
  core.write32(r::REG_IRQ_EN, kStatusEvents);
  core.write32(r::REG_CTRL, r::CTRL_START);
  // A refused configuration shows within a few cycles of START; catching it
  // here saves waiting for a completion that the dense core never sends.
  const std::uint32_t st = core.read32(r::REG_STATUS);
  if (st & r::STATUS_ERR_CONFIG)
    throw HardwareError(core.name() + ": " + pass + " pass: STATUS ERR_CONFIG (" + error_meaning(r::STATUS_ERR_CONFIG) +
                        ")");
}

void ElasDriver::check_core_status(RegisterWindow& core, const char* pass) {
  const std::uint32_t st = core.read32(r::REG_STATUS);
  if (st & kStatusErrors) {
    const std::uint32_t errs = st & kStatusErrors;
    throw HardwareError(core.name() + ": " + pass + " pass: STATUS " + status_names(errs) + " (" +
                        error_meaning(errs) + ")");
  }
  if (!(st & r::STATUS_DONE))
    throw HardwareError(core.name() + ": " + pass + " pass: output complete but STATUS is " + status_names(st) +
                        " (DONE expected)");
}

void ElasDriver::diagnose_timeout(const std::string& irq_device, RegisterWindow& core, const char* pass,
                                  std::initializer_list<std::pair<AxiDma*, DmaChannel>> channels) {
  // A channel whose interrupt is not the one waited for may have failed
  // (an MM2S address error stops the pass without an S2MM event).
  for (const auto& [dma, ch] : channels) dma->check(ch);
  // Say what the hardware shows: the core's status first (a refused
  // configuration or a stream error explains a missing completion).
  const std::uint32_t st = core.read32(r::REG_STATUS);
  const std::string ms = std::to_string(std::chrono::duration<double, std::milli>(options_.timeout).count());
  std::string msg = core.name() + ": " + pass + " pass: no completion interrupt from " + irq_device + " within " +
                    ms.substr(0, ms.find('.') + 2) + " ms; " + core.name() + " STATUS " + status_names(st);
  if (st & kStatusErrors) msg += " (" + error_meaning(st & kStatusErrors) + ")";
  throw HardwareError(msg);
}

void ElasDriver::wait_mm2s_done(AxiDma& dma, const char* pass) {
  // The cores consume their whole input before they emit their last output
  // beat, so an MM2S channel has finished by the time S2MM completes; a few
  // polls cover the register path.
  for (int i = 0; i < kMm2sPolls; ++i) {
    const std::uint32_t sr = dma.status(DmaChannel::kMm2s);
    dma.check(DmaChannel::kMm2s, sr);
    if (sr & axi_dma::SR_IOC_IRQ) return;
  }
  throw HardwareError(dma.device() + " MM2S: " + pass + " pass: output complete but the MM2S transfer is not");
}

PassStats ElasDriver::read_counters(RegisterWindow& core) {
  PassStats s;
  s.core = core.name();
  s.cycles = core.read32(r::REG_CYCLES);
  s.in_stalls = core.read32(r::REG_IN_STALLS);
  s.out_stalls = core.read32(r::REG_OUT_STALLS);
  s.frames = core.read32(r::REG_FRAMES);
  s.points = core.read32(r::REG_POINTS);
  return s;
}

FrameJob ElasDriver::start_support(const ImageU8& left, const ImageU8& right, int set) {
  if (!params_) throw HardwareError("driver: run_frame before configure");
  const PipelineParams& p = *params_;
  FrameJob job;
  PipelineResult& res = job.res;
  res.width = left.width;
  res.height = left.height;
  validate_frame(res.width, res.height, p);
  check_frame(res.width, res.height);

  const auto t0 = std::chrono::steady_clock::now();
  Buffers& buf = ensure_buffers(set, res.width, res.height);  // allocates only for a size reserve() did not see
  if (!spare_.empty()) {
    Storage& st = spare_.back();
    res.frame.words = std::move(st.frame_words);
    res.records = std::move(st.records);
    res.kept = std::move(st.kept);
    res.used = std::move(st.used);
    res.triangles = std::move(st.triangles);
    res.grid.beats() = std::move(st.grid);
    // Only their capacity is reused: the host stages fill them.
    res.used.clear();
    res.triangles.clear();
    res.grid.beats().clear();
    spare_.pop_back();
  }
  make_frame_buffer(left, right, res.frame);
  const std::size_t frame_bytes = 4 * res.frame.words.size();
  std::memcpy(buf.frame.cpu, res.frame.words.data(), frame_bytes);
  platform_.sync_for_device(buf.frame, 0, frame_bytes);
  res.stages.push_back(
      {"frame buffer", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()});

  const int w = res.width, h = res.height;
  const std::size_t record_bytes = 4 * max_record_words(w, h, p.support.window);
  job.support_set = set;
  write_registers(support_, support_registers(w, h, p.support));
  job.support_t0 = platform_.now_ns();
  dma_support_.start(DmaChannel::kS2mm, buf.records.phys, u32(record_bytes));
  start_core(support_, "support");
  dma_support_.start(DmaChannel::kMm2s, buf.frame.phys, u32(frame_bytes));
  return job;
}

void ElasDriver::wait_support(FrameJob&) {
  if (!platform_.wait_irq(dev_.dma_support, options_.timeout)) pass_timed_out(true);
}

void ElasDriver::pass_timed_out(bool support_pass) {
  if (support_pass)
    diagnose_timeout(dev_.dma_support, support_, "support",
                     {{&dma_support_, DmaChannel::kS2mm}, {&dma_support_, DmaChannel::kMm2s}});
  diagnose_timeout(dev_.dma_dense, dense_, "dense",
                   {{&dma_dense_, DmaChannel::kS2mm}, {&dma_dense_, DmaChannel::kMm2s}, {&dma_grid_, DmaChannel::kMm2s}});
}

void ElasDriver::finish_support(FrameJob& job) {
  PipelineResult& res = job.res;
  const Buffers& buf = buf_[job.support_set];
  const std::uint64_t t1 = platform_.now_ns();
  const std::size_t frame_bytes = 4 * static_cast<std::size_t>(res.width) * res.height;
  const std::size_t record_bytes = 4 * max_record_words(res.width, res.height, params_->support.window);
  dma_support_.check(DmaChannel::kS2mm);
  wait_mm2s_done(dma_support_, "support");
  check_core_status(support_, "support");

  const std::uint32_t got = dma_support_.received_bytes();
  if (got % 4 != 0 || got < 4 || got > record_bytes)
    throw HardwareError(dev_.dma_support + " S2MM: received " + std::to_string(got) + " bytes, expected 4..." +
                        std::to_string(record_bytes) + " in whole 32-bit records");
  platform_.sync_for_cpu(buf.records, 0, got);
  std::vector<std::uint32_t>& words = res.records;
  words.resize(got / 4);
  std::memcpy(words.data(), buf.records.cpu, got);
  const std::uint32_t trailer = words.back();
  if (!is_trailer(trailer) || trailer != make_trailer(words.size() - 1))
    throw HardwareError(dev_.support + ": record stream of " + std::to_string(words.size()) + " words ends with " +
                        hex(trailer) + ", expected the trailer " + hex(make_trailer(words.size() - 1)));

  FrameStats& st = job.stats;
  st.support = read_counters(support_);
  st.support.ms = ms_between(job.support_t0, t1);
  st.dma.push_back({dev_.dma_support + " MM2S", frame_bytes});
  st.dma.push_back({dev_.dma_support + " S2MM", got});
  dma_support_.ack(DmaChannel::kS2mm);
  dma_support_.ack(DmaChannel::kMm2s);
  support_.write32(r::REG_STATUS, kStatusEvents);
  res.stages.push_back({"support pass (FPGA)", st.support.ms});
}

void ElasDriver::host_stages(FrameJob& job, const PipelineInputs& in, const PipelineParams& p) {
  PipelineResult& res = job.res;
  const auto t0 = std::chrono::steady_clock::now();
  unpack_records(res.records, res.width, res.height, res.kept);
  res.stages.push_back({"F4 records (unpack)",
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()});
  // res.frame is the frame buffer start_support built for this frame
  // (make_frame_buffer: every prior byte zero).
  run_host_stages(res, in, p, PriorInit::kAlreadyClear);
}

void ElasDriver::start_dense(FrameJob& job, int set) {
  PipelineResult& res = job.res;
  const int w = res.width, h = res.height;
  Buffers& buf = ensure_buffers(set, w, h);
  job.dense_set = set;
  const std::size_t px = static_cast<std::size_t>(w) * h;
  const std::size_t frame_bytes = 4 * px, disp_bytes = 2 * px;
  const std::vector<std::uint64_t>& beats = res.grid.beats();
  const std::size_t grid_bytes = 8 * beats.size();
  if (grid_bytes > buf.grid.size)
    throw HardwareError(buf.grid.name + ": " + std::to_string(buf.grid.size) + " bytes, the grid needs " +
                        std::to_string(grid_bytes));
  std::memcpy(buf.frame.cpu, res.frame.words.data(), frame_bytes);
  std::memcpy(buf.grid.cpu, beats.data(), grid_bytes);
  platform_.sync_for_device(buf.frame, 0, frame_bytes);
  platform_.sync_for_device(buf.grid, 0, grid_bytes);

  write_registers(dense_, dense_registers(w, h, params_->dense));
  job.dense_t0 = platform_.now_ns();
  dma_dense_.start(DmaChannel::kS2mm, buf.disp.phys, u32(disp_bytes));
  start_core(dense_, "dense");
  dma_grid_.start(DmaChannel::kMm2s, buf.grid.phys, u32(grid_bytes));
  dma_dense_.start(DmaChannel::kMm2s, buf.frame.phys, u32(frame_bytes));
}

void ElasDriver::wait_dense(FrameJob&) {
  if (!platform_.wait_irq(dev_.dma_dense, options_.timeout)) pass_timed_out(false);
}

void ElasDriver::finish_dense(FrameJob& job) {
  PipelineResult& res = job.res;
  const Buffers& buf = buf_[job.dense_set];
  const std::uint64_t t1 = platform_.now_ns();
  const std::size_t px = static_cast<std::size_t>(res.width) * res.height;
  const std::size_t frame_bytes = 4 * px, disp_bytes = 2 * px;
  const std::size_t grid_bytes = 8 * res.grid.beats().size();
  dma_dense_.check(DmaChannel::kS2mm);
  wait_mm2s_done(dma_dense_, "dense");
  wait_mm2s_done(dma_grid_, "dense");
  check_core_status(dense_, "dense");

  const std::uint32_t got = dma_dense_.received_bytes();
  if (got != disp_bytes)
    throw HardwareError(dev_.dma_dense + " S2MM: received " + std::to_string(got) + " bytes, expected " +
                        std::to_string(disp_bytes) + " (W*H 16-bit disparities)");
  platform_.sync_for_cpu(buf.disp, 0, disp_bytes);
  res.dense.disp.resize(px);
  std::memcpy(res.dense.disp.data(), buf.disp.cpu, disp_bytes);

  FrameStats& st = job.stats;
  st.dense = read_counters(dense_);
  st.dense.ms = ms_between(job.dense_t0, t1);
  st.dma.push_back({dev_.dma_dense + " MM2S", frame_bytes});
  st.dma.push_back({dev_.dma_grid + " MM2S", grid_bytes});
  st.dma.push_back({dev_.dma_dense + " S2MM", got});
  dma_dense_.ack(DmaChannel::kS2mm);
  dma_dense_.ack(DmaChannel::kMm2s);
  dma_grid_.ack(DmaChannel::kMm2s);  // the grid DMA has no S2MM channel
  dense_.write32(r::REG_STATUS, kStatusEvents);
  res.stages.push_back({"dense pass (FPGA)", st.dense.ms});
}

DriverResult ElasDriver::run_frame(const PipelineInputs& in) {
  if (!params_) throw HardwareError("driver: run_frame before configure");
  if (!in.left || !in.right) throw std::invalid_argument("run_frame: left and right images are required");
  // Frame checks before anything touches the hardware.
  validate_frame(in.left->width, in.left->height, *params_);
  check_frame(in.left->width, in.left->height);
  try {
    FrameJob job = start_support(*in.left, *in.right, 0);
    wait_support(job);
    finish_support(job);
    host_stages(job, in, *params_);
    start_dense(job, 0);
    wait_dense(job);
    finish_dense(job);
    return {std::move(job.res), std::move(job.stats)};
  } catch (...) {
    // Leave the hardware clean for the next frame, then report.
    try {
      recover();
    } catch (...) {
    }
    throw;
  }
}

void ElasDriver::soft_reset(RegisterWindow& core) {
  core.write32(r::REG_CTRL, r::CTRL_SOFT_RESET);
  for (int i = 0; i < kBusyPolls; ++i)
    if (!(core.read32(r::REG_STATUS) & r::STATUS_BUSY)) return;
  throw HardwareError(core.name() + ": STATUS BUSY stays set after CTRL SOFT_RESET");
}

void ElasDriver::recover() {
  // Cores first: a core in a frame keeps the AXI4-Stream rule that a beat,
  // once offered, stays until taken, and a DMA reset withdraws its beat (its
  // TVALID is low in reset); after CTRL.SOFT_RESET the cores are idle and
  // take no beat outside a frame (axis_frame_guard), so the DMA resets that
  // follow withdraw only beats nobody uses, and no stale pixel is left.
  soft_reset(support_);
  soft_reset(dense_);
  dma_support_.reset();
  dma_dense_.reset();
  dma_grid_.reset();
  for (RegisterWindow* c : {&support_, &dense_}) c->write32(r::REG_STATUS, kStatusEvents);
}

}  // namespace elas::driver
