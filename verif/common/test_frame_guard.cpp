// axis_frame_guard (with and without its skid buffer) against a C++ model of
// the SPEC §10 input rules, and warmup_gate. The test plays the consumer:
// frames of random length N started with start_i, beats taken with random
// ready_i gaps, last_i on the frame's N-th beat; the source offers DMA
// transfers (exact, short, long) back to back without waiting for a start,
// with random TVALID gaps.
#include <catch2/catch.hpp>

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "Vframe_guard.h"
#include "Vframe_guard_direct.h"
#include "Vwarmup5.h"

namespace {

struct Beat {
  std::uint16_t data;
  bool last;
};

// What the consumer must see for one frame of n beats: each beat's data
// and error pulses, given the stream (the model pops from it in order).
struct Expected {
  std::vector<std::uint16_t> data;
  int short_at = -1, long_at = -1;
};

class GuardModel {
 public:
  explicit GuardModel(std::deque<Beat> stream) : stream_(std::move(stream)) {}
  // SPEC §10: a long frame's tail is dropped up to and including the next
  // TLAST before the next frame's beats; after an early TLAST the missing
  // beats are zeros.
  Expected frame(int n) {
    drop_tail();
    Expected e;
    bool zero = false;
    for (int k = 0; k < n; ++k) {
      if (zero) {
        e.data.push_back(0);
        continue;
      }
      const Beat b = pop();
      e.data.push_back(b.data);
      if (b.last && k != n - 1) {
        e.short_at = k;
        zero = true;
      }
      if (k == n - 1 && !b.last) {
        e.long_at = k;
        dropping_ = true;
      }
    }
    return e;
  }
  void drop_tail() {
    while (dropping_ && !stream_.empty()) dropping_ = !pop().last;
  }
  int popped() const { return popped_; }
  // Beats the guard may still take before the next start: the tail being
  // dropped, up to and including its TLAST.
  int tail() const {
    if (!dropping_) return 0;
    int n = 0;
    for (const Beat& b : stream_) {
      ++n;
      if (b.last) break;
    }
    return n;
  }
  bool dropping() const { return dropping_; }

 private:
  Beat pop() {
    REQUIRE(!stream_.empty());
    const Beat b = stream_.front();
    stream_.pop_front();
    ++popped_;
    return b;
  }
  std::deque<Beat> stream_;
  bool dropping_ = false;
  int popped_ = 0;
};

template <class M>
void step(M& m) {
  m.clk_i = 0;
  m.eval();
  m.clk_i = 1;
  m.eval();
}

template <class M>
void run_guard(std::uint64_t seed, double pv, double pr) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_int_distribution<int> len(1, 12), kind(0, 9), gap(0, 6);
  std::bernoulli_distribution vcoin(pv), rcoin(pr), settle(0.3);

  // Frames and the DMA transfers feeding them: mostly exact, some short,
  // some long (tails up to 8 beats); data = running beat number.
  constexpr int kFrames = 300;
  std::vector<int> frame_len;
  std::deque<Beat> stream;
  std::uint16_t next = 1;
  int n_short = 0, n_long = 0;
  for (int f = 0; f < kFrames; ++f) {
    const int n = len(rng);
    frame_len.push_back(n);
    const int k = kind(rng);
    int beats = n;
    if (k == 0 && n > 1) {
      beats = 1 + static_cast<int>(rng() % static_cast<unsigned>(n - 1));
      ++n_short;
    } else if (k == 1) {
      beats = n + 1 + static_cast<int>(rng() % 8);
      ++n_long;
    }
    for (int i = 0; i < beats; ++i) stream.push_back({next++, i + 1 == beats});
  }
  GuardModel model(stream);

  M m;
  m.rst_ni = 0;
  m.start_i = 0;
  m.s_valid_i = 0;
  m.ready_i = 0;
  m.last_i = 0;
  for (int i = 0; i < 4; ++i) step(m);
  m.rst_ni = 1;

