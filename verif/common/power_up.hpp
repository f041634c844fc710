// Random power-up state for the verilated models of a test.
#pragma once

#include <verilated.h>

namespace elas::verif {

// While one of these lives, models built start with random values in every
// un-reset flop and RAM (the models are verilated with --x-initial unique;
// this is randReset 2), drawn from seed(); when it ends (also when a check
// throws) models start from zeros again.
//
// It sets Verilator's last context, the one every model of these benches is
// built in (none creates its own), rather than calling Verilated::randReset():
// GCC 12.2 with -fsanitize=null miscompiles that inline function's
// thread-local access in these tests (the null check of the thread-local
// block reads the flags of an earlier compare, so it reports a null pointer
// that is not null) and `make sanitize` stopped on it (verif/README.md).
class RandomPowerUp {
 public:
  RandomPowerUp() { context().randReset(2); }
  ~RandomPowerUp() { context().randReset(0); }
  RandomPowerUp(const RandomPowerUp&) = delete;
  RandomPowerUp& operator=(const RandomPowerUp&) = delete;
  void seed(int s) { context().randSeed(s); }

 private:
  static VerilatedContext& context() { return *Verilated::lastContextp(); }
};

}  // namespace elas::verif
