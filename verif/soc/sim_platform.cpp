#include "sim_platform.hpp"

#include <algorithm>

#include "axil.hpp"
#include "elas/driver/axi_dma_regs.hpp"

// The verilated cores: the synthesis defaults (D = 128) unless the build
// names others (the cross build's small models, verif/soc/CMakeLists.txt).
#ifndef ELAS_SOC_SUPPORT_MODEL
#define ELAS_SOC_SUPPORT_MODEL Vsupport128
#define ELAS_SOC_DENSE_MODEL Velas_dense128
#endif
#define ELAS_SOC_STR(x) #x
#define ELAS_SOC_HEADER(m) ELAS_SOC_STR(m.h)
#include ELAS_SOC_HEADER(ELAS_SOC_SUPPORT_MODEL)
#include ELAS_SOC_HEADER(ELAS_SOC_DENSE_MODEL)

namespace elas::soc {

using SupportModel = ELAS_SOC_SUPPORT_MODEL;
using DenseModel = ELAS_SOC_DENSE_MODEL;

// ---- clock groups ---------------------------------------------------------------

// A verilated core plus the agents (its AXI-Lite master, the DMA channel
// ends on its ports) that share its clock.
class ClockGroup {
 public:
  explicit ClockGroup(std::string name) : name_(std::move(name)) {}
  virtual ~ClockGroup() = default;
  virtual void set_clock(std::uint8_t level) = 0;  // clk_i = level, then evaluate
  virtual void set_reset(bool asserted) = 0;

  const std::string& name() const { return name_; }
  void add(verif::Agent& a) { agents_.push_back(&a); }
  void add_handshakes(std::function<std::uint64_t()> f) { handshakes_.push_back(std::move(f)); }

  bool active(std::uint64_t now) const { return bus_ > 0 || now < hold_until_; }
  void wake(std::uint64_t now, std::uint64_t hold) { hold_until_ = std::max(hold_until_, now + hold); }
  void bus_begin() { ++bus_; }
  void bus_end(std::uint64_t now, std::uint64_t hold) {
    --bus_;
    wake(now, hold);
  }

  void sample() {
    for (auto* a : agents_) a->sample();
  }
  void drive() {
    for (auto* a : agents_) a->drive();
  }
  // After an evaluated cycle: a handshake keeps the group awake.
  void account(std::uint64_t now, std::uint64_t hold) {
    ++evaluated_;
    std::uint64_t n = 0;
    for (auto& f : handshakes_) n += f();
    if (n != last_handshakes_) {
      last_handshakes_ = n;
      wake(now, hold);
    }
  }
  std::uint64_t evaluated() const { return evaluated_; }

 private:
  std::string name_;
  std::vector<verif::Agent*> agents_;
  std::vector<std::function<std::uint64_t()>> handshakes_;
  std::uint64_t hold_until_ = 0, evaluated_ = 0, last_handshakes_ = 0;
  int bus_ = 0;
};

template <class M>
class ModelGroup : public ClockGroup {
 public:
  explicit ModelGroup(std::string name) : ClockGroup(std::move(name)), m_(std::make_unique<M>()) {
    m_->clk_i = 0;
    m_->rst_ni = 1;
    m_->eval();
  }
  void set_clock(std::uint8_t level) override {
    m_->clk_i = level;
    m_->eval();
  }
  void set_reset(bool asserted) override { m_->rst_ni = asserted ? 0 : 1; }
  M& model() { return *m_; }

 private:
  std::unique_ptr<M> m_;
};

using SupportGroup = ModelGroup<SupportModel>;
using DenseGroup = ModelGroup<DenseModel>;

namespace {
// Longest a busy core may go without a handshake: its flush rows (support:
// rs + INCON_WIN + 2 rows plus the LR delay) at MaxWidth = 2048, with room.
constexpr std::uint64_t kHoldCycles = 16 * 2048 + 4096;
}  // namespace

// ---- register windows -------------------------------------------------------------

class SimPlatform::CoreWindow : public driver::RegisterWindow {
 public:
  CoreWindow(SimPlatform& p, std::string name, ClockGroup& g, verif::AxilMaster<std::uint8_t>& axil)
      : p_(p), name_(std::move(name)), g_(g), axil_(axil) {}
  std::uint32_t read32(std::uint32_t offset) override {
    check(offset);
    g_.bus_begin();
    const std::uint32_t v = axil_.read(offset);
    g_.bus_end(p_.cycle_, kHoldCycles);
    return v;
  }
  void write32(std::uint32_t offset, std::uint32_t value) override {
    check(offset);
    const auto v = p_.filter(name_, offset, value);
    if (!v) return;
    g_.bus_begin();
    axil_.write(offset, *v);
    g_.bus_end(p_.cycle_, kHoldCycles);
  }
  const std::string& name() const override { return name_; }