  std::size_t src = 0;          // next stream beat the source offers
  bool presenting = false;
  int accepted = 0;             // beats taken on the upstream side
  int frame = -1, taken = 0, wait = gap(rng);
  bool running = false;
  Expected want;
  std::uint64_t t = 0, t_start = 0;
  bool fast_frame = false;      // pv = pr = 1, no tail pending: one beat per cycle
  int settles = 0;
  // The source (an AXI-Stream master: TVALID held until the handshake).
  auto drive_source = [&] {
    if (!presenting && src < stream.size() && vcoin(rng)) presenting = true;
    m.s_valid_i = presenting;
    if (presenting) {
      m.s_data_i = stream[src].data;
      m.s_last_i = stream[src].last;
    }
  };
  auto after_edge = [&](bool up) {
    ++t;
    if (up) {
      ++accepted;
      ++src;
      presenting = false;
    }
  };
  while (frame < kFrames) {
    // Drive (after the previous edge): source, consumer.
    drive_source();
    bool start = false;
    if (!running) {
      if (wait > 0) {
        --wait;
      } else if (frame + 1 < kFrames) {
        start = true;
      } else {
        break;
      }
    }
    m.start_i = start;
    m.ready_i = running && rcoin(rng);
    m.last_i = running && taken == frame_len[static_cast<std::size_t>(frame)] - 1;
    m.clk_i = 0;
    m.eval();
    // Sample (what the rising edge sees).
    const bool up = m.s_valid_i && m.s_ready_o;
    const bool down = m.valid_o && m.ready_i;
    if (down) {
      INFO("seed " << seed << " frame " << frame << " beat " << taken);
      REQUIRE(static_cast<int>(m.data_o) == want.data[static_cast<std::size_t>(taken)]);
      REQUIRE(static_cast<bool>(m.err_short_o) == (taken == want.short_at));
      REQUIRE(static_cast<bool>(m.err_long_o) == (taken == want.long_at));
    } else {
      REQUIRE(!m.err_short_o);
      REQUIRE(!m.err_long_o);
    }
    // Between frames nothing is taken but a long frame's tail.
    if (!running && !start && up) REQUIRE(accepted < model.popped() + model.tail());
    m.clk_i = 1;
    m.eval();
    after_edge(up);
    if (down && ++taken == frame_len[static_cast<std::size_t>(frame)]) {
      running = false;
      if (fast_frame) REQUIRE(t - t_start <= static_cast<std::uint64_t>(taken) + 1);
      wait = gap(rng);
      if (settle(rng)) {
        // Idle long enough for a long frame's tail to be dropped: then the
        // guard has taken exactly the beats the model consumed, none of the
        // next transfer's.
        model.drop_tail();
        for (int i = 0; i < 300; ++i) {
          drive_source();
          m.start_i = 0;
          m.ready_i = 0;
          m.clk_i = 0;
          m.eval();
          const bool u = m.s_valid_i && m.s_ready_o;
          m.clk_i = 1;
          m.eval();
          after_edge(u);
        }
        INFO("seed " << seed << " after frame " << frame);
        REQUIRE(accepted == model.popped());
        ++settles;
      }
    }
    if (start) {
      fast_frame = pv == 1.0 && pr == 1.0 && !model.dropping() && accepted == model.popped();
      ++frame;
      want = model.frame(frame_len[static_cast<std::size_t>(frame)]);
      taken = 0;
      running = true;
      t_start = t;
    }
    REQUIRE(t < 200000);
  }
  CHECK(n_short > 10);
  CHECK(n_long > 10);
  CHECK(settles > 30);
}

}  // namespace

TEST_CASE("axis_frame_guard (skid buffer): exact, short, long frames, drop across a start, random gaps",
          "[common][block][guard]") {
  for (double pv : {1.0, 0.7, 0.3})
    for (double pr : {1.0, 0.6, 0.25}) {
      INFO("valid " << pv << " ready " << pr);
      run_guard<Vframe_guard>(static_cast<std::uint64_t>(pv * 100 + pr * 10 + 1), pv, pr);
    }
}

TEST_CASE("axis_frame_guard (direct, as on the grid stream): the same rules", "[common][block][guard]") {
  for (double pv : {1.0, 0.7, 0.3})
    for (double pr : {1.0, 0.6, 0.25}) {
      INFO("valid " << pv << " ready " << pr);
      run_guard<Vframe_guard_direct>(static_cast<std::uint64_t>(pv * 100 + pr * 10 + 2), pv, pr);
    }
}

TEST_CASE("warmup_gate: warm after exactly Steps enabled cycles, until the next reset", "[common][block]") {
  Vwarmup5 m;
  std::mt19937 rng(5);
  std::bernoulli_distribution en(0.5);
  for (int round = 0; round < 3; ++round) {
    m.rst_ni = 0;
    m.en_i = 1;
    step(m);
    step(m);
    m.rst_ni = 1;
    int steps = 0;
    for (int c = 0; c < 60; ++c) {
      m.en_i = en(rng);
      m.clk_i = 0;
      m.eval();
      REQUIRE(static_cast<bool>(m.warm_o) == (steps >= 5));
      if (m.en_i) ++steps;
      m.clk_i = 1;
      m.eval();
    }
    REQUIRE(steps > 5);
  }
}