 private:
  void check(std::uint32_t offset) const {
    if (offset > 0xFC || offset % 4 != 0)
      throw driver::PlatformError(name_ + ": register offset " + std::to_string(offset) +
                                  " outside the 256-byte window or not word aligned");
  }
  SimPlatform& p_;
  std::string name_;
  ClockGroup& g_;
  verif::AxilMaster<std::uint8_t>& axil_;
};

class SimPlatform::DmaWindow : public driver::RegisterWindow {
 public:
  DmaWindow(SimPlatform& p, AxiDmaModel& dma, ClockGroup& g) : p_(p), dma_(dma), g_(g) {}
  std::uint32_t read32(std::uint32_t offset) override {
    p_.step(p_.cfg_.dma_register_cycles);
    return dma_.read(offset);
  }
  void write32(std::uint32_t offset, std::uint32_t value) override {
    const auto v = p_.filter(dma_.name(), offset, value);
    if (v) {
      dma_.write(offset, *v);
      g_.wake(p_.cycle_, kHoldCycles);
    }
    p_.step(p_.cfg_.dma_register_cycles);
  }
  const std::string& name() const override { return dma_.name(); }

 private:
  SimPlatform& p_;
  AxiDmaModel& dma_;
  ClockGroup& g_;
};

// ---- one accelerator pair -----------------------------------------------------------

struct SimPlatform::Pair {
  SupportGroup* support = nullptr;
  DenseGroup* dense = nullptr;
  std::unique_ptr<verif::AxilMaster<std::uint8_t>> axil_support, axil_dense;
  std::unique_ptr<AxiDmaModel> dma_support, dma_dense, dma_grid;
};

SimPlatform::SimPlatform(SimConfig cfg) : cfg_(cfg), mem_(cfg.memory_base, cfg.memory_bytes) {
  if (cfg_.pairs < 1 || cfg_.pairs > 2) throw driver::PlatformError("sim platform: 1 or 2 accelerator pairs");
  auto stepper = [this] { step(); };
  for (int k = 0; k < cfg_.pairs; ++k) {
    const std::string sfx = std::to_string(k);
    auto pair = std::make_unique<Pair>();
    auto sg = std::make_unique<SupportGroup>("elas_support" + sfx);
    auto dg = std::make_unique<DenseGroup>("elas_dense" + sfx);
    SupportModel& s = sg->model();
    DenseModel& d = dg->model();

    verif::AxilPorts<std::uint8_t> sp = ELAS_AXIL_PORTS(s);
    verif::AxilPorts<std::uint8_t> dp = ELAS_AXIL_PORTS(d);
    pair->axil_support = std::make_unique<verif::AxilMaster<std::uint8_t>>(sp, stepper);
    pair->axil_dense = std::make_unique<verif::AxilMaster<std::uint8_t>>(dp, stepper);

    auto dma_cfg = [&](const std::string& name, std::uint64_t salt) {
      DmaModelConfig c;
      c.name = name;
      c.bytes_per_cycle = cfg_.bytes_per_cycle;
      c.wait_prob = cfg_.wait_prob;
      c.max_start_gap = cfg_.max_start_gap;
      c.seed = cfg_.seed * 16 + salt + 8 * static_cast<std::uint64_t>(k);
      return c;
    };
    const Mm2sPort s_pix{&s.s_axis_pix_tvalid, &s.s_axis_pix_tready, &s.s_axis_pix_tdata, &s.s_axis_pix_tlast, 4};
    const S2mmPort s_sup{&s.m_axis_sup_tvalid, &s.m_axis_sup_tready, &s.m_axis_sup_tdata, &s.m_axis_sup_tlast, 4};
    const Mm2sPort d_pix{&d.s_axis_pix_tvalid, &d.s_axis_pix_tready, &d.s_axis_pix_tdata, &d.s_axis_pix_tlast, 4};
    const Mm2sPort d_grid{&d.s_axis_grid_tvalid, &d.s_axis_grid_tready, &d.s_axis_grid_tdata, &d.s_axis_grid_tlast,
                          8};
    const S2mmPort d_disp{&d.m_axis_disp_tvalid, &d.m_axis_disp_tready, &d.m_axis_disp_tdata, &d.m_axis_disp_tlast,
                          2};
    pair->dma_support = std::make_unique<AxiDmaModel>(dma_cfg("elas_dma_support" + sfx, 1), mem_, &s_pix, &s_sup, cycle_);
    pair->dma_dense = std::make_unique<AxiDmaModel>(dma_cfg("elas_dma_dense" + sfx, 2), mem_, &d_pix, &d_disp, cycle_);
    pair->dma_grid = std::make_unique<AxiDmaModel>(dma_cfg("elas_dma_grid" + sfx, 3), mem_, &d_grid, nullptr, cycle_);

    sg->add(*pair->axil_support);
    sg->add(*pair->dma_support->mm2s());
    sg->add(*pair->dma_support->s2mm());
    AxiDmaModel* ds = pair->dma_support.get();
    sg->add_handshakes([ds] { return ds->mm2s()->handshakes() + ds->s2mm()->handshakes(); });
    dg->add(*pair->axil_dense);
    dg->add(*pair->dma_dense->mm2s());
    dg->add(*pair->dma_dense->s2mm());
    dg->add(*pair->dma_grid->mm2s());
    AxiDmaModel* dd = pair->dma_dense.get();
    AxiDmaModel* dgr = pair->dma_grid.get();
    dg->add_handshakes([dd, dgr] {
      return dd->mm2s()->handshakes() + dd->s2mm()->handshakes() + dgr->mm2s()->handshakes();
    });

    windows_[sg->name()] = std::make_unique<CoreWindow>(*this, sg->name(), *sg, *pair->axil_support);
    windows_[dg->name()] = std::make_unique<CoreWindow>(*this, dg->name(), *dg, *pair->axil_dense);
    windows_[ds->name()] = std::make_unique<DmaWindow>(*this, *ds, *sg);
    windows_[dd->name()] = std::make_unique<DmaWindow>(*this, *dd, *dg);
    windows_[dgr->name()] = std::make_unique<DmaWindow>(*this, *dgr, *dg);

    irqs_[sg->name()] = [&s] { return s.irq_o != 0; };
    irqs_[dg->name()] = [&d] { return d.irq_o != 0; };
    irqs_[ds->name()] = [ds] { return ds->s2mm_irq(); };
    irqs_[dd->name()] = [dd] { return dd->s2mm_irq(); };
    irqs_[dgr->name()] = [dgr] { return dgr->mm2s_irq(); };

    pair->support = sg.get();
    pair->dense = dg.get();
    groups_.push_back(std::move(sg));
    groups_.push_back(std::move(dg));
    pairs_.push_back(std::move(pair));
  }
  // Power-on reset of every core (synchronous, active low), then some idle
  // cycles (the cores are idle right after reset).
  for (auto& g : groups_) {
    g->set_reset(true);
    g->wake(cycle_, kHoldCycles);
  }
  step(4);
  for (auto& g : groups_) g->set_reset(false);
  step(128);
}

SimPlatform::~SimPlatform() = default;

void SimPlatform::step() {
  bool on[8];
  const std::size_t n = groups_.size();
  for (std::size_t i = 0; i < n; ++i) on[i] = groups_[i]->active(cycle_);
  for (std::size_t i = 0; i < n; ++i)
    if (on[i]) groups_[i]->set_clock(0);
  for (std::size_t i = 0; i < n; ++i)
    if (on[i]) groups_[i]->sample();
  for (std::size_t i = 0; i < n; ++i)
    if (on[i]) groups_[i]->set_clock(1);
  for (std::size_t i = 0; i < n; ++i)
    if (on[i]) groups_[i]->drive();
  for (std::size_t i = 0; i < n; ++i)
    if (on[i]) groups_[i]->account(cycle_, kHoldCycles);
  ++cycle_;
}

bool SimPlatform::any_group_active() const {
  for (const auto& g : groups_)
    if (g->active(cycle_)) return true;
  return false;
}

driver::RegisterWindow& SimPlatform::window(const std::string& device) {
  const auto it = windows_.find(device);
  if (it == windows_.end())
    throw driver::PlatformError("sim platform: no device named " + device + " (" + std::to_string(cfg_.pairs) +
                                " accelerator pair(s))");
  return *it->second;
}

driver::DmaBuffer SimPlatform::buffer(const std::string& name, std::size_t bytes) { return mem_.buffer(name, bytes); }

bool SimPlatform::irq_line(const std::string& device) {
  const auto held = irq_held_low_.find(device);
  if (held != irq_held_low_.end() && held->second) return false;
  return irqs_.at(device)();
}

bool SimPlatform::wait_irq(const std::string& device, std::chrono::microseconds timeout) {
  if (!irqs_.count(device)) throw driver::PlatformError("sim platform: no interrupt line named " + device);
  const auto budget = static_cast<std::uint64_t>(static_cast<double>(timeout.count()) * cfg_.clock_hz / 1e6);
  const std::uint64_t deadline = cycle_ + budget;
  while (cycle_ < deadline) {
    if (irq_line(device)) return true;
    // Every group gated: nothing can change any more, so the rest of the
    // wait passes at once.
    if (!any_group_active()) {
      cycle_ = deadline;
      break;
    }
    step();
  }
  return irq_line(device);
}

int SimPlatform::wait_any(const std::vector<std::string>& devices, std::chrono::microseconds timeout) {
  for (const auto& d : devices)
    if (!irqs_.count(d)) throw driver::PlatformError("sim platform: no interrupt line named " + d);
  const auto budget = static_cast<std::uint64_t>(static_cast<double>(timeout.count()) * cfg_.clock_hz / 1e6);
  const std::uint64_t deadline = cycle_ + budget;
  for (;;) {
    for (std::size_t i = 0; i < devices.size(); ++i)
      if (irq_line(devices[i])) return static_cast<int>(i);
    if (cycle_ >= deadline) return -1;
    if (!any_group_active()) {
      cycle_ = deadline;
      continue;
    }
    step();
  }
}

void SimPlatform::advance(std::uint64_t cycles) {
  for (std::uint64_t i = 0; i < cycles && any_group_active(); ++i) step();
}

bool SimPlatform::irq_asserted(const std::string& device) {
  if (!irqs_.count(device)) throw driver::PlatformError("sim platform: no interrupt line named " + device);
  return irq_line(device);
}

std::vector<std::string> SimPlatform::irq_devices() const {
  std::vector<std::string> v;
  for (const auto& [name, line] : irqs_) v.push_back(name);
  return v;
}

std::uint64_t SimPlatform::now_ns() { return static_cast<std::uint64_t>(static_cast<double>(cycle_) * 1e9 / cfg_.clock_hz); }

std::vector<std::pair<std::string, std::uint64_t>> SimPlatform::evaluated_cycles() const {
  std::vector<std::pair<std::string, std::uint64_t>> v;
  for (const auto& g : groups_) v.emplace_back(g->name(), g->evaluated());
  return v;
}

std::vector<SimChannelStats> SimPlatform::dma_stats() const {
  std::vector<SimChannelStats> v;
  for (const auto& p : pairs_)
    for (AxiDmaModel* d : {p->dma_support.get(), p->dma_dense.get(), p->dma_grid.get()}) {
      if (d->mm2s()) v.push_back({d->name() + " MM2S", d->mm2s()->stats()});
      if (d->s2mm()) v.push_back({d->name() + " S2MM", d->s2mm()->stats()});
    }
  return v;
}

std::vector<std::string> SimPlatform::violations() const {
  std::vector<std::string> v;
  for (const auto& p : pairs_)
    for (AxiDmaModel* d : {p->dma_support.get(), p->dma_dense.get(), p->dma_grid.get()})
      v.insert(v.end(), d->violations().begin(), d->violations().end());
  return v;
}

void SimPlatform::set_write_filter(const std::string& device, WriteFilter f) {
  window(device);  // throws for an unknown device
  filters_[device] = std::move(f);
}

void SimPlatform::clear_faults() {
  filters_.clear();
  irq_held_low_.clear();
  mem_.clear_faults();
}

void SimPlatform::hold_irq_low(const std::string& device, bool hold) {
  if (!irqs_.count(device)) throw driver::PlatformError("sim platform: no interrupt line named " + device);
  irq_held_low_[device] = hold;
}

std::optional<std::uint32_t> SimPlatform::filter(const std::string& device, std::uint32_t offset, std::uint32_t value) {
  const auto it = filters_.find(device);
  if (it == filters_.end()) return value;
  return it->second(offset, value);
}

}  // namespace elas::soc
